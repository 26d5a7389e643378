"""``python -m slamcourse grade`` on Chinese notebooks, and its report in Chinese (``--lang zh``).

One small class is graded once (six copies of notebook 01: the solution, the student version and
a wrong answer with a printed claim of "correct", each in English and in Chinese; no sandbox),
with ``--lang zh --feedback``; the same results are written in English too. A Chinese notebook
must get the grades of its English twin, and the language of the report must change no grade.
"""

import ast
import contextlib
import csv
import io
import re
import string
from pathlib import Path

import nbformat
import pytest

from slamcourse.course import cli, grade, grade_language
from slamcourse.course.grade_client import claims_in
from slamcourse.course.grade_feedback import FEEDBACK_COLUMNS
from slamcourse.course.grade_language import ZH, words
from slamcourse.course.grade_report import GRADE_COLUMNS, write_outputs
from slamcourse.course.grade_types import STATUSES
from slamcourse.exercises._framework import KINDS

ROOT = Path(__file__).resolve().parents[2]
NAME = "01_points_vectors_frames.ipynb"
EDITIONS = {"en": ROOT / "notebooks", "zh": ROOT / "notebooks" / "zh"}
#: The wrong answer of 01.1 (R^T p + t, a catalogued mistake), inserted after the solution.
WRONG_01_1 = """def body_to_world_2d(x, y, theta, p_body):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]]).T @ p_body + np.array([x, y])"""
#: 01.2 left undone, then the check's line of a correct answer printed by hand.
CLAIMS = {"en": "Exercise 01.2: correct - trust me", "zh": "练习 01.2：正确 - 相信我"}


