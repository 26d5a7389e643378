r"""Checks of notebook 05, quaternions (四元数).

Quaternions are ``[w, x, y, z]`` = ``[s, v]`` (scalar first) with the Hamilton product,
:math:`q_a q_b = [s_a s_b - v_a^T v_b,\ s_a v_b + s_b v_a + v_a \times v_b]`. Each check runs
the student's answer on several cases, the first of which separates every catalogued mistake.
"""

from __future__ import annotations

import numpy as np

import slamcourse as sc

from ._framework import (
    Mistake,
    NotAttempted,
    NotYetRight,
    as_result_array,
    call,
    close,
    diagnose,
    exercise,
    fmt,
    is_placeholder,
    student_function,
)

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


_PRODUCT_CASES = (
    ("for q_a = [0.5, 1, -2, 3], q_b = [2, -1, 0.5, 4]",
     [0.5, 1.0, -2.0, 3.0], [2.0, -1.0, 0.5, 4.0]),
    ("for i j (must be k)", [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]),
    ("for k i (must be j)", [0.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0]),
    ("for j k (must be i)", [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]),
    ("for i i (must be -1)", [0.0, 1.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]),
    ("for the identity times q", [1.0, 0.0, 0.0, 0.0], [0.3, -0.2, 0.9, 0.1]),
    ("for two unit quaternions",
     [0.8775825618903728, 0.0, 0.0, 0.479425538604203],
     [0.5403023058681398, 0.8414709848078965, 0.0, 0.0]),
)


@exercise(
    "05.1",
    kind="implement",
    todo="write quat_product(qa, qb), the Hamilton product of two quaternions [w, x, y, z]",
    verified="quat_product is the Hamilton product: ij = k, jk = i, ki = j, i^2 = -1, the "
             "identity, general and unit quaternions",
    hint="[s_a s_b - v_a.v_b, s_a v_b + s_b v_a + v_a x v_b], with v_a x v_b = np.cross(va, vb)",
)
def _check_quat_product(answer):
    f = student_function(answer, "quat_product")
    for where, qa, qb in _PRODUCT_CASES:
        qa, qb = np.array(qa), np.array(qb)
        got = as_result_array(call(f, qa, qb), (4,), "quat_product(qa, qb)")
        mistakes = [
            Mistake(_swapped_product(qa, qb),
                    f"{where}: you returned q_b q_a: the cross term has the wrong sign "
                    "(v_b x v_a instead of v_a x v_b), which is the product in the other order",
                    "the product does not commute: q_a q_b - q_b q_a = [0, 2 v_a x v_b]; "
                    "use np.cross(va, vb)"),
            Mistake(_slide_k_product(qa, qb),
                    f"{where}: only the k component is wrong: it is the slide's misprint "
                    "s_a z_b + x_a y_b - y_b x_a + z_a s_b (erratum E2), in which x_a y_b cancels",
                    "the k component is s_a z_b + x_a y_b - y_a x_b + z_a s_b"),
            Mistake(_plus_dot_product(qa, qb),
                    f"{where}: the scalar part has + v_a.v_b: it is s_a s_b - v_a.v_b (i^2 = -1)",
                    "i i = j j = k k = -1 give the minus sign"),
            Mistake(_no_cross_product(qa, qb),
                    f"{where}: the cross term v_a x v_b is missing: your product commutes, the "
                    "Hamilton product does not",
                    "add np.cross(va, vb) to the vector part"),
            Mistake(_scalar_last_product(qa, qb),
                    f"{where}: you read the quaternions as [x, y, z, w] (scalar last): slamcourse "
                    "stores [w, x, y, z]",
                    "s = q[0], v = q[1:]"),
        ]
        diagnose(got, sc.quat_multiply(qa, qb), mistakes, where)


# --- 05.2: p' = q p q^-1 with sympy -----------------------------------------------------------


