"""Figures of the studies of ``flexarm reproduce``, with matplotlib's Agg backend.

Each study has a function that draws its figures from the runs on disk and returns
:class:`FigureRecord` entries; every figure is saved as PNG and SVG. A run or a column that is
missing is left out of the figure (and a figure with nothing to draw is not made), so figures
can be drawn from a partial output. Colours follow one convention throughout: rigid arm grey,
flexible arm unshaped red, shaped blue, the desired path black dashed; where several shaped runs
share a figure, each shaper has its own colour (:data:`SHAPER_COLOURS`). A run that diverged
(summary "complete": false) does not set the scale: the axes are fitted to the runs that
completed and the diverged run is drawn until it leaves them, with a × where it stopped.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from .results import Run, Study, read_csv_columns  # noqa: E402

RIGID = "#7f7f7f"
UNSHAPED = "#d62728"
SHAPED = "#1f77b4"
FEEDFORWARD = "#2ca02c"
DESIRED = "black"
PAYLOAD_COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"]
#: Runs told apart by colour alone (ColorBrewer's Dark2: PAYLOAD_COLOURS and three more).
RUN_COLOURS = PAYLOAD_COLOURS + ["#e6ab02", "#a6761d", "#1f78b4"]
#: One colour per shaper where several share a figure, in the order of the study's runs: blue
#: first (the shaped colour), never the red of the unshaped run, the grey of the rigid arm or the
#: black of the desired path.
SHAPER_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#bcbd22",
                  "#17becf", "#393b79", "#e6ab02", "#637939", "#843c39"]
#: More runs than this on a figure put its legend beside (or below) the panels, once.
MANY_RUNS = 4
#: Joints told apart where one run's joints share a panel.
JOINT_COLOURS = [UNSHAPED, "#7570b3", "#e6ab02", "#1b9e77"]
#: A hub-angle response is drawn wide and pale so that its command, thin and dashed in the same
#: colour on top of it, shows even where the two coincide.
RESPONSE_STYLE = {"linewidth": 2.6, "alpha": 0.5, "solid_capstyle": "butt"}
COMMAND_STYLE = {"linewidth": 1.0, "linestyle": (0, (4.0, 2.0)), "alpha": 1.0}

plt.rcParams.update({
    "figure.dpi": 100,
    "savefig.dpi": 110,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 8.5,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    "svg.fonttype": "none",
})


@dataclass
class FigureRecord:
    """A figure written to disk: its study, file stem, title and caption, and its two files."""

    study: str
    name: str
    title: str
    caption: str
    png: str
    svg: str


def _save(fig, folder: str, study: str, name: str, title: str, caption: str) -> FigureRecord:
    os.makedirs(folder, exist_ok=True)
    png = os.path.join(folder, f"{name}.png")
    svg = os.path.join(folder, f"{name}.svg")
    fig.savefig(png)
    fig.savefig(svg)
    plt.close(fig)
    return FigureRecord(study, name, title, caption, png, svg)


# Colours for studies whose runs differ in something other than rigid/shaped (run name -> colour).
run_style_override: Dict[str, str] = {}


def run_colour(run: Run) -> str:
    if run.name in run_style_override:
        return run_style_override[run.name]
    if run.rigid:
        return RIGID
    if "ff" in run.name.split("_") or "feedforward" in run.name:
        return FEEDFORWARD
    return SHAPED if run.shaper else UNSHAPED


# Line styles for runs that would hide another run's curve (run name -> linestyle).
run_dash_override: Dict[str, object] = {}


def run_style(run: Run) -> Dict[str, object]:
    style: Dict[str, object] = {"color": run_colour(run), "label": run.label, "linewidth": 1.4}
    if run.rigid:
        style["linestyle"] = "-."
    if run.name in run_dash_override:
        style["linestyle"] = run_dash_override[run.name]
    return style


TWIN_DASH = (0, (5, 2))


def coinciding_runs(groups: Sequence[Sequence[Run]], column_prefix: str = "tip_deflection_",
                    tolerance: float = 0.05, scale_runs: Sequence[Run] = ()
                    ) -> Dict[str, Tuple[Run, float]]:
    """Runs whose curves nearly coincide with those of an earlier run of their group: run name ->
    (the earlier run, the largest gap). Nearly: every column <prefix>1, <prefix>2, ... within
    `tolerance` of that column's largest magnitude over the runs and `scale_runs` (the others on
    the same axes): 5 %, a line's width or two on the figure. Runs that diverged are left out."""
    runs = [run for group in groups for run in group if not run.diverged]
    links = _link_count(runs)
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


def _twins_note(twins: Dict[str, Tuple[Run, float]], runs: Sequence[Run], unit: float = 1e3,
                unit_name: str = "mm") -> str:
    labels = {run.name: run.label for run in runs}
    return "".join(f" {labels.get(name, name)} is dashed: it nearly coincides with "
                   f"{earlier.label} (at most {unit * gap:.2g} {unit_name} apart)."
                   for name, (earlier, gap) in twins.items())


def tip_error(run: Run) -> Optional[np.ndarray]:
    """|p - p_ref| at each output time (m): the time-aligned tracking error."""
    x, y, xr, yr = (run.column(c) for c in ("x", "y", "x_ref", "y_ref"))
    if x is None or y is None or xr is None or yr is None:
        return None
    return np.hypot(x - xr, y - yr)


def residual_summary(run: Run) -> Dict[str, object]:
    """summary.json's "residual" block (or tracking.residual in older outputs), or {}."""
    summary = run.summary if isinstance(run.summary, dict) else {}
    value = summary.get("residual")
    if not isinstance(value, dict):
        tracking = summary.get("tracking")
        value = tracking.get("residual") if isinstance(tracking, dict) else None
    return value if isinstance(value, dict) else {}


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


