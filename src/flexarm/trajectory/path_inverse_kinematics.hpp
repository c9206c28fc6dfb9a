#pragma once
// The hub-angle reference θ_ref(t), θ̇_ref(t), θ̈_ref(t) that makes the RIGID arm's tip follow a
// task-space trajectory, and the check, made before anything is simulated, that the whole
// trajectory is reachable without passing through a singular configuration.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "flexarm/trajectory/kinematics.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm::trajectory {

struct ReachCheckOptions {
  /// The trajectory is sampled at most this far apart (s), and at every segment's start and end.
  double sample_step = 1e-3;
  /// A sample whose RigidArm::singularityMeasure (|sin θ2| for two links) falls below
  /// this is reported as a singular configuration.
  double singularity_threshold = 1e-2;
  /// More than two links only: the configuration to start the continuous inverse kinematics from
  /// (it is polished onto the start point by damped least squares). Empty: the uniformly bent
  /// arm on the trajectory's elbow branch (RigidArm::initialConfiguration).
  Eigen::VectorXd initial_seed;
};

/// The joint state the reference commands at one instant.
struct JointSample {
  Eigen::VectorXd theta;               ///< rad
  Eigen::VectorXd theta_rate;          ///< rad/s
  Eigen::VectorXd theta_acceleration;  ///< rad/s²
};

/// θ_ref(t): the rigid inverse kinematics of the trajectory's tip, continuous in time.
///
/// Two links: the closed form on the trajectory's elbow branch, with θ1 unwrapped so that it
/// never jumps by 2π. One link: θ1 = atan2(y, x), unwrapped. More links: the redundancy is
/// resolved by continuity: the configuration at each sample is found by damped least squares
/// from the previous sample's (starting from ReachCheckOptions::initial_seed or the uniformly
/// bent arm), and θ_ref(t) between samples from the sample before t. The rates are θ̇ = J⁺ ṗ with
/// J⁺ = J⁻¹ for two links and the minimum-norm pseudo-inverse Jᵀ (J Jᵀ)⁻¹ otherwise, and θ̈ is
/// their time derivative (RigidArm::minimumNormMotion). For two links θ̇ and θ̈ are the
/// exact derivatives of θ_ref; for more links the followed configuration drifts from the
/// minimum-norm flow within the nullspace by O(sample_step), and so do θ̇ and θ̈ from the
/// derivatives of θ_ref.
class PathInverseKinematics {
 public:
  /// Samples the trajectory (ReachCheckOptions::sample_step and every segment end) and throws
  /// flexarm::InputError at the first sample that is out of reach, too close to a singular
  /// configuration or not reachable continuously, e.g. "FILE: trajectory.segments[1]: the tip at
  /// t = 1.234 s, (0.95, 0.1) m, is out of reach (the arm reaches 1 m)".
  PathInverseKinematics(Trajectory trajectory, RigidArm arm, const ReachCheckOptions& options = {});

  /// θ_ref, θ̇_ref and θ̈_ref at time t (s) into vectors of jointCount() entries. Before 0 and
  /// after the end the configuration rests (zero rates). Does not allocate.
  void evaluate(double t, const Eigen::Ref<Eigen::VectorXd>& theta,
                const Eigen::Ref<Eigen::VectorXd>& theta_rate,
                const Eigen::Ref<Eigen::VectorXd>& theta_acceleration) const;
  /// evaluate() into new vectors (allocates).
  [[nodiscard]] JointSample at(double t) const;

  [[nodiscard]] std::size_t jointCount() const { return arm_.linkCount(); }
  [[nodiscard]] const Trajectory& trajectory() const { return trajectory_; }
  [[nodiscard]] const RigidArm& arm() const { return arm_; }
  /// θ_ref(0): the configuration the arm starts from, at rest.
  [[nodiscard]] Eigen::VectorXd initialConfiguration() const {
    return sample_configurations_.col(0);
  }
  /// θ_ref at the end of the trajectory, held afterwards.
  [[nodiscard]] Eigen::VectorXd finalConfiguration() const {
    return sample_configurations_.col(sample_configurations_.cols() - 1);
  }
  /// The times checked, ascending, from 0 to trajectory().duration().
  [[nodiscard]] const std::vector<double>& sampleTimes() const { return sample_times_; }
  /// θ_ref at sampleTimes(), one column per sample.
  [[nodiscard]] const Eigen::MatrixXd& sampleConfigurations() const {
    return sample_configurations_;
  }
  /// The smallest singularity measure over the samples, and when it occurs (s).
  [[nodiscard]] double smallestSingularityMeasure() const { return smallest_measure_; }
  [[nodiscard]] double timeOfSmallestSingularityMeasure() const {
    return time_of_smallest_measure_;
  }

 private:
  Trajectory trajectory_;
  RigidArm arm_;
  std::vector<double> sample_times_;
  Eigen::MatrixXd sample_configurations_;
  double smallest_measure_ = 1.0;
  double time_of_smallest_measure_ = 0.0;

  // The configuration with the tip at `tip`, continuous from sample `sample_index`.
  // `pose`, when given, receives the two-link closed form's link vectors; returns whether it did.
  bool configurationAt(const Eigen::Vector2d& tip, std::size_t sample_index,
                       Eigen::Ref<Eigen::VectorXd> theta,
                       RigidArm::TwoLinkPose* pose = nullptr) const;
};

/// Throws flexarm::InputError if the arm cannot follow `trajectory` (see PathInverseKinematics);
/// returns quietly otherwise.
void checkReachable(const Trajectory& trajectory, const RigidArm& arm,
                    const ReachCheckOptions& options = {});

}  // namespace flexarm::trajectory
