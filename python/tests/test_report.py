"""The report: figures, animation, and report.md and report.html from one renderer (the same
tables with the same numbers and glyphs), the page self-contained and rendered by a browser."""

import html
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from flexarm import report
from flexarm.results import load_studies

CHROMIUM = shutil.which("chromium") or ("/usr/bin/chromium" if os.path.exists("/usr/bin/chromium")
                                         else None)


@pytest.fixture(scope="module")
def written_report(fake_output):
    failures = report.write_report(fake_output, verbose=False)
    assert failures == 0
    return fake_output


def test_studies_are_read_and_missing_ones_skipped(fake_output):
    names = [study.name for study in load_studies(fake_output)]
    assert names == ["free_fall", "semicircle", "frequencies", "shapers"]


def test_figures_exist_as_png_and_svg(written_report):
    folder = os.path.join(written_report, "figures")
    stems = {os.path.splitext(name)[0] for name in os.listdir(folder)}
    for stem in ("free_fall_hub_angles", "free_fall_tip_deflections", "semicircle_hub_angles",
                 "semicircle_tip_deflections", "semicircle_tip_path", "frequencies_along_path",
                 "shapers_sensitivity"):
        assert stem in stems
    for stem in stems:
        png = os.path.join(folder, stem + ".png")
        svg = os.path.join(folder, stem + ".svg")
        assert os.path.getsize(png) > 10_000
        with open(png, "rb") as stream:
            assert stream.read(8) == b"\x89PNG\r\n\x1a\n"
        with open(svg, encoding="utf-8") as stream:
            assert "<svg" in stream.read(2000)


def test_animation_is_a_gif_with_many_frames(written_report):
    from PIL import Image

    path = os.path.join(written_report, "animation.gif")
    with Image.open(path) as image:
        assert image.format == "GIF"
        assert image.n_frames >= 40
        assert image.size[0] > image.size[1]  # two panels side by side


def test_html_is_self_contained(written_report):
    with open(os.path.join(written_report, "report.html"), encoding="utf-8") as stream:
        page = stream.read()
    sources = re.findall(r'<img[^>]*src="([^"]*)"', page)
    assert len(sources) >= 8
    assert all(src.startswith("data:image/") for src in sources)
    assert not re.search(r'(src|href)="(https?:)?//', page)
    assert "<link" not in page
    assert "Semicircle" in page and "Deflections drawn ×" in page
    assert "<table>" in page and "peak [mm]" in page


def test_report_copes_with_an_empty_folder(tmp_path):
    assert report.main([str(tmp_path), "-q"]) == 0
    page = (tmp_path / "report.html").read_text()
    assert "No studies were found" in page
    assert (tmp_path / "report.md").read_text().startswith("# flexarm:")
    assert report.main([str(tmp_path / "absent"), "-q"]) == 2


def test_markdown_and_html_show_the_same_cells(written_report):
    markdown = open(os.path.join(written_report, "report.md"), encoding="utf-8").read()
    page = open(os.path.join(written_report, "report.html"), encoding="utf-8").read()
    text = html.unescape(page)
    rows = [line for line in markdown.splitlines() if line.startswith("| ") and "---" not in line]
    assert rows
    for row in rows:
        for cell in [c.strip().replace("\\|", "|") for c in row.strip("|").split(" | ")]:
            assert f">{cell}<" in text, cell
    # One glyph for a figure not measured, in both.
    assert report.format_cell(None) == report.format_cell(float("nan")) == "—"
    assert report.format_cell(3.19) == "3.19" and report.format_cell(132.583) == "132.58"


def _chromium(args, tmp_path, timeout=120):
    profile = tmp_path / "profile"
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--no-first-run", "--disable-dev-shm-usage", f"--user-data-dir={profile}", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout)


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (scripts/install-deps.sh "
                                             "installs it); the browser check of report.html is "
                                             "skipped")
