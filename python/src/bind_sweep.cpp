// Sweeps driven from Python (flexarm/sweep.py): the prepared spec, one call into C++ per chunk of
// runs with the GIL released, and the partial-file steps of `flexarm sweep` (resume, merge), so
// that a sweep run on a Dask cluster writes the same results.csv as the command line.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/sweep/sweep.hpp"

namespace py = pybind11;

namespace flexarm::python {
namespace {

// A spec given as a path or as YAML text (relative scenario paths then start from `folder`).
sweep::Spec specFrom(const std::string& spec, const std::string& file) {
  if (!file.empty()) {
    return sweep::parseSpec(spec, file);
  }
  return sweep::loadSpec(spec);
}

}  // namespace

void bindSweep(py::module_& m) {
  py::class_<sweep::Prepared>(
      m, "SweepPlan",
      "A sweep spec read and checked with its base scenario (flexarm.sweep drives it); its runs "
      "and results.csv are those of `flexarm sweep`.")
      .def(py::init([](const std::string& spec, const std::string& file) {
             return sweep::prepare(specFrom(spec, file));
           }),
           py::arg("spec"), py::arg("file") = "",
           "spec: the spec file's path; or its YAML text with `file` naming it (messages, and the "
           "folder relative scenario paths start from).")
      .def_property_readonly(
          "header", [](const sweep::Prepared& p) { return p.header; }, "results.csv's first line")
      .def_property_readonly(
          "run_count", [](const sweep::Prepared& p) { return p.spec.runCount(); },
          "runs in the sweep (grid: the product of the value counts; Monte Carlo: samples)")
      .def_property_readonly("spec_text", [](const sweep::Prepared& p) { return p.spec.text; })
      .def_property_readonly("spec_file",
                             [](const sweep::Prepared& p) { return p.spec.file.string(); })
      .def_property_readonly("parameter_count",
                             [](const sweep::Prepared& p) { return p.spec.parameters.size(); })
      .def(
          "rows",
          [](const sweep::Prepared& p, const std::vector<std::uint64_t>& indices) {
            std::vector<std::string> rows;
            rows.reserve(indices.size());
            {
              const py::gil_scoped_release release;
              for (const std::uint64_t index : indices) {
                if (index >= p.spec.runCount()) {
                  throw InputError("run index " + std::to_string(index) + ": expected below " +
                                   std::to_string(p.spec.runCount()));
                }
                rows.push_back(sweep::runRow(p, index));
              }
            }
            return rows;
          },
          py::arg("indices"),
          "Simulates the runs of these indices, one after the other with the GIL released, and "
          "returns their results.csv lines (each with its newline). A run that fails is a row "
          "with complete 0 and its message.")
      .def(
          "resume",
          [](const sweep::Prepared& p, const std::filesystem::path& partial) {
            const sweep::IndexRange all{0, p.spec.runCount()};
            const sweep::Partial found =
                sweep::resumePartial(partial, sweep::partialStamp(p, sweep::Shard{}), p.header,
                                     p.spec.parameters.size(), all);
            return py::make_tuple(found.resumed, found.incomplete, found.pending);
          },
          py::arg("partial"),
          "Opens (or creates) the sweep's partial file as `flexarm sweep` does, keeping the rows "
          "of an interrupted run: (resumed, incomplete, pending indices).")
      .def(
          "merge",
          [](const sweep::Prepared& p, const std::filesystem::path& partial,
             const std::filesystem::path& results) {
            sweep::mergePartial(partial, results, p.header, p.spec.runCount());
          },
          py::arg("partial"), py::arg("results"),
          "Writes results.csv from the partial file (index order, each row once) and removes the "
          "partial file.");
}

}  // namespace flexarm::python
