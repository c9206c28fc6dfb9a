"""Study 6, input shapers: their sensitivity curves (through the bindings), the peak and residual
deflections of each run, and the tip deflections of every design, each shaper in its own colour
(:data:`.style.SHAPER_COLOURS`) against the unshaped run in red."""

from __future__ import annotations

import math
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from ..results import Run, Study
from .draw import (FigureRecord, coinciding_runs, draw_deflection, link_count, save, subplots,
                   twins_note)
from .style import SHAPED, SHAPER_COLOURS, TWIN_DASH, UNSHAPED, styled


def shaper_runs(study: Study) -> List[Run]:
    """The study's runs of one shaper each (named by its type), in the study's order."""
    from .. import shaper_types

    known = set(shaper_types()) | {"zvd1", "zvd2", "zvd3"}
    return [run for run in study.runs if run.name in known or (run.shaper and "_" not in run.name)]


def unshaped_baseline(study: Study) -> Optional[Run]:
    """The study's unshaped run of the same arm as its shaper runs (no "_" in its name)."""
    return next((run for run in study.runs if not run.shaper and not run.rigid
                 and "_" not in run.name), None)


def shaper_colours(runs: Sequence[Run]) -> Dict[str, str]:
    """run name -> its own colour (SHAPER_COLOURS in the runs' order)."""
    return {run.name: SHAPER_COLOURS[k % len(SHAPER_COLOURS)] for k, run in enumerate(runs)}


def residual_summary(run: Run) -> Dict[str, Any]:
    """summary.json's "residual" block (or tracking.residual in older outputs), or {}."""
    summary = run.summary if isinstance(run.summary, dict) else {}
    value = summary.get("residual")
    if not isinstance(value, dict):
        tracking = summary.get("tracking")
        value = tracking.get("residual") if isinstance(tracking, dict) else None
    return value if isinstance(value, dict) else {}


@styled
def shaper_sensitivity_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """Residual vibration against the frequency error of each shaper designed as in the study
    (the standard set, undamped, when the study has no runs)."""
    from .. import design_shaper, insensitivity_band, sensitivity_curve

    designs = []
    for run in shaper_runs(study):
        info = run.shaper_summary()
        kind = str(info.get("type") or run.shaper or run.name)
        frequency = float(info.get("frequency_hz") or 1.0)
        damping = float(info.get("damping_ratio") or 0.0)
        designs.append((run.label if run.label != run.name else kind.upper(), kind, frequency,
                        damping))
    if not designs:
        designs = [(kind.upper(), kind, 1.0, 0.0)
                   for kind in ("zv", "zvd", "zvdd", "mzv", "ei", "ei2", "ei3")]
    fig, ax = subplots(figsize=(12, 5.2))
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
    return save(fig, folder, study.name, "shapers_sensitivity",
                "Shapers: sensitivity curves",
                "Residual vibration against the error in the mode's frequency, computed "
                "through the bindings for each shaper designed as in the study. A wider band "
                "under the 5 % line is a more robust shaper; the price is a longer shaper. Each "
                "shaper has the colour of its run in the tip-deflection figure.")


@styled
def shaper_runs_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """Bars of each run's peak tip deflection and, where measured, its residual vibration."""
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
    fig, ax = subplots(figsize=(max(8, 0.55 * len(runs) + 3), 4.8))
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
    return save(fig, folder, study.name, "shapers_deflections",
                "Shapers: deflections of each run",
                "Peak tip deflection (and, where the run measured it, the residual vibration "
                "after the motion) for each shaper and robustness run.")


def _is_zv_family(run: Run) -> bool:
    kind = str(run.shaper_summary().get("type") or run.shaper or run.name).lower()
    return kind.startswith("zv")


@styled
def shaper_tip_deflections_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """Tip deflections of every shaper run, each in its own colour, against the unshaped run (red):
    the zero-vibration family (ZV, ZVD, ZVDD, ...) in the left column, the others in the right."""
    shaped = [run for run in shaper_runs(study) if run.timeseries is not None
              and run.column("tip_deflection_1") is not None]
    if not shaped:
        return None
    colours = shaper_colours(shaper_runs(study))
    baseline = unshaped_baseline(study)
    baseline = baseline if baseline is not None and baseline.timeseries is not None else None

    groups = [[run for run in shaped if _is_zv_family(run) == zv] for zv in (True, False)]
    groups = [group for group in groups if group]
    if len(groups) == 1 and len(groups[0]) > 6:
        half = (len(groups[0]) + 1) // 2
        groups = [groups[0][:half], groups[0][half:]]
    names = (["ZV family", "Other shapers"] if len(groups) == 2 and _is_zv_family(groups[0][0])
             and not _is_zv_family(groups[1][0]) else [None] * len(groups))
    links = link_count(shaped)

    # Dashed, so that both show (SI and EI can).
    twins = coinciding_runs(groups, scale_runs=[baseline] if baseline is not None else [])

    def style(run: Run) -> Dict[str, Any]:
        if run is baseline:
            return {"color": UNSHAPED, "label": run.label, "linewidth": 1.2, "alpha": 0.9}
        return {"color": colours.get(run.name, SHAPED), "label": run.label, "linewidth": 1.4,
                "linestyle": TWIN_DASH if run.name in twins else "-"}

    fig, axes = subplots(links, len(groups), figsize=(6.4 * len(groups), 2.9 * links + 0.9),
                         sharex=True, sharey="row", squeeze=False)
    for c, group in enumerate(groups):
        members = ([baseline] if baseline is not None else []) + group
        for i in range(links):
            ax = axes[i, c]
            draw_deflection(ax, members, i, style=style)
            ax.set_title((f"{names[c]}: " if names[c] else "") + f"tip deflection of link {i + 1}")
            if c == 0:
                ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
        axes[0, c].legend(loc="upper right", ncol=2, fontsize=8)
        axes[-1, c].set_xlabel("t [s]")
    title = "Shapers: tip deflections of each design"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, "shapers_tip_deflections", title,
                "Tip deflections along the semicircle with each shaper, each in its own colour "
                "(as in the sensitivity curves), against the unshaped run (red). Dotted lines, "
                "in each run's colour: where its command comes to rest (the longer the shaper, "
                "the later)." + twins_note(twins, shaped))


def shapers_figures(study: Study, folder: str) -> List[FigureRecord]:
    records = [shaper_sensitivity_figure(study, folder), shaper_runs_figure(study, folder),
               shaper_tip_deflections_figure(study, folder)]
    return [record for record in records if record]
