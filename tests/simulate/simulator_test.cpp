// Time integration: conservation of energy, convergence under tighter tolerances, the rigid limit
// of very stiff links, and the stiff PD-controlled arm.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "support/recorded_rows.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

using Rows = testing::RecordedRows;

TEST(Simulator, ConservesTheTotalEnergyOfTheFreeUndampedArm) {
  // Two links with two modes, payload and hubs, gravity, started with rates and deflections.
  ArmParameters arm = testing::irregularArm(2, 2);
  const Model model = Model::build(arm);
  ZeroTorque free(model);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), v0 = Eigen::VectorXd::Zero(6);
  q0 << 0.3, 0.004, -0.001, -0.7, 0.003, 0.0005;
  v0 << 1.5, -0.05, 0.02, -2.0, 0.1, -0.03;
  SimulationSettings settings;
  settings.duration = 5.0;
  settings.output_step = 0.01;
  settings.rtol = 1e-12;
  settings.atol = 1e-14;
  Rows rows;
  const SimulationOutcome outcome = simulate(model, free, q0, v0, settings, rows);
  ASSERT_TRUE(outcome.complete) << outcome.message;
  Workspace ws(model);
  auto energy = [&](std::size_t k) {
    return kineticEnergy(model, ws, rows.positions[k], rows.velocities[k]) +
           elasticEnergy(model, rows.positions[k]) + gravityEnergy(model, ws, rows.positions[k]);
  };
  const double initial = energy(0);
  // Gravity's zero is arbitrary; measure against the energy that actually moves.
  const double scale = kineticEnergy(model, ws, rows.positions[0], rows.velocities[0]) +
                       elasticEnergy(model, rows.positions[0]);
  double worst = 0.0;
  for (std::size_t k = 0; k < rows.times.size(); ++k) {
    worst = std::max(worst, std::abs(energy(k) - initial));
  }
  EXPECT_LT(worst / std::max(std::abs(initial), scale), 1e-7);
  EXPECT_EQ(rows.times.size(), 501U);
  EXPECT_DOUBLE_EQ(rows.times.back(), 5.0);
}