def _mark_motion_end(ax, runs: Iterable[Run],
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


def _link_count(runs: Sequence[Run]) -> int:
    return max((run.link_count for run in runs), default=0)


# ---- Runs that diverged -------------------------------------------------------------------------

def diverged_label(run: Run) -> str:
    """The legend label of a run, with when it diverged if it did."""
    if not run.diverged:
        return run.label
    reached = run.time_reached
    return (f"{run.label}: diverged at t = {reached:.3g} s" if reached is not None
            else f"{run.label}: diverged")


def _fitted_limits(arrays: Sequence[np.ndarray], log: bool = False,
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


def _diverged_marker(ax, colour: str, x: float, y: float) -> None:
    ax.plot([x], [y], linestyle="none", marker="X", markersize=8, color=colour,
            markeredgecolor="white", markeredgewidth=0.8, clip_on=False, zorder=6)


def _legend_proxy(ax, style: Dict[str, Any], label: str, marker: Optional[str] = None) -> None:
    """An entry in the legend without data (ax.plot of nothing)."""
    keys = ("color", "linestyle", "linewidth", "alpha", "drawstyle")
    ax.plot([], [], label=label, marker=marker, markersize=7 if marker else None,
            markeredgecolor="white" if marker else None,
            **{key: style[key] for key in keys if key in style})


def _plot_series(ax, series: Iterable[Tuple[Run, Optional[np.ndarray], Optional[np.ndarray]]],
                 style: Callable[[Run], Dict[str, Any]] = None, log: bool = False,
                 **extra) -> bool:
    """Plots (run, t, y) curves. The runs that completed are drawn whole. When some runs
    diverged and others completed, the y axis is fitted to the completed ones, and each diverged
    run is drawn up to where it leaves the axis, with a × on the axis's edge at its summary's
    time_reached and "diverged at t = ... s" in its label."""
    style = style or run_style
    series = [(run, np.asarray(t, dtype=float), np.asarray(y, dtype=float))
              for run, t, y in series if t is not None and y is not None]
    if not series:
        return False
    completed = [item for item in series if not item[0].diverged]
    diverged = [item for item in series if item[0].diverged]
    for run, t, y in completed:
        ax.plot(t, y, **{**style(run), **extra})
    limits = _fitted_limits([y for _, _, y in completed], log) if completed and diverged else None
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
        _legend_proxy(ax, line, diverged_label(run), marker="X")
        reached = run.time_reached if run.time_reached is not None else (t[-1] if len(t) else 0)
        if math.isfinite(edge):
            _diverged_marker(ax, line["color"], reached, edge)
    return True


def _box_exit(points: np.ndarray, box: Tuple[float, float, float, float]) -> Tuple[int, np.ndarray]:
    """The rows of a 2-D polyline inside `box` (x0, x1, y0, y1) before it first leaves it, and
    the point where it crosses the box's edge (the last point if it never leaves)."""
    x0, x1, y0, y1 = box
    inside = ((points[:, 0] >= x0) & (points[:, 0] <= x1) & (points[:, 1] >= y0)
              & (points[:, 1] <= y1))
    outside = np.flatnonzero(~inside)
    if len(outside) == 0:
        return len(points), points[-1]
    k = outside[0]
    if k == 0:
        return 0, points[0]
    a, b = points[k - 1], points[k]
    if not np.all(np.isfinite(b)):
        return k, a
    s = 1.0  # the fraction of the step a -> b inside the box
    for axis, (low, high) in enumerate(((x0, x1), (y0, y1))):
        step = b[axis] - a[axis]
        if step > 0 and b[axis] > high:
            s = min(s, (high - a[axis]) / step)
        elif step < 0 and b[axis] < low:
            s = min(s, (low - a[axis]) / step)
    return k, a + max(0.0, s) * (b - a)


# ---- Building blocks shared by the studies ----------------------------------------------------

def _response_style(run: Run) -> Dict[str, Any]:
    return {"color": run_colour(run), "label": run.label, **RESPONSE_STYLE}


def _command_style_key(ax) -> List[Line2D]:
    """Legend entries that say which line is the response and which the command."""
    return [Line2D([], [], color="0.3", label="solid: hub angle θ (response)", **RESPONSE_STYLE),
            Line2D([], [], color="0.3", label="dashed: its command θ_ref", **COMMAND_STYLE)]


def hub_angles_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                      caption: str, show_reference: bool = True) -> Optional[FigureRecord]:
    """Each run's hub angles (wide, pale, solid) and, with show_reference, its command theta_ref_i
    (thin, dashed, in the same colour: the shaped command for a shaped run)."""
    runs = [run for run in runs if run.column("t") is not None and run.link_count > 0]
    links = _link_count(runs)
    if not runs or links == 0:
        return None
    lags = [run for run in runs if show_reference and run.column("theta_ref_1") is not None]
    heights = [2.6] * links + ([1.9] if lags else [])
    many = len(runs) > MANY_RUNS  # legends beside the panels rather than over the curves
    fig, axes = plt.subplots(len(heights), 1, figsize=(11.5 if many else 8, sum(heights) + 0.6),
                             sharex=True, squeeze=False, gridspec_kw={"height_ratios": heights})
    joint_styles = ("-", ":", "-.", (0, (1, 3)))
    if lags:  # the response against its command, which the angles' scale does not show
        ax = axes[links, 0]
        for run in lags:
            for i, linestyle in zip(range(links), joint_styles):
                reference = run.column(f"theta_ref_{i + 1}")
                if reference is not None and run.column(f"theta_{i + 1}") is not None:
                    ax.plot(run.column("t"), np.degrees(run.column(f"theta_{i + 1}") - reference),
                            color=run_colour(run), linestyle=linestyle, linewidth=1.2,
                            label=f"{run.label}, joint {i + 1}")
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_ylabel("θ − θ_ref [deg]")
        ax.set_title("Response minus command, θ − θ_ref, per joint")
        if many:  # the runs' colours are in the legend above; say which joint is which
            ax.legend(handles=[Line2D([], [], color="0.3", linestyle=style, linewidth=1.2,
                                      label=f"joint {i + 1}")
                               for i, style in zip(range(links), joint_styles)],
                      loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
                      borderaxespad=0.0)
        else:
            ax.legend(loc="best", ncol=2, fontsize=7.5)
    for i in range(links):
        ax = axes[i, 0]
        theta = [(run, run.column("t"), run.column(f"theta_{i + 1}")) for run in runs]
        _plot_series(ax, [(run, t, np.degrees(y)) for run, t, y in theta if y is not None],
                     style=_response_style)
        commands = False
        for run in runs:
            reference = run.column(f"theta_ref_{i + 1}")
            if show_reference and reference is not None:
                ax.plot(run.column("t"), np.degrees(reference), color=run_colour(run),
                        zorder=4, **COMMAND_STYLE)
                commands = True
        handles, _ = ax.get_legend_handles_labels()
        handles += _command_style_key(ax) if commands else []
        if not many:
            ax.legend(handles=handles, loc="best")
        elif i == 0:  # one legend for every panel
            ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
                      borderaxespad=0.0)
        ax.set_ylabel(f"θ{i + 1} [deg]")
        ax.set_title(f"Hub angle of joint {i + 1}")
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, name, title, caption)


def tip_deflections_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                           caption: str) -> Optional[FigureRecord]:
    runs = [run for run in runs if run.column("t") is not None
            and run.column("tip_deflection_1") is not None]
    links = _link_count(runs)
    if not runs or links == 0:
        return None
    fig, axes, zooms = _time_panels(runs, links)
    many = len(runs) > MANY_RUNS
    for i in range(links):
        for ax in (axes[i], zooms[i]):
            if ax is not None:
                _draw_deflection(ax, runs, i)
                ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
        axes[i].set_title(f"Tip deflection of link {i + 1}")
        if i == 0 or not many:
            _time_legend(axes[i], zooms[i] is not None or many)
    _finish_zooms(axes, zooms)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, name, title, caption)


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


def _time_panels(runs: Sequence[Run], rows: int):
    """One panel per row over the whole run; when runs diverged early, a narrow panel on the left
    of each zoomed on their divergence (early_divergence). (fig, axes, zooms or Nones)."""
    window = early_divergence(runs)
    if window is None:
        width = 11.5 if len(runs) > MANY_RUNS else 8  # room for a legend beside the panels
        fig, axes = plt.subplots(rows, 1, figsize=(width, 2.6 * rows + 0.6), sharex=True,
                                 squeeze=False)
        return fig, list(axes[:, 0]), [None] * rows
    fig, axes = plt.subplots(rows, 2, figsize=(13.5, 2.8 * rows + 0.8), squeeze=False,
                             gridspec_kw={"width_ratios": [1, 2.6]})
    for ax in axes[:, 0]:
        ax.set_xlim(0.0, window)
        ax.set_title(f"zoom: the first {1e3 * window:.0f} ms", fontsize=9.5)
    for ax in axes[1:, 1]:
        ax.sharex(axes[0, 1])
    return fig, list(axes[:, 1]), list(axes[:, 0])


def _time_legend(ax, outside: bool) -> None:
    """The legend inside the axes where it fits best, or beside them on the right."""
    if outside:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0.0)
    else:
        ax.legend(loc="best")


def _finish_zooms(axes, zooms) -> None:
    for ax, zoom in zip(axes, zooms):
        if zoom is not None:
            zoom.set_xlim(0.0, zoom.get_xlim()[1])
            zoom.set_ylim(ax.get_ylim())
    axes[-1].set_xlabel("t [s]")
    if zooms[-1] is not None:
        zooms[-1].set_xlabel("t [s]")


def _draw_deflection(ax, runs: Sequence[Run], link: int,
                     style: Callable[[Run], Dict[str, Any]] = None) -> bool:
    """Tip deflection of link `link` (from 0) in mm, with the line at zero and the command's end."""
    drawn = _plot_series(ax, [(run, run.column("t"), 1e3 * run.column(f"tip_deflection_{link + 1}"))
                              for run in runs
                              if run.column(f"tip_deflection_{link + 1}") is not None],
                         style=style)
    ax.axhline(0.0, color="black", linewidth=0.6)
    _mark_motion_end(ax, runs, (lambda run: style(run)["color"]) if style else None)
    return drawn


def _desired_path_run(runs: Sequence[Run]) -> Optional[Run]:
    """The run whose x_ref, y_ref draw the desired path: a complete one if there is one."""
    candidates = [run for run in runs if run.column("x_ref") is not None]
    return next((run for run in candidates if not run.diverged), None) or next(iter(candidates),
                                                                                None)


def _draw_path(ax, runs: Sequence[Run], desired_label: str = "desired path") -> bool:
    drawn = False
    reference = _desired_path_run(runs)
    box_points = []
    if reference is not None:
        ax.plot(reference.column("x_ref"), reference.column("y_ref"), color=DESIRED,
                linestyle="--", linewidth=1.2, label=desired_label, zorder=5)
        box_points.append(np.column_stack([reference.column("x_ref"), reference.column("y_ref")]))
        drawn = True
    tips = [(run, np.column_stack([run.column("x"), run.column("y")])) for run in runs
            if run.column("x") is not None and run.column("y") is not None]
    completed = [(run, tip) for run, tip in tips if not run.diverged]
    for run, tip in completed:
        ax.plot(tip[:, 0], tip[:, 1], **run_style(run))
        box_points.append(tip)
        drawn = True
    box = None
    if len(completed) < len(tips) and completed:
        limits = [_fitted_limits([np.concatenate(box_points)[:, k]], margin=0.05) for k in (0, 1)]
        if limits[0] and limits[1]:
            box = (*limits[0], *limits[1])
            ax.set_xlim(*limits[0])
            ax.set_ylim(*limits[1])
    for run, tip in tips:
        if not run.diverged:
            continue
        line = run_style(run)
        line.pop("label")
        stop, exit_point = _box_exit(tip, box) if box else (len(tip), tip[-1])
        path = np.vstack([tip[:stop], exit_point[None]]) if stop < len(tip) else tip
        ax.plot(path[:, 0], path[:, 1], **line)
        _legend_proxy(ax, line, diverged_label(run), marker="X")
        _diverged_marker(ax, line["color"], *exit_point)
        drawn = True
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    return drawn


PATH_ERROR_TITLE = "Distance from the tip to the desired path"
TIME_ALIGNED_TITLE = "Time-aligned error (includes the shaper's delay)"


