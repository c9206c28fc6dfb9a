#pragma once
// Changing a scenario by key path before it is read: how studies vary a base scenario (a payload,
// a shaper type) and how sweeps set any numeric key.

#include <string>
#include <vector>

namespace YAML {  // NOLINT(readability-identifier-naming): yaml-cpp's own namespace
class Node;
}

namespace flexarm {

/// Sets `key` (a path such as "arm.payload.mass", "arm.links[1].modes" or "shaper.type") to
/// `value` (YAML text: "0.025", "zvdd", "[200, 200]").
struct ScenarioOverride {
  std::string key;
  std::string value;
};

namespace io {

/// Applies one override to a scenario's tree, creating missing maps on the way. Throws
/// flexarm::InputError ("SOURCE: override KEY: ...") for a malformed path, an index out of range
/// or a value that is not YAML.
void applyOverride(YAML::Node& root, const ScenarioOverride& override, const std::string& source);

/// The node at `key` (the same paths as overrides) in a scenario's tree, or an undefined node when
/// the path is not there. Throws flexarm::InputError for a malformed path.
YAML::Node findNode(const YAML::Node& root, const std::string& key, const std::string& source);

}  // namespace io
}  // namespace flexarm
