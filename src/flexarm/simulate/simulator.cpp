#include "flexarm/simulate/simulator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/newton_jacobian.hpp"
#include "flexarm/simulate/sundials_operations.hpp"

namespace flexarm {
namespace {

// CVODE's name for a return flag (CV_TOO_MUCH_WORK, ...).
std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // allocated by CVODE
  std::string text = name != nullptr ? name : "unknown";
  std::free(name);  // NOLINT(cppcoreguidelines-no-malloc): CVODE's allocation
  return text;
}

// A SUNDIALS set-up call that failed is a bug or an exhausted machine, never the user's input
// (the scenario loader has checked it): it ends the run as an internal error naming the call.
void check(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(std::string(call) + " failed (" + flagName(flag) + ")");
  }
}
template <class Pointer>
Pointer checkCreated(Pointer pointer, const char* call) {
  if (pointer == nullptr) {
    throw std::runtime_error(std::string(call) + " failed (out of memory?)");
  }
  return pointer;
}

// Everything the right-hand side needs, allocated once per run.
struct ClosedLoop {
  const Model& model;
  Controller& controller;
  Workspace workspace;
  Eigen::VectorXd q, v, torques, applied;
  bool zero_order_hold = false;  // torques held between samples instead of evaluated
  Eigen::Index n = 0;
  NewtonJacobianWorkspace jacobian_scratch;
  // An exception from the controller (a user's law), kept to be rethrown once CVODE has returned:
  // it must not cross CVODE's C frames.
  std::exception_ptr failure;

  ClosedLoop(const Model& m, Controller& c)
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

  void jacobian(double t, const double* y, double* columns) {
    const Eigen::Map<const Eigen::VectorXd> state(y, 2 * n);
    newtonJacobian(model, workspace, controller, t, state.head(n), state.tail(n), zero_order_hold,
                   jacobian_scratch, Eigen::Map<Eigen::MatrixXd>(columns, 2 * n, 2 * n));
  }

  // Runs a callback's work, turning an exception into CVODE's unrecoverable failure (-1).
  template <class Work>
  int guarded(Work work) {
    try {
      work();
      return 0;
    } catch (...) {
      failure = std::current_exception();
      return -1;
    }
  }
};

