#include "flexarm/trajectory/timing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexarm::trajectory {

namespace {

// σ, σ' and σ'' of a normalised profile at τ ∈ [0, 1].
struct NormalisedSample {
  double value;
  double slope;
  double curvature;
};

// Trapezoidal velocity with acceleration phases of fraction f of the duration: σ'' = ±a on
// [0, f] and [1 − f, 1], with a = 1 / (f (1 − f)) so that the cruise speed 1 / (1 − f) covers
// σ = 1. f = 1/2 is the bang-bang profile (σ'' = ±4).
NormalisedSample trapezoid(double tau, double f) {
  const double acceleration = 1.0 / (f * (1.0 - f));
  if (tau < f) {
    return {0.5 * acceleration * tau * tau, acceleration * tau, acceleration};
  }
  // At a switching instant the next phase applies (right-continuous s̈), like segment boundaries.
  if (tau < 1.0 - f) {
    const double cruise_speed = 1.0 / (1.0 - f);
    return {cruise_speed * (tau - 0.5 * f), cruise_speed, 0.0};
  }
  const double remaining = 1.0 - tau;
  return {1.0 - 0.5 * acceleration * remaining * remaining, acceleration * remaining,
          -acceleration};
}

// Minimum jerk: σ = 10τ³ − 15τ⁴ + 6τ⁵.
NormalisedSample quintic(double tau) {
  const double tau2 = tau * tau;
  return {tau2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau)), 30.0 * tau2 * (1.0 + tau * (-2.0 + tau)),
          60.0 * tau * (1.0 + tau * (-3.0 + 2.0 * tau))};
}

}  // namespace

SegmentTiming::SegmentTiming(TimingLaw law, double duration, double length,
                             double acceleration_fraction)
    : law_(law), duration_(duration), length_(length) {
  if (!(std::isfinite(duration) && duration > 0.0)) {
    throw std::invalid_argument("the duration must be positive");
  }
  if (!(std::isfinite(length) && length > 0.0)) {
    throw std::invalid_argument("the segment's length must be positive");
  }
  switch (law) {
    case TimingLaw::kBangBang:
      acceleration_fraction_ = 0.5;
      break;
    case TimingLaw::kTrapezoidal:
      if (!(acceleration_fraction > 0.0 && acceleration_fraction <= 0.5)) {
        throw std::invalid_argument(
            "the trapezoidal acceleration fraction must be in (0, 0.5] of the duration");
      }
      acceleration_fraction_ = acceleration_fraction;
      break;
    case TimingLaw::kQuintic:
      acceleration_fraction_ = 0.0;
      break;
  }
}

ArcLengthSample SegmentTiming::at(double local_time) const {
  if (!(local_time > 0.0)) {
    return {0.0, 0.0, 0.0};
  }
  if (local_time >= duration_) {
    return {length_, 0.0, 0.0};
  }
  const double tau = local_time / duration_;
  const NormalisedSample normalised =
      law_ == TimingLaw::kQuintic ? quintic(tau) : trapezoid(tau, acceleration_fraction_);
  return {length_ * normalised.value, length_ * normalised.slope / duration_,
          length_ * normalised.curvature / (duration_ * duration_)};
}

double SegmentTiming::timeAtDistance(double distance) const {
  if (!(distance > 0.0)) {
    return 0.0;
  }
  if (distance >= length_) {
    return duration_;
  }
  // σ is strictly increasing on (0, 1): Newton's method inside a shrinking bracket, falling back
  // to bisection where σ' is small (near the ends).
  double lower = 0.0;
  double upper = duration_;
  double time = duration_ * distance / length_;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const ArcLengthSample sample = at(time);
    const double excess = sample.distance - distance;
    if (excess == 0.0) {
      break;
    }
    (excess > 0.0 ? upper : lower) = time;
    if (upper - lower <= 1e-15 * duration_) {
      break;
    }
    const double newton = sample.speed > 0.0 ? time - excess / sample.speed : -1.0;
    time = (newton > lower && newton < upper) ? newton : 0.5 * (lower + upper);
  }
  return time;
}

std::vector<double> SegmentTiming::accelerationDiscontinuities() const {
  switch (law_) {
    case TimingLaw::kBangBang:
      return {0.0, 0.5 * duration_, duration_};
    case TimingLaw::kTrapezoidal:
      if (acceleration_fraction_ == 0.5) {
        return {0.0, 0.5 * duration_, duration_};
      }
      return {0.0, acceleration_fraction_ * duration_, (1.0 - acceleration_fraction_) * duration_,
              duration_};
    case TimingLaw::kQuintic:
      break;
  }
  return {};
}

double SegmentTiming::peakSpeed() const {
  return at(0.5 * duration_).speed;
}

double SegmentTiming::peakAcceleration() const {
  if (law_ == TimingLaw::kQuintic) {
    // σ'' = 60τ(1 − 3τ + 2τ²) peaks at τ = (3 − √3)/6 with the value 10/√3.
    return length_ * 10.0 / std::sqrt(3.0) / (duration_ * duration_);
  }
  return length_ / (acceleration_fraction_ * (1.0 - acceleration_fraction_)) /
         (duration_ * duration_);
}

}  // namespace flexarm::trajectory
