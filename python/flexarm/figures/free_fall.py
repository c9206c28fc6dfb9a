"""Study 1, free fall under gravity: the hub angles against the rigid double pendulum (an
independent reference, :mod:`.rigid_chain`), the tip deflections, and the drift of the total
energy of an arm without damping or control."""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..results import Run, Study
from .draw import FigureRecord, link_count, plot_series, response_style, run_colour, save, subplots
from .panels import tip_deflections_figure
from .rigid_chain import rigid_reference
from .style import JOINT_COLOURS, RIGID, styled


def run_velocities(run: Run, model) -> Tuple[Optional[np.ndarray], str]:
    """The generalised velocities v (rows, n) of a run from timeseries.csv's rate columns, one per
    coordinate of `model` (dtheta_i for theta_i, dd_i_j for d_i_j), and where they came from;
    (None, the first missing column) for an output without them. (Differentiating the sampled
    coordinates instead would be far off for the fast modes.)"""
    names = ["d" + name for name in model.coordinate_names]
    missing = next((name for name in names if run.column(name) is None), None)
    if missing is not None:
        return None, f"timeseries.csv has no column {missing}"
    return np.column_stack([run.column(name) for name in names]), "timeseries.csv"


def energy_error(run: Run) -> Optional[Dict[str, Any]]:
    """(E(t) - E(0)) / scale of a run, with E from flexarm.energy_history (flexarm.energies at
    each row) of the q and v in its timeseries.csv, and the scale the range of its potential
    energy (gravity plus elastic) over the run, the energy the swing exchanges. None without the
    scenario (for the model) or the columns."""
    from .. import InputError, Model, coordinates_from_timeseries, energy_history

    path = run.scenario_path()
    if path is None or run.timeseries is None:
        return None
    try:
        model = Model.from_scenario(path)
    except InputError:  # unreadable or invalid (a missing file too)
        return None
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
    records = [free_fall_hub_angles(study, runs, folder),
               tip_deflections_figure(study, runs, folder, "free_fall_tip_deflections",
                                      "Free fall under gravity: tip deflections",
                                      "Elastic deflection of each link's tip in its own frame "
                                      "during the free fall.")]
    records += [free_fall_energy(study, run, folder) for run in runs[:1]]
    return [record for record in records if record]


@styled
def free_fall_hub_angles(study: Study, runs: Sequence[Run], folder: str
                         ) -> Optional[FigureRecord]:
    """The hub angles of the runs with the rigid pendulum's dashed over them, and below, the
    first run's hub angles minus the rigid ones."""
    runs = [run for run in runs if run.column("t") is not None and run.link_count > 0]
    links = link_count(runs)
    if not runs or links == 0:
        return None
    reference = rigid_reference(runs[0])
    panels = links + (1 if reference else 0)
    fig, axes = subplots(panels, 1, figsize=(8, 2.5 * panels + 0.6), sharex=True, squeeze=False)
    for i in range(links):
        ax = axes[i, 0]
        plot_series(ax, [(run, run.column("t"), np.degrees(run.column(f"theta_{i + 1}")))
                         for run in runs if run.column(f"theta_{i + 1}") is not None],
                    style=lambda run: {**response_style(run), "label": f"flexarm: {run.label}"})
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
        caption += _deviation_panel(axes[links, 0], runs[0], *reference, links)
    axes[-1, 0].set_xlabel("t [s]")
    title = "Free fall under gravity: hub angles against the rigid double pendulum"
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, "free_fall_hub_angles", title, caption)


def _deviation_panel(ax, run: Run, t: np.ndarray, theta: np.ndarray, chain,
                     links: int) -> str:
    """Draws the run's hub angles minus the rigid chain's; returns the caption's sentences on the
    reference and on how far the run strays from it."""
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
    loads = (chain.hub_inertia.any() or chain.payload_mass or chain.payload_inertia
             or chain.tip_mass.any() or chain.tip_inertia.any())
    return (f" Dashed grey: an independent reference, the rigid double pendulum of two "
            f"uniform rods ({rods}, g = {chain.gravity:g} m/s² along −y"
            + (", with the scenario's hubs and payload" if loads else "")
            + "), from Lagrange's equations integrated by SciPy's solve_ivp (DOP853, "
            "rtol = atol = 1e-12). Bottom: flexarm's hub angles minus the rigid ones, at "
            "most " + ", ".join(f"{w:.2g}" for w in early) + " mdeg over the first "
            "second and " + ", ".join(f"{w:.3g}" for w in worst)
            + " mdeg over the whole run (θ1, θ2).")


@styled
def free_fall_energy(study: Study, run: Run, folder: str) -> Optional[FigureRecord]:
    """The drift of the run's total energy, relative to the energy its swing exchanges."""
    error = energy_error(run)
    if error is None:
        return None
    fig, ax = subplots(figsize=(8, 3.4))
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
    return save(fig, folder, study.name, "free_fall_energy", title, caption)
