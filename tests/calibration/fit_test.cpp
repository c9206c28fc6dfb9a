// Fits of known arms: a synthetic lab experiment (a two-link arm with a payload, its sensors read
// with 1 % noise) recovered within its uncertainties; natural frequencies fitted exactly; the
// refusals of bad data, each naming the file and what was expected.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "flexarm/calibration/fit.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm {
namespace {

// The arm on the bench: the paper's links, a payload, damping on both links, a tip line and back
// under PD, then a second at rest for the vibration to show its decay.
const char* const kBenchArm = R"(
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.002, modal_damping: 0.01}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.001, modal_damping: 0.005}
  payload: {mass: 0.1}
trajectory:
  start: [0.9, 0.0]
  segments:
    - {type: line, to: [0.75, 0.15], duration: 0.8, timing: bang_bang}
    - {type: line, to: [0.9, 0.0], duration: 0.8, timing: bang_bang}
control:
  kp: [60, 40]
  kd: [4, 2]
simulation:
  duration: 2.6
  output_step: 0.005
  rtol: 1.0e-8
  atol: 1.0e-10
)";

const std::vector<std::string> kSensors = {"tip_deflection_1",   "tip_deflection_2",
                                           "torque_1",           "torque_2",
                                           "tip_acceleration_x", "tip_acceleration_y"};

// The sensors' readings of a run, each with Gaussian noise of 1 % of its column's RMS.
MeasuredSeries noisyReadings(const Result& run, std::uint64_t seed) {
  MeasuredSeries series;
  series.source = "measured.csv";
  series.t = run.columnValues("t");
  series.columns = kSensors;
  series.values.resize(series.t.size(), static_cast<Eigen::Index>(kSensors.size()));
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t c = 0; c < kSensors.size(); ++c) {
    const Eigen::VectorXd clean = run.columnValues(kSensors[c]);
    const double rms = std::sqrt(clean.squaredNorm() / static_cast<double>(clean.size()));
    for (Eigen::Index r = 0; r < clean.size(); ++r) {
      series.values(r, static_cast<Eigen::Index>(c)) = clean(r) + 0.01 * rms * normal(generator);
    }
  }
  return series;
}

TEST(Fit, RecoversAKnownArmFromNoisyReadingsWithinItsUncertainty) {
  const ScenarioText truth(kBenchArm, "bench.yaml");
  const Result truth_run = runScenario(truth.load({}));
  EXPECT_TRUE(truth_run.summary.within_model)
      << (truth_run.summary.warnings.empty() ? "" : truth_run.summary.warnings.front());
  const MeasuredSeries measured = noisyReadings(truth_run, 20261221);
  // The model as the user first writes it: stiffness, payload and damping all off.
  const std::vector<ScenarioOverride> guess = {{"arm.links[0].flexural_rigidity", "4.2"},
                                               {"arm.links[1].flexural_rigidity", "3.3"},
                                               {"arm.payload.mass", "0.08"},
                                               {"arm.links[0].modal_damping", "0.02"},
                                               {"arm.links[1].modal_damping", "0.0"}};
  FitOptions options;
  options.parameters = {"arm.links[0].flexural_rigidity", "arm.links[1].flexural_rigidity",
                        "arm.payload.mass", "arm.links[0].modal_damping",
                        "arm.links[1].modal_damping"};
  const FitReport report = fitScenario(truth, guess, &measured, nullptr, options);
  ASSERT_TRUE(report.converged) << report.message;
  const std::vector<double> true_values = {3.78, 3.78, 0.1, 0.01, 0.005};
  for (std::size_t k = 0; k < true_values.size(); ++k) {
    const FittedParameter& fitted = report.parameters[k];
    const double truth_value = true_values[k];
    SCOPED_TRACE(fitted.key + " = " + formatShortest(fitted.value) + " +- " +
                 formatShortest(fitted.std));
    ASSERT_TRUE(std::isfinite(fitted.std));
    EXPECT_LE(std::abs(fitted.value - truth_value), 3.0 * fitted.std);
    if (k < 2) {
      EXPECT_LE(std::abs(fitted.value / truth_value - 1.0), 0.01);
    } else if (k == 2) {
      EXPECT_LE(std::abs(fitted.value / truth_value - 1.0), 0.02);
    } else {
      EXPECT_LE(std::abs(fitted.value - truth_value), 0.002);
    }
  }
  // The noise estimated from the residuals is the noise put in (1 % of each column's RMS), and
  // the fitted run's residuals are that noise.
  const Result clean = runScenario(truth.load({}));
  for (const std::string& sensor : kSensors) {
    const Eigen::VectorXd values = clean.columnValues(sensor);
    const double rms = std::sqrt(values.squaredNorm() / static_cast<double>(values.size()));
    EXPECT_NEAR(report.sigma.at(sensor) / (0.01 * rms), 1.0, 0.1) << sensor;
    EXPECT_NEAR(report.residual_rms.at(sensor) / (0.01 * rms), 1.0, 0.1) << sensor;
  }
  // fitted.yaml runs as is and is the fitted arm.
  const Result rerun = runScenario(parseScenario(report.fitted_yaml, "fitted.yaml"));
  EXPECT_EQ(rerun.values, report.fitted_run->values);
}

