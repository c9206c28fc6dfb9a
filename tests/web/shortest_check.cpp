// Checks the WebAssembly build's number text (src/flexarm/common/shortest_digits.hpp, Dragonbox's
// digits in to_chars' layout) against the native std::to_chars on many doubles: random bit
// patterns, every binade, decimal-looking numbers, integers about 2^53 and the edge cases. Built
// and run natively by tests/web/run.sh; prints the first mismatches and exits 1 on any.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "flexarm/common/shortest_digits.hpp"

namespace {

int mismatches = 0;
long checked = 0;

void check(double value) {
  if (std::isnan(value)) {
    return;
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  const std::string expected(buffer, result.ptr);
  std::string got;
  flexarm::detail::appendShortestDigits(got, value);
  ++checked;
  if (got != expected && ++mismatches <= 20) {
    std::printf("mismatch for %a: to_chars %s, shortest_digits %s\n", value, expected.c_str(),
                got.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long random_count = argc > 1 ? std::atol(argv[1]) : 2000000;
  std::mt19937_64 generator(20251221);
  for (long k = 0; k < random_count; ++k) {
    const std::uint64_t bits = generator();
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    check(value);
  }
  std::uniform_real_distribution<double> unit(1.0, 2.0);
  for (int binade = -1074; binade <= 1023; ++binade) {
    for (int k = 0; k < 50; ++k) {
      check(std::ldexp(unit(generator), binade));
      check(-std::ldexp(unit(generator), binade));
    }
  }
  // Decimal-looking numbers (what scenarios and results hold), integers and their neighbours.
  for (int digits = 1; digits <= 17; ++digits) {
    std::uniform_int_distribution<long long> mantissa(1,
                                                      static_cast<long long>(std::pow(10, digits)));
    for (int exponent = -30; exponent <= 30; ++exponent) {
      for (int k = 0; k < 40; ++k) {
        const double value = static_cast<double>(mantissa(generator)) * std::pow(10.0, exponent);
        check(value);
        check(std::nextafter(value, 0.0));
        check(std::nextafter(value, std::numeric_limits<double>::infinity()));
      }
    }
  }
  for (const double base : {9007199254740992.0, 1e17, 1e20, 123456789012345680000.0, 1e21, 1e22}) {
    double value = base;
    for (int k = 0; k < 2000; ++k) {
      check(value);
      check(-value);
      value = std::nextafter(value, 0.0);
    }
  }
  for (const double value : {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             100.0,
                             1e4,
                             1e-4,
                             0.001,
                             0.1,
                             0.3,
                             1e21,
                             1e22,
                             1e23,
                             5e-324,
                             2.2250738585072014e-308,
                             1.7976931348623157e308,
                             123456789012345680000.0,
                             1.0 / 3.0,
                             2.0 / 3.0,
                             0.5,
                             4.35,
                             9.81,
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()}) {
    check(value);
  }
  std::printf("shortest_check: %ld doubles, %d mismatches\n", checked, mismatches);
  return mismatches == 0 ? 0 : 1;
}
