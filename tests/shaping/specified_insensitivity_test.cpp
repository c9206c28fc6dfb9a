#include <gtest/gtest.h>

#include <numbers>

#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm::shaping {
namespace {

double omegaOf(double frequency_hz) {
  return 2.0 * std::numbers::pi * frequency_hz;
}

// V at or below the tolerance everywhere in the band (checked far more finely than the design
// samples it).
void expectBandMet(const Shaper& sequence, double omega, double zeta, double low, double high,
                   double tolerance) {
  double worst = 0.0;
  for (const SensitivityPoint& point : sensitivityCurve(sequence, omega, zeta, low, high, 20001)) {
    worst = std::max(worst, point.residual_vibration);
  }
  EXPECT_LE(worst, tolerance * (1.0 + 1e-6)) << "band " << low << " .. " << high;
}

TEST(SpecifiedInsensitivity, MeetsItsBandAndToleranceWithPositiveImpulses) {
  const double frequency_hz = 2.0;
  const struct {
    double zeta, low, high, tolerance;
  } cases[] = {{0.0, 0.8, 1.2, 0.05},
               {0.05, 0.7, 1.25, 0.05},
               {0.0, 0.9, 1.1, 0.02},
               {0.02, 0.6, 1.4, 0.05}};
  for (const auto& c : cases) {
    const Shaper sequence =
        designSpecifiedInsensitivity(frequency_hz, c.zeta, c.low, c.high, c.tolerance);
    EXPECT_NEAR(sequence.amplitudeSum(), 1.0, 1e-12);
    EXPECT_TRUE(sequence.allPositive());
    EXPECT_EQ(sequence.times.front(), 0.0);
    expectBandMet(sequence, omegaOf(frequency_hz), c.zeta, c.low, c.high, c.tolerance);
  }
}

TEST(SpecifiedInsensitivity, IsNoLongerThanZvddForZvddsBand) {
  for (const double zeta : {0.0, 0.025}) {
    const double frequency_hz = 3.6139;
    const double omega = omegaOf(frequency_hz);
    const Shaper zvdd = designShaper("zvdd", frequency_hz, zeta);
    const InsensitivityBand band = insensitivityBand(zvdd, omega, zeta, 0.05);
    const Shaper si =
        designSpecifiedInsensitivity(frequency_hz, zeta, band.low_ratio, band.high_ratio, 0.05);
    expectBandMet(si, omega, zeta, band.low_ratio, band.high_ratio, 0.05);
    EXPECT_LE(si.length(), zvdd.length()) << "zeta " << zeta;
    // It is in fact shorter (about 0.81 of it): ZVDD spends length on flatness it is not asked for.
    EXPECT_LT(si.length(), 0.85 * zvdd.length()) << "zeta " << zeta;
  }
}

TEST(SpecifiedInsensitivity, IsNoLongerThanEiForEisBand) {
  const double frequency_hz = 1.0;
  const Shaper ei = designShaper("ei", frequency_hz, 0.0);
  const InsensitivityBand band = insensitivityBand(ei, omegaOf(frequency_hz), 0.0, 0.05);
  const Shaper si =
      designSpecifiedInsensitivity(frequency_hz, 0.0, band.low_ratio, band.high_ratio, 0.05);
  // Optimal up to the design's time grid, 1/120 of the length.
  EXPECT_LE(si.length(), ei.length() * (1.0 + 1.0 / 120.0));
}

TEST(SpecifiedInsensitivity, NarrowBandsGiveShortShapersAndWideBandsLongOnes) {
  const double narrow = designSpecifiedInsensitivity(1.0, 0.0, 0.97, 1.03, 0.05).length();
  const double medium = designSpecifiedInsensitivity(1.0, 0.0, 0.8, 1.2, 0.05).length();
  const double wide = designSpecifiedInsensitivity(1.0, 0.0, 0.6, 1.4, 0.05).length();
  EXPECT_LE(narrow, 0.5 * (1.0 + 1.0 / 120.0));  // within ZV's width: ZV's half period
  EXPECT_LT(narrow, medium);
  EXPECT_LT(medium, wide);
}

}  // namespace
}  // namespace flexarm::shaping
