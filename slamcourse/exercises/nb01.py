"""Checks of notebook 01, points, vectors and frames: ``check("01.k", answer)``.

- 01.1 (implement) ``body_to_world_2d(x, y, theta, p_body)``: a point of the robot frame in the
  world frame, ``p_W = R(theta) p_B + [x, y]``.
- 01.2 (implement) ``hat(a)``: the skew-symmetric matrix with ``hat(a) @ b == a x b``.
- 01.3 (implement) ``angle_between(a, b)``: accurate also for nearly parallel vectors.
- 01.4 (derive) the components of ``a x b`` from the determinant form, with sympy.
"""

from __future__ import annotations

import math

import numpy as np

from ..skew import hat
from ._framework import (
    Mistake,
    NotYetRight,
    as_result_array,
    call,
    close,
    diagnose,
    exercise,
    fmt,
    student_function,
)
from ._symbolic import sympy_answer


def _rot2(theta: float) -> np.ndarray:
    """The 2D rotation by ``theta``: ``[[cos, -sin], [sin, cos]]``."""
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


# --- 01.1 -------------------------------------------------------------------------------------

#: (x, y, theta, p_body): a generic pose first, so that every mistake shows; then the edges.
POSES_2D = [
    (2.0, 1.0, math.pi / 6, [1.5, 0.5]),
    (-1.0, 3.0, -2.0, [0.4, -1.2]),
    (0.0, 0.0, 0.0, [1.0, 2.0]),
    (1.5, -0.5, 0.0, [0.0, 0.0]),
    (0.0, 0.0, math.pi / 2, [1.0, 0.0]),
    (2.0, 1.0, math.pi, [1.0, 0.5]),
]


@exercise("01.1", kind="implement",
          todo="write body_to_world_2d(x, y, theta, p_body), returning R(theta) @ p_body + [x, y]",
          verified="p_W = R(theta) p_B + t for 6 poses, incl. theta = 0, pi/2, pi, negative theta "
                   "and the robot's own origin",
          hint="build R = [[cos, -sin], [sin, cos]] of theta, rotate p_body, then add (x, y)")
def check_body_to_world_2d(answer):
    f = student_function(answer, "body_to_world_2d")
    for x, y, theta, p in POSES_2D:
        p, t, R = np.array(p), np.array([x, y]), _rot2(theta)
        where = f"for the pose (x, y, theta) = ({x:g}, {y:g}, {theta:.4g}) and p_body = {fmt(p)}"
        got = as_result_array(call(f, x, y, theta, p), (2,), "body_to_world_2d(...)")
        diagnose(got, R @ p + t, [
            Mistake(R.T @ p + t, f"{where}, you rotated by -theta: that is R^T p + t, not R p + t",
                    "R(theta) = [[cos, -sin], [sin, cos]]: the minus sign sits top right"),
            Mistake(R @ p, f"{where}, the translation is missing: you returned R p",
                    "add the robot's position (x, y) after rotating"),
            Mistake(R @ (p + t), f"{where}, you rotated the translation too: R (p + t)",
                    "(x, y) is already in world coordinates: add it after rotating, R p + t"),
            Mistake(R.T @ (p - t), f"{where}, you went the other way, world -> body: R^T (p - t)",
                    "p_body is in the robot frame; its world coordinates are R p_body + t"),
        ], where)


# --- 01.2 -------------------------------------------------------------------------------------

#: (a, b): the product hat(a) @ b must be a x b; b parallel to a, a zero, a an axis.
HAT_CASES = [
    ([1.0, 2.0, 3.0], [-0.5, 4.0, 1.0]),
    ([0.3, -1.1, 0.7], [0.6, -2.2, 1.4]),
    ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
    ([0.0, 0.0, 0.0], [1.0, -2.0, 0.5]),
    ([-2.0, 0.5, -4.0], [3.0, 1.0, 2.0]),
]


