#include "flexarm/shaping/designs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "flexarm/common/error.hpp"
#include "flexarm/shaping/residual_vibration.hpp"

namespace flexarm::shaping {
namespace {

constexpr double kPi = std::numbers::pi;
double omegaOf(double frequency_hz) {
  return 2.0 * kPi * frequency_hz;
}

TEST(Shapers, AmplitudesSumToOneAndArePositiveForEveryPositiveType) {
  for (const std::string type : {"zv", "zvd", "zvdd", "zvddd", "zvd4", "mzv", "ei", "ei2", "ei3"}) {
    for (const double zeta : {0.0, 0.025, 0.1}) {
      SCOPED_TRACE(type + " zeta " + std::to_string(zeta));
      const Shaper sequence = designShaper(type, 2.5, zeta);
      EXPECT_NEAR(sequence.amplitudeSum(), 1.0, 1e-12);
      EXPECT_TRUE(sequence.allPositive());
      EXPECT_EQ(sequence.times.front(), 0.0);
      for (std::size_t i = 1; i < sequence.size(); ++i) {
        EXPECT_GT(sequence.times[i], sequence.times[i - 1]);
      }
    }
  }
}

TEST(Shapers, ZvdkFamilyLeavesNoVibrationAtTheDesignPoint) {
  for (unsigned order = 0; order <= 5; ++order) {
    for (const double zeta : {0.0, 0.025, 0.2, 0.7}) {
      const Shaper sequence = designZvdk(order, 3.6139, zeta);
      EXPECT_EQ(sequence.size(), order + 2);
      EXPECT_LT(residualVibration(sequence, omegaOf(3.6139), zeta), 1e-12)
          << "order " << order << " zeta " << zeta;
    }
  }
  EXPECT_LT(residualVibration(designMzv(3.6139, 0.05), omegaOf(3.6139), 0.05), 1e-12);
}

// Near a zero of multiplicity p, V(w_m + h) ~ c h^p: one-sided differences show which
// derivatives vanish (V is |.|, so a central difference cannot, it is even about a zero).
struct OneSidedDifferences {
  double first;   // (V(w + h) - V(w)) / h, scaled by w
  double second;  // (V(w + 2h) - 2 V(w + h) + V(w)) / h^2, scaled by w^2
};
OneSidedDifferences differencesAtDesign(const Shaper& sequence, double omega, double zeta,
                                        double relative_step) {
  const double h = relative_step * omega;
  const double v0 = residualVibration(sequence, omega, zeta);
  const double v1 = residualVibration(sequence, omega + h, zeta);
  const double v2 = residualVibration(sequence, omega + 2.0 * h, zeta);
  return {(v1 - v0) / h * omega, (v2 - 2.0 * v1 + v0) / (h * h) * omega * omega};
}

TEST(Shapers, ZvdHasZeroSlopeAndZvddZeroCurvatureAtTheMode) {
  const double omega = omegaOf(3.6139);
  const double zeta = 0.025;
  for (const double step : {1e-3, -1e-3}) {
    const auto zv = differencesAtDesign(designShaper("zv", 3.6139, zeta), omega, zeta, step);
    const auto zvd = differencesAtDesign(designShaper("zvd", 3.6139, zeta), omega, zeta, step);
    const auto zvdd = differencesAtDesign(designShaper("zvdd", 3.6139, zeta), omega, zeta, step);
    // ZV's slope is of order one: the check below discriminates.
    EXPECT_GT(std::abs(zv.first), 0.5);
    // ZVD: slope O(h) -> 0; curvature of order one.
    EXPECT_LT(std::abs(zvd.first), 1e-2);
    EXPECT_GT(std::abs(zvd.second), 1.0);
    // ZVDD: slope O(h^2) and curvature O(h) -> 0.
    EXPECT_LT(std::abs(zvdd.first), 1e-4);
    EXPECT_LT(std::abs(zvdd.second), 1e-1);
  }
  // The differences shrink at the rate the order predicts (h^1 for ZVD's slope, h^1 for ZVDD's
  // curvature) when the step is divided by 10.
  const auto zvd_coarse = differencesAtDesign(designShaper("zvd", 3.6139, zeta), omega, zeta, 1e-3);
  const auto zvd_fine = differencesAtDesign(designShaper("zvd", 3.6139, zeta), omega, zeta, 1e-4);
  EXPECT_NEAR(zvd_coarse.first / zvd_fine.first, 10.0, 0.5);
  const auto zvdd_coarse =
      differencesAtDesign(designShaper("zvdd", 3.6139, zeta), omega, zeta, 1e-3);
  const auto zvdd_fine = differencesAtDesign(designShaper("zvdd", 3.6139, zeta), omega, zeta, 1e-4);
  EXPECT_NEAR(zvdd_coarse.second / zvdd_fine.second, 10.0, 0.5);
}

TEST(Shapers, ZvddEqualsTheClosedFormOfPaperEquation15) {
  const double frequency_hz = 3.6139;
  const double zeta = 0.025;
  const Shaper sequence = designShaper("zvdd", frequency_hz, zeta);
  const double damped = omegaOf(frequency_hz) * std::sqrt(1.0 - zeta * zeta);
  const double m = std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
  const double denominator = 1.0 + 3.0 * m + 3.0 * m * m + m * m * m;
  const double amplitudes[] = {1.0 / denominator, 3.0 * m / denominator, 3.0 * m * m / denominator,
                               m * m * m / denominator};
  const double times[] = {0.0, kPi / damped, 2.0 * kPi / damped, 3.0 * kPi / damped};
  ASSERT_EQ(sequence.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(sequence.amplitudes[i], amplitudes[i], 1e-15);
    EXPECT_NEAR(sequence.times[i], times[i], 1e-15);
  }
  // And the numbers themselves, to the digits a reader of the paper can check.
  EXPECT_NEAR(sequence.amplitudes[0], 0.14031, 1e-5);
  EXPECT_NEAR(sequence.times[3], 0.41519, 1e-5);
}

// Published 5 % insensitivities of the undamped designs (Singer & Seering 1990; Singhose,
// Seering & Singer 1994; Singhose et al. 1997), within 1 %.
TEST(Shapers, FivePercentInsensitivityWidthsOfTheUndampedDesigns) {
  const struct {
    const char* type;
    double width;
  } published[] = {{"zv", 0.0637}, {"zvd", 0.287}, {"zvdd", 0.480},
                   {"ei", 0.399},  {"ei2", 0.726}, {"ei3", 0.965}};
  const double frequency_hz = 1.7;
  for (const auto& [type, width] : published) {
    const Shaper sequence = designShaper(type, frequency_hz, 0.0);
    const InsensitivityBand band = insensitivityBand(sequence, omegaOf(frequency_hz), 0.0, 0.05);
    EXPECT_NEAR(band.width(), width, 0.01 * width) << type;
    // Undamped designs are symmetric about the mode.
    EXPECT_NEAR(band.low_ratio + band.high_ratio, 2.0, 1e-9) << type;
  }
}

TEST(Shapers, ZvdkWidthsMatchTheirClosedForm) {
  // Undamped ZV-D^k: V = |cos(pi r / 2)|^(k+1), so the width at V_tol is
  // (4 / pi) asin(V_tol^(1 / (k + 1))).
  for (unsigned order = 0; order <= 4; ++order) {
    const double expected = 4.0 / kPi * std::asin(std::pow(0.05, 1.0 / (order + 1.0)));
    const InsensitivityBand band =
        insensitivityBand(designZvdk(order, 1.0, 0.0), omegaOf(1.0), 0.0, 0.05);
    EXPECT_NEAR(band.width(), expected, 1e-9) << order;
  }
}

TEST(Shapers, UndampedEiHasItsPublishedClosedForm) {
  const Shaper ei = designShaper("ei", 1.0, 0.0, 0.05);
  ASSERT_EQ(ei.size(), 3U);
  EXPECT_NEAR(ei.amplitudes[0], 1.05 / 4.0, 1e-12);
  EXPECT_NEAR(ei.amplitudes[1], 0.95 / 2.0, 1e-12);
  EXPECT_NEAR(ei.times[1], 0.5, 1e-12);
  EXPECT_NEAR(ei.times[2], 1.0, 1e-12);
}

// The damped EI family is designed for the damping: at that damping its curve has its humps at
// exactly the tolerance with zero slope, the middle one (EI, EI3) at the mode.
TEST(Shapers, DampedExtraInsensitiveDesignsMeetTheirConditions) {
  const double frequency_hz = 3.6139;
  const double omega = omegaOf(frequency_hz);
  for (const double zeta : {0.025, 0.1}) {
    for (const double tolerance : {0.05, 0.02}) {
      const Shaper ei = designShaper("ei", frequency_hz, zeta, tolerance);
      EXPECT_NEAR(residualVibration(ei, omega, zeta), tolerance, 1e-12);
      EXPECT_NEAR(residualVibrationSquaredSlope(ei, omega, zeta) * omega, 0.0, 1e-10);
      const Shaper ei3 = designShaper("ei3", frequency_hz, zeta, tolerance);
      EXPECT_NEAR(residualVibration(ei3, omega, zeta), tolerance, 1e-12);
      const Shaper ei2 = designShaper("ei2", frequency_hz, zeta, tolerance);
      EXPECT_LT(residualVibration(ei2, omega, zeta), 1e-12);
      // Nowhere in the insensitive band does V exceed the tolerance.
      for (const Shaper* sequence : {&ei, &ei2, &ei3}) {
        const InsensitivityBand band = insensitivityBand(*sequence, omega, zeta, tolerance);
        EXPECT_GT(band.width(), 0.1);
        for (const SensitivityPoint& point :
             sensitivityCurve(*sequence, omega, zeta, band.low_ratio, band.high_ratio, 2001)) {
          EXPECT_LE(point.residual_vibration, tolerance * (1.0 + 1e-8));
        }
      }
    }
  }
  // More damping, a damped design is more robust at its own damping than the undamped one is.
  const double zeta = 0.1;
  const InsensitivityBand damped_design =
      insensitivityBand(designShaper("ei", frequency_hz, zeta), omega, zeta, 0.05);
  const InsensitivityBand undamped_design =
      insensitivityBand(designShaper("ei", frequency_hz, 0.0), omega, zeta, 0.05);
  EXPECT_GT(damped_design.width(), undamped_design.width());
}

TEST(Shapers, SensitivityCurveSpansTheRequestedRatios) {
  const auto curve = sensitivityCurve(designShaper("zv", 2.0, 0.0), omegaOf(2.0), 0.0, 0.0, 2.0, 5);
  ASSERT_EQ(curve.size(), 5U);
  EXPECT_DOUBLE_EQ(curve[0].frequency_ratio, 0.0);
  EXPECT_DOUBLE_EQ(curve[4].frequency_ratio, 2.0);
  EXPECT_NEAR(curve[0].residual_vibration, 1.0, 1e-15);  // a static command: nothing cancels
  EXPECT_NEAR(curve[2].residual_vibration, 0.0, 1e-15);
  EXPECT_NEAR(curve[1].residual_vibration, std::cos(kPi / 4.0), 1e-15);
}

TEST(Shapers, NamesAreParsed) {
  EXPECT_EQ(designShaper("zvd2", 1.0, 0.1).amplitudes, designShaper("zvdd", 1.0, 0.1).amplitudes);
  EXPECT_EQ(designShaper("zvd3", 1.0, 0.1).amplitudes, designShaper("zvddd", 1.0, 0.1).amplitudes);
  EXPECT_EQ(designShaper("zvd1", 1.0, 0.1).amplitudes, designShaper("zvd", 1.0, 0.1).amplitudes);
  EXPECT_EQ(designShaper("zvd6", 1.0, 0.1).size(), 8U);
  const auto names = knownShaperTypes();
  EXPECT_NE(std::find(names.begin(), names.end(), "ei3"), names.end());
  EXPECT_TRUE(isKnownShaperType("zvd7"));
  EXPECT_TRUE(isKnownShaperType("si"));
  EXPECT_FALSE(isKnownShaperType("zvd0"));
  EXPECT_FALSE(isKnownShaperType("EI"));
}

void expectInputError(const std::function<void()>& call, const std::string& fragment) {
  try {
    call();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << fragment << "'";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

TEST(Shapers, BadValuesAreRejectedWithOneClearLine) {
  expectInputError([] { (void)designShaper("zvd", 0.0, 0.1); }, "frequency");
  expectInputError([] { (void)designShaper("zvd", -2.0, 0.1); }, "> 0 Hz");
  expectInputError([] { (void)designShaper("zvd", std::nan(""), 0.1); }, "frequency");
  expectInputError([] { (void)designShaper("zvd", 1.0, -0.1); }, "damping");
  expectInputError([] { (void)designShaper("zvd", 1.0, 1.0); }, "[0, 1)");
  expectInputError([] { (void)designShaper("ei", 1.0, 0.1, 0.0); }, "tolerance");
  expectInputError([] { (void)designShaper("ei", 1.0, 0.1, 1.0); }, "(0, 1)");
  expectInputError([] { (void)designShaper("zvq", 1.0, 0.1); }, "unknown type 'zvq'");
  expectInputError([] { (void)designShaper("zvd0", 1.0, 0.1); }, "unknown type");
  expectInputError([] { (void)designShaper("", 1.0, 0.1); }, "expected one of zv, zvd");
  expectInputError([] { (void)designShaper("ei", 1.0, 0.9); }, "no ei design");
  ShaperSpec spec{"si", 1.0, 0.0, 0.05, 1.2, 0.8};
  expectInputError([&] { (void)designShaper(spec); }, "band");
}

}  // namespace
}  // namespace flexarm::shaping
