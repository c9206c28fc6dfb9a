// The exact held-arm frame of tests/support/exact_frame.hpp checked on its own: its member matrix
// is the exact beam solution's and tends to the static stiffness less omega^2 the consistent
// mass; its frequencies are the classical ones of a clamped-free beam, of a cantilever carrying a
// tip mass and rotary inertia, of two collinear links that make one beam, and of De Luca and
// Siciliano's arm held straight (a transfer matrix); its frequency count equals the sign changes
// of its determinant; and flexarm's clamped-mass modes converge to it from above.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "flexarm/modal/modal.hpp"
#include "support/exact_frame.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

using testing::ExactFrame;
using testing::FrameMember;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The roots of cos(l) cosh(l) = -1 (clamped-free) and = 1 (clamped-clamped) to 15 digits
// (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1).
constexpr std::array<double, 5> kClampedFree{1.87510406871196, 4.69409113297418, 7.85475743823761,
                                             10.9955407348755, 14.1371683910465};
constexpr std::array<double, 4> kClampedClamped{4.73004074486270, 7.85320462409584,
                                                10.9956078380017, 14.1371654912575};

const FrameMember kMember{.length = 0.7, .mass_per_length = 1.3, .flexural_rigidity = 2.9};

// omega for the frequency parameter l = beta L of `member`.
double omegaOf(const FrameMember& member, double l) {
  return l * l / (member.length * member.length) *
         std::sqrt(member.flexural_rigidity / member.mass_per_length);
}

// The member's dynamic stiffness straight from the general solution
//   w = a1 cos bx + a2 sin bx + a3 cosh bx + a4 sinh bx:
// the end motions [w(0), w'(0), w(L), w'(L)] = E a, and the end forces that hold it, from
// int EI w''^2 - rho A omega^2 int w^2 = [EI w'' w' - EI w''' w]_0^L, are
// [EI w'''(0), -EI w''(0), -EI w'''(L), EI w''(L)] = F a, so that K = F E^-1.
Eigen::Matrix4d generalSolutionStiffness(const FrameMember& member, double l) {
  const double b = l / member.length, ei = member.flexural_rigidity;
  // Rows: w, w', w'', w''' of each basis function at x.
  const auto derivatives = [b](double x) {
    const double c = std::cos(b * x), s = std::sin(b * x), ch = std::cosh(b * x),
                 sh = std::sinh(b * x);
    Eigen::Matrix4d d;
    d << c, s, ch, sh,                                   //
        -b * s, b * c, b * sh, b * ch,                   //
        -b * b * c, -b * b * s, b * b * ch, b * b * sh,  //
        b * b * b * s, -b * b * b * c, b * b * b * sh, b * b * b * ch;
    return d;
  };
  const Eigen::Matrix4d root = derivatives(0.0), tip = derivatives(member.length);
  Eigen::Matrix4d ends, forces;
  ends << root.row(0), root.row(1), tip.row(0), tip.row(1);
  forces << ei * root.row(3), -ei * root.row(2), -ei * tip.row(3), ei * tip.row(2);
  return forces * ends.inverse();
}

TEST(ExactMember, IsTheEndForcesOfTheExactHarmonicSolution) {
  for (const double l : {0.3, 0.7, 1.5, 2.7, 4.0, 5.3, 9.1}) {
    const Eigen::Matrix4d exact = generalSolutionStiffness(kMember, l);
    const Eigen::Matrix4d k = testing::memberDynamicStiffness(kMember, omegaOf(kMember, l));
    EXPECT_LT((k - exact).norm(), 1e-9 * exact.norm()) << "l = " << l;
    EXPECT_LT((k - k.transpose()).norm(), 1e-14 * k.norm()) << "l = " << l;
  }
}

