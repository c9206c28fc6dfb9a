"""The paper beside flexarm: its numbers (scenarios/paper_values.yaml) joined to the studies'
tables, and the section on where they differ (its words in scenarios/report/paper_comparison.yaml,
its numbers computed here from the studies' study.json).

The paper's numbers are evidence to set beside flexarm's, never targets: nothing here feeds back
into a model or a scenario.
"""

from __future__ import annotations

import math
import os
import string
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

import yaml

from .. import _flexarm

NAN = float("nan")


@dataclass
class PaperValues:
    """scenarios/paper_values.yaml: Table 1 and the paper's figures by study/run and figure."""

    points: List[str] = field(default_factory=list)
    shaper_damping_ratio: Optional[float] = None
    frequencies: List[Dict[str, Any]] = field(default_factory=list)  # payload_g, hz, change_percent
    time_delay_s: Optional[float] = None
    runs: Dict[str, Dict[str, Any]] = field(default_factory=dict)

    def figure(self, study: str, run: str, name: str) -> Any:
        """The paper's value of a figure of a run (a number or words), or None."""
        return self.runs.get(f"{study}/{run}", {}).get(name)

    def frequencies_for(self, payload_g: float) -> Optional[Dict[str, Any]]:
        for row in self.frequencies:
            if float(row["payload_g"]) == float(payload_g):
                return row
        return None


class PaperNumber(str):
    """A number of the paper as it prints it ("5.2140" keeps its last zero), usable as a float."""

    def __float__(self) -> float:
        return float(str(self))


def _printed(node: Any) -> Any:
    """The YAML read as text (BaseLoader), each scalar that is a number kept as the paper's digits."""
    if isinstance(node, dict):
        return {key: _printed(value) for key, value in node.items()}
    if isinstance(node, list):
        return [_printed(value) for value in node]
    try:
        float(node)
        return PaperNumber(node)
    except (TypeError, ValueError):
        return node


def load_paper_values(path: str) -> PaperValues:
    """Reads the paper's values, keeping its digits; an absent file gives none."""
    if not os.path.isfile(path):
        return PaperValues()
    with open(path, encoding="utf-8") as stream:
        data = _printed(yaml.load(stream, Loader=yaml.BaseLoader) or {})
    table1 = data.get("frequencies") or {}
    damping = table1.get("shaper_damping_ratio")
    delay = data.get("time_delay_s")
    rows = [{"payload_g": float(row["payload_g"]), "hz": row["hz"],
             "change_percent": row["change_percent"]} for row in table1.get("rows") or []]
    return PaperValues(points=list(table1.get("points") or []),
                       shaper_damping_ratio=float(damping) if damping is not None else None,
                       frequencies=rows,
                       time_delay_s=float(delay) if delay is not None else None,
                       runs={key: dict(value or {}) for key, value in
                             (data.get("runs") or {}).items()})


def as_printed(value: Any) -> Any:
    """The paper's figure as it prints it: its own digits, or its words."""
    return None if value is None else str(value)


# ---- The paper's columns beside flexarm's ------------------------------------------------------

def with_paper_columns(study_name: str, table: Dict[str, Any], run_names: Sequence[str],
                       paper: PaperValues) -> Dict[str, Any]:
    """A runs table with a "paper" column after each figure the paper gives for any of its runs
    (the paper's printed value, or nothing)."""
    figures = table.get("figures")
    if not figures:
        return table
    columns, paper_after = [], []
    for k, name in enumerate(figures):
        columns.append(table["columns"][k])
        given = name is not None and any(paper.figure(study_name, run, name) is not None
                                         for run in run_names)
        paper_after.append(given)
        if given:
            columns.append("paper")
    rows = []
    for run, row in zip(run_names, table["rows"]):
        cells = []
        for k, value in enumerate(row):
            cells.append(value)
            if paper_after[k]:
                cells.append(as_printed(paper.figure(study_name, run, figures[k])))
        rows.append(cells)
    return dict(table, columns=columns, rows=rows)


