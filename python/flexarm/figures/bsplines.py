"""Study 5, B-spline paths: per path, the tip against the desired B-spline with its tightest bend
circled, and the two errors on a log scale, for the rigid arm, the flexible arm, and shaped with
feed-forward."""

from __future__ import annotations

from typing import Dict, List, Optional, Tuple

import numpy as np

from ..results import Run, Study
from .draw import FigureRecord, save, subplots
from .paths import desired_path_run, draw_error_to_path, draw_path, draw_tracking_error
from .style import DESIRED, styled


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


def _mark_bend(ax, bend: Tuple[float, float, float, float]) -> None:
    radius, t, x, y = bend
    ax.plot([x], [y], marker="o", markersize=11, markerfacecolor="none", markeredgecolor=DESIRED,
            linestyle="none", zorder=6)
    ax.annotate(f"tightest bend\nR = {1e3 * radius:.0f} mm, t = {t:.2f} s", xy=(x, y),
                xytext=(14, -4), textcoords="offset points", fontsize=7.5, va="top")


@styled
def bsplines_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = [run for run in study.runs_with_data() if run.column("x") is not None]
    if not runs:
        return []
    groups: Dict[str, List[Run]] = {}
    for run in runs:  # bs1_rigid, bs1_flexible, ...: one row per path
        groups.setdefault(run.name.split("_")[0], []).append(run)
    rows = len(groups)
    fig, axes = subplots(rows, 3, figsize=(17, 4.6 * rows), squeeze=False,
                         gridspec_kw={"width_ratios": [1.1, 1, 1]})
    bends = []
    for k, (prefix, group) in enumerate(sorted(groups.items())):
        draw_path(axes[k, 0], group, desired_label="desired B-spline")
        bend = tightest_bend(desired_path_run(group))
        if bend is not None:
            _mark_bend(axes[k, 0], bend)
            radius, t, _, _ = bend
            bends.append(f"{prefix}: R = {1e3 * radius:.0f} mm at t = {t:.2f} s")
        axes[k, 0].set_title(f"{prefix}: tip path")
        axes[k, 0].legend(loc="best", fontsize=7.5)
        for ax, draw, title in ((axes[k, 1], draw_error_to_path,
                                 f"{prefix}: distance from the tip to the path"),
                                (axes[k, 2], draw_tracking_error,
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
    return [save(fig, folder, study.name, "bsplines_tracking",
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
