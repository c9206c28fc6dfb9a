#pragma once
// The calibration's own pieces (not installed): the run of an arm under the inputs an experiment
// was run with, the difference step of a key, and what a plan says of its first mode and of the
// vibration it leaves.

#include <array>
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

/// The second-order difference of a key at `value` (docs/calibration.md, (S2)): the step h
/// (kSensitivityRelativeStep of the key's typical magnitude) and the offsets c, central, or
/// one-sided where value - h (or + h) leaves the key's physical range.
struct DifferenceStep {
  double step = 0.0;
  std::array<double, 2> offsets{1.0, -1.0};
};
DifferenceStep differenceStep(const DifferentiableKey& key, double value);

/// The residual tip motion a plan's run leaves once its command rests (m); NaN when not measured.
double residualTipMotion(const RunPlan& plan);

}  // namespace flexarm
