// The optimised timing's problem: the band's arms have the first modes they claim (checked on
// plans of scenarios scaled apart), the forward-difference Jacobian agrees with central
// differences of whole candidates, a candidate's scenario reproduces its figures, and what cannot
// be timed is refused with the key named.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "flexarm/common/error.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/optimize/timing_problem.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm::optimize {
namespace {

const std::string kArm = R"(
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2,
       hub_inertia: 0.002, modal_damping: 0.01}
control: {kp: [60], kd: [4]}
trajectory:
  start_theta: [0.0]
  segments:
    - {type: joint, to: [1.0], duration: 1.0, timing: quintic}
simulation: {duration: 2.5, output_step: 0.002}
)";
const std::string kLimits = "optimize: {max_residual: 2.0e-3, max_torque: 2.0, speed_values: 3}\n";

TEST(TimingProblem, BandArmsHaveTheFirstModesTheyClaim) {
  const TimingProblem problem(kArm + kLimits, "arm.yaml", {});
  ASSERT_EQ(problem.bandRatios().size(), 5U);  // the default: -10, -5, 0, +5, +10 %
  const auto mode = [](double factor) {
    const ScenarioText text(kArm, "arm.yaml");
    const RunPlan plan(
        text.load({{"arm.links[0].flexural_rigidity", std::to_string(3.78 * factor)}}));
    return firstLinkModeHz(plan);
  };
  const double nominal = mode(1.0);
  for (std::size_t b = 0; b < 5; ++b) {
    EXPECT_NEAR(mode(problem.stiffnessFactors()[b]) / nominal, problem.bandRatios()[b], 1e-6);
  }
  EXPECT_NEAR(problem.bandRatios().front(), 0.9, 1e-15);
  EXPECT_NEAR(problem.bandRatios().back(), 1.1, 1e-15);
  EXPECT_NEAR(problem.bandRatios()[1], 0.95, 1e-15);
}

TEST(TimingProblem, ForwardDifferencesAgreeWithCentralDifferences) {
  const TimingProblem problem(kArm + kLimits, "arm.yaml", {});
  const Eigen::VectorXd x = problem.initialPoint();
  const Candidate at = problem.evaluate(x);
  ASSERT_TRUE(at.complete);
  const Eigen::MatrixXd jacobian = problem.jacobian(x, at);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double h = i == 0 ? 1e-4 * x(0) : 1e-4;
    Eigen::VectorXd up = x;
    Eigen::VectorXd down = x;
    up(i) += h;
    down(i) -= h;
    const Eigen::VectorXd central =
        (problem.evaluate(up).constraints - problem.evaluate(down).constraints) / (2 * h);
    // Where no window's peak crosses a row (most of them), the two agree to the differences'
    // truncation; the worst column is bounded against its own scale.
    const double scale = std::max(1.0, central.cwiseAbs().maxCoeff());
    Eigen::VectorXd error = (jacobian.col(i) - central).cwiseAbs() / scale;
    std::sort(error.data(), error.data() + error.size());
    EXPECT_LT(error(error.size() / 2), 1e-3) << "variable " << i;
  }
}

TEST(TimingProblem, ACandidatesScenarioReproducesItsFigures) {
  const TimingProblem problem(kArm + kLimits, "arm.yaml", {});
  const Eigen::VectorXd x = problem.initialPoint();
  const Result run = runScenario(parseScenario(problem.scenarioYaml(x), "optimized.yaml"));
  const Result own = problem.run(x);
  EXPECT_NEAR(run.summary.settle_time, x(0), 1e-12);
  EXPECT_EQ(run.summary.residual.max_tip_distance, own.summary.residual.max_tip_distance);
  EXPECT_NEAR(run.summary.trajectory_duration, x(0), 1e-12);
}

TEST(TimingProblem, RefusesWhatItCannotTime) {
  try {
    const TimingProblem problem(kArm, "arm.yaml", {});
    FAIL() << "no optimize block";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("arm.yaml: optimize: expected an optimize block"),
              std::string::npos);
  }
  try {
    const TimingProblem problem(kArm +
                                    "optimize: {max_residual: 1.0e-3, max_torque: 1.0, "
                                    "max_error_to_path: 0.01}\n",
                                "arm.yaml", {});
    FAIL() << "a path limit on joint moves";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("optimize.max_error_to_path"), std::string::npos);
  }
}

}  // namespace
}  // namespace flexarm::optimize
