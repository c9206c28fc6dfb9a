#include "flexarm/common/quadrature.hpp"

#include <cmath>
#include <numbers>

namespace flexarm {

QuadratureRule gaussLegendre(int points) {
  QuadratureRule rule;
  rule.nodes.resize(static_cast<std::size_t>(points));
  rule.weights.resize(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (points + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      // Three-term recurrence for P_n(x) and its derivative.
      double p_previous = 1.0;
      double p = x;
      for (int k = 2; k <= points; ++k) {
        const double p_next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * p_previous) / k;
        p_previous = p;
        p = p_next;
      }
      derivative = points * (x * p - p_previous) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) {
        break;
      }
    }
    rule.nodes[static_cast<std::size_t>(i)] = x;
    rule.weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

QuadratureRule compositeRule(const QuadratureRule& rule, double a, double b, int panels) {
  QuadratureRule composite;
  const double width = (b - a) / panels;
  for (int panel = 0; panel < panels; ++panel) {
    const double centre = a + (panel + 0.5) * width;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      composite.nodes.push_back(centre + 0.5 * width * rule.nodes[k]);
      composite.weights.push_back(0.5 * width * rule.weights[k]);
    }
  }
  return composite;
}

}  // namespace flexarm
