"""Checks of notebook 02, rotation matrices and transforms: ``check("02.k", answer)``.

- 02.1 (derive, book exercise 1) ``(R, gram, det)`` for ``R = Rz(yaw) Ry(pitch) Rx(roll)``:
  ``R^T R = I`` and ``det R = 1`` with sympy.
- 02.2 (compute) points seen by a camera on a robot, in the world: ``p_W = T_WR T_RC p_C``.
- 02.3 (implement) ``invert_transform(T)``: ``[[R^T, -R^T t], [0, 1]]``.
- 02.4 (predict) which of seven matrices are rotation matrices.
"""

from __future__ import annotations

import math

import numpy as np

from ..rotation import rotx, roty, rotz
from ..rotvec import rotvec_to_matrix
from ..transform import make_transform, transform_inverse, transform_points
from ._framework import (
    Mistake,
    NotAttempted,
    NotYetRight,
    as_result_array,
    call,
    diagnose,
    exercise,
    fmt,
    is_placeholder,
    student_function,
)
from ._symbolic import sympy_answer, vanishes

# --- 02.1 -------------------------------------------------------------------------------------

#: (yaw, pitch, roll) at which a symbolic answer is evaluated to tell the mistakes apart.
EULER_SAMPLES = [(0.3, -0.7, 1.1), (-2.0, 0.4, 2.5), (1.2, 1.3, -0.6)]


def _numeric(expr, symbols, values) -> np.ndarray:
    """A sympy matrix evaluated at ``symbols = values``, as a float array."""
    import sympy as sp

    numbers = {s: sp.Float(v) for s, v in zip(symbols, values, strict=True)}
    return np.array(expr.xreplace(numbers).evalf(), dtype=float)


def _euler_symbols():
    import sympy as sp

    return sp.symbols("yaw pitch roll", real=True)


def _diagnose_rotation(R, symbols) -> None:
    """Say which mistake ``R`` (sympy) is, if it is not Rz(yaw) Ry(pitch) Rx(roll)."""
    if R.shape != (3, 3):
        raise NotYetRight(f"R should be a 3x3 matrix, got shape {R.shape}",
                          "R = sym.rotz(yaw) * sym.roty(pitch) * sym.rotx(roll)")
    for yaw, pitch, roll in EULER_SAMPLES:
        got = _numeric(R, symbols, (yaw, pitch, roll))
        diagnose(got, rotz(yaw) @ roty(pitch) @ rotx(roll), [
            Mistake(rotx(roll) @ roty(pitch) @ rotz(yaw),
                    "your R is Rx(roll) Ry(pitch) Rz(yaw): the order is reversed",
                    "Z-Y-X means R = Rz(yaw) Ry(pitch) Rx(roll): Rz on the left"),
            Mistake(rotz(yaw) @ roty(-pitch) @ rotx(roll),
                    "your R is Rz(yaw) Ry(-pitch) Rx(roll): the sine signs of Ry are swapped",
                    "Ry(b) = [[cos b, 0, sin b], [0, 1, 0], [-sin b, 0, cos b]]"),
        ], f"R at (yaw, pitch, roll) = ({yaw}, {pitch}, {roll})", tol=1e-12)


@exercise("02.1", kind="derive",
          todo="build R = Rz(yaw) Ry(pitch) Rx(roll) with sympy and hand over "
               "(R, R.T * R, R.det())",
          verified="sympy: R = Rz(yaw) Ry(pitch) Rx(roll) has R^T R = I and det R = 1 for all "
                   "angles, so it is in SO(3)",
          hint="gram = sp.simplify(R.T * R), det = sp.simplify(R.det())")
