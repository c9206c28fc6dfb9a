// flexarm's held-arm frequencies against the exact frame solution (tests/support/exact_frame.hpp):
// with four clamped-mass modes per link the De Luca–Siciliano arm bent at 45 degrees and the
// paper's arm at the points P1–P4 of its path, with and without a payload, are within 0.5 % of
// the exact frequencies and never below them (a Rayleigh–Ritz bound); and every number of
// docs/model.md's table "The held arm against an exact frame solution" is what the models give,
// to the digits it prints. FLEXARM_PRINT_HELD_ARM_TABLE=1 prints that table afresh.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "support/exact_frame.hpp"

namespace flexarm {
namespace {

using testing::ExactFrame;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const std::string kSource = FLEXARM_SOURCE_DIR;

struct PathPoint {
  const char* name;
  double x, y;
};
// The points of the paper's Table 1 (scenarios/studies/4_frequencies.yaml): the start of the arc,
// the arc at 45 degrees, the end of the arc, the middle of the line.
constexpr std::array<PathPoint, 4> kPoints{{{"P1", 0.9, 0.0},
                                            {"P2", 0.8560660171779821, 0.10606601717798213},
                                            {"P3", 0.6, 0.0},
                                            {"P4", 0.75, 0.0}}};
constexpr std::array<double, 2> kPayloads{0.0, 0.1};

// The hub angles of the two 0.5 m links that put the tip at (x, y), elbow up (theta_2 < 0).
Eigen::Vector2d elbowUp(double x, double y) {
  const double l1 = 0.5, l2 = 0.5;
  const double c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  const double theta2 = -std::acos(c2);
  const double theta1 =
      std::atan2(y, x) - std::atan2(l2 * std::sin(theta2), l1 + l2 * std::cos(theta2));
  return {theta1, theta2};
}

ArmParameters withModes(ArmParameters arm, int modes, ModeShapes shapes) {
  for (LinkParameters& link : arm.links) {
    link.modes = modes;
    link.mode_shapes = shapes;
  }
  return arm;
}

// flexarm's held frequencies, Hz.
std::vector<double> flexarmHz(const ArmParameters& arm, const Eigen::Vector2d& angles, int count) {
  const Model model = Model::build(arm);
  Workspace ws(model);
  const Eigen::VectorXd omega = clampedFrequencies(model, ws, angles);
  std::vector<double> hz;
  for (int k = 0; k < count; ++k) {
    hz.push_back(omega(k) / kTwoPi);
  }
  return hz;
}

std::vector<double> exactHz(const ArmParameters& arm, const Eigen::Vector2d& angles, int count) {
  std::vector<double> hz = ExactFrame::heldArm(arm, angles).frequencies(count);
  for (double& f : hz) {
    f /= kTwoPi;
  }
  return hz;
}

ArmParameters paperArm(double payload) {
  ArmParameters arm = loadScenario(kSource + "/scenarios/paper_arm.yaml").arm;
  arm.payload.mass = payload;
  return arm;
}

// Checks that four clamped-mass modes per link bound the exact frequencies from above within
// `tolerance`, and returns the largest relative error.
double worstFourModeError(const ArmParameters& arm, const Eigen::Vector2d& angles, double tolerance,
                          const std::string& what) {
  const std::vector<double> exact = exactHz(arm, angles, 4);
  const std::vector<double> ritz =
      flexarmHz(withModes(arm, 4, ModeShapes::kClampedMass), angles, 4);
  double worst = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const double error = ritz[k] / exact[k] - 1;
    EXPECT_LT(std::abs(error), tolerance) << what << ", f" << k + 1;
    // Rayleigh–Ritz: never below, to round-off (the eigensolver's, some 1e-13 relative).
    EXPECT_GE(error, -1e-11) << what << ", f" << k + 1;
    worst = std::max(worst, std::abs(error));
  }
  return worst;
}

TEST(HeldArmAgainstTheExactFrame, FourClampedMassModesGiveTheDeLucaSicilianoArmBentAt45Degrees) {
  const ArmParameters arm = loadScenario(kSource + "/scenarios/de_luca_siciliano.yaml").arm;
  const double worst =
      worstFourModeError(arm, Eigen::Vector2d(0.0, std::numbers::pi / 4), 0.005, "De Luca");
  RecordProperty("worst_relative_error", std::to_string(worst));
  // What is reached (docs/model.md), with a margin of a third.
  EXPECT_LT(worst, 4e-5);
}

TEST(HeldArmAgainstTheExactFrame,
     FourClampedMassModesGiveThePapersArmAtP1ToP4WithAndWithoutPayload) {
  double worst = 0.0;
  for (const double payload : kPayloads) {
    for (const PathPoint& point : kPoints) {
      worst = std::max(
          worst,
          worstFourModeError(paperArm(payload), elbowUp(point.x, point.y), 0.005,
                             std::string(point.name) + ", payload " + std::to_string(payload)));
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  EXPECT_LT(worst, 3e-3);
}

// ---- The table of docs/model.md ----------------------------------------------------------------

// A number printed with `significant` digits.
std::string significant(double value, int digits) {
  const int magnitude =
      value == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(value))));
  const int decimals = std::max(0, digits - 1 - magnitude);
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%.*f", decimals, value);
  return text.data();
}

