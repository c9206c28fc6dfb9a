// The shaped hub-angle command: it is the convolution it claims to be, its rates are the
// derivatives of its angles, and it comes to rest exactly where the unshaped command does.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexarm/command/command.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

trajectory::PathInverseKinematics paperReference() {
  trajectory::TrajectorySpec spec;
  spec.start = {0.9, 0.0};
  trajectory::SegmentSpec arc;
  arc.type = trajectory::SegmentType::arc;
  arc.center = {0.75, 0.0};
  arc.sweep_deg = 180.0;
  arc.duration = 2.0;
  trajectory::SegmentSpec line;
  line.type = trajectory::SegmentType::line;
  line.to = {0.9, 0.0};
  line.duration = 1.0;
  spec.segments = {arc, line};
  return trajectory::PathInverseKinematics(trajectory::Trajectory(spec),
                                    trajectory::RigidArmKinematics({0.5, 0.5}));
}

struct Sample {
  Eigen::VectorXd angles = Eigen::VectorXd::Zero(2), rates = Eigen::VectorXd::Zero(2),
                  accelerations = Eigen::VectorXd::Zero(2);
};
Sample at(const JointCommand& command, double t) {
  Sample s;
  command.evaluate(t, s.angles, s.rates, s.accelerations);
  return s;
}

TEST(TrajectoryCommand, FixedShaperIsTheConvolutionOfTheCommand) {
  const shaping::ImpulseSequence zvdd = shaping::designShaper("zvdd", 1.8, 0.02);
  const TrajectoryCommand shaped(paperReference(), zvdd);
  const trajectory::PathInverseKinematics unshaped = paperReference();
  for (double t : {0.05, 0.4, 1.0, 1.7, 2.2, 2.9, 3.1, 3.5}) {
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(2);
    for (std::size_t i = 0; i < zvdd.amplitudes.size(); ++i) {
      expected += zvdd.amplitudes[i] * unshaped.at(t - zvdd.times[i]).theta;
    }
    EXPECT_LT((at(shaped, t).angles - expected).norm(), 1e-14) << "t = " << t;
  }
}

TEST(TrajectoryCommand, ShapedCommandEndsExactlyWhereTheUnshapedOneEnds) {
  const trajectory::PathInverseKinematics unshaped = paperReference();
  const TrajectoryCommand fixed(paperReference(), shaping::designShaper("zvdd", 1.8, 0.02));
  ModeSchedule schedule;
  schedule.times = {0.0, 1.0, 2.0, 3.0};
  schedule.frequency_hz = {1.8, 2.1, 1.6, 1.9};
  schedule.damping_ratio = {0.02, 0.02, 0.02, 0.02};
  schedule.prepare();
  shaping::ShaperSpec spec;
  spec.type = "zvdd";
  spec.damping_ratio = 0.02;
  const TrajectoryCommand varying(paperReference(), spec, schedule);
  const Eigen::VectorXd end = unshaped.finalConfiguration();
  for (const TrajectoryCommand* command : {&fixed, &varying}) {
    const double settled = command->settleTime();
    EXPECT_GT(settled, 3.0);
    for (double t : {settled + 1e-9, settled + 0.5, settled + 10.0}) {
      const Sample s = at(*command, t);
      EXPECT_EQ(s.angles(0), end(0));  // to the last bit
      EXPECT_EQ(s.angles(1), end(1));
      EXPECT_EQ(s.rates.norm(), 0.0);
    }
    // And it starts at rest where the unshaped command starts.
    const Sample first = at(*command, 0.0);
    EXPECT_EQ((first.angles - unshaped.initialConfiguration()).norm(), 0.0);
  }
}

TEST(TrajectoryCommand, RatesAndAccelerationsAreDerivativesOfTheAngles) {
  ModeSchedule schedule;
  for (int k = 0; k <= 30; ++k) {
    schedule.times.push_back(0.1 * k);
    schedule.frequency_hz.push_back(1.8 + 0.3 * std::sin(0.7 * k));
    schedule.damping_ratio.push_back(0.02);
  }
  schedule.prepare();
  shaping::ShaperSpec spec;
  spec.type = "zvd";
  spec.damping_ratio = 0.02;
  const TrajectoryCommand varying(paperReference(), spec, schedule);
  const TrajectoryCommand fixed(paperReference(), shaping::designShaper("zv", 2.0, 0.0));
  for (const TrajectoryCommand* command : {&fixed, &varying}) {
    for (double t : {0.33, 0.81, 1.47, 2.61, 3.2}) {
      const double h = 1e-5;
      const Sample s = at(*command, t), plus = at(*command, t + h), minus = at(*command, t - h);
      EXPECT_LT((s.rates - (plus.angles - minus.angles) / (2 * h)).norm(), 1e-6) << "t = " << t;
      EXPECT_LT((s.accelerations - (plus.rates - minus.rates) / (2 * h)).norm(), 1e-4)
          << "t = " << t;
    }
  }
}

TEST(ModeSchedule, SplineInterpolatesItsSamplesAndIsSmooth) {
  ModeSchedule schedule;
  for (int k = 0; k <= 10; ++k) {
    schedule.times.push_back(0.2 * k);
    schedule.frequency_hz.push_back(2.0 + std::sin(k * 0.5));
    schedule.damping_ratio.push_back(0.01);
  }
  schedule.prepare();
  for (std::size_t k = 0; k < schedule.times.size(); ++k) {
    EXPECT_NEAR(schedule.frequencyAt(schedule.times[k]), schedule.frequency_hz[k], 1e-14);
  }
  // Continuous slope across a knot.
  const double h = 1e-6, knot = 0.8;
  const double left = (schedule.frequencyAt(knot) - schedule.frequencyAt(knot - h)) / h;
  const double right = (schedule.frequencyAt(knot + h) - schedule.frequencyAt(knot)) / h;
  EXPECT_NEAR(left, right, 1e-4);
}

}  // namespace
}  // namespace flexarm
