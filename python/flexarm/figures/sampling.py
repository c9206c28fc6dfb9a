"""Study 7, sampled control: a digital PD with zero-order hold against the continuous one, each
run in its own colour (they are all "flexible"), a run that diverged kept off the scale."""

from __future__ import annotations

from typing import List

from ..results import Study
from .draw import FigureRecord, coinciding_runs, early_divergence, run_styles, twins_note
from .panels import TRACKING_CAPTION, tip_deflections_figure, tip_path_figure, torques_figure
from .style import RUN_COLOURS, TWIN_DASH


def sampling_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    colours = {run.name: RUN_COLOURS[k % len(RUN_COLOURS)] for k, run in enumerate(runs)}
    twins = coinciding_runs([runs])
    diverged = [run for run in runs if run.diverged]
    note = (" The axes are fitted to the runs that completed; a run that diverged is drawn until "
            "it leaves them, and × marks where it stopped (its legend says when)"
            + ("; the narrow panels zoom on the first milliseconds." if early_divergence(runs)
               else ".") if diverged else "") + twins_note(twins, runs)
    with run_styles(colours, {name: TWIN_DASH for name in twins}):
        records = [
            tip_deflections_figure(study, runs, folder, "sampling_tip_deflections",
                                   "Sampling: tip deflections, continuous and sampled control",
                                   "A digital PD controller with zero-order hold against the "
                                   "continuous one." + note),
            tip_path_figure(study, runs, folder, "sampling_tip_path",
                            "Sampling: tip path and tracking error",
                            "Left: the tip in the plane, for each controller. " + TRACKING_CAPTION
                            + note),
            torques_figure(study, runs, folder, "sampling_torques", "Sampling: joint torques",
                           "Joint torques: the zero-order hold makes them staircases." + note),
        ]
    return [record for record in records if record]
