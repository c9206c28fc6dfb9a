// trajectory::distanceNear: the distance from a point to a line or an arc (exact) and to a
// B-spline (the local minimum near a hint), each against the smallest distance to densely sampled
// points of the path, which can only overestimate it (by at most the sampling's sagitta).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "flexarm/trajectory/path.hpp"

namespace flexarm::trajectory {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Vector2d> samplesOf(const Path& path) {
  constexpr int kSamples = 200000;
  const double length = pathLength(path);
  std::vector<Eigen::Vector2d> samples;
  samples.reserve(kSamples + 1);
  for (int k = 0; k <= kSamples; ++k) {
    samples.push_back(pathAt(path, length * k / kSamples).position);
  }
  return samples;
}

void expectAgreesWithSampling(const Path& path, const std::vector<Eigen::Vector2d>& samples,
                              const Eigen::Vector2d& point, double s_hint, double tolerance) {
  const std::optional<double> distance = distanceNear(path, point, s_hint);
  ASSERT_TRUE(distance.has_value());
  double sampled = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& sample : samples) {
    sampled = std::min(sampled, (sample - point).norm());
  }
  EXPECT_LE(*distance, sampled + 1e-12);
  EXPECT_NEAR(*distance, sampled, tolerance) << point.transpose();
}

TEST(PathDistance, LinesAndArcsOfEitherSenseAndAnySweep) {
  std::mt19937 random(21);
  std::uniform_real_distribution<double> coordinate(-0.6, 0.6);
  const Path line = LinePath({0.1, -0.2}, {0.5, 0.3});
  std::vector<Path> paths = {line};
  for (double sweep_deg : {90.0, -90.0, 200.0, -270.0, 360.0, 400.0, -45.0}) {
    paths.emplace_back(ArcPath({0.3, 0.0}, {0.1, 0.05}, sweep_deg * kPi / 180.0));
  }
  for (const Path& path : paths) {
    const std::vector<Eigen::Vector2d> samples = samplesOf(path);
    for (int trial = 0; trial < 40; ++trial) {
      const Eigen::Vector2d point(coordinate(random), coordinate(random));
      // The samples are ≤ 6 µm apart on these paths: the sampled minimum is within 1e-8 m.
      expectAgreesWithSampling(path, samples, point, 0.0, 1e-8);
    }
    // The arc's centre is at the radius from every point of it.
    if (const auto* arc = std::get_if<ArcPath>(&path)) {
      EXPECT_NEAR(*distanceNear(path, arc->center(), 0.0), arc->radius(), 1e-15);
    }
  }
}

TEST(PathDistance, BSplineLocalMinimumFromANearbyHint) {
  const Path spline =
      BSplinePath(BSplineCurve(3, {{0.5, 0.0}, {0.6, 0.25}, {0.8, 0.05}, {0.95, 0.3}, {0.7, 0.5}}));
  const double length = pathLength(spline);
  const std::vector<Eigen::Vector2d> samples = samplesOf(spline);
  for (double fraction : {0.0, 0.12, 0.4, 0.66, 0.9, 1.0}) {
    const PathPoint at = pathAt(spline, fraction * length);
    const Eigen::Vector2d normal(-at.tangent.y(), at.tangent.x());
    for (double offset : {-6e-3, -5e-4, 0.0, 3e-3}) {
      // A hint a few millimetres off the foot point, as the tracking figures' chords give.
      expectAgreesWithSampling(spline, samples, at.position + offset * normal,
                               fraction * length + 4e-3, 1e-8);
    }
  }
}

}  // namespace
}  // namespace flexarm::trajectory
