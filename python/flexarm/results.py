"""Reading what ``flexarm reproduce -o DIR`` wrote: studies, their runs and their time series.

Everything here is defensive: a study without study.json, a run without its folder, a column or a
summary key that an older version did not write all give None or an empty result, never an
exception, so the report shows what exists.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Dict, List, Optional

import numpy as np

from .metrics import distance_to_polyline  # Run.path_error's distance, one for the package

#: The studies of ``flexarm reproduce``, in the order the report presents them; a study not
#: named here comes after them, except those of :data:`STUDY_LAST`, which close the report.
STUDY_ORDER = ["free_fall", "semicircle", "payloads", "frequencies", "bsplines", "shapers",
               "sampling", "controllers", "paper_shaper", "calibrated", "path_shaping",
               "paper_comparison"]

#: Studies that come after every other one, even those STUDY_ORDER does not name.
STUDY_LAST = ["paper_comparison"]


def _read_json(path: str) -> Optional[dict]:
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except (OSError, ValueError):
        return None


def read_csv_columns(path: str) -> Optional[Dict[str, np.ndarray]]:
    """A CSV file with a header row as a dict column -> array; None if absent or unreadable."""
    try:
        with open(path, encoding="utf-8") as stream:
            header = stream.readline().strip().split(",")
        data = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    except (OSError, ValueError):
        return None
    if data.size == 0 or data.shape[1] != len(header):
        return None
    return {name: data[:, k] for k, name in enumerate(header)}


@dataclass
class Run:
    """One run of a study: its description from study.json and its outputs on disk."""

    study: "Study"
    name: str
    label: str
    folder: Optional[str]
    scenario: Optional[str]
    payload_kg: Optional[float]
    shaper: Optional[str]
    rigid: bool
    summary: Dict[str, Any]

    @cached_property
    def timeseries(self) -> Optional[Dict[str, np.ndarray]]:
        if self.folder is None:
            return None
        return read_csv_columns(os.path.join(self.folder, "timeseries.csv"))

    def column(self, name: str) -> Optional[np.ndarray]:
        series = self.timeseries
        return None if series is None else series.get(name)

    def columns_with_prefix(self, prefix: str) -> List[np.ndarray]:
        """theta_1, theta_2, ... (in order) for prefix "theta_"; empty if absent."""
        out = []
        k = 1
        while self.column(f"{prefix}{k}") is not None:
            out.append(self.column(f"{prefix}{k}"))
            k += 1
        return out

    @property
    def link_count(self) -> int:
        return len(self.columns_with_prefix("theta_"))

    @property
    def diverged(self) -> bool:
        """The run stopped before its end (summary "complete": false)."""
        return isinstance(self.summary, dict) and self.summary.get("complete") is False

    @property
    def time_reached(self) -> Optional[float]:
        """How far the run got (s): summary's time_reached, else its last output time."""
        value = self.summary.get("time_reached") if isinstance(self.summary, dict) else None
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
        t = self.column("t")
        return float(t[-1]) if t is not None and len(t) else None

    @cached_property
    def path_error(self) -> Optional[np.ndarray]:
        """Distance from the tip (x, y) to the desired path at each output time (m): the polyline
        through the run's own x_ref, y_ref. Unlike |p(t) - p_ref(t)| it does not count a delay
        along the path (a shaper's). None without those columns."""
        x, y, xr, yr = (self.column(c) for c in ("x", "y", "x_ref", "y_ref"))
        if x is None or y is None or xr is None or yr is None:
            return None
        return distance_to_polyline(np.column_stack([x, y]), np.column_stack([xr, yr]))

    def shaper_summary(self) -> Dict[str, Any]:
        value = self.summary.get("shaper") if isinstance(self.summary, dict) else None
        return value if isinstance(value, dict) else {}

    def scenario_path(self) -> Optional[str]:
        """The run's scenario file: as given, beside DIR, or in flexarm's data folder."""
        if not self.scenario:
            return None
        candidates = [self.scenario]
        if not os.path.isabs(self.scenario):
            from ._api import data_dir  # the shipped scenarios (share/flexarm)

            root = self.study.root
            candidates += [os.path.join(root, self.scenario),
                           os.path.join(os.path.dirname(os.path.abspath(root)), self.scenario)]
            try:
                candidates.append(os.path.join(data_dir(), self.scenario))
            except FileNotFoundError:
                pass
        for candidate in candidates:
            if os.path.isfile(candidate):
                return candidate
        return None


@dataclass
class Study:
    root: str
    name: str
    title: str
    text: str
    runs: List[Run] = field(default_factory=list)
    tables: List[Dict[str, Any]] = field(default_factory=list)
    folder: str = ""
    #: study.json's "kind": "runs", "frequencies", "calibration" or "comparison" (text and
    #: tables, no runs).
    kind: str = ""

    def run(self, name: str) -> Optional[Run]:
        for run in self.runs:
            if run.name == name:
                return run
        return None

    def runs_with_data(self) -> List[Run]:
        return [run for run in self.runs if run.timeseries is not None]


def load_study(root: str, name: str) -> Optional[Study]:
    folder = os.path.join(root, name)
    description = _read_json(os.path.join(folder, "study.json"))
    if description is None:
        return None
    study = Study(root=root, name=str(description.get("name", name)),
                  title=str(description.get("title") or name.replace("_", " ").capitalize()),
                  text=str(description.get("text") or ""), folder=folder,
                  kind=str(description.get("kind") or ""))
    for entry in description.get("runs") or []:
        if not isinstance(entry, dict) or "name" not in entry:
            continue
        run_folder = os.path.join(folder, str(entry.get("folder") or entry["name"]))
        summary = entry.get("summary")
        if not isinstance(summary, dict):
            summary = _read_json(os.path.join(run_folder, "summary.json")) or {}
        payload = entry.get("payload_kg")
        study.runs.append(Run(
            study=study, name=str(entry["name"]), label=str(entry.get("label") or entry["name"]),
            folder=run_folder if os.path.isdir(run_folder) else None,
            scenario=entry.get("scenario"),
            payload_kg=float(payload) if isinstance(payload, (int, float)) else None,
            shaper=entry.get("shaper") if entry.get("shaper") not in (None, "none") else None,
            rigid=bool(entry.get("rigid", False)), summary=summary))
    for table in description.get("tables") or []:
        if isinstance(table, dict) and isinstance(table.get("columns"), list):
            study.tables.append(table)
    return study


def load_studies(root: str) -> List[Study]:
    """Every study under DIR that has a study.json: the known ones in order, then the others."""
    present = [name for name in STUDY_ORDER if os.path.isdir(os.path.join(root, name))]
    names = [name for name in present if name not in STUDY_LAST]
    last = [name for name in present if name in STUDY_LAST]
    try:
        others = sorted(entry for entry in os.listdir(root)
                        if entry not in present and os.path.isfile(os.path.join(root, entry,
                                                                                "study.json")))
    except OSError:
        others = []
    studies = []
    for name in names + others + last:
        study = load_study(root, name)
        if study is not None:
            studies.append(study)
    return studies
