#include "flexarm/shaping/shape_samples.hpp"

#include <algorithm>
#include <cmath>

#include "flexarm/common/error.hpp"

namespace flexarm::shaping {
namespace {

// The signal x(t) through the samples, held at either end.
double interpolate(std::span<const double> samples, double dt, double t) {
  if (t <= 0.0) {
    return samples.front();
  }
  const double position = t / dt;
  const auto index = static_cast<std::size_t>(position);
  if (index + 1 >= samples.size()) {
    return samples.back();
  }
  const double fraction = position - static_cast<double>(index);
  return samples[index] + fraction * (samples[index + 1] - samples[index]);
}

void checkSamples(std::span<const double> samples, double dt) {
  if (samples.empty()) {
    throw InputError("shaping samples: expected at least one sample");
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError("shaping samples: expected a time step > 0");
  }
}

// sum_i A_i v_i written relative to the first value, total v_0 + sum_{i>0} A_i (v_i - v_0) with
// total = sum_i A_i: the same number, but when every v_i is the same value v (a rest-to-rest
// command after its end) the result is exactly total v, and exactly v for a normalised shaper,
// whose total is taken as 1 (it is 1 to rounding, and rounding would otherwise leave the shaped
// command a few ulp off its final value).
template <class Value>
double anchoredSum(const std::vector<double>& weights, double total, const Value& value) {
  const double first = value(0);
  double sum = total * first;
  for (std::size_t i = 1; i < weights.size(); ++i) {
    sum += weights[i] * (value(i) - first);
  }
  return sum;
}

double normalisedTotal(const Shaper& sequence) {
  const double total = sequence.amplitudeSum();
  return std::abs(total - 1.0) <= 1e-12 ? 1.0 : total;
}

std::size_t extendedSize(std::size_t samples, double dt, double length, bool extend) {
  return samples + (extend ? static_cast<std::size_t>(std::ceil(length / dt - 1e-9)) : 0);
}

}  // namespace

std::vector<double> shapeSamples(std::span<const double> samples, double dt, const Shaper& sequence,
                                 bool extend) {
  checkSamples(samples, dt);
  validate(sequence);
  std::vector<double> shaped(extendedSize(samples.size(), dt, sequence.length(), extend), 0.0);
  const double total = normalisedTotal(sequence);
  for (std::size_t k = 0; k < shaped.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    shaped[k] = anchoredSum(sequence.amplitudes, total, [&](std::size_t i) {
      return interpolate(samples, dt, t - sequence.times[i]);
    });
  }
  return shaped;
}

}  // namespace flexarm::shaping
