"""Every exercise of every notebook: the solution is correct, the placeholder not attempted yet,
a throwaway answer is not told the solution, the hints hold no code and stay out of the student
notebooks.

The catalogued mistakes of each exercise are tested in ``tests/test_exercises_nbNN.py``.
"""

import re

import nbformat
import numpy as np
import pytest
import sympy as sp
from exercise_helpers import (
    LANGUAGES,
    NOTEBOOKS,
    TRANSLATED,
    evaluate_answer,
    exercises_in,
    in_language,
    solution_notebooks,
    solution_region,
    task_text,
)

from slamcourse.exercises import load_all, run_check
from slamcourse.exercises._language import speaking, translate

load_all()  # register every notebook's checks before run_check is called
CASES = [(path, ex) for path in solution_notebooks() for ex in exercises_in(path)]
IDS = [ex[0] for _, ex in CASES]


#: How each language's line starts: correct, not attempted yet, not yet right.
OPENINGS = {
    "en": (
        "Exercise {}: correct - ",
        "Exercise {}: not attempted yet - ",
        "Exercise {}: not yet right - ",
    ),
    "zh": ("练习 {}：正确 - ", "练习 {}：尚未作答 - ", "练习 {}：还不对 - "),
}


@pytest.mark.parametrize(("path", "exercise"), CASES, ids=IDS)
def test_reference_solution_is_correct(path, exercise):
    exercise_id, source, expression = exercise
    line = run_check(exercise_id, evaluate_answer(source, expression))
    assert line.startswith(f"Exercise {exercise_id}: correct - "), line
    for lang in LANGUAGES:
        other = in_language(lang, exercise_id, evaluate_answer(source, expression))
        assert other.startswith(OPENINGS[lang][0].format(exercise_id)), other


@pytest.mark.parametrize(("path", "exercise"), CASES, ids=IDS)
def test_student_placeholder_is_not_attempted(path, exercise):
    exercise_id = exercise[0]
    student = {ex[0]: ex for ex in exercises_in(NOTEBOOKS / path.name)}[exercise_id]
    line = run_check(exercise_id, evaluate_answer(student[1], student[2]))
    assert line.startswith(f"Exercise {exercise_id}: not attempted yet - "), line
    for lang in LANGUAGES:
        other = in_language(lang, exercise_id, evaluate_answer(student[1], student[2]))
        assert other.startswith(OPENINGS[lang][1].format(exercise_id)), other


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


# --- no answer before the work ------------------------------------------------------------------
#
# A throwaway answer (0, zeros, the identity, (0, 0, 0), a function returning one of those or its
# input) is told what is wrong, never the solution's value nor its code. The feedback checked is
# the line (with its tip, not in exam mode a superset of what exam mode shows); a predict
# exercise's reveal= explanation is shown below it by design, once an answer in the task's form
# is given, and is off in exam mode.

THROWAWAY_VALUES = (
    0,
    0.0,
    1.0,
    (0, 0, 0),
    (0.0, 0.0, 0.0),
    np.zeros(3),
    np.zeros(4),
    np.eye(3),
    np.eye(4),
    [1.0, 0.0, 0.0, 0.0],
    "a",
    True,
)


def _throwaway_functions():
    sym_zero, sym_eye = sp.zeros(3, 1), sp.eye(3)
    return [
        lambda *a: 0.0,
        lambda *a: np.zeros(2),
        lambda *a: np.zeros(3),
        lambda *a: np.zeros(4),
        lambda *a: np.zeros((3, 3)),
        lambda *a: np.eye(3),
        lambda *a: np.eye(4),
        lambda *a: (0.0, 0.0, 0.0),
        lambda *a: a[0],
        lambda *a: [1.0, 0.0, 0.0, 0.0],
        lambda *a: (np.zeros(3), 0.0),
        lambda *a: (np.eye(3), np.eye(3)),
        lambda *a: sym_zero,
        lambda *a: sym_eye,
        lambda *a: (sym_eye, sym_eye, 1),
        lambda *a: (0, sym_zero),
    ]


def _like(value, fill):
    """``value``'s structure with every number, truth value and letter replaced by a throwaway."""
    if isinstance(value, bool | np.bool_):
        return bool(fill)
    if isinstance(value, str):
        return "a"
    if isinstance(value, tuple | list):
        return type(value)(_like(v, fill) for v in value)
    if isinstance(value, np.ndarray):
        if fill == "eye" and value.ndim == 2 and value.shape[0] == value.shape[1]:
            return np.eye(len(value))
        return np.full(value.shape, 0.0 if fill == "eye" else float(fill))
    return 0.0 if fill == "eye" else float(fill)


