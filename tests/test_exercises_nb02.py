"""Notebook 02's checks: each typical mistake, written as a student would, gets its own diagnosis.

(That the reference solutions are correct and the placeholders "not attempted yet" is tested for
every notebook in tests/test_exercises.py.)
"""

import numpy as np
import pytest
import sympy as sp

import slamcourse as sc
from slamcourse import symbolic as sym
from slamcourse.exercises import nb02, run_check


def line(exercise_id, answer):
    out = run_check(exercise_id, answer)
    assert "\n" not in out
    return out


def assert_correct(exercise_id, answer):
    out = line(exercise_id, answer)
    assert out.startswith(f"Exercise {exercise_id}: correct - "), out


def assert_wrong(exercise_id, answer, *fragments):
    out = line(exercise_id, answer)
    assert out.startswith(f"Exercise {exercise_id}: not yet right - "), out
    for fragment in fragments:
        assert fragment in out, out


# --- 02.1 R^T R = I and det R = 1 for the Euler product ----------------------------------------

@pytest.fixture(scope="module")
def euler():
    yaw, pitch, roll = sp.symbols("yaw pitch roll")  # no real=True: matched by name
    return yaw, pitch, roll, sym.rotz(yaw) * sym.roty(pitch) * sym.rotx(roll)


def test_02_1_unsimplified_but_right_is_correct(euler):
    *_, R = euler
    assert_correct("02.1", (R, R.T * R, R.det()))


def test_02_1_reversed_order(euler):
    yaw, pitch, roll, _ = euler
    R = sym.rotx(roll) * sym.roty(pitch) * sym.rotz(yaw)
    assert_wrong("02.1", (R, R.T * R, R.det()), "Rx(roll) Ry(pitch) Rz(yaw): the order is reversed")


