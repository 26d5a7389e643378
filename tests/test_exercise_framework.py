"""The check framework: one line of feedback, never an exception, student objects untouched."""

import numpy as np
import pytest

import slamcourse.exercises as exercises
from slamcourse.exercises import _diagnosis as dg
from slamcourse.exercises import _framework as fw
from slamcourse.exercises import _shortcuts as fw_shortcuts
from slamcourse.exercises import check, load_all
from slamcourse.exercises._language import english_of, speaking


def _check_double(answer):
    f = fw.student_function(answer, "double")
    v = np.array([1.0, -2.0, 3.0])
    got = dg.as_result_array(fw.call(f, v), (3,), "double(v)")
    dg.diagnose(got, 2 * v, [dg.Mistake(-2 * v, "the sign is flipped", "no minus")], "for v")


@pytest.fixture(autouse=True, scope="module")
def registered_example():
    """Exercise 99.1, registered for these tests only (the course's registry stays as it is)."""
    fw.exercise(
        "99.1",
        kind="implement",
        todo="write double(v)",
        verified="double works",
        hints=("what does doubling do to each entry?", "scale v", "multiply by two"),
    )(_check_double)
    yield
    del fw.REGISTRY["99.1"]


def right(v):
    return 2 * v


def placeholder(v): ...


def run(answer):
    return fw.run_check("99.1", answer)


def test_correct():
    assert run(right) == "Exercise 99.1: correct - double works"
    assert (run(right).status, run(right).mistake, run(right).exercise_id) == (
        "correct",
        None,
        "99.1",
    )


@pytest.mark.parametrize("answer", [..., None, placeholder])
def test_placeholder_is_not_attempted(answer):
    assert run(answer) == "Exercise 99.1: not attempted yet - write double(v)"
    assert run(answer).status == "not attempted"


def test_feedback_refuses_an_unknown_status():
    with pytest.raises(ValueError, match="status: expected one of"):
        fw.Feedback("Exercise 99.1: fine", "99.1", "fine")


def test_catalogued_mistake_has_its_own_diagnosis():
    line = run(lambda v: -2 * v)
    assert line == (
        "Exercise 99.1: not yet right - the sign is flipped. Tip: no minus. "
        'Ask for a hint: hint("99.1")'
    )
    assert (line.status, line.mistake) == ("wrong", "the sign is flipped")


def test_a_named_mistake_is_reported_by_its_name():
    mistake = dg.Mistake(0, "you returned zero for every input", "scale v", name="zero")
    unnamed = dg.Mistake(0, "you returned\nzero", "scale v")
    assert (mistake.label, unnamed.label) == ("zero", "you returned zero")
    with pytest.raises(fw.NotYetRight) as wrong:
        dg.diagnose(0.0, 1.0, [mistake], "for v")
    assert wrong.value.mistake == "zero"


def test_unknown_wrong_answer_says_where_and_how_much_but_not_the_answer():
    line = run(lambda v: v)
    assert (line.status, line.mistake) == ("wrong", None)
    assert line == (
        "Exercise 99.1: not yet right - wrong for v: entry [2] is off by more than "
        '10 % (3 of 3 entries are off). Ask for a hint: hint("99.1")'
    )
    assert "multiply by two" not in line  # the hints are shown on request only


def test_student_exception_is_reported_not_raised():
    def broken(v):
        raise ZeroDivisionError("division\nby zero")

    line = run(broken)
    assert "your code raised ZeroDivisionError: division by zero" in line
    assert "\n" not in line


def test_wrong_shape_and_nan_are_diagnosed():
    assert "should have shape (3,), got (2,)" in run(lambda v: v[:2])
    assert "NaN or inf" in run(lambda v: np.full(3, np.nan))


def test_student_input_is_a_copy():
    def mutating(v):
        v *= 2
        return v

    assert run(mutating).startswith("Exercise 99.1: correct")


def test_answer_object_is_not_modified():
    answer = np.array([1.0, 2.0])
    run(answer)
    assert answer.tolist() == [1.0, 2.0]


def test_check_prints_one_line_and_unknown_id(capsys):
    check("99.1", right)
    check("99.7", right)
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "Exercise 99.1: correct - double works"
    assert out[1].startswith("Exercise 99.7: not yet right - there is no exercise 99.7")


