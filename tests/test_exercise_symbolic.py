"""The sympy helpers of the derive checks: answers must be derived from the task's symbols."""

import pytest
import sympy as sp

from slamcourse.exercises import _framework as fw
from slamcourse.exercises._symbolic import TYPED_RESULT, derived_from, sympy_answer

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
