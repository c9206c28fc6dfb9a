// Bindings of a run's Result and of running scenarios in memory (flexarm.run, flexarm.Result wrap
// them in Python).

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "flexarm/calibration/fit.hpp"
#include "flexarm/calibration/sensitivities.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/figures.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/pipeline/run.hpp"

namespace py = pybind11;

namespace flexarm::python {
namespace {

// The rows as a read-only numpy array over the Result's own storage (no copy): `owner` is the
// Python object of the Result, which the array keeps alive.
py::array rowsView(const py::object& owner) {
  const auto& result = owner.cast<const Result&>();
  const auto rows = static_cast<py::ssize_t>(result.values.rows());
  const auto columns = static_cast<py::ssize_t>(result.values.cols());
  const auto size = static_cast<py::ssize_t>(sizeof(double));
  py::array view(py::dtype::of<double>(), {rows, columns}, {columns * size, size},
                 result.values.data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

}  // namespace

std::vector<ScenarioOverride> overridesFrom(
    const std::vector<std::pair<std::string, std::string>>& given) {
  std::vector<ScenarioOverride> overrides;
  overrides.reserve(given.size());
  for (const auto& [key, value] : given) {
    overrides.push_back({key, value});
  }
  return overrides;
}

void bindResult(py::module_& m) {
  py::class_<Result>(m, "NativeResult",
                     "A run's rows and figures as the C++ library holds them (flexarm.Result "
                     "wraps it).")
      .def_readonly("header", &Result::header, "timeseries.csv's columns, in order.")
      .def_property_readonly("values", &rowsView,
                             "The rows (rows, columns) as timeseries.csv has them: a read-only "
                             "view of the result's own storage.")
      .def_readonly("coordinate_names", &Result::coordinate_names)
      .def_readonly("joint_indices", &Result::joint_indices)
      .def_readonly("source", &Result::source)
      .def_readonly("sensitivity_keys", &Result::sensitivity_keys,
                    "The scenario keys differentiated (run(..., sensitivities=[...])).")
      .def(
          "sensitivity",
          [](const Result& r, const std::string& key, const std::string& column) {
            try {
              return r.sensitivity(key, column);
            } catch (const std::out_of_range& error) {
              throw py::key_error(error.what());
            }
          },
          py::arg("key"), py::arg("column"), "d COLUMN / d KEY at every row.")
      .def_property_readonly("summary_json", [](const Result& r) { return summaryJson(r.summary); })
      .def(
          "save",
          [](const Result& r, const std::string& folder) {
            py::gil_scoped_release release;
            writeOutputs(r, folder);
          },
          py::arg("folder"), "Writes FOLDER/timeseries.csv and FOLDER/summary.json.");

  m.def(
      "outputs",
      [] {
        py::list out;
        for (const OutputDescription& output : outputDescriptions()) {
          py::list places;
          for (const auto& [flag, name] :
               {std::pair{kInTimeseries, "timeseries"}, std::pair{kInSummary, "summary"},
                std::pair{kInSweep, "sweep"}}) {
            if ((output.places & flag) != 0U) {
              places.append(name);
            }
          }
          py::dict entry;
          entry["name"] = std::string(output.name);
          entry["unit"] = std::string(output.unit);
          entry["description"] = std::string(output.description);
          entry["in"] = places;
          out.append(entry);
        }
        return out;
      },
      "Every output flexarm declares, as `flexarm outputs --json` prints them: a list of dicts "
      "with name (its index placeholders {link}, {joint}, {mode}, {segment}, {station}), unit, "
      "description and in (timeseries, summary, sweep).");
  m.def(
      "_run_scenario_file",
      [](const std::string& path, const std::vector<std::pair<std::string, std::string>>& given) {
        const std::vector<ScenarioOverride> overrides = overridesFrom(given);
        py::gil_scoped_release release;
        return runScenarioFile(path, overrides);
      },
      py::arg("path"), py::arg("overrides"));
  m.def(
      "_run_scenario_text",
      [](const std::string& text, const std::string& source,
         const std::vector<std::pair<std::string, std::string>>& given) {
        const std::vector<ScenarioOverride> overrides = overridesFrom(given);
        py::gil_scoped_release release;
        return runScenario(parseScenario(text, source, overrides));
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"));
  m.def(
      "_run_with_sensitivities",
      [](const std::string& text, const std::string& source,
         const std::vector<std::pair<std::string, std::string>>& given,
         const std::vector<std::string>& keys) {
        const std::vector<ScenarioOverride> overrides = overridesFrom(given);
        py::gil_scoped_release release;
        return runWithSensitivities(ScenarioText(text, source), overrides, keys);
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"), py::arg("keys"));
  m.def(
      "_read_text_file",
      [](const std::string& path, const std::string& kind) {
        return readFileCapped(path, kind, kind, kMaxDataFileBytes);
      },
      py::arg("path"), py::arg("kind"));
  m.def(
      "_fit",
      [](const std::string& text, const std::string& source,
         const std::vector<std::pair<std::string, std::string>>& given,
         const std::vector<std::string>& parameters, const std::string& data_text,
         const std::string& data_source, const std::string& frequencies_text,
         const std::string& frequencies_source, const std::map<std::string, double>& sigma,
         int max_iterations) {
        const std::vector<ScenarioOverride> overrides = overridesFrom(given);
        py::gil_scoped_release release;
        const ScenarioText scenario(text, source);
        std::optional<MeasuredSeries> series;
        if (!data_text.empty()) {
          series = parseMeasuredSeries(data_text, data_source);
        }
        std::optional<std::vector<MeasuredFrequency>> frequencies;
        if (!frequencies_text.empty()) {
          frequencies = parseMeasuredFrequencies(frequencies_text, frequencies_source,
                                                 scenario.load(overrides));
        }
        FitOptions options;
        options.parameters = parameters;
        options.sigma = sigma;
        options.max_iterations = max_iterations;
        FitReport report = fitScenario(scenario, overrides, series ? &*series : nullptr,
                                       frequencies ? &*frequencies : nullptr, options);
        std::string json = fitJson(report, source, series ? data_source : std::string());
        std::optional<Result> run = std::move(report.fitted_run);
        return std::make_tuple(json, report.fitted_yaml, std::move(run));
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"), py::arg("parameters"),
      py::arg("data_text"), py::arg("data_source"), py::arg("frequencies_text"),
      py::arg("frequencies_source"), py::arg("sigma"), py::arg("max_iterations"));
}

}  // namespace flexarm::python
