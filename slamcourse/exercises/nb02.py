"""Checks of notebook 02, rotation matrices and transforms: ``check("02.k", answer)``.

- 02.1 (derive, book exercise 1) ``euler_zyx_in_so3(yaw, pitch, roll)``: the elementary
  rotations built by hand, ``R = Rz Ry Rx``, and ``(R, R^T R, det R)`` as sympy computes them;
  the check proves ``R^T R = I`` and ``det R = 1``.
- 02.2 (predict) which of six matrices are rotation matrices (none of them is an example of the
  notebook).
- 02.3 (implement) ``invert_transform(T)``: ``[[R^T, -R^T t], [0, 1]]``, without a library
  inverse.
- 02.4 (compute) a camera looking to the robot's left: its mount ``T_RC`` from its axes, and the
  points it sees in the world, ``p_W = T_WR T_RC p_C``.
"""

from __future__ import annotations

import math

import numpy as np

from ..rotation import rotx, roty, rotz
from ..rotvec import rotvec_to_matrix
from ..transform import make_transform, transform_inverse, transform_points
from ._diagnosis import Mistake, as_result_array, diagnose
from ._framework import NotYetRight, WrongForm, call, exercise, fmt, parts_of, require_attempt
from ._language import say
from ._shortcuts import INVERSES
from ._symbolic import derived_from, sympy_answer, vanishes

# --- 02.1 -------------------------------------------------------------------------------------

#: (yaw, pitch, roll) at which a symbolic answer is evaluated to tell the mistakes apart.
EULER_SAMPLES = [(0.3, -0.7, 1.1), (-2.0, 0.4, 2.5), (1.2, 1.3, -0.6)]


def _numeric(expr, symbols, values) -> np.ndarray:
    """A sympy matrix evaluated at ``symbols = values``, as a float array."""
    import sympy as sp

    numbers = {s: sp.Float(v) for s, v in zip(symbols, values, strict=True)}
    return np.array(expr.xreplace(numbers).evalf(), dtype=float)


def _diagnose_rotation(R, symbols) -> None:
    """Say which mistake ``R`` (sympy) is, if it is not Rz(yaw) Ry(pitch) Rx(roll)."""
    if R.shape != (3, 3):
        raise NotYetRight(
            say("R should be a 3x3 matrix, got shape {shape}", shape=R.shape),
            say("R is the product of the three elementary rotations, each a 3x3 sympy Matrix"),
        )
    for yaw, pitch, roll in EULER_SAMPLES:
        got = _numeric(R, symbols, (yaw, pitch, roll))
        diagnose(
            got,
            rotz(yaw) @ roty(pitch) @ rotx(roll),
            [
                Mistake(
                    rotx(roll) @ roty(pitch) @ rotz(yaw),
                    say("your R is Rx(roll) Ry(pitch) Rz(yaw): the order is reversed"),
                    say("Z-Y-X means R = Rz(yaw) Ry(pitch) Rx(roll): Rz on the left"),
                ),
                Mistake(
                    rotz(yaw) @ roty(-pitch) @ rotx(roll),
                    say("your R is Rz(yaw) Ry(-pitch) Rx(roll): the sine signs of Ry are swapped"),
                    say("Ry(b) = [[cos b, 0, sin b], [0, 1, 0], [-sin b, 0, cos b]]"),
                ),
            ],
            say(
                "R at (yaw, pitch, roll) = ({yaw}, {pitch}, {roll})",
                yaw=yaw,
                pitch=pitch,
                roll=roll,
            ),
            tol=1e-12,
        )


#: The angles' names the check calls the student's function with: the task's, then others, so
#: that a function that ignores its arguments is noticed.
EULER_NAMES = (("yaw", "pitch", "roll"), ("alpha", "beta", "gamma"))


