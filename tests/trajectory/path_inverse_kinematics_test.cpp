// The hub-angle reference along a trajectory and the reach/singularity check made before any
// simulation.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"

namespace flexarm::trajectory {
namespace {

constexpr double kPi = std::numbers::pi;

SegmentSpec arcSegment(Eigen::Vector2d center, double sweep_deg, double duration) {
  SegmentSpec segment;
  segment.type = SegmentType::kArc;
  segment.center = center;
  segment.sweep_deg = sweep_deg;
  segment.duration = duration;
  return segment;
}

SegmentSpec lineSegment(Eigen::Vector2d to, double duration) {
  SegmentSpec segment;
  segment.type = SegmentType::kLine;
  segment.to = to;
  segment.duration = duration;
  return segment;
}

TrajectorySpec paperTrajectory(Elbow elbow = Elbow::kUp) {
  return {{0.9, 0.0}, elbow, {arcSegment({0.75, 0.0}, 180.0, 2.0), lineSegment({0.9, 0.0}, 1.0)}};
}

// The "t = T s" and "(x, y) m" of a reach-check message.
double reportedTime(const std::string& message) {
  const auto at = message.find("t = ");
  EXPECT_NE(at, std::string::npos) << message;
  return std::stod(message.substr(at + 4));
}

Eigen::Vector2d reportedPoint(const std::string& message) {
  const auto open = message.find('(');
  const auto comma = message.find(',', open);
  return {std::stod(message.substr(open + 1)), std::stod(message.substr(comma + 1))};
}

std::string checkMessage(const TrajectorySpec& spec, const std::vector<double>& lengths) {
  try {
    checkReachable(Trajectory(spec), RigidArm(lengths));
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "the check accepted the trajectory";
  return "";
}

void expectReferenceFollowsTrajectory(const PathInverseKinematics& reference, double fd_tolerance) {
  const Trajectory& trajectory = reference.trajectory();
  const RigidArm& arm = reference.arm();
  const double h = 1e-6;
  for (int j = 0; j < 733; ++j) {
    const double t = trajectory.duration() * (j + 0.17) / 733.0;
    const JointSample sample = reference.at(t);
    const TipSample tip = trajectory.at(t);
    EXPECT_LT((arm.tipPosition(sample.theta) - tip.position).norm(), 1e-12) << "t = " << t;
    EXPECT_LT((arm.tipVelocity(sample.theta, sample.theta_rate) - tip.velocity).norm(), 1e-12);
    const Eigen::Vector2d acceleration = arm.jacobian(sample.theta) * sample.theta_acceleration +
                                         arm.jacobianRateProduct(sample.theta, sample.theta_rate);
    EXPECT_LT((acceleration - tip.acceleration).norm(), 1e-11);
    bool near_break = false;
    for (const double b : trajectory.breakpoints()) {
      near_break = near_break || std::abs(t - b) < 10 * h;
    }
    if (near_break) {
      continue;
    }
    const JointSample later = reference.at(t + h);
    const JointSample earlier = reference.at(t - h);
    const Eigen::VectorXd rate_fd = (later.theta - earlier.theta) / (2 * h);
    const Eigen::VectorXd acceleration_fd = (later.theta_rate - earlier.theta_rate) / (2 * h);
    EXPECT_LT((sample.theta_rate - rate_fd).norm(), fd_tolerance * (1 + sample.theta_rate.norm()))
        << "t = " << t;
    EXPECT_LT((sample.theta_acceleration - acceleration_fd).norm(),
              fd_tolerance * (1 + sample.theta_acceleration.norm()))
        << "t = " << t;
  }
}

TEST(PathInverseKinematics, PaperTrajectoryOnTwoLinks) {
  for (const Elbow elbow : {Elbow::kUp, Elbow::kDown}) {
    const PathInverseKinematics reference(Trajectory(paperTrajectory(elbow)), RigidArm({0.5, 0.5}));
    expectReferenceFollowsTrajectory(reference, 1e-8);
    // The arm starts at the inverse kinematics of (0.9, 0) on the branch asked for …
    const Eigen::VectorXd start = reference.initialConfiguration();
    const double bend = std::acos((0.81 - 0.5) / 0.5);
    EXPECT_NEAR(start(1), elbow == Elbow::kUp ? -bend : bend, 1e-12);
    // … stays on it …
    for (int j = 0; j <= 300; ++j) {
      const double theta2 = reference.at(3.0 * j / 300.0).theta(1);
      EXPECT_TRUE(elbow == Elbow::kUp ? theta2 < 0 : theta2 > 0);
    }
    // … and returns to the same configuration, at rest, at t = 3 s.
    const JointSample end = reference.at(3.0);
    EXPECT_LT((end.theta - start).norm(), 1e-12);
    EXPECT_LT(end.theta_rate.norm(), 1e-15);
    EXPECT_LT((reference.at(7.0).theta - start).norm(), 1e-12);
    EXPECT_GT(reference.smallestSingularityMeasure(), 0.5);
  }
}

TEST(PathInverseKinematics, ThetaOneIsContinuousAllRoundTheBase) {
  // A full circle about the base crosses atan2's branch cut on the −x axis.
  const TrajectorySpec spec{{0.6, 0.0}, Elbow::kUp, {arcSegment({0.0, 0.0}, 360.0, 4.0)}};
  const PathInverseKinematics reference{Trajectory(spec), RigidArm({0.5, 0.5})};
  double previous = reference.at(0.0).theta(0);
  for (int j = 1; j <= 4000; ++j) {
    const double current = reference.at(4.0 * j / 4000.0 - 3.7e-4).theta(0);
    EXPECT_LT(std::abs(current - previous), 0.02);
    previous = current;
  }
  EXPECT_NEAR(reference.at(4.0).theta(0) - reference.at(0.0).theta(0), 2 * kPi, 1e-12);
}

TEST(PathInverseKinematics, ThreeLinksFollowContinuously) {
  const TrajectorySpec spec{
      {0.6, 0.1}, Elbow::kUp, {lineSegment({0.3, 0.5}, 1.0), arcSegment({0.2, 0.3}, -150.0, 1.5)}};
  const PathInverseKinematics reference{Trajectory(spec), RigidArm({0.4, 0.3, 0.2})};
  // The minimum-norm rates and their derivative match the derivatives of the followed
  // configuration to O(sample step), 1 ms here.
  expectReferenceFollowsTrajectory(reference, 1e-3);
  ReachCheckOptions fine;
  fine.sample_step = 1e-4;
  const PathInverseKinematics finer{Trajectory(spec), RigidArm({0.4, 0.3, 0.2}), fine};
  expectReferenceFollowsTrajectory(finer, 1e-4);
  Eigen::VectorXd previous = reference.at(0.0).theta;
  for (int j = 1; j <= 2500; ++j) {
    const Eigen::VectorXd current = reference.at(2.5 * j / 2500.0).theta;
    EXPECT_LT((current - previous).norm(), 0.02);
    previous = current;
  }
}

TEST(PathInverseKinematics, SingleLinkOnItsCircle) {
  const TrajectorySpec spec{{0.0, -0.5}, Elbow::kUp, {arcSegment({0.0, 0.0}, 270.0, 2.0)}};
  const PathInverseKinematics reference{Trajectory(spec), RigidArm({0.5})};
  const JointSample middle = reference.at(1.0);
  EXPECT_NEAR(middle.theta(0), -kPi / 2 + 3 * kPi / 4, 1e-12);
  // Bang-bang: peak tangential speed 2 L / T over the radius.
  EXPECT_NEAR(middle.theta_rate(0), 2 * (0.5 * 1.5 * kPi) / 2.0 / 0.5, 1e-12);
  const TrajectorySpec off{{0.0, -0.5}, Elbow::kUp, {lineSegment({0.5, 0.0}, 1.0)}};
  const std::string message = checkMessage(off, {0.5});
  EXPECT_NE(message.find("out of reach"), std::string::npos) << message;
}

TEST(PathInverseKinematics, ReportsThePointOutOfReachWithItsTime) {
  // Straight out from (0.9, 0) to (1.5, 0) in 0.2 s: |p| passes 1 m when the bang-bang law has
  // covered 0.1 m of 0.6 m, at τ = √(1/12).
  const TrajectorySpec spec{{0.9, 0.0},
                            Elbow::kUp,
                            {arcSegment({0.75, 0.0}, 180.0, 2.0), lineSegment({0.9, 0.0}, 1.0),
                             lineSegment({1.5, 0.0}, 0.2)}};
  const std::string message = checkMessage(spec, {0.5, 0.5});
  EXPECT_EQ(message.rfind("trajectory.segments[2]: the tip at t = ", 0), 0U) << message;
  EXPECT_NE(message.find("is out of reach (the arm reaches 1 m)"), std::string::npos) << message;
  const double crossing = 3.0 + 0.2 * std::sqrt(1.0 / 12.0);
  const double t = reportedTime(message);
  EXPECT_GE(t, crossing);
  EXPECT_LE(t, crossing + 1e-3);
  const Eigen::Vector2d point = reportedPoint(message);
  EXPECT_GT(point.norm(), 1.0);
  EXPECT_LT((point - Trajectory(spec).at(t).position).norm(), 1e-5);
}

TEST(PathInverseKinematics, ReportsThePointInsideTheInnerDisc) {
  const TrajectorySpec spec{{0.6, 0.0}, Elbow::kUp, {lineSegment({0.1, 0.0}, 1.0)}};
  const std::string message = checkMessage(spec, {0.6, 0.3});
  EXPECT_NE(message.find("trajectory.segments[0]: the tip at t = "), std::string::npos);
  EXPECT_NE(message.find("cannot come closer than 0.3 m"), std::string::npos) << message;
  EXPECT_LT(reportedPoint(message).norm(), 0.3);
}

TEST(PathInverseKinematics, ReportsAPathThroughTheFoldedSingularity) {
  // Through the base with two equal links: the arm must fold back on itself (θ2 = ±π).
  const TrajectorySpec spec{{0.3, 0.0}, Elbow::kUp, {lineSegment({-0.3, 0.0}, 1.0)}};
  const std::string message = checkMessage(spec, {0.5, 0.5});
  EXPECT_NE(message.find("singular configuration"), std::string::npos) << message;
  const double t = reportedTime(message);
  // The first 1 ms sample at which |sin θ2| < 0.01, just before the tip reaches the base.
  const Trajectory trajectory(spec);
  const RigidArm arm({0.5, 0.5});
  auto measureAt = [&](double time) {
    Eigen::VectorXd theta(2);
    EXPECT_TRUE(arm.twoLinkInverse(trajectory.at(time).position, Elbow::kUp, theta));
    return arm.singularityMeasure(theta);
  };
  EXPECT_LT(measureAt(t), 1e-2);
  EXPECT_GE(measureAt(t - 1e-3), 1e-2);
  EXPECT_GT(t, 0.49);
  EXPECT_LE(t, 0.5);
}

TEST(PathInverseKinematics, ReportsAPathThatStretchesTheArm) {
  const TrajectorySpec spec{{0.9, 0.0}, Elbow::kUp, {lineSegment({1.0, 0.0}, 1.0)}};
  const std::string message = checkMessage(spec, {0.5, 0.5});
  EXPECT_NE(message.find("trajectory.segments[0]"), std::string::npos);
  EXPECT_NE(message.find("singular configuration"), std::string::npos) << message;
  EXPECT_GT(reportedTime(message), 0.9);
}

TEST(PathInverseKinematics, TheKeyPathPrefixReachesTheMessage) {
  const TrajectorySpec spec{{0.9, 0.0}, Elbow::kUp, {lineSegment({1.5, 0.0}, 1.0)}};
  try {
    checkReachable(Trajectory(spec, "scene.yaml: trajectory"), RigidArm({0.5, 0.5}));
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("scene.yaml: trajectory.segments[0]: the tip", 0), 0U)
        << error.what();
  }
}

}  // namespace
}  // namespace flexarm::trajectory
