#pragma once
// `flexarm shaper`'s design and its JSON (docs/interface.md), as the command line and the browser
// page both give them.

#include <string>
#include <vector>

#include "flexarm/shaping/designs.hpp"
#include "flexarm/shaping/shaper.hpp"

namespace flexarm {

/// One design per mode of `specs` (at least one), convolved in order.
[[nodiscard]] shaping::Shaper designModes(const std::vector<shaping::ShaperSpec>& specs);

/// `flexarm shaper --json`'s object, as compact JSON text, for `sequence` designed from `specs`:
/// the impulses, the first mode's type, frequency and damping (with several modes their
/// frequencies and damping ratios too), the length, the centroid delay and the 5 % insensitivity
/// about the first mode.
[[nodiscard]] std::string shaperJson(const shaping::Shaper& sequence,
                                     const std::vector<shaping::ShaperSpec>& specs);

}  // namespace flexarm
