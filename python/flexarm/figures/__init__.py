"""Figures of the studies of ``flexarm reproduce``, drawn from the runs on disk.

Each study has a function (one module per study) that draws its figures and returns
:class:`FigureRecord` entries; every figure is saved as PNG and SVG. :func:`study_figures` picks
the study's function from :data:`STUDY_FIGURES`, or :func:`generic_figures` for a study without
one. A run or a column that is missing is left out of the figure (and a figure with nothing to
draw is not made), so figures can be drawn from a partial output.

The figures are made on Agg's canvas outside pyplot and drawn under the package's matplotlib
settings (:func:`style`) only while they are made: importing the package selects no backend and
changes no setting. The colours follow one convention throughout (:mod:`.style`).

Modules: :mod:`.style` (colours, line styles, settings), :mod:`.draw` (saving, run colours,
curves that keep a diverged run off the scale, time panels), :mod:`.paths` (the tip against the
desired path and its errors), :mod:`.panels` (the figures several studies share),
:mod:`.rigid_chain` (the free fall's rigid reference), and one module per study.
"""

from __future__ import annotations

from typing import Callable, Dict, List

from ..results import Study
from .beyond import beyond_figures
from .bsplines import bsplines_figures, tightest_bend
from .controllers import controllers_figures
from .fit import calibration_figures, fit_figure
from .optimize import optimize_figure, optimized_figures
from .draw import (FigureRecord, coinciding_runs, early_divergence, motion_end, run_colour,
                   run_dash_override, run_style, run_style_override, run_styles)
from .free_fall import energy_error, free_fall_figures, run_velocities
from .frequencies import frequencies_figures, point_times, segment_ends, study_definition
from .generic import distinct_colours, generic_figures, path_groups
from .panels import (HUB_ANGLES_CAPTION, TRACKING_CAPTION, hub_angles_figure,
                     tip_deflections_figure, tip_path_figure, torques_figure)
from .paths import PATH_ERROR_TITLE, TIME_ALIGNED_TITLE, tip_error
from .payloads import payloads_figures
from .rigid_chain import RigidChain, rigid_reference
from .sampling import sampling_figures
from .semicircle import semicircle_figures
from .shapers import (shaper_colours, shaper_runs_figure, shaper_sensitivity_figure,
                      shaper_tip_deflections_figure, shapers_figures)
from .style import (DESIRED, FEEDFORWARD, JOINT_COLOURS, PAYLOAD_COLOURS, RIGID, RUN_COLOURS,
                    SHAPED, SHAPER_COLOURS, UNSHAPED, style, styled)

#: The studies with figures of their own: study name -> function(study, folder).
STUDY_FIGURES: Dict[str, Callable[[Study, str], List[FigureRecord]]] = {
    "free_fall": free_fall_figures,
    "semicircle": semicircle_figures,
    "payloads": payloads_figures,
    "frequencies": frequencies_figures,
    "bsplines": bsplines_figures,
    "shapers": shapers_figures,
    "sampling": sampling_figures,
    "controllers": controllers_figures,
    "beyond": beyond_figures,
    "calibration": calibration_figures,
    "optimized": optimized_figures,
}


def study_figures(study: Study, folder: str) -> List[FigureRecord]:
    """Draws the figures of one study into `folder` (the study's own function, or hub angles,
    tip deflections and tip path for a study this package does not know; none for a comparison
    study, which has text and tables only)."""
    if study.kind == "comparison":
        return []
    draw = STUDY_FIGURES.get(study.name, generic_figures)
    return draw(study, folder)


__all__ = [
    "STUDY_FIGURES", "study_figures", "FigureRecord", "generic_figures",
    "beyond_figures", "bsplines_figures", "controllers_figures", "free_fall_figures",
    "frequencies_figures", "payloads_figures", "sampling_figures", "semicircle_figures",
    "shapers_figures",
    "hub_angles_figure", "tip_deflections_figure", "tip_path_figure", "torques_figure",
    "shaper_sensitivity_figure", "shaper_runs_figure", "shaper_tip_deflections_figure",
    "HUB_ANGLES_CAPTION", "TRACKING_CAPTION", "PATH_ERROR_TITLE", "TIME_ALIGNED_TITLE",
    "RigidChain", "rigid_reference", "energy_error", "run_velocities",
    "point_times", "segment_ends", "study_definition", "tightest_bend", "path_groups",
    "distinct_colours", "shaper_colours", "coinciding_runs", "early_divergence", "motion_end",
    "tip_error", "run_colour", "run_style", "run_styles", "run_style_override",
    "run_dash_override",
    "style", "styled", "DESIRED", "FEEDFORWARD", "JOINT_COLOURS", "PAYLOAD_COLOURS", "RIGID",
    "RUN_COLOURS", "SHAPED", "SHAPER_COLOURS", "UNSHAPED",
]
