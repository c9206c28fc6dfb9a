"""Drawing helpers the studies' figures share: making and saving a figure, a run's colour and
line, curves over time that keep a diverged run off the scale, time panels with a zoom on an
early divergence, and the marks of when a command comes to rest.

A run that diverged (summary "complete": false) does not set the scale: the axes are fitted to
the runs that completed and the diverged run is drawn until it leaves them, with a × where it
stopped and when in its legend.
"""

from __future__ import annotations

import contextlib
import math
import os
from dataclasses import dataclass
from typing import (Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence,
                    Tuple)

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..results import Run
from .style import FEEDFORWARD, MANY_RUNS, RESPONSE_STYLE, RIGID, SHAPED, UNSHAPED


# ---- Figures and their files --------------------------------------------------------------------

@dataclass
class FigureRecord:
    """A figure written to disk: its study, file stem, title and caption, and its two files."""

    study: str
    name: str
    title: str
    caption: str
    png: str
    svg: str


def new_figure(figsize: Tuple[float, float]) -> Figure:
    """A figure on Agg's canvas, outside pyplot: it needs no display, selects no backend for the
    program, and is freed with its last reference (no plt.close)."""
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


def subplots(nrows: int = 1, ncols: int = 1, *, figsize: Tuple[float, float], **kwargs):
    """(figure, axes) as plt.subplots gives them, on :func:`new_figure`."""
    fig = new_figure(figsize)
    return fig, fig.subplots(nrows, ncols, **kwargs)


def save(fig: Figure, folder: str, study: str, name: str, title: str,
         caption: str) -> FigureRecord:
    """Writes folder/name.png and folder/name.svg."""
    os.makedirs(folder, exist_ok=True)
    png = os.path.join(folder, f"{name}.png")
    svg = os.path.join(folder, f"{name}.svg")
    fig.savefig(png)
    fig.savefig(svg)
    return FigureRecord(study, name, title, caption, png, svg)


# ---- A run's colour and line --------------------------------------------------------------------

#: Colours for studies whose runs differ in something other than rigid/shaped (run name ->
#: colour), set for the time of a study's figures by :func:`run_styles`.
run_style_override: Dict[str, str] = {}
#: Line styles for runs that would hide another run's curve (run name -> linestyle).
run_dash_override: Dict[str, object] = {}


@contextlib.contextmanager
def run_styles(colours: Optional[Mapping[str, str]] = None,
               dashes: Optional[Mapping[str, object]] = None) -> Iterator[None]:
    """Runs drawn in the given colours and dashes inside the block; the names are forgotten
    after it, so that a study's colours do not leak into the next study's figures."""
    colours, dashes = dict(colours or {}), dict(dashes or {})
    run_style_override.update(colours)
    run_dash_override.update(dashes)
    try:
        yield
    finally:
        for name in colours:
            run_style_override.pop(name, None)
        for name in dashes:
            run_dash_override.pop(name, None)


def run_colour(run: Run) -> str:
    if run.name in run_style_override:
        return run_style_override[run.name]
    if run.rigid:
        return RIGID
    if "ff" in run.name.split("_") or "feedforward" in run.name:
        return FEEDFORWARD
    return SHAPED if run.shaper else UNSHAPED


def run_style(run: Run) -> Dict[str, Any]:
    style: Dict[str, Any] = {"color": run_colour(run), "label": run.label, "linewidth": 1.4}
    if run.rigid:
        style["linestyle"] = "-."
    if run.name in run_dash_override:
        style["linestyle"] = run_dash_override[run.name]
    return style


def response_style(run: Run) -> Dict[str, Any]:
    """A hub-angle response: wide and pale, in the run's colour."""
    return {"color": run_colour(run), "label": run.label, **RESPONSE_STYLE}


def link_count(runs: Sequence[Run]) -> int:
    return max((run.link_count for run in runs), default=0)


def runs_by_payload(runs: Sequence[Run]) -> Dict[float, List[Run]]:
    """The runs grouped by payload (kg), lightest first, an unknown payload (NaN) last."""
    groups: Dict[float, List[Run]] = {}
    for run in runs:
        payload = run.payload_kg if run.payload_kg is not None else math.nan
        groups.setdefault(payload, []).append(run)
    return dict(sorted(groups.items(), key=lambda item: (math.isnan(item[0]), item[0])))


