#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <type_traits>

#include "flexarm/trajectory/path.hpp"

namespace flexarm::trajectory {

namespace {

bool isFinite(const Eigen::Vector2d& point) {
  return std::isfinite(point.x()) && std::isfinite(point.y());
}

}  // namespace

LinePath::LinePath(const Eigen::Vector2d& start, const Eigen::Vector2d& end)
    : start_(start), end_(end) {
  if (!isFinite(start) || !isFinite(end)) {
    throw std::invalid_argument("the line's end points must be finite");
  }
  const Eigen::Vector2d chord = end - start;
  length_ = chord.norm();
  if (length_ < kPointTolerance) {
    throw std::invalid_argument("the line has zero length (it ends where it starts)");
  }
  direction_ = chord / length_;
}

PathPoint LinePath::at(double s) const {
  s = std::clamp(s, 0.0, length_);
  // Interpolating from both ends makes p(length) exactly `end`, so a chain of segments closes
  // without round-off.
  const double fraction = s / length_;
  return {(1.0 - fraction) * start_ + fraction * end_, direction_, Eigen::Vector2d::Zero()};
}

double LinePath::distanceTo(const Eigen::Vector2d& point) const {
  const double along = std::clamp((point - start_).dot(direction_), 0.0, length_);
  return (point - (start_ + along * direction_)).norm();
}

ArcPath::ArcPath(const Eigen::Vector2d& start, const Eigen::Vector2d& center, double sweep_rad)
    : start_(start), center_(center), sweep_rad_(sweep_rad) {
  if (!isFinite(start) || !isFinite(center) || !std::isfinite(sweep_rad)) {
    throw std::invalid_argument("the arc's start, center and sweep must be finite");
  }
  const Eigen::Vector2d radial = start - center;
  radius_ = radial.norm();
  if (radius_ < kPointTolerance) {
    throw std::invalid_argument("the arc has zero radius (its center is its start point)");
  }
  if (sweep_rad == 0.0) {
    throw std::invalid_argument("the arc's sweep must not be zero");
  }
  start_angle_ = std::atan2(radial.y(), radial.x());
  const double end_angle = start_angle_ + sweep_rad_;
  end_ = center_ + radius_ * Eigen::Vector2d(std::cos(end_angle), std::sin(end_angle));
}

double ArcPath::distanceTo(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d radial = point - center_;
  const double to_circle = std::abs(radial.norm() - radius_);
  constexpr double kTurn = 2.0 * std::numbers::pi;
  if (std::abs(sweep_rad_) >= kTurn) {
    return to_circle;  // the whole circle
  }
  // The point's direction from the centre, turned from the start's in the arc's sense, in
  // [0, 2π). Within the sweep the nearest point is the circle's; outside it the distance grows
  // with the angle away from the point's direction, so the nearer end is the nearest point. (The
  // centre itself is at the radius from every point: the first case.)
  const Eigen::Vector2d from = start_ - center_;
  double turned = std::atan2(from.x() * radial.y() - from.y() * radial.x(), from.dot(radial));
  if (sweep_rad_ < 0.0) {
    turned = -turned;
  }
  if (turned < 0.0) {
    turned += kTurn;
  }
  if (turned <= std::abs(sweep_rad_)) {
    return to_circle;
  }
  return std::min((point - start_).norm(), (point - end_).norm());
}

PathPoint ArcPath::at(double s) const {
  const double length = this->length();
  s = std::clamp(s, 0.0, length);
  const double turn_direction = sweep_rad_ > 0.0 ? 1.0 : -1.0;
  const double angle = start_angle_ + turn_direction * s / radius_;
  const Eigen::Vector2d radial_unit(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d tangent =
      turn_direction * Eigen::Vector2d(-radial_unit.y(), radial_unit.x());
  // The exact end points keep a chain of segments closed: cos/sin of the start angle need not
  // reproduce `start` to the last bit.
  Eigen::Vector2d position = center_ + radius_ * radial_unit;
  if (s == 0.0) {
    position = start_;
  } else if (s == length) {
    position = end_;
  }
  return {position, tangent, -radial_unit / radius_};
}

double pathLength(const Path& path) {
  return std::visit([](const auto& segment) { return segment.length(); }, path);
}

Eigen::Vector2d pathStart(const Path& path) {
  return std::visit([](const auto& segment) { return segment.start(); }, path);
}

Eigen::Vector2d pathEnd(const Path& path) {
  return std::visit([](const auto& segment) { return segment.end(); }, path);
}

PathPoint pathAt(const Path& path, double s) {
  return std::visit([s](const auto& segment) { return segment.at(s); }, path);
}

std::optional<double> distanceNear(const Path& path, const Eigen::Vector2d& point, double s_hint) {
  return std::visit(
      [&point, s_hint](const auto& segment) -> std::optional<double> {
        if constexpr (std::is_same_v<std::decay_t<decltype(segment)>, BSplinePath>) {
          return segment.localDistance(point, s_hint);
        } else {
          return segment.distanceTo(point);
        }
      },
      path);
}

}  // namespace flexarm::trajectory
