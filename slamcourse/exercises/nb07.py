r"""Checks of notebook 07, the summary of conversions: a review quiz over the whole lecture.

Each question has a numeric answer. The data of a question (``q_12``, ``T_12``, ...) is given in
the notebook's answer cell and repeated here, so that the check knows the right answer and what
the typical mistakes give for it.
"""

from __future__ import annotations

import numpy as np

import slamcourse as sc

from ._diagnosis import Mistake, as_result_array, diagnose
from ._framework import exercise, require_attempt
from ._language import say


def _value(answer, shape, what):
    """The student's answer as a float array of ``shape``; the placeholder is not attempted."""
    require_attempt(answer)
    return as_result_array(answer, shape, what)


# --- 07.1: numbers and constraints ------------------------------------------------------------


@exercise(
    "07.1",
    kind="predict",
    todo="give constraints = (independent constraints on a rotation matrix, constraints on a "
    "unit quaternion)",
    verified="R^T R = I is 6 equations (9 numbers - 6 = 3 degrees of freedom; det R = +1 only "
    "picks the sign), a unit quaternion has 1 (4 - 1 = 3)",
    hints=(
        "Count independent equations, not entries: an equation that repeats another does not count",
        "R^T R is symmetric, so R^T R = I has fewer independent equations than entries; det R "
        "= +1 only picks a sign",
        "constraints = numbers stored - degrees of freedom (3)",
    ),
)
def _check_constraints(answer):
    got = _value(answer, (2,), "constraints")
    mistakes = [
        Mistake(
            [9, 4],
            say("those are the numbers stored, not the constraints on them"),
            say("constraints = numbers stored - degrees of freedom (3)"),
        ),
        Mistake(
            [3, 3],
            say("3 is the number of degrees of freedom that remain, not of constraints"),
            say("constraints = numbers stored - 3"),
        ),
        Mistake(
            [9, 1],
            say("R^T R = I is symmetric: its 9 entries are not 9 independent equations"),
            say("count the entries on and above the diagonal"),
        ),
        Mistake(
            [7, 1],
            say(
                "det R = +1 is no extra equation: R^T R = I already gives det R = ±1, and +1 "
                "only picks the sign"
            ),
            say("count only what R^T R = I demands"),
        ),
        Mistake(
            [6, 0],
            say(
                "a unit quaternion is not free: its norm is fixed (q and -q remaining "
                "ambiguous is no freedom of the numbers)"
            ),
            say("which equation do its four numbers obey?"),
        ),
    ]
    diagnose(got, [6.0, 1.0], mistakes, say("count"))


# --- 07.2: the angle from the trace -------------------------------------------------------------


@exercise(
    "07.2",
    kind="compute",
    todo="give angle_deg, the rotation angle in degrees of a rotation matrix with trace 0",
    verified="tr R = 1 + 2 cos θ = 0 gives cos θ = -1/2, θ = 120 degrees",
    hints=(
        "The trace of a rotation matrix depends on its angle only",
        "Take the trace of Rodrigues' formula (notebook 03)",
        "tr R = 1 + 2 cos θ, with θ in [0, 180°]",
    ),
)
def _check_trace_angle(answer):
    got = _value(answer, (), "angle_deg")
    mistakes = [
        Mistake(
            90.0,
            say("arccos(tr R / 2) forgets the 1: tr R = 1 + 2 cos θ"),
            say("θ = arccos((tr R - 1) / 2)"),
        ),
        Mistake(
            60.0,
            say("the sign of cos θ is flipped: (tr R - 1) / 2 is negative for tr R = 0"),
            say("an angle with a negative cosine is beyond 90 degrees"),
        ),
        Mistake(
            2 * np.pi / 3,
            say("that is the angle in radians; give it in degrees"),
            say("convert radians to degrees"),
        ),
        Mistake(
            240.0,
            say(
                "the angle of a rotation matrix is taken in [0, 180] degrees, and yours is "
                "beyond it (θ about n is 360° - θ about -n)"
            ),
            say("arccos returns [0, pi]"),
        ),
    ]
    diagnose(got, 120.0, mistakes, say("angle"), tol=1e-6)


# --- 07.3: gimbal lock ---------------------------------------------------------------------------


