"""What ``python -m slamcourse grade`` writes: ``grades.csv``, ``summary.csv``, ``scores.csv``,
``report.html`` (and with ``--feedback`` the pages of :mod:`~slamcourse.course.grade_feedback`).

``report.html`` is one self-contained file (its figures are PNGs embedded as base64, no script,
no link to fetch): the class at a glance (:mod:`~slamcourse.course.grade_gradebook`), a table of
the class's statuses per exercise, then per exercise a bar of those statuses and of its most
frequent catalogued mistakes, then a table per student. Everything a
student chose (folder and file names, what their code raised) is HTML-escaped; in the CSV files a
cell that a spreadsheet would read as a formula (``=``, ``+``, ``-``, ``@``) gets a leading ``'``.

``report.html`` and the feedback pages are written in the language of ``--lang``
(:mod:`~slamcourse.course.grade_language`); the CSV files are data, English in every language.

In the class statistics each submission counts once per exercise: with two copies of a notebook
in one submission, its better grade counts (``grades.csv`` and the student tables show both).
"""

from __future__ import annotations

import base64
import csv
import html
import io
from collections import Counter, defaultdict
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path

from ..exercises import load_all
from ..exercises._language import speaking, translate
from .grade_feedback import write_feedback
from .grade_gradebook import STATUS_COLOURS, class_glance
from .grade_gradebook import STYLE as GLANCE_STYLE
from .grade_language import ENGLISH, in_language, words
from .grade_scores import (
    SCORE_COLUMNS,
    best_grades,
    notebook_score,
    number_text,
    percent,
    student_scores,
)
from .grade_types import STATUSES, Grade, Result

GRADE_COLUMNS = ("submission", "notebook", "exercise", "status", "mistake", "detail", "hints")
SUMMARY_COLUMNS = ("submission", "notebook", "correct", "total", "note", "score", "percent")
TOP_MISTAKES = 5
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def spreadsheet_safe(value: str) -> str:
    """``value`` with a leading ``'`` if a spreadsheet would run it as a formula."""
    return "'" + value if value.startswith(FORMULA_START) else value


def _write_csv(path: Path, columns: tuple[str, ...], rows) -> None:
    with open(path, "w", encoding="utf-8", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        writer.writerows([spreadsheet_safe(str(cell)) for cell in row] for row in rows)


def _numbers(grades: list[Grade]) -> frozenset[str]:
    """The course notebooks (``03``) a notebook's exercises belong to."""
    return frozenset(g.exercise.split(".")[0] for g in grades if g.exercise)


def summary_rows(results: list[Result], points: dict[str, float]) -> list[tuple]:
    """One row per submission and notebook: correct, total, a note (copies, no exercises), the
    score (points of the correct exercises) and its percent of the notebook's points."""
    copies = defaultdict(list)
    for r in results:
        if r.grades:
            copies[r.job.submission, _numbers(r.grades)].append(r.job.notebook)
    rows = []
    for r in results:
        note = r.note
        same = copies.get((r.job.submission, _numbers(r.grades)), [])
        if len(same) > 1:
            others = ", ".join(n for n in same if n != r.job.notebook)
            note = f"one of {len(same)} copies of these exercises in this submission ({others})"
        correct = sum(g.status == "correct" for g in r.grades)
        score, out_of = notebook_score(r.grades, points)
        rows.append(
            (
                r.job.submission,
                r.job.notebook,
                correct,
                sum(bool(g.exercise) for g in r.grades),
                note,
                number_text(score),
                percent(score, out_of),
            )
        )
    return rows


def _figure_png(exercise: str, grades: list[Grade], tr: Callable[..., str]) -> str:
    """Base64 PNG: the class's statuses of one exercise, and its most frequent mistakes."""
    import matplotlib
    from matplotlib import font_manager
    from matplotlib.figure import Figure

    from .notebook import CJK_FONTS

    installed = {font.name for font in font_manager.fontManager.ttflist}
    fonts = ["DejaVu Sans", *[f for f in CJK_FONTS if f in installed][:1]]  # Chinese glyphs
    statuses = Counter(g.status for g in grades)
    mistakes = Counter(g.mistake for g in grades if g.mistake).most_common(TOP_MISTAKES)
    with matplotlib.rc_context({"font.family": fonts}):
        fig = Figure(figsize=(9, 2.6), layout="constrained")
        left, right = fig.subplots(1, 2, width_ratios=(1, 1.3))
        shown = [s for s in STATUSES if statuses[s]]
        left.barh(
            [tr(s) for s in shown],
            [statuses[s] for s in shown],
            color=[STATUS_COLOURS[s] for s in shown],
        )
        left.invert_yaxis()
        left.set_xlabel(tr("submissions"))
        left.set_title(tr("Exercise {exercise}: status", exercise=exercise), fontsize=10)
        if mistakes:
            names = [_plain(name, 45) for name, _ in mistakes]
            right.barh(names, [n for _, n in mistakes], color=STATUS_COLOURS["wrong"])
            right.invert_yaxis()
            right.set_xlabel(tr("submissions"))
        else:
            right.text(0.5, 0.5, tr("no catalogued mistake"), ha="center", va="center")
            right.set_axis_off()
        right.set_title(tr("most frequent mistakes"), fontsize=10)
        for axes in (left, right):
            axes.xaxis.get_major_locator().set_params(integer=True)
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=80, metadata={"Software": None})
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _plain(text: str, width: int) -> str:
    """``text`` shortened to ``width`` characters, with ``$`` not read as matplotlib maths."""
    short = text if len(text) <= width else text[: width - 1] + "…"
    return short.replace("$", r"\$")


def _cells(values, tag: str = "td") -> str:
    return "".join(f"<{tag}>{html.escape(str(v))}</{tag}>" for v in values)


