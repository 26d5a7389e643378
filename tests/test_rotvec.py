"""Unit tests of slamcourse.rotvec: Rodrigues' formula and its inverse."""

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.spatial.transform import Rotation

from slamcourse.rotation import rotx, roty, rotz
from slamcourse.rotvec import (
    MAX_ROTVEC_NORM,
    TAYLOR_THRESHOLD,
    axis_angle_to_matrix,
    matrix_to_axis_angle,
    matrix_to_rotvec,
    rotvec_to_matrix,
)
from slamcourse.skew import hat

PI = np.pi


def _random_axes(rng, n):
    a = rng.normal(size=(n, 3))
    return a / np.linalg.norm(a, axis=1, keepdims=True)


def _slide_rodrigues(n, theta):
    """The slide's formula, written out for one unit axis (fine away from theta = 0)."""
    n = np.asarray(n, dtype=float)
    return np.cos(theta) * np.eye(3) + (1 - np.cos(theta)) * np.outer(n, n) + np.sin(theta) * hat(n)


# ---------------------------------------------------------------------------------------------
# rotvec_to_matrix
# ---------------------------------------------------------------------------------------------


ULP1 = np.spacing(1.0)  # 2.2e-16, one unit in the last place of 1


def test_hand_checked_rotation_vectors():
    assert_allclose(rotvec_to_matrix([0.0, 0.0, PI / 2]), rotz(PI / 2), rtol=0, atol=ULP1)
    assert_allclose(rotvec_to_matrix([-0.7, 0.0, 0.0]), rotx(-0.7), rtol=0, atol=ULP1)
    assert_allclose(rotvec_to_matrix([0.0, 2.0, 0.0]), roty(2.0), rtol=0, atol=ULP1)
    assert_allclose(rotvec_to_matrix([PI, 0.0, 0.0]), np.diag([1.0, -1.0, -1.0]), atol=ULP1)


def test_zero_vector_gives_the_identity_exactly():
    assert_array_equal(rotvec_to_matrix([0.0, 0.0, 0.0]), np.eye(3))
    assert_array_equal(rotvec_to_matrix(np.zeros((2, 3))), np.broadcast_to(np.eye(3), (2, 3, 3)))


def test_matches_the_slide_formula_and_scipy(rng):
    v = _random_axes(rng, 50) * rng.uniform(0.0, 10.0, (50, 1))  # angles also beyond pi and 2 pi
    R = rotvec_to_matrix(v)
    assert_allclose(R, Rotation.from_rotvec(v).as_matrix(), rtol=0, atol=2e-15)
    for r, vi in zip(R[:5], v[:5], strict=True):
        theta = np.linalg.norm(vi)
        assert_allclose(r, _slide_rodrigues(vi / theta, theta), rtol=0, atol=2e-15)


@pytest.mark.parametrize("theta", [1e-300, 1e-170, 1e-12, 1e-8, 3.6 * TAYLOR_THRESHOLD])
def test_tiny_rotation_vectors_keep_full_relative_precision(theta):
    v = theta * np.array([0.6, -0.8, 0.0])
    R = rotvec_to_matrix(v)
    # R = I + a v^ + b v^ v^ with a = 1 - theta^2/6 and b = 1/2 - theta^2/24 to rounding here
    a, b = 1.0 - theta**2 / 6.0, 0.5 - theta**2 / 24.0
    assert_allclose((R - R.T) / 2, a * hat(v), rtol=1e-15, atol=0)
    off_diagonal = ~np.eye(3, dtype=bool)
    assert_allclose(((R + R.T) / 2)[off_diagonal], b * np.outer(v, v)[off_diagonal], rtol=1e-15)
    assert_allclose(np.diag(R), np.diag(np.eye(3) + b * hat(v) @ hat(v)), rtol=0, atol=ULP1 / 2)


def test_the_taylor_branch_joins_the_closed_form_smoothly():
    # the Taylor series is used below a half angle of TAYLOR_THRESHOLD, i.e. theta < 2e-4
    theta = 2 * TAYLOR_THRESHOLD * np.array([1 - 1e-9, 1 + 1e-9])
    R = rotvec_to_matrix(theta[:, None] * np.array([0.0, 0.0, 1.0]))
    assert_allclose(R, rotz(theta), rtol=0, atol=2e-16)