def _numbers(value):
    """Every float in a (nested) answer: arrays, tuples, lists, scalars; not bools or strings."""
    if isinstance(value, bool | np.bool_ | str) or value is None:
        return []
    if isinstance(value, dict):
        return [x for v in value.values() for x in _numbers(v)]
    if isinstance(value, tuple | list):
        return [x for v in value for x in _numbers(v)]
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return []
    return [float(x) for x in arr.ravel() if np.isfinite(x)]


def _forms(x):
    """How a number is usually written: 2.0944, 2.094, 2.09440, 120, 120.0, 1.047e-05, ...

    A value's magnitude, but -1 keeps its sign (1 is in every other sentence).
    """
    if x == -1.0:
        return {"-1", "-1.0"}
    x = abs(x)
    forms = {
        f"{x:g}",
        f"{x:.3g}",
        f"{x:.4g}",
        f"{x:.5g}",
        f"{x:.6g}",
        f"{x:.4f}",
        f"{x:.3f}",
        repr(x),
    }
    if x == round(x):
        forms |= {str(int(x)), f"{x:.1f}"}
    # a rounded form with fewer than 3 digits (0.9999996 as "1") says nothing of x
    return {
        f
        for f in forms
        if f.strip("0.") != ""
        and (float(f) == x or len(f.split("e")[0].replace(".", "").lstrip("0")) >= 3)
    }


def _written_in(form, text):
    return re.search(rf"(?<![\w.])(?<![eE][-+]){re.escape(form)}(?![\d])", text) is not None


def _case_parameters(module):
    """The numbers of a check module's tables: the cases' inputs, which a diagnosis may name."""
    values = set()
    for name, value in vars(module).items():
        if name.isupper():
            values.update(round(abs(x), 12) for x in _numbers(value))
    return values


def _tokens(code):
    import io
    import tokenize

    try:
        return [
            t
            for t in tokenize.generate_tokens(io.StringIO(code).readline)
            if t.type
            not in (
                tokenize.NEWLINE,
                tokenize.NL,
                tokenize.ENDMARKER,
                tokenize.INDENT,
                tokenize.DEDENT,
                tokenize.COMMENT,
            )
        ]
    except (tokenize.TokenError, IndentationError):
        return []


def _is_code(snippet):
    """True if a snippet is code, not maths: a statement (an assignment, an ``if``, a
    ``return``), or an expression that calls, indexes, reads an attribute or uses @."""
    import ast

    try:
        tree = ast.parse(snippet.strip())
    except SyntaxError:
        return any(name in snippet for name in ("np.", "sp.", "sc.", "math."))
    if any(not isinstance(statement, ast.Expr) for statement in tree.body):
        return True
    return any(
        isinstance(node, ast.Call | ast.Subscript | ast.Attribute | ast.MatMult)
        for node in ast.walk(tree)
    )


def solution_snippets(region, task):
    """The solution's code: its lines and key expressions of 5 tokens or more that are code (not
    a tuple of names or numbers that maths writes alike), less what the task itself writes,
    with whitespace removed."""
    import ast
    import textwrap

    code = textwrap.dedent(region)
    found = {line.split("#")[0].strip() for line in code.splitlines()}
    try:
        found |= {
            ast.unparse(node)
            for node in ast.walk(ast.parse(code))
            if isinstance(node, ast.expr | ast.stmt)
        }
    except SyntaxError:
        pass
    squeeze = "".join(task.split())
    snippets = {"".join(s.split()) for s in found if len(_tokens(s)) >= 5 and _is_code(s)}
    return {s for s in snippets if s not in squeeze}


def leaks(text, values, snippets):
    """What of the solution ``text`` gives away: its values' usual forms and its code."""
    squeezed = "".join(text.split())
    shown = sorted({f for x in values for f in _forms(x) if _written_in(f, text)})
    return shown + sorted(s for s in snippets if s in squeezed)