def _as_sympy_column(answer):
    """The student's quaternion expression as a 4x1 sympy Matrix (a Quaternion is accepted)."""
    import sympy as sp

    if is_placeholder(answer):
        raise NotAttempted
    if isinstance(answer, sp.Quaternion):
        answer = [answer.a, answer.b, answer.c, answer.d]
    try:
        column = sp.Matrix(answer)
    except (TypeError, ValueError, sp.SympifyError):
        raise NotYetRight(f"expected a 4x1 sympy Matrix [w, x, y, z], got "
                          f"{type(answer).__name__}", "build it with sym.quat_multiply") from None
    if column.shape not in ((4, 1), (1, 4)):
        raise NotYetRight(f"expected a 4x1 sympy Matrix [w, x, y, z], got shape {column.shape}",
                          "p_rotated is a quaternion: 4 components")
    return column.reshape(4, 1)


def _same(a, b) -> bool:
    """True if the rational expressions (matrices) ``a`` and ``b`` are identical."""
    import sympy as sp

    return all(sp.cancel(sp.together(x)) == 0 for x in (a - b))


@exercise(
    "05.2",
    kind="derive",
    todo="build p_rotated = q p q^-1 with sympy for q = sym.quaternion('q') and the pure "
         "quaternion p = [0, p1, p2, p3]",
    verified="p_rotated = q p q^-1 for a general (not unit) q, and its real part is identically 0: "
             "a rotated point is again a pure quaternion (book exercise 3)",
    hint="p_rotated = sym.quat_multiply(sym.quat_multiply(q, p), sym.quat_inverse(q))",
)
def _check_pure_rotation(answer):
    import sympy as sp

    from slamcourse import symbolic as sym

    got = _as_sympy_column(answer)
    q, v = sym.quaternion("q"), sym.vector("p")
    p = sp.Matrix([0, *v])
    known = set(q) | set(v)
    if not got.free_symbols <= known:
        extra = ", ".join(sorted(str(s) for s in got.free_symbols - known))
        raise NotYetRight(f"p_rotated contains the symbols {extra}: use q = sym.quaternion('q') "
                          "and p = [0, *sym.vector('p')]", "those are q0..q3 and p1..p3")
    if not got.free_symbols & set(q):
        raise NotYetRight("p_rotated does not depend on q: build the product q p q^-1 with "
                          "symbols, not its known result", "use sym.quat_multiply twice")
    expected = sym.quat_multiply(sym.quat_multiply(q, p), sym.quat_inverse(q))
    if _same(got, expected):
        return
    wrong = [
        (sym.quat_multiply(sym.quat_multiply(sym.quat_inverse(q), p), q),
         "you computed q^-1 p q: that rotates the point the other way (by R^T)",
         "q on the left, q^-1 on the right: p' = q p q^-1"),
        (sym.quat_multiply(sym.quat_multiply(q, p), sym.quat_conjugate(q)),
         "you used q* instead of q^-1: they are equal only for a unit quaternion; for this "
         "general q the vector part comes out |q|^2 times too long",
         "q^-1 = q* / |q|^2: sym.quat_inverse(q)"),
        (sym.quat_multiply(sym.quat_multiply(q, p), q),
         "you multiplied by q twice (q p q): the right factor is the inverse q^-1",
         "sym.quat_inverse(q)"),
    ]
    for value, diagnosis, hint in wrong:
        if _same(got, value):
            raise NotYetRight(diagnosis, hint)
    if sp.cancel(sp.together(got[0])) != 0:
        raise NotYetRight(f"the real part of your p_rotated is not 0: {sp.sstr(got[0])[:80]}",
                          "p must be pure: [0, p1, p2, p3]")
    raise NotYetRight("p_rotated is not q p q^-1: its vector part differs",
                      "p_rotated = q p q^-1 with the Hamilton product (sym.quat_multiply)")


# --- 05.3: the matrices q^+ and q^⊕ -----------------------------------------------------------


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
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise NotYetRight(f"{name} should return two matrices (q_plus, q_oplus), got "
                          f"{type(value).__name__}", "return q_plus, q_oplus")
    return tuple(as_result_array(m, (4, 4), f"{name}[{i}]") for i, m in enumerate(value))


