// The optimised timing's problem (optimize/timing_problem.hpp) for python/flexarm/_optimize.py,
// which drives SciPy's SLSQP with it. Every call that simulates releases the GIL.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "flexarm/optimize/timing_problem.hpp"

namespace flexarm::python {

namespace py = pybind11;
using optimize::Candidate;
using optimize::ConstraintGroup;
using optimize::TimingProblem;

void bindOptimize(py::module_& m) {
  py::class_<TimingProblem>(m, "_TimingProblem",
                            "The shortest timing of a scenario's path under its optimize block's "
                            "limits (flexarm.optimize drives it).")
      .def(py::init([](const std::string& text, const std::string& source,
                       const std::vector<std::pair<std::string, std::string>>& given) {
             std::vector<ScenarioOverride> overrides = overridesFrom(given);
             py::gil_scoped_release release;
             return std::make_unique<TimingProblem>(text, source, std::move(overrides));
           }),
           py::arg("text"), py::arg("source"), py::arg("overrides"))
      .def_property_readonly("initial_point", &TimingProblem::initialPoint)
      .def_property_readonly("lower_bounds", &TimingProblem::lowerBounds)
      .def_property_readonly("upper_bounds", &TimingProblem::upperBounds)
      .def_property_readonly("segment_count", &TimingProblem::segmentCount)
      .def_property_readonly("speed_values", &TimingProblem::speedValues)
      .def_property_readonly("band_ratios", &TimingProblem::bandRatios)
      .def_property_readonly("stiffness_factors", &TimingProblem::stiffnessFactors)
      .def_property_readonly("residual_window", &TimingProblem::residualWindow)
      .def_property_readonly(
          "constraint_groups",
          [](const TimingProblem& problem) {
            py::list groups;
            for (const ConstraintGroup& group : problem.constraintGroups()) {
              py::dict entry;
              entry["limit"] = group.limit;
              entry["index"] = group.index;
              entry["bound"] = group.bound;
              entry["begin"] = group.begin;
              entry["count"] = group.count;
              groups.append(entry);
            }
            return groups;
          },
          "Each limit's run of constraints: limit (the optimize key), index (band arm, joint, "
          "link or segment), bound, begin, count.")
      .def(
          "evaluate",
          [](const TimingProblem& problem, const Eigen::VectorXd& x) {
            Candidate candidate;
            {
              py::gil_scoped_release release;
              candidate = problem.evaluate(x);
            }
            return py::make_tuple(candidate.motion_time, candidate.constraints, candidate.complete);
          },
          py::arg("x"), "(motion_time, constraints g >= 0 where met, complete)")
      .def(
          "jacobian",
          [](const TimingProblem& problem, const Eigen::VectorXd& x,
             const Eigen::VectorXd& constraints) {
            Candidate at;
            at.constraints = constraints;
            py::gil_scoped_release release;
            return Eigen::MatrixXd(problem.jacobian(x, at));
          },
          py::arg("x"), py::arg("constraints"),
          "d constraints / d x by forward differences from evaluate(x)'s constraints.")
      .def("scenario_yaml", &TimingProblem::scenarioYaml, py::arg("x"),
           py::call_guard<py::gil_scoped_release>())
      .def("run", &TimingProblem::run, py::arg("x"), py::call_guard<py::gil_scoped_release>())
      .def("report_json", &TimingProblem::reportJson, py::arg("x"), py::arg("solver"),
           py::call_guard<py::gil_scoped_release>());
}

}  // namespace flexarm::python