def _three_parts(result, symbols):
    """The student's ``(R, gram, det)`` as sympy matrices in ``symbols``."""
    parts = parts_of(
        result,
        3,
        say("expected three things (R, gram, det)"),
        say("a tuple of the matrix, R^T R and det R"),
    )
    names = ", ".join(s.name for s in symbols)
    return [
        sympy_answer(part, symbols, say("{what} for the angles {names}", what=what, names=names))
        for part, what in zip(parts, ("R", "gram", "det"), strict=True)
    ]


@exercise(
    "02.1",
    kind="derive",
    function="euler_zyx_in_so3",
    todo="write euler_zyx_in_so3(yaw, pitch, roll): build the elementary rotations "
    "yourself, multiply them Z-Y-X and return (R, gram, det) as the task says",
    verified="sympy: your R = Rz(yaw) Ry(pitch) Rx(roll), built without the library's "
    "rotations, has R^T R = I and det R = 1 for all angles, proven on what sympy "
    "computed from your R",
    hints=(
        "Each elementary rotation is built from its columns: the images of the x, y and z axes.",
        "Turning by a about z takes x to (cos a, sin a, 0) and y to (-sin a, cos a, 0) "
        "and keeps z; about y the turn takes z towards x, so the +sin of Ry sits in the "
        "top right. Multiply Rz, Ry, Rx in that order.",
        "Rz(a) = [[cos a, -sin a, 0], [sin a, cos a, 0], [0, 0, 1]], Ry(b) = [[cos b, 0,"
        " sin b], [0, 1, 0], [-sin b, 0, cos b]], Rx(c) = [[1, 0, 0], [0, cos c, -sin "
        "c], [0, sin c, cos c]]; gram = R^T R and det = det R, as sympy gives them.",
    ),
    forbidden=(
        "slamcourse.symbolic.rotx",
        "slamcourse.symbolic.roty",
        "slamcourse.symbolic.rotz",
        "slamcourse.symbolic.euler_zyx_matrix",
        "slamcourse.symbolic.rodrigues",
        "sympy.rot_axis1",
        "sympy.rot_axis2",
        "sympy.rot_axis3",
        "sympy.rot_ccw_axis1",
        "sympy.rot_ccw_axis2",
        "sympy.rot_ccw_axis3",
    ),
)
def check_euler_product_is_rotation(f):
    import sympy as sp

    for names in reversed(EULER_NAMES):  # the task's names last: their parts are checked on
        symbols = sp.symbols(names, real=True)
        R, gram, det = _three_parts(call(f, *symbols), symbols)
        _diagnose_rotation(R, symbols)
    if gram.shape != (3, 3):
        raise NotYetRight(
            say("gram should be the 3x3 matrix R^T R, got shape {shape}", shape=gram.shape),
            say("gram = R^T R, as sympy computes it"),
        )
    yaw, pitch, roll = EULER_SAMPLES[0]
    R_num = rotz(yaw) @ roty(pitch) @ rotx(roll)
    gram_num = _numeric(gram, symbols, EULER_SAMPLES[0])
    diagnose(
        gram_num,
        np.eye(3),
        [
            Mistake(
                R_num @ R_num,
                say("gram is R R, not R^T R"),
                say("transpose the first factor: R^T R"),
                "no transpose",
            ),
            Mistake(
                R_num + R_num.T, say("gram is R + R^T, not R^T R"), say("multiply: R^T R"), "sum"
            ),
        ],
        say("gram at the first sample angles"),
        tol=1e-12,
    )
    derived_from(gram, symbols, "gram", say("gram = R^T R, as sympy computes it"))
    if not vanishes(gram - sp.eye(3), symbols):
        raise NotYetRight(
            say("gram equals I at sample angles but not for all angles"),
            say("gram = R^T R, of the R you return"),
        )
    det_num = float(_numeric(det, symbols, EULER_SAMPLES[0]).reshape(-1)[0])
    if len(det) != 1 or not math.isclose(det_num, 1.0, abs_tol=1e-12):
        raise NotYetRight(
            say(
                "det should be the number det R = 1, got {det_num} at the first sample angles",
                det_num=fmt(det_num),
            ),
            say("det = det R, as sympy computes it"),
        )
    derived_from(det, symbols, "det", say("det = det R, as sympy computes it"))
    if not vanishes(det[0] - 1, symbols):
        raise NotYetRight(
            say("det equals 1 at sample angles but not for all angles"),
            say("det = det R, of the R you return"),
        )