TEST(ExactMember, TendsToTheStaticStiffnessLessOmegaSquaredTheConsistentMass) {
  // K(omega) = K_static - omega^2 M + O(omega^4), M the consistent mass matrix of the cubic
  // element, rho A L / 420 [[156, 22L, 54, -13L], [22L, 4L^2, 13L, -3L^2], ...] (Przemieniecki,
  // Theory of Matrix Structural Analysis, 1968): the expansion of the exact solution.
  const double length = kMember.length;
  Eigen::Matrix4d mass;
  mass << 156, 22 * length, 54, -13 * length,                               //
      22 * length, 4 * length * length, 13 * length, -3 * length * length,  //
      54, 13 * length, 156, -22 * length,                                   //
      -13 * length, -3 * length * length, -22 * length, 4 * length * length;
  mass *= kMember.mass_per_length * length / 420.0;
  const Eigen::Matrix4d statics = testing::memberDynamicStiffness(kMember, 0.0);
  for (const double l : {0.02, 0.05}) {
    const double omega = omegaOf(kMember, l);
    const Eigen::Matrix4d k = testing::memberDynamicStiffness(kMember, omega);
    const Eigen::Matrix4d slope = (statics - k) / (omega * omega);
    // The next term is of relative order l^4 / 1000.
    EXPECT_LT((slope - mass).norm(), 1e-6 * mass.norm()) << "l = " << l;
  }
  // The power series used below l = 1 and the closed form above it join.
  const Eigen::Matrix4d below =
      testing::memberDynamicStiffness(kMember, omegaOf(kMember, 1 - 1e-12));
  const Eigen::Matrix4d above =
      testing::memberDynamicStiffness(kMember, omegaOf(kMember, 1 + 1e-12));
  EXPECT_LT((below - above).norm(), 1e-12 * above.norm());
}

TEST(ExactMember, CountsItsClampedClampedFrequenciesBelowOmega) {
  for (std::size_t k = 0; k < kClampedClamped.size(); ++k) {
    const double root = kClampedClamped[k];
    EXPECT_EQ(testing::clampedClampedCountBelow(kMember, omegaOf(kMember, root * (1 - 1e-9))),
              static_cast<int>(k));
    EXPECT_EQ(testing::clampedClampedCountBelow(kMember, omegaOf(kMember, root * (1 + 1e-9))),
              static_cast<int>(k) + 1);
  }
  EXPECT_EQ(testing::clampedClampedCountBelow(kMember, omegaOf(kMember, 3.5)), 0);
}

TEST(ExactFrame, OneMemberIsTheClampedFreeBeam) {
  FrameMember member = kMember;
  member.angle = 0.4;  // the frame's orientation is immaterial
  const std::vector<double> omega = ExactFrame({member}).frequencies(5);
  ASSERT_EQ(omega.size(), 5U);
  for (std::size_t k = 0; k < omega.size(); ++k) {
    const double exact = omegaOf(member, kClampedFree[k]);
    EXPECT_NEAR(omega[k], exact, 1e-12 * exact) << "mode " << k + 1;
  }
}

// The roots of f on (from, to): a scan of `step`, each sign change bisected to round-off.
std::vector<double> signChanges(const std::function<double(double)>& f, double from, double to,
                                double step) {
  std::vector<double> roots;
  double a = from, fa = f(from);
  const auto steps = static_cast<long>(std::floor((to - from) / step));
  for (long i = 1; i <= steps; ++i) {
    const double b = from + static_cast<double>(i) * step;
    const double fb = f(b);
    if (std::signbit(fa) != std::signbit(fb)) {
      double low = a, high = b;
      const bool low_negative = std::signbit(fa);
      for (int k = 0; k < 200 && high - low > 4e-16 * high; ++k) {
        const double middle = 0.5 * (low + high);
        (std::signbit(f(middle)) == low_negative ? low : high) = middle;
      }
      roots.push_back(0.5 * (low + high));
    }
    a = b;
    fa = fb;
  }
  return roots;
}

