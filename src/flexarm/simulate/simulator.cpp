#include "flexarm/simulate/simulator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/newton_jacobian.hpp"
#include "flexarm/simulate/sundials_operations.hpp"

namespace flexarm {
namespace {

// Everything the right-hand side needs, allocated once per run.
struct ClosedLoop {
  const Model& model;
  JointController& controller;
  Workspace workspace;
  Eigen::VectorXd q, v, torques, applied;
  bool zero_order_hold = false;  // torques held between samples instead of evaluated
  int n = 0;

  ClosedLoop(const Model& m, JointController& c)
      : model(m), controller(c), workspace(m), n(m.coordinateCount()), jacobian_scratch(m) {
    q = Eigen::VectorXd::Zero(n);
    v = Eigen::VectorXd::Zero(n);
    applied = Eigen::VectorXd::Zero(n);
    torques = Eigen::VectorXd::Zero(m.linkCount());
  }

  void load(const double* y) {
    q = Eigen::Map<const Eigen::VectorXd>(y, n);
    v = Eigen::Map<const Eigen::VectorXd>(y + n, n);
  }

  void updateTorques(double t) { controller.jointTorques(t, q, v, torques); }

  void derivative(double t, const double* y, double* ydot) {
    load(y);
    if (!zero_order_hold) {
      updateTorques(t);
    }
    const std::vector<int>& joints = model.jointIndices();
    for (int i = 0; i < model.linkCount(); ++i) {
      applied(joints[static_cast<std::size_t>(i)]) = torques(i);
    }
    forwardDynamics(model, workspace, q, v, applied);
    Eigen::Map<Eigen::VectorXd>(ydot, n) = v;
    Eigen::Map<Eigen::VectorXd>(ydot + n, n) = workspace.accelerations;
  }

  // BDF's Newton matrix (newton_jacobian.hpp): the stiff part of the Jacobian, or the whole of it
  // by finite differences once the Newton iterations have failed to converge since the last one
  // (large deflections, say, where the inertial terms it leaves out grow).
  NewtonJacobianWorkspace jacobian_scratch;
  void* cvode = nullptr;
  // CVODE's count of Newton convergence failures at the last Jacobian; zeroed with CVODE's own
  // counters at each CVodeReInit.
  long failures_seen = 0;

  void jacobian(double t, const double* y, const double* ydot, double* columns) {
    long failures = 0;
    CVodeGetNumNonlinSolvConvFails(cvode, &failures);
    const NewtonJacobianKind kind = failures > failures_seen ? NewtonJacobianKind::kFiniteDifference
                                                             : NewtonJacobianKind::kStiff;
    failures_seen = failures;
    const Eigen::Map<const Eigen::VectorXd> state(y, 2 * n);
    newtonJacobian(model, workspace, controller, t, state.head(n), state.tail(n),
                   Eigen::Map<const Eigen::VectorXd>(ydot + n, n), zero_order_hold, kind,
                   jacobian_scratch, Eigen::Map<Eigen::MatrixXd>(columns, 2 * n, 2 * n));
  }
};

int jacobianFunction(sunrealtype t, N_Vector y, N_Vector ydot, SUNMatrix jac, void* user_data,
                     N_Vector, N_Vector, N_Vector) {
  auto* loop = static_cast<ClosedLoop*>(user_data);
  loop->jacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), SUNDenseMatrix_Data(jac));
  return SUNDenseMatrix_Data(jac) != nullptr &&
                 Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(jac), 2 * loop->n, 2 * loop->n)
                     .allFinite()
             ? 0
             : 1;
}

// The Newton systems of BDF, (I - gamma J) x = b with J = [[0, I], [A_q, A_v]], solved through
// their n x n Schur complement instead of as 2n x 2n dense systems: with A = [[I, -gamma I],
// [B, C]] (B = -gamma A_q, C = I - gamma A_v), x_v = (C + gamma B)^-1 (b_v - B b_q) and
// x_q = b_q + gamma x_v. It relies on the exact [0, I] top rows that jacobianFunction writes.
struct SchurSolver {
  int n = 0;
  Eigen::MatrixXd complement, complement_inverse, lower_left;
  Eigen::PartialPivLU<Eigen::MatrixXd> factor;
  Eigen::VectorXd rhs;
  double gamma = 0.0;

  explicit SchurSolver(int coordinates)
      : n(coordinates),
        complement(Eigen::MatrixXd::Zero(n, n)),
        complement_inverse(Eigen::MatrixXd::Zero(n, n)),
        lower_left(Eigen::MatrixXd::Zero(n, n)),
        factor(n),
        rhs(Eigen::VectorXd::Zero(n)) {}

  // Once per Newton matrix (every ten steps or so): the complement's inverse, so that each of the
  // solves in between (one or two per step) is two small matrix-vector products in plain loops
  // rather than Eigen's general kernels for dynamic sizes.
  int setup(SUNMatrix a) {
    const Eigen::Map<const Eigen::MatrixXd> system(SUNDenseMatrix_Data(a), 2 * n, 2 * n);
    gamma = -system(0, n);
    lower_left = system.bottomLeftCorner(n, n);
    complement = system.bottomRightCorner(n, n) + gamma * lower_left;
    factor.compute(complement);
    complement_inverse = factor.inverse();
    return SUNLS_SUCCESS;  // a singular complement shows as a non-finite solution below
  }

