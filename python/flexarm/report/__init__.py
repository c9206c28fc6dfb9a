"""The report a person can read: ``python3 -m flexarm.report DIR``.

From what ``flexarm reproduce -o DIR`` wrote (each study's DIR/<study>/study.json and its runs'
outputs) it writes DIR/report.md and DIR/report.html, one renderer for both (render.py), with the
paper's numbers beside flexarm's and the section on where they differ (paper.py, its words in
scenarios/report/), and, unless told not to, the figures (DIR/figures/*.png, *.svg) and
DIR/animation.gif. The page is self-contained (figures embedded as data URIs). Given the folder of
one ``flexarm run`` (summary.json and timeseries.csv), it writes that run's page: its figures of
merit, warnings and figures. A figure that fails to draw is reported on stderr and in the page, the
others are still drawn, and the exit status is 1.
"""

from __future__ import annotations

import argparse
import datetime
import html
import json
import os
import sys
import traceback
from typing import Any, Dict, List, Optional, Sequence

import yaml

from .._api import data_dir
from ..results import Run, Study, load_studies
from . import paper as paper_section
from .render import Document, Figure, Section, data_uri, format_cell, render, write_atomically
from .web import page_paragraph

__all__ = ["write_report", "write_run_report", "main", "format_cell"]


def _words(name: str) -> Dict[str, Any]:
    """One of the report's word files, scenarios/report/NAME.yaml, from the data folder."""
    with open(os.path.join(data_dir(), "scenarios", "report", f"{name}.yaml"),
              encoding="utf-8") as stream:
        return yaml.safe_load(stream)


def _order(root: str, study: Study) -> float:
    """A study's place: its manifest's (study.json "order"), the comparison last."""
    try:
        with open(os.path.join(root, study.name, "study.json"), encoding="utf-8") as stream:
            return float(json.load(stream).get("order", 1e9))
    except (OSError, ValueError):
        return 1e9


def runs_html(study: Study) -> str:
    if not study.runs:
        return ""
    items = []
    for run in study.runs:
        complete = run.summary.get("complete") if isinstance(run.summary, dict) else None
        state = {True: "complete", False: "INCOMPLETE", None: "no summary"}.get(complete, "?")
        data = "" if run.timeseries is not None else " — no time series found"
        items.append(f"<li><code>{html.escape(run.name)}</code>: {html.escape(run.label)} "
                     f"({state}{data})</li>")
    return ('<details class="runs"><summary>Runs of this study</summary><ul>'
            + "".join(items) + "</ul></details>")


def _figures(records) -> List[Figure]:
    return [Figure(record.name, record.png, record.title, record.caption) for record in records]


def _animation_html(entry: Dict[str, Any]) -> str:
    factor = entry["magnification"]
    how = ("from the modal coordinates and mode shapes" if entry["exact"]
           else "first-mode approximation")
    return (f'<figure id="animation"><img src="{entry["src"]}" alt="animation of the arm">'
            f"<figcaption><strong>Animation.</strong> The arm on the semicircle, unshaped beside "
            f"shaped. Deflections drawn × {factor:g}: the straight arm at the simulated hub angles "
            f"plus {factor:g} times the true arm's deviation from it ({how}); the thin tip trace "
            f'is true to scale. <span class="files">(animation.gif)</span></figcaption></figure>')


def _study_tables(study: Study, paper: paper_section.PaperValues) -> List[Dict[str, Any]]:
    """The study's tables as study.json has them, with the paper's beside its own."""
    tables = [dict(table) for table in study.tables]
    if not tables:
        return tables
    if study.kind == "frequencies":
        points = [column[:-len(" [Hz]")] for column in tables[0]["columns"]
                  if str(column).endswith(" [Hz]")]
        tables[0] = paper_section.with_table1(tables[0], points, paper)
    elif study.kind == "runs":
        tables[0] = paper_section.with_paper_columns(study.name, tables[0],
                                                     [run.name for run in study.runs], paper)
    return tables


