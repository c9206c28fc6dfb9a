// Rigid-arm kinematics: inverse kinematics round trips on both branches, the Jacobian and J̇θ̇
// against finite differences, the rates and accelerations, damped least squares.

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "flexarm/trajectory/kinematics.hpp"

namespace flexarm::trajectory {
namespace {

constexpr double kPi = std::numbers::pi;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Eigen::VectorXd randomAngles(std::mt19937& random, int count) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  Eigen::VectorXd theta(count);
  for (int i = 0; i < count; ++i) {
    theta(i) = angle(random);
  }
  return theta;
}

TEST(RigidArm, ForwardKinematicsOfKnownPoses) {
  const RigidArm arm({0.5, 0.5});
  EXPECT_LT((arm.tipPosition(Eigen::Vector2d(0, 0)) - Eigen::Vector2d(1, 0)).norm(), 1e-16);
  EXPECT_LT(
      (arm.tipPosition(Eigen::Vector2d(kPi / 2, -kPi / 2)) - Eigen::Vector2d(0.5, 0.5)).norm(),
      1e-15);
  Eigen::Matrix2Xd points(2, 3);
  arm.jointPositions(Eigen::Vector2d(kPi / 2, -kPi / 2), points);
  EXPECT_LT((points.col(1) - Eigen::Vector2d(0, 0.5)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(arm.reach(), 1.0);
  EXPECT_DOUBLE_EQ(arm.innerReach(), 0.0);
  EXPECT_DOUBLE_EQ(RigidArm({0.6, 0.25}).innerReach(), 0.35);
  EXPECT_THROW(RigidArm({}), std::invalid_argument);
  EXPECT_THROW(RigidArm({0.5, -0.1}), std::invalid_argument);
}

TEST(RigidArm, TwoLinkInverseRoundTripsOnBothBranches) {
  for (const auto& lengths : {std::vector<double>{0.5, 0.5}, std::vector<double>{0.7, 0.3}}) {
    const RigidArm arm(lengths);
    int checked = 0;
    for (int i = 0; i < 60; ++i) {
      for (int j = 0; j < 72; ++j) {
        // From just outside the inner disc to just inside full reach, all round the base.
        const double radius =
            arm.innerReach() + (arm.reach() - arm.innerReach()) * (i + 0.5) / 60.0;
        const double angle = -kPi + 2 * kPi * j / 72.0;
        const Eigen::Vector2d target = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        for (const Elbow elbow : {Elbow::kUp, Elbow::kDown}) {
          Eigen::VectorXd theta(2);
          ASSERT_TRUE(arm.twoLinkInverse(target, elbow, theta));
          EXPECT_LT((arm.tipPosition(theta) - target).norm(), 1e-12);
          // Elbow up: θ2 < 0 and the elbow on the counter-clockwise side of base → tip.
          const Eigen::Vector2d elbow_point =
              lengths[0] * Eigen::Vector2d(std::cos(theta(0)), std::sin(theta(0)));
          if (elbow == Elbow::kUp) {
            EXPECT_LT(theta(1), 0.0);
            EXPECT_GT(cross(target, elbow_point), 0.0);
          } else {
            EXPECT_GT(theta(1), 0.0);
            EXPECT_LT(cross(target, elbow_point), 0.0);
          }
          ++checked;
        }
      }
    }
    EXPECT_EQ(checked, 60 * 72 * 2);
  }
}

// twoLinkPose's link vectors are those of its angles, its θ1 is the textbook
// atan2(y, x) − atan2(L2 sin θ2, L1 + L2 cos θ2) up to a turn, and they add up to the tip.
TEST(RigidArm, TwoLinkPoseGivesTheLinkVectorsOfItsAngles) {
  std::mt19937 random(41);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> radius(0.1, 0.9);
  const RigidArm arm({0.6, 0.35});
  for (int trial = 0; trial < 200; ++trial) {
    const double r = 0.25 + radius(random) * 0.7;  // within 0.25 … 0.95 m, reachable
    const double phi = angle(random);
    const Eigen::Vector2d tip = r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    for (const Elbow elbow : {Elbow::kUp, Elbow::kDown}) {
      RigidArm::TwoLinkPose pose;
      ASSERT_TRUE(arm.twoLinkPose(tip, elbow, pose));
      const double textbook =
          std::atan2(tip.y(), tip.x()) -
          std::atan2(0.35 * std::sin(pose.theta2), 0.6 + 0.35 * std::cos(pose.theta2));
      EXPECT_NEAR(std::remainder(pose.theta1 - textbook, 2.0 * kPi), 0.0, 1e-14);
      EXPECT_LT(
          (pose.first_link - 0.6 * Eigen::Vector2d(std::cos(pose.theta1), std::sin(pose.theta1)))
              .norm(),
          1e-15);
      EXPECT_LT((pose.second_link - 0.35 * Eigen::Vector2d(std::cos(pose.theta1 + pose.theta2),
                                                           std::sin(pose.theta1 + pose.theta2)))
                    .norm(),
                1e-14);
      EXPECT_LT((pose.first_link + pose.second_link - tip).norm(), 1e-15);
    }
  }
}

TEST(RigidArm, TwoLinkInverseRefusesUnreachablePoints) {
  const RigidArm arm({0.6, 0.3});
  Eigen::VectorXd theta = Eigen::Vector2d(0.1, 0.2);
  EXPECT_FALSE(arm.twoLinkInverse({0.95, 0.0}, Elbow::kUp, theta));
  EXPECT_FALSE(arm.twoLinkInverse({0.1, 0.1}, Elbow::kUp, theta));
  EXPECT_EQ(theta, Eigen::Vector2d(0.1, 0.2));
  // On the boundary: stretched straight.
  ASSERT_TRUE(arm.twoLinkInverse({0.0, 0.9}, Elbow::kUp, theta));
  EXPECT_NEAR(theta(0), kPi / 2, 1e-7);
  EXPECT_NEAR(theta(1), 0.0, 1e-7);
}

TEST(RigidArm, JacobianMatchesFiniteDifferences) {
  std::mt19937 random(7);
  for (const auto& lengths : {std::vector<double>{0.5, 0.5}, std::vector<double>{0.4, 0.3, 0.2},
                              std::vector<double>{0.3, 0.1, 0.25, 0.2, 0.15}}) {
    const RigidArm arm(lengths);
    const int n = static_cast<int>(lengths.size());
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd theta = randomAngles(random, n);
      const Eigen::Matrix2Xd jacobian = arm.jacobian(theta);
      const double h = 1e-6;
      for (int k = 0; k < n; ++k) {
        Eigen::VectorXd plus = theta;
        Eigen::VectorXd minus = theta;
        plus(k) += h;
        minus(k) -= h;
        const Eigen::Vector2d column_fd =
            (arm.tipPosition(plus) - arm.tipPosition(minus)) / (2 * h);
        EXPECT_LT((jacobian.col(k) - column_fd).norm(), 1e-9);
      }
      const Eigen::VectorXd rate = randomAngles(random, n);
      EXPECT_LT((arm.tipVelocity(theta, rate) - jacobian * rate).norm(), 1e-14);
    }
  }
}

TEST(RigidArm, JacobianRateProductMatchesFiniteDifferences) {
  std::mt19937 random(11);
  for (const auto& lengths : {std::vector<double>{0.5, 0.5}, std::vector<double>{0.4, 0.3, 0.2},
                              std::vector<double>{0.3, 0.1, 0.25, 0.2, 0.15}}) {
    const RigidArm arm(lengths);
    const int n = static_cast<int>(lengths.size());
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd theta = randomAngles(random, n);
      const Eigen::VectorXd rate = randomAngles(random, n);
      // d/dt J(θ + θ̇ t) at t = 0, applied to θ̇.
      const double h = 1e-6;
      const Eigen::Matrix2Xd derivative = (arm.jacobian(Eigen::VectorXd(theta + h * rate)) -
                                           arm.jacobian(Eigen::VectorXd(theta - h * rate))) /
                                          (2 * h);
      EXPECT_LT((arm.jacobianRateProduct(theta, rate) - derivative * rate).norm(), 1e-8);
    }
  }
}

TEST(RigidArm, SingularityMeasure) {
  const RigidArm two({0.5, 0.5});
  for (const double bend : {-2.0, -0.3, 0.0, 0.4, 1.5707963, 3.0}) {
    EXPECT_NEAR(two.singularityMeasure(Eigen::Vector2d(0.3, bend)), std::abs(std::sin(bend)),
                1e-15);
  }
  // Unequal links: the measure is √det(J Jᵀ) / (l1 l2), here from the Jacobian itself.
  const RigidArm unequal({0.62, 0.31});
  std::mt19937 angles(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd theta = randomAngles(angles, 2);
    const Eigen::Matrix2Xd jacobian = unequal.jacobian(theta);
    const double gram_determinant = (jacobian * jacobian.transpose()).determinant();
    EXPECT_NEAR(unequal.singularityMeasure(theta),
                std::sqrt(std::max(0.0, gram_determinant)) / (0.62 * 0.31), 1e-12);
  }
  const RigidArm three({0.4, 0.3, 0.2});
  EXPECT_NEAR(three.singularityMeasure(Eigen::Vector3d(0.7, 0.0, 0.0)), 0.0, 1e-15);
  EXPECT_NEAR(three.singularityMeasure(Eigen::Vector3d(0.7, kPi, 0.0)), 0.0, 1e-7);
  std::mt19937 random(3);
  for (int trial = 0; trial < 200; ++trial) {
    const double measure = three.singularityMeasure(randomAngles(random, 3));
    EXPECT_GE(measure, 0.0);
    EXPECT_LE(measure, 1.0 + 1e-15);
  }
}

TEST(RigidArm, RatesAndAccelerationsRealiseTheTipMotion) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  for (const auto& lengths : {std::vector<double>{0.5, 0.5}, std::vector<double>{0.4, 0.3, 0.2},
                              std::vector<double>{0.3, 0.1, 0.25, 0.2}}) {
    const RigidArm arm(lengths);
    const int n = static_cast<int>(lengths.size());
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::VectorXd theta = randomAngles(random, n);
      if (arm.singularityMeasure(theta) < 0.05) {
        continue;
      }
      const Eigen::Vector2d velocity(component(random), component(random));
      const Eigen::Vector2d acceleration(component(random), component(random));
      Eigen::VectorXd rate(n);
      Eigen::VectorXd angular_acceleration(n);
      arm.jointRates(theta, velocity, rate);
      arm.jointAccelerations(theta, rate, acceleration, angular_acceleration);
      const Eigen::Matrix2Xd jacobian = arm.jacobian(theta);
      const double scale = 1.0 / arm.singularityMeasure(theta);
      EXPECT_LT((jacobian * rate - velocity).norm(), 1e-13 * scale);
      EXPECT_LT(
          (jacobian * angular_acceleration + arm.jacobianRateProduct(theta, rate) - acceleration)
              .norm(),
          1e-12 * scale * scale);
      // The minimum-norm solution: the pseudo-inverse computed independently.
      const Eigen::MatrixXd pseudo_inverse =
          Eigen::MatrixXd(jacobian).completeOrthogonalDecomposition().pseudoInverse();
      EXPECT_LT((rate - pseudo_inverse * velocity).norm(), 1e-12 * scale);
    }
  }
}

