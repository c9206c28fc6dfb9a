#pragma once
// A scenario: everything one run needs, as read from a YAML file (docs/interface.md).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "flexarm/control/settings.hpp"
#include "flexarm/io/overrides.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/simulate/settings.hpp"
#include "flexarm/trajectory/joint_trajectory.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"
#include "flexarm/trajectory/spec.hpp"

namespace flexarm {

struct InitialConditions {
  Eigen::VectorXd theta;                         // rad, size N
  Eigen::VectorXd dtheta;                        // rad/s, size N
  std::vector<Eigen::VectorXd> deflection;       // modal coordinates d_ij (m), per link
  std::vector<Eigen::VectorXd> deflection_rate;  // m/s, per link
  /// Start at the static equilibrium under gravity and the controller (deflections and, under
  /// PD, the hub angles' sag included) instead of the undeformed arm.
  bool equilibrium = false;
};

/// The `shaper:` block: command shaping of the hub-angle command.
struct ShaperSettings {
  std::string type = "none";  // none, or a type of `flexarm shaper`
  /// The closed-loop modes to shape (1 the lowest); one shaper per mode, convolved.
  std::vector<int> modes = {1};
  std::optional<double> frequency_hz;  // one frequency for every part (mode 1); absent: auto
  /// Or one entry per segment (or one for all), each a frequency per mode in `modes`, Hz.
  std::vector<std::vector<double>> segment_frequencies_hz;
  std::optional<double> damping_ratio;  // absent: auto (each mode's damping ratio)
  ShaperScheme scheme = ShaperScheme::kOverlapped;
  ShaperSpace space = ShaperSpace::kJoint;
  double tolerance = 0.05;  // EI family and si: the vibration tolerance
  double band_low = 0.8;    // si: the band of frequency ratios to cover
  double band_high = 1.2;
  /// auto only: the payload mass (kg) of the model the modes are computed for; absent: the arm's
  /// own payload. A shaper tuned for one payload and run with another shows its robustness.
  std::optional<double> design_payload;
  /// Multiplies the frequency the shaper is designed for (given or auto): 1.1 designs for a
  /// frequency 10 % too high, to study a mistuned shaper.
  double frequency_scale = 1.0;
  [[nodiscard]] bool active() const { return type != "none"; }
  /// Whether the frequencies are given (else they follow the modes along the path).
  [[nodiscard]] bool frequenciesGiven() const {
    return frequency_hz.has_value() || !segment_frequencies_hz.empty();
  }
  /// Whether anything (a frequency or the damping) comes from the closed-loop modes.
  [[nodiscard]] bool automatic() const { return !frequenciesGiven() || !damping_ratio; }
};

/// How the figures of a run are measured (`metrics:`).
struct MetricsSettings {
  /// The band about its final point the tip must stay in to count as settled, m.
  double settling_tolerance = 1e-3;
  /// How far (relative) the shaped mode, or a mode below the controller's bandwidth, may move when
  /// every flexible link is given kConvergenceExtraModes more modes before the run warns that the
  /// scenario's modes do not converge it.
  double convergence_tolerance = 0.01;
};

/// Largest number of output rows a run may ask for (duration / output_step); checked before
/// anything is allocated.
inline constexpr double kMaxOutputRows = 1e8;

/// The speed values `optimize.speed_values` gives all segments together when it is not set: each
/// gets max(4, this / segments).
inline constexpr int kAutomaticSpeedValues = 12;

/// The `optimize:` block: what `flexarm optimize` asks of the shortest motion along the scenario's
/// path (docs/shaping.md, "Optimised timing"). `flexarm run` ignores it.
struct OptimizeSettings {
  double max_residual = 0.0;  ///< m, the tip's largest distance from the end point once at rest
  /// `max_residual: baseline`: the bound is what the scenario's ZVDD-shaped command leaves on the
  /// nominal arm (TimingProblem measures it).
  bool residual_of_baseline = false;
  double frequency_band = 0.1;  ///< the residual bound holds for first modes within ±this share
  int band_points = 5;  ///< arms checked across the band (odd, ≥ 3: the ends, nominal, between)
  Eigen::VectorXd max_torque;               ///< N m, per joint, over the whole run
  std::optional<double> max_error_to_path;  ///< m, the tip's distance from the path while moving
  Eigen::VectorXd max_tip_deflection;       ///< m, per link; empty for none
  /// Control values of each segment's spline timing law; 0: kAutomaticSpeedValues shared among
  /// the segments (at least 4 each).
  int speed_values = 0;
};

struct Scenario {
  std::string source;  // the file it came from, for messages
  ArmParameters arm;
  InitialConditions initial;
  std::optional<ControllerSettings> control;  // absent: the joints carry no torque
  SimulationSettings simulation;
  std::optional<trajectory::TrajectorySpec> trajectory;  // absent: PD holds the initial angles
  ShaperSettings shaper;
  MetricsSettings metrics;
  std::optional<OptimizeSettings> optimize;
  /// The model the loader built to check `arm` (a run reuses it while `arm` is unchanged).
  std::shared_ptr<const Model> checked_model;
  /// The joint reference the loader built to check the trajectory (reach, singularities), kept so
  /// that a run does not build it again; trajectoryReference() returns a copy of it.
  std::shared_ptr<const trajectory::PathInverseKinematics> checked_reference;
  /// The same for a joint-space trajectory (moves and spin-ups).
  std::shared_ptr<const trajectory::JointTrajectory> checked_joint_trajectory;
  /// What the file says that is well-formed but probably not what was meant (angles in radian
  /// keys beyond a turn, an arc of many turns), one sentence each, naming the key path; the run
  /// adds its own and lists them all in summary.json "warnings" (docs/errors.md, "Warnings").
  std::vector<std::string> warnings;
  /// The key paths of inputs no real arm has (a density, modulus, section or stiffness out of the
  /// range of real materials and arms, warned about in `warnings`): the findings of the run that a
  /// gain or the stiffening would otherwise be blamed for name these first.
  std::vector<std::string> implausible_inputs;
};

/// Reads and validates a scenario file. Throws flexarm::InputError with one line
/// "FILE: key.path: expected ..., got ..." for anything malformed.
Scenario loadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

/// The same from YAML text (`source` names it in messages).
Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<ScenarioOverride>& overrides = {});