def test_same_line_every_run():
    assert len({run(lambda v: v + 1) for _ in range(3)}) == 1


# --- reveal: the explanation only after an attempt ----------------------------------------------


@pytest.fixture
def predict_example():
    """Exercise 99.2, a prediction with an explanation (``reveal``)."""

    def check_two(answer):
        if fw.is_placeholder(answer):
            raise fw.NotAttempted
        if answer == "two":
            raise ValueError("the check cannot use words")
        if not isinstance(answer, int):
            raise fw.WrongForm(f"expected a whole number, got {type(answer).__name__}")
        if answer != 2:
            raise fw.NotYetRight(f"you predicted {answer}", "count again")

    fw.exercise(
        "99.2",
        kind="predict",
        todo="predict n",
        verified="n = 2",
        hints=("count", "count again"),
        reveal="Because 1 + 1 = 2.",
    )(check_two)
    yield
    del fw.REGISTRY["99.2"]


def test_the_explanation_is_shown_only_once_an_answer_is_given(predict_example):
    untouched, wrong, right_one = (fw.run_check("99.2", a) for a in (..., 3, 2))
    assert untouched.reveal is None
    assert "1 + 1" not in untouched.plain() and "1 + 1" not in untouched._repr_html_()
    assert wrong.reveal == right_one.reveal == "Because 1 + 1 = 2."
    assert right_one.plain() == "Exercise 99.2: correct - n = 2\nBecause 1 + 1 = 2."
    assert str(right_one) == "Exercise 99.2: correct - n = 2"  # the one line a grader reads
    assert "Because 1 + 1 = 2." in wrong._repr_html_()


def test_no_explanation_before_the_answer_has_the_tasks_form(predict_example):
    """A slip of form (another type, a choice not offered) or an answer the check cannot use
    predicts nothing yet: the student mends it before the explanation shows."""
    for slip in (2.5, "two"):
        feedback = fw.run_check("99.2", slip)
        assert feedback.status == "wrong" and feedback.reveal is None, feedback
        assert "1 + 1" not in feedback.plain() and "1 + 1" not in feedback._repr_html_()
    assert fw.run_check("99.2", 3).reveal == "Because 1 + 1 = 2."


@pytest.mark.parametrize(
    ("exercise_id", "slip", "prediction"),
    [
        ("02.2", [True, False], [True] * 6),
        ("03.4", ("z", "a"), ("c", "c")),
        ("04.3", 4, "a"),
        ("05.6", "xyz", "a"),
        ("06.2", (True, True, False), (True, True, True, True)),
    ],
)
def test_the_courses_predictions_hide_their_explanation_from_a_slip_of_form(
    exercise_id, slip, prediction
):
    load_all()
    slipped, predicted = fw.run_check(exercise_id, slip), fw.run_check(exercise_id, prediction)
    assert slipped.status == predicted.status == "wrong", (slipped, predicted)
    assert slipped.reveal is None and predicted.reveal is not None, slipped


def test_check_prints_the_explanation_below_the_line(predict_example, capsys):
    check("99.2", ...)
    check("99.2", 2)
    assert capsys.readouterr().out.splitlines() == [
        "Exercise 99.2: not attempted yet - predict n",
        "Exercise 99.2: correct - n = 2",
        "Because 1 + 1 = 2.",
    ]


# --- rich display -----------------------------------------------------------------------------


def test_html_display_has_a_mark_and_colour_per_status():
    looks = {line.status: line._repr_html_() for line in (run(right), run(...), run(lambda v: v))}
    assert "#2e7d32" in looks["correct"] and "\u2714" in looks["correct"]
    assert "#757575" in looks["not attempted"] and "\u25cb" in looks["not attempted"]
    assert "#d84315" in looks["wrong"] and "\u2718" in looks["wrong"]
    assert "not yet right - wrong for v: entry [2] is off" in looks["wrong"]


def test_html_escapes_the_line():
    line = fw.Feedback("Exercise 99.1: not yet right - a <b> & c", "99.1", "wrong")
    assert "a &lt;b&gt; &amp; c" in line._repr_html_()


