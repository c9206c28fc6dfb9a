// `flexarm run SCENARIO -o DIR`: simulate a scenario, write DIR/timeseries.csv and
// DIR/summary.json, print a summary; each warning about the run goes to stderr as one
// "flexarm: warning: FILE: ..." line (with --strict it is an error, and nothing is written).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "flexarm/cli/commands.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm::cli {

void registerRunCommand(CLI::App& app) {
  auto* command = app.add_subcommand("run", "Simulate a scenario and write its outputs");
  auto scenario = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  command->add_option("scenario", *scenario, "Scenario file (YAML, keys in docs/interface.md)")
      ->required();
  command->add_option("-o,--output", *output, "Output folder (created if missing)")->required();
  command->add_flag("-q,--quiet", *quiet, "Print nothing on success");
  auto strict = std::make_shared<bool>(false);
  command->add_flag("--strict", *strict, "Make each warning an error (exit 1, nothing written)");
  command->callback([scenario, output, quiet, strict]() {
    const Result result = runScenarioFile(*scenario);
    if (*strict && !result.summary.warnings.empty()) {
      throw InputError(*scenario + ": " + result.summary.warnings.front() + " (--strict)");
    }
    for (const std::string& warning : result.summary.warnings) {
      std::cerr << "flexarm: warning: " << *scenario << ": " << warning << "\n";
    }
    writeOutputs(result, *output);
    if (!*quiet) {
      printRunReport(result, *output, std::cout);
    }
    if (!result.summary.complete) {
      throw InputError(*scenario + ": " + result.summary.message + "; the rows up to then are in " +
                       (std::filesystem::path(*output) / "timeseries.csv").string());
    }
  });
}

}  // namespace flexarm::cli
