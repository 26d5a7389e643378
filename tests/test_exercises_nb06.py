"""Notebook 06's checks: each catalogued mistake, written as a student would, gets its diagnosis.

The reference solutions and the placeholders are tested for every notebook in
``tests/test_exercises.py``; here the wrong answers (and a right answer in another style).
"""

import numpy as np
import pytest
from exercise_helpers import assert_correct, assert_wrong, line
from exercise_languages import in_every_language  # noqa: F401 (autouse: one verdict in zh)
from scipy.linalg import cho_factor, cho_solve, solve_triangular

import slamcourse as sc
import slamcourse.exercises.nb06
from slamcourse.exercises import run_check


def quat_matrix(q):
    """The unit-quaternion formula, q = [w, x, y, z] used as given."""
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def unit(q):
    return np.asarray(q, dtype=float) / np.linalg.norm(q)


# --- 06.2 views or copies ---------------------------------------------------------------------


def test_views_right_answer_also_with_numpy_bools():
    assert_correct("06.2", (True, False, True, False))
    assert_correct("06.2", [np.True_, np.False_, np.True_, np.False_])


def test_views_everything_a_copy():
    assert_wrong("06.2", (False, False, False, False), "no statement changes A", "views")


def test_views_everything_a_view():
    assert_wrong("06.2", (True, True, True, True), "every statement changes A", "copy")


@pytest.mark.parametrize(
    ("answer", "fragment"),
    [
        ((False, False, True, False), "(1) a basic slice"),
        ((True, True, True, False), "(2) indexing with a list"),
        ((True, False, False, False), "(3) A.T is a view"),
        ((True, False, True, True), "(4) A[[0, 1]] is a copy"),
    ],
)
def test_views_each_statement_has_its_own_diagnosis(answer, fragment):
    assert_wrong("06.2", answer, fragment)


def test_views_wrong_form_and_placeholders():
    assert_wrong("06.2", "TFTF", "four booleans")
    assert_wrong("06.2", (1, 0, 1, 0), "four booleans")
    assert line("06.2", (True, ..., True, False)).startswith("Exercise 06.2: not attempted yet")


# --- 06.3 a batch of transforms ----------------------------------------------------------------


def make_transforms(R, t, corner=1.0, t_as_row=False, transpose=False):
    """06.3 built from blocks, as a student may; each keyword makes one classic mistake."""
    n = len(R)
    rotation = np.swapaxes(R, -1, -2) if transpose else R
    column, row = t[:, :, None], np.zeros((n, 1, 3))
    if t_as_row:
        column, row = np.zeros((n, 3, 1)), t[:, None, :]
    top = np.concatenate([rotation, column], axis=2)
    bottom = np.concatenate([row, np.full((n, 1, 1), corner)], axis=2)
    return np.concatenate([top, bottom], axis=1)


def test_transforms_right_also_by_slices():
    assert_correct("06.3", make_transforms)

    def sliced(R, t):
        T = np.zeros((len(R), 4, 4))
        T[:, :3, :3] = R
        T[:, :3, 3] = t
        T[:, 3, 3] = 1.0
        return T

    assert_correct("06.3", sliced)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"corner": 0.0}, "no homogeneous 1"),
        ({"t_as_row": True}, "t in the bottom row"),
        ({"transpose": True}, "R transposed"),
    ],
)
def test_transforms_mistakes(kwargs, name):
    line = run_check("06.3", lambda R, t: make_transforms(R, t, **kwargs))
    assert line.mistake == name, line


def test_transforms_one_pose_only_and_library():
    assert_wrong("06.3", lambda R, t: make_transforms(R[:1], t[:1])[0], "shape (5, 4, 4)")
    assert run_check("06.3", sc.make_transform).mistake == "library shortcut"


# --- 06.1 solve with Cholesky -----------------------------------------------------------------


def test_cholesky_with_cho_solve_is_a_library_shortcut():
    line = run_check("06.1", lambda A, b: cho_solve(cho_factor(A), b))
    assert line.mistake == "library shortcut", line


def test_cholesky_forward_substitution_only():
    def solve_cholesky(A, b):
        L = np.linalg.cholesky(A)
        return solve_triangular(L, b, lower=True)

    assert_wrong("06.1", solve_cholesky, "second triangular solve", "is missing")


def test_cholesky_l_twice():
    def solve_cholesky(A, b):
        L = np.linalg.cholesky(A)
        y = solve_triangular(L, b, lower=True)
        return solve_triangular(L, y, lower=True)

    assert_wrong("06.1", solve_cholesky, "used L again")


