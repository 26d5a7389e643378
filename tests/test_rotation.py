"""Unit tests of slamcourse.rotation: elementary rotations, the SO(3) test, the projection."""

import re
import warnings

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from scipy.linalg import polar
from scipy.spatial.transform import Rotation

import slamcourse as sc
from slamcourse.rotation import (
    as_rotation_matrix,
    check_rotation_matrix,
    is_rotation_matrix,
    project_to_rotation,
    rotx,
    roty,
    rotz,
)

RANDOM_R = Rotation.random(6, random_state=1).as_matrix()
REFLECTION = np.diag([1.0, 1.0, -1.0])


def _frobenius_residual(M):
    return np.linalg.norm(M.T @ M - np.eye(3))


# ---------------------------------------------------------------------------------------------
# rotx, roty, rotz
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("rot", "axis", "moved", "onto"),
    [
        (rotx, 0, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),  # y -> z
        (roty, 1, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),  # z -> x
        (rotz, 2, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),  # x -> y
    ],
)
def test_quarter_turns_follow_the_right_hand_rule(rot, axis, moved, onto):
    R = rot(np.pi / 2)
    assert_allclose(R @ moved, onto, atol=1e-16)
    e = np.eye(3)[axis]
    assert_array_equal(R @ e, e)  # the axis itself stays put, exactly


@pytest.mark.parametrize(("rot", "name"), [(rotx, "x"), (roty, "y"), (rotz, "z")])
def test_elementary_rotations_match_scipy(rot, name, rng):
    a = rng.uniform(-7.0, 7.0, 20)
    assert_allclose(rot(a), Rotation.from_euler(name, a[:, None]).as_matrix(), rtol=0, atol=1e-15)


