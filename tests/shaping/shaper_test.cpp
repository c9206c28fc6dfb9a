#include "flexarm/shaping/shaper.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm::shaping {
namespace {

TEST(Shaper, LengthCentroidAndNormalisation) {
  const Shaper sequence{{1.0, 2.0, 1.0}, {0.0, 0.5, 1.0}};
  EXPECT_DOUBLE_EQ(sequence.length(), 1.0);
  EXPECT_DOUBLE_EQ(sequence.centroid(), 0.5);
  const Shaper unit = sequence.normalised();
  EXPECT_DOUBLE_EQ(unit.amplitudeSum(), 1.0);
  EXPECT_DOUBLE_EQ(unit.amplitudes[1], 0.5);
  EXPECT_DOUBLE_EQ(unit.centroid(), 0.5);
  EXPECT_DOUBLE_EQ(unit.timeScaled(2.0).length(), 2.0);
}

TEST(Shaper, ValidateRejectsMalformedSequences) {
  EXPECT_THROW(validate(Shaper{}), std::invalid_argument);
  EXPECT_THROW(validate(Shaper{{1.0}, {0.5}}), std::invalid_argument);
  EXPECT_THROW(validate(Shaper{{0.5, 0.5}, {0.0}}), std::invalid_argument);
  EXPECT_THROW(validate(Shaper{{0.5, 0.5}, {0.0, -1.0}}), std::invalid_argument);
  EXPECT_NO_THROW(validate(Shaper{{0.5, 0.5}, {0.0, 1.0}}));
}

TEST(Shaper, ConvolutionMultipliesAmplitudesAddsTimesAndMergesCoincidences) {
  const Shaper half{{0.5, 0.5}, {0.0, 1.0}};
  const Shaper product = convolve(half, half);
  ASSERT_EQ(product.size(), 3U);
  EXPECT_DOUBLE_EQ(product.amplitudes[0], 0.25);
  EXPECT_DOUBLE_EQ(product.amplitudes[1], 0.5);
  EXPECT_DOUBLE_EQ(product.amplitudes[2], 0.25);
  EXPECT_DOUBLE_EQ(product.times[2], 2.0);
  // Lengths and centroids add: the delays of cascaded shapers add.
  EXPECT_DOUBLE_EQ(product.length(), 2.0 * half.length());
  EXPECT_DOUBLE_EQ(product.centroid(), 2.0 * half.centroid());
}

TEST(Shaper, ConvolutionOfTwoModesShapersCancelsBothModes) {
  const double first_hz = 3.6139;
  const double second_hz = 11.2;
  const Shaper two_modes =
      convolve(designShaper("zvd", first_hz, 0.025), designShaper("zv", second_hz, 0.01));
  EXPECT_NEAR(two_modes.amplitudeSum(), 1.0, 1e-15);
  EXPECT_LT(residualVibration(two_modes, 2.0 * std::numbers::pi * first_hz, 0.025), 1e-12);
  EXPECT_LT(residualVibration(two_modes, 2.0 * std::numbers::pi * second_hz, 0.01), 1e-12);
  const double frequencies[] = {first_hz, second_hz};
  const double dampings[] = {0.025, 0.01};
  const Shaper designed = designMultiMode("zvd", frequencies, dampings);
  EXPECT_LT(residualVibration(designed, 2.0 * std::numbers::pi * first_hz, 0.025), 1e-12);
  EXPECT_LT(residualVibration(designed, 2.0 * std::numbers::pi * second_hz, 0.01), 1e-12);
}

}  // namespace
}  // namespace flexarm::shaping
