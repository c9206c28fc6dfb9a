// What a scenario's shaper block builds: the paper's procedure (sequential parts at its own
// frequencies) adds exactly the two shaper lengths the paper quotes as its "time delay", and a
// shaper of two modes is exactly the convolution of the two one-mode shapers on every part; a
// path-space shaper keeps the command on the geometric path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/shaping/designs.hpp"
#include "flexarm/trajectory/kinematics.hpp"

namespace flexarm {
namespace {

const std::string kSemicircle =
    (std::filesystem::path(FLEXARM_SOURCE_DIR) / "scenarios" / "semicircle_flexible.yaml").string();

TEST(ShapingPlan, ThePapersSequentialZvddAddsItsQuotedDelay) {
  // ZVDD at Table 1's frequencies of P1 and P3, damping 0.025, the arc then the line shaped one
  // after the other: the motion ends 0.6966 s later (paper section 3.3).
  const Scenario scenario = loadScenario(kSemicircle, {{"shaper.type", "zvdd"},
                                                       {"shaper.frequency", "[3.6139, 5.3319]"},
                                                       {"shaper.damping", "0.025"},
                                                       {"shaper.scheme", "sequential"}});
  const RunPlan plan(scenario);
  EXPECT_NEAR(plan.shaper().added_motion_time, 0.6966, 0.5e-3);
  // It is the two lengths, 1.5 damped periods each.
  const double first = shaping::designShaper("zvdd", 3.6139, 0.025).length();
  const double second = shaping::designShaper("zvdd", 5.3319, 0.025).length();
  EXPECT_NEAR(plan.shaper().added_motion_time, first + second, 1e-12);
  EXPECT_EQ(plan.shaper().scheme, "sequential");
}

TEST(ShapingPlan, TwoModesAreTheConvolutionOfTheOneModeShapers) {
  const Scenario scenario =
      loadScenario(kSemicircle, {{"shaper.type", "zvd"},
                                 {"shaper.modes", "[1, 2]"},
                                 {"shaper.frequency", "[[1.8, 9.1], [2.1, 9.6]]"},
                                 {"shaper.damping", "0.02"}});
  const RunPlan plan(scenario);
  const auto* shaped = dynamic_cast<const ShapedCommand*>(&plan.command());
  ASSERT_NE(shaped, nullptr);
  ASSERT_EQ(shaped->pieces().size(), 2U);
  const double frequencies[2][2] = {{1.8, 9.1}, {2.1, 9.6}};
  for (std::size_t part = 0; part < 2; ++part) {
    const shaping::Shaper expected =
        shaping::convolve(shaping::designShaper("zvd", frequencies[part][0], 0.02),
                          shaping::designShaper("zvd", frequencies[part][1], 0.02));
    const shaping::Shaper& actual = shaped->pieces()[part].sequence;
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
      EXPECT_EQ(actual.amplitudes[i], expected.amplitudes[i]);
      EXPECT_EQ(actual.times[i], expected.times[i]);
    }
  }
}

// The closed form of the distance to the paper's path: the nearer of the upper half circle about
// (0.75, 0) of radius 0.15 and the segment y = 0, 0.6 <= x <= 0.9.
double distanceToThePapersPath(const Eigen::Vector2d& p) {
  const Eigen::Vector2d offset = p - Eigen::Vector2d(0.75, 0.0);
  const double to_arc = offset.y() >= 0.0 ? std::abs(offset.norm() - 0.15)
                                          : std::min((p - Eigen::Vector2d(0.9, 0.0)).norm(),
                                                     (p - Eigen::Vector2d(0.6, 0.0)).norm());
  const double x = std::clamp(p.x(), 0.6, 0.9);
  return std::min(to_arc, (p - Eigen::Vector2d(x, 0.0)).norm());
}

TEST(ShapingPlan, PathSpaceShapingKeepsTheCommandOnThePath) {
  const Scenario scenario =
      loadScenario(kSemicircle, {{"shaper.type", "zvdd"}, {"shaper.space", "path"}});
  const RunPlan plan(scenario);
  EXPECT_EQ(plan.shaper().space, "path");
  EXPECT_EQ(plan.shaper().scheme, "sequential");
  const trajectory::RigidArm arm({0.5, 0.5});
  Eigen::VectorXd angles(2), rates(2), accelerations(2);
  double largest = 0.0;
  double farthest_joint_space = 0.0;
  const Scenario joint_space = loadScenario(kSemicircle, {{"shaper.type", "zvdd"}});
  const RunPlan joint_plan(joint_space);
  for (int k = 0; k <= 5000; ++k) {
    const double t = 1e-3 * k;
    plan.command().evaluate(t, angles, rates, accelerations);
    largest = std::max(largest, distanceToThePapersPath(arm.tipPosition(angles)));
    joint_plan.command().evaluate(t, angles, rates, accelerations);
    farthest_joint_space =
        std::max(farthest_joint_space, distanceToThePapersPath(arm.tipPosition(angles)));
  }
  EXPECT_LT(largest, 1e-9);
  // The joint-space shaper, for contrast, cuts inside the arc by centimetres.
  EXPECT_GT(farthest_joint_space, 1e-2);
  // Each segment lasts its shaper's length longer, in turn: the motion ends later by their sum.
  double lengths = 0.0;
  for (const auto& frequencies : plan.shaper().part_frequencies_hz) {
    lengths +=
        shaping::designShaper("zvdd", frequencies.front(), plan.shaper().damping_ratio).length();
  }
  EXPECT_NEAR(plan.shaper().added_motion_time, lengths, 1e-12);
}

TEST(ShapingPlan, PathSpaceIsRefusedWhereItCannotHold) {
  // Overlapped parts would cross the corner between the arc and the line while moving.
  EXPECT_THROW(loadScenario(kSemicircle, {{"shaper.type", "zvdd"},
                                          {"shaper.space", "path"},
                                          {"shaper.scheme", "overlapped"}}),
               InputError);
  EXPECT_THROW(loadScenario(kSemicircle, {{"shaper.type", "zvdd"}, {"shaper.space", "tip"}}),
               InputError);
}

}  // namespace
}  // namespace flexarm
