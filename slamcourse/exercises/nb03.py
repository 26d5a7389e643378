r"""Checks of notebook 03, rotation vectors and Rodrigues' formula.

- 03.1 (implement) ``rodrigues(axis, angle)``: Rodrigues' formula; catches R^T, the lost minus
  of erratum E1 (both readings of ``(1 cos θ)``), degrees and an axis left unnormalised; the
  library's and scipy's rotations raise while it runs.
- 03.2 (derive) ``angle_parts(R)``: cos θ and sin θ n from the entries of a symbolic R, checked
  on a generic matrix and on Rodrigues' matrix; catches the lost -1 and 1/2 and R^T - R.
- 03.3 (implement) ``axis_angle_from_eigenvector(R)``: the axis as the eigenvector of the
  eigenvalue 1; catches complex vectors, the wrong eigenvector and the unfixed sign.
- 03.4 (predict) what the textbook inverse gives at θ = 1e-8.
- 03.5 (implement) ``matrix_to_rotvec(R)``, checked at θ = 0, 1e-9, 1, pi - 1e-7, pi,
  pi - 1e-10 and pi - 1e-12 against matrices built in 40-digit arithmetic (mpmath); catches the
  textbook formula's NaN, its zero angle, its lost digits near pi, the axis from the skew part
  near pi, the reversed axis, degrees and the axis sign near pi.
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp

import slamcourse as sc

from ._diagnosis import Mistake, as_result_array, close, diagnose
from ._framework import (
    NotYetRight,
    WrongForm,
    call,
    exercise,
    fmt,
    fmt_size,
    one_line,
    parts_of,
    require_attempt,
)
from ._language import say
from ._symbolic import derived_from, sympy_answer


def _rodrigues_variant(axis, angle, *, one_minus_cos=None, normalise=True):
    """Rodrigues' formula, or one of its typical misreadings, for the mistake catalogue."""
    axis = np.asarray(axis, dtype=float)
    n = axis / np.linalg.norm(axis) if normalise else axis
    c, s = np.cos(angle), np.sin(angle)
    b = 1.0 - c if one_minus_cos is None else one_minus_cos
    return c * np.eye(3) + b * np.outer(n, n) + s * sc.hat(n)


# --- 03.1 -------------------------------------------------------------------------------------

#: Absolute accuracy demanded of rodrigues on every case, and what the correct line claims.
RODRIGUES_TOL, RODRIGUES_CLAIM = 1e-13, 1e-12
#: Small angles, four per decade from 0.1 down to 1e-9 (and their negatives): a Taylor branch
#: for small θ (I + θ n^, or one more term) with a threshold anywhere there errs by at least
#: 1e-13 at a case when it errs by more than 1e-12 anywhere, since the error of a Taylor
#: polynomial grows like θ^p (p <= 4) and neighbouring cases are a factor 10^(1/4) apart.
SMALL_ANGLES = tuple(10.0 ** (-k / 4) for k in range(4, 37))
#: (axis, angle) cases of 03.1: non-unit axes, θ = 0 and θ = pi among them, then small angles.
RODRIGUES_CASES = (
    ([0.0, 0.0, 2.0], np.pi / 2),
    ([1.0, -2.0, 2.0], 1.0),
    ([0.36, -0.48, 0.8], 2.5),
    ([1.0, 0.0, 0.0], 0.0),
    ([0.0, 3.0, 4.0], np.pi),
    ([2.0, -1.0, 0.5], -0.7),
    *(([0.6, -1.2, 2.1], sign * angle) for angle in SMALL_ANGLES for sign in (1.0, -1.0)),
)