@exercise(
    "07.3",
    kind="predict",
    todo="give yaw_deg, the yaw (degrees) that matrix_to_euler_zyx returns for the matrix of "
    "(yaw, pitch, roll) = (50, 90, 20) degrees",
    verified="at pitch = +90° only yaw - roll is defined: with roll set to 0, yaw = 50 - 20 = 30",
    hints=(
        "At pitch = +90° the matrix cannot tell yaw and roll apart",
        "R(yaw, +90°, roll) depends on one combination of yaw and roll only (notebook 04, "
        "section 3)",
        "with roll set to 0, yaw carries that whole combination: at +90° it is yaw - roll",
    ),
)
def _check_gimbal_yaw(answer):
    got = _value(answer, (), "yaw_deg")
    mistakes = [
        Mistake(
            70.0,
            say("yaw + roll is what is defined at pitch = -90°; at +90° it is yaw - roll"),
            say("sympy in notebook 04: Rz(y) Ry(90°) Rx(r) depends on y - r"),
        ),
        Mistake(
            50.0,
            say(
                "the matrix cannot remember yaw = 50 and roll = 20 separately: with roll set "
                "to 0, yaw must carry the one combination the matrix keeps"
            ),
            say("which combination of yaw and roll survives at +90°?"),
        ),
        Mistake(
            -30.0,
            say("the sign is flipped: you took the combination the other way round"),
            say("at +90° the matrix keeps yaw - roll"),
        ),
    ]
    diagnose(got, 30.0, mistakes, say("yaw"), tol=1e-6)


# --- 07.4: composing quaternions ------------------------------------------------------------------

#: 90 degrees about z and 60 degrees about x, ``[w, x, y, z]``.
Q_12 = np.array([np.sqrt(0.5), 0.0, 0.0, np.sqrt(0.5)])
Q_23 = np.array([np.sqrt(0.75), 0.5, 0.0, 0.0])


@exercise(
    "07.4",
    kind="compute",
    todo="compute q_13 [w, x, y, z] from q_12 and q_23",
    verified="q_13 = q_12 q_23, as R_13 = R_12 R_23 (q and -q both accepted)",
    hints=(
        "Quaternions compose like the rotation matrices they stand for",
        "Frame indices chain in the middle: R_13 = R_12 R_23",
        "q_13 = q_12 q_23 with the Hamilton product (either sign is right)",
    ),
)
def _check_compose(answer):
    got = _value(answer, (4,), "q_13")
    expected = sc.quat_multiply(Q_12, Q_23)
    mistakes = [
        Mistake(
            sc.quat_multiply(Q_23, Q_12),
            say("the product is in the wrong order: q_23 q_12"),
            say("R_13 = R_12 R_23, and the quaternions multiply in the same order"),
        ),
        Mistake(
            np.roll(expected, -1),
            say("that is q_13 stored [x, y, z, w]; the course stores [w, x, y, z]"),
            say("the scalar part comes first"),
        ),
        Mistake(
            sc.quat_conjugate(expected),
            say("that is q_31 = q_13^*, the other direction"),
            say("q_13 = q_12 q_23"),
        ),
    ]
    diagnose(got, expected, mistakes, "q_13", tol=1e-6, up_to_sign=True)  # -q: one rotation


# --- 07.5: double cover -------------------------------------------------------------------------


@exercise(
    "07.5",
    kind="predict",
    todo="give q_360, the quaternion [w, x, y, z] of 360 degrees about z from "
    "q = [cos(θ/2), n sin(θ/2)]",
    verified="q(360°) = [cos 180°, 0, 0, sin 180°] = [-1, 0, 0, 0]: the identity rotation as "
    "-1; q returns to [1, 0, 0, 0] only after 720° (double cover)",
    hints=(
        "Use the formula literally, not what you know about full turns",
        "The quaternion holds the half angle",
        "q = [cos(θ/2), n sin(θ/2)] at θ = 360° about z",
    ),
)
def _check_double_cover(answer):
    got = _value(answer, (4,), "q_360")
    mistakes = [
        Mistake(
            [1.0, 0.0, 0.0, 0.0],
            say("[1, 0, 0, 0] is the same rotation, but not what the formula gives at 360°"),
            say("put θ = 360° into the half angle; q and -q are one rotation (double cover)"),
        ),
        Mistake(
            [0.0, 0.0, 0.0, -1.0],
            say("your quaternion is stored [x, y, z, w]; store [w, x, y, z]"),
            say("the scalar part comes first"),
        ),
        Mistake(
            [0.0, 0.0, 0.0, 1.0],
            say("[0, 0, 0, 1] is 180° about z (w = cos 90° = 0)"),
            say("the half angle of 360° is 180°"),
        ),
    ]
    diagnose(got, [-1.0, 0.0, 0.0, 0.0], mistakes, "q_360", tol=1e-9)


