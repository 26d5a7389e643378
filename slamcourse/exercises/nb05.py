r"""Checks of notebook 05, quaternions (四元数).

Quaternions are ``[w, x, y, z]`` = ``[s, v]`` (scalar first) with the Hamilton product,
:math:`q_a q_b = [s_a s_b - v_a^T v_b,\ s_a v_b + s_b v_a + v_a \times v_b]`. Each check runs
the student's answer on several cases, the first of which separates every catalogued mistake.
"""

from __future__ import annotations

import functools

import numpy as np

import slamcourse as sc

from ._diagnosis import Mistake, as_result_array, diagnose
from ._framework import NotYetRight, WrongForm, call, exercise, fmt, parts_of, require_attempt
from ._language import say

# --- wrong products, as a student would write them ------------------------------------------


def _split(q):
    """``(s, v)`` of a quaternion ``[s, v]``."""
    q = np.asarray(q, dtype=float)
    return q[0], q[1:]


def _swapped_product(qa, qb):
    """``q_b q_a``: the same as writing the cross term ``v_b x v_a``."""
    return sc.quat_multiply(qb, qa)


def _slide_k_product(qa, qb):
    """The slide's printed product (erratum E2): the k part ``s_a z_b + x_a y_b - y_b x_a +
    z_a s_b``, in which the cross term cancels."""
    wrong = sc.quat_multiply(qa, qb)
    wrong[3] = qa[0] * qb[3] + qa[3] * qb[0]
    return wrong


def _plus_dot_product(qa, qb):
    """The scalar part with ``+ v_a . v_b``."""
    wrong = sc.quat_multiply(qa, qb)
    wrong[0] = qa[0] * qb[0] + np.dot(qa[1:], qb[1:])
    return wrong


def _no_cross_product(qa, qb):
    """The product without the cross term, as if quaternions commuted."""
    (sa, va), (sb, vb) = _split(qa), _split(qb)
    return np.concatenate([[sa * sb - va @ vb], sa * vb + sb * va])


def _scalar_last_product(qa, qb):
    """The product computed as if the quaternions were stored ``[x, y, z, w]``."""
    return np.roll(sc.quat_multiply(np.roll(qa, 1), np.roll(qb, 1)), -1)


def _product_cases():
    """(where, q_a, q_b) of 05.1."""
    return (
        (
            say("for q_a = [0.5, 1, -2, 3], q_b = [2, -1, 0.5, 4]"),
            [0.5, 1.0, -2.0, 3.0],
            [2.0, -1.0, 0.5, 4.0],
        ),
        (say("for i j (must be k)"), [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]),
        (say("for k i (must be j)"), [0.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0]),
        (say("for j k (must be i)"), [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]),
        (say("for i i (must be -1)"), [0.0, 1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]),
        (say("for the identity times q"), [1.0, 0.0, 0.0, 0.0], [0.3, -0.2, 0.9, 0.1]),
        (
            say("for two unit quaternions"),
            [0.8775825618903728, 0.0, 0.0, 0.479425538604203],
            [0.5403023058681398, 0.8414709848078965, 0.0, 0.0],
        ),
    )


@exercise(
    "05.1",
    kind="implement",
    function="quat_product",
    todo="write quat_product(qa, qb), the Hamilton product of two quaternions [w, x, y, z]",
    verified="quat_product is the Hamilton product: ij = k, jk = i, ki = j, i^2 = -1, the "
    "identity, general and unit quaternions",
    hints=(
        "Multiply term by term with ij = k, jk = i, ki = j and i² = j² = k² = -1",
        "Split each quaternion into its scalar and vector part: the product has a scalar "
        "part, two scaled vectors, and one term that does not commute",
        "q_a q_b = [s_a s_b - v_a · v_b, s_a v_b + s_b v_a + v_a × v_b]",
    ),
    forbidden=("slamcourse.quat_multiply", "scipy.spatial.transform.Rotation"),
)
def _check_quat_product(f):
    for where, qa, qb in _product_cases():
        qa, qb = np.array(qa), np.array(qb)
        got = as_result_array(call(f, qa, qb), (4,), "quat_product(qa, qb)")
        mistakes = [
            Mistake(
                _swapped_product(qa, qb),
                say(
                    "you returned q_b q_a: the cross term has the wrong sign (v_b x "
                    "v_a instead of v_a x v_b), which is the product in the "
                    "other order"
                ),
                say("the product does not commute: q_a q_b - q_b q_a = [0, 2 v_a x v_b]"),
            ),
            Mistake(
                _slide_k_product(qa, qb),
                say(
                    "only the k component is wrong: it is the slide's misprint s_a "
                    "z_b + x_a y_b - y_b x_a + z_a s_b (erratum E2), in which "
                    "x_a y_b cancels"
                ),
                say("the k component is s_a z_b + x_a y_b - y_a x_b + z_a s_b"),
            ),
            Mistake(
                _plus_dot_product(qa, qb),
                say("the scalar part has + v_a.v_b: it is s_a s_b - v_a.v_b (i^2 = -1)"),
                say("i i = j j = k k = -1 give the minus sign"),
            ),
            Mistake(
                _no_cross_product(qa, qb),
                say(
                    "the cross term v_a x v_b is missing: your product commutes, the "
                    "Hamilton product does not"
                ),
                say("the vector part has a cross term, v_a x v_b"),
            ),
            Mistake(
                _scalar_last_product(qa, qb),
                say(
                    "you read the quaternions as [x, y, z, w] (scalar last): "
                    "slamcourse stores [w, x, y, z]"
                ),
                say("the scalar part comes first"),
            ),
        ]
        diagnose(got, sc.quat_multiply(qa, qb), mistakes, where, case_first=True)


