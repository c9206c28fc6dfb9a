#pragma once
// Shared between the translation units of the _flexarm extension.

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/io/overrides.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm::python {

/// A model with the workspace its algorithms write into (one per Python object; the bindings
/// hold the GIL, so calls on one object never overlap).
class ArmModel {
 public:
  explicit ArmModel(Model model) : model_(std::move(model)), workspace_(model_) {}
  ArmModel(const ArmModel&) = delete;
  ArmModel& operator=(const ArmModel&) = delete;

  [[nodiscard]] const Model& model() const { return model_; }
  Workspace& workspace() { return workspace_; }

  /// Throws ValueError unless `vector` has one entry per generalised coordinate.
  void checkCoordinates(const Eigen::VectorXd& vector, const char* name) const {
    if (vector.size() != model_.coordinateCount()) {
      throw pybind11::value_error(
          std::string(name) + ": expected " + std::to_string(model_.coordinateCount()) +
          " entries (one per generalised coordinate), got " + std::to_string(vector.size()));
    }
  }
  void checkJoints(const Eigen::VectorXd& vector, const char* name) const {
    if (vector.size() != model_.linkCount()) {
      throw pybind11::value_error(std::string(name) + ": expected " +
                                  std::to_string(model_.linkCount()) +
                                  " entries (one per joint), got " + std::to_string(vector.size()));
    }
  }

 private:
  Model model_;
  Workspace workspace_;
};

/// Model, dynamics, energies, modal analysis, scenarios and simulation.
void bindArm(pybind11::module_& module);
/// Shapers, residual vibration, trajectories and rigid-arm kinematics.
void bindMotion(pybind11::module_& module);
/// A run's Result, and scenarios run in memory.
void bindResult(pybind11::module_& module);
/// Controllers, commands and flexarm.simulate.
void bindControl(pybind11::module_& module);
/// Sweeps driven from Python: flexarm.SweepPlan (bind_sweep.cpp).
void bindSweep(pybind11::module_& module);
/// The optimised timing's problem, for python/flexarm/_optimize.py (bind_optimize.cpp).
void bindOptimize(pybind11::module_& module);

/// (key, value) pairs from Python as scenario overrides.
std::vector<ScenarioOverride> overridesFrom(
    const std::vector<std::pair<std::string, std::string>>& given);

}  // namespace flexarm::python
