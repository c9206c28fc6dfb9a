"""The figure of an optimised timing (``flexarm optimize``): each command's residual vibration
across the first-mode band, the optimised timing beside the scenario's command unshaped and
ZV-, ZVD-, ZVDD- and EI-shaped, from optimize.json's ``band_residual``; and the optimised run's
tip distance from the end point against the baseline's. ``python3 -m flexarm.figures.optimize
DIR`` draws DIR/optimize.png and DIR/optimize.svg."""

from __future__ import annotations

import json
import os
import sys
from typing import Dict, List, Optional

import numpy as np

from .draw import FigureRecord, save, subplots
from .style import DESIRED, SHAPER_COLOURS, UNSHAPED, styled

#: How each command of optimize.json is drawn: label, colour, line style.
_COMMANDS = {
    "unshaped": ("unshaped", UNSHAPED, ":"),
    "zv_path": ("ZV", SHAPER_COLOURS[1], "--"), "zv_joint": ("ZV", SHAPER_COLOURS[1], "--"),
    "zvd_path": ("ZVD", SHAPER_COLOURS[2], "--"), "zvd_joint": ("ZVD", SHAPER_COLOURS[2], "--"),
    "zvdd_path": ("ZVDD", SHAPER_COLOURS[0], "-"), "zvdd_joint": ("ZVDD", SHAPER_COLOURS[0], "-"),
    "ei_path": ("EI", SHAPER_COLOURS[3], "-."), "ei_joint": ("EI", SHAPER_COLOURS[3], "-."),
    "optimized": ("optimised timing", DESIRED, "-"),
}


def _read(folder: str) -> Dict:
    with open(os.path.join(folder, "optimize.json"), encoding="utf-8") as source:
        return json.load(source)


def _band_panel(axis, report: Dict, title: str) -> None:
    wide = report["band_residual"]
    ratios = np.asarray(wide["frequency_ratios"], dtype=float)
    for name, values in wide["residual"].items():
        label, colour, dash = _COMMANDS.get(name, (name, "grey", "-"))
        motion = report["commands"].get(name, {}).get("motion_time")
        if motion is not None:
            label = f"{label} ({motion:.2f} s)"
        data = np.array([np.nan if v is None else 1e3 * v for v in values], dtype=float)
        axis.semilogy(ratios, data, dash, color=colour, label=label,
                      linewidth=2.0 if name == "optimized" else 1.2)
    band = report["band"]["frequency_band"]
    axis.axvspan(1.0 - band, 1.0 + band, color="0.9", zorder=0)
    axis.axhline(1e3 * report["max_residual"], color="0.4", linewidth=0.8, linestyle="--")
    axis.set_xlabel("first-mode frequency / nominal")
    axis.set_ylabel("residual tip motion [mm]")
    axis.set_title(title, fontsize="small")
    axis.legend(loc="best", fontsize="x-small")


@styled
def optimize_figure(folder: str, out_folder: Optional[str] = None, name: str = "optimize",
                    study: str = "optimize", title: str = "") -> FigureRecord:
    """The residual across the band of every command of the optimisation in `folder`, saved as
    out_folder/name.png and .svg (out_folder: `folder`)."""
    report = _read(folder)
    fig, axes = subplots(1, 1, figsize=(6.4, 4.4), squeeze=False)
    _band_panel(axes[0][0], report, title or os.path.basename(os.path.normpath(folder)))
    return save(fig, out_folder or folder, study, name, "Residual across the band",
                "Each command's residual tip motion once it rests, on arms whose first "
                "closed-loop mode is scaled from 0.7 to 1.3 times the nominal one (each given "
                "the command designed on the nominal arm); shaded: the band the optimised "
                "timing is held to, dashed: its residual bound. Motion times in the legend.")


@styled
def optimized_figures(study, folder: str) -> List[FigureRecord]:
    """Study 14's figure: one panel per case, each command's residual across the band."""
    table = next((t for t in study.tables if "cases" in t), None)
    if table is None:
        return []
    order = [case for case in table["cases"]
             if os.path.isfile(os.path.join(study.folder, case, "optimize.json"))]
    if not order:
        return []
    labels = {case: row[0] for case, row in zip(table["cases"], table["rows"])}
    fig, axes = subplots(1, len(order), figsize=(4.6 * len(order), 4.4), squeeze=False)
    for axis, case in zip(axes[0], order):
        _band_panel(axis, _read(os.path.join(study.folder, case)), labels.get(case, case))
    return [save(fig, folder, study.name, f"{study.name}_band", "Residual across the band",
                 "Each command's residual tip motion once it rests, on arms whose first "
                 "closed-loop mode is 0.7 to 1.3 times the nominal one, each given the command "
                 "designed on the nominal arm; the shapers act in path space on the tip paths "
                 "and in joint space on the joint move; shaded: the ±10 % band the optimised "
                 "timing is held to, dashed: its bound. Motion times in the legends.")]


def main(argv=None) -> int:
    arguments = list(sys.argv[1:] if argv is None else argv)
    if len(arguments) != 1:
        print("usage: python3 -m flexarm.figures.optimize DIR (a flexarm optimize output folder)",
              file=sys.stderr)
        return 2
    record = optimize_figure(arguments[0])
    print(f"flexarm.figures.optimize: wrote {record.svg}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
