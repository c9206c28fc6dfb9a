"""The tip in the plane against the desired path, and the two errors the figures tell apart: the
distance from the tip to the desired path (which a delay along the path does not change) and the
time-aligned error |p(t) - p_ref(t)| (which counts a shaper's delay)."""

from __future__ import annotations

from typing import Optional, Sequence, Tuple

import numpy as np

from ..results import Run
from .draw import (diverged_label, diverged_marker, fitted_limits, legend_proxy,
                   mark_motion_end, plot_series, run_style)
from .style import DESIRED

PATH_ERROR_TITLE = "Distance from the tip to the desired path"
TIME_ALIGNED_TITLE = "Time-aligned error (includes the shaper's delay)"


def tip_error(run: Run) -> Optional[np.ndarray]:
    """|p - p_ref| at each output time (m): the time-aligned tracking error."""
    x, y, xr, yr = (run.column(c) for c in ("x", "y", "x_ref", "y_ref"))
    if x is None or y is None or xr is None or yr is None:
        return None
    return np.hypot(x - xr, y - yr)


def box_exit(points: np.ndarray, box: Tuple[float, float, float, float]) -> Tuple[int, np.ndarray]:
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


def desired_path_run(runs: Sequence[Run]) -> Optional[Run]:
    """The run whose x_ref, y_ref draw the desired path: a complete one if there is one."""
    candidates = [run for run in runs if run.column("x_ref") is not None]
    return next((run for run in candidates if not run.diverged), None) or next(iter(candidates),
                                                                                None)


def draw_path(ax, runs: Sequence[Run], desired_label: str = "desired path") -> bool:
    """The desired path (black dashed) and each run's tip; the axes fitted to the runs that
    completed, a diverged run drawn to where it leaves them."""
    drawn = False
    reference = desired_path_run(runs)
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
        limits = [fitted_limits([np.concatenate(box_points)[:, k]], margin=0.05) for k in (0, 1)]
        if limits[0] and limits[1]:
            box = (*limits[0], *limits[1])
            ax.set_xlim(*limits[0])
            ax.set_ylim(*limits[1])
    for run, tip in tips:
        if not run.diverged:
            continue
        line = run_style(run)
        line.pop("label")
        stop, exit_point = box_exit(tip, box) if box else (len(tip), tip[-1])
        path = np.vstack([tip[:stop], exit_point[None]]) if stop < len(tip) else tip
        ax.plot(path[:, 0], path[:, 1], **line)
        legend_proxy(ax, line, diverged_label(run), marker="X")
        diverged_marker(ax, line["color"], *exit_point)
        drawn = True
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    return drawn


def draw_error_to_path(ax, runs: Sequence[Run], log: bool = False) -> bool:
    """The distance from the tip to the desired path (the polyline of x_ref, y_ref), in mm."""
    series = [(run, run.column("t"), 1e3 * run.path_error) for run in runs
              if run.path_error is not None]
    drawn = plot_series(ax, series, log=log)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("distance to the path [mm]")
    mark_motion_end(ax, runs)
    return drawn


def draw_tracking_error(ax, runs: Sequence[Run], log: bool = False) -> bool:
    """|p(t) - p_ref(t)| in mm: the time-aligned error, which counts a shaper's delay."""
    series = [(run, run.column("t"), 1e3 * tip_error(run)) for run in runs
              if tip_error(run) is not None]
    drawn = plot_series(ax, series, log=log)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|p(t) − p_ref(t)| [mm]")
    mark_motion_end(ax, runs)
    return drawn
