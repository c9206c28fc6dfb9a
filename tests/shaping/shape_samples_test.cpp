#include "flexarm/shaping/shape_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "flexarm/shaping/designs.hpp"

namespace flexarm::shaping {
namespace {

TEST(ShapeSamples, LinearInterpolationKeepsOffGridTimingExact) {
  // For a signal that is piecewise linear on the grid, interpolation is exact, so sample shaping
  // must agree with the convolution sum_i A_i r(t - t_i) of the continuous signal although the
  // impulse times are off the grid.
  const double dt = 0.01;
  const auto ramp_at = [](double t) { return std::min(1.0, std::max(0.0, (t - 0.2) / 0.5)); };
  std::vector<double> ramp;
  for (int k = 0; k <= 100; ++k) {
    ramp.push_back(ramp_at(k * dt));
  }
  const Shaper sequence = designShaper("zvdd", 3.6139, 0.025);
  const std::vector<double> shaped = shapeSamples(ramp, dt, sequence);
  ASSERT_EQ(shaped.size(),
            ramp.size() + static_cast<std::size_t>(std::ceil(sequence.length() / dt)));
  for (std::size_t k = 0; k < shaped.size(); ++k) {
    double convolution = 0.0;
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      convolution += sequence.amplitudes[i] * ramp_at(k * dt - sequence.times[i]);
    }
    EXPECT_NEAR(shaped[k], convolution, 1e-12) << k;
  }
  EXPECT_NEAR(shaped.back(), 1.0, 1e-15);
  EXPECT_EQ(shapeSamples(ramp, dt, sequence, false).size(), ramp.size());
}

TEST(ShapeSamples, ARestToRestSignalEndsExactlyAtItsFinalValue) {
  // The sum is anchored on the first delayed copy, so once every copy is past the signal's end
  // the shaped samples equal its final value to the last bit.
  std::vector<double> step(50, 0.0);
  for (std::size_t k = 10; k < step.size(); ++k) {
    step[k] = 0.7;
  }
  for (const char* type : {"zv", "zvd", "zvdd", "ei"}) {
    const std::vector<double> shaped = shapeSamples(step, 0.01, designShaper(type, 2.0, 0.05));
    EXPECT_EQ(shaped.back(), 0.7) << type;
  }
}

}  // namespace
}  // namespace flexarm::shaping
