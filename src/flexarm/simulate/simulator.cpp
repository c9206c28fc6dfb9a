#include "flexarm/simulate/simulator.hpp"

#include <cvodes/cvodes.h>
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
#include <memory>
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

class SensitivitySet;

// The equations CVODE integrates, y = [x; x'] with x the integrated coordinates (all of q for a
// controlled arm; the modal coordinates alone when the joints are prescribed), and the rows the
// sink receives. Everything is allocated once per run.
class System {
 public:
  System(const Model& model, Eigen::Index size)
      : q(Eigen::VectorXd::Zero(model.coordinateCount())),
        v(Eigen::VectorXd::Zero(model.coordinateCount())),
        torques(Eigen::VectorXd::Zero(model.linkCount())),
        model_(model),
        size_(size) {}
  virtual ~System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  [[nodiscard]] Eigen::Index size() const { return size_; }
  virtual void derivative(double t, const double* y, double* ydot) = 0;
  virtual void jacobian(double t, const double* y, double* columns) = 0;
  /// The whole state and the joint torques at t for y, into q, v, torques (for the sink and the
  /// divergence check).
  virtual void makeRow(double t, const double* y) = 0;
  /// A zero-order-hold sample at t, where the integration restarts (nothing by default).
  virtual void sample(double /*t*/) {}
  /// The row at t = 0 (a sampled controller takes its first sample there).
  virtual void start(const double* y) { makeRow(0.0, y); }
  [[nodiscard]] virtual double samplePeriod() const { return 0.0; }
  [[nodiscard]] virtual std::vector<double> discontinuities() const = 0;

  // Runs a callback's work, turning an exception into CVODE's unrecoverable failure (-1): it must
  // not cross CVODE's C frames, and is rethrown once CVODE has returned.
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

  std::exception_ptr failure;
  Eigen::VectorXd q, v, torques;            // the last row made
  SensitivitySet* sensitivities = nullptr;  // the forward sensitivities integrated with it, if any

 protected:
  [[nodiscard]] const Model& model() const { return model_; }

 private:
  const Model& model_;
  Eigen::Index size_;
};

// The arm under a torque law: x = q, y' = [v; a(t, q, v)] by the O(N) forward dynamics.
class ClosedLoop final : public System {
 public:
  ClosedLoop(const Model& m, Controller& c)
      : System(m, m.coordinateCount()),
        controller_(c),
        workspace_(m),
        applied_(Eigen::VectorXd::Zero(m.coordinateCount())),
        jacobian_scratch_(m),
        zero_order_hold_(c.samplePeriod() > 0.0) {}

  void derivative(double t, const double* y, double* ydot) override {
    load(y);
    if (!zero_order_hold_) {
      controller_.jointTorques(t, q, v, torques);
    }
    const std::vector<int>& joints = model().jointIndices();
    for (int i = 0; i < model().linkCount(); ++i) {
      applied_(joints[static_cast<std::size_t>(i)]) = torques(i);
    }
    forwardDynamics(model(), workspace_, q, v, applied_);
    const Eigen::Index n = size();
    Eigen::Map<Eigen::VectorXd>(ydot, n) = v;
    Eigen::Map<Eigen::VectorXd>(ydot + n, n) = workspace_.accelerations;
  }

  void jacobian(double t, const double* y, double* columns) override {
    const Eigen::Index n = size();
    const Eigen::Map<const Eigen::VectorXd> state(y, 2 * n);
    newtonJacobian(model(), workspace_, controller_, t, state.head(n), state.tail(n),
                   zero_order_hold_, jacobian_scratch_,
                   Eigen::Map<Eigen::MatrixXd>(columns, 2 * n, 2 * n));
  }

  void makeRow(double t, const double* y) override {
    load(y);
    if (!zero_order_hold_) {
      controller_.jointTorques(t, q, v, torques);  // the torques of the state recorded
    }
  }

  // The new torque is in effect from t on, so a row at t records it (the rows of one sample
  // period all show the same torque).
  void sample(double t) override {
    if (zero_order_hold_) {
      const double samples = t / controller_.samplePeriod();
      if (std::abs(samples - std::round(samples)) < 1e-6) {
        controller_.jointTorques(t, q, v, torques);
      }
    }
  }
  [[nodiscard]] double samplePeriod() const override { return controller_.samplePeriod(); }
  [[nodiscard]] std::vector<double> discontinuities() const override {
    const Command* command = controller_.command();
    return command != nullptr ? command->discontinuities() : std::vector<double>{};
  }

