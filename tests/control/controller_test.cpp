// The joint controller: eq. 16's PD law on the hub angles only, the rigid arm's inverse dynamics
// as feed-forward, torque limits, and the zero-order hold of a sampled controller.
#include <gtest/gtest.h>

#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

// A reference moving as known polynomials, so that rates and accelerations are exact.
class PolynomialReference final : public Command {
 public:
  [[nodiscard]] int jointCount() const override { return 2; }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override {
    angles << 0.3 + 0.5 * t * t, -0.8 + 0.2 * t;
    rates << t, 0.2;
    accelerations << 1.0, 0.0;
  }
};

TEST(Controller, PdActsOnTheHubAnglesAlone) {
  const Model model = Model::build(testing::paperArm(2));
  ControllerSettings settings;
  settings.kp = Eigen::Vector2d(200, 150);
  settings.kd = Eigen::Vector2d(10, 7);
  const PolynomialReference reference;
  const auto controller = makeController(model, settings, reference);
  Eigen::VectorXd q(6), v(6);
  q << 0.25, 0.003, -0.001, -0.75, 0.002, 0.0004;
  v << 0.4, 0.05, 0.01, 0.1, -0.02, 0.03;
  Eigen::VectorXd torques(2);
  const double t = 0.6;
  controller->jointTorques(t, q, v, torques);
  // tau = Kp (theta_d - theta) + Kd (theta_d' - theta'), eq. 16; the deflections do not enter.
  EXPECT_NEAR(torques(0), 200 * (0.3 + 0.5 * t * t - 0.25) + 10 * (t - 0.4), 1e-12);
  EXPECT_NEAR(torques(1), 150 * (-0.8 + 0.2 * t + 0.75) + 7 * (0.2 - 0.1), 1e-12);
}

TEST(Controller, FeedforwardIsTheRigidArmsInverseDynamicsOfTheCommand) {
  ArmParameters arm = testing::paperArm(2, 0.05);
  arm.links[0].hub_inertia = 0.01;
  const Model model = Model::build(arm);
  ControllerSettings settings;
  settings.kp = Eigen::Vector2d(0, 0);
  settings.kd = Eigen::Vector2d(0, 0);
  settings.feedforward = Feedforward::kRigidInverseDynamics;
  const PolynomialReference reference;
  const auto controller = makeController(model, settings, reference);
  Eigen::VectorXd torques(2);
  controller->jointTorques(0.7, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), torques);
  // The same arm with rigid links, driven along the command, needs exactly these torques.
  ArmParameters rigid = arm;
  rigid.links[0].modes = rigid.links[1].modes = 0;
  const Model rigid_model = Model::build(rigid);
  Workspace ws(rigid_model);
  Eigen::VectorXd angles(2), rates(2), accelerations(2);
  reference.evaluate(0.7, angles, rates, accelerations);
  forwardDynamics(rigid_model, ws, angles, rates, torques);
  EXPECT_LT((ws.accelerations - accelerations).norm(), 1e-10);
}

TEST(Controller, TorquesAreClippedToTheirLimits) {
  const Model model = Model::build(testing::paperArm(2));
  ControllerSettings settings;
  settings.kp = Eigen::Vector2d(1e4, 1e4);
  settings.kd = Eigen::Vector2d(0, 0);
  settings.torque_limit = Eigen::Vector2d(2.0, 0.5);
  const HoldCommand reference(Eigen::Vector2d(1.0, -1.0));
  const auto controller = makeController(model, settings, reference);
  Eigen::VectorXd torques(2);
  controller->jointTorques(0.0, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), torques);
  EXPECT_DOUBLE_EQ(torques(0), 2.0);
  EXPECT_DOUBLE_EQ(torques(1), -0.5);
}

class Rows final : public SampleSink {
 public:
  void record(double t, const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/,
              const Eigen::VectorXd& torques) override {
    times.push_back(t);
    torque.push_back(torques(0));
  }
  std::vector<double> times, torque;
};

TEST(Controller, ASampledControllerHoldsItsTorqueBetweenSamples) {
  // One rigid link with a heavy hub, so that a 100 Hz PD loop is stable (T Kd / J = 0.05).
  ArmParameters arm;
  arm.links = {{.length = 0.5, .mass_per_length = 0.4, .modes = 0, .hub_inertia = 0.2}};
  const Model model = Model::build(arm);
  ControllerSettings settings;
  settings.kp = Eigen::VectorXd::Constant(1, 50.0);
  settings.kd = Eigen::VectorXd::Constant(1, 1.0);
  settings.sample_rate = 100.0;
  const HoldCommand reference(Eigen::VectorXd::Constant(1, 0.2));
  const auto controller = makeController(model, settings, reference);
  SimulationSettings simulation;
  simulation.duration = 0.2;
  simulation.output_step = 0.001;
  Rows rows;
  ASSERT_TRUE(simulate(model, *controller, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
                       simulation, rows)
                  .complete);
  // Within each 10 ms sample the recorded torque is constant; it changes at the samples.
  int changes = 0;
  for (std::size_t k = 1; k < rows.times.size(); ++k) {
    const double sample_before = std::floor(rows.times[k - 1] / 0.01 + 1e-9);
    const double sample_now = std::floor(rows.times[k] / 0.01 + 1e-9);
    if (sample_before == sample_now) {
      EXPECT_EQ(rows.torque[k], rows.torque[k - 1]) << "t = " << rows.times[k];
    } else if (rows.torque[k] != rows.torque[k - 1]) {
      ++changes;
    }
  }
  EXPECT_GE(changes, 15);
  // The first torque is the PD law at rest, Kp * 0.2.
  EXPECT_DOUBLE_EQ(rows.torque.front(), 10.0);
}

}  // namespace
}  // namespace flexarm
