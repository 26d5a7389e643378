"""Tests of slamcourse.symbolic: symbolic identities, and agreement with the numeric core.

The identities are checked exactly: the difference of both sides is expanded to a polynomial
(sines and cosines replaced by symbols) and reduced modulo the constraints that hold (unit axis,
``cos^2 + sin^2 = 1``), which must leave zero. No general ``simplify`` is used, so this file
stays fast. The numeric comparisons evaluate each sympy formula with mpmath at 30 digits from
the exact float64 inputs and compare the float64 function of slamcourse with it.
"""

from __future__ import annotations

import subprocess
import sys

import mpmath
import numpy as np
import pytest
import sympy as sp

import slamcourse as sc
from slamcourse import symbolic as sym

#: The core's accuracy bound per matrix element (issue 2: rotvec/quat -> matrix within 2e-15).
MATRIX_ATOL = 2e-15

c, s = sp.symbols("c s", real=True)
theta = sp.Symbol("theta", real=True)


def is_zero(expr, constraints=(), gens=None) -> bool:
    """True if the polynomial ``expr`` reduces to 0 modulo ``constraints`` (a Groebner basis)."""
    expr = sp.expand(expr)
    if not constraints:
        return expr == 0
    _, remainder = sp.reduced(expr, list(constraints), *gens, order="lex")
    return sp.expand(remainder) == 0


def all_zero(M, constraints=(), gens=None) -> bool:
    """True if every entry of the matrix ``M`` reduces to 0."""
    return all(is_zero(e, constraints, gens) for e in M)


def unit_axis_constraints(n):
    """The unit-axis and unit-circle constraints, and the generators to reduce over."""
    return [n.dot(n) - 1, c**2 + s**2 - 1], list(n) + [c, s]


# ---------------------------------------------------------------------------------------------
# Symbols and argument handling


def test_symbol_helpers_make_real_columns():
    a, q, R = sym.vector("a"), sym.quaternion("q"), sym.matrix("r")
    assert a.shape == (3, 1) and [str(x) for x in a] == ["a1", "a2", "a3"]
    assert q.shape == (4, 1) and [str(x) for x in q] == ["q0", "q1", "q2", "q3"]
    assert R.shape == (3, 3) and str(R[0, 2]) == "r13" and str(R[2, 0]) == "r31"
    assert all(x.is_real for x in list(a) + list(q) + list(R))


@pytest.mark.parametrize(
    ("call", "argument"),
    [
        (lambda: sym.hat([1, 2]), "a"),
        (lambda: sym.hat([[1, 2], [3, 4]]), "a"),
        (lambda: sym.vee(sp.eye(4)), "M"),
        (lambda: sym.quat_multiply([1, 0, 0], [1, 0, 0, 0]), "qa"),
        (lambda: sym.quat_multiply([1, 0, 0, 0], [1, 0, 0, 0, 0]), "qb"),
        (lambda: sym.quat_to_matrix([1, 2, 3]), "q"),
        (lambda: sym.rodrigues([1, 0], theta), "axis"),
        (lambda: sym.rotx(sp.eye(3)), "angle"),
        (lambda: sym.make_transform(sp.eye(3), [1, 2]), "t"),
        (lambda: sym.make_transform(sp.eye(4), [1, 2, 3]), "R"),
        (lambda: sym.transform_inverse(sp.eye(3)), "T"),
    ],
)
def test_bad_arguments_are_named(call, argument):
    with pytest.raises(ValueError, match=f"^{argument}: expected"):
        call()


def test_import_slamcourse_does_not_import_sympy():
    code = "import sys, slamcourse; assert 'sympy' not in sys.modules, 'sympy was imported'"
    subprocess.run([sys.executable, "-c", code], check=True)


# ---------------------------------------------------------------------------------------------
# hat and vee


def test_hat_is_the_cross_product():
    a, b = sym.vector("a"), sym.vector("b")
    assert all_zero(sym.hat(a) * b - a.cross(b))


def test_hat_is_skew_symmetric_and_annihilates_its_vector():
    a = sym.vector("a")
    assert sym.hat(a).T == -sym.hat(a)
    assert all_zero(sym.hat(a) * a)
    assert sym.vee(sym.hat(a)) == a


def test_hat_squared_and_cubed():
    # The identities the notebook uses to sum the series of exp(theta n^).
    n = sym.vector("n")
    n_hat = sym.hat(n)
    constraints, gens = [n.dot(n) - 1], list(n)
    assert all_zero(n_hat**2 - (n * n.T - sp.eye(3)), constraints, gens)
    assert all_zero(n_hat**3 + n_hat, constraints, gens)