  void start(const double* y) override {
    load(y);
    controller_.jointTorques(0.0, q, v, torques);
  }

 private:
  void load(const double* y) {
    const Eigen::Index n = size();
    q = Eigen::Map<const Eigen::VectorXd>(y, n);
    v = Eigen::Map<const Eigen::VectorXd>(y + n, n);
  }

  Controller& controller_;
  Workspace workspace_;
  Eigen::VectorXd applied_;
  NewtonJacobianWorkspace jacobian_scratch_;
  bool zero_order_hold_;
};

// The arm whose joints follow a command exactly: x = the modal coordinates d, q = [theta(t), d].
// The elastic rows of M q'' + h + g + K q + D q' = Q (no generalised force on them) give
//   M_dd d'' = -r_d,  r = ID(q, v, [theta''(t), 0]) = M [theta''; 0] + h + g + K q + D q',
// and the joint torques are the hub-angle rows of ID(q, v, [theta'', d'']).
class PrescribedJoints final : public System {
 public:
  PrescribedJoints(const Model& m, const Command& motion)
      : System(m, m.coordinateCount() - m.linkCount()),
        motion_(motion),
        workspace_(m),
        elastic_(m.elasticIndices()),
        angles_(Eigen::VectorXd::Zero(m.linkCount())),
        rates_(Eigen::VectorXd::Zero(m.linkCount())),
        joint_accelerations_(Eigen::VectorXd::Zero(m.linkCount())),
        accelerations_(Eigen::VectorXd::Zero(m.coordinateCount())),
        elastic_mass_(Eigen::MatrixXd::Zero(size(), size())),
        elastic_forces_(Eigen::VectorXd::Zero(size())),
        factor_(Eigen::MatrixXd::Identity(size(), size())) {}

  void derivative(double t, const double* y, double* ydot) override {
    solveElastic(t, y);
    const Eigen::Index m = size();
    for (Eigen::Index k = 0; k < m; ++k) {
      ydot[k] = y[m + k];
      ydot[m + k] = accelerations_(elastic_[static_cast<std::size_t>(k)]);
    }
  }

  // The stiff part, as for the controlled arm: [0, I; -M_dd^-1 K_dd, -M_dd^-1 D_dd].
  void jacobian(double t, const double* y, double* columns) override {
    load(t, y);
    massMatrix(model(), workspace_, q);
    gatherElasticMass();
    const Eigen::Index m = size();
    Eigen::Map<Eigen::MatrixXd> jacobian(columns, 2 * m, 2 * m);
    jacobian.setZero();
    jacobian.topRightCorner(m, m).setIdentity();
    Eigen::Index row = 0;
    for (const LinkModel& link : model().links()) {
      jacobian.block(m + row, row, link.modes, link.modes) = -link.modal_stiffness;
      jacobian.block(m + row, m + row, link.modes, link.modes) = -link.modal_damping;
      row += link.modes;
    }
    factor_.compute(elastic_mass_);
    auto bottom = jacobian.bottomRows(m);
    factor_.solveInPlace(bottom);
  }

  void makeRow(double t, const double* y) override {
    solveElastic(t, y);
    // The torques that drive the joints so: the hub-angle rows of the inverse dynamics.
    inverseDynamics(model(), workspace_, q, v, accelerations_);
    const std::vector<int>& joints = model().jointIndices();
    for (int i = 0; i < model().linkCount(); ++i) {
      torques(i) = workspace_.generalized_forces(joints[static_cast<std::size_t>(i)]);
    }
  }

  [[nodiscard]] std::vector<double> discontinuities() const override {
    return motion_.discontinuities();
  }