def test_cholesky_second_solve_lower_true():
    def solve_cholesky(A, b):
        L = np.linalg.cholesky(A)
        y = solve_triangular(L, b, lower=True)
        return solve_triangular(L.T, y, lower=True)

    assert_wrong("06.1", solve_cholesky, "lower triangle of L^T")


def test_cholesky_first_solve_without_lower():
    def solve_cholesky(A, b):
        L = np.linalg.cholesky(A)
        y = solve_triangular(L, b)
        return solve_triangular(L.T, y)

    assert_wrong("06.1", solve_cholesky, "upper triangle of L", "lower=True")


def test_cholesky_lu_does_not_refuse_the_indefinite_matrix():
    def solve_by_eigenvectors(A, b):  # any symmetric non-singular A, no refusal
        w, V = np.linalg.eigh(A)
        return V @ ((V.T @ b) / w)

    line = run_check("06.1", solve_by_eigenvectors)
    assert line.mistake == "not refused", line
    assert "instead of raising LinAlgError" in line and "LU" in line, line


def general_solvers():
    """Solves of A x = b that a student might write instead of the two triangular ones."""
    import scipy.linalg

    def triangular_by_solve(A, b):
        L = np.linalg.cholesky(A)
        return np.linalg.solve(L.T, np.linalg.solve(L, b))

    return {
        "np.linalg.solve": lambda A, b: np.linalg.solve(A, b),
        "np.linalg.solve for the triangular steps": triangular_by_solve,
        "np.linalg.lstsq": lambda A, b: np.linalg.lstsq(A, b, rcond=None)[0],
        "np.linalg.pinv": lambda A, b: np.linalg.pinv(A) @ b,
        "np.linalg.inv": lambda A, b: np.linalg.inv(A) @ b,
        "scipy.linalg.solve": lambda A, b: scipy.linalg.solve(A, b, assume_a="pos"),
        "scipy.linalg.lu_solve": lambda A, b: scipy.linalg.lu_solve(scipy.linalg.lu_factor(A), b),
        "scipy.linalg.inv": lambda A, b: scipy.linalg.inv(A) @ b,
        "scipy.linalg.cho_solve": lambda A, b: scipy.linalg.cho_solve(
            scipy.linalg.cho_factor(A), b
        ),
    }


@pytest.mark.parametrize("name", list(general_solvers()))
def test_cholesky_every_general_solver_is_a_shortcut(name):
    line = run_check("06.1", general_solvers()[name])
    assert line.mistake == "library shortcut", line


def test_cholesky_error_swallowed():
    def solve_cholesky(A, b):
        try:
            L = np.linalg.cholesky(A)
            return solve_triangular(L.T, solve_triangular(L, b, lower=True))
        except np.linalg.LinAlgError:
            return np.zeros_like(b)

    assert_wrong("06.1", solve_cholesky, "instead of raising LinAlgError")


def test_cholesky_other_exception_is_reported():
    def solve_cholesky(A, b):
        return np.linalg.cholesky(A) @ np.append(b, 0.0)  # one entry too many

    assert_wrong("06.1", solve_cholesky, "raised ValueError")


# --- 06.4 two robots --------------------------------------------------------------------------


def test_two_robots_with_slamcourse_is_a_library_shortcut():
    def point_in_robot2(q1, t1, q2, t2, p1):
        T_1w = sc.make_transform(sc.quat_to_matrix(q1), t1)
        T_2w = sc.make_transform(sc.quat_to_matrix(q2), t2)
        return sc.transform_points(T_2w @ sc.transform_inverse(T_1w), p1)

    assert run_check("06.4", point_in_robot2).mistake == "library shortcut"


def test_views_explained_only_once_answered():
    assert run_check("06.2", ...).reveal is None
    assert "A[1, 0]" in run_check("06.2", (True, True, True, True)).reveal


def test_two_robots_scalar_last():
    def point_in_robot2(q1, t1, q2, t2, p1):
        def rotation(q):
            x, y, z, w = unit(q)
            return quat_matrix([w, x, y, z])

        return rotation(q2) @ (rotation(q1).T @ (p1 - t1)) + t2

    assert_wrong("06.4", point_in_robot2, "[x, y, z, w]")


def test_two_robots_not_normalised():
    def point_in_robot2(q1, t1, q2, t2, p1):
        return quat_matrix(q2) @ (quat_matrix(q1).T @ (p1 - t1)) + t2

    assert_wrong("06.4", point_in_robot2, "without normalising")


