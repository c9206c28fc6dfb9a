#pragma once
// The commands a run follows, each a Command: the hub angles of a tip path (the rigid arm's
// inverse kinematics), a joint-space trajectory, and sampled arrays. Shaping them is in
// command/shaped_command.hpp.

#include <Eigen/Core>
#include <vector>

#include "flexarm/control/command.hpp"
#include "flexarm/trajectory/joint_trajectory.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"

namespace flexarm {

/// The hub angles that make the rigid arm's tip follow a path: theta_ref(t) of
/// trajectory::PathInverseKinematics.
class PathCommand final : public Command {
 public:
  explicit PathCommand(trajectory::PathInverseKinematics reference)
      : reference_(std::move(reference)) {}
  [[nodiscard]] int jointCount() const override {
    return static_cast<int>(reference_.jointCount());
  }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override {
    reference_.evaluate(t, angles, rates, accelerations);
  }
  [[nodiscard]] std::vector<double> discontinuities() const override {
    return reference_.trajectory().breakpoints();
  }
  [[nodiscard]] double restTime() const override { return reference_.trajectory().duration(); }
  [[nodiscard]] std::vector<double> partTimes() const override {
    return reference_.trajectory().segmentTimes();
  }
  [[nodiscard]] const trajectory::Trajectory* tipPath() const override {
    return &reference_.trajectory();
  }
  [[nodiscard]] const trajectory::PathInverseKinematics& inverseKinematics() const {
    return reference_;
  }

 private:
  trajectory::PathInverseKinematics reference_;
};

/// A joint-space trajectory (moves to targets, spin-ups) as a command.
class JointMoves final : public Command {
 public:
  explicit JointMoves(trajectory::JointTrajectory moves) : moves_(std::move(moves)) {}
  [[nodiscard]] int jointCount() const override { return moves_.jointCount(); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override {
    moves_.evaluate(t, angles, rates, accelerations);
  }
  [[nodiscard]] std::vector<double> discontinuities() const override {
    return moves_.breakpoints();
  }
  [[nodiscard]] double restTime() const override { return moves_.duration(); }
  [[nodiscard]] std::vector<double> partTimes() const override { return moves_.segmentTimes(); }
  [[nodiscard]] const trajectory::JointTrajectory& moves() const { return moves_; }

 private:
  trajectory::JointTrajectory moves_;
};

/// Hub angles given as samples theta_k at times t_k (ascending), interpolated by a natural cubic
/// spline per joint, so that the angles, rates and accelerations are continuous between the first
/// and the last sample. Before the first sample and after the last the joints rest at its angles.
class JointCommand final : public Command {
 public:
  /// `times` (K >= 2, strictly ascending, finite), `angles` K x N. Throws flexarm::InputError
  /// naming `key` otherwise.
  JointCommand(std::vector<double> times, Eigen::MatrixXd angles,
               const std::string& key = "command");
  [[nodiscard]] int jointCount() const override { return static_cast<int>(angles_.cols()); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override;
  /// The first and last samples: the rates may jump there.
  [[nodiscard]] std::vector<double> discontinuities() const override;
  [[nodiscard]] double restTime() const override { return times_.back(); }

 private:
  std::vector<double> times_;
  Eigen::MatrixXd angles_;     // K x N
  Eigen::MatrixXd curvature_;  // the spline's second derivatives at the samples, K x N
};

}  // namespace flexarm
