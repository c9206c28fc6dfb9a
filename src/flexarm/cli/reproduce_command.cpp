// `flexarm reproduce -o DIR`: every study of the data folder's scenarios/studies/, into
// DIR/<study>/, DIR/report.md, and, with the Python package, the figures and DIR/report.html.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "flexarm/cli/commands.hpp"
#include "flexarm/cli/installation.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/studies/study.hpp"

namespace flexarm::cli {
namespace {

namespace fs = std::filesystem;

// report.md, report.html and the figures are the Python package's work (python/flexarm/report:
// one renderer of the studies' study.json), run by the interpreter that imports it. Returns an
// empty string on success, else why it could not run or failed.
std::string writeReport(const fs::path& output, bool figures) {
  std::vector<std::string> arguments{output.string()};
  if (!figures) {
    arguments.emplace_back("--no-figures");
  }
  return runPythonModule("flexarm.report", arguments);
}

}  // namespace

void registerReproduceCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "reproduce", "Run every study of the paper (and beyond) and write a report");
  auto options = std::make_shared<ReproduceOptions>();
  auto output = std::make_shared<std::string>();
  auto data = std::make_shared<std::string>();
  auto only = std::make_shared<std::vector<std::string>>();
  auto no_figures = std::make_shared<bool>(false);
  command->add_option("-o,--output", *output, "Output folder (created if missing)")->required();
  command->add_option("--only", *only, "Run only these studies (comma-separated names)")
      ->delimiter(',');
  command->add_option("--threads", options->threads, "Runs at a time (default: all cores)");
  command->add_option("--data", *data,
                      "The data folder holding scenarios/studies/ (default: $FLEXARM_DATA_DIR, "
                      "else share/flexarm beside this program)");
  command->add_flag("--no-figures", *no_figures,
                    "Write report.md and report.html with the tables alone (no figures)");
  command->callback([=]() {
    options->output = *output;
    options->only = *only;
    options->data = dataDirectory(*data);
    // A misspelt study is a usage error naming the studies there are (not an empty report).
    const std::vector<std::string> names = studyNames(options->data / "scenarios" / "studies");
    for (const std::string& name : options->only) {
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string known;
        for (const std::string& study : names) {
          known += (known.empty() ? "" : ", ") + study;
        }
        std::string message = "--only: unknown study '";
        message.append(name).append("', expected one of: ").append(known);
        throw UsageError(message);
      }
    }
    // Optimize studies' cases are solved as `flexarm optimize` solves a scenario.
    options->optimizer = [](const fs::path& scenario,
                            const std::vector<ScenarioOverride>& overrides,
                            const fs::path& folder) {
      const std::string failed =
          runOptimizer(scenario.string(), folder.string(), overrides, {"-q", "--no-figure"});
      if (!failed.empty()) {
        throw InputError(scenario.string() + ": flexarm optimize " + failed);
      }
    };
    std::cout << "flexarm reproduce: studies from "
              << (options->data / "scenarios" / "studies").string() << "\n";
    const ReproduceResult result = reproduce(*options, std::cout);
    std::cout << "flexarm reproduce: " << result.runs << " runs in " << std::setprecision(3)
              << result.seconds << " s; each study's numbers in DIR/<study>/study.json\n";
    const std::string report = writeReport(options->output, !*no_figures);
    if (!report.empty()) {
      throw InputError("the report (report.md, report.html) " + report + "; the runs are in " +
                       options->output.string());
    }
    std::cout << "flexarm reproduce: " << (*no_figures ? "tables" : "figures and report") << " in "
              << (options->output / "report.html").string() << " and "
              << (options->output / "report.md").string() << "\n";
    if (result.failed > 0) {
      throw InputError(std::to_string(result.failed) + " of the runs failed (see the lines above)");
    }
  });
}

}  // namespace flexarm::cli
