// B-spline curves (de Boor evaluation, hodographs) and their arc-length parameterisation.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "flexarm/common/quadrature.hpp"
#include "flexarm/trajectory/message.hpp"
#include "flexarm/trajectory/path.hpp"

namespace flexarm::trajectory {

namespace {

using PointList = std::vector<Eigen::Vector2d>;
using KnotList = std::vector<double>;

// The index k of the knot span [knots[k], knots[k+1]) that holds u, limited to the spans that
// carry a full set of degree + 1 control points. u = 1 falls in the last span.
int findSpan(int degree, const KnotList& knots, std::size_t point_count, double u) {
  const auto after = std::upper_bound(knots.begin(), knots.end(), u);
  const int span = static_cast<int>(after - knots.begin()) - 1;
  return std::clamp(span, degree, static_cast<int>(point_count) - 1);
}

// de Boor's algorithm: repeated convex combinations of the degree + 1 control points that act on
// u's span. Works in place on stack storage, so it never allocates.
Eigen::Vector2d deBoor(int degree, const KnotList& knots, const PointList& points, double u) {
  const int span = findSpan(degree, knots, points.size(), u);
  std::array<Eigen::Vector2d, kMaxBSplineDegree + 1> local;
  for (int j = 0; j <= degree; ++j) {
    local[j] = points[j + span - degree];
  }
  for (int level = 1; level <= degree; ++level) {
    for (int j = degree; j >= level; --j) {
      const double left = knots[j + span - degree];
      const double right = knots[j + 1 + span - level];
      const double alpha = (u - left) / (right - left);
      local[j] = (1.0 - alpha) * local[j - 1] + alpha * local[j];
    }
  }
  return local[degree];
}

// The derivative of a B-spline of degree p is the B-spline of degree p − 1 with control points
// p (P[i+1] − P[i]) / (U[i+p+1] − U[i+1]) on the knots without their first and last entries.
std::pair<PointList, KnotList> hodograph(int degree, const KnotList& knots,
                                         const PointList& points) {
  PointList derivative_points(points.size() - 1);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double knot_gap = knots[i + degree + 1] - knots[i + 1];
    derivative_points[i] = degree * (points[i + 1] - points[i]) / knot_gap;
  }
  KnotList derivative_knots(knots.begin() + 1, knots.end() - 1);
  return {std::move(derivative_points), std::move(derivative_knots)};
}

// The Gauss–Legendre rule of the arc-length integrals (common/quadrature.hpp), made once.
constexpr int kGaussOrder = 12;
const QuadratureRule& gaussRule() {
  static const QuadratureRule rule = gaussLegendre(kGaussOrder);
  return rule;
}

// Sub-intervals per knot span for the arc-length table. The speed |C_u| is smooth inside a span
// (it is the square root of a polynomial), so 12-point Gauss–Legendre on a 32nd of a span is
// accurate to round-off for any curve that does not nearly stop, and the table is dense enough
// for parameterAt's Hermite first guess to land within about 1e-10 of u(s).
constexpr int kSubintervalsPerSpan = 32;

// A curve whose speed falls below this fraction of its length (per unit u) nearly stops, and its
// tangent direction is then ill-defined.
constexpr double kStationarySpeedFraction = 1e-8;

}  // namespace

BSplineCurve::BSplineCurve(int degree, std::vector<Eigen::Vector2d> control_points)
    : degree_(degree), control_points_(std::move(control_points)) {
  if (degree_ < 1 || degree_ > kMaxBSplineDegree) {
    throw std::invalid_argument("the degree must be between 1 and " +
                                std::to_string(kMaxBSplineDegree) + ", got " +
                                std::to_string(degree_));
  }
  const int count = static_cast<int>(control_points_.size());
  if (count < degree_ + 1) {
    throw std::invalid_argument("a degree-" + std::to_string(degree_) +
                                " B-spline needs at least " + std::to_string(degree_ + 1) +
                                " control points, got " + std::to_string(count));
  }
  for (const auto& point : control_points_) {
    if (!std::isfinite(point.x()) || !std::isfinite(point.y())) {
      throw std::invalid_argument("the control points must be finite");
    }
  }
  const int span_count = count - degree_;
  knots_.assign(degree_ + 1, 0.0);
  breakpoints_.push_back(0.0);
  for (int j = 1; j < span_count; ++j) {
    const double knot = static_cast<double>(j) / span_count;
    knots_.push_back(knot);
    breakpoints_.push_back(knot);
  }
  knots_.insert(knots_.end(), degree_ + 1, 1.0);
  breakpoints_.push_back(1.0);

  std::tie(first_derivative_points_, first_derivative_knots_) =
      hodograph(degree_, knots_, control_points_);
  if (degree_ >= 2) {
    std::tie(second_derivative_points_, second_derivative_knots_) =
        hodograph(degree_ - 1, first_derivative_knots_, first_derivative_points_);
  }
}

