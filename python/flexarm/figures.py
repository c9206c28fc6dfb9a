"""Figures of the studies of ``flexarm reproduce``, with matplotlib's Agg backend.

Each study has a function that draws its figures from the runs on disk and returns
:class:`FigureRecord` entries; every figure is saved as PNG and SVG. A run or a column that is
missing is left out of the figure (and a figure with nothing to draw is not made), so figures
can be drawn from a partial output. Colours follow one convention throughout: rigid arm grey,
flexible arm unshaped red, shaped blue, the desired path black dashed.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Callable, Dict, Iterable, List, Optional, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .results import Run, Study, read_csv_columns  # noqa: E402

RIGID = "#7f7f7f"
UNSHAPED = "#d62728"
SHAPED = "#1f77b4"
FEEDFORWARD = "#2ca02c"
DESIRED = "black"
PAYLOAD_COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"]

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


def run_style(run: Run) -> Dict[str, object]:
    style: Dict[str, object] = {"color": run_colour(run), "label": run.label, "linewidth": 1.4}
    if run.rigid:
        style["linestyle"] = "-."
    return style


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


def _mark_motion_end(ax, runs: Iterable[Run]) -> None:
    """Dotted vertical lines, in each run's colour, where its command comes to rest."""
    seen: List[float] = []
    for run in runs:
        end = motion_end(run)
        if end is None or any(abs(end - other) < 1e-6 for other in seen):
            continue
        ax.axvline(end, color=run_colour(run), linestyle=":", linewidth=1.1)
        if not seen:
            ax.annotate("command at rest", xy=(end, 0.0), xycoords=("data", "axes fraction"),
                        xytext=(3, 3), textcoords="offset points", fontsize=7.5, color="0.4")
        seen.append(end)


def _link_count(runs: Sequence[Run]) -> int:
    return max((run.link_count for run in runs), default=0)


# ---- Building blocks shared by the studies ----------------------------------------------------

def hub_angles_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                      caption: str, show_reference: bool = True) -> Optional[FigureRecord]:
    runs = [run for run in runs if run.column("t") is not None and run.link_count > 0]
    links = _link_count(runs)
    if not runs or links == 0:
        return None
    fig, axes = plt.subplots(links, 1, figsize=(8, 2.6 * links + 0.6), sharex=True, squeeze=False)
    for i in range(links):
        ax = axes[i, 0]
        reference_drawn = False
        for run in runs:
            theta = run.column(f"theta_{i + 1}")
            if theta is None:
                continue
            ax.plot(run.column("t"), np.degrees(theta), **run_style(run))
            reference = run.column(f"theta_ref_{i + 1}")
            if show_reference and reference is not None and run.shaper and not reference_drawn:
                ax.plot(run.column("t"), np.degrees(reference), color=SHAPED, linestyle="--",
                        linewidth=1.0, alpha=0.8, label=f"command after shaping ({run.label})")
                reference_drawn = True
        unshaped = [run for run in runs if not run.shaper]
        if show_reference and unshaped and unshaped[0].column(f"theta_ref_{i + 1}") is not None:
            ax.plot(unshaped[0].column("t"), np.degrees(unshaped[0].column(f"theta_ref_{i + 1}")),
                    color=DESIRED, linestyle="--", linewidth=1.0, label="command, unshaped")
        ax.set_ylabel(f"θ{i + 1} [deg]")
        ax.set_title(f"Hub angle of joint {i + 1}")
        ax.legend(loc="best")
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
    fig, axes = plt.subplots(links, 1, figsize=(8, 2.6 * links + 0.6), sharex=True, squeeze=False)
    for i in range(links):
        ax = axes[i, 0]
        for run in runs:
            deflection = run.column(f"tip_deflection_{i + 1}")
            if deflection is not None:
                ax.plot(run.column("t"), 1e3 * deflection, **run_style(run))
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
        ax.set_title(f"Tip deflection of link {i + 1}")
        _mark_motion_end(ax, runs)
        ax.legend(loc="best")
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, name, title, caption)