TEST(Simulator, HalvingTheTolerancesChangesTheFreeFallByLessThanAMicroradian) {
  // The paper's validation: two 1 m links, EI = 1000 N m^2, 1 kg/m, from (-90 deg, 5 deg).
  ArmParameters arm;
  arm.links = {{.length = 1.0, .mass_per_length = 1.0, .flexural_rigidity = 1000.0, .modes = 2},
               {.length = 1.0, .mass_per_length = 1.0, .flexural_rigidity = 1000.0, .modes = 2}};
  arm.gravity = 9.81;
  const Model model = Model::build(arm);
  ZeroTorque free(model);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), v0 = Eigen::VectorXd::Zero(6);
  q0(0) = -std::numbers::pi / 2;
  q0(3) = 5.0 * std::numbers::pi / 180;
  SimulationSettings settings;  // the preset's tolerances: rtol 1e-8, atol 1e-10
  settings.duration = 5.0;
  settings.output_step = 0.01;
  Rows coarse, fine;
  ASSERT_TRUE(simulate(model, free, q0, v0, settings, coarse).complete);
  settings.rtol /= 2;
  settings.atol /= 2;
  ASSERT_TRUE(simulate(model, free, q0, v0, settings, fine).complete);
  double worst = 0.0;
  for (std::size_t k = 0; k < coarse.times.size(); ++k) {
    worst = std::max({worst, std::abs(coarse.positions[k](0) - fine.positions[k](0)),
                      std::abs(coarse.positions[k](3) - fine.positions[k](3))});
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Simulator, VeryStiffLinksConvergeToTheRigidArm) {
  // The same arm with EI growing by factors of 100: the hub angles approach the rigid arm's,
  // the difference shrinking with the compliance (like 1/EI).
  auto arm = [](double rigidity, int modes) {
    ArmParameters p;
    // Some modal damping lets the integrator step over the ever faster elastic vibrations once
    // they have decayed; it does not change the rigid limit.
    p.links = {{.length = 0.7,
                .mass_per_length = 1.2,
                .flexural_rigidity = rigidity,
                .modes = modes,
                .modal_damping = 0.05},
               {.length = 0.5,
                .mass_per_length = 0.8,
                .flexural_rigidity = rigidity,
                .modes = modes,
                .modal_damping = 0.05}};
    p.gravity = 9.81;
    p.payload.mass = 0.1;
    return p;
  };
  SimulationSettings settings;
  settings.duration = 1.0;
  settings.output_step = 0.01;
  settings.rtol = 1e-10;
  settings.atol = 1e-12;
  auto finalAngles = [&](const ArmParameters& p) {
    const Model model = Model::build(p);
    ZeroTorque free(model);
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.coordinateCount());
    q0(0) = 0.2;
    q0(model.jointIndices()[1]) = 0.5;
    Rows rows;
    EXPECT_TRUE(
        simulate(model, free, q0, Eigen::VectorXd::Zero(q0.size()), settings, rows).complete);
    return Eigen::Vector2d(rows.positions.back()(0),
                           rows.positions.back()(model.jointIndices()[1]));
  };
  const Eigen::Vector2d rigid = finalAngles(arm(1.0, 0));
  double previous = 1e9;
  for (double rigidity : {1e2, 1e4, 1e6}) {
    const double difference = (finalAngles(arm(rigidity, 2)) - rigid).norm();
    EXPECT_LT(difference, previous / 20.0) << "EI = " << rigidity;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(Simulator, IntegratesTheStiffPdArmInFewSteps) {
  // The paper's arm without hub inertia under Kp = 200, Kd = 10 has closed-loop eigenvalues near
  // -1e5 1/s: an explicit method would need ~1e5 steps for 3 s. BDF takes the fast decay in
  // stride. A step in the command (0.1 rad on joint 1) excites every mode.
  const Model model = Model::build(testing::paperArm(2));
  ControllerSettings gains;
  gains.kp = Eigen::Vector2d(200, 200);
  gains.kd = Eigen::Vector2d(10, 10);
  HoldCommand target(Eigen::Vector2d(0.1, 0.0));
  const auto controller = makeController(model, gains, target);
  SimulationSettings settings;
  settings.duration = 3.0;
  settings.output_step = 0.001;
  Rows rows;
  const SimulationOutcome outcome = simulate(model, *controller, Eigen::VectorXd::Zero(6),
                                             Eigen::VectorXd::Zero(6), settings, rows);
  ASSERT_TRUE(outcome.complete) << outcome.message;
  EXPECT_LT(outcome.steps, 20000);
  EXPECT_EQ(rows.times.size(), 3001U);
  // And it is accurate: a run at rtol 1e-11 agrees to better than 1e-6 rad in the hub angles.
  settings.rtol = 1e-11;
  settings.atol = 1e-13;
  Rows reference;
  ASSERT_TRUE(simulate(model, *controller, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6),
                       settings, reference)
                  .complete);
  double worst = 0.0;
  for (std::size_t k = 0; k < rows.times.size(); ++k) {
    worst = std::max({worst, std::abs(rows.positions[k](0) - reference.positions[k](0)),
                      std::abs(rows.positions[k](3) - reference.positions[k](3))});
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Simulator, ReportsDivergenceWithTheTimeReachedAndKeepsTheRows) {
  // A negative proportional gain pushes the arm away from its command: it spins up until its
  // links bend past their length.
  const Model model = Model::build(testing::paperArm(2));
  ControllerSettings gains;
  gains.kp = Eigen::Vector2d(-200, -200);
  gains.kd = Eigen::Vector2d(10, 10);
  HoldCommand target(Eigen::Vector2d(0.1, 0.0));
  const auto controller = makeController(model, gains, target);
  SimulationSettings settings;
  settings.duration = 20.0;
  settings.output_step = 0.01;
  Rows rows;
  const SimulationOutcome outcome = simulate(model, *controller, Eigen::VectorXd::Zero(6),
                                             Eigen::VectorXd::Zero(6), settings, rows);
  EXPECT_FALSE(outcome.complete);
  EXPECT_LT(outcome.time_reached, 20.0);
  EXPECT_NE(outcome.message.find("at t = "), std::string::npos) << outcome.message;
  EXPECT_EQ(static_cast<long>(rows.times.size()), outcome.rows);
  EXPECT_GT(rows.times.size(), 1U);
}

}  // namespace
}  // namespace flexarm
