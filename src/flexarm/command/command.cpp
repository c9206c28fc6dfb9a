#include "flexarm/command/command.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexarm/common/error.hpp"

namespace flexarm {

void ModeSchedule::prepare() {
  // Natural cubic spline: tridiagonal system for the second derivatives (Thomas algorithm).
  const std::size_t n = times.size();
  frequency_curvature_.assign(n, 0.0);
  if (n < 3) {
    return;
  }
  std::vector<double> diagonal(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double left = times[k] - times[k - 1];
    const double right = times[k + 1] - times[k];
    const double lower = left / 6.0;
    diagonal[k] = (left + right) / 3.0 - lower * upper[k - 1] / diagonal[k - 1];
    upper[k] = right / 6.0;
    rhs[k] = (frequency_hz[k + 1] - frequency_hz[k]) / right -
             (frequency_hz[k] - frequency_hz[k - 1]) / left - lower * rhs[k - 1] / diagonal[k - 1];
  }
  for (std::size_t k = n - 2; k >= 1; --k) {
    frequency_curvature_[k] = (rhs[k] - upper[k] * frequency_curvature_[k + 1]) / diagonal[k];
  }
}

double ModeSchedule::frequencyAt(double t) const {
  if (t <= times.front()) {
    return frequency_hz.front();
  }
  if (t >= times.back()) {
    return frequency_hz.back();
  }
  const auto upper = std::upper_bound(times.begin(), times.end(), t);
  const auto k = static_cast<std::size_t>(upper - times.begin());
  const double width = times[k] - times[k - 1];
  const double a = (times[k] - t) / width;
  const double b = 1.0 - a;
  const double curvature_left = frequency_curvature_.empty() ? 0.0 : frequency_curvature_[k - 1];
  const double curvature_right = frequency_curvature_.empty() ? 0.0 : frequency_curvature_[k];
  return a * frequency_hz[k - 1] + b * frequency_hz[k] +
         ((a * a * a - a) * curvature_left + (b * b * b - b) * curvature_right) * width * width /
             6.0;
}

double ModeSchedule::meanDamping() const {
  double sum = 0.0;
  for (double zeta : damping_ratio) {
    sum += zeta;
  }
  return sum / static_cast<double>(damping_ratio.size());
}

ModeSchedule firstModeAlongReference(const Model& model,
                                     const trajectory::PathInverseKinematics& reference,
                                     const JointImpedance& impedance, double step,
                                     const std::string& key) {
  ModeSchedule schedule;
  Workspace workspace(model);
  const double end = reference.trajectory().duration();
  const auto samples = static_cast<long>(std::ceil(end / step - 1e-9));
  const auto joints = static_cast<Eigen::Index>(reference.jointCount());
  Eigen::VectorXd angles(joints), rates(joints), accelerations(joints);
  for (long k = 0; k <= samples; ++k) {
    const double t = std::min(end, static_cast<double>(k) * step);
    reference.evaluate(t, angles, rates, accelerations);
    const ModalAnalysis analysis = closedLoopModes(model, workspace, angles, impedance);
    if (analysis.modes.empty()) {
      throw InputError(key + ": auto found no oscillatory closed-loop mode at t = " +
                       std::to_string(t) + " s; give the shaper a frequency and damping");
    }
    schedule.times.push_back(t);
    schedule.frequency_hz.push_back(analysis.modes.front().frequency_hz);
    schedule.damping_ratio.push_back(analysis.modes.front().damping_ratio);
  }
  schedule.prepare();
  return schedule;
}

TrajectoryCommand::TrajectoryCommand(trajectory::PathInverseKinematics reference)
    : reference_(std::move(reference)) {
  const auto joints = static_cast<Eigen::Index>(reference_.jointCount());
  angles_ = Eigen::VectorXd::Zero(joints);
  rates_ = angles_;
  accelerations_ = angles_;
  base_ = angles_;
  piece_start_ = angles_;
  cached_angles_ = angles_;
  cached_rates_ = angles_;
  cached_accelerations_ = angles_;
  sum_angles_ = angles_;
  sum_rates_ = angles_;
  sum_accelerations_ = angles_;
}

TrajectoryCommand::TrajectoryCommand(trajectory::PathInverseKinematics reference,
                                     shaping::ImpulseSequence sequence)
    : TrajectoryCommand(std::move(reference)) {
  fixed_ = std::move(sequence);
}

TrajectoryCommand::TrajectoryCommand(trajectory::PathInverseKinematics reference,
                                     const shaping::ShaperSpec& spec, ModeSchedule schedule)
    : TrajectoryCommand(std::move(reference)) {
  schedule_ = std::move(schedule);
  // Pieces are the trajectory's segments: each is rest to rest, so a piece's rate is zero where
  // it meets the next one and differently shaped pieces still join without a jump in the rate.
  const std::vector<double>& breakpoints = reference_.trajectory().segmentTimes();
  for (std::size_t k = 0; k + 1 < breakpoints.size(); ++k) {
    Piece piece;
    piece.begin = breakpoints[k];
    piece.end = breakpoints[k + 1];
    // The mean frequency over the piece, by the trapezoidal rule on a fine grid of the spline.
    const int samples = 64;
    double sum = 0.0;
    for (int n = 0; n <= samples; ++n) {
      const double weight = (n == 0 || n == samples) ? 0.5 : 1.0;
      sum += weight * schedule_->frequencyAt(piece.begin + (piece.end - piece.begin) * n / samples);
    }
    shaping::ShaperSpec design = spec;
    design.frequency_hz = sum / samples;
    piece.sequence = shaping::designShaper(design);
    pieces_.push_back(std::move(piece));
  }
}

void TrajectoryCommand::addPiece(const Piece& piece, double s, double weight) const {
  // D(s) = theta_ref(clamp(s, begin, end)) - theta_ref(begin); its rates vanish outside. The
  // angle is added relative to D at the current time (piece_start_), so that copies which have
  // all arrived cancel exactly.
  const double clamped = std::clamp(s, piece.begin, piece.end);
  reference_.evaluate(clamped, angles_, rates_, accelerations_);
  sum_angles_.noalias() += weight * (angles_ - piece_start_);
  if (s > piece.begin && s < piece.end) {
    sum_rates_.noalias() += weight * rates_;
    sum_accelerations_.noalias() += weight * accelerations_;
  }
}

void TrajectoryCommand::evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles,
                                 Eigen::Ref<Eigen::VectorXd> rates,
                                 Eigen::Ref<Eigen::VectorXd> accelerations) const {
  if (t != cached_time_) {
    compute(t, cached_angles_, cached_rates_, cached_accelerations_);
    cached_time_ = t;
  }
  angles = cached_angles_;
  rates = cached_rates_;
  accelerations = cached_accelerations_;
}

