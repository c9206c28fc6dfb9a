// `flexarm run` and `flexarm modes` as a user runs them: the files and columns the interface
// fixes, the JSON, and refusals of bad input that leave nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/flexarm_command.hpp"

namespace flexarm {
namespace {

using testing::CommandTest;

class RunCommand : public CommandTest {};

using testing::splitCsvLine;

TEST_F(RunCommand, WritesTheTimeseriesAndSummaryTheInterfaceFixes) {
  const auto out = scratch() / "ff";
  const auto result = flexarm("run '" + source("scenarios/free_fall_validation.yaml").string() +
                              "' -o '" + out.string() + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  std::stringstream csv(testing::readText(out / "timeseries.csv"));
  std::string header;
  std::getline(csv, header);
  // The columns docs/interface.md fixes, in its order, then the later ones (the modal rates, the
  // root moments of the two links, which have no thickness given, and the tip's acceleration).
  EXPECT_EQ(
      header,
      "t,theta_1,theta_2,dtheta_1,dtheta_2,tip_deflection_1,tip_deflection_2,x,y,torque_1,torque_2,"
      "d_1_1,d_1_2,d_2_1,d_2_2,dd_1_1,dd_1_2,dd_2_1,dd_2_2,root_moment_1,root_moment_2,"
      "tip_acceleration_x,tip_acceleration_y");
  std::string line;
  int rows = 0;
  std::vector<std::string> first, last;
  while (std::getline(csv, line)) {
    (rows == 0 ? first : last) = splitCsvLine(line);
    ++rows;
  }
  EXPECT_EQ(rows, 5001);  // 5 s at 1 ms, t = 0 included
  ASSERT_EQ(first.size(), 23U);
  EXPECT_DOUBLE_EQ(std::stod(first[0]), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(first[1]), -M_PI / 2);
  EXPECT_DOUBLE_EQ(std::stod(first[2]), 5 * M_PI / 180);
  // The tip of the straight arm hanging from (-90, 5) deg.
  EXPECT_NEAR(std::stod(first[7]), std::sin(5 * M_PI / 180), 1e-12);
  EXPECT_NEAR(std::stod(first[8]), -1 - std::cos(5 * M_PI / 180), 1e-12);
  EXPECT_DOUBLE_EQ(std::stod(last[0]), 5.0);

  const auto summary = nlohmann::json::parse(testing::readText(out / "summary.json"));
  EXPECT_EQ(summary["complete"], true);
  ASSERT_EQ(summary["max_abs_tip_deflection"].size(), 2U);
  EXPECT_GT(summary["max_abs_tip_deflection"][0].get<double>(), 0.0);
  EXPECT_EQ(summary["max_abs_tip_deflection_1"], summary["max_abs_tip_deflection"][0]);
}

TEST_F(RunCommand, BadScenarioExitsOneWithOneLineAndWritesNothing) {
  const auto out = scratch() / "never";
  const auto result =
      flexarm("run '" + source("tests/io/bad_scenarios/negative_length.yaml").string() + "' -o '" +
              out.string() + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(
      result.err.find("negative_length.yaml: arm.links[0].length: expected a positive number"),
      std::string::npos)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(RunCommand, UsageErrorsExitTwo) {
  EXPECT_EQ(flexarm("run").status, 2);
  EXPECT_EQ(flexarm("run scenario.yaml").status, 2);  // no -o
  EXPECT_EQ(flexarm("frobnicate").status, 2);
}

TEST_F(RunCommand, DivergedRunKeepsItsRowsAndSaysIncomplete) {
  const auto scenario = scratch() / "unstable.yaml";
  // A link far too floppy for its weight: its static sag would be thousands of times its length,
  // so the deflection passes the link's length within a fraction of a second.
  std::ofstream(scenario) << R"(arm:
  gravity: 9.81
  links:
    - {length: 1.0, mass_per_length: 1.0, flexural_rigidity: 1.0e-4, modes: 2}
control: {kp: [200], kd: [10]}
simulation: {duration: 20, output_step: 0.01}
)";
  const auto out = scratch() / "out";
  const auto result = flexarm("run '" + scenario.string() + "' -o '" + out.string() + "'");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("at t = "), std::string::npos) << result.err;
  const auto summary = nlohmann::json::parse(testing::readText(out / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_LT(summary["time_reached"].get<double>(), 20.0);
  EXPECT_GT(summary["rows"].get<long>(), 1);
}

TEST_F(RunCommand, ATipDeflectionPastTheLinksLengthIsAFailureNotACompletion) {
  // The first afternoon's slip: 90 under a radian key (warned) moves an aluminium link by 14
  // turns in 1.5 s. The run stops where its tip deflection passes the 0.8 m link's length.
  const auto scenario = scratch() / "turns.yaml";
  std::ofstream(scenario) << "arm:\n  payload: {mass: 0.2, inertia: 1.0e-4}\n  links:\n"
                             "    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9, section: "
                             "{width: 0.04, thickness: 0.003}, modes: 3, hub_inertia: 0.02}\n"
                             "control: {kp: [2], kd: [0.5]}\n"
                             "trajectory:\n  start_theta: [0]\n  segments:\n"
                             "    - {type: joint, to: [90], duration: 1.5, timing: quintic}\n";
  const auto out = scratch() / "turns";
  const auto result = flexarm("run '" + scenario.string() + "' -o '" + out.string() + "' -q");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("diverged (a link's tip deflection exceeded its length)"),
            std::string::npos)
      << result.err;
  const auto summary = nlohmann::json::parse(testing::readText(out / "summary.json"));
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["within_model"], false);
  EXPECT_LT(summary["time_reached"].get<double>(), 1.5);
}

class ModesCommand : public CommandTest {};

TEST_F(ModesCommand, PrintsTheClosedLoopModesLowestFirst) {
  const auto result = flexarm("modes '" + source("scenarios/paper_arm.yaml").string() +
                              "' --theta-deg 25.84,-51.68");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  ASSERT_GE(json["modes"].size(), 4U);
  double previous = 0.0;
  for (const auto& mode : json["modes"]) {
    EXPECT_GT(mode["frequency_hz"].get<double>(), previous);
    previous = mode["frequency_hz"].get<double>();
    EXPECT_GT(mode["damping_ratio"].get<double>(), 0.0);
    EXPECT_LT(mode["damping_ratio"].get<double>(), 1.0);
  }
  // The same in radians.
  const auto radians =
      flexarm("modes '" + source("scenarios/paper_arm.yaml").string() + "' --theta " +
              std::to_string(25.84 * M_PI / 180) + "," + std::to_string(-51.68 * M_PI / 180));
  ASSERT_EQ(radians.status, 0) << radians.err;
  const auto again = nlohmann::json::parse(radians.out);
  EXPECT_NEAR(again["modes"][0]["frequency_hz"].get<double>(),
              json["modes"][0]["frequency_hz"].get<double>(), 1e-6);
}

TEST_F(ModesCommand, AnalysesTheScenariosOwnFeedbackLaw) {
  // The paper's semicircle scenario under PD, and under PD with tip-deflection-rate feedback:
  // with zero deflection gains that law is PD exactly; with Kv = 8 N m s/m the first mode is
  // damped several times more (docs/control.md).
  const std::string base = testing::readText(source("scenarios/semicircle_flexible.yaml"));
  const auto withLaw = [&](const std::string& name, const std::string& gains) {
    std::string text = base;
    const std::string pd = "control:\n";
    text.replace(text.find(pd), pd.size(), "control:\n  type: pd_deflection\n" + gains);
    const auto path = scratch() / name;
    std::ofstream(path) << text;
    const auto result = flexarm("modes '" + path.string() + "'");
    EXPECT_EQ(result.status, 0) << result.err;
    return nlohmann::json::parse(result.out)["modes"][0];
  };
  const auto pd = nlohmann::json::parse(
      flexarm("modes '" + source("scenarios/semicircle_flexible.yaml").string() + "'")
          .out)["modes"][0];
  // Two assemblies of the same eigenproblem: they agree to its round-off, eps |A| / |lambda_1|
  // with |A| ~ 1e5 1/s (the fast hub decay) and |lambda_1| ~ 11 1/s, about 1e-11 relative.
  const auto zero = withLaw("zero.yaml", "  deflection_gain: [0, 0]\n");
  EXPECT_NEAR(zero["frequency_hz"].get<double>() / pd["frequency_hz"].get<double>(), 1.0, 1e-10);
  EXPECT_NEAR(zero["damping_ratio"].get<double>() / pd["damping_ratio"].get<double>(), 1.0, 1e-10);
  const auto damped = withLaw("damped.yaml", "  deflection_rate_gain: [8, 8]\n");
  EXPECT_GT(damped["damping_ratio"].get<double>(), 3.0 * pd["damping_ratio"].get<double>());
}

TEST_F(ModesCommand, SaysWhichJointConditionItAnalysedAndEachModesCharacter) {
  // Under the scenario's PD the closed loop; both of the paper's first modes are the links'.
  const auto pd = nlohmann::json::parse(
      flexarm("modes '" + source("scenarios/paper_arm.yaml").string() + "'").out);
  EXPECT_EQ(pd["joints"], "closed_loop");
  for (const auto& mode : pd["modes"]) {
    EXPECT_EQ(mode["character"], "link") << mode["frequency_hz"];
    EXPECT_GE(mode["elastic_energy_fraction"].get<double>(), 0.5);
    EXPECT_LE(mode["elastic_energy_fraction"].get<double>(), 1.0);
  }
  // Without a controller the joints are held: one uniform cantilever (L = rho A = EI = 1), whose
  // clamped-free shapes are its exact modes, beta_j^2 = 3.5160, 22.034, 61.697 rad/s.
  const auto scenario = scratch() / "cantilever.yaml";
  std::ofstream(scenario) << "arm:\n  links:\n    - {length: 1.0, mass_per_length: 1.0, "
                             "flexural_rigidity: 1.0, modes: 3}\n";
  const auto held = nlohmann::json::parse(flexarm("modes '" + scenario.string() + "'").out);
  EXPECT_EQ(held["joints"], "held");
  ASSERT_EQ(held["modes"].size(), 3U);
  const double exact[] = {3.516015, 22.034492, 61.697214};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(2 * M_PI * held["modes"][k]["frequency_hz"].get<double>() / exact[k], 1.0, 1e-6);
    EXPECT_EQ(held["modes"][k]["character"], "link");
  }
  // A soft PD on a heavy payload: the servo mode, the arm swinging on the controller, is a joint
  // mode (the aluminium link of docs/model.md under Kp = 2).
  const auto soft = scratch() / "soft.yaml";
  std::ofstream(soft) << "arm:\n  payload: {mass: 0.2, inertia: 1.0e-4}\n  links:\n"
                         "    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9, section: "
                         "{width: 0.04, thickness: 0.003}, modes: 3, hub_inertia: 0.02}\n"
                         "control: {kp: [2], kd: [0.5]}\n";
  const auto servo = nlohmann::json::parse(flexarm("modes '" + soft.string() + "'").out);
  EXPECT_EQ(servo["joints"], "closed_loop");
  EXPECT_EQ(servo["modes"][0]["character"], "joint");
  EXPECT_LT(servo["modes"][0]["elastic_energy_fraction"].get<double>(), 0.1);
  EXPECT_EQ(servo["modes"][1]["character"], "link");
}

TEST_F(ModesCommand, ConvergenceTabulatesBothFamiliesFromOneToEightModesAndBoundsFromAbove) {
  const auto result =
      flexarm("modes '" + source("scenarios/paper_arm.yaml").string() + "' --convergence");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto rows = nlohmann::json::parse(result.out)["convergence"];
  ASSERT_EQ(rows.size(), 16U);
  for (const char* family : {"clamped_free", "clamped_mass"}) {
    double previous = 1e300;
    int count = 0;
    for (const auto& row : rows) {
      if (row["mode_shapes"] != family) {
        continue;
      }
      ++count;
      EXPECT_EQ(row["modes_per_link"], count);
      ASSERT_EQ(row["held_hz"].size(), 2U * static_cast<std::size_t>(count));
      // The held arm is a Rayleigh-Ritz approximation in nested bases: adding modes can only
      // lower its first frequency.
      const double first = row["held_hz"][0].get<double>();
      EXPECT_LE(first, previous * (1 + 1e-12)) << family << ", " << count << " modes";
      previous = first;
      EXPECT_FALSE(row["closed_loop"].empty());
    }
    EXPECT_EQ(count, 8);
  }
  // --convergence is about the arm at rest, not turning.
  const auto both = flexarm("modes '" + source("scenarios/paper_arm.yaml").string() +
                            "' --convergence --hub-rate 1");
  EXPECT_EQ(both.status, 2) << both.err;
}

TEST_F(ModesCommand, WrongNumberOfAnglesIsAUsageError) {
  const auto result =
      flexarm("modes '" + source("scenarios/paper_arm.yaml").string() + "' --theta-deg 1,2,3");
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.err.find("expected 2 angles"), std::string::npos) << result.err;
}

// A beam spun up past a fair fraction of its first frequency (3.8 rad/s) in the paper's model,
// which leaves the centrifugal stiffening out.
std::string spinUpScenario(double rate, bool stiffening) {
  return std::string("arm:\n  geometric_stiffening: ") + (stiffening ? "true" : "false") +
         "\n  links:\n"
         "    - {length: 10.0, mass_per_length: 1.2, flexural_rigidity: 14000.0, modes: 2}\n"
         "control: {type: prescribed}\n"
         "trajectory:\n  start_theta: [0.0]\n  segments:\n"
         "    - {type: spin_up, rate: [" +
         std::to_string(rate) +
         "], duration: 15.0}\nsimulation: {duration: 16.0, output_step: 0.01}\n";
}

TEST_F(RunCommand, WarnsOfAFastTurningLinkWithoutGeometricStiffening) {
  const auto scenario = scratch() / "spin.yaml";
  std::ofstream(scenario) << spinUpScenario(2.0, false);
  const auto out = scratch() / "spin";
  const auto result = flexarm("run '" + scenario.string() + "' -o '" + out.string() + "' -q");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err.rfind("flexarm: warning: " + scenario.string() +
                                 ": arm.geometric_stiffening: link 1 turns at up to 2 rad/s",
                             0),
            0U)
      << result.err;
  const auto summary = nlohmann::json::parse(testing::readText(out / "summary.json"));
  ASSERT_EQ(summary["warnings"].size(), 1U);
  EXPECT_NE(summary["warnings"][0].get<std::string>().find("53 % of its first frequency"),
            std::string::npos);

