"""The check framework: one line of feedback, never an exception, student objects untouched."""

import numpy as np
import pytest

from slamcourse.exercises import _framework as fw
from slamcourse.exercises import check


def _check_double(answer):
    f = fw.student_function(answer, "double")
    v = np.array([1.0, -2.0, 3.0])
    got = fw.as_result_array(fw.call(f, v), (3,), "double(v)")
    fw.diagnose(got, 2 * v, [fw.Mistake(-2 * v, "the sign is flipped", "no minus")], "for v")


@pytest.fixture(autouse=True, scope="module")
def registered_example():
    """Exercise 99.1, registered for these tests only (the course's registry stays as it is)."""
    fw.exercise("99.1", kind="implement", todo="write double(v)", verified="double works",
                hint="multiply by two")(_check_double)
    yield
    del fw.REGISTRY["99.1"]


def right(v):
    return 2 * v


def placeholder(v):
    ...


def run(answer):
    return fw.run_check("99.1", answer)


def test_correct():
    assert run(right) == "Exercise 99.1: correct - double works"
    assert (run(right).status, run(right).mistake, run(right).exercise_id) == (
        "correct", None, "99.1")


@pytest.mark.parametrize("answer", [..., None, placeholder])
def test_placeholder_is_not_attempted(answer):
    assert run(answer) == "Exercise 99.1: not attempted yet - write double(v)"
    assert run(answer).status == "not attempted"


def test_feedback_refuses_an_unknown_status():
    with pytest.raises(ValueError, match="status: expected one of"):
        fw.Feedback("Exercise 99.1: fine", "99.1", "fine")


def test_catalogued_mistake_has_its_own_diagnosis():
    line = run(lambda v: -2 * v)
    assert line == "Exercise 99.1: not yet right - the sign is flipped. Hint: no minus"
    assert (line.status, line.mistake) == ("wrong", "the sign is flipped")


def test_a_named_mistake_is_reported_by_its_name():
    mistake = fw.Mistake(0, "you returned zero for every input", "scale v", name="zero")
    unnamed = fw.Mistake(0, "you returned\nzero", "scale v")
    assert (mistake.label, unnamed.label) == ("zero", "you returned zero")
    with pytest.raises(fw.NotYetRight) as wrong:
        fw.diagnose(0.0, 1.0, [mistake], "for v")
    assert wrong.value.mistake == "zero"


def test_unknown_wrong_answer_shows_numbers_and_default_hint():
    line = run(lambda v: v)
    assert (line.status, line.mistake) == ("wrong", None)
    assert line.startswith("Exercise 99.1: not yet right - wrong for v: expected [2, -4, 6]")
    assert line.endswith("Hint: multiply by two")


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
