r"""Checks of notebook 06, the Eigen practice done in numpy.

- 06.1 (implement) ``solve_cholesky(A, b)`` (book exercise 6); catches the missing back
  substitution, ``L`` instead of ``L^T``, a triangular solve that reads the wrong triangle, and
  an LU / inverse solve that does not refuse an indefinite matrix.
- 06.2 (predict) which of four statements change ``A``: views (basic slices, ``.T``) vs copies
  (fancy indexing); catches "everything is a copy", "everything is a view" and each statement.
- 06.3 (implement) ``make_transforms(R, t)``: a batch of 4 x 4 transforms assembled from
  blocks; catches the missing homogeneous 1, ``t`` in the bottom row, transposed rotations and
  ``sc.make_transform``.
- 06.4 (implement) ``point_in_robot2(q1, t1, q2, t2, p1)``: the two-robot problem of the book's
  §3.6.2; catches quaternions read ``[x, y, z, w]``, no normalisation, inverted poses, the
  inverse without ``R^T`` on the translation, the world point, the way back (2 -> 1).
- 06.5 (implement) ``relative_pose(T_wa, T_wb)`` = ``T_ab``, from the blocks (no library
  inverse); catches ``T_ba``, the product in the wrong order, ``T^T`` for ``T^{-1}``, the
  difference of matrices and ``t_wa`` not rotated.
- 06.6 (implement) ``rotation_travelled(poses)``: the summed angle between consecutive
  orientations; catches the net rotation, differences of absolute angles, summed yaw changes,
  degrees, and ``arccos`` without clipping.
"""

from __future__ import annotations

import dis
import functools

import numpy as np

import slamcourse as sc

from ._diagnosis import Mistake, as_result_array, diagnose
from ._framework import (
    NotYetRight,
    call,
    exercise,
    fmt,
    parts_of,
    require_attempt,
    require_no_loop,
)
from ._language import say
from ._shortcuts import INVERSES

# --- 06.2 -------------------------------------------------------------------------------------

#: The four statements of 06.2 (each run on a fresh ``A = np.zeros((4, 4))``) and whether they
#: change ``A``.
VIEW_STATEMENTS = (
    ("B = A[:2, :2]; B += 1", True),
    ("C = A[[0, 1], :2]; C += 1", False),
    ("D = A.T; D[0, 1] = 5", True),
    ("A[[0, 1]][:, :2] = 9", False),
)


def view_why(number: int):
    """What to say of statement ``number`` (1 to 4) of 06.2 to someone who predicted the
    opposite, in the language of the checks. The explanation of 06.2 (its ``reveal``) is the four
    in order (``tests/test_exercises_nb06.py`` keeps the two in step)."""
    return (
        lambda: say(
            "(1) a basic slice A[:2, :2] is a view: B shares A's memory, so B += 1 writes into A"
        ),
        lambda: say(
            "(2) indexing with a list, A[[0, 1], :2], is fancy indexing and always makes "
            "a copy: C += 1 leaves A alone"
        ),
        lambda: say("(3) A.T is a view with swapped strides, not a copy: D[0, 1] = 5 sets A[1, 0]"),
        lambda: say(
            "(4) A[[0, 1]] is a copy (fancy indexing), and the assignment fills that "
            "temporary copy, which is then thrown away: A is unchanged (write "
            "A[:2, :2] = 9 or A[np.ix_([0, 1], [0, 1])] = 9)"
        ),
    )[number - 1]()


