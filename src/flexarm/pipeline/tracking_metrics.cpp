#include "flexarm/pipeline/tracking_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace flexarm {
namespace {

// Chords per segment of the polyline that locates the closest point: 4.7 mm on the paper's
// semicircle. The polyline only finds the neighbourhood; the distance itself is the path's own
// (trajectory::distanceNear), so this sets the cost, not the accuracy.
constexpr int kChordsPerSegment = 100;
// How far along the path (m) the closest point may move between output rows: the search covers
// the chords within this path length either side of the last closest one.
constexpr double kSearchWindowLength = 0.05;

// Squared distance from p to the chord ab, and where along it (0 at a, 1 at b) the closest point
// lies. Squared, so that the search takes a square root only for the chord it keeps.
double squaredDistanceToChord(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b, double& fraction) {
  const Eigen::Vector2d ab = b - a;
  const double squared = ab.squaredNorm();
  fraction = squared > 0.0 ? std::clamp((p - a).dot(ab) / squared, 0.0, 1.0) : 0.0;
  return (p - (a + fraction * ab)).squaredNorm();
}

}  // namespace

TrackingMetrics::TrackingMetrics(std::vector<double> segment_times, Eigen::Vector2d end,
                                 double settle_time, int links)
    : segment_times_(std::move(segment_times)), end_(std::move(end)), settle_time_(settle_time) {
  segments_.resize(segment_times_.size() - 1);
  residual_.from_time = settle_time;
  residual_.max_abs_tip_deflection = Eigen::VectorXd::Zero(links);
}

TrackingMetrics::TrackingMetrics(const trajectory::Trajectory& trajectory, double settle_time,
                                 int links, bool command_follows_path_in_time)
    : TrackingMetrics(trajectory.segmentTimes(), trajectory.end(), settle_time, links) {
  tip_to_path_.emplace(trajectory);
  if (!command_follows_path_in_time) {
    command_to_path_.emplace(trajectory);
  }
}

PathDistance::PathDistance(const trajectory::Trajectory& trajectory) : trajectory_(&trajectory) {
  const std::size_t count = trajectory.segmentCount();
  for (std::size_t k = 0; k < count; ++k) {
    const trajectory::Path& path = trajectory.path(k);
    const double length = trajectory::pathLength(path);
    for (int j = k == 0 ? 0 : 1; j <= kChordsPerSegment; ++j) {
      const double s = length * j / kChordsPerSegment;
      polyline_.push_back(trajectory::pathAt(path, s).position);
      // A segment's first vertex is the previous one's last: the chord from it lies on segment
      // k, starting at s = 0.
      vertex_s_.push_back(j == kChordsPerSegment && k + 1 < count ? 0.0 : s);
      chord_segment_.push_back(j == kChordsPerSegment && k + 1 < count ? k + 1 : k);
    }
  }
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < polyline_.size(); ++k) {
    const double chord = (polyline_[k + 1] - polyline_[k]).norm();
    spacing_ = std::max(spacing_, chord);
    shortest = std::min(shortest, chord);
  }
  // Chords are shorter than the path between their ends, so this many cover the window's length.
  window_ = static_cast<std::size_t>(
                std::min(1e9, std::ceil(kSearchWindowLength / std::max(shortest, 1e-12)))) +
            1;
}

