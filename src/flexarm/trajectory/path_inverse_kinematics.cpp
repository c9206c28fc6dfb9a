#include "flexarm/trajectory/path_inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/message.hpp"

namespace flexarm::trajectory {

namespace {

using detail::formatNumber;
using detail::formatPoint;

// The angle + 2πn nearest to `reference`: keeps θ1 continuous across atan2's branch cut.
double unwrapNear(double angle, double reference) {
  constexpr double kTurn = 2.0 * std::numbers::pi;
  return angle + kTurn * std::round((reference - angle) / kTurn);
}

// The times to check: every segment cut into equal steps of at most `step`, plus the end.
std::vector<double> sampleTimesOf(const Trajectory& trajectory, double step) {
  std::vector<double> times;
  for (std::size_t k = 0; k < trajectory.segmentCount(); ++k) {
    const double start = trajectory.segmentStartTime(k);
    const double duration = trajectory.segmentEndTime(k) - start;
    // The small allowance keeps a duration that is a whole number of steps from gaining one.
    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(duration / step - 1e-9)));
    for (std::size_t j = 0; j < steps; ++j) {
      times.push_back(start + duration * static_cast<double>(j) / static_cast<double>(steps));
    }
  }
  times.push_back(trajectory.duration());
  return times;
}

}  // namespace

PathInverseKinematics::PathInverseKinematics(Trajectory trajectory, RigidArm arm,
                                             const ReachCheckOptions& options)
    : trajectory_(std::move(trajectory)), arm_(std::move(arm)) {
  if (!(options.sample_step > 0.0)) {
    throw InputError(trajectory_.keyPath() + ": the reach check needs a positive sample step");
  }
  const auto joints = static_cast<Eigen::Index>(arm_.linkCount());
  if (joints > 2 && options.initial_seed.size() != 0 && options.initial_seed.size() != joints) {
    throw InputError(trajectory_.keyPath() + ": the initial configuration has " +
                     std::to_string(options.initial_seed.size()) + " angles for an arm of " +
                     std::to_string(joints) + " links");
  }
  sample_times_ = sampleTimesOf(trajectory_, options.sample_step);
  sample_configurations_.resize(joints, static_cast<Eigen::Index>(sample_times_.size()));
  Eigen::VectorXd theta(joints);

  for (std::size_t i = 0; i < sample_times_.size(); ++i) {
    const double t = sample_times_[i];
    const Eigen::Vector2d tip = trajectory_.at(t).position;
    const std::size_t segment = trajectory_.segmentAt(t);
    // The message's start, formatted only when a check fails (it would cost more than the
    // checks themselves if built for every sample).
    const auto where = [&]() {
      return trajectory_.segmentKey(segment) + ": the tip at t = " + formatNumber(t) + " s, " +
             formatPoint(tip) + " m, ";
    };
    const double distance = tip.norm();
    if (arm_.linkCount() == 1) {
      if (std::abs(distance - arm_.reach()) > kPointTolerance) {
        throw InputError(where() +
                         "is out of reach (a single link reaches only the circle of "
                         "radius " +
                         formatNumber(arm_.reach()) + " m about the base)");
      }
    } else if (distance > arm_.reach() * (1.0 + 1e-12)) {
      throw InputError(where() + "is out of reach (the arm reaches " + formatNumber(arm_.reach()) +
                       " m)");
    } else if (distance < arm_.innerReach() * (1.0 - 1e-12)) {
      throw InputError(where() + "is out of reach (" + formatNumber(distance) +
                       " m from the base; the arm cannot come closer than " +
                       formatNumber(arm_.innerReach()) + " m)");
    }

    bool found = true;
    if (i == 0) {
      if (joints > 2 && options.initial_seed.size() == joints) {
        theta = options.initial_seed;
        found = arm_.solveFromSeed(tip, theta).converged;
      } else {
        found = arm_.initialConfiguration(tip, trajectory_.elbow(), theta);
      }
    } else if (joints == 2) {
      found = arm_.twoLinkInverse(tip, trajectory_.elbow(), theta);
      theta(0) = unwrapNear(theta(0), sample_configurations_(0, static_cast<Eigen::Index>(i) - 1));
    } else if (joints == 1) {
      theta(0) = unwrapNear(std::atan2(tip.y(), tip.x()),
                            sample_configurations_(0, static_cast<Eigen::Index>(i) - 1));
    } else {
      theta = sample_configurations_.col(static_cast<Eigen::Index>(i) - 1);
      found = arm_.solveFromSeed(tip, theta).converged;
    }
    if (!found) {
      throw InputError(where() +
                       "cannot be reached continuously from the arm's previous configuration "
                       "(the inverse kinematics did not converge)");
    }

    const double measure = arm_.singularityMeasure(theta);
    if (measure < smallest_measure_ || i == 0) {
      smallest_measure_ = measure;
      time_of_smallest_measure_ = t;
    }
    if (measure < options.singularity_threshold) {
      const std::string quantity = joints == 2 ? "|sin θ2|" : "the singularity measure";
      throw InputError(where() +
                       "is too close to a singular configuration of the arm (stretched "
                       "or folded: " +
                       quantity + " = " + formatNumber(measure, 3) + ", below " +
                       formatNumber(options.singularity_threshold, 3) + ")");
    }
    sample_configurations_.col(static_cast<Eigen::Index>(i)) = theta;
  }
}