def _draw_error_to_path(ax, runs: Sequence[Run], log: bool = False) -> bool:
    """The distance from the tip to the desired path (the polyline of x_ref, y_ref), in mm."""
    series = [(run, run.column("t"), 1e3 * run.path_error) for run in runs
              if run.path_error is not None]
    drawn = _plot_series(ax, series, log=log)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("distance to the path [mm]")
    _mark_motion_end(ax, runs)
    return drawn


def _draw_tracking_error(ax, runs: Sequence[Run], log: bool = False) -> bool:
    """|p(t) - p_ref(t)| in mm: the time-aligned error, which counts a shaper's delay."""
    series = [(run, run.column("t"), 1e3 * tip_error(run)) for run in runs
              if tip_error(run) is not None]
    drawn = _plot_series(ax, series, log=log)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|p(t) − p_ref(t)| [mm]")
    _mark_motion_end(ax, runs)
    return drawn


def tip_path_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                    caption: str) -> Optional[FigureRecord]:
    """Left: the tip in the plane. Right, top: its distance to the desired path; right, bottom:
    the time-aligned error |p(t) - p_ref(t)|, which also counts any delay along the path."""
    runs = [run for run in runs if run.column("x") is not None]
    if not runs:
        return None
    many = len(runs) > MANY_RUNS
    fig = plt.figure(figsize=(13, 6.6 + (0.22 * ((len(runs) + 2) // 2) if many else 0)))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.05, 1])
    left = fig.add_subplot(grid[:, 0])
    top = fig.add_subplot(grid[0, 1])
    bottom = fig.add_subplot(grid[1, 1], sharex=top)
    _draw_path(left, runs)
    left.set_title("Tip path in the plane")
    if many:  # below the path, for every panel
        left.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=8)
    else:
        left.legend(loc="best")
    if _draw_error_to_path(top, runs):
        top.set_title(PATH_ERROR_TITLE)
        if not many:
            top.legend(loc="best")
        top.set_xlabel("")
    else:
        top.set_visible(False)
    if _draw_tracking_error(bottom, runs):
        bottom.set_title(TIME_ALIGNED_TITLE)
    else:
        bottom.set_visible(False)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, name, title, caption)


# ---- The studies -------------------------------------------------------------------------------

def _read_yaml(path: Optional[str]) -> Optional[dict]:
    if not path:
        return None
    try:
        import yaml
    except ImportError:
        return None
    try:
        with open(path, encoding="utf-8") as stream:
            value = yaml.safe_load(stream)
    except (OSError, ValueError, yaml.YAMLError):
        return None
    return value if isinstance(value, dict) else None


def _number(value, default: float = 0.0) -> float:
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) \
        else default


@dataclass
class RigidChain:
    """A chain of uniform rigid rods in the plane, as a scenario's arm: lengths (m), masses per
    length (kg/m), hub inertias (kg m², each turning with its own link), a point payload at the
    last tip (kg, kg m²), and gravity (m/s²) along −y."""

    lengths: np.ndarray
    mass_per_length: np.ndarray
    hub_inertia: np.ndarray
    payload_mass: float = 0.0
    payload_inertia: float = 0.0
    gravity: float = 0.0

    @staticmethod
    def from_scenario(scenario: dict) -> "RigidChain":
        """From a scenario's parsed ``arm:`` block (mass per length given or from density and
        section)."""
        arm = scenario.get("arm") or {}
        lengths, masses, hubs = [], [], []
        for link in arm.get("links") or []:
            lengths.append(_number(link.get("length")))
            if "mass_per_length" in link:
                masses.append(_number(link.get("mass_per_length")))
            else:
                section = link.get("section") or {}
                masses.append(_number(link.get("density")) * _number(section.get("width"))
                              * _number(section.get("thickness")))
            hubs.append(_number(link.get("hub_inertia")))
        payload = arm.get("payload") or {}
        return RigidChain(np.array(lengths), np.array(masses), np.array(hubs),
                          _number(payload.get("mass")), _number(payload.get("inertia")),
                          _number(arm.get("gravity")))

    def _terms(self):
        """A (N x N) with M(phi)_ik = A_ik cos(phi_i - phi_k) + diag(extra), and the gravity
        moments b_i (dV/dphi_i = g b_i cos phi_i), for absolute link angles phi."""
        L, m = self.lengths, self.mass_per_length * self.lengths
        n = len(L)
        arms = np.zeros((n + 1, n))  # arms[j, i]: lever of link i's rate in body j's velocity
        for j in range(n):
            arms[j, :j] = L[:j]
            arms[j, j] = L[j] / 2
        arms[n] = L  # the payload at the last tip
        masses = np.append(m, self.payload_mass)
        A = np.einsum("j,ji,jk->ik", masses, arms, arms)
        extra = m * L ** 2 / 12 + self.hub_inertia
        extra[-1] += self.payload_inertia
        return A, extra, masses @ arms

    def accelerations(self, phi: np.ndarray, rate: np.ndarray) -> np.ndarray:
        """Lagrange's equations of the chain: M(phi) phi'' = -C(phi) rate² - g b cos phi, with
        C_ik = A_ik sin(phi_i - phi_k)."""
        A, extra, b = self._terms()
        difference = phi[:, None] - phi[None, :]
        M = A * np.cos(difference) + np.diag(extra)
        force = -(A * np.sin(difference)) @ (rate ** 2) - self.gravity * b * np.cos(phi)
        return np.linalg.solve(M, force)

    def energy(self, phi: np.ndarray, rate: np.ndarray) -> float:
        A, extra, b = self._terms()
        M = A * np.cos(phi[:, None] - phi[None, :]) + np.diag(extra)
        return float(0.5 * rate @ M @ rate + self.gravity * b @ np.sin(phi))

    def simulate(self, theta0, dtheta0, t: np.ndarray, rtol: float = 1e-12,
                 atol: float = 1e-12) -> Tuple[np.ndarray, np.ndarray]:
        """Hub angles and rates (rows, N) at times t from rest state theta0, dtheta0, in flexarm's
        convention (theta_1 from the x axis, theta_i relative to link i-1), by SciPy's solve_ivp
        (DOP853) on the absolute angles."""
        from scipy.integrate import solve_ivp

        n = len(self.lengths)
        phi0, rate0 = np.cumsum(theta0), np.cumsum(dtheta0)

        def rhs(_, state):
            return np.concatenate([state[n:], self.accelerations(state[:n], state[n:])])

        solution = solve_ivp(rhs, (float(t[0]), float(t[-1])), np.concatenate([phi0, rate0]),
                             t_eval=t, method="DOP853", rtol=rtol, atol=atol)
        if not solution.success:
            raise RuntimeError(f"rigid reference: solve_ivp failed: {solution.message}")
        phi, rate = solution.y[:n].T, solution.y[n:].T
        return np.diff(phi, axis=1, prepend=0.0), np.diff(rate, axis=1, prepend=0.0)


def _initial_state(scenario: dict, links: int) -> Tuple[np.ndarray, np.ndarray]:
    initial = scenario.get("initial") or {}

    def angles(name: str) -> np.ndarray:
        if f"{name}_deg" in initial:
            return np.radians(np.asarray(initial[f"{name}_deg"], dtype=float))
        if name in initial:
            return np.asarray(initial[name], dtype=float)
        return np.zeros(links)

    return angles("theta"), angles("dtheta")


def rigid_reference(run: Run) -> Optional[Tuple[np.ndarray, np.ndarray, "RigidChain"]]:
    """The run's arm as rigid uniform rods from its scenario, released as the run was, at the
    run's output times: (t, theta (rows, N), chain); None without the scenario, PyYAML or SciPy."""
    scenario = _read_yaml(run.scenario_path())
    t = run.column("t")
    if scenario is None or t is None:
        return None
    chain = RigidChain.from_scenario(scenario)
    if len(chain.lengths) == 0 or len(chain.lengths) != run.link_count:
        return None
    theta0, dtheta0 = _initial_state(scenario, len(chain.lengths))
    try:
        theta, _ = chain.simulate(theta0, dtheta0, t)
    except (ImportError, RuntimeError):
        return None
    return t, theta, chain


def run_velocities(run: Run, model) -> Tuple[Optional[np.ndarray], str]:
    """The generalised velocities v (rows, n) of a run, and where they came from: the columns
    d<name> of timeseries.csv (dtheta_i, dd_i_j) when all are there; otherwise the run's scenario
    run again in memory, if its q is the file's (the modal rates are not written to the file and
    differentiating the modal coordinates sampled at the output step is far off for the fast
    modes). (None, reason) if neither works."""
    from . import coordinates_from_timeseries, run as run_scenario

    names = model.coordinate_names
    if all(run.column("d" + name) is not None for name in names):
        return np.column_stack([run.column("d" + name) for name in names]), "timeseries.csv"
    path = run.scenario_path()
    if path is None:
        return None, "no scenario"
    q = coordinates_from_timeseries(run.timeseries, model)
    again = run_scenario(path)
    if again.q.shape != q.shape or not np.allclose(again.t, run.column("t"), atol=1e-9):
        return None, "the scenario run again does not give the file's rows"
    gap = float(np.max(np.abs(again.q - q))) if len(q) else 0.0
    if gap > 1e-8 * max(1.0, float(np.max(np.abs(q)))):
        return None, f"the scenario run again differs from the file by {gap:.2g} in q"
    same = "equals the file's" if gap == 0 else f"is the file's to within {gap:.1g}"
    return (np.asarray(again.v),
            "the run's scenario run again in memory, since timeseries.csv holds the hub rates "
            f"but not the modal rates (its q {same})")


def energy_error(run: Run) -> Optional[Dict[str, Any]]:
    """(E(t) - E(0)) / scale of a run, with E from flexarm.energy_history and the scale the range
    of its potential energy (gravity plus elastic) over the run, the energy the swing exchanges."""
    from . import Model, coordinates_from_timeseries, energy_history

    path = run.scenario_path()
    if path is None or run.timeseries is None:
        return None
    model = Model.from_scenario(path)
    try:
        q = coordinates_from_timeseries(run.timeseries, model)
    except KeyError:
        return None
    v, source = run_velocities(run, model)
    if v is None:
        return None
    energy = energy_history(model, q, v)
    potential = energy["gravity"] + energy["elastic"]
    scale = float(np.ptp(potential))
    if not scale > 0:
        scale = max(abs(float(energy["total"][0])), 1e-300)
    return {"t": run.column("t"), "relative": (energy["total"] - energy["total"][0]) / scale,
            "scale": scale, "source": source, "energy": energy}


def free_fall_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    records = [_free_fall_hub_angles(study, runs, folder),
               tip_deflections_figure(study, runs, folder, "free_fall_tip_deflections",
                                      "Free fall under gravity: tip deflections",
                                      "Elastic deflection of each link's tip in its own frame "
                                      "during the free fall.")]
    records += [_free_fall_energy(study, run, folder) for run in runs[:1]]
    return [record for record in records if record]


def _free_fall_hub_angles(study: Study, runs: Sequence[Run], folder: str
                          ) -> Optional[FigureRecord]:
    runs = [run for run in runs if run.column("t") is not None and run.link_count > 0]
    links = _link_count(runs)
    if not runs or links == 0:
        return None
    reference = rigid_reference(runs[0])
    panels = links + (1 if reference else 0)
    fig, axes = plt.subplots(panels, 1, figsize=(8, 2.5 * panels + 0.6), sharex=True,
                             squeeze=False)
    for i in range(links):
        ax = axes[i, 0]
        _plot_series(ax, [(run, run.column("t"), np.degrees(run.column(f"theta_{i + 1}")))
                          for run in runs if run.column(f"theta_{i + 1}") is not None],
                     style=lambda run: {**_response_style(run), "label": f"flexarm: {run.label}"})
        if reference:
            t, theta, _ = reference
            ax.plot(t, np.degrees(theta[:, i]), color=RIGID, linestyle="--", linewidth=1.2,
                    label="rigid double pendulum (solve_ivp)", zorder=4)
        ax.set_ylabel(f"θ{i + 1} [deg]")
        ax.set_title(f"Hub angle of joint {i + 1}")
        ax.legend(loc="upper right")
    caption = ("The two-link arm released from θ = (−90°, 5°) swings freely under gravity (no "
               "control, no damping); θ2 is relative to link 1.")
    if reference:
        t, theta, chain = reference
        ax = axes[links, 0]
        run = runs[0]
        worst = []
        for i in range(links):
            deviation = 1e3 * np.degrees(run.column(f"theta_{i + 1}") - theta[:, i])
            ax.plot(t, deviation, color=JOINT_COLOURS[i % len(JOINT_COLOURS)], linewidth=1.0,
                    label=f"θ{i + 1}")
            worst.append(float(np.max(np.abs(deviation))))
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_ylabel("flexarm − rigid [mdeg]")
        ax.set_title("Deviation of the flexible arm's hub angles from the rigid pendulum")
        ax.legend(loc="upper left", ncol=links)
        pairs = list(zip(chain.lengths, chain.mass_per_length))
        rods = (f"{pairs[0][0]:g} m and {pairs[0][1]:g} kg/m each" if len(set(pairs)) == 1
                else ", ".join(f"{L:g} m of {rho:g} kg/m" for L, rho in pairs))
        first = t <= min(1.0, float(t[-1]))
        early = [float(np.max(np.abs(1e3 * np.degrees(run.column(f"theta_{i + 1}")[first]
                                                       - theta[first, i]))))
                 for i in range(links)]
        caption += (f" Dashed grey: an independent reference, the rigid double pendulum of two "
                    f"uniform rods ({rods}, g = {chain.gravity:g} m/s² along −y"
                    + (", with the scenario's hubs and payload" if chain.hub_inertia.any()
                       or chain.payload_mass or chain.payload_inertia else "")
                    + "), from Lagrange's equations integrated by SciPy's solve_ivp (DOP853, "
                    "rtol = atol = 1e-12). Bottom: flexarm's hub angles minus the rigid ones, at "
                    "most " + ", ".join(f"{w:.2g}" for w in early) + " mdeg over the first "
                    "second and " + ", ".join(f"{w:.3g}" for w in worst)
                    + " mdeg over the whole run (θ1, θ2).")
    axes[-1, 0].set_xlabel("t [s]")
    title = "Free fall under gravity: hub angles against the rigid double pendulum"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, "free_fall_hub_angles", title, caption)