@exercise(
    "06.2",
    kind="predict",
    todo="set changes_A = (True or False for each of the four statements)",
    verified="basic slices and .T are views that write into A; fancy indexing copies, also "
    "on the left of a chained assignment",
    hints=(
        "Which kinds of indexing give a view of A, and which a copy?",
        "Basic slices and the transpose share A's memory; indexing with a list of "
        "indices (fancy indexing) makes a new array",
        "a chained assignment A[...][...] = x writes into what the first indexing "
        "returned: into A only if that was a view (np.shares_memory tells)",
    ),
    reveal="What happens: (1) a basic slice A[:2, :2] is a view: B shares A's memory, so "
    "B += 1 writes into A; (2) indexing with a list, A[[0, 1], :2], is fancy "
    "indexing and always makes a copy: C += 1 leaves A alone; (3) A.T is a view "
    "with swapped strides, not a copy: D[0, 1] = 5 sets A[1, 0]; (4) A[[0, 1]] is a "
    "copy (fancy indexing), and the assignment fills that temporary copy, which is "
    "then thrown away: A is unchanged (write A[:2, :2] = 9 or A[np.ix_([0, 1], "
    "[0, 1])] = 9).",
)
def _check_views(answer):
    require_attempt(answer, parts=True)
    predictions = parts_of(
        answer,
        len(VIEW_STATEMENTS),
        say("expected four booleans, e.g. (True, True, False, True)"),
        say("changes_A = (True, False, ...), one per statement"),
        each=(bool, np.bool_),
    )
    expected = tuple(changes for _, changes in VIEW_STATEMENTS)
    given = tuple(bool(a) for a in predictions)
    if given == expected:
        return
    if not any(given):
        raise NotYetRight(
            say(
                "you predicted that no statement changes A: but basic slices (A[:2, "
                ":2]) and the transpose A.T are views that share A's memory"
            ),
            say("only fancy indexing (lists or arrays of indices) copies"),
        )
    if all(given):
        raise NotYetRight(
            say(
                "you predicted that every statement changes A: but indexing with a "
                "list of indices (fancy indexing) always makes a copy"
            ),
            say("basic slices are views; A[[0, 1]] is a new array"),
        )
    wrong = [
        view_why(number)
        for number, ((_, right), g) in enumerate(zip(VIEW_STATEMENTS, given, strict=True), start=1)
        if g != right
    ]
    raise NotYetRight(
        functools.reduce(lambda a, b: say("{earlier}; {later}", earlier=a, later=b), wrong)
    )


# --- 06.3 -------------------------------------------------------------------------------------


def _transforms(R, t, rotation_block=None, translation_row=False, corner=1.0):
    """``(N, 4, 4)`` transforms from ``R`` and ``t``; the keywords build the wrong variants."""
    T = np.zeros((len(R), 4, 4))
    T[:, :3, :3] = R if rotation_block is None else rotation_block
    if translation_row:
        T[:, 3, :3] = t
    else:
        T[:, :3, 3] = t
    T[:, 3, 3] = corner
    return T


def _transform_cases():
    """(where, R, t) of 06.3: five random poses, a single one, and a batch of none."""
    rng = np.random.default_rng(62)
    R = sc.rotvec_to_matrix(rng.normal(size=(5, 3)))
    t = rng.normal(size=(5, 3))
    return (
        (say("for a batch of 5 poses"), R, t),
        (say("for a batch of 1 pose"), R[:1], t[:1]),
        (say("for an empty batch (0 poses)"), R[:0], t[:0]),
    )


def _loop_opcodes(code) -> list[str]:
    """The loop instructions (``FOR_ITER``, a backward jump) of ``code`` and its nested code."""
    found = [
        ins.opname
        for ins in dis.get_instructions(code)
        if ins.opname == "FOR_ITER" or "BACKWARD" in ins.opname
    ]
    for const in code.co_consts:
        if hasattr(const, "co_code"):
            found += _loop_opcodes(const)
    return found


def _require_no_loop(fn, name: str) -> None:
    """:func:`require_no_loop`; where the source cannot be read (a function made by ``exec``,
    as a grader may), the compiled function's loop instructions decide instead."""
    try:
        require_no_loop(fn, name)
    except NotYetRight as refused:
        code = getattr(fn, "__code__", None)
        if refused.mistake != "source unavailable" or code is None:
            raise
        if _loop_opcodes(code):
            raise NotYetRight(
                say("{name} uses a Python loop: the task asks for it without one", name=name),
                say(
                    "let numpy work on whole arrays at once: arithmetic, slicing and "
                    "broadcasting act on every row"
                ),
                "loop",
            ) from None