def check_euler_product_is_rotation(answer):
    import sympy as sp

    if is_placeholder(answer):
        raise NotAttempted
    if not isinstance(answer, tuple | list) or len(answer) != 3:
        raise NotYetRight("hand over three things: (R, gram, det)",
                          'check("02.1", (R, gram, det))')
    if any(is_placeholder(part) for part in answer):
        raise NotAttempted
    symbols = _euler_symbols()
    R, gram, det = (sympy_answer(part, symbols, name)
                    for part, name in zip(answer, ("R", "gram", "det"), strict=True))
    _diagnose_rotation(R, symbols)
    if gram.shape != (3, 3):
        raise NotYetRight(f"gram should be the 3x3 matrix R^T R, got shape {gram.shape}",
                          "gram = R.T * R")
    yaw, pitch, roll = EULER_SAMPLES[0]
    R_num = rotz(yaw) @ roty(pitch) @ rotx(roll)
    gram_num = _numeric(gram, symbols, EULER_SAMPLES[0])
    diagnose(gram_num, np.eye(3), [
        Mistake(R_num @ R_num, "gram is R R, not R^T R", "transpose the first factor: R.T * R"),
        Mistake(R_num + R_num.T, "gram is R + R^T, not R^T R", "multiply: R.T * R"),
    ], "gram at the first sample angles", tol=1e-12)
    if not vanishes(gram - sp.eye(3), symbols):
        raise NotYetRight("gram equals I at sample angles but sympy cannot show it is I for all "
                          "angles", "simplify it: sp.simplify(R.T * R)")
    det_num = float(_numeric(det, symbols, EULER_SAMPLES[0]).reshape(-1)[0])
    if len(det) != 1 or not math.isclose(det_num, 1.0, abs_tol=1e-12):
        raise NotYetRight(f"det should be the number det R = 1, got {fmt(det_num)} at the first "
                          "sample angles", "det = R.det()")
    if not vanishes(det[0] - 1, symbols):
        raise NotYetRight("det equals 1 at sample angles but sympy cannot show it is 1 for all "
                          "angles", "simplify it: sp.simplify(R.det())")


# --- 02.2 -------------------------------------------------------------------------------------

#: The robot's pose in the world and the camera's pose on the robot (camera z forward = robot x,
#: camera x right = robot -y, camera y down = robot -z), as given in the notebook's task.
T_WR = make_transform(rotz(math.radians(60)), [3.0, -1.0, 0.0])
R_RC = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
T_RC = make_transform(R_RC, [0.2, 0.0, 0.8])
#: Points in the camera frame: its own origin, a point on the optical axis, a generic point.
POINTS_C = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 2.0], [0.5, -0.2, 4.0]])


@exercise("02.2", kind="compute",
          todo="compute points_W, the three rows of points_C in world coordinates (shape (3, 3))",
          verified="p_W = T_WR T_RC p_C for the camera's origin, a point on its optical axis and a "
                   "generic point",
          hint="T_WC = T_WR @ T_RC; then sc.transform_points(T_WC, points_C)")
def check_camera_points_in_world(answer):
    if is_placeholder(answer):
        raise NotAttempted
    got = as_result_array(answer, (3, 3), "points_W")
    T_WC = T_WR @ T_RC
    expected = transform_points(T_WC, POINTS_C)
    diagnose(got, expected, [
        Mistake(transform_points(T_RC @ T_WR, POINTS_C),
                "you applied T_RC T_WR: the product is in the wrong order",
                "read the indices: T_WC = T_WR T_RC, the inner R's cancel"),
        Mistake(transform_points(transform_inverse(T_WC), POINTS_C),
                "you mapped world -> camera (T_WC^-1); the points are given in the camera frame",
                "p_W = T_WC p_C, no inverse"),
        Mistake(POINTS_C @ T_WC[:3, :3].T,
                "you rotated the points but forgot the translations",
                "use the full 4x4 transforms (or add t after rotating)"),
        Mistake(transform_points(T_WR, POINTS_C),
                "you used T_WR only: the camera's mount T_RC on the robot is missing",
                "first camera -> robot (T_RC), then robot -> world (T_WR)"),
        Mistake(transform_points(T_RC, POINTS_C),
                "your points are in the robot frame (T_RC p_C): the robot's pose T_WR is missing",
                "then apply T_WR"),
        Mistake(expected.T, "your points are the columns, not the rows, of points_W",
                "transpose: one point per row"),
    ], "for points_W", tol=1e-9)


# --- 02.3 -------------------------------------------------------------------------------------

#: (R, t): a generic transform first (every mistake shows there), then the identity, a pure
#: translation, a quarter turn and a half turn (theta = pi).
TRANSFORMS = [
    (rotvec_to_matrix([0.4, -1.1, 0.7]), [0.3, -0.8, 1.5]),
    (np.eye(3), [0.0, 0.0, 0.0]),
    (np.eye(3), [1.0, -2.0, 3.0]),
    (rotz(math.pi / 2), [1.0, 0.5, 2.0]),
    (rotx(math.pi), [0.5, 2.0, -1.0]),
]


def _transform_text(T) -> str:
    """A transform for a diagnosis: its R and t."""
    return f"R = {fmt(T[:3, :3])}, t = {fmt(T[:3, 3])}"