 private:
  void load(double t, const double* y) {
    motion_.evaluate(t, angles_, rates_, joint_accelerations_);
    const std::vector<int>& joints = model().jointIndices();
    for (int i = 0; i < model().linkCount(); ++i) {
      const auto o = static_cast<Eigen::Index>(joints[static_cast<std::size_t>(i)]);
      q(o) = angles_(i);
      v(o) = rates_(i);
    }
    const Eigen::Index m = size();
    for (Eigen::Index k = 0; k < m; ++k) {
      const auto o = static_cast<Eigen::Index>(elastic_[static_cast<std::size_t>(k)]);
      q(o) = y[k];
      v(o) = y[m + k];
    }
  }

  void gatherElasticMass() {
    const Eigen::Index m = size();
    for (Eigen::Index r = 0; r < m; ++r) {
      for (Eigen::Index c = 0; c < m; ++c) {
        elastic_mass_(r, c) = workspace_.mass_matrix(elastic_[static_cast<std::size_t>(r)],
                                                     elastic_[static_cast<std::size_t>(c)]);
      }
    }
  }

  // q, v at t and the full acceleration [theta''(t), d''] into accelerations_.
  void solveElastic(double t, const double* y) {
    load(t, y);
    accelerations_.setZero();
    const std::vector<int>& joints = model().jointIndices();
    for (int i = 0; i < model().linkCount(); ++i) {
      accelerations_(joints[static_cast<std::size_t>(i)]) = joint_accelerations_(i);
    }
    inverseDynamics(model(), workspace_, q, v, accelerations_);
    const Eigen::Index m = size();
    for (Eigen::Index k = 0; k < m; ++k) {
      elastic_forces_(k) = -workspace_.generalized_forces(elastic_[static_cast<std::size_t>(k)]);
    }
    massMatrix(model(), workspace_, q);
    gatherElasticMass();
    factor_.compute(elastic_mass_);
    factor_.solveInPlace(elastic_forces_);
    for (Eigen::Index k = 0; k < m; ++k) {
      accelerations_(elastic_[static_cast<std::size_t>(k)]) = elastic_forces_(k);
    }
  }

  const Command& motion_;
  Workspace workspace_;
  std::vector<int> elastic_;  // indices of the modal coordinates in q
  Eigen::VectorXd angles_, rates_, joint_accelerations_, accelerations_;
  Eigen::MatrixXd elastic_mass_;
  Eigen::VectorXd elastic_forces_;
  Eigen::LLT<Eigen::MatrixXd> factor_;
};

// The arm under its law, or with its joints prescribed (rigid prescribed links have no state).
std::unique_ptr<System> makeSystem(const Model& model, Controller* controller,
                                   const Command* motion) {
  if (controller != nullptr) {
    return std::make_unique<ClosedLoop>(model, *controller);
  }
  return std::make_unique<PrescribedJoints>(model, *motion);
}

// The integrated start [x0; x0'] of a system: all of (q0, v0) for a controlled arm, the modal
// coordinates alone with the joints prescribed.
Eigen::VectorXd integratedStart(const Model& model, bool prescribed, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& v0) {
  if (!prescribed) {
    Eigen::VectorXd y(2 * q0.size());
    y << q0, v0;
    return y;
  }
  const std::vector<int>& elastic = model.elasticIndices();
  const auto m = static_cast<Eigen::Index>(elastic.size());
  Eigen::VectorXd y(2 * m);
  for (Eigen::Index k = 0; k < m; ++k) {
    y(k) = q0(elastic[static_cast<std::size_t>(k)]);
    y(m + k) = v0(elastic[static_cast<std::size_t>(k)]);
  }
  return y;
}

// The forward sensitivities of a run (docs/model.md, "Sensitivities"): per parameter, the arm at
// two perturbed values, each a System of its own whose right-hand side, evaluated at the state
// moved along the sensitivity, gives the sensitivity equations by second-order differences:
//   s' = J s + df/dp = sum_k w_k (f_k(t, y + c_k h s) - f(t, y)) + O(h^2).
// Everything is allocated once per run.
class SensitivitySet {
 public:
  SensitivitySet(const std::vector<SensitivityParameter>& parameters, bool prescribed,
                 Eigen::Index state_size)
      : parameters_(parameters),
        moved_(Eigen::VectorXd::Zero(state_size)),
        derivative_(Eigen::VectorXd::Zero(state_size)) {
    for (const SensitivityParameter& parameter : parameters) {
      Perturbed perturbed;
      perturbed.weights = differenceWeights(parameter.offsets, parameter.step);
      for (std::size_t k = 0; k < 2; ++k) {
        const PerturbedArm& arm = parameter.arms[k];
        perturbed.systems[k] =
            makeSystem(*arm.model, prescribed ? nullptr : arm.controller, arm.motion);
        if (2 * perturbed.systems[k]->size() != state_size) {
          throw std::invalid_argument(
              "simulateWithSensitivities: a perturbed arm has a different number of coordinates");
        }
        perturbed.starts[k] = integratedStart(*arm.model, prescribed, arm.q0, arm.v0);
      }
      perturbed_.push_back(std::move(perturbed));
    }
  }

