"""Unit tests of slamcourse.euler: intrinsic Z-Y-X Euler angles and gimbal lock."""

import warnings

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.spatial.transform import Rotation

import slamcourse as sc
from slamcourse.euler import (
    LOCK_TOL,
    GimbalLockWarning,
    euler_zyx_to_matrix,
    matrix_to_euler_zyx,
)
from slamcourse.rotation import rotx, roty, rotz

PI = np.pi


def _angles(rng, n):
    return rng.uniform(-PI, PI, n), rng.uniform(-PI / 2, PI / 2, n), rng.uniform(-PI, PI, n)


def _quiet(R, **kwargs):
    """matrix_to_euler_zyx with GimbalLockWarning silenced, as arrays."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        return tuple(np.asarray(a) for a in matrix_to_euler_zyx(R, **kwargs))


# ---------------------------------------------------------------------------------------------
# euler_zyx_to_matrix
# ---------------------------------------------------------------------------------------------


def test_is_rz_ry_rx(rng):
    yaw, pitch, roll = _angles(rng, 20)
    expected = rotz(yaw) @ roty(pitch) @ rotx(roll)
    assert_allclose(euler_zyx_to_matrix(yaw, pitch, roll), expected, rtol=0, atol=1e-15)


def test_matches_scipy_intrinsic_zyx(rng):
    yaw, pitch, roll = _angles(rng, 20)
    expected = Rotation.from_euler("ZYX", np.stack([yaw, pitch, roll], axis=-1)).as_matrix()
    assert_allclose(euler_zyx_to_matrix(yaw, pitch, roll), expected, rtol=0, atol=1e-15)


def test_hand_checked_entries():
    R = euler_zyx_to_matrix(0.3, 0.2, 0.1)
    (cy, cp, cr), (sy, sp, sr) = np.cos([0.3, 0.2, 0.1]), np.sin([0.3, 0.2, 0.1])
    assert R[0, 0] == cy * cp
    assert R[1, 0] == sy * cp
    assert R[2, 0] == -sp
    assert R[2, 1] == cp * sr
    assert R[2, 2] == cp * cr
    assert_allclose(R[0, 1], cy * sp * sr - sy * cr, rtol=0, atol=1e-16)
    # yaw alone turns about z, pitch alone about y, roll alone about x
    assert_array_equal(euler_zyx_to_matrix(0.5, 0.0, 0.0), rotz(0.5))
    assert_array_equal(euler_zyx_to_matrix(0.0, 0.5, 0.0), roty(0.5))
    assert_array_equal(euler_zyx_to_matrix(0.0, 0.0, 0.5), rotx(0.5))


def test_angles_broadcast_together():
    yaw = np.linspace(-1.0, 1.0, 5)
    roll = np.array([[0.1], [0.2]])
    R = euler_zyx_to_matrix(yaw, 0.3, roll)
    assert R.shape == (2, 5, 3, 3)
    assert_array_equal(R[1, 4], euler_zyx_to_matrix(yaw[4], 0.3, 0.2))
    assert euler_zyx_to_matrix(0.1, 0.2, 0.3).shape == (3, 3)
    with pytest.raises(ValueError):
        euler_zyx_to_matrix(np.zeros(2), np.zeros(3), 0.0)


def test_euler_to_matrix_refuses_bad_angles():
    with pytest.raises(ValueError, match="pitch: expected finite values"):
        euler_zyx_to_matrix(0.0, np.nan, 0.0)
    with pytest.raises(ValueError, match="roll: expected real numbers"):
        euler_zyx_to_matrix(0.0, 0.0, "level")


# ---------------------------------------------------------------------------------------------
# matrix_to_euler_zyx away from the lock
# ---------------------------------------------------------------------------------------------


def test_round_trip_and_ranges(rng):
    yaw, pitch, roll = _angles(rng, 200)
    got = matrix_to_euler_zyx(euler_zyx_to_matrix(yaw, pitch, roll))
    assert_allclose(np.stack(got), np.stack([yaw, pitch, roll]), rtol=0, atol=1e-14)
    y, p, r = got
    assert np.all((-PI < y) & (y <= PI) & (-PI < r) & (r <= PI))
    assert np.all((-PI / 2 <= p) & (p <= PI / 2))


def test_agrees_with_scipy_on_random_rotations():
    R = Rotation.random(100, random_state=4)
    got = np.stack(matrix_to_euler_zyx(R.as_matrix()), axis=-1)
    assert_allclose(got, R.as_euler("ZYX"), rtol=0, atol=1e-13)


def test_angles_out_of_range_come_back_in_range():
    # (yaw, pitch, roll) and (yaw + pi, pi - pitch, roll + pi) are the same rotation
    R = euler_zyx_to_matrix(0.5, 2.0, -0.3)
    y, p, r = matrix_to_euler_zyx(R)
    assert_allclose([y, p, r], [0.5 - PI, PI - 2.0, PI - 0.3], rtol=0, atol=1e-15)
    assert_allclose(euler_zyx_to_matrix(y, p, r), R, rtol=0, atol=1e-15)


def test_minus_pi_is_reported_as_plus_pi():
    # atan2(-0.0, -1) = -pi: the matrix diag(-1, -1, 1) with R10 = -0.0, R12 = -0.0
    R = np.array([[-1.0, 0.0, 0.0], [-0.0, -1.0, -0.0], [0.0, 0.0, 1.0]])
    yaw, pitch, roll = matrix_to_euler_zyx(R)
    assert yaw == PI and pitch == 0.0 and roll == 0.0
    # roll pi, with s_y R02 - c_y R12 = (-0.0)(0.0) - (1)(0.0) = -0.0
    Rx = np.array([[1.0, 0.0, 0.0], [-0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
    assert np.arctan2(-0.0, -1.0) == -PI
    yaw, pitch, roll = matrix_to_euler_zyx(Rx)
    assert roll == PI and yaw == 0.0


@pytest.mark.parametrize("delta", [1e-8, 1e-12])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_near_the_lock_pitch_is_exact_and_the_angles_rebuild_r(delta, sign, rng):
    pitch = sign * (PI / 2 - delta)
    yaw, roll = rng.uniform(-PI, PI, (2, 20))
    R = euler_zyx_to_matrix(yaw, pitch, roll)
    with warnings.catch_warnings():
        warnings.simplefilter("error", GimbalLockWarning)  # not at the lock: no warning
        y, p, r = matrix_to_euler_zyx(R)
    assert_allclose(p, pitch, rtol=0, atol=1e-15)  # arcsin(-R20) would be off by ~1e-8 here
    assert np.abs(euler_zyx_to_matrix(y, p, r) - R).max() <= 2e-15


# ---------------------------------------------------------------------------------------------
# Gimbal lock
# ---------------------------------------------------------------------------------------------


def test_gimbal_lock_warning_is_a_user_warning():
    assert issubclass(GimbalLockWarning, UserWarning)


@pytest.mark.parametrize(
    ("pitch", "combined"), [(PI / 2, lambda y, r: y - r), (-PI / 2, lambda y, r: y + r)]
)
def test_at_the_lock_roll_is_zero_and_yaw_carries_the_combination(pitch, combined):
    R = euler_zyx_to_matrix(0.3, pitch, 0.1)
    with pytest.warns(GimbalLockWarning, match=r"1 of 1 matrices at gimbal lock"):
        y, p, r = matrix_to_euler_zyx(R)
    assert r == 0.0 and p == pitch
    assert_allclose(y, combined(0.3, 0.1), rtol=0, atol=1e-15)
    assert np.abs(euler_zyx_to_matrix(y, p, r) - R).max() <= 2e-15


def test_one_warning_per_call_counting_the_locked_matrices(rng):
    pitch = np.array([0.1, PI / 2, -0.4, -PI / 2, PI / 2 - 1e-6])
    R = euler_zyx_to_matrix(rng.uniform(-PI, PI, 5), pitch, rng.uniform(-PI, PI, 5))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        y, p, r = matrix_to_euler_zyx(R)
    assert len(caught) == 1
    assert issubclass(caught[0].category, GimbalLockWarning)
    assert str(caught[0].message).startswith("2 of 5 matrices at gimbal lock")
    assert caught[0].filename == __file__  # points at the caller
    assert_array_equal(r[[1, 3]], 0.0)
    assert np.abs(euler_zyx_to_matrix(y, p, r) - R).max() <= 2e-15


def test_exactly_locked_matrix_with_exact_zeros():
    R = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # roty(pi/2) exactly
    y, p, r = _quiet(R)
    assert (y, p, r) == (0.0, PI / 2, 0.0)


def test_lock_tolerance_keyword():
    R = euler_zyx_to_matrix(0.3, PI / 2 - 1e-8, 0.1)  # cos(pitch) = 1e-8
    with warnings.catch_warnings():
        warnings.simplefilter("error", GimbalLockWarning)
        matrix_to_euler_zyx(R)  # default lock_tol = LOCK_TOL is far below 1e-8
    assert LOCK_TOL < 1e-8
    with pytest.warns(GimbalLockWarning, match=r"lock_tol = 1e-06"):
        y, p, r = matrix_to_euler_zyx(R, lock_tol=1e-6)
    assert (p, r) == (PI / 2, 0.0)
    assert_allclose(y, 0.2, atol=1e-7)  # a coarse lock tolerance costs accuracy
    with pytest.raises(ValueError, match="lock_tol: expected a finite number > 0"):
        matrix_to_euler_zyx(R, lock_tol=-1.0)


# ---------------------------------------------------------------------------------------------
# Bad input, shapes, inputs left alone
# ---------------------------------------------------------------------------------------------


def test_matrix_to_euler_shapes(rng):
    R = euler_zyx_to_matrix(*(a.reshape(2, 3) for a in _angles(rng, 6)))
    y, p, r = matrix_to_euler_zyx(R)
    assert y.shape == p.shape == r.shape == (2, 3)
    y, p, r = matrix_to_euler_zyx(R[0, 0])
    assert np.ndim(y) == np.ndim(p) == np.ndim(r) == 0
    assert matrix_to_euler_zyx(np.zeros((0, 3, 3)))[0].shape == (0,)


def test_inputs_are_not_modified(rng):
    yaw, pitch, roll = _angles(rng, 5)
    angles = np.stack([yaw, pitch, roll])
    R = euler_zyx_to_matrix(yaw, pitch, roll)
    R0, angles0 = R.copy(), angles.copy()
    euler_zyx_to_matrix(*angles)
    matrix_to_euler_zyx(R)
    assert_array_equal(R, R0)
    assert_array_equal(angles, angles0)


def test_return_lock_gives_the_flag_instead_of_the_warning(rng):
    pitch = np.array([0.1, PI / 2, -0.4, -PI / 2, PI / 2 - 1e-6])
    R = euler_zyx_to_matrix(rng.uniform(-PI, PI, 5), pitch, rng.uniform(-PI, PI, 5))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no GimbalLockWarning with return_lock
        y, p, r, locked = matrix_to_euler_zyx(R, return_lock=True)
        qy, qp, qr, qlocked = sc.quat_to_euler_zyx(sc.matrix_to_quat(R), return_lock=True)
    assert locked.dtype == bool and locked.tolist() == [False, True, False, True, False]
    assert qlocked.tolist() == locked.tolist()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        for angles, plain in [
            ((y, p, r), matrix_to_euler_zyx(R)),
            ((qy, qp, qr), sc.quat_to_euler_zyx(sc.matrix_to_quat(R))),
        ]:
            for a, b in zip(angles, plain, strict=True):
                assert_array_equal(a, b)
    one = matrix_to_euler_zyx(R[1], return_lock=True)
    assert len(one) == 4 and one[3] == np.True_ and np.ndim(one[3]) == 0