@exercise("02.3", kind="implement",
          todo="write invert_transform(T), returning [[R^T, -R^T t], [0, 0, 0, 1]] as a 4x4 array",
          verified="T^-1 T = I for 5 transforms, incl. the identity, a pure translation and a "
                   "rotation by pi",
          hint="R, t = T[:3, :3], T[:3, 3]; the inverse has R.T and -R.T @ t")
def check_invert_transform(answer):
    f = student_function(answer, "invert_transform")
    for R, t in TRANSFORMS:
        t = np.array(t)
        T = make_transform(R, t)
        where = f"for {_transform_text(T)}"
        got = as_result_array(call(f, T), (4, 4), "invert_transform(T)")
        diagnose(got, make_transform(R.T, -R.T @ t), [
            Mistake(make_transform(R.T, -t), f"{where}, your translation is -t: it must be "
                    "rotated too, -R^T t", "t is written in frame 1; the inverse needs it in "
                    "frame 2"),
            Mistake(make_transform(R.T, R.T @ t), f"{where}, your translation is +R^T t: the "
                    "minus sign is lost", "-R^T t"),
            Mistake(make_transform(R.T, -R @ t), f"{where}, your translation is -R t: use R^T",
                    "-R^T t"),
            Mistake(make_transform(R, -R @ t), f"{where}, you kept R: the inverse rotation is R^T",
                    "R^-1 = R^T for a rotation"),
        ], where)


# --- 02.4 -------------------------------------------------------------------------------------

#: The candidates of the prediction, in the notebook's order: name, matrix, is it a rotation,
#: and what to tell a student who predicted the opposite.
CANDIDATES = [
    ("A: diag(1, 1, -1)", np.diag([1.0, 1.0, -1.0]), False,
     "A = diag(1, 1, -1) is orthogonal but det A = -1: a mirror in the xy plane, not a rotation"),
    ("B: diag(-1, -1, 1)", np.diag([-1.0, -1.0, 1.0]), True,
     "B = diag(-1, -1, 1) is a rotation: two sign flips give det = +1, it is the half turn "
     "about z, Rz(pi)"),
    ("C: 2 Rz(0.3)", 2.0 * rotz(0.3), False,
     "C = 2 Rz(0.3) has columns of length 2: C^T C = 4 I, not I (and det C = 8)"),
    ("D: a shear", np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), False,
     "D, the shear, has det D = 1 but its columns are not perpendicular: D^T D != I"),
    ("E: the cyclic permutation", np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
     True, "E maps x -> y -> z -> x: orthogonal with det +1, the rotation by 120° about [1, 1, 1]"),
    ("F: x and y swapped", np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]), False,
     "F swaps x and y: orthogonal, but det F = -1, it turns a right-handed frame into a "
     "left-handed one"),
    ("G: -I", -np.eye(3), False,
     "G = -I is orthogonal, but in 3D det(-I) = (-1)^3 = -1: a point reflection, not a "
     "rotation (in 2D, -I is the half turn)"),
]


@exercise("02.4", kind="predict",
          todo="set accepted = [True/False for A, B, C, D, E, F, G]: which are rotation matrices?",
          verified="your 7 predictions match sc.is_rotation_matrix: rotations are orthogonal with "
                   "det +1, so B and E are, the mirror, scaled, shear, swap and -I are not",
          hint="check both R^T R = I and det R = +1")
def check_which_are_rotations(answer):
    if is_placeholder(answer):
        raise NotAttempted
    if isinstance(answer, np.ndarray):
        answer = answer.tolist()
    if not isinstance(answer, list | tuple) or len(answer) != len(CANDIDATES):
        raise NotYetRight(f"accepted should be a list of {len(CANDIDATES)} True/False values, "
                          f"one per matrix A to G, got {fmt(answer)}",
                          "accepted = [True, False, ...]")
    for guess, (name, _, truth, why) in zip(answer, CANDIDATES, strict=True):
        if is_placeholder(guess):
            raise NotAttempted
        if not isinstance(guess, bool | np.bool_):
            raise NotYetRight(f"the prediction for {name} should be True or False, got "
                              f"{fmt(guess)}", "write True or False for each matrix")
        if bool(guess) != truth:
            raise NotYetRight(f"{name}: you predicted {bool(guess)}. {why}",
                              "check both R^T R = I and det R = +1")