  [[nodiscard]] int count() const { return static_cast<int>(perturbed_.size()); }

  // s(0) = dy0/dp, by the same differences of the perturbed arms' starts.
  void initial(const Eigen::VectorXd& y0, int p, double* s) const {
    const Perturbed& perturbed = perturbed_[static_cast<std::size_t>(p)];
    Eigen::Map<Eigen::VectorXd>(s, y0.size()) = perturbed.weights[0] * (perturbed.starts[0] - y0) +
                                                perturbed.weights[1] * (perturbed.starts[1] - y0);
  }

  // s_p' from the nominal y and y' = f(t, y).
  void derivative(int p, double t, const double* y, const double* ydot, const double* s,
                  double* sdot) {
    const Eigen::Index size = moved_.size();
    Eigen::Map<Eigen::VectorXd> result(sdot, size);
    result.setZero();
    Perturbed& perturbed = perturbed_[static_cast<std::size_t>(p)];
    for (std::size_t k = 0; k < 2; ++k) {
      move(p, k, y, s);
      perturbed.systems[k]->derivative(t, moved_.data(), derivative_.data());
      result +=
          perturbed.weights[k] * (derivative_ - Eigen::Map<const Eigen::VectorXd>(ydot, size));
    }
  }

  // What the nominal system does at a row or a restart, done by every perturbed arm at its moved
  // state: the row made at `row_time`, a zero-order-hold sample at `sample_time` when restarting,
  // the row recorded when `record`.
  void row(double row_time, const double* y, const N_Vector* s, bool restarting, double sample_time,
           bool record) {
    for (int p = 0; p < count(); ++p) {
      Perturbed& perturbed = perturbed_[static_cast<std::size_t>(p)];
      for (std::size_t k = 0; k < 2; ++k) {
        System& system = *perturbed.systems[k];
        move(p, k, y, N_VGetArrayPointer(s[p]));
        system.makeRow(row_time, moved_.data());
        if (restarting) {
          system.sample(sample_time);
        }
        if (record) {
          parameters_[static_cast<std::size_t>(p)].arms[k].sink->record(row_time, system.q,
                                                                        system.v, system.torques);
        }
      }
    }
  }

  // The first rows, at t = 0 (a sampled law takes its first sample there).
  void start(const double* y, const N_Vector* s) {
    for (int p = 0; p < count(); ++p) {
      Perturbed& perturbed = perturbed_[static_cast<std::size_t>(p)];
      for (std::size_t k = 0; k < 2; ++k) {
        System& system = *perturbed.systems[k];
        move(p, k, y, N_VGetArrayPointer(s[p]));
        system.start(moved_.data());
        parameters_[static_cast<std::size_t>(p)].arms[k].sink->record(0.0, system.q, system.v,
                                                                      system.torques);
      }
    }
  }

 private:
  struct Perturbed {
    std::array<std::unique_ptr<System>, 2> systems;
    std::array<Eigen::VectorXd, 2> starts;
    std::array<double, 2> weights{};
  };

  // moved_ = y + c_k h s: the state of the arm at p + c_k h to first order.
  void move(int p, std::size_t k, const double* y, const double* s) {
    const SensitivityParameter& parameter = parameters_[static_cast<std::size_t>(p)];
    const double shift = parameter.offsets[k] * parameter.step;
    const Eigen::Index size = moved_.size();
    moved_ = Eigen::Map<const Eigen::VectorXd>(y, size) +
             shift * Eigen::Map<const Eigen::VectorXd>(s, size);
  }

