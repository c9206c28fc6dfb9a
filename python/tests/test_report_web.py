"""The report's link to the browser page (flexarm.report.web): the built page copied beside the
report and linked, or a sentence saying how to build it."""

import os

from flexarm.report import web


def test_page_is_copied_and_linked(tmp_path, monkeypatch):
    page = tmp_path / "built"
    page.mkdir()
    (page / "index.html").write_text("<!DOCTYPE html><title>page</title>\n")
    (page / "flexarm.js").write_text("// module\n")
    monkeypatch.setenv("FLEXARM_WEB_DIR", str(page))
    report = tmp_path / "report"
    report.mkdir()
    text = web.page_paragraph(str(report))
    assert "(web/index.html)" in text
    assert (report / "web" / "index.html").read_text() == (page / "index.html").read_text()
    assert (report / "web" / "flexarm.js").read_text() == "// module\n"


def test_without_a_page_the_report_says_how_to_build_it(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEXARM_WEB_DIR", str(tmp_path / "nothing"))
    monkeypatch.setattr(web, "data_dir", lambda: str(tmp_path / "data"))
    text = web.page_paragraph(str(tmp_path))
    assert "scripts/build-web.sh" in text
    assert not os.path.exists(tmp_path / "web")
