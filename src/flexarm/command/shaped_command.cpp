#include "flexarm/command/shaped_command.hpp"

#include <algorithm>

#include "flexarm/common/error.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {
namespace {

// Scratch of one evaluation, on the stack: fixed capacity, no allocation.
using JointScratch = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLinks, 1>;

}  // namespace

ShapedCommand::ShapedCommand(std::shared_ptr<const Command> base, std::vector<ShapingPiece> pieces)
    : base_(std::move(base)), pieces_(std::move(pieces)) {
  if (pieces_.empty()) {
    throw InputError("shaper: expected at least one piece of the command to shape");
  }
  for (const ShapingPiece& piece : pieces_) {
    shaping::validate(piece.sequence);
  }
}

void ShapedCommand::evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles,
                             Eigen::Ref<Eigen::VectorXd> rates,
                             Eigen::Ref<Eigen::VectorXd> accelerations) const {
  const auto joints = static_cast<Eigen::Index>(angles.size());
  JointScratch copy_angles(joints), copy_rates(joints), copy_accelerations(joints);
  JointScratch piece_now(joints), sum_angles(joints), sum_rates(joints), sum_accelerations(joints);
  sum_angles.setZero();
  sum_rates.setZero();
  sum_accelerations.setZero();
  base_->evaluate(t, angles, rates, accelerations);
  for (const ShapingPiece& piece : pieces_) {
    // D_j(t) itself: its angle is the anchor of the copies, its rates are subtracted.
    base_->evaluate(std::clamp(t, piece.begin, piece.end), piece_now, copy_rates,
                    copy_accelerations);
    if (t > piece.begin && t < piece.end) {
      sum_rates -= copy_rates;
      sum_accelerations -= copy_accelerations;
    }
    // Each delayed copy: D_j(s) = theta_ref(clamp(s, b_j, e_j)) - theta_ref(b_j), relative to
    // D_j(t) so that copies which have all arrived cancel exactly; its rates vanish outside.
    for (std::size_t i = 0; i < piece.sequence.amplitudes.size(); ++i) {
      const double s = t - piece.shift - piece.sequence.times[i];
      const double weight = piece.sequence.amplitudes[i];
      base_->evaluate(std::clamp(s, piece.begin, piece.end), copy_angles, copy_rates,
                      copy_accelerations);
      sum_angles.noalias() += weight * (copy_angles - piece_now);
      if (s > piece.begin && s < piece.end) {
        sum_rates.noalias() += weight * copy_rates;
        sum_accelerations.noalias() += weight * copy_accelerations;
      }
    }
  }
  angles += sum_angles;
  rates += sum_rates;
  accelerations += sum_accelerations;
}

std::vector<double> ShapedCommand::discontinuities() const {
  std::vector<double> times;
  const std::vector<double> base = base_->discontinuities();
  for (const ShapingPiece& piece : pieces_) {
    for (const double delay : piece.sequence.times) {
      times.push_back(piece.begin + piece.shift + delay);
      times.push_back(piece.end + piece.shift + delay);
      for (const double t : base) {
        if (t > piece.begin && t < piece.end) {
          times.push_back(t + piece.shift + delay);
        }
      }
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

double ShapedCommand::restTime() const {
  double rest = base_->restTime();
  for (const ShapingPiece& piece : pieces_) {
    rest = std::max(rest, piece.end + piece.shift + piece.sequence.length());
  }
  return rest;
}

std::vector<double> ShapedCommand::partTimes() const {
  std::vector<double> times = {0.0};
  for (const ShapingPiece& piece : pieces_) {
    times.push_back(piece.end + piece.shift + piece.sequence.length());
  }
  std::sort(times.begin(), times.end());
  return times;
}

std::unique_ptr<ShapedCommand> shapeWhole(std::shared_ptr<const Command> base,
                                          const shaping::Shaper& sequence) {
  const double end = base->restTime();
  return std::make_unique<ShapedCommand>(std::move(base),
                                         std::vector<ShapingPiece>{{0.0, end, sequence, 0.0}});
}

std::unique_ptr<ShapedCommand> shapeParts(std::shared_ptr<const Command> base,
                                          const std::vector<shaping::Shaper>& sequences,
                                          ShaperScheme scheme) {
  const std::vector<double> parts = base->partTimes();
  if (sequences.size() + 1 != parts.size()) {
    throw InputError("shaper: expected one shaper per part of the command (" +
                     std::to_string(parts.size() - 1) + "), got " +
                     std::to_string(sequences.size()));
  }
  std::vector<ShapingPiece> pieces;
  double shift = 0.0;
  for (std::size_t k = 0; k < sequences.size(); ++k) {
    pieces.push_back({parts[k], parts[k + 1], sequences[k], shift});
    if (scheme == ShaperScheme::kSequential) {
      // The next part starts when this one, shaped, has ended.
      shift += sequences[k].length();
    }
  }
  return std::make_unique<ShapedCommand>(std::move(base), std::move(pieces));
}

std::unique_ptr<PathCommand> shapePathTiming(const PathCommand& base,
                                             const std::vector<shaping::Shaper>& sequences) {
  const trajectory::PathInverseKinematics& unshaped = base.inverseKinematics();
  std::vector<trajectory::TimingShaper> shapers;
  shapers.reserve(sequences.size());
  for (const shaping::Shaper& sequence : sequences) {
    shapers.push_back({sequence.times, sequence.amplitudes});
  }
  // The same arm and the same branch: a redundant arm's inverse kinematics continues from the
  // unshaped command's start, which the shaped one shares.
  trajectory::ReachCheckOptions options;
  options.initial_seed = unshaped.initialConfiguration();
  return std::make_unique<PathCommand>(trajectory::PathInverseKinematics(
      unshaped.trajectory().withShapedTiming(shapers), unshaped.arm(), options));
}

}  // namespace flexarm
