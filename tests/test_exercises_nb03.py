"""Notebook 03's checks: each catalogued mistake, written as a student would, gets its diagnosis.

The reference solutions and the placeholders are tested for every notebook in
``tests/test_exercises.py``; here the wrong answers.
"""

import numpy as np
import pytest
import sympy as sp

import slamcourse.exercises.nb03  # noqa: F401 (registers the checks)
from slamcourse import symbolic as sym
from slamcourse.exercises import run_check


def line_of(exercise_id, answer):
    line = run_check(exercise_id, answer)
    assert "\n" not in line
    return line


def assert_diagnosis(exercise_id, answer, *fragments):
    line = line_of(exercise_id, answer)
    assert line.startswith(f"Exercise {exercise_id}: not yet right - "), line
    for fragment in fragments:
        assert fragment in line, line


def hat(n):
    return np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])


# --- 03.1 rodrigues ---------------------------------------------------------------------------


def rodrigues_right(axis, angle):
    n = axis / np.linalg.norm(axis)
    return np.cos(angle) * np.eye(3) + (1 - np.cos(angle)) * np.outer(n, n) + np.sin(angle) * hat(n)


def test_rodrigues_reference_is_correct():
    assert line_of("03.1", rodrigues_right).startswith("Exercise 03.1: correct - ")


def test_rodrigues_transpose():
    def rodrigues(axis, angle):
        n = axis / np.linalg.norm(axis)
        return (np.cos(angle) * np.eye(3) + (1 - np.cos(angle)) * np.outer(n, n)
                - np.sin(angle) * hat(n))

    assert_diagnosis("03.1", rodrigues, "you returned R^T")


def test_rodrigues_lost_minus_plus_reading():
    def rodrigues(axis, angle):
        n = axis / np.linalg.norm(axis)
        return (np.cos(angle) * np.eye(3) + (1 + np.cos(angle)) * np.outer(n, n)
                + np.sin(angle) * hat(n))

    assert_diagnosis("03.1", rodrigues, "(1 + cos θ)", "erratum E1")


def test_rodrigues_lost_minus_product_reading():
    def rodrigues(axis, angle):
        n = axis / np.linalg.norm(axis)
        return (np.cos(angle) * np.eye(3) + 1 * np.cos(angle) * np.outer(n, n)
                + np.sin(angle) * hat(n))

    assert_diagnosis("03.1", rodrigues, "as a product", "erratum E1")


def test_rodrigues_degrees():
    def rodrigues(axis, angle):
        return rodrigues_right(axis, np.radians(angle))

    assert_diagnosis("03.1", rodrigues, "treats the angle as degrees")


def test_rodrigues_axis_not_normalised():
    def rodrigues(axis, angle):
        n = axis
        return (np.cos(angle) * np.eye(3) + (1 - np.cos(angle)) * np.outer(n, n)
                + np.sin(angle) * hat(n))

    assert_diagnosis("03.1", rodrigues, "is not a unit vector", "normalise")


def test_rodrigues_raising_and_wrong_shape_are_reported():
    assert_diagnosis("03.1", lambda axis, angle: 1 / 0, "ZeroDivisionError")
    assert_diagnosis("03.1", lambda axis, angle: np.eye(4), "shape (3, 3)")


def test_rodrigues_does_not_change_the_students_input():
    seen = []

    def rodrigues(axis, angle):
        seen.append(axis.copy())
        axis /= np.linalg.norm(axis)  # modifies its argument: the check must pass copies
        return rodrigues_right(axis, angle)

    assert line_of("03.1", rodrigues).startswith("Exercise 03.1: correct")
    assert np.array_equal(seen[0], [0.0, 0.0, 2.0])


# --- 03.2 trace -------------------------------------------------------------------------------

theta = sp.symbols("theta", real=True)
n1, n2, n3 = sp.symbols("n1 n2 n3", real=True)
n = sp.Matrix([n1, n2, n3])


def trace_of(factor):
    R = sp.cos(theta) * sp.eye(3) + factor * n * n.T + sp.sin(theta) * sym.hat(n)
    return sp.simplify(R.trace().subs(n1**2, 1 - n2**2 - n3**2))


def test_trace_reference_and_any_angle_symbol_are_correct():
    assert line_of("03.2", trace_of(1 - sp.cos(theta))).startswith("Exercise 03.2: correct")
    phi = sp.Symbol("phi")
    assert line_of("03.2", 1 + 2 * sp.cos(phi)).startswith("Exercise 03.2: correct")


def test_trace_without_unit_constraint():
    R = sp.cos(theta) * sp.eye(3) + (1 - sp.cos(theta)) * n * n.T + sp.sin(theta) * sym.hat(n)
    assert_diagnosis("03.2", sp.simplify(R.trace()), "still contains n1, n2, n3", "unit vector")


def test_trace_with_lost_minus():
    assert_diagnosis("03.2", trace_of(1 + sp.cos(theta)), "1 + 4 cos θ", "E1")
    assert_diagnosis("03.2", trace_of(sp.cos(theta)), "4 cos θ", "as a product")


def test_trace_without_outer_product_term():
    assert_diagnosis("03.2", trace_of(0), "3 cos θ", "missing")


def test_trace_other_wrong_answers():
    assert_diagnosis("03.2", 1 + sp.cos(theta), "is not 1 + 2 cos θ", "gives 2, expected 3")
    assert_diagnosis("03.2", sp.Integer(3), "does not depend on θ")
    assert_diagnosis("03.2", sp.eye(3), "expected a sympy expression")


# --- 03.3 matrix_to_rotvec --------------------------------------------------------------------


def vee_of_skew(R):
    return np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


