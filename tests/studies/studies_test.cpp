// The shipped study manifests: each reads, and every column of its runs table names a figure a
// run has (pipeline/figures.hpp), so that study tables, results.csv and summary.json speak of
// the same figures by the same names. (The paper's values and the comparison with it are the
// report's, python/flexarm/report, tested in python/tests/test_paper.py.)
#include <gtest/gtest.h>

#include <filesystem>

#include "flexarm/pipeline/figures.hpp"
#include "flexarm/studies/study.hpp"

namespace flexarm {
namespace {

namespace fs = std::filesystem;

TEST(Studies, EveryColumnOfAShippedStudyNamesAFigure) {
  const std::vector<StudySpec> studies =
      loadStudies(fs::path(FLEXARM_SOURCE_DIR) / "scenarios" / "studies");
  ASSERT_GE(studies.size(), 12U);
  int columns = 0;
  for (const StudySpec& study : studies) {
    for (const std::string& name : study.columns) {
      EXPECT_TRUE(figureColumn(name).has_value()) << study.name << ": " << name;
      ++columns;
    }
  }
  EXPECT_GT(columns, 50);
}

}  // namespace
}  // namespace flexarm