  int solve(N_Vector x, N_Vector b) {
    const double* right = N_VGetArrayPointer(b);
    double* solution = N_VGetArrayPointer(x);
    for (int r = 0; r < n; ++r) {
      double sum = right[n + r];
      for (int k = 0; k < n; ++k) {
        sum -= lower_left(r, k) * right[k];
      }
      rhs(r) = sum;
    }
    bool finite = true;
    for (int r = 0; r < n; ++r) {
      double sum = 0.0;
      for (int k = 0; k < n; ++k) {
        sum += complement_inverse(r, k) * rhs(k);
      }
      solution[n + r] = sum;
      solution[r] = right[r] + gamma * sum;
      finite = finite && std::isfinite(sum) && std::isfinite(solution[r]);
    }
    return finite ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;
  }
};

SUNLinearSolver makeSchurSolver(SchurSolver& schur, SUNContext context) {
  SUNLinearSolver solver = SUNLinSolNewEmpty(context);
  solver->content = &schur;
  solver->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
  solver->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
  solver->ops->initialize = [](SUNLinearSolver) { return SUNLS_SUCCESS; };
  solver->ops->setup = [](SUNLinearSolver self, SUNMatrix a) {
    return static_cast<SchurSolver*>(self->content)->setup(a);
  };
  solver->ops->solve = [](SUNLinearSolver self, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
    return static_cast<SchurSolver*>(self->content)->solve(x, b);
  };
  solver->ops->free = [](SUNLinearSolver self) {
    self->content = nullptr;  // owned by simulate()
    SUNLinSolFreeEmpty(self);
    return SUNLS_SUCCESS;
  };
  return solver;
}

int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* loop = static_cast<ClosedLoop*>(user_data);
  loop->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  for (int k = 0; k < 2 * loop->n; ++k) {
    if (!std::isfinite(N_VGetArrayPointer(ydot)[k])) {
      return 1;  // recoverable: CVODE retries with a smaller step
    }
  }
  return 0;
}

// RAII owner of the CVODE objects.
struct Integrator {
  SUNContext context = nullptr;
  N_Vector state = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;

  Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;
  ~Integrator() {
    if (memory != nullptr) {
      CVodeFree(&memory);
    }
    if (solver != nullptr) {
      SUNLinSolFree(solver);
    }
    if (jacobian != nullptr) {
      SUNMatDestroy(jacobian);
    }
    if (state != nullptr) {
      N_VDestroy(state);
    }
    if (context != nullptr) {
      SUNContext_Free(&context);
    }
  }

  std::string flagName(int flag) const {
    char* name = CVodeGetReturnFlagName(flag);  // allocated by CVODE
    std::string text = name != nullptr ? name : "unknown";
    std::free(name);
    return text;
  }
};

// The sorted, distinct times in (0, end) where the integration must stop and restart.
std::vector<double> restartTimes(const JointController& controller, double end) {
  std::vector<double> times;
  if (const JointReference* reference = controller.referenceSource()) {
    for (double t : reference->discontinuities()) {
      if (t > 0.0 && t < end) {
        times.push_back(t);
      }
    }
  }
  const double period = controller.samplePeriod();
  if (period > 0.0) {
    const auto samples = static_cast<long>(std::floor(end / period));
    for (long k = 1; k <= samples; ++k) {
      const double t = static_cast<double>(k) * period;
      if (t < end) {
        times.push_back(t);
      }
    }
  }
  times.push_back(end);
  std::sort(times.begin(), times.end());
  std::vector<double> distinct;
  for (double t : times) {
    if (distinct.empty() || t - distinct.back() > 1e-12 * std::max(1.0, end)) {
      distinct.push_back(t);
    }
  }
  return distinct;
}

// CVodeReInit zeroes CVODE's counters, so they are added up segment by segment.
void accumulateStatistics(const Integrator& integrator, SimulationOutcome& outcome) {
  long value = 0;
  CVodeGetNumSteps(integrator.memory, &value);
  outcome.steps += value;
  CVodeGetNumRhsEvals(integrator.memory, &value);
  outcome.rhs_evaluations += value;
  CVodeGetNumJacEvals(integrator.memory, &value);
  outcome.jacobian_evaluations += value;
}

}  // namespace

long outputRowCount(const SimulationSettings& settings) {
  return static_cast<long>(std::floor(settings.duration / settings.output_step + 1e-9)) + 1;
}