def test_in_ipython_the_check_publishes_html_and_the_same_plain_line(monkeypatch):
    import slamcourse.exercises as exercises

    published = []

    class Publisher:
        def publish(self, data):
            published.append(data)

    class Shell:
        display_pub = Publisher()

    monkeypatch.setattr(exercises, "_ipython", Shell)
    check("99.1", right)
    assert published[0]["text/plain"] == "Exercise 99.1: correct - double works"
    assert published[0]["text/html"].count("double works") == 1


def test_ipython_pretty_text_is_the_line_without_quotes():
    from IPython.lib.pretty import pretty

    assert pretty(run(right)) == "Exercise 99.1: correct - double works"


# --- forbidden library shortcuts ----------------------------------------------------------------


def register_inverse(exercise_id, forbidden):
    """Register exercise ``exercise_id``: invert a 2x2 matrix by the formula."""
    A = np.array([[2.0, 1.0], [1.0, 1.0]])

    def check_inverse(answer):
        f = fw.student_function(answer, "inverse")
        dg.diagnose(
            dg.as_result_array(fw.call(f, A), (2, 2), "inverse(A)"), np.linalg.inv(A), [], "for A"
        )  # the check itself may use numpy's

    fw.exercise(
        exercise_id,
        kind="implement",
        todo="write inverse(A)",
        verified="inverse works",
        hints=("swap", "swap and negate"),
        forbidden=forbidden,
    )(check_inverse)


@pytest.fixture
def shortcut_example():
    """Exercise 99.3: a 2x2 inverse by the formula; numpy's and slamcourse's are forbidden."""
    register_inverse(
        "99.3",
        (
            "numpy.linalg.inv",
            "slamcourse.rotvec_to_matrix",
            "scipy.spatial.transform.Rotation",
            "sympy.Matrix.cross",
        ),
    )
    yield
    del fw.REGISTRY["99.3"]


def by_formula(A):
    (a, b), (c, d) = A
    return np.array([[d, -b], [-c, a]]) / (a * d - b * c)


def test_forbidden_library_function_raises_inside_the_students_code(shortcut_example):
    import numpy.linalg as la

    import slamcourse as sc

    assert fw.run_check("99.3", by_formula).status == "correct"
    for shortcut in (np.linalg.inv, la.inv, lambda A: la.inv(A)):
        line = fw.run_check("99.3", shortcut)
        assert (line.status, line.mistake) == ("wrong", "library shortcut")
        assert "your code calls numpy.linalg.inv" in line and "write the formula" in line
    assert np.linalg.inv is la.inv  # restored
    assert fw.call(np.linalg.inv, np.eye(2)).tolist() == [[1.0, 0.0], [0.0, 1.0]]
    line = fw.run_check("99.3", lambda A: sc.rotvec_to_matrix([0, 0, 1.0])[:2, :2])
    assert "your code calls slamcourse.rotvec_to_matrix" in line


def test_every_alias_is_blocked_and_restored_even_on_error(shortcut_example):
    import sympy as sp
    from scipy.spatial.transform import Rotation

    import slamcourse as sc
    import slamcourse.rotvec

    original = sc.rotvec_to_matrix
    namespace = {"alias": sc.rotvec_to_matrix, "Rotation": Rotation}
    exec("def via_alias(A):\n    return alias([0, 0, 1.0])", namespace)
    exec("def via_scipy(A):\n    return Rotation.from_rotvec([0, 0, 1.0]).as_matrix()", namespace)
    assert "calls slamcourse.rotvec_to_matrix" in fw.run_check("99.3", namespace["via_alias"])
    assert "calls scipy.spatial.transform.Rotation" in fw.run_check("99.3", namespace["via_scipy"])
    assert "calls sympy.Matrix.cross" in fw.run_check(
        "99.3", lambda A: sp.Matrix([1, 0, 0]).cross(sp.Matrix([0, 1, 0]))
    )

    def swallowing(A):
        try:
            return np.linalg.inv(A)
        except Exception:  # a student hiding the error must not hide the shortcut
            return by_formula(A)

    assert "calls numpy.linalg.inv" in fw.run_check("99.3", swallowing)
    assert fw.run_check("99.3", lambda A: 1 / 0).status == "wrong"
    assert sc.rotvec_to_matrix is original and slamcourse.rotvec.rotvec_to_matrix is original
    assert namespace["alias"] is original and namespace["Rotation"] is Rotation
    assert sp.Matrix([1, 0, 0]).cross(sp.Matrix([0, 1, 0])) == sp.Matrix([0, 0, 1])


