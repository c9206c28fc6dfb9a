// Gauss–Legendre quadrature: the n-point rule integrates polynomials of degree 2n - 1 exactly
// (and no more), its weights sum to 2, and the composite rule adds up panels.
#include "flexarm/common/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace flexarm {
namespace {

double integrate(const QuadratureRule& rule, double (*f)(double)) {
  double sum = 0.0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    sum += rule.weights[k] * f(rule.nodes[k]);
  }
  return sum;
}

TEST(GaussLegendre, IsExactForPolynomialsUpToDegreeTwoNMinusOne) {
  for (int points : {1, 2, 5, 12, 20}) {
    const QuadratureRule rule = gaussLegendre(points);
    double weights = 0.0;
    for (double w : rule.weights) {
      weights += w;
    }
    EXPECT_NEAR(weights, 2.0, 1e-14);
    for (int degree = 0; degree <= 2 * points - 1; ++degree) {
      double sum = 0.0;
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        sum += rule.weights[k] * std::pow(rule.nodes[k], degree);
      }
      // The integral of x^d over [-1, 1]: 2 / (d + 1) for even d, 0 for odd d.
      const double exact = degree % 2 == 0 ? 2.0 / (degree + 1) : 0.0;
      EXPECT_NEAR(sum, exact, 1e-13) << points << " points, degree " << degree;
    }
    // Degree 2n is the first it misses, by the closed-form error of the n-point rule:
    // int f - sum w f = 2^(2n+1) (n!)^4 / ((2n + 1) ((2n)!)^3) f^(2n), with f^(2n) = (2n)!.
    double sum = 0.0;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      sum += rule.weights[k] * std::pow(rule.nodes[k], 2 * points);
    }
    const double n = points;
    const double error = std::exp((2 * n + 1) * std::log(2.0) + 4 * std::lgamma(n + 1) -
                                  std::log(2 * n + 1) - 2 * std::lgamma(2 * n + 1));
    EXPECT_NEAR(2.0 / (2 * points + 1) - sum, error, 1e-14 + 1e-9 * error) << points << " points";
  }
}

TEST(GaussLegendre, TheCompositeRuleIntegratesAnOscillatingFunction) {
  // int_0^pi sin(8x) cos(3x) dx = 16/55 (8^2 - 3^2 = 55; the integrand's closed form).
  const QuadratureRule rule = compositeRule(gaussLegendre(10), 0.0, std::numbers::pi, 6);
  const double value = integrate(rule, [](double x) { return std::sin(8 * x) * std::cos(3 * x); });
  EXPECT_NEAR(value, 16.0 / 55.0, 1e-13);
}

}  // namespace
}  // namespace flexarm