TEST(RigidArm, MinimumNormMotionIsTheDerivativeOfTheMinimumNormRates) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  for (const auto& lengths : {std::vector<double>{0.5, 0.5}, std::vector<double>{0.4, 0.3, 0.2},
                              std::vector<double>{0.3, 0.1, 0.25, 0.2, 0.15}}) {
    const RigidArm arm(lengths);
    const int n = static_cast<int>(lengths.size());
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::VectorXd theta = randomAngles(random, n);
      if (arm.singularityMeasure(theta) < 0.05) {
        continue;
      }
      const Eigen::Vector2d velocity(component(random), component(random));
      const Eigen::Vector2d acceleration(component(random), component(random));
      Eigen::VectorXd rate(n);
      Eigen::VectorXd flow_acceleration(n);
      arm.minimumNormMotion(theta, velocity, acceleration, rate, flow_acceleration);
      // d/dt J⁺(θ(t)) ṗ(t) with θ(t) = θ + θ̇ t and ṗ(t) = ṗ + p̈ t, by central differences.
      const double h = 1e-6;
      Eigen::VectorXd rate_plus(n);
      Eigen::VectorXd rate_minus(n);
      arm.jointRates(Eigen::VectorXd(theta + h * rate), velocity + h * acceleration, rate_plus);
      arm.jointRates(Eigen::VectorXd(theta - h * rate), velocity - h * acceleration, rate_minus);
      const Eigen::VectorXd derivative = (rate_plus - rate_minus) / (2 * h);
      const double scale = 1.0 / std::pow(arm.singularityMeasure(theta), 3);
      EXPECT_LT((flow_acceleration - derivative).norm(), 1e-7 * scale);
      // It still realises the tip acceleration.
      EXPECT_LT((arm.jacobian(theta) * flow_acceleration + arm.jacobianRateProduct(theta, rate) -
                 acceleration)
                    .norm(),
                1e-12 * scale);
    }
  }
}

