"""Result.plot(): one figure to look at a run, hub angles, tip deflections and the tip's path.

Drawn through pyplot in whatever backend the caller's program uses, so that the figure can be
shown (plt.show(), a notebook); without a display pyplot itself falls back to Agg.
"""

from __future__ import annotations

import os
from typing import Optional

import numpy as np


def plot_result(result, path: Optional[str | os.PathLike] = None):
    """Three panels: hub angles with their command (dashed), tip deflections in mm, tip path."""
    import matplotlib.pyplot as plt  # here: importing pyplot settles its backend

    figure, (angles, deflections, tip) = plt.subplots(1, 3, figsize=(13, 3.8),
                                                      layout="constrained")
    t = result.t
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    theta = result.q[:, result._native.joint_indices]
    for i in range(theta.shape[1]):
        colour = colours[i % len(colours)]
        angles.plot(t, np.degrees(theta[:, i]), color=colour, label=f"θ{i + 1}")
        if result.theta_ref is not None:
            angles.plot(t, np.degrees(result.theta_ref[:, i]), color=colour, linestyle="--",
                        linewidth=1.0, label=f"θ{i + 1} command")
        deflections.plot(t, 1e3 * result.tip_deflection[:, i], color=colour,
                         label=f"link {i + 1}")
    angles.set(xlabel="t [s]", ylabel="hub angle [deg]", title="Hub angles")
    angles.legend(fontsize="small")
    deflections.set(xlabel="t [s]", ylabel="tip deflection [mm]", title="Tip deflections")
    deflections.legend(fontsize="small")
    if result.tip_ref is not None:
        tip.plot(result.tip_ref[:, 0], result.tip_ref[:, 1], color="0.5", linestyle="--",
                 label="desired path")
    tip.plot(result.tip[:, 0], result.tip[:, 1], color=colours[0], label="tip")
    tip.plot(result.tip[0, 0], result.tip[0, 1], "o", color=colours[0], label="start")
    tip.set(xlabel="x [m]", ylabel="y [m]", title="Tip path", aspect="equal")
    tip.legend(fontsize="small")
    if not result.complete:
        figure.suptitle(f"incomplete: {result.summary.get('message', '')}", color="C3")
    if path is not None:
        figure.savefig(os.fspath(path), dpi=120)
    return figure
