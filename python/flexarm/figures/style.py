"""The look of the report's figures: one colour convention, a few line styles, and matplotlib
settings applied only while a figure is drawn and saved (:func:`style`, :func:`styled`), so that
importing flexarm.figures changes nothing for a program that draws figures of its own.

Colours: rigid arm grey, flexible arm unshaped red, shaped blue, feed-forward green, the desired
path black dashed; where several shaped runs share a figure, each shaper has its own colour
(:data:`SHAPER_COLOURS`).
"""

from __future__ import annotations

import contextlib
import functools
from typing import Any, Callable, Dict, Iterator, TypeVar

import matplotlib

RIGID = "#7f7f7f"
UNSHAPED = "#d62728"
SHAPED = "#1f77b4"
FEEDFORWARD = "#2ca02c"
DESIRED = "black"
PAYLOAD_COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"]
#: Runs told apart by colour alone (ColorBrewer's Dark2: PAYLOAD_COLOURS and three more).
RUN_COLOURS = PAYLOAD_COLOURS + ["#e6ab02", "#a6761d", "#1f78b4"]
#: One colour per shaper where several share a figure, in the order of the study's runs: blue
#: first (the shaped colour), never the red of the unshaped run, the grey of the rigid arm or the
#: black of the desired path.
SHAPER_COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#bcbd22",
                  "#17becf", "#393b79", "#e6ab02", "#637939", "#843c39"]
#: Joints told apart where one run's joints share a panel.
JOINT_COLOURS = [UNSHAPED, "#7570b3", "#e6ab02", "#1b9e77"]

#: A hub-angle response is drawn wide and pale so that its command, thin and dashed in the same
#: colour on top of it, shows even where the two coincide.
RESPONSE_STYLE = {"linewidth": 2.6, "alpha": 0.5, "solid_capstyle": "butt"}
COMMAND_STYLE = {"linewidth": 1.0, "linestyle": (0, (4.0, 2.0)), "alpha": 1.0}
#: The dash of a run drawn over another whose curve it nearly hides.
TWIN_DASH = (0, (5, 2))

#: More runs than this on a figure put its legend beside (or below) the panels, once.
MANY_RUNS = 4

#: matplotlib settings of every figure (text sizes for pages of 8 to 17 inch wide figures, a
#: light grid, SVG text kept as text so that it stays searchable).
RC_PARAMS: Dict[str, Any] = {
    "figure.dpi": 100,
    "savefig.dpi": 110,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 8.5,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    "svg.fonttype": "none",
}


@contextlib.contextmanager
def style() -> Iterator[None]:
    """The figures' matplotlib settings for the duration of a ``with`` block (restored after)."""
    with matplotlib.rc_context(RC_PARAMS):
        yield


F = TypeVar("F", bound=Callable[..., Any])


def styled(draw: F) -> F:
    """A figure function that draws and saves under :func:`style` (the settings are read both
    when the axes and texts are made and when the files are written, so the whole call is
    inside)."""

    @functools.wraps(draw)
    def wrapper(*args, **kwargs):
        with style():
            return draw(*args, **kwargs)

    return wrapper  # type: ignore[return-value]
