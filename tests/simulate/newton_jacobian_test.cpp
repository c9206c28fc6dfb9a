// newtonJacobian(), checked against central differences of the right-hand side y' = [v; a]
// (forward dynamics with the controller's torques): exactly at an equilibrium without gravity,
// where the terms it leaves out vanish, with any controller's feedback (whatever state it reads),
// and elsewhere close enough that the Newton iterations it serves still contract fast.
#include "flexarm/simulate/newton_jacobian.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

#include "flexarm/control/command.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

// y' = [v; a(t, q, v)] with the controller's torques on the joints.
Eigen::VectorXd rightHandSide(const Model& model, Workspace& workspace, Controller& controller,
                              const Eigen::VectorXd& state) {
  const int n = model.coordinateCount();
  const Eigen::VectorXd q = state.head(n);
  const Eigen::VectorXd v = state.tail(n);
  Eigen::VectorXd torques = Eigen::VectorXd::Zero(model.linkCount());
  controller.jointTorques(0.0, q, v, torques);
  Eigen::VectorXd applied = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < model.linkCount(); ++i) {
    applied(model.jointIndices()[static_cast<std::size_t>(i)]) = torques(i);
  }
  forwardDynamics(model, workspace, q, v, applied);
  Eigen::VectorXd derivative(2 * n);
  derivative << v, workspace.accelerations;
  return derivative;
}

// The whole Jacobian of the right-hand side by central differences.
Eigen::MatrixXd centralDifferences(const Model& model, Controller& controller,
                                   const Eigen::VectorXd& state) {
  Workspace workspace(model);
  const auto size = state.size();
  Eigen::MatrixXd jacobian(size, size);
  for (Eigen::Index k = 0; k < size; ++k) {
    const double step = 1e-6 * std::max(1.0, std::abs(state(k)));
    Eigen::VectorXd plus = state;
    Eigen::VectorXd minus = state;
    plus(k) += step;
    minus(k) -= step;
    jacobian.col(k) = (rightHandSide(model, workspace, controller, plus) -
                       rightHandSide(model, workspace, controller, minus)) /
                      (2.0 * step);
  }
  return jacobian;
}

Eigen::MatrixXd stiffJacobian(const Model& model, Controller& controller,
                              const Eigen::VectorXd& state, bool torques_held = false) {
  const int n = model.coordinateCount();
  Workspace workspace(model);
  NewtonJacobianWorkspace scratch(model);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Constant(2 * n, 2 * n, 7.0);  // all overwritten
  newtonJacobian(model, workspace, controller, 0.0, state.head(n), state.tail(n), torques_held,
                 scratch, jacobian);
  return jacobian;
}

// A law that reads the deflections too (a strain-gauge feedback of the kind a user might write):
// tau_i = -k_i (sum of link i's modal coordinates) - c_i (their rates) - Kp theta_i - Kd
// theta_i'.
class DeflectionReadingController final : public Controller {
 public:
  using Controller::Controller;

 protected:
  void computeTorques(double, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) override {
    for (int i = 0; i < model().linkCount(); ++i) {
      const LinkModel& link = model().link(i);
      const int o = link.coordinate_offset;
      const double deflection = q.segment(o + 1, link.modes).sum();
      const double rate = v.segment(o + 1, link.modes).sum();
      torques(i) = -300.0 * (i + 1) * deflection - 4.0 * rate - 150.0 * q(o) - 8.0 * v(o);
    }
  }
};

// The states a simulation passes through, one per output row.
class StateCollector final : public SampleSink {
 public:
  void record(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const Eigen::VectorXd& /*torques*/) override {
    Eigen::VectorXd state(q.size() + v.size());
    state << q, v;
    states.push_back(state);
  }
  std::vector<Eigen::VectorXd> states;
};

ControllerSettings paperGains() {
  ControllerSettings gains;
  gains.kp = Eigen::Vector2d(200, 200);
  gains.kd = Eigen::Vector2d(10, 10);
  return gains;
}

TEST(NewtonJacobian, AtAnEquilibriumWithoutGravityItIsTheWholeJacobian) {
  // The hubs held by PD at their reference, the links undeformed, at rest: a = 0, so the
  // derivatives left out (of M(q) a, of the velocity products, of gravity) all vanish.
  const Model model = Model::build(testing::paperArm(2));
  HoldCommand target(Eigen::Vector2d(0.45, -0.9));
  PD controller(model, paperGains().kp, paperGains().kd, target);
  const int n = model.coordinateCount();
  Eigen::VectorXd state = Eigen::VectorXd::Zero(2 * n);
  state(model.jointIndices()[0]) = 0.45;
  state(model.jointIndices()[1]) = -0.9;
  const Eigen::MatrixXd expected = centralDifferences(model, controller, state);
  EXPECT_LE((stiffJacobian(model, controller, state) - expected).norm(), 1e-6 * expected.norm());
}