def _free_fall_energy(study: Study, run: Run, folder: str) -> Optional[FigureRecord]:
    error = energy_error(run)
    if error is None:
        return None
    fig, ax = plt.subplots(figsize=(8, 3.4))
    ax.plot(error["t"], error["relative"], color=run_colour(run), linewidth=1.2,
            label=f"flexarm: {run.label}")
    ax.axhline(0.0, color="black", linewidth=0.6)
    worst = float(np.max(np.abs(error["relative"])))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("(E(t) − E(0)) / ΔV [–]")
    ax.set_title(f"Drift of the total energy: at most {worst:.2g} of the potential energy's "
                 "range")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    ax.legend(loc="best")
    title = "Free fall under gravity: energy conservation"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    energy = error["energy"]
    caption = (f"The arm has no damping and no control, so its total energy (kinetic, elastic "
               f"and gravity, flexarm.energy_history) should not change. Drawn relative to "
               f"ΔV = {error['scale']:.4g} J, the range of the potential energy (gravity plus "
               f"elastic) over the run, the energy the swing exchanges (the total is "
               f"E(0) = {energy['total'][0]:.4g} J from the gravity datum at the base). q from "
               f"timeseries.csv; v from {error['source']}.")
    return _save(fig, folder, study.name, "free_fall_energy", title, caption)


HUB_ANGLES_CAPTION = ("Wide pale solid lines: the hub angles θ (the responses); thin dashed lines "
                      "in the same colour: each run's command θ_ref (after shaping, for a "
                      "shaped run). Bottom: response minus command for each joint (solid joint "
                      "1, dotted joint 2), too small to see on the angles' scale.")

TRACKING_CAPTION = ("Top right: the distance from the tip to the desired path (the polyline of "
                    "the desired tip points), which a delay along the path does not change. "
                    "Bottom right: the time-aligned error |p(t) − p_ref(t)| against the desired "
                    "point at the same instant, which includes the shaper's delay.")


def semicircle_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    flexible = [run for run in runs if not run.rigid]
    records = [
        hub_angles_figure(study, flexible or runs, folder, "semicircle_hub_angles",
                          "Semicircle: hub angles, shaped and unshaped",
                          "Hub angles of the flexible arm following the semicircle, unshaped "
                          "(red) and ZVDD-shaped (blue). " + HUB_ANGLES_CAPTION),
        tip_deflections_figure(study, runs, folder, "semicircle_tip_deflections",
                               "Semicircle: tip deflection of each link",
                               "Tip deflections during and after the motion; the dotted line "
                               "marks the end of the commanded motion, after which an unshaped "
                               "command leaves the arm vibrating."),
        tip_path_figure(study, runs, folder, "semicircle_tip_path",
                        "Semicircle: tip path against the desired path",
                        "Left: the tip in the plane. " + TRACKING_CAPTION + " The shaped "
                        "command trades a delay for much less vibration."),
    ]
    return [record for record in records if record]


def _by_payload(runs: Sequence[Run]) -> Dict[float, List[Run]]:
    groups: Dict[float, List[Run]] = {}
    for run in runs:
        payload = run.payload_kg if run.payload_kg is not None else math.nan
        groups.setdefault(payload, []).append(run)
    return dict(sorted(groups.items(), key=lambda item: (math.isnan(item[0]), item[0])))


