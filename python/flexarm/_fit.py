"""flexarm.fit: calibration of a scenario's physical parameters to measured data."""

from __future__ import annotations

import io
import json
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence

import numpy as np

from . import _flexarm
from ._api import _scenario_text, _write_texts, _yaml_value
from ._result import Result


class Fit:
    """What :func:`fit` returns: the fitted parameters and the fitted scenario.

    - ``values``, ``std``, ``initial``: dicts by key (``std`` NaN for a parameter the data cannot
      determine, or one held at its physical bound);
    - ``correlation`` (P, P) and ``keys``, its order;
    - ``residual_rms`` and ``sigma``: per measured column (and ``frequency_hz``), in its unit;
    - ``converged``, ``message``, ``iterations``;
    - ``unidentified``: a sentence for each combination of parameters the data cannot separate
      (with the product of powers they do determine);
    - ``scenario``: the fitted scenario's YAML text (runnable by :func:`run` as is);
    - ``result``: the fitted run (a :class:`Result`; None for a fit to frequencies alone);
    - ``report``: fit.json's dict; ``save(DIR)`` writes fit.json, fitted.yaml and, with a run,
      timeseries.csv and summary.json, as ``flexarm fit`` does.
    """

    def __init__(self, report_json: str, scenario_text: str, native_run: Any):
        self.report: Dict[str, Any] = json.loads(report_json)
        self.scenario: str = scenario_text
        self.result: Optional[Result] = Result(native_run) if native_run is not None else None
        parameters = self.report["parameters"]
        self.keys: List[str] = list(parameters)
        self.values = {key: entry["value"] for key, entry in parameters.items()}
        self.initial = {key: entry["initial"] for key, entry in parameters.items()}
        self.std = {key: (np.nan if entry["std"] is None else entry["std"])
                    for key, entry in parameters.items()}
        self.correlation = np.array([[np.nan if c is None else c for c in row]
                                     for row in self.report["correlation"]], dtype=float)
        self.residual_rms = {k: (np.nan if v is None else v)
                             for k, v in self.report["residual_rms"].items()}
        self.sigma = {k: (np.nan if v["value"] is None else v["value"])
                      for k, v in self.report["sigma"].items()}
        self.converged: bool = bool(self.report["converged"])
        self.message: str = self.report["message"]
        self.iterations: int = int(self.report["iterations"])
        self.unidentified: List[str] = [entry["text"] for entry in self.report["unidentified"]]

    def save(self, folder: str | os.PathLike) -> None:
        """Writes FOLDER/fit.json, FOLDER/fitted.yaml and (with a run) the fitted run's
        timeseries.csv and summary.json."""
        folder = os.fspath(folder)
        os.makedirs(folder, exist_ok=True)
        if self.result is not None:
            self.result.save(folder)
        _write_texts(folder, {"fitted.yaml": self.scenario,
                              "fit.json": json.dumps(self.report, indent=2) + "\n"})

    def __repr__(self) -> str:
        parts = ", ".join(f"{key} = {self.values[key]:.6g} +- {self.std[key]:.2g}"
                          for key in self.keys)
        state = "converged" if self.converged else "not converged"
        return f"flexarm.Fit({parts}; {state})"


def _csv_text(data: Any) -> tuple:
    """(text, source) of measured data: a CSV path, a mapping of column -> array (a dict, a
    pandas DataFrame) with "t", or a :class:`Result` (its columns)."""
    if isinstance(data, (str, os.PathLike)):
        path = os.fspath(data)
        return _flexarm._read_text_file(path, "measured data"), path
    if isinstance(data, Result):
        columns = {name: data[name] for name in data.columns}
    elif hasattr(data, "columns") and hasattr(data, "__getitem__"):  # a DataFrame
        columns = {str(name): np.asarray(data[name], dtype=float) for name in data.columns}
    elif isinstance(data, Mapping):
        columns = {str(name): np.asarray(values, dtype=float) for name, values in data.items()}
    else:
        raise TypeError("data: expected a CSV path, a dict or DataFrame of columns with 't', "
                        f"or a flexarm.Result, got {type(data).__name__}")
    names = list(columns)
    table = np.column_stack([np.asarray(columns[name], dtype=float).ravel() for name in names])
    out = io.StringIO()
    out.write(",".join(names) + "\n")
    # repr-exact digits: the fit sees the numbers as given.
    np.savetxt(out, table, delimiter=",", fmt="%.17g")
    return out.getvalue(), "<data>"


def fit(scenario: str | os.PathLike, data: Any = None, parameters: Sequence[str] = (), *,
        frequencies: Optional[str | os.PathLike] = None,
        sigma: Optional[Mapping[str, float]] = None,
        overrides: Optional[Mapping[str, Any]] = None,
        max_iterations: int = 200) -> Fit:
    """Calibrates ``parameters`` (scenario keys) of ``scenario`` (the experiment as it was run: a
    path or YAML text) to measured ``data``, as ``flexarm fit`` does (docs/calibration.md).

    ``data``: a CSV path (a ``t`` column and any columns of timeseries.csv), a dict or DataFrame
    of such columns, or a :class:`Result`. ``frequencies``: a CSV path of measured natural
    frequencies (or its text), instead of or beside ``data``. ``sigma``: a column's noise level in
    its unit (else estimated from the residuals). Weighted least squares by Levenberg–Marquardt on
    the run's exact sensitivities, within the parameters' physical bounds. Bad input raises
    :class:`InputError`; returns a :class:`Fit` (``converged`` False, with ``message``, when it
    did not converge).
    """
    text, source = _scenario_text(scenario)
    pairs = [(key, _yaml_value(value)) for key, value in (overrides or {}).items()]
    data_text, data_source = ("", "") if data is None else _csv_text(data)
    frequencies_text, frequencies_source = "", ""
    if frequencies is not None:
        if isinstance(frequencies, os.PathLike) or (isinstance(frequencies, str) and
                                                    "\n" not in frequencies):
            frequencies_source = os.fspath(frequencies)
            frequencies_text = _flexarm._read_text_file(frequencies_source, "frequencies file")
        else:
            frequencies_text, frequencies_source = frequencies, "<frequencies>"
    report, fitted, native_run = _flexarm._fit(
        text, source, pairs, list(parameters), data_text, data_source, frequencies_text,
        frequencies_source, dict(sigma or {}), int(max_iterations))
    return Fit(report, fitted, native_run)