Eigen::Vector2d BSplineCurve::position(double u) const {
  return deBoor(degree_, knots_, control_points_, std::clamp(u, 0.0, 1.0));
}

Eigen::Vector2d BSplineCurve::firstDerivative(double u) const {
  return deBoor(degree_ - 1, first_derivative_knots_, first_derivative_points_,
                std::clamp(u, 0.0, 1.0));
}

CurvePoint BSplineCurve::evaluate(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  CurvePoint point;
  point.position = deBoor(degree_, knots_, control_points_, u);
  point.first = deBoor(degree_ - 1, first_derivative_knots_, first_derivative_points_, u);
  // A degree-1 curve is piecewise straight: its second derivative vanishes inside every span.
  point.second = degree_ >= 2
                     ? deBoor(degree_ - 2, second_derivative_knots_, second_derivative_points_, u)
                     : Eigen::Vector2d::Zero();
  return point;
}

double BSplineCurve::basisFunction(int i, double u) const {
  // The Cox–de Boor recursion straight from its definition (with 0/0 = 0), independent of de
  // Boor's algorithm above so that each can check the other. It allocates; it is for inspection.
  u = std::clamp(u, 0.0, 1.0);
  const int count = static_cast<int>(control_points_.size());
  if (i < 0 || i >= count) {
    return 0.0;
  }
  const int last_span = count - 1;  // the span [knots[count-1], knots[count]) ends at u = 1
  std::vector<double> basis(knots_.size() - 1, 0.0);
  for (std::size_t k = 0; k + 1 < knots_.size(); ++k) {
    const bool inside = knots_[k] <= u && u < knots_[k + 1];
    const bool at_end = u == 1.0 && static_cast<int>(k) == last_span;
    basis[k] = (inside || at_end) ? 1.0 : 0.0;
  }
  for (int level = 1; level <= degree_; ++level) {
    for (std::size_t k = 0; k + level + 1 < knots_.size(); ++k) {
      double value = 0.0;
      const double left_gap = knots_[k + level] - knots_[k];
      if (left_gap > 0.0) {
        value += (u - knots_[k]) / left_gap * basis[k];
      }
      const double right_gap = knots_[k + level + 1] - knots_[k + 1];
      if (right_gap > 0.0) {
        value += (knots_[k + level + 1] - u) / right_gap * basis[k + 1];
      }
      basis[k] = value;
    }
  }
  return basis[i];
}