TEST(ExactFrame, ACantileverWithATipMassAndInertiaHasThePublishedFrequencyEquation) {
  // Blevins (1979, table 8-1 case 4; Laura, Pombo and Susemihl, J. Sound Vib. 37(2), 1974, for
  // the rotary inertia): with mu = M / rho A L and kappa = J / rho A L^3,
  //   1 + cos l cosh l + mu l (cos l sinh l - sin l cosh l) - kappa l^3 (cos l sinh l
  //     + sin l cosh l) + mu kappa l^4 (1 - cos l cosh l) = 0,
  // written divided by cosh l (of order one at its roots).
  for (const std::array<double, 2>& load : std::vector<std::array<double, 2>>{
           {1.0, 0.0}, {0.2, 0.0}, {0.0, 0.05}, {1.0, 0.1}, {5.0, 0.5}, {40.0, 3.0}}) {
    const double mu = load[0], kappa = load[1];
    const auto equation = [mu, kappa](double l) {
      const double c = std::cos(l), s = std::sin(l), t = std::tanh(l), e = 1.0 / std::cosh(l);
      return e + c + mu * l * (c * t - s) - kappa * l * l * l * (c * t + s) +
             mu * kappa * l * l * l * l * (e - c);
    };
    const std::vector<double> roots = signChanges(equation, 1e-3, 15.0, 1e-3);
    ASSERT_GE(roots.size(), 4U) << "mu " << mu << ", kappa " << kappa;
    FrameMember member = kMember;
    member.end_mass = mu * member.mass_per_length * member.length;
    member.end_inertia = kappa * member.mass_per_length * std::pow(member.length, 3);
    const std::vector<double> omega = ExactFrame({member}).frequencies(4);
    for (std::size_t k = 0; k < 4; ++k) {
      const double exact = omegaOf(member, roots[k]);
      EXPECT_NEAR(omega[k], exact, 1e-11 * exact)
          << "mu " << mu << ", kappa " << kappa << ", mode " << k + 1;
    }
  }
  // Blevins' tabulated first root for a tip mass equal to the beam's, 1.24792.
  FrameMember member = kMember;
  member.end_mass = member.mass_per_length * member.length;
  EXPECT_NEAR(ExactFrame({member}).frequencies(1)[0], omegaOf(member, 1.24792),
              2e-5 * omegaOf(member, 1.24792));
}

TEST(ExactFrame, TwoCollinearLinksHeldStraightAreOneBeamOfTheTotalLength) {
  // Unequal lengths, the chain turned by theta_1: the joint is then a point of one continuous
  // cantilever of 1 m.
  ArmParameters arm;
  arm.links = {{.length = 0.3, .mass_per_length = 1.3, .flexural_rigidity = 2.9, .modes = 2},
               {.length = 0.7, .mass_per_length = 1.3, .flexural_rigidity = 2.9, .modes = 2}};
  const std::vector<double> omega =
      ExactFrame::heldArm(arm, Eigen::Vector2d(0.6, 0.0)).frequencies(5);
  const FrameMember whole{.length = 1.0, .mass_per_length = 1.3, .flexural_rigidity = 2.9};
  for (std::size_t k = 0; k < 5; ++k) {
    const double exact = omegaOf(whole, kClampedFree[k]);
    EXPECT_NEAR(omega[k], exact, 1e-12 * exact) << "mode " << k + 1;
  }
}

ArmParameters deLucaSicilianoArm(int modes, ModeShapes shapes) {
  // IEEE SMC 21(4), 1991 (scenarios/de_luca_siciliano.yaml): links of 0.5 m, 0.2 kg/m, 1 N m^2,
  // rotors of 0.1 kg m^2, the 1 kg motor at the elbow, a payload of 0.1 kg and 0.0005 kg m^2.
  const LinkParameters link{.length = 0.5,
                            .mass_per_length = 0.2,
                            .flexural_rigidity = 1.0,
                            .modes = modes,
                            .hub_inertia = 0.1,
                            .mode_shapes = shapes};
  ArmParameters arm;
  arm.links = {link, link};
  arm.links[0].tip_mass = 1.0;
  arm.payload = {.mass = 0.1, .inertia = 0.0005};
  return arm;
}

TEST(ExactFrame, TheDeLucaSicilianoArmHeldStraightHasTheTransferMatrixFrequencies) {
  // The two-span transfer matrix of tests/modal/beyond_paper_test.cpp (and the reference column
  // of study 12), to its eight digits: a different formulation of the same straight beam.
  const std::array<double, 4> transfer{0.4381336, 1.9727985, 2.6689052, 16.117846};
  const std::vector<double> omega =
      ExactFrame::heldArm(deLucaSicilianoArm(2, ModeShapes::kClampedFree), Eigen::Vector2d::Zero())
          .frequencies(4);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(omega[k] / kTwoPi, transfer[k], 6e-7 * transfer[k]) << "mode " << k + 1;
  }
}

TEST(ExactFrame, TheBaseAngleTurnsTheFrameWithoutChangingItsFrequencies) {
  const ArmParameters arm = testing::loadedArm(false);
  const std::vector<double> a = ExactFrame::heldArm(arm, Eigen::Vector2d(0.0, 0.9)).frequencies(6);
  const std::vector<double> b = ExactFrame::heldArm(arm, Eigen::Vector2d(2.3, 0.9)).frequencies(6);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-13 * a[k]) << "mode " << k + 1;
  }
}

