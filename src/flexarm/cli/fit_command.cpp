// `flexarm fit SCENARIO --data MEASURED.csv --parameters KEY,KEY -o DIR`: calibrate the scenario's
// physical parameters to measured data (docs/calibration.md). Writes DIR/fit.json, DIR/fitted.yaml,
// the fitted run's DIR/timeseries.csv and summary.json, and with Python DIR/fit.svg (measured
// against fitted); prints the fitted values, what they mean for a shaper, and what the data cannot
// separate. Bad input: exit 1 and nothing written. A fit that does not converge writes its last
// iterate and exits 1 saying why.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/calibration/fit.hpp"
#include "flexarm/cli/commands.hpp"
#include "flexarm/cli/installation.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm::cli {
namespace {

struct FitCommandOptions {
  std::string scenario;
  std::string data;
  std::string frequencies;
  std::vector<std::string> parameters;
  std::vector<std::string> sigma;  // COLUMN=VALUE
  std::string output;
  int max_iterations = 200;
  bool quiet = false;
  bool no_figure = false;
};

std::map<std::string, double> parseSigma(const std::vector<std::string>& given) {
  std::map<std::string, double> sigma;
  for (const std::string& entry : given) {
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw UsageError("--sigma " + entry + ": expected COLUMN=VALUE");
    }
    const std::optional<double> number = parseNumber(entry.substr(equals + 1));
    if (!number || !(*number > 0.0) || !std::isfinite(*number)) {
      throw UsageError("--sigma " + entry + ": expected a standard deviation > 0 after '='");
    }
    sigma[entry.substr(0, equals)] = *number;
  }
  return sigma;
}

void printReport(const FitReport& report, const std::filesystem::path& folder, std::ostream& out) {
  out << "flexarm fit: " << (report.converged ? "converged" : "NOT CONVERGED") << " after "
      << report.iterations << " iterations (" << report.runs << " evaluations, "
      << formatSignificant(report.compute_seconds, 3) << " s), " << report.measurements
      << " measurements\n";
  for (const FittedParameter& fitted : report.parameters) {
    out << "  " << fitted.key << " = " << formatSignificant(fitted.value, 6) << " +- "
        << (std::isfinite(fitted.std) ? formatSignificant(fitted.std, 2) : std::string("?"))
        << " (initially " << formatSignificant(fitted.initial, 6) << ")"
        << (fitted.at_bound ? " at its bound" : "") << "\n";
  }
  for (const auto& [name, rms] : report.residual_rms) {
    out << "  residual rms " << name << ": " << formatSignificant(rms, 3) << " (noise "
        << formatSignificant(report.sigma.at(name), 3)
        << (report.sigma_estimated.at(name) ? ", estimated" : ", given") << ")\n";
  }
  if (std::isfinite(report.fitted_first_frequency_hz)) {
    out << "  first closed-loop link mode at the start: "
        << formatSignificant(report.nominal_first_frequency_hz, 5) << " Hz nominal, "
        << formatSignificant(report.fitted_first_frequency_hz, 5) << " Hz fitted\n";
  }
  if (std::isfinite(report.residual_fitted_shaper)) {
    out << "  residual vibration on the fitted arm (tip, after the command rests): "
        << formatSignificant(report.residual_nominal_shaper * 1e3, 4)
        << " mm with the shaper of the nominal model, "
        << formatSignificant(report.residual_fitted_shaper * 1e3, 4)
        << " mm with fitted.yaml's (designed on the fitted arm)\n";
  }
  for (const IdentifiedCombination& combination : report.unidentified) {
    out << "  not separable: " << combination.text << "\n";
  }
  out << "  outputs: " << (folder / "fit.json").string() << ", "
      << (folder / "fitted.yaml").string() << "\n";
}

}  // namespace

void registerFitCommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "fit", "Calibrate a scenario's physical parameters to measured data (docs/calibration.md)");
  auto options = std::make_shared<FitCommandOptions>();
  command->add_option("scenario", options->scenario, "The experiment as it was run (YAML)")
      ->required();
  command->add_option("--data", options->data,
                      "Measured time series: CSV with a t column and timeseries.csv columns");
  command->add_option("--frequencies", options->frequencies,
                      "Measured natural frequencies: CSV (docs/calibration.md)");
  command
      ->add_option("--parameters", options->parameters,
                   "Scenario keys to fit, comma-separated (arm.links[0].flexural_rigidity, ...)")
      ->delimiter(',')
      ->required();
  command
      ->add_option("--sigma", options->sigma,
                   "A column's noise, COLUMN=VALUE in its unit (repeatable); else estimated")
      ->delimiter(',');
  command
      ->add_option("--max-iterations", options->max_iterations,
                   "Levenberg-Marquardt iterations at most (default 200)")
      ->check(CLI::Range(1, 10000));
  command->add_option("-o,--output", options->output, "Output folder (created if missing)")
      ->required();
  command->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  command->add_flag("--no-figure", options->no_figure, "Do not draw DIR/fit.svg");
  command->callback([options]() {
    if (options->data.empty() && options->frequencies.empty()) {
      throw UsageError("fit: expected --data MEASURED.csv, --frequencies FILE or both");
    }
    const ScenarioText text(readFileCapped(options->scenario, "scenario file", "scenario"),
                            options->scenario);
    std::optional<MeasuredSeries> series;
    if (!options->data.empty()) {
      series = readMeasuredSeries(options->data);
    }
    std::optional<std::vector<MeasuredFrequency>> frequencies;
    if (!options->frequencies.empty()) {
      frequencies = readMeasuredFrequencies(options->frequencies, text.load({}));
    }
    FitOptions fit;
    fit.parameters = options->parameters;
    fit.sigma = parseSigma(options->sigma);
    fit.max_iterations = options->max_iterations;
    const FitReport report = fitScenario(text, {}, series ? &*series : nullptr,
                                         frequencies ? &*frequencies : nullptr, fit);
    const std::filesystem::path folder(options->output);
    if (report.fitted_run) {
      writeOutputs(*report.fitted_run, folder);
    } else {
      std::error_code error;
      std::filesystem::create_directories(folder, error);
      if (error) {
        throw InputError(folder.string() + ": cannot create the output folder: " + error.message());
      }
    }
    io::writeFileAtomically(folder / "fitted.yaml", report.fitted_yaml);
    io::writeFileAtomically(
        folder / "fit.json",
        fitJson(report, options->scenario,
                series ? std::filesystem::absolute(options->data).string() : std::string()));
    if (series && !options->no_figure) {
      const std::string failed = runPythonModule("flexarm.figures.fit", {folder.string()});
      if (!failed.empty()) {
        std::cerr << "flexarm: warning: fit.svg not drawn: " << failed << "\n";
      }
    }
    if (!options->quiet || !report.converged) {
      printReport(report, folder, std::cout);
    }
    if (!report.converged) {
      throw InputError(options->scenario + ": fit: " + report.message +
                       "; the last iterate is in " + (folder / "fit.json").string());
    }
  });
}

}  // namespace flexarm::cli
