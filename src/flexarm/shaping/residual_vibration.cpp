#include "flexarm/shaping/residual_vibration.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace flexarm::shaping {
namespace {

// S(w) = sum_i A_i exp(zeta w (t_i - t_N)) e^{j w_d t_i}; V = |S| (eq. 13).
std::complex<double> vibrationPhasor(const Shaper& sequence, double omega, double zeta) {
  const double last = sequence.length();
  const double damped = omega * std::sqrt(1.0 - zeta * zeta);
  std::complex<double> sum{0.0, 0.0};
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const double t = sequence.times[i];
    sum += sequence.amplitudes[i] * std::exp(zeta * omega * (t - last)) *
           std::complex<double>{std::cos(damped * t), std::sin(damped * t)};
  }
  return sum;
}

}  // namespace

double residualVibration(const Shaper& sequence, double omega, double zeta) {
  return std::abs(vibrationPhasor(sequence, omega, zeta));
}

double residualVibrationSquaredSlope(const Shaper& sequence, double omega, double zeta) {
  const double last = sequence.length();
  const double root = std::sqrt(1.0 - zeta * zeta);
  std::complex<double> sum{0.0, 0.0};
  std::complex<double> slope{0.0, 0.0};
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const double t = sequence.times[i];
    const std::complex<double> exponent_rate{zeta * (t - last), root * t};
    const std::complex<double> term = sequence.amplitudes[i] * std::exp(omega * exponent_rate);
    sum += term;
    slope += exponent_rate * term;
  }
  return 2.0 * std::real(std::conj(sum) * slope);
}

std::vector<SensitivityPoint> sensitivityCurve(const Shaper& sequence, double design_omega,
                                               double zeta, double ratio_low, double ratio_high,
                                               std::size_t points) {
  std::vector<SensitivityPoint> curve;
  curve.reserve(points);
  for (std::size_t k = 0; k < points; ++k) {
    const double ratio = points == 1
                             ? ratio_low
                             : ratio_low + (ratio_high - ratio_low) * static_cast<double>(k) /
                                               static_cast<double>(points - 1);
    curve.push_back({ratio, residualVibration(sequence, ratio * design_omega, zeta)});
  }
  return curve;
}

namespace {

// Walks from ratio 1 in steps of `step` (negative: downwards) until V exceeds the tolerance or
// `limit` is reached, then bisects the crossing to machine precision. The step is a small
// fraction of the spacing of V's features, so no excursion above the tolerance is stepped over.
double bandEdge(const Shaper& sequence, double design_omega, double zeta, double threshold,
                double step, double limit) {
  auto inside = [&](double ratio) {
    return residualVibration(sequence, ratio * design_omega, zeta) <= threshold;
  };
  double last_inside = 1.0;
  for (;;) {
    double next = last_inside + step;
    if ((step < 0.0 && next <= limit) || (step > 0.0 && next >= limit)) {
      if (inside(limit)) {
        return limit;
      }
      next = limit;
    }
    if (!inside(next)) {
      double good = last_inside;
      double bad = next;
      for (int iteration = 0; iteration < 200 && std::abs(bad - good) > 1e-15; ++iteration) {
        const double middle = 0.5 * (good + bad);
        (inside(middle) ? good : bad) = middle;
      }
      return good;
    }
    last_inside = next;
  }
}

}  // namespace

InsensitivityBand insensitivityBand(const Shaper& sequence, double design_omega, double zeta,
                                    double tolerance, double max_ratio) {
  const double threshold = tolerance * (1.0 + 1e-9);
  InsensitivityBand band;
  if (residualVibration(sequence, design_omega, zeta) > threshold) {
    return band;
  }
  // V oscillates in w with period about 2 pi / t_N; 1/2000 of the period in ratio is safe.
  const double period_ratio =
      sequence.length() > 0.0 ? 2.0 * std::numbers::pi / (design_omega * sequence.length()) : 1.0;
  // The floor bounds the walk (at most some 4e6 steps): only a sequence longer than ~500 periods
  // needs finer, as a damping ratio within 1e-5 of 1 makes the damped period near infinite.
  const double step = std::min(1e-3, std::max(period_ratio / 2000.0, 1e-6));
  band.low_ratio = bandEdge(sequence, design_omega, zeta, threshold, -step, 1e-6);
  band.high_ratio = bandEdge(sequence, design_omega, zeta, threshold, step, max_ratio);
  return band;
}

}  // namespace flexarm::shaping