@exercise(
    "06.3",
    kind="implement",
    function="make_transforms",
    todo="write the body of make_transforms(R, t) and run the check again",
    verified="make_transforms builds [[R_i, t_i], [0, 1]] for every pose of a batch (5, 1 "
    "and 0 poses) from blocks, without a Python loop",
    hints=(
        "Start from one array that already has the shape of the whole batch",
        "Slices with a leading ':' address the same block of every transform at once",
        "T_i = [[R_i, t_i], [0, 0, 0, 1]]: the rotation in rows and columns 0-2, the "
        "translation in column 3 of rows 0-2, and 1 in the corner",
    ),
    forbidden=("slamcourse.make_transform", "scipy.spatial.transform.RigidTransform"),
)
def _check_make_transforms(fn):
    for where, R, t in _transform_cases():
        got = as_result_array(
            call(fn, R, t), (len(R), 4, 4), say("make_transforms(R, t) {where}", where=where)
        )
        mistakes = [
            Mistake(
                _transforms(R, t, corner=0.0),
                say(
                    "the bottom-right entry is 0: a homogeneous transform has [0, 0, "
                    "0, 1] as its last row, or points lose their 1"
                ),
                say("the last row of a homogeneous transform is [0, 0, 0, 1]"),
                "no homogeneous 1",
            ),
            Mistake(
                _transforms(R, t, translation_row=True),
                say("t is in the bottom row: it is the last column, T p = R p + t"),
                say("the translation is the last column of the first three rows"),
                "t in the bottom row",
            ),
            Mistake(
                _transforms(R, t, rotation_block=np.swapaxes(R, -1, -2)),
                say(
                    "the rotation blocks are transposed: R.T of a batch swaps the "
                    "batch axis too, and the block wants R itself"
                ),
                say("the rotation block of each transform is R_i itself"),
                "R transposed",
            ),
        ]
        diagnose(got, sc.make_transform(R, t), mistakes, where, case_first=True)
    _require_no_loop(fn, "make_transforms")


# --- 06.1 -------------------------------------------------------------------------------------


def _spd(n, condition, rng):
    """A random symmetric positive definite n x n matrix with the given condition number."""
    Q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    return (Q * np.geomspace(1.0, 1.0 / condition, n)) @ Q.T


def _cholesky_cases():
    """(A, b) of 06.1: a 1 x 1, a diagonal, a random 5 x 5, the book's 50 x 50 ``M M^T`` and an
    ill-conditioned 8 x 8 (condition number 1e6)."""
    rng = np.random.default_rng(63)
    M = rng.uniform(-1.0, 1.0, (50, 50))
    cases = [
        (np.array([[4.0]]), np.array([2.0])),
        (np.diag([1.0, 4.0, 9.0]), np.array([1.0, 2.0, 3.0])),
        (_spd(5, 10.0, rng), rng.normal(size=5)),
        (M @ M.T, rng.uniform(-1.0, 1.0, 50)),
        (_spd(8, 1e6, rng), rng.normal(size=8)),
    ]
    return cases


#: A symmetric matrix that is not positive definite (eigenvalues 3 and -1): Cholesky must refuse
#: it; LU (np.linalg.solve) happily solves it.
INDEFINITE = np.array([[1.0, 2.0], [2.0, 1.0]])


def _triangular(L, b, lower):
    """Solve ``L y = b`` reading only the ``lower`` (or upper) triangle of ``L``, as
    ``scipy.linalg.solve_triangular(L, b, lower=lower)`` does."""
    return np.linalg.solve(np.tril(L) if lower else np.triu(L), b)


def _cholesky_mistakes(A, b):
    L = np.linalg.cholesky(A)
    y = _triangular(L, b, lower=True)
    return [
        Mistake(
            y,
            say("you returned y of L y = b: the second triangular solve, L^T x = y, is missing"),
            say("after L y = b comes L^T x = y"),
        ),
        Mistake(
            _triangular(L, y, lower=True),
            say("your second solve used L again: A = L L^T, so after L y = b comes L^T x = y"),
            say("the second system has L^T, which is upper triangular"),
        ),
        Mistake(
            _triangular(L.T, y, lower=True),
            say(
                "your second solve read the lower triangle of L^T, which is only its diagonal: "
                "L^T is upper triangular"
            ),
            say("L^T is upper triangular: the solver must read its upper triangle"),
        ),
        Mistake(
            _triangular(L.T, _triangular(L, b, lower=False), lower=False),
            say(
                "your first solve read the upper triangle of L, which is only its diagonal: "
                "np.linalg.cholesky returns the lower factor, and solve_triangular assumes "
                "upper unless told lower=True"
            ),
            say("L is lower triangular: tell the solver so"),
        ),
    ]


def _refuses(fn, A, b):
    """``"refused"`` if ``fn(A, b)`` raises LinAlgError, else what it returns."""
    try:
        return fn(A, b)
    except np.linalg.LinAlgError:
        return "refused"


