#include "flexarm/common/format.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#if defined(__EMSCRIPTEN__)
// Emscripten's libc++ has no std::to_chars(double): the same text from Dragonbox's digits.
#include "flexarm/common/shortest_digits.hpp"
#else
#include <charconv>
#endif

namespace flexarm {

void appendShortest(std::string& text, double value) {
  if (std::isnan(value)) {
    return;
  }
#if defined(__EMSCRIPTEN__)
  detail::appendShortestDigits(text, value);
#else
  char buffer[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  text.append(buffer, result.ptr);
#endif
}

std::string formatShortest(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  std::string text;
  appendShortest(text, value);
  return text;
}

std::string formatSignificant(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::optional<double> parseNumber(const std::string& text) {
  if (text.empty()) {
    return std::nullopt;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) {
    return std::nullopt;
  }
  return value;
}

}  // namespace flexarm