def _draw_path(ax, runs: Sequence[Run], desired_label: str = "desired path") -> bool:
    drawn = False
    reference = next((run for run in runs if run.column("x_ref") is not None), None)
    if reference is not None:
        ax.plot(reference.column("x_ref"), reference.column("y_ref"), color=DESIRED,
                linestyle="--", linewidth=1.2, label=desired_label, zorder=5)
        drawn = True
    for run in runs:
        x, y = run.column("x"), run.column("y")
        if x is None or y is None:
            continue
        ax.plot(x, y, **run_style(run))
        drawn = True
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    return drawn


def _draw_tracking_error(ax, runs: Sequence[Run]) -> bool:
    drawn = False
    for run in runs:
        error = tip_error(run)
        if error is None:
            continue
        ax.plot(run.column("t"), 1e3 * error, **run_style(run))
        drawn = True
    ax.set_xlabel("t [s]")
    ax.set_ylabel("|p − p_desired| [mm]")
    _mark_motion_end(ax, runs)
    return drawn


def tip_path_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                    caption: str) -> Optional[FigureRecord]:
    runs = [run for run in runs if run.column("x") is not None]
    if not runs:
        return None
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8),
                                      gridspec_kw={"width_ratios": [1.1, 1]})
    _draw_path(left, runs)
    left.set_title("Tip path in the plane")
    left.legend(loc="best")
    if _draw_tracking_error(right, runs):
        right.set_title("Tracking error against the desired path (same instant)")
        right.legend(loc="best")
    else:
        right.set_visible(False)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return _save(fig, folder, study.name, name, title, caption)


# ---- The studies -------------------------------------------------------------------------------

def free_fall_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    records = [
        hub_angles_figure(study, runs, folder, "free_fall_hub_angles",
                          "Free fall under gravity: hub angles",
                          "The two-link arm released from θ = (−90°, 5°) swings freely under "
                          "gravity (no control, no damping).", show_reference=False),
        tip_deflections_figure(study, runs, folder, "free_fall_tip_deflections",
                               "Free fall under gravity: tip deflections",
                               "Elastic deflection of each link's tip in its own frame during "
                               "the free fall."),
    ]
    return [record for record in records if record]