def _rodrigues_mistakes(axis, angle):
    c = np.cos(angle)
    return [
        Mistake(
            _rodrigues_variant(axis, angle).T,
            say(
                "you returned R^T, the rotation by -θ (for axis {axis}, θ = {angle:g})",
                axis=fmt(axis),
                angle=angle,
            ),
            say("the sin θ n^ term has the wrong sign: check your hat matrix, n^ b = n × b"),
            "transposed",
        ),
        Mistake(
            _rodrigues_variant(axis, angle, one_minus_cos=1.0 + c),
            say(
                "you wrote (1 + cos θ) n n^T: the factor is (1 - cos θ) (erratum E1: the "
                "slide lost the minus sign)"
            ),
            say("at θ = 0 the matrix must be I, so the n n^T term must vanish there"),
            "1 + cos",
        ),
        Mistake(
            _rodrigues_variant(axis, angle, one_minus_cos=c),
            say(
                "you wrote cos θ n n^T, reading the slide's (1 cos θ) as a product: it is "
                "(1 - cos θ) (erratum E1)"
            ),
            say("at θ = 0 the matrix must be I, so the n n^T term must vanish there"),
            "cos times n n^T",
        ),
        Mistake(
            _rodrigues_variant(axis, np.deg2rad(angle)),
            say(
                "your function treats the angle as degrees (θ = {angle:g} was converted "
                "with deg2rad)",
                angle=angle,
            ),
            say("angles are radians in slamcourse; do not convert them"),
            "degrees",
        ),
        Mistake(
            _rodrigues_variant(axis, angle, normalise=False),
            say("the axis {axis} is not a unit vector and you used it as it is", axis=fmt(axis)),
            say("the formula holds for a unit axis: normalise it first, dividing by its length"),
            "axis not normalised",
        ),
    ]


@exercise(
    "03.1",
    kind="implement",
    function="rodrigues",
    todo="write the body of rodrigues(axis, angle) and run the check again",
    verified="rodrigues is Rodrigues' formula to 1e-12 at every angle: checked to 1e-13 for "
    "non-unit axes, θ = 0, θ = pi, a negative angle and, four per decade, angles "
    "of either sign from 0.1 down to 1e-9",
    hints=(
        "Split the point into its part along the axis and its part across it: what does "
        "the rotation do to each?",
        "The part along a unit axis n stays; the part across turns by the angle in the "
        "plane perpendicular to n, and n x p is that part turned by 90 degrees. The "
        "formula holds for a unit axis only.",
        "R = cos(theta) I + (1 - cos(theta)) n n^T + sin(theta) n^, with n = axis / |axis|.",
    ),
    forbidden=(
        "slamcourse.axis_angle_to_matrix",
        "slamcourse.rotvec_to_matrix",
        "slamcourse.rotvec_to_quat",
        "slamcourse.quat_to_matrix",
        "scipy.spatial.transform.Rotation",
        "scipy.linalg.expm",
    ),
)
def _check_rodrigues(rodrigues):
    for axis, angle in RODRIGUES_CASES:
        with np.errstate(all="ignore"):
            result = call(rodrigues, np.array(axis), angle)
        got = as_result_array(result, (3, 3), f"rodrigues({fmt(axis)}, {angle:g})")
        expected = sc.axis_angle_to_matrix(axis, angle)
        diagnose(
            got,
            expected,
            _rodrigues_mistakes(axis, angle),
            say("for axis {axis}, θ = {angle:g}", axis=fmt(axis), angle=angle),
            tol=RODRIGUES_TOL,
        )


# --- 03.2 -------------------------------------------------------------------------------------

_THETA = sp.Symbol("theta", real=True)
_AXIS = sp.Matrix(sp.symbols("n1 n2 n3", real=True))


def _on_unit_axis(expr) -> sp.Matrix:
    """Each entry reduced modulo n1^2 + n2^2 + n3^2 = 1: zero iff it vanishes for a unit axis."""
    unit = [sum(x**2 for x in _AXIS) - 1]
    return sp.Matrix(expr).applyfunc(lambda e: sp.reduced(sp.expand(e), unit, *_AXIS)[1])


def _trace_tip() -> str:
    """The tip of every wrong cos_theta: the trace of each term of Rodrigues' formula."""
    return say(
        "take the trace of each term of Rodrigues' formula: tr I = 3, tr(n n^T) = n^T n, tr n^ = 0"
    )