// A relative error as the table prints it: a signed percentage, two significant digits.
std::string percent(double relative) {
  const std::string magnitude = significant(std::abs(100 * relative), 2);
  return std::string(relative < 0 ? "−" : "+") + magnitude + " %";
}

struct TableRow {
  std::string point;
  double payload_g;
  int mode;
  double exact, free2, mass2, mass4;  // Hz
};

std::vector<TableRow> computeTable() {
  std::vector<TableRow> rows;
  for (const double payload : kPayloads) {
    for (const PathPoint& point : kPoints) {
      const ArmParameters arm = paperArm(payload);
      const Eigen::Vector2d angles = elbowUp(point.x, point.y);
      const std::vector<double> exact = exactHz(arm, angles, 4);
      const std::vector<double> free2 =
          flexarmHz(withModes(arm, 2, ModeShapes::kClampedFree), angles, 4);
      const std::vector<double> mass2 =
          flexarmHz(withModes(arm, 2, ModeShapes::kClampedMass), angles, 4);
      const std::vector<double> mass4 =
          flexarmHz(withModes(arm, 4, ModeShapes::kClampedMass), angles, 4);
      for (std::size_t k = 0; k < 4; ++k) {
        rows.push_back({point.name, 1000 * payload, static_cast<int>(k) + 1, exact[k], free2[k],
                        mass2[k], mass4[k]});
      }
    }
  }
  return rows;
}

std::string cell(double value, double exact) {
  return significant(value, 5) + " (" + percent(value / exact - 1) + ")";
}

std::string markdownRow(const TableRow& row) {
  return "| " + row.point + " | " + significant(row.payload_g, 1) + " | f" +
         std::to_string(row.mode) + " | " + significant(row.exact, 5) + " | " +
         cell(row.free2, row.exact) + " | " + cell(row.mass2, row.exact) + " | " +
         cell(row.mass4, row.exact) + " |";
}

// The rows of the table under `heading` in docs/model.md, each split into its cells.
std::vector<std::vector<std::string>> documentedTable(const std::string& heading) {
  std::ifstream file(kSource + "/docs/model.md");
  std::string line;
  bool in_section = false;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(file, line)) {
    if (line.rfind("#", 0) == 0) {
      in_section = line.find(heading) != std::string::npos;
      continue;
    }
    if (!in_section || line.rfind("| P", 0) != 0) {
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream stream(line.substr(1));
    std::string text;
    while (std::getline(stream, text, '|')) {
      const auto begin = text.find_first_not_of(' '), end = text.find_last_not_of(' ');
      if (begin != std::string::npos) {
        cells.push_back(text.substr(begin, end - begin + 1));
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(HeldArmAgainstTheExactFrame, TheDocumentedTableIsWhatTheModelsGiveToItsPrintedDigits) {
  const std::vector<TableRow> computed = computeTable();
  if (std::getenv("FLEXARM_PRINT_HELD_ARM_TABLE") != nullptr) {
    for (const TableRow& row : computed) {
      std::printf("%s\n", markdownRow(row).c_str());
    }
  }
  const std::vector<std::vector<std::string>> documented =
      documentedTable("The held arm against an exact frame solution");
  ASSERT_EQ(documented.size(), computed.size()) << "rows of the table in docs/model.md";
  for (std::size_t r = 0; r < computed.size(); ++r) {
    // Printed with the same formatter, each cell equals the documented one: every frequency to
    // its five digits and every error to its two (the exact column against an independent
    // solution, the errors against it).
    std::stringstream expected(markdownRow(computed[r]).substr(1));
    std::vector<std::string> cells;
    std::string text;
    while (std::getline(expected, text, '|')) {
      const auto begin = text.find_first_not_of(' '), end = text.find_last_not_of(' ');
      if (begin != std::string::npos) {
        cells.push_back(text.substr(begin, end - begin + 1));
      }
    }
    EXPECT_EQ(documented[r], cells) << "row " << r + 1;
  }
}

}  // namespace
}  // namespace flexarm
