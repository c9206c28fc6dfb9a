// Lines, arcs and the timing laws along a segment.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "flexarm/trajectory/path.hpp"
#include "flexarm/trajectory/timing.hpp"

namespace flexarm::trajectory {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(LinePath, RunsStraightFromStartToEnd) {
  const Eigen::Vector2d from(0.6, 0.0);
  const Eigen::Vector2d to(0.9, 0.4);
  const LinePath line(from, to);
  EXPECT_NEAR(line.length(), 0.5, 1e-15);
  EXPECT_EQ(line.at(line.length()).position, to);
  EXPECT_EQ(line.at(0.0).position, from);
  const PathPoint middle = line.at(0.25);
  EXPECT_LT((middle.position - Eigen::Vector2d(0.75, 0.2)).norm(), 1e-15);
  EXPECT_LT((middle.tangent - Eigen::Vector2d(0.6, 0.8)).norm(), 1e-15);
  EXPECT_EQ(middle.curvature, Eigen::Vector2d::Zero());
  EXPECT_THROW(LinePath(from, from), std::invalid_argument);
}

TEST(ArcPath, KeepsItsRadiusAndEndsWhereTheSweepSays) {
  const Eigen::Vector2d center(0.75, 0.0);
  const Eigen::Vector2d start(0.9, 0.0);
  for (const double sweep : {kPi, -kPi / 3, 2.5 * kPi}) {
    const ArcPath arc(start, center, sweep);
    EXPECT_NEAR(arc.radius(), 0.15, 1e-15);
    EXPECT_NEAR(arc.length(), 0.15 * std::abs(sweep), 1e-15);
    const Eigen::Vector2d expected_end =
        center + 0.15 * Eigen::Vector2d(std::cos(sweep), std::sin(sweep));
    EXPECT_LT((arc.end() - expected_end).norm(), 1e-15);
    EXPECT_EQ(arc.at(arc.length()).position, arc.end());
    EXPECT_EQ(arc.at(0.0).position, start);
    const double h = 1e-6;
    for (int j = 1; j < 40; ++j) {
      const double s = arc.length() * j / 40.0;
      const PathPoint point = arc.at(s);
      EXPECT_NEAR((point.position - center).norm(), 0.15, 1e-15);
      EXPECT_NEAR(point.tangent.norm(), 1.0, 1e-15);
      // The curvature vector points at the centre with magnitude 1/r.
      EXPECT_LT((point.curvature - (center - point.position) / (0.15 * 0.15)).norm(), 1e-12);
      // Counter-clockwise for a positive sweep: the tangent is the radius turned by +90°.
      const Eigen::Vector2d radial = point.position - center;
      const double turn = radial.x() * point.tangent.y() - radial.y() * point.tangent.x();
      EXPECT_GT(turn * sweep, 0.0);
      const Eigen::Vector2d tangent_fd =
          (arc.at(s + h).position - arc.at(s - h).position) / (2 * h);
      EXPECT_LT((point.tangent - tangent_fd).norm(), 1e-8);
    }
  }
  EXPECT_THROW(ArcPath(start, start, kPi), std::invalid_argument);
  EXPECT_THROW(ArcPath(start, center, 0.0), std::invalid_argument);
}

struct LawCase {
  TimingLaw law;
  double fraction;
};

const std::vector<LawCase> kLaws = {{TimingLaw::kBangBang, 0.5},
                                    {TimingLaw::kTrapezoidal, 1.0 / 3.0},
                                    {TimingLaw::kTrapezoidal, 0.2},
                                    {TimingLaw::kTrapezoidal, 0.5},
                                    {TimingLaw::kQuintic, 0.0}};

TEST(SegmentTiming, GoesRestToRestOverTheWholeLength) {
  const double length = 0.47;
  const double duration = 1.7;
  for (const auto& c : kLaws) {
    const SegmentTiming timing(c.law, duration, length, c.fraction);
    const ArcLengthSample start = timing.at(0.0);
    const ArcLengthSample end = timing.at(duration);
    EXPECT_EQ(start.distance, 0.0);
    EXPECT_EQ(start.speed, 0.0);
    EXPECT_EQ(end.distance, length);
    EXPECT_EQ(end.speed, 0.0);
    // Just inside the ends the speed vanishes continuously.
    EXPECT_LT(timing.at(1e-9).speed, 1e-7);
    EXPECT_LT(timing.at(duration - 1e-9).speed, 1e-7);
    EXPECT_NEAR(timing.at(duration - 1e-12).distance, length, 1e-12);
    // Every law is symmetric about mid-duration.
    EXPECT_NEAR(timing.at(0.5 * duration).distance, 0.5 * length, 1e-15);
    EXPECT_NEAR(timing.peakSpeed(), timing.at(0.5 * duration).speed, 1e-15);
    // After the end: at rest at the end.
    EXPECT_EQ(timing.at(duration + 3.0).distance, length);
    EXPECT_EQ(timing.at(duration + 3.0).acceleration, 0.0);
  }
}

TEST(SegmentTiming, SpeedAndAccelerationMatchFiniteDifferences) {
  const double length = 0.3;
  const double duration = 1.0;
  const double h = 1e-6;
  for (const auto& c : kLaws) {
    const SegmentTiming timing(c.law, duration, length, c.fraction);
    const std::vector<double> jumps = timing.accelerationDiscontinuities();
    double largest_speed = 0.0;
    double largest_acceleration = 0.0;
    double previous_distance = -1.0;
    for (int j = 1; j < 1000; ++j) {
      const double t = duration * j / 1000.0 + 1.3e-4;  // off the switching instants
      bool near_jump = false;
      for (const double jump : jumps) {
        near_jump = near_jump || std::abs(t - jump) < 10 * h;
      }
      const ArcLengthSample sample = timing.at(t);
      EXPECT_GT(sample.distance, previous_distance);
      previous_distance = sample.distance;
      largest_speed = std::max(largest_speed, sample.speed);
      largest_acceleration = std::max(largest_acceleration, std::abs(sample.acceleration));
      if (near_jump || t + h >= duration) {
        continue;
      }
      const double speed_fd = (timing.at(t + h).distance - timing.at(t - h).distance) / (2 * h);
      const double acceleration_fd = (timing.at(t + h).speed - timing.at(t - h).speed) / (2 * h);
      EXPECT_NEAR(sample.speed, speed_fd, 1e-8);
      EXPECT_NEAR(sample.acceleration, acceleration_fd, 1e-6);
    }
    EXPECT_LE(largest_speed, timing.peakSpeed() + 1e-15);
    EXPECT_LE(largest_acceleration, timing.peakAcceleration() + 1e-12);
    EXPECT_GT(largest_acceleration, 0.99 * timing.peakAcceleration());
  }
}

TEST(SegmentTiming, BangBangIsConstantAccelerationThenTheOpposite) {
  const double length = 0.15 * kPi;
  const double duration = 2.0;
  const SegmentTiming timing(TimingLaw::kBangBang, duration, length);
  const double acceleration = 4.0 * length / (duration * duration);
  for (int j = 1; j < 100; ++j) {
    const double t = duration * (j + 0.5) / 101.0;
    const ArcLengthSample sample = timing.at(t);
    if (t < 0.5 * duration) {
      EXPECT_DOUBLE_EQ(sample.acceleration, acceleration);
      EXPECT_NEAR(sample.distance, 0.5 * acceleration * t * t, 1e-15);
    } else {
      EXPECT_DOUBLE_EQ(sample.acceleration, -acceleration);
      const double remaining = duration - t;
      EXPECT_NEAR(sample.distance, length - 0.5 * acceleration * remaining * remaining, 1e-15);
    }
  }
  EXPECT_EQ(timing.accelerationDiscontinuities(), (std::vector<double>{0.0, 1.0, 2.0}));
}

TEST(SegmentTiming, TrapezoidalCruisesAtTheRightSpeed) {
  const double length = 0.9;
  const double duration = 3.0;
  const SegmentTiming timing(TimingLaw::kTrapezoidal, duration, length);
  // 1/3 accelerate, 1/3 cruise, 1/3 decelerate: L = v (T − T/3).
  const double cruise = length / (duration * 2.0 / 3.0);
  EXPECT_NEAR(timing.at(1.2).speed, cruise, 1e-15);
  EXPECT_NEAR(timing.at(1.8).speed, cruise, 1e-15);
  EXPECT_EQ(timing.at(1.5).acceleration, 0.0);
  const std::vector<double> jumps = timing.accelerationDiscontinuities();
  ASSERT_EQ(jumps.size(), 4U);
  EXPECT_NEAR(jumps[1], 1.0, 1e-15);
  EXPECT_NEAR(jumps[2], 2.0, 1e-15);
}

TEST(SegmentTiming, QuinticIsMinimumJerk) {
  const SegmentTiming timing(TimingLaw::kQuintic, 2.0, 1.0);
  for (const double tau : {0.1, 0.37, 0.5, 0.8}) {
    const double expected = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    EXPECT_NEAR(timing.at(2.0 * tau).distance, expected, 1e-15);
  }
  // The acceleration is continuous and zero at both ends.
  EXPECT_NEAR(timing.at(1e-9).acceleration, 0.0, 1e-7);
  EXPECT_NEAR(timing.at(2.0 - 1e-9).acceleration, 0.0, 1e-7);
  EXPECT_TRUE(timing.accelerationDiscontinuities().empty());
}

TEST(SegmentTiming, TimeAtDistanceInvertsTheLaw) {
  for (const auto& c : kLaws) {
    const SegmentTiming timing(c.law, 1.3, 0.8, c.fraction);
    for (int j = 0; j <= 100; ++j) {
      const double t = 1.3 * j / 100.0;
      EXPECT_NEAR(timing.timeAtDistance(timing.at(t).distance), t, 1e-9);
      const double s = 0.8 * j / 100.0;
      EXPECT_NEAR(timing.at(timing.timeAtDistance(s)).distance, s, 1e-14);
    }
  }
}

// The spline law: its speed is a cubic B-spline of the given values; σ is its integral in closed
// form (a quartic B-spline). Checked against quadrature of the speed and finite differences.
TEST(SegmentTiming, SplineGoesRestToRestAndItsSpeedIntegratesToTheLength) {
  const double length = 0.41;
  const double duration = 2.3;
  for (const std::vector<double>& values :
       {std::vector<double>{1.0}, std::vector<double>{0.2, 1.7, 0.9, 0.0, 2.5, 0.4},
        std::vector<double>{3.0, 0.0, 0.0, 1.0}}) {
    const SegmentTiming timing(TimingLaw::kSpline, duration, length, 0.5, values);
    EXPECT_EQ(timing.at(0.0).distance, 0.0);
    EXPECT_NEAR(timing.at(duration * (1 - 1e-15)).distance, length, 1e-14);
    EXPECT_EQ(timing.at(duration).distance, length);
    // Rest with zero acceleration at both ends: s̈ continuous, so no jumps to step across.
    EXPECT_LT(timing.at(1e-9).speed, 1e-12);
    EXPECT_LT(std::abs(timing.at(1e-9).acceleration), 1e-6);
    EXPECT_LT(std::abs(timing.at(duration - 1e-9).acceleration), 1e-6);
    EXPECT_TRUE(timing.accelerationDiscontinuities().empty());
    // Composite Simpson's rule on the speed alone (exact for the cubic pieces, which it does not
    // straddle: 240 panels per span boundary at multiples of duration / spans).
    const int panels = 240 * static_cast<int>(values.size() + 1);
    double integral = 0.0;
    for (int k = 0; k < panels; ++k) {
      const double a = duration * k / panels;
      const double b = duration * (k + 1) / panels;
      integral += (b - a) / 6 *
                  (timing.at(a).speed + 4 * timing.at(0.5 * (a + b)).speed + timing.at(b).speed);
    }
    EXPECT_NEAR(integral, length, 1e-13);
    double previous = 0.0;
    const double h = 1e-6;
    for (int j = 1; j < 500; ++j) {
      const double t = duration * j / 500.0 + 1.7e-4;
      const ArcLengthSample sample = timing.at(t);
      EXPECT_GE(sample.distance, previous);
      previous = sample.distance;
      EXPECT_GE(sample.speed, 0.0);
      EXPECT_LE(sample.speed, timing.peakSpeed() * (1 + 1e-3));
      if (t + h < duration) {
        EXPECT_NEAR(sample.speed, (timing.at(t + h).distance - timing.at(t - h).distance) / (2 * h),
                    1e-8);
        EXPECT_NEAR(sample.acceleration,
                    (timing.at(t + h).speed - timing.at(t - h).speed) / (2 * h), 1e-6);
      }
    }
    EXPECT_NEAR(timing.timeAtDistance(timing.at(0.7).distance), 0.7, 1e-12);
  }
  // Values mirrored about the middle give a law symmetric about mid-duration.
  const SegmentTiming symmetric(TimingLaw::kSpline, duration, length, 0.5, {0.5, 2.0, 0.5});
  EXPECT_NEAR(symmetric.at(0.5 * duration).distance, 0.5 * length, 1e-15);
  EXPECT_NEAR(symmetric.at(0.3).distance + symmetric.at(duration - 0.3).distance, length, 1e-15);
}

TEST(SegmentTiming, RejectsBadParameters) {
  EXPECT_THROW(SegmentTiming(TimingLaw::kSpline, 1.0, 1.0, 0.5, {}), std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kSpline, 1.0, 1.0, 0.5, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kSpline, 1.0, 1.0, 0.5, {1.0, -0.1}),
               std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kSpline, 1.0, 1.0, 0.5, {1.0, std::nan("")}),
               std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kBangBang, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kQuintic, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kTrapezoidal, 1.0, 1.0, 0.6), std::invalid_argument);
  EXPECT_THROW(SegmentTiming(TimingLaw::kTrapezoidal, 1.0, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace flexarm::trajectory
