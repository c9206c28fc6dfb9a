"""Study 2, the paper's semicircle: hub angles, tip deflections and the tip's path of the rigid
arm and of the flexible arm, unshaped and ZVDD-shaped."""

from __future__ import annotations

from typing import List

from ..results import Study
from .draw import FigureRecord
from .panels import (HUB_ANGLES_CAPTION, TRACKING_CAPTION, hub_angles_figure,
                     tip_deflections_figure, tip_path_figure)


def semicircle_figures(study: Study, folder: str) -> List[FigureRecord]:
    runs = study.runs_with_data()
    flexible = [run for run in runs if not run.rigid]
    records = [
        hub_angles_figure(study, flexible or runs, folder, "semicircle_hub_angles",
                          "Semicircle: hub angles, shaped and unshaped",
                          "Hub angles of the flexible arm following the semicircle, unshaped "
                          "(red) and ZVDD-shaped (blue). " + HUB_ANGLES_CAPTION),
        tip_deflections_figure(study, runs, folder, "semicircle_tip_deflections",
                               "Semicircle: tip deflection of each link",
                               "Tip deflections during and after the motion; the dotted line "
                               "marks the end of the commanded motion, after which an unshaped "
                               "command leaves the arm vibrating."),
        tip_path_figure(study, runs, folder, "semicircle_tip_path",
                        "Semicircle: tip path against the desired path",
                        "Left: the tip in the plane. " + TRACKING_CAPTION + " The shaped "
                        "command trades a delay for much less vibration."),
    ]
    return [record for record in records if record]
