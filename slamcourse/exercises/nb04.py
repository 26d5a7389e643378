r"""Checks of notebook 04, Euler angles and gimbal lock.

- 04.1 (implement) ``euler_zyx_to_matrix(yaw, pitch, roll)``; catches the reversed order
  ``Rx Ry Rz``, degrees, ``R^T`` and yaw and roll swapped.
- 04.2 (compute) a second triple with the same matrix at pitch = +90° and at -90°; catches the
  given triple itself, the shift rule of the other lock, and degrees.
- 04.3 (predict) what the extracted roll does at pitch = 89.9999° under a 1e-6 rad disturbance.
- 04.4 (derive) with sympy: which combination of the outer angles survives when the X-Y-Z
  sequence locks at b = ±90°; catches the two swapped, the Z-Y-X pattern, b left in.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

import slamcourse as sc

from ._framework import (
    Mistake,
    NotAttempted,
    NotYetRight,
    as_result_array,
    call,
    close,
    diagnose,
    exercise,
    fmt,
    is_placeholder,
    student_function,
)


def _not_attempted_if_placeholder(answer) -> None:
    """A placeholder, or a tuple still holding one, is not attempted yet."""
    if is_placeholder(answer) or (isinstance(answer, tuple | list)
                                  and any(is_placeholder(a) for a in answer)):
        raise NotAttempted


# --- 04.1 -------------------------------------------------------------------------------------

#: (yaw, pitch, roll) cases of 04.1: generic, the lock, negative angles and pi.
EULER_CASES = (
    (0.3, -0.2, 1.1),
    (0.4, np.pi / 2, 0.7),
    (-2.0, 1.0, -0.5),
    (0.0, 0.0, 0.0),
    (np.pi, -np.pi / 3, -2.5),
)


def _euler_mistakes(yaw, pitch, roll):
    Rz, Ry, Rx = sc.rotz(yaw), sc.roty(pitch), sc.rotx(roll)
    return [
        Mistake(Rx @ Ry @ Rz,
                "you multiplied in the reversed order, Rx(roll) Ry(pitch) Rz(yaw)",
                "intrinsic Z-Y-X: each new rotation is about a moved axis, so it multiplies on "
                "the right: R = Rz(yaw) Ry(pitch) Rx(roll)"),
        Mistake(sc.euler_zyx_to_matrix(*np.deg2rad([yaw, pitch, roll])),
                "your function treats the angles as degrees",
                "angles are radians in slamcourse; do not convert them"),
        Mistake((Rz @ Ry @ Rx).T,
                "you returned R^T, the inverse rotation",
                "check the signs of sin in your elementary rotations: Rz = [[c, -s, 0], [s, c, 0], "
                "[0, 0, 1]]"),
        Mistake(sc.rotz(roll) @ Ry @ sc.rotx(yaw),
                "yaw and roll are swapped: yaw turns about z, roll about x",
                "R = Rz(yaw) Ry(pitch) Rx(roll)"),
    ]


@exercise("04.1", kind="implement",
          todo="write the body of euler_zyx_to_matrix(yaw, pitch, roll) and run the check again",
          verified="euler_zyx_to_matrix equals Rz(yaw) Ry(pitch) Rx(roll), also at pitch = 90°",
          hint="R = Rz(yaw) @ Ry(pitch) @ Rx(roll), angles in radians")
def _check_euler(answer):
    fn = student_function(answer, "euler_zyx_to_matrix")
    for yaw, pitch, roll in EULER_CASES:
        where = f"for (yaw, pitch, roll) = ({yaw:.4g}, {pitch:.4g}, {roll:.4g})"
        got = as_result_array(call(fn, yaw, pitch, roll), (3, 3), f"the matrix {where}")
        diagnose(got, sc.euler_zyx_to_matrix(yaw, pitch, roll),
                 _euler_mistakes(yaw, pitch, roll), where)


# --- 04.2 -------------------------------------------------------------------------------------

#: The given triples of 04.2 (radians): (40°, +90°, 25°) and (40°, -90°, 25°).
GIVEN_UP = np.deg2rad([40.0, 90.0, 25.0])
GIVEN_DOWN = np.deg2rad([40.0, -90.0, 25.0])


def _wrapped(angles):
    """Angles mapped to (-pi, pi], to compare triples modulo full turns."""
    return np.angle(np.exp(1j * np.asarray(angles, dtype=float)))


def _check_twin(answer, given, sign):
    lock = "+90°" if sign > 0 else "-90°"
    what = f"your triple for pitch = {lock}"
    got = as_result_array(answer, (3,), what)
    if np.any(np.abs(got) > 4 * np.pi):
        raise NotYetRight(f"{what} {fmt(got)} holds angles of more than two full turns: they "
                          "look like degrees",
                          "give radians, e.g. np.radians([...])")
    if close(_wrapped(got - given), np.zeros(3), 1e-9):
        raise NotYetRight(f"{what} is the given triple itself (up to full turns)",
                          "find a different one: change yaw and roll together")
    if close(sc.euler_zyx_to_matrix(*got), sc.euler_zyx_to_matrix(*given), 1e-9):
        return
    wrong_rule = np.add if sign > 0 else np.subtract  # what the other lock would keep fixed
    if (close(_wrapped(wrong_rule(got[0], got[2]) - wrong_rule(given[0], given[2])), 0.0, 1e-9)
            and close(_wrapped(got[1] - given[1]), 0.0, 1e-9)):
        kept, needed = ("yaw + roll", "yaw - roll") if sign > 0 else ("yaw - roll", "yaw + roll")
        raise NotYetRight(f"{what} keeps {kept}, but at pitch = {lock} the matrix depends on "
                          f"{needed}",
                          "shift yaw and roll by the same amount at +90°, by opposite amounts at "
                          "-90°")
    difference = np.abs(sc.euler_zyx_to_matrix(*got) - sc.euler_zyx_to_matrix(*given)).max()
    raise NotYetRight(f"{what} {fmt(got)} gives another matrix: the largest difference is "
                      f"{difference:.3g}",
                      "keep the pitch and change yaw and roll so that the surviving "
                      "combination stays the same")


@exercise("04.2", kind="compute",
          todo="set triple_up and triple_down (radians) and run the check again",
          verified="both triples differ from the given ones and give the same matrices: at "
                   "+90° only yaw - roll counts, at -90° only yaw + roll",
          hint="use the sympy result of section 3: R(yaw, ±90°, roll) depends on yaw ∓ roll only")
def _check_twins(answer):
    _not_attempted_if_placeholder(answer)
    if not (isinstance(answer, tuple | list) and len(answer) == 2):
        raise NotYetRight(f"expected the pair (triple_up, triple_down), got {fmt(answer)}",
                          "check('04.2', (triple_up, triple_down))")
    _check_twin(answer[0], GIVEN_UP, +1)
    _check_twin(answer[1], GIVEN_DOWN, -1)


# --- 04.3 -------------------------------------------------------------------------------------

_ROLL_DIAGNOSES = {
    "a": "near the lock a tiny change of R is not a tiny change of the angles: the smallest "
         "singular value of the Jacobian is about cos(pitch) = 1.7e-6, so 1e-6 rad in R becomes "
         "about 1e-6 / 1.7e-6 rad (tens of degrees) in yaw and roll",
    "c": "nothing divides by cos(pitch): roll = atan2(R21, R22) of two small numbers, "
         "cos(p) sin(r) and cos(p) cos(r), and atan2 of small numbers is a perfectly finite "
         "angle, just a very sensitive one",
    "d": "roll is set to 0 only at the lock itself, when cos(pitch) < lock_tol = 1e-15; at "
         "89.9999° cos(pitch) is 1.7e-6, so the extraction returns the angles that rebuild the "
         "disturbed matrix",
}


@exercise("04.3", kind="predict",
          todo="set prediction to the letter of your choice and run the check again",
          verified="(b): near the lock a 1e-6 rad disturbance moves yaw and roll together by tens "
                   "of degrees, while yaw - roll stays put",
          hint="what does the smallest singular value of the Jacobian say near the lock?")
def _check_roll_prediction(answer):
    _not_attempted_if_placeholder(answer)
    if not isinstance(answer, str):
        raise NotYetRight(f"expected one letter, got {fmt(answer)}", 'prediction = "x"')
    letter = answer.strip().lower()
    if letter == "b":
        return
    if letter in _ROLL_DIAGNOSES:
        raise NotYetRight(_ROLL_DIAGNOSES[letter])
    raise NotYetRight(f"{answer!r} is not one of the choices a, b, c, d", "answer with one letter")


# --- 04.4 -------------------------------------------------------------------------------------

_A, _B, _C = sp.symbols("a b c", real=True)
#: What survives of Rx(a) Ry(b) Rz(c) at b = +pi/2 and at b = -pi/2 (up to sign).
LOCKED_COMBINATIONS = (_A + _C, _A - _C)


def _as_combination(value, lock):
    """The student's expression in a and c (symbols matched by name), or a diagnosis."""
    try:
        expr = sp.sympify(value)
    except (sp.SympifyError, TypeError):
        raise NotYetRight(f"at b = {lock}: expected a sympy expression in a and c, got "
                          f"{type(value).__name__}", "e.g. up = a - 2*c") from None
    if not isinstance(expr, sp.Expr) or isinstance(expr, sp.MatrixBase):
        raise NotYetRight(f"at b = {lock}: expected one expression in a and c (the angle the "
                          f"matrix depends on), got {type(expr).__name__}",
                          "read it off the simplified matrix, e.g. sin(a - 2*c) -> a - 2*c")
    names = {s.name: s for s in expr.free_symbols}
    if "b" in names:
        raise NotYetRight(f"at b = {lock}: your expression {expr} still contains b",
                          "substitute b = ±pi/2 first")
    if set(names) - {"a", "c"} or not names:
        raise NotYetRight(f"at b = {lock}: expected an expression in a and c, got {expr}",
                          "use the symbols a and c of the task")
    return expr.subs({names[n]: {"a": _A, "c": _C}[n] for n in names})


