#include "flexarm/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/message.hpp"

namespace flexarm::trajectory {

namespace {

using detail::formatNumber;
using detail::formatPoint;

bool isFinite(const Eigen::Vector2d& point) {
  return std::isfinite(point.x()) && std::isfinite(point.y());
}

// Builds the geometry of one segment that starts at `start`, or throws InputError naming the key
// under `key` (the segment's key path) that is at fault.
Path buildPath(const SegmentSpec& spec, const Eigen::Vector2d& start, const std::string& key) {
  switch (spec.type) {
    case SegmentType::kLine:
      if (!isFinite(spec.to)) {
        throw InputError(key + ".to: expected a finite point [x, y] in m");
      }
      try {
        return LinePath(start, spec.to);
      } catch (const std::invalid_argument& error) {
        throw InputError(key + ".to: " + error.what() + " (the segment starts at " +
                         formatPoint(start) + " m)");
      }
    case SegmentType::kArc:
      if (!isFinite(spec.center)) {
        throw InputError(key + ".center: expected a finite point [x, y] in m");
      }
      if (!std::isfinite(spec.sweep_deg) || spec.sweep_deg == 0.0) {
        throw InputError(key +
                         ".sweep_deg: expected a nonzero angle in degrees (> 0 turns "
                         "counter-clockwise), got " +
                         formatNumber(spec.sweep_deg));
      }
      try {
        return ArcPath(start, spec.center, spec.sweep_deg * std::numbers::pi / 180.0);
      } catch (const std::invalid_argument& error) {
        throw InputError(key + ".center: " + error.what() + " (the segment starts at " +
                         formatPoint(start) + " m)");
      }
    case SegmentType::kBspline: {
      if (spec.degree < 1 || spec.degree > kMaxBSplineDegree) {
        throw InputError(key + ".degree: expected an integer from 1 to " +
                         std::to_string(kMaxBSplineDegree) + ", got " +
                         std::to_string(spec.degree));
      }
      const auto count = spec.control_points.size();
      if (count < static_cast<std::size_t>(spec.degree) + 1) {
        throw InputError(key + ".control_points: a degree-" + std::to_string(spec.degree) +
                         " B-spline needs at least " + std::to_string(spec.degree + 1) +
                         " control points, got " + std::to_string(count));
      }
      for (std::size_t i = 0; i < count; ++i) {
        if (!isFinite(spec.control_points[i])) {
          throw InputError(key + ".control_points[" + std::to_string(i) +
                           "]: expected a finite point [x, y] in m");
        }
      }
      const Eigen::Vector2d& first = spec.control_points.front();
      if ((first - start).norm() > kPointTolerance) {
        throw InputError(key + ".control_points[0]: expected the segment's start " +
                         formatPoint(start, 9) + " m (where the previous segment ends), got " +
                         formatPoint(first, 9));
      }
      std::vector<Eigen::Vector2d> points = spec.control_points;
      // Snap the first point onto the previous end, so the chain is continuous to the last bit.
      points.front() = start;
      try {
        return BSplinePath(BSplineCurve(spec.degree, std::move(points)));
      } catch (const std::invalid_argument& error) {
        throw InputError(key + ".control_points: " + error.what());
      }
    }
    case SegmentType::kJoint:
    case SegmentType::kSpinUp:
      break;
  }
  throw InputError(key +
                   ".type: expected line, arc or bspline (joint moves and tip paths are not "
                   "mixed in one trajectory)");
}

// Sorts and drops times that repeat to round-off.
void sortUnique(std::vector<double>& times) {
  std::sort(times.begin(), times.end());
  std::vector<double> kept;
  for (const double time : times) {
    if (kept.empty() || time - kept.back() > 1e-12 * std::max(1.0, std::abs(time))) {
      kept.push_back(time);
    }
  }
  times = std::move(kept);
}

}  // namespace

Trajectory::Trajectory(const TrajectorySpec& spec, std::string key_path)
    : key_path_(std::move(key_path)), start_(spec.start), elbow_(spec.elbow) {
  if (!isFinite(spec.start)) {
    throw InputError(key_path_ + ".start: expected a finite point [x, y] in m");
  }
  if (spec.segments.empty()) {
    throw InputError(key_path_ + ".segments: expected at least one segment");
  }
  Eigen::Vector2d segment_start = start_;
  for (std::size_t k = 0; k < spec.segments.size(); ++k) {
    const SegmentSpec& segment_spec = spec.segments[k];
    const std::string key = segmentKey(k);
    Path path = buildPath(segment_spec, segment_start, key);
    SegmentTiming timing = segmentTiming(segment_spec, pathLength(path), key);
    segment_start = pathEnd(path);
    segments_.push_back({std::move(path), timing, {}});
  }
  schedule();
}

Trajectory Trajectory::withShapedTiming(const std::vector<TimingShaper>& per_segment) const {
  if (per_segment.size() != segments_.size()) {
    throw InputError(key_path_ + ": expected one shaper per segment (" +
                     std::to_string(segments_.size()) + "), got " +
                     std::to_string(per_segment.size()));
  }
  Trajectory shaped = *this;
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const TimingShaper& shaper = per_segment[k];
    double sum = 0.0;
    for (std::size_t i = 0; i < shaper.times.size(); ++i) {
      sum += shaper.amplitudes.at(i);
      if (!(shaper.times[i] >= 0.0) || (i > 0 && shaper.times[i] < shaper.times[i - 1])) {
        throw InputError(segmentKey(k) + ": a timing shaper's impulse times must ascend from 0");
      }
    }
    if (shaper.times.empty() || shaper.times.size() != shaper.amplitudes.size() ||
        std::abs(sum - 1.0) > 1e-9) {
      throw InputError(segmentKey(k) + ": a timing shaper needs impulses summing to 1");
    }
    shaped.segments_[k].shaper = shaper;
  }
  shaped.shaped_ = true;
  shaped.schedule();
  return shaped;
}

