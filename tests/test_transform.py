"""Unit tests of slamcourse.transform: SE(3) matrices and homogeneous coordinates."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.spatial.transform import Rotation

from slamcourse.rotation import rotz
from slamcourse.transform import (
    from_homogeneous,
    make_transform,
    to_homogeneous,
    transform_inverse,
    transform_points,
)

R5 = Rotation.random(5, random_state=6).as_matrix()
T5 = np.random.default_rng(5).normal(size=(5, 3))


def _transforms():
    return make_transform(R5, T5)


# ---------------------------------------------------------------------------------------------
# make_transform
# ---------------------------------------------------------------------------------------------


def test_make_transform_blocks():
    T = make_transform(rotz(0.3), [1.0, 2.0, 3.0])
    assert_array_equal(T[:3, :3], rotz(0.3))
    assert_array_equal(T[:3, 3], [1.0, 2.0, 3.0])
    assert_array_equal(T[3], [0.0, 0.0, 0.0, 1.0])


def test_make_transform_broadcasts():
    assert make_transform(R5, [0.0, 0.0, 1.0]).shape == (5, 4, 4)
    T = make_transform(np.eye(3), T5)
    assert T.shape == (5, 4, 4)
    assert_array_equal(T[:, :3, 3], T5)
    assert make_transform(R5[None], T5[:, None]).shape == (5, 5, 4, 4)
    with pytest.raises(ValueError):
        make_transform(R5, T5[:3])


def test_make_transform_refuses_bad_input():
    with pytest.raises(ValueError, match=r"^R: expected a rotation matrix"):
        make_transform(2.0 * np.eye(3), [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^R: .*a reflection"):
        make_transform(np.diag([1.0, -1.0, 1.0]), [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^t: expected shape \(\.\.\., 3\), got \(4,\)"):
        make_transform(np.eye(3), [0.0, 0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=r"^t: expected finite values"):
        make_transform(np.eye(3), [0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match=r"^R: expected shape \(\.\.\., 3, 3\), got \(3, 4\)"):
        make_transform(np.zeros((3, 4)), [0.0, 0.0, 0.0])


# ---------------------------------------------------------------------------------------------
# transform_inverse
# ---------------------------------------------------------------------------------------------


def test_inverse_is_built_from_the_blocks():
    T = _transforms()
    T_inv = transform_inverse(T)
    Rt = np.swapaxes(R5, -1, -2)
    assert_array_equal(T_inv[:, :3, :3], Rt)
    assert_allclose(T_inv[:, :3, 3], -np.einsum("nij,nj->ni", Rt, T5), rtol=0, atol=1e-15)
    assert_array_equal(T_inv[:, 3], np.broadcast_to([0.0, 0.0, 0.0, 1.0], (5, 4)))


def test_inverse_undoes_the_transform():
    T = _transforms()
    T_inv = transform_inverse(T)
    assert_allclose(T_inv @ T, np.broadcast_to(np.eye(4), (5, 4, 4)), rtol=0, atol=1e-15)
    assert_allclose(T @ T_inv, np.broadcast_to(np.eye(4), (5, 4, 4)), rtol=0, atol=1e-15)
    assert_allclose(T_inv, np.linalg.inv(T), rtol=0, atol=1e-14)
    assert_allclose(transform_inverse(T_inv), T, rtol=0, atol=1e-15)


def test_inverse_hand_checked():
    T = make_transform(rotz(np.pi / 2), [1.0, 0.0, 0.0])  # T_12: frame 2 turned 90 deg, at x = 1
    T_21 = transform_inverse(T)
    assert_allclose(T_21[:3, 3], [0.0, 1.0, 0.0], atol=1e-16)  # t_21 = -R_12^T t_12
    assert_allclose(transform_points(T_21, [1.0, 0.0, 0.0]), [0.0, 0.0, 0.0], atol=1e-16)


def test_inverse_single_item_and_empty_batch():
    assert transform_inverse(np.eye(4)).shape == (4, 4)
    assert_array_equal(transform_inverse(np.eye(4)), np.eye(4))
    assert transform_inverse(np.zeros((0, 4, 4))).shape == (0, 4, 4)


def test_inverse_refuses_what_is_not_se3():
    T = make_transform(rotz(0.2), [1.0, 2.0, 3.0])
    bad_row = T.copy()
    bad_row[3, 0] = 0.5
    with pytest.raises(ValueError, match=r"T: expected bottom row \[0, 0, 0, 1\], got \[0\.5, "):
        transform_inverse(bad_row)
    projective = T.copy()
    projective[3, 3] = 2.0
    with pytest.raises(ValueError, match="bottom row"):
        transform_inverse(projective)
    scaled = T.copy()
    scaled[:3, :3] *= 2.0
    with pytest.raises(ValueError, match=r"^T\[\.\.\., :3, :3\]: expected a rotation matrix"):
        transform_inverse(scaled)
    with pytest.raises(ValueError, match=r"T: expected shape \(\.\.\., 4, 4\), got \(3, 4\)"):
        transform_inverse(T[:3])
    with pytest.raises(ValueError, match="T: expected finite values"):
        transform_inverse(np.full((4, 4), np.inf))
    batch = np.stack([T, T, bad_row])
    with pytest.raises(ValueError, match=r"at index \(2,\)"):
        transform_inverse(batch)


def test_inverse_tolerance_keyword():
    T = make_transform(np.eye(3), [0.0, 0.0, 0.0])
    T[3, 3] = 1.0 + 1e-9
    T[0, 0] = 1.0 + 1e-9
    assert_allclose(transform_inverse(T), np.eye(4), atol=1e-8)  # within the default 1e-6
    with pytest.raises(ValueError, match="bottom row"):
        transform_inverse(T, tol=1e-10)


# ---------------------------------------------------------------------------------------------
# transform_points
# ---------------------------------------------------------------------------------------------


def test_points_match_the_homogeneous_product(rng):
    T = _transforms()
    p = rng.normal(size=(5, 3))
    expected = np.einsum("nij,nj->ni", T, to_homogeneous(p))[:, :3]
    assert_allclose(transform_points(T, p), expected, rtol=0, atol=1e-15)
    assert_allclose(transform_points(T, p), np.einsum("nij,nj->ni", R5, p) + T5, atol=1e-15)


def test_points_broadcast(rng):
    T = _transforms()
    many = rng.normal(size=(100, 3))
    out = transform_points(T[0], many)  # one transform, many points
    assert out.shape == (100, 3)
    assert_allclose(out, many @ R5[0].T + T5[0], rtol=0, atol=1e-15)
    assert transform_points(T, [1.0, 2.0, 3.0]).shape == (5, 3)  # many transforms, one point
    assert transform_points(T[:, None], many[None, :7]).shape == (5, 7, 3)
    assert transform_points(T[0], [1.0, 2.0, 3.0]).shape == (3,)
    with pytest.raises(ValueError):
        transform_points(T, many)


def test_composition_follows_the_frame_convention(rng):
    # T_13 = T_12 T_23: mapping frame-3 points to frame 1 directly or through frame 2
    T_12, T_23 = _transforms()[:2]
    p_3 = rng.normal(size=(4, 3))
    assert_allclose(
        transform_points(T_12 @ T_23, p_3),
        transform_points(T_12, transform_points(T_23, p_3)),
        rtol=0,
        atol=2e-15,
    )


def test_points_refuse_bad_input():
    T = _transforms()[0]
    with pytest.raises(ValueError, match=r"p: expected shape \(\.\.\., 3\), got \(2,\)"):
        transform_points(T, [1.0, 2.0])
    with pytest.raises(ValueError, match="p: expected finite values"):
        transform_points(T, [1.0, np.nan, 2.0])
    bad = T.copy()
    bad[3] = [0.0, 0.0, 1.0, 1.0]
    with pytest.raises(ValueError, match="T: expected bottom row"):
        transform_points(bad, [1.0, 2.0, 3.0])


# ---------------------------------------------------------------------------------------------
# Homogeneous coordinates
# ---------------------------------------------------------------------------------------------


def test_homogeneous_round_trip_and_scale_invariance(rng):
    p = rng.normal(size=(6, 3))
    ph = to_homogeneous(p)
    assert ph.shape == (6, 4)
    assert_array_equal(ph[:, 3], 1.0)
    assert_array_equal(from_homogeneous(ph), p)
    assert_allclose(from_homogeneous(-2.5 * ph), p, rtol=1e-15)  # k [p; 1] is the same point
    assert_array_equal(from_homogeneous([2.0, 4.0, 6.0, 2.0]), [1.0, 2.0, 3.0])
    assert to_homogeneous([1.0, 2.0, 3.0]).shape == (4,)


def test_point_at_infinity_is_refused():
    with pytest.raises(ValueError, match="ph: expected a non-zero last coordinate, got w = 0"):
        from_homogeneous([1.0, 0.0, 0.0, 0.0])
    batch = np.array([[1.0, 2.0, 3.0, 1.0], [1.0, 0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"point at infinity \(first at index \(1,\)\)"):
        from_homogeneous(batch)


def test_homogeneous_refuse_bad_input():
    with pytest.raises(ValueError, match="overflow"):
        from_homogeneous([1e300, 0.0, 0.0, 1e-300])
    with pytest.raises(ValueError, match=r"ph: expected shape \(\.\.\., 4\), got \(3,\)"):
        from_homogeneous([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"p: expected shape \(\.\.\., 3\), got \(4,\)"):
        to_homogeneous([1.0, 2.0, 3.0, 1.0])
    with pytest.raises(ValueError, match="p: expected finite values"):
        to_homogeneous([np.inf, 2.0, 3.0])


def test_inputs_are_not_modified(rng):
    T = _transforms()
    p = rng.normal(size=(5, 3))
    ph = to_homogeneous(p)
    copies = [a.copy() for a in (T, p, ph, R5, T5)]
    make_transform(R5, T5)
    transform_inverse(T)
    transform_points(T, p)
    to_homogeneous(p)
    from_homogeneous(ph)
    for a, a0 in zip((T, p, ph, R5, T5), copies, strict=True):
        assert_array_equal(a, a0)
