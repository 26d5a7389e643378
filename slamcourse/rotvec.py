r"""Rotation vectors (旋转向量) and axis-angle (角轴) to and from rotation matrices (Rodrigues).

A rotation by angle :math:`\theta` about the unit axis :math:`n` is the rotation vector
:math:`v = \theta n`, and its matrix is Rodrigues' formula (罗德里格斯公式)

.. math:: R = \cos\theta\, I + (1 - \cos\theta)\, n n^T + \sin\theta\, n^\wedge .

It is evaluated in the half angle: with :math:`w = \cos(\theta/2)` and
:math:`u = \sin(\theta/2)\, n`, the double-angle identities :math:`\cos\theta = w^2 - |u|^2`,
:math:`1 - \cos\theta = 2 \sin^2(\theta/2)` and :math:`\sin\theta = 2 \sin(\theta/2)\cos(\theta/2)`
turn it into

.. math:: R = \big((w^2 - |u|^2)\, I + 2\, u u^T + 2 w\, u^\wedge\big) / (w^2 + |u|^2),

which has no cancellation near θ = 0 and, because of the division by :math:`w^2 + |u|^2`
(= 1), is a rotation for any rounded ``(w, u)``: the produced matrices are orthogonal to
rounding. That division also means ``(w, u)`` is needed only up to a common factor, and one
tangent gives it: with :math:`\tau = \tan(\theta/4)`, the tangent half-angle identities
:math:`\cos(\theta/2) = (1 - \tau^2)/(1 + \tau^2)` and :math:`\sin(\theta/2) = 2\tau/(1 + \tau^2)`
make ``(w, u)`` proportional to :math:`(1 - \tau^2,\; 2\tau n)`. One ``tan`` per rotation costs
less than a ``sin`` and a ``cos`` (on x86-64 with AVX-512 numpy's ``tan`` is even vectorised and
its ``sin`` and ``cos`` are not), and is as accurate.

Back from the matrix: :math:`\operatorname{tr} R = 1 + 2\cos\theta` and
:math:`(R - R^T)^\vee = 2 \sin\theta\, n`. The textbook :math:`\theta = \arccos((\operatorname{tr}
R - 1) / 2)` loses half the digits near 0 and pi; here the angle is the ``atan2`` of both, and near
pi, where the skew part vanishes, the axis comes from the symmetric part
:math:`(R + R^T)/2 - \cos\theta\, I = (1 - \cos\theta)\, n n^T`.
"""

from __future__ import annotations

import math

import numpy as np

from ._blocks import (
    all_true,
    arctan2,
    blockwise,
    copysign,
    cos,
    maximum,
    reciprocal,
    selection,
    sin,
    sqrt,
    tan,
    where,
)
from ._validation import as_array, largest_magnitude, refuse_non_finite
from .rotation import ROTATION_TOL, _dot, as_rotation_matrix

#: Below this quarter angle θ/4 (radians) ``tan(θ/4) / (θ/4)`` is taken from its Taylor series
#: ``1 + (θ/4)²/3``; the first omitted term, ``2 (θ/4)⁴/15``, is below 2e-17 there, under the
#: rounding of the terms kept. It also covers θ = 0 and θ² underflowing to 0.
TAYLOR_THRESHOLD = 1e-4

#: Largest accepted component of a rotation vector: θ² must not overflow (at this size an angle
#: in float64 has no digits left modulo 2π anyway).
MAX_ROTVEC_NORM = 1e150

#: The axis is taken from the symmetric part when ``cos θ`` is below this (θ > 2π/3): there the
#: skew part ``2 sin θ n`` is too small to give the axis direction to full precision.
SYMMETRIC_PART_COS = -0.5

#: The lengths :math:`|x|` of 3-vectors between which :math:`x^T x` is computed as it stands:
#: :math:`\sqrt{\text{smallest normal float64}}` (1.5e-154) and :math:`\sqrt{\text{largest
#: float64}}` (1.3e154). Outside, :math:`x^T x` underflows or overflows.
SQUARES_IN_RANGE = (math.sqrt(np.finfo(np.float64).tiny), math.sqrt(np.finfo(np.float64).max))

