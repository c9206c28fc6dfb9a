// The forward sensitivities of a run against central differences of whole runs: for every class
// of differentiable key (the links' stiffness, mass, damping, hub and tip masses, the payload, the
// gains, the shaper), every column, on a two-link arm with a payload following a tip path.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm {
namespace {

// The paper's links (0.4239 kg/m, EI 3.78 N m^2) with a motor at the elbow, damping on the first
// link only (the second's, zero, is differentiated one-sided), a 0.1 kg payload, a line of the
// tip in 1 s shaped by a ZVD shaper of a given frequency, PD on the hub angles.
std::string twoLinkArm(double rtol) {
  return R"(
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.002, modal_damping: 0.01, tip_mass: {mass: 0.05, inertia: 1.0e-5}}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.001}
  payload: {mass: 0.1, inertia: 1.0e-4}
trajectory:
  start: [0.9, 0.0]
  segments:
    - {type: line, to: [0.6, 0.3], duration: 1.0, timing: bang_bang}
control:
  kp: [60, 40]
  kd: [4, 2]
shaper: {type: zvd, frequency: 2.5, damping: 0.05}
simulation:
  duration: 1.6
  output_step: 0.01
  rtol: )" +
         formatShortest(rtol) + "\n  atol: " + formatShortest(rtol * 1e-2) + "\n";
}

const std::vector<std::string> kKeys = {"arm.links[0].flexural_rigidity",
                                        "arm.links[1].flexural_rigidity",
                                        "arm.links[0].mass_per_length",
                                        "arm.links[1].modal_damping",
                                        "arm.links[0].modal_damping",
                                        "arm.links[0].hub_inertia",
                                        "arm.links[0].tip_mass.mass",
                                        "arm.payload.mass",
                                        "arm.payload.inertia",
                                        "control.kp[0]",
                                        "control.kd[1]",
                                        "shaper.frequency",
                                        "shaper.damping"};

TEST(Sensitivities, AgreeWithCentralDifferencesOfWholeRuns) {
  const ScenarioText sensitivity_text(twoLinkArm(1e-10), "two_link.yaml");
  const Result result = runWithSensitivities(sensitivity_text, {}, kKeys);
  ASSERT_TRUE(result.summary.complete) << result.summary.message;
  EXPECT_TRUE(result.summary.within_model)
      << (result.summary.warnings.empty() ? "" : result.summary.warnings.front());
  ASSERT_EQ(result.sensitivities.size(), kKeys.size());

  // Whole runs at tighter tolerances, p +- delta, extrapolated (Richardson) from delta and
  // delta / 2. The step is a compromise: the whole runs' own error (some 2e-11 rad/s on a hub rate
  // at rtol 1e-12) divided by the change a step makes must stay well under 1e-4 for the weakest
  // keys (a hub inertia), while the undamped second mode of link 2 (42 Hz) turns its phase by
  // 0.2 rad over the run for a relative change of EI of 1e-3, which Richardson's extrapolation
  // leaves at (0.2)^4 / 120. At a zero value, one-sided: p, p + delta, p + 2 delta, alike.
  const ScenarioText exact_text(twoLinkArm(1e-13), "two_link.yaml");
  const Result base = runScenario(exact_text.load({}));
  for (std::size_t p = 0; p < kKeys.size(); ++p) {
    const std::string& key = kKeys[p];
    const double value = exact_text.number(key, {}).value_or(0.0);
    const bool at_zero = value == 0.0;
    const double delta = at_zero ? 1e-4 : 1e-3 * std::abs(value);
    const auto run = [&](double offset) {
      return runScenario(exact_text.load({{key, formatShortest(value + offset)}})).values;
    };
    const auto difference_of_step = [&](double step) -> Result::Rows {
      if (at_zero) {
        return (-3.0 * base.values + 4.0 * run(step) - run(2.0 * step)) / (2.0 * step);
      }
      return (run(step) - run(-step)) / (2.0 * step);
    };
    const Result::Rows difference =
        (4.0 * difference_of_step(delta / 2.0) - difference_of_step(delta)) / 3.0;
    const Result::Rows& sensitivity = result.sensitivities[p];
    ASSERT_EQ(sensitivity.rows(), difference.rows()) << key;
    int columns_checked = 0;
    for (Eigen::Index c = 0; c < sensitivity.cols(); ++c) {
      const auto exact = difference.col(c);
      if (!exact.allFinite()) {
        continue;  // a column the run does not measure (a strain without a thickness)
      }
      const double largest = exact.cwiseAbs().maxCoeff();
      // A column that does not depend on the key (the time, the command for an arm's key): the
      // sensitivity must vanish to the differences' own noise.
      const double column_scale = result.values.col(c).cwiseAbs().maxCoeff();
      const double floor = 1e-9 * column_scale / (at_zero ? 1.0 : std::abs(value));
      const double error = (sensitivity.col(c) - exact).cwiseAbs().maxCoeff();
      EXPECT_LE(error, 1e-4 * largest + floor)
          << key << ", column " << result.header[static_cast<std::size_t>(c)] << ": largest "
          << largest;
      columns_checked += largest > floor ? 1 : 0;
    }
    EXPECT_GE(columns_checked, 5) << key << " moves too few columns to be a test of it";
  }
}