TEST(NewtonJacobian, AnArmWithoutControllerAtRestHasOnlyItsElasticPart) {
  // Unequal links, three modes on one: the modal blocks sit at each link's own offset.
  ArmParameters arm = testing::irregularArm(2, 3);
  arm.gravity = 0.0;
  const Model model = Model::build(arm);
  ZeroTorque free(model);
  Eigen::VectorXd state = Eigen::VectorXd::Zero(2 * model.coordinateCount());
  state(model.jointIndices()[1]) = 0.7;
  const Eigen::MatrixXd expected = centralDifferences(model, free, state);
  const Eigen::MatrixXd actual = stiffJacobian(model, free, state);
  EXPECT_LE((actual - expected).norm(), 1e-6 * expected.norm());
}

TEST(NewtonJacobian, HeldTorquesGiveNoFeedback) {
  // A sampled controller's torques are constant between samples: the Jacobian is the free arm's.
  const Model model = Model::build(testing::paperArm(2));
  HoldCommand target(Eigen::Vector2d(0.45, -0.9));
  PD controller(model, paperGains().kp, paperGains().kd, target);
  ZeroTorque free(model);
  Eigen::VectorXd state = Eigen::VectorXd::LinSpaced(2 * model.coordinateCount(), -0.3, 0.8);
  EXPECT_EQ(stiffJacobian(model, controller, state, true), stiffJacobian(model, free, state));
  EXPECT_NE(stiffJacobian(model, controller, state, false), stiffJacobian(model, free, state));
}

TEST(NewtonJacobian, TheFeedbackOfALawThatReadsTheDeflectionsIsIncluded) {
  // At rest, undeformed, without gravity, the only terms are the elastic ones and the law's
  // feedback, here on every coordinate: the Jacobian must be the whole one.
  ArmParameters arm = testing::irregularArm(2, 3);
  arm.gravity = 0.0;
  const Model model = Model::build(arm);
  DeflectionReadingController controller(model);
  const Eigen::VectorXd state = Eigen::VectorXd::Zero(2 * model.coordinateCount());
  const Eigen::MatrixXd expected = centralDifferences(model, controller, state);
  EXPECT_LE((stiffJacobian(model, controller, state) - expected).norm(), 1e-6 * expected.norm());
  // The deflection feedback is there: the free arm's Jacobian differs on the modal columns.
  ZeroTorque free(model);
  const Eigen::MatrixXd without = stiffJacobian(model, free, state);
  const int n = model.coordinateCount();
  EXPECT_GT((expected - without).block(n, 1, n, 2).norm(), 1.0);
}

TEST(NewtonJacobian, AlongAStepResponseTheNewtonIterationsWithTheStiffKindContractFast) {
  // Off equilibrium the terms left out no longer vanish. Modified Newton on
  // (I - gamma J_true) x = b with the matrix I - gamma J converges at the rate of the spectral
  // radius of (I - gamma J)^-1 gamma (J_true - J). CVODE allows three iterations per step and
  // treats a rate of 0.3 as slow; a rate below 0.1 gains a digit per iteration, so three reach
  // 1e-3 of the first correction. Checked over the step sizes BDF takes on this arm (gamma = h
  // beta_0 <= h, h up to a few ms). The states
  // are those of the paper's arm under PD answering a 0.5 rad step of both hubs (every mode rings;
  // the hubs turn at up to a few rad/s), every 10 ms for 1 s.
  const Model model = Model::build(testing::paperArm(2));
  HoldCommand target(Eigen::Vector2d(0.5, -0.5));
  PD controller(model, paperGains().kp, paperGains().kd, target);
  const int n = model.coordinateCount();
  SimulationSettings settings;
  settings.duration = 1.0;
  settings.output_step = 0.01;
  StateCollector collector;
  const SimulationOutcome outcome = simulate(model, controller, Eigen::VectorXd::Zero(n),
                                             Eigen::VectorXd::Zero(n), settings, collector);
  ASSERT_TRUE(outcome.complete) << outcome.message;
  double fastest_hub = 0.0;
  double largest_difference = 0.0;
  for (const Eigen::VectorXd& state : collector.states) {
    fastest_hub = std::max(fastest_hub, std::abs(state(n + model.jointIndices()[1])));
    const Eigen::MatrixXd exact = centralDifferences(model, controller, state);
    const Eigen::MatrixXd stiff = stiffJacobian(model, controller, state);
    largest_difference = std::max(largest_difference, (exact - stiff).norm() / exact.norm());
    for (const double gamma : {1e-4, 1e-3, 3e-3}) {
      const Eigen::MatrixXd newton = Eigen::MatrixXd::Identity(2 * n, 2 * n) - gamma * stiff;
      const Eigen::MatrixXd iteration = newton.partialPivLu().solve(gamma * (exact - stiff));
      EXPECT_LT(iteration.eigenvalues().cwiseAbs().maxCoeff(), 0.1) << "gamma " << gamma;
    }
  }
  // The states do move the arm, and the Jacobian is not the whole one there: else the check
  // would be empty.
  EXPECT_GT(fastest_hub, 1.0);
  EXPECT_GT(largest_difference, 1e-4);
}

}  // namespace
}  // namespace flexarm