def payloads_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = [run for run in study.runs_with_data() if run.column("x") is not None]
    if not runs:
        return []
    groups = _by_payload(runs)
    columns = len(groups)
    records = []
    fig, axes = plt.subplots(3, columns, figsize=(4.6 * columns, 11.4), squeeze=False,
                             gridspec_kw={"height_ratios": [1.25, 1, 1]})
    for k, (payload, group) in enumerate(groups.items()):
        name = "payload ?" if math.isnan(payload) else f"payload {payload * 1e3:g} g"
        _draw_path(axes[0, k], group)
        axes[0, k].set_title(f"Tip path, {name}")
        axes[0, k].legend(loc="best", fontsize=7.5)
        if _draw_error_to_path(axes[1, k], group):
            axes[1, k].set_title(f"Distance to the path, {name}")
            axes[1, k].legend(loc="best", fontsize=7.5)
        if _draw_tracking_error(axes[2, k], group):
            short = name.replace("payload ", "")
            axes[2, k].set_title(f"Time-aligned error (includes the shaper's delay), {short}",
                                 fontsize=9.5)
    for row in (1, 2):  # one error scale per row, so the payloads compare at a glance
        shown = [ax for ax in axes[row] if ax.lines]
        if shown:
            top = max(ax.get_ylim()[1] for ax in shown)
            for ax in shown:
                ax.set_ylim(top=top)
    fig.suptitle("Payloads: the tip's path against the desired one, shaped and unshaped",
                 fontsize=12)
    fig.tight_layout()
    records.append(_save(fig, folder, study.name, "payloads_tip_path",
                         "Payloads: tip path, shaped and unshaped",
                         "One column per payload. Top: the tip in the plane. Middle: its "
                         "distance from the desired path, which a delay along the path does not "
                         "change. Bottom: the time-aligned error against the desired point at "
                         "the same instant, which includes the shaper's delay."))
    links = _link_count(runs)
    if links:
        fig, axes = plt.subplots(links, columns, figsize=(4.6 * columns, 2.8 * links + 0.6),
                                 sharex=True, squeeze=False)
        for k, (payload, group) in enumerate(groups.items()):
            name = "payload ?" if math.isnan(payload) else f"payload {payload * 1e3:g} g"
            for i in range(links):
                ax = axes[i, k]
                column = f"tip_deflection_{i + 1}"
                _plot_series(ax, [(run, run.column("t"), 1e3 * run.column(column))
                                  for run in group if run.column(column) is not None])
                ax.set_title(f"Link {i + 1}, {name}")
                ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
                _mark_motion_end(ax, group)
                ax.legend(loc="best", fontsize=7.5)
            axes[-1, k].set_xlabel("t [s]")
        fig.suptitle("Payloads: tip deflections, shaped and unshaped", fontsize=12)
        fig.tight_layout()
        records.append(_save(fig, folder, study.name, "payloads_tip_deflections",
                             "Payloads: tip deflections",
                             "Tip deflection of each link for each payload, with and without "
                             "shaping."))
    return records


def study_definition(study: Study) -> Dict[str, Any]:
    """The study's description: its study.json, completed by the keys of the study file it came
    from (scenarios/studies/*.yaml in flexarm's data folder, the one with the study's name), which
    study.json may not carry (points, scenario). {} if neither is found."""
    from .results import _read_json

    description = dict(_read_json(os.path.join(study.folder, "study.json")) or {})
    try:
        from ._api import data_dir

        folder = os.path.join(data_dir(), "scenarios", "studies")
        files = sorted(os.listdir(folder))
    except (FileNotFoundError, OSError):
        return description
    for entry in files:
        if not entry.endswith((".yaml", ".yml")):
            continue
        source = _read_yaml(os.path.join(folder, entry))
        if source and source.get("name") == study.name:
            for key, value in source.items():
                description.setdefault(key, value)
            description.setdefault("_source", os.path.join(folder, entry))
            break
    return description


def _segment_ends(description: Dict[str, Any]) -> List[float]:
    """The times (s) at which the study scenario's trajectory passes from one segment to the
    next (the sum of the durations of the segments so far), without the end of the last."""
    scenario = description.get("scenario")
    source = description.get("_source")
    if not isinstance(scenario, str) or not source:
        return []
    path = scenario if os.path.isabs(scenario) else os.path.join(os.path.dirname(source), scenario)
    data = _read_yaml(path) or {}
    segments = (data.get("trajectory") or {}).get("segments") or []
    durations = [_number(segment.get("duration"), math.nan) for segment in segments
                 if isinstance(segment, dict)]
    if not durations or any(math.isnan(d) for d in durations):
        return []
    return [float(end) for end in np.cumsum(durations)[:-1]]


def point_times(data: Dict[str, np.ndarray], points: Sequence[Dict[str, Any]]
                ) -> List[Tuple[str, str, float]]:
    """(name, where, t) of each named point of the path: the time of the row of
    frequency_along_path.csv (of its first payload) whose desired tip (x_ref, y_ref) is nearest
    the point's tip, the earliest such row where the path passes the point twice (P1, the start
    of the arc, is also the end of the line)."""
    if "x_ref" not in data or "y_ref" not in data:
        return []
    rows = np.ones(len(data["t"]), dtype=bool)
    if "payload_kg" in data:
        rows = data["payload_kg"] == data["payload_kg"][0]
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


def frequencies_figures(study: Study, folder: str) -> List[FigureRecord]:
    data = read_csv_columns(os.path.join(study.folder, "frequency_along_path.csv"))
    if data is None or "frequency_hz" not in data or "t" not in data:
        return []
    description = study_definition(study)
    points = point_times(data, description.get("points") or [])
    junctions = _segment_ends(description)
    payloads = data.get("payload_kg", np.zeros_like(data["t"]))
    fig, axes = plt.subplots(2, 1, figsize=(8.6, 6.8), sharex=True)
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
    return [_save(fig, folder, study.name, "frequencies_along_path",
                  "Frequencies: first mode along the path", caption)]


def bsplines_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = [run for run in study.runs_with_data() if run.column("x") is not None]
    if not runs:
        return []
    groups: Dict[str, List[Run]] = {}
    for run in runs:
        groups.setdefault(run.name.split("_")[0], []).append(run)
    rows = len(groups)
    fig, axes = plt.subplots(rows, 3, figsize=(17, 4.6 * rows), squeeze=False,
                             gridspec_kw={"width_ratios": [1.1, 1, 1]})
    bends = []
    for k, (prefix, group) in enumerate(sorted(groups.items())):
        _draw_path(axes[k, 0], group, desired_label="desired B-spline")
        bend = tightest_bend(_desired_path_run(group))
        if bend is not None:
            radius, t, x, y = bend
            axes[k, 0].plot([x], [y], marker="o", markersize=11, markerfacecolor="none",
                            markeredgecolor=DESIRED, linestyle="none", zorder=6)
            axes[k, 0].annotate(f"tightest bend\nR = {1e3 * radius:.0f} mm, t = {t:.2f} s",
                                xy=(x, y), xytext=(14, -4), textcoords="offset points",
                                fontsize=7.5, va="top")
            bends.append(f"{prefix}: R = {1e3 * radius:.0f} mm at t = {t:.2f} s")
        axes[k, 0].set_title(f"{prefix}: tip path")
        axes[k, 0].legend(loc="best", fontsize=7.5)
        for ax, draw, title in ((axes[k, 1], _draw_error_to_path,
                                 f"{prefix}: distance from the tip to the path"),
                                (axes[k, 2], _draw_tracking_error,
                                 f"{prefix}: time-aligned error (includes the shaper's delay)")):
            if draw(ax, group, log=True):  # the runs' colours are in the path's legend
                ax.set_title(title, fontsize=10)
                ax.set_yscale("log")
                ax.set_ylim(bottom=1e-3)  # 1 µm: below it is round-off, not tracking
        shown = [axes[k, 1], axes[k, 2]]
        top = max(ax.get_ylim()[1] for ax in shown)
        for ax in shown:
            ax.set_ylim(1e-3, top)
    fig.suptitle("B-splines: tracking by the rigid arm, the flexible arm, and shaped with "
                 "feed-forward", fontsize=12)
    fig.tight_layout()
    return [_save(fig, folder, study.name, "bsplines_tracking",
                  "B-splines: rigid, flexible and shaped tracking",
                  "One row per B-spline path. Middle: the distance from the tip to the desired "
                  "path; right: the time-aligned error against the desired point at the same "
                  "instant, which includes the shaper's delay; both on a log scale. The rigid "
                  "arm shows what PD alone achieves and the flexible arm adds vibration; the "
                  "ZVDD-shaped command with rigid inverse-dynamics feed-forward leaves much less "
                  "vibration once the command has come to rest, but the shaped command itself "
                  "cuts the path's bends, so during the motion its tip strays further from the "
                  "path than PD alone." + (" Circled: the desired path's tightest bend (smallest "
                                           "radius of curvature; " + "; ".join(bends) + ")."
                                           if bends else ""))]


def tightest_bend(run: Optional[Run]) -> Optional[Tuple[float, float, float, float]]:
    """(radius of curvature (m), t, x, y) where the run's desired tip path bends most, among the
    rows where the desired tip moves at more than 5 % of its top speed (the curvature of a path
    that slows to rest is ill-defined near the rest); None without x_ref, y_ref."""
    if run is None:
        return None
    t, x, y = run.column("t"), run.column("x_ref"), run.column("y_ref")
    if t is None or x is None or y is None or len(t) < 5:
        return None
    dx, dy = np.gradient(x, t), np.gradient(y, t)
    ddx, ddy = np.gradient(dx, t), np.gradient(dy, t)
    speed = np.hypot(dx, dy)
    moving = speed > 0.05 * np.max(speed)
    if not moving.any():
        return None
    curvature = np.zeros_like(speed)
    curvature[moving] = np.abs(dx * ddy - dy * ddx)[moving] / speed[moving] ** 3
    k = int(np.argmax(curvature))
    if not curvature[k] > 0:
        return None
    return 1.0 / float(curvature[k]), float(t[k]), float(x[k]), float(y[k])