bool PathInverseKinematics::configurationAt(const Eigen::Vector2d& tip, std::size_t sample_index,
                                            Eigen::Ref<Eigen::VectorXd> theta,
                                            RigidArm::TwoLinkPose* pose) const {
  const auto column = static_cast<Eigen::Index>(sample_index);
  switch (arm_.linkCount()) {
    case 1:
      theta(0) = unwrapNear(std::atan2(tip.y(), tip.x()), sample_configurations_(0, column));
      return false;
    case 2: {
      RigidArm::TwoLinkPose closed_form;
      if (arm_.twoLinkPose(tip, trajectory_.elbow(), closed_form)) {
        theta(0) = unwrapNear(closed_form.theta1, sample_configurations_(0, column));
        theta(1) = closed_form.theta2;
        if (pose != nullptr) {
          *pose = closed_form;
        }
        return true;
      }
      // Only a point between two samples that grazes past the boundary gets here: take the
      // closest configuration instead.
      break;
    }
    default:
      break;
  }
  theta = sample_configurations_.col(column);
  // The closest configuration polished towards the tip as far as it goes; the caller is told it
  // is not a solution (false) whatever the polish reached.
  static_cast<void>(arm_.solveFromSeed(tip, theta));
  return false;
}

void PathInverseKinematics::evaluate(double t, const Eigen::Ref<Eigen::VectorXd>& theta,
                                     const Eigen::Ref<Eigen::VectorXd>& theta_rate,
                                     const Eigen::Ref<Eigen::VectorXd>& theta_acceleration) const {
  const TipSample tip = trajectory_.at(t);
  const auto after = std::upper_bound(sample_times_.begin(), sample_times_.end(), t);
  const std::size_t sample_index =
      after == sample_times_.begin() ? 0
                                     : static_cast<std::size_t>(after - sample_times_.begin()) - 1;
  RigidArm::TwoLinkPose pose;
  if (configurationAt(tip.position, sample_index, theta, &pose)) {
    // The two-link closed form gave the link vectors with the angles: no trigonometry for the
    // rates.
    RigidArm::twoLinkMotion(pose.first_link, pose.second_link, tip.velocity, tip.acceleration,
                            theta_rate, theta_acceleration);
    return;
  }
  arm_.minimumNormMotion(theta, tip.velocity, tip.acceleration, theta_rate, theta_acceleration);
}

JointSample PathInverseKinematics::at(double t) const {
  const auto joints = static_cast<Eigen::Index>(jointCount());
  JointSample sample{Eigen::VectorXd(joints), Eigen::VectorXd(joints), Eigen::VectorXd(joints)};
  evaluate(t, sample.theta, sample.theta_rate, sample.theta_acceleration);
  return sample;
}

void checkReachable(const Trajectory& trajectory, const RigidArm& arm,
                    const ReachCheckOptions& options) {
  const PathInverseKinematics reference(trajectory, arm, options);
}

}  // namespace flexarm::trajectory