// Frequencies alone: the held arm's first two modes at two configurations, from the arm itself,
// give back its EI and payload exactly (to the solver's tolerance).
TEST(Fit, FrequenciesOfTheArmItselfGiveItsParametersBack) {
  const ScenarioText truth(kBenchArm, "bench.yaml");
  const Scenario scenario = truth.load({});
  const std::string text = "joints,theta_deg_1,theta_deg_2,payload,mode,frequency_hz\n";
  std::string measured_text = text;
  for (const std::string row : {"held,0,0,0.1,1", "held,0,90,0.1,1", "held,0,0,0,2",
                                "closed_loop,0,-60,0.1,1", "closed_loop,0,-60,0,1"}) {
    const std::vector<MeasuredFrequency> one =
        parseMeasuredFrequencies(text + row + ",1\n", "f.csv", scenario);
    measured_text += row + "," + formatShortest(naturalFrequency(scenario, one.front())) + "\n";
  }
  const std::vector<MeasuredFrequency> measured =
      parseMeasuredFrequencies(measured_text, "f.csv", scenario);
  FitOptions options;
  options.parameters = {"arm.links[0].flexural_rigidity", "arm.links[1].flexural_rigidity"};
  const FitReport report = fitScenario(
      truth, {{"arm.links[0].flexural_rigidity", "3.0"}, {"arm.links[1].flexural_rigidity", "4.5"}},
      nullptr, &measured, options);
  ASSERT_TRUE(report.converged) << report.message;
  EXPECT_NEAR(report.parameters[0].value, 3.78, 3.78 * 1e-6);
  EXPECT_NEAR(report.parameters[1].value, 3.78, 3.78 * 1e-6);
}

// EI and the mass per length of one link, from the held frequencies alone, are not separable:
// every frequency of a uniform link scales with sqrt(EI / m). The fit says so, and names the
// combination the data determine.
TEST(Fit, SaysWhatTheDataCannotSeparate) {
  const char* const one_link = R"(
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 3}
simulation: {duration: 1.0}
)";
  const ScenarioText text(one_link, "link.yaml");
  const Scenario scenario = text.load({});
  // The clamped-free frequencies (Euler–Bernoulli): f_j = (beta_j L)^2 / (2 pi L^2) sqrt(EI / m).
  const double root = std::sqrt(3.78 / 0.4239) / (2.0 * 3.14159265358979323846 * 0.25);
  const std::string measured =
      "joints,theta_1,mode,frequency_hz\nheld,0,1," +
      formatShortest(1.8751040687119611 * 1.8751040687119611 * root) + "\nheld,0,2," +
      formatShortest(4.6940911329741745 * 4.6940911329741745 * root) + "\n";
  const std::vector<MeasuredFrequency> frequencies =
      parseMeasuredFrequencies(measured, "f.csv", scenario);
  FitOptions options;
  options.parameters = {"arm.links[0].flexural_rigidity", "arm.links[0].mass_per_length"};
  const FitReport report = fitScenario(text, {{"arm.links[0].flexural_rigidity", "3.0"}}, nullptr,
                                       &frequencies, options);
  ASSERT_FALSE(report.unidentified.empty());
  const IdentifiedCombination& combination = report.unidentified.front();
  ASSERT_EQ(combination.exponents.size(), 2U);
  // Either the pair is reported correlated, with EI^1 m^-1 the product determined, or the
  // information singular, with EI^1 m^1 (scaling both alike) the direction not determined.
  const bool singular = combination.text.find("do not determine") != std::string::npos;
  EXPECT_NEAR(combination.exponents[0] / combination.exponents[1], singular ? 1.0 : -1.0, 1e-3)
      << combination.text;
  // What the data do determine, they determine: the fitted EI / m is the true one.
  EXPECT_NEAR(report.parameters[0].value / report.parameters[1].value, 3.78 / 0.4239,
              1e-5 * 3.78 / 0.4239);
}

