// The paper's tracking study (study 2), measured from the simulations themselves: the rigid arm
// tracks better than the flexible one, and shaping lowers link 1's peak tip deflection and the
// residual vibration.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

#include "flexarm/pipeline/run.hpp"

namespace flexarm {
namespace {

Summary runPreset(const std::string& name) {
  const auto scenario = std::filesystem::path(FLEXARM_SOURCE_DIR) / "scenarios" / name;
  return runScenarioFile(scenario.string()).summary;
}

class TrackingStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rigid_ = new Summary(runPreset("semicircle_rigid.yaml"));
    flexible_ = new Summary(runPreset("semicircle_flexible.yaml"));
    shaped_ = new Summary(runPreset("semicircle_zvdd.yaml"));
  }
  static void TearDownTestSuite() {
    delete rigid_;
    delete flexible_;
    delete shaped_;
  }
  static Summary* rigid_;
  static Summary* flexible_;
  static Summary* shaped_;
};
Summary* TrackingStudy::rigid_ = nullptr;
Summary* TrackingStudy::flexible_ = nullptr;
Summary* TrackingStudy::shaped_ = nullptr;

TEST_F(TrackingStudy, AllRunsComplete) {
  EXPECT_TRUE(rigid_->complete);
  EXPECT_TRUE(flexible_->complete);
  EXPECT_TRUE(shaped_->complete);
  ASSERT_EQ(rigid_->tracking.size(), 2U);
  ASSERT_EQ(flexible_->tracking.size(), 2U);
}

TEST_F(TrackingStudy, RigidArmTracksBetterThanTheFlexibleOne) {
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT(rigid_->tracking[k].max_error_time_aligned,
              flexible_->tracking[k].max_error_time_aligned);
    EXPECT_LT(rigid_->tracking[k].max_error_to_path, flexible_->tracking[k].max_error_to_path);
  }
  EXPECT_EQ(rigid_->max_abs_tip_deflection.norm(), 0.0);
}

TEST_F(TrackingStudy, ShapingLowersLinkOnesPeakDeflectionAndTheResidualVibration) {
  EXPECT_LT(shaped_->max_abs_tip_deflection(0), flexible_->max_abs_tip_deflection(0));
  ASSERT_TRUE(shaped_->residual.measured);
  ASSERT_TRUE(flexible_->residual.measured);
  // Residual vibration: measured from when each command has come to rest.
  EXPECT_LT(shaped_->residual.max_abs_tip_deflection(0),
            flexible_->residual.max_abs_tip_deflection(0));
  EXPECT_LT(shaped_->residual.max_tip_distance, flexible_->residual.max_tip_distance);
  EXPECT_GT(shaped_->shaper.delay_s, 0.0);
}

}  // namespace
}  // namespace flexarm

namespace flexarm {
namespace {

TEST(ShaperSettings, AFixedFrequencyWithAutomaticDampingTakesTheModesDamping) {
  // A given frequency with `damping: auto` designs one fixed sequence at the mean damping ratio of
  // the first closed-loop mode along the path (this combination once crashed the summary).
  const auto scenario =
      std::filesystem::path(FLEXARM_SOURCE_DIR) / "scenarios" / "semicircle_zvdd.yaml";
  const Scenario loaded = loadScenario(
      scenario.string(), {{"shaper.frequency", "1.9"}, {"simulation.duration", "3.0"}});
  const Summary summary = runScenario(loaded).summary;
  ASSERT_TRUE(summary.complete);
  EXPECT_EQ(summary.shaper.frequency_hz, 1.9);
  EXPECT_EQ(summary.shaper.lowest_hz, 1.9);
  // The damping ratio of the paper's arm's first closed-loop mode is about 2 %.
  const double damping = summary.shaper.damping_ratio;
  EXPECT_GT(damping, 0.005);
  EXPECT_LT(damping, 0.05);
}

}  // namespace
}  // namespace flexarm
