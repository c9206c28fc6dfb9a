// Modal analysis against closed forms (cantilevers, a PD-held rigid link, a pendulum) and
// Rayleigh–Ritz convergence of the assumed-mode arm to the continuous beam.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "flexarm/modal/modal.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Roots of cos(l) cosh(l) = -1 (Blevins, table 8-1).
constexpr double kCantileverRoots[] = {1.87510406871196, 4.69409113297418, 7.85475743823761,
                                       10.9955407348755, 14.1371683910465, 17.2787595320882};

double cantileverFrequencyHz(int mode, double length, const LinkParameters& link) {
  const double beta = kCantileverRoots[mode] / length;
  return beta * beta * std::sqrt(link.flexural_rigidity / link.mass_per_length) / kTwoPi;
}

TEST(ClampedFrequencies, OnePaperStripIsTheAnalyticCantilever) {
  ArmParameters arm;
  arm.links = {testing::paperLink(6)};
  const Model model = Model::build(arm);
  Workspace ws(model);
  const Eigen::VectorXd frequencies =
      clampedFrequencies(model, ws, Eigen::VectorXd::Zero(1)) / kTwoPi;
  ASSERT_EQ(frequencies.size(), 6);
  EXPECT_NEAR(frequencies(0), 6.684, 6.684e-4);  // the figures, to their 4 digits
  EXPECT_NEAR(frequencies(1), 41.89, 41.89e-4);
  for (int j = 0; j < 6; ++j) {
    const double expected = cantileverFrequencyHz(j, 0.5, arm.links[0]);
    EXPECT_NEAR(frequencies(j), expected, 1e-4 * expected) << "mode " << j + 1;
  }
}

TEST(ClampedFrequencies, StraightTwoLinkArmConvergesFromAboveToTheOneMetreCantilever) {
  // With both joints held and theta_2 = 0, link 2 continues link 1's tip tangent: the arm is one
  // continuous 1 m cantilever, and the two sets of clamped-free link modes are a Ritz basis for
  // it. Rayleigh–Ritz: every frequency decreases monotonically towards the exact one as modes
  // are added, and never falls below it. Every clamped-free function of link 1 has zero curvature
  // and shear at link 1's tip, where the continuous beam has neither, so the convergence is
  // algebraic, the error about halving when the modes per link double.
  const LinkParameters strip = testing::paperLink(1);
  std::vector<std::vector<double>> errors;  // [modes - 1][mode]
  std::vector<double> previous(3, 1e9);
  for (int modes = 1; modes <= 12; ++modes) {
    const Model model = Model::build(testing::paperArm(modes));
    Workspace ws(model);
    const Eigen::VectorXd frequencies =
        clampedFrequencies(model, ws, Eigen::VectorXd::Zero(2)) / kTwoPi;
    errors.emplace_back();
    for (int j = 0; j < std::min<int>(3, static_cast<int>(frequencies.size())); ++j) {
      const double exact = cantileverFrequencyHz(j, 1.0, strip);
      EXPECT_GE(frequencies(j), exact * (1 - 1e-12)) << modes << " modes, mode " << j + 1;
      EXPECT_LE(frequencies(j), previous[static_cast<std::size_t>(j)] * (1 + 1e-12))
          << modes << " modes, mode " << j + 1;
      previous[static_cast<std::size_t>(j)] = frequencies(j);
      errors.back().push_back((frequencies(j) - exact) / exact);
    }
  }
  for (int j = 0; j < 2; ++j) {
    const auto mode = static_cast<std::size_t>(j);
    EXPECT_LT(errors[5][mode], 0.55 * errors[2][mode]) << "3 -> 6 modes, mode " << j + 1;
    EXPECT_LT(errors[11][mode], 0.55 * errors[5][mode]) << "6 -> 12 modes, mode " << j + 1;
  }
}

TEST(ClosedLoopModes, RigidLinkUnderPdIsASecondOrderSystem) {
  // J theta'' + Kd theta' + Kp theta = 0 with J = rho L^3 / 3 + J_hub.
  ArmParameters arm;
  arm.links = {{.length = 0.8, .mass_per_length = 1.5, .modes = 0, .hub_inertia = 0.02}};
  const Model model = Model::build(arm);
  Workspace ws(model);
  const double inertia = 1.5 * std::pow(0.8, 3) / 3.0 + 0.02;
  JointImpedance pd{Eigen::VectorXd::Constant(1, 30.0), Eigen::VectorXd::Constant(1, 0.7)};
  const ModalAnalysis analysis = closedLoopModes(model, ws, Eigen::VectorXd::Constant(1, 0.4), pd);
  ASSERT_EQ(analysis.modes.size(), 1U);
  EXPECT_NEAR(analysis.modes[0].frequency_hz, std::sqrt(30.0 / inertia) / kTwoPi, 1e-9);
  EXPECT_NEAR(analysis.modes[0].damping_ratio, 0.7 / (2.0 * std::sqrt(30.0 * inertia)), 1e-9);
  EXPECT_TRUE(analysis.real_eigenvalues.empty());
}