# ---------------------------------------------------------------------------------------------
# Rotation matrices


def rodrigues_cs(n):
    """Rodrigues' matrix with cos(theta), sin(theta) replaced by the symbols c, s."""
    return sym.rodrigues(n, theta).subs({sp.cos(theta): c, sp.sin(theta): s})


def test_rodrigues_is_a_rotation_about_its_axis():
    n = sym.vector("n")
    R = rodrigues_cs(n)
    constraints, gens = unit_axis_constraints(n)
    assert all_zero(R.T * R - sp.eye(3), constraints, gens)
    assert is_zero(R.det() - 1, constraints, gens)
    assert all_zero(R * n - n, constraints, gens)
    assert is_zero(R.trace() - (1 + 2 * c), constraints, gens)


def test_rodrigues_equals_the_form_with_hat_squared():
    n = sym.vector("n")
    n_hat = sym.hat(n)
    other_form = sp.eye(3) + s * n_hat + (1 - c) * n_hat**2
    constraints, gens = unit_axis_constraints(n)
    assert all_zero(rodrigues_cs(n) - other_form, constraints, gens)


@pytest.mark.parametrize(
    ("rot", "axis"), [(sym.rotx, [1, 0, 0]), (sym.roty, [0, 1, 0]), (sym.rotz, [0, 0, 1])]
)
def test_elementary_rotations_are_rodrigues_about_the_axes(rot, axis):
    assert rot(theta) == sym.rodrigues(axis, theta)


def test_elementary_rotations_with_exact_angles():
    assert sym.rotz(sp.pi / 2) * sp.Matrix([1, 0, 0]) == sp.Matrix([0, 1, 0])
    assert sym.rotx(sp.pi / 2) * sp.Matrix([0, 1, 0]) == sp.Matrix([0, 0, 1])
    assert sym.roty(sp.pi / 2) * sp.Matrix([0, 0, 1]) == sp.Matrix([1, 0, 0])


def test_euler_zyx_is_the_product_of_the_elementary_rotations():
    yaw, pitch, roll = sp.symbols("yaw pitch roll", real=True)
    expected = sym.rotz(yaw) * sym.roty(pitch) * sym.rotx(roll)
    assert sym.euler_zyx_matrix(yaw, pitch, roll) == expected
    # The first column, R e_x, is the body's forward axis seen in the world: heading and climb.
    x_axis = sym.euler_zyx_matrix(yaw, pitch, roll)[:, 0]
    assert x_axis == sp.Matrix(
        [sp.cos(yaw) * sp.cos(pitch), sp.sin(yaw) * sp.cos(pitch), -sp.sin(pitch)]
    )


def test_euler_zyx_at_gimbal_lock_depends_on_yaw_minus_roll_only():
    yaw, roll = sp.symbols("yaw roll", real=True)
    locked = sym.euler_zyx_matrix(yaw, sp.pi / 2, roll)
    collapsed = sym.euler_zyx_matrix(yaw - roll, sp.pi / 2, 0)
    assert all_zero((locked - collapsed).applyfunc(sp.expand_trig))


# ---------------------------------------------------------------------------------------------
# Quaternions


def test_quaternion_multiplication_table():
    one, i, j, k = (sp.Matrix(e) for e in sp.eye(4).tolist())
    mul = sym.quat_multiply
    assert mul(i, j) == k and mul(j, k) == i and mul(k, i) == j
    assert mul(j, i) == -k and mul(k, j) == -i and mul(i, k) == -j
    assert mul(i, i) == mul(j, j) == mul(k, k) == mul(mul(i, j), k) == -one


def test_product_as_matrices():
    qa, qb = sym.quaternion("a"), sym.quaternion("b")
    product = sym.quat_multiply(qa, qb)
    assert all_zero(sym.quat_left_matrix(qa) * qb - product)
    assert all_zero(sym.quat_right_matrix(qb) * qa - product)


def test_product_does_not_commute_and_norms_multiply():
    qa, qb = sym.quaternion("a"), sym.quaternion("b")
    va, vb = qa[1:, :], qb[1:, :]
    difference = sym.quat_multiply(qa, qb) - sym.quat_multiply(qb, qa)
    assert all_zero(difference - sp.Matrix.vstack(sp.zeros(1, 1), 2 * va.cross(vb)))
    product = sym.quat_multiply(qa, qb)
    assert is_zero(product.dot(product) - qa.dot(qa) * qb.dot(qb))


