// formatShortest() against std::to_chars, the reference for timeseries.csv's text: the same
// characters for every double tried (random bit patterns over the whole range, the magnitudes a
// run writes, integers, powers of two, subnormals, the edges of the fixed/scientific choice), and
// every text reads back to its double.
#include "flexarm/io/number_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string_view>

namespace flexarm::io {
namespace {

// The first few values where the two differ, and how many did.
class Comparison {
 public:
  void check(double value) {
    char expected[64];
    char actual[kShortestDoubleChars + 8];
    const char* expected_end = std::to_chars(expected, expected + sizeof(expected), value).ptr;
    const char* actual_end = formatShortest(value, actual);
    const std::string_view want(expected, static_cast<std::size_t>(expected_end - expected));
    const std::string_view got(actual, static_cast<std::size_t>(actual_end - actual));
    ASSERT_LE(got.size(), static_cast<std::size_t>(kShortestDoubleChars));
    if (got != want) {
      if (++mismatches_ <= 5) {
        ADD_FAILURE() << "to_chars " << want << ", formatShortest " << got;
      }
      return;
    }
    if (std::isfinite(value)) {
      double back = 0.0;
      std::from_chars(got.data(), got.data() + got.size(), back);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(value)) << got;
    }
  }
  [[nodiscard]] long mismatches() const { return mismatches_; }

 private:
  long mismatches_ = 0;
};

TEST(FormatShortest, RandomBitPatternsOverTheWholeRange) {
  std::mt19937_64 random(20261213);
  Comparison comparison;
  for (int k = 0; k < 3'000'000; ++k) {
    comparison.check(std::bit_cast<double>(random()));
  }
  EXPECT_EQ(comparison.mismatches(), 0);
}

TEST(FormatShortest, TheMagnitudesOfARun) {
  // Angles, rates, torques, deflections and modal coordinates: 1e-12 .. 1e4, either sign; times
  // on a millisecond grid, as the simulator computes them.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Comparison comparison;
  for (int k = 0; k < 1'000'000; ++k) {
    comparison.check(unit(random) * std::pow(10.0, k % 17 - 12));
  }
  for (int k = 0; k <= 200'000; ++k) {
    comparison.check(1e-3 * k);
    comparison.check(k * 0.001 + 1.0);
  }
  EXPECT_EQ(comparison.mismatches(), 0);
}

TEST(FormatShortest, IntegersPowersOfTwoAndTheEdgesOfTheNotation) {
  Comparison comparison;
  for (long k = -100'000; k <= 100'000; ++k) {
    comparison.check(static_cast<double>(k));
    comparison.check(static_cast<double>(k) * 1e13);  // integers past 2^53, written exactly
  }
  for (int e = -1074; e <= 1023; ++e) {
    comparison.check(std::ldexp(1.0, e));
    comparison.check(std::nextafter(std::ldexp(1.0, e), 0.0));
    comparison.check(-std::ldexp(1.5, e));
  }
  for (int e = -325; e <= 308; ++e) {
    const double power = std::pow(10.0, e);  // fixed and scientific about as long
    comparison.check(power);
    comparison.check(std::nextafter(power, 0.0));
    comparison.check(std::nextafter(power, std::numeric_limits<double>::infinity()));
    comparison.check(1.25 * power);
    comparison.check(-9.875 * power);
  }
  for (const double special :
       {0.0, -0.0, std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
        std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
        std::numeric_limits<double>::epsilon(), 9007199254740993.0, 12345678901234567.0,
        123456789012345678.0, 1e22, 1e23, 0.1, 0.3}) {
    comparison.check(special);
  }
  EXPECT_EQ(comparison.mismatches(), 0);
}

}  // namespace
}  // namespace flexarm::io