@exercise(
    "06.1",
    kind="implement",
    function="solve_cholesky",
    todo="write the body of solve_cholesky(A, b) and run the check again",
    verified="solve_cholesky solves A x = b for 1 x 1 up to 50 x 50 symmetric positive "
    "definite A (also with condition number 1e6) and raises LinAlgError for an "
    "indefinite matrix",
    hints=(
        "A = L L^T turns one linear system into two triangular ones",
        "First solve with L (forward substitution), then with L^T (back substitution); "
        "a triangular solver must be told which triangle it reads",
        "L y = b, then L^T x = y; np.linalg.cholesky raises LinAlgError when A is not "
        "positive definite",
    ),
    forbidden=(
        *INVERSES,
        "scipy.linalg.cho_solve_banded",
        "scipy.linalg.solveh_banded",
        "scipy.linalg.solve_banded",
        "scipy.linalg.lu",
        "scipy.linalg.ldl",
        "scipy.sparse.linalg.spsolve_triangular",
    ),
)
def _check_solve_cholesky(fn):
    for A, b in _cholesky_cases():
        n = len(b)
        where = say(
            "for a {n} x {n} A (condition number about 1e{exponent:.0f})",
            n=n,
            exponent=np.log10(np.linalg.cond(A)),
        )
        got = as_result_array(
            call(fn, A, b), (n,), say("solve_cholesky(A, b) {where}", where=where)
        )
        expected = np.linalg.solve(A, b)
        # a backward-stable solve is accurate to about cond(A) * 1e-16 relative
        tol = 1e-12 * np.linalg.cond(A) * max(1.0, np.abs(expected).max())
        diagnose(got, expected, _cholesky_mistakes(A, b), where, tol=tol)
    result = call(_refuses, fn, INDEFINITE, np.array([1.0, 0.0]))
    if not (isinstance(result, str) and result == "refused"):
        raise NotYetRight(
            say(
                "for the indefinite A = {A} (eigenvalues 3 and -1) your function "
                "returned {got} instead of raising LinAlgError: Cholesky exists "
                "only for positive definite matrices, so your solve is not a "
                "Cholesky one (it works like LU or the inverse)",
                A=fmt(INDEFINITE),
                got=fmt(result),
            ),
            say(
                "let the Cholesky factorisation raise LinAlgError for a matrix that "
                "is not positive definite, and do not catch it"
            ),
            "not refused",
        )


# --- 06.4 -------------------------------------------------------------------------------------

#: The syllabus's data: poses T_robot_world of two robots (quaternions [w, x, y, z], not unit),
#: and a point seen by robot 1. The first case of 06.4.
TWO_ROBOTS = (
    np.array([0.35, 0.2, 0.3, 0.1]),
    np.array([0.3, 0.1, 0.1]),
    np.array([-0.5, 0.4, -0.1, 0.2]),
    np.array([-0.1, 0.5, 0.3]),
    np.array([0.5, 0.0, 0.2]),
)


def _unit_formula(q):
    """What the unit-quaternion matrix formula gives for ``q`` as it is (right only if |q| = 1).

    Its entries (``1 - 2 (y^2 + z^2)``, ``2 (x y - w z)``, ...) are 1 or 0 plus a quadratic in
    q, so for ``q = s u`` with ``u`` a unit quaternion they are ``s^2 R(u) + (1 - s^2) I``: a
    rotation scaled by ``|q|^2``, plus a multiple of the identity.
    """
    norm_squared = np.dot(q, q)
    return norm_squared * sc.quat_to_matrix(q) + (1.0 - norm_squared) * np.eye(3)


def _two_robot_cases():
    rng = np.random.default_rng(64)
    random_case = (
        rng.normal(size=4),
        rng.normal(size=3),
        rng.normal(size=4),
        rng.normal(size=3),
        rng.normal(size=3),
    )
    return (
        (say("for the syllabus's data"), TWO_ROBOTS),
        (say("for random poses"), random_case),
        (
            say("when robot 1 sits at the world origin unrotated (q1 = [1, 0, 0, 0], t1 = 0)"),
            (
                np.array([1.0, 0, 0, 0]),
                np.zeros(3),
                np.array([0.0, 0.6, 0.0, 0.8]),
                np.array([1.0, 2.0, 3.0]),
                np.array([1.0, -1.0, 0.5]),
            ),
        ),
    )


