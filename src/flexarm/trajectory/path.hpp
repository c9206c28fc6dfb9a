#pragma once
// Geometric paths of the tip, each parameterised by its arc length s ∈ [0, length()] (m):
// a straight line, a circular arc and a clamped uniform B-spline. Every path gives the point and
// its first and second derivatives with respect to s, which is what a timing law s(t) needs to
// produce the tip's velocity ṡ p'(s) and acceleration s̈ p'(s) + ṡ² p''(s).
//
// Constructors validate and precompute; the evaluation functions do not allocate, so they may run
// inside the simulator's right-hand side. Invalid geometry makes a constructor throw
// std::invalid_argument with a reason a user can act on; flexarm::trajectory::Trajectory turns it
// into an InputError that names the scenario key.

#include <cmath>
#include <optional>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace flexarm::trajectory {

/// A point of a path and its derivatives with respect to arc length.
struct PathPoint {
  Eigen::Vector2d position;   ///< p(s), m
  Eigen::Vector2d tangent;    ///< p'(s), the unit tangent
  Eigen::Vector2d curvature;  ///< p''(s), 1/m: the curvature vector, normal to the tangent
};

/// Points closer than this (m) count as the same point: consecutive segments must meet to within
/// it, and a line or arc radius shorter than it is degenerate.
inline constexpr double kPointTolerance = 1e-9;

/// The straight line from `start` to `end`.
class LinePath {
 public:
  /// Throws std::invalid_argument if |end − start| < kPointTolerance or a coordinate is not finite.
  LinePath(const Eigen::Vector2d& start, const Eigen::Vector2d& end);

  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] Eigen::Vector2d start() const { return start_; }
  [[nodiscard]] Eigen::Vector2d end() const { return end_; }
  /// s is clamped to [0, length()].
  [[nodiscard]] PathPoint at(double s) const;
  /// The distance from `point` to the segment (exact).
  [[nodiscard]] double distanceTo(const Eigen::Vector2d& point) const;

 private:
  Eigen::Vector2d start_;
  Eigen::Vector2d end_;
  Eigen::Vector2d direction_;  // unit
  double length_;
};

/// The circular arc that starts at `start`, turns about `center` through `sweep_rad`
/// (> 0 counter-clockwise) and has the radius |start − center|.
class ArcPath {
 public:
  /// Throws std::invalid_argument if the radius is below kPointTolerance, the sweep is zero or
  /// anything is not finite.
  ArcPath(const Eigen::Vector2d& start, const Eigen::Vector2d& center, double sweep_rad);

  [[nodiscard]] double length() const { return radius_ * std::abs(sweep_rad_); }
  [[nodiscard]] double radius() const { return radius_; }
  [[nodiscard]] double sweep() const { return sweep_rad_; }  ///< rad, signed
  [[nodiscard]] Eigen::Vector2d center() const { return center_; }
  [[nodiscard]] Eigen::Vector2d start() const { return start_; }
  [[nodiscard]] Eigen::Vector2d end() const { return end_; }
  /// s is clamped to [0, length()].
  [[nodiscard]] PathPoint at(double s) const;
  /// The distance from `point` to the arc (exact): to the circle where the point's direction from
  /// the centre lies within the sweep, else to the nearer end.
  [[nodiscard]] double distanceTo(const Eigen::Vector2d& point) const;

 private:
  Eigen::Vector2d start_;
  Eigen::Vector2d center_;
  Eigen::Vector2d end_;
  double radius_;
  double sweep_rad_;
  double start_angle_;  // polar angle of start about center, rad
};

/// The largest B-spline degree supported: evaluation works on fixed-size stack storage so that it
/// never allocates.
inline constexpr int kMaxBSplineDegree = 15;

/// A point of a parametric curve and its derivatives with respect to the curve parameter u.
struct CurvePoint {
  Eigen::Vector2d position;  ///< C(u), m
  Eigen::Vector2d first;     ///< dC/du, m
  Eigen::Vector2d second;    ///< d²C/du², m
};

/// A planar B-spline curve of degree p with n + 1 control points and the clamped uniform knot
/// vector on u ∈ [0, 1]: p + 1 zeros, the interior knots j / (n − p + 1) for j = 1 … n − p, and
/// p + 1 ones. It interpolates its first and last control points.
class BSplineCurve {
 public:
  /// Throws std::invalid_argument unless 1 ≤ degree ≤ kMaxBSplineDegree and there are at least
  /// degree + 1 control points, all finite.
  BSplineCurve(int degree, std::vector<Eigen::Vector2d> control_points);

