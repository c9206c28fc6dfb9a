// Chains of segments: the paper's semicircle-and-line trajectory, continuity, holding, the
// breakpoints.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm::trajectory {
namespace {

// Section 3.2 of the paper: from (0.9, 0) half way round the circle of radius 0.15 about
// (0.75, 0) in 2 s, then straight back to (0.9, 0) in 1 s, bang-bang.
TrajectorySpec paperTrajectory() {
  TrajectorySpec spec;
  spec.start = {0.9, 0.0};
  SegmentSpec arc;
  arc.type = SegmentType::kArc;
  arc.center = {0.75, 0.0};
  arc.sweep_deg = 180.0;
  arc.duration = 2.0;
  arc.timing = TimingLaw::kBangBang;
  SegmentSpec line;
  line.type = SegmentType::kLine;
  line.to = {0.9, 0.0};
  line.duration = 1.0;
  line.timing = TimingLaw::kBangBang;
  spec.segments = {arc, line};
  return spec;
}

// Central differences of position and velocity against the analytic velocity and acceleration,
// at times whose stencil does not straddle a breakpoint.
void expectConsistentDerivatives(const Trajectory& trajectory) {
  const double h = 1e-6;
  for (int j = 0; j < 997; ++j) {
    const double t = trajectory.duration() * (j + 0.31) / 997.0;
    bool near_break = false;
    for (const double b : trajectory.breakpoints()) {
      near_break = near_break || std::abs(t - b) < 10 * h;
    }
    if (near_break) {
      continue;
    }
    const TipSample sample = trajectory.at(t);
    const Eigen::Vector2d velocity_fd =
        (trajectory.at(t + h).position - trajectory.at(t - h).position) / (2 * h);
    const Eigen::Vector2d acceleration_fd =
        (trajectory.at(t + h).velocity - trajectory.at(t - h).velocity) / (2 * h);
    EXPECT_LT((sample.velocity - velocity_fd).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((sample.acceleration - acceleration_fd).norm(), 2e-6) << "t = " << t;
  }
}

TEST(Trajectory, PaperTrajectoryReturnsToItsStart) {
  const Trajectory trajectory(paperTrajectory());
  EXPECT_DOUBLE_EQ(trajectory.duration(), 3.0);
  ASSERT_EQ(trajectory.segmentCount(), 2U);
  const TipSample end = trajectory.at(3.0);
  EXPECT_LT((end.position - Eigen::Vector2d(0.9, 0.0)).norm(), 1e-15);
  EXPECT_EQ(end.velocity, Eigen::Vector2d::Zero());
  EXPECT_TRUE(end.holding);
  // The semicircle ends diametrically opposite, at rest.
  const TipSample turn = trajectory.at(2.0);
  EXPECT_LT((turn.position - Eigen::Vector2d(0.6, 0.0)).norm(), 1e-15);
  EXPECT_LT(turn.velocity.norm(), 1e-15);
  EXPECT_EQ(turn.segment, 1U);
  // Half way along the semicircle (t = 1 s) the tip is at the top, moving in −x at the peak
  // speed 2 L / T = 0.15 π m/s.
  const TipSample top = trajectory.at(1.0);
  EXPECT_LT((top.position - Eigen::Vector2d(0.75, 0.15)).norm(), 1e-14);
  EXPECT_LT((top.velocity - Eigen::Vector2d(-0.15 * std::numbers::pi, 0.0)).norm(), 1e-14);
  EXPECT_EQ(top.segment, 0U);
  for (int j = 0; j <= 200; ++j) {
    const double t = 2.0 * j / 200.0;
    const TipSample sample = trajectory.at(t);
    EXPECT_NEAR((sample.position - Eigen::Vector2d(0.75, 0.0)).norm(), 0.15, 1e-15);
    EXPECT_GE(sample.position.y(), -1e-15);  // counter-clockwise from (0.9, 0): above the axis
    const TipSample back = trajectory.at(2.0 + j / 200.0);
    EXPECT_NEAR(back.position.y(), 0.0, 1e-15);
  }
  expectConsistentDerivatives(trajectory);
}

TEST(Trajectory, HoldsTheEndAndRestsBeforeTheStart) {
  const Trajectory trajectory(paperTrajectory());
  const TipSample later = trajectory.at(10.0);
  EXPECT_LT((later.position - Eigen::Vector2d(0.9, 0.0)).norm(), 1e-15);
  EXPECT_EQ(later.acceleration, Eigen::Vector2d::Zero());
  EXPECT_EQ(later.segment, 1U);
  const TipSample before = trajectory.at(-1.0);
  EXPECT_EQ(before.position, Eigen::Vector2d(0.9, 0.0));
  EXPECT_EQ(before.velocity, Eigen::Vector2d::Zero());
  EXPECT_FALSE(before.holding);
}

TEST(Trajectory, BreakpointsAreTheSegmentEndsAndBangBangSwitches) {
  const Trajectory trajectory(paperTrajectory());
  EXPECT_EQ(trajectory.segmentTimes(), (std::vector<double>{0.0, 2.0, 3.0}));
  EXPECT_EQ(trajectory.accelerationDiscontinuities(),
            (std::vector<double>{0.0, 1.0, 2.0, 2.5, 3.0}));
  EXPECT_EQ(trajectory.breakpoints(), (std::vector<double>{0.0, 1.0, 2.0, 2.5, 3.0}));
  // The acceleration really jumps at the switch and is continuous elsewhere.
  const double jump =
      (trajectory.at(1.0 + 1e-9).acceleration - trajectory.at(1.0 - 1e-9).acceleration).norm();
  EXPECT_GT(jump, 0.1);
  EXPECT_EQ(trajectory.segmentAt(1.999), 0U);
  EXPECT_EQ(trajectory.segmentAt(2.0), 1U);
}

TEST(Trajectory, MixedChainIsContinuousAndConsistent) {
  TrajectorySpec spec;
  spec.start = {0.5, -0.2};
  SegmentSpec line;
  line.type = SegmentType::kLine;
  line.to = {0.7, 0.1};
  line.duration = 0.8;
  line.timing = TimingLaw::kQuintic;
  SegmentSpec arc;
  arc.type = SegmentType::kArc;
  arc.center = {0.6, 0.2};
  arc.sweep_deg = -120.0;
  arc.duration = 1.1;
  arc.timing = TimingLaw::kTrapezoidal;
  spec.segments = {line, arc};
  const Trajectory partial(spec);
  SegmentSpec bspline;
  bspline.type = SegmentType::kBspline;
  bspline.degree = 3;
  bspline.control_points = {partial.end(), {0.4, 0.5}, {0.3, 0.2}, {0.5, 0.0}, {0.6, -0.1}};
  bspline.duration = 1.5;
  bspline.timing = TimingLaw::kBangBang;
  SegmentSpec quadratic = bspline;
  quadratic.degree = 2;
  quadratic.control_points = {{0.6, -0.1}, {0.7, -0.2}, {0.8, 0.0}, {0.7, 0.2}};
  quadratic.duration = 1.0;
  quadratic.timing = TimingLaw::kQuintic;
  spec.segments.push_back(bspline);
  spec.segments.push_back(quadratic);
  const Trajectory trajectory(spec);

  for (std::size_t k = 0; k + 1 < trajectory.segmentCount(); ++k) {
    const double boundary = trajectory.segmentEndTime(k);
    EXPECT_LT((trajectory.at(boundary - 1e-12).position - trajectory.at(boundary).position).norm(),
              1e-11);
    EXPECT_LT(trajectory.at(boundary).velocity.norm(), 1e-15);
  }
  EXPECT_LT((trajectory.end() - Eigen::Vector2d(0.7, 0.2)).norm(), 1e-15);
  expectConsistentDerivatives(trajectory);

  // The degree-2 segment passes its interior knot (u = 1/2) at a listed discontinuity.
  const auto& quadratic_path = std::get<BSplinePath>(trajectory.path(3));
  const Eigen::Vector2d knot_point = quadratic_path.curve().position(0.5);
  bool listed = false;
  for (const double t : trajectory.accelerationDiscontinuities()) {
    listed = listed || (trajectory.at(t).position - knot_point).norm() < 1e-12;
  }
  EXPECT_TRUE(listed);
  // Quintic segments add no discontinuity: only the trapezoid and bang-bang ones and the knot.
  EXPECT_EQ(trajectory.accelerationDiscontinuities().size(), 4U + 3U + 1U - 1U);
}

}  // namespace
}  // namespace flexarm::trajectory
