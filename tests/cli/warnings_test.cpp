// Well-formed scenarios that probably do not say what was meant (suspicious_scenarios/): each runs,
// prints the warning its first comment ("# warns: ...") announces as one "flexarm: warning: FILE:"
// line on stderr and lists it in summary.json; with --strict each is an error (exit status 1) and
// nothing is written. The shipped scenarios give no warning.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/corpus.hpp"
#include "support/flexarm_command.hpp"

namespace flexarm {
namespace {

using testing::CommandTest;

class Warnings : public CommandTest {};

std::string announced(const std::filesystem::path& file) {
  return testing::announcedLine(file, "# warns: ");
}

TEST_F(Warnings, EverySuspiciousScenarioWarnsAndStrictRefusesIt) {
  const auto corpus = source("tests/cli/suspicious_scenarios");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    if (entry.path().extension() != ".yaml") {
      continue;
    }
    ++files;
    const std::string file = entry.path().string();
    const std::string expected = announced(entry.path());
    ASSERT_FALSE(expected.empty()) << file << " has no '# warns:' line";
    const auto out = scratch() / entry.path().stem();
    const auto run = flexarm("run '" + file + "' -o '" + out.string() + "' -q");
    EXPECT_EQ(run.status, 0) << file << ": " << run.err;
    bool printed = false;
    std::stringstream lines(run.err);
    for (std::string line; std::getline(lines, line);) {
      EXPECT_EQ(line.rfind("flexarm: warning: " + file + ": ", 0), 0U) << line;
      printed = printed || line.find(expected) != std::string::npos;
    }
    EXPECT_TRUE(printed) << file << "\n  expected: " << expected << "\n  got: " << run.err;
    const auto summary = nlohmann::json::parse(testing::readText(out / "summary.json"));
    bool listed = false;
    for (const auto& warning : summary["warnings"]) {
      listed = listed || warning.get<std::string>().find(expected) != std::string::npos;
    }
    EXPECT_TRUE(listed) << file << ": not in summary.json";

    const auto strict_out = scratch() / (entry.path().stem().string() + "_strict");
    const auto strict = flexarm("run '" + file + "' -o '" + strict_out.string() + "' --strict");
    EXPECT_EQ(strict.status, 1) << file;
    EXPECT_EQ(strict.err.rfind("flexarm: " + file + ": ", 0), 0U) << strict.err;
    EXPECT_FALSE(std::filesystem::exists(strict_out)) << file;
  }
  EXPECT_GE(files, 20);
}

TEST_F(Warnings, TheShippedScenariosGiveNone) {
  for (const char* name :
       {"semicircle_flexible", "semicircle_zvdd", "semicircle_rigid", "semicircle_lqr", "bspline1",
        "bspline2", "free_fall_validation", "paper_arm", "spin_up"}) {
    const auto scenario = source(std::string("scenarios/") + name + ".yaml");
    const auto out = scratch() / name;
    const auto run = flexarm("run '" + scenario.string() + "' -o '" + out.string() + "' -q");
    EXPECT_EQ(run.status, 0) << name << ": " << run.err;
    EXPECT_EQ(run.err, "") << name;
    EXPECT_TRUE(nlohmann::json::parse(testing::readText(out / "summary.json"))["warnings"].empty())
        << name;
  }
}

}  // namespace
}  // namespace flexarm
