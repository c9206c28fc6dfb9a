#pragma once
// A command convolved with input shapers (paper section 2.2.1), part by part.
//
// The command theta_ref(t) is split at part boundaries b_0 = 0 < b_1 < ... < b_P (its segments,
// each rest to rest) into pieces
//   theta_ref(t) = theta_ref(0) + sum_j D_j(t),  D_j(t) = theta_ref(clamp(t, b_j, b_j+1)) -
//   theta_ref(b_j),
// and each piece is convolved with its own impulse sequence (A_ji, t_ji), delayed by its shift
// s_j:
//   theta_cmd(t) = theta_ref(t) + sum_j sum_i A_ji (D_j(t - s_j - t_ji) - D_j(t)),
// written relative to theta_ref(t) so that, with sum_i A_ji = 1, the command at rest equals the
// unshaped one to the last bit. Shaping is linear, so the shaped pieces add up; the pieces are
// rest to rest, so differently shaped pieces join with no jump in the commanded rate.
//  - One piece over the whole command: the command convolved with one shaper.
//  - A piece per segment, no shifts ("overlapped"): each segment shaped for its own mode; the
//    pieces overlap in time and the delay is added once.
//  - A piece per segment, each shifted by the lengths of the shapers before it ("sequential", the
//    paper's procedure): the next part starts when the shaped previous one has ended, so the
//    delays add up.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "flexarm/command/commands.hpp"
#include "flexarm/control/command.hpp"
#include "flexarm/shaping/shaper.hpp"

namespace flexarm {

/// One piece of a command, [begin, end] of the unshaped command, and its shaper.
struct ShapingPiece {
  double begin = 0.0;
  double end = 0.0;
  shaping::Shaper sequence;
  double shift = 0.0;  // s: the shaped piece starts this much later than the unshaped one
};

class ShapedCommand final : public Command {
 public:
  /// `base` shaped piece by piece (the pieces ascending, adjacent, covering the base's motion).
  ShapedCommand(std::shared_ptr<const Command> base, std::vector<ShapingPiece> pieces);
  [[nodiscard]] int jointCount() const override { return base_->jointCount(); }

  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override;
  /// The base's discontinuities in each piece, delayed by the piece's shift and each impulse.
  [[nodiscard]] std::vector<double> discontinuities() const override;
  /// When the last delayed copy of every piece has arrived.
  [[nodiscard]] double restTime() const override;
  /// The pieces' shaped spans: begin + shift and end + shift + length, ascending.
  [[nodiscard]] std::vector<double> partTimes() const override;
  [[nodiscard]] const trajectory::Trajectory* tipPath() const override { return base_->tipPath(); }

  [[nodiscard]] const Command& unshaped() const { return *base_; }
  [[nodiscard]] const std::vector<ShapingPiece>& pieces() const { return pieces_; }

 private:
  std::shared_ptr<const Command> base_;
  std::vector<ShapingPiece> pieces_;
};

/// A shaped command with one sequence for the whole of `base`.
std::unique_ptr<ShapedCommand> shapeWhole(std::shared_ptr<const Command> base,
                                          const shaping::Shaper& sequence);

/// A shaped command with one sequence per part of `base` (its partTimes()), overlapped or
/// sequential. `sequences` has one per part.
std::unique_ptr<ShapedCommand> shapeParts(std::shared_ptr<const Command> base,
                                          const std::vector<shaping::Shaper>& sequences,
                                          ShaperScheme scheme);

/// Path-space shaping: the tip path's command with each segment's timing law s_k(t) convolved with
/// its sequence (one per segment), the segments in turn (trajectory::Trajectory::withShapedTiming),
/// and its rigid inverse kinematics as the hub-angle command. The command's tip stays on the
/// geometric path; the joints see the shaper through the nonlinear map from s to θ.
std::unique_ptr<PathCommand> shapePathTiming(const PathCommand& base,
                                             const std::vector<shaping::Shaper>& sequences);

}  // namespace flexarm
