#pragma once
// Time integration of the closed loop with SUNDIALS CVODE: variable-order BDF with Newton
// iterations (the arm under PD control is stiff: with little hub inertia its fastest closed-loop
// eigenvalue is near -1e5 1/s), results on the output grid from CVODE's own interpolation, and a
// restart at every discontinuity of the command and every sample of a zero-order-hold controller.

#include <Eigen/Core>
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

}  // namespace flexarm
