#pragma once
// Shared between the translation units of the _flexarm extension.

#include <pybind11/pybind11.h>

namespace flexarm::python {

/// Model, dynamics, energies, modal analysis, scenarios and simulation.
void bindArm(pybind11::module_& module);
/// Shapers, residual vibration, trajectories and rigid-arm kinematics.
void bindMotion(pybind11::module_& module);
/// A run's Result, and scenarios run in memory.
void bindResult(pybind11::module_& module);

}  // namespace flexarm::python
