#pragma once
// std::to_chars(first, last, double)'s text, for a standard library that lacks it: Emscripten
// 3.1.6's libc++ 13 deletes that overload, and the WebAssembly build (web/, docs/web.md) must
// write the same CSV cells and JSON numbers as the native one. format.cpp uses this only under
// __EMSCRIPTEN__; the native build keeps std::to_chars.
//
// The digits come from Dragonbox (Debian's libdragonbox-dev, header-only here): the fewest
// significant digits that read back as the same double, the closest of them to it. The layout is
// to_chars' plain form: fixed or scientific, whichever is shorter, fixed on a tie; a fixed form
// of an integer-valued double shows its exact digits, as libstdc++'s to_chars does (123456789012
// 345677877 rather than 123456789012345680000); scientific as "1e+22", "-2.5e-07" (two exponent
// digits at least). tests/web/shortest_check.cpp compares this with std::to_chars natively.

#include <dragonbox/dragonbox.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace flexarm::detail {

/// Appends std::to_chars(value)'s text (inf and -inf included); NaN is the caller's concern.
inline void appendShortestDigits(std::string& text, double value) {
  if (std::isinf(value)) {
    text += value < 0 ? "-inf" : "inf";
    return;
  }
  if (value == 0.0) {
    text += std::signbit(value) ? "-0" : "0";
    return;
  }
  const auto decimal = jkj::dragonbox::to_decimal(value);
  // The significand's digits, most significant first (at most 17).
  char digits[24];
  int count = 0;
  for (std::uint64_t rest = decimal.significand; rest != 0; rest /= 10) {
    digits[count++] = static_cast<char>('0' + rest % 10);
  }
  for (int i = 0; i < count / 2; ++i) {
    const char swap = digits[i];
    digits[i] = digits[count - 1 - i];
    digits[count - 1 - i] = swap;
  }
  // value = 0.d1d2...dn x 10^point: the decimal point sits `point` digits after the first.
  const int exponent = decimal.exponent;
  const int point = count + exponent;
  const int scientific_exponent = point - 1;
  const int exponent_digits = std::abs(scientific_exponent) >= 100 ? 3 : 2;
  const int scientific_length = count + (count > 1 ? 1 : 0) + 2 + exponent_digits;
  const int fixed_length = exponent >= 0 ? point : (point > 0 ? count + 1 : 2 - point + count);
  if (decimal.is_negative) {
    text += '-';
  }
  if (fixed_length <= scientific_length) {
    if (exponent >= 0) {
      // An integer: its exact digits (they may differ from the shortest digits past the 17th).
      char whole[32];
      const int length = std::snprintf(whole, sizeof whole, "%.0f", std::fabs(value));
      text.append(whole, static_cast<std::size_t>(length));
    } else if (point > 0) {
      text.append(digits, static_cast<std::size_t>(point));
      text += '.';
      text.append(digits + point, static_cast<std::size_t>(count - point));
    } else {
      text += "0.";
      text.append(static_cast<std::size_t>(-point), '0');
      text.append(digits, static_cast<std::size_t>(count));
    }
    return;
  }
  text += digits[0];
  if (count > 1) {
    text += '.';
    text.append(digits + 1, static_cast<std::size_t>(count - 1));
  }
  char tail[8];
  const int length =
      std::snprintf(tail, sizeof tail, "e%c%0*d", scientific_exponent < 0 ? '-' : '+',
                    exponent_digits, std::abs(scientific_exponent));
  text.append(tail, static_cast<std::size_t>(length));
}

}  // namespace flexarm::detail
