"""The browser page beside the report (docs/web.md): a copy of what ``scripts/build-web.sh``
built (index.html and flexarm.js) in DIR/web/, and the report's paragraph linking it."""

from __future__ import annotations

import os
import shutil
from typing import Optional

from .._api import data_dir

PAGE_FILES = ("index.html", "flexarm.js")


def find_page() -> Optional[str]:
    """The folder holding the built page: ``$FLEXARM_WEB_DIR``, else ``share/flexarm/web`` of the
    data folder, else the build tree's ``build/web`` (the data folder being
    ``build/<preset>/share/flexarm``); None when none holds it."""
    candidates = [os.environ.get("FLEXARM_WEB_DIR")]
    try:
        data = data_dir()
        candidates.append(os.path.join(data, "web"))
        build = os.path.normpath(os.path.join(data, os.pardir, os.pardir, os.pardir))
        if os.path.basename(build) == "build":
            candidates.append(os.path.join(build, "web"))
    except FileNotFoundError:
        pass
    for candidate in candidates:
        if candidate and all(os.path.isfile(os.path.join(candidate, name)) for name in PAGE_FILES):
            return os.path.normpath(candidate)
    return None


def page_paragraph(root: str) -> str:
    """Copies the page into root/web/ and returns the Markdown that links it; without a built
    page, a sentence saying how to build it."""
    page = find_page()
    if page is None:
        return ("The arm in a browser, the simulator compiled to WebAssembly with sliders for the "
                "payload, gains, shaper and stiffness, was not built here (`scripts/build-web.sh`; "
                "docs/web.md).")
    target = os.path.join(root, "web")
    if os.path.abspath(page) != os.path.abspath(target):
        os.makedirs(target, exist_ok=True)
        for name in PAGE_FILES:
            shutil.copyfile(os.path.join(page, name), os.path.join(target, name))
    return ("[The arm in a browser](web/index.html) (web/, works offline): study 2 and the other "
            "shipped scenarios run by the same simulator compiled to WebAssembly, with sliders for "
            "the payload, gains, shaper, stiffness and the move's duration (docs/web.md).")
