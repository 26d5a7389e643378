"""Notebook 02's checks: each typical mistake, written as a student would, gets its own diagnosis.

(That the reference solutions are correct and the placeholders "not attempted yet" is tested for
every notebook in tests/test_exercises.py.)
"""

import numpy as np
import pytest
import sympy as sp
from exercise_helpers import assert_correct, assert_wrong, line

import slamcourse as sc
from slamcourse import symbolic as sym
from slamcourse.exercises import nb02, run_check

# --- 02.1 R^T R = I and det R = 1 for the Euler product, the rotations built by hand --------


def Rz(a):
    return sp.Matrix([[sp.cos(a), -sp.sin(a), 0], [sp.sin(a), sp.cos(a), 0], [0, 0, 1]])


def Ry(b):
    return sp.Matrix([[sp.cos(b), 0, sp.sin(b)], [0, 1, 0], [-sp.sin(b), 0, sp.cos(b)]])


def Rx(c):
    return sp.Matrix([[1, 0, 0], [0, sp.cos(c), -sp.sin(c)], [0, sp.sin(c), sp.cos(c)]])


def euler_with(product, gram=lambda R: R.T * R, det=lambda R: R.det()):
    def euler_zyx_in_so3(yaw, pitch, roll):
        R = product(yaw, pitch, roll)
        return R, gram(R), det(R)

    return euler_zyx_in_so3


def test_02_1_unsimplified_but_right_is_correct():
    assert_correct("02.1", euler_with(lambda y, p, r: Rz(y) * Ry(p) * Rx(r)))


def test_02_1_inside_out_simplification_counts_as_typed():
    out = run_check(
        "02.1",
        euler_with(lambda y, p, r: Rz(y) * Ry(p) * Rx(r), gram=lambda R: sp.simplify(R.T * R)),
    )
    assert "gram contains none of pitch, roll, yaw" in out and out.mistake == "typed result"


def test_02_1_typed_results():
    out = run_check(
        "02.1",
        euler_with(
            lambda y, p, r: Rz(y) * Ry(p) * Rx(r), gram=lambda R: sp.eye(3), det=lambda R: 1
        ),
    )
    assert out.startswith("Exercise 02.1: not yet right - gram contains none of"), out
    assert "hand it over unsimplified" in out and out.mistake == "typed result"
    out = run_check(
        "02.1", euler_with(lambda y, p, r: Rz(y) * Ry(p) * Rx(r), det=lambda R: sp.Integer(1))
    )
    assert "det contains none of" in out and out.mistake == "typed result"


def test_02_1_library_rotations_raise():
    out = run_check("02.1", euler_with(lambda y, p, r: sym.rotz(y) * sym.roty(p) * sym.rotx(r)))
    assert "your code calls slamcourse.symbolic.rotz" in out and out.mistake == "library shortcut"
    out = run_check("02.1", euler_with(lambda y, p, r: sym.euler_zyx_matrix(y, p, r)))
    assert out.mistake == "library shortcut"


def test_02_1_ignoring_the_arguments_is_noticed():
    yaw, pitch, roll = sp.symbols("yaw pitch roll", real=True)
    fixed = euler_with(lambda *_: Rz(yaw) * Ry(pitch) * Rx(roll))
    assert_wrong(
        "02.1",
        fixed,
        "R for the angles alpha, beta, gamma contains symbols the task "
        "does not define: pitch, roll, yaw",
    )


def test_02_1_reversed_order():
    assert_wrong(
        "02.1",
        euler_with(lambda y, p, r: Rx(r) * Ry(p) * Rz(y)),
        "Rx(roll) Ry(pitch) Rz(yaw): the order is reversed",
    )


def test_02_1_own_ry_with_swapped_signs():
    assert_wrong(
        "02.1",
        euler_with(lambda y, p, r: Rz(y) * Ry(p).T * Rx(r)),
        "Ry(-pitch)",
        "the sine signs of Ry are swapped",
    )


def test_02_1_gram_without_transpose():
    out = run_check("02.1", euler_with(lambda y, p, r: Rz(y) * Ry(p) * Rx(r), gram=lambda R: R * R))
    assert "gram is R R, not R^T R" in out and out.mistake == "no transpose"


