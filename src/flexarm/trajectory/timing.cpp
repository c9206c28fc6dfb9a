#include "flexarm/trajectory/timing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/message.hpp"
#include "flexarm/trajectory/path.hpp"

namespace flexarm::trajectory {

using detail::formatNumber;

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

// σ of a spline law: the speed σ' = Σ c_i N_{i,3}(τ) on the clamped uniform knots t, with
// c = (0, 0, v_1 … v_m, 0, 0), integrates to the quartic B-spline Σ d_j N_{j,4}(τ) on the same
// breakpoints, d_0 = 0 and d_j = d_{j−1} + c_{j−1} (t_{j+3} − t_{j−1}) / 4 (de Boor, "A Practical
// Guide to Splines", ch. X); d is divided by its last value so that σ(1) = 1. The curve's x
// coordinate carries σ (BSplineCurve is planar; y stays 0).
// Throws std::invalid_argument unless the values are a speed profile a spline law takes.
void checkSpeedProfile(const std::vector<double>& speed_profile) {
  if (speed_profile.empty() ||
      speed_profile.size() > static_cast<std::size_t>(kMaxSpeedProfileValues)) {
    throw std::invalid_argument("the speed profile needs between 1 and " +
                                std::to_string(kMaxSpeedProfileValues) + " values");
  }
  double largest = 0.0;
  for (const double value : speed_profile) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      throw std::invalid_argument("the speed profile's values must be finite and not negative");
    }
    largest = std::max(largest, value);
  }
  if (!(largest > 0.0)) {
    throw std::invalid_argument("the speed profile's values must not all be 0");
  }
}

std::shared_ptr<const BSplineCurve> splineProfile(const std::vector<double>& speed_profile) {
  checkSpeedProfile(speed_profile);
  std::vector<double> coefficients{0.0, 0.0};
  coefficients.insert(coefficients.end(), speed_profile.begin(), speed_profile.end());
  coefficients.insert(coefficients.end(), {0.0, 0.0});
  const int count = static_cast<int>(coefficients.size());
  const int spans = count - 3;
  const auto knot = [spans](int index) {  // the cubic's clamped uniform knots t_0 … t_{count+3}
    return std::clamp(static_cast<double>(index - 3) / spans, 0.0, 1.0);
  };
  std::vector<Eigen::Vector2d> integral(static_cast<std::size_t>(count) + 1,
                                        Eigen::Vector2d::Zero());
  for (int j = 1; j <= count; ++j) {
    integral[static_cast<std::size_t>(j)].x() =
        integral[static_cast<std::size_t>(j) - 1].x() +
        coefficients[static_cast<std::size_t>(j) - 1] * (knot(j + 3) - knot(j - 1)) / 4.0;
  }
  const double total = integral.back().x();
  for (Eigen::Vector2d& point : integral) {
    point.x() /= total;
  }
  return std::make_shared<const BSplineCurve>(4, std::move(integral));
}

// The largest |σ'| and |σ''| of a spline law: its speed is a cubic per span, so a fine sampling of
// each span finds both to far better than any use of them needs (they describe, not constrain).
std::pair<double, double> splinePeaks(const BSplineCurve& profile) {
  constexpr int kSamplesPerSpan = 64;
  const int samples = kSamplesPerSpan * (static_cast<int>(profile.breakpoints().size()) - 1);
  double speed = 0.0;
  double acceleration = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const CurvePoint point = profile.evaluate(static_cast<double>(k) / samples);
    speed = std::max(speed, std::abs(point.first.x()));
    acceleration = std::max(acceleration, std::abs(point.second.x()));
  }
  return {speed, acceleration};
}

}  // namespace

SegmentTiming::SegmentTiming(TimingLaw law, double duration, double length,
                             double acceleration_fraction, const std::vector<double>& speed_profile)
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
    case TimingLaw::kSpline:
      acceleration_fraction_ = 0.0;
      profile_ = splineProfile(speed_profile);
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
  NormalisedSample normalised{};
  if (law_ == TimingLaw::kSpline) {
    const CurvePoint point = profile_->evaluate(tau);
    normalised = {point.position.x(), point.first.x(), point.second.x()};
  } else {
    normalised =
        law_ == TimingLaw::kQuintic ? quintic(tau) : trapezoid(tau, acceleration_fraction_);
  }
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
    case TimingLaw::kSpline:
      break;
  }
  return {};
}

double SegmentTiming::peakSpeed() const {
  if (law_ == TimingLaw::kSpline) {
    return length_ * splinePeaks(*profile_).first / duration_;
  }
  return at(0.5 * duration_).speed;
}

double SegmentTiming::peakAcceleration() const {
  if (law_ == TimingLaw::kSpline) {
    return length_ * splinePeaks(*profile_).second / (duration_ * duration_);
  }
  if (law_ == TimingLaw::kQuintic) {
    // σ'' = 60τ(1 − 3τ + 2τ²) peaks at τ = (3 − √3)/6 with the value 10/√3.
    return length_ * 10.0 / std::sqrt(3.0) / (duration_ * duration_);
  }
  return length_ / (acceleration_fraction_ * (1.0 - acceleration_fraction_)) /
         (duration_ * duration_);
}

SegmentTiming segmentTiming(const SegmentSpec& spec, double length, const std::string& key) {
  if (!(std::isfinite(spec.duration) && spec.duration > 0.0)) {
    throw InputError(key + ".duration: expected a positive duration in s, got " +
                     formatNumber(spec.duration));
  }
  if (spec.timing == TimingLaw::kTrapezoidal &&
      !(spec.acceleration_fraction > 0.0 && spec.acceleration_fraction <= 0.5)) {
    throw InputError(key +
                     ".acceleration_fraction: expected a fraction of the duration in (0, "
                     "0.5], got " +
                     formatNumber(spec.acceleration_fraction));
  }
  if (spec.timing == TimingLaw::kSpline) {
    try {
      checkSpeedProfile(spec.speed_profile);
    } catch (const std::invalid_argument& error) {
      throw InputError(key + ".speed_profile: expected the timing law's relative speeds (" +
                       error.what() + ")");
    }
  } else if (!spec.speed_profile.empty()) {
    throw InputError(key + ".speed_profile: only a spline timing law takes one (timing: spline)");
  }
  try {
    return {spec.timing, spec.duration, length, spec.acceleration_fraction, spec.speed_profile};
  } catch (const std::invalid_argument& error) {
    throw InputError(key + ": " + error.what());
  }
}

}  // namespace flexarm::trajectory