BSplinePath::BSplinePath(BSplineCurve curve) : curve_(std::move(curve)) {
  const auto& breakpoints = curve_.breakpoints();
  table_parameter_.push_back(0.0);
  table_arc_length_.push_back(0.0);
  for (std::size_t span = 0; span + 1 < breakpoints.size(); ++span) {
    const double span_start = breakpoints[span];
    const double span_width = breakpoints[span + 1] - span_start;
    for (int sub = 1; sub <= kSubintervalsPerSpan; ++sub) {
      // The last sub-interval ends exactly on the knot, so every knot is a table entry.
      const double u = sub == kSubintervalsPerSpan
                           ? breakpoints[span + 1]
                           : span_start + span_width * sub / kSubintervalsPerSpan;
      table_arc_length_.push_back(table_arc_length_.back() +
                                  integrateSpeed(table_parameter_.back(), u));
      table_parameter_.push_back(u);
    }
  }
  length_ = table_arc_length_.back();
  for (const double u : table_parameter_) {
    table_speed_.push_back(curve_.firstDerivative(u).norm());
  }
  if (!(length_ >= kPointTolerance)) {
    throw std::invalid_argument("the B-spline has zero length (all control points coincide)");
  }

  // Look for a point where the curve stops or turns back (a cusp): at the quadrature nodes and
  // the ends of every sub-interval, the speed must stay well above zero and the direction must
  // not reverse between neighbours.
  const QuadratureRule& rule = gaussRule();
  const double minimum_speed = kStationarySpeedFraction * length_;
  Eigen::Vector2d previous_velocity = curve_.firstDerivative(0.0);
  // A degree-1 curve (a polyline) turns by any angle at its interior knots, which is no cusp:
  // there only the speed is checked.
  auto check = [&](double u, bool compare_direction) {
    const Eigen::Vector2d velocity = curve_.firstDerivative(u);
    if (velocity.norm() < minimum_speed ||
        (compare_direction && velocity.dot(previous_velocity) < 0.0)) {
      throw std::invalid_argument(
          "the B-spline stops or turns back on itself near u = " + detail::formatNumber(u, 4) +
          ", " + detail::formatPoint(curve_.position(u), 4) +
          " m (repeated or doubling-back control points), where the tip's direction is "
          "undefined");
    }
    previous_velocity = velocity;
  };
  check(0.0, true);
  for (std::size_t j = 0; j + 1 < table_parameter_.size(); ++j) {
    const double middle = 0.5 * (table_parameter_[j] + table_parameter_[j + 1]);
    const double half_width = 0.5 * (table_parameter_[j + 1] - table_parameter_[j]);
    // Nodes are ordered from +1 to −1; walk them left to right.
    for (int node = kGaussOrder - 1; node >= 0; --node) {
      check(middle + half_width * rule.nodes[static_cast<std::size_t>(node)], true);
    }
    // At a knot, firstDerivative gives the span to the right of it.
    const bool ends_at_knot = (j + 1) % kSubintervalsPerSpan == 0;
    check(table_parameter_[j + 1], curve_.degree() > 1 || !ends_at_knot);
  }
}

double BSplinePath::integrateSpeed(double u_from, double u_to) const {
  const QuadratureRule& rule = gaussRule();
  const double middle = 0.5 * (u_from + u_to);
  const double half_width = 0.5 * (u_to - u_from);
  double sum = 0.0;
  for (int node = 0; node < kGaussOrder; ++node) {
    sum +=
        rule.weights[static_cast<std::size_t>(node)] * curve_.firstDerivative(middle + half_width * rule.nodes[static_cast<std::size_t>(node)]).norm();
  }
  return half_width * sum;
}

double BSplinePath::arcLengthAt(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  const auto after = std::upper_bound(table_parameter_.begin(), table_parameter_.end(), u);
  const auto entry =
      std::clamp<std::ptrdiff_t>(after - table_parameter_.begin() - 1, 0,
                                 static_cast<std::ptrdiff_t>(table_parameter_.size()) - 2);
  return table_arc_length_[entry] + integrateSpeed(table_parameter_[entry], u);
}