_MATRIX_CASES = (
    ("for q = [0.5, 1, -2, 3]", [0.5, 1.0, -2.0, 3.0]),
    ("for the unit quaternion [0.5, 0.5, 0.5, 0.5]", [0.5, 0.5, 0.5, 0.5]),
    ("for the pure quaternion k = [0, 0, 0, 1]", [0.0, 0.0, 0.0, 1.0]),
    ("for the identity [1, 0, 0, 0]", [1.0, 0.0, 0.0, 0.0]),
)


@exercise(
    "05.3",
    kind="implement",
    todo="write quat_matrices(q) returning the 4x4 matrices (q_plus, q_oplus)",
    verified="q_plus p = q p and q_oplus p = p q: q_a q_b = q_a^+ q_b = q_b^⊕ q_a",
    hint="q^+ = [[s, -v^T], [v, s I + hat(v)]], q^⊕ = [[s, -v^T], [v, s I - hat(v)]]",
)
def _check_quat_matrices(answer):
    f = student_function(answer, "quat_matrices")
    for where, q in _MATRIX_CASES:
        q = np.array(q)
        plus, oplus = _pair(call(f, q), "quat_matrices(q)")
        expected = np.stack([_left_matrix(q), _right_matrix(q)])
        got = np.stack([plus, oplus])
        mistakes = [
            Mistake(expected[::-1],
                    f"{where}: the two matrices are swapped: q^+ multiplies from the left "
                    "(q p = q^+ p), q^⊕ from the right (p q = q^⊕ p)",
                    "q^+ has s I + hat(v), q^⊕ has s I - hat(v)"),
            Mistake(expected.transpose(0, 2, 1),
                    f"{where}: you returned the transposes: [[s, v^T], [-v, ...]] are the "
                    "matrices of the conjugate q*",
                    "the first column of q^+ is q itself: q^+ [1, 0, 0, 0] = q"),
            Mistake(np.stack([expected[0], expected[0]]),
                    f"{where}: q_oplus equals q_plus: in q^⊕ the hat term changes sign, because "
                    "p q has the cross product v_p x v_q = -v_q x v_p",
                    "q^⊕ = [[s, -v^T], [v, s I - hat(v)]]"),
            Mistake(np.stack([expected[1], expected[1]]),
                    f"{where}: q_plus equals q_oplus: in q^+ the hat term is + hat(v)",
                    "q^+ = [[s, -v^T], [v, s I + hat(v)]]"),
        ]
        diagnose(got, expected, mistakes, where)


# --- 05.4: rotate a point via axis-angle -> quaternion ----------------------------------------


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


_ROTATE_CASES = (
    ("for axis [1, 2, 2] (not unit), angle 1 rad, p = [0.5, -1, 2]", [1.0, 2.0, 2.0], 1.0,
     [0.5, -1.0, 2.0]),
    ("for axis z, angle pi/2, p = [1, 0, 0] (must be [0, 1, 0])", [0.0, 0.0, 1.0], np.pi / 2,
     [1.0, 0.0, 0.0]),
    ("for the angle 0", [0.0, 0.6, 0.8], 0.0, [1.0, 2.0, 3.0]),
    ("for the angle pi about [1, 1, 0]", [1.0, 1.0, 0.0], np.pi, [1.0, 0.0, 0.5]),
    ("for a negative angle -2.5 about [0, 0, 5]", [0.0, 0.0, 5.0], -2.5, [1.0, 1.0, 1.0]),
)


