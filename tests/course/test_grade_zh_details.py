"""A Chinese report (``grade --lang zh``) explains in Chinese why a grade has no verdict: a
timeout, a dead kernel, an error, a missing check cell, a notebook without exercises. The
explanations are the grader's ``Said`` texts: ``grades.csv`` keeps their English (data, the same
in every language), the pages show them in the report's language."""

import contextlib
import csv
import html
import io
import pickle
import re
import textwrap
from pathlib import Path

import nbformat
import pytest
from test_zh_outputs import english_sentences

from slamcourse.course import cli, grade
from slamcourse.course.grade_language import Said, from_json, in_language, words
from slamcourse.course.grade_report import write_outputs

ZH = Path(__file__).resolve().parents[2] / "notebooks" / "zh"
NAME = "01_points_vectors_frames.ipynb"


def _notebook(*sources: str):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(textwrap.dedent(s).strip()) for s in sources]
    return nb


def _without_cell(nb, text: str):
    nb.cells = [c for c in nb.cells if text not in c.source]
    return nb


def _class(root: Path) -> Path:
    cls = root / "class"
    solution = nbformat.read(ZH / "solutions" / NAME, as_version=4)
    student = nbformat.read(ZH / NAME, as_version=4)
    broken = _without_cell(student, 'check("01.4"')  # 01.4 graded at the end
    at = next(i for i, c in enumerate(broken.cells) if 'check("01.3"' in c.source)
    broken.cells.insert(at, nbformat.v4.new_code_cell("del vee"))  # 01.3: an error
    notebooks = {
        "loop/01_loop.ipynb": _notebook("import math", "while True: pass"),
        "died/01_died.ipynb": _notebook("import os\nos._exit(3)"),
        f"broken/{NAME}": broken,
        f"nocheck/{NAME}": _without_cell(solution, 'check("01.2"'),  # graded at the end
        "other/notes.ipynb": _notebook("print('hello')"),
    }
    for name, nb in notebooks.items():
        (cls / name).parent.mkdir(parents=True)
        nbformat.write(nb, cls / name)
    return cls


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    root = tmp_path_factory.mktemp("grade_zh_details")
    kept, progress = [], io.StringIO()
    grade_all = grade.grade_all
    with (
        pytest.MonkeyPatch.context() as mp,
        contextlib.redirect_stdout(io.StringIO()),
        contextlib.redirect_stderr(progress),
    ):
        mp.setattr(grade, "grade_all", lambda *a, **k: kept.extend(grade_all(*a, **k)) or kept)
        status = cli.main(
            ["grade", str(_class(root)), "--out", str(root / "zh"), "--jobs", "2",
             "--timeout", "20", "--sandbox", "off", "--feedback", "--lang", "zh"]
        )  # fmt: skip
    write_outputs(root / "en", kept, {}, "no sandbox", feedback=True, lang="en")
    rows = list(csv.DictReader(io.StringIO((root / "zh" / "grades.csv").read_text("utf-8"))))
    return {"status": status, "root": root, "rows": rows, "progress": progress.getvalue()}


def _shown(page: str) -> str:
    """The text of an HTML page that a teacher reads, without code, identifiers and Python's
    own exception messages (``NameError: name 'vee' is not defined``, data like a value)."""
    text = re.sub(r"<(code|style|script)\b.*?</\1>", " ", page, flags=re.S)
    text = html.unescape(re.sub(r"<[^>]+>", "\n", text))
    text = re.sub(r"\b[A-Z]\w*(Error|Exception): [^\n；]*", " ", text)
    return re.sub(r"`[^`]*`", " ", text)


def test_the_class_has_each_reason_for_no_verdict(graded):
    details = {(r["submission"], r["exercise"]): (r["status"], r["detail"]) for r in graded["rows"]}
    assert details["loop", "01.1"][0] == "timeout"
    assert details["loop", "01.1"][1].startswith("the notebook did not finish within 20 s")
    assert details["died", "01.1"][1].startswith("the kernel died in code cell 1")
    assert details["broken", "01.3"][0] == "error"
    assert details["broken", "01.3"][1].startswith(
        "`vee` could not be evaluated: NameError: name 'vee' is not defined; code cell "
    )
    for exercise in (("broken", "01.4"), ("nocheck", "01.2")):
        assert details[exercise][1].endswith(
            "[the notebook has no check cell for it: graded at its end]"
        )


def test_the_chinese_pages_explain_in_chinese(graded):
    out = graded["root"] / "zh"
    pages = [out / "report.html", *sorted((out / "feedback").glob("*.html"))]
    for page in pages:
        assert english_sentences(_shown(page.read_text(encoding="utf-8"))) == [], page.name
    report = html.unescape((out / "report.html").read_text(encoding="utf-8"))
    assert "笔记本没有在 20 秒内运行完（当时正在运行第 2 个代码单元格）" in report
    assert "内核在第 1 个代码单元格中终止（os._exit、崩溃或内存不足）" in report
    assert "［笔记本中没有它的检查单元格：在笔记本末尾评分］" in report
    assert "无法求值 `vee`：NameError: name 'vee' is not defined；第 " in report
    assert "没有本课程的练习" in report


def test_the_english_pages_and_the_csv_keep_the_english(graded):
    root = graded["root"]
    assert (root / "zh" / "grades.csv").read_bytes() == (root / "en" / "grades.csv").read_bytes()
    english = (root / "en" / "report.html").read_text(encoding="utf-8")
    assert "the notebook did not finish within 20 s (code cell 2 was running)" in english
    assert "no exercises of this course" in english


def test_a_said_text_is_its_english_and_crosses_processes_and_json():
    said = Said(
        "{detail}; code cell {cell} raised {error}",
        detail=Said("the grader's cell raised {error}", error=Said("no result")),
        cell=4,
        error="NameError: x",
    )
    assert said == "the grader's cell raised no result; code cell 4 raised NameError: x"
    for copy in (pickle.loads(pickle.dumps(said)), from_json(said.to_json())):
        assert copy == said and in_language(copy, words("zh")) == in_language(said, words("zh"))
    assert in_language(said, words("zh")) == (
        "评分程序的单元格抛出了 没有结果；第 4 个代码单元格抛出了 NameError: x"
    )
    listed = Said("{problems}", problems=[Said("the grader's first cell did not run")] * 2)
    assert in_language(listed, words("zh")) == "；".join(["评分程序的第一个单元格没有运行"] * 2)
    assert in_language("练习 01.1：正确 - x", words("zh")) == "练习 01.1：正确 - x"  # as it is


def test_the_progress_lines_are_in_the_reports_language(graded):
    lines = graded["progress"].splitlines()
    assert "died 01_died.ipynb: 4 道练习中 0 道正确" in " ".join(lines)
    assert any(line.endswith("other notes.ipynb: 没有本课程的练习：既没有对已知练习的 "
                             'check("NN.k", ...) 调用，文件名也不是以含练习的笔记本编号开头')
               for line in lines)  # fmt: skip
    assert "correct" not in graded["progress"]
