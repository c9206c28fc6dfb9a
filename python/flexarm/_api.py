"""flexarm.run, flexarm.simulate and the helpers around them."""

from __future__ import annotations

import json
import os
import warnings
from typing import Any, Dict, Mapping, Optional, Sequence

import numpy as np

from . import _flexarm
from ._result import Result


class FlexarmWarning(UserWarning):
    """A finding about a run that is probably not what was meant, or a result outside the model's
    range (summary.json "warnings"; ``flexarm run`` prints the same sentences on stderr)."""


class SimulationError(RuntimeError):
    """A run that did not complete (it diverged, or the integrator gave up): its message is the
    summary's, and ``result`` (a :class:`Result`) holds the rows up to where it stopped."""

    def __init__(self, message: str, result: Result):
        super().__init__(message)
        self.result = result


def _checked(result: Result, raise_on_failure: bool) -> Result:
    """Issues the run's warnings as FlexarmWarning and raises SimulationError when it did not
    complete (unless ``raise_on_failure`` is false)."""
    summary = result.summary
    for text in summary.get("warnings", []):
        warnings.warn(text, FlexarmWarning, stacklevel=3)
    if raise_on_failure and not summary["complete"]:
        raise SimulationError(
            f"{summary.get('message', 'the run did not complete')} (t = "
            f"{summary['time_reached']:.6g} s; the rows so far are in the error's result)", result)
    return result


def data_dir() -> str:
    """The folder of flexarm's shipped data: ``scenarios/`` and ``scenarios/studies/``.

    ``$FLEXARM_DATA_DIR`` if set, else ``share/flexarm`` of the installation this package belongs
    to (``P/share/flexarm`` for ``P/lib/python3/dist-packages/flexarm``; ``build/<preset>/share/
    flexarm`` in a build tree). Raises FileNotFoundError if neither holds the scenarios.
    """
    variable = os.environ.get("FLEXARM_DATA_DIR")
    if variable:
        return variable
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.path.join(here, os.pardir, os.pardir, os.pardir, os.pardir, "share",
                               "flexarm"),
                  os.path.join(here, os.pardir, os.pardir, "share", "flexarm")]
    for candidate in candidates:
        if os.path.isdir(os.path.join(candidate, "scenarios")):
            return os.path.normpath(candidate)
    raise FileNotFoundError("flexarm's data (share/flexarm/scenarios) was not found beside the "
                            f"package at {here}; set FLEXARM_DATA_DIR")