def test_shortcuts_are_allowed_in_exercises_that_do_not_forbid_them():
    assert run(lambda v: np.linalg.inv(np.eye(3)) @ (2 * v)).status == "correct"


def test_introspecting_a_blocked_function_is_no_use(shortcut_example):
    def introspecting(A):
        assert not hasattr(np.linalg.inv, "__wrapped__")  # hasattr sees an AttributeError
        return by_formula(A)

    assert fw.run_check("99.3", introspecting).status == "correct"
    assert "calls numpy.linalg.inv.__call__" not in fw.run_check("99.3", np.linalg.inv)


def test_a_mistake_with_its_own_tolerance_is_recognised_beyond_the_checks_tolerance():
    loose = dg.Mistake(
        1.0 + 1e-8, "an unstable formula", "use the stable one", "unstable", tol=1e-6
    )
    with pytest.raises(fw.NotYetRight) as wrong:
        dg.diagnose(1.0 + 3e-8, 0.0, [loose], "for v", tol=1e-12)
    assert wrong.value.mistake == "unstable"
    strict = dg.Mistake(1.0 + 1e-8, "an unstable formula", "use the stable one", "unstable")
    with pytest.raises(fw.NotYetRight) as wrong:
        dg.diagnose(1.0 + 3e-8, 0.0, [strict], "for v", tol=1e-12)
    assert wrong.value.mistake is None  # not recognised within the check's own 1e-12


# --- hints on request, and exam mode ----------------------------------------------------------


@pytest.fixture(autouse=True)
def fresh_hints(monkeypatch):
    """Every test starts as a fresh kernel: no hint asked for, exam mode off."""
    monkeypatch.delenv("SLAMCOURSE_EXAM", raising=False)
    exercises.reset_hints()
    yield
    exercises.reset_hints()


def test_hints_come_one_by_one_then_there_are_no_more(capsys):
    for _ in range(4):
        exercises.hint("99.1")
    assert capsys.readouterr().out.splitlines() == [
        "Hint 1 of 3 for Exercise 99.1: what does doubling do to each entry?",
        "Hint 2 of 3 for Exercise 99.1: scale v",
        "Hint 3 of 3 for Exercise 99.1: multiply by two",
        "Exercise 99.1: no more hints - you have seen all 3. Compare your result with the "
        "check's diagnosis, case by case.",
    ]
    assert exercises.hint_counts() == {"99.1": 4}


def test_hint_counts_are_per_exercise_and_unknown_ids_count_nothing(capsys, predict_example):
    exercises.hint("99.2")
    exercises.hint("99.1")
    exercises.hint("99.2")
    exercises.hint("99.9")
    assert exercises.hint_counts() == {"99.1": 1, "99.2": 2}
    assert capsys.readouterr().out.splitlines()[-1].startswith("There is no exercise 99.9")


def test_an_exercise_has_two_to_four_hints():
    for hints in (("one",), ("1", "2", "3", "4", "5"), "a single string", ("a", "")):
        with pytest.raises(ValueError, match="hints of 99.8: expected 2 to 4 texts"):
            fw.exercise("99.8", kind="implement", todo="t", verified="v", hints=hints)
    assert "99.8" not in fw.REGISTRY


