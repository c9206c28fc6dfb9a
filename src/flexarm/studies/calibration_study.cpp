#include "flexarm/studies/calibration_study.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "flexarm/calibration/fit.hpp"
#include "flexarm/calibration/sensitivity_runs.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/io/csv.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/json_number.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/pipeline/run.hpp"

namespace flexarm {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

ordered_json number(double value) {
  return numberOrNull(value);
}

// Gaussian draws from a seeded 64-bit Mersenne twister by Box–Muller: the same numbers on every
// platform (the standard library's distributions are not specified to the bit).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : generator_(seed) {}
  double operator()() {
    if (spare_) {
      spare_ = false;
      return second_;
    }
    const auto uniform = [this] {
      // 53 random bits in (0, 1).
      return (static_cast<double>(generator_() >> 11) + 0.5) * 0x1.0p-53;
    };
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    const double angle = 2.0 * std::numbers::pi * uniform();
    second_ = radius * std::sin(angle);
    spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  std::mt19937_64 generator_;
  bool spare_ = false;
  double second_ = 0.0;
};

std::string keysText(const std::vector<std::string>& keys) {
  std::string text;
  for (const std::string& key : keys) {
    text += (text.empty() ? "" : ", ") + key;
  }
  return text;
}

// The Table 1 part: every measured row beside the stated arm's value and each fit's.
ordered_json frequencyTables(const CalibrationSpec& spec, const fs::path& folder) {
  const std::string text_source = spec.scenario.string();
  const ScenarioText text(readFileCapped(spec.scenario, "scenario file", "scenario"), text_source);
  const Scenario stated = text.load({});
  const std::vector<MeasuredFrequency> measured =
      readMeasuredFrequencies(spec.frequencies.string(), stated);
  ordered_json rows_table;
  rows_table["title"] = "The measured frequencies beside the stated arm and the fitted ones [Hz]";
  rows_table["columns"] = {"payload [g]", "configuration", "measured", "stated arm"};
  ordered_json fits_table;
  fits_table["title"] = "The fits of the measured frequencies";
  fits_table["columns"] = {"fit",
                           "rows fitted",
                           "fitted ± std (÷ stated)",
                           "rms residual [Hz]",
                           "largest residual [Hz]",
                           "what the data cannot separate"};
  fits_table["rows"] = ordered_json::array();
  std::vector<std::vector<double>> fitted_values(measured.size());
  for (std::size_t f = 0; f < spec.fits.size(); ++f) {
    const FrequencyFitSpec& fit = spec.fits[f];
    rows_table["columns"].push_back(fit.label);
    std::vector<MeasuredFrequency> rows;
    for (const MeasuredFrequency& row : measured) {
      const double payload = row.payload.value_or(stated.arm.payload.mass);
      if (fit.payloads.empty() ||
          std::any_of(fit.payloads.begin(), fit.payloads.end(),
                      [&](double p) { return std::abs(p - payload) < 1e-12; })) {
        rows.push_back(row);
      }
    }
    FitOptions options;
    options.parameters = fit.parameters;
    const FitReport report = fitScenario(text, {}, nullptr, &rows, options);
    const fs::path fit_folder = folder / ("fit_" + std::to_string(f + 1));
    fs::create_directories(fit_folder);
    io::writeFileAtomically(fit_folder / "fit.json", fitJson(report, text_source));
    io::writeFileAtomically(fit_folder / "fitted.yaml", report.fitted_yaml);
    // The fitted arm's value at every measured row (those not fitted too).
    std::vector<ScenarioOverride> fitted_keys;
    std::string values;
    for (const FittedParameter& parameter : report.parameters) {
      fitted_keys.push_back({parameter.key, formatShortest(parameter.value)});
      values += (values.empty() ? "" : "; ") + parameter.key + " " +
                formatSignificant(parameter.value, 4) + " ± " +
                (std::isfinite(parameter.std) ? formatSignificant(parameter.std, 2) : "?") +
                " (÷ " + formatSignificant(parameter.value / parameter.initial, 4) + ")";
    }
    const Scenario fitted = text.load(fitted_keys);
    double largest = 0.0;
    for (std::size_t r = 0; r < measured.size(); ++r) {
      fitted_values[r].push_back(naturalFrequency(fitted, measured[r]));
    }
    for (const FrequencyResidual& residual : report.frequencies) {
      largest = std::max(largest, std::abs(residual.model_hz - residual.measured_hz));
    }
    std::string separable;
    for (const IdentifiedCombination& combination : report.unidentified) {
      separable += (separable.empty() ? "" : "; ") + combination.text;
    }
    for (const FittedParameter& parameter : report.parameters) {
      if (parameter.at_bound) {
        separable += (separable.empty() ? "" : "; ") + parameter.key + " held at its bound";
      }
    }
    fits_table["rows"].push_back(
        {fit.label,
         fit.payloads.empty() ? std::string("all ") + std::to_string(rows.size())
                              : std::to_string(rows.size()),
         values, number(report.residual_rms.at("frequency_hz")), number(largest),
         separable.empty() ? std::string("nothing: each is determined") : separable});
  }
  rows_table["rows"] = ordered_json::array();
  for (std::size_t r = 0; r < measured.size(); ++r) {
    const MeasuredFrequency& row = measured[r];
    ordered_json cells = {row.payload.value_or(stated.arm.payload.mass) * 1e3,
                          row.label.empty() ? "line " + std::to_string(row.line) : row.label,
                          row.frequency_hz, number(naturalFrequency(stated, row))};
    for (double value : fitted_values[r]) {
      cells.push_back(number(value));
    }
    rows_table["rows"].push_back(cells);
  }
  return {rows_table, fits_table};
}

// The synthetic experiment: the true arm under the nominal scenario's command, read with noise,
// fitted from the nominal; its parameters against the truth; what it does for the shaper.
ordered_json experimentTables(const ExperimentSpec& spec, const fs::path& folder) {
  const std::string source = spec.scenario.string();
  const ScenarioText text(readFileCapped(spec.scenario, "scenario file", "scenario"), source);
  const Scenario nominal = text.load({});
  const Scenario truth = text.load(spec.truth);
  const RunPlan nominal_plan(nominal);
  const RunPlan truth_plan(truth, nominal_plan, HeldInputs::kCommandAndController);
  RunRecorder recorder(truth_plan.description(), RowStorage::kKeep);
  const Result truth_run = recorder.finish(truth_plan.simulate(recorder));
  if (!truth_run.summary.complete) {
    throw InputError(source + ": experiment.truth: the true arm's run does not complete (" +
                     truth_run.summary.message + ")");
  }
  // The readings: every `every`-th row of each sensor column, with noise.
  MeasuredSeries measured;
  measured.source = (folder / "measured.csv").string();
  measured.columns = spec.columns;
  const Eigen::Index rows = (truth_run.rows() - 1) / spec.every + 1;
  measured.t.resize(rows);
  measured.values.resize(rows, static_cast<Eigen::Index>(spec.columns.size()));
  Gaussian gaussian(spec.seed);
  for (std::size_t c = 0; c < spec.columns.size(); ++c) {
    Eigen::VectorXd clean;
    try {
      clean = truth_run.columnValues(spec.columns[c]);
    } catch (const std::out_of_range&) {
      throw InputError(source + ": experiment.columns: " + spec.columns[c] +
                       ": expected a column of the run's timeseries.csv");
    }
    const double rms = std::sqrt(clean.squaredNorm() / static_cast<double>(clean.size()));
    for (Eigen::Index r = 0; r < rows; ++r) {
      measured.values(r, static_cast<Eigen::Index>(c)) =
          clean(r * spec.every) + spec.noise * rms * gaussian();
    }
  }
  for (Eigen::Index r = 0; r < rows; ++r) {
    measured.t(r) = truth_run.values(r * spec.every, 0);
  }
  fs::create_directories(folder);
  {
    std::vector<std::string> header{"t"};
    header.insert(header.end(), spec.columns.begin(), spec.columns.end());
    Result::Rows table(rows, static_cast<Eigen::Index>(header.size()));
    table.col(0) = measured.t;
    table.rightCols(static_cast<Eigen::Index>(spec.columns.size())) = measured.values;
    io::AtomicFile file(folder / "measured.csv");
    io::writeCsv(file.stream(), header, table.data(), static_cast<std::size_t>(rows));
    file.commit();
  }
  FitOptions options;
  options.parameters = spec.parameters;
  const FitReport report = fitScenario(text, {}, &measured, nullptr, options);
  io::writeFileAtomically(folder / "fit.json",
                          fitJson(report, source, fs::absolute(folder / "measured.csv").string()));
  io::writeFileAtomically(folder / "fitted.yaml", report.fitted_yaml);
  writeOutputs(*report.fitted_run, folder);

  ordered_json parameters;
  parameters["title"] =
      "A synthetic experiment fitted back: the arm on the bench, the scenario's "
      "values, and what the fit found";
  parameters["columns"] = {"parameter",          "truth",
                           "scenario (initial)", "fitted",
                           "standard deviation", "(fitted − truth) ÷ std"};
  parameters["rows"] = ordered_json::array();
  for (const FittedParameter& fitted : report.parameters) {
    const double true_value = text.number(fitted.key, spec.truth).value_or(fitted.initial);
    parameters["rows"].push_back({fitted.key, true_value, fitted.initial, fitted.value,
                                  number(fitted.std),
                                  number((fitted.value - true_value) / fitted.std)});
  }
  std::ostringstream note;
  note << report.measurements << " readings (" << keysText(spec.columns) << ", every " << spec.every
       << " output rows, Gaussian noise of " << formatSignificant(100 * spec.noise, 3)
       << " % of each column's RMS); " << report.iterations << " iterations, "
       << formatSignificant(report.compute_seconds, 3) << " s; "
       << (report.converged ? "converged" : "NOT converged: " + report.message) << ".";
  parameters["note"] = note.str();

  // What the calibration does for the shaper, on the true arm: the command the nominal model
  // shaped (as run), the one the fitted model shapes (fitted.yaml), and the one the truth's own
  // modes would give.
  const auto residual_on_truth = [&](const RunPlan& plan) {
    return residualTipMotion(RunPlan(truth, plan, HeldInputs::kCommandAndController));
  };
  const Scenario fitted = parseScenario(report.fitted_yaml, "fitted.yaml");
  const RunPlan fitted_plan(fitted);
  const RunPlan truth_own(truth);
  ordered_json shaper;
  shaper["title"] = "The calibrated arm and its shaper";
  shaper["columns"] = {"model", "first closed-loop link mode at the start [Hz]",
                       "the shaper's frequency at the start [Hz]",
                       "residual tip motion on the true arm [mm]"};
  shaper["rows"] = ordered_json::array();
  for (const auto& [label, plan] :
       {std::pair<const char*, const RunPlan*>{"the scenario (nominal): the command as run",
                                               &nominal_plan},
        std::pair<const char*, const RunPlan*>{"fitted.yaml: its shaper follows the fitted arm",
                                               &fitted_plan},
        std::pair<const char*, const RunPlan*>{"the truth's own modes (unknowable)", &truth_own}}) {
    shaper["rows"].push_back(
        {label, number(firstLinkModeHz(*plan)),
         plan->shaper().active() ? number(plan->shaper().frequency_hz) : ordered_json(nullptr),
         number(1e3 * residual_on_truth(*plan))});
  }
  return {parameters, shaper};
}

}  // namespace

ordered_json calibrationStudy(const StudySpec& study, const fs::path& folder) {
  fs::create_directories(folder);
  ordered_json tables = frequencyTables(study.calibration, folder);
  for (const ExperimentSpec& experiment : study.calibration.experiments) {
    for (const ordered_json& table : experimentTables(experiment, folder / "experiment")) {
      tables.push_back(table);
    }
  }
  return tables;
}

}  // namespace flexarm
