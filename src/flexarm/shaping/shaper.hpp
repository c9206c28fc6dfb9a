#pragma once
// A shaper: an impulse sequence, the whole description of a command shaper. Shaping a command
// r(t) means convolving it with the sequence, r_shaped(t) = sum_i A_i r(t - t_i) (paper section
// 2.2.1).

#include <cstddef>
#include <vector>

#include "flexarm/common/names.hpp"

namespace flexarm {

/// How the shaped rest-to-rest parts (segments) of a command follow each other: `overlapped`,
/// each part shaped on its own and the parts overlapping in time (the delay added once), or
/// `sequential`, each part starting when the shaped previous one has ended (the paper's).
enum class ShaperScheme { kOverlapped, kSequential };
inline constexpr NameTable<ShaperScheme, 2> kShaperSchemeNames{
    {{ShaperScheme::kOverlapped, "overlapped"}, {ShaperScheme::kSequential, "sequential"}}};

/// What a shaper convolves: the hub-angle command (`joint`), or each segment's timing law s(t)
/// along the tip path (`path`), which keeps the command on the path.
enum class ShaperSpace { kJoint, kPath };
inline constexpr NameTable<ShaperSpace, 2> kShaperSpaceNames{
    {{ShaperSpace::kJoint, "joint"}, {ShaperSpace::kPath, "path"}}};

}  // namespace flexarm

namespace flexarm::shaping {

/// Impulses with amplitudes A_i applied at times t_i (seconds, ascending, the first at 0).
/// A shaper for a rest-to-rest command has amplitudes summing to 1, so that the shaped command
/// reaches the same final value as the command it shapes.
struct Shaper {
  std::vector<double> amplitudes;
  std::vector<double> times;

  [[nodiscard]] std::size_t size() const { return amplitudes.size(); }
  /// Time of the last impulse t_N: how much longer the shaped command lasts than the command.
  [[nodiscard]] double length() const;
  /// Amplitude-weighted mean time sum_i A_i t_i / sum_i A_i: the delay the shaper adds to a slow
  /// command (its group delay at zero frequency).
  [[nodiscard]] double centroid() const;
  [[nodiscard]] double amplitudeSum() const;
  [[nodiscard]] bool allPositive() const;
  /// The same sequence scaled so that the amplitudes sum to 1 (throws std::invalid_argument if
  /// they sum to zero).
  [[nodiscard]] Shaper normalised() const;
  /// The same sequence with every time multiplied by `factor` (a shaper designed for frequency
  /// w, time-scaled by w / w', is the same design for frequency w').
  [[nodiscard]] Shaper timeScaled(double factor) const;
};

/// Throws std::invalid_argument unless amplitudes and times have the same non-zero size, the
/// times are finite, ascending and start at 0, and the amplitudes are finite.
void validate(const Shaper& sequence);

/// The convolution of two sequences: every pair (A_i, t_i), (B_j, s_j) gives an impulse A_i B_j
/// at t_i + s_j; coincident times are merged. Convolving shapers designed for two modes gives a
/// shaper that suppresses both (each factor's zeros of the residual vibration are kept).
[[nodiscard]] Shaper convolve(const Shaper& first, const Shaper& second);

}  // namespace flexarm::shaping
