"""Notebook 01's checks: each typical mistake, written as a student would, gets its own diagnosis.

(That the reference solutions are correct and the placeholders "not attempted yet" is tested for
every notebook in tests/test_exercises.py.)
"""

import math

import numpy as np
import pytest
import sympy as sp

from slamcourse import symbolic as sym
from slamcourse.exercises import nb01, run_check  # noqa: F401 (importing nb01 registers its checks)


def line(exercise_id, answer):
    out = run_check(exercise_id, answer)
    assert "\n" not in out
    return out


def assert_wrong(exercise_id, answer, *fragments):
    out = line(exercise_id, answer)
    assert out.startswith(f"Exercise {exercise_id}: not yet right - "), out
    for fragment in fragments:
        assert fragment in out, out


# --- 01.1 body_to_world_2d ---------------------------------------------------------------------

def rot2(theta):
    return np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])


def to_world(x, y, theta, p_body):
    return rot2(theta) @ p_body + np.array([x, y])


def test_01_1_right_answer_in_another_style():
    def f(x, y, theta, p):
        c, s = math.cos(theta), math.sin(theta)
        return [x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]]

    assert line("01.1", f).startswith("Exercise 01.1: correct - ")


@pytest.mark.parametrize(("student", "fragment"), [
    (lambda x, y, th, p: rot2(th).T @ p + [x, y], "you rotated by -theta: that is R^T p + t"),
    (lambda x, y, th, p: rot2(th) @ p, "the translation is missing"),
    (lambda x, y, th, p: rot2(th) @ (p + [x, y]), "you rotated the translation too"),
    (lambda x, y, th, p: rot2(th).T @ (p - [x, y]), "world -> body: R^T (p - t)"),
])
def test_01_1_mistakes(student, fragment):
    assert_wrong("01.1", student, fragment, "for the pose (x, y, theta) = (2, 1, 0.5236)")


def test_01_1_wrong_only_at_theta_pi_is_caught():
    def f(x, y, theta, p):  # special-cases theta = pi wrongly
        return p + [x, y] if theta > 3 else to_world(x, y, theta, p)

    assert_wrong("01.1", f, "wrong for the pose (x, y, theta) = (2, 1, 3.142)")


def test_01_1_wrong_shape_and_exception():
    assert_wrong("01.1", lambda x, y, th, p: np.append(to_world(x, y, th, p), 0.0),
                 "should have shape (2,), got (3,)")
    assert_wrong("01.1", lambda x, y, th, p: p @ np.eye(3), "your code raised ValueError")


# --- 01.2 hat ----------------------------------------------------------------------------------

def test_01_2_right_answer_via_cross_of_identity():
    assert line("01.2", lambda a: np.cross(a, np.eye(3) * -1.0)).startswith(
        "Exercise 01.2: correct - ")


def test_01_2_transposed():
    def hat_t(a):
        return np.array([[0, a[2], -a[1]], [-a[2], 0, a[0]], [a[1], -a[0], 0]])

    assert_wrong("01.2", hat_t, "your matrix is hat(a)^T = -hat(a)")


def test_01_2_one_sign_slipped():
    def hat_slip(a):
        return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [a[1], a[0], 0]])

    assert_wrong("01.2", hat_slip, "not skew-symmetric")


def test_01_2_entries_in_wrong_places():
    def hat_shuffled(a):
        return np.array([[0, -a[0], a[1]], [a[0], 0, -a[2]], [-a[1], a[2], 0]])

    assert_wrong("01.2", hat_shuffled, "some entries are in the wrong place")


# --- 01.3 angle_between ------------------------------------------------------------------------

def robust(a, b):
    return np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))


def test_01_3_arccos_with_clip_loses_digits():
    def f(a, b):
        c = np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))
        return np.arccos(np.clip(c, -1.0, 1.0))

    assert_wrong("01.3", f, "arccos loses the digits there")


def plain_dot(a, b):
    return float(a[0]) * float(b[0]) + float(a[1]) * float(b[1]) + float(a[2]) * float(b[2])


def plain_cosine(a, b):
    """a . b / (|a| |b|) in plain float arithmetic, rounded alike on every machine."""
    return plain_dot(a, b) / (math.sqrt(plain_dot(a, a)) * math.sqrt(plain_dot(b, b)))


def test_01_3_arccos_without_clip_fails_for_parallel_vectors():
    # for a = [0.1, 0.1, 0.2], b = [1, 1, 2] the quotient rounds to 1 + 2.2e-16
    assert plain_cosine([0.1, 0.1, 0.2], [1.0, 1.0, 2.0]) > 1.0
    assert_wrong("01.3", lambda a, b: math.acos(plain_cosine(a, b)),
                 "your code raised ValueError: math domain error")

    def g(a, b):
        with np.errstate(invalid="ignore"):
            return np.arccos(np.float64(plain_cosine(a, b)))

    assert_wrong("01.3", g, "you got NaN: arccos was given a number outside [-1, 1]")


def test_01_3_degrees():
    assert_wrong("01.3", lambda a, b: np.degrees(robust(a, b)), "that is the angle in degrees")


def test_01_3_atan2_arguments_swapped():
    assert_wrong("01.3", lambda a, b: np.arctan2(np.dot(a, b), np.linalg.norm(np.cross(a, b))),
                 "the arguments of atan2 are swapped")


def test_01_3_not_normalised():
    assert_wrong("01.3", lambda a, b: np.arccos(np.clip(np.dot(a, b), -1, 1)),
                 "you got arccos(a . b), but a and b are not unit vectors")


def test_01_3_arcsin_fails_beyond_90_degrees():
    def f(a, b):
        s = np.linalg.norm(np.cross(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b))
        return np.arcsin(min(s, 1.0))

    assert_wrong("01.3", f, "wrong for antiparallel a = [3, 4, 0]")


# --- 01.4 cross product from the determinant ---------------------------------------------------

def determinant_parts():
    a, b = sym.vector("a"), sym.vector("b")
    i, j, k = sp.symbols("i j k")
    return a, b, (i, j, k), sp.Matrix([[i, j, k], a.T, b.T]).det()


def test_01_4_right_with_plain_symbols_and_a_row():
    a1, a2, a3, b1, b2, b3 = sp.symbols("a1:4 b1:4")  # no real=True: matched by name
    assert line("01.4", [a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1]).startswith(
        "Exercise 01.4: correct - ")


def test_01_4_whole_determinant():
    *_, det = determinant_parts()
    assert_wrong("01.4", det, "the determinant as one expression")


def test_01_4_b_cross_a():
    a, b, _, _ = determinant_parts()
    assert_wrong("01.4", b.cross(a), "your vector is b x a")


def test_01_4_middle_sign():
    a, b, _, _ = determinant_parts()
    c = a.cross(b)
    assert_wrong("01.4", sp.Matrix([c[0], -c[1], c[2]]), "the j component has the wrong sign")


def test_01_4_foreign_symbols_and_not_sympy():
    x = sp.Symbol("x")
    assert_wrong("01.4", sp.Matrix([x, 0, 0]), "symbols the task does not define: x")
    assert_wrong("01.4", "a1", "should be a sympy expression")
