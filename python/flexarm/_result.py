"""flexarm.Result: a run's rows as numpy arrays and its figures (summary.json) as a dict."""

from __future__ import annotations

import json
import os
from functools import cached_property
from typing import Any, Dict, List, Optional

import numpy as np


class Result:
    """What :func:`flexarm.run` and :func:`flexarm.simulate` return: one run, in memory.

    Arrays (one row per output time, SI units):

    - ``t`` (rows,): s;
    - ``q``, ``v`` (rows, n): generalised coordinates ``[theta_1, d_1_1, ..., theta_2, ...]`` and
      their rates (``coordinate_names`` names the columns);
    - ``torques`` (rows, N): the joint torques in effect, N m;
    - ``tip`` (rows, 2): the last link's tip, deflection included, m;
    - ``tip_deflection`` (rows, N): u_i(L_i) of every link, m;
    - ``theta_ref`` (rows, N) and ``tip_ref`` (rows, 2): the hub-angle command after shaping and
      the desired tip path, with a trajectory (None otherwise).

    ``summary`` is the dict of ``summary.json``; ``save(DIR)`` writes ``timeseries.csv`` and
    ``summary.json`` exactly as ``flexarm run`` does; ``plot()`` draws a quick look;
    ``result["theta_1"]`` is a column of ``timeseries.csv`` by name (``columns`` lists them).
    """

    def __init__(self, native: Any):
        self._native = native

    # The arrays are copied out of the C++ result once, on first use.
    @cached_property
    def t(self) -> np.ndarray:
        return self._native.t

    @cached_property
    def q(self) -> np.ndarray:
        return self._native.q

    @cached_property
    def v(self) -> np.ndarray:
        return self._native.v

    @cached_property
    def torques(self) -> np.ndarray:
        return self._native.torques

    @cached_property
    def tip(self) -> np.ndarray:
        return self._native.tip

    @cached_property
    def tip_deflection(self) -> np.ndarray:
        return self._native.tip_deflection

    @cached_property
    def theta_ref(self) -> Optional[np.ndarray]:
        return self._native.theta_ref

    @cached_property
    def tip_ref(self) -> Optional[np.ndarray]:
        return self._native.tip_ref

    @cached_property
    def summary(self) -> Dict[str, Any]:
        return json.loads(self._native.summary_json)

    @property
    def coordinate_names(self) -> List[str]:
        return list(self._native.coordinate_names)

    @property
    def complete(self) -> bool:
        """Whether the simulation reached its end (summary["complete"])."""
        return bool(self.summary["complete"])

    @cached_property
    def _table(self):
        header, values = self._native.table()
        return list(header), values

    @property
    def columns(self) -> List[str]:
        """The columns of timeseries.csv, in order."""
        return self._table[0]

    def __getitem__(self, name: str) -> np.ndarray:
        """A column of timeseries.csv by name ("theta_1", "x", "d_2_1", ...)."""
        header, values = self._table
        try:
            return values[:, header.index(name)]
        except ValueError:
            raise KeyError(f"{name!r}: not a column of this run (columns: "
                           f"{', '.join(header)})") from None

    def __len__(self) -> int:
        return len(self.t)

    def save(self, folder: str | os.PathLike) -> None:
        """Writes FOLDER/timeseries.csv and FOLDER/summary.json, as ``flexarm run`` does."""
        self._native.save(os.fspath(folder))

    def plot(self, path: Optional[str | os.PathLike] = None):
        """A quick look: hub angles (and their command), tip deflections, and the tip's path.

        Returns the matplotlib figure; with ``path``, saves it there too (PNG, SVG, ... by the
        file's extension).
        """
        from .quicklook import plot_result

        return plot_result(self, path)

    def __repr__(self) -> str:
        state = "complete" if self.complete else "incomplete"
        return (f"flexarm.Result({self._native.source!r}, {len(self)} rows to "
                f"t = {self.summary['time_reached']:.6g} s, {state})")