def semicircle_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    flexible = [run for run in runs if not run.rigid]
    records = [
        hub_angles_figure(study, flexible or runs, folder, "semicircle_hub_angles",
                          "Semicircle: hub angles, shaped and unshaped",
                          "Hub angles of the flexible arm following the semicircle, with the "
                          "unshaped command (dashed black) and the shaped one (dashed blue)."),
        tip_deflections_figure(study, runs, folder, "semicircle_tip_deflections",
                               "Semicircle: tip deflection of each link",
                               "Tip deflections during and after the motion; the dotted line "
                               "marks the end of the commanded motion, after which an unshaped "
                               "command leaves the arm vibrating."),
        tip_path_figure(study, runs, folder, "semicircle_tip_path",
                        "Semicircle: tip path against the desired path",
                        "Left: the tip in the plane. Right: the distance between the tip and "
                        "the desired point at the same instant; the shaped command trades a "
                        "delay for much less vibration."),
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
    fig, axes = plt.subplots(2, columns, figsize=(4.6 * columns, 8), squeeze=False)
    for k, (payload, group) in enumerate(groups.items()):
        name = "payload ?" if math.isnan(payload) else f"payload {payload * 1e3:g} g"
        _draw_path(axes[0, k], group)
        axes[0, k].set_title(f"Tip path, {name}")
        axes[0, k].legend(loc="best", fontsize=7.5)
        if _draw_tracking_error(axes[1, k], group):
            axes[1, k].set_title(f"Tracking error, {name}")
            axes[1, k].legend(loc="best", fontsize=7.5)
    fig.suptitle("Payloads: the tip's path against the desired one, shaped and unshaped",
                 fontsize=12)
    fig.tight_layout()
    records.append(_save(fig, folder, study.name, "payloads_tip_path",
                         "Payloads: tip path, shaped and unshaped",
                         "One column per payload. Top: the tip in the plane; bottom: its "
                         "distance from the desired point at the same instant."))
    links = _link_count(runs)
    if links:
        fig, axes = plt.subplots(links, columns, figsize=(4.6 * columns, 2.8 * links + 0.6),
                                 sharex=True, squeeze=False)
        for k, (payload, group) in enumerate(groups.items()):
            name = "payload ?" if math.isnan(payload) else f"payload {payload * 1e3:g} g"
            for i in range(links):
                ax = axes[i, k]
                for run in group:
                    deflection = run.column(f"tip_deflection_{i + 1}")
                    if deflection is not None:
                        ax.plot(run.column("t"), 1e3 * deflection, **run_style(run))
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


def frequencies_figures(study: Study, folder: str) -> List[FigureRecord]:
    data = read_csv_columns(os.path.join(study.folder, "frequency_along_path.csv"))
    if data is None or "frequency_hz" not in data or "t" not in data:
        return []
    payloads = data.get("payload_kg", np.zeros_like(data["t"]))
    fig, axes = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True)
    for k, payload in enumerate(np.unique(payloads)):
        rows = payloads == payload
        colour = PAYLOAD_COLOURS[k % len(PAYLOAD_COLOURS)]
        label = f"payload {payload * 1e3:g} g"
        axes[0].plot(data["t"][rows], data["frequency_hz"][rows], color=colour, label=label)
        if "damping_ratio" in data:
            axes[1].plot(data["t"][rows], 100 * data["damping_ratio"][rows], color=colour,
                         label=label)
    axes[0].set_ylabel("first mode frequency [Hz]")
    axes[0].set_title("First closed-loop mode along the path")
    axes[0].legend(loc="best")
    axes[1].set_ylabel("damping ratio [%]")
    axes[1].set_xlabel("t along the trajectory [s]")
    axes[1].set_title("Its damping ratio")
    axes[1].legend(loc="best")
    fig.suptitle("Frequencies: the first mode as the arm moves along the path", fontsize=12)
    fig.tight_layout()
    return [_save(fig, folder, study.name, "frequencies_along_path",
                  "Frequencies: first mode along the path",
                  "The arm linearised at rest at each point of the path with the PD gains as "
                  "joint stiffness: the frequency and damping ratio of its first mode, for each "
                  "payload. A fixed shaper is tuned to one point of these curves.")]


def bsplines_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = [run for run in study.runs_with_data() if run.column("x") is not None]
    if not runs:
        return []
    groups: Dict[str, List[Run]] = {}
    for run in runs:
        groups.setdefault(run.name.split("_")[0], []).append(run)
    rows = len(groups)
    fig, axes = plt.subplots(rows, 2, figsize=(12, 4.6 * rows), squeeze=False,
                             gridspec_kw={"width_ratios": [1.1, 1]})
    for k, (prefix, group) in enumerate(sorted(groups.items())):
        _draw_path(axes[k, 0], group, desired_label="desired B-spline")
        axes[k, 0].set_title(f"{prefix}: tip path")
        axes[k, 0].legend(loc="best", fontsize=7.5)
        if _draw_tracking_error(axes[k, 1], group):
            axes[k, 1].set_title(f"{prefix}: tracking error (same instant)")
            axes[k, 1].set_yscale("log")
            axes[k, 1].set_ylim(bottom=1e-3)  # 1 µm: below it is round-off, not tracking
            axes[k, 1].legend(loc="best", fontsize=7.5)
    fig.suptitle("B-splines: tracking by the rigid arm, the flexible arm, and shaped with "
                 "feed-forward", fontsize=12)
    fig.tight_layout()
    return [_save(fig, folder, study.name, "bsplines_tracking",
                  "B-splines: rigid, flexible and shaped tracking",
                  "One row per B-spline path. The tracking error is on a log scale: the rigid "
                  "arm shows what PD alone achieves, the flexible arm adds vibration, shaping "
                  "with rigid inverse-dynamics feed-forward removes most of both.")]


