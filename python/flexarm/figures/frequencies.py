"""Study 4, the first closed-loop mode along the path: its frequency and damping ratio against
time for each payload, with the points of the study's tables (P1-P4) and the junctions of the
path's segments marked."""

from __future__ import annotations

import os
from typing import Any, Dict, List, Sequence, Tuple

import numpy as np

from ..results import Study, _read_json, read_csv_columns
from .draw import FigureRecord, save, subplots
from .style import PAYLOAD_COLOURS, styled

#: How much slower than the motion on both sides a dip in the desired tip's speed must be to be a
#: junction of segments (sampled every 10 ms, a rest between bang-bang segments dips to under
#: 1 % of their top speeds; every 0.1 s, to about 10 %).
JUNCTION_DEPTH = 0.25


def _read_study_file(path: str) -> Dict[str, Any]:
    """A study file (scenarios/studies/*.yaml) as a dict; {} without PyYAML or the file."""
    try:
        import yaml
    except ImportError:
        return {}
    try:
        with open(path, encoding="utf-8") as stream:
            value = yaml.safe_load(stream)
    except (OSError, ValueError, yaml.YAMLError):
        return {}
    return value if isinstance(value, dict) else {}


def study_definition(study: Study) -> Dict[str, Any]:
    """The study's description: its study.json, completed by the keys of the study file it came
    from (scenarios/studies/*.yaml in flexarm's data folder, the one with the study's name), which
    study.json may not carry (the points). {} if neither is found."""
    description = dict(_read_json(os.path.join(study.folder, "study.json")) or {})
    try:
        from .._api import data_dir

        folder = os.path.join(data_dir(), "scenarios", "studies")
        files = sorted(os.listdir(folder))
    except (FileNotFoundError, OSError):
        return description
    for entry in files:
        if not entry.endswith((".yaml", ".yml")):
            continue
        source = _read_study_file(os.path.join(folder, entry))
        if source.get("name") == study.name:
            for key, value in source.items():
                description.setdefault(key, value)
            break
    return description


def _first_payload(data: Dict[str, np.ndarray]) -> np.ndarray:
    """The rows of frequency_along_path.csv of its first payload (each payload repeats the path)."""
    if "payload_kg" in data:
        return data["payload_kg"] == data["payload_kg"][0]
    return np.ones(len(data["t"]), dtype=bool)


def segment_ends(data: Dict[str, np.ndarray]) -> List[float]:
    """The times (s) at which the desired tip (x_ref, y_ref) passes from one segment of its path
    to the next, without the end of the last, to the output row (within a step).

    Every segment is travelled rest to rest (as flexarm.Trajectory documents) with a speed that
    rises and then falls, so the junctions are the rows where the sampled speed dips, between two
    motions, to under JUNCTION_DEPTH of the top speed on either side (a shallower dip is the
    round-off of a steady speed; a rest with no motion after it is the end of the path)."""
    if "x_ref" not in data or "y_ref" not in data:
        return []
    rows = _first_payload(data)
    t, x, y = data["t"][rows], data["x_ref"][rows], data["y_ref"][rows]
    if len(t) < 3 or np.any(np.diff(t) <= 0):
        return []
    speed = np.hypot(np.gradient(x, t), np.gradient(y, t))
    speed[speed < 1e-9 * np.max(speed)] = 0.0  # at rest but for round-off (the end's hold)
    ends: List[float] = []
    since = 0  # the first row of the current segment
    for k in range(1, len(t) - 1):
        if not (speed[k] < speed[k - 1] and speed[k] <= speed[k + 1]):
            continue
        before, after = np.max(speed[since:k]), np.max(speed[k:])
        if speed[k] < JUNCTION_DEPTH * min(before, after):
            ends.append(float(t[k]))
            since = k
    return ends


def point_times(data: Dict[str, np.ndarray], points: Sequence[Dict[str, Any]]
                ) -> List[Tuple[str, str, float]]:
    """(name, where, t) of each named point of the path: the time of the row of
    frequency_along_path.csv (of its first payload) whose desired tip (x_ref, y_ref) is nearest
    the point's tip, the earliest such row where the path passes the point twice (P1, the start
    of the arc, is also the end of the line)."""
    if "x_ref" not in data or "y_ref" not in data:
        return []
    rows = _first_payload(data)
    t, x, y = data["t"][rows], data["x_ref"][rows], data["y_ref"][rows]
    out = []
    for point in points:
        tip = point.get("tip") if isinstance(point, dict) else None
        if not isinstance(tip, (list, tuple)) or len(tip) != 2:
            continue
        distance = np.hypot(x - float(tip[0]), y - float(tip[1]))
        nearest = float(np.nanmin(distance))
        k = int(np.flatnonzero(distance <= nearest + 1e-9)[0])
        out.append((str(point.get("name", "")), str(point.get("where", "")), float(t[k])))
    return out