double BSplinePath::parameterAt(double s) const {
  if (!(s > 0.0)) {
    return 0.0;
  }
  if (s >= length_) {
    return 1.0;
  }
  const auto after = std::upper_bound(table_arc_length_.begin(), table_arc_length_.end(), s);
  const auto entry =
      std::clamp<std::ptrdiff_t>(after - table_arc_length_.begin() - 1, 0,
                                 static_cast<std::ptrdiff_t>(table_arc_length_.size()) - 2);
  const double base_parameter = table_parameter_[entry];
  const double base_arc_length = table_arc_length_[entry];
  double lower = base_parameter;
  double upper = table_parameter_[entry + 1];
  // The first guess: the cubic Hermite interpolant of u(s) over the table interval, from u and
  // du/ds = 1/|C_u| at its ends (for degree 1 the speed is constant on a span but jumps at its
  // knots, and the linear interpolant is exact). It is close enough that Newton's method usually
  // converges in one or two steps; the bracket catches any overshoot.
  const double width = table_arc_length_[entry + 1] - base_arc_length;
  const double fraction = (s - base_arc_length) / width;
  double u = lower + (upper - lower) * fraction;
  if (curve_.degree() >= 2 && table_speed_[entry] > 0.0 && table_speed_[entry + 1] > 0.0) {
    const double f = fraction;
    const double f2 = f * f;
    const double f3 = f2 * f;
    u = (2.0 * f3 - 3.0 * f2 + 1.0) * lower + (f3 - 2.0 * f2 + f) * width / table_speed_[entry] +
        (-2.0 * f3 + 3.0 * f2) * upper + (f3 - f2) * width / table_speed_[entry + 1];
    u = std::clamp(u, lower, upper);
  }
  const double scale = std::max(1.0, length_);
  const double tolerance = 1e-14 * scale;
  // A point on a table entry (every knot is one) is that entry's parameter exactly, so that at a
  // knot the span to its right is evaluated, whatever the round-off in the summed table.
  if (table_arc_length_[entry + 1] - s <= tolerance) {
    return upper;
  }
  // Newton's error after a step from an excess e is about e² |d²u/ds²| / 2 in arc length
  // (|d²u/ds²| = |C_u · C_uu| / |C_u|⁴): from below 1e-10 the step lands below 1e-15 unless the
  // parameterisation is wildly uneven, and is taken without another quadrature to confirm it.
  // The table's first guess is usually that close.
  const double last_step = 1e-10 * scale;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double excess = base_arc_length + integrateSpeed(base_parameter, u) - s;
    if (std::abs(excess) <= tolerance) {
      break;
    }
    (excess > 0.0 ? upper : lower) = u;
    const double newton = u - excess / curve_.firstDerivative(u).norm();
    u = (newton > lower && newton < upper) ? newton : 0.5 * (lower + upper);
    if (std::abs(excess) <= last_step && u == newton) {
      break;
    }
    if (upper - lower <= 4.0 * std::numeric_limits<double>::epsilon()) {
      break;
    }
  }
  return u;
}

PathPoint BSplinePath::at(double s) const {
  const CurvePoint point = curve_.evaluate(parameterAt(s));
  const double speed = point.first.norm();
  const Eigen::Vector2d tangent = point.first / speed;
  // d/ds = (1/|C_u|) d/du, hence p'' = (C_uu − (C_uu·T) T) / |C_u|²: the part of C_uu along the
  // tangent only changes the speed of the parameterisation, not the path.
  const Eigen::Vector2d curvature =
      (point.second - point.second.dot(tangent) * tangent) / (speed * speed);
  return {point.position, tangent, curvature};
}

std::optional<double> BSplinePath::localDistance(const Eigen::Vector2d& point,
                                                 double s_hint) const {
  // Stationary points of |C(u) − x|² / 2: g(u) = (C − x) · C_u = 0, with
  // g'(u) = |C_u|² + (C − x) · C_uu, positive at a minimum.
  double u = parameterAt(std::clamp(s_hint, 0.0, length_));
  constexpr int kIterations = 16;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const CurvePoint here = curve_.evaluate(u);
    const Eigen::Vector2d offset = here.position - point;
    const double slope = offset.dot(here.first);
    const double curvature = here.first.squaredNorm() + offset.dot(here.second);
    if (!(curvature > 0.1 * here.first.squaredNorm())) {
      return std::nullopt;
    }
    const double next = std::clamp(u - slope / curvature, 0.0, 1.0);
    if (std::abs(next - u) <= 1e-14) {
      // |C(next) − x| differs from |C(u) − x| by at most |C_u| |next − u|: below 1e-13 m.
      return offset.norm();
    }
    u = next;
  }
  return std::nullopt;
}

std::vector<double> BSplinePath::interiorKnotArcLengths() const {
  const auto& breakpoints = curve_.breakpoints();
  std::vector<double> result;
  for (std::size_t k = 1; k + 1 < breakpoints.size(); ++k) {
    result.push_back(arcLengthAt(breakpoints[k]));
  }
  return result;
}

}  // namespace flexarm::trajectory
