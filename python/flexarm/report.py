"""The report a person can read: ``python3 -m flexarm.report DIR``.

Reads what ``flexarm reproduce -o DIR`` wrote (DIR/report.md, DIR/<study>/study.json and the runs'
outputs) and writes DIR/figures/*.png and *.svg, DIR/animation.gif and DIR/report.html: one
self-contained page (figures embedded as base64 data URIs, no external resource) with each study's
text, tables and figures. Given the folder of one ``flexarm run`` (summary.json and
timeseries.csv), it writes that run's page: its figures of merit, warnings and figures. Missing studies or runs are left out; a figure that fails to draw is
reported on stderr and in the page, the others are still drawn, and the exit status is 1.
"""

from __future__ import annotations

import argparse
import base64
import datetime
import html
import json
import math
import os
import re
import sys
import traceback
from typing import Dict, List, Optional, Sequence

from .figures import FigureRecord, generic_figures, study_figures
from .results import Run, Study, load_studies

#: Larger images than this are linked rather than embedded (the page must stay loadable).
MAX_EMBEDDED_BYTES = 12 * 1024 * 1024


def _data_uri(path: str, mime: str) -> str:
    with open(path, "rb") as stream:
        return f"data:{mime};base64," + base64.b64encode(stream.read()).decode("ascii")


def format_cell(value) -> str:
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "–"
        if value == 0.0:
            return "0"
        magnitude = abs(value)
        if 1e-3 <= magnitude < 1e6:
            return f"{value:.4g}"
        return f"{value:.3e}"
    if isinstance(value, list):
        return ", ".join(format_cell(v) for v in value)
    return str(value)


def _inline(text: str) -> str:
    """Markdown inline code and bold, on escaped text."""
    text = html.escape(text)
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", text)
    return text


def markdown_to_html(markdown: str) -> str:
    """Headings, paragraphs, bullet lists, pipe tables and inline code: enough for report.md."""
    out: List[str] = []
    lines = markdown.splitlines()
    k = 0
    paragraph: List[str] = []

    def flush() -> None:
        if paragraph:
            out.append("<p>" + _inline(" ".join(paragraph)) + "</p>")
            paragraph.clear()

    while k < len(lines):
        line = lines[k].rstrip()
        if not line.strip():
            flush()
            k += 1
        elif line.startswith("#"):
            flush()
            level = min(len(line) - len(line.lstrip("#")) + 1, 6)
            out.append(f"<h{level}>{_inline(line.lstrip('#').strip())}</h{level}>")
            k += 1
        elif line.lstrip().startswith("|"):
            flush()
            rows = []
            while k < len(lines) and lines[k].lstrip().startswith("|"):
                cells = [c.strip() for c in lines[k].strip().strip("|").split("|")]
                if not all(re.fullmatch(r":?-+:?", c) for c in cells if c):
                    rows.append(cells)
                k += 1
            if rows:
                head = "".join(f"<th>{_inline(c)}</th>" for c in rows[0])
                body = "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in row) + "</tr>"
                               for row in rows[1:])
                out.append(f'<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>')
        elif re.match(r"\s*[-*] ", line):
            flush()
            items = []
            while k < len(lines) and re.match(r"\s*[-*] ", lines[k]):
                items.append("<li>" + _inline(re.sub(r"^\s*[-*] ", "", lines[k])) + "</li>")
                k += 1
            out.append("<ul>" + "".join(items) + "</ul>")
        elif line.startswith("```"):
            flush()
            k += 1
            code = []
            while k < len(lines) and not lines[k].startswith("```"):
                code.append(lines[k])
                k += 1
            k += 1
            out.append("<pre>" + html.escape("\n".join(code)) + "</pre>")
        else:
            paragraph.append(line.strip())
            k += 1
    flush()
    return "\n".join(out)