def _shaper_runs(study: Study) -> List[Run]:
    from . import shaper_types

    known = set(shaper_types()) | {"zvd1", "zvd2", "zvd3"}
    return [run for run in study.runs if run.name in known or (run.shaper and "_" not in run.name)]


def _unshaped_baseline(study: Study) -> Optional[Run]:
    """The study's unshaped run of the same arm as its shaper runs (no "_" in its name)."""
    return next((run for run in study.runs if not run.shaper and not run.rigid
                 and "_" not in run.name), None)


def shaper_colours(runs: Sequence[Run]) -> Dict[str, str]:
    """run name -> its own colour (SHAPER_COLOURS in the runs' order)."""
    return {run.name: SHAPER_COLOURS[k % len(SHAPER_COLOURS)] for k, run in enumerate(runs)}


def shaper_sensitivity_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    from . import design_shaper, insensitivity_band, sensitivity_curve

    runs = _shaper_runs(study)
    designs = []
    for run in runs:
        info = run.shaper_summary()
        kind = str(info.get("type") or run.shaper or run.name)
        frequency = float(info.get("frequency_hz") or 1.0)
        damping = float(info.get("damping_ratio") or 0.0)
        designs.append((run.label if run.label != run.name else kind.upper(), kind, frequency,
                        damping))
    if not designs:  # no runs: the standard set, undamped
        designs = [(kind.upper(), kind, 1.0, 0.0)
                   for kind in ("zv", "zvd", "zvdd", "mzv", "ei", "ei2", "ei3")]
    fig, ax = plt.subplots(figsize=(12, 5.2))
    damping_used = set()
    for k, (label, kind, frequency, damping) in enumerate(designs):
        try:
            shaper = design_shaper(kind, frequency, damping)
        except ValueError:
            continue
        ratio, vibration = sensitivity_curve(shaper, frequency, damping, ratio_low=0.0,
                                             ratio_high=2.0, points=801)
        low, high = insensitivity_band(shaper, frequency, damping, tolerance=0.05)
        ax.plot(ratio, 100 * vibration, color=SHAPER_COLOURS[k % len(SHAPER_COLOURS)],
                linewidth=1.5, label=f"{label}: length {shaper.length * 1e3:.0f} ms, "
                                     f"5 % band {low:.2f}–{high:.2f}")
        damping_used.add(round(damping, 4))
    ax.axhline(5.0, color="black", linestyle="--", linewidth=1.0, label="5 % tolerance")
    ax.axvline(1.0, color="0.5", linestyle=":", linewidth=1.0)
    ax.set_xlim(0.0, 2.0)
    ax.set_ylim(0.0, 105.0)
    ax.set_xlabel("actual frequency / design frequency  ω / ωₘ  [–]")
    ax.set_ylabel("residual vibration V [% of unshaped]")
    zeta = ", ".join(f"{100 * z:g} %" for z in sorted(damping_used)) or "0 %"
    ax.set_title(f"Shaper sensitivity curves (paper eq. 13), damping ratio {zeta}")
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), ncol=1)
    fig.tight_layout()
    return _save(fig, folder, study.name, "shapers_sensitivity",
                 "Shapers: sensitivity curves",
                 "Residual vibration against the error in the mode's frequency, computed "
                 "through the bindings for each shaper designed as in the study. A wider band "
                 "under the 5 % line is a more robust shaper; the price is a longer shaper. Each "
                 "shaper has the colour of its run in the tip-deflection figure.")


def shaper_runs_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    runs = [run for run in study.runs if isinstance(run.summary.get("max_abs_tip_deflection"),
                                                    list) and run.summary["max_abs_tip_deflection"]]
    if not runs:
        return None
    labels = [run.label for run in runs]
    peak = [1e3 * max(abs(v) for v in run.summary["max_abs_tip_deflection"]) for run in runs]
    residual = []
    for run in runs:
        value = residual_summary(run)
        amplitude = value.get("max_abs_tip_deflection") if value.get("measured", True) else None
        if isinstance(amplitude, list) and amplitude:
            amplitude = max(abs(v) for v in amplitude)
        residual.append(1e3 * amplitude if isinstance(amplitude, (int, float)) else math.nan)
    fig, ax = plt.subplots(figsize=(max(8, 0.55 * len(runs) + 3), 4.8))
    positions = np.arange(len(runs))
    width = 0.4 if not all(math.isnan(v) for v in residual) else 0.7
    ax.bar(positions - (width / 2 if width < 0.7 else 0), peak, width, color=SHAPED,
           label="peak |tip deflection|, any link")
    if width < 0.7:
        ax.bar(positions + width / 2, residual, width, color="#ff7f0e",
               label="residual |tip deflection| after the motion")
    ax.set_xticks(positions)
    ax.set_xticklabels(labels, rotation=35, ha="right")
    ax.set_ylabel("tip deflection [mm]")
    ax.set_title("Shapers on the flexible semicircle")
    ax.legend(loc="best")
    fig.tight_layout()
    return _save(fig, folder, study.name, "shapers_deflections",
                 "Shapers: deflections of each run",
                 "Peak tip deflection (and, where the run measured it, the residual vibration "
                 "after the motion) for each shaper and robustness run.")


def shaper_tip_deflections_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """Tip deflections of every shaper run, each in its own colour, against the unshaped run (red):
    the zero-vibration family (ZV, ZVD, ZVDD, ...) in the left column, the others in the right."""
    shaped = [run for run in _shaper_runs(study) if run.timeseries is not None
              and run.column("tip_deflection_1") is not None]
    if not shaped:
        return None
    colours = shaper_colours(_shaper_runs(study))
    baseline = _unshaped_baseline(study)
    baseline = baseline if baseline is not None and baseline.timeseries is not None else None

    def family(run: Run) -> int:
        kind = str(run.shaper_summary().get("type") or run.shaper or run.name).lower()
        return 0 if kind.startswith("zv") else 1

    groups = [[run for run in shaped if family(run) == f] for f in (0, 1)]
    groups = [group for group in groups if group]
    if len(groups) == 1 and len(groups[0]) > 6:
        half = (len(groups[0]) + 1) // 2
        groups = [groups[0][:half], groups[0][half:]]
    names = (["ZV family", "Other shapers"] if len(groups) == 2 and family(groups[0][0]) == 0
             and family(groups[1][0]) == 1 else [None] * len(groups))
    links = _link_count(shaped)

    # Dashed, so that both show (SI and EI can).
    twins = coinciding_runs(groups, scale_runs=[baseline] if baseline is not None else [])

    def style(run: Run) -> Dict[str, Any]:
        if run is baseline:
            return {"color": UNSHAPED, "label": run.label, "linewidth": 1.2, "alpha": 0.9}
        return {"color": colours.get(run.name, SHAPED), "label": run.label, "linewidth": 1.4,
                "linestyle": TWIN_DASH if run.name in twins else "-"}

    fig, axes = plt.subplots(links, len(groups), figsize=(6.4 * len(groups), 2.9 * links + 0.9),
                             sharex=True, sharey="row", squeeze=False)
    for c, group in enumerate(groups):
        members = ([baseline] if baseline is not None else []) + group
        for i in range(links):
            ax = axes[i, c]
            _draw_deflection(ax, members, i, style=style)
            ax.set_title((f"{names[c]}: " if names[c] else "") + f"tip deflection of link {i + 1}")
            if c == 0:
                ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
        axes[0, c].legend(loc="upper right", ncol=2, fontsize=8)
        axes[-1, c].set_xlabel("t [s]")
    title = "Shapers: tip deflections of each design"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, "shapers_tip_deflections", title,
                 "Tip deflections along the semicircle with each shaper, each in its own colour "
                 "(as in the sensitivity curves), against the unshaped run (red). Dotted lines, "
                 "in each run's colour: where its command comes to rest (the longer the shaper, "
                 "the later)." + _twins_note(twins, shaped))


def shapers_figures(study: Study, folder: str) -> List[FigureRecord]:
    records = [shaper_sensitivity_figure(study, folder), shaper_runs_figure(study, folder),
               shaper_tip_deflections_figure(study, folder)]
    return [record for record in records if record]


def sampling_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    for k, run in enumerate(runs):  # distinguish the runs, which are all "flexible"
        run_style_override[run.name] = RUN_COLOURS[k % len(RUN_COLOURS)]
    twins = coinciding_runs([runs])
    for name in twins:
        run_dash_override[name] = TWIN_DASH
    diverged = [run for run in runs if run.diverged]
    note = (" The axes are fitted to the runs that completed; a run that diverged is drawn until "
            "it leaves them, and × marks where it stopped (its legend says when)"
            + ("; the narrow panels zoom on the first milliseconds." if early_divergence(runs)
               else ".") if diverged else "") + _twins_note(twins, runs)
    try:
        records = [
            tip_deflections_figure(study, runs, folder, "sampling_tip_deflections",
                                   "Sampling: tip deflections, continuous and sampled control",
                                   "A digital PD controller with zero-order hold against the "
                                   "continuous one." + note),
            tip_path_figure(study, runs, folder, "sampling_tip_path",
                            "Sampling: tip path and tracking error",
                            "Left: the tip in the plane, for each controller. " + TRACKING_CAPTION
                            + note),
            _torques_figure(study, runs, folder, "sampling_torques",
                            "Sampling: joint torques",
                            "Joint torques: the zero-order hold makes them staircases." + note),
        ]
    finally:
        run_style_override.clear()
        run_dash_override.clear()
    return [record for record in records if record]