def build_document(root: str, figures: bool = True, animation: bool = True,
                   magnification: Optional[float] = None, verbose: bool = True
                   ) -> (Document, int):
    """The reproduction's document, drawing the figures on the way; the number of figures or
    animations that failed."""
    words = _words("report")
    document = Document(title=words["title"], subject=words.get("html_subject", ""),
                        intro=words.get("intro", ""))
    # The section on the paper is computed afresh below, never read back.
    studies = sorted((s for s in load_studies(root) if s.name != "paper_comparison"),
                     key=lambda s: _order(root, s))
    paper = paper_section.load_paper_values(
        os.path.join(data_dir(), "scenarios", "paper_values.yaml"))
    failures = 0
    figure_folder = os.path.join(root, "figures")
    for study in studies:
        section = Section(name=study.name, title=study.title, text=study.text,
                          tables=_study_tables(study, paper),
                          first_table_untitled=study.kind == "runs", outputs=study.name)
        if figures:
            from ..figures import study_figures

            try:
                section.figures = _figures(study_figures(study, figure_folder))
            except Exception as error:  # a bug in one study's figures must not hide the others
                failures += 1
                section.problems.append(
                    f"The figures of this study failed: {type(error).__name__}: {error}")
                traceback.print_exc()
            if verbose:
                print(f"flexarm.report: {study.name}: {len(section.figures)} figures",
                      file=sys.stderr)
        if figures and animation and study.name == "semicircle":
            failures += _add_animation(root, study, section, magnification, verbose)
        section.html_after += runs_html(study)
        document.sections.append(section)
    if studies and (paper.runs or paper.frequencies):
        summaries = {f"{study.name}/{run.name}": run.summary for study in studies
                     for run in study.runs if isinstance(run.summary, dict)}
        frequency = next((s for s in studies if s.kind == "frequencies" and s.tables), None)
        comparison = paper_section.comparison_section(
            _words("paper_comparison"), summaries,
            frequency.tables[0] if frequency is not None else None, paper)
        os.makedirs(os.path.join(root, comparison["name"]), exist_ok=True)
        write_atomically(os.path.join(root, comparison["name"], "study.json"),
                         json.dumps(comparison, indent=2, ensure_ascii=False) + "\n")
        document.sections.append(Section(name=comparison["name"], title=comparison["title"],
                                         text=comparison["text"], tables=comparison["tables"]))
    return document, failures


def _add_animation(root: str, study: Study, section: Section, magnification: Optional[float],
                   verbose: bool) -> int:
    from ..animation import semicircle_animation

    gif = os.path.join(root, "animation.gif")
    try:
        made = semicircle_animation(study, gif, magnification)
    except Exception as error:
        section.problems.append(f"The animation failed: {type(error).__name__}: {error}")
        traceback.print_exc()
        return 1
    if made is not None:
        _, factor, exact = made
        from .render import MAX_EMBEDDED_BYTES

        src = (data_uri(gif, "image/gif") if os.path.getsize(gif) <= MAX_EMBEDDED_BYTES
               else "animation.gif")
        section.html_after += _animation_html({"src": src, "magnification": factor,
                                               "exact": exact})
        if verbose:
            print(f"flexarm.report: animation.gif (deflections x {factor:g})", file=sys.stderr)
    return 0


def _stamp() -> str:
    return datetime.datetime.now().strftime("%Y-%m-%d %H:%M")


def write_report(root: str, figures: bool = True, animation: bool = True,
                 magnification: Optional[float] = None, verbose: bool = True) -> int:
    """Writes report.md and report.html (and the figures and animation) into `root`; returns the
    number of figures or animations that failed."""
    document, failures = build_document(root, figures, animation, magnification, verbose)
    document.intro = "\n\n".join(part for part in (document.intro, page_paragraph(root)) if part)
    paths = render(document, root, _stamp())
    if verbose:
        print(f"flexarm.report: wrote {paths[0]} and {paths[1]}", file=sys.stderr)
    return failures


def is_run_folder(root: str) -> bool:
    """Whether `root` holds one run's outputs (flexarm run -o DIR) rather than a reproduction."""
    return (os.path.isfile(os.path.join(root, "summary.json"))
            and os.path.isfile(os.path.join(root, "timeseries.csv")))


def _millimetres(value) -> object:
    return None if value is None else 1e3 * float(value)


