"""Grading one submitted notebook: which exercises it has, and a run in a fresh Jupyter kernel.

:func:`grade_notebook` reads the notebook and plans where each exercise is graded
(:mod:`~slamcourse.course.grade_plan`), copies its folder and the package into a temporary
workspace (:mod:`~slamcourse.course.grade_folder`), adds the grader's cells
(:mod:`~slamcourse.course.grade_cells`), runs it top to bottom in a fresh Jupyter kernel that
keeps no output (:mod:`~slamcourse.course.grade_client`), and turns the grader cells' results
into one grade per exercise (:mod:`~slamcourse.course.grade_verdict`).
"""

from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path

from .grade_cells import grading_run
from .grade_client import run_notebook
from .grade_folder import make_workspace, package_hashes
from .grade_language import Said
from .grade_plan import check_calls, expected_exercises, grading_plan
from .grade_types import PLAIN, Course, Grade, Job, Result, Settings
from .grade_verdict import grades_of_run


def _unreadable(job: Job, course: Course, error: Exception) -> Result:
    said = f"{type(error).__name__}: {' '.join(str(error).split())}"
    reason = Said("not a readable notebook: {error}", error=said[:475])
    exercises = expected_exercises(course, Path(job.path).name, []) or [""]
    return Result(
        job,
        [Grade(job.submission, job.notebook, e, "unreadable", "", reason) for e in exercises],
        note=Said("unreadable"),
    )


def grade_notebook(job: Job, course: Course, settings: Settings = PLAIN) -> Result:
    """Grade one notebook: one :class:`Grade` per exercise, or none and a note saying why."""
    import nbformat

    path = Path(job.path)
    try:
        nb = nbformat.reads(path.read_text(encoding="utf-8"), as_version=4)
        cells = [cell.source for cell in nb.cells if cell.cell_type == "code"]
    except Exception as exc:  # any unreadable file gets its status
        return _unreadable(job, course, exc)
    calls = [call for source in cells for call in check_calls(source)]
    exercises = expected_exercises(course, path.name, calls)
    if not exercises:
        return Result(
            job,
            note=Said(
                'no exercises of this course: no check("NN.k", ...) call of a known exercise, '
                "and the name does not start with a notebook number that has exercises"
            ),
        )
    plan = grading_plan(course, cells, exercises)
    with tempfile.TemporaryDirectory(prefix="slamcourse-grade-") as tmp:
        space = make_workspace(Path(tmp), path)
        hashes = package_hashes(space.package)
        run = grading_run(nb, plan, space.lib)
        outcome = run_notebook(run, job, space, settings.sandbox, settings.exam)
        now = package_hashes(space.package)
        changed = sorted(n for n in set(now) | set(hashes) if now.get(n) != hashes.get(n))
        grades = grades_of_run(job, plan, exercises, run, outcome)
    if changed:
        detail = Said(
            "the notebook changed the course's files: {files}", files=", ".join(changed[:5])
        )
        grades = [replace(g, status="tampered", mistake="", detail=detail) for g in grades]
    return Result(job, grades, failed=bool(outcome.stop and outcome.stop.startswith("failed")))