ArcLengthSample Trajectory::along(const Segment& segment, double local_time) const {
  const TimingShaper& shaper = segment.shaper;
  if (shaper.times.empty()) {
    return segment.timing.at(local_time);
  }
  // The convolution of the timing law with the impulses: a weighted sum of delayed copies, each
  // resting at 0 before its impulse and at L after its copy has ended, so s̃ stays in [0, L].
  ArcLengthSample sum{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < shaper.times.size(); ++i) {
    const ArcLengthSample copy = segment.timing.at(local_time - shaper.times[i]);
    sum.distance += shaper.amplitudes[i] * copy.distance;
    sum.speed += shaper.amplitudes[i] * copy.speed;
    sum.acceleration += shaper.amplitudes[i] * copy.acceleration;
  }
  return sum;
}

void Trajectory::schedule() {
  segment_times_.assign(1, 0.0);
  discontinuities_.clear();
  double segment_start_time = 0.0;
  for (const Segment& segment : segments_) {
    const SegmentTiming& timing = segment.timing;
    const std::vector<double> delays =
        segment.shaper.times.empty() ? std::vector<double>{0.0} : segment.shaper.times;
    for (const double delay : delays) {
      for (const double local_time : timing.accelerationDiscontinuities()) {
        discontinuities_.push_back(segment_start_time + delay + local_time);
      }
    }
    const double duration = timing.duration() + delays.back();
    if (const auto* bspline = std::get_if<BSplinePath>(&segment.path);
        bspline != nullptr && bspline->curve().degree() <= 2) {
      // p''(s) (degree 2) or p'(s) (degree 1) jumps at the interior knots: when s (shaped or
      // not, monotone in time) passes them.
      for (const double knot_distance : bspline->interiorKnotArcLengths()) {
        if (segment.shaper.times.empty()) {
          discontinuities_.push_back(segment_start_time + timing.timeAtDistance(knot_distance));
          continue;
        }
        double low = 0.0;
        double high = duration;
        for (int iteration = 0; iteration < 80; ++iteration) {
          const double middle = 0.5 * (low + high);
          (along(segment, middle).distance < knot_distance ? low : high) = middle;
        }
        discontinuities_.push_back(segment_start_time + 0.5 * (low + high));
      }
    }
    segment_start_time += duration;
    segment_times_.push_back(segment_start_time);
  }
  sortUnique(discontinuities_);
  breakpoints_ = segment_times_;
  breakpoints_.insert(breakpoints_.end(), discontinuities_.begin(), discontinuities_.end());
  sortUnique(breakpoints_);
}

std::string Trajectory::segmentKey(std::size_t k) const {
  return key_path_ + ".segments[" + std::to_string(k) + "]";
}

std::size_t Trajectory::segmentAt(double t) const {
  // Inner boundaries only: t before the first one is segment 0, after the last one the last
  // segment.
  const auto first_inner = segment_times_.begin() + 1;
  const auto last_inner = segment_times_.end() - 1;
  return static_cast<std::size_t>(std::upper_bound(first_inner, last_inner, t) - first_inner);
}

TipSample Trajectory::at(double t) const {
  if (t >= duration()) {
    return {end(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), segments_.size() - 1, true};
  }
  const std::size_t k = segmentAt(t);
  const Segment& segment = segments_[k];
  const ArcLengthSample arc = along(segment, t - segment_times_[k]);
  const PathPoint point = pathAt(segment.path, arc.distance);
  return {point.position, arc.speed * point.tangent,
          arc.acceleration * point.tangent + arc.speed * arc.speed * point.curvature, k, false};
}

}  // namespace flexarm::trajectory