def test_02_1_gram_as_sum():
    assert_wrong(
        "02.1",
        euler_with(lambda y, p, r: Rz(y) * Ry(p) * Rx(r), gram=lambda R: R + R.T),
        "gram is R + R^T",
    )


def test_02_1_det_of_the_wrong_thing():
    assert_wrong(
        "02.1",
        euler_with(lambda y, p, r: Rz(y) * Ry(p) * Rx(r), det=lambda R: R.trace()),
        "det should be the number det R = 1",
    )


def test_02_1_shape_and_missing_parts():
    assert_wrong(
        "02.1",
        lambda y, p, r: Rz(y),
        "expected three things (R, gram, det), got MutableDenseMatrix",
    )
    assert_wrong(
        "02.1",
        euler_with(lambda y, p, r: (Rz(y) * Ry(p) * Rx(r))[:2, :], det=lambda R: R[0, 0]),
        "R should be a 3x3 matrix",
    )
    assert line("02.1", lambda y, p, r: (Rz(y), ..., ...)).startswith(
        "Exercise 02.1: not attempted yet - "
    )


# --- 02.2 which are rotations ------------------------------------------------------------------

TRUTH = [truth for _, _, truth, _ in nb02.CANDIDATES]


def test_02_2_candidates_are_what_slamcourse_says():
    assert [bool(sc.is_rotation_matrix(M)) for _, M, _, _ in nb02.CANDIDATES] == TRUTH
    assert TRUTH == [True, True, False, False, True, False]


@pytest.mark.parametrize(
    ("index", "fragment"),
    [
        (0, "the quarter turn Ry(-90°)"),
        (1, "two sign flips give det = +1"),
        (2, "det C = -0.36 - 0.64 = -1"),
        (3, "rounding to 2 decimals"),
        (4, "SO(3) is a group"),
        (5, "rotations do not form a vector space"),
    ],
)
def test_02_2_each_wrong_prediction_is_named_for_the_teacher_and_explained_after(index, fragment):
    guess = list(TRUTH)
    guess[index] = not guess[index]
    out = run_check("02.2", guess)
    assert_wrong("02.2", guess, "1 of your 6 predictions is not what sc.is_rotation_matrix says")
    assert fragment not in out  # the line does not give the verdict away
    assert fragment in out.reveal  # the explanation below it does (not in exam mode)
    assert out.mistake.startswith("ABCDEF"[index])


def test_02_2_the_verdicts_show_only_once_predicted():
    untouched, wrong, right = (run_check("02.2", a) for a in (..., [True] * 6, TRUTH))
    assert untouched.reveal is None
    assert wrong.reveal == right.reveal == nb02.CANDIDATES_EXPLAINED
    assert "C has perpendicular unit columns, but det C" in right.reveal
    assert "E is a rotation" in right.reveal


def test_02_2_typical_beliefs():
    every_orthogonal = [True, True, True, False, True, False]
    assert run_check("02.2", every_orthogonal).mistake == "C accepted"
    rounding_is_fine = [True, True, False, True, True, False]
    assert run_check("02.2", rounding_is_fine).mistake == "D accepted"
    assert_wrong("02.2", [True] * 6, "3 of your 6 predictions are not")
    assert run_check("02.2", [True] * 6).mistake == "C accepted, D accepted, F accepted"


def test_02_2_format():
    assert_wrong("02.2", [True, False], "a list of 6 True/False values")
    assert_wrong("02.2", ["no"] * 6, "should be True or False")
    assert_correct("02.2", np.array(TRUTH))


# --- 02.3 invert_transform ---------------------------------------------------------------------


def blocks(T):
    return T[:3, :3], T[:3, 3]


def test_02_3_library_inverses_raise():
    import scipy.linalg

    for shortcut in (
        np.linalg.inv,
        lambda T: np.linalg.inv(T),
        lambda T: scipy.linalg.inv(T),
        lambda T: np.linalg.solve(T, np.eye(4)),
        sc.transform_inverse,
        lambda T: np.linalg.pinv(T),
        lambda T: np.linalg.lstsq(T, np.eye(4))[0],
        lambda T: np.linalg.matrix_power(T, -1),
        lambda T: scipy.linalg.solve(T, np.eye(4)),
        lambda T: scipy.linalg.lu_solve(scipy.linalg.lu_factor(T), np.eye(4)),
        lambda T: np.array(sp.Matrix(T).inv(), dtype=float),
    ):
        out = run_check("02.3", shortcut)
        assert out.mistake == "library shortcut", out
        assert "write the formula" in out