def with_table1(table: Dict[str, Any], points: Sequence[str], paper: PaperValues
                ) -> Dict[str, Any]:
    """The frequency study's table with Table 1 beside each frequency and each change from P1,
    when the paper has the same points."""
    if not paper.frequencies or list(paper.points) != list(points):
        return table
    columns = [table["columns"][0]]
    for k, point in enumerate(points):
        columns += [f"{point} [Hz]", "paper"]
        if k > 0:
            columns += [f"{point} vs {points[0]} [%]", "paper"]
    rows = []
    for row in table["rows"]:
        table1 = paper.frequencies_for(row[0])
        cells, position = [row[0]], 1
        for k in range(len(points)):
            cells.append(row[position])
            cells.append(as_printed(table1["hz"][k]) if table1 else None)
            position += 1
            if k > 0:
                cells.append(row[position])
                cells.append(as_printed(table1["change_percent"][k - 1]) if table1 else None)
                position += 1
        rows.append(cells)
    return dict(table, columns=columns, rows=rows)


# ---- The comparison ----------------------------------------------------------------------------

class _Figures(string.Formatter):
    """Fills a template: a number that was not measured (NaN or None) shows as a dash."""

    def format_field(self, value: Any, format_spec: str) -> str:
        if value is None or (isinstance(value, float) and not math.isfinite(value)):
            return "—"
        return super().format_field(value, format_spec)


def _fill(template: str, **values: Any) -> str:
    return _Figures().format(" ".join(str(template).split()), **values)


def _number(value: Any) -> float:
    if isinstance(value, PaperNumber):
        return float(value)
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else NAN


def _cell(value: float) -> Optional[float]:
    return value if math.isfinite(value) else None


class _Runs:
    """The summaries of the runs, by "study/run"."""

    def __init__(self, summaries: Dict[str, Dict[str, Any]]):
        self.summaries = summaries

    def figure(self, run: str, *path: str) -> float:
        node: Any = self.summaries.get(run)
        for key in path:
            if not isinstance(node, dict) or key not in node:
                return NAN
            node = node[key]
        return _number(node)

    def segment(self, run: str, k: int, key: str) -> float:
        segments = ((self.summaries.get(run) or {}).get("tracking") or {}).get("segments") or []
        return _number(segments[k].get(key)) if k < len(segments) else NAN

    def peak(self, run: str, link: int) -> float:
        peaks = (self.summaries.get(run) or {}).get("max_abs_tip_deflection") or []
        return _number(peaks[link]) if link < len(peaks) else NAN


def convexity_ratio(f0: float, f25: float, f100: float) -> float:
    """R = [1/f²(100 g) − 1/f²(0)] / [1/f²(25 g) − 1/f²(0)]: at least 4 when the payload only adds
    mass (1/ω₁² is the largest of functions affine in the payload mass, so convex in it)."""
    inverse = [1.0 / (f * f) if math.isfinite(f) and f > 0 else NAN for f in (f0, f25, f100)]
    return (inverse[2] - inverse[0]) / (inverse[1] - inverse[0])


def frequencies_by_payload(table: Optional[Dict[str, Any]], points: Sequence[str]
                           ) -> Dict[float, List[float]]:
    """flexarm's first closed-loop frequency at each point, by payload in g, from the frequency
    study's first table."""
    if not table:
        return {}
    columns = list(table["columns"])
    positions = [columns.index(f"{point} [Hz]") for point in points if f"{point} [Hz]" in columns]
    return {float(row[0]): [_number(row[k]) for k in positions] for row in table["rows"]}


