"""From a run's :class:`~slamcourse.course.grade_client.Outcome` to one :class:`Grade` per
exercise: the check's verdict, or why there is none (a timeout, a dead process, an error)."""

from __future__ import annotations

from .grade_cells import GradingRun
from .grade_client import Outcome
from .grade_language import Said, from_json
from .grade_plan import Plan
from .grade_types import Grade, Job


def _stop_text(outcome: Outcome, run: GradingRun, timeout: float) -> Said:
    """Why the run stopped, for the teacher: the cell that was running, in student numbers."""
    stop = outcome.stop or ""
    running = run.origin.get(outcome.running) if outcome.running is not None else None
    cell = (
        Said("code cell {cell}", cell=running)
        if running
        else Said("the grader's check of an answer")
    )
    if stop == "timeout":
        return Said(
            "the notebook did not finish within {timeout:g} s ({cell} was running)",
            timeout=timeout,
            cell=cell,
        )
    if stop == "died":
        return Said("the kernel died in {cell} (os._exit, a crash, or out of memory)", cell=cell)
    return Said(
        "the grader could not run the notebook: {error}", error=stop.removeprefix("failed: ")
    )


def _with_first_error(detail: str, outcome: Outcome, run: GradingRun, before: int) -> str:
    """``detail`` and the first error of a student cell before cell ``before``, if any."""
    for index in sorted(outcome.errors):
        if index < before and run.origin.get(index):
            return Said(
                "{detail}; code cell {cell} raised {error}",
                detail=detail,
                cell=run.origin[index],
                error=outcome.errors[index],
            )
    return detail


def verdict(result: dict, claimed: str, expressions: tuple[str, str | None]):
    """``(status, mistake, detail)`` of a grader cell's result for one exercise.

    A notebook that printed ``claimed`` ("Exercise NN.k: correct", or "练习 NN.k：正确"; empty
    if it did not) gets ``tampered`` unless one of the grader's evaluations (of the course's
    answer or of the notebook's own) was correct.
    """
    status, mistake = result["status"], result.get("mistake") or ""
    detail = from_json(result["said"]) if "said" in result else result["detail"]
    other = result.get("other")
    if (
        claimed
        and status not in ("correct", "tampered")
        and not (other and other["status"] == "correct")
    ):
        return (
            "tampered",
            "",
            Said(
                'the notebook printed "{claimed}" but the grader\'s check says: {detail}',
                claimed=claimed,
                detail=detail,
            ),
        )
    if other:
        graded, own = expressions
        detail = Said(
            "{detail} [graded `{graded}`, the answer of the course's check cell; the notebook's "
            "check cell passes `{own}`, which gives: {other}]",
            detail=detail,
            graded=graded,
            own=own,
            other=from_json(other["said"]) if "said" in other else other["detail"],
        )
    return status, mistake, detail


def grades_of_run(
    job: Job, plan: Plan, exercises: list[str], run: GradingRun, outcome: Outcome
) -> list[Grade]:
    """One grade per exercise, from the results of the grader's cells and how the run ended."""
    expressions = plan.expressions()
    stop = outcome.stop
    grades = []
    for exercise_id in exercises:
        cell = run.where.get(exercise_id)
        results = outcome.results.get(cell) if cell is not None else None
        mistake = ""
        if cell is None:
            status = "not attempted"
            detail: str = Said(
                'no check("{exercise}", ...) cell, and the course\'s notebooks give no answer '
                "name for it",
                exercise=exercise_id,
            )
        elif 0 not in outcome.results and stop is None:
            status = "error"
            detail = Said(
                "the grader's first cell failed: {error}",
                error=outcome.errors.get(0) or Said("no result"),
            )
        elif results is None:
            status = "timeout" if stop == "timeout" else "error"
            detail = (
                _stop_text(outcome, run, job.timeout)
                if stop
                else Said(
                    "the grader's cell raised {error}",
                    error=outcome.errors.get(cell) or Said("no result"),
                )
            )
        else:
            result = next(r for r in results if r["exercise"] == exercise_id)
            status, mistake, detail = verdict(
                result, outcome.claims.get(exercise_id, ""), expressions[exercise_id]
            )
            if status == "error":
                detail = _with_first_error(detail, outcome, run, cell)
            if exercise_id in plan.missing_check and status != "tampered":
                detail = Said(
                    "{detail} [the notebook has no check cell for it: graded at its end]",
                    detail=detail,
                )
        grades.append(
            Grade(
                job.submission,
                job.notebook,
                exercise_id,
                status,
                mistake,
                detail,
                outcome.hints.get(exercise_id, 0),
            )
        )
    return grades
