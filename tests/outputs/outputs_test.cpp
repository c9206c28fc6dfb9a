// The outputs a real arm's sensors give, checked against physics: the strain and moment at a
// link's root against the clamped-free closed form phi''(0) = 2 beta^2, the tip's acceleration
// against the second difference of its position, the static moment and deflection of a loaded
// cantilever against beam theory, and the settling time against a decaying mode's envelope.
#include "flexarm/outputs/outputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm {
namespace {

constexpr double kLambda[] = {1.8751040687119611, 4.6940911329741745, 7.8547574382376126,
                              10.995540734875467};

// One aluminium link of 0.8 m, 40 x 3 mm, under PD, moved 90 degrees by a quintic in 1.5 s.
std::string aluminiumLink(const std::string& simulation) {
  return R"(
arm:
  links:
    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9, section: {width: 0.04, thickness: 0.003},
       modes: 3, hub_inertia: 0.02, modal_damping: 0.01, stations: [0.2, 0.4]}
  payload: {mass: 0.2, inertia: 1.0e-4}
control: {kp: [10], kd: [2]}
trajectory:
  start_theta_deg: [0]
  segments:
    - {type: joint, to_deg: [90], duration: 1.5, timing: quintic}
simulation: )" +
         simulation + "\n";
}

TEST(RootStrain, IsHalfTheThicknessTimesTheCurvatureOfTheModalCoordinatesInTheSameRow) {
  const Result result =
      runScenario(parseScenario(aluminiumLink("{duration: 2.0, output_step: 0.01}"), "al.yaml"));
  ASSERT_TRUE(result.summary.complete);
  const double thickness = 0.003;
  const double ei = 70.0e9 * 0.04 * thickness * thickness * thickness / 12.0;
  double largest = 0.0;
  for (long row = 0; row < result.rows(); ++row) {
    // w''(0) = sum_j 2 (lambda_j / L)^2 d_j for clamped-free modes.
    double curvature = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double beta = kLambda[j] / 0.8;
      curvature +=
          2.0 * beta * beta * result.values(row, result.column("d_1_" + std::to_string(j + 1)));
    }
    const double strain = result.values(row, result.column("root_strain_1"));
    const double moment = result.values(row, result.column("root_moment_1"));
    EXPECT_NEAR(strain, 0.5 * thickness * curvature, 1e-12 * std::max(1e-6, std::abs(strain)));
    EXPECT_NEAR(moment, ei * curvature, 1e-9 * std::max(1e-3, std::abs(moment)));
    largest = std::max(largest, std::abs(strain));
  }
  // A 90 degree move in 1.5 s bends the strip: tens of microstrain at the root.
  EXPECT_GT(largest, 1e-5);
  EXPECT_NEAR(result.summary.max_abs_root_strain(0), largest, 1e-15);
  // The stations' moments have their own columns; a link given by EI and rho A alone has no
  // thickness, so no strain.
  EXPECT_GE(result.column("moment_1_2"), 0);
  EXPECT_GE(result.column("strain_1_1"), 0);
}

TEST(RootStrain, NeedsTheThickness) {
  const Scenario scenario = parseScenario(R"(
arm:
  links: [{length: 0.5, mass_per_length: 0.4, flexural_rigidity: 3.8, modes: 2}]
control: {kp: [50], kd: [2]}
simulation: {duration: 0.01}
)",
                                          "plain.yaml");
  const Result result = runScenario(scenario);
  EXPECT_GE(result.column("root_moment_1"), 0);
  EXPECT_EQ(result.column("root_strain_1"), -1);
  EXPECT_TRUE(std::isnan(result.summary.max_abs_root_strain(0)));
}

