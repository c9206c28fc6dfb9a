// How runs start: at the static equilibrium under gravity and the controller (no acceleration at
// t = 0, and a held arm stays put), and from given hub angles for any number of links.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/trajectory/kinematics.hpp"

namespace flexarm {
namespace {

// The paper's arm turned into the vertical plane, held horizontal by PD: gravity bends both links
// and the PD loop sags.
const char* const kHorizontalUnderGravity = R"(
arm:
  gravity: 9.81
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2, hub_inertia: 0.01}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2, hub_inertia: 0.01}
  payload: {mass: 0.05}
initial: {theta_deg: [10, -20], equilibrium: true}
control: {kp: [200, 200], kd: [10, 10]}
simulation: {duration: 1.0, output_step: 0.01, rtol: 1.0e-10, atol: 1.0e-12}
)";

TEST(EquilibriumStart, TheArmStartsWithoutAccelerationAndStaysThere) {
  const Scenario scenario = parseScenario(kHorizontalUnderGravity, "vertical.yaml");
  const RunPlan plan(scenario);
  const Model& model = plan.model();
  // At the start state the controller's torques balance gravity and the links' elasticity.
  Workspace workspace(model);
  Eigen::VectorXd torques(2);
  plan.controller()->jointTorques(0.0, plan.q0(), plan.v0(), torques);
  Eigen::VectorXd applied = Eigen::VectorXd::Zero(model.coordinateCount());
  for (int i = 0; i < 2; ++i) {
    applied(model.jointIndices()[static_cast<std::size_t>(i)]) = torques(i);
  }
  forwardDynamics(model, workspace, plan.q0(), plan.v0(), applied);
  // Relative to gravity's: the accelerations the undeformed arm would start with.
  Eigen::VectorXd undeformed, at_rest;
  initialState(scenario, model, undeformed, at_rest);
  plan.controller()->jointTorques(0.0, undeformed, at_rest, torques);
  Eigen::VectorXd applied_undeformed = Eigen::VectorXd::Zero(model.coordinateCount());
  for (int i = 0; i < 2; ++i) {
    applied_undeformed(model.jointIndices()[static_cast<std::size_t>(i)]) = torques(i);
  }
  Workspace other(model);
  forwardDynamics(model, other, undeformed, at_rest, applied_undeformed);
  const double falling = other.accelerations.cwiseAbs().maxCoeff();
  EXPECT_GT(falling, 1.0);  // the undeformed arm would start by falling, fast
  EXPECT_LT(workspace.accelerations.cwiseAbs().maxCoeff(), 1e-9 * falling);
  // Deflected by its weight, and the hub sagged below its command.
  EXPECT_LT(plan.q0()(1), -1e-4);
  EXPECT_LT(plan.q0()(0), scenario.initial.theta(0));
  // Held, it stays where it started.
  const Result result = runScenario(scenario);
  ASSERT_TRUE(result.summary.complete);
  const Result::Rows q = result.q();
  const Eigen::VectorXd t = result.columnValues("t");
  for (Eigen::Index k = 0; k < result.rows(); ++k) {
    EXPECT_LT((q.row(k).transpose() - plan.q0()).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t(k);
  }
}

TEST(EquilibriumStart, FreeJointsHaveNoneAndAreRefused) {
  std::string text = kHorizontalUnderGravity;
  text.replace(text.find("control: {kp: [200, 200], kd: [10, 10]}"),
               std::string("control: {kp: [200, 200], kd: [10, 10]}").size(), "");
  EXPECT_THROW((void)parseScenario(text, "free.yaml"), InputError);
}

// Three links with a tip path, started from hub angles of the user's choice.
std::string threeLinks(const std::string& start) {
  return R"(
arm:
  links:
    - {length: 0.4, mass_per_length: 0.5, flexural_rigidity: 4.0, modes: 1}
    - {length: 0.3, mass_per_length: 0.5, flexural_rigidity: 4.0, modes: 1}
    - {length: 0.3, mass_per_length: 0.5, flexural_rigidity: 4.0, modes: 1}
trajectory:
  )" + start +
         R"(
  segments: [{type: line, to: [0.5, 0.3], duration: 1.0}]
control: {kp: [80, 60, 40], kd: [4, 3, 2]}
simulation: {duration: 1.5}
)";
}

TEST(StartTheta, AThreeLinkPathStartsFromTheGivenHubAngles) {
  // theta = (30, -60, -60) deg puts the tip at its forward kinematics; the path starts there.
  const double degree = std::numbers::pi / 180.0;
  const Eigen::Vector3d theta(30 * degree, -60 * degree, -60 * degree);
  const Eigen::Vector2d tip = trajectory::RigidArm({0.4, 0.3, 0.3}).tipPosition(theta);
  const Scenario alone = parseScenario(threeLinks("start_theta_deg: [30, -60, -60]"), "a.yaml");
  EXPECT_LT((alone.initial.theta - theta).norm(), 1e-12);
  const Result result = runScenario(alone);
  EXPECT_TRUE(result.summary.complete);
  const Eigen::Vector2d desired(result.values(0, result.column("x_ref")),
                                result.values(0, result.column("y_ref")));
  EXPECT_LT((desired - tip).norm(), 1e-12);
  // With a start point as well, the two must agree.
  std::ostringstream both;
  both.precision(17);
  both << "start: [" << tip.x() << ", " << tip.y() << "]\n  start_theta_deg: [30, -60, -60]";
  const Scenario agreeing = parseScenario(threeLinks(both.str()), "b.yaml");
  EXPECT_LT((agreeing.initial.theta - theta).norm(), 1e-9);
  try {
    (void)parseScenario(threeLinks("start: [0.8, 0.0]\n  start_theta_deg: [30, -60, -60]"),
                        "c.yaml");
    FAIL() << "a start point away from the hub angles' tip was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("c.yaml: trajectory.start_theta"), std::string::npos)
        << error.what();
  }
}

TEST(DefaultDuration, WithoutASimulationBlockARunLastsItsCommandAndTheSettlingTime) {
  // The paper's semicircle and line (3 s of motion) with no simulation block: 3 s + 2 s.
  const char* const text = R"(
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
trajectory:
  start: [0.9, 0.0]
  segments:
    - {type: arc, center: [0.75, 0.0], sweep_deg: 180, duration: 2.0, timing: bang_bang}
    - {type: line, to: [0.9, 0.0], duration: 1.0, timing: bang_bang}
control: {kp: [200, 200], kd: [10, 10]}
)";
  const Result result = runScenario(parseScenario(text, "default.yaml"));
  ASSERT_TRUE(result.summary.complete);
  EXPECT_NEAR(result.values(result.rows() - 1, result.column("t")), 3.0 + kSettlingTime, 1e-12);
  EXPECT_TRUE(result.summary.residual.measured);
  EXPECT_TRUE(result.summary.warnings.empty());
  // Without a trajectory there is no command to measure the duration by: refused, naming the key.
  const char* const held = R"(
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200], kd: [10]}
)";
  try {
    (void)runScenario(parseScenario(held, "held.yaml"));
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("held.yaml: simulation.duration: expected", 0), 0U)
        << error.what();
  }
}

}  // namespace
}  // namespace flexarm