#: The axis returned for the angle 0, where every axis describes the identity.
DEFAULT_AXIS = np.array([1.0, 0.0, 0.0])
_DEFAULT_AXIS = tuple(DEFAULT_AXIS.tolist())  # entry by entry, for the kernels

# The kernels (see slamcourse._blocks) take and return vectors entry by entry, ``(x, y, z)``,
# and matrices as ``R[i][j]``; each entry is a column of rows (an array, or a float for one row).


def _half_angle_to_matrix_rows(w, u):
    r"""Kernel core: the rotation matrix of the quaternion :math:`[w, u]` divided by its
    squared norm, and that norm :math:`|q|^2 = w^2 + |u|^2`.

    .. math:: R = \big((w^2 - |u|^2)\, I + 2\, u u^T + 2 w\, u^\wedge\big) / (w^2 + |u|^2).

    The diagonal is taken in the homogeneous form :math:`(w^2 + u_i^2 - u_j^2 - u_k^2) / |q|^2`
    rather than :math:`1 - 2(u_j^2 + u_k^2) / |q|^2`: the same in exact arithmetic, but the
    rounding of :math:`|q|^2` then scales the whole matrix alike instead of only its part away
    from ``I``, and ``R`` stays orthogonal to 1e-15 at every angle.
    """
    x, y, z = u
    ww, xx, yy, zz = w * w, x * x, y * y, z * z
    a, b, c, d = ww + xx, yy + zz, ww - xx, yy - zz
    norm2 = a + b
    inv = reciprocal(norm2)  # a zero quaternion is refused by the caller afterwards
    t = inv + inv  # 2 / |q|^2
    xt, yt, zt = x * t, y * t, z * t
    xy, xz, yz = x * yt, x * zt, y * zt  # 2 u_i u_j / |q|^2, the symmetric part
    wx, wy, wz = w * xt, w * yt, w * zt  # 2 w u_l / |q|^2, the skew part
    R = [
        [(a - b) * inv, xy - wz, xz + wy],
        [xy + wz, (c + d) * inv, yz - wx],
        [xz - wy, yz + wx, (c - d) * inv],
    ]
    return R, norm2


def _quarter_angle_quat(v):
    r"""The quaternion of rotation vectors ``v`` as :math:`[w, u] / (1 + \tau^2)`, from
    :math:`\tau = \tan(\theta/4)`: one tangent per row instead of a sine and a cosine.

    The tangent half-angle identities :math:`\cos(\theta/2) = (1 - \tau^2) / (1 + \tau^2)`
    and :math:`\sin(\theta/2) = 2\tau / (1 + \tau^2)` give

    .. math:: q = [\cos(\theta/2),\; \sin(\theta/2)\, n] = [1 - \tau^2,\; 2\tau n] / (1 + \tau^2).

    Returns :math:`w = (1 - \tau)(1 + \tau)`, :math:`u = 2\tau n = \kappa v` with
    :math:`\kappa = 2\tau / \theta = \tan(\theta/4) / (\theta/2)`, and :math:`\tau`.
    Below a quarter angle of ``TAYLOR_THRESHOLD`` :math:`\kappa` comes from its Taylor series
    :math:`\tfrac{1}{2} + (\theta/4)^2 / 6 = \tfrac{1}{2} + \theta^2 / 96`, so no axis is
    needed and ``v = 0`` gives ``[1, 0, 0, 0]`` exactly.
    """
    theta2 = _dot(v, v)
    quarter = 0.25 * sqrt(theta2)
    tau = tan(quarter)
    closed_form = 0.5 * tau / maximum(quarter, TAYLOR_THRESHOLD)
    kappa = where(quarter < TAYLOR_THRESHOLD, 0.5 + theta2 / 96.0, closed_form)
    return (1.0 - tau) * (1.0 + tau), [kappa * c for c in v], tau


