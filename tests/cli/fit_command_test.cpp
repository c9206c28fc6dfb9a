// `flexarm fit` as a user runs it: a measured time series of an arm whose first link is 8 % softer
// than the scenario says and which carries a payload the scenario does not have, fitted back; the
// files the interface fixes; bad data refused with one line and nothing written. The shaper has a
// given frequency, so that the truth's run received the command the nominal scenario describes
// (with `auto` it would follow the truth's own modes, not the command the experiment sent).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/flexarm_command.hpp"

namespace flexarm {
namespace {

using testing::CommandTest;

class FitCommand : public CommandTest {
 protected:
  // The experiment as the user describes it (the nominal arm), and the truth that made the data.
  std::filesystem::path writeScenario(const std::string& name, double ei, double payload) {
    const auto path = scratch() / name;
    std::ofstream(path) << "arm:\n  links:\n"
                           "    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: "
                        << ei
                        << ", modes: 2, hub_inertia: 0.002, modal_damping: 0.01}\n"
                           "    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, "
                           "modes: 2, hub_inertia: 0.001, modal_damping: 0.01}\n"
                           "  payload: {mass: "
                        << payload
                        << "}\ntrajectory:\n  start: [0.9, 0.0]\n  segments:\n"
                           "    - {type: line, to: [0.75, 0.15], duration: 1.0, timing: "
                           "bang_bang}\ncontrol: {kp: [60, 40], kd: [4, 2]}\n"
                           "shaper: {type: zvdd, frequency: 1.9, damping: 0.02}\n"
                           "simulation: {duration: 2.5, output_step: 0.005}\n";
    return path;
  }
};

TEST_F(FitCommand, FitsTheArmBackAndWritesFitJsonAndARunnableFittedYaml) {
  // The truth's data: its own run's tip deflections (noise-free: the fit must land on it).
  const auto truth = writeScenario("truth.yaml", 3.4776, 0.05);
  const auto truth_out = scratch() / "truth";
  ASSERT_EQ(flexarm("run '" + truth.string() + "' -o '" + truth_out.string() + "' -q").status, 0);
  std::stringstream csv(testing::readText(truth_out / "timeseries.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = testing::splitCsvLine(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const auto data = scratch() / "measured.csv";
  {
    std::ofstream out(data);
    out << "t,tip_deflection_1,tip_deflection_2\n";
    while (std::getline(csv, line)) {
      const std::vector<std::string> cells = testing::splitCsvLine(line);
      out << cells[column("t")] << "," << cells[column("tip_deflection_1")] << ","
          << cells[column("tip_deflection_2")] << "\n";
    }
  }
  const auto nominal = writeScenario("nominal.yaml", 3.78, 0.0);
  const auto out = scratch() / "fit";
  const auto result =
      flexarm("fit '" + nominal.string() + "' --data '" + data.string() +
              "' --parameters 'arm.links[0].flexural_rigidity,arm.payload.mass' -o '" +
              out.string() + "' --no-figure");
  ASSERT_EQ(result.status, 0) << result.err << result.out;
  const auto fit = nlohmann::json::parse(testing::readText(out / "fit.json"));
  EXPECT_EQ(fit["converged"], true);
  const auto& ei = fit["parameters"]["arm.links[0].flexural_rigidity"];
  EXPECT_NEAR(ei["value"].get<double>(), 3.4776, 3.4776 * 1e-5);
  EXPECT_EQ(ei["initial"].get<double>(), 3.78);
  EXPECT_TRUE(ei["std"].is_number());
  EXPECT_NEAR(fit["parameters"]["arm.payload.mass"]["value"].get<double>(), 0.05, 0.05 * 1e-5);
  EXPECT_TRUE(fit["residual_rms"]["tip_deflection_1"].is_number());
  EXPECT_TRUE(fit["residual_rms"]["tip_deflection_2"].is_number());
  // fitted.yaml runs as it is, and is the fitted run.
  const auto rerun = scratch() / "rerun";
  ASSERT_EQ(
      flexarm("run '" + (out / "fitted.yaml").string() + "' -o '" + rerun.string() + "' -q").status,
      0);
  EXPECT_EQ(testing::readText(rerun / "timeseries.csv"), testing::readText(out / "timeseries.csv"));
  EXPECT_NE(result.out.find("arm.links[0].flexural_rigidity = 3.4776"), std::string::npos)
      << result.out;
}

// The paper's Table 1 (0 g rows) by the two links' moduli: every row's measured and fitted value in
// fit.json, and the moduli reported inseparable (four frequencies of one arm in four
// configurations nearly fix one combination of the two).
TEST_F(FitCommand, FitsNaturalFrequenciesAndListsEachRow) {
  const auto frequencies = scratch() / "table1_0g.csv";
  {
    std::ofstream out(frequencies);
    std::stringstream table(testing::readText(source("scenarios/studies/table1_frequencies.csv")));
    std::string line;
    int kept = 0;
    while (std::getline(table, line)) {
      const bool header = line.rfind("label,", 0) == 0;
      const bool zero_grams = line.find(",0.0,1,") != std::string::npos;
      if (header || zero_grams) {
        out << line << "\n";
        kept += zero_grams ? 1 : 0;
      }
    }
    ASSERT_EQ(kept, 4);
  }
  const auto out = scratch() / "table1";
  const auto result =
      flexarm("fit '" + source("scenarios/semicircle_flexible.yaml").string() +
              "' --frequencies '" + frequencies.string() +
              "' --parameters 'arm.links[0].youngs_modulus,arm.links[1].youngs_modulus' -o '" +
              out.string() + "'");
  ASSERT_EQ(result.status, 0) << result.err << result.out;
  const auto fit = nlohmann::json::parse(testing::readText(out / "fit.json"));
  ASSERT_EQ(fit["frequencies"].size(), 4U);
  for (const auto& row : fit["frequencies"]) {
    // Within 0.2 Hz of the paper's: a stiffer arm meets the level and the path's trend at 0 g.
    EXPECT_NEAR(row["model_hz"].get<double>(), row["measured_hz"].get<double>(), 0.2) << row;
  }
  EXPECT_TRUE(fit["residual_rms"]["frequency_hz"].is_number());
  EXPECT_FALSE(fit["unidentified"].empty());
  EXPECT_TRUE(std::filesystem::exists(out / "fitted.yaml"));
  EXPECT_FALSE(std::filesystem::exists(out / "timeseries.csv"));  // no time series was fitted
}

TEST_F(FitCommand, BadDataExitsOneWithOneLineAndWritesNothing) {
  const auto scenario = writeScenario("nominal.yaml", 3.78, 0.0);
  const auto data = scratch() / "bad.csv";
  std::ofstream(data) << "t,tip_deflection_1\n0,0\n0.1,nan\n";
  const auto out = scratch() / "never";
  const auto result = flexarm("fit '" + scenario.string() + "' --data '" + data.string() +
                              "' --parameters 'arm.payload.mass' -o '" + out.string() + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find("bad.csv: line 3: tip_deflection_1: expected a finite number, got "
                            "'nan'"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(flexarm("fit '" + scenario.string() + "' --parameters arm.payload.mass -o x").status,
            2);  // neither --data nor --frequencies
}

}  // namespace
}  // namespace flexarm
