#pragma once
// Findings about a well-formed scenario that the arm itself shows to be probably not what was
// meant (docs/errors.md, "Warnings"): a shaper frequency far from every closed-loop mode, and a
// closed loop faster than the output step can show. Each is one sentence naming the key path.

#include <string>
#include <vector>

#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// A given shaper frequency is reported when it is further than this factor from every
/// closed-loop mode at the start.
inline constexpr double kShaperMismatchFactor = 1.5;

struct StartAnalysis;

/// The warnings of a scenario's plan: the closed-loop modes at the start (the plan's start
/// analysis, under the scenario's feedback law) against its shaper frequencies and its output
/// step.
std::vector<std::string> planWarnings(const Scenario& scenario, const Model& model,
                                      const SimulationSettings& settings,
                                      const StartAnalysis& start);

}  // namespace flexarm
