"""One renderer for the report: report.md and report.html from the same sections, tables and
figures, with the same numbers and glyphs.

A section is a study's (or the comparison's) title, prose (Markdown), tables (title, columns,
rows, note) and figures. Numbers are formatted once, by format_cell; the prose becomes HTML through
python3-markdown; nothing is parsed back from the Markdown.
"""

from __future__ import annotations

import base64
import html
import math
import os
import re
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

import markdown

#: Larger images than this are linked rather than embedded (the page must stay loadable).
MAX_EMBEDDED_BYTES = 12 * 1024 * 1024

#: What a figure that was not measured shows as, in both files.
MISSING = "—"


def format_cell(value: Any) -> str:
    """A table cell: four significant digits (five from 100 on), a dash for a figure not
    measured, words as they are."""
    if value is None:
        return MISSING
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return MISSING
        return f"{value:.{5 if abs(value) >= 100 else 4}g}"
    if isinstance(value, list):
        return ", ".join(format_cell(v) for v in value)
    return str(value)


@dataclass
class Figure:
    """A drawn figure: its files and words."""

    name: str
    png: str
    title: str
    caption: str


@dataclass
class Section:
    name: str
    title: str
    text: str = ""  # Markdown
    tables: List[Dict[str, Any]] = field(default_factory=list)
    figures: List[Figure] = field(default_factory=list)
    #: The study's first table is titled by the section itself (a runs study's table).
    first_table_untitled: bool = False
    problems: List[str] = field(default_factory=list)
    #: Extra HTML after the figures (the animation, the list of runs).
    html_after: str = ""
    outputs: Optional[str] = None  # the study's output folder, named in report.md


@dataclass
class Document:
    title: str
    subject: str = ""  # Markdown, one line: what the page reports
    intro: str = ""  # Markdown
    sections: List[Section] = field(default_factory=list)
    problems: List[str] = field(default_factory=list)


def _is_number(value: Any) -> bool:
    """Whether a cell is a number (right-aligned): a number, or a figure given as its digits."""
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float)):
        return True
    try:
        float(value)
        return isinstance(value, str)
    except (TypeError, ValueError):
        return False


def _table_title(section: Section, index: int, table: Dict[str, Any]) -> Optional[str]:
    if index == 0 and section.first_table_untitled:
        return None
    return table.get("title")


def _note(table: Dict[str, Any]) -> str:
    note = table.get("note")
    return " ".join(str(note).split()) if note is not None and str(note).strip() else ""


# ---- Markdown ---------------------------------------------------------------------------------

def _md_cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def table_markdown(table: Dict[str, Any]) -> str:
    columns = [str(c) for c in table.get("columns") or []]
    lines = ["| " + " | ".join(_md_cell(c) for c in columns) + " |",
             "|" + "---|" * len(columns)]
    for row in table.get("rows") or []:
        cells = row if isinstance(row, list) else [row]
        lines.append("| " + " | ".join(_md_cell(format_cell(c)) for c in cells) + " |")
    return "\n".join(lines) + "\n"


def to_markdown(document: Document, root: str) -> str:
    parts = [f"# {document.title}\n"]
    if document.intro:
        parts.append(document.intro.strip() + "\n")
    for section in document.sections:
        parts.append(f"\n## {section.title}\n")
        if section.text.strip():
            parts.append(section.text.strip() + "\n")
        for index, table in enumerate(section.tables):
            title = _table_title(section, index, table)
            if title:
                parts.append(f"**{title}**\n")
            parts.append(table_markdown(table))
            if _note(table):
                parts.append(_note(table) + "\n")
        for figure in section.figures:
            parts.append(f"![{figure.title}]({os.path.relpath(figure.png, root)})\n")
        for problem in section.problems:
            parts.append(f"> {problem}\n")
        if section.outputs:
            parts.append(f"Outputs: `{section.outputs}/`\n")
    for problem in document.problems:
        parts.append(f"> {problem}\n")
    return "\n".join(parts)


# ---- HTML --------------------------------------------------------------------------------------

def _literal_angles(text: str) -> str:
    """The prose's < and > as text, not HTML tags (R < 4, <s>), outside its `code` spans, which
    Markdown escapes itself."""
    parts = re.split(r"(`[^`]*`)", text)
    return "".join(part if part.startswith("`") else
                   part.replace("<", "&lt;").replace(">", "&gt;") for part in parts)


