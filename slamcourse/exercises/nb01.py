"""Checks of notebook 01, points, vectors and frames: ``check("01.k", answer)``.

- 01.1 (implement) ``body_to_world_2d(x, y, theta, p_body)``: a point of the robot frame in the
  world frame, ``p_W = R(theta) p_B + [x, y]``; catches R^T, the lost translation, degrees.
- 01.2 (derive) ``cross_from_determinant(a, b)``: the components of ``a x b`` by expanding the
  determinant with sympy (``Matrix.cross`` and the hat matrix raise while it runs).
- 01.3 (implement) ``vee(M)``: the vector of a skew-symmetric matrix, refusing one that is not.
- 01.4 (implement) ``angle_between(a, b)``: accurate also for nearly parallel vectors.
"""

from __future__ import annotations

import math

import numpy as np

from ..skew import hat
from ._diagnosis import Mistake, as_result_array, diagnose
from ._framework import (
    NotYetRight,
    call,
    exercise,
    expect_refusal,
    fmt,
    fmt_size,
    number_near,
    prescribed_tolerance,
)
from ._language import Text, english_of, say
from ._symbolic import read_by_sympy, sympy_answer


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


@exercise(
    "01.1",
    kind="implement",
    function="body_to_world_2d",
    todo="write body_to_world_2d(x, y, theta, p_body), returning the world coordinates of "
    "the robot-frame point p_body",
    verified="p_W = R(theta) p_B + t for 6 poses, incl. theta = 0, pi/2, pi, negative theta "
    "and the robot's own origin",
    hints=(
        "Two steps: turn the point with the robot, then move it to where the robot "
        "stands. Which of the two is already written in world coordinates?",
        "The columns of R(theta) are the robot's forward and left axes written in the "
        "world: p_body walks along them, starting from the robot's position (x, y).",
        "p_W = R(theta) p_B + t, with R(theta) = [[cos theta, -sin theta], [sin theta, "
        "cos theta]] and t = (x, y).",
    ),
)
def check_body_to_world_2d(f):
    for x, y, theta, p in POSES_2D:
        p, t, R = np.array(p), np.array([x, y]), _rot2(theta)
        where = say(
            "for the pose (x, y, theta) = ({x:g}, {y:g}, {theta:.4g}) and p_body = {p}",
            x=x,
            y=y,
            theta=theta,
            p=fmt(p),
        )
        got = as_result_array(call(f, x, y, theta, p), (2,), "body_to_world_2d(...)")
        diagnose(
            got,
            R @ p + t,
            [
                Mistake(
                    R.T @ p + t,
                    say(
                        "{where}, you rotated by -theta: that is R^T p + t, not R p + t",
                        where=where,
                    ),
                    say("R(theta) = [[cos, -sin], [sin, cos]]: the minus sign sits top right"),
                ),
                Mistake(
                    R @ p,
                    say("{where}, the translation is missing: you returned R p", where=where),
                    say("add the robot's position (x, y) after rotating"),
                ),
                Mistake(
                    R @ (p + t),
                    say("{where}, you rotated the translation too: R (p + t)", where=where),
                    say("(x, y) is already in world coordinates: add it after rotating, R p + t"),
                ),
                Mistake(
                    R.T @ (p - t),
                    say("{where}, you went the other way, world -> body: R^T (p - t)", where=where),
                    say("p_body is in the robot frame; its world coordinates are R p_body + t"),
                ),
                Mistake(
                    _rot2(math.radians(theta)) @ p + t,
                    say(
                        "{where}, you took theta for degrees (you rotated by {theta:.4g}° "
                        "instead of {theta:.4g} rad)",
                        where=where,
                        theta=theta,
                    ),
                    say("theta is in radians already, and numpy's cos and sin take radians"),
                    "degrees",
                ),
            ],
            where,
        )


# --- 01.2 -------------------------------------------------------------------------------------

#: The names of the symbolic vectors the check hands over: the task's, then others, so that an
#: answer typed in the task's symbols a1 ... b3 is not mistaken for a derivation.
CROSS_VECTORS = (("a", "b"), ("u", "w"))


def _determinant_entries(result, where: str):
    """The student's components as a 3x1 sympy Matrix, or the diagnosis of what came back."""
    import sympy as sp

    i, j, k = sp.symbols("i j k")
    one_expression = (
        isinstance(result, sp.Expr) or isinstance(result, sp.MatrixBase) and len(result) == 1
    )
    if one_expression and sp.sympify(result).has(i, j, k):
        raise NotYetRight(
            say("{where}, you returned the determinant as one expression in i, j, k", where=where),
            say(
                "the components are the coefficients of i, j and k in it "
                "(sympy's coeff), as a 3x1 Matrix"
            ),
            "determinant not collected",
        )
    got = read_by_sympy(
        sp.Matrix,
        result,
        say("{where}, expected a sympy Matrix", where=where),
        say("return sp.Matrix([x, y, z])"),
    )
    if len(got) != 3:
        raise NotYetRight(
            say(
                "{where}, cross_from_determinant should return 3 components, got shape {shape}",
                where=where,
                shape=got.shape,
            ),
            say("return sp.Matrix([x, y, z])"),
        )
    return got.reshape(3, 1)


