#pragma once
// Shaper designs: impulse sequences built from a mode's frequency and damping ratio.
//
// Every design is made in units where the mode's natural frequency is 1 rad/s and its times are
// then divided by w = 2 pi f: V of eq. 13 depends on w and the times only through w t_i, so a
// design depends on the damping ratio (and tolerance) alone. Definitions and sources are in
// docs/shaping.md.

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flexarm/shaping/shaper.hpp"

namespace flexarm::shaping {

/// ZV-D^k (Singer & Seering 1990): k = 0 is ZV, 1 ZVD, 2 ZVDD (paper eq. 15), 3 ZVDDD. k + 2
/// impulses half a damped period apart with binomial amplitudes C(k+1, i) M^i, M =
/// exp(-zeta pi / sqrt(1 - zeta^2)): V and its first k derivatives in w vanish at the mode.
[[nodiscard]] Shaper designZvdk(unsigned derivative_order, double frequency_hz,
                                double damping_ratio);

/// MZV (Singhose, Seering & Singer 1994, vector diagrams): three impulses 3/8 of a damped period
/// apart, amplitudes (1 - 1/sqrt 2, sqrt 2 - 1, 1 - 1/sqrt 2) weighted by exp(-zeta w t_i):
/// zero vibration at the mode, shorter than ZVD and more robust than ZV.
[[nodiscard]] Shaper designMzv(double frequency_hz, double damping_ratio);

/// m-hump extra-insensitive shaper (EI for m = 1, Singhose, Seering & Singer 1994 / Singhose,
/// Porter, Tuttle & Singer 1997 for m = 2, 3): m + 2 impulses whose residual vibration has m
/// humps of height `tolerance` (with zero slope) and m + 1 zeros between and around them, the
/// middle feature at the mode's frequency. Undamped: the published closed forms; damped: the same
/// conditions solved by Newton's method, continued in damping from the undamped design. Throws
/// InputError if the design does not exist or is not found (the EI family stops existing at
/// heavy damping: at a 5 % tolerance beyond zeta ~ 0.69 for EI,
/// 0.44 for two-hump and 0.27 for three-hump EI).
[[nodiscard]] Shaper designExtraInsensitive(unsigned humps, double frequency_hz,
                                            double damping_ratio, double tolerance);

/// Specified insensitivity (after Singhose, Derezinski & Singer 1996): the shortest sequence of
/// positive impulses whose residual vibration stays at or below `tolerance` for every frequency
/// ratio w / w_m in [band_low, band_high], the damping held at `damping_ratio`. Found by
/// bisection on the length; each length is a linear programme on a uniform grid of candidate
/// impulse times, so the length is optimal to a grid step (1/120 of the length).
[[nodiscard]] Shaper designSpecifiedInsensitivity(double frequency_hz, double damping_ratio,
                                                  double band_low, double band_high,
                                                  double tolerance);

/// The frequencies a design accepts: 2 pi f and the times 1 / (2 pi f) stay finite and normal.
inline constexpr double kMinFrequencyHz = 1e-300;
inline constexpr double kMaxFrequencyHz = 1e300;

/// Everything a design by name needs.
struct ShaperSpec {
  std::string type;            // one of knownShaperTypes()
  double frequency_hz = 0.0;   // > 0
  double damping_ratio = 0.0;  // in [0, 1)
  double tolerance = 0.05;     // EI family and si: vibration tolerance in (0, 1)
  double band_low = 0.8;       // si: the band of w / w_m to keep V <= tolerance in
  double band_high = 1.2;
};

/// Designs a shaper by name: zv, zvd, zvdd, zvddd, zvd<k> (k >= 1 derivative orders: zvd2 is
/// zvdd), mzv, ei, ei2, ei3, si. Throws flexarm::InputError with a one-line message on an unknown
/// type or a value out of range.
[[nodiscard]] Shaper designShaper(const ShaperSpec& spec);
[[nodiscard]] Shaper designShaper(std::string_view type, double frequency_hz, double damping_ratio,
                                  double tolerance = 0.05);

/// The type names designShaper accepts ("zvd<k>" stands for zvd1, zvd2, ...).
[[nodiscard]] std::vector<std::string> knownShaperTypes();
/// Whether designShaper accepts `type` (zvd<k> for 1 <= k <= 20 included).
[[nodiscard]] bool isKnownShaperType(std::string_view type);
/// A type name as designShaper spells it: type names are case-insensitive (`ZVD`, `Ei2`), and
/// every entry point (scenarios, `flexarm shaper --type`, Python) passes them through this.
[[nodiscard]] std::string canonicalShaperType(std::string_view type);

/// A shaper for several modes: the convolution of one design of `type` per (frequency, damping).
[[nodiscard]] Shaper designMultiMode(std::string_view type, std::span<const double> frequencies_hz,
                                     std::span<const double> damping_ratios,
                                     double tolerance = 0.05);

/// The design in normalised units (w = 1 rad/s) for a damping ratio: designShaper(spec) equals
/// normalisedDesign(spec).timeScaled(1 / (2 pi f)). Used by the time-varying shaper, which
/// redesigns for every frequency and so caches this.
[[nodiscard]] Shaper normalisedDesign(const ShaperSpec& spec);

}  // namespace flexarm::shaping