double PathDistance::operator()(const Eigen::Vector2d& point) {
  // The closest chord of the window, without measuring most of them: chord i lies within s (the
  // longest chord) of its first vertex, and |a_i − a_k| ≤ (i − k) s, so
  // dist(p, chord i) ≥ |p − a_k| − (i − k + 1) s, and the chords for which that bound exceeds the
  // best distance found are skipped.
  const std::size_t points = polyline_.size();
  const double spacing = spacing_ * (1.0 + 1e-12);
  std::size_t first = 0;
  std::size_t last = points - 1;
  if (searched_) {
    first = closest_ > window_ ? closest_ - window_ : 0;
    last = std::min(points - 1, closest_ + window_);
  }
  double best_squared = std::numeric_limits<double>::infinity();
  double best = best_squared;  // its square root, kept up to date
  double best_fraction = 0.0;
  std::size_t best_index = closest_;
  auto measure = [&](std::size_t k) {
    double fraction = 0.0;
    const double squared = squaredDistanceToChord(point, polyline_[k], polyline_[k + 1], fraction);
    if (squared < best_squared || (squared == best_squared && k < best_index)) {
      best_squared = squared;
      best = std::sqrt(squared);
      best_index = k;
      best_fraction = fraction;
    }
  };
  // A first estimate from the chords around the last closest one.
  std::size_t estimated_from = 0;
  std::size_t estimated_to = 0;  // chords [estimated_from, estimated_to) already measured
  if (searched_) {
    estimated_from = closest_ > first + 2 ? closest_ - 2 : first;
    estimated_to = std::min(last, closest_ + 3);
    for (std::size_t k = estimated_from; k < estimated_to; ++k) {
      measure(k);
    }
  }
  for (std::size_t k = first; k < last;) {
    if (k >= estimated_from && k < estimated_to) {
      k = estimated_to;
      continue;
    }
    if (spacing > 0.0 && std::isfinite(best)) {
      // reach = (|p − a_k| − margin) / s; at least 2 exactly when |p − a_k|² ≥ (margin + 2 s)².
      const double margin = best * (1.0 + 1e-12) + 1e-9 * spacing;
      const double squared = (point - polyline_[k]).squaredNorm();
      const double two_chords = margin + 2.0 * spacing;
      if (squared >= two_chords * two_chords) {
        const double reach = (std::sqrt(squared) - margin) / spacing;
        if (reach >= 2.0) {
          // Chords k .. k + floor(reach) - 2 are all farther than the best.
          k += static_cast<std::size_t>(std::min(reach, 1e15)) - 1;
          continue;
        }
      }
    }
    measure(k);
    ++k;
  }
  closest_ = best_index;
  searched_ = true;

  // The path's own closest point near the chord's. A chord that ends a segment also gets the
  // next segment's start looked at, and one that starts a segment the previous one's end, since
  // the closest point may lie across the junction.
  const std::size_t segment = chord_segment_[best_index];
  const double s_start = vertex_s_[best_index];
  // The chord's end vertex is on the next segment's start when the chord ends a segment.
  const bool ends_segment = chord_segment_[best_index + 1] != segment;
  const double s_end =
      ends_segment ? trajectory::pathLength(trajectory_->path(segment)) : vertex_s_[best_index + 1];
  // The path's distance near s on `on`; negative when none was found.
  const auto near = [&](std::size_t on, double s) {
    return trajectory::distanceNear(trajectory_->path(on), point, s).value_or(-1.0);
  };
  double distance = near(segment, s_start + best_fraction * (s_end - s_start));
  const auto consider = [&distance](double across) {
    if (across >= 0.0 && (distance < 0.0 || across < distance)) {
      distance = across;
    }
  };
  if (ends_segment) {
    consider(near(segment + 1, 0.0));
  }
  if (best_index > 0 && chord_segment_[best_index - 1] != segment) {
    consider(near(segment - 1, trajectory::pathLength(trajectory_->path(segment - 1))));
  }
  // The polyline's vertices lie on the path, so the path is never farther than the nearest vertex
  // (to round-off). A refinement that failed (a B-spline, the point beyond its centre of
  // curvature) or settled farther than that gives way to the smallest distance to the path at
  // finely spaced points around the chord. The chord's own distance is no answer: a chord cuts
  // inside a curve, by up to its sagitta (a tenth of a millimetre for these chords).
  const double vertex =
      std::min((point - polyline_[best_index]).norm(), (point - polyline_[best_index + 1]).norm());
  if (distance >= 0.0 && distance <= vertex * (1.0 + 1e-12)) {
    return distance;
  }
  const trajectory::Path& path = trajectory_->path(segment);
  const double length = trajectory::pathLength(path);
  const double chord = s_end - s_start;
  const double from = std::max(0.0, s_start - chord);
  const double to = std::min(length, s_end + chord);
  constexpr int kSamples = 96;
  double sampled = vertex;
  for (int k = 0; k <= kSamples; ++k) {
    const double s = from + (to - from) * k / kSamples;
    sampled = std::min(sampled, (trajectory::pathAt(path, s).position - point).norm());
  }
  return sampled;
}

void TrackingMetrics::add(double t, const Eigen::Vector2d& tip, const Eigen::VectorXd& deflections,
                          const Eigen::Vector2d& desired, const Eigen::Vector2d& commanded) {
  // The larger, a figure not yet measured (NaN) taking the new value.
  const auto larger = [](double figure, double value) {
    return std::isnan(figure) ? value : std::max(figure, value);
  };
  if (t <= settle_time_) {
    // The segment the command is on at t; the time after the last segment (while a shaped
    // command settles) counts for the last segment.
    std::size_t segment = 0;
    while (segment + 1 < segments_.size() && t >= segment_times_[segment + 1]) {
      ++segment;
    }
    SegmentTracking& figures = segments_[segment];
    figures.max_error_time_aligned = larger(figures.max_error_time_aligned, (tip - desired).norm());
    figures.max_error_to_command = larger(figures.max_error_to_command, (tip - commanded).norm());
    if (tip_to_path_) {
      figures.max_error_to_path = larger(figures.max_error_to_path, (*tip_to_path_)(tip));
      // The command's own distance from the path: where it is the path's own inverse kinematics
      // (unshaped), its rigid tip is the desired point itself, to the rounding of the inverse.
      const double deviation =
          command_to_path_ ? (*command_to_path_)(commanded) : (commanded - desired).norm();
      figures.command_max_deviation_from_path =
          larger(figures.command_max_deviation_from_path, deviation);
    }
  } else {
    if (!residual_.measured) {
      residual_.tip_distance_at_rest = (tip - end_).norm();
    }
    residual_.measured = true;
    residual_.max_abs_tip_deflection =
        residual_.max_abs_tip_deflection.cwiseMax(deflections.cwiseAbs());
    residual_.max_tip_distance = std::max(residual_.max_tip_distance, (tip - end_).norm());
  }
}

}  // namespace flexarm