# --- 05.2: the matrices q^+ and q^⊕ -----------------------------------------------------------


def _left_matrix(q):
    r""":math:`q^+ = [[s, -v^T], [v, s I + v^\wedge]]`, so that ``q p = q^+ p``."""
    s, v = _split(q)
    return np.block([[np.array([[s]]), -v[None, :]], [v[:, None], s * np.eye(3) + sc.hat(v)]])


def _right_matrix(q):
    r""":math:`q^\oplus = [[s, -v^T], [v, s I - v^\wedge]]`, so that ``p q = q^\oplus p``."""
    s, v = _split(q)
    return np.block([[np.array([[s]]), -v[None, :]], [v[:, None], s * np.eye(3) - sc.hat(v)]])


def _pair(value, name: str):
    """The student's ``(q_plus, q_oplus)`` as two 4x4 arrays."""
    pair = parts_of(
        value,
        2,
        say("{name} should return two matrices (q_plus, q_oplus)", name=name),
        say("return the pair of matrices, q^+ first"),
    )
    return tuple(as_result_array(m, (4, 4), f"{name}[{i}]") for i, m in enumerate(pair))


def _matrix_cases():
    """(where, q) of 05.2."""
    return (
        (say("for q = [0.5, 1, -2, 3]"), [0.5, 1.0, -2.0, 3.0]),
        (say("for the unit quaternion [0.5, 0.5, 0.5, 0.5]"), [0.5, 0.5, 0.5, 0.5]),
        (say("for the pure quaternion k = [0, 0, 0, 1]"), [0.0, 0.0, 0.0, 1.0]),
        (say("for the identity [1, 0, 0, 0]"), [1.0, 0.0, 0.0, 0.0]),
    )


@exercise(
    "05.2",
    kind="implement",
    function="quat_matrices",
    todo="write quat_matrices(q) returning the 4x4 matrices (q_plus, q_oplus)",
    verified="q_plus p = q p and q_oplus p = p q: q_a q_b = q_a^+ q_b = q_b^⊕ q_a",
    hints=(
        "q p is linear in p: the columns of its matrix are q times the basis quaternions 1, "
        "i, j, k",
        "Both matrices have the same first row and first column (s and ±v); they differ only "
        "in the sign of the cross-product term of the 3 x 3 block",
        "q^+ = [[s, -v^T], [v, s I + v^]], q^⊕ = [[s, -v^T], [v, s I - v^]]",
    ),
    forbidden=("slamcourse.symbolic.quat_left_matrix", "slamcourse.symbolic.quat_right_matrix"),
)
def _check_quat_matrices(f):
    for where, q in _matrix_cases():
        q = np.array(q)
        plus, oplus = _pair(call(f, q), "quat_matrices(q)")
        expected = np.stack([_left_matrix(q), _right_matrix(q)])
        got = np.stack([plus, oplus])
        mistakes = [
            Mistake(
                expected[::-1],
                say(
                    "the two matrices are swapped: q^+ multiplies from the left (q p "
                    "= q^+ p), q^⊕ from the right (p q = q^⊕ p)"
                ),
                say("q^+ has s I + hat(v), q^⊕ has s I - hat(v)"),
            ),
            Mistake(
                expected.transpose(0, 2, 1),
                say(
                    "you returned the transposes: [[s, v^T], [-v, ...]] are the "
                    "matrices of the conjugate q*"
                ),
                say("the first column of q^+ is q itself: q^+ [1, 0, 0, 0] = q"),
            ),
            Mistake(
                np.stack([expected[0], expected[0]]),
                say(
                    "q_oplus equals q_plus: in q^⊕ the hat term changes sign, because "
                    "p q has the cross product v_p x v_q = -v_q x v_p"
                ),
                say("q^⊕ = [[s, -v^T], [v, s I - hat(v)]]"),
            ),
            Mistake(
                np.stack([expected[1], expected[1]]),
                say("q_plus equals q_oplus: in q^+ the hat term is + hat(v)"),
                say("q^+ = [[s, -v^T], [v, s I + hat(v)]]"),
            ),
        ]
        diagnose(got, expected, mistakes, where, case_first=True)


# --- 05.3: rotate a point via axis-angle -> quaternion ----------------------------------------


def _rotated(axis, angle, p):
    """``p`` rotated by ``angle`` about ``axis`` (Rodrigues, the reference)."""
    return sc.axis_angle_to_matrix(axis, angle) @ p


def _unnormalised_axis(axis, angle, p):
    """What ``q = [cos θ/2, axis sin θ/2]`` with a non-unit axis does: both ways of inverting."""
    q = np.concatenate([[np.cos(angle / 2)], np.asarray(axis) * np.sin(angle / 2)])
    pure = np.concatenate([[0.0], p])
    with_inverse = sc.quat_multiply(sc.quat_multiply(q, pure), sc.quat_inverse(q))[1:]
    with_conjugate = sc.quat_multiply(sc.quat_multiply(q, pure), sc.quat_conjugate(q))[1:]
    return with_inverse, with_conjugate


