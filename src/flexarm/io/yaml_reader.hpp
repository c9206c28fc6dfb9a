#pragma once
// Strict reading of YAML nodes: every value is checked for its type, range and finiteness, every
// map for unknown keys, and every failure names the key path.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/common/names.hpp"
#include "flexarm/io/overrides.hpp"

namespace flexarm::io {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const YAML::Node& got) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  /// Rejects keys of `map` (at `key`) outside `allowed`.
  void requireMap(const YAML::Node& map, const std::string& key) const;
  void allowOnly(const YAML::Node& map, const std::string& key,
                 std::initializer_list<const char*> allowed) const;

  [[nodiscard]] double number(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] double positive(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] double nonNegative(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] int integer(const YAML::Node& node, const std::string& key, int lowest,
                            int highest) const;
  [[nodiscard]] std::string text(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] std::vector<double> numbers(const YAML::Node& node, const std::string& key,
                                            std::size_t expected_size) const;
  /// A list of between `fewest` and `most` numbers.
  [[nodiscard]] std::vector<double> numberList(const YAML::Node& node, const std::string& key,
                                               std::size_t fewest, std::size_t most) const;
  /// A word of `table` (the enum's names, common/names.hpp), or fail listing them.
  template <class Enum, std::size_t Count>
  [[nodiscard]] Enum choice(const YAML::Node& node, const std::string& key,
                            const NameTable<Enum, Count>& table) const {
    const std::string word = text(node, key);
    if (const std::optional<Enum> value = valueNamed(table, word)) {
      return *value;
    }
    fail(key, choicesOf(table), node);
  }

  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  std::string source_;
};

/// YAML text parsed, or InputError "SOURCE: line L, column C: YAML syntax error: ..." (scenarios,
/// sweep specs, study manifests and the paper's values all read their files through this).
YAML::Node parseYaml(const std::string& text, const std::string& source);
/// A file's YAML: InputError "FILE: cannot open the file" when it cannot be read, else as
/// parseYaml.
YAML::Node loadYamlFile(const std::filesystem::path& file);

/// A node as one line of YAML flow text ("0.025", "zvdd", "[200, 200]"): an override's value.
std::string flowText(const YAML::Node& node);

/// The overrides of a `set:` map at `key` (key path -> value, as study manifests, modal tables
/// and sweep specs give them); none when `set` is undefined, InputError when it is not a map.
std::vector<ScenarioOverride> readOverrides(const YamlReader& reader, const YAML::Node& set,
                                            const std::string& key);

/// " (arm.links[1] is link 2)" for a key path (or message) naming a link or a trajectory segment
/// by its list index; empty otherwise. Key paths count from 0 as the file does, prose from 1.
std::string inWords(const std::string& text);

/// Printable form of a YAML node for messages (scalars as written, others by kind).
std::string describe(const YAML::Node& node);

}  // namespace flexarm::io
