"""The figures several studies make of their runs: hub angles against their commands, tip
deflections, the tip's path with its two errors, and joint torques."""

from __future__ import annotations

from typing import List, Optional, Sequence

import numpy as np
from matplotlib.lines import Line2D

from ..results import Run, Study
from .draw import (FigureRecord, draw_deflection, finish_zooms, link_count, new_figure,
                   plot_series, response_style, run_colour, save, subplots, time_legend,
                   time_panels)
from .paths import (PATH_ERROR_TITLE, TIME_ALIGNED_TITLE, draw_error_to_path, draw_path,
                    draw_tracking_error)
from .style import COMMAND_STYLE, MANY_RUNS, RESPONSE_STYLE, styled

HUB_ANGLES_CAPTION = ("Wide pale solid lines: the hub angles θ (the responses); thin dashed lines "
                      "in the same colour: each run's command θ_ref (after shaping, for a "
                      "shaped run). Bottom: response minus command for each joint (solid joint "
                      "1, dotted joint 2), too small to see on the angles' scale.")

TRACKING_CAPTION = ("Top right: the distance from the tip to the desired path (the polyline of "
                    "the desired tip points), which a delay along the path does not change. "
                    "Bottom right: the time-aligned error |p(t) − p_ref(t)| against the desired "
                    "point at the same instant, which includes the shaper's delay.")


def command_style_key() -> List[Line2D]:
    """Legend entries that say which line is the response and which the command."""
    return [Line2D([], [], color="0.3", label="solid: hub angle θ (response)", **RESPONSE_STYLE),
            Line2D([], [], color="0.3", label="dashed: its command θ_ref", **COMMAND_STYLE)]


@styled
def hub_angles_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                      caption: str, show_reference: bool = True) -> Optional[FigureRecord]:
    """Each run's hub angles (wide, pale, solid) and, with show_reference, its command theta_ref_i
    (thin, dashed, in the same colour: the shaped command for a shaped run)."""
    runs = [run for run in runs if run.column("t") is not None and run.link_count > 0]
    links = link_count(runs)
    if not runs or links == 0:
        return None
    lags = [run for run in runs if show_reference and run.column("theta_ref_1") is not None]
    heights = [2.6] * links + ([1.9] if lags else [])
    many = len(runs) > MANY_RUNS  # legends beside the panels rather than over the curves
    fig, axes = subplots(len(heights), 1, figsize=(11.5 if many else 8, sum(heights) + 0.6),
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
        plot_series(ax, [(run, t, np.degrees(y)) for run, t, y in theta if y is not None],
                    style=response_style)
        commands = False
        for run in runs:
            reference = run.column(f"theta_ref_{i + 1}")
            if show_reference and reference is not None:
                ax.plot(run.column("t"), np.degrees(reference), color=run_colour(run),
                        zorder=4, **COMMAND_STYLE)
                commands = True
        handles, _ = ax.get_legend_handles_labels()
        handles += command_style_key() if commands else []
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
    return save(fig, folder, study.name, name, title, caption)


@styled
def tip_deflections_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                           caption: str) -> Optional[FigureRecord]:
    """One panel per link: each run's tip deflection, with a zoom when runs diverged early."""
    runs = [run for run in runs if run.column("t") is not None
            and run.column("tip_deflection_1") is not None]
    links = link_count(runs)
    if not runs or links == 0:
        return None
    fig, axes, zooms = time_panels(runs, links)
    many = len(runs) > MANY_RUNS
    for i in range(links):
        for ax in (axes[i], zooms[i]):
            if ax is not None:
                draw_deflection(ax, runs, i)
                ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
        axes[i].set_title(f"Tip deflection of link {i + 1}")
        if i == 0 or not many:
            time_legend(axes[i], zooms[i] is not None or many)
    finish_zooms(axes, zooms)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, name, title, caption)


@styled
def tip_path_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                    caption: str) -> Optional[FigureRecord]:
    """Left: the tip in the plane. Right, top: its distance to the desired path; right, bottom:
    the time-aligned error |p(t) - p_ref(t)|, which also counts any delay along the path."""
    runs = [run for run in runs if run.column("x") is not None]
    if not runs:
        return None
    many = len(runs) > MANY_RUNS
    fig = new_figure((13, 6.6 + (0.22 * ((len(runs) + 2) // 2) if many else 0)))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.05, 1])
    left = fig.add_subplot(grid[:, 0])
    top = fig.add_subplot(grid[0, 1])
    bottom = fig.add_subplot(grid[1, 1], sharex=top)
    draw_path(left, runs)
    left.set_title("Tip path in the plane")
    if many:  # below the path, for every panel
        left.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=8)
    else:
        left.legend(loc="best")
    if draw_error_to_path(top, runs):
        top.set_title(PATH_ERROR_TITLE)
        if not many:
            top.legend(loc="best")
        top.set_xlabel("")
    else:
        top.set_visible(False)
    if draw_tracking_error(bottom, runs):
        bottom.set_title(TIME_ALIGNED_TITLE)
    else:
        bottom.set_visible(False)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, name, title, caption)


@styled
def torques_figure(study: Study, runs: Sequence[Run], folder: str, name: str, title: str,
                   caption: str) -> Optional[FigureRecord]:
    """One panel per joint: each run's torque as steps (a sampled controller holds it)."""
    runs = [run for run in runs if run.column("torque_1") is not None]
    links = link_count(runs)
    if not runs or not links:
        return None
    fig, axes, zooms = time_panels(runs, links)
    for i in range(links):
        for ax in (axes[i], zooms[i]):
            if ax is not None:
                plot_series(ax, [(run, run.column("t"), run.column(f"torque_{i + 1}"))
                                 for run in runs if run.column(f"torque_{i + 1}") is not None],
                            drawstyle="steps-post")
                ax.set_ylabel(f"τ{i + 1} [N m]")
        axes[i].set_title(f"Torque of joint {i + 1}")
        time_legend(axes[i], zooms[i] is not None)
    finish_zooms(axes, zooms)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    return save(fig, folder, study.name, name, title, caption)
