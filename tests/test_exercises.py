"""Every exercise of every notebook: the solution is correct, the placeholder not attempted yet.

The catalogued mistakes of each exercise are tested in ``tests/test_exercises_nbNN.py``.
"""

import re

import nbformat
import pytest
from exercise_helpers import NOTEBOOKS, evaluate_answer, exercises_in, solution_notebooks

from slamcourse.exercises import load_all, run_check

load_all()  # register every notebook's checks before run_check is called
CASES = [(path, ex) for path in solution_notebooks() for ex in exercises_in(path)]
IDS = [ex[0] for _, ex in CASES]


@pytest.mark.parametrize(("path", "exercise"), CASES, ids=IDS)
def test_reference_solution_is_correct(path, exercise):
    exercise_id, source, expression = exercise
    line = run_check(exercise_id, evaluate_answer(source, expression))
    assert line.startswith(f"Exercise {exercise_id}: correct - "), line


@pytest.mark.parametrize(("path", "exercise"), CASES, ids=IDS)
def test_student_placeholder_is_not_attempted(path, exercise):
    exercise_id = exercise[0]
    student = {ex[0]: ex for ex in exercises_in(NOTEBOOKS / path.name)}[exercise_id]
    line = run_check(exercise_id, evaluate_answer(student[1], student[2]))
    assert line.startswith(f"Exercise {exercise_id}: not attempted yet - "), line


def test_every_registered_exercise_is_in_its_notebook_once():
    in_notebooks = sorted(IDS)
    assert in_notebooks == sorted(set(in_notebooks)), "an exercise is checked twice"
    assert sorted(load_all()) == in_notebooks


@pytest.mark.parametrize("path", solution_notebooks(), ids=lambda p: p.name)
def test_each_exercise_has_a_task_cell_with_its_kind(path):
    registry = load_all()
    text = "\n".join(c.source for c in nbformat.read(path, 4).cells if c.cell_type == "markdown")
    for exercise_id, *_ in exercises_in(path):
        kind = registry[exercise_id].kind
        assert re.search(rf"Exercise {re.escape(exercise_id)} \({kind}\)", text), exercise_id


def _stored_text(path) -> str:
    """Every text/plain and stream output stored in a notebook, joined."""
    parts = []
    for cell in nbformat.read(path, 4).cells:
        for out in cell.get("outputs", []):
            parts.append(out.get("text", "") + out.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


@pytest.mark.parametrize("path", solution_notebooks(), ids=lambda p: p.name)
def test_an_explanation_shows_in_the_solution_but_never_in_the_student_notebook(path):
    solved, untouched = _stored_text(path), _stored_text(NOTEBOOKS / path.name)
    for exercise_id, *_ in exercises_in(path):
        reveal = load_all()[exercise_id].reveal
        if reveal is not None:
            assert reveal in solved, exercise_id
            assert reveal not in untouched, exercise_id