def _rotate_cases():
    """(where, axis, angle, p) of 05.3."""
    return (
        (
            say("for axis [1, 2, 2] (not unit), angle 1 rad, p = [0.5, -1, 2]"),
            [1.0, 2.0, 2.0],
            1.0,
            [0.5, -1.0, 2.0],
        ),
        (
            say("for axis z, angle pi/2, p = [1, 0, 0] (must be [0, 1, 0])"),
            [0.0, 0.0, 1.0],
            np.pi / 2,
            [1.0, 0.0, 0.0],
        ),
        (say("for the angle 0"), [0.0, 0.6, 0.8], 0.0, [1.0, 2.0, 3.0]),
        (say("for the angle pi about [1, 1, 0]"), [1.0, 1.0, 0.0], np.pi, [1.0, 0.0, 0.5]),
        (say("for a negative angle -2.5 about [0, 0, 5]"), [0.0, 0.0, 5.0], -2.5, [1.0, 1.0, 1.0]),
    )


@exercise(
    "05.3",
    kind="implement",
    function="rotate_point",
    todo="write rotate_point(axis, angle, p): build q from the axis and angle, return the "
    "vector part of q [0, p] q^-1",
    verified="rotate_point turns p by the angle about the axis (unit or not), also at 0 and pi "
    "and for negative angles",
    hints=(
        "The quaternion of a rotation holds the half angle and a unit axis",
        "Normalise the axis first; then rotate with the sandwich product, whose result is a "
        "pure quaternion",
        "q = [cos(θ/2), n sin(θ/2)] with n = axis / |axis|, and p' is the vector part of q "
        "[0, p] q^-1",
    ),
    forbidden=(
        "slamcourse.quat_rotate",
        "slamcourse.axis_angle_to_quat",
        "slamcourse.axis_angle_to_matrix",
        "slamcourse.rotvec_to_matrix",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_rotate_point(f):
    for where, axis, angle, p in _rotate_cases():
        axis, p = np.array(axis), np.array(p)
        got = as_result_array(call(f, axis, angle, p), (3,), "rotate_point(axis, angle, p)")
        not_unit = _unnormalised_axis(axis, angle, p)
        mistakes = [
            Mistake(
                _rotated(axis, 2 * angle, p),
                say(
                    "your point turned by twice the angle: q = [cos θ, n sin θ] "
                    "instead of the half angle"
                ),
                say(
                    "q = [cos(θ/2), n sin(θ/2)]: q appears twice in q p q^-1, and the turn of "
                    "the pair is θ"
                ),
            ),
            Mistake(
                _rotated(axis, -angle, p),
                say("your point turned the other way: you computed q^-1 p q"),
                say("p' = q p q^-1"),
            ),
            Mistake(
                not_unit[0],
                say(
                    "the axis was not normalised: q = [cos θ/2, axis sin θ/2] is then "
                    "not a rotation by θ"
                ),
                say("divide the axis by its norm first"),
            ),
            Mistake(
                not_unit[1],
                say(
                    "the axis was not normalised, so q is not a unit quaternion and "
                    "q* is not its inverse"
                ),
                say("divide the axis by its norm first"),
            ),
            Mistake(
                _rotated(axis, np.deg2rad(angle), p),
                say("you converted the angle from degrees: it is already in radians"),
                say("use the angle as it is"),
            ),
        ]
        diagnose(got, _rotated(axis, angle, p), mistakes, where, case_first=True)


# --- 05.4: Shepperd's matrix -> quaternion ------------------------------------------------------


def _textbook_quat(R):
    """The textbook inverse: q0 = sqrt(tr R + 1) / 2, the vector part over 4 q0 (every branch)."""
    R = np.asarray(R, dtype=float)
    q0 = np.sqrt(max(np.trace(R) + 1.0, 0.0)) / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.array([q0, R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / np.array(
            [1.0, 4 * q0, 4 * q0, 4 * q0]
        )


def _shepperd_cases():
    """(where, R) of 05.4: one case per branch (the largest 4 q_i^2 is i = 0, 1, 2, 3), then the
    identity and theta = pi exactly. The textbook formula is 4e-8 off in the second case."""
    return tuple(
        (where, sc.axis_angle_to_matrix(axis, angle))
        for where, axis, angle in (
            (say("for 0.3 rad about [1, 2, 2] (largest: q0)"), [1.0, 2.0, 2.0], 0.3),
            (
                say("for pi - 1e-4 about [0.9, 0.3, -0.3] (largest: q1)"),
                [0.9, 0.3, -0.3],
                np.pi - 1e-4,
            ),
            (
                say("for pi - 1e-6 about [0.2, -0.95, 0.1] (largest: q2)"),
                [0.2, -0.95, 0.1],
                np.pi - 1e-6,
            ),
            (say("for 3 rad about [-0.1, 0.3, 0.9] (largest: q3)"), [-0.1, 0.3, 0.9], 3.0),
            (say("for the identity"), [0.0, 0.0, 1.0], 0.0),
            (say("for pi about [1, -1, 2]"), [1.0, -1.0, 2.0], np.pi),
        )
    )


#: 4 q0^2 of 05.4's sweep: two values a decade from 3e-1 down to 1e-9, where q0 is not the largest
#: component and the trace branch loses about 1e-16 / q0^2 (1e-13 already at 4 q0^2 = 1e-3).
SHEPPERD_SWEEP = tuple(m * 10.0**-k for k in range(1, 10) for m in (3.0, 1.0))
#: The axes of the sweep: three per level, none near a coordinate axis.
_SWEEP_AXES = ((1.0, 2.0, 2.0), (-0.6, 0.2, 0.9), (0.3, -1.0, 0.4))


def _shepperd_sweep_cases():
    """(where, R) of 05.4's sweep: each 4 q0^2 of :data:`SHEPPERD_SWEEP` about each axis."""
    return tuple(
        (
            say(
                "for 4 q0² = {four_q0_squared:.0e} (θ = pi - {distance:.1e}) about {axis}",
                four_q0_squared=four_q0_squared,
                distance=np.pi - angle,
                axis=list(axis),
            ),
            sc.axis_angle_to_matrix(axis, angle),
        )
        for four_q0_squared in SHEPPERD_SWEEP
        for angle in (2 * np.arccos(np.sqrt(four_q0_squared) / 2),)
        for axis in _SWEEP_AXES
    )


#: What 05.4 demands of every case (its correct-line claims 1e-12).
SHEPPERD_TOL = 1e-13


def _shepperd_mistakes(R, q, got):
    off = min(np.abs(got - q).max(), np.abs(got + q).max())
    return [
        Mistake(
            _textbook_quat(R),
            say(
                "your quaternion is {off:.1e} off (12 digits need 1e-12): you used "
                "the trace branch, q0 = sqrt(tr R + 1) / 2, where q0 is not the largest "
                "component: a cancellation near θ = pi, and the vector part divides by that "
                "small q0",
                off=off,
            ),
            say("compute all four 4 q_i^2 from the diagonal and start from the largest"),
            "trace branch only",
            tol=1e-6,
        ),
        Mistake(
            sc.quat_conjugate(q),
            say(
                "you returned the conjugate q*, the quaternion of R^T: the signs of "
                "the off-diagonal differences are swapped"
            ),
            say("4 q0 q1 = R32 - R23 (1-based), not R23 - R32"),
            "conjugate",
        ),
        Mistake(
            np.roll(q, -1),
            say("you returned [x, y, z, w]: slamcourse stores [w, x, y, z]"),
            say("put q0 (the scalar) first"),
            "scalar last",
        ),
    ]


@exercise(
    "05.4",
    kind="implement",
    function="quat_from_matrix",
    todo="write quat_from_matrix(R) with Shepperd's method (the largest of the four 4 q_i^2 first)",
    verified="quat_from_matrix takes each of the four branches where it is the largest and is "
    "accurate to 1e-12 (up to the sign ±q) also for 4 q0² from 0.3 down to 1e-9 "
    "(θ up to pi - 3e-5) and at θ = pi",
    hints=(
        "The textbook formula divides by 4 q0, which can be tiny: which component is safe to "
        "divide by?",
        "The diagonal of R gives all four 4 q_i² at once; they add up to 4, so the largest is "
        "at least 1, and the off-diagonal sums and differences give the products 4 q_i q_j",
        "4 q0² = 1 + R11 + R22 + R33, 4 q1² = 1 + R11 - R22 - R33, ...; q_i = sqrt(4 q_i²) / "
        "2 for the largest, each other q_j = (4 q_i q_j) / (4 q_i)",
    ),
    forbidden=(
        "slamcourse.matrix_to_quat",
        "slamcourse.matrix_to_rotvec",
        "slamcourse.matrix_to_axis_angle",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_shepperd(f):
    for where, R in (*_shepperd_cases(), *_shepperd_sweep_cases()):
        q = sc.matrix_to_quat(R)
        got = call(f, R)
        if np.all(np.isfinite(np.asarray(got, dtype=float))):
            got = as_result_array(got, (4,), say("quat_from_matrix(R) {where}", where=where))
            diagnose(
                got,
                q,
                _shepperd_mistakes(R, q, got),
                where,
                tol=SHEPPERD_TOL,
                up_to_sign=True,
                case_first=True,
            )
        else:
            raise NotYetRight(
                say(
                    "{where}: your quaternion contains NaN or inf: {got}, a "
                    "division by a q_i that is 0 here",
                    where=where,
                    got=fmt(np.asarray(got, dtype=float)),
                ),
                say("divide only by 4 q_i of the largest 4 q_i^2: |q_i| is then at least 1/2"),
                "division by zero",
            )


# --- 05.5: slerp --------------------------------------------------------------------------------


def _slerp_weights(q0, q1, t, omega):
    """``(sin((1 - t) Ω) q0 + sin(t Ω) q1) / sin Ω`` (NaN, without a warning, at Ω = 0)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


def _no_flip_slerp(q0, q1, t):
    """Slerp without replacing q1 by -q1 when q0 . q1 < 0: the long way round."""
    return _slerp_weights(q0, q1, t, np.arccos(np.clip(np.dot(q0, q1), -1.0, 1.0)))


def _nlerp(q0, q1, t):
    """Normalised linear interpolation (with the sign flip): the right path, not the speed."""
    q1 = q1 if np.dot(q0, q1) >= 0 else -q1
    q = (1 - t) * q0 + t * q1
    return q / np.linalg.norm(q)


_Q_A = sc.axis_angle_to_quat([1.0, 2.0, -1.0], 0.4)
_Q_B = sc.axis_angle_to_quat([-0.5, 1.0, 2.0], 2.2)
_Q_C = sc.axis_angle_to_quat([0.3, -0.4, 1.0], 5.5)  # q_a . q_c < 0: needs the flip


def _slerp_cases():
    """(where, q0, q1, t) of 05.5; the near-parallel pair is 1e-9 rad apart (q0 . q1 rounds
    to 1)."""
    return (
        (say("for q0 . q1 > 0, t = 0.3"), _Q_A, _Q_B, 0.3),
        (say("for q0 . q1 < 0, t = 0.25"), _Q_A, _Q_C, 0.25),
        (say("at t = 0"), _Q_A, _Q_B, 0.0),
        (say("at t = 1"), _Q_A, _Q_B, 1.0),
        (
            say("for two quaternions 1e-9 rad apart, t = 0.5"),
            _Q_B,
            sc.quat_multiply(_Q_B, sc.axis_angle_to_quat([0.0, 1.0, 0.0], 1e-9)),
            0.5,
        ),
        (say("for q1 = q0, t = 0.7"), _Q_B, _Q_B.copy(), 0.7),
    )


#: Ω = arccos(q0 . q1) of 05.5's sweep, two values a decade from 3e-2 down to 1e-8, at t = 0.2
#: (where nlerp is off the most, about Ω³ / 64): a switch to the linear formula wider than
#: q0 . q1 > 1 - 1e-8 is off by more than 1e-13 in one of them, and so is a slerp that returns q0
#: or NaN where q0 . q1 rounds to 1.
SLERP_SWEEP = tuple(m * 10.0**-k for k in range(2, 9) for m in (3.0, 1.0))


def _slerp_sweep_cases():
    """(where, q0, q1, t) of 05.5's sweep: each Ω of :data:`SLERP_SWEEP`, at t = 0.2."""
    return tuple(
        (
            say("for q0, q1 with Ω = arccos(q0 . q1) = {omega:.0e}, t = 0.2", omega=omega),
            _Q_A,
            sc.quat_multiply(_Q_A, sc.axis_angle_to_quat([0.6, -0.8, 0.0], 2 * omega)),
            0.2,
        )
        for omega in SLERP_SWEEP
    )


#: What 05.5 demands of every case (its correct-line claims 1e-12).
SLERP_TOL = 1e-13


def _nlerp_mistake(q0, q1, t):
    """nlerp: everywhere (a mistake of method), or where the switch to it is too wide."""
    d = abs(float(np.dot(q0, q1)))
    if d > 0.999:
        off = np.abs(_nlerp(q0, q1, t) - sc.quat_slerp(q0, q1, t)).max()
        return Mistake(
            _nlerp(q0, q1, t),
            say(
                "you switched to the linear formula at q0 . q1 = 1 - "
                "{gap:.0e}: there nlerp is {off:.1e} off the arc (12 digits need "
                "1e-12), so the switch is too wide",
                gap=1 - d,
                off=off,
            ),
            say(
                "the linear formula is off by about Ω³ / 64: switch only where that "
                "is below rounding"
            ),
            "near-parallel switch too wide",
        )
    return Mistake(
        _nlerp(q0, q1, t),
        say(
            "you interpolated linearly and normalised (nlerp): the path is "
            "right, but the speed is not constant"
        ),
        say("use the sine weights; the linear formula only for nearly parallel q0, q1"),
        "nlerp",
    )


@exercise(
    "05.5",
    kind="implement",
    function="slerp",
    todo="write slerp(q0, q1, t) for unit quaternions q0, q1 and a number t in [0, 1]",
    verified="slerp takes the shorter arc (q1 -> -q1 when q0 . q1 < 0), turns at constant speed, "
    "hits both ends, stays finite for (nearly) parallel quaternions, and is accurate to "
    "1e-12 for pairs from 0.06 down to 1e-8 rad apart",
    hints=(
        "Think of the two quaternions as points on the unit sphere of 4D, where q and -q are "
        "one rotation",
        "Pick the sign that gives the shorter arc; the sine weights turn at constant speed "
        "but are 0 / 0 where the two nearly coincide, and there the normalised chord is as "
        "good as the arc",
        "(sin((1 - t) Ω) q0 + sin(t Ω) q1) / sin Ω with cos Ω = q0 · q1 ≥ 0; the normalised "
        "chord is off the arc by about Ω³ / 64",
    ),
    forbidden=(
        "slamcourse.quat_slerp",
        "scipy.spatial.transform.Slerp",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_slerp(f):
    for where, q0, q1, t in (*_slerp_cases(), *_slerp_sweep_cases()):
        got = np.asarray(call(f, q0, q1, t), dtype=float)
        if got.shape == (4,) and not np.all(np.isfinite(got)):
            raise NotYetRight(
                say(
                    "{where}: your slerp returned {got}: sin Ω = 0 when q0 . q1 "
                    "rounds to 1, and the formula divides 0 by 0",
                    where=where,
                    got=fmt(got),
                ),
                say(
                    "where q0 . q1 is that close to 1, the normalised linear "
                    "interpolation is as good as the arc (it is off by about "
                    "Ω³ / 64)"
                ),
                "near-parallel",
            )
        got = as_result_array(got, (4,), say("slerp(q0, q1, t) {where}", where=where))
        expected = sc.quat_slerp(q0, q1, t)
        mistakes = [
            Mistake(
                _no_flip_slerp(q0, q1, t),
                say(
                    "your slerp takes the long way round: q0 . q1 < 0 means q1 is "
                    "more than a half turn away on the sphere, and -q1 (the same rotation) is "
                    "nearer"
                ),
                say("when q0 . q1 < 0, -q1 (the same rotation) is the nearer end"),
                "no sign flip",
            ),
            Mistake(
                sc.quat_slerp(q0, q1, 1 - t),
                say("t runs the wrong way: your slerp is at q1 for t = 0"),
                say("q0 gets the weight sin((1 - t) Ω)"),
                "t reversed",
            ),
            _nlerp_mistake(q0, q1, t),
        ]
        diagnose(got, expected, mistakes, where, tol=SLERP_TOL, up_to_sign=True, case_first=True)


# --- 05.6: which quaternions survive the storage-order trap -------------------------------------

#: The choices of 05.6, as a TUM file stores them, [qx, qy, qz, qw].
STORAGE_CHOICES = {
    "a": [0.0, 0.0, 0.0, 1.0],
    "b": [0.5, 0.5, 0.5, 0.5],
    "c": [0.0, 0.0, 0.3826834, 0.9238795],
    "d": [0.5, -0.5, 0.5, -0.5],
    "e": [1.0, 0.0, 0.0, 0.0],
}


def harmless_choices() -> set[str]:
    """The letters whose four numbers, read as [w, x, y, z], give the file's own rotation."""
    return {
        letter
        for letter, xyzw in STORAGE_CHOICES.items()
        if np.allclose(sc.quat_to_matrix(np.roll(xyzw, 1)), sc.quat_to_matrix(xyzw))
    }


def storage_why(letter: str):
    """Why choice ``letter`` of 05.6 is harmful or harmless, in the language of the checks.

    The explanation of 05.6 (its ``reveal``) is these five, in the order a, c, e, b, d
    (``tests/test_exercises_nb05.py`` keeps the two in step).
    """
    return {
        "a": lambda: say(
            "(a) is the identity in the file, but read as [w, x, y, z] it has w = 0: "
            "half a turn about z"
        ),
        "c": lambda: say("(c), 45° of yaw, becomes 180° about [0, 0.383, 0.924] (w = 0 again)"),
        "e": lambda: say(
            "(e) is half a turn about x in the file, [0, 1, 0, 0] as [w, x, y, z]; "
            "read wrongly it is [1, 0, 0, 0], the identity"
        ),
        "b": lambda: say(
            "(b) is harmless: shifting [0.5, 0.5, 0.5, 0.5] by one place gives the same numbers"
        ),
        "d": lambda: say(
            "(d) is harmless too: shifting [0.5, -0.5, 0.5, -0.5] by one place "
            "gives its negative, and -q is the same rotation as q"
        ),
    }[letter]()


def _letters(answer) -> set[str]:
    """The student's choice as a set of letters: "bd", "b, d", {"b", "d"} or ["b", "d"]."""
    if isinstance(answer, str):
        return {ch for ch in answer.lower() if ch.isalpha()}
    if isinstance(answer, (set, frozenset, list, tuple)) and all(
        isinstance(x, str) for x in answer
    ):
        return {x.strip().lower() for x in answer}
    raise WrongForm(
        say("expected letters, got {got}", got=fmt(answer)), say('e.g. harmless = "ae"')
    )


@exercise(
    "05.6",
    kind="predict",
    todo='set harmless to the letters of the quaternions that survive the trap, e.g. "ae"',
    verified="(b) and (d): read as [w, x, y, z] the numbers are shifted by one place, which gives "
    "the same rotation only if the shift gives q or -q",
    hints=(
        "Which operation on the four numbers does the mistake perform?",
        "Reading [x, y, z, w] as [w, x, y, z] shifts the numbers by one place; the rotation "
        "survives only if the shifted numbers describe the same rotation",
        "q and -q are one rotation: harmless means the shift gives q or -q",
    ),
    reveal="Why: (a) is the identity in the file, but read as [w, x, y, z] it has w = 0: half a "
    "turn about z; (c), 45° of yaw, becomes 180° about [0, 0.383, 0.924] (w = 0 again); "
    "(e) is half a turn about x in the file, [0, 1, 0, 0] as [w, x, y, z]; read wrongly "
    "it is [1, 0, 0, 0], the identity; (b) is harmless: shifting [0.5, 0.5, 0.5, 0.5] by "
    "one place gives the same numbers; (d) is harmless too: shifting [0.5, -0.5, 0.5, "
    "-0.5] by one place gives its negative, and -q is the same rotation as q.",
)
def _check_storage_order(answer):
    require_attempt(answer)
    chosen, right = _letters(answer), harmless_choices()
    if unknown := chosen - set(STORAGE_CHOICES):
        raise WrongForm(
            say("{letters} is not one of the choices a to e", letters=", ".join(sorted(unknown))),
            say("answer with letters a to e"),
        )
    if chosen == right:
        return
    wrongly_chosen = sorted(chosen - right)
    if wrongly_chosen:
        name = "identity thought safe" if "a" in wrongly_chosen else "harmful thought safe"
        raise NotYetRight(
            functools.reduce(
                lambda a, b: say("{earlier}; {later}", earlier=a, later=b),
                [storage_why(k) for k in wrongly_chosen],
            ),
            say(
                "compare the four numbers shifted by one place with the numbers "
                "themselves, up to sign"
            ),
            name,
        )
    missed = len(right - chosen)
    others = (
        say("one of the others also survives the trap")
        if missed == 1
        else say("{missed} of the others also survive the trap", missed=missed)
    )
    raise NotYetRight(
        say(
            "every letter you chose is harmless, but you left out {missed} more: {others}",
            missed=missed,
            others=others,
        ),
        say("q and -q are the same rotation"),
        "sign overlooked",
    )


# --- 05.7: the small-angle update ---------------------------------------------------------------


def _small_update(q, delta, half=0.5, left=False, normalise=True):
    """``q [1, delta/2]`` (``left``: ``[1, delta/2] q``), normalised; wrong variants by flags."""
    dq = np.concatenate([[1.0], half * np.asarray(delta, dtype=float)])
    out = sc.quat_multiply(dq, q) if left else sc.quat_multiply(q, dq)
    return out / np.linalg.norm(out) if normalise else out


def _update_cases():
    """(where, q, delta) of 05.7."""
    return (
        (
            say("for q of 1 rad about [1, 2, 2] and δ = [0.01, -0.02, 0.005]"),
            sc.axis_angle_to_quat([1.0, 2.0, 2.0], 1.0),
            np.array([0.01, -0.02, 0.005]),
        ),
        (
            say("for q = identity and δ = [0, 0, 0.03]"),
            np.array([1.0, 0.0, 0.0, 0.0]),
            np.array([0.0, 0.0, 0.03]),
        ),
        (say("for δ = 0"), sc.axis_angle_to_quat([0.0, 1.0, 0.0], 2.0), np.zeros(3)),
    )


@exercise(
    "05.7",
    kind="implement",
    function="small_update",
    todo="write small_update(q, delta): q turned by the small body-frame rotation vector delta, to "
    "first order, as a unit quaternion",
    verified="small_update is q [1, δ/2] / |q [1, δ/2]|: the first-order quaternion of δ, on "
    "the right (body frame), renormalised",
    hints=(
        "For small angles sin(θ/2) ≈ θ/2 and cos(θ/2) ≈ 1",
        "A body-frame turn multiplies on the right, and the first-order quaternion is not a "
        "unit one: divide by its norm",
        "q_new = q [1, δ/2] / |q [1, δ/2]|",
    ),
    forbidden=(
        "slamcourse.rotvec_to_quat",
        "slamcourse.axis_angle_to_quat",
        "slamcourse.rotvec_to_matrix",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_small_update(f):
    for where, q, delta in _update_cases():
        got = as_result_array(
            call(f, q, delta), (4,), say("small_update(q, delta) {where}", where=where)
        )
        exact = sc.quat_multiply(q, sc.rotvec_to_quat(delta))
        mistakes = [
            Mistake(
                _small_update(q, delta, half=1.0),
                say("you used [1, δ]: that turns by about twice δ"),
                say("the vector part of a quaternion is sin(θ/2) n ≈ δ/2"),
                "full delta",
            ),
            Mistake(
                _small_update(q, delta, left=True),
                say(
                    "you multiplied on the left, [1, δ/2] q: that turns about the "
                    "world axes; a body-frame update goes on the right"
                ),
                say("q_new = q [1, δ/2]"),
                "left multiplied",
            ),
            Mistake(
                _small_update(q, delta, normalise=False),
                say(
                    "your quaternion is not a unit one: |[1, δ/2]| = sqrt(1 + |δ|²/4) "
                    "> 1, and the norm grows with every update"
                ),
                say("divide the product by its norm"),
                "not normalised",
            ),
            Mistake(
                exact,
                say(
                    "you returned the exact update q exp(δ/2): right as a rotation, "
                    "but the exercise is the first-order form, which needs no "
                    "sin and cos"
                ),
                say("dq = [1, δ/2], then normalise"),
                "exact exponential",
            ),
        ]
        diagnose(got, _small_update(q, delta), mistakes, where, tol=1e-13, case_first=True)


# --- 05.8: the small update of a rotation matrix ------------------------------------------------


def _rodrigues_unit_axis_missing(delta):
    """``I + sin θ δ^ + (1 - cos θ) (δ^)²``: Rodrigues with ``δ`` where the unit axis belongs."""
    theta, K = np.linalg.norm(delta), sc.hat(delta)
    return np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * (K @ K)


def _matrix_updates(R, delta):
    """The look-alike updates of ``R`` by ``δ``, by name (``"exact"`` is the right one)."""
    K, step = sc.hat(delta), sc.rotvec_to_matrix(delta)
    first, second = np.eye(3) + K, np.eye(3) + K + K @ K / 2
    return {
        "exact": R @ step,
        "additive": R + K,
        "first order": R @ first,
        "first order projected": sc.project_to_rotation(R @ first),
        "second order": R @ second,
        "left": step @ R,
        "left first order": first @ R,
        "left first order projected": sc.project_to_rotation(first @ R),
        "inverse step": R @ step.T,
        "axis not normalised": R @ _rodrigues_unit_axis_missing(delta),
    }


#: A generic orientation for 05.8, and the direction of its δ (a unit vector).
_R_05_8 = sc.axis_angle_to_matrix([1.0, -2.0, 2.0], 1.2)
_DIRECTION_05_8 = np.array([2.0, 3.0, -6.0]) / 7.0
#: |δ| of 05.8: 0.5 rad, then two values a decade from 0.1 down to 1e-9, so that a small-angle
#: branch (first or second order) taken anywhere in that range is off by more than 1e-13.
_UPDATE_SIZES = (0.5, *(m * 10.0**-k for k in range(1, 10) for m in (3.0, 1.0)))


def _matrix_update_cases():
    """(where, R, delta) of 05.8: each size of :data:`_UPDATE_SIZES`, δ = 0 and R = I."""
    return (
        *(
            (say("for |δ| = {size:.0e} rad", size=size), _R_05_8, size * _DIRECTION_05_8)
            for size in _UPDATE_SIZES
        ),
        (say("for δ = 0"), _R_05_8, np.zeros(3)),
        (say("for R = I and δ = [0.1, -0.2, 0.3]"), np.eye(3), np.array([0.1, -0.2, 0.3])),
    )


#: What 05.8 demands of every case (its correct-line claims 1e-12).
MATRIX_UPDATE_TOL = 1e-13


def _matrix_update_mistakes(R, delta):
    size = np.linalg.norm(delta)
    updates = _matrix_updates(R, delta)
    small = size <= 1e-2
    too_wide = say("a small-angle branch used at this size is too wide for 12 digits")
    first = say(
        "your result is R (I + δ^), the first-order update, off by about |δ|²/2 = {err:.1e}: {why}",
        err=size**2 / 2,
        why=too_wide if small else say("I + δ^ is no rotation: (I + δ^)^T (I + δ^) = I - (δ^)²"),
    )
    second = say(
        "your result is R (I + δ^ + (δ^)²/2), the second-order series, off by about |δ|³/6 = "
        "{err:.1e}: {why}",
        err=size**3 / 6,
        why=too_wide if small else say("the series needs all its terms"),
    )
    return [
        Mistake(
            updates["additive"],
            say(
                "you returned R + δ^: rotations do not add, and R + δ^ is no "
                "rotation (nor is it the first-order update, which is R (I + δ^))"
            ),
            say("the update multiplies R by the rotation of δ"),
            "additive",
        ),
        Mistake(
            updates["first order"],
            first,
            say(
                "use exp(δ^), Rodrigues' formula, at every size: sin θ and 1 - cos θ stay "
                "accurate as θ -> 0"
            )
            if small
            else say("use exp(δ^), Rodrigues' formula"),
            "small-angle branch too wide" if small else "first order",
        ),
        Mistake(
            updates["first order projected"],
            say(
                "your result is R (I + δ^) projected back onto SO(3): a rotation, "
                "but by arctan|δ| instead of |δ|, about |δ|³/3 = {err:.1e} too little",
                err=size**3 / 3,
            ),
            say("the rotation by δ itself is exp(δ^)"),
            "first order projected",
        ),
        Mistake(
            updates["second order"],
            second,
            say("Rodrigues' formula is exact at every size, no series needed"),
            "second-order branch too wide" if small else "second order",
        ),
        Mistake(
            updates["left"],
            say(
                "you multiplied on the left, exp(δ^) R: that turns about the world "
                "axes; a body-frame update goes on the right"
            ),
            say("R_new = R exp(δ^)"),
            "left multiplied",
        ),
        Mistake(
            updates["left first order"],
            say(
                "you multiplied (I + δ^) on the left: the first-order update about "
                "the world axes; the body-frame one is on the right, and exact"
            ),
            say("R_new = R exp(δ^)"),
            "left first order",
        ),
        Mistake(
            updates["left first order projected"],
            say(
                "you multiplied (I + δ^) on the left and projected back onto SO(3): "
                "that turns about the world axes, and by arctan|δ| instead of "
                "|δ|"
            ),
            say("R_new = R exp(δ^)"),
            "left first order projected",
        ),
        Mistake(
            updates["inverse step"],
            say("your step turns the other way: R exp(-δ^) (the transpose of the step)"),
            say("the sin θ term of Rodrigues is + sin θ n^"),
            "inverse step",
        ),
        Mistake(
            updates["axis not normalised"],
            say("you put δ into Rodrigues' formula where the unit axis n = δ / |δ| belongs"),
            say("Rodrigues' formula takes the unit axis and the angle apart"),
            "axis not normalised",
        ),
    ]


@exercise(
    "05.8",
    kind="implement",
    function="update_rotation",
    todo="write update_rotation(R, delta): R exp(δ^), with Rodrigues' formula written yourself",
    verified="update_rotation is R exp(δ^), the body-frame update, accurate to 1e-12 from "
    "|δ| = 0.5 down to 1e-9 and at δ = 0 (not R + δ^, not R (I + δ^) projected or not, "
    "not exp(δ^) R)",
    hints=(
        "Which of R + δ^, R (I + δ^) and R exp(δ^) is a rotation, and about which axes does "
        "each turn?",
        "exp(δ^) is Rodrigues' formula with θ = |δ| and the unit axis n = δ / θ; it is "
        "accurate at every size, so only δ = 0 needs care; the body frame is on the right",
        "R_new = R (I + sin θ n^ + (1 - cos θ) (n^)²), and R_new = R at δ = 0",
    ),
    forbidden=(
        "slamcourse.rotvec_to_matrix",
        "slamcourse.axis_angle_to_matrix",
        "slamcourse.rotvec_to_quat",
        "slamcourse.axis_angle_to_quat",
        "slamcourse.quat_to_matrix",
        "slamcourse.matrix_to_rotvec",
        "scipy.spatial.transform.Rotation",
        "scipy.linalg.expm",
    ),
)
def _check_update_rotation(f):
    for where, R, delta in _matrix_update_cases():
        got = call(f, R, delta)
        if np.asarray(got).shape == (3, 3) and not np.all(np.isfinite(np.asarray(got, float))):
            raise NotYetRight(
                say(
                    "{where}: your matrix contains NaN or inf: the axis δ / |δ| is 0 / 0 there",
                    where=where,
                ),
                say("exp(0^) is I: handle δ = 0 on its own"),
                "division by zero",
            )
        got = as_result_array(got, (3, 3), say("update_rotation(R, delta) {where}", where=where))
        expected = R @ sc.rotvec_to_matrix(delta)
        diagnose(
            got,
            expected,
            _matrix_update_mistakes(R, delta),
            where,
            tol=MATRIX_UPDATE_TOL,
            case_first=True,
        )
