#pragma once
// Cantilever Euler–Bernoulli beam modes: the assumed modes of every flexible link.
//
// A uniform cantilever of length L has the mode shapes
//   phi_j(x) = cosh(b x) - cos(b x) - sigma_j (sinh(b x) - sin(b x)),   b = beta_j = lambda_j / L,
// and natural frequencies omega_j = beta_j^2 sqrt(EI / rhoA). The free tip (clamped-free modes,
// the paper's) has cos(lambda) cosh(lambda) = -1 and
//   sigma_j = (cosh lambda + cos lambda) / (sinh lambda + sin lambda);
// with |phi_j(L)| = 2 and int_0^L phi_j^2 dx = L. A tip carrying a rigid load of mass M and rotary
// inertia J about the tip (clamped-mass modes; mu = M / rhoA L, j = J / rhoA L^3) has the
// boundary conditions phi''(L) = j lambda^4 phi'(L) / L and phi'''(L) = -mu lambda^4 phi(L) / L^3
// (the load's inertia moment and force), whose determinant is the frequency equation
//   1 + cos l cosh l + mu l (cos l sinh l - sin l cosh l) - j l^3 (cos l sinh l + sin l cosh l)
//     + mu j l^4 (1 - cos l cosh l) = 0
// (Blevins, Formulas for Natural Frequency and Mode Shape, table 8-1 case 4; Laura, Pombo and
// Susemihl 1974 for the rotary inertia). With mu = j = 0 it is the clamped-free equation. The
// shapes are evaluated in a form that avoids the cancellation between cosh and sinh at large
// beta x, so that any number of modes stays accurate.

#include <vector>

namespace flexarm {

/// The first `count` roots lambda_j = beta_j L of cos(lambda) cosh(lambda) = -1, ascending,
/// each to machine precision (lambda_1 = 1.8751..., lambda_2 = 4.6940...).
std::vector<double> clampedFreeEigenvalues(int count);

/// The first `count` roots of the clamped-mass frequency equation above for a tip load of mass
/// ratio mu = M / rhoA L and inertia ratio j = J / rhoA L^3 (both >= 0), ascending.
std::vector<double> clampedMassEigenvalues(int count, double mass_ratio, double inertia_ratio);

/// Value and first two derivatives (with respect to x) of one mode shape.
struct ModeShapeValue {
  double value;
  double slope;
  double curvature;
};

/// One cantilever mode shape of a beam of length `length` whose root lambda = beta L is given.
class CantileverMode {
 public:
  /// The clamped-free mode of root lambda.
  CantileverMode(double length, double lambda);
  /// The clamped-mass mode of root lambda of the tip load (mass_ratio mu, inertia_ratio j).
  static CantileverMode withTipLoad(double length, double lambda, double mass_ratio,
                                    double inertia_ratio);

  /// phi(x), phi'(x), phi''(x) for 0 <= x <= length.
  [[nodiscard]] ModeShapeValue evaluate(double x) const;
  [[nodiscard]] double beta() const { return beta_; }
  [[nodiscard]] double sigma() const { return sigma_; }

 private:
  CantileverMode(double beta, double sigma, double half_one_minus_sigma);
  double beta_;
  double sigma_;
  double half_one_minus_sigma_;  // (1 - sigma) / 2, computed without cancellation
  double half_one_plus_sigma_;   // (1 + sigma) / 2
};

}  // namespace flexarm
