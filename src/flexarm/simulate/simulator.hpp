#pragma once
// Time integration of the closed loop with SUNDIALS CVODE: variable-order BDF with Newton
// iterations (the arm under PD control is stiff: with little hub inertia its fastest closed-loop
// eigenvalue is near -1e5 1/s), results on the output grid from CVODE's own interpolation, and a
// restart at every discontinuity of the command and every sample of a zero-order-hold controller.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/simulate/settings.hpp"

namespace flexarm {

/// What the simulator hands to its consumer at each output time.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  /// One row: time, state, and the joint torques in effect.
  virtual void record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      const Eigen::VectorXd& torques) = 0;
};

struct SimulationOutcome {
  bool complete = false;
  double time_reached = 0.0;
  std::string message;  // why the run stopped early; empty when complete
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  /// Right-hand sides of the sensitivity equations, one per parameter and call (zero without).
  long sensitivity_evaluations = 0;
  long rows = 0;
};

/// Number of output rows for the settings (t = 0 included).
long outputRowCount(const SimulationSettings& settings);

/// Integrates from (q0, v0) at t = 0 to settings.duration, calling sink.record at t = 0 and at each
/// output step. A failure of the integration itself (divergence, an integrator error, the step
/// budget spent) is not thrown: the outcome says where it stopped and why, and the rows up to then
/// have been recorded. An exception thrown by the controller (a user's law) ends the integration
/// and is rethrown here, again with the rows up to then recorded.
SimulationOutcome simulate(const Model& model, Controller& controller, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& v0, const SimulationSettings& settings,
                           SampleSink& sink);

/// Prescribed motion: the joints follow `motion` exactly (its angles, rates and accelerations);
/// the modal coordinates integrate from those of (q0, v0) under the inertial loads the motion
/// imposes. The rows' torques are those that drive the joints so (the hub-angle rows of the
/// inverse dynamics of the resulting motion). The same outcome and failure rules as simulate().
SimulationOutcome simulatePrescribed(const Model& model, const Command& motion,
                                     const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                                     const SimulationSettings& settings, SampleSink& sink);

/// The arm at one perturbed value of a parameter, for forward sensitivities: its model, its law
/// (or, with the joints prescribed, its motion), its start and the sink of its rows. Everything it
/// points to outlives the simulation.
struct PerturbedArm {
  const Model* model = nullptr;
  Controller* controller = nullptr;  // null: the joints follow `motion`
  const Command* motion = nullptr;
  Eigen::VectorXd q0, v0;
  SampleSink* sink = nullptr;
};

/// One parameter p of a forward sensitivity: the arm built at p + offsets[k] * step (k = 0, 1).
/// Central differences take offsets {1, -1}; a parameter at a bound (a zero mass, say) the one-
/// sided {1, 2}, both exact to second order in the step.
struct SensitivityParameter {
  std::array<PerturbedArm, 2> arms;
  std::array<double, 2> offsets{1.0, -1.0};
  double step = 0.0;  // in the parameter's unit
  /// |p| or a typical magnitude of it: the sensitivity's absolute error weight is atol / scale, so
  /// that the error test asks of s = dy/dp what it asks of y for a relative change of p.
  double scale = 1.0;
};

/// The weights (w_1, w_2) of the second-order difference d/dp g ~ w_1 (g(p + c_1 h) - g(p)) +
/// w_2 (g(p + c_2 h) - g(p)) for offsets c and step h.
std::array<double, 2> differenceWeights(const std::array<double, 2>& offsets, double step);

/// Integrates the nominal arm (as simulate(), or as simulatePrescribed() when `controller` is null
/// and `motion` given) together with its forward sensitivities s_p = dy/dp (CVODES, staggered
/// corrector, the sensitivities in the error test). The sensitivity equations
///   s_p' = (df/dy) s_p + df/dp = sum_k w_k (f_k(t, y + c_k h s_p) - f(t, y))  + O(h^2)
/// are directional differences of the perturbed arms' right-hand sides (docs/model.md,
/// "Sensitivities"). Each perturbed arm's sink receives, at every row, the state y + c_k h s_p and
/// its torques, so that any quantity derived from a row differentiates by the same weights. The
/// nominal rows go to `sink` (equal to simulate()'s to the tolerances: the sensitivities' share of
/// the error test changes the steps).
SimulationOutcome simulateWithSensitivities(const Model& model, Controller* controller,
                                            const Command* motion, const Eigen::VectorXd& q0,
                                            const Eigen::VectorXd& v0,
                                            const SimulationSettings& settings, SampleSink& sink,
                                            const std::vector<SensitivityParameter>& parameters);

}  // namespace flexarm