TEST(Sensitivities, RefuseWhatCannotBeDifferentiated) {
  const ScenarioText text(twoLinkArm(1e-8), "two_link.yaml");
  const auto message = [&](const std::string& key) {
    try {
      (void)runWithSensitivities(text, {}, {key});
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("arm.links[0].modes")
                .find("two_link.yaml: sensitivities: arm.links[0].modes: "
                      "expected a physical parameter"),
            std::string::npos);
  EXPECT_NE(message("arm.links[2].flexural_rigidity").find("expected a physical parameter"),
            std::string::npos);
  EXPECT_NE(message("simulation.duration").find("expected a physical parameter"),
            std::string::npos);
  EXPECT_NE(message("control.deflection_gain[0]").find("not in the scenario"), std::string::npos);
  const ScenarioText automatic(twoLinkArm(1e-8) + "\n", "auto.yaml");
  try {
    (void)runWithSensitivities(automatic, {{"shaper.frequency", "auto"}}, {"shaper.frequency"});
    ADD_FAILURE() << "an auto frequency was differentiated";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("got auto"), std::string::npos) << error.what();
  }
  try {
    (void)runWithSensitivities(text, {}, {"arm.payload.mass", "arm.payload.mass"});
    ADD_FAILURE() << "a key given twice was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("given twice"), std::string::npos) << error.what();
  }
}

// Without sensitivities nothing changes; with them, the nominal rows are as accurate as those of
// a run at the same tolerances (the steps differ, the sensitivities sharing the error test).
TEST(Sensitivities, NominalRowsAreAsAccurateAsTheRunsOwn) {
  const ScenarioText text(twoLinkArm(1e-10), "two_link.yaml");
  const Result plain = runScenario(text.load({}));
  const Result with = runWithSensitivities(text, {}, {"arm.payload.mass"});
  const Result exact = runScenario(ScenarioText(twoLinkArm(1e-12), "tight.yaml").load({}));
  ASSERT_EQ(plain.values.rows(), with.values.rows());
  const Eigen::Index tip_x = plain.column("x");
  ASSERT_GE(tip_x, 0);
  const double plain_error =
      (plain.values.col(tip_x) - exact.values.col(tip_x)).cwiseAbs().maxCoeff();
  const double with_error =
      (with.values.col(tip_x) - exact.values.col(tip_x)).cwiseAbs().maxCoeff();
  EXPECT_LE(with_error, 2.0 * plain_error) << "plain run's error " << plain_error;
  EXPECT_TRUE(plain.sensitivity_keys.empty());
}

}  // namespace
}  // namespace flexarm