def _torques_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                    caption: str) -> Optional[FigureRecord]:
    runs = [run for run in runs if run.column("torque_1") is not None]
    links = _link_count(runs)
    if not runs or not links:
        return None
    fig, axes, zooms = _time_panels(runs, links)
    for i in range(links):
        for ax in (axes[i], zooms[i]):
            if ax is not None:
                _plot_series(ax, [(run, run.column("t"), run.column(f"torque_{i + 1}"))
                                  for run in runs if run.column(f"torque_{i + 1}") is not None],
                             drawstyle="steps-post")
                ax.set_ylabel(f"τ{i + 1} [N m]")
        axes[i].set_title(f"Torque of joint {i + 1}")
        _time_legend(axes[i], zooms[i] is not None)
    _finish_zooms(axes, zooms)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, name, title, caption)


def _control_law(run: Run) -> str:
    """The feedback law of a run of the controllers study, from its name."""
    if run.name.startswith("lqr"):
        return "LQR"
    if run.name.startswith("pd_deflection"):
        return "PD + deflection"
    return "PD"


CONTROL_LAW_COLOURS = {"PD": UNSHAPED, "PD + deflection": "#ff7f0e", "LQR": "#6a3d9a"}


def _largest(values) -> float:
    numbers = [v for v in (values or []) if isinstance(v, (int, float))]
    return max(numbers) if numbers else math.nan


def _controllers_bars(study: Study, runs: Sequence[Run], folder: str) -> Optional[FigureRecord]:
    """What each law buys, at a glance: four figures of merit per law and shaping, one bar per
    payload."""
    figures = [
        ("peak tip deflection, link 1 [mm]",
         lambda s: 1e3 * _largest(s.get("max_abs_tip_deflection", [])[:1])),
        ("largest error to the path [mm]",
         lambda s: 1e3 * _largest([seg.get("max_error_to_path")
                                   for seg in (s.get("tracking") or {}).get("segments", [])])),
        ("residual tip motion [mm]",
         lambda s: 1e3 * s["residual"]["max_tip_distance"]
         if (s.get("residual") or {}).get("measured") else math.nan),
        ("peak torque, joint 1 [N m]", lambda s: _largest(s.get("max_abs_torque", [])[:1])),
    ]
    by_payload = _by_payload(runs)
    cases: List[str] = []
    for group in by_payload.values():
        for run in group:
            case = _control_law(run) + (", ZVDD" if run.shaper else "")
            if case not in cases:
                cases.append(case)
    if not cases:
        return None
    fig, axes = plt.subplots(1, len(figures), figsize=(13, 3.8))
    width = 0.8 / max(1, len(by_payload))
    x = np.arange(len(cases))
    for ax, (label, value) in zip(axes, figures):
        for k, (payload, group) in enumerate(by_payload.items()):
            heights = [math.nan] * len(cases)
            for run in group:
                summary = run.summary if isinstance(run.summary, dict) else {}
                heights[cases.index(_control_law(run) + (", ZVDD" if run.shaper else ""))] = (
                    value(summary))
            ax.bar(x + (k - (len(by_payload) - 1) / 2) * width, heights, width,
                   color=PAYLOAD_COLOURS[k % len(PAYLOAD_COLOURS)], label=f"{1e3 * payload:g} g")
        ax.set_xticks(x, cases, rotation=40, ha="right")
        ax.set_title(label)
    axes[1].legend(loc="upper left", title="payload")
    title = "Controllers: what each law and the shaper buy"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, "controllers_figures_of_merit", title,
                 "Peak tip deflection, error to the path, residual tip motion after the command "
                 "has come to rest, and peak torque, for each law unshaped and ZVDD-shaped, "
                 "with no payload and with 100 g.")


def controllers_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Tip deflection of link 1 for each law, unshaped (solid) and ZVDD (dashed), per payload;
    then the laws' joint torques without payload."""
    runs = [run for run in study.runs_with_data() if run.column("tip_deflection_1") is not None]
    if not runs:
        return []
    by_payload = _by_payload(runs)
    fig, axes = plt.subplots(len(by_payload), 1, figsize=(8, 2.8 * len(by_payload) + 0.6),
                             sharex=True, squeeze=False)
    for ax, (payload, group) in zip(axes[:, 0], sorted(by_payload.items())):
        for run in group:
            ax.plot(run.column("t"), 1e3 * run.column("tip_deflection_1"), label=run.label,
                    color=CONTROL_LAW_COLOURS[_control_law(run)], linewidth=1.3,
                    linestyle="--" if run.shaper else "-")
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_ylabel("u1(L1) [mm]")
        ax.set_title(f"Tip deflection of link 1, payload {1e3 * payload:g} g")
        _mark_motion_end(ax, group)
        ax.legend(loc="best", ncol=2)
    axes[-1, 0].set_xlabel("t [s]")
    title = "Controllers: tip deflection of link 1"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    records = [_save(fig, folder, study.name, "controllers_tip_deflection", title,
                     "PD (red), PD with tip-deflection-rate feedback (orange) and LQR (purple), "
                     "unshaped (solid) and ZVDD-shaped (dashed).")]
    records.append(_controllers_bars(study, runs, folder))
    unloaded = [run for run in by_payload.get(min(by_payload), []) if not run.shaper]
    for run in unloaded:
        run_style_override[run.name] = CONTROL_LAW_COLOURS[_control_law(run)]
    try:
        records.append(_torques_figure(study, unloaded, folder, "controllers_torques",
                                       "Controllers: joint torques, unshaped, no payload",
                                       "The torques each law asks of the joints on the same "
                                       "command."))
    finally:
        run_style_override.clear()
    return [record for record in records if record]


def _path_key(run: Run) -> Optional[Tuple[float, ...]]:
    """What tells a desired path from another: its start, end and length, to the millimetre."""
    x, y = run.column("x_ref"), run.column("y_ref")
    if x is None or y is None or len(x) == 0:
        return None
    length = float(np.sum(np.hypot(np.diff(x), np.diff(y))))
    return tuple(round(v, 3) for v in (x[0], y[0], x[-1], y[-1], length))


def path_groups(runs: Sequence[Run]) -> List[Tuple[str, List[Run]]]:
    """The runs grouped by the desired path they follow (in the order they come), each group
    named by what its runs' labels share before a comma ("semicircle" of "semicircle, unshaped")
    or "path k". One group (named "") when they all follow the same path or none has one."""
    groups: Dict[Optional[Tuple[float, ...]], List[Run]] = {}
    for run in runs:
        groups.setdefault(_path_key(run), []).append(run)
    if len(groups) <= 1:
        return [("", list(runs))]
    named = []
    for k, group in enumerate(groups.values()):
        heads = {run.label.split(",")[0].strip() for run in group}
        named.append((heads.pop() if len(heads) == 1 else f"path {k + 1}", group))
    return named


def distinct_colours(runs: Sequence[Run]) -> Dict[str, str]:
    """run name -> colour for the runs that would share one (run_colour): the first run of each
    colour keeps it (rigid grey, unshaped red, shaped blue), the others get SHAPER_COLOURS that no
    run uses."""
    used: List[str] = []
    out: Dict[str, str] = {}
    spare = [c for c in SHAPER_COLOURS + RUN_COLOURS if c not in (UNSHAPED, RIGID, DESIRED)]
    for run in runs:
        colour = run_colour(run)
        if colour in used:
            colour = next((c for c in spare if c not in used and c not in
                           (run_colour(r) for r in runs)), colour)
            out[run.name] = colour
        used.append(colour)
    return out


def generic_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Hub angles, tip deflections and the tip path of a study this module does not know: one set
    per desired path when its runs follow several, each run in its own colour."""
    records: List[Optional[FigureRecord]] = []
    groups = path_groups(study.runs_with_data())
    for group_name, runs in groups:
        suffix = "" if not group_name else "_" + "".join(
            c if c.isalnum() else "_" for c in group_name.lower()).strip("_")
        heading = study.title if not group_name else f"{study.title} ({group_name})"
        overrides = distinct_colours(runs)
        run_style_override.update(overrides)
        try:
            commands = any(run.column("theta_ref_1") is not None for run in runs)
            records += [
                hub_angles_figure(study, runs, folder, f"{study.name}{suffix}_hub_angles",
                                  f"{heading}: hub angles", "Hub angles of every run."
                                  + (" " + HUB_ANGLES_CAPTION if commands else "")),
                tip_deflections_figure(study, runs, folder,
                                       f"{study.name}{suffix}_tip_deflections",
                                       f"{heading}: tip deflections",
                                       "Tip deflections of every run."),
            ]
            if any(run.column("x_ref") is not None for run in runs):
                records.append(tip_path_figure(study, runs, folder,
                                               f"{study.name}{suffix}_tip_path",
                                               f"{heading}: tip path", "Left: the tip against "
                                               "the desired path. " + TRACKING_CAPTION))
        finally:
            for name in overrides:
                run_style_override.pop(name, None)
    return [record for record in records if record]


# ---- Study 12: beyond the paper's assumptions ----------------------------------------------------

SPIN_UP_RATES = (2, 4, 6, 10)
SPIN_UP_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a")


def _finish_single(fig, ax, heading: str, xlabel: str, ylabel: str,
                   legend: Dict[str, Any]) -> None:
    """Labels, grid, legend and title of a one-panel figure, laid out."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which="both")
    ax.legend(**legend)
    ax.set_title(heading)
    fig.tight_layout()