def _two_robot_mistakes(q1, t1, q2, t2, p1):
    R1, R2 = sc.quat_to_matrix(q1), sc.quat_to_matrix(q2)
    p_world = R1.T @ (p1 - t1)
    # the quaternions unpacked as x, y, z, w = q: in [w, x, y, z] order that is np.roll(q, 1)
    Rx1, Rx2 = sc.quat_to_matrix(np.roll(q1, 1)), sc.quat_to_matrix(np.roll(q2, 1))
    U1, U2 = _unit_formula(q1), _unit_formula(q2)
    return [
        Mistake(
            Rx2 @ (Rx1.T @ (p1 - t1)) + t2,
            say(
                "you read the quaternions as [x, y, z, w]: they are given scalar first, [w, x, "
                "y, z] (like Eigen's constructor Quaterniond(w, x, y, z))"
            ),
            say("the scalar part comes first"),
        ),
        Mistake(
            U2 @ (U1.T @ (p1 - t1)) + t2,
            say(
                "you used the quaternions without normalising them: |q1| and |q2| are not 1, "
                "and the unit-quaternion formula then gives no rotation matrix"
            ),
            say("normalise each quaternion first"),
        ),
        Mistake(
            U2 @ np.linalg.solve(U1, p1 - t1) + t2,
            say(
                "you used the quaternions without normalising them (the inverse was right, but "
                "R(q) from the unit formula is not a rotation when |q| != 1)"
            ),
            say("normalise each quaternion first"),
        ),
        Mistake(
            R2.T @ (R1 @ p1 + t1 - t2),
            say(
                "you read the poses as T_world_robot: they are T_robot_world (world -> robot), "
                "so p_1 = T_1w p_w and the world point is T_1w^{{-1}} p_1"
            ),
            say(
                "the inverse of T_1w takes the point into the world frame, T_2w from there "
                "into robot 2's"
            ),
        ),
        Mistake(
            R2 @ (R1.T @ p1 - t1) + t2,
            say("your inverse of T_1w is [R1^T, -t1]: the translation of the inverse is -R1^T t1"),
            say("the inverse of [R, t] has the translation -R^T t"),
        ),
        Mistake(
            p_world,
            say(
                "you returned the point in world coordinates: one more step takes it into "
                "robot 2's frame"
            ),
            say("T_2w maps world coordinates into robot 2's frame"),
        ),
        Mistake(
            R1 @ (R2.T @ (p1 - t2)) + t1,
            say(
                "you went from robot 2 to robot 1: the point is seen by robot 1 and wanted in "
                "robot 2's frame"
            ),
            say("start from robot 1's frame, where p1 is given"),
        ),
    ]