def _solution_values(exercise_id, kind, answer, module, task):
    """The numbers a throwaway must not learn: a value answer's, or what the solution function
    returns on the check's cases (less the cases' own parameters and round numbers)."""
    if kind in ("compute", "predict"):
        given = {round(abs(x), 12) for x in map(float, re.findall(r"\d+\.?\d*(?:e-?\d+)?", task))}
        return {
            x for x in _numbers(answer) if x not in (0.0, 1.0) and round(abs(x), 12) not in given
        }
    outputs = []

    def recording(*args):
        out = answer(*args)
        outputs.append(out)
        return out

    run_check(exercise_id, recording)
    public = _case_parameters(module)
    return {
        x
        for out in outputs
        for x in _numbers(out)
        if abs(x - round(x, 2)) > 1e-9 and round(abs(x), 12) not in public
    }


@pytest.mark.parametrize(("path", "exercise"), CASES, ids=IDS)
def test_a_throwaway_answer_is_not_told_the_solution(path, exercise):
    import importlib

    exercise_id, source, expression = exercise
    registry = load_all()
    kind = registry[exercise_id].kind
    answer = evaluate_answer(source, expression)
    task = task_text(path, exercise_id)
    module = importlib.import_module(f"slamcourse.exercises.nb{exercise_id[:2]}")
    values = _solution_values(exercise_id, kind, answer, module, task)
    snippets = solution_snippets(solution_region(source), task)
    if kind in ("compute", "predict"):
        throwaways = [*THROWAWAY_VALUES, _like(answer, 0), _like(answer, 1), _like(answer, "eye")]
    else:
        throwaways = _throwaway_functions()
    found = {}
    for throwaway in throwaways:
        feedback = run_check(exercise_id, throwaway)
        for lang in LANGUAGES:  # the same verdict, and no more given away, in every language
            other = in_language(lang, exercise_id, throwaway)
            assert (other.status, other.mistake) == (feedback.status, feedback.mistake), other
            if other.status == "wrong":
                assert other.startswith(OPENINGS[lang][2].format(exercise_id)), other
                found.update({str(other): leaks(str(other), values, snippets)})
        if feedback.status == "wrong":
            found[str(feedback)] = leaks(str(feedback), values, snippets)
    found = {line: given_away for line, given_away in found.items() if given_away}
    assert not found, found


@pytest.mark.parametrize(("path", "exercise"), CASES, ids=IDS)
def test_hints_are_graded_and_hold_no_code_of_the_solution(path, exercise):
    exercise_id, source, _ = exercise
    hints = load_all()[exercise_id].hints
    assert 2 <= len(hints) <= 4
    assert len(set(hints)) == len(hints)
    snippets = solution_snippets(solution_region(source), task_text(path, exercise_id))
    for text in hints:
        assert not leaks(text, (), snippets), (text, leaks(text, (), snippets))
        for lang in LANGUAGES:
            with speaking(lang):
                translated = translate(text)
            assert not leaks(translated, (), snippets), (translated, exercise_id)
            assert (
                exercise_id[:2] not in TRANSLATED
                or translated != text
                or not re.search("[A-Za-z]{3}", text)
            ), ("untranslated hint", exercise_id, text)


@pytest.mark.parametrize("path", solution_notebooks(), ids=lambda p: p.name)
def test_the_student_notebook_shows_no_hint(path):
    for lang in ("en", *LANGUAGES):
        student = NOTEBOOKS / (path.name if lang == "en" else f"{lang}/{path.name}")
        text = _stored_text(student) + "\n".join(c.source for c in nbformat.read(student, 4).cells)
        with speaking(lang):
            for exercise_id, *_ in exercises_in(path):
                for hint_text in load_all()[exercise_id].hints:
                    assert translate(hint_text) not in text, (lang, exercise_id, hint_text)


@pytest.mark.parametrize("path", solution_notebooks(), ids=lambda p: p.name)
@pytest.mark.parametrize("lang", LANGUAGES)
def test_a_translated_notebook_explains_in_its_language_once_answered(path, lang):
    """The Chinese solution shows each explanation in Chinese, the student notebook none; the
    Chinese notebooks' checks answer in Chinese (their setup sets the language)."""
    solved = _stored_text(NOTEBOOKS / lang / "solutions" / path.name)
    untouched = _stored_text(NOTEBOOKS / lang / path.name)
    for exercise_id, *_ in exercises_in(path):
        assert OPENINGS[lang][0].format(exercise_id) in solved, exercise_id
        assert OPENINGS[lang][1].format(exercise_id) in untouched, exercise_id
        reveal = load_all()[exercise_id].reveal
        if reveal is not None:
            with speaking(lang):
                translated = translate(reveal)
            assert translated in solved, exercise_id
            assert translated not in untouched and reveal not in untouched, exercise_id