def prose_html(text: str) -> str:
    """Markdown prose (paragraphs, lists, inline code and emphasis) as HTML."""
    if not text.strip():
        return ""
    return markdown.markdown(_literal_angles(text.strip()), output_format="html")


def _inline_html(text: str) -> str:
    """One line of Markdown as inline HTML (no paragraph around it)."""
    rendered = prose_html(text)
    if rendered.startswith("<p>") and rendered.endswith("</p>") and rendered.count("<p>") == 1:
        return rendered[3:-4]
    return rendered


def table_html(table: Dict[str, Any], title: Optional[str]) -> str:
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in table.get("columns") or [])
    body = []
    for row in table.get("rows") or []:
        cells = row if isinstance(row, list) else [row]
        body.append("<tr>" + "".join(
            f'<td class="{"num" if _is_number(c) else "txt"}">{html.escape(format_cell(c))}</td>'
            for c in cells) + "</tr>")
    caption = f"<caption>{html.escape(str(title))}</caption>" if title else ""
    note = f'<p class="table-note">{_inline_html(_note(table))}</p>' if _note(table) else ""
    return (f'<div class="table-wrap"><table>{caption}<thead><tr>{head}</tr></thead>'
            f'<tbody>{"".join(body)}</tbody></table></div>{note}')


def data_uri(path: str, mime: str) -> str:
    with open(path, "rb") as stream:
        return f"data:{mime};base64," + base64.b64encode(stream.read()).decode("ascii")


def figure_html(figure: Figure, root: str) -> str:
    if os.path.getsize(figure.png) <= MAX_EMBEDDED_BYTES:
        source = data_uri(figure.png, "image/png")
    else:
        source = os.path.relpath(figure.png, root)
    return (f'<figure id="fig-{html.escape(figure.name)}"><img src="{source}" '
            f'alt="{html.escape(figure.title)}"><figcaption><strong>{html.escape(figure.title)}.'
            f"</strong> {html.escape(figure.caption)} "
            f'<span class="files">(figures/{html.escape(figure.name)}.png, .svg)</span>'
            "</figcaption></figure>")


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


def to_html(document: Document, root: str, stamp: str) -> str:
    """The page: self-contained (figures embedded as data URIs), a table of contents when there
    is more than one section."""
    parts = ['<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">',
             '<meta name="viewport" content="width=device-width, initial-scale=1">',
             f"<title>{html.escape(document.title)}</title>",
             f"<style>{STYLE}</style><script>{CHECK_SCRIPT}</script></head><body><main>",
             f"<h1>{html.escape(document.title)}</h1>",
             f'<p class="meta">From <code>{html.escape(os.path.abspath(root))}</code>, {stamp}. '
             f"{_inline_html(document.subject)}</p>"]
    if document.intro:
        parts.append(prose_html(document.intro))
    if len(document.sections) > 1:
        parts.append("<nav><h2>Studies</h2><ol>" + "".join(
            f'<li><a href="#{html.escape(s.name)}">{html.escape(s.title)}</a></li>'
            for s in document.sections) + "</ol></nav>")
    for section in document.sections:
        parts.append(f'<section id="{html.escape(section.name)}"><h2>'
                     f"{html.escape(section.title)}</h2>")
        parts.append(prose_html(section.text))
        for index, table in enumerate(section.tables):
            parts.append(table_html(table, _table_title(section, index, table)))
        for figure in section.figures:
            parts.append(figure_html(figure, root))
        parts.append(section.html_after)
        for problem in section.problems:
            parts.append(f'<p class="warning">{html.escape(problem)}</p>')
        parts.append("</section>")
    if not document.sections:
        parts.append('<p class="warning">No studies were found in this folder.</p>')
    for problem in document.problems:
        parts.append(f'<p class="warning">{html.escape(problem)}</p>')
    parts.append("</main></body></html>\n")
    return "\n".join(parts)


def write_atomically(path: str, text: str) -> str:
    """Writes a file whole or not at all; returns its path."""
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8") as stream:
        stream.write(text)
    os.replace(temporary, path)
    return path


def render(document: Document, root: str, stamp: str) -> Sequence[str]:
    """report.md and report.html of the document, in root."""
    return (write_atomically(os.path.join(root, "report.md"), to_markdown(document, root)),
            write_atomically(os.path.join(root, "report.html"), to_html(document, root, stamp)))