@exercise(
    "06.4",
    kind="implement",
    function="point_in_robot2",
    todo="write the body of point_in_robot2(q1, t1, q2, t2, p1) and run the check again",
    verified="point_in_robot2 gives (-0.0309731, 0.73499, 0.296108) for the syllabus's data "
    "and the right point for random and identity poses",
    hints=(
        "Follow the frames: robot 1 -> world -> robot 2",
        "The poses map world coordinates into each robot's frame, so leaving robot 1 "
        "takes the inverse pose; and a quaternion gives a rotation matrix only once it "
        "is a unit one",
        "p_w = R1^T (p1 - t1), then p2 = R2 p_w + t2, with R_k the matrix of q_k / |q_k|",
    ),
    forbidden=(
        *INVERSES,
        "slamcourse.quat_to_matrix",
        "slamcourse.quat_rotate",
        "slamcourse.make_transform",
        "slamcourse.transform_inverse",
        "slamcourse.transform_points",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_two_robots(fn):
    for where, (q1, t1, q2, t2, p1) in _two_robot_cases():
        got = as_result_array(
            call(fn, q1, t1, q2, t2, p1), (3,), say("point_in_robot2 {where}", where=where)
        )
        T1 = sc.make_transform(sc.quat_to_matrix(q1), t1)
        T2 = sc.make_transform(sc.quat_to_matrix(q2), t2)
        expected = sc.transform_points(T2 @ sc.transform_inverse(T1), p1)
        diagnose(got, expected, _two_robot_mistakes(q1, t1, q2, t2, p1), where)


# --- 06.5 -------------------------------------------------------------------------------------


def _relative_pose_cases():
    rng = np.random.default_rng(65)

    def pose():
        return sc.make_transform(sc.rotvec_to_matrix(rng.normal(size=3)), rng.normal(size=3))

    T = pose()
    return (
        (say("for two random poses"), pose(), pose()),
        (say("for T_wa = I (then T_ab = T_wb)"), np.eye(4), pose()),
        (say("for equal poses (then T_ab = I)"), T, T.copy()),
        (
            say("for a turn of 180 degrees about z between the poses"),
            T,
            T @ sc.make_transform(sc.rotz(np.pi), [1.0, 0.0, 0.0]),
        ),
    )


def _relative_pose_mistakes(T_wa, T_wb):
    inv = sc.transform_inverse
    return [
        Mistake(
            inv(T_wb) @ T_wa,
            say("you returned T_ba = T_wb^{{-1}} T_wa, the pose of a in b: the inverse of T_ab"),
            say("T_ab = T_aw T_wb = T_wa^{{-1}} T_wb"),
            "T_ba",
        ),
        Mistake(
            T_wb @ inv(T_wa),
            say(
                "you returned T_wb T_wa^{{-1}}: that is the motion from a to b expressed in "
                "the world frame, not b's pose in a's frame"
            ),
            say("T_ab = T_wa^{{-1}} T_wb: the frame names chain, a<-w then w<-b"),
            "world-frame motion",
        ),
        Mistake(
            T_wa @ inv(T_wb),
            say("you returned T_wa T_wb^{{-1}}, the products in the wrong order"),
            say("T_ab = T_wa^{{-1}} T_wb"),
            "wrong order",
        ),
        Mistake(
            T_wa.T @ T_wb,
            say(
                "you transposed the whole 4 x 4 T_wa: T^T is not T^{{-1}}, because of the "
                "translation column (only the rotation block has R^{{-1}} = R^T)"
            ),
            say("build T_wa^{{-1}} = [[R^T, -R^T t], [0, 1]]"),
            "transpose for inverse",
        ),
        Mistake(
            T_wb - T_wa,
            say("you subtracted the matrices: poses compose by products, not differences"),
            say("T_ab = T_wa^{{-1}} T_wb"),
            "difference",
        ),
        Mistake(
            sc.make_transform(
                T_wa[:3, :3].T @ T_wb[:3, :3], T_wa[:3, :3].T @ T_wb[:3, 3] - T_wa[:3, 3]
            ),
            say(
                "your translation is R_wa^T t_wb - t_wa: t_wa is in world coordinates and must "
                "be rotated into a's frame as well"
            ),
            say("t_ab = R_wa^T (t_wb - t_wa)"),
            "t_wa not rotated",
        ),
    ]


@exercise(
    "06.5",
    kind="implement",
    function="relative_pose",
    todo="write the body of relative_pose(T_wa, T_wb) and run the check again",
    verified="relative_pose gives T_ab = T_wa^{-1} T_wb for random poses, the identity, "
    "equal poses and a 180-degree turn",
    hints=(
        "Let the frame names chain: T_ab = T_aw T_wb",
        "The inverse of a rigid transform comes from its blocks: transpose the "
        "rotation, rotate the translation back and negate it",
        "T_ab = [[R_wa^T R_wb, R_wa^T (t_wb - t_wa)], [0, 1]]",
    ),
    forbidden=(*INVERSES, "slamcourse.transform_inverse", "scipy.spatial.transform.RigidTransform"),
)
def _check_relative_pose(fn):
    for where, T_wa, T_wb in _relative_pose_cases():
        got = as_result_array(
            call(fn, T_wa, T_wb), (4, 4), say("relative_pose {where}", where=where)
        )
        expected = sc.transform_inverse(T_wa) @ T_wb
        diagnose(got, expected, _relative_pose_mistakes(T_wa, T_wb), where)


# --- 06.6 -------------------------------------------------------------------------------------


def _poses(rotations):
    """Poses with the given rotations and positions along x (the positions do not matter)."""
    n = len(rotations)
    return sc.make_transform(np.asarray(rotations), np.outer(np.arange(n), [1.0, 0.0, 0.0]))


def _travel_cases():
    rng = np.random.default_rng(66)
    wobble = sc.rotvec_to_matrix(np.cumsum(0.2 * rng.normal(size=(12, 3)), axis=0))
    # a rotation to rounding whose R^T R is diag(1, 1, 1 + 2^-51) exactly, on every machine and
    # BLAS (the other products are exact zeros): (tr(R^T R) - 1) / 2 = 1 + 2^-52 > 1
    same = np.diag([1.0, 1.0, 1.0 + 2.0**-52])
    return (
        (
            say("for a full turn about z in 10 steps of 36 degrees (net rotation 0)"),
            _poses(sc.rotz(np.deg2rad(np.arange(0.0, 361.0, 36.0)))),
        ),
        (
            say("for yaw 170, 175, 180, -175, -170 degrees (across ±180)"),
            _poses(sc.rotz(np.deg2rad([170.0, 175.0, 180.0, -175.0, -170.0]))),
        ),
        (say("for 12 orientations about changing axes"), _poses(wobble)),
        # arccos without clipping gives nan here
        (say("for two equal poses"), _poses([same, same])),
        (say("for a single pose"), _poses([sc.roty(1.0)])),
    )


def _angle(R):
    """The rotation angle in [0, pi] of rotation matrices."""
    return np.linalg.norm(sc.matrix_to_rotvec(R), axis=-1)


def _travel_mistakes(poses):
    R = poses[:, :3, :3]
    steps = _angle(np.swapaxes(R[:-1], -1, -2) @ R[1:])
    yaw = np.asarray(sc.matrix_to_euler_zyx(R)[0])
    return [
        Mistake(np.rad2deg(steps.sum()), say("your angle is in degrees"), say("return radians")),
        Mistake(
            _angle(R[0].T @ R[-1]),
            say(
                "you returned the net rotation from the first to the last pose: the exercise "
                "asks for the rotation travelled, the sum over every step"
            ),
            say("sum the angles of R_i^T R_{{i+1}} for i = 0 .. N-2"),
        ),
        Mistake(
            np.abs(np.diff(_angle(R))).sum(),
            say(
                "you summed the changes of each pose's own angle |θ_{{i+1}} - θ_i|: the angle "
                "of R_i measures from the world frame, and two orientations with equal angles "
                "about different axes (or the same angle turning further past 180 degrees) "
                "differ by a rotation that this misses"
            ),
            say("the step's rotation is R_i^T R_{{i+1}}; take its angle"),
        ),
        Mistake(
            np.abs(np.diff(yaw)).sum(),
            say(
                "you summed the changes of the yaw angle: yaw jumps by 360 degrees where it "
                "wraps at ±180, and misses rotations about other axes"
            ),
            say("the step's rotation is R_i^T R_{{i+1}}; take its angle"),
        ),
    ]


def _is_nan(value) -> bool:
    """True if the student's result is a single NaN."""
    try:
        return bool(np.isnan(float(value)))
    except (TypeError, ValueError):
        return False


@exercise(
    "06.6",
    kind="implement",
    function="rotation_travelled",
    todo="write the body of rotation_travelled(poses) and run the check again",
    verified="rotation_travelled sums the angles of the steps R_i^T R_{i+1}: 2 pi for a full "
    "turn, 20 degrees across yaw ±180, 0 for equal poses and a single pose",
    hints=(
        "The rotation travelled is a sum over the steps, not the net rotation",
        "The step from pose i to pose i + 1 is R_i^T R_{i+1}; its angle follows from "
        "its trace and its skew part, robustly with atan2 (or a clipped arccos)",
        "θ_i = atan2(|(M_i - M_i^T)^∨|, tr M_i - 1) with M_i = R_i^T R_{i+1}, summed "
        "over the steps",
    ),
)
def _check_rotation_travelled(fn):
    for where, poses in _travel_cases():
        with np.errstate(invalid="ignore"):  # arccos(1 + 4e-16) is diagnosed, not warned about
            result = call(fn, poses)
        if _is_nan(result):
            raise NotYetRight(
                say(
                    "{where} your result is nan: for equal poses (tr R - 1)/2 rounds "
                    "to slightly above 1, and arccos of that is nan",
                    where=where,
                ),
                say("clip the cosine into [-1, 1] before arccos, or use the atan2 form"),
            )
        got = as_result_array(result, (), say("rotation_travelled(poses) {where}", where=where))
        R = poses[:, :3, :3]
        expected = _angle(np.swapaxes(R[:-1], -1, -2) @ R[1:]).sum()
        diagnose(got, expected, _travel_mistakes(poses), where, tol=1e-9)
