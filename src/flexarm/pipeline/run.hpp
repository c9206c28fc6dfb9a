#pragma once
// One run from top to bottom, data flowing one way:
//   scenario -> RunPlan (model, command, controller) -> simulate, its rows into a RunRecorder
//   (derived rows and figures of merit, in one pass as they come) -> Result -> writers.
// `flexarm run`, `flexarm reproduce`, sweeps and the Python package all go through here.

#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {

/// A controller of one's own for a scenario's run, built on the run's model and command (both of
/// which outlive it).
using ControllerFactory =
    std::function<std::unique_ptr<Controller>(const Model& model, const Command& command)>;

/// Simulates a scenario in memory: its rows and figures (only the figures with
/// RowStorage::kFiguresOnly, as a sweep needs). Bad input throws flexarm::InputError before
/// anything is simulated; a run that diverges or whose integrator fails returns with
/// summary.complete false and the rows up to then.
Result runScenario(const Scenario& scenario, RowStorage storage = RowStorage::kKeep);

/// The same with a controller of one's own in place of the scenario's law (pipeline/plan.hpp's
/// start's equilibrium is then that law's; the scenario's control block still describes the law an
/// `auto` shaper and the warnings analyse).
Result runScenario(const Scenario& scenario, const ControllerFactory& controller,
                   RowStorage storage = RowStorage::kKeep);

/// Loads (with overrides), validates and simulates a scenario file.
Result runScenarioFile(const std::string& scenario_path,
                       const std::vector<ScenarioOverride>& overrides = {});

/// Writes FOLDER/timeseries.csv and FOLDER/summary.json (creating FOLDER), each whole or not at
/// all. Throws flexarm::InputError naming the file if it cannot.
void writeOutputs(const Result& result, const std::filesystem::path& folder);

/// A few human-readable lines about the run and where its outputs are.
void printRunReport(const Result& result, const std::filesystem::path& folder, std::ostream& out);

}  // namespace flexarm