// Two links take a closed form of their own in minimumNormMotion (J⁻¹ from the two absolute
// angles); it must give what the general pseudo-inverse route (jointRates, jointAccelerations:
// J⁺ = Jᵀ (J Jᵀ)⁻¹) gives, on arms with unequal links and on both sides of the stretched pose.
TEST(RigidArm, TwoLinkClosedFormMotionAgreesWithThePseudoInverse) {
  std::mt19937 random(29);
  std::uniform_real_distribution<double> component(-1.0, 1.0);
  for (const auto& lengths : {std::vector<double>{0.62, 0.31}, std::vector<double>{0.2, 0.45},
                              std::vector<double>{0.5, 0.5}}) {
    const RigidArm arm(lengths);
    for (int trial = 0; trial < 40; ++trial) {
      const Eigen::VectorXd theta = randomAngles(random, 2);
      const double measure = arm.singularityMeasure(theta);
      if (measure < 0.05) {
        continue;
      }
      const Eigen::Vector2d velocity(component(random), component(random));
      const Eigen::Vector2d acceleration(component(random), component(random));
      Eigen::VectorXd rate(2), closed_acceleration(2), general_rate(2), general_acceleration(2);
      arm.minimumNormMotion(theta, velocity, acceleration, rate, closed_acceleration);
      arm.jointRates(theta, velocity, general_rate);
      arm.jointAccelerations(theta, general_rate, acceleration, general_acceleration);
      const double rate_scale = 1.0 + general_rate.norm();
      EXPECT_LT((rate - general_rate).norm(), 1e-13 * rate_scale / measure);
      EXPECT_LT((closed_acceleration - general_acceleration).norm(),
                1e-13 * rate_scale * rate_scale / (measure * measure));
    }
  }
}