def test_conjugate_and_inverse():
    q = sym.quaternion("q")
    assert sym.quat_conjugate(q) == sp.Matrix([q[0], -q[1], -q[2], -q[3]])
    identity = sym.quat_multiply(q, sym.quat_inverse(q)).applyfunc(sp.cancel)
    assert identity == sp.Matrix([1, 0, 0, 0])


def test_rotating_a_point_gives_a_pure_quaternion():
    # Book exercise 3: the real part of q p q^* is zero for p = [0, v].
    q, v = sym.quaternion("q"), sym.vector("v")
    p = sp.Matrix.vstack(sp.zeros(1, 1), v)
    rotated = sym.quat_multiply(sym.quat_multiply(q, p), sym.quat_conjugate(q))
    assert is_zero(rotated[0])
    assert all_zero(rotated[1:, :] - sym.quat_to_matrix(q) * v)


def test_quat_to_matrix_is_the_block_of_q_plus_times_conjugate_oplus():
    q = sym.quaternion("q")
    sandwich = sym.quat_left_matrix(q) * sym.quat_right_matrix(sym.quat_conjugate(q))
    expected = sp.diag(q.dot(q), sym.quat_to_matrix(q))
    assert all_zero(sandwich - expected)


def test_quat_to_matrix_is_a_rotation_scaled_by_the_norm_squared():
    q = sym.quaternion("q")
    R = sym.quat_to_matrix(q)
    norm2 = q.dot(q)
    assert all_zero(R.T * R - norm2**2 * sp.eye(3))
    assert is_zero(R.det() - norm2**3)


def test_quat_to_matrix_of_axis_angle_is_rodrigues():
    # q = [cos(theta/2), n sin(theta/2)]; with ch, sh = cos, sin of theta/2 the double-angle
    # formulas give cos(theta) = ch^2 - sh^2 and sin(theta) = 2 sh ch.
    n = sym.vector("n")
    ch, sh = sp.symbols("ch sh", real=True)
    q = sp.Matrix.vstack(sp.Matrix([ch]), sh * n)
    R = sym.rodrigues(n, theta).subs({sp.cos(theta): ch**2 - sh**2, sp.sin(theta): 2 * sh * ch})
    constraints, gens = [n.dot(n) - 1, ch**2 + sh**2 - 1], list(n) + [ch, sh]
    assert all_zero(sym.quat_to_matrix(q) - R, constraints, gens)


# ---------------------------------------------------------------------------------------------
# Transforms


def test_make_transform_layout():
    R, t = sym.matrix("r"), sym.vector("t")
    T = sym.make_transform(R, t)
    assert T[:3, :3] == R and T[:3, 3] == t and T[3, :] == sp.Matrix([[0, 0, 0, 1]])


def test_transform_inverse_with_a_generic_rotation():
    # T^-1 T = [[R^T R, R^T t - R^T t], [0, 1]]: the identity once R^T R = I.
    R, t = sym.matrix("r"), sym.vector("t")
    T = sym.make_transform(R, t)
    assert all_zero(sym.transform_inverse(T) * T - sym.make_transform(R.T * R, sp.zeros(3, 1)))


def test_transform_inverse_with_a_concrete_rotation():
    t = sym.vector("t")
    T = sym.make_transform(sym.euler_zyx_matrix(theta, 0, 0), t)
    product = (sym.transform_inverse(T) * T).applyfunc(sp.trigsimp)
    assert product == sp.eye(4)
    assert sym.transform_inverse(T)[:3, 3] == -sym.rotz(theta).T * t


# ---------------------------------------------------------------------------------------------
# Agreement with the numeric core at random values

N_SAMPLES = 20
EPS = np.finfo(np.float64).eps


@pytest.fixture
def rng():
    return np.random.default_rng(20240602)


def reference(expr, symbols):
    """``expr`` as a function evaluated with mpmath at 30 digits from exact float64 values."""
    f = sp.lambdify(symbols, expr, modules="mpmath")

    def evaluate(values) -> np.ndarray:
        with mpmath.workdps(30):
            result = f(*(mpmath.mpf(float(x)) for x in values))
            return np.array(mpmath.matrix(result).tolist(), dtype=np.float64)

    return evaluate


def random_unit(rng, n) -> np.ndarray:
    v = rng.normal(size=n)
    return v / np.linalg.norm(v)


def random_angle(rng) -> float:
    return float(rng.uniform(-np.pi, np.pi))