@pytest.mark.parametrize("switch", ["variable", "call"])
def test_exam_mode_turns_hints_tips_and_explanations_off(
    switch, monkeypatch, capsys, predict_example
):
    if switch == "variable":
        monkeypatch.setenv("SLAMCOURSE_EXAM", "1")
    else:
        exercises.exam_mode(True)
    assert exercises.exam_mode()
    assert run(lambda v: -2 * v) == "Exercise 99.1: not yet right - the sign is flipped."
    assert run(lambda v: v) == (
        "Exercise 99.1: not yet right - wrong for v: entry [2] is off "
        "by more than 10 % (3 of 3 entries are off)."
    )
    assert run(right) == "Exercise 99.1: correct - double works"
    assert fw.run_check("99.2", 3).reveal is None and fw.run_check("99.2", 2).reveal is None
    exercises.hint("99.1")
    assert capsys.readouterr().out == "Exercise 99.1: hints are off in exam mode.\n"
    assert exercises.hint_counts() == {"99.1": 1}  # asked for, though not shown


def test_exam_mode_call_overrides_the_variable(monkeypatch):
    monkeypatch.setenv("SLAMCOURSE_EXAM", "1")
    assert exercises.exam_mode(False) is False
    assert "Tip: no minus" in run(lambda v: -2 * v)
    exercises.reset_hints()
    assert exercises.exam_mode() is True
    for off in ("", "0", "no"):
        monkeypatch.setenv("SLAMCOURSE_EXAM", off)
        assert exercises.exam_mode() is False


# --- the generic mismatch never gives the answer away -------------------------------------------


def mismatch_of(got, expected, tol=1e-9, **options):
    with pytest.raises(fw.NotYetRight) as wrong:
        dg.diagnose(got, expected, [], "for the case", tol=tol, **options)
    return wrong.value.diagnosis


def test_a_small_error_is_shown_to_one_digit_against_the_tolerance():
    expected = np.array([5e-7, 0.2049031, -0.9734, 0.1025])
    assert mismatch_of(expected + [0, 1e-9, 0, 0], expected, tol=1e-12) == (
        "wrong for the case: entry [1] is off by 1e-9, more than the 1e-12 allowed "
        "(1 of 4 entries are off)"
    )
    assert "by 3e-7" in mismatch_of(expected + [0, 0, 3e-7, 0], expected)
    assert mismatch_of(0.5 + 2e-8, 0.5) == (
        "wrong for the case: your value is off by 2e-8, more than the 1e-9 allowed"
    )


def test_a_large_error_is_told_in_decades_without_the_expected_entries():
    R = np.array([[0.36, -0.48, 0.8], [0.8, 0.6, 0.0], [-0.48, 0.64, 0.6]])
    for throwaway in (np.zeros((3, 3)), np.eye(3), np.ones((3, 3))):
        text = mismatch_of(throwaway, R)
        assert "is off by more than 10 %" in text
        assert not any(f"{x:g}" in text for x in R.ravel() if x not in (0.0,)), text
    assert "by 1 % to 10 %" in mismatch_of(R * 1.05, R)
    assert "by 0.1 % to 1 %" in mismatch_of(R * 1.005, R)


def test_a_value_answer_is_told_no_number():
    assert mismatch_of(1.0, 120.0, conceal=True) == (
        "wrong for the case: your value is off by more than 10 %"
    )
    assert mismatch_of(-120.0, 120.0, conceal=True).endswith("and has the wrong sign")
    small = mismatch_of(120.004, 120.0, conceal=True)
    assert "less than 0.1 %" in small and "0.004" not in small and "4e-3" not in small


def test_compute_and_predict_exercises_conceal_by_default():
    def check_value(answer):
        dg.diagnose(float(answer), 120.0, [], "angle")

    fw.exercise("99.4", kind="compute", todo="t", verified="v", hints=("a", "b"))(check_value)
    try:
        line = fw.run_check("99.4", 120.3)
        assert "0.3" not in line and "off by 0.1 % to 1 %" in line, line
        assert "off by more than 10 %" in fw.run_check("99.4", 1.0)
    finally:
        del fw.REGISTRY["99.4"]


def test_up_to_sign_accepts_minus_the_answer_and_mistakes_of_either_sign():
    q = np.array([0.5, 0.5, -0.5, 0.5])
    conjugate = q * [1, -1, -1, -1]
    dg.diagnose(-q, q, [], "for q", up_to_sign=True)
    with pytest.raises(fw.NotYetRight) as wrong:
        dg.diagnose(
            -conjugate,
            q,
            [dg.Mistake(conjugate, "the conjugate", "tip", "conj")],
            "for q",
            up_to_sign=True,
        )
    assert wrong.value.mistake == "conj"
    assert "by 1e-6" in mismatch_of(-q + [1e-6, 0, 0, 0], q, up_to_sign=True)
    with pytest.raises(fw.NotYetRight):
        dg.diagnose(-q, q, [], "for q")


