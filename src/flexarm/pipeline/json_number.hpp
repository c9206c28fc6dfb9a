#pragma once
// How a figure becomes JSON (summary.json, fit.json, study.json): a number, or null for one not
// measured (NaN, and any non-finite value), never 0. Private: not installed.

#include <cmath>
#include <nlohmann/json.hpp>

namespace flexarm {

inline nlohmann::ordered_json numberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace flexarm
