// The frequency tables of the study "beyond the paper's assumptions", computed from the shipped
// manifest: every computed frequency stands within the bounds of the reference beside it
// (the classical rotating-beam values, the exact and the published De Luca–Siciliano values), and
// a manifest that misspells a key is refused naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "flexarm/common/error.hpp"
#include "flexarm/studies/modal_tables.hpp"
#include "flexarm/studies/study.hpp"

namespace flexarm {
namespace {

namespace fs = std::filesystem;
const fs::path kData = FLEXARM_SOURCE_DIR;

const StudySpec& beyondStudy() {
  static const StudySpec study = loadStudy(kData / "scenarios" / "studies" / "12_beyond.yaml");
  return study;
}

// Pairs (computed, reference) of a table row; the reference columns follow their frequency.
std::vector<std::pair<nlohmann::ordered_json, double>> pairs(const nlohmann::ordered_json& table,
                                                             const nlohmann::ordered_json& row) {
  std::vector<std::pair<nlohmann::ordered_json, double>> out;
  for (std::size_t c = 1; c + 1 < row.size(); ++c) {
    if (table["columns"][c + 1].get<std::string>().rfind('f', 0) != 0 && !row[c + 1].is_null()) {
      out.emplace_back(row[c], row[c + 1].get<double>());
      ++c;
    }
  }
  return out;
}

TEST(BeyondStudy, TheStiffenedRotatingBeamHasTheClassicalFrequencies) {
  ASSERT_EQ(beyondStudy().modal_tables.size(), 3U);
  const nlohmann::ordered_json table = computeModalTable(beyondStudy().modal_tables[0]);
  int checked = 0;
  for (const auto& row : table["rows"]) {
    const std::string label = row[0].get<std::string>();
    for (const auto& [computed, reference] : pairs(table, row)) {
      if (label.find("stiffened") != std::string::npos) {
        ASSERT_FALSE(computed.is_null()) << label;
        EXPECT_NEAR(computed.get<double>(), reference, 0.01 * reference) << label;
        ++checked;
      } else if (label.find("gamma 4") != std::string::npos ||
                 label.find("gamma 5") != std::string::npos) {
        EXPECT_TRUE(computed.is_null()) << label << ": the paper's model buckles past 3.516";
      }
    }
  }
  EXPECT_EQ(checked, 6);
  EXPECT_NE(table["note"].get<std::string>().find("gamma 4, paper's model: unstable"),
            std::string::npos);
}

TEST(BeyondStudy, TwoClampedMassModesPerLinkReachTheDeLucaSicilianoFrequencies) {
  const nlohmann::ordered_json held = computeModalTable(beyondStudy().modal_tables[1]);
  bool found = false;
  for (const auto& row : held["rows"]) {
    if (row[0] == "clamped-mass, 2 modes per link") {
      found = true;
      for (const auto& [computed, exact] : pairs(held, row)) {
        EXPECT_NEAR(computed.get<double>(), exact, 0.02 * exact);
      }
    }
  }
  EXPECT_TRUE(found);
  const nlohmann::ordered_json links = computeModalTable(beyondStudy().modal_tables[2]);
  ASSERT_EQ(links["rows"].size(), 1U);
  const auto published = pairs(links, links["rows"][0]);
  ASSERT_EQ(published.size(), 4U);
  for (const auto& [computed, value] : published) {
    EXPECT_NEAR(computed.get<double>(), value, 0.005 * value);
  }
}

TEST(BeyondStudy, AMisspeltModalTableKeyIsRefusedNamingIt) {
  const fs::path folder = fs::temp_directory_path() / "flexarm_modal_tables_test";
  fs::create_directories(folder);
  const fs::path manifest = folder / "bad.yaml";
  std::ofstream(manifest) << "name: bad\ntitle: bad\nruns:\n"
                             "  - {name: a, scenario: "
                          << (kData / "scenarios" / "spin_up.yaml").string()
                          << "}\nmodal_tables:\n  - title: t\n    rows:\n"
                             "      - {label: x, scenario: s.yaml, analysis: spinning}\n";
  try {
    (void)loadStudy(manifest);
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("modal_tables[0].rows[0].analysis"), std::string::npos)
        << error.what();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace flexarm