# --- 02.2 -------------------------------------------------------------------------------------

#: The candidates of the prediction, in the notebook's order: name, matrix, is it a rotation,
#: and what to tell a student who predicted the opposite.
CANDIDATES = [
    (
        "A: [[0, 0, -1], [0, 1, 0], [1, 0, 0]]",
        np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]),
        True,
        "A is a rotation: its columns are perpendicular unit vectors with det +1, the quarter turn "
        "Ry(-90°) (x goes to z, z to -x)",
    ),
    (
        "B: diag(1, -1, -1)",
        np.diag([1.0, -1.0, -1.0]),
        True,
        "B = diag(1, -1, -1) is a rotation: two sign flips give det = +1, the half turn about x",
    ),
    (
        "C: [[0.6, 0.8, 0], [0.8, -0.6, 0], [0, 0, 1]]",
        np.array([[0.6, 0.8, 0.0], [0.8, -0.6, 0.0], [0.0, 0.0, 1.0]]),
        False,
        "C has perpendicular unit columns, but det C = -0.36 - 0.64 = -1: a mirror, not a rotation",
    ),
    (
        "D: Rz(0.3) rounded to 2 decimals",
        np.array([[0.96, -0.30, 0.0], [0.30, 0.96, 0.0], [0.0, 0.0, 1.0]]),
        False,
        "D's first column has length^2 0.96^2 + 0.3^2 = 1.0116: rounding to 2 decimals leaves "
        "D^T D off I by 1e-2, far beyond the tolerance (1e-6)",
    ),
    (
        "E: Rz(0.3)^T Rx(1.2)^T",
        rotz(0.3).T @ rotx(1.2).T,
        True,
        "E is a rotation: transposes of rotations are rotations, and so are their products "
        "(SO(3) is a group)",
    ),
    (
        "F: Rz(0.3) + Rx(0.2)",
        rotz(0.3) + rotx(0.2),
        False,
        "F, a sum of two rotations, is not a rotation: its columns have length about 2 (rotations "
        "do not form a vector space)",
    ),
]

#: What the student reads once a prediction is given: every verdict, and why.
CANDIDATES_EXPLAINED = (
    "The verdicts: "
    + "; ".join(why for _, _, _, why in CANDIDATES)
    + ". A rotation needs both R^T R = I and det R = +1."
)


@exercise(
    "02.2",
    kind="predict",
    todo="set accepted = [True/False for A, B, C, D, E, F]: which are rotation matrices?",
    verified="your 6 predictions match sc.is_rotation_matrix",
    hints=(
        "A rotation matrix has two properties, and each can fail on its own.",
        "Check the columns (unit length, perpendicular: R^T R = I) and the orientation "
        "(det R = +1, not -1). How large is the tolerance of sc.is_rotation_matrix?",
        "R^T R = I within 1e-6 and det R = +1. SO(3) is a group: what does that say of "
        "products and transposes of rotations, and what of sums?",
    ),
    reveal=CANDIDATES_EXPLAINED,
)
def check_which_are_rotations(answer):
    require_attempt(answer)
    if isinstance(answer, np.ndarray):
        answer = answer.tolist()
    if not isinstance(answer, list | tuple) or len(answer) != len(CANDIDATES):
        raise WrongForm(
            say(
                "accepted should be a list of {count} True/False values, one "
                "per matrix A to F, got {answer}",
                count=len(CANDIDATES),
                answer=fmt(answer),
            ),
            say("accepted = [True, False, ...]"),
        )
    wrong = []
    for guess, (name, _, truth, _) in zip(answer, CANDIDATES, strict=True):
        require_attempt(guess)
        if not isinstance(guess, bool | np.bool_):
            raise WrongForm(
                say(
                    "the prediction for {name} should be True or False, got {guess}",
                    name=name,
                    guess=fmt(guess),
                ),
                say("write True or False for each matrix"),
            )
        if bool(guess) != truth:
            wrong.append(f"{name.split(':')[0]} {'rejected' if truth else 'accepted'}")
    if wrong:  # which ones would give the answer away: a prediction is True or False
        diagnosis = (
            say(
                "1 of your {count} predictions is not what sc.is_rotation_matrix says",
                count=len(CANDIDATES),
            )
            if len(wrong) == 1
            else say(
                "{wrong} of your {count} predictions are not what sc.is_rotation_matrix says",
                wrong=len(wrong),
                count=len(CANDIDATES),
            )
        )
        raise NotYetRight(
            diagnosis,
            say("check both properties, R^T R = I and det R = +1, for every matrix"),
            ", ".join(wrong),
        )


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


