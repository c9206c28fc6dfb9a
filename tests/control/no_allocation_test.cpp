// The controllers' entry, Controller::jointTorques, runs inside the simulator's right-hand side
// (and its Newton Jacobian's differences) and so does the command it samples: neither may
// allocate. This executable links the counting allocator of tests/support/counting_allocator.hpp
// (operator new and, on glibc, malloc and its relatives, which Eigen's dynamic matrices use) and
// counts, after each controller and command is built, what their evaluations allocate: every
// built-in law (PD, PD with deflection feedback, LQR's state feedback), with and without the
// rigid feed-forward and the torque limits, and every kind of command.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "flexarm/command/commands.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/shaping/designs.hpp"
#include "support/counting_allocator.hpp"
#include "support/paper_task.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

using testing::allocationsOf;

// Written so that the optimiser keeps the work.
volatile double sink = 0.0;

TEST(CountingAllocator, SeesEigenHeapVectors) {
  if (!testing::countsMalloc()) {
    GTEST_SKIP() << "malloc is not counted here (AddressSanitizer or not glibc)";
  }
  EXPECT_GE(allocationsOf([] {
              const Eigen::VectorXd x = Eigen::VectorXd::Constant(64, sink + 1.0);
              sink = x.sum();
            }),
            1);
}

ControllerSettings settingsOf(ControlLaw law, bool feedforward, bool limited) {
  ControllerSettings settings;
  settings.law = law;
  settings.kp = Eigen::Vector2d(200, 200);
  settings.kd = Eigen::Vector2d(10, 10);
  settings.deflection_gain = Eigen::Vector2d(30, -20);
  settings.deflection_rate_gain = Eigen::Vector2d(8, 8);
  settings.lqr.theta = Eigen::Vector2d(1e4, 1e4);
  settings.lqr.tip_deflection = Eigen::Vector2d(1e6, 1e6);
  settings.lqr.dtheta = Eigen::Vector2d(10, 10);
  settings.lqr.modal = 1.0;
  settings.lqr.torque = Eigen::Vector2d(1.0, 1.0);
  if (feedforward) {
    settings.feedforward = Feedforward::kRigidInverseDynamics;
  }
  if (limited) {
    settings.torque_limit = Eigen::Vector2d(3.0, 1.5);  // some samples below are clipped
  }
  return settings;
}

// The torques at many times and states along the paper's path, as the integrator asks for them
// (the same time repeatedly, then the next); returns the allocations.
long allocationsOfTorques(Controller& controller, const Model& model) {
  const int n = model.coordinateCount();
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -0.01, 0.02);
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(n, 0.3, -0.2);
  Eigen::VectorXd torques(model.linkCount());
  double checksum = 0.0;
  const long allocations = allocationsOf([&] {
    for (int k = 0; k <= 400; ++k) {
      const double t = 3.6 * k / 400.0 - 0.1;  // before, along and after the path
      for (int repeat = 0; repeat < 2; ++repeat) {
        q(0) = 0.45 + 0.1 * std::sin(t + repeat);
        controller.jointTorques(t, q, v, torques);
        checksum += torques.sum();
      }
    }
  });
  sink = checksum;
  return allocations;
}

TEST(JointTorques, OfEveryBuiltInLawAllocateNothing) {
  const Model model = Model::build(testing::loadedArm(false));  // tip masses, gravity
  const PathCommand command(testing::paperPath());
  for (const ControlLaw law : {ControlLaw::kPd, ControlLaw::kPdDeflection, ControlLaw::kLqr}) {
    for (const bool feedforward : {false, true}) {
      for (const bool limited : {false, true}) {
        const std::unique_ptr<Controller> controller =
            makeController(model, settingsOf(law, feedforward, limited), command);
        EXPECT_EQ(allocationsOfTorques(*controller, model), 0)
            << nameOf(kControlLawNames, law) << (feedforward ? ", feed-forward" : "")
            << (limited ? ", torque limits" : "");
      }
    }
  }
}

