"""docs/tutorial.md's Python, run as written: its ```python blocks in order, in one namespace,
in a scratch folder (the blocks carry their own checks of the physics)."""

import os
import re

import matplotlib

matplotlib.use("Agg")

TUTORIAL = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "tutorial.md")


def python_blocks():
    with open(TUTORIAL, encoding="utf-8") as stream:
        text = stream.read()
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


def test_the_tutorial_has_its_sections():
    assert len(python_blocks()) >= 8


def test_the_tutorials_python_runs_as_written(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "tutorial"}
    for number, block in enumerate(python_blocks(), start=1):
        try:
            exec(compile(block, f"docs/tutorial.md python block {number}", "exec"), namespace)
        except Exception as error:  # name the block that failed
            raise AssertionError(f"docs/tutorial.md, python block {number}: {error!r}") from error
    printed = capsys.readouterr().out
    assert "peak" in printed and "residual" in printed
