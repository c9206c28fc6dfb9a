// Absurd sizes are refused with one clear line before anything is allocated for them: a scenario
// text over 1 MiB (before it is parsed), an endless file, 10^6 links, 10^9 modes, 10^12 output
// rows, 10^4+ trajectory segments or control points. (The single-file cases are also in
// bad_scenarios/; these are the ones too large to keep as files.)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"

namespace flexarm {
namespace {

constexpr const char* kLink =
    "{length: 0.5, mass_per_length: 0.42, flexural_rigidity: 3.78, modes: 2}";

// The message parseScenario refuses `text` with (the test fails if it is accepted).
std::string refusal(const std::string& text) {
  try {
    (void)parseScenario(text, "big.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

std::string loadRefusal(const std::string& path) {
  try {
    (void)loadScenario(path);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << path << " accepted";
  return {};
}

TEST(ScenarioLimits, AMillionLinksAreRefusedBeforeTheyAreParsed) {
  // 78 MB of YAML: yaml-cpp would need some 4.5 GB and minutes to hold it.
  std::string text = "arm:\n  links:\n";
  for (int i = 0; i < 1000000; ++i) {
    text += "    - ";
    text += kLink;
    text += '\n';
  }
  text += "simulation: {duration: 1}\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(
      refusal(text),
      "big.yaml: the file is larger than 1 MiB (1048576 bytes), the most a scenario may have");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(ScenarioLimits, ManyLinksUnderTheSizeLimitAreCountedBeforeTheyAreRead) {
  // 300 000 links by alias fit in 1 MiB; the count is checked before one link is read.
  std::string text = "arm:\n  links: [&l " + std::string(kLink);
  for (int i = 1; i < 300000; ++i) {
    text += ",*l";
  }
  text += "]\nsimulation: {duration: 1}\n";
  ASSERT_LT(text.size(), std::size_t{1} << 20);
  EXPECT_EQ(refusal(text), "big.yaml: arm.links: expected at most 100 links, got a list of 300000");
}

TEST(ScenarioLimits, ABillionModesAndATrillionRowsAreRefused) {
  const std::string arm = "arm: {links: [" + std::string(kLink) + "]}\n";
  EXPECT_EQ(refusal("arm: {links: [{length: 0.5, mass_per_length: 0.42, flexural_rigidity: 3.78, "
                    "modes: 1000000000}]}\n"),
            "big.yaml: arm.links[0].modes: expected an integer from 0 to 12, got '1000000000' "
            "(arm.links[0] is link 1)");
  EXPECT_EQ(refusal(arm + "simulation: {duration: 1e6, output_step: 1e-6}\n"),
            "big.yaml: simulation.output_step: expected at most 1e+08 output rows "
            "(duration / output_step), got 1e+12");
}

TEST(ScenarioLimits, TenThousandAndOneSegmentsOrControlPointsAreRefused) {
  const std::string head = "arm: {links: [" + std::string(kLink) + ", " + kLink +
                           "]}\n"
                           "control: {kp: [200, 200], kd: [10, 10]}\nsimulation: {duration: 1}\n"
                           "trajectory:\n  start: [0.9, 0.0]\n  segments:\n";
  std::string segments;
  for (int i = 0; i < 10001; ++i) {
    segments += "    - {type: line, to: [0.8, 0], duration: 1}\n";
  }
  EXPECT_EQ(refusal(head + segments),
            "big.yaml: trajectory.segments: expected at most 10000 segments, got a list of 10001");
  std::string points = "    - {type: bspline, degree: 3, duration: 1, control_points: [";
  for (int i = 0; i < 10001; ++i) {
    points += i == 0 ? "[0.9, 0]" : ",[0.8,0]";
  }
  points += "]}\n";
  EXPECT_EQ(refusal(head + points),
            "big.yaml: trajectory.segments[0].control_points: expected at most 10000 points, got a "
            "list of 10001 (trajectory.segments[0] is segment 1)");
}

TEST(ScenarioLimits, AnEndlessFileIsRefusedNotReadForever) {
  EXPECT_EQ(
      loadRefusal("/dev/zero"),
      "/dev/zero: the file is larger than 1 MiB (1048576 bytes), the most a scenario may have");
}

TEST(ScenarioLimits, AFolderIsNotAScenario) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(loadRefusal(folder), folder + ": cannot open the scenario file");
}

}  // namespace
}  // namespace flexarm