def test_batches_and_single_items(rng):
    v = rng.normal(size=(2, 4, 3))
    R = rotvec_to_matrix(v)
    assert R.shape == (2, 4, 3, 3)
    assert_array_equal(R[1, 3], rotvec_to_matrix(v[1, 3]))
    assert rotvec_to_matrix([0.1, 0.2, 0.3]).shape == (3, 3)
    assert rotvec_to_matrix(np.zeros((0, 3))).shape == (0, 3, 3)


def test_rotvec_to_matrix_refuses_bad_input():
    with pytest.raises(ValueError, match=r"v: expected shape \(\.\.\., 3\), got \(4,\)"):
        rotvec_to_matrix([0.0, 0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=r"v: expected finite values, got 1 non-finite"):
        rotvec_to_matrix([[0.0, 0.0, 0.0], [np.nan, 0.0, 0.0]])
    with pytest.raises(ValueError, match="v: expected components below 1e\\+150 rad, got 1e\\+200"):
        rotvec_to_matrix([0.0, 1e200, 0.0])
    assert np.all(np.isfinite(rotvec_to_matrix([MAX_ROTVEC_NORM] * 3)))


# ---------------------------------------------------------------------------------------------
# axis_angle_to_matrix
# ---------------------------------------------------------------------------------------------


def test_axis_is_normalised():
    assert_allclose(axis_angle_to_matrix([0.0, 0.0, 2.0], PI / 2), rotz(PI / 2), atol=ULP1)
    assert_allclose(axis_angle_to_matrix([0.0, -1e-200, 0.0], 0.4), roty(-0.4), atol=ULP1)
    assert_allclose(axis_angle_to_matrix([3e200, 0.0, 0.0], 0.4), rotx(0.4), atol=ULP1)


def test_negative_angle_turns_the_other_way(rng):
    n = _random_axes(rng, 1)[0]
    assert_allclose(axis_angle_to_matrix(n, -1.2), axis_angle_to_matrix(-n, 1.2), atol=1e-16)


def test_axis_angle_agrees_with_rotvec_and_scipy(rng):
    n, theta = _random_axes(rng, 20), rng.uniform(-7.0, 7.0, 20)
    R = axis_angle_to_matrix(n, theta)
    assert_allclose(R, rotvec_to_matrix(theta[:, None] * n), rtol=0, atol=2e-15)
    assert_allclose(R, Rotation.from_rotvec(theta[:, None] * n).as_matrix(), rtol=0, atol=2e-15)


def test_angle_zero_gives_the_identity_for_any_axis():
    axes = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [0.0, 0.0, -5.0]])
    assert_array_equal(axis_angle_to_matrix(axes, 0.0), np.broadcast_to(np.eye(3), (3, 3, 3)))


def test_zero_axis_with_a_non_zero_angle_is_refused():
    with pytest.raises(ValueError, match="axis: expected a non-zero axis for a non-zero angle"):
        axis_angle_to_matrix([0.0, 0.0, 0.0], 0.5)
    axes = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"angle 0.5 \(first at index \(1, 1\)\)"):
        axis_angle_to_matrix(axes, np.array([[0.0], [0.5]]))  # broadcast to (2, 2)


def test_axis_and_angle_broadcast(rng):
    axes = _random_axes(rng, 4).reshape(4, 1, 3)
    angles = np.linspace(-1.0, 1.0, 5)
    R = axis_angle_to_matrix(axes, angles)
    assert R.shape == (4, 5, 3, 3)
    assert_array_equal(R[2, 3], axis_angle_to_matrix(axes[2, 0], angles[3]))
    assert axis_angle_to_matrix([1.0, 0.0, 0.0], angles).shape == (5, 3, 3)
    with pytest.raises(ValueError):
        axis_angle_to_matrix(_random_axes(rng, 4), np.ones(3))


def test_axis_angle_refuses_bad_input():
    with pytest.raises(ValueError, match=r"axis: expected shape \(\.\.\., 3\), got \(2,\)"):
        axis_angle_to_matrix([1.0, 0.0], 0.1)
    with pytest.raises(ValueError, match="angle: expected finite values"):
        axis_angle_to_matrix([1.0, 0.0, 0.0], np.inf)


# ---------------------------------------------------------------------------------------------
# matrix_to_rotvec and matrix_to_axis_angle
# ---------------------------------------------------------------------------------------------