def coinciding_runs(groups: Sequence[Sequence[Run]], column_prefix: str = "tip_deflection_",
                    tolerance: float = 0.05, scale_runs: Sequence[Run] = ()
                    ) -> Dict[str, Tuple[Run, float]]:
    """Runs whose curves nearly coincide with those of an earlier run of their group: run name ->
    (the earlier run, the largest gap). Nearly: every column <prefix>1, <prefix>2, ... within
    `tolerance` of that column's largest magnitude over the runs and `scale_runs` (the others on
    the same axes): 5 %, a line's width or two on the figure. Runs that diverged are left out."""
    runs = [run for group in groups for run in group if not run.diverged]
    links = link_count(runs)
    peaks = []
    for i in range(links):
        values = [np.nanmax(np.abs(run.column(f"{column_prefix}{i + 1}")))
                  for run in runs + [r for r in scale_runs if not r.diverged]
                  if run.column(f"{column_prefix}{i + 1}") is not None]
        peaks.append(float(max(values)) if values else math.nan)
    twins: Dict[str, Tuple[Run, float]] = {}
    for group in groups:
        group = [run for run in group if not run.diverged]
        for k, run in enumerate(group):
            for earlier in group[:k]:
                if earlier.name in twins:
                    continue
                gaps = []
                for i in range(links):
                    a, b = (r.column(f"{column_prefix}{i + 1}") for r in (run, earlier))
                    if a is None or b is None or len(a) != len(b):
                        gaps = []
                        break
                    gaps.append((float(np.nanmax(np.abs(a - b))), peaks[i]))
                if gaps and all(gap < tolerance * peak for gap, peak in gaps):
                    twins[run.name] = (earlier, max(gap for gap, _ in gaps))
                    break
    return twins


def twins_note(twins: Dict[str, Tuple[Run, float]], runs: Sequence[Run], unit: float = 1e3,
               unit_name: str = "mm") -> str:
    """The caption's sentence for each run drawn dashed because it nearly hides another."""
    labels = {run.name: run.label for run in runs}
    return "".join(f" {labels.get(name, name)} is dashed: it nearly coincides with "
                   f"{earlier.label} (at most {unit * gap:.2g} {unit_name} apart)."
                   for name, (earlier, gap) in twins.items())


# ---- When the command comes to rest -------------------------------------------------------------

def motion_end(run: Run) -> Optional[float]:
    """When the command comes to rest (s): summary's trajectory.settle_time (shaping included),
    else the last time the desired tip moves."""
    trajectory = run.summary.get("trajectory") if isinstance(run.summary, dict) else None
    if isinstance(trajectory, dict) and isinstance(trajectory.get("settle_time"), (int, float)):
        return float(trajectory["settle_time"])
    t, xr, yr = run.column("t"), run.column("x_ref"), run.column("y_ref")
    if t is None or xr is None or yr is None or len(t) < 2:
        return None
    moving = np.nonzero(np.hypot(np.diff(xr), np.diff(yr)) > 1e-12)[0]
    return float(t[moving[-1] + 1]) if len(moving) else None


def mark_motion_end(ax, runs: Iterable[Run],
                    colour: Optional[Callable[[Run], str]] = None) -> None:
    """Dotted vertical lines, in each run's colour, where its command comes to rest."""
    seen: List[float] = []
    for run in runs:
        if run.diverged:  # it never got there
            continue
        end = motion_end(run)
        if end is None or any(abs(end - other) < 1e-6 for other in seen):
            continue
        ax.axvline(end, color=(colour or run_colour)(run), linestyle=":", linewidth=1.1)
        if not seen:
            ax.annotate("command at rest", xy=(end, 0.0), xycoords=("data", "axes fraction"),
                        xytext=(3, 3), textcoords="offset points", fontsize=7.5, color="0.4",
                        annotation_clip=True)  # not drawn where `end` is off the axis (a zoom)
        seen.append(end)


# ---- Runs that diverged -------------------------------------------------------------------------

def diverged_label(run: Run) -> str:
    """The legend label of a run, with when it diverged if it did."""
    if not run.diverged:
        return run.label
    reached = run.time_reached
    return (f"{run.label}: diverged at t = {reached:.3g} s" if reached is not None
            else f"{run.label}: diverged")


def fitted_limits(arrays: Sequence[np.ndarray], log: bool = False,
                  margin: float = 0.06) -> Optional[Tuple[float, float]]:
    """Limits that hold every finite value of `arrays` (positive ones on a log axis), with a
    margin; None if there is none."""
    values = np.concatenate([np.ravel(np.asarray(a, dtype=float)) for a in arrays]) if arrays \
        else np.zeros(0)
    values = values[np.isfinite(values)]
    if log:
        values = values[values > 0]
    if len(values) == 0:
        return None
    low, high = float(values.min()), float(values.max())
    if log:
        ratio = (high / low) ** margin if high > low else 2.0
        return low / ratio, high * ratio
    span = high - low
    pad = margin * span if span > 0 else max(abs(high), 1e-12) * 0.1
    return low - pad, high + pad


def diverged_marker(ax, colour: str, x: float, y: float) -> None:
    """The × where a diverged run stopped (or left the axes)."""
    ax.plot([x], [y], linestyle="none", marker="X", markersize=8, color=colour,
            markeredgecolor="white", markeredgewidth=0.8, clip_on=False, zorder=6)


def legend_proxy(ax, style: Dict[str, Any], label: str, marker: Optional[str] = None) -> None:
    """An entry in the legend without data (ax.plot of nothing)."""
    keys = ("color", "linestyle", "linewidth", "alpha", "drawstyle")
    ax.plot([], [], label=label, marker=marker, markersize=7 if marker else None,
            markeredgecolor="white" if marker else None,
            **{key: style[key] for key in keys if key in style})