STYLE = (
    GLANCE_STYLE
    + """body{font-family:sans-serif;margin:2em;max-width:75em}
table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #ccc;padding:.2em .5em;
text-align:left;vertical-align:top}th{background:#eee}td.detail{font-size:85%;max-width:45em}
img{max-width:100%}"""
)


def _heading(exercise: str, lang: str, tr: Callable[..., str]) -> str:
    """``Exercise 03.1 (implement): <its task>``, the task in ``lang`` from the checks'
    catalogue."""
    known = load_all().get(exercise)
    if not known:
        return tr("Exercise {exercise}", exercise=exercise)
    with speaking(lang):
        task = translate(known.todo)
    return tr(
        "Exercise {exercise} ({kind}): {task}", exercise=exercise, kind=tr(known.kind), task=task
    )


def report_html(
    results: list[Result],
    points: dict[str, float],
    sandbox: str = "",
    lang: str = "en",
    tr: Callable[..., str] = ENGLISH,
) -> str:
    """The text of ``report.html``; ``sandbox`` says what the kernels ran in; ``tr``
    (:func:`~slamcourse.course.grade_language.words`) writes it in ``lang``."""
    by_exercise = best_grades(results)
    submissions = sorted({r.job.submission for r in results})
    said = " " + tr("Sandbox: {sandbox}.", sandbox=html.escape(sandbox)) if sandbox else ""
    about = tr(
        "{submissions} submissions, {notebooks} notebooks, graded {when} UTC. Each "
        "submission counts once per exercise (its best copy).",
        submissions=len(submissions),
        notebooks=len(results),
        when=f"{datetime.now(UTC):%Y-%m-%d %H:%M}",
    )
    columns = ["exercise", *STATUSES, "most frequent mistake", "hints asked for"]
    parts = [
        f"<!DOCTYPE html><html lang='{lang}'><head><meta charset='utf-8'><title>"
        f"{tr('Grades')}</title><style>{STYLE}</style></head><body>"
        f"<h1>{tr('Grades of the class')}</h1><p>{about}{said}</p>",
        class_glance(results, points, tr),
        f"<h2>{tr('Per exercise')}</h2><table><tr>" + _cells(map(tr, columns), "th") + "</tr>",
    ]
    for exercise, grades in by_exercise.items():
        statuses = Counter(g.status for g in grades.values())
        top = Counter(g.mistake for g in grades.values() if g.mistake).most_common(1)
        frequent = tr("{name} ({count})", name=top[0][0], count=top[0][1]) if top else ""
        parts.append(
            "<tr>"
            + _cells(
                [
                    exercise,
                    *(statuses[s] for s in STATUSES),
                    frequent,
                    sum(g.hints for g in grades.values()),
                ]
            )
            + "</tr>"
        )
    parts.append("</table>")
    for exercise, grades in by_exercise.items():
        png = _figure_png(exercise, list(grades.values()), tr)
        alt = tr("statuses and mistakes of exercise {exercise}", exercise=exercise)
        parts.append(
            f"<h3>{html.escape(_heading(exercise, lang, tr))}</h3>"
            f"<img alt='{html.escape(alt)}' src='data:image/png;base64,{png}'>"
        )
    ungraded = [r for r in results if not r.grades]
    if ungraded:
        parts.append(
            f"<h2>{tr('Notebooks without exercises')}</h2><table><tr>"
            + _cells(map(tr, ["submission", "notebook", "why"]), "th")
            + "</tr>"
        )
        parts += [
            "<tr>" + _cells([r.job.submission, r.job.notebook, in_language(r.note, tr)]) + "</tr>"
            for r in ungraded
        ]
        parts.append("</table>")
    parts.append(f"<h2>{tr('Per student')}</h2>")
    for submission in submissions:
        rows = [g for r in results if r.job.submission == submission for g in r.grades]
        correct = sum(g.status == "correct" for g in rows)
        title = tr(
            "{submission}: {correct} of {total} correct",
            submission=submission,
            correct=correct,
            total=len(rows),
        )
        parts.append(
            f"<h3>{html.escape(title)}</h3>"
            "<table><tr>" + _cells(map(tr, GRADE_COLUMNS[1:]), "th") + "</tr>"
        )
        for g in rows:
            parts.append(
                "<tr>"
                + _cells([g.notebook, g.exercise, tr(g.status), g.mistake])
                + f"<td class='detail'>{html.escape(in_language(g.detail, tr))}</td>"
                + _cells([g.hints])
                + "</tr>"
            )
        parts.append("</table>")
    parts.append("</body></html>\n")
    return "".join(parts)


def write_outputs(
    out: Path,
    results: list[Result],
    points: dict[str, float] | None = None,
    sandbox: str = "",
    feedback: bool = False,
    lang: str = "en",
) -> None:
    """Write ``grades.csv``, ``summary.csv``, ``scores.csv`` and ``report.html`` into ``out``
    (created), and with ``feedback`` one page per student into ``out/feedback``; the pages in
    ``lang`` (``"en"``, ``"zh"``)."""
    tr = words(lang)
    points = points or {}
    out.mkdir(parents=True, exist_ok=True)
    rows = [[getattr(g, c) for c in GRADE_COLUMNS] for r in results for g in r.grades]
    _write_csv(out / "grades.csv", GRADE_COLUMNS, rows)
    _write_csv(out / "summary.csv", SUMMARY_COLUMNS, summary_rows(results, points))
    _write_csv(out / "scores.csv", SCORE_COLUMNS, student_scores(results, points))
    (out / "report.html").write_text(
        report_html(results, points, sandbox, lang, tr), encoding="utf-8"
    )
    if feedback:
        write_feedback(out / "feedback", results, points, tr)
