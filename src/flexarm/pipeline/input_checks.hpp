#pragma once
// Findings about a well-formed scenario that the arm itself shows to be probably not what was
// meant (docs/errors.md, "Warnings"): a shaper frequency far from every closed-loop mode, a closed
// loop faster than the output step can show, an `auto` shaper's pick of a mode that is not
// clearly the links', and a shaped mode (or one below the controller's bandwidth) that the
// scenario's number of modes does not converge. Each is one sentence naming the key path.

#include <string>
#include <vector>

#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// A given shaper frequency is reported when it is further than this factor from every
/// closed-loop mode at the start.
inline constexpr double kShaperMismatchFactor = 1.5;

/// An `auto` shaper's pick is reported as ambiguous when less than this share of its energy is in
/// the links' bending (isLinkMode takes it from 0.5: within 0.1 of that the energy is nearly
/// evenly shared) ...
inline constexpr double kClearLinkModeEnergyFraction = 0.6;
/// ... or when a joint mode with at least this share lies within this relative band of it.
inline constexpr double kAmbiguousRivalEnergyFraction = 0.3;
inline constexpr double kAmbiguousFrequencyBand = 0.15;

struct StartAnalysis;

/// The clause a finding that would blame a gain or the model's options ends with when the scenario
/// has inputs no real arm has (Scenario::implausible_inputs): names the first of them as the
/// likelier cause. Empty when every input is plausible.
std::string likelierCause(const std::vector<std::string>& implausible_inputs);

/// The modes the convergence check adds to every flexible link (up to kMaxModesPerLink).
inline constexpr int kConvergenceExtraModes = 4;

/// The warnings of a scenario's plan: the closed-loop modes at the start (the plan's start
/// analysis, under the scenario's feedback law) against its shaper frequencies and its output
/// step.
std::vector<std::string> planWarnings(const Scenario& scenario, const Model& model,
                                      const SimulationSettings& settings,
                                      const StartAnalysis& start);

}  // namespace flexarm
