"""The hat and vee maps between 3-vectors and skew-symmetric matrices (反对称矩阵)."""

from __future__ import annotations

import numpy as np

from ._validation import as_array, check_positive


def hat(v):
    r"""Skew-symmetric matrix of a 3-vector, so that ``hat(a) @ b == cross(a, b)``.

    .. math::
        a^\wedge = \begin{bmatrix} 0 & -a_3 & a_2 \\ a_3 & 0 & -a_1 \\ -a_2 & a_1 & 0 \end{bmatrix}

    Parameters
    ----------
    v : array_like, shape (..., 3)
        One vector or a batch of them.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        ``hat(v)^T == -hat(v)`` and ``hat(v) @ v == 0``.
    """
    v = as_array(v, "v", (3,))
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    m = np.zeros(v.shape[:-1] + (3, 3))
    m[..., 0, 1], m[..., 0, 2] = -z, y
    m[..., 1, 0], m[..., 1, 2] = z, -x
    m[..., 2, 0], m[..., 2, 1] = -y, x
    return m


def vee(M, tol=1e-12):
    r"""The 3-vector of a skew-symmetric matrix, the inverse of :func:`hat`.

    .. math:: (M)^\vee = [M_{32}, M_{13}, M_{21}]^T

    Parameters
    ----------
    M : array_like, shape (..., 3, 3)
        Skew-symmetric matrices.
    tol : float, optional
        Largest accepted ``max |M + M^T|``; a matrix further from skew-symmetric is refused.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        The vector of the skew-symmetric part ``(M - M^T) / 2``, so ``vee(hat(a)) == a``.

    Raises
    ------
    ValueError
        If ``M`` has the wrong shape, is not finite, or is not skew-symmetric within ``tol``.
    """
    M = as_array(M, "M", (3, 3))
    tol = check_positive(tol, "tol")
    asym = np.abs(M + np.swapaxes(M, -1, -2)).max(initial=0.0)
    if asym > tol:
        raise ValueError(
            f"M: expected a skew-symmetric matrix, got max |M + M^T| = {asym:.3g} > tol = {tol:g}"
        )
    return 0.5 * np.stack(
        [M[..., 2, 1] - M[..., 1, 2], M[..., 0, 2] - M[..., 2, 0], M[..., 1, 0] - M[..., 0, 1]],
        axis=-1,
    )
