"""``python -m slamcourse site DIR``: the course as a static HTML site.

Every notebook is exported with its stored outputs (nbconvert's ``lab`` template), links between
notebooks are pointed at the HTML pages, and an index page lists the notebooks in course order.
By default the site shows the student notebooks; ``--solutions`` publishes the solved ones
instead.

The site is self-contained: it loads nothing from the network. Math is rendered in the browser
by MathJax 2, served from the site's own ``mathjax/`` folder (copied from the
``jupyter-server-mathjax`` package). Widgets need a kernel, so a widget output shows the static
form stored beside it (the PNG of a view's figure, see :class:`slamcourse.viz.widgets.StaticView`):
the pages get no widget state, and so load no widget script either.
"""

from __future__ import annotations

import html
import re
import shutil
from pathlib import Path

from .files import course_root, write_atomically
from .progress import progress

#: The site's folder for MathJax, and the page's script URL relative to it.
MATHJAX_DIR = "mathjax"
MATHJAX_URL = f"{MATHJAX_DIR}/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"

#: nbconvert's ``lab`` page without its one script from a CDN (require.js, which only
#: JavaScript outputs and widgets use; the course has none that a static page could run).
SITE_TEMPLATE = ("{%- extends 'index.html.j2' -%}\n"
                 "{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}\n")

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


def copy_mathjax(out_dir: Path) -> Path:
    """Copy MathJax 2 (the files of the ``jupyter-server-mathjax`` package) to ``out_dir/mathjax``.

    Raises
    ------
    ModuleNotFoundError
        If ``jupyter-server-mathjax`` is not installed (it is pinned in ``environment.txt``).
    """
    import jupyter_server_mathjax

    target = out_dir / MATHJAX_DIR
    shutil.copytree(Path(jupyter_server_mathjax.__file__).parent / "static", target,
                    dirs_exist_ok=True)
    return target


def build_site(out_dir: Path, solutions: bool = False, root: Path | None = None) -> list[Path]:
    """Export every notebook to ``out_dir``, write ``index.html`` and copy MathJax beside them;
    return the pages written."""
    import jinja2
    import nbformat
    from nbconvert import HTMLExporter

    root = root or course_root()
    source = root / "solutions" if solutions else root
    exporter = HTMLExporter(template_name="lab", template_file="slamcourse_site.html.j2",
                            extra_loaders=[jinja2.DictLoader({"slamcourse_site.html.j2":
                                                              SITE_TEMPLATE})],
                            mathjax_url=MATHJAX_URL)
    out_dir.mkdir(parents=True, exist_ok=True)
    copy_mathjax(out_dir)
    entries, pages = [], []
    paths = sorted(source.glob("[0-9][0-9]_*.ipynb"))
    for path in progress(paths, len(paths), "site", lambda p: p.name):
        nb = nbformat.read(path, as_version=4)
        nb.metadata.pop("widgets", None)  # no kernel: widget outputs show their static form
        body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": path.stem}})
        page = out_dir / f"{path.stem}.html"
        write_atomically(page, link_to_html(body))
        entries.append((page.name, notebook_title(nb)))
        pages.append(page)
    index = out_dir / "index.html"
    write_atomically(index, index_page(entries))
    return [index, *pages]