def run_summary_table(summary: Dict) -> Dict:
    """The figures of merit of one run's summary.json, as a report table (null: not measured)."""
    rows: List[List[object]] = [
        ["outcome", "complete" if summary.get("complete") else
         f"stopped: {summary.get('message', '')}"],
        ["simulated to [s]", summary.get("time_reached")],
    ]
    for i, value in enumerate(summary.get("max_abs_tip_deflection") or []):
        rows.append([f"peak tip deflection, link {i + 1} [mm]", _millimetres(value)])
    for i, value in enumerate(summary.get("max_abs_torque") or []):
        rows.append([f"peak torque, joint {i + 1} [N m]", value])
    for i, value in enumerate(summary.get("max_abs_root_moment") or []):
        rows.append([f"peak root moment, link {i + 1} [N m]", value])
    segments = (summary.get("tracking") or {}).get("segments") or []
    for k, segment in enumerate(segments):
        words = f"segment {k + 1} ({segment.get('type', '')})"
        if not segment.get("reached", True):
            rows.append([words, "not reached"])
            continue
        rows.append([f"{words}: max error to the path [mm]",
                     _millimetres(segment.get("max_error_to_path"))])
        rows.append([f"{words}: max error to the command [mm]",
                     _millimetres(segment.get("max_error_to_command"))])
    residual = summary.get("residual") or {}
    if residual:
        rows.append(["residual tip motion after the command rests [mm]",
                     _millimetres(residual.get("max_tip_distance")) if residual.get("measured")
                     else "not measured (the run ends first)"])
    if "settling_time" in summary:
        settling = summary.get("settling") or {}
        rows.append(["settling time [s]", summary["settling_time"]
                     if summary["settling_time"] is not None
                     else f"none: {settling.get('reason', 'the tip does not come to rest')}"])
    shaper = summary.get("shaper") or {}
    if shaper.get("type") not in (None, "none"):
        rows.append([f"shaper {shaper.get('type')}: frequency [Hz], damping",
                     f"{format_cell(shaper.get('frequency_hz'))}, "
                     f"{format_cell(shaper.get('damping_ratio'))}"])
    rows.append(["compute [ms]", _millimetres(summary.get("compute_seconds"))])
    return {"title": "Figures of merit (summary.json)", "columns": ["figure", "value"],
            "rows": rows}


def write_run_report(root: str, verbose: bool = True) -> int:
    """report.md and report.html for one run's folder: its figures of merit, warnings and
    figures."""
    with open(os.path.join(root, "summary.json"), encoding="utf-8") as stream:
        summary = json.load(stream)
    name = os.path.basename(os.path.normpath(os.path.abspath(root))) or "run"
    warnings = summary.get("warnings") or []
    text = "The run's outputs: summary.json and timeseries.csv in this folder."
    if warnings:
        text += "\n\nWarnings:\n\n" + "\n".join(f"- {warning}" for warning in warnings)
    study = Study(root=os.path.dirname(os.path.abspath(root)), name=name, title=name,
                  text=text, folder=os.path.abspath(root), kind="runs")
    study.runs.append(Run(study=study, name=name, label=name, folder=os.path.abspath(root),
                          scenario=None, payload_kg=None, shaper=None, rigid=False,
                          summary=summary))
    section = Section(name=name, title=name, text=text, tables=[run_summary_table(summary)])
    failures = 0
    try:
        from ..figures import generic_figures

        section.figures = _figures(generic_figures(study, os.path.join(root, "figures")))
    except Exception as error:  # the page still shows the figures of merit
        failures += 1
        section.problems.append(f"The figures failed: {type(error).__name__}: {error}")
        traceback.print_exc()
    document = Document(title=f"flexarm: run {name}",
                        subject="One `flexarm run`: its figures of merit, warnings and figures.",
                        sections=[section])
    paths = render(document, root, _stamp())
    if verbose:
        print(f"flexarm.report: {len(section.figures)} figures; wrote {paths[1]}", file=sys.stderr)
    return failures


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python3 -m flexarm.report",
        description="report.md, report.html, the figures and the animation from the output "
                    "folder of `flexarm reproduce -o DIR`, or of one `flexarm run -o DIR`.")
    parser.add_argument("dir", help="the folder flexarm reproduce (or flexarm run) wrote")
    parser.add_argument("--no-figures", action="store_true",
                        help="the tables alone: no figures and no animation")
    parser.add_argument("--no-animation", action="store_true", help="skip animation.gif")
    parser.add_argument("--magnification", type=float, default=None,
                        help="factor for the deflections in the animation (default: chosen so the "
                             "largest deflection shows as about 12 %% of the reach)")
    parser.add_argument("-q", "--quiet", action="store_true")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.dir):
        print(f"{args.dir}: not a folder (expected the output of flexarm reproduce -o DIR or "
              "flexarm run -o DIR)", file=sys.stderr)
        return 2
    if is_run_folder(args.dir):
        return 1 if write_run_report(args.dir, verbose=not args.quiet) else 0
    failures = write_report(args.dir, figures=not args.no_figures,
                            animation=not args.no_animation, magnification=args.magnification,
                            verbose=not args.quiet)
    return 1 if failures else 0
