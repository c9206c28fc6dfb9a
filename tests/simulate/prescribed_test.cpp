// Prescribed motion: the joints follow the given motion exactly, the links respond, and the
// torques recorded are those that drive the joints so, checked by the O(N) forward dynamics (an
// algorithm the prescribed integration does not use) and by the energy the torques put in.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flexarm/command/commands.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "support/recorded_rows.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

using AllRows = testing::RecordedRows;

// Both joints of the paper's arm swung by quintic moves and back (rest to rest).
JointMoves swing() {
  trajectory::SegmentSpec out;
  out.type = trajectory::SegmentType::kJoint;
  out.joint_target = Eigen::Vector2d(1.2, -0.3);
  out.duration = 0.8;
  out.timing = trajectory::TimingLaw::kQuintic;
  trajectory::SegmentSpec back = out;
  back.joint_target = Eigen::Vector2d(0.4, -0.9);
  back.duration = 0.6;
  return JointMoves(trajectory::JointTrajectory(Eigen::Vector2d(0.4, -0.9), {out, back}));
}

TEST(PrescribedMotion, TheJointsFollowTheMotionAndTheTorquesDriveThemSo) {
  ArmParameters parameters = testing::paperArm(2, 0.05);
  parameters.links[0].hub_inertia = 0.004;
  const Model model = Model::build(parameters);
  const JointMoves motion = swing();
  SimulationSettings settings;
  settings.duration = 2.0;
  settings.output_step = 0.01;
  settings.rtol = 1e-10;
  settings.atol = 1e-12;
  AllRows rows;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.coordinateCount());
  const SimulationOutcome outcome = simulatePrescribed(model, motion, zero, zero, settings, rows);
  ASSERT_TRUE(outcome.complete) << outcome.message;
  Workspace workspace(model);
  Eigen::VectorXd angles(2), rates(2), accelerations(2);
  double largest_deflection = 0.0;
  for (std::size_t k = 0; k < rows.times.size(); ++k) {
    motion.evaluate(rows.times[k], angles, rates, accelerations);
    for (int i = 0; i < 2; ++i) {
      const int o = model.jointIndices()[static_cast<std::size_t>(i)];
      EXPECT_NEAR(rows.positions[k](o), angles(i), 1e-10);
      EXPECT_NEAR(rows.velocities[k](o), rates(i), 1e-10);
    }
    // The recorded torques, applied to the free arm in this state, give the prescribed joint
    // accelerations.
    Eigen::VectorXd applied = Eigen::VectorXd::Zero(model.coordinateCount());
    for (int i = 0; i < 2; ++i) {
      applied(model.jointIndices()[static_cast<std::size_t>(i)]) = rows.torque[k](i);
    }
    forwardDynamics(model, workspace, rows.positions[k], rows.velocities[k], applied);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(workspace.accelerations(model.jointIndices()[static_cast<std::size_t>(i)]),
                  accelerations(i), 1e-8 * (1.0 + accelerations.cwiseAbs().maxCoeff()))
          << "t = " << rows.times[k];
    }
    largest_deflection = std::max(largest_deflection, rows.positions[k].cwiseAbs()(1));
  }
  EXPECT_GT(largest_deflection, 1e-4);  // the links did bend
}

TEST(PrescribedMotion, TheTorquesWorkIsTheEnergyTheArmGains) {
  // No damping, no gravity: the work of the joint torques, int tau . theta' dt, is the change of
  // kinetic plus elastic energy.
  const Model model = Model::build(testing::paperArm(2));
  const JointMoves motion = swing();
  SimulationSettings settings;
  settings.duration = 1.0;  // the arm mid-motion at the end: its energy is not back to zero
  settings.output_step = 1e-4;
  settings.rtol = 1e-11;
  settings.atol = 1e-13;
  AllRows rows;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.coordinateCount());
  ASSERT_TRUE(simulatePrescribed(model, motion, zero, zero, settings, rows).complete);
  Workspace workspace(model);
  const auto power = [&](std::size_t k) {
    double p = 0.0;
    for (int i = 0; i < 2; ++i) {
      p +=
          rows.torque[k](i) * rows.velocities[k](model.jointIndices()[static_cast<std::size_t>(i)]);
    }
    return p;
  };
  const auto energy = [&](std::size_t k) {
    return kineticEnergy(model, workspace, rows.positions[k], rows.velocities[k]) +
           elasticEnergy(model, rows.positions[k]);
  };
  // Simpson's rule on the 1e-4 s grid (10000 intervals, even).
  const std::size_t last = rows.times.size() - 1;
  ASSERT_EQ(last % 2, 0U);
  double work = power(0) + power(last);
  for (std::size_t k = 1; k < last; ++k) {
    work += (k % 2 == 1 ? 4.0 : 2.0) * power(k);
  }
  work *= settings.output_step / 3.0;
  const double gained = energy(last) - energy(0);
  EXPECT_GT(std::abs(gained), 0.01);
  EXPECT_NEAR(work, gained, 1e-7 * std::abs(gained));
}

}  // namespace
}  // namespace flexarm
