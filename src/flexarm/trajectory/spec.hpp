#pragma once
// The plain description of a task-space tip trajectory, as a scenario file states it
// (`trajectory:` in docs/trajectory.md). The YAML loader fills these structs field by field;
// flexarm::trajectory::Trajectory validates them and precomputes everything evaluation needs.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "flexarm/common/names.hpp"

namespace flexarm::trajectory {

/// The kind of one segment: a tip path (line, arc, bspline), or a joint-space move (joint: the hub
/// angles to targets under a timing law; spin_up: the hub rates to targets, the rate rising as
/// the spin-up manoeuvre of Kane, Ryan and Banerjee 1987). A trajectory is made of one family.
enum class SegmentType { kLine, kArc, kBspline, kJoint, kSpinUp };
inline constexpr NameTable<SegmentType, 5> kSegmentTypeNames{{{SegmentType::kLine, "line"},
                                                              {SegmentType::kArc, "arc"},
                                                              {SegmentType::kBspline, "bspline"},
                                                              {SegmentType::kJoint, "joint"},
                                                              {SegmentType::kSpinUp, "spin_up"}}};

/// Whether a segment type moves the joints directly rather than the tip along a path.
[[nodiscard]] constexpr bool isJointSegment(SegmentType type) {
  return type == SegmentType::kJoint || type == SegmentType::kSpinUp;
}

/// How the arc length along a segment advances with time, rest to rest (docs/trajectory.md).
/// `spline`: the speed is a cubic B-spline given by its control values
/// (SegmentSpec::speed_profile), the law `flexarm optimize` writes.
enum class TimingLaw { kBangBang, kTrapezoidal, kQuintic, kSpline };
inline constexpr NameTable<TimingLaw, 4> kTimingLawNames{{{TimingLaw::kBangBang, "bang_bang"},
                                                          {TimingLaw::kTrapezoidal, "trapezoidal"},
                                                          {TimingLaw::kQuintic, "quintic"},
                                                          {TimingLaw::kSpline, "spline"}}};

/// The most control values a spline timing law takes (its speed's B-spline has as many, plus two
/// zeros at each end).
inline constexpr int kMaxSpeedProfileValues = 200;

/// Which of the two mirror-image branches of the rigid inverse kinematics to follow. `up`: the
/// elbow lies on the counter-clockwise side of the line from the base to the tip (θ2 < 0 for two
/// links); `down`: the clockwise side (θ2 > 0).
enum class Elbow { kUp, kDown };
inline constexpr NameTable<Elbow, 2> kElbowNames{{{Elbow::kUp, "up"}, {Elbow::kDown, "down"}}};

/// The default share of a trapezoidal segment's duration spent accelerating (and, equally,
/// decelerating): 1/3 accelerate, 1/3 cruise, 1/3 decelerate.
inline constexpr double kDefaultTrapezoidalAccelerationFraction = 1.0 / 3.0;

/// One segment; it starts where the previous one ends (or at TrajectorySpec::start). Only the
/// fields of its `type` are read.
struct SegmentSpec {
  SegmentType type = SegmentType::kLine;

  /// line: the end point, m.
  Eigen::Vector2d to = Eigen::Vector2d::Zero();

  /// arc: the centre, m; the radius is |start − center|.
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  /// arc: the swept angle in degrees, > 0 counter-clockwise, < 0 clockwise, never 0.
  double sweep_deg = 0.0;

  /// bspline: the polynomial degree p ≥ 1 (clamped, uniform knots).
  int degree = 3;
  /// bspline: at least degree + 1 points, m; the first is the segment's start.
  std::vector<Eigen::Vector2d> control_points;

  /// joint: the hub angles at the segment's end, rad (one per joint).
  Eigen::VectorXd joint_target;
  /// spin_up: the hub rates at the segment's end, rad/s (one per joint); they are kept after it.
  Eigen::VectorXd joint_rate;

  /// Time to travel the segment, s, > 0.
  double duration = 0.0;
  TimingLaw timing = TimingLaw::kBangBang;
  /// trapezoidal only: the fraction of `duration` spent accelerating, in (0, 0.5]; the same
  /// fraction decelerates. 0.5 is bang-bang.
  double acceleration_fraction = kDefaultTrapezoidalAccelerationFraction;
  /// spline only: the speed's control values, relative (≥ 0, not all 0): the interior
  /// coefficients of a clamped uniform cubic B-spline whose first two and last two are 0, so that
  /// the segment starts and ends at rest with zero acceleration. Scaled so that σ(1) = 1.
  std::vector<double> speed_profile;
};

/// The `trajectory:` block of a scenario.
struct TrajectorySpec {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< m
  Elbow elbow = Elbow::kUp;
  std::vector<SegmentSpec> segments;  ///< at least one
  /// The hub angles to start from, rad (empty: from `start` and `elbow`); for a tip path the
  /// configuration its inverse kinematics continues from (checked against `start`).
  Eigen::VectorXd start_theta{};
  bool start_given = true;  ///< false when only start_theta gives the start (start is then its tip)
  /// Whether the segments are joint-space moves (joint, spin_up) rather than tip paths.
  [[nodiscard]] bool jointSpace() const {
    return !segments.empty() && isJointSegment(segments.front().type);
  }
};

}  // namespace flexarm::trajectory