TEST(JointTorques, OfAStateFeedbackHoldingAConfigurationAllocateNothing) {
  // The law without a command: tau = tau_ref - K (x - x_ref).
  const Model model = Model::build(testing::paperArm(2));
  const auto n = static_cast<Eigen::Index>(model.coordinateCount());
  Eigen::MatrixXd gain(2, 2 * n);
  for (Eigen::Index r = 0; r < gain.rows(); ++r) {
    for (Eigen::Index c = 0; c < gain.cols(); ++c) {
      gain(r, c) = std::sin(1.0 + static_cast<double>(r) + 0.3 * static_cast<double>(c));
    }
  }
  StateFeedback controller(model, gain, Eigen::VectorXd::Zero(2 * n), Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(allocationsOfTorques(controller, model), 0);
}

// Evaluates `command` along [-0.1, 4] s; returns the allocations.
long allocationsOfEvaluations(const Command& command) {
  const auto n = static_cast<Eigen::Index>(command.jointCount());
  Eigen::VectorXd angles(n), rates(n), accelerations(n);
  double checksum = 0.0;
  const long allocations = allocationsOf([&] {
    for (int k = 0; k <= 400; ++k) {
      const double t = 4.1 * k / 400.0 - 0.1;
      command.evaluate(t, angles, rates, accelerations);
      checksum += angles.sum() + rates.sum() + accelerations.sum();
    }
  });
  sink = checksum;
  return allocations;
}

TEST(CommandEvaluation, OfEveryKindOfCommandAllocatesNothing) {
  const auto path = std::make_shared<const PathCommand>(testing::paperPath());
  EXPECT_EQ(allocationsOfEvaluations(*path), 0) << "tip path";
  EXPECT_EQ(allocationsOfEvaluations(HoldCommand(Eigen::Vector2d(0.4, -0.8))), 0) << "hold";

  trajectory::SegmentSpec move;
  move.type = trajectory::SegmentType::kJoint;
  move.joint_target = Eigen::Vector2d(1.0, -0.5);
  move.duration = 2.0;
  move.timing = trajectory::TimingLaw::kQuintic;
  trajectory::SegmentSpec spin;
  spin.type = trajectory::SegmentType::kSpinUp;
  spin.joint_rate = Eigen::Vector2d(4.0, 0.0);
  spin.duration = 1.5;
  EXPECT_EQ(allocationsOfEvaluations(
                JointMoves(trajectory::JointTrajectory(Eigen::Vector2d(0.2, 0.3), {move}))),
            0)
      << "joint move";
  EXPECT_EQ(allocationsOfEvaluations(
                JointMoves(trajectory::JointTrajectory(Eigen::Vector2d::Zero(), {spin}))),
            0)
      << "spin-up";

  std::vector<double> times;
  Eigen::MatrixXd samples(9, 2);
  for (int k = 0; k < 9; ++k) {
    times.push_back(0.4 * k);
    samples(k, 0) = std::sin(1.3 * times.back());
    samples(k, 1) = 0.5 - 0.2 * times.back();
  }
  EXPECT_EQ(allocationsOfEvaluations(JointCommand(times, samples)), 0) << "samples";

  const shaping::Shaper zv = shaping::designShaper("zv", 1.8, 0.02);
  const shaping::Shaper zvdd = shaping::designShaper("zvdd", 1.8, 0.02);
  EXPECT_EQ(allocationsOfEvaluations(*shapeWhole(path, zvdd)), 0) << "shaped whole";
  EXPECT_EQ(allocationsOfEvaluations(*shapeParts(path, {zv, zvdd}, ShaperScheme::kSequential)), 0)
      << "shaped by parts";
  EXPECT_EQ(allocationsOfEvaluations(*shapePathTiming(*path, {zv, zvdd})), 0)
      << "path-space shaping";
}

}  // namespace
}  // namespace flexarm