std::string errorOf(const std::function<void()>& work) {
  try {
    work();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(Fit, RefusesBadDataNamingTheFileAndWhatWasExpected) {
  const ScenarioText text(kBenchArm, "bench.yaml");
  const Scenario scenario = text.load({});
  EXPECT_EQ(errorOf([] { (void)parseMeasuredSeries("t,theta_1\n0,0\n0.1,1\n0.1,2\n", "m.csv"); }),
            "m.csv: line 4: t: expected times that increase strictly, got 0.1 after 0.1");
  EXPECT_EQ(errorOf([] { (void)parseMeasuredSeries("t,theta_1\n0,nan\n", "m.csv"); }),
            "m.csv: line 2: theta_1: expected a finite number, got 'nan'");
  EXPECT_EQ(errorOf([] { (void)parseMeasuredSeries("t,theta_1\n0,\n", "m.csv"); }),
            "m.csv: line 2: theta_1: expected a number, got an empty cell");
  EXPECT_NE(errorOf([] {
              (void)parseMeasuredSeries("time,theta_1\n0,1\n", "m.csv");
            }).find("m.csv: t: expected a column of times t (s)"),
            std::string::npos);
  EXPECT_EQ(errorOf([] { (void)parseMeasuredSeries("t,theta_1\n", "m.csv"); }),
            "m.csv: expected rows of measurements after the header, got none");
  FitOptions options;
  options.parameters = {"arm.payload.mass", "arm.links[0].flexural_rigidity"};
  const MeasuredSeries unknown = parseMeasuredSeries("t,elbow_angle\n0,0\n0.1,0\n", "m.csv");
  EXPECT_NE(errorOf([&] {
              (void)fitScenario(text, {}, &unknown, nullptr, options);
            }).find("m.csv: elbow_angle: expected a column of the run's timeseries.csv (t, "),
            std::string::npos);
  const MeasuredSeries one_row = parseMeasuredSeries("t,theta_1\n0.1,0\n", "m.csv");
  EXPECT_EQ(errorOf([&] { (void)fitScenario(text, {}, &one_row, nullptr, options); }),
            "bench.yaml: fit: 1 measurements for 2 parameters: expected at least as many "
            "measurements as parameters");
  const MeasuredSeries late = parseMeasuredSeries("t,theta_1\n0,0\n5,0\n", "m.csv");
  EXPECT_NE(errorOf([&] {
              (void)fitScenario(text, {}, &late, nullptr, options);
            }).find("m.csv: t: the data reach 5 s, past the end of the scenario's run at 2.6 s"),
            std::string::npos);
  options.parameters = {"arm.links[0].modes"};
  const MeasuredSeries fine = parseMeasuredSeries("t,theta_1\n0,0\n0.1,0\n", "m.csv");
  EXPECT_NE(errorOf([&] {
              (void)fitScenario(text, {}, &fine, nullptr, options);
            }).find("bench.yaml: sensitivities: arm.links[0].modes: expected a physical"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)parseMeasuredFrequencies(
                  "joints,theta_1,theta_2,mode,frequency_hz\nfixed,0,0,1,2\n", "f.csv", scenario);
            }).find("f.csv: line 2: joints: expected held or closed_loop, got 'fixed'"),
            std::string::npos);
}

}  // namespace
}  // namespace flexarm
