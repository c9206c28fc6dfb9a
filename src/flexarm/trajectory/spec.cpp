#include "flexarm/trajectory/spec.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "flexarm/common/error.hpp"
#include "flexarm/trajectory/message.hpp"

namespace flexarm::trajectory {

namespace {

template <typename Enum, std::size_t Count>
Enum parseEnum(std::string_view text, const std::string& key_path,
               const std::array<std::pair<std::string_view, Enum>, Count>& spellings) {
  for (const auto& [spelling, value] : spellings) {
    if (text == spelling) {
      return value;
    }
  }
  std::string expected;
  for (std::size_t i = 0; i < Count; ++i) {
    expected += (i == 0 ? "" : (i + 1 == Count ? " or " : ", "));
    expected += spellings[i].first;
  }
  throw InputError(key_path + ": expected " + expected + ", got '" + std::string(text) + "'");
}

constexpr std::array<std::pair<std::string_view, SegmentType>, 5> kSegmentTypeSpellings{{
    {"line", SegmentType::line},
    {"arc", SegmentType::arc},
    {"bspline", SegmentType::bspline},
    {"joint", SegmentType::joint},
    {"spin_up", SegmentType::spin_up},
}};

constexpr std::array<std::pair<std::string_view, TimingLaw>, 3> kTimingLawSpellings{{
    {"bang_bang", TimingLaw::bang_bang},
    {"trapezoidal", TimingLaw::trapezoidal},
    {"quintic", TimingLaw::quintic},
}};

constexpr std::array<std::pair<std::string_view, Elbow>, 2> kElbowSpellings{{
    {"up", Elbow::up},
    {"down", Elbow::down},
}};

template <typename Enum, std::size_t Count>
std::string_view spell(Enum value,
                       const std::array<std::pair<std::string_view, Enum>, Count>& spellings) {
  for (const auto& [spelling, candidate] : spellings) {
    if (candidate == value) {
      return spelling;
    }
  }
  return "unknown";
}

}  // namespace

SegmentType parseSegmentType(std::string_view text, const std::string& key_path) {
  return parseEnum(text, key_path, kSegmentTypeSpellings);
}

TimingLaw parseTimingLaw(std::string_view text, const std::string& key_path) {
  return parseEnum(text, key_path, kTimingLawSpellings);
}

Elbow parseElbow(std::string_view text, const std::string& key_path) {
  return parseEnum(text, key_path, kElbowSpellings);
}

std::string_view toString(SegmentType type) {
  return spell(type, kSegmentTypeSpellings);
}
std::string_view toString(TimingLaw law) {
  return spell(law, kTimingLawSpellings);
}
std::string_view toString(Elbow elbow) {
  return spell(elbow, kElbowSpellings);
}

namespace detail {

std::string formatNumber(double value, int significant) {
  if (!std::isfinite(value)) {
    return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  }
  // Round-off like 1e-17 for a coordinate that is zero by construction would only distract.
  if (std::abs(value) < 1e-12) {
    value = 0.0;
  }
  std::array<char, 64> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.*g", significant, value);
  return buffer.data();
}

std::string formatPoint(const Eigen::Vector2d& point, int significant) {
  // Appending to one string (rather than "(" + ...) also sidesteps a false -Wrestrict of GCC 12.
  std::string text = "(";
  text += formatNumber(point.x(), significant);
  text += ", ";
  text += formatNumber(point.y(), significant);
  text += ")";
  return text;
}

}  // namespace detail

}  // namespace flexarm::trajectory
