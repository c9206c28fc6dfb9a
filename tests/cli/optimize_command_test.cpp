// `flexarm optimize` as a user runs it: a one-link joint move timed under a residual and a torque
// bound, the files the interface fixes, optimized.yaml rerun by `flexarm run` to the same figures;
// a scenario without an optimize block and limits no timing meets refused with one line naming
// the key, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/flexarm_command.hpp"

namespace flexarm {
namespace {

using testing::CommandTest;

class OptimizeCommand : public CommandTest {
 protected:
  std::filesystem::path writeScenario(const std::string& name, const std::string& optimize) {
    const auto path = scratch() / name;
    std::ofstream(path) << "arm:\n  links:\n"
                           "    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, "
                           "modes: 2, hub_inertia: 0.002, modal_damping: 0.01}\n"
                           "control: {kp: [60], kd: [4]}\n"
                           "trajectory:\n  start_theta: [0.0]\n  segments:\n"
                           "    - {type: joint, to: [1.0], duration: 1.0, timing: bang_bang}\n"
                           "simulation: {duration: 2.5, output_step: 0.002}\n"
                        << optimize;
    return path;
  }
};

TEST_F(OptimizeCommand, WritesARunnableOptimisedScenarioAndItsReport) {
  const auto scenario = writeScenario(
      "move.yaml",
      "optimize: {max_residual: 2.0e-3, max_torque: 1.5, band_points: 3, speed_values: 4}\n");
  const auto out = scratch() / "optimized";
  const auto result = flexarm("optimize '" + scenario.string() + "' -o '" + out.string() +
                              "' --no-figure --set optimize.frequency_band=0.05");
  ASSERT_EQ(result.status, 0) << result.err;
  for (const char* file : {"optimized.yaml", "optimize.json", "timeseries.csv", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  const auto report = nlohmann::json::parse(testing::readText(out / "optimize.json"));
  EXPECT_EQ(report["band"]["frequency_band"].get<double>(), 0.05);  // --set reached the block
  const double motion = report["motion_time"].get<double>();
  EXPECT_LT(motion, report["baseline"]["motion_time"].get<double>() + 1.0);
  for (const auto& value : report["constraints"]["max_residual"]["value"]) {
    EXPECT_LE(value.get<double>(), 2.0e-3);
  }
  const auto rerun = scratch() / "rerun";
  ASSERT_EQ(
      flexarm("run '" + (out / "optimized.yaml").string() + "' -o '" + rerun.string() + "' -q")
          .status,
      0);
  const auto summary = nlohmann::json::parse(testing::readText(rerun / "summary.json"));
  EXPECT_NEAR(summary["trajectory"]["motion_time"].get<double>(), motion, 1e-12);
  const auto& residuals = report["constraints"]["max_residual"]["value"];
  EXPECT_NEAR(summary["residual"]["max_tip_distance"].get<double>(),
              residuals[residuals.size() / 2].get<double>(), 1e-12);
}

TEST_F(OptimizeCommand, RefusesWithOneLineNamingTheKeyAndWritesNothing) {
  const auto out = scratch() / "refused";
  const auto plain = writeScenario("plain.yaml", "");
  auto result = flexarm("optimize '" + plain.string() + "' -o '" + out.string() + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("optimize: expected an optimize block"), std::string::npos)
      << result.err;
  const auto tight = writeScenario(
      "tight.yaml",
      "optimize: {max_residual: 2.0e-3, max_torque: 1.0e-3, band_points: 3, speed_values: 3}\n");
  result = flexarm("optimize '" + tight.string() + "' -o '" + out.string() + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("optimize.max_torque: no timing of this path was found"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace flexarm
