"""Notebook 05 (quaternions): each catalogued mistake, written as a student would, gets its own
diagnosis. (That the reference solutions pass and the placeholders are "not attempted yet" is
tested for every notebook in ``tests/test_exercises.py``.)"""

import numpy as np
import pytest
import sympy as sp

import slamcourse.exercises.nb05  # noqa: F401 (registers the checks)
from slamcourse import symbolic as sym
from slamcourse.exercises import run_check


def wrong(exercise_id, answer):
    line = run_check(exercise_id, answer)
    assert line.startswith(f"Exercise {exercise_id}: not yet right - "), line
    return line


# --- 05.1 the product --------------------------------------------------------------------------


def product_right(qa, qb):
    sa, va, sb, vb = qa[0], qa[1:], qb[0], qb[1:]
    return np.concatenate([[sa * sb - va @ vb], sa * vb + sb * va + np.cross(va, vb)])


def product_cross_swapped(qa, qb):
    sa, va, sb, vb = qa[0], qa[1:], qb[0], qb[1:]
    return np.concatenate([[sa * sb - va @ vb], sa * vb + sb * va + np.cross(vb, va)])


def product_slide_expanded(qa, qb):
    sa, xa, ya, za = qa
    sb, xb, yb, zb = qb
    return np.array([
        sa * sb - xa * xb - ya * yb - za * zb,
        sa * xb + xa * sb + ya * zb - za * yb,
        sa * yb - xa * zb + ya * sb + za * xb,
        sa * zb + xa * yb - yb * xa + za * sb,   # the slide's k component (erratum E2)
    ])


def product_plus_dot(qa, qb):
    sa, va, sb, vb = qa[0], qa[1:], qb[0], qb[1:]
    return np.concatenate([[sa * sb + va @ vb], sa * vb + sb * va + np.cross(va, vb)])


def product_no_cross(qa, qb):
    sa, va, sb, vb = qa[0], qa[1:], qb[0], qb[1:]
    return np.concatenate([[sa * sb - va @ vb], sa * vb + sb * va])


def product_scalar_last(qa, qb):
    sa, va, sb, vb = qa[3], qa[:3], qb[3], qb[:3]
    return np.concatenate([sa * vb + sb * va + np.cross(va, vb), [sa * sb - va @ vb]])


SWAPPED = "you returned q_b q_a: the cross term has the wrong sign"


def test_product_reference_is_correct():
    assert run_check("05.1", product_right).startswith("Exercise 05.1: correct - ")


@pytest.mark.parametrize(("answer", "diagnosis"), [
    (product_cross_swapped, SWAPPED),
    (lambda qa, qb: product_right(qb, qa), SWAPPED),
    (product_slide_expanded, "it is the slide's misprint s_a z_b + x_a y_b - y_b x_a + z_a s_b"),
    (product_plus_dot, "the scalar part has + v_a.v_b"),
    (product_no_cross, "the cross term v_a x v_b is missing"),
    (product_scalar_last, "you read the quaternions as [x, y, z, w]"),
])
def test_product_mistakes(answer, diagnosis):
    assert diagnosis in wrong("05.1", answer)


def test_product_list_result_is_accepted_and_bad_shape_diagnosed():
    line = run_check("05.1", lambda a, b: list(product_right(a, b)))
    assert line.startswith("Exercise 05.1: correct - ")
    assert "should have shape (4,)" in wrong("05.1", lambda a, b: product_right(a, b)[1:])


# --- 05.2 q p q^-1 -----------------------------------------------------------------------------

Q = sym.quaternion("q")
P = sp.Matrix([0, *sym.vector("p")])


def test_pure_reference_is_correct_also_as_a_sympy_quaternion():
    right = sym.quat_multiply(sym.quat_multiply(Q, P), sym.quat_inverse(Q))
    assert run_check("05.2", right).startswith("Exercise 05.2: correct - ")
    qh = sp.Quaternion(*Q)
    ph = sp.Quaternion(*P)
    as_quaternion = qh * ph * qh.inverse()
    assert run_check("05.2", as_quaternion).startswith("Exercise 05.2: correct - ")


@pytest.mark.parametrize(("answer", "diagnosis"), [
    (sym.quat_multiply(sym.quat_multiply(sym.quat_inverse(Q), P), Q), "you computed q^-1 p q"),
    (sym.quat_multiply(sym.quat_multiply(Q, P), sym.quat_conjugate(Q)),
     "you used q* instead of q^-1"),
    (sym.quat_multiply(sym.quat_multiply(Q, P), Q), "you multiplied by q twice"),
    (sym.quat_multiply(sym.quat_multiply(Q, sp.Matrix([1, *P[1:]])), sym.quat_inverse(Q)),
     "the real part of your p_rotated is not 0"),
    (sp.Matrix([0, *P[1:]]), "p_rotated does not depend on q"),
    (sp.zeros(4, 1), "p_rotated does not depend on q"),
    (sym.quat_multiply(sym.quat_multiply(sym.quaternion("r"), P), sym.quat_inverse(Q)),
     "p_rotated contains the symbols r0, r1, r2, r3"),
    (sp.zeros(3, 1), "expected a 4x1 sympy Matrix [w, x, y, z], got shape (3, 1)"),
    (sym.quat_multiply(sym.quat_multiply(Q, P), sym.quat_inverse(Q)) * 2,
     "p_rotated is not q p q^-1: its vector part differs"),
])
def test_pure_mistakes(answer, diagnosis):
    assert diagnosis in wrong("05.2", answer)