  // --strict: the warning is an error and nothing is written.
  const auto strict_out = scratch() / "strict";
  const auto strict =
      flexarm("run '" + scenario.string() + "' -o '" + strict_out.string() + "' --strict");
  EXPECT_EQ(strict.status, 1);
  EXPECT_FALSE(std::filesystem::exists(strict_out));

  // With the stiffening on, or turning slowly, there is nothing to warn of.
  std::ofstream(scenario) << spinUpScenario(2.0, true);
  const auto stiffened = flexarm("run '" + scenario.string() + "' -o '" + out.string() + "' -q");
  ASSERT_EQ(stiffened.status, 0) << stiffened.err;
  EXPECT_EQ(stiffened.err, "");
  EXPECT_TRUE(nlohmann::json::parse(testing::readText(out / "summary.json"))["warnings"].empty());
  std::ofstream(scenario) << spinUpScenario(1.0, false);  // 26 %
  const auto slow = flexarm("run '" + scenario.string() + "' -o '" + out.string() + "' -q");
  EXPECT_EQ(slow.err, "");
}

TEST_F(ModesCommand, AboutASteadyRotationTheStiffenedBeamsFrequencyRises) {
  const auto scenario = scratch() / "beam.yaml";
  std::ofstream(scenario) << "arm:\n  geometric_stiffening: true\n  links:\n"
                             "    - {length: 1.0, mass_per_length: 1.0, flexural_rigidity: 1.0, "
                             "modes: 6}\n";
  const auto result = flexarm("modes '" + scenario.string() + "' --hub-rate 4");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto modes = nlohmann::json::parse(result.out);
  EXPECT_EQ(modes["hub_rate"], 4.0);
  EXPECT_EQ(modes["geometric_stiffening"], true);
  // In-plane, sqrt(5.5850^2 - 4^2) = 3.898 (the flapwise 5.5850 of the rotating beam at 4).
  EXPECT_NEAR(2 * M_PI * modes["modes"][0]["frequency_hz"].get<double>(), 3.898, 0.004);
}