def test_two_robots_not_normalised_general_inverse():
    def point_in_robot2(q1, t1, q2, t2, p1):
        T1 = np.eye(4)
        T1[:3, :3], T1[:3, 3] = quat_matrix(q1), t1
        T2 = np.eye(4)
        T2[:3, :3], T2[:3, 3] = quat_matrix(q2), t2
        A = T1[:3, :3]  # the inverse of the 3 x 3 block by its adjugate
        A_inv = np.array(
            [np.cross(A[1], A[2]), np.cross(A[2], A[0]), np.cross(A[0], A[1])]
        ).T / np.linalg.det(A)
        return T2[:3, :3] @ (A_inv @ (p1 - t1)) + t2

    assert_wrong("06.4", point_in_robot2, "without normalising", "the inverse was right")


def test_two_robots_library_inverse_is_refused():
    def point_in_robot2(q1, t1, q2, t2, p1):
        R1, R2 = quat_matrix(unit(q1)), quat_matrix(unit(q2))
        return R2 @ np.linalg.solve(R1, p1 - t1) + t2

    assert run_check("06.4", point_in_robot2).mistake == "library shortcut"


def test_two_robots_inverted_poses():
    def point_in_robot2(q1, t1, q2, t2, p1):
        R1, R2 = quat_matrix(unit(q1)), quat_matrix(unit(q2))
        return R2.T @ (R1 @ p1 + t1 - t2)

    assert_wrong("06.4", point_in_robot2, "T_world_robot")


def test_two_robots_inverse_translation_not_rotated():
    def point_in_robot2(q1, t1, q2, t2, p1):
        R1, R2 = quat_matrix(unit(q1)), quat_matrix(unit(q2))
        return R2 @ (R1.T @ p1 - t1) + t2

    assert_wrong("06.4", point_in_robot2, "-R1^T t1")


def test_two_robots_world_point():
    def point_in_robot2(q1, t1, q2, t2, p1):
        return quat_matrix(unit(q1)).T @ (p1 - t1)

    assert_wrong("06.4", point_in_robot2, "world coordinates")


def test_two_robots_the_way_back():
    def point_in_robot2(q1, t1, q2, t2, p1):
        R1, R2 = quat_matrix(unit(q1)), quat_matrix(unit(q2))
        return R1 @ (R2.T @ (p1 - t2)) + t1

    assert_wrong("06.4", point_in_robot2, "from robot 2 to robot 1")


def test_two_robots_wrong_shape():
    def point_in_robot2(q1, t1, q2, t2, p1):
        return np.append(quat_matrix(unit(q2)) @ (quat_matrix(unit(q1)).T @ (p1 - t1)) + t2, 1.0)

    assert_wrong("06.4", point_in_robot2, "shape (3,)")


# --- 06.5 relative pose -----------------------------------------------------------------------


