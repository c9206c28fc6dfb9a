#include "flexarm/common/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace flexarm {

void appendShortest(std::string& text, double value) {
  if (std::isnan(value)) {
    return;
  }
  char buffer[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  text.append(buffer, result.ptr);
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

}  // namespace flexarm