@exercise("01.2", kind="implement",
          todo="write hat(a), returning the 3x3 skew-symmetric matrix of a",
          verified="hat(a) is skew-symmetric and hat(a) @ b == a x b for 5 pairs, "
                   "incl. a = 0, a along z, and b parallel to a",
          hint="row 1 is [0, -a3, a2]; below the diagonal each entry is minus its mirror")
def check_hat(answer):
    f = student_function(answer, "hat")
    for a, b in HAT_CASES:
        a, b = np.array(a), np.array(b)
        where = f"for a = {fmt(a)}"
        got = as_result_array(call(f, a), (3, 3), "hat(a)")
        expected = hat(a)
        if close(got, expected):
            continue
        if close(got, -expected):
            raise NotYetRight(f"{where}, your matrix is hat(a)^T = -hat(a): every sign is flipped, "
                              "so hat(a) @ b gives b x a",
                              "the entry in row 1, column 2 is -a3")
        if not close(got, -got.T):
            raise NotYetRight(f"{where}, your matrix is not skew-symmetric: M + M^T = "
                              f"{fmt(got + got.T)}, a sign slipped",
                              "the diagonal is 0 and M[j, i] = -M[i, j]")
        raise NotYetRight(f"{where}, hat(a) @ b = {fmt(got @ b)} but a x b = {fmt(np.cross(a, b))} "
                          f"(b = {fmt(b)}): some entries are in the wrong place",
                          "row i of hat(a) does not contain a_i: [[0, -a3, a2], [a3, 0, -a1], "
                          "[-a2, a1, 0]]")


# --- 01.3 -------------------------------------------------------------------------------------

#: (a, b, how they are written in a diagnosis): a generic pair, perpendicular, antiparallel, and
#: (nearly) parallel vectors; the parallel pair's a . b / (|a| |b|) rounds to 1 + 2e-16.
ANGLE_CASES = [
    ([1.0, 0.0, 0.0], [1.0, 2.0, 0.0], "a = [1, 0, 0], b = [1, 2, 0]"),
    ([2.0, -1.0, 0.5], [0.5, 1.0, 0.0], "perpendicular a = [2, -1, 0.5], b = [0.5, 1, 0]"),
    ([3.0, 4.0, 0.0], [-1.5, -2.0, 0.0], "antiparallel a = [3, 4, 0], b = [-1.5, -2, 0]"),
    ([0.1, 0.1, 0.2], [1.0, 1.0, 2.0], "parallel a = [0.1, 0.1, 0.2], b = [1, 1, 2]"),
    ([1.0, 0.0, 0.0], [1.0, 1e-9, 0.0], "nearly parallel a = [1, 0, 0], b = [1, 1e-9, 0]"),
    ([3.0, 4.0, 0.0], [3.0 - 4e-7, 4.0 + 3e-7, 0.0],
     "nearly parallel a = [3, 4, 0], b = [3 - 4e-7, 4 + 3e-7, 0]"),
    ([1.0, 0.0, 0.0], [-1.0, 1e-9, 0.0], "nearly antiparallel a = [1, 0, 0], b = [-1, 1e-9, 0]"),
]


def reference_angle(a, b) -> float:
    """The angle between ``a`` and ``b`` by ``atan2(|a x b|, a . b)``: accurate to a few ulp."""
    return math.atan2(float(np.linalg.norm(np.cross(a, b))), float(np.dot(a, b)))


def _angle_result(value, where: str) -> float:
    """The student's angle as a float; NaN gets the arccos diagnosis."""
    try:
        nan = bool(np.isnan(np.asarray(value, dtype=float)).all())
    except (TypeError, ValueError):
        nan = False
    if nan:
        raise NotYetRight(f"{where}, you got NaN: arccos was given a number outside [-1, 1] "
                          "(a . b not divided by |a| |b|, or the quotient rounded just above 1)",
                          "atan2(|a x b|, a . b) never leaves its domain")
    return float(as_result_array(value, (), "angle_between(a, b)"))