def inverse(T):
    """T^{-1} of a rigid transform, written out: [[R^T, -R^T t], [0, 1]]."""
    T_inv = np.eye(4)
    T_inv[:3, :3] = T[:3, :3].T
    T_inv[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return T_inv


def test_relative_pose_right_answer_from_the_blocks():
    def relative_pose(T_wa, T_wb):
        T = np.eye(4)
        T[:3, :3] = T_wa[:3, :3].T @ T_wb[:3, :3]
        T[:3, 3] = T_wa[:3, :3].T @ (T_wb[:3, 3] - T_wa[:3, 3])
        return T

    assert_correct("06.5", relative_pose)
    assert_correct("06.5", lambda T_wa, T_wb: inverse(T_wa) @ T_wb)


@pytest.mark.parametrize(
    ("relative_pose", "fragment"),
    [
        (lambda T_wa, T_wb: inverse(T_wb) @ T_wa, "T_ba"),
        (lambda T_wa, T_wb: T_wb @ inverse(T_wa), "expressed in the world frame"),
        (lambda T_wa, T_wb: T_wa @ inverse(T_wb), "wrong order"),
        (lambda T_wa, T_wb: T_wa.T @ T_wb, "transposed the whole 4 x 4"),
        (lambda T_wa, T_wb: T_wb - T_wa, "subtracted"),
    ],
    ids=["T_ba", "world-frame motion", "reversed product", "transpose", "difference"],
)
def test_relative_pose_mistakes(relative_pose, fragment):
    assert_wrong("06.5", relative_pose, fragment)


def test_relative_pose_translation_not_rotated():
    def relative_pose(T_wa, T_wb):
        T = np.eye(4)
        T[:3, :3] = T_wa[:3, :3].T @ T_wb[:3, :3]
        T[:3, 3] = T_wa[:3, :3].T @ T_wb[:3, 3] - T_wa[:3, 3]
        return T

    assert run_check("06.5", relative_pose).mistake == "t_wa not rotated"


def test_relative_pose_library_inverse_is_refused():
    for shortcut in (
        lambda T_wa, T_wb: np.linalg.inv(T_wa) @ T_wb,
        lambda T_wa, T_wb: sc.transform_inverse(T_wa) @ T_wb,
    ):
        assert run_check("06.5", shortcut).mistake == "library shortcut"


# --- 06.6 rotation travelled ------------------------------------------------------------------


def test_rotation_travelled_right_answer_with_clipped_arccos():
    def rotation_travelled(poses):
        total = 0.0
        for i in range(len(poses) - 1):
            step = poses[i, :3, :3].T @ poses[i + 1, :3, :3]
            total += np.arccos(np.clip((np.trace(step) - 1) / 2, -1.0, 1.0))
        return total

    assert_correct("06.6", rotation_travelled)


def test_rotation_travelled_arccos_without_clipping():
    def rotation_travelled(poses):
        total = 0.0
        for i in range(len(poses) - 1):
            step = poses[i, :3, :3].T @ poses[i + 1, :3, :3]
            total += np.arccos((np.trace(step) - 1) / 2)
        return total

    assert_wrong("06.6", rotation_travelled, "nan", "clip")


def test_rotation_travelled_net_rotation():
    def rotation_travelled(poses):
        return np.linalg.norm(sc.matrix_to_rotvec(poses[0, :3, :3].T @ poses[-1, :3, :3]))

    assert_wrong("06.6", rotation_travelled, "net rotation")


def test_rotation_travelled_differences_of_own_angles():
    def rotation_travelled(poses):
        angles = [np.linalg.norm(sc.matrix_to_rotvec(T[:3, :3])) for T in poses]
        return np.abs(np.diff(angles)).sum()

    assert_wrong("06.6", rotation_travelled, "each pose's own angle")


def test_rotation_travelled_yaw_changes():
    def rotation_travelled(poses):
        yaw, _, _ = sc.matrix_to_euler_zyx(poses[:, :3, :3])
        return np.abs(np.diff(yaw)).sum()

    assert_wrong("06.6", rotation_travelled, "yaw")


def test_rotation_travelled_degrees():
    def rotation_travelled(poses):
        R = poses[:, :3, :3]
        steps = np.swapaxes(R[:-1], -1, -2) @ R[1:]
        return np.degrees(np.linalg.norm(sc.matrix_to_rotvec(steps), axis=-1).sum())

    assert_wrong("06.6", rotation_travelled, "degrees")


def test_rotation_travelled_per_step_list():
    def rotation_travelled(poses):
        R = poses[:, :3, :3]
        return np.linalg.norm(sc.matrix_to_rotvec(np.swapaxes(R[:-1], -1, -2) @ R[1:]), axis=-1)

    assert_wrong("06.6", rotation_travelled, "shape ()")


def test_transforms_with_a_loop_over_the_poses_is_refused():
    def make_transforms(R, t):
        T = np.zeros((len(R), 4, 4))
        for i in range(len(R)):
            T[i, :3, :3], T[i, :3, 3], T[i, 3, 3] = R[i], t[i], 1.0
        return T

    def with_comprehension(R, t):
        return np.array(
            [
                np.block([[Ri, ti[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]])
                for Ri, ti in zip(R, t, strict=True)
            ]
        ).reshape(len(R), 4, 4)

    for student in (make_transforms, with_comprehension):
        line = run_check("06.3", student)
        assert line.mistake == "loop", line


@pytest.mark.parametrize("name", ["lstsq", "lu_solve", "tensorinv"])
def test_relative_pose_every_library_inverse_is_refused(name):
    import scipy.linalg

    def relative_pose(T_wa, T_wb):
        if name == "lstsq":
            return np.linalg.lstsq(T_wa, T_wb, rcond=None)[0]
        if name == "lu_solve":
            return scipy.linalg.lu_solve(scipy.linalg.lu_factor(T_wa), T_wb)
        return np.linalg.tensorinv(T_wa, ind=1) @ T_wb

    assert run_check("06.5", relative_pose).mistake == "library shortcut"


def test_transforms_loop_found_also_without_source():
    """A function made by exec (as the grader's tests do) has no source: its bytecode decides."""
    namespace = {"np": np}
    exec(
        compile(
            "def with_while(R, t):\n"
            "    T = np.zeros((len(R), 4, 4))\n"
            "    i = 0\n"
            "    while i < len(R):\n"
            "        T[i, :3, :3], T[i, :3, 3], T[i, 3, 3] = R[i], t[i], 1.0\n"
            "        i += 1\n"
            "    return T\n"
            "def blocks(R, t):\n"
            "    T = np.zeros((len(R), 4, 4))\n"
            "    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R, t, 1.0\n"
            "    return T\n",
            "<answer cell>",
            "exec",
        ),
        namespace,
    )
    assert run_check("06.3", namespace["with_while"]).mistake == "loop"
    assert run_check("06.3", namespace["blocks"]).status == "correct"
