#include "flexarm/model/beam_modes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flexarm {
namespace {

// The frequency equation divided by cosh, g(l) = cos(l) + 1/cosh(l), stays of order one for every
// root, and has exactly one root in each interval ((j-1) pi, j pi): there cos changes sign once
// while 1/cosh is small and monotone.
double scaledFrequencyEquation(double lambda) {
  return std::cos(lambda) + 1.0 / std::cosh(lambda);
}

double scaledFrequencyEquationSlope(double lambda) {
  const double c = std::cosh(lambda);
  return -std::sin(lambda) - std::sinh(lambda) / (c * c);
}

}  // namespace

namespace {

// The clamped-mass frequency equation divided by cosh(l) (of order one at every root, like the
// clamped-free one), with t = tanh l and the ratios mu and j.
double scaledClampedMassEquation(double l, double mu, double j) {
  const double c = std::cos(l);
  const double s = std::sin(l);
  const double inverse = 1.0 / std::cosh(l);
  const double t = std::tanh(l);
  return inverse + c + mu * l * (c * t - s) - j * l * l * l * (c * t + s) +
         mu * j * l * l * l * l * (inverse - c);
}

}  // namespace

std::vector<double> clampedMassEigenvalues(int count, double mass_ratio, double inertia_ratio) {
  if (count < 0 || !(mass_ratio >= 0.0) || !(inertia_ratio >= 0.0)) {
    throw std::invalid_argument("clampedMassEigenvalues: expected count, mu, j >= 0");
  }
  std::vector<double> roots;
  roots.reserve(static_cast<std::size_t>(count));
  // Scan for sign changes in steps much finer than the roots' spacing (about pi, and never less
  // than the smallest root's distance from 0 for these loads), then bisect each to round-off.
  constexpr double kStep = 1e-3;
  double lower = 1e-9;
  double g_lower = scaledClampedMassEquation(lower, mass_ratio, inertia_ratio);
  while (static_cast<int>(roots.size()) < count) {
    const double upper = lower + kStep;
    const double g_upper = scaledClampedMassEquation(upper, mass_ratio, inertia_ratio);
    if (g_lower == 0.0) {
      roots.push_back(lower);
    } else if ((g_lower > 0.0) != (g_upper > 0.0)) {
      double a = lower;
      double b = upper;
      double g_a = g_lower;
      for (int iteration = 0; iteration < 200 && b - a > 4e-16 * b; ++iteration) {
        const double middle = 0.5 * (a + b);
        const double g_middle = scaledClampedMassEquation(middle, mass_ratio, inertia_ratio);
        if ((g_middle > 0.0) == (g_a > 0.0)) {
          a = middle;
          g_a = g_middle;
        } else {
          b = middle;
        }
      }
      roots.push_back(0.5 * (a + b));
    }
    lower = upper;
    g_lower = g_upper;
  }
  return roots;
}

std::vector<double> clampedFreeEigenvalues(int count) {
  if (count < 0) {
    throw std::invalid_argument("clampedFreeEigenvalues: count must be non-negative");
  }
  std::vector<double> roots;
  roots.reserve(static_cast<std::size_t>(count));
  for (int j = 1; j <= count; ++j) {
    // Safeguarded Newton iteration inside the bracket that holds exactly one root.
    double lower = (j - 1) * std::numbers::pi;
    double upper = j * std::numbers::pi;
    double g_lower = scaledFrequencyEquation(lower);
    double lambda = (j - 0.5) * std::numbers::pi;
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double g = scaledFrequencyEquation(lambda);
      if (g == 0.0) {
        break;
      }
      if ((g > 0.0) == (g_lower > 0.0)) {
        lower = lambda;
        g_lower = g;
      } else {
        upper = lambda;
      }
      double next = lambda - g / scaledFrequencyEquationSlope(lambda);
      if (!(next > lower && next < upper)) {
        next = 0.5 * (lower + upper);
      }
      if (std::abs(next - lambda) <= 1e-15 * lambda) {
        lambda = next;
        break;
      }
      lambda = next;
    }
    roots.push_back(lambda);
  }
  return roots;
}

