// The commands: the shaped hub-angle command is the convolution it claims to be (whole, by parts
// overlapped, by parts one after another), its rates are the derivatives of its angles, and it
// comes to rest exactly where the unshaped command does; the sampled command interpolates its
// samples with continuous rates; joint moves and spin-ups follow their closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "flexarm/command/commands.hpp"
#include "flexarm/command/mode_schedule.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/shaping/designs.hpp"
#include "support/paper_task.hpp"

namespace flexarm {
namespace {

std::shared_ptr<const PathCommand> paperCommand() {
  return std::make_shared<PathCommand>(testing::paperPath());
}

struct Sample {
  Eigen::VectorXd angles = Eigen::VectorXd::Zero(2), rates = Eigen::VectorXd::Zero(2),
                  accelerations = Eigen::VectorXd::Zero(2);
};
Sample at(const Command& command, double t) {
  Sample s;
  command.evaluate(t, s.angles, s.rates, s.accelerations);
  return s;
}

// theta_ref(clamp(s, begin, end)) - theta_ref(begin): the piece of the unshaped command.
Eigen::VectorXd piece(const trajectory::PathInverseKinematics& unshaped, double s, double begin,
                      double end) {
  return unshaped.at(std::clamp(s, begin, end)).theta - unshaped.at(begin).theta;
}

TEST(ShapedCommand, AWholeShaperIsTheConvolutionOfTheCommand) {
  const shaping::Shaper zvdd = shaping::designShaper("zvdd", 1.8, 0.02);
  const auto shaped = shapeWhole(paperCommand(), zvdd);
  const trajectory::PathInverseKinematics unshaped = testing::paperPath();
  for (double t : {0.05, 0.4, 1.0, 1.7, 2.2, 2.9, 3.1, 3.5}) {
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(2);
    for (std::size_t i = 0; i < zvdd.amplitudes.size(); ++i) {
      expected += zvdd.amplitudes[i] * unshaped.at(t - zvdd.times[i]).theta;
    }
    EXPECT_LT((at(*shaped, t).angles - expected).norm(), 1e-14) << "t = " << t;
  }
}

TEST(ShapedCommand, PartsShapedOneAfterAnotherAreTheirDelayedConvolutions) {
  // The paper's procedure: the arc shaped for one mode, then the line, starting when the shaped
  // arc has ended: theta(0) + sum_j sum_i A_ji D_j(t - s_j - t_ji), s_2 = length of shaper 1.
  const shaping::Shaper first = shaping::designShaper("zvdd", 3.6139, 0.025);
  const shaping::Shaper second = shaping::designShaper("zvdd", 5.3319, 0.025);
  const auto sequential = shapeParts(paperCommand(), {first, second}, ShaperScheme::kSequential);
  const auto overlapped = shapeParts(paperCommand(), {first, second}, ShaperScheme::kOverlapped);
  const trajectory::PathInverseKinematics unshaped = testing::paperPath();
  const Eigen::VectorXd start = unshaped.initialConfiguration();
  for (double t : {0.1, 1.3, 2.1, 2.35, 2.8, 3.3, 3.6}) {
    Eigen::VectorXd one_after = start;
    Eigen::VectorXd together = start;
    for (std::size_t i = 0; i < first.size(); ++i) {
      one_after += first.amplitudes[i] * piece(unshaped, t - first.times[i], 0.0, 2.0);
      together += first.amplitudes[i] * piece(unshaped, t - first.times[i], 0.0, 2.0);
    }
    for (std::size_t i = 0; i < second.size(); ++i) {
      one_after +=
          second.amplitudes[i] * piece(unshaped, t - first.length() - second.times[i], 2.0, 3.0);
      together += second.amplitudes[i] * piece(unshaped, t - second.times[i], 2.0, 3.0);
    }
    EXPECT_LT((at(*sequential, t).angles - one_after).norm(), 1e-13) << "t = " << t;
    EXPECT_LT((at(*overlapped, t).angles - together).norm(), 1e-13) << "t = " << t;
  }
  // The sequential command comes to rest the sum of the two lengths after the unshaped one.
  EXPECT_NEAR(sequential->restTime() - 3.0, first.length() + second.length(), 1e-15);
  EXPECT_NEAR(overlapped->restTime() - 3.0, second.length(), 1e-15);
}

TEST(ShapedCommand, EndsExactlyWhereTheUnshapedOneEnds) {
  const trajectory::PathInverseKinematics unshaped = testing::paperPath();
  const shaping::Shaper zvdd = shaping::designShaper("zvdd", 1.8, 0.02);
  const shaping::Shaper ei = shaping::designShaper("ei", 2.1, 0.02);
  const auto whole = shapeWhole(paperCommand(), zvdd);
  const auto overlapped = shapeParts(paperCommand(), {zvdd, ei}, ShaperScheme::kOverlapped);
  const auto sequential = shapeParts(paperCommand(), {zvdd, ei}, ShaperScheme::kSequential);
  const Eigen::VectorXd end = unshaped.finalConfiguration();
  for (const ShapedCommand* command : {whole.get(), overlapped.get(), sequential.get()}) {
    const double settled = command->restTime();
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

// The rates and accelerations a command reports against central differences of its angles and
// rates, at times away from its discontinuities.
void expectConsistentDerivatives(const Command& command, std::initializer_list<double> times) {
  for (double t : times) {
    const double h = 1e-5;
    const Sample s = at(command, t), plus = at(command, t + h), minus = at(command, t - h);
    EXPECT_LT((s.rates - (plus.angles - minus.angles) / (2 * h)).norm(), 1e-6) << "t = " << t;
    EXPECT_LT((s.accelerations - (plus.rates - minus.rates) / (2 * h)).norm(), 1e-4) << "t = " << t;
  }
}

TEST(ShapedCommand, RatesAndAccelerationsAreDerivativesOfTheAngles) {
  const shaping::Shaper zv = shaping::designShaper("zv", 2.0, 0.0);
  const shaping::Shaper zvd = shaping::designShaper("zvd", 1.7, 0.02);
  expectConsistentDerivatives(*shapeWhole(paperCommand(), zv), {0.33, 0.81, 1.47, 2.61, 3.2});
  expectConsistentDerivatives(*shapeParts(paperCommand(), {zv, zvd}, ShaperScheme::kOverlapped),
                              {0.33, 0.81, 1.47, 2.61, 3.2});
  expectConsistentDerivatives(*shapeParts(paperCommand(), {zv, zvd}, ShaperScheme::kSequential),
                              {0.33, 0.81, 1.47, 2.61, 3.2, 3.5});
}

TEST(JointCommand, InterpolatesItsSamplesWithContinuousRatesAndAccelerations) {
  std::vector<double> times;
  Eigen::MatrixXd angles(9, 2);
  for (int k = 0; k < 9; ++k) {
    const double t = 0.25 * k + 0.01 * k * k;
    times.push_back(t);
    angles(k, 0) = std::sin(1.3 * t);
    angles(k, 1) = 0.5 - 0.2 * t * t;
  }
  const JointCommand command(times, angles);
  for (int k = 0; k < 9; ++k) {
    EXPECT_NEAR(at(command, times[static_cast<std::size_t>(k)]).angles(0), angles(k, 0), 1e-15);
  }
  // Rates and accelerations continuous across an interior sample, and the derivatives of the
  // angles in between.
  const double knot = times[4], h = 1e-7;
  EXPECT_NEAR(at(command, knot - h).rates(0), at(command, knot + h).rates(0), 1e-6);
  EXPECT_NEAR(at(command, knot - h).accelerations(1), at(command, knot + h).accelerations(1), 1e-5);
  expectConsistentDerivatives(command, {0.1, 0.6, 1.1, 1.9, 2.3});
  // Natural end conditions: no acceleration at the ends; at rest beyond them.
  EXPECT_NEAR(at(command, times.front() + 1e-9).accelerations.norm(), 0.0, 1e-6);
  EXPECT_EQ(at(command, times.back() + 1.0).rates.norm(), 0.0);
  EXPECT_EQ(at(command, times.back() + 1.0).angles, Eigen::VectorXd(angles.row(8).transpose()));
}

TEST(JointTrajectory, AMoveReachesItsTargetUnderItsTimingLaw) {
  trajectory::SegmentSpec move;
  move.type = trajectory::SegmentType::kJoint;
  move.joint_target = Eigen::Vector2d(1.0, -0.5);
  move.duration = 2.0;
  move.timing = trajectory::TimingLaw::kQuintic;
  const JointMoves command(trajectory::JointTrajectory(Eigen::Vector2d(0.2, 0.3), {move}));
  // The quintic 10 tau^3 - 15 tau^4 + 6 tau^5 of the change, tau = t / T.
  const double tau = 0.3;
  const double sigma = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
  EXPECT_NEAR(at(command, 0.6).angles(0), 0.2 + 0.8 * sigma, 1e-15);
  EXPECT_NEAR(at(command, 0.6).angles(1), 0.3 - 0.8 * sigma, 1e-15);
  EXPECT_EQ(at(command, 2.0).angles, Eigen::Vector2d(1.0, -0.5));
  EXPECT_EQ(at(command, 5.0).rates.norm(), 0.0);
  expectConsistentDerivatives(command, {0.1, 0.7, 1.3, 1.9});
}

TEST(JointTrajectory, ASpinUpFollowsKaneRyanBanerjeesProfile) {
  // theta'(t) = (W/T)(t - (T/2 pi) sin(2 pi t / T)) up to T, then W: theta(T) = W T / 2.
  const double rate = 4.0, ramp = 15.0;
  trajectory::SegmentSpec spin;
  spin.type = trajectory::SegmentType::kSpinUp;
  spin.joint_rate = Eigen::VectorXd::Constant(1, rate);
  spin.duration = ramp;
  const JointMoves command(trajectory::JointTrajectory(Eigen::VectorXd::Zero(1), {spin}));
  const double t = 6.0;
  const double expected_rate =
      rate / ramp * (t - ramp / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi * t / ramp));
  Eigen::VectorXd angles(1), rates(1), accelerations(1);
  command.evaluate(t, angles, rates, accelerations);
  EXPECT_NEAR(rates(0), expected_rate, 1e-13);
  command.evaluate(ramp, angles, rates, accelerations);
  EXPECT_NEAR(angles(0), rate * ramp / 2.0, 1e-12);
  EXPECT_NEAR(rates(0), rate, 1e-13);
  command.evaluate(ramp + 2.0, angles, rates, accelerations);
  EXPECT_NEAR(angles(0), rate * ramp / 2.0 + 2.0 * rate, 1e-12);
  EXPECT_EQ(accelerations(0), 0.0);
  for (double time : {1.0, 7.5, 14.0}) {
    const double h = 1e-5;
    Eigen::VectorXd a(1), r(1), c(1), a2(1), r2(1), c2(1);
    command.evaluate(time + h, a, r, c);
    command.evaluate(time - h, a2, r2, c2);
    command.evaluate(time, angles, rates, accelerations);
    EXPECT_NEAR(rates(0), (a(0) - a2(0)) / (2 * h), 1e-8);
    EXPECT_NEAR(accelerations(0), (r(0) - r2(0)) / (2 * h), 1e-7);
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