TEST_F(RunCommand, FiguresARunDidNotMeasureAreNullNeverZero) {
  // A run of 1 s on a 3 s motion: segment 2 is never reached and the residual never measured.
  const auto out = scratch() / "short";
  const auto result = flexarm(
      "run '" +
      source("tests/cli/suspicious_scenarios/duration_shorter_than_the_motion.yaml").string() +
      "' -o '" + out.string() + "' -q");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto summary = nlohmann::json::parse(testing::readText(out / "summary.json"));
  const auto& segments = summary["tracking"]["segments"];
  ASSERT_EQ(segments.size(), 2U);
  EXPECT_EQ(segments[0]["reached"], true);
  EXPECT_TRUE(segments[0]["max_error_to_path"].is_number());
  EXPECT_EQ(segments[1]["reached"], false);
  for (const char* figure : {"max_error_to_path", "max_error_time_aligned", "max_error_to_command",
                             "command_max_deviation_from_path"}) {
    EXPECT_TRUE(segments[1][figure].is_null()) << figure;
  }
  EXPECT_EQ(summary["residual"]["measured"], false);
  for (const char* figure :
       {"max_abs_tip_deflection", "max_tip_distance", "tip_distance_at_rest"}) {
    EXPECT_TRUE(summary["residual"][figure].is_null()) << figure;
  }
}

TEST_F(RunCommand, ReproduceRefusesAnUnknownStudyNamingTheStudies) {
  const auto out = scratch() / "typo";
  const auto result = flexarm("reproduce -o '" + out.string() + "' --only semicirle --no-figures");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(result.err.rfind("flexarm: --only: unknown study 'semicirle', expected one of: "
                             "free_fall, semicircle, ",
                             0),
            0U)
      << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace flexarm