TEST(ExactFrame, CountsAsManyFrequenciesAsItsDeterminantHasSignChanges) {
  // Wittrick–Williams counts every natural frequency below omega; the determinant (its poles
  // cancelled) changes sign at each simple one. Both, independently, on bent frames with joint
  // bodies: the count below omega_max equals the sign changes found by a fine scan, and every
  // bisected frequency is one of them.
  const std::vector<std::pair<ArmParameters, Eigen::Vector2d>> frames{
      {deLucaSicilianoArm(2, ModeShapes::kClampedFree), Eigen::Vector2d(0.0, std::numbers::pi / 4)},
      {testing::paperArm(2, 0.1), Eigen::Vector2d(0.45, -0.90)},
      {testing::loadedArm(false), Eigen::Vector2d(0.2, 2.5)}};
  for (const auto& [arm, angles] : frames) {
    const ExactFrame frame = ExactFrame::heldArm(arm, angles);
    const std::vector<double> omega = frame.frequencies(8);
    const double top = 1.1 * omega.back();
    const std::vector<double> changes =
        signChanges([&frame](double w) { return frame.frequencyDeterminant(w); },
                    1e-3 * omega.front(), top, 1e-3 * omega.front());
    EXPECT_EQ(static_cast<int>(changes.size()), frame.countBelow(top));
    ASSERT_GE(changes.size(), omega.size());
    for (std::size_t k = 0; k < omega.size(); ++k) {
      EXPECT_NEAR(omega[k], changes[k], 1e-11 * omega[k]) << "mode " << k + 1;
      EXPECT_EQ(frame.countBelow(omega[k] * (1 - 1e-10)), static_cast<int>(k));
      EXPECT_EQ(frame.countBelow(omega[k] * (1 + 1e-10)), static_cast<int>(k) + 1);
    }
  }
}

TEST(ExactFrame, FlexarmsClampedMassModesConvergeToItFromAbove) {
  // flexarm's held arm is a Rayleigh–Ritz model of the same frame: each added mode enlarges its
  // basis (the clamped-mass shapes of m modes are among those of m + 1), so every frequency falls
  // monotonically, never below the exact one, and approaches it. A bent, loaded three-link arm
  // with motors at the joints, a tip mass and a payload.
  ArmParameters arm;
  arm.links = {
      {.length = 0.6,
       .mass_per_length = 1.1,
       .flexural_rigidity = 9.0,
       .hub_inertia = 0.02,
       .tip_mass = 0.4,
       .tip_inertia = 0.002},
      {.length = 0.45,
       .mass_per_length = 0.8,
       .flexural_rigidity = 5.0,
       .hub_inertia = 0.01,
       .tip_mass = 0.25,
       .tip_inertia = 0.001},
      {.length = 0.35, .mass_per_length = 0.5, .flexural_rigidity = 2.0, .hub_inertia = 0.004}};
  arm.payload = {.mass = 0.15, .inertia = 0.0003};
  const Eigen::Vector3d angles(0.3, 0.8, -1.4);
  arm.load_configuration = {angles(0), angles(1), angles(2)};
  for (LinkParameters& link : arm.links) {
    link.modes = 1;
    link.mode_shapes = ModeShapes::kClampedMass;
  }
  const std::vector<double> exact = ExactFrame::heldArm(arm, angles).frequencies(6);
  std::vector<double> previous(6, INFINITY), first_error(6, 0.0), last_error(6, 0.0);
  for (int modes = 2; modes <= 10; ++modes) {
    for (LinkParameters& link : arm.links) {
      link.modes = modes;
    }
    const Model model = Model::build(arm);
    Workspace ws(model);
    const Eigen::VectorXd omega = clampedFrequencies(model, ws, angles);
    for (std::size_t k = 0; k < exact.size(); ++k) {
      const double value = omega(static_cast<Eigen::Index>(k));
      EXPECT_GE(value, exact[k] * (1 - 1e-10)) << modes << " modes, mode " << k + 1;
      EXPECT_LE(value, previous[k] * (1 + 1e-10)) << modes << " modes, mode " << k + 1;
      previous[k] = value;
      (modes == 2 ? first_error : last_error)[k] = value / exact[k] - 1;
    }
  }
  for (std::size_t k = 0; k < exact.size(); ++k) {
    EXPECT_LT(last_error[k], 1e-4) << "10 modes per link, mode " << k + 1;
    EXPECT_LT(last_error[k], 0.1 * first_error[k] + 1e-9) << "mode " << k + 1;
  }
}

}  // namespace
}  // namespace flexarm
