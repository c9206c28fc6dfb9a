// The shipped studies and the paper's values: every figure the paper gives names a run and a
// column that exist; the comparison's numbers are what the physics and the shaper code give (the
// delay identity, the payload convexity bound, the arm calibrated to the paper's frequency).
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flexarm/shaping/designs.hpp"
#include "flexarm/studies/paper_values.hpp"
#include "flexarm/studies/study.hpp"

namespace flexarm {
namespace {

namespace fs = std::filesystem;
const fs::path kData = FLEXARM_SOURCE_DIR;

TEST(PaperValues, EveryFigureNamesARunAndAColumnOfAShippedStudy) {
  const std::vector<StudySpec> studies = loadStudies(kData / "scenarios" / "studies");
  const PaperValues paper = loadPaperValues(kData / "scenarios" / "paper_values.yaml");
  ASSERT_FALSE(paper.runs.empty());
  for (const auto& [key, figures] : paper.runs) {
    const std::string study_name = key.substr(0, key.find('/'));
    const std::string run_name = key.substr(key.find('/') + 1);
    const auto study = std::find_if(studies.begin(), studies.end(),
                                    [&](const StudySpec& s) { return s.name == study_name; });
    ASSERT_NE(study, studies.end()) << key;
    EXPECT_TRUE(std::any_of(study->runs.begin(), study->runs.end(), [&](const StudyRun& run) {
      return run.name == run_name;
    })) << key;
    for (const auto& [column, figure] : figures) {
      EXPECT_NE(std::find(study->columns.begin(), study->columns.end(), column),
                study->columns.end())
          << key << ": " << column << " is not a column of study " << study_name;
    }
  }
  // Table 1, three payloads at four points, with the shaper's damping.
  ASSERT_EQ(paper.frequencies.size(), 3U);
  EXPECT_EQ(paper.points.size(), 4U);
  EXPECT_EQ(paper.shaper_damping_ratio, 0.025);
}

class Comparison : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    output_ = new fs::path(fs::temp_directory_path() /
                           ("flexarm-studies-test-" + std::to_string(::getpid())));
    ReproduceOptions options;
    options.output = *output_;
    options.data = kData;
    options.threads = 2;
    options.only = {"semicircle", "frequencies", "paper_shaper", "calibrated", "path_shaping"};
    std::ostringstream log;
    const ReproduceResult result = reproduce(options, log);
    ASSERT_EQ(result.failed, 0) << log.str();
    std::ifstream stream(*output_ / "paper_comparison" / "study.json");
    section_ = new nlohmann::json(nlohmann::json::parse(stream));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*output_);
    delete output_;
    delete section_;
  }
  static const nlohmann::json& tableTitled(const std::string& start) {
    for (const auto& table : (*section_)["tables"]) {
      if (table["title"].get<std::string>().rfind(start, 0) == 0) {
        return table;
      }
    }
    throw std::runtime_error("no table " + start);
  }
  static fs::path* output_;
  static nlohmann::json* section_;
};
fs::path* Comparison::output_ = nullptr;
nlohmann::json* Comparison::section_ = nullptr;

TEST_F(Comparison, ThePapersDelayIsTheTwoShaperLengthsAndFlexarmsSequentialSchemeAddsIt) {
  const auto& rows = tableTitled("The paper's time delay")["rows"];
  const double first = shaping::designShaper("zvdd", 3.6139, 0.025).length();
  const double second = shaping::designShaper("zvdd", 5.3319, 0.025).length();
  // 1.5 damped periods each: 1.5 / (f sqrt(1 - ζ²)).
  EXPECT_NEAR(first, 1.5 / (3.6139 * std::sqrt(1.0 - 0.025 * 0.025)), 1e-12);
  EXPECT_NEAR(rows[2][1].get<double>(), first + second, 1e-12);
  EXPECT_NEAR(rows[2][1].get<double>(), 0.6966, 0.5e-3);
  EXPECT_NEAR(rows[4][1].get<double>(), 0.6966, 0.5e-3);  // the run of study 9
}

TEST_F(Comparison, FlexarmsPayloadTrendObeysTheConvexityBoundAndThePapersDoesNot) {
  for (const auto& row : tableTitled("The payload trend")["rows"]) {
    EXPECT_GE(row[1].get<double>(), 4.0) << row[0];
    EXPECT_LT(row[2].get<double>(), 4.0) << row[0];
  }
}

TEST_F(Comparison, TheCalibratedArmHasThePapersFirstFrequencyAtP1) {
  const auto& rows = tableTitled("Arms that vibrate")["rows"];
  EXPECT_NEAR(rows[1][1].get<double>(), 3.6139, 1e-4);
  // And deflects less than a third of the stated arm (which is what the study shows).
  EXPECT_LT(rows[1][2].get<double>(), rows[0][2].get<double>() / 3.0);
}

}  // namespace
}  // namespace flexarm