TEST(ClosedLoopModes, HangingRigidLinkIsACompoundPendulum) {
  // omega^2 = m g (L/2) / (m L^2 / 3 + m_p L^2 ...) with a payload: (m/2 + mp) g L / (m L^2/3 + mp
  // L^2).
  ArmParameters arm;
  arm.links = {{.length = 0.6, .mass_per_length = 2.0, .modes = 0}};
  arm.payload.mass = 0.3;
  arm.gravity = 9.81;
  const Model model = Model::build(arm);
  Workspace ws(model);
  const double m = 1.2, mp = 0.3, l = 0.6;
  const double omega = std::sqrt((m / 2 + mp) * 9.81 * l / (m * l * l / 3 + mp * l * l));
  const ModalAnalysis analysis =
      closedLoopModes(model, ws, Eigen::VectorXd::Constant(1, -std::numbers::pi / 2), {});
  ASSERT_EQ(analysis.modes.size(), 1U);
  EXPECT_NEAR(analysis.modes[0].frequency_hz, omega / kTwoPi, 1e-7);
  EXPECT_NEAR(analysis.modes[0].damping_ratio, 0.0, 1e-9);
}

TEST(ClosedLoopModes, DoNotDependOnTheBaseAngleInAHorizontalPlane) {
  const Model model = Model::build(testing::paperArm(2, 0.025));
  Workspace ws(model);
  JointImpedance pd{Eigen::VectorXd::Constant(2, 200.0), Eigen::VectorXd::Constant(2, 10.0)};
  const ModalAnalysis a = closedLoopModes(model, ws, Eigen::Vector2d(0.45, -0.9), pd);
  const ModalAnalysis b = closedLoopModes(model, ws, Eigen::Vector2d(2.1, -0.9), pd);
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    EXPECT_NEAR(a.modes[k].frequency_hz, b.modes[k].frequency_hz, 1e-7 * a.modes[k].frequency_hz);
    EXPECT_NEAR(a.modes[k].damping_ratio, b.modes[k].damping_ratio, 1e-7);
  }
}

TEST(ClosedLoopModes, VeryStiffGainsApproachTheClampedArm) {
  // As Kp grows the joints become clamps: the flexible modes tend to the clamped frequencies.
  const Model model = Model::build(testing::paperArm(2));
  Workspace ws(model);
  const Eigen::Vector2d angles(0.3, -0.8);
  const Eigen::VectorXd clamped = clampedFrequencies(model, ws, angles) / kTwoPi;
  JointImpedance pd{Eigen::VectorXd::Constant(2, 1e7), Eigen::VectorXd::Zero(2)};
  const ModalAnalysis analysis = closedLoopModes(model, ws, angles, pd);
  ASSERT_GE(analysis.modes.size(), 4U);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(analysis.modes[static_cast<std::size_t>(j)].frequency_hz, clamped(j),
                1e-3 * clamped(j));
  }
}

TEST(ClosedLoopModes, OneOverTheFirstFrequencySquaredIsConvexInTheTipMass) {
  // A payload only adds mass: omega_1^2(m) = min_x x^T K x / x^T (M0 + m Mp) x, so 1/omega_1^2
  // is a maximum of functions affine in m, convex. Checked by second differences over 0..200 g
  // at the paper's P1 under its PD; for 0, 25, 100 g it bounds R (the report's payload trend).
  const Eigen::Vector2d theta(0.45102681179626236, -0.9020536235925247);
  const JointImpedance pd{Eigen::Vector2d(200.0, 200.0), Eigen::Vector2d(10.0, 10.0)};
  std::vector<double> inverse_squared;
  for (int k = 0; k <= 20; ++k) {
    const Model model = Model::build(testing::paperArm(2, 0.01 * k));
    Workspace ws(model);
    const double f = closedLoopModes(model, ws, theta, pd).modes.front().frequency_hz;
    inverse_squared.push_back(1.0 / (f * f));
  }
  for (std::size_t k = 1; k + 1 < inverse_squared.size(); ++k) {
    const double second =
        inverse_squared[k - 1] - 2.0 * inverse_squared[k] + inverse_squared[k + 1];
    EXPECT_GE(second, -1e-12 * inverse_squared[k]) << "at " << 10 * k << " g";
  }
  const auto g = [&](int grams) { return inverse_squared[static_cast<std::size_t>(grams / 10)]; };
  // Not the report's 25 g (off this grid): 20 g and 80 g give the same bound, R >= 4.
  EXPECT_GE((g(80) - g(0)) / (g(20) - g(0)), 4.0);
}

}  // namespace
}  // namespace flexarm
