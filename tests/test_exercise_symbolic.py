"""The sympy helpers of the derive checks: answers must be derived from the task's symbols."""

import pytest
import sympy as sp

from slamcourse.exercises import _framework as fw
from slamcourse.exercises._symbolic import TYPED_RESULT, derived_from, read_by_sympy, sympy_answer

YAW, PITCH = sp.symbols("yaw pitch", real=True)


def rotation():
    return sp.rot_axis3(YAW) * sp.rot_axis2(PITCH)


@pytest.mark.parametrize("typed", [sp.eye(3), sp.Integer(1), sp.Matrix([[1, 0], [0, 1]])])
def test_a_typed_result_is_not_yet_right_with_a_hint(typed):
    with pytest.raises(fw.NotYetRight) as wrong:
        derived_from(typed, [YAW, PITCH], "gram", "gram = R.T * R")
    assert wrong.value.mistake == TYPED_RESULT
    assert "gram contains none of pitch, yaw" in wrong.value.diagnosis
    assert wrong.value.hint.startswith("gram = R.T * R, and hand it over unsimplified")


def test_what_sympy_cannot_read_is_refused_with_its_type():
    assert read_by_sympy(sp.Matrix, [[1, 2]], "expected a Matrix", "tip") == sp.Matrix([[1, 2]])
    with pytest.raises(fw.NotYetRight) as wrong:
        read_by_sympy(
            sp.Matrix, {"a": 1}, "for R, expected a sympy Matrix", "return sp.Matrix(...)"
        )
    assert wrong.value.diagnosis == "for R, expected a sympy Matrix, got dict"
    assert wrong.value.hint == "return sp.Matrix(...)"
    with pytest.raises(fw.NotYetRight) as wrong:
        sympy_answer(object(), [YAW], "your R")
    assert wrong.value.diagnosis == "your R should be a sympy expression, got object"


def test_a_simplified_derivation_counts_as_typed():
    with pytest.raises(fw.NotYetRight):
        derived_from(sp.simplify(rotation().T * rotation()), [YAW, PITCH], "gram", "R.T * R")


def test_what_sympy_computes_is_derived():
    derived_from(rotation().T * rotation(), [YAW, PITCH], "gram", "R.T * R")
    derived_from(rotation().det(), [YAW, PITCH], "det", "R.det()")


def test_symbols_of_another_assumption_are_the_tasks_symbols():
    plain_yaw = sp.Symbol("yaw")  # made without real=True
    got = sympy_answer(sp.cos(plain_yaw), [YAW, PITCH], "answer")
    derived_from(got, [YAW], "answer", "R.trace()")
    assert got == sp.Matrix([sp.cos(YAW)])
