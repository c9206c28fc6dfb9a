"""The figures of a study without a function of its own (and of one ``flexarm run``): hub angles,
tip deflections and the tip's path, one set per desired path when its runs follow several, each
run in its own colour."""

from __future__ import annotations

from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..results import Run, Study
from .draw import FigureRecord, run_colour, run_styles
from .panels import (HUB_ANGLES_CAPTION, TRACKING_CAPTION, hub_angles_figure,
                     tip_deflections_figure, tip_path_figure)
from .style import DESIRED, RIGID, RUN_COLOURS, SHAPER_COLOURS, UNSHAPED


def _path_key(run: Run) -> Optional[Tuple[float, ...]]:
    """What tells a desired path from another: its start, end and length, to the millimetre."""
    x, y = run.column("x_ref"), run.column("y_ref")
    if x is None or y is None or len(x) == 0:
        return None
    length = float(np.sum(np.hypot(np.diff(x), np.diff(y))))
    return tuple(round(v, 3) for v in (x[0], y[0], x[-1], y[-1], length))


def path_groups(runs: Sequence[Run]) -> List[Tuple[str, List[Run]]]:
    """The runs grouped by the desired path they follow (in the order they come), each group
    named by what its runs' labels share before a comma ("semicircle" of "semicircle, unshaped")
    or "path k". One group (named "") when they all follow the same path or none has one."""
    groups: Dict[Optional[Tuple[float, ...]], List[Run]] = {}
    for run in runs:
        groups.setdefault(_path_key(run), []).append(run)
    if len(groups) <= 1:
        return [("", list(runs))]
    named = []
    for k, group in enumerate(groups.values()):
        heads = {run.label.split(",")[0].strip() for run in group}
        named.append((heads.pop() if len(heads) == 1 else f"path {k + 1}", group))
    return named


def distinct_colours(runs: Sequence[Run]) -> Dict[str, str]:
    """run name -> colour for the runs that would share one (run_colour): the first run of each
    colour keeps it (rigid grey, unshaped red, shaped blue), the others get SHAPER_COLOURS that no
    run uses."""
    used: List[str] = []
    out: Dict[str, str] = {}
    spare = [c for c in SHAPER_COLOURS + RUN_COLOURS if c not in (UNSHAPED, RIGID, DESIRED)]
    for run in runs:
        colour = run_colour(run)
        if colour in used:
            colour = next((c for c in spare if c not in used and c not in
                           (run_colour(r) for r in runs)), colour)
            out[run.name] = colour
        used.append(colour)
    return out


def _file_suffix(group_name: str) -> str:
    """"_bs1" of "BS1": the group's name as a file stem's tail ("" for the only group)."""
    if not group_name:
        return ""
    return "_" + "".join(c if c.isalnum() else "_" for c in group_name.lower()).strip("_")


def generic_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Hub angles, tip deflections and the tip path of a study this package does not know: one set
    per desired path when its runs follow several, each run in its own colour."""
    records: List[Optional[FigureRecord]] = []
    for group_name, runs in path_groups(study.runs_with_data()):
        stem = f"{study.name}{_file_suffix(group_name)}"
        heading = study.title if not group_name else f"{study.title} ({group_name})"
        with run_styles(distinct_colours(runs)):
            commands = any(run.column("theta_ref_1") is not None for run in runs)
            records += [
                hub_angles_figure(study, runs, folder, f"{stem}_hub_angles",
                                  f"{heading}: hub angles", "Hub angles of every run."
                                  + (" " + HUB_ANGLES_CAPTION if commands else "")),
                tip_deflections_figure(study, runs, folder, f"{stem}_tip_deflections",
                                       f"{heading}: tip deflections",
                                       "Tip deflections of every run."),
            ]
            if any(run.column("x_ref") is not None for run in runs):
                records.append(tip_path_figure(study, runs, folder, f"{stem}_tip_path",
                                               f"{heading}: tip path", "Left: the tip against "
                                               "the desired path. " + TRACKING_CAPTION))
    return [record for record in records if record]
