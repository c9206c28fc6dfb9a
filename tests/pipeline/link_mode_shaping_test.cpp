// An `auto` shaper shapes the links' vibration, not the servo mode (docs/model.md, "A mode's
// character"): one aluminium link of a user's own under a soft PD has a joint mode, the arm
// swinging nearly rigidly against the controller at about sqrt(Kp / J) / 2 pi, below its link
// mode; the shaper takes the lowest closed-loop mode with most of its energy in the bending.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm {
namespace {

constexpr double kLength = 0.8;
constexpr double kMassPerLength = 2700.0 * 0.04 * 0.003;
constexpr double kHubInertia = 0.02;
constexpr double kPayload = 0.2;
constexpr double kPayloadInertia = 1e-4;

// 0.8 m, 40 x 3 mm, 70 GPa, 2700 kg/m^3, three modes; a 90-degree quintic joint move in 1.5 s.
std::string aluminiumLink(double kp) {
  return "arm:\n  payload: {mass: 0.2, inertia: 1.0e-4}\n  links:\n"
         "    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9,\n"
         "       section: {width: 0.04, thickness: 0.003}, modes: 3, hub_inertia: 0.02}\n"
         "control: {kp: [" +
         std::to_string(kp) +
         "], kd: [0.5]}\n"
         "trajectory:\n  start_theta: [0]\n  segments:\n"
         "    - {type: joint, to_deg: [90], duration: 1.5, timing: quintic}\n"
         "shaper: {type: zvdd}\nsimulation: {output_step: 0.002}\n";
}

class SoftPd : public ::testing::TestWithParam<double> {};

TEST_P(SoftPd, AutoShapesTheLinkModeNotTheServoMode) {
  const double kp = GetParam();
  const Scenario scenario = parseScenario(aluminiumLink(kp), "aluminium.yaml");
  const Model model = Model::build(scenario.arm);
  Workspace workspace(model);
  const ModalAnalysis modes =
      closedLoopModes(model, workspace, Eigen::VectorXd::Zero(1),
                      JointImpedance{.stiffness = Eigen::VectorXd::Constant(1, kp),
                                     .damping = Eigen::VectorXd::Constant(1, 0.5)});
  ASSERT_GE(modes.modes.size(), 2U);
  // The lowest mode is the servo mode: the rigid arm on the PD spring, J the hub, the link about
  // its end and the payload at the tip (its undamped frequency; the bending softens it a little).
  const double inertia = kHubInertia + kMassPerLength * std::pow(kLength, 3) / 3.0 +
                         kPayload * kLength * kLength + kPayloadInertia;
  const double servo_hz = std::sqrt(kp / inertia) / (2.0 * std::numbers::pi);
  const Mode& servo = modes.modes[0];
  EXPECT_FALSE(isLinkMode(servo));
  EXPECT_NEAR(servo.frequency_hz / servo_hz, 1.0, 0.15);
  // The link mode lies between the held link's first two frequencies: holding the joint is one
  // constraint, and the constrained frequencies interlace the free ones (Rayleigh).
  const ModalAnalysis held = rotatingModes(model, workspace, Eigen::VectorXd::Zero(1), 0.0);
  const std::vector<std::size_t> link_modes = modes.linkModes();
  ASSERT_FALSE(link_modes.empty());
  const Mode& link_mode = modes.modes[link_modes.front()];
  EXPECT_GT(link_mode.frequency_hz, held.modes[0].frequency_hz);
  EXPECT_LT(link_mode.frequency_hz, held.modes[1].frequency_hz);
  EXPECT_GT(link_mode.frequency_hz, 5.0 * servo.frequency_hz);

  const Result result = runScenario(scenario);
  ASSERT_TRUE(result.summary.complete) << result.summary.message;
  EXPECT_TRUE(result.summary.within_model);
  EXPECT_NEAR(result.summary.shaper.frequency_hz / link_mode.frequency_hz, 1.0, 1e-12);
  EXPECT_NEAR(result.summary.shaper.damping_ratio / link_mode.damping_ratio, 1.0, 1e-12);
  EXPECT_TRUE(result.summary.warnings.empty()) << result.summary.warnings.front();
}

INSTANTIATE_TEST_SUITE_P(AluminiumLink, SoftPd, ::testing::Values(2.0, 10.0));

}  // namespace
}  // namespace flexarm