def _angle_parts(f, R, symbols, where):
    """The student's ``(cos_theta, sin_theta_n)`` for ``R`` as a 1x1 and a 3x1 sympy Matrix."""
    result = call(f, R)
    cos_theta, sin_theta_n = parts_of(
        result,
        2,
        say("{where}, expected a pair (cos_theta, sin_theta_n)", where=where),
        say("return cos_theta, sin_theta_n"),
    )
    cos_part = sympy_answer(cos_theta, symbols, say("cos_theta {where}", where=where))
    sin_part = sympy_answer(sin_theta_n, symbols, say("sin_theta_n {where}", where=where))
    if cos_part.shape != (1, 1) or len(sin_part) != 3:
        raise NotYetRight(
            say(
                "{where}, cos_theta should be one expression and sin_theta_n a "
                "3-vector, got shapes {shape} and {shape2}",
                where=where,
                shape=cos_part.shape,
                shape2=sin_part.shape,
            ),
            say("cos_theta from the trace, sin_theta_n from the skew part"),
        )
    return cos_part, sin_part.reshape(3, 1)


@exercise(
    "03.2",
    kind="derive",
    function="angle_parts",
    todo="write angle_parts(R): for a symbolic 3x3 matrix R return (cos_theta, "
    "sin_theta_n), expressions in the entries of R",
    verified="sympy: for a generic matrix your expressions are (tr R - 1)/2 and "
    "(R - R^T)^vee / 2, and for Rodrigues' matrix they are cos θ and sin θ n for "
    "every unit axis",
    hints=(
        "Look for combinations of entries that are linear in R and kill one of the three"
        " terms of Rodrigues' formula.",
        "The trace is linear and the hat matrix has a zero diagonal; in R - R^T the two "
        "symmetric terms cancel and the skew term doubles.",
        "tr R = 1 + 2 cos(theta) and (R - R^T)^vee = 2 sin(theta) n, so cos(theta) = (tr"
        " R - 1)/2 and sin(theta) n = (R - R^T)^vee / 2.",
    ),
)
def _check_angle_parts(f):
    from ..symbolic import matrix, rodrigues, vee

    symbols = [*_AXIS, _THETA]
    where = say("for Rodrigues' matrix of n = [n1, n2, n3], θ")
    got_cos, got_sin = _angle_parts(f, rodrigues(_AXIS, _THETA), symbols, where)
    derived_from(got_cos, _AXIS, "cos_theta", say("compute it from the entries of R"))
    c, s_n = sp.cos(_THETA), sp.sin(_THETA) * _AXIS
    for value, diagnosis, name in [
        (c + 1, say("your cos_theta is (tr R + 1)/2 = cos θ + 1"), "plus 1"),
        (
            c + sp.Rational(1, 2),
            say("your cos_theta is tr R / 2 = cos θ + 1/2: the -1 is missing"),
            "no minus 1",
        ),
        (2 * c, say("your cos_theta is tr R - 1 = 2 cos θ: divide by 2"), "no half"),
    ]:
        if _on_unit_axis(got_cos - sp.Matrix([value])) == sp.zeros(1, 1):
            raise NotYetRight(
                say("{where}, {diagnosis}", where=where, diagnosis=diagnosis), _trace_tip(), name
            )
    if _on_unit_axis(got_cos - sp.Matrix([c])) != sp.zeros(1, 1):
        raise NotYetRight(
            say(
                "{where}, your cos_theta {expression} is not cos θ for a unit axis",
                where=where,
                expression=one_line(got_cos[0]),
            ),
            _trace_tip(),
        )
    for value, diagnosis, hint, name in [
        (
            -s_n,
            say("your sin_theta_n is -sin θ n: you took R^T - R"),
            say(
                "the skew term of Rodrigues' matrix is +sin θ n^: which of the two differences "
                "keeps its sign?"
            ),
            "skew sign",
        ),
        (
            2 * s_n,
            say("your sin_theta_n is 2 sin θ n: divide the skew part by 2"),
            say("R - R^T counts the skew term twice"),
            "no half",
        ),
    ]:
        if _on_unit_axis(got_sin - value) == sp.zeros(3, 1):
            raise NotYetRight(
                say("{where}, {diagnosis}", where=where, diagnosis=diagnosis), hint, name
            )
    if _on_unit_axis(got_sin - s_n) != sp.zeros(3, 1):
        raise NotYetRight(
            say("{where}, your sin_theta_n is not sin θ n", where=where),
            say("the skew part R - R^T is 2 sin θ n^; its vee is the vector"),
        )
    M = matrix("r")
    got_cos, got_sin = _angle_parts(f, M, list(M), "for a generic matrix r11 ... r33")
    if sp.expand(got_cos[0] - (M.trace() - 1) / 2) != 0 or sp.expand(
        got_sin - vee(M - M.T) / 2
    ) != sp.zeros(3, 1):
        raise NotYetRight(
            say(
                "your expressions are right for Rodrigues' matrix but not (tr R - "
                "1)/2 and (R - R^T)^vee / 2 for a generic matrix: they must use "
                "the entries of R only"
            ),
            say("build them from R's trace and R - R^T"),
        )


