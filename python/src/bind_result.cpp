// Bindings of a run's Result and of running scenarios in memory (flexarm.run, flexarm.Result wrap
// them in Python).

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/pipeline/run.hpp"

namespace py = pybind11;

namespace flexarm::python {
namespace {

using Rows = Result::Rows;

// A copy of a matrix as a numpy array; None for an empty one (a column group the run has not).
py::object array(const Rows& rows) {
  if (rows.cols() == 0) {
    return py::none();
  }
  return py::cast(Eigen::MatrixXd(rows));
}

std::vector<ScenarioOverride> overridesFrom(
    const std::vector<std::pair<std::string, std::string>>& given) {
  std::vector<ScenarioOverride> overrides;
  for (const auto& [key, value] : given) {
    overrides.push_back({key, value});
  }
  return overrides;
}

}  // namespace

void bindResult(py::module_& m) {
  py::class_<Result>(m, "NativeResult",
                     "A run's rows and figures as the C++ library holds them (flexarm.Result "
                     "wraps it).")
      .def_property_readonly("t", [](const Result& r) { return Eigen::VectorXd(r.t); })
      .def_property_readonly("q", [](const Result& r) { return array(r.q); })
      .def_property_readonly("v", [](const Result& r) { return array(r.v); })
      .def_property_readonly("torques", [](const Result& r) { return array(r.torques); })
      .def_property_readonly("tip", [](const Result& r) { return array(r.tip); })
      .def_property_readonly("tip_deflection",
                             [](const Result& r) { return array(r.tip_deflection); })
      .def_property_readonly("theta_ref", [](const Result& r) { return array(r.theta_ref); })
      .def_property_readonly("tip_ref", [](const Result& r) { return array(r.tip_ref); })
      .def_readonly("coordinate_names", &Result::coordinate_names)
      .def_readonly("joint_indices", &Result::joint_indices)
      .def_readonly("source", &Result::source)
      .def_property_readonly("summary_json", [](const Result& r) { return summaryJson(r.summary); })
      .def(
          "table",
          [](const Result& r) {
            Table table = timeseriesTable(r);
            return py::make_tuple(table.header, Eigen::MatrixXd(table.values));
          },
          "(header, values): timeseries.csv's columns and their values (rows, columns).")
      .def(
          "save",
          [](const Result& r, const std::string& folder) {
            py::gil_scoped_release release;
            writeOutputs(r, folder);
          },
          py::arg("folder"), "Writes FOLDER/timeseries.csv and FOLDER/summary.json.");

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
}

}  // namespace flexarm::python
