#include "flexarm/trajectory/spec.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/trajectory/message.hpp"

namespace flexarm::trajectory::detail {

std::string formatNumber(double value, int significant) {
  if (!std::isfinite(value)) {
    return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  }
  // Round-off like 1e-17 for a coordinate that is zero by construction would only distract.
  if (std::abs(value) < 1e-12) {
    value = 0.0;
  }
  return formatSignificant(value, significant);
}

std::string formatPoint(const Eigen::Vector2d& point, int significant) {
  // Appending to one string (rather than "(" + ...) also sidesteps a false -Wrestrict of GCC 12.
  std::string text = "(";
  text += formatNumber(point.x(), significant);
  text += ", ";
  text += formatNumber(point.y(), significant);
  text += ")";
  return text;
}

}  // namespace flexarm::trajectory::detail