# --- 05.3 q^+ and q^⊕ --------------------------------------------------------------------------


def hat(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def matrices(q, plus_sign=1.0, oplus_sign=-1.0):
    s, v = q[0], q[1:]
    top = np.concatenate([[s], -v])[None, :]
    make = [np.vstack([top, np.column_stack([v, s * np.eye(3) + sign * hat(v)])])
            for sign in (plus_sign, oplus_sign)]
    return make[0], make[1]


def test_matrices_reference_is_correct():
    assert run_check("05.3", matrices).startswith("Exercise 05.3: correct - ")


@pytest.mark.parametrize(("answer", "diagnosis"), [
    (lambda q: matrices(q)[::-1], "the two matrices are swapped"),
    (lambda q: tuple(m.T for m in matrices(q)), "you returned the transposes"),
    (lambda q: matrices(q, 1.0, 1.0), "q_oplus equals q_plus"),
    (lambda q: matrices(q, -1.0, -1.0), "q_plus equals q_oplus"),
    (lambda q: matrices(q)[0], "should return two matrices (q_plus, q_oplus)"),
])
def test_matrices_mistakes(answer, diagnosis):
    assert diagnosis in wrong("05.3", answer)


# --- 05.4 rotate a point ------------------------------------------------------------------------


def quat_mul(qa, qb):
    return product_right(np.asarray(qa, float), np.asarray(qb, float))


def rotate(axis, angle, p, *, half=0.5, normalise=True, inverse_first=False, conjugate=True,
           degrees=False):
    if degrees:
        angle = np.deg2rad(angle)
    n = axis / np.linalg.norm(axis) if normalise else axis
    q = np.concatenate([[np.cos(half * angle)], n * np.sin(half * angle)])
    q_inv = q * [1, -1, -1, -1] / (1.0 if conjugate else q @ q)
    p_quat = np.concatenate([[0.0], p])
    if inverse_first:
        return quat_mul(quat_mul(q_inv, p_quat), q)[1:]
    return quat_mul(quat_mul(q, p_quat), q_inv)[1:]


def test_rotate_reference_is_correct():
    assert run_check("05.4", rotate).startswith("Exercise 05.4: correct - ")


@pytest.mark.parametrize(("answer", "diagnosis"), [
    (lambda a, t, p: rotate(a, t, p, half=1.0), "your point turned by twice the angle"),
    (lambda a, t, p: rotate(a, t, p, inverse_first=True), "your point turned the other way"),
    (lambda a, t, p: rotate(a, t, p, normalise=False, conjugate=False),
     "the axis was not normalised: q = [cos θ/2, axis sin θ/2] is then not a rotation by θ"),
    (lambda a, t, p: rotate(a, t, p, normalise=False),
     "the axis was not normalised, so q is not a unit quaternion"),
    (lambda a, t, p: rotate(a, t, p, degrees=True), "you converted the angle from degrees"),
])
def test_rotate_mistakes(answer, diagnosis):
    assert diagnosis in wrong("05.4", answer)


def test_rotate_failing_only_at_pi_names_the_case():
    def breaks_at_pi(axis, angle, p):
        return rotate(axis, angle, p) if abs(angle - np.pi) > 1e-9 else np.asarray(p, float)

    assert "for the angle pi about [1, 1, 0]" in wrong("05.4", breaks_at_pi)


# --- 05.5 the storage-order trap ---------------------------------------------------------------

AXIS = np.array([0.0, 0.3826834, 0.9238795])


def test_storage_order_reference_and_opposite_axis_are_correct():
    for axis in (AXIS, -AXIS):
        assert run_check("05.5", (axis, 180.0)).startswith("Exercise 05.5: correct - ")


@pytest.mark.parametrize(("answer", "diagnosis"), [
    (([0.0, 0.0, 1.0], 45.0), "45 degrees about z is what the file means"),
    ((AXIS, 90.0), "you forgot the factor 2"),
    ((AXIS, np.pi), "give the angle in degrees"),
    (([0.0, 0.0, 1.0], 180.0), "z is the axis the file means"),
    ((AXIS,), "expected (wrong_axis, wrong_angle_deg)"),
])
def test_storage_order_mistakes(answer, diagnosis):
    assert diagnosis in wrong("05.5", answer)


def test_storage_order_half_filled_is_not_attempted():
    line = run_check("05.5", (AXIS, ...))
    assert line.startswith("Exercise 05.5: not attempted yet - ")