def test_rotz_hand_checked_entries():
    c, s = np.cos(0.3), np.sin(0.3)
    assert_array_equal(rotz(0.3), [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_elementary_rotations_batch_over_any_shape(rng):
    a = rng.uniform(-3, 3, (2, 4))
    R = rotx(a)
    assert R.shape == (2, 4, 3, 3)
    assert_array_equal(R[1, 2], rotx(a[1, 2]))
    assert rotx(0.1).shape == (3, 3)
    assert rotx([0.1]).shape == (1, 3, 3)
    assert rotx(np.zeros((0,))).shape == (0, 3, 3)


def test_elementary_rotations_refuse_non_finite_angles():
    with pytest.raises(ValueError, match=r"a: expected finite values, got 1 non-finite"):
        roty([0.0, np.inf])
    with pytest.raises(ValueError, match="a: expected real numbers"):
        rotz("ninety degrees")


def test_elementary_rotations_leave_the_input_alone():
    a = np.array([0.1, 0.2])
    rotz(a)
    assert_array_equal(a, [0.1, 0.2])


# ---------------------------------------------------------------------------------------------
# is_rotation_matrix
# ---------------------------------------------------------------------------------------------


def test_is_rotation_matrix_one_answer_per_matrix():
    batch = np.stack([np.eye(3), REFLECTION, 2.0 * np.eye(3), RANDOM_R[0]])
    assert_array_equal(is_rotation_matrix(batch), [True, False, False, True])
    assert is_rotation_matrix(np.eye(3)) is np.True_
    assert is_rotation_matrix(REFLECTION) is np.False_


@pytest.mark.parametrize(
    "M",
    [
        REFLECTION,  # det -1
        -np.eye(3),  # det -1 (a point reflection)
        1.001 * np.eye(3),  # scaled
        np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),  # shear
        np.zeros((3, 3)),
    ],
)
def test_is_rotation_matrix_rejects_non_rotations(M):
    assert not is_rotation_matrix(M)


def test_is_rotation_matrix_tolerance_is_the_frobenius_residual():
    M = np.diag([1.0, 1.0, 1.0 + 1e-8])  # ||M^T M - I||_F = 2e-8 + 1e-16
    assert is_rotation_matrix(M)  # default tol 1e-6
    assert is_rotation_matrix(M, tol=3e-8)
    assert not is_rotation_matrix(M, tol=1e-8)


def test_is_rotation_matrix_refuses_bad_input():
    with pytest.raises(ValueError, match=r"R: expected shape \(\.\.\., 3, 3\), got \(3, 4\)"):
        is_rotation_matrix(np.zeros((3, 4)))
    with pytest.raises(ValueError, match="R: expected finite values"):
        is_rotation_matrix(np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="tol: expected a finite number > 0, got 0.0"):
        is_rotation_matrix(np.eye(3), tol=0.0)


# ---------------------------------------------------------------------------------------------
# check_rotation_matrix and as_rotation_matrix
# ---------------------------------------------------------------------------------------------


def test_check_rotation_matrix_returns_float64_array():
    R = check_rotation_matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    assert R.dtype == np.float64
    assert_array_equal(R, np.eye(3))
    assert_array_equal(check_rotation_matrix(RANDOM_R), RANDOM_R)
    assert check_rotation_matrix(np.zeros((0, 3, 3))).shape == (0, 3, 3)


@pytest.mark.parametrize("shape", [(3, 4), (4, 4), (3,), (9,), (2, 3, 2)])
def test_check_rotation_matrix_wrong_shape(shape):
    with pytest.raises(ValueError, match=re.escape(f"expected shape (..., 3, 3), got {shape}")):
        check_rotation_matrix(np.zeros(shape))


def test_check_rotation_matrix_non_finite():
    M = np.eye(3)
    M[1, 2] = np.inf
    with pytest.raises(ValueError, match=r"R: expected finite values, got 1 non-finite"):
        check_rotation_matrix(M)


def _reported_residual(message):
    return float(re.search(r"\|\|R\^T R - I\|\|_F = ([0-9.e+-]+)", message).group(1))


@pytest.mark.parametrize(
    "M",
    [
        1.01 * np.eye(3),
        np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        RANDOM_R[2] + 1e-3 * np.random.default_rng(3).normal(size=(3, 3)),
    ],
)
def test_check_rotation_matrix_reports_the_residual(M):
    with pytest.raises(ValueError, match="not|expected a rotation matrix") as info:
        check_rotation_matrix(M)
    message = str(info.value)
    assert message.startswith("R: expected a rotation matrix (R^T R = I)")
    assert_allclose(_reported_residual(message), _frobenius_residual(M), rtol=2e-3)
    assert "tol = 1e-06" in message


def test_check_rotation_matrix_names_the_worst_matrix_of_a_batch():
    batch = np.stack([np.eye(3), 1.001 * np.eye(3), 1.1 * np.eye(3), np.eye(3)])
    with pytest.raises(ValueError, match=r"at index \(2,\)") as info:
        check_rotation_matrix(batch)
    assert_allclose(_reported_residual(str(info.value)), _frobenius_residual(batch[2]), rtol=2e-3)


def test_check_rotation_matrix_reflection():
    with pytest.raises(ValueError, match=r"det R = \+1\), got det R = -1: a reflection"):
        check_rotation_matrix(REFLECTION)
    batch = np.stack([RANDOM_R[:3], -RANDOM_R[3:]])  # shape (2, 3, 3, 3)
    with pytest.raises(ValueError, match=r"a reflection at index \(1, 0\) \(3 of 6\)"):
        check_rotation_matrix(batch)


def test_check_rotation_matrix_tolerance():
    M = RANDOM_R[0] @ np.diag([1.0, 1.0, 1.0 + 1e-5])
    with pytest.raises(ValueError, match="> tol = 1e-06"):
        check_rotation_matrix(M)
    assert_array_equal(check_rotation_matrix(M, tol=1e-4), M)


#: Every conversion that takes a rotation matrix: each validates it with check_rotation_matrix.
MATRIX_CONVERSIONS = (
    sc.matrix_to_rotvec,
    sc.matrix_to_axis_angle,
    sc.matrix_to_quat,
    sc.matrix_to_euler_zyx,
)


@pytest.mark.parametrize("convert", MATRIX_CONVERSIONS, ids=lambda f: f.__name__)
@pytest.mark.parametrize(
    ("M", "says"),
    [
        (np.zeros((3, 4)), r"^R: expected shape \(\.\.\., 3, 3\), got \(3, 4\)$"),
        (np.full((3, 3), np.inf), r"^R: expected finite values, got 9 non-finite"),
        (np.diag([1.0, 1.1, 1.0]), r"^R: .*\|\|R\^T R - I\|\|_F = 0\.21 > tol = 1e-06"),
        (np.diag([-1.0, 1.0, 1.0]), r"^R: .*det R = -1: a reflection"),
    ],
    ids=["shape", "not finite", "not orthogonal", "reflection"],
)
def test_every_matrix_conversion_refuses_a_bad_matrix_by_name(convert, M, says):
    with pytest.raises(ValueError, match=says):
        convert(M)


@pytest.mark.parametrize("convert", MATRIX_CONVERSIONS, ids=lambda f: f.__name__)
def test_every_matrix_conversion_takes_a_tolerance(convert):
    """``tol=`` admits a matrix 1e-5 off; the result is then only as good as the matrix."""
    M = rotz(0.3) @ np.diag([1.0, 1.0, 1.0 + 1e-5])
    with pytest.raises(ValueError, match="> tol = 1e-06"):
        convert(M)
    assert_allclose(np.hstack(convert(M, tol=1e-4)), np.hstack(convert(rotz(0.3))), atol=1e-5)


def test_as_rotation_matrix_names_its_argument():
    with pytest.raises(ValueError, match=r"^T\[\.\.\., :3, :3\]: expected a rotation matrix"):
        as_rotation_matrix(2.0 * np.eye(3), name="T[..., :3, :3]")
    with pytest.raises(ValueError, match=r"^poses: expected shape"):
        as_rotation_matrix(np.eye(4), name="poses")


def test_validation_leaves_the_input_alone():
    M = RANDOM_R.copy()
    check_rotation_matrix(M)
    is_rotation_matrix(M)
    project_to_rotation(M)
    assert_array_equal(M, RANDOM_R)


# ---------------------------------------------------------------------------------------------
# project_to_rotation
# ---------------------------------------------------------------------------------------------


def test_project_to_rotation_returns_a_rotation_unchanged():
    assert_allclose(project_to_rotation(RANDOM_R), RANDOM_R, rtol=0, atol=1e-15)


def test_project_to_rotation_is_the_polar_factor(rng):
    M = RANDOM_R + 1e-2 * rng.normal(size=RANDOM_R.shape)
    P = project_to_rotation(M)
    assert_array_equal(is_rotation_matrix(P, tol=1e-14), True)
    for m, p in zip(M, P, strict=True):
        U, _ = polar(m)  # scipy's polar factor; these M are near rotations, det U = +1
        assert_allclose(p, U, rtol=0, atol=1e-14)


def test_project_to_rotation_is_nearest_in_frobenius_norm(rng):
    M = rng.normal(size=(3, 3))
    P = project_to_rotation(M)
    nearby = Rotation.from_rotvec(1e-3 * rng.normal(size=(200, 3))).as_matrix() @ P
    assert np.all(np.linalg.norm(nearby - M, axis=(1, 2)) >= np.linalg.norm(P - M))


def test_project_to_rotation_turns_reflections_into_rotations():
    P = project_to_rotation(np.stack([REFLECTION, -np.eye(3), -RANDOM_R[0]]))
    assert_allclose(np.linalg.det(P), 1.0, rtol=0, atol=1e-15)
    # nearest rotation to diag(1, 1, -1): flip the smallest singular direction -> identity-like
    assert_allclose(np.abs(np.diag(P[0])), 1.0, atol=1e-15)


def test_project_to_rotation_polishes_orthogonality(rng):
    M = RANDOM_R @ (np.eye(3) + 1e-6 * rng.normal(size=(3, 3)))
    P = project_to_rotation(M)
    gram = np.einsum("nij,nkj->nik", P, P) - np.eye(3)
    assert np.abs(gram).max() <= 1e-15
    assert np.abs(np.linalg.det(P) - 1.0).max() <= 1e-15


def test_project_to_rotation_refuses_bad_input():
    with pytest.raises(ValueError, match=r"M: expected shape \(\.\.\., 3, 3\), got \(2, 2\)"):
        project_to_rotation(np.eye(2))
    with pytest.raises(ValueError, match="M: expected finite values"):
        project_to_rotation(np.full((3, 3), np.nan))


def test_rotation_residual_is_the_frobenius_norm_and_the_determinant():
    rng = np.random.default_rng(11)
    M = rng.normal(size=(5, 3, 3))
    residual, det = sc.rotation_residual(M)
    expected = np.linalg.norm(np.swapaxes(M, -1, -2) @ M - np.eye(3), axis=(-2, -1))
    np.testing.assert_allclose(residual, expected, rtol=1e-13)
    np.testing.assert_allclose(det, np.linalg.det(M), rtol=1e-13)
    residual, det = sc.rotation_residual(sc.rotz(0.3))
    assert residual < 1e-15 and abs(det - 1.0) < 1e-15 and np.ndim(residual) == 0
    residual, det = sc.rotation_residual(np.diag([1.0, 1.0, -1.0]))
    assert residual == 0.0 and det == -1.0


def test_rotation_residual_refuses_bad_input():
    with pytest.raises(ValueError, match=r"R: expected shape \(\.\.\., 3, 3\), got \(3,\)"):
        sc.rotation_residual(np.zeros(3))
    with pytest.raises(ValueError, match=r"R: expected finite values, got 1 non-finite"):
        sc.rotation_residual(np.diag([1.0, np.nan, 1.0]))


@pytest.mark.parametrize(
    "call",
    [
        lambda z: sc.rotvec_to_matrix(z),
        lambda z: sc.check_rotation_matrix(np.diag(z)),
        lambda z: sc.quat_to_matrix(np.append(z, 1.0)),
        lambda z: sc.rotx(z[0]),
        lambda z: sc.euler_zyx_to_matrix(*z),
    ],
)
def test_complex_input_is_refused_not_cut_to_its_real_part(call):
    z = np.array([1 + 2j, 0, 0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no ComplexWarning: a ValueError before any conversion
        with pytest.raises(
            ValueError,
            match=r"expected real numbers, got complex128 values "
            r"\(largest \|imaginary part\| 2\)",
        ):
            call(z)
