// Bad trajectory definitions are reported with the key path of the offending entry.

#include <string>

#include <gtest/gtest.h>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm::trajectory {
namespace {

TrajectorySpec validSpec() {
  TrajectorySpec spec;
  spec.start = {0.9, 0.0};
  SegmentSpec arc;
  arc.type = SegmentType::kArc;
  arc.center = {0.75, 0.0};
  arc.sweep_deg = 180.0;
  arc.duration = 2.0;
  SegmentSpec line;
  line.type = SegmentType::kLine;
  line.to = {0.9, 0.0};
  line.duration = 1.0;
  SegmentSpec bspline;
  bspline.type = SegmentType::kBspline;
  bspline.degree = 3;
  bspline.control_points = {{0.9, 0.0}, {0.8, 0.2}, {0.6, 0.2}, {0.5, 0.1}};
  bspline.duration = 2.0;
  spec.segments = {arc, line, bspline};
  return spec;
}

// The message of the InputError the spec raises; it must start with the key path.
std::string errorOf(const TrajectorySpec& spec, const std::string& expected_prefix) {
  try {
    const Trajectory trajectory(spec, "scene.yaml: trajectory");
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(expected_prefix, 0), 0U) << message;
    return message;
  }
  ADD_FAILURE() << "no error; expected " << expected_prefix;
  return "";
}

TEST(TrajectorySpecErrors, TheValidSpecIsAccepted) {
  EXPECT_NO_THROW(Trajectory{validSpec()});
}

TEST(TrajectorySpecErrors, NoSegments) {
  TrajectorySpec spec = validSpec();
  spec.segments.clear();
  errorOf(spec, "scene.yaml: trajectory.segments: expected at least one segment");
}

TEST(TrajectorySpecErrors, NonPositiveDuration) {
  TrajectorySpec spec = validSpec();
  spec.segments[1].duration = 0.0;
  errorOf(spec, "scene.yaml: trajectory.segments[1].duration: expected a positive duration");
  spec.segments[1].duration = -2.0;
  const std::string message = errorOf(spec, "scene.yaml: trajectory.segments[1].duration:");
  EXPECT_NE(message.find("got -2"), std::string::npos) << message;
}

TEST(TrajectorySpecErrors, ZeroRadiusArc) {
  TrajectorySpec spec = validSpec();
  spec.segments[0].center = {0.9, 0.0};
  errorOf(spec, "scene.yaml: trajectory.segments[0].center: the arc has zero radius");
}

TEST(TrajectorySpecErrors, ZeroSweepArc) {
  TrajectorySpec spec = validSpec();
  spec.segments[0].sweep_deg = 0.0;
  errorOf(spec, "scene.yaml: trajectory.segments[0].sweep_deg: expected a nonzero angle");
}

TEST(TrajectorySpecErrors, ZeroLengthLine) {
  TrajectorySpec spec = validSpec();
  spec.segments[1].to = spec.segments[0].center + (spec.segments[0].center - spec.start);
  errorOf(spec, "scene.yaml: trajectory.segments[1].to: the line has zero length");
}

TEST(TrajectorySpecErrors, TooFewControlPoints) {
  TrajectorySpec spec = validSpec();
  spec.segments[2].control_points.pop_back();
  const std::string message = errorOf(spec, "scene.yaml: trajectory.segments[2].control_points: ");
  EXPECT_NE(message.find("needs at least 4 control points, got 3"), std::string::npos) << message;
}

TEST(TrajectorySpecErrors, DegreeBelowOne) {
  TrajectorySpec spec = validSpec();
  spec.segments[2].degree = 0;
  errorOf(spec, "scene.yaml: trajectory.segments[2].degree: expected an integer from 1");
}

TEST(TrajectorySpecErrors, BSplineMustStartWhereThePreviousSegmentEnds) {
  TrajectorySpec spec = validSpec();
  spec.segments[2].control_points[0] = {0.9, 1e-6};
  const std::string message =
      errorOf(spec,
              "scene.yaml: trajectory.segments[2].control_points[0]: expected the segment's "
              "start (0.9, 0)");
  EXPECT_NE(message.find("got (0.9, 1e-06)"), std::string::npos) << message;
  // Within 1e-9 m is the same point.
  spec.segments[2].control_points[0] = {0.9, 5e-10};
  EXPECT_NO_THROW(Trajectory{spec});
}

TEST(TrajectorySpecErrors, BSplineThatStops) {
  TrajectorySpec spec = validSpec();
  spec.segments[2].control_points = {{0.9, 0.0}, {0.8, 0.2}, {0.8, 0.2}, {0.8, 0.2}, {0.5, 0.1}};
  errorOf(spec, "scene.yaml: trajectory.segments[2].control_points: the B-spline stops");
}

TEST(TrajectorySpecErrors, TrapezoidalFraction) {
  TrajectorySpec spec = validSpec();
  spec.segments[1].timing = TimingLaw::kTrapezoidal;
  spec.segments[1].acceleration_fraction = 0.7;
  errorOf(spec, "scene.yaml: trajectory.segments[1].acceleration_fraction: expected a fraction");
}

TEST(TrajectorySpecErrors, UnknownNames) {
  EXPECT_EQ(parseName(kSegmentTypeNames, "bspline", "k"), SegmentType::kBspline);
  EXPECT_EQ(parseName(kTimingLawNames, "quintic", "k"), TimingLaw::kQuintic);
  EXPECT_EQ(parseName(kElbowNames, "down", "k"), Elbow::kDown);
  try {
    (void)parseName(kSegmentTypeNames, "spiral", "scene.yaml: trajectory.segments[2].type");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "scene.yaml: trajectory.segments[2].type: expected line, arc, bspline, joint or "
                 "spin_up, got "
                 "'spiral'");
  }
  EXPECT_THROW((void)parseName(kTimingLawNames, "linear", "k"), InputError);
  EXPECT_THROW((void)parseName(kElbowNames, "left", "k"), InputError);
  EXPECT_EQ(nameOf(kTimingLawNames, TimingLaw::kBangBang), "bang_bang");
  EXPECT_EQ(nameOf(kElbowNames, Elbow::kUp), "up");
}

}  // namespace
}  // namespace flexarm::trajectory
