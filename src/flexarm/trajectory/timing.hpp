#pragma once
// Timing laws: how far along a segment of length L the tip is at time t of a motion of duration
// T, rest to rest. Each law is a normalised profile σ(τ), τ = t/T, rising from σ(0) = 0 to
// σ(1) = 1 with σ'(0) = σ'(1) = 0; then s = L σ, ṡ = (L/T) σ', s̈ = (L/T²) σ''.
// docs/trajectory.md gives the formulas.

#include <memory>
#include <string>
#include <vector>

#include "flexarm/trajectory/spec.hpp"

namespace flexarm::trajectory {

class BSplineCurve;

/// Arc length along a segment and its time derivatives.
struct ArcLengthSample {
  double distance;      ///< s, m
  double speed;         ///< ṡ, m/s
  double acceleration;  ///< s̈, m/s²
};

/// The timing of one segment.
class SegmentTiming {
 public:
  /// Throws std::invalid_argument unless duration > 0 (s) and length > 0 (m) are finite and, for
  /// `trapezoidal`, 0 < acceleration_fraction ≤ 0.5 (the share of the duration spent
  /// accelerating, and again decelerating). The fraction is ignored by the other laws. `spline`
  /// needs `speed_profile` (SegmentSpec::speed_profile: finite, ≥ 0, not all 0, at most
  /// kMaxSpeedProfileValues); the other laws ignore it.
  SegmentTiming(TimingLaw law, double duration, double length,
                double acceleration_fraction = kDefaultTrapezoidalAccelerationFraction,
                const std::vector<double>& speed_profile = {});

  [[nodiscard]] TimingLaw law() const { return law_; }
  [[nodiscard]] double duration() const { return duration_; }  ///< s
  [[nodiscard]] double length() const { return length_; }      ///< m

  /// s, ṡ and s̈ at `local_time` (s from the start of the segment). Before 0 the tip rests at
  /// s = 0, after the duration at s = L. Does not allocate.
  [[nodiscard]] ArcLengthSample at(double local_time) const;
  /// The local time at which the tip has travelled `distance` (clamped to [0, L]); the inverse of
  /// at(t).distance, to about 1e-14 s.
  [[nodiscard]] double timeAtDistance(double distance) const;
  /// The local times in [0, duration] at which s̈ jumps: 0, the switching instants and the
  /// duration for bang-bang and trapezoidal; none for quintic and spline, whose s̈ is continuous
  /// and zero at both ends.
  [[nodiscard]] std::vector<double> accelerationDiscontinuities() const;
  /// The largest ṡ, m/s (at mid-duration for every law but spline).
  [[nodiscard]] double peakSpeed() const;
  /// The largest |s̈|, m/s².
  [[nodiscard]] double peakAcceleration() const;

 private:
  TimingLaw law_;
  double duration_;
  double length_;
  double acceleration_fraction_;  // of the duration; 0.5 for bang-bang
  // spline: σ(τ) itself, the integral of the speed's cubic B-spline (a quartic B-spline on the
  // same breakpoints) divided by its total, so that σ(1) = 1. Shared: it never changes.
  std::shared_ptr<const BSplineCurve> profile_;
};

/// A segment's timing from its scenario description, `key` naming it in messages. Throws
/// flexarm::InputError ("KEY.duration: ...", "KEY.speed_profile: ...") for a value out of range.
[[nodiscard]] SegmentTiming segmentTiming(const SegmentSpec& spec, double length,
                                          const std::string& key);

}  // namespace flexarm::trajectory