def _rotvec_to_matrix_rows(v):
    """Kernel: Rodrigues' formula of rotation vectors ``v``, in the half angle."""
    w, u, _ = _quarter_angle_quat(v)  # a multiple of the quaternion of v
    return _half_angle_to_matrix_rows(w, u)[0]


def _unit_and_norm(x):
    r"""The vectors ``x`` as unit vectors and their lengths :math:`|x| = \sqrt{x^T x}`; a zero
    vector gives (0, 0, 0) and 0.

    Where the squares would underflow or overflow (:math:`|x|` outside
    ``SQUARES_IN_RANGE``, rare) the vector is first divided by its largest component, row by
    row, so that a rotation by 1e-300 rad keeps its angle and a unit axis.
    """
    length = sqrt(_dot(x, x))  # an overflow gives inf, caught by the test below
    in_range = (length >= SQUARES_IN_RANGE[0]) & (length <= SQUARES_IN_RANGE[1])
    scale = 1.0
    if not all_true(in_range):
        largest = maximum(maximum(abs(x[0]), abs(x[1])), abs(x[2]))
        scale = where(in_range | (largest == 0.0), 1.0, largest)
        x = [c / scale for c in x]
        length = sqrt(_dot(x, x))
    divisor = where(length > 0.0, length, 1.0)
    return [c / divisor for c in x], scale * length


def _axis_angle_to_matrix_rows(axis, angle):
    """Kernel: Rodrigues' formula with the axis normalised (a zero axis gives the identity)."""
    n, _ = _unit_and_norm(axis)
    sin_h = sin(0.5 * angle)
    return _half_angle_to_matrix_rows(cos(0.5 * angle), [sin_h * c for c in n])[0]


def _axis_from_symmetric_part(R, cos_t, w):
    r"""Unit axis from :math:`S = (R + R^T)/2 - \cos\theta\, I = (1 - \cos\theta)\, n n^T`.

    The column of ``S`` with the largest diagonal entry is the best-conditioned multiple of
    ``n``. Its sign is chosen so that ``n`` points along the skew part ``w = 2 sin θ n``; when
    ``w`` is exactly zero (θ = pi exactly, ``R`` symmetric) the first non-zero component of
    ``n`` is made positive. Returns zeros where ``S = 0`` (far from pi, not used there).
    """
    d0, d1, d2 = R[0][0] - cos_t, R[1][1] - cos_t, R[2][2] - cos_t
    s01 = 0.5 * (R[0][1] + R[1][0])
    s02 = 0.5 * (R[0][2] + R[2][0])
    s12 = 0.5 * (R[1][2] + R[2][1])
    pivot0 = selection((d0 >= d1) & (d0 >= d2))
    pivot1 = selection(d1 >= d2)  # (where not pivot0)
    col = [pivot0(d0, pivot1(s01, s02)), pivot0(s01, pivot1(d1, s12)), pivot0(s02, pivot1(s12, d2))]
    toward_w = _dot(col, w)
    first_nonzero = where(col[0] != 0.0, col[0], where(col[1] != 0.0, col[1], col[2]))
    sign = copysign(1.0, where(toward_w != 0.0, toward_w, first_nonzero))
    length = sqrt(_dot(col, col))
    scale = sign / where(length > 0.0, length, 1.0)
    return [c * scale for c in col]