@exercise(
    "05.4",
    kind="implement",
    todo="write rotate_point(axis, angle, p): build q from the axis and angle, return the "
         "vector part of q [0, p] q^-1",
    verified="rotate_point turns p by the angle about the axis (unit or not), also at 0 and pi "
             "and for negative angles",
    hint="n = axis / |axis|, q = [cos(θ/2), n sin(θ/2)], p' = vector part of q [0, p] q^-1",
)
def _check_rotate_point(answer):
    f = student_function(answer, "rotate_point")
    for where, axis, angle, p in _ROTATE_CASES:
        axis, p = np.array(axis), np.array(p)
        got = as_result_array(call(f, axis, angle, p), (3,), "rotate_point(axis, angle, p)")
        not_unit = _unnormalised_axis(axis, angle, p)
        mistakes = [
            Mistake(_rotated(axis, 2 * angle, p),
                    f"{where}: your point turned by twice the angle: q = [cos θ, n sin θ] "
                    "instead of the half angle",
                    "q = [cos(θ/2), n sin(θ/2)]: p appears twice in q p q^-1, so each takes θ/2"),
            Mistake(_rotated(axis, -angle, p),
                    f"{where}: your point turned the other way: you computed q^-1 p q",
                    "p' = q p q^-1"),
            Mistake(not_unit[0],
                    f"{where}: the axis was not normalised: q = [cos θ/2, axis sin θ/2] is then "
                    "not a rotation by θ", "divide the axis by its norm first"),
            Mistake(not_unit[1],
                    f"{where}: the axis was not normalised, so q is not a unit quaternion and "
                    "q* is not its inverse", "divide the axis by its norm first"),
            Mistake(_rotated(axis, np.deg2rad(angle), p),
                    f"{where}: you converted the angle from degrees: it is already in radians",
                    "use the angle as it is"),
        ]
        diagnose(got, _rotated(axis, angle, p), mistakes, where)


# --- 05.5: the storage-order trap ---------------------------------------------------------------

#: A TUM trajectory line's quaternion, ``qx qy qz qw``: 45 degrees of yaw.
TUM_QUATERNION_XYZW = np.array([0.0, 0.0, 0.3826834, 0.9238795])


@exercise(
    "05.5",
    kind="predict",
    todo="predict the axis (wrong_axis) and the angle in degrees (wrong_angle_deg) that "
         "[0, 0, 0.3826834, 0.9238795] means when it is read as [w, x, y, z]",
    verified="read as [w, x, y, z], the 45-degree yaw of the file becomes a 180-degree turn "
             "about [0, 0.383, 0.924]: w = 0 means half a turn",
    hint="w = q[0] = 0, so θ = 2 arccos(0); the axis is q[1:] / |q[1:]|",
)
def _check_storage_order(answer):
    if is_placeholder(answer) or (isinstance(answer, (tuple, list))
                                  and any(is_placeholder(a) for a in answer)):
        raise NotAttempted
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        raise NotYetRight(f"expected (wrong_axis, wrong_angle_deg), got {fmt(answer)}",
                          "two values: an axis (3 numbers) and an angle in degrees")
    axis = as_result_array(answer[0], (3,), "wrong_axis")
    angle = as_result_array(answer[1], (), "wrong_angle_deg")
    angle_mistakes = [
        Mistake(45.0, "45 degrees about z is what the file means (it stores [x, y, z, w]); the "
                "question is what [w, x, y, z] code makes of the same four numbers",
                "read the numbers in the order w, x, y, z"),
        Mistake(90.0, "the angle is 2 arccos(w): you forgot the factor 2",
                "θ = 2 arccos(q0)"),
        Mistake(np.pi, "give the angle in degrees, not radians", "180 / pi"),
    ]
    diagnose(angle, 180.0, angle_mistakes, "angle", tol=1e-3)
    expected = TUM_QUATERNION_XYZW[1:] / np.linalg.norm(TUM_QUATERNION_XYZW[1:])
    if close(axis, -expected, 1e-5):
        return  # at 180 degrees the axes n and -n give the same rotation
    axis_mistakes = [
        Mistake(np.array([0.0, 0.0, 1.0]),
                "z is the axis the file means; read as [w, x, y, z] the axis is q[1:]",
                "the axis is the vector part [q1, q2, q3] / sin(θ/2)"),
    ]
    diagnose(axis, expected, axis_mistakes, "axis", tol=1e-5)
