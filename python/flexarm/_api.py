"""flexarm.run, flexarm.simulate and the helpers around them."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Mapping, Optional

import numpy as np

from . import _flexarm
from ._result import Result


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


def run(scenario: str | os.PathLike, overrides: Optional[Mapping[str, Any]] = None,
        output_dir: Optional[str | os.PathLike] = None) -> Result:
    """Runs a scenario in memory, as ``flexarm run`` does, and returns its :class:`Result`.

    ``scenario`` is a path to a scenario file or the YAML text of one. ``overrides`` changes keys
    before the scenario is read, by key path: ``{"arm.payload.mass": 0.1, "control.kp[0]": 300,
    "shaper.type": "zvdd"}``. With ``output_dir`` the outputs are also written there (as
    ``result.save(output_dir)``). Bad input raises :class:`InputError` naming the key.
    """
    pairs = [(key, _yaml_value(value)) for key, value in (overrides or {}).items()]
    if isinstance(scenario, os.PathLike) or (isinstance(scenario, str) and
                                             "\n" not in scenario and ":" not in scenario):
        native = _flexarm._run_scenario_file(os.fspath(scenario), pairs)
    elif isinstance(scenario, str) and os.path.isfile(scenario):
        native = _flexarm._run_scenario_file(scenario, pairs)
    else:
        native = _flexarm._run_scenario_text(scenario, "<text>", pairs)
    result = Result(native)
    if output_dir is not None:
        result.save(output_dir)
    return result


def simulate(model: _flexarm.Model, *, q0=None, v0=None, duration: float = 1.0,
             output_step: float = 1e-3, kp=None, kd=None, hold=None, torque_limit=None,
             sample_rate: float = 0.0, rtol: float = 1e-8, atol: float = 1e-10,
             method: str = "bdf") -> Result:
    """Integrates ``model`` from (q0, v0) (zero by default) for ``duration`` s and returns a
    :class:`Result`.

    With ``kp`` and ``kd`` a PD controller holds the hub angles ``hold`` (default: those of q0),
    with optional ``torque_limit`` (N m per joint) and ``sample_rate`` (Hz, zero-order hold);
    without them the joints are free. ``rtol``, ``atol`` and ``method`` ("bdf" or "adams") set
    CVODE.
    """
    return Result(_flexarm._simulate(model, q0=q0, v0=v0, duration=duration,
                                     output_step=output_step, kp=kp, kd=kd, hold=hold,
                                     torque_limit=torque_limit, sample_rate=sample_rate,
                                     rtol=rtol, atol=atol, method=method))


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