  const std::vector<SensitivityParameter>& parameters_;
  std::vector<Perturbed> perturbed_;
  Eigen::VectorXd moved_, derivative_;
};

int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* system = static_cast<System*>(user_data);
  const int status = system->guarded(
      [&] { system->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
  if (status != 0) {
    return status;
  }
  for (Eigen::Index k = 0; k < 2 * system->size(); ++k) {
    if (!std::isfinite(N_VGetArrayPointer(ydot)[k])) {
      return 1;  // recoverable: CVODE retries with a smaller step
    }
  }
  return 0;
}

int sensitivityRightHandSide(int count, sunrealtype t, N_Vector y, N_Vector ydot, N_Vector* s,
                             N_Vector* sdot, void* user_data, N_Vector, N_Vector) {
  auto* system = static_cast<System*>(user_data);
  SensitivitySet& set = *system->sensitivities;
  const int status = system->guarded([&] {
    for (int p = 0; p < count; ++p) {
      set.derivative(p, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot),
                     N_VGetArrayPointer(s[p]), N_VGetArrayPointer(sdot[p]));
    }
  });
  if (status != 0) {
    return status;
  }
  for (int p = 0; p < count; ++p) {
    for (Eigen::Index k = 0; k < 2 * system->size(); ++k) {
      if (!std::isfinite(N_VGetArrayPointer(sdot[p])[k])) {
        return 1;  // recoverable, as for the state
      }
    }
  }
  return 0;
}