@exercise(
    "01.2",
    kind="derive",
    function="cross_from_determinant",
    todo="write cross_from_determinant(a, b): expand the determinant with rows (i, j, k), "
    "a, b and return its coefficients of i, j, k as a 3x1 sp.Matrix",
    verified="sympy: your components equal a x b = [a2 b3 - a3 b2, a3 b1 - a1 b3, "
    "a1 b2 - a2 b1] for symbolic vectors of any name, derived without "
    "Matrix.cross or the hat matrix",
    hints=(
        "Once i, j and k are sympy symbols, the determinant is an ordinary sympy "
        "expression: build the 3x3 matrix with the rows (i, j, k), a and b.",
        "Expanded along its first row, the determinant is linear in i, j and k, and the "
        "coefficient of each is one component of a x b.",
        "Cofactor expansion: i times the minor of i, minus j times the minor of j, plus "
        "k times the minor of k; each minor is a 2x2 determinant of components of a and "
        "b.",
    ),
    forbidden=("sympy.Matrix.cross", "numpy.cross", "slamcourse.hat", "slamcourse.symbolic.hat"),
)
def check_cross_from_determinant(f):
    import sympy as sp

    from ..symbolic import vector

    for name_a, name_b in CROSS_VECTORS:
        a, b = vector(name_a), vector(name_b)
        where = say("for the vectors {a}, {b}", a=name_a, b=name_b)
        got = _determinant_entries(call(f, a, b), where)
        got = sympy_answer(got, [*a, *b], f"cross_from_determinant({name_a}, {name_b})")
        expected = sp.Matrix(
            [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        )

        def same(u, got=got):
            return (u - got).expand() == sp.zeros(3, 1)

        if same(expected):
            continue
        if same(-expected):
            raise NotYetRight(
                say(
                    "{where}, your vector is b x a = -(a x b): the rows of the "
                    "determinant are i j k, then a, then b",
                    where=where,
                ),
                say("put a in the second row"),
                "rows swapped",
            )
        if same(sp.Matrix([expected[0], -expected[1], expected[2]])):
            raise NotYetRight(
                say(
                    "{where}, the j component has the wrong sign: expanding "
                    "along the first row, the cofactor of j carries a minus "
                    "(signs + - +)",
                    where=where,
                ),
                say("the cofactor signs along the first row are + - +"),
                "cofactor sign",
            )
        wrong = [
            name for name, g, e in zip("ijk", got, expected, strict=True) if sp.expand(g - e) != 0
        ]
        raise NotYetRight(
            say(
                "{where}, your coefficient of {which} is not the component of a x b",
                where=where,
                which=say(" and ").join(wrong),
            ),
            say("expand the determinant again, one minor at a time"),
        )


# --- 01.3 -------------------------------------------------------------------------------------

#: Vectors whose hat matrix vee must invert: generic, zero, along an axis.
VEE_VECTORS = ([1.0, 2.0, 3.0], [-0.4, 1.1, -2.5], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
#: Rounding noise on the diagonal of a hat matrix: max |M + M^T| = 2e-16, vee must accept it.
NOISE = np.diag([1e-16, 0.0, -1e-16])
#: Not skew-symmetric: max |M + M^T| = 0.2; vee must refuse it, saying so.
NOT_SKEW = hat([1.0, 2.0, 3.0]) + np.array([[0.0, 0.0, 0.1], [0.0, 0.0, 0.0], [0.1, 0.0, 0.0]])
#: The tolerance the task prescribes for max |M + M^T|.
SKEW_TOL = 1e-9


def _off_skew(deviation: float) -> tuple[np.ndarray]:
    """hat([1, 2, 3]) with max |M + M^T| = ``deviation`` (entries 13 and 31 raised by d/2)."""
    M = hat([1.0, 2.0, 3.0])
    M[0, 2] += deviation / 2
    M[2, 0] += deviation / 2
    return (M,)


def _vee_mistakes(M, where: str):
    upper = np.array([M[1, 2], M[2, 0], M[0, 1]])
    return [
        Mistake(
            upper,
            say(
                "{where}, you returned -a: [M[1, 2], M[2, 0], M[0, 1]] are the "
                "mirror images of the entries that hold a, and the mirror entries "
                "hold -a",
                where=where,
            ),
            say(
                "each component sits in hat(a) twice, once with each sign: read the copies "
                "with the plus sign"
            ),
            "sign flipped",
        ),
        Mistake(
            np.array([M[1, 0], M[0, 2], M[2, 1]]),
            say("{where}, your components are in reverse order: [a3, a2, a1]", where=where),
            say("a1 is the turn about x, which mixes y and z: it sits in rows and columns 2 and 3"),
            "components reversed",
        ),
    ]


@exercise(
    "01.3",
    kind="implement",
    function="vee",
    todo="write vee(M), returning the vector a with hat(a) = M, refusing a matrix that is "
    "not skew-symmetric",
    verified="vee(hat(a)) == a for 4 vectors incl. 0 and an axis; a matrix with "
    "max |M + M^T| up to 5e-10 is accepted, one with 2e-9 or more refused with a "
    "ValueError that states how far it is off",
    hints=(
        "Write out hat(a) for a = (a1, a2, a3) and find where each component sits.",
        "Each component appears twice, once with each sign, mirrored across the "
        "diagonal. A skew-symmetric matrix has M + M^T = 0, so the largest entry of |M +"
        " M^T| says how far M is from one.",
        "With 1-based indices a = (M32, M13, M21); refuse M with a ValueError stating "
        "max |M + M^T| when it exceeds 1e-9.",
    ),
    forbidden=("slamcourse.vee", "slamcourse.symbolic.vee"),
)
def check_vee(f):
    for a in VEE_VECTORS:
        a = np.array(a)
        M = hat(a)
        where = say("for M = hat({a})", a=fmt(a))
        got = as_result_array(call(f, M), (3,), "vee(M)")
        diagnose(got, a, _vee_mistakes(M, where), where)
    noisy = hat(np.array(VEE_VECTORS[0])) + NOISE
    try:
        call(f, noisy)
    except NotYetRight as refused:
        refusal = Text(refused.diagnosis, english_of(refused.diagnosis).removeprefix("your code "))
        raise NotYetRight(
            say(
                "for M = hat([1, 2, 3]) with rounding noise (max |M + M^T| = "
                "2e-16) {refusal}: it is skew-symmetric up to rounding",
                refusal=refusal,
            ),
            say("compare max |M + M^T| with a tolerance, not == 0"),
            "no tolerance",
        ) from None
    expect_refusal(
        f,
        NOT_SKEW,
        where=say("for M = {M}, not skew-symmetric (max |M + M^T| = 0.2)", M=fmt(NOT_SKEW)),
        mentions=[number_near(0.2)],
    )
    prescribed_tolerance(
        f, _off_skew, SKEW_TOL, say("M = hat([1, 2, 3]) made non-skew-symmetric (max |M + M^T|)")
    )


# --- 01.4 -------------------------------------------------------------------------------------

#: (a, b, the case as a diagnosis names it): a generic pair, perpendicular, antiparallel, and
#: (nearly) parallel vectors; the parallel pair's a . b / (|a| |b|) rounds to 1 + 2e-16.
ANGLE_CASES = [
    (
        [1.0, 0.0, 0.0],
        [1.0, 2.0, 0.0],
        lambda: say("for {pair}", pair="a = [1, 0, 0], b = [1, 2, 0]"),
    ),
    (
        [2.0, -1.0, 0.5],
        [0.5, 1.0, 0.0],
        lambda: say("for perpendicular {pair}", pair="a = [2, -1, 0.5], b = [0.5, 1, 0]"),
    ),
    (
        [3.0, 4.0, 0.0],
        [-1.5, -2.0, 0.0],
        lambda: say("for antiparallel {pair}", pair="a = [3, 4, 0], b = [-1.5, -2, 0]"),
    ),
    (
        [0.1, 0.1, 0.2],
        [1.0, 1.0, 2.0],
        lambda: say("for parallel {pair}", pair="a = [0.1, 0.1, 0.2], b = [1, 1, 2]"),
    ),
    (
        [1.0, 0.0, 0.0],
        [1.0, 1e-9, 0.0],
        lambda: say("for nearly parallel {pair}", pair="a = [1, 0, 0], b = [1, 1e-9, 0]"),
    ),
    (
        [3.0, 4.0, 0.0],
        [3.0 - 4e-7, 4.0 + 3e-7, 0.0],
        lambda: say(
            "for nearly parallel {pair}", pair="a = [3, 4, 0], b = [3 - 4e-7, 4 + 3e-7, 0]"
        ),
    ),
    (
        [1.0, 0.0, 0.0],
        [-1.0, 1e-9, 0.0],
        lambda: say("for nearly antiparallel {pair}", pair="a = [1, 0, 0], b = [-1, 1e-9, 0]"),
    ),
]
#: Angles from parallel (and from antiparallel) of the pairs that probe a threshold a student may
#: choose between two formulas: two per decade from 0.3 down to 1e-10 rad. arccos errs by about
#: 3e-16 / theta rad, so arccos used down to 3e-5 rad from 0 or pi (where it errs by 1e-11) meets
#: cases it fails at 1e-12 by a factor 3 to 1e5; nearer to 1e-4 a lucky rounding may pass, but
#: errs by less than 1e-11 anywhere, which is what the correct line claims.
DECADE_OFFSETS = tuple(m * 10.0**-k for k in range(1, 11) for m in (3.0, 1.0))


def _pair_at(offset: float, antiparallel: bool):
    """(a, b, text): a generic a and a b of another length at ``offset`` rad from a (or -a)."""
    a = np.array([0.3, -1.2, 2.0])
    across = np.cross(a, [1.0, 0.0, 0.0])
    along, across = a / np.linalg.norm(a), across / np.linalg.norm(across)
    b = 2.5 * (
        (-1.0 if antiparallel else 1.0) * math.cos(offset) * along + math.sin(offset) * across
    )
    angle = f"pi - {offset:.0e}" if antiparallel else f"{offset:.0e}"
    return (
        a,
        b,
        lambda: say(
            "for a = [0.3, -1.2, 2] and a b of length 2.5 at {angle} rad from it", angle=angle
        ),
    )


ANGLE_CASES += [
    _pair_at(offset, antiparallel) for antiparallel in (False, True) for offset in DECADE_OFFSETS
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
        raise NotYetRight(
            say(
                "{where}, you got NaN: arccos was given a number outside [-1, 1] "
                "(a . b not divided by |a| |b|, or the quotient rounded just above "
                "1)",
                where=where,
            ),
            say("a function of a sine-like and a cosine-like number never leaves its domain"),
        )
    return float(as_result_array(value, (), "angle_between(a, b)"))


@exercise(
    "01.4",
    kind="implement",
    function="angle_between",
    todo="write angle_between(a, b), returning the angle in radians, in [0, pi]",
    verified="the angle within 1e-12 rad up to 1e-3 rad from 0 and pi (1e-9 relative "
    "elsewhere) for 47 pairs of any length, incl. parallel and antiparallel "
    "vectors and, two per decade, 0.3 to 1e-10 rad from them: accurate to 1e-11 "
    "rad at every angle",
    hints=(
        "arccos has an infinite slope at 1 and -1: near 0 and pi a tiny rounding error "
        "of the cosine becomes a large error of the angle. What else do you know of the "
        "angle?",
        "|a x b| = |a| |b| sin theta and a . b = |a| |b| cos theta: a sine-like and a "
        "cosine-like number of the same angle, with the same factor |a| |b|.",
        "theta = atan2(|a x b|, a . b): the common factor cancels, and atan2 is well "
        "conditioned at every angle.",
    ),
)
def check_angle_between(f):
    for a, b, what in ANGLE_CASES:
        a, b = np.array(a), np.array(b)
        expected = reference_angle(a, b)
        near_0_or_pi = min(expected, math.pi - expected)
        tol = 1e-9 * max(near_0_or_pi, 1e-3)  # 1e-12 rad near 0 and pi, else 1e-9 relative
        where = what()
        got = _angle_result(call(f, a, b), where)
        if abs(got - expected) <= tol:
            continue
        if near_0_or_pi < 1e-2 and abs(got - expected) <= max(near_0_or_pi, 3e-8):
            raise NotYetRight(
                say(
                    "{where}, your angle is off by {error} rad, more than the "
                    "{tol} allowed: arccos loses the digits there, since cos theta "
                    "= 1 - theta^2/2 keeps only the digits of theta^2 above 1e-16 "
                    "(and rounds to 1 below 1e-8)",
                    where=where,
                    error=fmt_size(abs(got - expected)),
                    tol=fmt_size(tol),
                ),
                say("use the sine-like |a x b| as well as the cosine-like a . b"),
                "arccos near 0 or pi",
            )
        mistakes = [
            Mistake(
                math.degrees(expected),
                say(
                    "{where}, you got {got:.6g}: that is the angle in degrees", where=where, got=got
                ),
                say("return radians (np.degrees only for printing)"),
            ),
            Mistake(
                math.pi / 2 - expected,
                say(
                    "{where}, you got pi/2 - theta: the arguments of atan2 are swapped", where=where
                ),
                say("atan2(y, x) takes the sine-like argument first"),
            ),
        ]
        dot = float(np.dot(a, b))
        if -1.0 <= dot <= 1.0:
            mistakes.append(
                Mistake(
                    math.acos(dot),
                    say(
                        "{where}, you got arccos(a . b), but a and b are not unit vectors",
                        where=where,
                    ),
                    say("divide a . b by |a| |b|"),
                )
            )
        diagnose(got, expected, mistakes, where, tol=tol)
