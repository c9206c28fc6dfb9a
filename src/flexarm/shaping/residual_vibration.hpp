#pragma once
// Residual vibration of an impulse sequence (paper eq. 13, after Singer & Seering 1990) and the
// robustness figures built on it: the sensitivity curve and the insensitivity width.

#include <cstddef>
#include <vector>

#include "flexarm/shaping/shaper.hpp"

namespace flexarm::shaping {

/// V(w, zeta) of paper eq. 13: the amplitude of the vibration a second-order mode of natural
/// frequency `omega` (rad/s) and damping ratio `zeta` is left with after the sequence, relative to
/// the vibration a single unit impulse applied at t_N would leave,
///   V = exp(-zeta w t_N) sqrt(Vc^2 + Vs^2),
///   Vc = sum_i A_i exp(zeta w t_i) cos(w_d t_i), Vs = sum_i A_i exp(zeta w t_i) sin(w_d t_i),
/// with w_d = w sqrt(1 - zeta^2). Evaluated as |sum_i A_i exp(zeta w (t_i - t_N)) e^{j w_d t_i}|,
/// which is the same number without overflow for long sequences or heavy damping.
[[nodiscard]] double residualVibration(const Shaper& sequence, double omega, double zeta);

/// d(V^2)/dw at fixed zeta, analytically; V^2 is smooth where V itself is not (at its zeros).
[[nodiscard]] double residualVibrationSquaredSlope(const Shaper& sequence, double omega,
                                                   double zeta);

struct SensitivityPoint {
  double frequency_ratio;     // w / w_m
  double residual_vibration;  // V(ratio w_m, zeta)
};

/// The sensitivity curve: V at `points` frequency ratios evenly spaced over [ratio_low,
/// ratio_high] (inclusive), relative to the design frequency `design_omega` (rad/s), with the
/// damping held at `zeta`.
[[nodiscard]] std::vector<SensitivityPoint> sensitivityCurve(const Shaper& sequence,
                                                             double design_omega, double zeta,
                                                             double ratio_low, double ratio_high,
                                                             std::size_t points);

struct InsensitivityBand {
  double low_ratio = 1.0;   // lower edge of the band, as w / w_m
  double high_ratio = 1.0;  // upper edge
  [[nodiscard]] double width() const { return high_ratio - low_ratio; }
};

/// The band of frequency ratio around the design frequency where V <= tolerance: the contiguous
/// interval containing ratio 1 (empty, width 0, if V(w_m) exceeds the tolerance). Its width is the
/// "insensitivity" of the shaper at that tolerance (Singhose et al. 1994). A hump that touches the
/// tolerance (as EI's do by design) counts as inside: the test is V <= tolerance (1 + 1e-9).
/// The search stops at ratio 1e-6 below and `max_ratio` above (damped sequences can stay below a
/// tolerance for every higher frequency, since eq. 13 decays with exp(-zeta w t_N)).
[[nodiscard]] InsensitivityBand insensitivityBand(const Shaper& sequence, double design_omega,
                                                  double zeta, double tolerance,
                                                  double max_ratio = 4.0);

}  // namespace flexarm::shaping