def comparison_section(words: Dict[str, Any], summaries: Dict[str, Dict[str, Any]],
                       frequency_table: Optional[Dict[str, Any]], paper: PaperValues
                       ) -> Dict[str, Any]:
    """The section on the paper: its title, text and tables (title, columns, rows, note)."""
    runs = _Runs(summaries)
    points = list(paper.points)
    ours = frequencies_by_payload(frequency_table, points)
    tables = []

    # 1. The frequencies, and the ω/π reading.
    spec = words["frequencies"]
    rows, ratios, halved = [], [], {}
    for row in paper.frequencies:
        payload = float(row["payload_g"])
        for k, printed in enumerate(row["hz"][:len(points)]):
            hz = float(printed)
            flexarm = ours.get(payload, [])[k] if k < len(ours.get(payload, [])) else NAN
            ratio = hz / flexarm if math.isfinite(flexarm) and flexarm > 0 else NAN
            difference = 100.0 * (flexarm - 0.5 * hz) / (0.5 * hz)
            if math.isfinite(ratio):
                ratios.append(ratio)
                halved[payload] = max(halved.get(payload, 0.0), abs(difference))
            rows.append([payload, points[k], _cell(flexarm), float(hz), _cell(ratio), 0.5 * hz,
                         _cell(difference)])
    if ratios:
        loaded = "".join(_fill(spec["loaded"], payload=payload, largest=largest)
                         for payload, largest in sorted(halved.items()) if payload > 0)
        note = _fill(spec["note"], lowest=min(ratios), highest=max(ratios),
                     unloaded=halved.get(0.0, NAN), loaded=loaded)
    else:
        note = spec["missing"]
    tables.append({"title": spec["title"], "columns": spec["columns"], "rows": rows,
                   "note": note})

    # 2. The time delay.
    spec = words["delay"]
    damping = paper.shaper_damping_ratio if paper.shaper_damping_ratio is not None else 0.025
    unloaded = paper.frequencies_for(0.0)
    p1 = float(unloaded["hz"][0]) if unloaded else NAN
    p3 = float(unloaded["hz"][2]) if unloaded and len(unloaded["hz"]) > 2 else NAN
    first = (_flexarm.design_shaper("zvdd", p1, damping).length if math.isfinite(p1) else NAN)
    second = (_flexarm.design_shaper("zvdd", p3, damping).length if math.isfinite(p3) else NAN)
    reproduced = runs.figure("paper_shaper/papers_zvdd", "shaper", "added_motion_time")
    tuned = runs.figure("semicircle/flexible_zvdd", "shaper", "added_motion_time")
    values = [first, second, first + second,
              paper.time_delay_s if paper.time_delay_s is not None else NAN, reproduced, tuned]
    labels = [_fill(label, p1=p1, p3=p3, damping=damping) for label in spec["rows"]]
    tables.append({"title": spec["title"], "columns": spec["columns"],
                   "rows": [[label, _cell(value)] for label, value in zip(labels, values)],
                   "note": _fill(spec["note"], first=first, second=second, total=first + second,
                                 reproduced=reproduced,
                                 tuned_length=runs.figure("semicircle/flexible_zvdd", "shaper",
                                                          "length_s"),
                                 tuned_frequency=runs.figure("semicircle/flexible_zvdd", "shaper",
                                                             "frequency_hz"))})

    # 3. The payload trend.
    spec = words["convexity"]
    table1 = [paper.frequencies_for(g) for g in (0.0, 25.0, 100.0)]
    rows, smallest_ours, largest_paper = [], math.inf, 0.0
    for k, point in enumerate(points):
        flexarm = convexity_ratio(*[ours.get(g, [NAN] * len(points))[k] if k < len(
            ours.get(g, [])) else NAN for g in (0.0, 25.0, 100.0)])
        theirs = (convexity_ratio(*[float(t["hz"][k]) for t in table1])
                  if all(table1) else NAN)
        if math.isfinite(flexarm):
            smallest_ours = min(smallest_ours, flexarm)
        if math.isfinite(theirs):
            largest_paper = max(largest_paper, theirs)
        rows.append([point, _cell(flexarm), _cell(theirs)])
    tables.append({"title": spec["title"], "columns": spec["columns"], "rows": rows,
                   "note": _fill(spec["note"], smallest_ours=smallest_ours,
                                 largest_paper=largest_paper)})

    # 4. Arms that vibrate at the paper's frequencies.
    spec = words["arms"]
    paper_unshaped = _number(paper.figure("semicircle", "flexible", "max_abs_tip_deflection_1"))
    paper_shaped = _number(paper.figure("semicircle", "flexible_zvdd", "max_abs_tip_deflection_1"))
    papers = _fill(spec["papers"], unshaped=paper_unshaped, shaped=paper_shaped)
    rows = [[label, _cell(runs.figure(shaped, "shaper", "frequency_hz")),
             _cell(1e3 * runs.peak(unshaped, 0)), _cell(1e3 * runs.peak(shaped, 0)), papers]
            for label, unshaped, shaped in spec["rows"]]
    stated = 1e3 * runs.peak("semicircle/flexible", 0)
    tables.append({"title": spec["title"], "columns": spec["columns"], "rows": rows,
                   "note": _fill(spec["note"],
                                 calibrated=1e3 * runs.peak("calibrated/calibrated", 0),
                                 papers=paper_unshaped, stated=stated,
                                 more=100.0 * (stated / paper_unshaped - 1.0))})

    # 5. Why shaping does not cut flexarm's error to the path.
    spec = words["shaping"]
    rows = [[label,
             _cell(1e3 * runs.segment(run, 0, "max_error_to_path")),
             _cell(1e3 * runs.segment(run, 0, "max_error_to_command")),
             _cell(1e3 * runs.segment(run, 0, "command_max_deviation_from_path")),
             _cell(1e3 * runs.figure(run, "residual", "max_tip_distance")),
             _cell(runs.figure(run, "shaper", "added_motion_time"))]
            for label, run in spec["rows"]]
    unshaped = runs.segment("semicircle/flexible", 0, "max_error_to_command")
    shaped = runs.segment("semicircle/flexible_zvdd", 0, "max_error_to_command")
    tables.append({"title": spec["title"], "columns": spec["columns"], "rows": rows,
                   "note": _fill(
                       spec["note"],
                       cut=1e3 * runs.segment("semicircle/flexible_zvdd", 0,
                                              "command_max_deviation_from_path"),
                       unshaped=1e3 * unshaped, shaped=1e3 * shaped,
                       fall=100.0 * (1.0 - shaped / unshaped),
                       paper_cut=1e3 * runs.segment("paper_shaper/papers_zvdd", 0,
                                                    "command_max_deviation_from_path"),
                       paper_residual=1e3 * runs.figure("paper_shaper/papers_zvdd", "residual",
                                                        "max_tip_distance"),
                       tuned_residual=1e3 * runs.figure("semicircle/flexible_zvdd", "residual",
                                                        "max_tip_distance"))})

    # What is left unexplained.
    spec = words["open"]
    trend = convexity_ratio(*[float(t["hz"][0]) if t else NAN for t in table1]) if table1 else NAN
    repeated_0g = _number(paper.figure("payloads", "flexible_zvdd_0g", "max_abs_tip_deflection_2"))
    repeated_25g = _number(paper.figure("payloads", "flexible_zvdd_25g",
                                        "max_abs_tip_deflection_2"))
    their_peak = paper_unshaped
    our_peak = stated
    label, ours_text, why = spec["trend"]
    rows = [[label, _cell(trend), ours_text, " ".join(why.split())]]
    label, why = spec["repeated"]
    rows.append([label, _cell(repeated_25g),
                 _cell(1e3 * runs.peak("payloads/flexible_zvdd_25g", 1)),
                 _fill(why, repeated=repeated_0g)])
    label, why = spec["peak"]
    rows.append([label, _cell(their_peak), _cell(our_peak),
                 _fill(why, difference=100.0 * abs(our_peak / their_peak - 1.0))])
    for entry in spec["words"]:
        rows.append([" ".join(str(cell).split()) for cell in entry])
    tables.append({"title": spec["title"], "columns": spec["columns"], "rows": rows})
    return {"name": words["name"], "title": words["title"],
            "text": " ".join(words["text"].split()), "kind": "comparison", "runs": [],
            "tables": tables}
