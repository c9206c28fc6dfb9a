"""The paper beside flexarm (flexarm.report.paper): its values name runs and figures that exist, and
the comparison's numbers are what the physics and the shaper code give: the paper's delay is two
ZVDD lengths, flexarm's payload trend obeys the convexity bound and the paper's does not, and the
calibrated arm has the paper's first frequency."""

import json
import math
import os
import subprocess

import pytest
import yaml

import flexarm
from flexarm.report import paper

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _flexarm_binary():
    return os.path.join(os.path.dirname(os.path.dirname(flexarm.__file__)), os.pardir, "flexarm")


@pytest.fixture(scope="module")
def values(data_dir):
    return paper.load_paper_values(os.path.join(data_dir, "scenarios", "paper_values.yaml"))


def test_every_paper_figure_names_a_run_and_a_column_of_a_shipped_study(data_dir, values):
    manifests = {}
    folder = os.path.join(data_dir, "scenarios", "studies")
    for name in os.listdir(folder):
        if name.endswith(".yaml"):
            with open(os.path.join(folder, name), encoding="utf-8") as stream:
                manifest = yaml.safe_load(stream)
            manifests[manifest["name"]] = manifest
    assert values.runs
    for key, figures in values.runs.items():
        study, run = key.split("/")
        assert study in manifests, key
        assert run in [entry["name"] for entry in manifests[study].get("runs", [])], key
        for figure in figures:
            assert figure in manifests[study]["columns"], f"{key}: {figure}"
    assert len(values.frequencies) == 3 and values.points == ["P1", "P2", "P3", "P4"]
    assert values.shaper_damping_ratio == 0.025


@pytest.fixture(scope="module")
def comparison(tmp_path_factory, data_dir, values):
    """The studies the comparison reads, reproduced (tables only), and the section computed."""
    out = tmp_path_factory.mktemp("paper")
    binary = os.path.normpath(_flexarm_binary())
    done = subprocess.run([binary, "reproduce", "-o", str(out), "--no-figures", "--only",
                           "semicircle,frequencies,paper_shaper,calibrated,path_shaping"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    with open(os.path.join(out, "paper_comparison", "study.json"), encoding="utf-8") as stream:
        return out, json.load(stream)


def _table(section, start):
    return next(t for t in section["tables"] if t["title"].startswith(start))


def test_the_papers_delay_is_two_zvdd_lengths_and_the_sequential_scheme_adds_it(comparison):
    _, section = comparison
    rows = _table(section, "The paper's time delay")["rows"]
    first, second = rows[0][1], rows[1][1]
    # ZVDD spans 1.5 damped periods: 1.5 / (f sqrt(1 - zeta^2)).
    assert first == pytest.approx(1.5 / (3.6139 * math.sqrt(1 - 0.025 ** 2)), abs=1e-12)
    assert rows[2][1] == pytest.approx(first + second, abs=1e-12)
    assert rows[2][1] == pytest.approx(0.6966, abs=0.5e-3)
    assert rows[4][1] == pytest.approx(0.6966, abs=0.5e-3)  # study 9's run


def test_flexarms_payload_trend_obeys_the_convexity_bound_and_the_papers_does_not(comparison):
    _, section = comparison
    for point, ours, theirs in _table(section, "The payload trend")["rows"]:
        assert ours >= 4.0, point
        assert theirs < 4.0, point


def test_the_calibrated_arm_has_the_papers_first_frequency_at_p1(comparison):
    _, section = comparison
    rows = _table(section, "Arms that vibrate")["rows"]
    assert rows[1][1] == pytest.approx(3.6139, abs=1e-4)
    assert rows[1][2] < rows[0][2] / 3.0


def test_the_report_sets_the_papers_numbers_beside_flexarms(comparison):
    out, _ = comparison
    markdown = open(os.path.join(out, "report.md"), encoding="utf-8").read()
    html = open(os.path.join(out, "report.html"), encoding="utf-8").read()
    # Table 1 beside the frequencies, and the paper's peak deflection beside the study 2 run.
    assert "| payload [g] | P1 [Hz] | paper | P2 [Hz] | paper | P2 vs P1 [%] | paper |" in markdown
    assert "| 6.334 |" in markdown and ">6.334<" in html
    assert "## Where flexarm and the paper differ, and why" in markdown
    assert "{" not in markdown.split("## Where flexarm")[1]  # every placeholder filled