/// A scenario file's text, parsed once, for many scenarios that differ by their overrides (a
/// sweep's runs): each load clones the parsed YAML rather than parsing the text again, and a run
/// whose trajectory and link lengths are the text's own takes the trajectory's checks (its
/// inverse kinematics, reach and singularities) from the first read. Loading is thread-safe.
class ScenarioText {
 public:
  /// Throws flexarm::InputError for text that is no YAML, or too large.
  ScenarioText(const std::string& text, const std::string& source);
  /// As parseScenario(text, source, overrides).
  [[nodiscard]] Scenario load(const std::vector<ScenarioOverride>& overrides) const;
  /// The number at `key` once `overrides` are applied; empty when the key is not there. Throws
  /// flexarm::InputError naming the key when it holds something other than a number.
  [[nodiscard]] std::optional<double> number(const std::string& key,
                                             const std::vector<ScenarioOverride>& overrides) const;
  /// The scenario as YAML text with `overrides` applied (a runnable scenario; comments are lost).
  [[nodiscard]] std::string text(const std::vector<ScenarioOverride>& overrides) const;
  /// The file (or text) it came from, for messages.
  [[nodiscard]] const std::string& source() const;

 private:
  struct Parsed;
  std::shared_ptr<const Parsed> parsed_;
};

/// The rigid arm's joint reference for the scenario's trajectory (which must be present): checks
/// reach and singularities, throwing flexarm::InputError naming the file, segment, time and point.
trajectory::PathInverseKinematics trajectoryReference(const Scenario& scenario);

/// The joint-space trajectory of the scenario's joint moves (trajectory.segments of type joint or
/// spin_up), from trajectory.start_theta or the inverse kinematics of trajectory.start.
trajectory::JointTrajectory jointTrajectory(const Scenario& scenario);

/// The shaping library's design request for the scenario's shaper at a frequency and damping.
shaping::ShaperSpec shaperSpec(const ShaperSettings& shaper, double frequency_hz,
                               double damping_ratio);

/// Initial generalised coordinates and rates of the scenario for its model.
void initialState(const Scenario& scenario, const Model& model, Eigen::VectorXd& q,
                  Eigen::VectorXd& v);

}  // namespace flexarm
