"""An animation of the arm on the semicircle, unshaped beside shaped, deflections magnified.

Each link is drawn from its modal coordinates (the d_i_j columns of timeseries.csv) and the mode
shapes of the run's model (Model.deformed_points): the straight arm at the simulated hub angles
plus `magnification` times the deviation of the true, bent arm from it, so that deflections of a
few millimetres can be seen (the factor is in the title). The thin tip trace is true to scale.
Written as a GIF with matplotlib's PillowWriter, from a figure on Agg's canvas outside pyplot (no
display needed, no backend selected for the program), under the report's figure settings.
"""

from __future__ import annotations

import math
import os
from typing import List, Optional, Sequence, Tuple

import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter

from .figures.draw import run_colour, subplots
from .figures.style import DESIRED, styled
from .results import Run, Study


def _nice_factor(value: float) -> float:
    """The 1-2-5 number at or below value (at least 1)."""
    if not (value > 1.0 and math.isfinite(value)):
        return 1.0
    exponent = math.floor(math.log10(value))
    for mantissa in (5, 2, 1):
        if mantissa * 10 ** exponent <= value:
            return float(mantissa * 10 ** exponent)
    return float(10 ** exponent)


class ArmFrames:
    """The deformed arm of one run at every output time: model, q rows and how q was made."""

    def __init__(self, run: Run):
        from . import Model

        self.run = run
        path = run.scenario_path()
        if path is None:
            raise ValueError(f"{run.name}: its scenario file {run.scenario!r} was not found")
        self.model = Model.from_scenario(path)
        series = run.timeseries
        if series is None:
            raise ValueError(f"{run.name}: no timeseries.csv")
        self.t = series["t"]
        names = self.model.coordinate_names
        self.exact = all(name in series for name in names)
        if self.exact:
            self.q = np.column_stack([series[name] for name in names])
        else:
            # Older outputs without modal coordinates: each link bent in its first mode, scaled
            # to the recorded tip deflection.
            self.q = np.zeros((len(self.t), self.model.coordinate_count))
            for i, offset in enumerate(self.model.joint_indices):
                self.q[:, offset] = series[f"theta_{i + 1}"]
                if self.model.modes_per_link[i] > 0:
                    tip = self.model.mode_shapes(i, [self.model.link_lengths[i]])[0, 0]
                    self.q[:, offset + 1] = series[f"tip_deflection_{i + 1}"] / tip
        deflections = [series.get(f"tip_deflection_{i + 1}") for i in range(self.model.link_count)]
        self.peak_deflection = max((float(np.max(np.abs(d))) for d in deflections if d is not None),
                                   default=0.0)

    def points(self, row: int, magnification: float) -> np.ndarray:
        return self.model.deformed_points(self.q[row], 25, magnification)


@styled
def animate_runs(runs: Sequence[Run], output: str, magnification: Optional[float] = None,
                 fps: int = 20, title: str = "Semicircle") -> Tuple[str, float, bool]:
    """Writes a GIF of the runs side by side; returns (path, magnification, exact shapes)."""
    frames = [ArmFrames(run) for run in runs]
    reach = max(frame.model.reach for frame in frames)
    peak = max(frame.peak_deflection for frame in frames)
    if magnification is None:
        magnification = _nice_factor(0.12 * reach / peak) if peak > 0 else 1.0
    duration = min(float(frame.t[-1]) for frame in frames)
    times = np.arange(0.0, duration + 1e-9, 1.0 / fps)

    # Every drawn arm, precomputed: the frames and the axis limits that hold all of them.
    rows = [[min(int(np.searchsorted(frame.t, time - 1e-9)), len(frame.t) - 1) for time in times]
            for frame in frames]
    shapes = [[frame.points(row, magnification) for row in frame_rows]
              for frame, frame_rows in zip(frames, rows)]
    everything = np.concatenate([np.concatenate([p.reshape(-1, 2) for p in arm]) for arm in shapes])
    low = np.minimum(everything.min(axis=0), 0.0)
    high = np.maximum(everything.max(axis=0), 0.0)
    margin = 0.08 * np.max(high - low)
    low, high = low - margin, high + margin

    aspect = (high[1] - low[1]) / (high[0] - low[0])
    fig, axes = subplots(1, len(frames), squeeze=False,
                         figsize=(5.6 * len(frames), min(max(4.6 * aspect + 1.3, 3.5), 7.5)))
    axes = axes[0]
    artists: List[tuple] = []
    for ax, frame in zip(axes, frames):
        series = frame.run.timeseries or {}
        if "x_ref" in series:
            ax.plot(series["x_ref"], series["y_ref"], color=DESIRED, linestyle="--",
                    linewidth=1.0, label="desired path")
        colour = run_colour(frame.run)
        trace, = ax.plot([], [], color=colour, linewidth=1.0, alpha=0.7, label="tip (true)")
        links = [ax.plot([], [], color=colour, linewidth=3.0, solid_capstyle="round")[0]
                 for _ in range(frame.model.link_count)]
        joints, = ax.plot([], [], "o", color="black", markersize=5)
        clock = ax.text(0.03, 0.95, "", transform=ax.transAxes, fontsize=10, va="top")
        ax.plot([0], [0], "s", color="black", markersize=8)
        ax.set_xlim(low[0], high[0])
        ax.set_ylim(low[1], high[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(frame.run.label, fontsize=11)
        ax.legend(loc="lower right", fontsize=8)
        ax.grid(alpha=0.3)
        artists.append((frame, trace, links, joints, clock))
    exact = all(frame.exact for frame in frames)
    fig.suptitle(f"{title}: deflections × {magnification:g}"
                 + ("" if exact else " (first-mode approximation)"), fontsize=12)
    fig.tight_layout()

    def draw(k: int):
        changed = []
        for n, (frame, trace, links, joints, clock) in enumerate(artists):
            row = rows[n][k]
            points = shapes[n][k]
            for line, link in zip(links, points):
                line.set_data(link[:, 0], link[:, 1])
            roots = np.vstack([points[:, 0, :], points[-1:, -1, :]])
            joints.set_data(roots[:-1, 0], roots[:-1, 1])
            series = frame.run.timeseries
            trace.set_data(series["x"][: row + 1], series["y"][: row + 1])
            clock.set_text(f"t = {frame.t[row]:.2f} s")
            changed += [trace, joints, clock, *links]
        return changed

    animation = FuncAnimation(fig, draw, frames=len(times), blit=False)
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    animation.save(output, writer=PillowWriter(fps=fps), dpi=80)
    return output, magnification, exact


def semicircle_animation(study: Optional[Study], output: str,
                         magnification: Optional[float] = None) -> Optional[Tuple[str, float, bool]]:
    """The semicircle study's unshaped and shaped flexible runs side by side, or None if they are
    not there (or their scenario cannot be found)."""
    if study is None:
        return None
    unshaped = study.run("flexible")
    shaped = next((run for run in study.runs if run.shaper and not run.rigid
                   and run.timeseries is not None), None)
    runs = [run for run in (unshaped, shaped) if run is not None and run.timeseries is not None]
    if not runs:
        return None
    return animate_runs(runs, output, magnification, title="Semicircle, unshaped beside shaped")