def test_parts_of_takes_a_tuple_apart_or_says_what_came_instead():
    """The check's expectation, then what came: the type, the length, or the odd part."""
    assert fw.parts_of(["a", "d"], 2, "two letters", "tip", each=str) == ("a", "d")
    assert fw.parts_of((1, None), 2, "a pair", "tip") == (1, None)
    came = {
        "ad": "str",
        ("a",): "a tuple of length 1",
        ("a", "b", "c"): "a tuple of length 3",
        ("a", 4): "a tuple whose item 2 is int",
        frozenset("ab"): "frozenset",
    }
    for wrong, what in came.items():
        with pytest.raises(fw.NotYetRight) as raised:
            fw.parts_of(wrong, 2, "expected two letters", "tip", each=str)
        assert raised.value.diagnosis == f"expected two letters, got {what}"
        assert raised.value.hint == "tip"


def test_case_first_puts_the_case_in_front_of_a_mistakes_diagnosis_in_every_language():
    """``case_first`` shows "{where}: {diagnosis}" (in Chinese with a full-width colon); the tip
    and the name are the mistake's, and an unnamed mistake is named by the line it shows."""

    def wrong(mistake, **kwargs):
        with pytest.raises(fw.NotYetRight) as raised:
            dg.diagnose(-1.0, 1.0, [mistake], "for q = 1", **kwargs)
        return raised.value

    named = wrong(dg.Mistake(-1.0, "the conjugate", "tip", "conj"), case_first=True)
    assert (named.diagnosis, named.hint, named.mistake) == (
        "for q = 1: the conjugate",
        "tip",
        "conj",
    )
    unnamed = wrong(dg.Mistake(-1.0, "the conjugate", "tip"), case_first=True)
    assert unnamed.mistake == "for q = 1: the conjugate"
    plain = wrong(dg.Mistake(-1.0, "the conjugate", "tip"))
    assert plain.diagnosis == plain.mistake == "the conjugate"
    with speaking("zh"):
        chinese = wrong(dg.Mistake(-1.0, "the conjugate", "tip", "conj"), case_first=True)
    assert (str(chinese.diagnosis), english_of(chinese.diagnosis)) == (
        "for q = 1：the conjugate",
        "for q = 1: the conjugate",
    )


def test_fmt_size_is_one_significant_digit():
    assert [fw.fmt_size(x) for x in (3.2e-9, 1e-12, 0.04, 0.5, 2.0e5)] == [
        "3e-9",
        "1e-12",
        "0.04",
        "0.5",
        "2e5",
    ]


# --- instructions of a task: no loop, the prescribed tolerance, the error message -------------


def with_for(v):
    out = np.empty(3)
    for i in range(3):
        out[i] = 2 * v[i]
    return out


def with_comprehension(v):
    return np.array([2 * x for x in v])


def with_while(v):
    i, out = 0, np.empty(3)
    while i < 3:
        out[i], i = 2 * v[i], i + 1
    return out


def with_map(v):
    return np.array(list(map(lambda x: 2 * x, v)))


def with_vectorize(v):
    return np.vectorize(lambda x: 2 * x)(v)


def helper_with_loop(v):
    return np.array([2 * x for x in v])


def via_helper(v):
    return helper_with_loop(v)


def loop_free(v):
    return 2 * np.asarray(v)


@pytest.mark.parametrize(
    ("fn", "what"),
    [
        (with_for, "a for loop, line 3 of with_for"),
        (with_comprehension, "a list comprehension, line 2 of with_comprehension"),
        (with_while, "a while loop, line 3 of with_while"),
        (with_map, "map(...), a loop in disguise, line 2 of with_map"),
        (with_vectorize, "vectorize(...), a loop in disguise, line 2 of with_vectorize"),
        (via_helper, "a list comprehension, line 2 of helper_with_loop"),
        (lambda v: np.array([2 * x for x in v]), "a list comprehension, line 1 of the lambda"),
    ],
)
def test_a_loop_is_found_in_the_source(fn, what):
    with pytest.raises(fw.NotYetRight) as wrong:
        fw.require_no_loop(fn, "double")
    assert wrong.value.mistake == "loop"
    assert f"double uses a Python loop ({what})" in wrong.value.diagnosis


