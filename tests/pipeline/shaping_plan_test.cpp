// What a scenario's shaper block builds: the paper's procedure (sequential parts at its own
// frequencies) adds exactly the two shaper lengths the paper quotes as its "time delay", and a
// shaper of two modes is exactly the convolution of the two one-mode shapers on every part.
#include <gtest/gtest.h>

#include <filesystem>

#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/shaping/shapers.hpp"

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
  EXPECT_NEAR(plan.shaper.added_motion_time, 0.6966, 0.5e-3);
  // It is the two lengths, 1.5 damped periods each.
  const double first = shaping::designShaper("zvdd", 3.6139, 0.025).length();
  const double second = shaping::designShaper("zvdd", 5.3319, 0.025).length();
  EXPECT_NEAR(plan.shaper.added_motion_time, first + second, 1e-12);
  EXPECT_EQ(plan.shaper.scheme, "sequential");
}

TEST(ShapingPlan, TwoModesAreTheConvolutionOfTheOneModeShapers) {
  const Scenario scenario =
      loadScenario(kSemicircle, {{"shaper.type", "zvd"},
                                 {"shaper.modes", "[1, 2]"},
                                 {"shaper.frequency", "[[1.8, 9.1], [2.1, 9.6]]"},
                                 {"shaper.damping", "0.02"}});
  const RunPlan plan(scenario);
  const auto* shaped = dynamic_cast<const ShapedJointCommand*>(plan.command.get());
  ASSERT_NE(shaped, nullptr);
  ASSERT_EQ(shaped->pieces().size(), 2U);
  const double frequencies[2][2] = {{1.8, 9.1}, {2.1, 9.6}};
  for (std::size_t part = 0; part < 2; ++part) {
    const shaping::ImpulseSequence expected =
        shaping::convolve(shaping::designShaper("zvd", frequencies[part][0], 0.02),
                          shaping::designShaper("zvd", frequencies[part][1], 0.02));
    const shaping::ImpulseSequence& actual = shaped->pieces()[part].sequence;
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
      EXPECT_EQ(actual.amplitudes[i], expected.amplitudes[i]);
      EXPECT_EQ(actual.times[i], expected.times[i]);
    }
  }
}

}  // namespace
}  // namespace flexarm
