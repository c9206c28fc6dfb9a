"""Study 12, beyond the paper's assumptions: the spin-up with and without geometric stiffening,
the rotating beam's frequency against the hub rate, the De Luca–Siciliano arm's convergence in
assumed modes, and the paper's own task in both models."""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from ..results import Study
from .draw import FigureRecord, run_styles, save, subplots
from .panels import tip_deflections_figure
from .style import SHAPED, TWIN_DASH, UNSHAPED, styled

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


def _table_with_title(study: Study, start: str) -> Optional[Dict[str, Any]]:
    for table in study.tables:
        if str(table.get("title", "")).startswith(start):
            return table
    return None


@styled
def spin_up_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """The spin-up's tip deflection at each final rate, stiffened (solid) and in the paper's model
    (dashed, drawn until it leaves the stiffened runs' scale, x where it did)."""
    pairs = [(rate, colour, study.run(f"spin_up_{rate}"), study.run(f"spin_up_{rate}_paper"))
             for rate, colour in zip(SPIN_UP_RATES, SPIN_UP_COLOURS)]
    stiffened = [run.column("tip_deflection_1") for _, _, run, _ in pairs
                 if run is not None and run.column("tip_deflection_1") is not None]
    if not stiffened:
        return None
    limit = 1.3 * max(float(np.max(np.abs(u))) for u in stiffened) * 1e3
    fig, ax = subplots(figsize=(9, 4.2))
    for rate, colour, run, paper in pairs:
        if run is not None and run.column("tip_deflection_1") is not None:
            ax.plot(run.column("t"), 1e3 * run.column("tip_deflection_1"), color=colour,
                    label=f"{rate} rad/s, geometric stiffening")
        if paper is not None and paper.column("tip_deflection_1") is not None:
            t, u = paper.column("t"), 1e3 * paper.column("tip_deflection_1")
            outside = np.nonzero(np.abs(u) > limit)[0]
            end = int(outside[0]) if outside.size else len(u)
            reached = float(paper.summary.get("time_reached", t[-1]))
            ax.plot(t[:end], u[:end], color=colour, linestyle="--",
                    label=f"{rate} rad/s, paper's model" + (
                        "" if paper.summary.get("complete", True) else
                        f" (diverged, t = {reached:.3g} s)"))
            if outside.size or not paper.summary.get("complete", True):
                k = max(end - 1, 0)
                ax.plot([t[k]], [float(np.clip(u[k], -limit, limit))], marker="x", color=colour,
                        markersize=8, linestyle="none")
    ax.set_ylim(-limit, limit)
    ax.axvline(15.0, color="0.5", linestyle=":", linewidth=1)
    _finish_single(fig, ax, "Spin-up of a 10 m beam (first frequency 3.8 rad/s) to its final "
                   "rate in 15 s", "t [s]", "tip deflection [mm]",
                   {"fontsize": 8, "ncol": 2, "loc": "lower left"})
    return save(fig, folder, study.name, "beyond_spin_up",
                "Spin-up: tip deflection with and without geometric stiffening",
                "Kane, Ryan and Banerjee's spin-up at four final rates. With the links' "
                "foreshortening the centrifugal tension holds the beam (solid); the paper's model "
                "(dashed) softens it, and above the first frequency its deflection grows without "
                "bound (x: where it leaves the axes). The dotted line marks the end of the "
                "spin-up.")


@styled
def rotating_beam_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """The first in-plane frequency against the hub rate, from the study's table, in both models
    and the classical values."""
    table = _table_with_title(study, "The rotating beam")
    if table is None:
        return None
    series: Dict[str, List[Tuple[float, Optional[float]]]] = {"paper": [], "stiffened": []}
    classical: List[Tuple[float, float]] = []
    for row in table.get("rows", []):
        label = str(row[0])  # "gamma 2, stiffened", ...
        gamma = float(label.split(",")[0].split()[1])
        key = "stiffened" if "stiffened" in label else "paper"
        series[key].append((gamma, row[1]))
        if key == "stiffened" and row[2] is not None:
            classical.append((gamma, float(row[2])))
    fig, ax = subplots(figsize=(7, 4.2))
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
    return save(fig, folder, study.name, "beyond_rotating_beam",
                "The rotating beam's first in-plane frequency against the hub rate",
                "About a steady rotation the centrifugal tension stiffens the beam (its frequency "
                "rises, with the classical values); without the foreshortening only the "
                "softening remains, and past the first frequency the straight beam buckles.")


@styled
def de_luca_figure(study: Study, folder: str) -> Optional[FigureRecord]:
    """The error of the held arm's four lowest frequencies against the number of assumed modes,
    clamped-free and clamped-mass, from the study's table."""
    table = _table_with_title(study, "The De Luca")
    if table is None:
        return None
    fig, ax = subplots(figsize=(7.5, 4.2))
    markers = ("o", "s", "^", "D")
    drew = False
    for family, style in (("clamped-free", "--"), ("clamped-mass", "-")):
        for k in range(4):
            points = []
            for row in table.get("rows", []):
                label = str(row[0])  # "clamped-mass, 3 modes", ...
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
        return None
    ax.axhline(2.0, color="0.5", linestyle=":", linewidth=1)
    _finish_single(fig, ax, "De Luca–Siciliano arm held straight", "assumed modes per link",
                   "error against the exact frequency [%]", {"fontsize": 7, "ncol": 2})
    return save(fig, folder, study.name, "beyond_de_luca",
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
    with run_styles(colours, dashes):
        task = tip_deflections_figure(study, runs, folder, "beyond_paper_task_deflections",
                                      "The paper's task with and without geometric stiffening",
                                      "Tip deflections of the paper's semicircle, unshaped (red) "
                                      "and ZVDD (blue), with the links' foreshortening (solid) "
                                      "and in the paper's model (dashed): the curves lie on each "
                                      "other, peaks within 0.5 %.")
    records = [spin_up_figure(study, folder), rotating_beam_figure(study, folder),
               de_luca_figure(study, folder), task]
    return [record for record in records if record]
