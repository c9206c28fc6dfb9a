// `flexarm optimize SCENARIO -o DIR`: the shortest timing of the scenario's path (or joint moves)
// under its optimize block's limits (docs/shaping.md, "Optimised timing"). The scenario is read
// and checked here; the constrained optimiser is SciPy's SLSQP, run by the Python package
// (python/flexarm/_optimize.py) on the C++ problem (optimize/timing_problem.hpp).
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "flexarm/cli/commands.hpp"
#include "flexarm/cli/installation.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/io/scenario.hpp"

namespace flexarm::cli {
namespace {

struct OptimizeCommandOptions {
  std::string scenario;
  std::string output;
  std::vector<std::string> set;
  bool quiet = false;
  bool no_figure = false;
};

}  // namespace

std::string runOptimizer(const std::string& scenario, const std::string& output,
                         const std::vector<ScenarioOverride>& overrides,
                         const std::vector<std::string>& flags) {
  std::vector<std::string> arguments{scenario, "-o", output};
  for (const ScenarioOverride& override : overrides) {
    arguments.emplace_back("--set");
    arguments.push_back(override.key + "=" + override.value);
  }
  arguments.insert(arguments.end(), flags.begin(), flags.end());
  return runPythonModule("flexarm._optimize_command", arguments);
}

void registerOptimizeCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "optimize",
      "The shortest motion along a scenario's path that meets its optimize block's limits");
  auto options = std::make_shared<OptimizeCommandOptions>();
  command->add_option("scenario", options->scenario, "Scenario file with an optimize block (YAML)")
      ->required();
  command->add_option("-o,--output", options->output, "Output folder (created if missing)")
      ->required();
  command->add_option("--set", options->set, "Override a scenario key, KEY=VALUE (repeatable)");
  command->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  command->add_flag("--no-figure", options->no_figure, "Do not draw DIR/optimize.svg");
  command->callback([options]() {
    // Bad input is reported here, in one line, before any optimisation starts.
    std::vector<ScenarioOverride> overrides;
    for (const std::string& item : options->set) {
      const std::size_t equals = item.find('=');
      if (equals == std::string::npos || equals == 0) {
        throw UsageError("optimize: --set " + item + ": expected KEY=VALUE");
      }
      overrides.push_back({item.substr(0, equals), item.substr(equals + 1)});
    }
    const ScenarioText text(readFileCapped(options->scenario, "scenario file", "scenario"),
                            options->scenario);
    if (!text.load(overrides).optimize) {
      throw InputError(options->scenario +
                       ": optimize: expected an optimize block (max_residual, max_torque, ...) "
                       "saying what the motion must meet");
    }
    std::vector<std::string> flags;
    if (options->quiet) {
      flags.emplace_back("-q");
    }
    if (options->no_figure) {
      flags.emplace_back("--no-figure");
    }
    const std::string failed = runOptimizer(options->scenario, options->output, overrides, flags);
    if (failed.rfind("failed:", 0) == 0) {
      // The optimiser printed its one line (the binding limit, say) and wrote nothing.
      std::exit(1);  // NOLINT(concurrency-mt-unsafe): the only thread, nothing left to unwind
    }
    if (!failed.empty()) {
      throw InputError("optimize " + failed);
    }
  });
}

}  // namespace flexarm::cli
