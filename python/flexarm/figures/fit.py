"""The figure of a calibration (``flexarm fit``): each measured column against the fitted run,
with the residual beneath. ``python3 -m flexarm.figures.fit DIR`` draws DIR/fit.png and
DIR/fit.svg from DIR/fit.json (which names the measured data), DIR/timeseries.csv (the fitted
run) and the data file."""

from __future__ import annotations

import json
import os
import sys
from typing import Dict, List, Optional

import numpy as np

from .draw import FigureRecord, save, subplots
from .style import DESIRED, SHAPED, styled


def _read_csv(path: str) -> Dict[str, np.ndarray]:
    """The columns of a CSV of numbers with a header line (comments with '#' skipped)."""
    with open(path, encoding="utf-8") as source:
        lines = [line for line in source if line.strip() and not line.lstrip().startswith("#")]
    header = [name.strip() for name in lines[0].split(",")]
    table = np.genfromtxt(lines[1:], delimiter=",", dtype=float, ndmin=2)
    return {name: table[:, k] for k, name in enumerate(header)}


@styled
def fit_figure(folder: str, out_folder: Optional[str] = None, name: str = "fit",
               study: str = "fit") -> Optional[FigureRecord]:
    """Measured (dots) against fitted (line) for every measured column of the fit in `folder`,
    the residual below each, saved as out_folder/name.png and .svg (out_folder: `folder`); None
    when the fit had no time series."""
    with open(os.path.join(folder, "fit.json"), encoding="utf-8") as source:
        report = json.load(source)
    data_path = report.get("data")
    if not data_path or not os.path.isfile(data_path):
        return None
    measured = _read_csv(data_path)
    fitted = _read_csv(os.path.join(folder, "timeseries.csv"))
    columns = [name for name in measured if name != "t" and name in fitted]
    if not columns:
        return None
    fig, axes = subplots(2, len(columns), figsize=(3.2 * len(columns) + 0.8, 4.8),
                         squeeze=False, sharex=True,
                         gridspec_kw={"height_ratios": [3, 1]})
    for k, column in enumerate(columns):
        top, bottom = axes[0][k], axes[1][k]
        top.plot(measured["t"], measured[column], ".", markersize=2, color=DESIRED,
                 label="measured")
        top.plot(fitted["t"], fitted[column], "-", color=SHAPED, linewidth=1.0, label="fitted")
        model = np.interp(measured["t"], fitted["t"], fitted[column])
        bottom.plot(measured["t"], measured[column] - model, ".", markersize=2, color=DESIRED)
        bottom.axhline(0.0, color=SHAPED, linewidth=0.8)
        top.set_title(column)
        bottom.set_xlabel("t [s]")
        if k == 0:
            top.legend(loc="best")
            bottom.set_ylabel("residual")
    parameters = ", ".join(f"{key} = {entry['value']:.5g}" for key, entry in
                           report["parameters"].items())
    fig.suptitle(f"Measured against fitted ({parameters})", fontsize="small")
    return save(fig, out_folder or folder, study, name, "Measured against fitted",
                "Each measured column (dots) and the fitted run (the fitted arm under the "
                "command as run, line); the residual below.")


def calibration_figures(study, folder: str) -> List[FigureRecord]:
    """Study 13's figure: its synthetic experiment's readings against the fitted arm."""
    record = fit_figure(os.path.join(study.folder, "experiment"), folder,
                        f"{study.name}_experiment", study.name)
    return [record] if record is not None else []


def main(argv=None) -> int:
    arguments = list(sys.argv[1:] if argv is None else argv)
    if len(arguments) != 1:
        print("usage: python3 -m flexarm.figures.fit DIR (a flexarm fit output folder)",
              file=sys.stderr)
        return 2
    record = fit_figure(arguments[0])
    if record is None:
        print(f"flexarm.figures.fit: {arguments[0]}: no measured time series to draw",
              file=sys.stderr)
        return 0
    print(f"flexarm.figures.fit: wrote {record.svg}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