SimulationOutcome simulate(const Model& model, JointController& controller,
                           const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                           const SimulationSettings& settings, SampleSink& sink) {
  ClosedLoop loop(model, controller);
  const int n = loop.n;
  SimulationOutcome outcome;
  Integrator integrator;
  SUNContext_Create(nullptr, &integrator.context);
  integrator.state = N_VNew_Serial(2 * n, integrator.context);
  detail::useLeanVectorOperations(integrator.state);
  double* y = N_VGetArrayPointer(integrator.state);
  Eigen::Map<Eigen::VectorXd>(y, n) = q0;
  Eigen::Map<Eigen::VectorXd>(y + n, n) = v0;

  integrator.jacobian = SUNDenseMatrix(2 * n, 2 * n, integrator.context);
  detail::useLeanDenseMatrixOperations(integrator.jacobian);
  SchurSolver schur(n);
  integrator.solver = makeSchurSolver(schur, integrator.context);
  integrator.memory = CVodeCreate(settings.method == IntegrationMethod::kBdf ? CV_BDF : CV_ADAMS,
                                  integrator.context);
  void* memory = integrator.memory;
  CVodeInit(memory, rightHandSide, 0.0, integrator.state);
  CVodeSStolerances(memory, settings.rtol, settings.atol);
  CVodeSetUserData(memory, &loop);
  loop.cvode = memory;
  CVodeSetLinearSolver(memory, integrator.solver, integrator.jacobian);
  CVodeSetJacFn(memory, jacobianFunction);
  CVodeSetMaxNumSteps(memory, 100000);
  // Tuned on the paper's stiff PD arm (docs/performance.md): at loose tolerances (long steps), a
  // fresh Jacobian and Newton matrix every 10 steps (CVODE's defaults: 51 and 20) keep the Newton
  // iteration converging quickly, which saves more steps and right-hand sides than the extra
  // Jacobians cost; at tight tolerances the steps are short, the Jacobian changes little between
  // them, and the defaults are faster.
  if (settings.rtol >= 1e-6) {
    CVodeSetJacEvalFrequency(memory, 10);
    CVodeSetLSetupFrequency(memory, 10);
  }
  CVodeSetErrHandlerFn(
      memory, [](int, const char*, const char*, char*, void*) {}, nullptr);

  loop.zero_order_hold = controller.samplePeriod() > 0.0;
  loop.load(y);
  loop.updateTorques(0.0);
  sink.record(0.0, loop.q, loop.v, loop.torques);
  outcome.rows = 1;

  const long rows = outputRowCount(settings);
  const std::vector<double> restarts = restartTimes(controller, settings.duration);
  std::size_t next_restart = 0;
  CVodeSetStopTime(memory, restarts[next_restart]);
  double t = 0.0;
  long row = 1;
  Eigen::VectorXd q_out(n), v_out(n);
  auto fail = [&](const std::string& why) {
    std::ostringstream message;
    message << why << " at t = " << t << " s";
    outcome.message = message.str();
  };
  while (row < rows) {
    const double t_row =
        std::min(static_cast<double>(row) * settings.output_step, settings.duration);
    const double segment_end = restarts[next_restart];
    const bool row_in_segment = t_row <= segment_end + 1e-12 * std::max(1.0, settings.duration);
    const double target = row_in_segment ? std::min(t_row, segment_end) : segment_end;
    const int flag = CVode(memory, target, integrator.state, &t, CV_NORMAL);
    if (flag < 0) {
      fail("the integrator failed (" + integrator.flagName(flag) + ")");
      break;
    }
    loop.load(y);
    // A deflection larger than the link itself is outside the model's small-deflection theory:
    // the run has diverged, whatever the integrator says.
    bool diverged = !loop.q.allFinite() || !loop.v.allFinite();
    for (const LinkModel& link : model.links()) {
      for (int j = 1; j <= link.modes; ++j) {
        diverged =
            diverged || std::abs(loop.q(link.coordinate_offset + j)) > link.parameters.length;
      }
    }
    if (diverged) {
      fail("the simulation diverged (a deflection exceeded its link's length)");
      break;
    }
    const bool at_restart = std::abs(t - segment_end) <= 1e-12 * std::max(1.0, settings.duration);
    const bool restarting = at_restart && next_restart + 1 < restarts.size();
    // A zero-order-hold sample here: the new torque is in effect from t on, so a row at t records
    // it (the rows of one sample period all show the same torque).
    if (restarting && loop.zero_order_hold) {
      const double samples = t / controller.samplePeriod();
      if (std::abs(samples - std::round(samples)) < 1e-6) {
        loop.updateTorques(t);
      }
    }
    if (row_in_segment) {
      if (!loop.zero_order_hold) {
        loop.updateTorques(t_row);  // the torques of the state recorded, not of the last step
      }
      sink.record(t_row, loop.q, loop.v, loop.torques);
      ++row;
      outcome.rows = row;
    }
    if (restarting) {
      ++next_restart;
      // Restart: the command (or the held torque) is discontinuous here, and BDF's history across
      // a discontinuity would cost accuracy and steps.
      accumulateStatistics(integrator, outcome);
      CVodeReInit(memory, t, integrator.state);
      loop.failures_seen = 0;
      CVodeSetStopTime(memory, restarts[next_restart]);
    }
  }
  outcome.time_reached = t;
  outcome.complete = row >= rows;
  accumulateStatistics(integrator, outcome);
  return outcome;
}

}  // namespace flexarm
