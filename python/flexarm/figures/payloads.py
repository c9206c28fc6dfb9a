"""Study 3, payloads: one column per payload, the tip's path with its two errors on one scale per
row, and the tip deflections, shaped and unshaped."""

from __future__ import annotations

import math
from typing import List

from ..results import Study
from .draw import (FigureRecord, link_count, mark_motion_end, plot_series, runs_by_payload, save,
                   subplots)
from .paths import draw_error_to_path, draw_path, draw_tracking_error
from .style import styled


def _payload_name(payload: float) -> str:
    return "payload ?" if math.isnan(payload) else f"payload {payload * 1e3:g} g"


@styled
def payloads_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = [run for run in study.runs_with_data() if run.column("x") is not None]
    if not runs:
        return []
    groups = runs_by_payload(runs)
    columns = len(groups)
    records = []
    fig, axes = subplots(3, columns, figsize=(4.6 * columns, 11.4), squeeze=False,
                         gridspec_kw={"height_ratios": [1.25, 1, 1]})
    for k, (payload, group) in enumerate(groups.items()):
        name = _payload_name(payload)
        draw_path(axes[0, k], group)
        axes[0, k].set_title(f"Tip path, {name}")
        axes[0, k].legend(loc="best", fontsize=7.5)
        if draw_error_to_path(axes[1, k], group):
            axes[1, k].set_title(f"Distance to the path, {name}")
            axes[1, k].legend(loc="best", fontsize=7.5)
        if draw_tracking_error(axes[2, k], group):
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
    records.append(save(fig, folder, study.name, "payloads_tip_path",
                        "Payloads: tip path, shaped and unshaped",
                        "One column per payload. Top: the tip in the plane. Middle: its "
                        "distance from the desired path, which a delay along the path does not "
                        "change. Bottom: the time-aligned error against the desired point at "
                        "the same instant, which includes the shaper's delay."))
    links = link_count(runs)
    if links:
        fig, axes = subplots(links, columns, figsize=(4.6 * columns, 2.8 * links + 0.6),
                             sharex=True, squeeze=False)
        for k, (payload, group) in enumerate(groups.items()):
            name = _payload_name(payload)
            for i in range(links):
                ax = axes[i, k]
                column = f"tip_deflection_{i + 1}"
                plot_series(ax, [(run, run.column("t"), 1e3 * run.column(column))
                                 for run in group if run.column(column) is not None])
                ax.set_title(f"Link {i + 1}, {name}")
                ax.set_ylabel(f"u{i + 1}(L{i + 1}) [mm]")
                mark_motion_end(ax, group)
                ax.legend(loc="best", fontsize=7.5)
            axes[-1, k].set_xlabel("t [s]")
        fig.suptitle("Payloads: tip deflections, shaped and unshaped", fontsize=12)
        fig.tight_layout()
        records.append(save(fig, folder, study.name, "payloads_tip_deflections",
                            "Payloads: tip deflections",
                            "Tip deflection of each link for each payload, with and without "
                            "shaping."))
    return records