int jacobianFunction(sunrealtype t, N_Vector y, N_Vector /*ydot*/, SUNMatrix jac, void* user_data,
                     N_Vector, N_Vector, N_Vector) {
  auto* system = static_cast<System*>(user_data);
  double* columns = SUNDenseMatrix_Data(jac);
  const int status = system->guarded([&] { system->jacobian(t, N_VGetArrayPointer(y), columns); });
  if (status != 0) {
    return status;
  }
  const Eigen::Index size = 2 * system->size();
  return Eigen::Map<Eigen::MatrixXd>(columns, size, size).allFinite() ? 0 : 1;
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
  Integrator(System& system, SchurSolver& schur, const SimulationSettings& settings,
             const Eigen::VectorXd& x0, const Eigen::VectorXd& x0_rates) {
    const Eigen::Index n = system.size();
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    state_ = checkCreated(N_VNew_Serial(2 * n, context_), "N_VNew_Serial");
    detail::useLeanVectorOperations(state_);
    Eigen::Map<Eigen::VectorXd>(y(), n) = x0;
    Eigen::Map<Eigen::VectorXd>(y() + n, n) = x0_rates;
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
    check(CVodeSetUserData(memory_, &system), "CVodeSetUserData");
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
  void addStatistics(SimulationOutcome& outcome, bool sensitivities) const {
    long value = 0;
    check(CVodeGetNumSteps(memory_, &value), "CVodeGetNumSteps");
    outcome.steps += value;
    check(CVodeGetNumRhsEvals(memory_, &value), "CVodeGetNumRhsEvals");
    outcome.rhs_evaluations += value;
    check(CVodeGetNumJacEvals(memory_, &value), "CVodeGetNumJacEvals");
    outcome.jacobian_evaluations += value;
    if (sensitivities) {
      check(CVodeGetSensNumRhsEvals(memory_, &value), "CVodeGetSensNumRhsEvals");
      outcome.sensitivity_evaluations += value;
    }
  }

 private:
  SUNContext context_ = nullptr;
  N_Vector state_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* memory_ = nullptr;
};

// The sorted, distinct times in (0, end) where the integration must stop and restart, then end.
std::vector<double> restartTimes(const System& system, double end) {
  std::vector<double> times;
  for (double t : system.discontinuities()) {
    if (t > 0.0 && t < end) {
      times.push_back(t);
    }
  }
  const double period = system.samplePeriod();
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

// A tip deflection larger than the link itself is far outside the model's small-deflection theory
// (docs/model.md, "Validity"): the run has diverged, whatever the integrator says. A single modal
// coordinate past the length is caught by the same test, as phi_j(L) = +-2 for clamped-free shapes.
bool diverged(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (!q.allFinite() || !v.allFinite()) {
    return true;
  }
  for (const LinkModel& link : model.links()) {
    if (link.modes == 0) {
      continue;
    }
    const double tip = link.tip_shape.dot(q.segment(link.coordinate_offset + 1, link.modes));
    if (std::abs(tip) > link.parameters.length) {
      return true;
    }
  }
  return false;
}

}  // namespace

long outputRowCount(const SimulationSettings& settings) {
  return static_cast<long>(std::floor(settings.duration / settings.output_step + 1e-9)) + 1;
}

namespace {

// The sensitivity vectors CVODES integrates beside the state, cloned from it (so with its lean
// operations), freed with the run.
class SensitivityVectors {
 public:
  SensitivityVectors(int count, N_Vector state)
      : count_(count),
        vectors_(count > 0 ? checkCreated(N_VCloneVectorArray(count, state), "N_VCloneVectorArray")
                           : nullptr) {}
  SensitivityVectors(const SensitivityVectors&) = delete;
  SensitivityVectors& operator=(const SensitivityVectors&) = delete;
  ~SensitivityVectors() {
    if (vectors_ != nullptr) {
      N_VDestroyVectorArray(vectors_, count_);
    }
  }
  [[nodiscard]] N_Vector* get() const { return vectors_; }

 private:
  int count_;
  N_Vector* vectors_;
};

// The integration of a system from (x0, x0') to settings.duration, rows to the sink; with
// `sensitivities`, their equations beside it (scales: each parameter's, for the error weights).
SimulationOutcome integrate(const Model& model, System& system, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& x0_rates, const SimulationSettings& settings,
                            SampleSink& sink, SensitivitySet* sensitivities = nullptr,
                            const std::vector<double>& scales = {}) {
  SchurSolver schur(system.size());
  Integrator integrator(system, schur, settings, x0, x0_rates);
  double* y = integrator.y();
  void* memory = integrator.memory();
  const int parameters = sensitivities != nullptr ? sensitivities->count() : 0;
  const SensitivityVectors sensitivity_vectors(parameters, integrator.state());
  N_Vector* s = sensitivity_vectors.get();
  if (parameters > 0) {
    system.sensitivities = sensitivities;
    Eigen::VectorXd y0(2 * system.size());
    y0 << x0, x0_rates;
    std::vector<double> absolute(static_cast<std::size_t>(parameters));
    for (int p = 0; p < parameters; ++p) {
      sensitivities->initial(y0, p, N_VGetArrayPointer(s[p]));
      absolute[static_cast<std::size_t>(p)] = settings.atol / scales[static_cast<std::size_t>(p)];
    }
    // Staggered: the state's Newton iteration converges first, then the sensitivities' (linear,
    // with the same Newton matrix); both in the error test.
    check(CVodeSensInit(memory, parameters, CV_STAGGERED, sensitivityRightHandSide, s),
          "CVodeSensInit");
    check(CVodeSensSStolerances(memory, settings.rtol, absolute.data()), "CVodeSensSStolerances");
    check(CVodeSetSensErrCon(memory, SUNTRUE), "CVodeSetSensErrCon");
  }

  SimulationOutcome outcome;
  system.start(y);
  sink.record(0.0, system.q, system.v, system.torques);
  if (parameters > 0 && system.guarded([&] { sensitivities->start(y, s); }) != 0) {
    std::rethrow_exception(system.failure);
  }
  outcome.rows = 1;

  const long rows = outputRowCount(settings);
  const std::vector<double> restarts = restartTimes(system, settings.duration);
  const double time_scale = 1e-12 * std::max(1.0, settings.duration);
  std::size_t next_restart = 0;
  check(CVodeSetStopTime(memory, restarts[next_restart]), "CVodeSetStopTime");
  double t = 0.0;
  long row = 1;
  // What went wrong, when, and what it most likely means (docs/errors.md, "Runs").
  auto fail = [&](const std::string& why, const std::string& meaning = "") {
    std::ostringstream message;
    message << why << " at t = " << t << " s";
    if (!meaning.empty()) {
      message << ": " << meaning;
    }
    outcome.message = message.str();
  };
  const std::string stiff_meaning =
      settings.method == IntegrationMethod::kAdams
          ? "the arm is stiffer than an explicit-like method can follow; use simulation.method: bdf"
          : "the arm is stiffer than the steps can follow, most often a loop made very stiff by "
            "the gains or a tiny hub inertia (see the warnings), or a controller driving the arm "
            "unstable; lower the gains, add hub inertia, or raise simulation.max_steps";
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
               " steps)",
           stiff_meaning);
      break;
    }
    check(CVodeSetMaxNumSteps(memory, remaining), "CVodeSetMaxNumSteps");
    const int flag = CVode(memory, target, integrator.state(), &t, CV_NORMAL);
    if (system.failure) {
      break;  // the controller threw: rethrown below, after the statistics
    }
    if (flag == CV_TOO_MUCH_WORK) {
      fail("the integrator used up simulation.max_steps (" + std::to_string(settings.max_steps) +
               " steps)",
           stiff_meaning);
      break;
    }
    if (flag < 0) {
      fail("the integrator failed (" + flagName(flag) + ")",
           flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE
               ? "no step meets the tolerances: simulation.rtol and atol tighter than the problem "
                 "allows (raise them), or the arm diverging under its controller (lower the gains)"
               : "");
      break;
    }
    // The row's state, and its torques at the row's time (not those of the last step).
    if (system.guarded([&] { system.makeRow(row_in_segment ? t_row : t, y); }) != 0) {
      break;
    }
    if (diverged(model, system.q, system.v)) {
      fail("the simulation diverged (a link's tip deflection exceeded its length)",
           "gains too high for the links' stiffness, a motion too fast for its modes, a link "
           "turning fast without arm.geometric_stiffening, or an unstable controller");
      break;
    }
    const bool at_restart = std::abs(t - segment_end) <= time_scale;
    const bool restarting = at_restart && next_restart + 1 < restarts.size();
    if (restarting && system.guarded([&] { system.sample(t); }) != 0) {
      break;
    }
    if (parameters > 0) {
      double t_sensitivity = t;
      check(CVodeGetSens(memory, &t_sensitivity, s), "CVodeGetSens");
      if (system.guarded([&] {
            sensitivities->row(row_in_segment ? t_row : t, y, s, restarting, t, row_in_segment);
          }) != 0) {
        break;
      }
    }
    if (row_in_segment) {
      sink.record(t_row, system.q, system.v, system.torques);
      ++row;
      outcome.rows = row;
    }
    if (restarting) {
      ++next_restart;
      // Restart: the command (or the held torque) is discontinuous here, and BDF's history across
      // a discontinuity would cost accuracy and steps.
      integrator.addStatistics(outcome, parameters > 0);
      check(CVodeReInit(memory, t, integrator.state()), "CVodeReInit");
      if (parameters > 0) {
        check(CVodeSensReInit(memory, CV_STAGGERED, s), "CVodeSensReInit");
      }
      check(CVodeSetStopTime(memory, restarts[next_restart]), "CVodeSetStopTime");
    }
  }
  outcome.time_reached = t;
  outcome.complete = row >= rows;
  integrator.addStatistics(outcome, parameters > 0);
  if (system.failure) {
    std::rethrow_exception(system.failure);
  }
  return outcome;
}

}  // namespace

