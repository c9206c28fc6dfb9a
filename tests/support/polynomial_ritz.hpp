#pragma once
// An independent reference for the tests: a uniform cantilever (clamped at x = 0, no hub radius)
// by Ritz on the polynomials p_k(x) = (x/L)^(k+1), k = 1..terms, whose integrals are exact
// rationals. Nothing of flexarm's modes or quadrature is used.

#include <Eigen/Core>

namespace flexarm::testing {

struct PolynomialCantilever {
  Eigen::MatrixXd mass;       // int rho p p^T
  Eigen::MatrixXd stiffness;  // int EI p'' p''^T
  /// int rho (L^2 - x^2)/2 p' p'^T: the work of the centrifugal tension per unit hub rate^2
  /// (the geometric stiffening of a beam on a turning hub).
  Eigen::MatrixXd geometric;
  Eigen::VectorXd load;  // int rho x p: the inertial load per unit hub acceleration
};

inline PolynomialCantilever polynomialCantilever(int terms, double length, double density,
                                                 double stiffness) {
  PolynomialCantilever beam;
  beam.mass = Eigen::MatrixXd::Zero(terms, terms);
  beam.stiffness = beam.mass;
  beam.geometric = beam.mass;
  beam.load = Eigen::VectorXd::Zero(terms);
  for (int i = 0; i < terms; ++i) {
    const double a = i + 2;  // the power of x/L
    for (int j = 0; j < terms; ++j) {
      const double b = j + 2;
      beam.mass(i, j) = density * length / (a + b + 1);
      beam.stiffness(i, j) =
          stiffness * a * (a - 1) * b * (b - 1) / ((a + b - 3) * length * length * length);
      beam.geometric(i, j) =
          density * 0.5 * a * b * length * (1.0 / (a + b - 1) - 1.0 / (a + b + 1));
    }
    beam.load(i) = density * length * length / (a + 2);
  }
  return beam;
}

}  // namespace flexarm::testing