def test_02_3_whole_transpose():
    out = run_check("02.3", lambda T: T.T)
    assert "you transposed the whole 4x4 matrix" in out and out.mistake == "T.T"


@pytest.mark.parametrize(
    ("inverse_parts", "fragment"),
    [
        (lambda R, t: (R.T, -t), "your translation is -t: it must be rotated too"),
        (lambda R, t: (R.T, R.T @ t), "your translation is +R^T t: the minus sign is lost"),
        (lambda R, t: (R.T, -R @ t), "your translation is -R t: use R^T"),
        (lambda R, t: (R, -R @ t), "you kept R: the inverse rotation is R^T"),
    ],
)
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

    assert_wrong("02.3", invert, "wrong for R = ", "t = ", "entry [0, 3] is off")


# --- 02.4 the left camera's mount and its points in the world ---------------------------------


def left_mount():
    x_C, y_C, z_C = [1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]  # in the robot frame
    return sc.make_transform(np.column_stack([x_C, y_C, z_C]), [0.1, 0.3, 0.8])


def with_mount(points_W, T_RC=None):
    return (left_mount() if T_RC is None else T_RC, points_W)


def test_02_4_right_by_hand():
    T_WC = nb02.T_WR @ left_mount()
    points_W = (T_WC[:3, :3] @ nb02.POINTS_C.T).T + T_WC[:3, 3]
    assert_correct("02.4", with_mount(points_W))
    assert np.allclose(points_W[0], T_WC[:3, 3])  # the camera's own origin: its position


@pytest.mark.parametrize(
    ("R", "t", "fragment", "name"),
    [
        (nb02.R_RC.T, [0.1, 0.3, 0.8], "has the camera's axes as rows", "axes as rows"),
        (
            nb02.R_FORWARD,
            [0.1, 0.3, 0.8],
            "the forward-looking camera of the section",
            "forward camera",
        ),
        (
            nb02.R_RC,
            nb02.R_RC.T @ [0.1, 0.3, 0.8],
            "written in camera coordinates",
            "translation in camera frame",
        ),
    ],
)
def test_02_4_wrong_mount(R, t, fragment, name):
    T_RC = sc.make_transform(R, t)
    answer = with_mount(sc.transform_points(nb02.T_WR @ T_RC, nb02.POINTS_C), T_RC)
    assert_wrong("02.4", answer, fragment)
    assert run_check("02.4", answer).mistake == name


def test_02_4_format():
    assert_wrong("02.4", np.zeros((3, 3)), "expected two things (T_RC, points_W), got ndarray")
    assert line("02.4", (left_mount(), ...)).startswith("Exercise 02.4: not attempted yet")


@pytest.mark.parametrize(
    ("T", "fragment"),
    [
        (nb02.T_RC @ nb02.T_WR, "the product is in the wrong order"),
        (np.linalg.inv(nb02.T_WR @ nb02.T_RC), "you mapped world -> camera"),
        (nb02.T_WR, "the camera's mount T_RC on the robot is missing"),
        (nb02.T_RC, "the robot's pose T_WR is missing"),
    ],
)
def test_02_4_wrong_chain(T, fragment):
    assert_wrong("02.4", with_mount(sc.transform_points(T, nb02.POINTS_C)), fragment)


def test_02_4_rotation_only():
    R_WC = nb02.T_WR[:3, :3] @ nb02.T_RC[:3, :3]
    assert_wrong("02.4", with_mount(nb02.POINTS_C @ R_WC.T), "forgot the translations")


def test_02_4_points_as_columns():
    T_WC = nb02.T_WR @ nb02.T_RC
    columns = T_WC[:3, :3] @ nb02.POINTS_C.T + T_WC[:3, 3:]
    assert_wrong("02.4", with_mount(columns), "your points are the columns")


def test_02_4_homogeneous_rows_are_the_wrong_shape():
    T_WC = nb02.T_WR @ nb02.T_RC
    assert_wrong(
        "02.4", with_mount(sc.to_homogeneous(nb02.POINTS_C) @ T_WC.T), "should have shape (3, 3)"
    )