namespace {

void requireStartState(const Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                       const char* entry) {
  if (q0.size() != model.coordinateCount() || v0.size() != model.coordinateCount()) {
    throw std::invalid_argument(std::string(entry) + ": q0 and v0 need " +
                                std::to_string(model.coordinateCount()) + " entries each, got " +
                                std::to_string(q0.size()) + " and " + std::to_string(v0.size()));
  }
}

}  // namespace

SimulationOutcome simulate(const Model& model, Controller& controller, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& v0, const SimulationSettings& settings,
                           SampleSink& sink) {
  requireStartState(model, q0, v0, "simulate");
  ClosedLoop loop(model, controller);
  return integrate(model, loop, q0, v0, settings, sink);
}

SimulationOutcome simulatePrescribed(const Model& model, const Command& motion,
                                     const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                                     const SimulationSettings& settings, SampleSink& sink) {
  requireStartState(model, q0, v0, "simulatePrescribed");
  if (motion.jointCount() != model.linkCount()) {
    throw std::invalid_argument("simulatePrescribed: the motion commands " +
                                std::to_string(motion.jointCount()) + " joints, the model has " +
                                std::to_string(model.linkCount()));
  }
  PrescribedJoints system(model, motion);
  if (system.size() == 0) {
    // Rigid links: nothing to integrate, every row is the motion and its inverse dynamics.
    SimulationOutcome outcome;
    const long rows = outputRowCount(settings);
    for (long row = 0; row < rows; ++row) {
      const double t = std::min(static_cast<double>(row) * settings.output_step, settings.duration);
      system.makeRow(t, nullptr);
      sink.record(t, system.q, system.v, system.torques);
      outcome.time_reached = t;
      outcome.rows = row + 1;
    }
    outcome.complete = true;
    return outcome;
  }
  // The integrated state: the modal coordinates of q0, v0 (their hub angles are the motion's).
  const Eigen::VectorXd y0 = integratedStart(model, true, q0, v0);
  return integrate(model, system, y0.head(system.size()), y0.tail(system.size()), settings, sink);
}