def _same_up_to_sign(x, y) -> bool:
    return sp.simplify(x - y) == 0 or sp.simplify(x + y) == 0


@exercise("04.4", kind="derive",
          todo="set up and down to the surviving combinations of a and c, run the check again",
          verified="Rx(a) Ry(b) Rz(c) depends only on a + c at b = +90° and only on a - c at "
                   "b = -90°: every sequence locks",
          hint="sp.trigsimp(R.subs(b, sp.pi / 2)) shows sin and cos of one combination")
def _check_locked_combinations(answer):
    _not_attempted_if_placeholder(answer)
    if not (isinstance(answer, tuple | list) and len(answer) == 2):
        raise NotYetRight(f"expected the pair (up, down), got {fmt(answer)}",
                          "check('04.4', (up, down))")
    up, down = _as_combination(answer[0], "+pi/2"), _as_combination(answer[1], "-pi/2")
    right_up, right_down = LOCKED_COMBINATIONS
    if _same_up_to_sign(up, right_up) and _same_up_to_sign(down, right_down):
        return
    if _same_up_to_sign(up, right_down) and _same_up_to_sign(down, right_up):
        raise NotYetRight("you swapped the two: these are the Z-Y-X rules (yaw - roll at +90°), "
                          "but for X-Y-Z the signs come out the other way round",
                          "simplify Rx(a) Ry(pi/2) Rz(c) itself rather than recalling Z-Y-X")
    for expr, right, lock in ((up, right_up, "+pi/2"), (down, right_down, "-pi/2")):
        if not _same_up_to_sign(expr, right):
            raise NotYetRight(f"at b = {lock} the matrix is not a function of {expr} alone",
                              "look at the entries of the simplified matrix: which angle "
                              "appears inside sin and cos?")
