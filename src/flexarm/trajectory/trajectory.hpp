#pragma once
// A task-space trajectory of the tip: a start point and a chain of segments (line, arc,
// B-spline), each travelled rest to rest under its own timing law; after the last segment the
// command holds its end point. Built once from a TrajectorySpec, evaluated at any time without
// allocating.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flexarm/trajectory/path.hpp"
#include "flexarm/trajectory/spec.hpp"
#include "flexarm/trajectory/timing.hpp"

namespace flexarm::trajectory {

/// The commanded tip state at one instant.
struct TipSample {
  Eigen::Vector2d position;      ///< m
  Eigen::Vector2d velocity;      ///< m/s
  Eigen::Vector2d acceleration;  ///< m/s²
  std::size_t segment;           ///< the active segment (the last one once the motion is over)
  bool holding;                  ///< true from the end of the last segment on
};

/// A shaper acting on a segment's timing law (path-space shaping): impulses of amplitudes A_i at
/// times t_i ≥ 0, the amplitudes summing to 1.
struct TimingShaper {
  std::vector<double> times;       ///< s, ascending, the first 0
  std::vector<double> amplitudes;  ///< summing to 1
};

class Trajectory {
 public:
  /// Validates `spec` and precomputes every segment. Throws flexarm::InputError with a message
  /// that starts with `key_path` and names the offending key, e.g.
  /// "scene.yaml: trajectory.segments[2].control_points: a degree-3 B-spline needs at least 4
  /// control points, got 3". `key_path` is how the trajectory block is to be called in messages:
  /// the loader passes "FILE: trajectory".
  explicit Trajectory(const TrajectorySpec& spec, std::string key_path = "trajectory");

  /// This trajectory with each segment's timing law s_k(τ) convolved with its shaper,
  /// s̃_k(τ) = Σ_i A_i s_k(τ − t_i), the segments one after another (each starts when the shaped
  /// previous one has ended). The geometry is unchanged, so the tip never leaves the path; each
  /// segment lasts its shaper's length longer. One shaper per segment; throws
  /// flexarm::InputError naming the key path otherwise.
  [[nodiscard]] Trajectory withShapedTiming(const std::vector<TimingShaper>& per_segment) const;
  /// Whether the timing laws are shaped (withShapedTiming).
  [[nodiscard]] bool shapedTiming() const { return shaped_; }

  /// The tip at time t (s, from the start of the motion). Before 0 the tip rests at the start;
  /// from duration() on it rests at the end point. Does not allocate.
  [[nodiscard]] TipSample at(double t) const;

  /// The end time of the last segment, s.
  [[nodiscard]] double duration() const { return segment_times_.back(); }
  [[nodiscard]] std::size_t segmentCount() const { return segments_.size(); }
  /// The segment active at t: k for t in [start k, end k); 0 before the start, the last one after
  /// the end.
  [[nodiscard]] std::size_t segmentAt(double t) const;
  [[nodiscard]] double segmentStartTime(std::size_t k) const { return segment_times_.at(k); }
  [[nodiscard]] double segmentEndTime(std::size_t k) const { return segment_times_.at(k + 1); }
  /// 0 = start of segment 0, end of segment 0 = start of segment 1, …, duration(); size
  /// segmentCount() + 1.
  [[nodiscard]] const std::vector<double>& segmentTimes() const { return segment_times_; }
  /// Every time at which the tip acceleration jumps, ascending: the ends of bang-bang and
  /// trapezoidal segments and their switching instants, and the instants a B-spline of degree 1
  /// or 2 passes an interior knot (degree 1: the velocity's direction jumps there too).
  [[nodiscard]] const std::vector<double>& accelerationDiscontinuities() const {
    return discontinuities_;
  }
  /// segmentTimes() and accelerationDiscontinuities() merged, ascending, without repeats: where
  /// an integrator should stop and restart.
  [[nodiscard]] const std::vector<double>& breakpoints() const { return breakpoints_; }

  [[nodiscard]] const Path& path(std::size_t k) const { return segments_.at(k).path; }
  [[nodiscard]] const SegmentTiming& timing(std::size_t k) const { return segments_.at(k).timing; }
  [[nodiscard]] Eigen::Vector2d start() const { return start_; }
  [[nodiscard]] Eigen::Vector2d end() const { return pathEnd(segments_.back().path); }
  [[nodiscard]] Elbow elbow() const { return elbow_; }
  /// The key path given at construction ("FILE: trajectory").
  [[nodiscard]] const std::string& keyPath() const { return key_path_; }
  /// "KEY_PATH.segments[k]", for messages about segment k.
  [[nodiscard]] std::string segmentKey(std::size_t k) const;

 private:
  struct Segment {
    Path path;
    SegmentTiming timing;
    TimingShaper shaper;  // empty: the timing law itself
  };
  // s, ṡ, s̈ along segment k at local time τ (shaped: the impulses' sum of the timing law).
  [[nodiscard]] ArcLengthSample along(const Segment& segment, double local_time) const;
  // The segment times, discontinuities and breakpoints from the segments' timings and shapers.
  void schedule();

  std::string key_path_;
  Eigen::Vector2d start_;
  Elbow elbow_;
  std::vector<Segment> segments_;
  std::vector<double> segment_times_;
  std::vector<double> discontinuities_;
  std::vector<double> breakpoints_;
  bool shaped_ = false;
};

}  // namespace flexarm::trajectory