def _yaml_value(value: Any) -> str:
    """A Python value as YAML text for an override (YAML reads JSON)."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    return json.dumps(value)


def _write_texts(folder: str, texts: Mapping[str, str]) -> None:
    """Writes each FOLDER/NAME whole or not at all (through a hidden partial file)."""
    for name, text in texts.items():
        temporary = os.path.join(folder, f".{name}.partial")
        with open(temporary, "w", encoding="utf-8") as out:
            out.write(text)
        os.replace(temporary, os.path.join(folder, name))


def _scenario_path(scenario: str | os.PathLike) -> Optional[str]:
    """The file a scenario argument names, or None when it is YAML text: a path-like, a string
    that cannot be YAML of a scenario (no line break, no colon), or an existing file."""
    if isinstance(scenario, os.PathLike) or (isinstance(scenario, str) and
                                             "\n" not in scenario and ":" not in scenario):
        return os.fspath(scenario)
    if isinstance(scenario, str) and os.path.isfile(scenario):
        return scenario
    return None


def _scenario_text(scenario: str | os.PathLike) -> tuple:
    """(text, source) of a scenario given as a path or as YAML text."""
    path = _scenario_path(scenario)
    if path is not None:
        return _flexarm._read_text_file(path, "scenario file"), path
    return scenario, "<text>"


def run(scenario: str | os.PathLike, overrides: Optional[Mapping[str, Any]] = None,
        output_dir: Optional[str | os.PathLike] = None, *,
        sensitivities: Optional[Sequence[str]] = None,
        raise_on_failure: bool = True) -> Result:
    """Runs a scenario in memory, as ``flexarm run`` does, and returns its :class:`Result`.

    ``scenario`` is a path to a scenario file or the YAML text of one. ``overrides`` changes keys
    before the scenario is read, by key path: ``{"arm.payload.mass": 0.1, "control.kp[0]": 300,
    "shaper.type": "zvdd"}``. With ``output_dir`` the outputs are also written there (as
    ``result.save(output_dir)``, before any error is raised). Bad input raises
    :class:`InputError` naming the key. A run that does not complete raises
    :class:`SimulationError` (its ``result`` the rows so far) unless ``raise_on_failure`` is false;
    each of the run's warnings is issued as a :class:`FlexarmWarning`.

    ``sensitivities`` (scenario keys such as ``"arm.links[0].flexural_rigidity"``,
    ``"arm.payload.mass"``, ``"control.kp[1]"``) differentiates the run by each, exactly (forward
    sensitivity analysis beside the run): ``result.sensitivity(KEY, COLUMN)`` is d COLUMN / d KEY
    per row. A key that cannot be differentiated raises :class:`InputError` naming it.
    """
    pairs = [(key, _yaml_value(value)) for key, value in (overrides or {}).items()]
    if sensitivities:
        text, source = _scenario_text(scenario)
        native = _flexarm._run_with_sensitivities(text, source, pairs, list(sensitivities))
        result = Result(native)
        if output_dir is not None:
            result.save(output_dir)
        return _checked(result, raise_on_failure)
    path = _scenario_path(scenario)
    if path is not None:
        native = _flexarm._run_scenario_file(path, pairs)
    else:
        native = _flexarm._run_scenario_text(scenario, "<text>", pairs)
    result = Result(native)
    if output_dir is not None:
        result.save(output_dir)
    return _checked(result, raise_on_failure)


def simulate(model: _flexarm.Model, *, q0=None, v0=None, duration: float = 1.0,
             output_step: float = 1e-3, controller=None, command=None, prescribed=None,
             rtol: float = 1e-8, atol: float = 1e-10, sample_rate: float = 0.0,
             method: str = "bdf", max_steps: int = 500000,
             raise_on_failure: bool = True) -> Result:
    """Integrates ``model`` from (q0, v0) (zero by default) for ``duration`` s; a :class:`Result`.

    - ``controller``: None (free joints), a built-in law (:class:`PD`, :class:`PDDeflection`,
      :class:`StateFeedback`), or any callable ``controller(t, q, v) -> tau`` (N joint torques),
      called from the integrator: about 0.8 µs a call for the crossing to Python on top of the
      function's own time (3.4 µs a call in all for a numpy PD, against 0.16 µs for the built-in
      law; ``bench/python_controller.py``), and some 5500 calls per second simulated for the
      paper's arm (the integrator's right-hand sides and its Jacobian's differences). An
      exception it raises stops the simulation and reaches the caller unchanged, with the rows up
      to then in its ``result`` attribute (a :class:`Result`).
    - ``command``: what a built-in law follows: a :class:`Trajectory` (its inverse kinematics for
      this arm), a :class:`PathCommand`, :class:`JointMoves`, :class:`JointCommand` (arrays) or
      one of them shaped (:func:`shape`). Without one the law holds the hub angles of q0.
    - ``prescribed``: the joints follow a motion exactly, a callable ``t -> (theta, dtheta,
      ddtheta)`` or a command; the modal coordinates integrate and the result's torques are those
      that drive the joints so. Not with a controller.
    - ``sample_rate`` [Hz]: the controller sampled with a zero-order hold (0: continuous).
    - A run that does not complete (it diverged, or the integrator gave up) raises
      :class:`SimulationError`, its ``result`` the rows so far, unless ``raise_on_failure`` is
      false; the run's warnings are issued as :class:`FlexarmWarning`.
    """
    try:
        native = _flexarm._simulate(model, q0=q0, v0=v0, duration=duration,
                                    output_step=output_step, controller=controller,
                                    command=command, prescribed=prescribed,
                                    sample_rate=sample_rate, rtol=rtol, atol=atol, method=method,
                                    max_steps=max_steps)
    except BaseException as error:
        if isinstance(getattr(error, "result", None), _flexarm.NativeResult):
            error.result = Result(error.result)
        raise
    return _checked(Result(native), raise_on_failure)


def shape(command, shaper, scheme: Optional[str] = None):
    """A command convolved with shapers, as a new command.

    ``shaper`` is one :class:`Shaper` (the whole command convolved with it; a multi-mode shaper
    from :func:`design_multi_mode` is one too) or a list with one per rest-to-rest part of the
    command (its segments, ``command.part_times``), each part shaped on its own: ``scheme``
    "overlapped" (the default for a list: the parts overlap in time) or "sequential" (each part
    starts when the shaped previous one has ended, as the paper did). A :class:`Trajectory` needs
    the arm: give a :class:`PathCommand`.
    """
    if isinstance(shaper, _flexarm.Shaper):
        if scheme not in (None, "whole"):
            raise ValueError("scheme: one shaper shapes the whole command; give one per part for "
                             f"{scheme!r}")
        return _flexarm._shape(command, [shaper], "whole")
    shapers = list(shaper)
    return _flexarm._shape(command, shapers, scheme or "overlapped")


def lqr(model: _flexarm.Model, theta, Q, R):
    """The LQR gain K (N x 2n) of the arm linearised at rest at hub angles ``theta`` [rad].

    Minimises the integral of x^T Q x + tau^T R tau for x = [q, v] relative to the rest state
    (:func:`linearize`; gravity's equilibrium when the model has gravity): K = R^-1 B^T P with P
    from SciPy's ``solve_continuous_are``. ``Q`` is 2n x 2n (:func:`lqr_weights` builds one from
    weights on hub angles and tip deflections), ``R`` N x N. Use it as
    ``StateFeedback(K, tau_ref=linearize(model, theta)["holding_torques"])``.
    """
    import scipy.linalg  # only this function needs SciPy

    linear = _flexarm.linearize(model, np.asarray(theta, dtype=float))
    A, B = linear["A"], linear["B"]
    Q = np.asarray(Q, dtype=float)
    R = np.atleast_2d(np.asarray(R, dtype=float))
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    return np.linalg.solve(R, B.T @ P)


def read_timeseries(path: str | os.PathLike) -> Dict[str, np.ndarray]:
    """Reads a ``timeseries.csv`` written by ``flexarm run``: a dict column name -> 1-D array.

    An empty field (a value that was not measured) reads as NaN.
    """
    with open(path, encoding="utf-8") as stream:
        header = stream.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, k] for k, name in enumerate(header)}


def coordinates_from_timeseries(columns: Mapping[str, np.ndarray],
                                model: _flexarm.Model) -> np.ndarray:
    """The generalised coordinates q (rows, n) from timeseries columns theta_i and d_i_j.

    Raises KeyError naming the first missing column (older outputs lack the modal coordinates).
    """
    return np.column_stack([columns[name] for name in model.coordinate_names])


def energy_history(model: _flexarm.Model, q: np.ndarray, v: np.ndarray) -> Dict[str, np.ndarray]:
    """Kinetic, elastic, gravity and total energy (J) at every row of q and v (rows, n)."""
    rows = [_flexarm.energies(model, qk, vk) for qk, vk in zip(np.asarray(q), np.asarray(v))]
    return {key: np.array([row[key] for row in rows]) for key in ("kinetic", "elastic", "gravity",
                                                                    "total")}
