"""Figures of merit computed from any :class:`flexarm.Result`'s arrays.

``flexarm run`` and the studies compute these as the rows arrive (summary.json); these functions
compute them after the fact from a Result's arrays, so that a run of one's own controller or
command (``fa.simulate``), or a window of a run, can be judged by the same figures. Each takes
the Result (or anything with the same array attributes) and returns numbers in SI units.
:func:`distance_to_polyline`, the distance behind :func:`error_to_path`, is also what the
report's figures draw (flexarm.results.Run.path_error).
"""

from __future__ import annotations

import warnings
from typing import Any, Dict, Optional

import numpy as np

from ._api import FlexarmWarning


def _rows_from(result: Any, start: Optional[float], end: Optional[float]) -> np.ndarray:
    t = np.asarray(result.t)
    mask = np.ones(t.shape, dtype=bool)
    if start is not None:
        mask &= t >= start - 1e-12
    if end is not None:
        mask &= t <= end + 1e-12
    return mask


def peak_tip_deflection(result: Any, start: Optional[float] = None,
                        end: Optional[float] = None) -> np.ndarray:
    """max |u_i(L_i)| per link over the rows (optionally those in [start, end] s), m."""
    rows = _rows_from(result, start, end)
    deflection = np.asarray(result.tip_deflection)[rows]
    return np.abs(deflection).max(axis=0) if len(deflection) else np.full(
        deflection.shape[1], np.nan)


def peak_torque(result: Any, start: Optional[float] = None,
                end: Optional[float] = None) -> np.ndarray:
    """max |tau_i| per joint over the rows (optionally those in [start, end] s), N m."""
    rows = _rows_from(result, start, end)
    torques = np.asarray(result.torques)[rows]
    return np.abs(torques).max(axis=0) if len(torques) else np.full(torques.shape[1], np.nan)


def tracking_error(result: Any) -> np.ndarray:
    """|p(t) - p_ref(t)| at each row, m: the tip against the desired tip at the same time (what a
    shaper's delay adds to). Needs a run that followed a command (``result.tip_ref``)."""
    if result.tip_ref is None:
        raise ValueError("tracking_error: the run followed no command (no tip_ref)")
    return np.hypot(*(np.asarray(result.tip) - np.asarray(result.tip_ref)).T)


