#include "flexarm/io/overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>

#include "flexarm/common/error.hpp"

namespace flexarm::io {
namespace {

struct PathStep {
  std::string name;                  // a map key
  std::vector<std::size_t> indices;  // then sequence indices, in order
};

std::vector<PathStep> parsePath(const std::string& key, const std::string& where) {
  std::vector<PathStep> steps;
  std::size_t position = 0;
  while (position <= key.size()) {
    PathStep step;
    while (position < key.size() && key[position] != '.' && key[position] != '[') {
      step.name.push_back(key[position++]);
    }
    while (position < key.size() && key[position] == '[') {
      const std::size_t close = key.find(']', position);
      if (close == std::string::npos || close == position + 1) {
        throw InputError(where + ": expected an index like [0] in the key path");
      }
      const std::string digits = key.substr(position + 1, close - position - 1);
      for (char c : digits) {
        if (std::isdigit(static_cast<unsigned char>(c)) == 0) {
          throw InputError(where + ": expected an index like [0] in the key path, got [" + digits +
                           "]");
        }
      }
      if (digits.size() > 6) {
        throw InputError(where + ": index [" + digits + "] out of range");
      }
      step.indices.push_back(std::stoul(digits));
      position = close + 1;
    }
    if (step.name.empty()) {
      throw InputError(where + ": expected a key path like arm.payload.mass");
    }
    steps.push_back(step);
    if (position == key.size()) {
      break;
    }
    if (key[position] != '.') {
      throw InputError(where + ": expected '.' or '[' after " + step.name + " in the key path");
    }
    ++position;
  }
  return steps;
}

}  // namespace

void applyOverride(YAML::Node& root, const ScenarioOverride& override, const std::string& source) {
  const std::string where = source + ": override " + override.key;
  const std::vector<PathStep> steps = parsePath(override.key, where);
  YAML::Node value;
  try {
    value = YAML::Load(override.value);
  } catch (const YAML::Exception& error) {
    throw InputError(where + ": the value is not YAML: " + error.msg);
  }
  if (!root.IsMap()) {
    root = YAML::Node(YAML::NodeType::Map);
  }
  // Walk with handles into the tree: yaml-cpp nodes are references, so assigning to the last
  // handle changes the tree.
  std::vector<YAML::Node> trail{root};
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PathStep& step = steps[k];
    YAML::Node current;
    current.reset(trail.back());
    if (!current.IsMap()) {
      throw InputError(where + ": " + step.name + " is inside something that is not a map");
    }
    const bool last = k + 1 == steps.size();
    if (last && step.indices.empty()) {
      current[step.name] = value;
      return;
    }
    if (!current[step.name]) {
      if (!step.indices.empty()) {
        throw InputError(where + ": " + step.name + " is not in the scenario, so it has no index");
      }
      current[step.name] = YAML::Node(YAML::NodeType::Map);
    }
    // Handles are rebound with reset(): assigning one Node to another would copy into the tree.
    YAML::Node next;
    next.reset(current[step.name]);
    for (std::size_t i = 0; i < step.indices.size(); ++i) {
      if (!next.IsSequence() || step.indices[i] >= next.size()) {
        throw InputError(where + ": index [" + std::to_string(step.indices[i]) +
                         "] is out of range");
      }
      if (last && i + 1 == step.indices.size()) {
        next[step.indices[i]] = value;
        return;
      }
      const YAML::Node element = next[step.indices[i]];
      next.reset(element);
    }
    trail.push_back(next);
  }
}

YAML::Node findNode(const YAML::Node& root, const std::string& key, const std::string& source) {
  const std::vector<PathStep> steps = parsePath(key, source + ": " + key);
  YAML::Node current = YAML::Clone(root);  // read-only walks of yaml-cpp nodes still insert
  for (const PathStep& step : steps) {
    if (!current.IsMap() || !current[step.name]) {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    YAML::Node next = current[step.name];
    for (std::size_t index : step.indices) {
      if (!next.IsSequence() || index >= next.size()) {
        return YAML::Node(YAML::NodeType::Undefined);
      }
      YAML::Node element = next[index];
      next.reset(element);
    }
    current.reset(next);
  }
  return current;
}

}  // namespace flexarm::io
