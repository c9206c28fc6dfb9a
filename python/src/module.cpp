// The _flexarm extension module: the C++ library seen from Python (numpy arrays in and out).
// The pure-Python package `flexarm` re-exports everything here with the figures and the report.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/common/version.hpp"

PYBIND11_MODULE(_flexarm, module) {
  module.doc() =
      "flexarm's C++ core: planar serial arms with flexible (Euler-Bernoulli) links, their "
      "dynamics, modes, command shapers and trajectories. SI units throughout; generalised "
      "coordinates q = [theta_1, d_11 .. d_1m, theta_2, ...].";
  // A bad input (scenario key, parameter) arrives as flexarm.InputError, a ValueError whose
  // message names the file and key.
  pybind11::register_exception<flexarm::InputError>(module, "InputError", PyExc_ValueError);
  module.attr("__version__") = flexarm::kVersion;
  flexarm::python::bindArm(module);
  flexarm::python::bindMotion(module);
  flexarm::python::bindResult(module);
  flexarm::python::bindControl(module);
  flexarm::python::bindSweep(module);
  flexarm::python::bindOptimize(module);
}
