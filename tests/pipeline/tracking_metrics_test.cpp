// The distance from the tip to the desired path (max_error_to_path) against closed forms: the
// paper's semicircle and line, where the distance to a circle is | |x − c| − R | and to a line
// the perpendicular one, the closest point crossing the junction between them; and a B-spline
// against a brute-force minimum over densely sampled points of the curve.
#include "flexarm/pipeline/tracking_metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flexarm/trajectory/path.hpp"
#include "flexarm/trajectory/spec.hpp"

namespace flexarm {
namespace {

using trajectory::SegmentSpec;
using trajectory::SegmentType;
using trajectory::TrajectorySpec;

constexpr double kPi = std::numbers::pi;
const Eigen::Vector2d kCenter(0.75, 0.0);
constexpr double kRadius = 0.15;

trajectory::Trajectory paperPath() {
  SegmentSpec arc;
  arc.type = SegmentType::kArc;
  arc.center = kCenter;
  arc.sweep_deg = 180.0;
  arc.duration = 2.0;
  SegmentSpec line;
  line.type = SegmentType::kLine;
  line.to = Eigen::Vector2d(0.9, 0.0);
  line.duration = 1.0;
  TrajectorySpec spec;
  spec.start = {0.9, 0.0};
  spec.segments = {arc, line};
  return trajectory::Trajectory(spec);
}

// The closed form: the nearer of the upper half circle and the segment y = 0, 0.6 ≤ x ≤ 0.9.
double paperDistance(const Eigen::Vector2d& p) {
  const Eigen::Vector2d offset = p - kCenter;
  const double angle = std::atan2(offset.y(), offset.x());
  const double to_arc = angle >= 0.0 ? std::abs(offset.norm() - kRadius)
                                     : std::min((p - Eigen::Vector2d(0.9, 0.0)).norm(),
                                                (p - Eigen::Vector2d(0.6, 0.0)).norm());
  const double x = std::clamp(p.x(), 0.6, 0.9);
  const double to_line = (p - Eigen::Vector2d(x, 0.0)).norm();
  return std::min(to_arc, to_line);
}

TEST(TrackingMetrics, DistanceToTheSemicircleAndLineIsTheClosedForm) {
  const trajectory::Trajectory path = paperPath();
  for (double radius : {0.12, 0.1499, 0.15, 0.1503, 0.165, 0.2}) {
    for (double angle = -0.6; angle <= kPi + 0.6; angle += 0.0137) {
      const Eigen::Vector2d point =
          kCenter + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      TrackingMetrics metrics(path, 3.0, 2);
      metrics.add(0.5, point, Eigen::VectorXd::Zero(2), point, point);
      EXPECT_NEAR(metrics.segments()[0].max_error_to_path, paperDistance(point), 1e-12)
          << "radius " << radius << ", angle " << angle;
      // The command's distance is measured by its own search, the same closed form.
      EXPECT_NEAR(metrics.segments()[0].command_max_deviation_from_path, paperDistance(point),
                  1e-12);
    }
  }
}

TEST(TrackingMetrics, TheLargestDistanceOfAMovingTipIsFound) {
  // The tip goes round the arc at a radius that wanders by up to 4 mm (the largest, 4 mm, at
  // φ = π/2), one row per millisecond, then back along the line 2.5 mm above it.
  const trajectory::Trajectory path = paperPath();
  TrackingMetrics metrics(path, 3.0, 2);
  for (int row = 0; row <= 3000; ++row) {
    const double t = 1e-3 * row;
    // The command stays on the path; the tip strays radially from it (on the arc) or 2.5 mm
    // above it (on the line).
    Eigen::Vector2d tip, commanded;
    if (t < 2.0) {
      const double angle = kPi * t / 2.0;
      const double error = 4e-3 * std::sin(angle) * std::sin(angle) * std::cos(3.0 * angle);
      const Eigen::Vector2d radial(std::cos(angle), std::sin(angle));
      tip = kCenter + (kRadius + error) * radial;
      commanded = kCenter + kRadius * radial;
    } else {
      commanded = Eigen::Vector2d(0.6 + 0.3 * (t - 2.0), 0.0);
      tip = commanded + Eigen::Vector2d(0.0, 2.5e-3);
    }
    metrics.add(t, tip, Eigen::VectorXd::Zero(2), tip, commanded);
  }
  // |4e-3 sin²φ cos 3φ| peaks at φ = π/2 (cos 3φ = 0 there) … found numerically below.
  double largest = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double angle = kPi * k / 200000.0;
    const Eigen::Vector2d tip =
        kCenter + (kRadius + 4e-3 * std::sin(angle) * std::sin(angle) * std::cos(3.0 * angle)) *
                      Eigen::Vector2d(std::cos(angle), std::sin(angle));
    largest = std::max(largest, paperDistance(tip));
  }
  EXPECT_NEAR(metrics.segments()[0].max_error_to_path, largest, 1e-9);
  EXPECT_NEAR(metrics.segments()[1].max_error_to_path, 2.5e-3, 1e-12);
  // Against the command: the radial error itself, whose peak is the same.
  EXPECT_NEAR(metrics.segments()[0].max_error_to_command, largest, 1e-9);
  EXPECT_NEAR(metrics.segments()[1].max_error_to_command, 2.5e-3, 1e-12);
  EXPECT_LT(metrics.segments()[0].command_max_deviation_from_path, 1e-12);
  EXPECT_LT(metrics.segments()[1].command_max_deviation_from_path, 1e-12);
}

TEST(TrackingMetrics, DistanceToABSplineIsTheBruteForceMinimum) {
  SegmentSpec curve;
  curve.type = SegmentType::kBspline;
  curve.degree = 3;
  curve.control_points = {{0.5, 0.0}, {0.6, 0.25}, {0.8, 0.05}, {0.95, 0.3}, {0.7, 0.5}};
  curve.duration = 2.0;
  TrajectorySpec spec;
  spec.start = {0.5, 0.0};
  spec.segments = {curve};
  const trajectory::Trajectory path(spec);
  const trajectory::Path& spline = path.path(0);
  const double length = trajectory::pathLength(spline);
  constexpr int kSamples = 400000;
  std::vector<Eigen::Vector2d> samples;
  for (int k = 0; k <= kSamples; ++k) {
    samples.push_back(trajectory::pathAt(spline, length * k / kSamples).position);
  }
  for (double s_fraction : {0.0, 0.05, 0.31, 0.5, 0.77, 0.93, 1.0}) {
    const trajectory::PathPoint at = trajectory::pathAt(spline, s_fraction * length);
    const Eigen::Vector2d normal(-at.tangent.y(), at.tangent.x());
    for (double offset : {-8e-3, -1e-3, 0.0, 2e-4, 5e-3}) {
      const Eigen::Vector2d point = at.position + offset * normal;
      double brute = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& sample : samples) {
        brute = std::min(brute, (point - sample).norm());
      }
      TrackingMetrics metrics(path, 2.0, 2);
      metrics.add(1.0, point, Eigen::VectorXd::Zero(2), point, point);
      // The samples are 1.6 µm apart: the brute force overestimates by at most their half spacing
      // squared over the distance, and by 0.8 µm on the curve itself.
      EXPECT_LE(metrics.segments()[0].max_error_to_path, brute + 1e-12);
      EXPECT_NEAR(metrics.segments()[0].max_error_to_path, brute, 1e-6)
          << "s/L " << s_fraction << ", offset " << offset;
    }
  }
}

}  // namespace
}  // namespace flexarm