def _shaper_runs(study: Study) -> List[Run]:
    from . import shaper_types

    known = set(shaper_types()) | {"zvd1", "zvd2", "zvd3"}
    return [run for run in study.runs if run.name in known or (run.shaper and "_" not in run.name)]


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
    cmap = plt.get_cmap("tab10")
    damping_used = set()
    for k, (label, kind, frequency, damping) in enumerate(designs):
        try:
            shaper = design_shaper(kind, frequency, damping)
        except ValueError:
            continue
        ratio, vibration = sensitivity_curve(shaper, frequency, damping, ratio_low=0.0,
                                             ratio_high=2.0, points=801)
        low, high = insensitivity_band(shaper, frequency, damping, tolerance=0.05)
        ax.plot(ratio, 100 * vibration, color=cmap(k % 10), linewidth=1.5,
                label=f"{label}: length {shaper.length * 1e3:.0f} ms, "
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
                 "under the 5 % line is a more robust shaper; the price is a longer shaper.")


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


def shapers_figures(study: Study, folder: str) -> List[FigureRecord]:
    records = [shaper_sensitivity_figure(study, folder), shaper_runs_figure(study, folder)]
    main = [run for run in _shaper_runs(study) if run.timeseries is not None]
    if main:
        records.append(tip_deflections_figure(study, main, folder, "shapers_tip_deflections",
                                              "Shapers: tip deflections of each design",
                                              "Tip deflections along the semicircle with each "
                                              "shaper."))
    return [record for record in records if record]


def sampling_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    for k, run in enumerate(runs):  # distinguish the runs, which are all "flexible"
        run_style_override[run.name] = PAYLOAD_COLOURS[k % len(PAYLOAD_COLOURS)]
    try:
        records = [
            tip_deflections_figure(study, runs, folder, "sampling_tip_deflections",
                                   "Sampling: tip deflections, continuous and sampled control",
                                   "A digital PD controller with zero-order hold against the "
                                   "continuous one."),
            tip_path_figure(study, runs, folder, "sampling_tip_path",
                            "Sampling: tip path and tracking error",
                            "The tip and its distance from the desired point, for each "
                            "controller."),
            _torques_figure(study, runs, folder, "sampling_torques",
                            "Sampling: joint torques",
                            "Joint torques: the zero-order hold makes them staircases."),
        ]
    finally:
        run_style_override.clear()
    return [record for record in records if record]


def _torques_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                    caption: str) -> Optional[FigureRecord]:
    runs = [run for run in runs if run.column("torque_1") is not None]
    links = _link_count(runs)
    if not runs or not links:
        return None
    fig, axes = plt.subplots(links, 1, figsize=(8, 2.6 * links + 0.6), sharex=True, squeeze=False)
    for i in range(links):
        for run in runs:
            torque = run.column(f"torque_{i + 1}")
            if torque is not None:
                axes[i, 0].plot(run.column("t"), torque, drawstyle="steps-post", **run_style(run))
        axes[i, 0].set_ylabel(f"τ{i + 1} [N m]")
        axes[i, 0].set_title(f"Torque of joint {i + 1}")
        axes[i, 0].legend(loc="best")
    axes[-1, 0].set_xlabel("t [s]")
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


def generic_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    records = [
        hub_angles_figure(study, runs, folder, f"{study.name}_hub_angles",
                          f"{study.title}: hub angles", "Hub angles of every run."),
        tip_deflections_figure(study, runs, folder, f"{study.name}_tip_deflections",
                               f"{study.title}: tip deflections", "Tip deflections of every run."),
    ]
    if any(run.column("x_ref") is not None for run in runs):
        records.append(tip_path_figure(study, runs, folder, f"{study.name}_tip_path",
                                       f"{study.title}: tip path", "The tip against the desired "
                                       "path, and the tracking error."))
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
}


def study_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Draws the figures of one study into `folder` (the study's own function, or hub angles,
    tip deflections and tip path for a study this module does not know)."""
    draw = STUDY_FIGURES.get(study.name, generic_figures)
    return draw(study, folder)
