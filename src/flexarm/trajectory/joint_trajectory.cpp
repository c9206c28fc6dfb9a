#include "flexarm/trajectory/joint_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/message.hpp"

namespace flexarm::trajectory {
namespace {

using detail::formatNumber;

bool allFinite(const Eigen::VectorXd& v) {
  return v.allFinite();
}

}  // namespace

JointTrajectory::JointTrajectory(Eigen::VectorXd start, const std::vector<SegmentSpec>& segments,
                                 const std::string& key_path)
    : start_(std::move(start)) {
  const Eigen::Index joints = start_.size();
  if (joints == 0 || !allFinite(start_)) {
    throw InputError(key_path + ".start_theta: expected finite hub angles, one per joint");
  }
  if (segments.empty()) {
    throw InputError(key_path + ".segments: expected one or more segments");
  }
  segment_times_.push_back(0.0);
  Eigen::VectorXd angles = start_;
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(joints);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const SegmentSpec& spec = segments[k];
    const std::string key = key_path + ".segments[" + std::to_string(k) + "]";
    if (!isJointSegment(spec.type)) {
      throw InputError(key +
                       ".type: expected joint or spin_up, as the trajectory's first segment "
                       "(joint moves and tip paths are not mixed in one trajectory)");
    }
    if (!(std::isfinite(spec.duration) && spec.duration > 0.0)) {
      throw InputError(key + ".duration: expected a positive duration in s, got " +
                       formatNumber(spec.duration));
    }
    Segment segment;
    segment.type = spec.type;
    segment.begin = segment_times_.back();
    segment.duration = spec.duration;
    segment.from = angles;
    segment.start_rate = rates;
    if (spec.type == SegmentType::kJoint) {
      if (spec.joint_target.size() != joints || !allFinite(spec.joint_target)) {
        throw InputError(key + ".to: expected " + std::to_string(joints) +
                         " finite hub angles (one per joint)");
      }
      if (!rates.isZero(0.0)) {
        throw InputError(key +
                         ": a joint move starts at rest, but the spin-up before it ends "
                         "turning");
      }
      segment.change = spec.joint_target - angles;
      segment.end_rate = Eigen::VectorXd::Zero(joints);
      // The timing law of a unit length: the fraction of the move done, and its rates.
      segment.timing = segmentTiming(spec, 1.0, key);
      for (const double local : segment.timing.accelerationDiscontinuities()) {
        breakpoints_.push_back(segment.begin + local);
      }
      angles = spec.joint_target;
    } else {
      if (spec.joint_rate.size() != joints || !allFinite(spec.joint_rate)) {
        throw InputError(key + ".rate: expected " + std::to_string(joints) +
                         " finite hub rates in rad/s (one per joint)");
      }
      segment.change = Eigen::VectorXd::Zero(joints);
      segment.end_rate = spec.joint_rate;
      // theta(T) = theta_0 + omega_0 T + (omega_1 - omega_0) T / 2.
      angles += spec.duration * (rates + 0.5 * (spec.joint_rate - rates));
      rates = spec.joint_rate;
      breakpoints_.push_back(segment.begin);
      breakpoints_.push_back(segment.begin + spec.duration);
    }
    segment_times_.push_back(segment.begin + spec.duration);
    segments_.push_back(std::move(segment));
  }
  std::sort(breakpoints_.begin(), breakpoints_.end());
  breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
}

void JointTrajectory::evaluateSegment(const Segment& segment, double tau,
                                      Eigen::Ref<Eigen::VectorXd> theta,
                                      Eigen::Ref<Eigen::VectorXd> rate,
                                      Eigen::Ref<Eigen::VectorXd> acceleration) const {
  if (segment.type == SegmentType::kJoint) {
    const ArcLengthSample s = segment.timing.at(tau);
    theta = segment.from + s.distance * segment.change;
    rate = s.speed * segment.change;
    acceleration = s.acceleration * segment.change;
    return;
  }
  // The spin-up of Kane, Ryan and Banerjee (1987), from rate w0 to w1 over T:
  //   theta'' = (w1 - w0)/T (1 - cos(2 pi tau / T)),
  //   theta'  = w0 + (w1 - w0)/T (tau - T/(2 pi) sin(2 pi tau / T)),
  //   theta   = theta_0 + w0 tau + (w1 - w0)/T (tau^2/2 + (T/(2 pi))^2 (cos(2 pi tau / T) - 1));
  // after T, steady turning at w1.
  const double period = segment.duration;
  const double local = std::min(tau, period);
  const double phase = 2.0 * std::numbers::pi * local / period;
  const double radius = period / (2.0 * std::numbers::pi);
  const double angle_shape = 0.5 * local * local + radius * radius * (std::cos(phase) - 1.0);
  const double rate_shape = local - radius * std::sin(phase);
  const double after = std::max(0.0, tau - period);
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    const double change = (segment.end_rate(i) - segment.start_rate(i)) / period;
    theta(i) = segment.from(i) + segment.start_rate(i) * local + change * angle_shape +
               segment.end_rate(i) * after;
    rate(i) = segment.start_rate(i) + change * rate_shape;
    acceleration(i) = tau > period ? 0.0 : change * (1.0 - std::cos(phase));
  }
}

void JointTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> theta,
                               Eigen::Ref<Eigen::VectorXd> rate,
                               Eigen::Ref<Eigen::VectorXd> acceleration) const {
  if (!(t > 0.0)) {
    theta = start_;
    rate.setZero();
    acceleration.setZero();
    return;
  }
  // The segment active at t (the last one from the end on); segment k covers [begin, end).
  std::size_t k = 0;
  while (k + 1 < segments_.size() && t >= segments_[k + 1].begin) {
    ++k;
  }
  evaluateSegment(segments_[k], t - segments_[k].begin, theta, rate, acceleration);
}

Eigen::VectorXd JointTrajectory::finalConfiguration() const {
  const Eigen::Index joints = start_.size();
  Eigen::VectorXd theta(joints), rate(joints), acceleration(joints);
  const Segment& last = segments_.back();
  evaluateSegment(last, last.duration, theta, rate, acceleration);
  return theta;
}

}  // namespace flexarm::trajectory