std::array<double, 2> differenceWeights(const std::array<double, 2>& offsets, double step) {
  // The weights that take the first derivative out of g(p + c h) - g(p) = g' c h + g'' (c h)^2 / 2
  // + ..., cancelling the second-order term: w_1 c_1 + w_2 c_2 = 1 / h, w_1 c_1^2 + w_2 c_2^2 = 0.
  const double c1 = offsets[0];
  const double c2 = offsets[1];
  const double w2 = 1.0 / (step * c2 * (1.0 - c2 / c1));
  const double w1 = -w2 * c2 * c2 / (c1 * c1);
  return {w1, w2};
}

SimulationOutcome simulateWithSensitivities(const Model& model, Controller* controller,
                                            const Command* motion, const Eigen::VectorXd& q0,
                                            const Eigen::VectorXd& v0,
                                            const SimulationSettings& settings, SampleSink& sink,
                                            const std::vector<SensitivityParameter>& parameters) {
  requireStartState(model, q0, v0, "simulateWithSensitivities");
  const bool prescribed = controller == nullptr;
  if (prescribed && motion == nullptr) {
    throw std::invalid_argument("simulateWithSensitivities: a controller or a motion is needed");
  }
  for (const SensitivityParameter& parameter : parameters) {
    if (!(parameter.step > 0.0) || !(parameter.scale > 0.0) ||
        parameter.offsets[0] == parameter.offsets[1] || parameter.offsets[0] == 0.0 ||
        parameter.offsets[1] == 0.0) {
      throw std::invalid_argument(
          "simulateWithSensitivities: each parameter needs a positive step and scale and two "
          "distinct non-zero offsets");
    }
    for (const PerturbedArm& arm : parameter.arms) {
      if (arm.model == nullptr || arm.sink == nullptr ||
          (prescribed ? arm.motion == nullptr : arm.controller == nullptr)) {
        throw std::invalid_argument(
            "simulateWithSensitivities: each perturbed arm needs a model, a sink and the law "
            "(or motion) of the nominal arm's kind");
      }
      requireStartState(*arm.model, arm.q0, arm.v0, "simulateWithSensitivities");
    }
  }
  std::unique_ptr<System> system = makeSystem(model, controller, motion);
  if (system->size() == 0) {
    // Rigid links with the joints prescribed: nothing integrates, and each perturbed arm's rows
    // are its own run's (no state to move along a sensitivity).
    for (const SensitivityParameter& parameter : parameters) {
      for (const PerturbedArm& arm : parameter.arms) {
        simulatePrescribed(*arm.model, *arm.motion, arm.q0, arm.v0, settings, *arm.sink);
      }
    }
    return simulatePrescribed(model, *motion, q0, v0, settings, sink);
  }
  SensitivitySet set(parameters, prescribed, 2 * system->size());
  std::vector<double> scales;
  scales.reserve(parameters.size());
  for (const SensitivityParameter& parameter : parameters) {
    scales.push_back(parameter.scale);
  }
  const Eigen::VectorXd y0 = integratedStart(model, prescribed, q0, v0);
  return integrate(model, *system, y0.head(system->size()), y0.tail(system->size()), settings, sink,
                   &set, scales);
}

}  // namespace flexarm
