#pragma once
// Gauss–Legendre quadrature: the modal integrals of each link (model) and the arc length of a
// B-spline (trajectory) use the same rule.

#include <vector>

namespace flexarm {

struct QuadratureRule {
  std::vector<double> nodes;    // on [-1, 1]
  std::vector<double> weights;  // summing to 2
};

/// The n-point Gauss–Legendre rule (exact for polynomials of degree 2n - 1), nodes found by Newton
/// iteration on the Legendre polynomial P_n from the Chebyshev-like initial guesses.
QuadratureRule gaussLegendre(int points);

/// Nodes and weights of a composite Gauss–Legendre rule on [a, b]: `panels` equal panels, each
/// with the given rule. Modal integrands oscillate about once per mode, so the caller sizes
/// `panels` with the number of modes.
QuadratureRule compositeRule(const QuadratureRule& rule, double a, double b, int panels);

}  // namespace flexarm