def test_round_trip_and_scipy_agreement(rng):
    v = _random_axes(rng, 50) * rng.uniform(0.0, PI, (50, 1))
    R = rotvec_to_matrix(v)
    assert_allclose(matrix_to_rotvec(R), v, rtol=0, atol=1e-15)
    assert_allclose(matrix_to_rotvec(R), Rotation.from_matrix(R).as_rotvec(), rtol=0, atol=2e-15)


def test_rotation_vectors_beyond_pi_come_back_in_the_short_way():
    v = np.array([0.0, 0.0, 1.5 * PI])  # = -pi/2 about z
    assert_allclose(matrix_to_rotvec(rotvec_to_matrix(v)), [0.0, 0.0, -PI / 2], atol=1e-15)


def test_identity_gives_zero_and_the_default_axis():
    assert_array_equal(matrix_to_rotvec(np.eye(3)), [0.0, 0.0, 0.0])
    axis, angle = matrix_to_axis_angle(np.eye(3))
    assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == 0.0


@pytest.mark.parametrize("theta", [1e-300, 1e-170, 1e-12, 1e-8, 1e-6, 1e-4])
def test_small_angles_keep_full_relative_precision(theta):
    n = np.array([2.0, -1.0, 2.0]) / 3.0
    R = rotvec_to_matrix(theta * n)
    assert_allclose(matrix_to_rotvec(R), theta * n, rtol=1e-15, atol=0)
    axis, angle = matrix_to_axis_angle(R)
    assert_allclose(angle, theta, rtol=1e-15)
    assert_allclose(axis, n, rtol=1e-15)


@pytest.mark.parametrize("delta", [1e-4, 1e-6, 1e-8, 1e-12])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_near_pi_the_axis_keeps_its_sign_and_digits(delta, sign):
    n = sign * np.array([0.36, -0.48, 0.8])
    v = (PI - delta) * n
    got = matrix_to_rotvec(rotvec_to_matrix(v))
    assert_allclose(got, v, rtol=0, atol=1e-15)  # arccos would lose about half the digits
    assert_allclose(got, Rotation.from_rotvec(v).as_rotvec(), rtol=0, atol=1e-14)


@pytest.mark.parametrize(
    ("R", "expected"),
    [
        (np.diag([1.0, -1.0, -1.0]), [PI, 0.0, 0.0]),
        (np.diag([-1.0, 1.0, -1.0]), [0.0, PI, 0.0]),
        (np.diag([-1.0, -1.0, 1.0]), [0.0, 0.0, PI]),
        # about (0, -1, 1)/sqrt 2: reported as (0, 1, -1)/sqrt 2, first non-zero component > 0
        (np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]]), [0.0, PI, -PI]),
        (np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]), [PI, PI, 0.0]),
    ],
)
def test_at_exactly_pi_the_axis_sign_is_canonical(R, expected):
    expected = np.array(expected) / np.linalg.norm(np.sign(expected))
    assert_allclose(matrix_to_rotvec(R), expected, rtol=0, atol=5e-16)
    axis, angle = matrix_to_axis_angle(R)
    assert angle == PI
    assert_allclose(axis * angle, expected, rtol=0, atol=5e-16)


def test_angle_in_zero_to_pi_and_unit_axes():
    R = Rotation.random(200, random_state=3).as_matrix()
    axis, angle = matrix_to_axis_angle(R)
    assert np.all((0.0 <= angle) & (angle <= PI))
    assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, rtol=0, atol=3e-16)
    assert_allclose(axis * angle[:, None], matrix_to_rotvec(R), rtol=0, atol=0)


def test_inverse_batches_and_single_items(rng):
    R = rotvec_to_matrix(rng.normal(size=(3, 2, 3)))
    assert matrix_to_rotvec(R).shape == (3, 2, 3)
    axis, angle = matrix_to_axis_angle(R)
    assert axis.shape == (3, 2, 3) and angle.shape == (3, 2)
    axis, angle = matrix_to_axis_angle(R[0, 0])
    assert axis.shape == (3,) and np.ndim(angle) == 0
    assert matrix_to_rotvec(np.zeros((0, 3, 3))).shape == (0, 3)


def test_inputs_are_not_modified(rng):
    v = rng.normal(size=(4, 3))
    R = rotvec_to_matrix(v)
    v0, R0 = v.copy(), R.copy()
    rotvec_to_matrix(v)
    axis_angle_to_matrix(v, v[:, 0])
    matrix_to_rotvec(R)
    matrix_to_axis_angle(R)
    assert_array_equal(v, v0)
    assert_array_equal(R, R0)