def distance_to_polyline(points: np.ndarray, vertices: np.ndarray, block: int = 32,
                         chunk: int = 2048) -> np.ndarray:
    """Distance from each point (rows, 2) to the polyline through `vertices` (m, 2), exactly.

    The chords are grouped in blocks of `block` consecutive chords, each inside a disc; a point is
    measured against the chords of the blocks that can hold its nearest point (those whose disc
    is no farther than the farthest reach of the nearest disc), not against every chord, so that
    a run of 5000 rows against a path of 5000 points takes about 0.1 s rather than 1 s. A
    point that is not finite gives NaN.
    """
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    vertices = np.asarray(vertices, dtype=float).reshape(-1, 2)
    vertices = vertices[np.all(np.isfinite(vertices), axis=1)]
    out = np.full(len(points), np.nan)
    if len(vertices) == 0 or len(points) == 0:
        return out
    keep = np.ones(len(vertices), dtype=bool)
    keep[1:] = np.any(np.diff(vertices, axis=0) != 0.0, axis=1)
    vertices = vertices[keep]
    finite = np.all(np.isfinite(points), axis=1)
    if len(vertices) == 1:
        out[finite] = np.hypot(*(points[finite] - vertices[0]).T)
        return out
    starts, chords = vertices[:-1], np.diff(vertices, axis=0)
    blocks = -(-len(chords) // block)
    padding = blocks * block - len(chords)  # repeat the last chord to fill the last block
    starts = np.concatenate([starts, np.repeat(starts[-1:], padding, axis=0)])
    chords = np.concatenate([chords, np.repeat(chords[-1:], padding, axis=0)])
    starts = starts.reshape(blocks, block, 2)
    chords = chords.reshape(blocks, block, 2)
    lengths2 = np.einsum("bkj,bkj->bk", chords, chords)
    ends = starts + chords
    corners = np.concatenate([starts, ends], axis=1)  # every chord lies in their convex hull
    centres = corners.mean(axis=1)
    radii = np.sqrt(np.einsum("bkj,bkj->bk", corners - centres[:, None],
                              corners - centres[:, None]).max(axis=1))
    indices = np.flatnonzero(finite)
    for first in range(0, len(indices), chunk):
        rows = indices[first:first + chunk]
        p = points[rows]
        to_centre = np.hypot(p[:, None, 0] - centres[None, :, 0],
                             p[:, None, 1] - centres[None, :, 1])
        upper = (to_centre + radii[None]).min(axis=1)  # the path is no farther than this
        pair_point, pair_block = np.nonzero(to_centre - radii[None] <= upper[:, None])
        relative = p[pair_point][:, None, :] - starts[pair_block]
        along = np.clip(np.einsum("pkj,pkj->pk", relative, chords[pair_block])
                        / lengths2[pair_block], 0.0, 1.0)
        gap = relative - along[..., None] * chords[pair_block]
        nearest = np.full(len(rows), np.inf)
        np.minimum.at(nearest, pair_point, np.einsum("pkj,pkj->pk", gap, gap).min(axis=1))
        out[rows] = np.sqrt(nearest)
    return out


def error_to_path(result: Any, path: Any = None, samples: int = 4000) -> np.ndarray:
    """Distance from the tip to the desired path at each row, m (what no delay adds to).

    The path is ``path`` (a :class:`flexarm.Trajectory`, sampled at ``samples`` times) or else
    the polyline through the run's own desired tip points ``result.tip_ref``; a chord of length c
    on a curve of radius R is off it by c^2 / (8 R), 0.2 µm for the paper's semicircle sampled
    every millisecond.
    """
    if path is not None:
        vertices = np.asarray(path.evaluate(np.linspace(0.0, path.duration, samples))["position"])
    elif result.tip_ref is not None:
        vertices = np.asarray(result.tip_ref)
    else:
        raise ValueError("error_to_path: the run followed no path (no tip_ref); give path=")
    return distance_to_polyline(np.asarray(result.tip), vertices)


def residual_motion(result: Any, after: Optional[float] = None) -> Dict[str, Any]:
    """The vibration left once the command is at rest: from ``after`` s (by default when the
    run's command came to rest, summary["trajectory"]["settle_time"]) to the end, the peak
    |u_i(L_i)| per link and the peak distance of the tip from its final desired point (the last
    ``tip_ref``, or the last tip without a command). ``measured`` is False, and the figures NaN,
    when the run ended before ``after``."""
    if after is None:
        trajectory = result.summary.get("trajectory") if isinstance(result.summary, dict) else None
        if not trajectory:
            raise ValueError("residual_motion: the run has no command that comes to rest; give "
                             "after= (s)")
        after = float(trajectory["settle_time"])
    t = np.asarray(result.t)
    rows = t >= after - 1e-12
    links = np.asarray(result.tip_deflection).shape[1]
    if not rows.any() or t[-1] < after - 1e-12:
        return {"measured": False, "from_time": after,
                "max_abs_tip_deflection": np.full(links, np.nan), "max_tip_distance": np.nan}
    target = (np.asarray(result.tip_ref)[-1] if result.tip_ref is not None
              else np.asarray(result.tip)[-1])
    tip = np.asarray(result.tip)[rows]
    return {"measured": True, "from_time": after,
            "max_abs_tip_deflection": np.abs(np.asarray(result.tip_deflection)[rows]).max(axis=0),
            "max_tip_distance": float(np.hypot(*(tip - target).T).max())}


def settling_time(result: Any, tolerance: float, link: Optional[int] = None) -> Optional[float]:
    """The first time from which every later row's |u_i(L_i)| stays within ``tolerance`` m (of
    link ``link``, counted from 0 as everywhere in the Python API, or of every link). None when
    the last row is still outside it (the deflection never settles within the run), and the
    reason is issued as a :class:`FlexarmWarning`."""
    deflection = np.abs(np.asarray(result.tip_deflection))
    if link is not None:
        if not 0 <= link < deflection.shape[1]:
            count = deflection.shape[1]
            raise IndexError(f"link: expected an index from 0 to {count - 1} (links 1 to "
                             f"{count}), got {link}")
        deflection = deflection[:, link:link + 1]
    outside = np.flatnonzero((deflection > tolerance).any(axis=1))
    t = np.asarray(result.t)
    if len(outside) == 0:
        return float(t[0])
    if outside[-1] == len(t) - 1:
        warnings.warn(f"settling_time: the tip deflection is still beyond {tolerance:.6g} m at the "
                      f"last row (t = {float(t[-1]):.6g} s): it does not settle within the run",
                      FlexarmWarning, stacklevel=2)
        return None
    return float(t[outside[-1] + 1])
