#pragma once
// The hub-angle command the controller follows for a tip trajectory: the rigid arm's inverse
// kinematics of the path (trajectory::PathInverseKinematics), optionally shaped (paper section 2.2.1).
//
// Shaping convolves the whole hub-angle command with the impulse sequence,
//   theta_cmd(t) = theta_ref(t) + sum_i A_i (theta_ref(t - t_i) - theta_ref(t)),
// written relative to theta_ref(t) so that, with sum A_i = 1, the command at rest equals the
// unshaped one to the last bit. With a frequency that follows the configuration (`auto`), the
// command is split at its breakpoints (segment ends, bang-bang switches) into pieces,
//   theta_ref(t) = theta_ref(0) + sum_j D_j(t),  D_j(t) = theta_ref(clamp(t, b_j, b_j+1)) -
//   theta_ref(b_j),
// and each piece is convolved with the shaper designed for the mean first closed-loop frequency
// of the arm while that piece is commanded. Shaping is linear, so the pieces' shaped copies add
// up; no copy is stretched in time, and each piece still comes to rest exactly.

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "flexarm/control/joint_command.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/shaping/impulse_sequence.hpp"
#include "flexarm/shaping/shaped_command.hpp"
#include "flexarm/shaping/shapers.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"

namespace flexarm {

/// The first oscillatory closed-loop mode of an arm along a joint reference, tabulated in time.
/// The frequency is interpolated by a natural cubic spline (held beyond the ends), so that the
/// shaper's delays, and with them the shaped command's rates, change smoothly.
struct ModeSchedule {
  std::vector<double> times;         // s, ascending
  std::vector<double> frequency_hz;  // Hz
  std::vector<double> damping_ratio;
  /// Computes the spline's second derivatives; call once the samples are in.
  void prepare();
  [[nodiscard]] double frequencyAt(double t) const;
  [[nodiscard]] double meanDamping() const;

 private:
  std::vector<double> frequency_curvature_;  // the spline's second derivatives at the samples
};

/// Samples the reference every `step` seconds (and at its end), linearising `model` at rest in
/// each configuration with the PD gains as joint impedance. Throws flexarm::InputError (with
/// `key` as prefix) if a configuration has no oscillatory mode.
ModeSchedule firstModeAlongReference(const Model& model,
                                     const trajectory::PathInverseKinematics& reference,
                                     const JointImpedance& impedance, double step,
                                     const std::string& key);

class TrajectoryCommand final : public JointCommand {
 public:
  /// The unshaped command: theta_ref(t) itself.
  explicit TrajectoryCommand(trajectory::PathInverseKinematics reference);
  /// Shaped with one fixed impulse sequence.
  TrajectoryCommand(trajectory::PathInverseKinematics reference, shaping::ImpulseSequence sequence);
  /// Shaped piece by piece between the trajectory's breakpoints, each piece with the shaper for
  /// the schedule's mean frequency over it; `spec` gives the type, tolerance, band and damping
  /// ratio (its frequency is ignored).
  TrajectoryCommand(trajectory::PathInverseKinematics reference, const shaping::ShaperSpec& spec,
                    ModeSchedule schedule);

  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override;
  /// evaluate() without the cache of the last time.
  void compute(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
               Eigen::Ref<Eigen::VectorXd> accelerations) const;
  [[nodiscard]] std::vector<double> discontinuities() const override;

  [[nodiscard]] const trajectory::PathInverseKinematics& unshaped() const { return reference_; }
  /// When the command comes to rest: the trajectory's end plus the longest shaper length.
  [[nodiscard]] double settleTime() const;
  /// The sequence that shapes the start of the command (empty when unshaped).
  [[nodiscard]] shaping::ImpulseSequence sequenceAtStart() const;
  [[nodiscard]] const std::optional<ModeSchedule>& schedule() const { return schedule_; }

 private:
  // One piece of the command between two breakpoints and the sequence that shapes it.
  struct Piece {
    double begin = 0.0;
    double end = 0.0;
    shaping::ImpulseSequence sequence;
  };
  // Adds piece D's value, rate and acceleration at time s to the buffers (D rests outside it).
  void addPiece(const Piece& piece, double s, double weight) const;
  trajectory::PathInverseKinematics reference_;
  std::optional<shaping::ImpulseSequence> fixed_;
  std::optional<ModeSchedule> schedule_;
  std::vector<Piece> pieces_;  // auto: the command's pieces, each with its own sequence
  // Scratch, sized once.
  // The last evaluation: the integrator and the recorder ask for the same time repeatedly.
  mutable double cached_time_ = std::numeric_limits<double>::quiet_NaN();
  mutable Eigen::VectorXd cached_angles_, cached_rates_, cached_accelerations_;
  mutable Eigen::VectorXd angles_, rates_, accelerations_, base_, piece_start_;
  mutable Eigen::VectorXd sum_angles_, sum_rates_, sum_accelerations_;
};

}  // namespace flexarm