TEST(TipAcceleration, AgreesWithTheSecondDifferenceOfTheTipPosition) {
  // The paper's free fall (no command, no discontinuity) at 0.1 ms rows and tight tolerances. The
  // second difference D_h has an error h^2 x''''/12, which the links' 700 rad/s second mode makes
  // some 1e-3 of the peak at h = 0.1 ms; it falls as h^2 (D_2h's is four times larger), and the
  // extrapolation (4 D_h - D_2h) / 3 removes it down to the floor the integrator sets: the rows'
  // positions carry CVODE's error, about 1e-12 m at rtol 1e-11, which a second difference divides
  // by h^2 = 1e-8 s^2, some 1e-4 m/s^2.
  const Scenario scenario = loadScenario(FLEXARM_SOURCE_DIR "/scenarios/free_fall_validation.yaml",
                                         {{"simulation.duration", "1.0"},
                                          {"simulation.output_step", "1.0e-4"},
                                          {"simulation.rtol", "1.0e-11"},
                                          {"simulation.atol", "1.0e-13"}});
  const Result result = runScenario(scenario);
  ASSERT_TRUE(result.summary.complete);
  const double h = 1e-4;
  for (const char* axis : {"x", "y"}) {
    const Eigen::VectorXd position = result.columnValues(axis);
    const Eigen::VectorXd acceleration =
        result.columnValues(std::string("tip_acceleration_") + axis);
    const double peak = acceleration.cwiseAbs().maxCoeff();
    double error_h = 0.0;
    double error_2h = 0.0;
    double error_extrapolated = 0.0;
    for (long row = 2; row + 2 < result.rows(); ++row) {
      const double step = (position(row + 1) - 2.0 * position(row) + position(row - 1)) / (h * h);
      const double double_step =
          (position(row + 2) - 2.0 * position(row) + position(row - 2)) / (4.0 * h * h);
      error_h = std::max(error_h, std::abs(step - acceleration(row)));
      error_2h = std::max(error_2h, std::abs(double_step - acceleration(row)));
      error_extrapolated = std::max(error_extrapolated,
                                    std::abs((4.0 * step - double_step) / 3.0 - acceleration(row)));
    }
    EXPECT_GT(peak, 0.5) << axis;
    EXPECT_LT(error_h, 5e-3 * peak) << axis << ": peak " << peak;
    EXPECT_NEAR(error_2h / error_h, 4.0, 0.4) << axis;
    EXPECT_LT(error_extrapolated, 1e-3) << axis << ": peak " << peak;
    EXPECT_GT(error_h, 30.0 * error_extrapolated) << axis;
  }
}

TEST(StaticMoments, ConvergeToBeamTheoryMoreSlowlyThanTheDeflection) {
  // A cantilever under its weight q and a tip weight P: beam theory gives the root moment
  // M = q L^2 / 2 + P L and the tip deflection q L^4 / 8 EI + P L^3 / 3 EI. The assumed modes'
  // static solution K d = f, f_j = int q phi_j + P phi_j(L), converges to the deflection from below
  // (the Ritz compliance), and to the moment, a second derivative, far more slowly and from either
  // side by turns (docs/model.md, "Moments and strains"): measured, 4.1 % with one mode, 0.72 %
  // with three, 0.27 % with eight, against 1.5 %, 0.092 % and 0.0054 % for the deflection.
  const double length = 0.8, rho = 0.324, ei = 6.3, g = 9.81, tip = 0.2;
  const double q = rho * g, p = tip * g;
  const double exact_moment = q * length * length / 2.0 + p * length;
  const double exact_tip =
      q * std::pow(length, 4) / (8.0 * ei) + p * std::pow(length, 3) / (3.0 * ei);
  std::vector<double> moment_errors;
  double previous_deflection = 0.0;
  for (int modes = 1; modes <= 8; ++modes) {
    ArmParameters arm;
    arm.links.push_back(
        {.length = length, .mass_per_length = rho, .flexural_rigidity = ei, .modes = modes});
    const Model model = Model::build(arm);
    const LinkModel& link = model.link(0);
    const Eigen::VectorXd force = g * link.shape_integral + p * link.tip_shape;
    const Eigen::VectorXd d = link.modal_stiffness.ldlt().solve(force);
    const double moment = ei * link.root_curvature.dot(d);
    const double deflection = link.tip_shape.dot(d);
    const double moment_error = std::abs(moment / exact_moment - 1.0);
    const double deflection_error = std::abs(deflection / exact_tip - 1.0);
    EXPECT_LT(deflection, exact_tip) << modes << " modes";
    EXPECT_GT(deflection, previous_deflection) << modes << " modes";
    EXPECT_LT(deflection_error, 0.5 * moment_error) << modes << " modes";
    if (modes > 2) {
      EXPECT_LT(moment_error, moment_errors[static_cast<std::size_t>(modes - 3)]) << modes;
    }
    moment_errors.push_back(moment_error);
    previous_deflection = deflection;
    if (modes == 1) {
      EXPECT_GT(moment_error, 0.03);  // one mode misses the moment by some 4 %
    }
    if (modes == 8) {
      EXPECT_LT(moment_error, 0.02);
      EXPECT_LT(deflection_error, 1e-4);
    }
  }
}