@exercise(
    "02.3",
    kind="implement",
    function="invert_transform",
    todo="write invert_transform(T), returning the inverse of the 4x4 transform T, "
    "built from its blocks",
    verified="T^-1 T = I for 5 transforms, incl. the identity, a pure translation and a "
    "rotation by pi",
    hints=(
        "T maps a to R a + t. Solve that equation for a.",
        "The inverse of a rotation is its transpose. The inverse transform is again a "
        "rotation followed by a translation, and the translation has to be written in "
        "the other frame.",
        "T^-1 = [[R^T, -R^T t], [0, 1]]: rotation block R^T, translation -R^T t, last "
        "row (0, 0, 0, 1).",
    ),
    forbidden=INVERSES + ("slamcourse.transform_inverse", "slamcourse.symbolic.transform_inverse"),
)
def check_invert_transform(f):
    for R, t in TRANSFORMS:
        t = np.array(t)
        T = make_transform(R, t)
        where = say("for {T}", T=_transform_text(T))
        got = as_result_array(call(f, T), (4, 4), "invert_transform(T)")
        diagnose(
            got,
            make_transform(R.T, -R.T @ t),
            [
                Mistake(
                    make_transform(R.T, -t),
                    say(
                        "{where}, your translation is -t: it must be rotated too, -R^T t",
                        where=where,
                    ),
                    say("t is written in frame 1; the inverse needs it in frame 2"),
                ),
                Mistake(
                    make_transform(R.T, R.T @ t),
                    say("{where}, your translation is +R^T t: the minus sign is lost", where=where),
                    say("-R^T t"),
                ),
                Mistake(
                    make_transform(R.T, -R @ t),
                    say("{where}, your translation is -R t: use R^T", where=where),
                    say("-R^T t"),
                ),
                Mistake(
                    make_transform(R, -R @ t),
                    say("{where}, you kept R: the inverse rotation is R^T", where=where),
                    say("R^-1 = R^T for a rotation"),
                ),
                Mistake(
                    T.T,
                    say(
                        "{where}, you transposed the whole 4x4 matrix: T^T has R^T in its "
                        "top-left block but t in its bottom row, where [0, 0, 0, 1] belongs",
                        where=where,
                    ),
                    say("only the rotation block is transposed; the last column is -R^T t"),
                    "T.T",
                ),
            ],
            where,
        )


# --- 02.4 -------------------------------------------------------------------------------------

#: The robot's pose in the world and the camera's pose on the robot, as the notebook's task
#: describes them: the camera looks to the robot's left (camera z = robot y), its x (right) is
#: the robot's forward x and its y (down) the robot's -z; the columns of R_RC are those axes.
T_WR = make_transform(rotz(math.radians(60)), [3.0, -1.0, 0.0])
R_RC = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
T_RC = make_transform(R_RC, [0.1, 0.3, 0.8])
#: The forward-looking camera of the notebook's section (camera z = robot x): a wrong mount here.
R_FORWARD = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
#: Points in the camera frame: its own origin, a point on the optical axis, a generic point.
POINTS_C = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 2.0], [0.5, -0.2, 4.0]])