def test_loop_free_code_passes_and_unreadable_source_is_said(capsys):
    fw.require_no_loop(loop_free, "double")
    fw.require_no_loop(lambda v: 2 * v, "double")
    namespace = {}
    exec("def made(v):\n    return 2 * v", namespace)
    with pytest.raises(fw.NotYetRight) as wrong:
        fw.require_no_loop(namespace["made"], "double")
    assert wrong.value.mistake == "source unavailable"
    assert "cannot read the source of made" in wrong.value.diagnosis
    with pytest.raises(fw.NotYetRight, match="cannot read the source"):
        fw.require_no_loop(np.cos, "double")


@pytest.fixture
def inverse_group_example():
    """Exercise 99.5: a 2x2 inverse by its formula; every library inverse is forbidden."""
    register_inverse("99.5", fw_shortcuts.INVERSES)
    yield
    del fw.REGISTRY["99.5"]


def test_every_library_inverse_is_one_shortcut(inverse_group_example):
    import scipy.linalg as sla
    import sympy as sp

    shortcuts = [
        lambda A: np.linalg.pinv(A),
        lambda A: np.linalg.solve(A, np.eye(2)),
        lambda A: np.linalg.lstsq(A, np.eye(2), rcond=None)[0],
        lambda A: np.linalg.matrix_power(A, -1),
        lambda A: sla.inv(A),
        lambda A: sla.solve(A, np.eye(2)),
        lambda A: sla.lu_solve(sla.lu_factor(A), np.eye(2)),
        lambda A: sla.cho_solve(sla.cho_factor(A), np.eye(2)),
        lambda A: sla.pinv(A),
        lambda A: np.array(sp.Matrix(A).inv(), dtype=float),
    ]
    for shortcut in shortcuts:
        line = fw.run_check("99.5", shortcut)
        assert (line.status, line.mistake) == ("wrong", "library shortcut"), line
    assert fw.run_check("99.5", by_formula).status == "correct"
    assert np.allclose(sla.inv(np.eye(2)), np.eye(2))  # restored


def refusing(M, tol=1e-9):
    if np.max(np.abs(M + M.T)) > tol:
        raise ValueError(f"not skew-symmetric: max |M + M^T| = {np.max(np.abs(M + M.T)):.1e}")
    return M


def skew_off_by(deviation):
    M = np.array([[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]])
    M[0, 2] += deviation
    return (M,)


def test_expect_refusal_wants_the_error_and_its_message():
    M = skew_off_by(0.2)[0]
    assert fw.expect_refusal(refusing, M, where="for M", mentions=[fw.number_near(0.2)])
    cases = [
        (lambda M: M, "not refused", "your code returned"),
        (lambda M: 1 / 0, "wrong exception", "raised ZeroDivisionError"),
        (
            lambda M: (_ for _ in ()).throw(ValueError("bad")),
            "error message",
            "which does not say how large it is (about 0.2)",
        ),
    ]
    for fn, name, fragment in cases:
        with pytest.raises(fw.NotYetRight) as wrong:
            fw.expect_refusal(fn, M, where="for M", mentions=[fw.number_near(0.2)])
        assert wrong.value.mistake == name and fragment in wrong.value.diagnosis


def test_prescribed_tolerance_is_probed_on_both_sides():
    fw.prescribed_tolerance(refusing, skew_off_by, 1e-9, "a matrix")
    for tol, name in (
        (1e-10, "tolerance too tight"),
        (1e-8, "tolerance too loose"),
        (5e-9, "tolerance too loose"),
    ):
        with pytest.raises(fw.NotYetRight) as wrong:
            fw.prescribed_tolerance(
                lambda M, tol=tol: refusing(M, tol), skew_off_by, 1e-9, "a matrix"
            )
        assert wrong.value.mistake == name, tol
