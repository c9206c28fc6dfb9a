#pragma once
// Each subcommand of `flexarm` registers itself on the application here. A subcommand's callback
// throws flexarm::InputError for bad input (exit 1) and flexarm::UsageError for a usage error
// (exit 2); main() turns those into one line on stderr.

#include <string>
#include <vector>

#include "flexarm/io/overrides.hpp"

namespace CLI {
class App;
}

namespace flexarm::cli {

void registerRunCommand(CLI::App& app);
void registerModesCommand(CLI::App& app);
void registerShaperCommand(CLI::App& app);
void registerReproduceCommand(CLI::App& app);
void registerSweepCommand(CLI::App& app);
void registerOutputsCommand(CLI::App& app);
void registerFitCommand(CLI::App& app);
void registerOptimizeCommand(CLI::App& app);

/// `flexarm optimize SCENARIO -o OUTPUT` with the overrides (as --set KEY=VALUE) and `flags`
/// (-q, --no-figure): the Python package's optimiser (python/flexarm/_optimize.py). Returns an
/// empty string on success, else runPythonModule's reason ("failed: ..." once the optimiser has
/// printed its own one line).
std::string runOptimizer(const std::string& scenario, const std::string& output,
                         const std::vector<ScenarioOverride>& overrides,
                         const std::vector<std::string>& flags);

}  // namespace flexarm::cli