# --- 03.3 -------------------------------------------------------------------------------------

#: (unit axis, angle) cases of 03.3: θ = 0 (every axis is fixed), a negative-z axis, θ = pi.
EIGEN_CASES = (
    (np.array([1.0, 2.0, -2.0]) / 3.0, 2.0),
    (np.array([0.0, 0.0, -1.0]), 0.5),
    (np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0), np.pi),
    (np.array([1.0, 0.0, 0.0]), 0.0),
    (np.array([0.36, 0.48, -0.8]), 1e-3),
)


def _split_axis_angle(result, where):
    """The student's ``(axis, angle)``, with complex axes and wrong shapes diagnosed."""
    axis, angle = parts_of(
        result,
        2,
        say("{where}: expected a pair (axis, angle)", where=where),
        say("return axis, angle"),
    )
    if np.iscomplexobj(np.asarray(axis)) or np.iscomplexobj(np.asarray(angle)):
        raise NotYetRight(
            say(
                "{where}: your axis or angle is complex ({real} + imaginary parts)",
                where=where,
                real=fmt(np.asarray(axis).real),
            ),
            say(
                "np.linalg.eig returns complex arrays: keep the real part of the "
                "eigenvector of the eigenvalue 1 (its imaginary part is 0)"
            ),
            "complex axis",
        )
    axis = as_result_array(axis, (3,), say("the axis {where}", where=where))
    angle = float(as_result_array(angle, (), say("the angle {where}", where=where)))
    return axis, angle