int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* loop = static_cast<ClosedLoop*>(user_data);
  const int status =
      loop->guarded([&] { loop->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
  if (status != 0) {
    return status;
  }
  for (Eigen::Index k = 0; k < 2 * loop->n; ++k) {
    if (!std::isfinite(N_VGetArrayPointer(ydot)[k])) {
      return 1;  // recoverable: CVODE retries with a smaller step
    }
  }
  return 0;
}

int jacobianFunction(sunrealtype t, N_Vector y, N_Vector /*ydot*/, SUNMatrix jac, void* user_data,
                     N_Vector, N_Vector, N_Vector) {
  auto* loop = static_cast<ClosedLoop*>(user_data);
  double* columns = SUNDenseMatrix_Data(jac);
  const int status = loop->guarded([&] { loop->jacobian(t, N_VGetArrayPointer(y), columns); });
  if (status != 0) {
    return status;
  }
  return Eigen::Map<Eigen::MatrixXd>(columns, 2 * loop->n, 2 * loop->n).allFinite() ? 0 : 1;
}

// The Newton systems of BDF, (I - gamma J) x = b with J = [[0, I], [A_q, A_v]], solved through
// their n x n Schur complement instead of as 2n x 2n dense systems: with A = [[I, -gamma I],
// [B, C]] (B = -gamma A_q, C = I - gamma A_v), x_v = (C + gamma B)^-1 (b_v - B b_q) and
// x_q = b_q + gamma x_v. It relies on the exact [0, I] top rows that jacobianFunction writes.
struct SchurSolver {
  Eigen::Index n = 0;
  Eigen::MatrixXd complement, complement_inverse, lower_left;
  Eigen::PartialPivLU<Eigen::MatrixXd> factor;
  Eigen::VectorXd rhs;
  double gamma = 0.0;

  explicit SchurSolver(Eigen::Index coordinates)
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
    // The structure the solve relies on: I - gamma J has the rows [I, -gamma I] on top.
    assert((system.topLeftCorner(n, n) - Eigen::MatrixXd::Identity(n, n)).isZero(0.0));
    assert((system.topRightCorner(n, n) + gamma * Eigen::MatrixXd::Identity(n, n)).isZero(0.0));
    lower_left = system.bottomLeftCorner(n, n);
    complement = system.bottomRightCorner(n, n) + gamma * lower_left;
    factor.compute(complement);
    complement_inverse = factor.inverse();
    return SUNLS_SUCCESS;  // a singular complement shows as a non-finite solution below
  }

  int solve(N_Vector x, N_Vector b) {
    const double* right = N_VGetArrayPointer(b);
    double* solution = N_VGetArrayPointer(x);
    for (Eigen::Index r = 0; r < n; ++r) {
      double sum = right[n + r];
      for (Eigen::Index k = 0; k < n; ++k) {
        sum -= lower_left(r, k) * right[k];
      }
      rhs(r) = sum;
    }
    bool finite = true;
    for (Eigen::Index r = 0; r < n; ++r) {
      double sum = 0.0;
      for (Eigen::Index k = 0; k < n; ++k) {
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
  SUNLinearSolver solver = checkCreated(SUNLinSolNewEmpty(context), "SUNLinSolNewEmpty");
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

// The CVODE objects of one run, set up from the settings, every call checked; freed in reverse.
class Integrator {
 public:
  Integrator(ClosedLoop& loop, SchurSolver& schur, const SimulationSettings& settings,
             const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
    const Eigen::Index n = loop.n;
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    state_ = checkCreated(N_VNew_Serial(2 * n, context_), "N_VNew_Serial");
    detail::useLeanVectorOperations(state_);
    Eigen::Map<Eigen::VectorXd>(y(), n) = q0;
    Eigen::Map<Eigen::VectorXd>(y() + n, n) = v0;
    jacobian_ = checkCreated(SUNDenseMatrix(2 * n, 2 * n, context_), "SUNDenseMatrix");
    detail::useLeanDenseMatrixOperations(jacobian_);
    solver_ = makeSchurSolver(schur, context_);
    memory_ = checkCreated(
        CVodeCreate(settings.method == IntegrationMethod::kBdf ? CV_BDF : CV_ADAMS, context_),
        "CVodeCreate");
    // CVODE's own messages go nowhere: every failure is reported through the outcome.
    check(CVodeSetErrHandlerFn(
              memory_, [](int, const char*, const char*, char*, void*) {}, nullptr),
          "CVodeSetErrHandlerFn");
    check(CVodeInit(memory_, rightHandSide, 0.0, state_), "CVodeInit");
    check(CVodeSStolerances(memory_, settings.rtol, settings.atol), "CVodeSStolerances");
    check(CVodeSetUserData(memory_, &loop), "CVodeSetUserData");
    check(CVodeSetLinearSolver(memory_, solver_, jacobian_), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(memory_, jacobianFunction), "CVodeSetJacFn");
    // Tuned on the paper's stiff PD arm (docs/performance.md): at loose tolerances (long steps), a
    // fresh Jacobian and Newton matrix every 10 steps (CVODE's defaults: 51 and 20) keep the
    // Newton iteration converging quickly, which saves more steps and right-hand sides than the
    // extra Jacobians cost; at tight tolerances the steps are short, the Jacobian changes little
    // between them, and the defaults are faster.
    if (settings.rtol >= 1e-6) {
      check(CVodeSetJacEvalFrequency(memory_, 10), "CVodeSetJacEvalFrequency");
      check(CVodeSetLSetupFrequency(memory_, 10), "CVodeSetLSetupFrequency");
    }
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;
  ~Integrator() {
    if (memory_ != nullptr) {
      CVodeFree(&memory_);
    }
    if (solver_ != nullptr) {
      SUNLinSolFree(solver_);
    }
    if (jacobian_ != nullptr) {
      SUNMatDestroy(jacobian_);
    }
    if (state_ != nullptr) {
      N_VDestroy(state_);
    }
    if (context_ != nullptr) {
      SUNContext_Free(&context_);
    }
  }

  [[nodiscard]] void* memory() const { return memory_; }
  [[nodiscard]] N_Vector state() const { return state_; }
  [[nodiscard]] double* y() const { return N_VGetArrayPointer(state_); }

  // CVODE's step count since the last restart.
  [[nodiscard]] long stepsSinceRestart() const {
    long steps = 0;
    check(CVodeGetNumSteps(memory_, &steps), "CVodeGetNumSteps");
    return steps;
  }

  // CVodeReInit zeroes CVODE's counters, so they are added up segment by segment.
  void addStatistics(SimulationOutcome& outcome) const {
    long value = 0;
    check(CVodeGetNumSteps(memory_, &value), "CVodeGetNumSteps");
    outcome.steps += value;
    check(CVodeGetNumRhsEvals(memory_, &value), "CVodeGetNumRhsEvals");
    outcome.rhs_evaluations += value;
    check(CVodeGetNumJacEvals(memory_, &value), "CVodeGetNumJacEvals");
    outcome.jacobian_evaluations += value;
  }

 private:
  SUNContext context_ = nullptr;
  N_Vector state_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* memory_ = nullptr;
};

// The sorted, distinct times in (0, end) where the integration must stop and restart, then end.
std::vector<double> restartTimes(const Controller& controller, double end) {
  std::vector<double> times;
  if (const JointCommand* command = controller.command()) {
    for (double t : command->discontinuities()) {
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

// A deflection larger than the link itself is outside the model's small-deflection theory: the
// run has diverged, whatever the integrator says.
bool diverged(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (!q.allFinite() || !v.allFinite()) {
    return true;
  }
  for (const LinkModel& link : model.links()) {
    for (int j = 1; j <= link.modes; ++j) {
      if (std::abs(q(link.coordinate_offset + j)) > link.parameters.length) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

long outputRowCount(const SimulationSettings& settings) {
  return static_cast<long>(std::floor(settings.duration / settings.output_step + 1e-9)) + 1;
}

SimulationOutcome simulate(const Model& model, Controller& controller, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& v0, const SimulationSettings& settings,
                           SampleSink& sink) {
  ClosedLoop loop(model, controller);
  SchurSolver schur(loop.n);
  Integrator integrator(loop, schur, settings, q0, v0);
  double* y = integrator.y();
  void* memory = integrator.memory();

  SimulationOutcome outcome;
  loop.zero_order_hold = controller.samplePeriod() > 0.0;
  loop.load(y);
  loop.updateTorques(0.0);
  sink.record(0.0, loop.q, loop.v, loop.torques);
  outcome.rows = 1;

  const long rows = outputRowCount(settings);
  const std::vector<double> restarts = restartTimes(controller, settings.duration);
  const double time_scale = 1e-12 * std::max(1.0, settings.duration);
  std::size_t next_restart = 0;
  check(CVodeSetStopTime(memory, restarts[next_restart]), "CVodeSetStopTime");
  double t = 0.0;
  long row = 1;
  auto fail = [&](const std::string& why) {
    std::ostringstream message;
    message << why << " at t = " << t << " s";
    outcome.message = message.str();
  };
  while (row < rows) {
    const double t_row =
        std::min(static_cast<double>(row) * settings.output_step, settings.duration);
    const double segment_end = restarts[next_restart];
    const bool row_in_segment = t_row <= segment_end + time_scale;
    const double target = row_in_segment ? std::min(t_row, segment_end) : segment_end;
    // The step budget is over the whole run; CVODE counts its limit per call.
    const long remaining = settings.max_steps - outcome.steps - integrator.stepsSinceRestart();
    if (remaining <= 0) {
      fail("the integrator used up simulation.max_steps (" + std::to_string(settings.max_steps) +
           " steps)");
      break;
    }
    check(CVodeSetMaxNumSteps(memory, remaining), "CVodeSetMaxNumSteps");
    const int flag = CVode(memory, target, integrator.state(), &t, CV_NORMAL);
    if (loop.failure) {
      break;  // the controller threw: rethrown below, after the statistics
    }
    if (flag == CV_TOO_MUCH_WORK) {
      fail("the integrator used up simulation.max_steps (" + std::to_string(settings.max_steps) +
           " steps)");
      break;
    }
    if (flag < 0) {
      fail("the integrator failed (" + flagName(flag) + ")");
      break;
    }
    loop.load(y);
    if (diverged(model, loop.q, loop.v)) {
      fail("the simulation diverged (a deflection exceeded its link's length)");
      break;
    }
    const bool at_restart = std::abs(t - segment_end) <= time_scale;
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
      integrator.addStatistics(outcome);
      check(CVodeReInit(memory, t, integrator.state()), "CVodeReInit");
      check(CVodeSetStopTime(memory, restarts[next_restart]), "CVodeSetStopTime");
    }
  }
  outcome.time_reached = t;
  outcome.complete = row >= rows;
  integrator.addStatistics(outcome);
  if (loop.failure) {
    std::rethrow_exception(loop.failure);
  }
  return outcome;
}

}  // namespace flexarm
