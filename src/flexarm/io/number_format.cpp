#include "flexarm/io/number_format.hpp"

#include <dragonbox/dragonbox.h>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace flexarm::io {

namespace {

// "00", "01", ..., "99": two digits at a time, which halves the divisions.
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

void writePair(char* out, std::uint32_t pair) {
  std::memcpy(out, &kPairs[std::size_t{2} * pair], 2);
}

// Exactly eight digits of v < 1e8, leading zeros included: two independent halves.
void writeEight(char* out, std::uint32_t v) {
  const std::uint32_t high = v / 10000;
  const std::uint32_t low = v % 10000;
  writePair(out, high / 100);
  writePair(out + 2, high % 100);
  writePair(out + 4, low / 100);
  writePair(out + 6, low % 100);
}

// The `count` digits of v < 1e8 (count its digit count), from the last pair back.
void writeSmall(char* out, std::uint32_t v, int count) {
  char* end = out + count;
  while (count >= 2) {
    end -= 2;
    writePair(end, v % 100);
    v /= 100;
    count -= 2;
  }
  if (count == 1) {
    *out = static_cast<char>('0' + v);
  }
}

// 10^k for k = 0 .. 19.
constexpr std::array<std::uint64_t, 20> kPowersOfTen = [] {
  std::array<std::uint64_t, 20> powers{};
  std::uint64_t power = 1;
  for (std::uint64_t& entry : powers) {
    entry = power;
    power *= 10;
  }
  return powers;
}();

// The number of decimal digits of v > 0 (at most 17 here): from its bit length, ~log10(2) per
// bit, corrected by one comparison.
int digitCount(std::uint64_t v) {
  const int bits = 64 - std::countl_zero(v);
  const int guess = (bits * 1233) >> 12;  // floor(bits log10 2), exact for these bit lengths
  return guess + (v >= kPowersOfTen[static_cast<std::size_t>(guess)] ? 1 : 0);
}

// All `count` digits of the significand: eight at a time where there are eight, so that the
// divisions of the two halves do not wait on one another.
void writeDigits(char* out, std::uint64_t significand, int count) {
  constexpr std::uint64_t kE8 = 100'000'000;
  if (count <= 8) {
    if (count == 8) {
      writeEight(out, static_cast<std::uint32_t>(significand));
    } else {
      writeSmall(out, static_cast<std::uint32_t>(significand), count);
    }
    return;
  }
  writeEight(out + count - 8, static_cast<std::uint32_t>(significand % kE8));
  const std::uint64_t high = significand / kE8;
  if (count == 17) {
    *out = static_cast<char>('0' + high / kE8);
    writeEight(out + 1, static_cast<std::uint32_t>(high % kE8));
  } else if (count == 16) {
    writeEight(out, static_cast<std::uint32_t>(high));
  } else {
    writeSmall(out, static_cast<std::uint32_t>(high), count - 8);
  }
}

}  // namespace

char* formatShortest(double value, char* out) {
  if (!std::isfinite(value) || value == 0.0) {
    return std::to_chars(out, out + kShortestDoubleChars, value).ptr;
  }
  // value = ± significand 10^exponent with the fewest digits that read back to value.
  const auto decimal = jkj::dragonbox::to_decimal(value);
  const int count = digitCount(decimal.significand);
  const int exponent = decimal.exponent;
  if (exponent > 0) {
    // An integer of more than `count` digits: std::to_chars writes it in full, exactly.
    return std::to_chars(out, out + kShortestDoubleChars, value).ptr;
  }
  if (decimal.is_negative) {
    *out++ = '-';
  }
  // In scientific notation d.ddd e±XX the exponent is that of the first digit.
  const int leading = exponent + count - 1;
  const int magnitude = leading < 0 ? -leading : leading;
  const int scientific_length = count + (count > 1 ? 1 : 0) + 2 + (magnitude >= 100 ? 3 : 2);
  // Fixed: the digits alone (an integer), with a point inside, or after "0." and zeros.
  const int fixed_length = exponent == 0 ? count : leading >= 0 ? count + 1 : count + 1 - leading;
  // The digits are written where they end up, one place to the right where a character has to
  // come before some of them, which is then moved in: no copies of variable length.
  if (fixed_length <= scientific_length) {
    if (exponent == 0) {
      writeDigits(out, decimal.significand, count);
      return out + count;
    }
    if (leading >= 0) {
      const int whole = leading + 1;
      writeDigits(out + 1, decimal.significand, count);
      for (int k = 0; k < whole; ++k) {
        out[k] = out[k + 1];
      }
      out[whole] = '.';
      return out + count + 1;
    }
    const int zeros = -leading - 1;
    out[0] = '0';
    out[1] = '.';
    for (int k = 0; k < zeros; ++k) {
      out[2 + k] = '0';
    }
    writeDigits(out + 2 + zeros, decimal.significand, count);
    return out + 2 + zeros + count;
  }
  writeDigits(out + 1, decimal.significand, count);
  out[0] = out[1];
  if (count > 1) {
    out[1] = '.';
    out += count + 1;
  } else {
    out += 1;
  }
  *out++ = 'e';
  *out++ = leading < 0 ? '-' : '+';
  if (magnitude >= 100) {
    *out++ = static_cast<char>('0' + magnitude / 100);
  }
  writePair(out, static_cast<std::uint32_t>(magnitude % 100));
  return out + 2;
}

}  // namespace flexarm::io
