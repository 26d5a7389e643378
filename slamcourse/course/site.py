"""``python -m slamcourse site DIR``: the course as a static HTML site.

Every notebook is exported with its stored outputs (nbconvert's ``lab`` template, math rendered by
MathJax in the browser), links between notebooks are pointed at the HTML pages, and an index page
lists the notebooks in course order. By default the site shows the student notebooks;
``--solutions`` publishes the solved ones instead.
"""

from __future__ import annotations

import html
import re
from pathlib import Path

from .files import course_root, write_atomically
from .progress import progress

_NOTEBOOK_LINK = re.compile(r'href="((?:\.\./|\./)?(?:solutions/)?\d\d_[\w-]+)\.ipynb(#[^"]*)?"')


def notebook_title(nb) -> str:
    """The first markdown heading of a notebook, without the ``#``."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("#"):
                    return line.lstrip("#").strip()
    return "untitled"


def link_to_html(page: str) -> str:
    """Point every link to a course notebook (``NN_name.ipynb``) at its page ``NN_name.html``."""
    return _NOTEBOOK_LINK.sub(lambda m: f'href="{m.group(1)}.html{m.group(2) or ""}"', page)


def index_page(entries: list[tuple[str, str]]) -> str:
    """The index: one link per (file name, title), in course order."""
    items = "\n".join(f'<li><a href="{html.escape(name)}">{html.escape(title)}</a></li>'
                      for name, title in entries)
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<title>slamcourse: rigid-body motion in 3D</title></head>\n<body>\n"
            "<h1>slamcourse: rigid-body motion in 3D</h1>\n"
            "<p>Lecture 2 of a visual-SLAM course, as executed notebooks.</p>\n"
            f"<ol>\n{items}\n</ol>\n</body></html>\n")


def build_site(out_dir: Path, solutions: bool = False, root: Path | None = None) -> list[Path]:
    """Export every notebook to ``out_dir`` and write ``index.html``; return the pages written."""
    import nbformat
    from nbconvert import HTMLExporter

    root = root or course_root()
    source = root / "solutions" if solutions else root
    exporter = HTMLExporter(template_name="lab")
    out_dir.mkdir(parents=True, exist_ok=True)
    entries, pages = [], []
    paths = sorted(source.glob("[0-9][0-9]_*.ipynb"))
    for path in progress(paths, len(paths), "site", lambda p: p.name):
        nb = nbformat.read(path, as_version=4)
        body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": path.stem}})
        page = out_dir / f"{path.stem}.html"
        write_atomically(page, link_to_html(body))
        entries.append((page.name, notebook_title(nb)))
        pages.append(page)
    index = out_dir / "index.html"
    write_atomically(index, index_page(entries))
    return [index, *pages]
