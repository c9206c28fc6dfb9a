#pragma once
// The derivatives of a run with respect to the scenario's physical parameters (forward
// sensitivities, docs/model.md "Sensitivities"): which keys can be differentiated, and a run that
// returns, beside its rows, d row / d key for each.
//
// What a derivative means: the arm's parameters (arm.*) change the arm and nothing else, the
// command and controller staying as they were run (pipeline/plan.hpp, HeldInputs); the law's gains
// (control.*) change the law on the same command; the shaper's frequency and damping (shaper.*)
// change the command. So d / d EI answers "what would the measured arm have done had its EI been
// different", the question a calibration asks.

#include <limits>
#include <string>
#include <vector>

#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {

/// What a differentiable key changes (and so what a perturbed run holds from the nominal one).
enum class ParameterKind { kArm, kControl, kShaper };

/// A scenario key that runs can be differentiated by, at its value in one scenario.
struct DifferentiableKey {
  std::string key;
  ParameterKind kind = ParameterKind::kArm;
  double value = 0.0;
  /// The physical range: value >= lower (> lower when lower_open), value < upper.
  double lower = 0.0;
  bool lower_open = false;
  double upper = std::numeric_limits<double>::infinity();
  /// A magnitude of the key for this arm (its value, or for a zero value one of the arm's own
  /// scales: its mass, its inertia, a damping ratio of 0.01): the size of the difference step and
  /// of the sensitivity's error weight.
  double typical = 1.0;
  [[nodiscard]] bool admits(double candidate) const {
    return (lower_open ? candidate > lower : candidate >= lower) && candidate < upper;
  }
};

/// The keys that can be differentiated, as patterns (i a link's or joint's index from 0).
const std::vector<std::string>& differentiableKeyPatterns();

/// `key` of the scenario `text` (with `overrides`), whose loaded form is `nominal`: its value (the
/// default of an optional key that is absent: no hub inertia, no damping, no payload). Throws
/// flexarm::InputError "SOURCE: sensitivities: KEY: ..." for a key that cannot be differentiated,
/// naming why (not a physical parameter, absent without a default, `auto`, a link given by
/// material for its EI).
DifferentiableKey differentiableKey(const ScenarioText& text,
                                    const std::vector<ScenarioOverride>& overrides,
                                    const Scenario& nominal, const std::string& key);

/// The relative size of the difference step of the sensitivity equations' parameter differences
/// (docs/model.md, "Sensitivities": their truncation error is of order its square).
inline constexpr double kSensitivityRelativeStep = 1e-4;

/// Runs the scenario (as runScenario(text.load(overrides))) with its sensitivities to `keys`:
/// result.sensitivity_keys and result.sensitivities hold d values / d key for every column. Bad
/// input (a key that cannot be differentiated, a key given twice) throws flexarm::InputError
/// before anything runs.
Result runWithSensitivities(const ScenarioText& text,
                            const std::vector<ScenarioOverride>& overrides,
                            const std::vector<std::string>& keys);

}  // namespace flexarm