@exercise("01.3", kind="implement",
          todo="write angle_between(a, b), returning the angle in radians, in [0, pi]",
          verified="the angle within 1e-12 rad near 0 and pi (1e-9 relative elsewhere) for 7 "
                   "pairs, incl. parallel, antiparallel and nearly parallel vectors of any length",
          hint="theta = atan2(|a x b|, a . b) is accurate for every angle")
def check_angle_between(answer):
    f = student_function(answer, "angle_between")
    for a, b, what in ANGLE_CASES:
        a, b = np.array(a), np.array(b)
        expected = reference_angle(a, b)
        near_0_or_pi = min(expected, math.pi - expected)
        tol = 1e-9 * max(near_0_or_pi, 1e-3)  # 1e-12 rad near 0 and pi, else 1e-9 relative
        where = f"for {what}"
        got = _angle_result(call(f, a, b), where)
        if abs(got - expected) <= tol:
            continue
        if near_0_or_pi < 1e-6 and abs(got - expected) < 1e-7:
            raise NotYetRight(f"{where}, you got {got:.10g} instead of {expected:.10g}: arccos "
                              "loses the digits there, since cos theta = 1 - theta^2/2 rounds "
                              "to 1 for theta below 1e-8",
                              "theta = atan2(|a x b|, a . b) keeps full relative accuracy")
        mistakes = [
            Mistake(math.degrees(expected), f"{where}, you got {got:.6g}: that is the angle in "
                    "degrees", "return radians (np.degrees only for printing)"),
            Mistake(math.pi / 2 - expected, f"{where}, you got pi/2 - theta: the arguments of "
                    "atan2 are swapped", "atan2(y, x) takes the sine-like |a x b| first"),
        ]
        dot = float(np.dot(a, b))
        if -1.0 <= dot <= 1.0:
            mistakes.append(Mistake(math.acos(dot), f"{where}, you got arccos(a . b), but a and "
                                    "b are not unit vectors", "divide a . b by |a| |b|"))
        diagnose(got, expected, mistakes, where, tol=tol)


# --- 01.4 -------------------------------------------------------------------------------------


@exercise("01.4", kind="derive",
          todo="expand the determinant with rows (i, j, k), a, b and collect the coefficients "
               "of i, j, k into cross = sp.Matrix([...])",
          verified="sympy: your vector equals a x b = [a2 b3 - a3 b2, a3 b1 - a1 b3, "
                   "a1 b2 - a2 b1] for symbolic a, b",
          hint="D = sp.Matrix([[i, j, k], a.T, b.T]).det(); then D.coeff(i), D.coeff(j), "
               "D.coeff(k)")
def check_cross_from_determinant(answer):
    import sympy as sp

    from ..symbolic import vector

    a, b = vector("a"), vector("b")
    i, j, k = sp.symbols("i j k")
    got = sympy_answer(answer, [*a, *b, i, j, k], "your cross")
    if got.shape == (1, 1) and got[0].has(i, j, k):
        raise NotYetRight("you handed over the determinant as one expression in i, j, k",
                          "collect the coefficient of each unit vector: "
                          "sp.Matrix([D.coeff(i), D.coeff(j), D.coeff(k)])")
    if len(got) != 3:
        raise NotYetRight(f"your cross should have 3 components, got shape {got.shape}",
                          "return sp.Matrix([x, y, z])")
    got = got.reshape(3, 1)
    expected = a.cross(b)

    def same(u):
        return (u - got).expand() == sp.zeros(3, 1)

    if same(expected):
        return
    if same(-expected):
        raise NotYetRight("your vector is b x a = -(a x b): the rows of the determinant are "
                          "i j k, then a, then b", "put a in the second row")
    if same(sp.Matrix([expected[0], -expected[1], expected[2]])):
        raise NotYetRight("the j component has the wrong sign: expanding along the first row, "
                          "the cofactor of j carries a minus (signs + - +)",
                          "a x b = i (a2 b3 - a3 b2) - j (a1 b3 - a3 b1) + k (a1 b2 - a2 b1)")
    raise NotYetRight(f"your vector {list(got)} is not a x b", "expand the determinant again")