def report_md_intro(markdown: str) -> str:
    """The prose of report.md before its first section (its title line dropped)."""
    lines = markdown.splitlines()
    if lines and lines[0].startswith("# "):
        lines = lines[1:]
    intro = []
    for line in lines:
        if line.startswith("## ") or line.lstrip().startswith("|"):
            break
        intro.append(line)
    return "\n".join(intro).strip()


def table_html(table: Dict) -> str:
    columns = table.get("columns") or []
    rows = table.get("rows") or []
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in columns)
    body = []
    for row in rows:
        cells = row if isinstance(row, list) else [row]
        body.append("<tr>" + "".join(
            f'<td class="{"num" if isinstance(c, (int, float)) and not isinstance(c, bool) else "txt"}">'
            f"{html.escape(format_cell(c))}</td>" for c in cells) + "</tr>")
    title = table.get("title")
    caption = f"<caption>{html.escape(str(title))}</caption>" if title else ""
    note = table.get("note")
    note_html = (f'<p class="table-note">{_inline(str(note).strip())}</p>'
                 if note is not None and str(note).strip() else "")
    return (f'<div class="table-wrap"><table>{caption}<thead><tr>{head}</tr></thead>'
            f'<tbody>{"".join(body)}</tbody></table></div>{note_html}')


def study_text_html(text: str) -> str:
    """A study's text: paragraphs separated by blank lines, with inline code and bold, and bullet
    lists (a comparison study's prose may have them)."""
    return markdown_to_html(text) if text.strip() else ""


def figure_html(record: FigureRecord) -> str:
    size = os.path.getsize(record.png)
    if size <= MAX_EMBEDDED_BYTES:
        source = _data_uri(record.png, "image/png")
    else:
        source = os.path.relpath(record.png, os.path.dirname(os.path.dirname(record.png)))
    return (f'<figure id="fig-{html.escape(record.name)}"><img src="{source}" '
            f'alt="{html.escape(record.title)}"><figcaption><strong>{html.escape(record.title)}.'
            f"</strong> {html.escape(record.caption)} "
            f'<span class="files">(figures/{html.escape(record.name)}.png, .svg)</span>'
            "</figcaption></figure>")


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


STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 0;
       color: #1d1d1f; background: #fafafa; line-height: 1.5; }
