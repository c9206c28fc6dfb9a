#include "flexarm/io/yaml_reader.hpp"

#include <charconv>
#include <utility>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/common/read_file.hpp"

namespace flexarm::io {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) {
    return "nothing";
  }
  if (node.IsScalar()) {
    return "'" + node.Scalar() + "'";
  }
  if (node.IsSequence()) {
    std::ostringstream out;
    out << "a list of " << node.size();
    return out.str();
  }
  return "a map";
}

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    std::ostringstream message;
    message << source << ": line " << error.mark.line + 1 << ", column " << error.mark.column + 1
            << ": YAML syntax error: " << error.msg;
    throw InputError(message.str());
  }
}

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  return parseYaml(readFileCapped(file, "file", "file"), file.string());
}

std::string flowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::vector<ScenarioOverride> readOverrides(const YamlReader& reader, const YAML::Node& set,
                                            const std::string& key) {
  std::vector<ScenarioOverride> overrides;
  if (!set) {
    return overrides;
  }
  reader.requireMap(set, key);
  for (const auto& entry : set) {
    overrides.push_back({entry.first.as<std::string>(), flowText(entry.second)});
  }
  return overrides;
}

std::string inWords(const std::string& text) {
  // Key paths keep the file's list index from 0; prose counts links and segments from 1.
  for (const auto& [list, noun] : {std::pair<const char*, const char*>{"links[", "link"},
                                   std::pair<const char*, const char*>{"segments[", "segment"}}) {
    const std::size_t at = text.find(list);
    if (at == std::string::npos) {
      continue;
    }
    const std::size_t open = at + std::string(list).size();
    const std::size_t close = text.find(']', open);
    if (close == std::string::npos) {
      continue;
    }
    std::size_t index = 0;
    const auto [end, error] = std::from_chars(text.data() + open, text.data() + close, index);
    if (error != std::errc() || end != text.data() + close) {
      continue;
    }
    const std::size_t start =
        text.rfind(' ', at) == std::string::npos ? 0 : text.rfind(' ', at) + 1;
    return " (" + text.substr(start, close + 1 - start) + " is " + noun + " " +
           std::to_string(index + 1) + ")";
  }
  return "";
}

void YamlReader::fail(const std::string& key, const std::string& expected,
                      const YAML::Node& got) const {
  throw InputError(source_ + ": " + key + ": expected " + expected + ", got " + describe(got) +
                   inWords(key));
}

void YamlReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(source_ + ": " + key + ": " + message + inWords(key));
}

void YamlReader::requireMap(const YAML::Node& map, const std::string& key) const {
  if (!map.IsDefined() || !map.IsMap()) {
    fail(key, "a map of keys", map);
  }
}

void YamlReader::allowOnly(const YAML::Node& map, const std::string& key,
                           std::initializer_list<const char*> allowed) const {
  requireMap(map, key);
  const std::set<std::string> names(allowed.begin(), allowed.end());
  for (const auto& entry : map) {
    const auto name = entry.first.as<std::string>();
    if (names.count(name) == 0) {
      std::string list;
      for (const char* known : allowed) {
        list += list.empty() ? known : std::string(", ") + known;
      }
      fail(key.empty() ? name : key + "." + name, "unknown key (expected one of: " + list + ")");
    }
  }
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsDefined() || !node.IsScalar()) {
    fail(key, "a number", node);
  }
  const std::string& text = node.Scalar();
  // YAML's own spellings of infinity and not-a-number are numbers, but not usable ones.
  for (const char* special : {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "-.inf", "-.Inf",
                              "-.INF", "+.inf", "+.Inf", "+.INF"}) {
    if (text == special) {
      fail(key, "a finite number", node);
    }
  }
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::out_of_range&) {
    fail(key, "a number within the range of doubles (magnitude 1e-308 to 1e308, or 0)", node);
  } catch (const std::exception&) {
    fail(key, "a number", node);
  }
  if (used != text.size() || !std::isfinite(value)) {
    fail(key, "a finite number", node);
  }
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& key) const {
  const double value = number(node, key);
  if (value <= 0.0) {
    fail(key, "a positive number", node);
  }
  return value;
}

double YamlReader::nonNegative(const YAML::Node& node, const std::string& key) const {
  const double value = number(node, key);
  if (value < 0.0) {
    fail(key, "a non-negative number", node);
  }
  return value;
}

int YamlReader::integer(const YAML::Node& node, const std::string& key, int lowest,
                        int highest) const {
  const double value = number(node, key);
  std::ostringstream expected;
  expected << "an integer from " << lowest << " to " << highest;
  if (value != std::floor(value) || value < lowest || value > highest) {
    fail(key, expected.str(), node);
  }
  return static_cast<int>(value);
}

std::string YamlReader::text(const YAML::Node& node, const std::string& key) const {
  if (!node.IsDefined() || !node.IsScalar()) {
    fail(key, "a word", node);
  }
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& key,
                                        std::size_t expected_size) const {
  return numberList(node, key, expected_size, expected_size);
}

std::vector<double> YamlReader::numberList(const YAML::Node& node, const std::string& key,
                                           std::size_t fewest, std::size_t most) const {
  if (!node.IsDefined() || !node.IsSequence() || node.size() < fewest || node.size() > most) {
    const std::string count = fewest == most
                                  ? std::to_string(fewest)
                                  : std::to_string(fewest) + " to " + std::to_string(most);
    fail(key, "a list of " + count + " numbers", node);
  }
  std::vector<double> values;
  for (std::size_t k = 0; k < node.size(); ++k) {
    values.push_back(number(node[k], key + "[" + std::to_string(k) + "]"));
  }
  return values;
}

}  // namespace flexarm::io