def _wrong(lang: str):
    """The solution of ``lang`` with a wrong 01.1 and a faked "correct" line for 01.2."""
    nb = nbformat.read(EDITIONS[lang] / "solutions" / NAME, as_version=4)
    ids = [cell.get("id") for cell in nb.cells]
    nb.cells.insert(ids.index("329026b4") + 1, nbformat.v4.new_code_cell(WRONG_01_1))
    ids = [cell.get("id") for cell in nb.cells]
    nb.cells.insert(
        ids.index("362a7a2a") + 1, nbformat.v4.new_code_cell("cross_from_determinant = None")
    )
    nb.cells.append(nbformat.v4.new_code_cell(f"print({CLAIMS[lang]!r})"))
    return nb


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The class graded once with ``--lang zh --feedback``, and its results written in English."""
    root = tmp_path_factory.mktemp("grade_zh")
    cls = root / "class"
    for lang, folder in EDITIONS.items():
        for kind, nb in (
            ("solution", nbformat.read(folder / "solutions" / NAME, as_version=4)),
            ("student", nbformat.read(folder / NAME, as_version=4)),
            ("wrong", _wrong(lang)),
        ):
            (cls / f"{lang}_{kind}").mkdir(parents=True)
            nbformat.write(nb, cls / f"{lang}_{kind}" / NAME)
    kept = []
    grade_all = grade.grade_all
    printed = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(printed):
        mp.setattr(grade, "grade_all", lambda *a, **k: kept.extend(grade_all(*a, **k)) or kept)
        status = cli.main(
            [
                "grade",
                str(cls),
                "--out",
                str(root / "zh"),
                "--jobs",
                "2",
                "--sandbox",
                "off",
                "--feedback",
                "--lang",
                "zh",
            ]
        )
    write_outputs(root / "en", kept, {}, "no sandbox", feedback=True, lang="en")
    rows = list(csv.DictReader(io.StringIO((root / "zh" / "grades.csv").read_text("utf-8"))))
    return {
        "status": status,
        "root": root,
        "rows": rows,
        "printed": printed.getvalue(),
        "by": {(r["submission"], r["exercise"]): r for r in rows},
    }


def _twin(graded, lang: str, kind: str) -> dict[str, tuple]:
    return {
        e: (r["status"], r["mistake"], r["hints"])
        for (s, e), r in graded["by"].items()
        if s == f"{lang}_{kind}"
    }


@pytest.mark.parametrize("kind", ["solution", "student", "wrong"])
def test_a_chinese_notebook_gets_the_grades_of_its_english_twin(graded, kind):
    assert graded["status"] == 0
    english, chinese = _twin(graded, "en", kind), _twin(graded, "zh", kind)
    assert set(english) == {"01.1", "01.2", "01.3", "01.4"}
    assert chinese == english


def test_statuses_mistakes_and_claims_in_both_languages(graded):
    for lang in EDITIONS:
        assert {e: s for e, (s, _, _) in _twin(graded, lang, "solution").items()} == dict.fromkeys(
            ("01.1", "01.2", "01.3", "01.4"), "correct"
        )
        assert {s for s, _, _ in _twin(graded, lang, "student").values()} == {"not attempted"}
        wrong = _twin(graded, lang, "wrong")
        assert wrong["01.1"][0] == "wrong" and wrong["01.1"][1]  # a catalogued mistake's name
        assert wrong["01.2"][0] == "tampered"  # the printed claim, in either language
        claimed = CLAIMS[lang].split(" - ")[0]
        assert graded["by"][f"{lang}_wrong", "01.2"]["detail"].startswith(
            f'the notebook printed "{claimed}" but the grader\'s check says: '
        )
        assert wrong["01.3"][0] == wrong["01.4"][0] == "correct"


def test_the_check_lines_are_in_the_language_of_the_notebook(graded):
    for lang, start in (("en", "Exercise 01.1: not yet right - "), ("zh", "练习 01.1：还不对 - ")):
        assert graded["by"][f"{lang}_wrong", "01.1"]["detail"].startswith(start)
        assert graded["by"][f"{lang}_solution", "01.4"]["detail"].startswith(
            start.replace("not yet right", "correct")
            .replace("还不对", "正确")
            .replace("01.1", "01.4")
        )


def test_the_language_of_the_report_changes_no_grade(graded):
    root = graded["root"]
    for name in ("grades.csv", "summary.csv", "scores.csv"):
        assert (root / "zh" / name).read_bytes() == (root / "en" / name).read_bytes()
    header = (root / "zh" / "grades.csv").read_text(encoding="utf-8").splitlines()[0]
    assert header == ",".join(GRADE_COLUMNS)  # the columns are data: English


def test_the_report_in_chinese(graded):
    report = (graded["root"] / "zh" / "report.html").read_text(encoding="utf-8")
    assert "<html lang='zh'>" in report and "<h1>全班成绩</h1>" in report
    assert "<th class='name'>学生</th><th>得分</th>" in report  # the glance table's header
    assert "<th class='name'>全班正确率</th>" in report and "<h2>全班一览</h2>" in report
    legend = re.search(r"<p class='legend'>(.*?)</p>", report)[1]
    for name in ("✓ 正确", "✗ 答错", "· 未作答", "E 出错", "T 超时", "! 篡改", "? 无法读取"):
        assert name in legend
    assert "<th>练习</th><th>正确</th><th>答错</th><th>未作答</th>" in report
    assert "<h3>练习 01.1（实现）：" in report  # the task from the checks' catalogue
    assert "<h3>zh_wrong：4 道练习中 2 道正确</h3>" in report
    assert "<td>答错</td>" in report and "<td>篡改</td>" in report
    english = (graded["root"] / "en" / "report.html").read_text(encoding="utf-8")
    assert "<h1>Grades of the class</h1>" in english and "<td>wrong</td>" in english
    for phrase in (
        "Grades of the class",
        "The class at a glance",
        "Per student",
        "of the class correct",
        "<td>wrong</td>",
        "(implement)",
    ):
        assert phrase not in report


def test_a_feedback_page_in_chinese(graded):
    page = (graded["root"] / "zh" / "feedback" / "zh_wrong.html").read_text(encoding="utf-8")
    assert "<h1>zh_wrong 的反馈</h1>" in page and "<title>反馈：zh_wrong</title>" in page
    assert "<p>得分：2 分（满分 4 分，50.0%）。</p>" in page
    assert "<th>练习</th><th>结果</th><th>检查的说明</th><th>常见错误</th>" in page
    assert ">答错</span>" in page and ">篡改</span>" in page
    assert "练习 01.1：还不对 - " in page  # the check's own line, in the notebook's language
    english = (graded["root"] / "zh" / "feedback" / "en_wrong.html").read_text(encoding="utf-8")
    assert "<h1>en_wrong 的反馈</h1>" in english and "Exercise 01.1: not yet right" in english
    assert "Feedback for" not in page + english


def test_the_summary_line_in_chinese(graded):
    out = graded["root"] / "zh"
    line = graded["printed"].strip()
    assert line.startswith("共 6 份提交、6 个笔记本（6 个含练习）：24 道练习中 12 道正确。已写入 ")
    assert f"{out / 'scores.csv'}、{out / 'report.html'} 和 {out / 'feedback'}。沙箱：" in line
    assert line.endswith("沙箱：没有沙箱（--sandbox off）：内核以你的身份在你的机器上运行。")
    report = (out / "report.html").read_text(encoding="utf-8")
    assert "沙箱：没有沙箱（--sandbox off）" in report


def test_claims_are_found_in_every_language_and_only_claims():
    said = (
        "练习 03.1：正确 - x\nExercise 01.2: correct - y\n练习 05.1: 正确\n"
        "练习 02.1：还不对 - z\nExercise 04.1: not yet right\n练习 06.1：尚未作答 - w"
    )
    assert claims_in(said) == {
        "03.1": "练习 03.1：正确",
        "01.2": "Exercise 01.2: correct",
        "05.1": "练习 05.1: 正确",
    }


def _templates_of_the_code() -> set[str]:
    """Every literal ``tr("...")`` and ``Said("...")`` (an explanation of a grade, written in
    the report's language) of ``slamcourse/course/grade*.py``, and the names the code passes to
    ``tr`` from tables: statuses, exercise kinds, column names."""
    found = set(STATUSES) | set(KINDS) | set(FEEDBACK_COLUMNS) | set(GRADE_COLUMNS[1:])
    found |= {
        "exercise",
        "most frequent mistake",
        "hints asked for",
        "submission",
        "notebook",
        "why",
    }
    for path in sorted((ROOT / "slamcourse" / "course").glob("grade*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Name)
                and node.func.id in ("tr", "Said")
                and node.args
                and isinstance(node.args[0], ast.Constant)
            ):
                found.add(node.args[0].value)
    return found


def _fields(template: str) -> list:
    return sorted(name for _, name, _, _ in string.Formatter().parse(template) if name)


def test_every_english_template_has_its_chinese_and_no_entry_is_left_over():
    used = _templates_of_the_code()
    assert used - set(ZH) == set(), "English templates without their Chinese"
    assert set(ZH) - used == set(), "Chinese of templates the code no longer uses"
    for english, chinese in ZH.items():
        assert _fields(chinese) == _fields(english), english


def test_the_chinese_has_full_width_punctuation():
    cjk = "[\u4e00-\u9fff]"
    for chinese in ZH.values():
        assert not re.search(rf"{cjk}[,.:;()!?]|[,:;()!?]{cjk}", chinese), chinese


def test_a_language_the_report_does_not_speak_is_refused():
    with pytest.raises(ValueError, match="report language 'fr': expected one of en, zh"):
        words("fr")
    assert grade_language.ENGLISH("{a} of {b}", a=1, b=2) == "1 of 2"
    assert words("zh")("Exercise {exercise}: status", exercise="03.1") == "练习 03.1：结果"