@exercise(
    "03.3",
    kind="implement",
    function="axis_angle_from_eigenvector",
    todo="write the body of axis_angle_from_eigenvector(R) and run the check again",
    verified="the axis is a unit eigenvector of eigenvalue 1 and (axis, angle) rebuilds R, "
    "also at θ = 0 and θ = pi",
    hints=(
        "The axis does not move: R n = n. Which eigenvalue does that make n an eigenvector of?",
        "eig returns complex eigenvalues and eigenvectors: pick the eigenvalue closest "
        "to 1, keep the real part of its eigenvector and normalise it. Its sign is "
        "arbitrary: (R - R^T)^vee = 2 sin(theta) n points along n for theta in (0, pi).",
        "n = the unit eigenvector of the eigenvalue 1, turned so that n . (R - R^T)^vee "
        ">= 0; theta = arccos((tr R - 1)/2), with the argument clipped to [-1, 1].",
    ),
    forbidden=(
        "slamcourse.matrix_to_axis_angle",
        "slamcourse.matrix_to_rotvec",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_eigenvector(fn):
    for axis, angle in EIGEN_CASES:
        R = sc.axis_angle_to_matrix(axis, angle)
        where = say("for θ = {angle:g} about {axis}", angle=angle, axis=fmt(axis))
        got_axis, got_angle = _split_axis_angle(call(fn, R), where)
        if abs(np.linalg.norm(got_axis) - 1.0) > 1e-9:
            raise NotYetRight(
                say(
                    "{where} your axis {got_axis} has length {got_axis2:.6g}, not 1",
                    where=where,
                    got_axis=fmt(got_axis),
                    got_axis2=np.linalg.norm(got_axis),
                ),
                say("divide the axis by its length"),
                "axis not unit",
            )
        if not close(R @ got_axis, got_axis, 1e-9):
            raise NotYetRight(
                say(
                    "{where} R n = {image} is not n = {got_axis}: that is not the "
                    "eigenvector of the eigenvalue 1",
                    where=where,
                    image=fmt(R @ got_axis),
                    got_axis=fmt(got_axis),
                ),
                say("pick the eigenvector whose eigenvalue is closest to 1"),
                "wrong eigenvector",
            )
        if close(got_angle, np.rad2deg(angle), 1e-6) and angle > 0:
            raise NotYetRight(
                say(
                    "{where} your angle {got_angle:.6g} is in degrees",
                    where=where,
                    got_angle=got_angle,
                ),
                say("return radians"),
                "degrees",
            )
        rebuilt = sc.axis_angle_to_matrix(got_axis, got_angle)
        if close(rebuilt, R, 1e-9):
            continue
        if close(rebuilt, R.T, 1e-9):
            raise NotYetRight(
                say(
                    "{where} your (axis, angle) gives R^T: the eigenvector's sign "
                    "is arbitrary, and with the wrong sign the rotation runs "
                    "backwards",
                    where=where,
                ),
                say(
                    "(R - R^T)^vee = 2 sin θ n tells which of n and -n belongs to "
                    "an angle in [0, pi]"
                ),
                "sign not fixed",
            )
        diagnose(
            rebuilt, R, [], say("{where} the rotation rebuilt from your (axis, angle)", where=where)
        )


# --- 03.4 -------------------------------------------------------------------------------------

_PREDICT_ANSWERS = ("c", "b")


def _predict_diagnoses():
    """What a wrong letter is told: why that choice cannot be, never which one is right (the
    second question is asked only once the first is answered right)."""
    return (
        {
            "a": say(
                "(1) 'about 8 correct digits' assumes that float64 stores cos(1e-8) with "
                "its distance from 1; compare 1 - cos(1e-8) = θ²/2 with the spacing of the "
                "float64 numbers just below 1 (1.1e-16)"
            ),
            "b": say(
                "(1) arccos sees θ only through (tr R - 1)/2, a number within θ²/2 = 5e-17 "
                "of 1: how many of its digits can float64 keep?"
            ),
            "d": say(
                "(1) arccos gives NaN only for arguments beyond ±1: can (tr R - 1)/2 of "
                "this rotation be one?"
            ),
        },
        {
            "a": say(
                "(2) [1, 0, 0] would need sin θ ≈ 1e-8 in the denominator, but with the "
                "angle of (1) the denominator is 2 sin 0 = 0"
            ),
            "c": say(
                "(2) [0, 0, 0] would need w = (R - R^T)^vee = 0, but its x entry is 2e-8: "
                "what does float64 division make of a nonzero number over 0?"
            ),
            "d": say(
                "(2) ZeroDivisionError comes from Python's own float division; numpy's "
                "array arithmetic follows IEEE 754: what does it define x / 0 to be?"
            ),
        },
    )


@exercise(
    "03.4",
    kind="predict",
    todo="set prediction = (letter for question 1, letter for question 2)",
    verified="(1) the textbook angle is exactly 0.0 and (2) the axis [inf, nan, nan]: "
    "float64 cannot see θ = 1e-8 through cos θ",
    hints=(
        "Write cos(1e-8) as a Taylor series: how far from 1 is it?",
        "Compare that distance with the spacing of the float64 numbers just below 1 "
        "(about 1.1e-16): what is stored for cos(1e-8), and so for the trace?",
        "numpy divides floats by zero without raising: it warns and returns inf for x/0 "
        "and nan for 0/0.",
    ),
    reveal="What happens: cos(1e-8) = 1 - 5e-17 rounds to 1.0, so tr R = 3.0 exactly and "
    "arccos((tr R - 1)/2) = arccos(1.0) = 0.0. Then w = (R - R^T)^vee = [2e-8, 0, 0] "
    "is divided by 2 sin 0 = 0: 2e-8/0 = inf, 0/0 = nan, with a RuntimeWarning and "
    "no exception. slamcourse's atan2 form returns [1e-8, 0, 0] to full precision.",
)
def _check_prediction(answer):
    require_attempt(answer, parts=True)
    letters = parts_of(
        answer,
        2,
        say("expected two letters, e.g. ('a', 'd')"),
        say("prediction = ('x', 'y') with x, y among a, b, c, d"),
        each=str,
    )
    for given, right, diagnoses in zip(
        letters, _PREDICT_ANSWERS, _predict_diagnoses(), strict=True
    ):
        letter = given.strip().lower()
        if letter == right:
            continue
        if letter in diagnoses:
            raise NotYetRight(diagnoses[letter])
        raise WrongForm(
            say("{given!r} is not one of the choices a, b, c, d", given=given),
            say("answer with one letter per question"),
        )


# --- 03.5 -------------------------------------------------------------------------------------

#: Unit axes of the sweep: generic directions, so that rounding errors are generic too.
SWEEP_AXES = (np.array([0.48, -0.6, 0.64]), np.array([-0.36, 0.48, 0.8]))
#: Distances from a branch point (θ = 0 and θ = pi), four per decade from 0.1 down to 1e-10
#: (to 1e-12 from pi): wherever a student switches between two formulas (the θ / sin θ limit,
#: the axis from the skew part or from the symmetric part), the cases on the wrong side of the
#: switch are at most a factor 10^(1/4) apart, and the errors of these formulas grow at most like
#: the square of the distance: a switch that errs by more than 1e-12 somewhere errs by more than
#: 1e-13 at a case (twice, one per axis).
SWEEP_FROM_0 = tuple(10.0 ** (-k / 4) for k in range(4, 41))
SWEEP_FROM_PI = tuple(10.0 ** (-k / 4) for k in range(4, 49))
#: (unit axis, angle) cases of 03.5, in the order they are tried (θ = 2 catches a unit axis
#: returned for θ n, which θ = 1 cannot tell apart), then the sweeps near 0 and near pi.
INVERSE_CASES = (
    (np.array([1.0, 2.0, 2.0]) / 3.0, 1.0),
    (np.array([0.0, -0.8, 0.6]), 2.0),
    (np.array([1.0, 0.0, 0.0]), 0.0),
    (np.array([0.6, 0.0, 0.8]), 1e-9),
    (np.array([-0.48, 0.6, 0.64]), np.pi - 1e-7),
    (np.array([0.0, 0.6, -0.8]), np.pi),
    (np.array([0.64, -0.48, 0.6]), np.pi - 1e-10),
    (np.array([0.36, 0.8, -0.48]), np.pi - 1e-12),
    *((axis, angle) for angle in SWEEP_FROM_0 for axis in SWEEP_AXES),
    *((axis, np.pi - offset) for offset in SWEEP_FROM_PI for axis in SWEEP_AXES),
)

#: Relative accuracy demanded of the rotation vector on every case, and what the correct line
#: claims on the whole domain (see the sweeps); the textbook formula misses it by 1e-2 at
#: θ = pi - 1e-7 and entirely at 0, 1e-9 and pi.
INVERSE_RTOL, INVERSE_CLAIM = 1e-13, 1e-12


def _rotvec_to_matrix_mp(v) -> np.ndarray:
    """Rodrigues' formula in 40-digit arithmetic on the exact float64 ``v``, rounded once.

    The stored matrix is the exact rotation up to the rounding of its entries, so ``v`` is its
    rotation vector to about 1e-16 relative at every angle, also near pi, where the float64
    formula's own rounding would already cost digits.
    """
    import mpmath

    with mpmath.workdps(40):
        u = [mpmath.mpf(float(x)) for x in v]
        angle = mpmath.sqrt(sum(x * x for x in u))
        n = [x / angle for x in u]
        c, s = mpmath.cos(angle), mpmath.sin(angle)
        n_hat = [[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]]
        return np.array(
            [
                [float(c * (i == j) + (1 - c) * n[i] * n[j] + s * n_hat[i][j]) for j in range(3)]
                for i in range(3)
            ]
        )


def _inverse_case_matrix(axis, angle):
    """The input matrix of a case; at θ = pi exactly the symmetric ``2 n n^T - I``."""
    if angle == np.pi:
        return 2.0 * np.outer(axis, axis) - np.eye(3)
    if angle == 0.0:
        return np.eye(3)
    return _case_matrix(tuple(float(x) for x in angle * axis)).copy()


@functools.cache
def _case_matrix(v: tuple[float, float, float]) -> np.ndarray:
    """:func:`_rotvec_to_matrix_mp` of ``v``, computed once per case."""
    return _rotvec_to_matrix_mp(v)


def _inverse_hint(angle):
    """The tip for a failure at ``angle``: what goes wrong in that regime, not the code."""
    if angle < 1e-2:
        return say(
            "near θ = 0, do not divide by sin θ: θ / sin θ tends to 1, and the skew "
            "part w = (R - R^T)^vee = 2 sin θ n keeps its digits, while cos θ loses them"
        )
    if angle > 2:
        return say(
            "near θ = pi the skew part w = 2 sin θ n is tiny and carries little of the "
            "axis; the symmetric part (R + R^T)/2 - cos θ I = (1 - cos θ) n n^T is large"
        )
    return say(
        "for a moderate angle the skew part gives the axis and a sine and a cosine of θ "
        "give the angle; try your function on a rotation you know, e.g. 1 rad about z"
    )


def _where(angle) -> str:
    """A case's angle as the diagnosis names it: θ = 1e-09, θ = pi - 1e-07, θ = pi."""
    if angle == np.pi:
        return "θ = pi"
    return f"θ = {angle:.3g}" if angle < 3 else f"θ = pi - {np.pi - angle:.3g}"


def _check_one_inverse(fn, axis, angle):
    R = _inverse_case_matrix(axis, angle)
    expected = angle * axis
    where = _where(angle)
    with np.errstate(all="ignore"):
        result = call(fn, R)
    try:
        values = np.asarray(result, dtype=float)
    except (TypeError, ValueError):
        values = None  # as_result_array says what is wrong with it
    if values is not None and values.shape == (3,) and not np.all(np.isfinite(values)):
        raise NotYetRight(
            say("at {where} your result is {values} (NaN or inf)", where=where, values=fmt(values)),
            _inverse_hint(angle),
        )
    got = as_result_array(result, (3,), say("matrix_to_rotvec(R) at {where}", where=where))
    tol = INVERSE_RTOL * angle
    candidates = [expected, -expected] if angle == np.pi else [expected]
    if any(np.linalg.norm(got - c) <= tol for c in candidates):
        return
    norm = np.linalg.norm(got)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    length_ok = abs(norm - angle) <= tol
    if 3 < angle < np.pi and length_ok and close(got / norm, w / np.linalg.norm(w), 1e-12):
        raise NotYetRight(
            say(
                "at {where} you took the axis from w = (R - R^T)^vee: there w = 2 "
                "sin θ n is tiny and its rounding errors turn the axis by "
                "{turn:.0e}",
                where=where,
                turn=np.linalg.norm(got / norm - axis),
            ),
            say("near pi, take the axis from the symmetric part instead"),
            "skew axis near pi",
        )
    if angle > 0 and np.linalg.norm(got + expected) <= tol:
        raise NotYetRight(
            say("at {where} your vector points the wrong way: you returned -v", where=where),
            say(
                "w = (R - R^T)^vee = 2 sin θ n; R^T - R gives -n. Near pi, fix "
                "the sign of the symmetric part's axis with w"
            ),
        )
    if angle > 0 and close(got, np.rad2deg(angle) * axis, 1e-6 * np.rad2deg(angle)):
        raise NotYetRight(
            say("at {where} your angle is in degrees", where=where), say("return radians: v = θ n")
        )
    if 0 < angle < 3 and close(got, axis, 1e-8):
        raise NotYetRight(
            say("at {where} you returned the unit axis n, not v = θ n", where=where),
            say("multiply the axis by the angle"),
        )
    if 0 < angle < 1e-6 and norm <= 1e-3 * angle:
        raise NotYetRight(
            say(
                "at {where} you returned {got}: the angle came out as 0 "
                "(arccos((tr R - 1)/2) = arccos(1) = 0 once cos θ rounds to 1)",
                where=where,
                got=fmt(got),
            ),
            _inverse_hint(angle),
        )
    if angle == np.pi and norm <= 1e-3:
        raise NotYetRight(
            say(
                "at {where} you returned {got}: at θ = pi, R - R^T = 0, so the "
                "skew part holds no axis at all",
                where=where,
                got=fmt(got),
            ),
            _inverse_hint(angle),
        )
    direction_ok = norm > 0 and np.linalg.norm(got / norm - axis) <= 1e-6
    if angle > 3 and direction_ok and not length_ok:
        raise NotYetRight(
            say(
                "at {where} the direction is right but the length is off by "
                "{error}: arccos near -1 and the division by sin θ ≈ pi - θ "
                "magnify rounding errors (E6, §5)",
                where=where,
                error=fmt_size(abs(norm - angle)),
            ),
            say("near pi the angle needs its sine and its cosine, and the axis the symmetric part"),
            "length near pi",
        )
    if angle == np.pi:
        expected = expected if np.dot(got, expected) >= 0 else -expected
    error = np.linalg.norm(got - expected)
    size = (
        say(
            "by {error} relative, more than the {tol} allowed",
            error=fmt_size(error / angle),
            tol=fmt_size(INVERSE_RTOL),
        )
        if error < 1e-3 * angle
        else say("by more than 0.1 % of its length")
    )
    raise NotYetRight(
        say("at {where} your rotation vector is off {size}", where=where, size=size),
        _inverse_hint(angle),
    )


@exercise(
    "03.5",
    kind="implement",
    function="matrix_to_rotvec",
    todo="write the body of matrix_to_rotvec(R) and run the check again",
    verified="matrix_to_rotvec is accurate to 1e-12 (relative) at every angle: checked to "
    "1e-13 at θ = 0, 1, 2 and pi and, four per decade and for two axes, from 0.1 "
    "down to 1e-10 and from pi - 0.1 to pi - 1e-12, against 40-digit references",
    hints=(
        "The textbook inverse fails at both ends of [0, pi]. Which quantities of R still"
        " carry the angle and the axis there?",
        "w = (R - R^T)^vee = 2 sin(theta) n and tr R - 1 = 2 cos(theta) are a sine and a"
        " cosine of one angle: atan2 of the two is accurate everywhere. Near pi, w is "
        "tiny and its rounding turns the axis; the symmetric part (R + R^T)/2 - "
        "cos(theta) I = (1 - cos(theta)) n n^T is large there.",
        "theta = atan2(|w|/2, (tr R - 1)/2); away from pi, v = theta / (2 sin theta) w, "
        "with theta / sin theta -> 1 at 0; near pi (cos theta < -1/2), n from the column"
        " of the symmetric part with the largest diagonal entry, normalised, with the "
        "sign of w.",
    ),
    forbidden=(
        "slamcourse.matrix_to_rotvec",
        "slamcourse.matrix_to_axis_angle",
        "slamcourse.matrix_to_quat",
        "scipy.spatial.transform.Rotation",
        "scipy.linalg.logm",
    ),
)
def _check_inverse(fn):
    for axis, angle in INVERSE_CASES:
        _check_one_inverse(fn, axis, angle)
