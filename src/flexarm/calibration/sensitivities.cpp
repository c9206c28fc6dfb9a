#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/calibration/sensitivity_runs.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm {
namespace {

// What a key's name says of it: its kind, its range, the default of an optional key, and which of
// the arm's scales is typical of it.
enum class Scale { kMass, kInertia, kDamping, kGain, kGravity, kOwn };
struct KeyRule {
  const char* name;  // the last part of the key (after "arm.links[i].", "arm.payload.", ...)
  ParameterKind kind;
  bool lower_open;               // > 0, not >= 0
  bool below_one;                // a damping ratio: < 1
  std::optional<double> absent;  // the value when the key is not given
  Scale scale;
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

const std::vector<std::string> kPatterns = {"arm.links[i].flexural_rigidity",
                                            "arm.links[i].mass_per_length",
                                            "arm.links[i].youngs_modulus",
                                            "arm.links[i].density",
                                            "arm.links[i].length",
                                            "arm.links[i].hub_inertia",
                                            "arm.links[i].modal_damping",
                                            "arm.links[i].tip_mass.mass",
                                            "arm.links[i].tip_mass.inertia",
                                            "arm.payload.mass",
                                            "arm.payload.inertia",
                                            "arm.gravity",
                                            "control.kp[i]",
                                            "control.kd[i]",
                                            "control.deflection_gain[i]",
                                            "control.deflection_rate_gain[i]",
                                            "shaper.frequency",
                                            "shaper.damping"};

// The rule for a key, or none. Link and joint indices are checked against the scenario.
std::optional<KeyRule> ruleFor(const std::string& key, const Scenario& scenario) {
  const auto links = static_cast<std::size_t>(scenario.arm.links.size());
  // "PREFIX[i]REST" with i < count: REST, or none.
  const auto indexed = [&](const std::string& prefix) -> std::optional<std::string> {
    if (key.rfind(prefix + "[", 0) != 0) {
      return std::nullopt;
    }
    const std::size_t close = key.find(']', prefix.size());
    if (close == std::string::npos) {
      return std::nullopt;
    }
    const std::string digits = key.substr(prefix.size() + 1, close - prefix.size() - 1);
    if (digits.empty() || digits.size() > 4 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        std::stoul(digits) >= links) {
      return std::nullopt;
    }
    return key.substr(close + 1);
  };
  if (const auto rest = indexed("arm.links")) {
    static const std::array<KeyRule, 9> kLinkRules{{
        {".flexural_rigidity", ParameterKind::kArm, true, false, std::nullopt, Scale::kOwn},
        {".mass_per_length", ParameterKind::kArm, true, false, std::nullopt, Scale::kOwn},
        {".youngs_modulus", ParameterKind::kArm, true, false, std::nullopt, Scale::kOwn},
        {".density", ParameterKind::kArm, true, false, std::nullopt, Scale::kOwn},
        {".length", ParameterKind::kArm, true, false, std::nullopt, Scale::kOwn},
        {".hub_inertia", ParameterKind::kArm, false, false, 0.0, Scale::kInertia},
        {".modal_damping", ParameterKind::kArm, false, true, 0.0, Scale::kDamping},
        {".tip_mass.mass", ParameterKind::kArm, false, false, 0.0, Scale::kMass},
        {".tip_mass.inertia", ParameterKind::kArm, false, false, 0.0, Scale::kInertia},
    }};
    for (const KeyRule& rule : kLinkRules) {
      if (*rest == rule.name) {
        return rule;
      }
    }
    return std::nullopt;
  }
  for (const char* gain :
       {"control.kp", "control.kd", "control.deflection_gain", "control.deflection_rate_gain"}) {
    if (const auto rest = indexed(gain); rest && rest->empty()) {
      return KeyRule{gain, ParameterKind::kControl, false, false, std::nullopt, Scale::kOwn};
    }
  }
  static const std::array<std::pair<const char*, KeyRule>, 5> kFixed{{
      {"arm.payload.mass", {"mass", ParameterKind::kArm, false, false, 0.0, Scale::kMass}},
      {"arm.payload.inertia", {"inertia", ParameterKind::kArm, false, false, 0.0, Scale::kInertia}},
      {"arm.gravity", {"gravity", ParameterKind::kArm, false, false, 0.0, Scale::kGravity}},
      {"shaper.frequency",
       {"frequency", ParameterKind::kShaper, true, false, std::nullopt, Scale::kOwn}},
      {"shaper.damping",
       {"damping", ParameterKind::kShaper, false, true, std::nullopt, Scale::kOwn}},
  }};
  for (const auto& [name, rule] : kFixed) {
    if (key == name) {
      return rule;
    }
  }
  return std::nullopt;
}

// The arm's own scales, for a key whose value is zero.
double typicalScale(Scale scale, const Scenario& scenario) {
  double mass = scenario.arm.payload.mass;
  double length = 0.0;
  for (const LinkParameters& link : scenario.arm.links) {
    mass += link.mass_per_length * link.length + link.tip_mass;
    length += link.length;
  }
  switch (scale) {
    case Scale::kMass:
      return mass;
    case Scale::kInertia:
      return mass * length * length / 3.0;
    case Scale::kDamping:
      return 0.01;
    case Scale::kGravity:
      return 9.81;
    case Scale::kGain:
    case Scale::kOwn:
      return 1.0;
  }
  return 1.0;
}

[[noreturn]] void refuse(const ScenarioText& text, const std::string& key, const std::string& why) {
  throw InputError(text.source() + ": sensitivities: " + key + ": " + why);
}

std::string patternList() {
  std::string list;
  for (const std::string& pattern : kPatterns) {
    list += (list.empty() ? "" : ", ") + pattern;
  }
  return list;
}

}  // namespace

const std::vector<std::string>& differentiableKeyPatterns() {
  return kPatterns;
}

DifferentiableKey differentiableKey(const ScenarioText& text,
                                    const std::vector<ScenarioOverride>& overrides,
                                    const Scenario& nominal, const std::string& key) {
  const std::optional<KeyRule> rule = ruleFor(key, nominal);
  if (!rule) {
    refuse(text, key,
           "expected a physical parameter of the scenario that a run can be differentiated by (" +
               patternList() + ", i an index from 0 of a link or joint the scenario has)");
  }
  std::optional<double> value;
  try {
    value = text.number(key, overrides);
  } catch (const InputError&) {
    if (key == "shaper.frequency" || key == "shaper.damping") {
      refuse(text, key,
             "expected a number to differentiate, got auto (the shaper follows the arm's modes; "
             "give the value it was designed for, or differentiate the arm's keys)");
    }
    refuse(text, key, "expected a number in the scenario");
  }
  if (!value) {
    const bool direct = key.ends_with(".flexural_rigidity") || key.ends_with(".mass_per_length");
    if (!rule->absent && direct) {
      refuse(text, key,
             "not in the scenario: the link is given by density, youngs_modulus and section "
             "(differentiate those), or is rigid");
    }
    if (!rule->absent) {
      refuse(text, key,
             "not in the scenario, and it has no default: give it a value to differentiate it");
    }
    value = rule->absent;
  }
  DifferentiableKey parameter;
  parameter.key = key;
  parameter.kind = rule->kind;
  parameter.value = *value;
  parameter.lower = 0.0;
  parameter.lower_open = rule->lower_open;
  parameter.upper = rule->below_one ? 1.0 : kInfinity;
  parameter.typical =
      parameter.value != 0.0 ? std::abs(parameter.value) : typicalScale(rule->scale, nominal);
  return parameter;
}

namespace {

// One key's two perturbed runs: their scenarios, plans and recorders, built in place.
struct PerturbedRuns {
  DifferentiableKey key;
  std::array<double, 2> offsets{1.0, -1.0};
  double step = 0.0;
  std::array<std::optional<Scenario>, 2> scenarios;
  std::array<std::unique_ptr<RunPlan>, 2> plans;
  std::array<std::unique_ptr<RunRecorder>, 2> recorders;
};

}  // namespace

// Central differences, or one-sided (second order) where p - h would leave the physical range
// (a zero mass or damping: the loader refuses a negative one).
DifferenceStep differenceStep(const DifferentiableKey& key, double value) {
  DifferenceStep difference;
  difference.step = kSensitivityRelativeStep * key.typical;
  if (!key.admits(value - difference.step)) {
    difference.offsets = {1.0, 2.0};
  } else if (!key.admits(value + difference.step)) {
    difference.offsets = {-1.0, -2.0};
  }
  return difference;
}

double residualTipMotion(const RunPlan& plan) {
  RunRecorder recorder(plan.description(), RowStorage::kFiguresOnly);
  const Result run = recorder.finish(plan.simulate(recorder));
  return run.summary.residual.measured ? run.summary.residual.max_tip_distance
                                       : std::numeric_limits<double>::quiet_NaN();
}

Result runWithSensitivities(const ScenarioText& text,
                            const std::vector<ScenarioOverride>& overrides,
                            const std::vector<std::string>& keys) {
  return runWithSensitivities(text, overrides, keys, nullptr);
}

Result runWithSensitivities(const ScenarioText& text,
                            const std::vector<ScenarioOverride>& overrides,
                            const std::vector<std::string>& keys, const RunPlan* experiment) {
  const auto begin = std::chrono::steady_clock::now();
  const Scenario scenario = text.load(overrides);
  std::vector<PerturbedRuns> perturbed(keys.size());
  for (std::size_t p = 0; p < keys.size(); ++p) {
    if (std::find(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(p), keys[p]) !=
        keys.begin() + static_cast<std::ptrdiff_t>(p)) {
      refuse(text, keys[p], "given twice");
    }
    perturbed[p].key = differentiableKey(text, overrides, scenario, keys[p]);
    const DifferenceStep difference = differenceStep(perturbed[p].key, perturbed[p].key.value);
    perturbed[p].step = difference.step;
    perturbed[p].offsets = difference.offsets;
  }
  // The nominal run: the scenario's own, or the arm at these values under the experiment's inputs
  // as far as the keys leave them (a shaper's key changes the command, a gain the law).
  std::optional<RunPlan> own;
  if (experiment == nullptr) {
    own.emplace(scenario);
  } else {
    const bool shaper = std::any_of(perturbed.begin(), perturbed.end(), [](const PerturbedRuns& r) {
      return r.key.kind == ParameterKind::kShaper;
    });
    const bool control =
        std::any_of(perturbed.begin(), perturbed.end(),
                    [](const PerturbedRuns& r) { return r.key.kind == ParameterKind::kControl; });
    if (shaper) {
      own.emplace(scenario);
    } else {
      own.emplace(scenario, *experiment,
                  control ? HeldInputs::kCommand : HeldInputs::kCommandAndController);
    }
  }
  const RunPlan& plan = *own;
  RunRecorder recorder(plan.description(), RowStorage::kKeep);
  std::vector<SensitivityParameter> parameters(keys.size());
  for (std::size_t p = 0; p < keys.size(); ++p) {
    PerturbedRuns& runs = perturbed[p];
    SensitivityParameter& parameter = parameters[p];
    parameter.offsets = runs.offsets;
    parameter.step = runs.step;
    parameter.scale = runs.key.typical;
    for (std::size_t k = 0; k < 2; ++k) {
      std::vector<ScenarioOverride> moved = overrides;
      moved.push_back({runs.key.key, formatShortest(runs.key.value + runs.offsets[k] * runs.step)});
      runs.scenarios[k] = text.load(moved);
      const HeldInputs held = runs.key.kind == ParameterKind::kControl
                                  ? HeldInputs::kCommand
                                  : HeldInputs::kCommandAndController;
      if (runs.key.kind == ParameterKind::kShaper) {
        runs.plans[k] = std::make_unique<RunPlan>(*runs.scenarios[k]);
      } else {
        runs.plans[k] = std::make_unique<RunPlan>(*runs.scenarios[k], plan, held);
      }
      runs.recorders[k] =
          std::make_unique<RunRecorder>(runs.plans[k]->description(), RowStorage::kKeep);
      PerturbedArm& arm = parameter.arms[k];
      arm.model = &runs.plans[k]->model();
      arm.controller = runs.plans[k]->controller();
      arm.motion = &runs.plans[k]->command();
      arm.q0 = runs.plans[k]->q0();
      arm.v0 = runs.plans[k]->v0();
      arm.sink = runs.recorders[k].get();
    }
    if (std::abs(runs.plans[0]->settings().duration - plan.settings().duration) > 1e-12 ||
        runs.plans[0]->settings().output_step != plan.settings().output_step) {
      refuse(text, runs.key.key,
             "changes the run's duration (the command's length sets it): give "
             "simulation.duration");
    }
  }
  const SimulationOutcome outcome = simulateWithSensitivities(
      plan.model(), plan.prescribed() ? nullptr : plan.controller(), &plan.command(), plan.q0(),
      plan.v0(), plan.settings(), recorder, parameters);
  Result result = recorder.finish(outcome);
  for (std::size_t p = 0; p < keys.size(); ++p) {
    const PerturbedRuns& runs = perturbed[p];
    const std::array<double, 2> weights = differenceWeights(runs.offsets, runs.step);
    std::array<Result, 2> moved;
    for (std::size_t k = 0; k < 2; ++k) {
      moved[k] = runs.recorders[k]->finish(outcome);
    }
    result.sensitivity_keys.push_back(keys[p]);
    result.sensitivities.emplace_back(weights[0] * (moved[0].values - result.values) +
                                      weights[1] * (moved[1].values - result.values));
  }
  result.summary.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace flexarm