main { max-width: 1180px; margin: 0 auto; padding: 1.5rem 2rem 4rem; background: white; }
h1 { font-size: 1.8rem; margin-bottom: 0.2rem; }
h2 { border-bottom: 2px solid #e0e0e0; padding-bottom: 0.2rem; margin-top: 2.6rem; }
.meta { color: #666; font-size: 0.9rem; }
nav ol { columns: 2; }
figure { margin: 1.4rem 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.92rem; color: #333; max-width: 62rem; }
.files { color: #888; font-size: 0.85rem; }
.table-wrap { overflow-x: auto; margin: 1rem 0 0.4rem; }
.table-note { font-size: 0.9rem; color: #333; max-width: 62rem; margin: 0 0 1.2rem; }
table { border-collapse: collapse; font-size: 0.9rem; }
caption { text-align: left; font-weight: 600; padding: 0.3rem 0; }
th, td { border: 1px solid #ddd; padding: 0.25rem 0.6rem; }
th { background: #f2f4f7; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tbody tr:nth-child(even) { background: #fafbfc; }
.warning { background: #fff4e5; border-left: 4px solid #f0a020; padding: 0.5rem 1rem; }
details.runs { font-size: 0.9rem; color: #444; }
code { background: #f3f3f3; padding: 0 0.2rem; border-radius: 3px; }
"""

# Sets the title to flexarm-report-ok:N once every image has loaded (a headless browser reads it).
CHECK_SCRIPT = """
window.addEventListener("load", function () {
  var images = Array.prototype.slice.call(document.images);
  var loaded = images.filter(function (im) { return im.complete && im.naturalWidth > 0; });
  document.title = (loaded.length === images.length ? "flexarm-report-ok:"
                                                     : "flexarm-report-broken:" + loaded.length
                                                       + "/") + images.length;
});
"""


REPRODUCTION_HEADING = "flexarm: reproduction report"
REPRODUCTION_SUBJECT = ("Command shaped trajectory tracking of a two-link flexible manipulator: "
                        "every study of <code>flexarm reproduce</code>, its tables and figures.")


def build_html(root: str, studies: Sequence[Study], figures: Dict[str, List[FigureRecord]],
               animation: Optional[dict], problems: Dict[str, List[str]],
               heading: str = REPRODUCTION_HEADING, subject: str = REPRODUCTION_SUBJECT) -> str:
    """The page: `heading` and `subject` (HTML) say what it reports; a table of contents when
    there is more than one study."""
    report_md = ""
    try:
        with open(os.path.join(root, "report.md"), encoding="utf-8") as stream:
            report_md = stream.read()
    except OSError:
        pass
    parts = ['<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">',
             '<meta name="viewport" content="width=device-width, initial-scale=1">',
             f"<title>{html.escape(heading)}</title>",
             f"<style>{STYLE}</style><script>{CHECK_SCRIPT}</script></head><body><main>",
             f"<h1>{html.escape(heading)}</h1>",
             f'<p class="meta">From <code>{html.escape(os.path.abspath(root))}</code>, '
             f"{datetime.datetime.now().strftime('%Y-%m-%d %H:%M')}. {subject}</p>"]
    intro = report_md_intro(report_md)
    if intro:
        parts.append(markdown_to_html(intro))
    if len(studies) > 1:
        parts.append("<nav><h2>Studies</h2><ol>" + "".join(
            f'<li><a href="#{html.escape(s.name)}">{html.escape(s.title)}</a></li>'
            for s in studies) + "</ol></nav>")
    for study in studies:
        parts.append(f'<section id="{html.escape(study.name)}"><h2>{html.escape(study.title)}</h2>')
        if study.text:
            parts.append(study_text_html(study.text))
        for table in study.tables:
            parts.append(table_html(table))
        for record in figures.get(study.name, []):
            parts.append(figure_html(record))
        if animation and animation.get("study") == study.name:
            parts.append(
                f'<figure id="animation"><img src="{animation["src"]}" alt="animation of the arm">'
                f"<figcaption><strong>Animation.</strong> The arm on the semicircle, unshaped "
                f"beside shaped. Deflections drawn × {animation['magnification']:g}: the straight "
                f"arm at the simulated hub angles plus {animation['magnification']:g} times the "
                f"true arm's deviation from it "
                f"({'from the modal coordinates and mode shapes' if animation['exact'] else 'first-mode approximation'}); "
                f"the thin tip trace is true to scale. "
                f'<span class="files">(animation.gif)</span></figcaption></figure>')
        for problem in problems.get(study.name, []):
            parts.append(f'<p class="warning">{html.escape(problem)}</p>')
        parts.append(runs_html(study))
        parts.append("</section>")
    if not studies:
        if report_md:
            parts.append('<p class="warning">No study.json was found; this is report.md as '
                         "written.</p>")
            parts.append(markdown_to_html(report_md))
        else:
            parts.append('<p class="warning">No studies were found in this folder.</p>')
    for problem in problems.get("", []):
        parts.append(f'<p class="warning">{html.escape(problem)}</p>')
    parts.append("</main></body></html>\n")
    return "\n".join(parts)


def _write_page(root: str, page: str) -> str:
    """Writes root/report.html whole or not at all; returns its path."""
    path = os.path.join(root, "report.html")
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8") as stream:
        stream.write(page)
    os.replace(temporary, path)
    return path


def write_report(root: str, animation: bool = True, magnification: Optional[float] = None,
                 verbose: bool = True) -> int:
    """Writes the figures, the animation and report.html into `root`; returns the number of
    figures or animations that failed."""
    studies = load_studies(root)
    figure_folder = os.path.join(root, "figures")
    figures: Dict[str, List[FigureRecord]] = {}
    problems: Dict[str, List[str]] = {}
    failures = 0
    for study in studies:
        try:
            figures[study.name] = study_figures(study, figure_folder)
        except Exception as error:  # a bug in one study's figures must not hide the others
            failures += 1
            problems.setdefault(study.name, []).append(
                f"The figures of this study failed: {type(error).__name__}: {error}")
            traceback.print_exc()
        if verbose:
            print(f"flexarm.report: {study.name}: {len(figures.get(study.name, []))} figures",
                  file=sys.stderr)
    animation_entry = None
    if animation:
        from .animation import semicircle_animation

        semicircle = next((s for s in studies if s.name == "semicircle"), None)
        gif = os.path.join(root, "animation.gif")
        try:
            made = semicircle_animation(semicircle, gif, magnification)
            if made is not None:
                _, factor, exact = made
                src = (_data_uri(gif, "image/gif") if os.path.getsize(gif) <= MAX_EMBEDDED_BYTES
                       else "animation.gif")
                animation_entry = {"study": "semicircle", "src": src, "magnification": factor,
                                   "exact": exact}
                if verbose:
                    print(f"flexarm.report: animation.gif (deflections x {factor:g})",
                          file=sys.stderr)
        except Exception as error:
            failures += 1
            problems.setdefault("semicircle" if semicircle else "", []).append(
                f"The animation failed: {type(error).__name__}: {error}")
            traceback.print_exc()
    path = _write_page(root, build_html(root, studies, figures, animation_entry, problems))
    if verbose:
        print(f"flexarm.report: wrote {path}", file=sys.stderr)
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
    shaper = summary.get("shaper") or {}
    if shaper.get("type") not in (None, "none"):
        rows.append([f"shaper {shaper.get('type')}: frequency [Hz], damping",
                     f"{shaper.get('frequency_hz')}, {shaper.get('damping_ratio')}"])
    rows.append(["compute [ms]", _millimetres(summary.get("compute_seconds"))])
    return {"title": "Figures of merit (summary.json)", "columns": ["figure", "value"],
            "rows": rows}


def write_run_report(root: str, verbose: bool = True) -> int:
    """report.html for one run's folder: its figures of merit, warnings and figures."""
    with open(os.path.join(root, "summary.json"), encoding="utf-8") as stream:
        summary = json.load(stream)
    name = os.path.basename(os.path.normpath(os.path.abspath(root))) or "run"
    warnings = summary.get("warnings") or []
    text = "The run's outputs: summary.json and timeseries.csv in this folder."
    if warnings:
        text += "\n\nWarnings:\n\n" + "\n".join(f"- {warning}" for warning in warnings)
    study = Study(root=os.path.dirname(os.path.abspath(root)), name=name, title=f"Run {name}",
                  text=text, folder=os.path.abspath(root), kind="runs")
    study.runs.append(Run(study=study, name=name, label=name, folder=os.path.abspath(root),
                          scenario=None, payload_kg=None, shaper=None, rigid=False,
                          summary=summary))
    study.tables.append(run_summary_table(summary))
    problems: Dict[str, List[str]] = {}
    failures = 0
    try:
        records = generic_figures(study, os.path.join(root, "figures"))
    except Exception as error:  # the page still shows the figures of merit
        failures += 1
        records = []
        problems[name] = [f"The figures failed: {type(error).__name__}: {error}"]
        traceback.print_exc()
    path = _write_page(root, build_html(
        root, [study], {name: records}, None, problems, heading=f"flexarm: run {name}",
        subject="One <code>flexarm run</code>: its figures of merit, warnings and figures."))
    if verbose:
        print(f"flexarm.report: {len(records)} figures; wrote {path}", file=sys.stderr)
    return failures


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python3 -m flexarm.report",
        description="Figures, animation and a self-contained report.html from the output folder "
                    "of `flexarm reproduce -o DIR`, or of one `flexarm run -o DIR`.")
    parser.add_argument("dir", help="the folder flexarm reproduce (or flexarm run) wrote")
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
    failures = write_report(args.dir, animation=not args.no_animation,
                            magnification=args.magnification, verbose=not args.quiet)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
