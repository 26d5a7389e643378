"""Notebook 04's checks: each catalogued mistake, written as a student would, gets its diagnosis.

The reference solutions and the placeholders are tested for every notebook in
``tests/test_exercises.py``; here the wrong answers, and that the expected answers of the
derivation exercise are right (sympy, independently of the check).
"""

import numpy as np
import pytest
import sympy as sp

import slamcourse.exercises.nb04  # noqa: F401 (registers the checks)
from slamcourse import symbolic as sym
from slamcourse.exercises import run_check
from slamcourse.exercises.nb04 import LOCKED_COMBINATIONS


def line_of(exercise_id, answer):
    line = run_check(exercise_id, answer)
    assert "\n" not in line
    return line


def assert_correct(exercise_id, answer):
    line = line_of(exercise_id, answer)
    assert line.startswith(f"Exercise {exercise_id}: correct - "), line


def assert_diagnosis(exercise_id, answer, *fragments):
    line = line_of(exercise_id, answer)
    assert line.startswith(f"Exercise {exercise_id}: not yet right - "), line
    for fragment in fragments:
        assert fragment in line, line


def rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


# --- 04.1 euler_zyx_to_matrix -----------------------------------------------------------------


def test_euler_written_by_hand_is_correct():
    assert_correct("04.1", lambda yaw, pitch, roll: rz(yaw) @ ry(pitch) @ rx(roll))


def test_euler_reversed_order():
    assert_diagnosis("04.1", lambda yaw, pitch, roll: rx(roll) @ ry(pitch) @ rz(yaw),
                     "reversed order", "multiplies on the right")


def test_euler_degrees():
    def euler(yaw, pitch, roll):
        yaw, pitch, roll = np.radians([yaw, pitch, roll])
        return rz(yaw) @ ry(pitch) @ rx(roll)

    assert_diagnosis("04.1", euler, "treats the angles as degrees")


def test_euler_transposed():
    assert_diagnosis("04.1", lambda yaw, pitch, roll: (rz(yaw) @ ry(pitch) @ rx(roll)).T,
                     "you returned R^T")


def test_euler_yaw_and_roll_swapped():
    assert_diagnosis("04.1", lambda yaw, pitch, roll: rz(roll) @ ry(pitch) @ rx(yaw),
                     "yaw and roll are swapped")


def test_euler_other_wrong_answer_and_error():
    assert_diagnosis("04.1", lambda yaw, pitch, roll: rz(yaw) @ rx(pitch) @ ry(roll),
                     "wrong for (yaw, pitch, roll) = (0.3, -0.2, 1.1)")
    assert_diagnosis("04.1", lambda yaw, pitch, roll: rz(yaw)[:2], "shape (3, 3)")


# --- 04.2 second triples ----------------------------------------------------------------------

UP = np.radians([40.0, 90.0, 25.0])
DOWN = np.radians([40.0, -90.0, 25.0])
SHIFT = np.radians([15.0, 0.0, 15.0])       # same amount to yaw and roll
OPPOSITE = np.radians([15.0, 0.0, -15.0])   # opposite amounts


def test_twins_right_and_other_valid_choices():
    assert_correct("04.2", (UP + SHIFT, DOWN + OPPOSITE))
    assert_correct("04.2", (UP - 3 * SHIFT, DOWN + np.radians([-100.0, 0.0, 100.0])))
    assert_correct("04.2", (UP + np.array([np.pi, 0.0, np.pi]), DOWN + np.array([1.0, 0.0, -1.0])))


def test_twins_given_triple_returned():
    assert_diagnosis("04.2", (UP, DOWN + OPPOSITE), "is the given triple itself")
    assert_diagnosis("04.2", (UP + np.array([2 * np.pi, 0, 0]), DOWN + OPPOSITE),
                     "is the given triple itself")


def test_twins_rule_of_the_other_lock():
    assert_diagnosis("04.2", (UP + OPPOSITE, DOWN + OPPOSITE), "pitch = +90°",
                     "keeps yaw + roll", "depends on yaw - roll")
    assert_diagnosis("04.2", (UP + SHIFT, DOWN + SHIFT), "pitch = -90°",
                     "keeps yaw - roll", "depends on yaw + roll")


def test_twins_degrees_and_other_mistakes():
    assert_diagnosis("04.2", (np.degrees(UP + SHIFT), DOWN + OPPOSITE), "look like degrees")
    assert_diagnosis("04.2", (UP + np.radians([0.0, -10.0, 0.0]), DOWN + OPPOSITE),
                     "gives another matrix")
    assert_diagnosis("04.2", UP + SHIFT, "expected the pair (triple_up, triple_down)")


def test_twins_half_filled_is_not_attempted():
    assert line_of("04.2", (UP + SHIFT, ...)).startswith("Exercise 04.2: not attempted yet")


# --- 04.3 prediction --------------------------------------------------------------------------


@pytest.mark.parametrize(("answer", "fragment"), [
    ("a", "not a tiny change of the angles"),
    ("c", "nothing divides by cos(pitch)"),
    (" D", "only at the lock itself"),
    ("e", "not one of the choices"),
    (2, "expected one letter"),
])
def test_prediction_each_wrong_choice_has_its_diagnosis(answer, fragment):
    assert_diagnosis("04.3", answer, fragment)


def test_prediction_right():
    assert_correct("04.3", "B")


# --- 04.4 locked combinations -----------------------------------------------------------------

a, b, c = sp.symbols("a b c", real=True)


def test_expected_combinations_are_what_sympy_derives():
    R = sym.rotx(a) * sym.roty(b) * sym.rotz(c)
    up, down = R.subs(b, sp.pi / 2), R.subs(b, -sp.pi / 2)
    # f depends on a + c only iff (d/da - d/dc) f = 0; on a - c only iff (d/da + d/dc) f = 0
    assert sp.simplify(up.diff(a) - up.diff(c)) == sp.zeros(3)
    assert sp.simplify(down.diff(a) + down.diff(c)) == sp.zeros(3)
    assert LOCKED_COMBINATIONS == (a + c, a - c)


def test_combinations_right_up_to_sign_and_assumptions():
    assert_correct("04.4", (a + c, a - c))
    plain_a, plain_c = sp.symbols("a c")         # no real=True: matched by name
    assert_correct("04.4", (-plain_a - plain_c, plain_c - plain_a))


def test_combinations_swapped():
    assert_diagnosis("04.4", (a - c, a + c), "you swapped the two")


def test_combinations_other_mistakes():
    assert_diagnosis("04.4", (a + b + c, a - c), "still contains b")
    assert_diagnosis("04.4", (a + c, a + c), "at b = -pi/2", "not a function of a + c alone")
    assert_diagnosis("04.4", (sp.Symbol("x"), a - c), "expected an expression in a and c")
    assert_diagnosis("04.4", (sym.rotx(a), a - c), "expected one expression")
    assert_diagnosis("04.4", a + c, "expected the pair (up, down)")
