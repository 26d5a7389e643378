"""The Chinese markdown shows no literal emphasis marks: every markdown cell of
``notebooks/zh/**/*.ipynb`` and ``README.zh.md`` rendered with CommonMark's emphasis rules
(mistune, nbconvert's renderer; JupyterLab's marked follows the same rules) keeps no ``*`` as text
outside code and maths.

CommonMark reads a closing ``**`` only where it is *right-flanking*: ``**学习目标。**直观`` (after
full-width punctuation and before a letter) stays two literal asterisks, ``**学习目标**。直观`` is
bold. A translator cannot see the difference in the ``.po`` file; this test does.
"""

import html
import re
from pathlib import Path

import mistune
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks" / "zh").glob("**/*.ipynb"))
#: Maths as JupyterLab takes it out before the markdown is parsed (``@@0@@`` in its place).
MATHS = re.compile(r"\$\$.+?\$\$|\$[^$]+?\$", re.S)
RENDER = mistune.create_markdown(renderer="html", plugins=["table", "strikethrough"])


def literal_stars(markdown: str) -> list[str]:
    """The ``*`` that the rendered ``markdown`` shows as text outside code and maths, each with
    some text around it."""
    rendered = RENDER(MATHS.sub("@@0@@", markdown))
    rendered = re.sub(r"<(code|pre)\b.*?</\1>", " ", rendered, flags=re.S)
    text = html.unescape(re.sub(r"<[^>]+>", "", rendered))
    return [text[max(0, m.start() - 20) : m.end() + 20] for m in re.finditer(r"\*", text)]


@pytest.mark.parametrize(
    "markdown, stars",
    [
        ("**学习目标。**直观理解", 4),  # closed after full-width punctuation: not emphasis
        ("*练习：*题目", 2),
        ("**“课程”**名", 4),
        ("**学习目标**。直观理解", 0),
        ("*练习*：题目", 0),
        ("“**课程**”", 0),
        ("code `a*b*` and $q^* q$ and $$x^*$$", 0),
        ("**取值是 $a \\in [0, \\pi]$**，与", 0),  # maths next to the marks, as JupyterLab sees it
    ],
)
def test_literal_asterisks_are_found(markdown, stars):
    assert len(literal_stars(markdown)) == stars


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.relative_to(ROOT).as_posix() for p in NOTEBOOKS])
def test_chinese_markdown_cells_show_no_asterisks(path):
    nb = nbformat.read(path, as_version=4)
    shown = {
        cell.id: stars
        for cell in nb.cells
        if cell.cell_type == "markdown" and (stars := literal_stars(cell.source))
    }
    assert shown == {}


def test_the_chinese_readme_shows_no_asterisks():
    assert literal_stars((ROOT / "README.zh.md").read_text(encoding="utf-8")) == []