// One flexible link held exactly (prescribed joint, no command), one mode deflected and let go:
// the tip's distance from its rest point is |u(L, t)| = |phi(L) d(t)|, d a damped oscillation.
std::string heldLink(double damping) {
  return R"(
arm:
  links: [{length: 0.5, mass_per_length: 0.4, flexural_rigidity: 3.8, modes: 1,
           modal_damping: )" +
         std::to_string(damping) + R"(}]
initial: {theta: [0], deflection: [[0.005]]}
control: {type: prescribed}
simulation: {duration: 6.0, output_step: 0.001, rtol: 1.0e-10, atol: 1.0e-12}
)";
}

TEST(SettlingTime, IsWhereADecayingModesEnvelopeEntersTheBand) {
  const double zeta = 0.02;
  const Result result = runScenario(parseScenario(heldLink(zeta), "held.yaml"));
  ASSERT_TRUE(result.summary.complete);
  // u(L, t) = A e^(-zeta w t) (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t), A = 0.01 m: its
  // last excursion beyond 1 mm lies within a period before the envelope A e^(-zeta w t) /
  // sqrt(1 - zeta^2) reaches it.
  const double omega = std::pow(kLambda[0] / 0.5, 2) * std::sqrt(3.8 / 0.4);
  const double amplitude = 2.0 * 0.005 / std::sqrt(1.0 - zeta * zeta);
  const double envelope_in = std::log(amplitude / 1e-3) / (zeta * omega);
  const double period = 2.0 * M_PI / (omega * std::sqrt(1.0 - zeta * zeta));
  EXPECT_LE(result.summary.settling_time, envelope_in + 1e-3);
  EXPECT_GE(result.summary.settling_time, envelope_in - period);
}

TEST(SettlingTime, IsNullWithTheReasonWhenTheArmKeepsMoving) {
  const Result result = runScenario(parseScenario(heldLink(0.0), "undamped.yaml"));
  ASSERT_TRUE(result.summary.complete);
  EXPECT_TRUE(std::isnan(result.summary.settling_time));
  EXPECT_NE(result.summary.settling_note.find("still moving"), std::string::npos)
      << result.summary.settling_note;
}

TEST(Measurements, AreOutputsOfTheArmsRows) {
  ArmParameters arm;
  arm.links.push_back(
      {.length = 0.5, .mass_per_length = 0.4, .flexural_rigidity = 3.8, .modes = 2});
  const Model model = Model::build(arm);
  const RowLayout sensors(model, {"theta_1", "root_moment_1", "tip_acceleration_y"},
                          "measurements");
  EXPECT_EQ(sensors.size(), 3);
  try {
    const RowLayout wrong(model, {"theta_1", "theta_ref_1"}, "measurements");
    FAIL() << "the command's columns are no measurement";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("measurements[1]: expected an output", 0), 0U)
        << error.what();
  }
}

}  // namespace
}  // namespace flexarm
