#pragma once
// The calibration's own form of runWithSensitivities (not installed): the run of an arm under the
// inputs an experiment was run with.

#include <string>
#include <vector>

#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/pipeline/plan.hpp"

namespace flexarm {

/// runWithSensitivities, the nominal run holding the command and law of `experiment` (when not
/// null) as far as the keys leave them: all of it for the arm's keys, the command for a gain's,
/// nothing for a shaper's. A fit holds the command the user's scenario designed (its `auto` shaper
/// followed the nominal arm, not each trial arm), as the measured arm received it.
Result runWithSensitivities(const ScenarioText& text,
                            const std::vector<ScenarioOverride>& overrides,
                            const std::vector<std::string>& keys, const RunPlan* experiment);

}  // namespace flexarm
