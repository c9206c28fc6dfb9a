#pragma once
// Figures of merit of a tracking run: the peak tracking error per segment, both time-aligned
// (|p(t) - p_ref(t)|, which includes any delay added by shaping) and as the distance from the tip
// to the desired path (which does not); the tip against the command it was given and the
// command's own distance from the path; and the residual vibration once the command has come to
// rest (peak |tip deflection| per link, peak distance of the tip from the path's end point).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "flexarm/pipeline/result.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm {

/// The distance from points to a trajectory's geometric path, for a point that moves along it:
/// the closest chord of a polyline through the path, searched near the last closest one (a full
/// search on the first call), then the path's own distance near that chord
/// (trajectory::distanceNear: exact for lines and arcs, Newton's method on a B-spline).
class PathDistance {
 public:
  explicit PathDistance(const trajectory::Trajectory& trajectory);
  double operator()(const Eigen::Vector2d& point);

 private:
  const trajectory::Trajectory* trajectory_;
  std::vector<Eigen::Vector2d> polyline_;   // vertices along the whole path
  std::vector<double> vertex_s_;            // each vertex's arc length on its chord's segment
  std::vector<std::size_t> chord_segment_;  // the path segment of chord k (vertices k, k + 1)
  double spacing_ = 0.0;                    // the longest chord
  std::size_t window_ = 0;                  // chords searched either side of the last closest
  std::size_t closest_ = 0;
  bool searched_ = false;
};

class TrackingMetrics {
 public:
  /// `settle_time`: when the command comes to rest (the residual is measured from then on).
  /// `command_follows_path_in_time`: the command is the path's unshaped inverse kinematics, so that
  /// its rigid tip at t is the path's point at t and its distance from the path needs no search.
  TrackingMetrics(const trajectory::Trajectory& trajectory, double settle_time, int links,
                  bool command_follows_path_in_time = false);
  /// Without a geometric path (joint moves): the segments' times and the tip's final point; the
  /// distances to the path are not measured.
  TrackingMetrics(std::vector<double> segment_times, Eigen::Vector2d end, double settle_time,
                  int links);

  /// One output row: time, tip position, tip deflections, desired tip position at t, and the
  /// rigid arm's tip at the commanded hub angles.
  void add(double t, const Eigen::Vector2d& tip, const Eigen::VectorXd& deflections,
           const Eigen::Vector2d& desired, const Eigen::Vector2d& commanded);

  [[nodiscard]] const std::vector<SegmentTracking>& segments() const { return segments_; }
  [[nodiscard]] const ResidualVibration& residual() const { return residual_; }

 private:
  std::vector<double> segment_times_;
  Eigen::Vector2d end_ = Eigen::Vector2d::Zero();
  double settle_time_;
  // Two searches, each following its own point along the path: the tip's and the command's.
  std::optional<PathDistance> tip_to_path_, command_to_path_;
  std::vector<SegmentTracking> segments_;
  ResidualVibration residual_;
};

}  // namespace flexarm