CantileverMode::CantileverMode(double beta, double sigma, double half_one_minus_sigma)
    : beta_(beta),
      sigma_(sigma),
      half_one_minus_sigma_(half_one_minus_sigma),
      half_one_plus_sigma_(0.5 * (1.0 + sigma)) {}

CantileverMode::CantileverMode(double length, double lambda) : beta_(lambda / length) {
  const double sinh_l = std::sinh(lambda);
  const double sin_l = std::sin(lambda);
  const double denominator = sinh_l + sin_l;
  sigma_ = (std::cosh(lambda) + std::cos(lambda)) / denominator;
  // 1 - sigma = (sinh + sin - cosh - cos) / (sinh + sin) = (sin - cos - exp(-l)) / (sinh + sin):
  // this form has no cancellation, which matters because (1 - sigma) multiplies exp(beta x).
  half_one_minus_sigma_ = 0.5 * (sin_l - std::cos(lambda) - std::exp(-lambda)) / denominator;
  half_one_plus_sigma_ = 0.5 * (1.0 + sigma_);
}

CantileverMode CantileverMode::withTipLoad(double length, double lambda, double mass_ratio,
                                           double inertia_ratio) {
  // sigma from either tip condition, every term divided by C = cosh l so that nothing overflows
  // (t = tanh l; the small difference S - C = -exp(-l) is kept exactly):
  //   moment: sigma = [(C + c) - j l^3 (S + s)] / [(S + s) - j l^3 (C - c)],
  //   force:  sigma = [(S - s) + mu l (C - c)] / [(C + c) + mu l (S - s)];
  // the one with the larger denominator is the better conditioned. 1 - sigma is formed from
  // the same terms with S - C = -exp(-l) exactly.
  const double c = std::cos(lambda);
  const double s = std::sin(lambda);
  const double ch = std::cosh(lambda);
  const double t = std::tanh(lambda);
  const double decay = std::exp(-lambda) / ch;  // (C - S) / C
  const double jl3 = inertia_ratio * lambda * lambda * lambda;
  const double mul = mass_ratio * lambda;
  // Everything below is divided by C = cosh l.
  const double moment_denominator = (t + s / ch) - jl3 * (1.0 - c / ch);
  const double force_denominator = (1.0 + c / ch) + mul * (t - s / ch);
  double sigma = 0.0;
  double one_minus_sigma = 0.0;
  if (std::abs(moment_denominator) >= std::abs(force_denominator)) {
    const double numerator = (1.0 + c / ch) - jl3 * (t + s / ch);
    sigma = numerator / moment_denominator;
    // denominator - numerator = (S - C) + s - c + j l^3 ((S - C) + s + c), over C.
    one_minus_sigma = (-decay + (s - c) / ch + jl3 * (-decay + (s + c) / ch)) / moment_denominator;
  } else {
    const double numerator = (t - s / ch) + mul * (1.0 - c / ch);
    sigma = numerator / force_denominator;
    // denominator - numerator = (C - S) + c + s + mu l ((S - C) + c - s), over C.
    one_minus_sigma = (decay + (c + s) / ch + mul * (-decay + (c - s) / ch)) / force_denominator;
  }
  return {lambda / length, sigma, 0.5 * one_minus_sigma};
}

ModeShapeValue CantileverMode::evaluate(double x) const {
  const double z = beta_ * x;
  // cosh z - sigma sinh z = (1-sigma)/2 e^z + (1+sigma)/2 e^-z, and likewise for the derivatives.
  const double grow = half_one_minus_sigma_ * std::exp(z);
  const double decay = half_one_plus_sigma_ * std::exp(-z);
  const double c = std::cos(z);
  const double s = std::sin(z);
  ModeShapeValue result{};
  result.value = grow + decay - c + sigma_ * s;
  result.slope = beta_ * (grow - decay + s + sigma_ * c);
  result.curvature = beta_ * beta_ * (grow + decay + c - sigma_ * s);
  return result;
}

}  // namespace flexarm
