"""Study 8, feedback laws: PD, PD with tip-deflection-rate feedback and LQR, unshaped and
ZVDD-shaped, with and without payload: tip deflections, figures of merit and joint torques."""

from __future__ import annotations

import math
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..results import Run, Study
from .draw import FigureRecord, mark_motion_end, run_styles, runs_by_payload, save, subplots
from .panels import torques_figure
from .style import PAYLOAD_COLOURS, UNSHAPED, styled

CONTROL_LAW_COLOURS = {"PD": UNSHAPED, "PD + deflection": "#ff7f0e", "LQR": "#6a3d9a"}


def control_law(run: Run) -> str:
    """The feedback law of a run of the controllers study, from its name."""
    if run.name.startswith("lqr"):
        return "LQR"
    if run.name.startswith("pd_deflection"):
        return "PD + deflection"
    return "PD"


def _case(run: Run) -> str:
    return control_law(run) + (", ZVDD" if run.shaper else "")


def _largest(values) -> float:
    numbers = [v for v in (values or []) if isinstance(v, (int, float))]
    return max(numbers) if numbers else math.nan


#: The bars of the figures of merit: (title, value of a run's summary).
FIGURES_OF_MERIT: List[Tuple[str, Callable[[Dict[str, Any]], float]]] = [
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


@styled
def controllers_bars(study: Study, runs: Sequence[Run], folder: str) -> Optional[FigureRecord]:
    """What each law buys, at a glance: four figures of merit per law and shaping, one bar per
    payload."""
    by_payload = runs_by_payload(runs)
    cases: List[str] = []
    for group in by_payload.values():
        for run in group:
            if _case(run) not in cases:
                cases.append(_case(run))
    if not cases:
        return None
    fig, axes = subplots(1, len(FIGURES_OF_MERIT), figsize=(13, 3.8))
    width = 0.8 / max(1, len(by_payload))
    x = np.arange(len(cases))
    for ax, (label, value) in zip(axes, FIGURES_OF_MERIT):
        for k, (payload, group) in enumerate(by_payload.items()):
            heights = [math.nan] * len(cases)
            for run in group:
                summary = run.summary if isinstance(run.summary, dict) else {}
                heights[cases.index(_case(run))] = value(summary)
            ax.bar(x + (k - (len(by_payload) - 1) / 2) * width, heights, width,
                   color=PAYLOAD_COLOURS[k % len(PAYLOAD_COLOURS)], label=f"{1e3 * payload:g} g")
        ax.set_xticks(x, cases, rotation=40, ha="right")
        ax.set_title(label)
    axes[1].legend(loc="upper left", title="payload")
    title = "Controllers: what each law and the shaper buy"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, "controllers_figures_of_merit", title,
                "Peak tip deflection, error to the path, residual tip motion after the command "
                "has come to rest, and peak torque, for each law unshaped and ZVDD-shaped, "
                "with no payload and with 100 g.")


@styled
def controllers_tip_deflection(study: Study, runs: Sequence[Run],
                               folder: str) -> Optional[FigureRecord]:
    """Tip deflection of link 1 for each law, unshaped (solid) and ZVDD (dashed), per payload."""
    by_payload = runs_by_payload(runs)
    fig, axes = subplots(len(by_payload), 1, figsize=(8, 2.8 * len(by_payload) + 0.6),
                         sharex=True, squeeze=False)
    for ax, (payload, group) in zip(axes[:, 0], sorted(by_payload.items())):
        for run in group:
            ax.plot(run.column("t"), 1e3 * run.column("tip_deflection_1"), label=run.label,
                    color=CONTROL_LAW_COLOURS[control_law(run)], linewidth=1.3,
                    linestyle="--" if run.shaper else "-")
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.set_ylabel("u1(L1) [mm]")
        ax.set_title(f"Tip deflection of link 1, payload {1e3 * payload:g} g")
        mark_motion_end(ax, group)
        ax.legend(loc="best", ncol=2)
    axes[-1, 0].set_xlabel("t [s]")
    title = "Controllers: tip deflection of link 1"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, "controllers_tip_deflection", title,
                "PD (red), PD with tip-deflection-rate feedback (orange) and LQR (purple), "
                "unshaped (solid) and ZVDD-shaped (dashed).")


def controllers_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Tip deflection of link 1 per law and payload, the laws' figures of merit, then the laws'
    joint torques without payload."""
    runs = [run for run in study.runs_with_data() if run.column("tip_deflection_1") is not None]
    if not runs:
        return []
    records = [controllers_tip_deflection(study, runs, folder),
               controllers_bars(study, runs, folder)]
    by_payload = runs_by_payload(runs)
    unloaded = [run for run in by_payload.get(min(by_payload), []) if not run.shaper]
    with run_styles({run.name: CONTROL_LAW_COLOURS[control_law(run)] for run in unloaded}):
        records.append(torques_figure(study, unloaded, folder, "controllers_torques",
                                      "Controllers: joint torques, unshaped, no payload",
                                      "The torques each law asks of the joints on the same "
                                      "command."))
    return [record for record in records if record]
