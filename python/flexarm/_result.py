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

    ``values`` (rows, columns) holds every column of ``timeseries.csv`` (``columns`` names them;
    ``flexarm.outputs()`` describes each) as a read-only view of the run's own storage, and
    ``result["root_strain_1"]`` is one column by name; the arrays above are views of it.
    ``summary`` is the dict of ``summary.json``; ``save(DIR)`` writes ``timeseries.csv`` and
    ``summary.json`` exactly as ``flexarm run`` does; ``plot()`` draws a quick look.
    """

    def __init__(self, native: Any):
        self._native = native

    # The rows stay in the C++ result: `values` is a read-only view of its storage, and every
    # array below is a view of some of its columns (q and v, whose columns are not adjacent in
    # timeseries.csv, are gathered once, on first use).
    @cached_property
    def columns(self) -> List[str]:
        """The columns of timeseries.csv, in order."""
        return list(self._native.header)

    @cached_property
    def values(self) -> np.ndarray:
        """The rows (rows, columns) as timeseries.csv has them (read-only)."""
        return self._native.values

    @cached_property
    def _positions(self) -> Dict[str, int]:
        return {name: k for k, name in enumerate(self.columns)}

    def _block(self, names: List[str]) -> Optional[np.ndarray]:
        """The columns named, adjacent in the table, as a view; None when the run has none."""
        if not names or names[0] not in self._positions:
            return None
        first = self._positions[names[0]]
        return self.values[:, first:first + len(names)]

    def _per_link(self, prefix: str) -> List[str]:
        return [f"{prefix}{i + 1}" for i in range(len(self._native.joint_indices))]

    @cached_property
    def t(self) -> np.ndarray:
        return self.values[:, self._positions["t"]]

    @cached_property
    def q(self) -> np.ndarray:
        return self.values[:, [self._positions[name] for name in self.coordinate_names]]

    @cached_property
    def v(self) -> np.ndarray:
        return self.values[:, [self._positions["d" + name] for name in self.coordinate_names]]

    @cached_property
    def torques(self) -> np.ndarray:
        return self._block(self._per_link("torque_"))

    @cached_property
    def tip(self) -> np.ndarray:
        return self._block(["x", "y"])

    @cached_property
    def tip_deflection(self) -> np.ndarray:
        return self._block(self._per_link("tip_deflection_"))

    @cached_property
    def theta_ref(self) -> Optional[np.ndarray]:
        return self._block(self._per_link("theta_ref_"))

    @cached_property
    def tip_ref(self) -> Optional[np.ndarray]:
        return self._block(["x_ref", "y_ref"])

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

    def __getitem__(self, name: str) -> np.ndarray:
        """A column of timeseries.csv by name ("theta_1", "x", "d_2_1", "root_moment_1", ...)."""
        try:
            return self.values[:, self._positions[name]]
        except KeyError:
            raise KeyError(f"{name!r}: not a column of this run (columns: "
                           f"{', '.join(self.columns)})") from None

    def __len__(self) -> int:
        return len(self.t)

    @property
    def sensitivity_keys(self) -> List[str]:
        """The scenario keys this run was differentiated by (``run(..., sensitivities=[...])``)."""
        return list(self._native.sensitivity_keys)

    def sensitivity(self, key: str, column: str) -> np.ndarray:
        """d COLUMN / d KEY at every row (the column's unit per the key's unit), computed with the
        run by forward sensitivity analysis (docs/calibration.md). For an arm's key the command
        and controller are held as they were run; for a gain, the command; a shaper's key
        changes the command. Raises KeyError for a key not asked for or a column the run has
        not."""
        return self._native.sensitivity(key, column)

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