def _table_values(study: Study, name: str, column_unit: str) -> Dict[float, float]:
    """payload [kg] -> the value of column "<name><column_unit>" in a table of study.json with a
    "payload [g]" column (the frequencies at P1-P4); {} if there is none."""
    for table in study.tables:
        columns = [str(c) for c in table.get("columns") or []]
        if "payload [g]" in columns and f"{name}{column_unit}" in columns:
            p, c = columns.index("payload [g]"), columns.index(f"{name}{column_unit}")
            return {float(row[p]) / 1e3: float(row[c]) for row in table.get("rows") or []
                    if isinstance(row, list) and len(row) > max(p, c)
                    and isinstance(row[p], (int, float)) and isinstance(row[c], (int, float))}
    return {}


def _mark_times(ax, points: Sequence[Tuple[str, str, float]], junctions: Sequence[float]) -> None:
    """Dotted lines, named above the axes, at the points; solid ones at the segments' junctions."""
    for name, _, t in points:
        ax.axvline(t, color="0.35", linestyle=":", linewidth=1.1)
        ax.annotate(name, xy=(t, 1.0), xycoords=("data", "axes fraction"), xytext=(0, 2),
                    textcoords="offset points", ha="center", va="bottom", fontsize=8.5,
                    fontweight="bold", color="0.2")
    for t in junctions:
        ax.axvline(t, color="0.15", linestyle="-", linewidth=0.9, alpha=0.6)
        ax.annotate("arc | line" if len(junctions) == 1 else "segment end",
                    xy=(t, 0.0), xycoords=("data", "axes fraction"), xytext=(3, 3),
                    textcoords="offset points", ha="left", va="bottom", fontsize=7.5,
                    color="0.3")


@styled
def frequencies_figures(study: Study, folder: str) -> List[FigureRecord]:
    data = read_csv_columns(os.path.join(study.folder, "frequency_along_path.csv"))
    if data is None or "frequency_hz" not in data or "t" not in data:
        return []
    points = point_times(data, study_definition(study).get("points") or [])
    junctions = segment_ends(data)
    payloads = data.get("payload_kg", np.zeros_like(data["t"]))
    fig, axes = subplots(2, 1, figsize=(8.6, 6.8), sharex=True)
    for k, payload in enumerate(np.unique(payloads)):
        rows = payloads == payload
        colour = PAYLOAD_COLOURS[k % len(PAYLOAD_COLOURS)]
        label = f"payload {payload * 1e3:g} g"
        axes[0].plot(data["t"][rows], data["frequency_hz"][rows], color=colour, label=label)
        if "damping_ratio" in data:
            axes[1].plot(data["t"][rows], 100 * data["damping_ratio"][rows], color=colour,
                         label=label)
        for name, _, t in points:  # the tables' values at the points, on the curves
            frequency = _table_values(study, name, " [Hz]").get(float(payload))
            if frequency is not None:
                axes[0].plot([t], [frequency], marker="o", markersize=6, color=colour,
                             markerfacecolor="white", linestyle="none", zorder=5)
            damping = _table_values(study, name, "").get(float(payload))
            if damping is not None and "damping_ratio" in data:
                axes[1].plot([t], [100 * damping], marker="o", markersize=6, color=colour,
                             markerfacecolor="white", linestyle="none", zorder=5)
    for ax in axes:
        _mark_times(ax, points, junctions)
    pad = 14 if points else 6  # room for the points' names above the axes
    axes[0].set_ylabel("first mode frequency [Hz]")
    axes[0].set_title("First closed-loop mode along the path", pad=pad)
    axes[0].legend(loc="upper left", bbox_to_anchor=(0.035, 0.97))
    axes[1].set_ylabel("damping ratio [%]")
    axes[1].set_xlabel("t along the trajectory [s]")
    axes[1].set_title("Its damping ratio", pad=pad)
    axes[1].legend(loc="upper left", bbox_to_anchor=(0.035, 0.97))
    fig.suptitle("Frequencies: the first mode as the arm moves along the path", fontsize=12)
    fig.tight_layout()
    caption = ("The arm linearised at rest at each point of the path with the PD gains as joint "
               "stiffness: the frequency and damping ratio of its first mode, for each payload. "
               "A fixed shaper is tuned to one point of these curves.")
    if points:
        caption += (" Dotted lines: the points of the study's tables, at the time the desired tip "
                    "passes them: " + "; ".join(f"{name} ({where}) t = {t:.3g} s"
                                               for name, where, t in points) + ".")
        if any(_table_values(study, name, " [Hz]") for name, _, _ in points):
            caption += " Open circles: the tables' values there."
    if junctions:
        caption += (" Solid line: the end of one segment and the start of the next ("
                    + ", ".join(f"t = {t:g} s" for t in junctions) + ").")
    return [save(fig, folder, study.name, "frequencies_along_path",
                 "Frequencies: first mode along the path", caption)]