def _matrix_to_axis_angle_rows(R):
    r"""Kernel: unit axis and angle in [0, pi] of rotation matrices ``R``.

    :math:`\theta = \operatorname{atan2}(\lVert w \rVert, \operatorname{tr} R - 1)` with
    :math:`w = (R - R^T)^\vee = 2\sin\theta\, n`, accurate to rounding at every angle; the axis
    is :math:`w / \lVert w \rVert` for :math:`\cos\theta \ge -1/2` and the symmetric part's
    beyond.
    """
    w = [R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]]
    n, two_sin = _unit_and_norm(w)
    two_cos = R[0][0] + R[1][1] + R[2][2] - 1.0
    angle = arctan2(two_sin, two_cos)
    has_axis = selection(two_sin > 0.0)
    from_skew = [has_axis(c, d) for c, d in zip(n, _DEFAULT_AXIS, strict=True)]
    near_pi = selection(two_cos < 2.0 * SYMMETRIC_PART_COS)
    from_sym = _axis_from_symmetric_part(R, 0.5 * two_cos, w)
    return [near_pi(a, b) for a, b in zip(from_sym, from_skew, strict=True)], angle


def _matrix_to_rotvec_rows(R):
    """Kernel: the rotation vector ``θ n`` of rotation matrices ``R``."""
    axis, angle = _matrix_to_axis_angle_rows(R)
    return [c * angle for c in axis]


def as_rotvec(v, name: str = "v") -> np.ndarray:
    """``v`` as float64 rotation vectors (..., 3), refused beyond ``MAX_ROTVEC_NORM``."""
    v = as_array(v, name, (3,), finite=False)
    largest = largest_magnitude(v)
    if not largest <= MAX_ROTVEC_NORM:  # also NaN and inf, refused as such first
        refuse_non_finite(v, name)
        raise ValueError(
            f"{name}: expected components below {MAX_ROTVEC_NORM:g} rad, got {largest:g}"
        )
    return v


def as_axis_angle(axis, angle) -> tuple[np.ndarray, np.ndarray]:
    """``axis`` (..., 3) and ``angle`` (...) as float64; a zero axis only with the angle 0."""
    axis = as_array(axis, "axis", (3,))
    angle = as_array(angle, "angle")
    zero_axis = (axis[..., 0] == 0.0) & (axis[..., 1] == 0.0) & (axis[..., 2] == 0.0)
    bad = zero_axis & (angle != 0.0)
    if np.any(bad):
        index = tuple(int(i) for i in np.argwhere(bad)[0])
        at = f" (first at index {index})" if index else ""
        raise ValueError(
            f"axis: expected a non-zero axis for a non-zero angle, got a zero axis with angle "
            f"{np.broadcast_to(angle, bad.shape)[index]:g}{at}"
        )
    return axis, angle


def rotvec_to_matrix(v):
    r"""Rotation matrix of a rotation vector ``v = θ n`` (Rodrigues' formula).

    .. math::
        R = \cos\theta\, I + (1 - \cos\theta)\, n n^T + \sin\theta\, n^\wedge
          = (w^2 - |u|^2)\, I + 2\, u u^T + 2 w\, u^\wedge,

    with :math:`\theta = \lVert v \rVert`, :math:`w = \cos(\theta/2)` and
    :math:`u = \sin(\theta/2)\, n`, the result divided by :math:`w^2 + |u|^2` (so it is
    orthogonal to rounding), and ``(w, u)`` taken as :math:`(1 - \tau^2,\; \kappa v)` with
    :math:`\tau = \tan(\theta/4)` and :math:`\kappa = 2\tau / \theta` (the half-angle form, see
    the module docstring). Written in ``v`` the formula needs no axis and is smooth at θ = 0:
    below ``TAYLOR_THRESHOLD`` = 1e-4 rad (quarter angle) :math:`\kappa = \tfrac{1}{2} +
    (\theta/4)^2 / 6` from its Taylor series, so ``v = 0`` gives the identity exactly and tiny
    vectors are accurate to rounding.

    Parameters
    ----------
    v : array_like, shape (..., 3)
        Rotation vectors (radians); any length up to ``MAX_ROTVEC_NORM`` = 1e150, including 0
        and beyond pi.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        Rotation matrices.

    Raises
    ------
    ValueError
        If ``v`` does not have shape (..., 3), is not finite, or has a component beyond
        ``MAX_ROTVEC_NORM``.
    """
    return blockwise(_rotvec_to_matrix_rows, [(as_rotvec(v), 1)], (3, 3))