def _spin_up_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """The spin-up's tip deflection at each final rate, stiffened (solid) and in the paper's model
    (dashed, drawn until it leaves the stiffened runs' scale, x where it did)."""
    pairs = [(rate, colour, study.run(f"spin_up_{rate}"), study.run(f"spin_up_{rate}_paper"))
             for rate, colour in zip(SPIN_UP_RATES, SPIN_UP_COLOURS)]
    stiffened = [run.column("tip_deflection_1") for _, _, run, _ in pairs
                 if run is not None and run.column("tip_deflection_1") is not None]
    if not stiffened:
        return None
    limit = 1.3 * max(float(np.max(np.abs(u))) for u in stiffened) * 1e3
    fig, ax = plt.subplots(figsize=(9, 4.2))
    for rate, colour, run, paper in pairs:
        if run is not None and run.column("tip_deflection_1") is not None:
            ax.plot(run.column("t"), 1e3 * run.column("tip_deflection_1"), color=colour,
                    label=f"{rate} rad/s, geometric stiffening")
        if paper is not None and paper.column("tip_deflection_1") is not None:
            t, u = paper.column("t"), 1e3 * paper.column("tip_deflection_1")
            outside = np.nonzero(np.abs(u) > limit)[0]
            end = int(outside[0]) if outside.size else len(u)
            ax.plot(t[:end], u[:end], color=colour, linestyle="--",
                    label=f"{rate} rad/s, paper's model" + (
                        "" if paper.summary.get("complete", True) else
                        f" (diverged, t = {float(paper.summary.get('time_reached', t[-1])):.3g} s)"))
            if outside.size or not paper.summary.get("complete", True):
                k = max(end - 1, 0)
                ax.plot([t[k]], [float(np.clip(u[k], -limit, limit))], marker="x", color=colour,
                        markersize=8, linestyle="none")
    ax.set_ylim(-limit, limit)
    ax.axvline(15.0, color="0.5", linestyle=":", linewidth=1)
    _finish_single(fig, ax, "Spin-up of a 10 m beam (first frequency 3.8 rad/s) to its final "
                   "rate in 15 s", "t [s]", "tip deflection [mm]",
                   {"fontsize": 8, "ncol": 2, "loc": "lower left"})
    return _save(fig, folder, study.name, "beyond_spin_up",
                 "Spin-up: tip deflection with and without geometric stiffening",
                 "Kane, Ryan and Banerjee's spin-up at four final rates. With the links' "
                 "foreshortening the centrifugal tension holds the beam (solid); the paper's model "
                 "(dashed) softens it, and above the first frequency its deflection grows without "
                 "bound (x: where it leaves the axes). The dotted line marks the end of the "
                 "spin-up.")


def _table_with_title(study: Study, start: str) -> Optional[Dict[str, Any]]:
    for table in study.tables:
        if str(table.get("title", "")).startswith(start):
            return table
    return None


def _rotating_beam_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    table = _table_with_title(study, "The rotating beam")
    if table is None:
        return None
    series: Dict[str, List[Tuple[float, Optional[float]]]] = {"paper": [], "stiffened": []}
    classical: List[Tuple[float, float]] = []
    for row in table.get("rows", []):
        label = str(row[0])
        gamma = float(label.split(",")[0].split()[1])
        key = "stiffened" if "stiffened" in label else "paper"
        series[key].append((gamma, row[1]))
        if key == "stiffened" and row[2] is not None:
            classical.append((gamma, float(row[2])))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    if classical:
        ax.plot(*zip(*classical), color="black", linestyle="none", marker="o", markersize=8,
                markerfacecolor="none", label="classical (Wright et al. 1982, in-plane)")
    for key, colour, label in (("stiffened", "tab:blue", "flexarm, geometric stiffening"),
                               ("paper", "tab:red", "flexarm, paper's model")):
        points = [(g, f) for g, f in series[key] if f is not None]
        if points:
            ax.plot(*zip(*points), color=colour, marker=".", label=label)
    unstable = [g for g, f in series["paper"] if f is None]
    if unstable:
        ax.axvspan(min(unstable) - 0.5, max(unstable) + 0.5, color="tab:red", alpha=0.08)
        ax.text(min(unstable) - 0.4, 0.3, "paper's model:\nbuckled", color="tab:red", fontsize=8)
    ax.set_ylim(bottom=0.0)
    _finish_single(fig, ax, "A cantilever on a steadily turning hub",
                   "hub rate gamma [sqrt(EI / rho A L^4)]", "first in-plane frequency [same unit]",
                   {"fontsize": 8, "loc": "lower left"})
    return _save(fig, folder, study.name, "beyond_rotating_beam",
                 "The rotating beam's first in-plane frequency against the hub rate",
                 "About a steady rotation the centrifugal tension stiffens the beam (its frequency "
                 "rises, with the classical values); without the foreshortening only the "
                 "softening remains, and past the first frequency the straight beam buckles.")


def _de_luca_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    table = _table_with_title(study, "The De Luca")
    if table is None:
        return None
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    markers = ("o", "s", "^", "D")
    drew = False
    for family, style in (("clamped-free", "--"), ("clamped-mass", "-")):
        for k in range(4):
            points = []
            for row in table.get("rows", []):
                label = str(row[0])
                if not label.startswith(family):
                    continue
                modes = int(label.split(",")[1].split()[0])
                value, exact = row[1 + 2 * k], row[2 + 2 * k]
                if value is not None and exact:
                    points.append((modes, max(abs(value / exact - 1.0) * 100.0, 1e-7)))
            if points:
                drew = True
                ax.semilogy(*zip(*points), linestyle=style, marker=markers[k],
                            color=f"C{k}", label=f"f{k + 1}, {family}")
    if not drew:
        plt.close(fig)
        return None
    ax.axhline(2.0, color="0.5", linestyle=":", linewidth=1)
    _finish_single(fig, ax, "De Luca–Siciliano arm held straight", "assumed modes per link",
                   "error against the exact frequency [%]", {"fontsize": 7, "ncol": 2})
    return _save(fig, folder, study.name, "beyond_de_luca",
                 "De Luca–Siciliano: convergence of the held arm's frequencies",
                 "Error of the four lowest frequencies of the held arm against the exact ones, "
                 "with clamped-free (dashed) and clamped-mass (solid) assumed modes; the dotted "
                 "line is 2 %. Clamped-mass modes carry the heavy elbow in their shapes.")


def beyond_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = [run for run in study.runs_with_data() if run.name.startswith("semicircle")]
    # One colour per command (unshaped red, ZVDD blue); the paper's model dashed over the
    # stiffened run, so that both stay visible where they coincide.
    colours = {run.name: SHAPED if "zvdd" in run.name else UNSHAPED for run in runs}
    dashes = {run.name: TWIN_DASH for run in runs if run.name.endswith("_paper")}
    run_style_override.update(colours)
    run_dash_override.update(dashes)
    try:
        task = tip_deflections_figure(study, runs, folder, "beyond_paper_task_deflections",
                                      "The paper's task with and without geometric stiffening",
                                      "Tip deflections of the paper's semicircle, unshaped (red) "
                                      "and ZVDD (blue), with the links' foreshortening (solid) "
                                      "and in the paper's model (dashed): the curves lie on each "
                                      "other, peaks within 0.5 %.")
    finally:
        for name in colours:
            run_style_override.pop(name, None)
        for name in dashes:
            run_dash_override.pop(name, None)
    records = [_spin_up_figure(study, folder), _rotating_beam_figure(study, folder),
               _de_luca_figure(study, folder), task]
    return [record for record in records if record]


STUDY_FIGURES: Dict[str, Callable[[Study, str], List[FigureRecord]]] = {
    "free_fall": free_fall_figures,
    "semicircle": semicircle_figures,
    "payloads": payloads_figures,
    "frequencies": frequencies_figures,
    "bsplines": bsplines_figures,
    "shapers": shapers_figures,
    "sampling": sampling_figures,
    "controllers": controllers_figures,
    "beyond": beyond_figures,
}


def study_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Draws the figures of one study into `folder` (the study's own function, or hub angles,
    tip deflections and tip path for a study this module does not know; none for a comparison
    study, which has text and tables only)."""
    if study.kind == "comparison":  # text and tables only
        return []
    draw = STUDY_FIGURES.get(study.name, generic_figures)
    return draw(study, folder)