void TrajectoryCommand::compute(double t, Eigen::Ref<Eigen::VectorXd> angles,
                                Eigen::Ref<Eigen::VectorXd> rates,
                                Eigen::Ref<Eigen::VectorXd> accelerations) const {
  reference_.evaluate(t, angles, rates, accelerations);
  if (fixed_) {
    base_ = angles;
    rates.setZero();
    accelerations.setZero();
    for (std::size_t i = 0; i < fixed_->amplitudes.size(); ++i) {
      const double amplitude = fixed_->amplitudes[i];
      reference_.evaluate(t - fixed_->times[i], angles_, rates_, accelerations_);
      angles.noalias() += amplitude * (angles_ - base_);
      rates.noalias() += amplitude * rates_;
      accelerations.noalias() += amplitude * accelerations_;
    }
    return;
  }
  if (pieces_.empty()) {
    return;
  }
  // theta_cmd(t) = theta_ref(t) + sum_j sum_i A_ji (D_j(t - t_ji) - D_j(t)): relative to the
  // unshaped command, so that at rest it is that command to the last bit.
  sum_angles_.setZero();
  sum_rates_.setZero();
  sum_accelerations_.setZero();
  for (const Piece& piece : pieces_) {
    // D_j(t) itself: its angle is the anchor of the copies, its rates are subtracted.
    reference_.evaluate(std::clamp(t, piece.begin, piece.end), piece_start_, rates_,
                        accelerations_);
    if (t > piece.begin && t < piece.end) {
      sum_rates_ -= rates_;
      sum_accelerations_ -= accelerations_;
    }
    for (std::size_t i = 0; i < piece.sequence.amplitudes.size(); ++i) {
      addPiece(piece, t - piece.sequence.times[i], piece.sequence.amplitudes[i]);
    }
  }
  angles += sum_angles_;
  rates += sum_rates_;
  accelerations += sum_accelerations_;
}

std::vector<double> TrajectoryCommand::discontinuities() const {
  std::vector<double> times;
  const std::vector<double>& breakpoints = reference_.trajectory().breakpoints();
  if (fixed_) {
    for (double breakpoint : breakpoints) {
      for (double delay : fixed_->times) {
        times.push_back(breakpoint + delay);
      }
    }
  } else if (!pieces_.empty()) {
    for (const Piece& piece : pieces_) {
      for (double delay : piece.sequence.times) {
        times.push_back(piece.begin + delay);
        times.push_back(piece.end + delay);
      }
    }
  } else {
    times = breakpoints;
  }
  std::sort(times.begin(), times.end());
  return times;
}

double TrajectoryCommand::settleTime() const {
  const double end = reference_.trajectory().duration();
  if (fixed_) {
    return end + fixed_->length();
  }
  double settled = end;
  for (const Piece& piece : pieces_) {
    settled = std::max(settled, piece.end + piece.sequence.length());
  }
  return settled;
}

shaping::ImpulseSequence TrajectoryCommand::sequenceAtStart() const {
  if (fixed_) {
    return *fixed_;
  }
  if (!pieces_.empty()) {
    return pieces_.front().sequence;
  }
  return {};
}

}  // namespace flexarm