def axis_angle_to_matrix(axis, angle):
    r"""Rotation matrix of the rotation by ``angle`` about ``axis`` (Rodrigues' formula).

    .. math:: R = \cos\theta\, I + (1 - \cos\theta)\, n n^T + \sin\theta\, n^\wedge,
              \qquad n = \text{axis} / \lVert\text{axis}\rVert,

    evaluated in the half angle as in :func:`rotvec_to_matrix`, with
    :math:`u = \sin(\theta/2)\, n`.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axes. They need not be unit vectors: each is normalised. A zero axis is
        accepted only with the angle 0 (every axis gives the identity there).
    angle : array_like, shape (...)
        Angles in radians, any real value (negative turns the other way). ``axis`` and
        ``angle`` broadcast over their leading axes.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        Rotation matrices.

    Raises
    ------
    ValueError
        On wrong shapes, non-finite values, or a zero axis with a non-zero angle.
    """
    axis, angle = as_axis_angle(axis, angle)
    return blockwise(_axis_angle_to_matrix_rows, [(axis, 1), (angle, 0)], (3, 3))


def matrix_to_axis_angle(R, tol: float = ROTATION_TOL):
    r"""Unit axis and angle of rotation matrices: the inverse of :func:`axis_angle_to_matrix`.

    .. math::
        w = (R - R^T)^\vee = 2\sin\theta\, n, \qquad
        \theta = \operatorname{atan2}\!\left(\tfrac{1}{2}\lVert w \rVert,\;
                 \tfrac{1}{2}(\operatorname{tr} R - 1)\right) \in [0, \pi].

    The ``atan2`` form is accurate to rounding at every angle, unlike
    :math:`\arccos((\operatorname{tr} R - 1)/2)`, which loses half the digits near 0 and pi.
    The axis is :math:`w / \lVert w \rVert` while :math:`\cos\theta \ge -1/2`; nearer pi it is
    the largest column of the symmetric part
    :math:`(R + R^T)/2 - \cos\theta\, I = (1 - \cos\theta)\, n n^T`, normalised, with the sign
    of ``w``.

    Edge cases: at θ = 0 the axis is the default ``[1, 0, 0]``; at θ = pi exactly (``R``
    symmetric, ``w = 0``) ``n`` and ``-n`` are the same rotation and the axis is chosen with its
    first non-zero component positive.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    tol : float, optional
        Largest accepted :math:`\lVert R^T R - I \rVert_F`, default ``1e-6``.

    Returns
    -------
    axis : numpy.ndarray, shape (..., 3)
        Unit axes.
    angle : numpy.ndarray, shape (...)
        Angles in [0, pi].

    Raises
    ------
    ValueError
        If ``R`` is not a (batch of) rotation matrix: see
        :func:`slamcourse.rotation.check_rotation_matrix`.
    """
    R = as_rotation_matrix(R, "R", tol)
    return blockwise(_matrix_to_axis_angle_rows, [(R, 2)], [(3,), ()])


def matrix_to_rotvec(R, tol: float = ROTATION_TOL):
    r"""Rotation vector :math:`v = \theta n` of rotation matrices, angle θ in [0, pi].

    The axis and angle are those of :func:`matrix_to_axis_angle` (``atan2`` for the angle, the
    symmetric part near pi); ``v = 0`` for the identity, and at θ = pi exactly the first
    non-zero component of ``v`` is positive.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    tol : float, optional
        Largest accepted :math:`\lVert R^T R - I \rVert_F`, default ``1e-6``.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Rotation vectors with :math:`\lVert v \rVert \le \pi`.

    Raises
    ------
    ValueError
        If ``R`` is not a (batch of) rotation matrix: see
        :func:`slamcourse.rotation.check_rotation_matrix`.
    """
    R = as_rotation_matrix(R, "R", tol)
    return blockwise(_matrix_to_rotvec_rows, [(R, 2)], (3,))