TEST(RigidArm, DampedLeastSquaresConvergesNearTheSeed) {
  std::mt19937 random(13);
  std::normal_distribution<double> nudge(0.0, 0.05);
  for (const auto& lengths :
       {std::vector<double>{0.4, 0.3, 0.2}, std::vector<double>{0.3, 0.1, 0.25, 0.2, 0.15}}) {
    const RigidArm arm(lengths);
    const int n = static_cast<int>(lengths.size());
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::VectorXd solution = randomAngles(random, n);
      if (arm.singularityMeasure(solution) < 0.05) {
        continue;
      }
      const Eigen::Vector2d target = arm.tipPosition(solution);
      Eigen::VectorXd theta = solution;
      for (int k = 0; k < n; ++k) {
        theta(k) += nudge(random);
      }
      const Eigen::VectorXd seed = theta;
      const DlsResult result = arm.solveFromSeed(target, theta);
      EXPECT_TRUE(result.converged);
      EXPECT_LT(result.iterations, 15);
      EXPECT_LT((arm.tipPosition(theta) - target).norm(), 1e-12);
      // It stays on the seed's branch: no farther from the seed than the known solution is
      // (the step is the smallest joint motion, to first order).
      EXPECT_LT((theta - seed).norm(), 1.5 * (solution - seed).norm() + 1e-9);
    }
  }
}

TEST(RigidArm, InitialConfigurationOfAnyArm) {
  const std::vector<Eigen::Vector2d> targets = {{0.9, 0.0}, {0.2, 0.5}, {-0.6, -0.3}, {0.0, 0.35}};
  for (const auto& lengths : {std::vector<double>{0.5, 0.5}, std::vector<double>{0.4, 0.3, 0.2},
                              std::vector<double>{0.3, 0.2, 0.25, 0.2}}) {
    const RigidArm arm(lengths);
    const int n = static_cast<int>(lengths.size());
    for (const auto& target : targets) {
      if (target.norm() >= arm.reach()) {
        continue;
      }
      for (const Elbow elbow : {Elbow::kUp, Elbow::kDown}) {
        Eigen::VectorXd theta(n);
        ASSERT_TRUE(arm.initialConfiguration(target, elbow, theta));
        EXPECT_LT((arm.tipPosition(theta) - target).norm(), 1e-12);
        // Every joint lies on the elbow's side of the line from the base to the tip.
        Eigen::Matrix2Xd points(2, n + 1);
        arm.jointPositions(theta, points);
        for (int k = 1; k < n; ++k) {
          const double side = cross(target, points.col(k));
          EXPECT_GT(elbow == Elbow::kUp ? side : -side, 0.0) << "joint " << k;
        }
      }
    }
  }
  const RigidArm single({0.5});
  Eigen::VectorXd theta(1);
  EXPECT_TRUE(single.initialConfiguration({0.0, 0.5}, Elbow::kUp, theta));
  EXPECT_NEAR(theta(0), kPi / 2, 1e-15);
  EXPECT_FALSE(single.initialConfiguration({0.0, 0.4}, Elbow::kUp, theta));
}

}  // namespace
}  // namespace flexarm::trajectory
