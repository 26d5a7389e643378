"""``--feedback``: one small self-contained HTML page per student, ``feedback/<submission>.html``.

A page holds that submission's grades only: per notebook and exercise the status, the check's
line (its diagnosis and, outside exam mode, the catalogued mistake's tip), the name of the
mistake, and the hints asked for; then the score. No script, no link to fetch, every text of
the student's escaped, and nothing about other students. The page is in the report's language
(``--lang``); the check's lines are the checks' own, in the language of the notebook graded.
File names keep letters, digits, ``.``, ``-`` and ``_`` of the submission's name (anything
else becomes ``_``; a name taken twice gets ``-2``, ``-3``, ...).
"""

from __future__ import annotations

import html
import re
from collections.abc import Callable
from pathlib import Path

from .grade_gradebook import STATUS_COLOURS
from .grade_language import ENGLISH, in_language
from .grade_scores import notebook_score, number_text, percent
from .grade_types import Result

STYLE = """body{font-family:sans-serif;margin:2em;max-width:60em}table{border-collapse:collapse;
margin:.5em 0 1.5em}td,th{border:1px solid #ccc;padding:.3em .5em;text-align:left;
vertical-align:top}th{background:#eee}td.detail{font-size:90%}span.status{color:#fff;
padding:0 .4em;white-space:nowrap}"""
FEEDBACK_COLUMNS = ("exercise", "status", "what the check says", "mistake", "hints asked for")


def file_names(submissions: list[str]) -> dict[str, str]:
    """A safe, distinct file name (``alice.html``) for each submission."""
    names: dict[str, str] = {}
    taken: set[str] = set()
    for submission in submissions:
        stem = re.sub(r"[^A-Za-z0-9._-]", "_", submission).strip(".") or "submission"
        name, number = f"{stem}.html", 1
        while name.lower() in taken:
            number += 1
            name = f"{stem}-{number}.html"
        taken.add(name.lower())
        names[submission] = name
    return names


def _status(status: str, tr: Callable[..., str]) -> str:
    return (
        f"<span class='status' style='background:{STATUS_COLOURS[status]}'>"
        f"{html.escape(tr(status))}</span>"
    )


def feedback_html(
    submission: str,
    results: list[Result],
    points: dict[str, float],
    tr: Callable[..., str] = ENGLISH,
) -> str:
    """The page of one submission, from its notebooks' results, in the language of ``tr``
    (:func:`~slamcourse.course.grade_language.words`)."""
    name = html.escape(submission)
    parts = [
        f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>"
        f"{tr('Feedback: {submission}', submission=name)}</title><style>{STYLE}</style>"
        f"</head><body><h1>{tr('Feedback for {submission}', submission=name)}</h1>"
    ]
    for result in results:
        parts.append(f"<h2>{html.escape(result.job.notebook)}</h2>")
        if not any(g.exercise for g in result.grades):
            reason = in_language(
                result.note or (result.grades[0].detail if result.grades else ""), tr
            )
            parts.append(f"<p>{tr('Not graded: {reason}', reason=html.escape(reason))}</p>")
            continue
        score, out_of = notebook_score(result.grades, points)
        said = tr(
            "Score: {score} of {out_of} points ({percent}%).",
            score=number_text(score),
            out_of=number_text(out_of),
            percent=percent(score, out_of),
        )
        head = "".join(f"<th>{tr(column)}</th>" for column in FEEDBACK_COLUMNS)
        parts.append(f"<p>{said}</p><table><tr>{head}</tr>")
        for g in result.grades:
            parts.append(
                f"<tr><td>{html.escape(g.exercise)}</td><td>{_status(g.status, tr)}</td>"
                f"<td class='detail'>{html.escape(in_language(g.detail, tr))}</td>"
                f"<td>{html.escape(g.mistake)}</td><td>{g.hints}</td></tr>"
            )
        parts.append("</table>")
    parts.append("</body></html>\n")
    return "".join(parts)


def write_feedback(
    folder: Path, results: list[Result], points: dict[str, float], tr: Callable[..., str] = ENGLISH
) -> None:
    """Write one page per submission into ``folder`` (created), in the language of ``tr``."""
    folder.mkdir(parents=True, exist_ok=True)
    submissions = sorted({r.job.submission for r in results})
    for submission, name in file_names(submissions).items():
        mine = [r for r in results if r.job.submission == submission]
        (folder / name).write_text(feedback_html(submission, mine, points, tr), encoding="utf-8")