def _check_mount(value) -> None:
    """Diagnose the student's T_RC: the camera's axes as columns, its position as t."""
    got = as_result_array(value, (4, 4), "T_RC")
    t = T_RC[:3, 3]
    diagnose(
        got,
        T_RC,
        [
            Mistake(
                make_transform(R_RC.T, t),
                say(
                    "the rotation of your T_RC has the camera's axes as rows: that is R_CR = R_RC^T"
                ),
                say("the columns of R_RC are the camera's x, y, z written in robot coordinates"),
                "axes as rows",
            ),
            Mistake(
                make_transform(R_FORWARD, t),
                say(
                    "your T_RC is the forward-looking camera of "
                    "the section (camera z = robot x); this one "
                    "looks to the left, camera z = robot y"
                ),
                say("write each camera axis in robot coordinates, one column each"),
                "forward camera",
            ),
            Mistake(
                make_transform(R_RC, R_RC.T @ t),
                say(
                    "the translation of your T_RC is the "
                    "position written in camera coordinates; "
                    "t_RC is written in the robot frame"
                ),
                say("the task gives the position as ahead, left and up: robot axes"),
                "translation in camera frame",
            ),
        ],
        say("for T_RC"),
        tol=1e-9,
    )


@exercise(
    "02.4",
    kind="compute",
    todo="build T_RC, the left-looking camera's mount, and compute points_W, the three rows "
    "of points_C in world coordinates; hand over (T_RC, points_W)",
    verified="T_RC has the camera's axes as columns and its position as t, and "
    "p_W = T_WR T_RC p_C for the camera's origin, a point on its optical axis and "
    "a generic point",
    hints=(
        "Start with the mount: where does each of the camera's axes point, written in "
        "robot coordinates?",
        "The columns of R_RC are the camera's x, y and z axes in robot coordinates; its "
        "position, given in the robot frame, is t_RC. Then chain the frames so that the "
        "inner indices cancel.",
        "R_RC has the columns x_C, y_C, z_C; T_WC = T_WR T_RC and p_W = T_WC p_C for "
        "each row of points_C.",
    ),
)
def check_camera_points_in_world(answer):
    require_attempt(answer)
    mount, points_W = parts_of(
        answer,
        2,
        say("expected two things (T_RC, points_W)"),
        say('check("02.4", (T_RC, points_W))'),
    )
    require_attempt(answer, parts=True)
    _check_mount(mount)
    got = as_result_array(points_W, (3, 3), "points_W")
    T_WC = T_WR @ T_RC
    expected = transform_points(T_WC, POINTS_C)
    diagnose(
        got,
        expected,
        [
            Mistake(
                transform_points(T_RC @ T_WR, POINTS_C),
                say("you applied T_RC T_WR: the product is in the wrong order"),
                say("read the indices: T_WC = T_WR T_RC, the inner R's cancel"),
            ),
            Mistake(
                transform_points(transform_inverse(T_WC), POINTS_C),
                say(
                    "you mapped world -> camera (T_WC^-1); the points are given in the camera frame"
                ),
                say("p_W = T_WC p_C, no inverse"),
            ),
            Mistake(
                POINTS_C @ T_WC[:3, :3].T,
                say("you rotated the points but forgot the translations"),
                say("use the full 4x4 transforms (or add t after rotating)"),
            ),
            Mistake(
                transform_points(T_WR, POINTS_C),
                say("you used T_WR only: the camera's mount T_RC on the robot is missing"),
                say("first camera -> robot (T_RC), then robot -> world (T_WR)"),
            ),
            Mistake(
                transform_points(T_RC, POINTS_C),
                say(
                    "your points are in the robot frame (T_RC p_C): the robot's pose T_WR is "
                    "missing"
                ),
                say("then apply T_WR"),
            ),
            Mistake(
                expected.T,
                say("your points are the columns, not the rows, of points_W"),
                say("transpose: one point per row"),
            ),
        ],
        say("for points_W"),
        tol=1e-9,
    )
