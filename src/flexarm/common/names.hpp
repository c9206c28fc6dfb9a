#pragma once
// One spelling per enumerator: each enum of the scenario format keeps a table of its names beside
// its definition, and the loader, the writers and the Python bindings all read that table, so a
// word is typed once (`clamped_free`, `bdf`, `sequential`, ...).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "flexarm/common/error.hpp"

namespace flexarm {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

/// The names of an enum's values, in the order they are listed to a user.
template <class Enum, std::size_t Count>
using NameTable = std::array<EnumName<Enum>, Count>;

/// The name of `value` (every value has one: a table lists them all).
template <class Enum, std::size_t Count>
[[nodiscard]] constexpr std::string_view nameOf(const NameTable<Enum, Count>& table, Enum value) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.value == value) {
      return entry.name;
    }
  }
  return "unknown";
}

/// The value named `text`, if any.
template <class Enum, std::size_t Count>
[[nodiscard]] constexpr std::optional<Enum> valueNamed(const NameTable<Enum, Count>& table,
                                                       std::string_view text) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.name == text) {
      return entry.value;
    }
  }
  return std::nullopt;
}

/// "a, b or c": the names as a message lists the choices.
template <class Enum, std::size_t Count>
[[nodiscard]] std::string choicesOf(const NameTable<Enum, Count>& table) {
  std::string text;
  for (std::size_t k = 0; k < Count; ++k) {
    text += k == 0 ? "" : (k + 1 == Count ? " or " : ", ");
    text += table[k].name;
  }
  return text;
}

/// The value named `text`, or InputError "KEY: expected a, b or c, got 'text'".
template <class Enum, std::size_t Count>
[[nodiscard]] Enum parseName(const NameTable<Enum, Count>& table, std::string_view text,
                             const std::string& key) {
  if (const std::optional<Enum> value = valueNamed(table, text)) {
    return *value;
  }
  throw InputError(key + ": expected " + choicesOf(table) + ", got '" + std::string(text) + "'");
}

}  // namespace flexarm