def test_hat_and_vee_match_the_core(rng):
    a = sym.vector("a")
    hat_ref = reference(sym.hat(a), a)
    for _ in range(N_SAMPLES):
        v = rng.normal(size=3)
        ref = hat_ref(v)
        np.testing.assert_array_equal(sc.hat(v), ref)
        np.testing.assert_array_equal(sc.vee(ref), v)


@pytest.mark.parametrize(
    ("symbolic", "numeric"), [(sym.rotx, sc.rotx), (sym.roty, sc.roty), (sym.rotz, sc.rotz)]
)
def test_elementary_rotations_match_the_core(rng, symbolic, numeric):
    ref = reference(symbolic(theta), [theta])
    for _ in range(N_SAMPLES):
        angle = random_angle(rng)
        np.testing.assert_allclose(numeric(angle), ref([angle]), rtol=0, atol=MATRIX_ATOL)


def test_rodrigues_matches_the_core(rng):
    n = sym.vector("n")
    rodrigues_ref = reference(sym.rodrigues(n, theta), [*n, theta])
    for _ in range(N_SAMPLES):
        axis, angle = random_unit(rng, 3), random_angle(rng)
        ref = rodrigues_ref([*axis, angle])
        np.testing.assert_allclose(
            sc.axis_angle_to_matrix(axis, angle), ref, rtol=0, atol=MATRIX_ATOL
        )
        np.testing.assert_allclose(sc.rotvec_to_matrix(angle * axis), ref, rtol=0, atol=MATRIX_ATOL)


def test_euler_zyx_matches_the_core(rng):
    angles = sp.symbols("yaw pitch roll", real=True)
    euler_ref = reference(sym.euler_zyx_matrix(*angles), angles)
    for _ in range(N_SAMPLES):
        values = [random_angle(rng), float(rng.uniform(-np.pi / 2, np.pi / 2)), random_angle(rng)]
        np.testing.assert_allclose(
            sc.euler_zyx_to_matrix(*values), euler_ref(values), rtol=0, atol=MATRIX_ATOL
        )


def test_quaternion_algebra_matches_the_core(rng):
    qa, qb = sym.quaternion("a"), sym.quaternion("b")
    product_refs = [
        reference(product, [*qa, *qb])
        for product in [
            sym.quat_multiply(qa, qb),
            sym.quat_left_matrix(qa) * qb,
            sym.quat_right_matrix(qb) * qa,
        ]
    ]
    conjugate_ref = reference(sym.quat_conjugate(qa), qa)
    inverse_ref = reference(sym.quat_inverse(qa), qa)
    for _ in range(N_SAMPLES):
        a, b = rng.normal(size=4), rng.normal(size=4)
        # Each component sums four products: float64 error <= 4 eps sum_ij |a_i b_j|.
        atol = 4 * EPS * np.abs(a).sum() * np.abs(b).sum()
        for product_ref in product_refs:
            np.testing.assert_allclose(
                sc.quat_multiply(a, b), product_ref([*a, *b])[:, 0], rtol=0, atol=atol
            )
        np.testing.assert_array_equal(sc.quat_conjugate(a), conjugate_ref(a)[:, 0])
        np.testing.assert_allclose(sc.quat_inverse(a), inverse_ref(a)[:, 0], rtol=8 * EPS)


def test_quat_to_matrix_matches_the_core(rng):
    q = sym.quaternion("q")
    matrix_ref = reference(sym.quat_to_matrix(q), q)
    for _ in range(N_SAMPLES):
        unit = random_unit(rng, 4)
        np.testing.assert_allclose(
            sc.quat_to_matrix(unit), matrix_ref(unit), rtol=0, atol=MATRIX_ATOL
        )


def test_transforms_match_the_core(rng):
    R, t = sym.matrix("r"), sym.vector("t")
    T = sym.make_transform(R, t)
    symbols = [*R, *t]
    make_ref, inverse_ref = reference(T, symbols), reference(sym.transform_inverse(T), symbols)
    for _ in range(N_SAMPLES):
        rotation = sc.quat_to_matrix(random_unit(rng, 4))
        translation = rng.normal(size=3)
        values = [*rotation.ravel(), *translation]
        numeric = sc.make_transform(rotation, translation)
        np.testing.assert_array_equal(numeric, make_ref(values))
        # -R^T t sums three products: error <= 3 eps sum |R_ji t_j| <= 3 eps sum |t|.
        np.testing.assert_allclose(
            sc.transform_inverse(numeric),
            inverse_ref(values),
            rtol=0,
            atol=3 * EPS * np.abs(translation).sum(),
        )