def test_report_renders_in_headless_chromium(written_report, tmp_path):
    from PIL import Image

    url = "file://" + os.path.abspath(os.path.join(written_report, "report.html"))
    images = len(re.findall(r"<img", open(os.path.join(written_report, "report.html"),
                                          encoding="utf-8").read()))
    dom = _chromium(["--enable-logging=stderr", "--v=0", "--virtual-time-budget=10000",
                     "--dump-dom", url], tmp_path)
    assert dom.returncode == 0, dom.stderr[-2000:]
    title = re.search(r"<title>([^<]*)</title>", dom.stdout)
    assert title is not None, dom.stdout[:500]
    assert title.group(1) == f"flexarm-report-ok:{images}"
    console = [line for line in dom.stderr.splitlines()
               if "CONSOLE" in line and ("ERROR" in line or "Uncaught" in line)]
    console += [line for line in dom.stderr.splitlines() if "Uncaught" in line]
    assert not console, "\n".join(console)

    screenshot = tmp_path / "report.png"
    shot = _chromium([f"--screenshot={screenshot}", "--window-size=1200,3000",
                      "--hide-scrollbars", url], tmp_path)
    assert shot.returncode == 0, shot.stderr[-2000:]
    with Image.open(screenshot) as image:
        pixels = np.asarray(image.convert("L"), dtype=float)
    assert pixels.shape == (3000, 1200)
    assert pixels.std() > 10.0  # not a blank page
    assert (pixels < 128).mean() > 0.01  # text and plot lines


def test_table_notes_and_comparison_studies_render(fake_output, tmp_path):
    import json

    root = tmp_path / "out"
    shutil.copytree(fake_output, root)
    semicircle = root / "semicircle" / "study.json"
    description = json.loads(semicircle.read_text())
    description["tables"][0]["note"] = "Peaks in mm; `delay` is the shaper's centroid delay <s>."
    semicircle.write_text(json.dumps(description))
    for name, title in (("path_shaping", "Paths"), ("calibrated", "Calibrated"),
                        ("paper_shaper", "Paper's shaper"), ("controllers", "Controllers"),
                        ("zz_extra", "Against the paper")):
        (root / name).mkdir()
        (root / name / "study.json").write_text(json.dumps({
            "name": name, "title": title, "kind": "comparison",
            "text": f"{title}: first paragraph.\n\nSecond, with `code`.",
            "tables": [{"title": f"{title} table", "columns": ["quantity", "paper", "flexarm"],
                        "rows": [["peak [mm]", 3.1, 3.2], ["delay [s]", None, 0.4]],
                        "note": f"Read off the paper's figure for `{name}`."}]}))
    names = [study.name for study in load_studies(str(root)) if study.name != "paper_comparison"]
    assert names.index("controllers") < names.index("paper_shaper") < names.index("calibrated") \
        < names.index("path_shaping") < names.index("zz_extra")
    assert report.write_report(str(root), animation=False, verbose=False) == 0
    page = (root / "report.html").read_text()
    nav = re.search(r"<nav>.*?</nav>", page, re.S).group(0)
    # The studies, then the section on the paper (computed from them, always last).
    assert re.findall(r'href="#([^"]+)"', nav) == names + ["paper_comparison"]
    assert ('</table></div><p class="table-note">Peaks in mm; <code>delay</code> is the '
            "shaper's centroid delay &lt;s&gt;.</p>") in page
    section = page[page.index('<section id="zz_extra">'):]
    section = section[:section.index("</section>")]
    assert "<p>Against the paper: first paragraph.</p>" in section
    assert "<p>Second, with <code>code</code>.</p>" in section
    assert "<caption>Against the paper table</caption>" in section
    assert ('<p class="table-note">Read off the paper\'s figure for '
            "<code>zz_extra</code>.</p>") in section
    assert "<figure" not in section and "Runs of this study" not in section


def test_a_single_run_folder_gets_its_own_page(tmp_path, data_dir):
    # The folder of one `flexarm run`: its figures of merit (a segment never reached says so, not
    # 0), its warnings and its figures.
    import flexarm as fa
    scenario = os.path.join(data_dir, "scenarios", "semicircle_flexible.yaml")
    folder = tmp_path / "one_run"
    fa.run(scenario, overrides={"simulation.duration": 1.0, "simulation.output_step": 0.01},
           output_dir=str(folder))
    assert report.main([str(folder), "-q"]) == 0
    page = (folder / "report.html").read_text()
    assert "Figures of merit" in page
    assert re.search(r"segment 2 \(line\)</td><td[^>]*>not reached", page)
    assert "simulation.duration: the run ends at 1 s" in page
    assert os.path.isfile(folder / "figures" / "one_run_tip_deflections.png")
    assert "data:image/png;base64," in page