  [[nodiscard]] int degree() const { return degree_; }
  [[nodiscard]] const std::vector<Eigen::Vector2d>& controlPoints() const {
    return control_points_;
  }
  /// The full knot vector, size controlPoints().size() + degree() + 1.
  [[nodiscard]] const std::vector<double>& knots() const { return knots_; }
  /// The distinct knot values 0 = u_0 < u_1 < … < u_K = 1 (the span boundaries).
  [[nodiscard]] const std::vector<double>& breakpoints() const { return breakpoints_; }

  /// C(u) by de Boor's algorithm; u is clamped to [0, 1].
  [[nodiscard]] Eigen::Vector2d position(double u) const;
  /// dC/du alone (cheaper than evaluate()); u is clamped to [0, 1].
  [[nodiscard]] Eigen::Vector2d firstDerivative(double u) const;
  /// C(u) with its first and second derivatives, each by de Boor's algorithm on the derivative
  /// curve (the hodograph). At an interior knot, the span to the right of it is used.
  [[nodiscard]] CurvePoint evaluate(double u) const;
  /// The basis function N_{i,p}(u) (Cox–de Boor); 0 ≤ i < controlPoints().size().
  [[nodiscard]] double basisFunction(int i, double u) const;

 private:
  int degree_;
  std::vector<Eigen::Vector2d> control_points_;
  std::vector<double> knots_;
  std::vector<double> breakpoints_;
  // The hodographs: dC/du is a B-spline of degree p − 1 on the knots without their first and last
  // entries; d²C/du² one of degree p − 2 on the knots without two at each end.
  std::vector<Eigen::Vector2d> first_derivative_points_;
  std::vector<double> first_derivative_knots_;
  std::vector<Eigen::Vector2d> second_derivative_points_;
  std::vector<double> second_derivative_knots_;
};

/// A B-spline curve re-parameterised by arc length. The arc length s(u) is tabulated by composite
/// Gauss–Legendre quadrature over sub-intervals of every knot span; u(s) is found by Newton's
/// method inside the tabulated bracket, with bisection as the safeguard, to about 1e-13 m.
class BSplinePath {
 public:
  /// Throws std::invalid_argument if the curve has zero length or stops somewhere (dC/du = 0,
  /// e.g. at repeated control points), where the tangent is undefined.
  explicit BSplinePath(BSplineCurve curve);

  [[nodiscard]] const BSplineCurve& curve() const { return curve_; }
  [[nodiscard]] double length() const { return length_; }
  [[nodiscard]] Eigen::Vector2d start() const { return curve_.controlPoints().front(); }
  [[nodiscard]] Eigen::Vector2d end() const { return curve_.controlPoints().back(); }

  /// s(u), m; u is clamped to [0, 1].
  [[nodiscard]] double arcLengthAt(double u) const;
  /// u(s), the inverse of arcLengthAt; s is clamped to [0, length()].
  [[nodiscard]] double parameterAt(double s) const;
  /// p(s), p'(s) = C_u/|C_u| and p''(s) = (C_uu − (C_uu·p') p') / |C_u|² at u = u(s).
  [[nodiscard]] PathPoint at(double s) const;
  /// The arc lengths of the interior knots: where p''(s) may jump for degree 2 (and p'(s) for
  /// degree 1).
  [[nodiscard]] std::vector<double> interiorKnotArcLengths() const;
  /// The distance from `point` to the curve at the local minimum of the distance that Newton's
  /// method reaches from arc length `s_hint`, in the curve's own parameter; nothing if it does
  /// not settle on a minimum (the point beyond a centre of curvature, say).
  [[nodiscard]] std::optional<double> localDistance(const Eigen::Vector2d& point,
                                                    double s_hint) const;

 private:
  BSplineCurve curve_;
  // Quadrature table: s(table_parameter_[j]) = table_arc_length_[j], j = 0 … J; every knot is in
  // it. table_speed_[j] = |dC/du| there, the slope ds/du that parameterAt's first guess uses.
  std::vector<double> table_parameter_;
  std::vector<double> table_arc_length_;
  std::vector<double> table_speed_;
  double length_;

  [[nodiscard]] double integrateSpeed(double u_from, double u_to) const;
};

/// Any segment's geometry.
using Path = std::variant<LinePath, ArcPath, BSplinePath>;

double pathLength(const Path& path);
Eigen::Vector2d pathStart(const Path& path);
Eigen::Vector2d pathEnd(const Path& path);
/// The point at arc length s (clamped to [0, length]) and its derivatives; does not allocate.
PathPoint pathAt(const Path& path, double s);
/// The distance from `point` to the path: exact for a line or an arc; for a B-spline the local
/// minimum near arc length `s_hint` (BSplinePath::localDistance), nothing if none is found.
/// Does not allocate.
std::optional<double> distanceNear(const Path& path, const Eigen::Vector2d& point, double s_hint);

}  // namespace flexarm::trajectory