def plot_series(ax, series: Iterable[Tuple[Run, Optional[np.ndarray], Optional[np.ndarray]]],
                style: Optional[Callable[[Run], Dict[str, Any]]] = None, log: bool = False,
                **extra) -> bool:
    """Plots (run, t, y) curves. The runs that completed are drawn whole. When some runs
    diverged and others completed, the y axis is fitted to the completed ones, and each diverged
    run is drawn up to where it leaves the axis, with a × on the axis's edge at its summary's
    time_reached and "diverged at t = ... s" in its label. False if there was nothing to draw."""
    style = style or run_style
    series = [(run, np.asarray(t, dtype=float), np.asarray(y, dtype=float))
              for run, t, y in series if t is not None and y is not None]
    if not series:
        return False
    completed = [item for item in series if not item[0].diverged]
    diverged = [item for item in series if item[0].diverged]
    for run, t, y in completed:
        ax.plot(t, y, **{**style(run), **extra})
    limits = fitted_limits([y for _, _, y in completed], log) if completed and diverged else None
    if limits is not None:
        ax.set_ylim(*limits)
    for run, t, y in diverged:
        line = {**style(run), **extra}
        line.pop("label", None)
        if limits is None:
            stop, edge = len(y), (y[-1] if len(y) else math.nan)
        else:
            low, high = limits
            outside = np.flatnonzero(~((y >= low) & (y <= high)))
            stop = outside[0] + 1 if len(outside) else len(y)  # through the first point outside
            edge = (low if y[outside[0]] < low else high) if len(outside) else y[-1]
        ax.plot(t[:stop], y[:stop], **line)
        legend_proxy(ax, line, diverged_label(run), marker="X")
        reached = run.time_reached if run.time_reached is not None else (t[-1] if len(t) else 0)
        if math.isfinite(edge):
            diverged_marker(ax, line["color"], reached, edge)
    return True


# ---- Panels over time ---------------------------------------------------------------------------

def early_divergence(runs: Sequence[Run]) -> Optional[float]:
    """The end of a window that shows where the diverged runs stopped (1.25 times the latest
    time_reached), when they all stopped within the first tenth of the completed runs' time span
    (they would be a cluster at t = 0 on the full axis); else None."""
    reached = [run.time_reached for run in runs if run.diverged and run.time_reached is not None]
    spans = [float(run.column("t")[-1]) for run in runs
             if not run.diverged and run.column("t") is not None and len(run.column("t"))]
    if not reached or not spans or max(reached) > 0.1 * max(spans):
        return None
    return 1.25 * max(reached)


def time_panels(runs: Sequence[Run], rows: int):
    """One panel per row over the whole run; when runs diverged early, a narrow panel on the left
    of each zoomed on their divergence (early_divergence). (fig, axes, zooms or Nones)."""
    window = early_divergence(runs)
    if window is None:
        width = 11.5 if len(runs) > MANY_RUNS else 8  # room for a legend beside the panels
        fig, axes = subplots(rows, 1, figsize=(width, 2.6 * rows + 0.6), sharex=True,
                             squeeze=False)
        return fig, list(axes[:, 0]), [None] * rows
    fig, axes = subplots(rows, 2, figsize=(13.5, 2.8 * rows + 0.8), squeeze=False,
                         gridspec_kw={"width_ratios": [1, 2.6]})
    for ax in axes[:, 0]:
        ax.set_xlim(0.0, window)
        ax.set_title(f"zoom: the first {1e3 * window:.0f} ms", fontsize=9.5)
    for ax in axes[1:, 1]:
        ax.sharex(axes[0, 1])
    return fig, list(axes[:, 1]), list(axes[:, 0])


def time_legend(ax, outside: bool) -> None:
    """The legend inside the axes where it fits best, or beside them on the right."""
    if outside:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    else:
        ax.legend(loc="best")


def finish_zooms(axes, zooms) -> None:
    """Each zoom on the scale of its full panel; the time axis labelled under the last row."""
    for ax, zoom in zip(axes, zooms):
        if zoom is not None:
            zoom.set_xlim(0.0, zoom.get_xlim()[1])
            zoom.set_ylim(ax.get_ylim())
    axes[-1].set_xlabel("t [s]")
    if zooms[-1] is not None:
        zooms[-1].set_xlabel("t [s]")


def draw_deflection(ax, runs: Sequence[Run], link: int,
                    style: Optional[Callable[[Run], Dict[str, Any]]] = None) -> bool:
    """Tip deflection of link `link` (from 0) in mm, with the line at zero and the command's end."""
    drawn = plot_series(ax, [(run, run.column("t"), 1e3 * run.column(f"tip_deflection_{link + 1}"))
                             for run in runs
                             if run.column(f"tip_deflection_{link + 1}") is not None],
                        style=style)
    ax.axhline(0.0, color="black", linewidth=0.6)
    mark_motion_end(ax, runs, (lambda run: style(run)["color"]) if style else None)
    return drawn