def textbook(R):
    theta = np.arccos((np.trace(R) - 1) / 2)
    return theta * vee_of_skew(R) / (2 * np.sin(theta))


def robust(R):
    w = vee_of_skew(R)
    sin_t, cos_t = np.linalg.norm(w) / 2, (np.trace(R) - 1) / 2
    theta = np.arctan2(sin_t, cos_t)
    if cos_t > -0.5:
        return (0.5 if sin_t == 0 else theta / (2 * sin_t)) * w
    S = (R + R.T) / 2 - cos_t * np.eye(3)
    col = S[:, np.argmax(np.diag(S))]
    axis = col / np.linalg.norm(col)
    return theta * (axis if axis @ w >= 0 else -axis)


def test_inverse_reference_is_correct():
    assert line_of("03.3", robust).startswith("Exercise 03.3: correct")


def test_inverse_textbook_gives_nan_at_zero():
    assert_diagnosis("03.3", textbook, "at θ = 0 your result is", "NaN or inf", "θ / sin θ")


def test_inverse_zero_guard_still_loses_tiny_angles():
    def guarded(R):
        theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
        if theta == 0:
            return np.zeros(3)
        return theta * vee_of_skew(R) / (2 * np.sin(theta))

    assert_diagnosis("03.3", guarded, "at θ = 1e-09", "the angle came out as 0")


def test_inverse_textbook_loses_digits_near_pi():
    def small_angle_fixed(R):
        w = vee_of_skew(R)
        theta = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
        if theta < 1e-6:
            return w / 2
        return theta * w / (2 * np.sin(theta))

    assert_diagnosis("03.3", small_angle_fixed, "at θ = pi - 1e-07", "length is off", "E6")


def test_inverse_skew_axis_fails_at_pi():
    def atan2_only(R):
        w = vee_of_skew(R)
        sin_t, cos_t = np.linalg.norm(w) / 2, (np.trace(R) - 1) / 2
        theta = np.arctan2(sin_t, cos_t)
        return (0.5 if sin_t == 0 else theta / (2 * sin_t)) * w

    assert_diagnosis("03.3", atan2_only, "at θ = pi you returned", "holds no axis",
                     "symmetric part")


def test_inverse_reversed_axis():
    assert_diagnosis("03.3", lambda R: robust(R.T), "points the wrong way")


def test_inverse_unfixed_sign_near_pi():
    def unsigned(R):
        v = robust(R)
        cos_t = (np.trace(R) - 1) / 2
        return -v if cos_t < -0.5 and v[0] < 0 else v  # symmetric-part axis, sign not fixed

    assert_diagnosis("03.3", unsigned, "at θ = pi - 1e-07", "points the wrong way")


def test_inverse_degrees_and_unit_axis():
    assert_diagnosis("03.3", lambda R: np.degrees(robust(R)), "in degrees")

    def axis_only(R):
        v = robust(R)
        return v / np.linalg.norm(v)

    assert_diagnosis("03.3", axis_only, "returned the unit axis")


# --- 03.4 eigenvector -------------------------------------------------------------------------


def eigen_right(R):
    vals, vecs = np.linalg.eig(R)
    axis = vecs[:, np.argmin(abs(vals - 1))].real
    axis = axis / np.linalg.norm(axis)
    if axis @ vee_of_skew(R) < 0:
        axis = -axis
    return axis, np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))


def test_eigen_reference_is_correct():
    assert line_of("03.4", eigen_right).startswith("Exercise 03.4: correct")


def test_eigen_complex_vector():
    def complex_axis(R):
        vals, vecs = np.linalg.eig(R)
        return vecs[:, np.argmin(abs(vals - 1))], np.arccos((np.trace(R) - 1) / 2)

    assert_diagnosis("03.4", complex_axis, "complex", ".real")


def test_eigen_wrong_eigenvector():
    def first_column(R):
        vals, vecs = np.linalg.eig(R)
        axis = vecs[:, 0].real
        return axis / np.linalg.norm(axis), np.arccos((np.trace(R) - 1) / 2)

    assert_diagnosis("03.4", first_column, "not the eigenvector of the eigenvalue 1")


def test_eigen_sign_not_fixed():
    def unsigned(R):
        vals, vecs = np.linalg.eig(R)
        axis = vecs[:, np.argmin(abs(vals - 1))].real
        return axis / np.linalg.norm(axis), np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))

    assert_diagnosis("03.4", unsigned, "gives R^T", "sign")


def test_eigen_degrees_and_shape():
    def degrees(R):
        axis, angle = eigen_right(R)
        return axis, np.degrees(angle)

    assert_diagnosis("03.4", degrees, "in degrees")
    assert_diagnosis("03.4", lambda R: eigen_right(R)[0], "expected a pair (axis, angle)")


# --- 03.5 prediction --------------------------------------------------------------------------


def test_prediction_right_and_case_insensitive():
    assert line_of("03.5", ("C", " b")).startswith("Exercise 03.5: correct")


@pytest.mark.parametrize(("answer", "fragment"), [
    (("a", "b"), "worse than 8 digits"),
    (("b", "b"), "arccos never sees it"),
    (("d", "b"), "NaN only for arguments beyond"),
    (("c", "a"), "would need sin θ"),
    (("c", "c"), "2e-8 / 0 = inf"),
    (("c", "d"), "does not raise"),
    (("c", "e"), "not one of the choices"),
    ("c", "expected two letters"),
])
def test_prediction_each_wrong_choice_has_its_diagnosis(answer, fragment):
    assert_diagnosis("03.5", answer, fragment)


def test_prediction_partly_filled_is_not_attempted():
    assert line_of("03.5", ("c", ...)).startswith("Exercise 03.5: not attempted yet")
