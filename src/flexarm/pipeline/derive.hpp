#pragma once
// The stage after the integrator: for each row the simulator produces, what is derived from the
// state (tip deflections, the tip, the command and the desired tip) and the figures of merit
// (peaks, tracking errors, residual vibration), in one pass, as the rows arrive. It keeps the rows
// for a Result (flexarm run, Python) or only the figures (a sweep's runs).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/control/command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/outputs/outputs.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/pipeline/tracking_metrics.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/kinematics.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm {

/// What the derivation needs to know of a run besides its rows.
struct RunDescription {
  std::string source;  // where the run came from, for messages
  const Model* model = nullptr;
  SimulationSettings settings;
  /// With a trajectory: the command the joints followed (theta_ref columns), its unshaped form,
  /// and the controller that sampled it (whose last sample the rows reuse; null when the joints
  /// were prescribed).
  const Command* command = nullptr;
  const Command* unshaped = nullptr;
  Controller* controller = nullptr;
  /// The tip path it follows, if any: x_ref, y_ref, and the distance to the path. Without one
  /// (joint moves) the desired tip is the rigid arm's tip at the unshaped command's angles.
  const trajectory::Trajectory* path = nullptr;
  double settle_time = 0.0;  // when the command comes to rest (the residual is measured after)
  ShaperFigures shaper;
  std::vector<std::string> segment_types;  // per segment of the path
  /// The scenario's and the plan's warnings; the recorder adds the run's own after them.
  std::vector<std::string> warnings;
  /// With a command: the largest turning rate it asks of each link's base frame (the sum of the
  /// commanded hub rates up to it), rad/s; empty without one.
  Eigen::VectorXd commanded_link_rates;
  /// The band about its final point the tip must stay in to count as settled, m
  /// (`metrics.settling_tolerance`).
  double settling_tolerance = 1e-3;
  /// Each joint's torque limit (N m; empty for none): a run pinned at it is outside the model.
  Eigen::VectorXd torque_limit;
  /// The scenario's inputs no real arm has (Scenario::implausible_inputs), named by the findings.
  std::vector<std::string> implausible_inputs;
};

/// The fraction of a link's first (cantilever) frequency above which a run without geometric
/// stiffening is warned about.
inline constexpr double kStiffeningWarningFraction = 0.3;

/// The model's range (docs/model.md, "Validity"). The links are linear Euler-Bernoulli beams whose
/// deflections add to the rigid motion: a tip deflection within this fraction of the length (and,
/// for a tip-loaded cantilever, the slope 1.5 times it) keeps the elastica's nonlinear terms
/// (shortening, large slopes) under about 1 % of the result. Geometric stiffening extends the
/// range of rotation rates, not of deflections.
inline constexpr double kMaxDeflectionFraction = 0.1;
inline constexpr double kMaxTipSlope = 0.15;  // rad
/// A run with a joint at its torque limit on more than this share of its rows is not following its
/// command: the result reflects the limit, not the arm.
inline constexpr double kMaxPinnedShare = 0.5;

/// The warnings of a run whose links turned at up to `max_abs_link_rate` (per link, rad/s): one per
/// flexible link turning faster than kStiffeningWarningFraction of its first frequency, when the
/// model leaves geometric stiffening out; `cause` (likelierCause) ends each.
std::vector<std::string> stiffeningWarnings(const Model& model,
                                            const Eigen::VectorXd& max_abs_link_rate,
                                            const std::string& cause = {});

/// The sink the simulator writes into. Each row is completed (outputs/outputs.hpp's declared
/// outputs) and its figures gathered as it is recorded; finish() makes the Result. The model,
/// command and path the description points to must outlive the recorder.
class RunRecorder final : public SampleSink {
 public:
  RunRecorder(const RunDescription& run, RowStorage storage);
  ~RunRecorder() override;
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;
  void record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const Eigen::VectorXd& torques) override;
  /// The Result, with the simulation's outcome; the recorder is spent.
  Result finish(const SimulationOutcome& outcome);
  /// The rows recorded so far, and the time of the last (0 before any).
  [[nodiscard]] long rowsRecorded() const { return rows_; }
  [[nodiscard]] double lastTime() const { return last_time_; }

 private:
  void storeRow();
  void findSettlingTime(Summary& summary) const;
  /// The findings of a run that left the model's range (kMaxDeflectionFraction, kMaxTipSlope,
  /// kMaxPinnedShare), one sentence each.
  [[nodiscard]] std::vector<std::string> validityWarnings(const Summary& summary) const;
  RunDescription run_;
  const bool keep_rows_;
  RowContext context_;
  RowLayout layout_;
  Eigen::VectorXd angles_, rates_, accelerations_;
  Eigen::Vector2d desired_ = Eigen::Vector2d::Zero();
  std::optional<trajectory::RigidArm> rigid_arm_;  // the rigid tip of a command
  std::optional<TrackingMetrics> metrics_;
  std::vector<Eigen::Vector2d> tips_;  // every row's tip, for the settling time
  Eigen::VectorXd max_abs_tip_slope_;  // per link, rad: phi'(L)^T d
  long pinned_rows_ = 0;               // rows with a joint at its torque limit
  double first_time_ = 0.0;
  long rows_ = 0;
  double last_time_ = 0.0;
  Result result_;
};

}  // namespace flexarm