def test_02_1_own_ry_with_swapped_signs(euler):
    yaw, pitch, roll, _ = euler
    c, s = sp.cos(pitch), sp.sin(pitch)
    Ry = sp.Matrix([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    R = sym.rotz(yaw) * Ry * sym.rotx(roll)
    assert_wrong("02.1", (R, R.T * R, R.det()), "Ry(-pitch)", "the sine signs of Ry are swapped")


def test_02_1_gram_without_transpose(euler):
    *_, R = euler
    assert_wrong("02.1", (R, R * R, R.det()), "gram is R R, not R^T R")


def test_02_1_gram_as_sum(euler):
    *_, R = euler
    assert_wrong("02.1", (R, R + R.T, R.det()), "gram is R + R^T")


def test_02_1_det_of_the_wrong_thing(euler):
    *_, R = euler
    assert_wrong("02.1", (R, sp.eye(3), R.trace()), "det should be the number det R = 1")


def test_02_1_shape_and_missing_parts(euler):
    *_, R = euler
    assert_wrong("02.1", R, "hand over three things")
    assert_wrong("02.1", (R[:2, :], R.T * R, R.det()), "R should be a 3x3 matrix")
    assert line("02.1", (R, ..., ...)).startswith("Exercise 02.1: not attempted yet - ")


# --- 02.2 camera points in the world -----------------------------------------------------------

def test_02_2_right_by_hand():
    T_WC = nb02.T_WR @ nb02.T_RC
    points_W = (T_WC[:3, :3] @ nb02.POINTS_C.T).T + T_WC[:3, 3]
    assert_correct("02.2", points_W)
    assert np.allclose(points_W[0], T_WC[:3, 3])  # the camera's own origin: its position


@pytest.mark.parametrize(("T", "fragment"), [
    (nb02.T_RC @ nb02.T_WR, "the product is in the wrong order"),
    (np.linalg.inv(nb02.T_WR @ nb02.T_RC), "you mapped world -> camera"),
    (nb02.T_WR, "the camera's mount T_RC on the robot is missing"),
    (nb02.T_RC, "the robot's pose T_WR is missing"),
])
def test_02_2_wrong_chain(T, fragment):
    assert_wrong("02.2", sc.transform_points(T, nb02.POINTS_C), fragment)


def test_02_2_rotation_only():
    R_WC = nb02.T_WR[:3, :3] @ nb02.T_RC[:3, :3]
    assert_wrong("02.2", nb02.POINTS_C @ R_WC.T, "forgot the translations")


def test_02_2_points_as_columns():
    T_WC = nb02.T_WR @ nb02.T_RC
    columns = T_WC[:3, :3] @ nb02.POINTS_C.T + T_WC[:3, 3:]
    assert_wrong("02.2", columns, "your points are the columns")


def test_02_2_homogeneous_rows_are_the_wrong_shape():
    T_WC = nb02.T_WR @ nb02.T_RC
    assert_wrong("02.2", sc.to_homogeneous(nb02.POINTS_C) @ T_WC.T, "should have shape (3, 3)")


# --- 02.3 invert_transform ---------------------------------------------------------------------

def blocks(T):
    return T[:3, :3], T[:3, 3]


def test_02_3_general_inverse_is_accepted():
    assert_correct("02.3", np.linalg.inv)


@pytest.mark.parametrize(("inverse_parts", "fragment"), [
    (lambda R, t: (R.T, -t), "your translation is -t: it must be rotated too"),
    (lambda R, t: (R.T, R.T @ t), "your translation is +R^T t: the minus sign is lost"),
    (lambda R, t: (R.T, -R @ t), "your translation is -R t: use R^T"),
    (lambda R, t: (R, -R @ t), "you kept R: the inverse rotation is R^T"),
])
def test_02_3_mistakes(inverse_parts, fragment):
    def invert(T):
        R, t = blocks(T)
        Ri, ti = inverse_parts(R, t)
        out = np.eye(4)
        out[:3, :3], out[:3, 3] = Ri, ti
        return out

    assert_wrong("02.3", invert, fragment)


def test_02_3_forgotten_bottom_row_and_in_place_edit():
    def three_rows(T):
        R, t = blocks(T)
        return np.hstack([R.T, (-R.T @ t)[:, None]])

    assert_wrong("02.3", three_rows, "should have shape (4, 4), got (3, 4)")

    def in_place(T):  # edits its input: the check hands over copies, so this is still right
        R, t = blocks(T)
        T[:3, 3] = -R.T @ t
        T[:3, :3] = R.T
        return T

    assert_correct("02.3", in_place)


def test_02_3_wrong_only_for_the_half_turn():
    def invert(T):
        R, t = blocks(T)
        out = np.eye(4)
        out[:3, :3] = R.T
        out[:3, 3] = -R.T @ t if np.trace(R) > -0.5 else t  # botches theta = pi
        return out

    assert_wrong("02.3", invert, "wrong for R = ", "t = ", "expected ")


# --- 02.4 which are rotations ------------------------------------------------------------------

TRUTH = [truth for _, _, truth, _ in nb02.CANDIDATES]


def test_02_4_candidates_are_what_slamcourse_says():
    assert [bool(sc.is_rotation_matrix(M)) for _, M, _, _ in nb02.CANDIDATES] == TRUTH
    assert TRUTH == [False, True, False, False, True, False, False]


@pytest.mark.parametrize(("index", "fragment"), [
    (0, "det A = -1: a mirror"),
    (1, "two sign flips give det = +1"),
    (2, "C^T C = 4 I"),
    (3, "its columns are not perpendicular"),
    (4, "the rotation by 120° about [1, 1, 1]"),
    (5, "turns a right-handed frame into a left-handed one"),
    (6, "in 3D det(-I) = (-1)^3 = -1"),
])
def test_02_4_each_wrong_prediction_is_explained(index, fragment):
    guess = list(TRUTH)
    guess[index] = not guess[index]
    assert_wrong("02.4", guess, fragment)


def test_02_4_typical_beliefs():
    every_orthogonal = [True, True, False, False, True, True, True]
    assert_wrong("02.4", every_orthogonal, "A: diag(1, 1, -1)")
    only_identity_like = [False, False, False, False, False, False, False]
    assert_wrong("02.4", only_identity_like, "B: diag(-1, -1, 1)")


def test_02_4_format():
    assert_wrong("02.4", [True, False], "a list of 7 True/False values")
    assert_wrong("02.4", ["no"] * 7, "should be True or False")
    assert_correct("02.4", np.array(TRUTH))
