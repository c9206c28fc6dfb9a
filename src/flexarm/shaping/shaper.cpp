#include "flexarm/shaping/shaper.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace flexarm::shaping {

double Shaper::length() const {
  return times.empty() ? 0.0 : times.back();
}

double Shaper::amplitudeSum() const {
  return std::accumulate(amplitudes.begin(), amplitudes.end(), 0.0);
}

double Shaper::centroid() const {
  const double sum = amplitudeSum();
  if (sum == 0.0) {
    return 0.0;
  }
  double weighted = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    weighted += amplitudes[i] * times[i];
  }
  return weighted / sum;
}

bool Shaper::allPositive() const {
  return std::all_of(amplitudes.begin(), amplitudes.end(), [](double a) { return a > 0.0; });
}

Shaper Shaper::normalised() const {
  const double sum = amplitudeSum();
  if (sum == 0.0 || !std::isfinite(sum)) {
    throw std::invalid_argument("impulse sequence: amplitudes sum to zero, cannot normalise");
  }
  Shaper result = *this;
  for (double& amplitude : result.amplitudes) {
    amplitude /= sum;
  }
  return result;
}

Shaper Shaper::timeScaled(double factor) const {
  Shaper result = *this;
  for (double& time : result.times) {
    time *= factor;
  }
  return result;
}

void validate(const Shaper& sequence) {
  if (sequence.amplitudes.empty() || sequence.amplitudes.size() != sequence.times.size()) {
    throw std::invalid_argument(
        "impulse sequence: expected as many times as amplitudes, at least one");
  }
  if (sequence.times.front() != 0.0) {
    throw std::invalid_argument("impulse sequence: the first impulse must be at time 0");
  }
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (!std::isfinite(sequence.amplitudes[i]) || !std::isfinite(sequence.times[i])) {
      throw std::invalid_argument("impulse sequence: amplitudes and times must be finite");
    }
    if (i > 0 && sequence.times[i] < sequence.times[i - 1]) {
      throw std::invalid_argument("impulse sequence: times must be ascending");
    }
  }
}

Shaper convolve(const Shaper& first, const Shaper& second) {
  std::vector<std::pair<double, double>> impulses;  // (time, amplitude)
  impulses.reserve(first.size() * second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (std::size_t j = 0; j < second.size(); ++j) {
      impulses.emplace_back(first.times[i] + second.times[j],
                            first.amplitudes[i] * second.amplitudes[j]);
    }
  }
  std::sort(impulses.begin(), impulses.end());
  // Times that agree to rounding (e.g. two shapers for the same mode) are one impulse.
  const double merge_gap = 1e-12 * std::max(1e-300, first.length() + second.length());
  Shaper result;
  for (const auto& [time, amplitude] : impulses) {
    if (!result.times.empty() && time - result.times.back() <= merge_gap) {
      result.amplitudes.back() += amplitude;
    } else {
      result.times.push_back(time);
      result.amplitudes.push_back(amplitude);
    }
  }
  return result;
}

}  // namespace flexarm::shaping
