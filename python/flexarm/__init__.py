"""flexarm: planar serial robot arms with flexible links, from Python.

The C++ core (the ``_flexarm`` extension) is re-exported here; numpy arrays go in and come out.
SI units throughout (m, kg, s, N m, rad); generalised coordinates, base to tip,
``q = [theta_1, d_11 .. d_1m, theta_2, d_21 ..]``.

Main entry points:

- :class:`Model` (``Model(links, payload_mass=, gravity=)`` or ``Model.from_scenario(path)``),
  with :func:`mass_matrix`, :func:`forward_dynamics`, :func:`inverse_dynamics`,
  :func:`energies`, :func:`tip_position`, :meth:`Model.mode_shapes`, :meth:`Model.deformed_points`.
- :func:`run` (a scenario file or YAML text, as ``flexarm run``) and :func:`simulate` (an arm in
  code, with any controller, command or prescribed motion), both returning a :class:`Result`,
  raising :class:`SimulationError` when a run does not complete and issuing its warnings as
  :class:`FlexarmWarning`.
- Controllers :class:`PD`, :class:`PDDeflection`, :class:`StateFeedback` (with :func:`lqr` and
  :func:`linearize`), or any callable ``controller(t, q, v) -> tau``.
- Commands :class:`PathCommand`, :class:`JointMoves`, :class:`JointCommand` (arrays),
  :class:`HoldCommand`, and :func:`shape` to shape any of them.
- Figures of merit of any :class:`Result`: :func:`peak_tip_deflection`, :func:`peak_torque`,
  :func:`tracking_error`, :func:`error_to_path`, :func:`residual_motion`, :func:`settling_time`.
- :func:`fit`: calibrates a scenario's physical parameters to measured data (a time series,
  natural frequencies) on the run's exact sensitivities (``run(..., sensitivities=[...])``).
- :func:`optimize`: the shortest timing of a scenario's path under torque, deflection and
  residual-vibration limits across a band of first-mode frequencies (``flexarm optimize``).
- :func:`closed_loop_modes`: the modes of the arm linearised at a configuration.
- :func:`design_shaper`, :func:`residual_vibration`, :func:`sensitivity_curve`,
  :func:`insensitivity_band`.
- :class:`Trajectory`, :class:`PathInverseKinematics`, :class:`RigidArm`.
- :mod:`flexarm.figures`, :mod:`flexarm.animation`, :mod:`flexarm.report` (``python3 -m
  flexarm.report DIR`` turns ``flexarm reproduce -o DIR`` into DIR/report.html).
"""

from __future__ import annotations

try:
    import numpy as _numpy  # noqa: F401  (the extension needs it; fail here with a clear message)
except ImportError as _error:  # pragma: no cover - depends on the interpreter
    import sys as _sys

    raise ImportError(
        f"flexarm needs numpy, which {_sys.executable} cannot import ({_error}). flexarm's "
        "extension is built for Debian's /usr/bin/python3 (apt-get install python3-numpy "
        "python3-matplotlib); run it with that interpreter.") from _error

from ._flexarm import (  # noqa: F401  (re-exported)
    InputError,
    LinkParameters,
    Model,
    RigidArm,
    Scenario,
    Shaper,
    Trajectory,
    clamped_frequencies,
    closed_loop_modes,
    convolve,
    design_multi_mode,
    design_shaper,
    outputs,
    elastic_forces,
    energies,
    forward_dynamics,
    gravity_forces,
    insensitivity_band,
    inverse_dynamics,
    load_scenario,
    mass_matrix,
    parse_scenario,
    residual_vibration,
    rotating_modes,
    sensitivity_curve,
    shape_samples,
    shaper_types,
    tip_deflections,
    tip_jacobian,
    tip_position,
    velocity_products,
)
from ._flexarm import PathInverseKinematics, SweepPlan, __version__  # noqa: F401
from ._sweep import sweep  # noqa: F401  (python3 -m flexarm.sweep is its command line)
from ._flexarm import (  # noqa: F401  (controllers and commands)
    PD,
    Command,
    DigitalController,
    HoldCommand,
    JointCommand,
    JointMoves,
    PathCommand,
    PDDeflection,
    ShapedCommand,
    StateFeedback,
    linearize,
    lqr_weights,
)
from ._api import (  # noqa: F401
    FlexarmWarning,
    SimulationError,
    coordinates_from_timeseries,
    data_dir,
    energy_history,
    lqr,
    read_timeseries,
    run,
    shape,
    simulate,
)
from ._result import Result  # noqa: F401
from ._fit import Fit, fit  # noqa: F401  (calibration to measured data)
from ._optimize import Optimization, optimize  # noqa: F401  (the shortest still motion)
from .metrics import (  # noqa: F401  (figures of merit of any Result)
    error_to_path,
    peak_tip_deflection,
    peak_torque,
    residual_motion,
    settling_time,
    tracking_error,
)

__all__ = [
    "PD", "PDDeflection", "StateFeedback", "DigitalController", "Command", "HoldCommand", "JointCommand", "JointMoves",
    "PathCommand", "ShapedCommand", "linearize", "lqr", "lqr_weights", "shape",
    "error_to_path", "peak_tip_deflection", "peak_torque", "residual_motion", "settling_time",
    "tracking_error",
    "FlexarmWarning", "InputError", "SimulationError", "LinkParameters", "Model", "PathInverseKinematics", "Result",
    "RigidArm", "Scenario", "Shaper", "Trajectory", "clamped_frequencies", "closed_loop_modes",
    "convolve", "coordinates_from_timeseries", "data_dir", "design_multi_mode", "design_shaper",
    "elastic_forces", "energies", "energy_history", "Fit", "fit", "Optimization", "optimize", "forward_dynamics", "gravity_forces",
    "insensitivity_band", "inverse_dynamics", "load_scenario", "mass_matrix", "outputs",
    "parse_scenario",
    "read_timeseries", "residual_vibration", "rotating_modes", "run", "sensitivity_curve", "shape_samples",
    "shaper_types", "simulate", "sweep", "SweepPlan", "tip_deflections", "tip_jacobian", "tip_position",
    "velocity_products",
]


def __dir__():
    return sorted(__all__ + ["__version__"])