# --- 07.6: a chain of transforms ------------------------------------------------------------------

#: The robot in the world (T_12, 90° of yaw); the camera on the robot (T_23: 0.2 m ahead, 0.5 m
#: up, optical axes: z forward along the robot's x, x right, y down); a point 2 m in front of the
#: camera.
T_12 = sc.make_transform(sc.rotz(np.pi / 2), [1.0, 2.0, 0.0])
T_23 = sc.make_transform(sc.euler_zyx_to_matrix(-np.pi / 2, 0.0, -np.pi / 2), [0.2, 0.0, 0.5])
P_3 = np.array([0.0, 0.0, 2.0])


@exercise(
    "07.6",
    kind="compute",
    todo="compute p_1, the point p_3 (camera frame 3) in the world frame 1, from T_12 and T_23",
    verified="p_1 = T_12 T_23 p_3 in homogeneous coordinates (T_13 = T_12 T_23)",
    hints=(
        "Chain the frames: camera -> robot -> world",
        "Use homogeneous coordinates, so that the translations come along",
        "p_1 = T_12 T_23 [p_3, 1], without the last 1",
    ),
)
def _check_chain(answer):
    got = _value(answer, (3,), "p_1")
    expected = sc.transform_points(T_12 @ T_23, P_3)
    mistakes = [
        Mistake(
            sc.transform_points(T_23 @ T_12, P_3),
            say("the transforms are in the wrong order: T_23 T_12"),
            say("indices chain in the middle: T_13 = T_12 T_23"),
        ),
        Mistake(
            T_12[:3, :3] @ T_23[:3, :3] @ P_3,
            say("the translations are missing: you rotated only"),
            say("use homogeneous coordinates [p, 1]"),
        ),
        Mistake(
            sc.transform_points(sc.transform_inverse(T_12 @ T_23), P_3),
            say("you used the inverse T_31, which maps world coordinates into the camera frame"),
            say("T_13 maps frame-3 coordinates to frame 1"),
        ),
        Mistake(
            T_12[:3, :3] @ T_23[:3, :3] @ P_3 + T_12[:3, 3] + T_23[:3, 3],
            say("the translations were added without rotating t_23 into frame 1"),
            say("multiply the 4x4 matrices"),
        ),
    ]
    diagnose(got, expected, mistakes, "p_1", tol=1e-9)


# --- 07.7: the rotation vector's range ------------------------------------------------------------


@exercise(
    "07.7",
    kind="predict",
    todo="give v_short, the rotation vector with angle in [0, pi] of the rotation "
    "v = [0, 0, 3 pi / 2]",
    verified="270° about z is 90° about -z: v_short = [0, 0, -pi/2], as matrix_to_rotvec "
    "returns it",
    hints=(
        "A rotation by θ about n can be written with another angle",
        "Turning 270° one way ends where turning 90° the other way ends",
        "θ n and (θ - 2 pi) n are the same rotation; pick the one with angle in [0, pi]",
    ),
)
def _check_short_rotvec(answer):
    got = _value(answer, (3,), "v_short")
    mistakes = [
        Mistake(
            [0.0, 0.0, np.pi / 2],
            say("the direction is wrong: you kept the axis +z and the sense of turning"),
            say("the same rotation with a smaller angle turns the other way"),
        ),
        Mistake(
            [0.0, 0.0, 1.5 * np.pi],
            say(
                "its angle, 3 pi / 2, is beyond pi: the question asks for the same rotation "
                "with angle in [0, pi]"
            ),
            say("θ n and (θ - 2 pi) n are the same rotation"),
        ),
        Mistake(
            [0.0, 0.0, -90.0],
            say("give the rotation vector in radians"),
            say("convert degrees to radians"),
        ),
    ]
    diagnose(got, [0.0, 0.0, -np.pi / 2], mistakes, "v_short", tol=1e-9)
