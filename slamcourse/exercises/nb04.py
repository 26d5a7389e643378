r"""Checks of notebook 04, Euler angles and gimbal lock.

- 04.1 (implement) ``euler_from_matrix(R)``, the Z-Y-X angles with the lock handled; catches
  degrees, yaw and roll swapped, the pitch from arcsin (1e-8 rad before the lock), the lock not
  handled (atan2(0, 0)), a lock formula that holds at one lock only or with the wrong sign, and
  roll not set to 0 at the lock.
- 04.2 (compute) a second triple with the same matrix at pitch = +90° and at -90°; catches the
  given triple itself, the shift rule of the other lock, and degrees.
- 04.3 (predict) what the extracted roll does at pitch = 89.9999° under a 1e-6 rad disturbance.
- 04.4 (derive) with sympy: the X-Y-Z matrix ``R_xyz`` (computed, not typed: it must still hold
  b) and which combination of the outer angles survives when it locks at b = ±90°; catches the
  product reversed, the two swapped, the Z-Y-X pattern, b left in, a constant added.
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp

import slamcourse as sc

from ._diagnosis import as_result_array, close
from ._framework import NotYetRight, WrongForm, call, exercise, fmt, parts_of, require_attempt
from ._language import say
from ._symbolic import read_by_sympy


def _wrapped(angles):
    """Angles mapped to (-pi, pi], to compare triples modulo full turns."""
    return np.angle(np.exp(1j * np.asarray(angles, dtype=float)))


# --- 04.1 -------------------------------------------------------------------------------------


def _locked_matrix(combination, sign):
    """``Rz(combination) Ry(±pi/2)`` with the exact zeros of the lock (no 6e-17 from cos(pi/2))."""
    c, s = np.cos(combination), np.sin(combination)
    return np.array([[0.0, -s, sign * c], [0.0, c, sign * s], [-sign, 0.0, 0.0]])


def _extraction_cases():
    """(where, R, the expected (yaw, pitch, roll)) of 04.1: generic rotations, the two locks with
    yaw - roll = -0.3 and yaw + roll = 1.1, and 1e-8 rad from the +90° lock, 1e-7 from -90°
    (made at each check, so that ``where`` speaks the language of the checks)."""
    return (
        (
            say("for (yaw, pitch, roll) = (0.3, -0.2, 1.1)"),
            sc.euler_zyx_to_matrix(0.3, -0.2, 1.1),
            (0.3, -0.2, 1.1),
        ),
        (
            say("for (yaw, pitch, roll) = (-2, 1, -0.5)"),
            sc.euler_zyx_to_matrix(-2.0, 1.0, -0.5),
            (-2.0, 1.0, -0.5),
        ),
        (
            say("for (yaw, pitch, roll) = (3, -1.047, -2.5)"),
            sc.euler_zyx_to_matrix(3.0, -np.pi / 3, -2.5),
            (3.0, -np.pi / 3, -2.5),
        ),
        (
            say("at the lock pitch = +90° with yaw - roll = -0.3"),
            _locked_matrix(-0.3, +1),
            (-0.3, np.pi / 2, 0.0),
        ),
        (
            say("at the lock pitch = -90° with yaw + roll = 1.1"),
            _locked_matrix(1.1, -1),
            (1.1, -np.pi / 2, 0.0),
        ),
        (
            say("1e-8 rad before the lock, (yaw, pitch, roll) = (0.3, pi/2 - 1e-8, -0.2)"),
            sc.euler_zyx_to_matrix(0.3, np.pi / 2 - 1e-8, -0.2),
            (0.3, np.pi / 2 - 1e-8, -0.2),
        ),
        (
            say("1e-7 rad from the lock at -90°, (yaw, pitch, roll) = (-2.5, -pi/2 + 1e-7, 1.3)"),
            sc.euler_zyx_to_matrix(-2.5, -np.pi / 2 + 1e-7, 1.3),
            (-2.5, -np.pi / 2 + 1e-7, 1.3),
        ),
    )


#: The lock test of 04.1's task: the matrix is at the lock when cos(pitch) is below this.
LOCK_TOL = 1e-12
#: cos(pitch) of the sweep of 04.1: decade by decade from 1e-1 down to 1e-15 (1e-12 itself left
#: out, the test's own edge), and 1.2e-12 and 0.8e-12 on the two sides of the task's lock test;
#: :func:`_sweep_cases` adds the float pitch = pi/2 (cos 6e-17). A lock test other than the
#: task's 1e-12 treats one of them the wrong way.
SWEEP_COS = (*(10.0**-k for k in range(1, 16) if k != 12), 1.2e-12, 0.8e-12)


def _near_lock_matrix(yaw, distance, roll, sign):
    """``R(yaw, sign (pi/2 - distance), roll)``, ``distance`` rad from a lock (0: float pi/2)."""
    return sc.euler_zyx_to_matrix(yaw, sign * (np.pi / 2 - distance), roll)


def reference_extraction(R) -> np.ndarray:
    """The course's (yaw, pitch, roll) of ``R`` with the task's lock test (cos(pitch) < 1e-12)."""
    return np.array(sc.matrix_to_euler_zyx(R, lock_tol=LOCK_TOL, return_lock=True)[:3], float)


def _sweep_matrices():
    """(lock, yaw, roll, R, expected) of the sweep, both locks at each distance."""
    cases = []
    for distance in (*SWEEP_COS, 0.0):
        for sign, (yaw, roll) in ((+1, (0.7, -0.4)), (-1, (-2.2, 1.9))):
            R = _near_lock_matrix(yaw, np.arcsin(distance), roll, sign)
            cases.append(("+90°" if sign > 0 else "-90°", yaw, roll, R, reference_extraction(R)))
    return tuple(cases)


def _sweep_cases():
    """(where, R, expected) of the sweep, ``where`` in the language of the checks."""
    cases = []
    for lock, yaw, roll, R, expected in _SWEEP_MATRICES:
        cos_pitch = float(np.hypot(R[0, 0], R[1, 0]))
        side = say("below") if cos_pitch < LOCK_TOL else say("above")
        where = say(
            "next to the lock {lock}, cos(pitch) = {cos_pitch:.1e} ({side} the task's "
            "lock test 1e-12), (yaw, roll) = ({yaw}, {roll})",
            lock=lock,
            cos_pitch=cos_pitch,
            side=side,
            yaw=yaw,
            roll=roll,
        )
        cases.append((where, R, expected))
    return tuple(cases)


#: Angles must agree to this (radians, modulo 2 pi): the atan2 forms give about 1e-16.
ANGLE_TOL = 1e-10


def _same_angles(a, b) -> bool:
    """True if the triples ``a`` and ``b`` agree within :data:`ANGLE_TOL` modulo full turns."""
    return close(
        _wrapped(np.asarray(a, dtype=float) - np.asarray(b, dtype=float)), np.zeros(3), ANGLE_TOL
    )


_SWEEP_MATRICES = _sweep_matrices()


def _angle_errors(got, expected) -> str:
    """Which of yaw, pitch, roll are off, and by how much (modulo full turns), in words."""
    off = np.abs(_wrapped(np.asarray(got, dtype=float) - np.asarray(expected, dtype=float)))
    wrong = [
        say("your {angle} is off by {size}", angle=name, size=_angle_size(err))
        for name, err in zip((say("yaw"), say("pitch"), say("roll")), off, strict=True)
        if err > ANGLE_TOL
    ]
    if not wrong:
        return say("your angles are off")
    return functools.reduce(lambda a, b: say("{earlier}, {later}", earlier=a, later=b), wrong)


def _angle_size(err: float) -> str:
    """An angle error in words: to two digits when small, else only its decade (a throwaway
    answer such as zeros must not learn the expected angles from the error)."""
    if err >= 0.1:
        return say("more than 0.1 rad")
    if err >= 1e-3:
        return say("0.001 to 0.1 rad")
    return say("{err:.1e} rad (allowed {tol:.0e})", err=err, tol=ANGLE_TOL)


def _diagnose_extraction(got, expected, R, where) -> None:
    """Raise the diagnosis of the catalogued mistake that ``got`` shows for ``R``, if any."""
    yaw, pitch, roll = expected
    locked = abs(abs(pitch) - np.pi / 2) < 1e-12
    lock = "+90°" if pitch > 0 else "-90°"
    if _same_angles(got, np.degrees(expected)) and not _same_angles(expected, np.zeros(3)):
        raise NotYetRight(
            say("{where}: you returned degrees", where=where),
            say("the angles are radians, as numpy's atan2 returns them"),
            "degrees",
        )
    if not locked and _same_angles(got, (roll, pitch, yaw)):
        raise NotYetRight(
            say("{where}: yaw and roll are swapped", where=where),
            say(
                "yaw is read from the first column of R, roll from its last row "
                "(numpy counts rows and columns from 0)"
            ),
            "yaw-roll-swapped",
        )
    if abs(got[1] - pitch) > ANGLE_TOL and abs(got[1] - np.arcsin(-R[2, 0])) < 1e-13:
        raise NotYetRight(
            say(
                "{where}: your pitch is off by {off:.0e} rad: arcsin(-R31) keeps "
                "none of the digits of the distance to the lock",
                where=where,
                off=abs(got[1] - pitch),
            ),
            say(
                "read the pitch with atan2 from its sine and its cosine, both of "
                "which are entries (or combinations of entries) of R"
            ),
            "pitch-arcsin",
        )
    cos_pitch = float(np.hypot(R[0, 0], R[1, 0]))
    lock_reading = (np.arctan2(-R[0, 1], R[1, 1]), pitch, 0.0)
    if not locked and _same_angles(got, lock_reading):
        raise NotYetRight(
            say(
                "{where}: you treated the matrix as locked (roll = 0), but "
                "cos(pitch) = {cos_pitch:.1e} is not below the task's 1e-12: your "
                "roll is off by {off:.2f} rad",
                where=where,
                cos_pitch=cos_pitch,
                off=abs(_wrapped(roll)),
            ),
            say("compare cos(pitch) itself with 1e-12, the lock test the task prescribes"),
            "lock-test-too-wide",
        )
    if not locked:
        return
    if 0.0 < cos_pitch and abs(got[2]) > ANGLE_TOL and close(sc.euler_zyx_to_matrix(*got), R, 1e-9):
        raise NotYetRight(
            say(
                "{where}: cos(pitch) = {cos_pitch:.1e} is below the task's 1e-12, "
                "so the lock convention applies (roll = 0), but you read the "
                "angles as away from the lock",
                where=where,
                cos_pitch=cos_pitch,
            ),
            say("compare cos(pitch) itself with 1e-12, the lock test the task prescribes"),
            "lock-test-too-narrow",
        )
    if _same_angles(got, (0.0, pitch, 0.0)):
        raise NotYetRight(
            say(
                "{where}: you returned yaw = roll = 0: the generic formulas read "
                "atan2(0, 0) there, and the rotation about z is lost",
                where=where,
            ),
            say(
                "at the lock only yaw ∓ roll is defined: set roll = 0 and read yaw "
                "from entries of R that still depend on it"
            ),
            "lock-not-handled",
        )
    if _same_angles(got, (yaw + np.pi, pitch, 0.0)):
        raise NotYetRight(
            say(
                "{where}: your yaw is off by 180°: your lock formula holds at one lock only",
                where=where,
            ),
            say(
                "use entries that hold yaw ∓ roll in the same way at both locks: "
                "the second column of R"
            ),
            "lock-formula-one-sign",
        )
    if _same_angles(got, (-yaw, pitch, 0.0)):
        raise NotYetRight(
            say("{where}: your yaw has the wrong sign", where=where),
            say("mind the sign of R12 = -sin(yaw ∓ roll)"),
            "lock-yaw-sign",
        )
    if abs(got[2]) > ANGLE_TOL and close(sc.euler_zyx_to_matrix(*got), R, 1e-9):
        raise NotYetRight(
            say(
                "{where}: your angles rebuild R, but the convention at the lock is "
                "roll = 0 (you gave roll = {roll:.4g})",
                where=where,
                roll=got[2],
            ),
            say("at pitch = {lock} put all of yaw ∓ roll into yaw and set roll = 0", lock=lock),
            "lock-roll-not-zero",
        )


@exercise(
    "04.1",
    kind="implement",
    function="euler_from_matrix",
    todo="write the body of euler_from_matrix(R) and run the check again",
    verified="euler_from_matrix reads (yaw, pitch, roll) to 1e-10 rad with atan2, also "
    "from 1e-1 rad down to the float pi/2 next to both locks, tests the lock as the "
    "task says (cos(pitch) < 1e-12), and at the lock sets roll = 0 and keeps "
    "yaw ∓ roll in yaw",
    hints=(
        "Section 2 wrote each angle as an atan2 of two entries of R; at the lock "
        "(section 3) two of those entries vanish",
        "atan2 ignores a common positive factor: take pairs of entries that share "
        "cos(pitch), and for the pitch its own sine and cosine; at the lock only yaw ∓ "
        "roll survives, and the second column still holds it",
        "pitch = atan2(-R31, sqrt(R11² + R21²)), yaw = atan2(R21, R11), roll = "
        "atan2(R32, R33) (1-based); where sqrt(R11² + R21²) < 1e-12: roll = 0 and yaw = "
        "atan2(-R12, R22)",
    ),
    forbidden=(
        "slamcourse.matrix_to_euler_zyx",
        "slamcourse.quat_to_euler_zyx",
        "slamcourse.matrix_to_quat",
        "scipy.spatial.transform.Rotation",
    ),
)
def _check_euler_extraction(fn):
    for where, R, expected in (*_extraction_cases(), *_sweep_cases()):
        got = as_result_array(call(fn, R), (3,), say("(yaw, pitch, roll) {where}", where=where))
        if _same_angles(got, expected):
            continue
        _diagnose_extraction(got, expected, R, where)
        raise NotYetRight(
            say("wrong {where}: {mismatch}", where=where, mismatch=_angle_errors(got, expected))
        )


# --- 04.2 -------------------------------------------------------------------------------------

#: The given triples of 04.2 (radians): (40°, +90°, 25°) and (40°, -90°, 25°).
GIVEN_UP = np.deg2rad([40.0, 90.0, 25.0])
GIVEN_DOWN = np.deg2rad([40.0, -90.0, 25.0])


def _check_twin(answer, given, sign):
    lock = "+90°" if sign > 0 else "-90°"
    what = say("your triple for pitch = {lock}", lock=lock)
    got = as_result_array(answer, (3,), what)
    if np.any(np.abs(got) > 4 * np.pi):
        raise NotYetRight(
            say(
                "{what} {got} holds angles of more than two full turns: they look like degrees",
                what=what,
                got=fmt(got),
            ),
            say("give the angles in radians"),
        )
    if close(_wrapped(got - given), np.zeros(3), 1e-9):
        raise NotYetRight(
            say("{what} is the given triple itself (up to full turns)", what=what),
            say("find a different one: change yaw and roll together"),
        )
    if close(sc.euler_zyx_to_matrix(*got), sc.euler_zyx_to_matrix(*given), 1e-9):
        return
    wrong_rule = np.add if sign > 0 else np.subtract  # what the other lock would keep fixed
    if close(
        _wrapped(wrong_rule(got[0], got[2]) - wrong_rule(given[0], given[2])), 0.0, 1e-9
    ) and close(_wrapped(got[1] - given[1]), 0.0, 1e-9):
        diagnosis = (
            say(
                "{what} keeps yaw + roll, but at pitch = +90° the matrix depends on yaw - roll",
                what=what,
            )
            if sign > 0
            else say(
                "{what} keeps yaw - roll, but at pitch = -90° the matrix depends on yaw + roll",
                what=what,
            )
        )
        raise NotYetRight(
            diagnosis,
            say("shift yaw and roll by the same amount at +90°, by opposite amounts at -90°"),
        )
    difference = np.abs(sc.euler_zyx_to_matrix(*got) - sc.euler_zyx_to_matrix(*given)).max()
    raise NotYetRight(
        say(
            "{what} {got} gives another matrix: the largest difference is {difference:.3g}",
            what=what,
            got=fmt(got),
            difference=difference,
        ),
        say(
            "keep the pitch and change yaw and roll so that the surviving "
            "combination stays the same"
        ),
    )


@exercise(
    "04.2",
    kind="compute",
    todo="set triple_up and triple_down (radians) and run the check again",
    verified="both triples differ from the given ones and give the same matrices: at "
    "+90° only yaw - roll counts, at -90° only yaw + roll",
    hints=(
        "At the lock the matrix forgets one combination of yaw and roll",
        "R(yaw, ±90°, roll) depends on one combination of yaw and roll only (section "
        "3): change yaw and roll so that it stays the same",
        "at +90° the matrix depends on yaw - roll, at -90° on yaw + roll; keep that "
        "combination and change yaw",
    ),
)
def _check_twins(answer):
    require_attempt(answer, parts=True)
    triple_up, triple_down = parts_of(
        answer,
        2,
        say("expected the pair (triple_up, triple_down)"),
        say("check('04.2', (triple_up, triple_down))"),
    )
    _check_twin(triple_up, GIVEN_UP, +1)
    _check_twin(triple_down, GIVEN_DOWN, -1)


# --- 04.3 -------------------------------------------------------------------------------------


def _roll_diagnosis(letter: str):
    """What to tell someone who predicted ``letter`` in 04.3 (``None`` for no such choice)."""
    if letter == "a":
        return say(
            "near the lock a tiny change of R is not a tiny change of the angles: the "
            "smallest singular value of the Jacobian is about cos(pitch) = 1.7e-6, so "
            "1e-6 rad in R becomes about 1e-6 / 1.7e-6 rad (tens of degrees) in yaw and "
            "roll"
        )
    if letter == "c":
        return say(
            "nothing divides by cos(pitch): roll = atan2(R21, R22) of two small numbers, "
            "cos(p) sin(r) and cos(p) cos(r), and atan2 of small numbers is a perfectly "
            "finite angle, just a very sensitive one"
        )
    if letter == "d":
        return say(
            "roll is set to 0 only at the lock itself, when cos(pitch) < lock_tol = "
            "1e-15; at 89.9999° cos(pitch) is 1.7e-6, so the extraction returns the "
            "angles that rebuild the disturbed matrix"
        )
    return None


@exercise(
    "04.3",
    kind="predict",
    todo="set prediction to the letter of your choice and run the check again",
    verified="(b): near the lock a 1e-6 rad disturbance moves yaw and roll together by tens "
    "of degrees, while yaw - roll stays put",
    hints=(
        "Is the extraction continuous next to the lock, and how sensitive is it there?",
        "Near the lock the smallest singular value of the Jacobian of (yaw, pitch, "
        "roll) -> R is about cos(pitch)",
        "a change of R of size ε in the weak direction moves the angles by about ε / "
        "cos(pitch); atan2 of two small numbers is finite",
    ),
    reveal="What happens: R_true gives (yaw, pitch, roll) = (30.0000°, 89.99990°, 20.0000°), "
    "R_meas gives (51.0917°, 89.99986°, 41.0917°): roll jumps by 21°, yaw with it, "
    "and yaw - roll stays 10.0000°, while the two matrices differ by 1e-6. Near the "
    "lock the smallest singular value of the Jacobian of (yaw, pitch, roll) -> R is "
    "about cos(pitch) = 1.7e-6, in the direction yaw + roll; the extraction, its "
    "inverse, stretches a change of R in that direction by up to 1 / cos(pitch), "
    "6e5. Nothing is NaN: atan2 of two small numbers is a finite, very sensitive "
    "angle.",
)
def _check_roll_prediction(answer):
    require_attempt(answer, parts=True)
    if not isinstance(answer, str):
        raise WrongForm(
            say("expected one letter, got {got}", got=fmt(answer)), say('prediction = "x"')
        )
    letter = answer.strip().lower()
    if letter == "b":
        return
    if (diagnosis := _roll_diagnosis(letter)) is not None:
        raise NotYetRight(diagnosis)
    raise WrongForm(
        say("{answer} is not one of the choices a, b, c, d", answer=repr(answer)),
        say("answer with one letter"),
    )


# --- 04.4 -------------------------------------------------------------------------------------

_A, _B, _C = sp.symbols("a b c", real=True)
#: What survives of Rx(a) Ry(b) Rz(c) at b = +pi/2 and at b = -pi/2 (up to sign).
LOCKED_COMBINATIONS = (_A + _C, _A - _C)


def _as_combination(value, lock):
    """The student's expression in a and c (symbols matched by name), or a diagnosis."""
    expr = read_by_sympy(
        sp.sympify,
        value,
        say("at b = {lock}: expected a sympy expression in a and c", lock=lock),
        say("e.g. up = a - 2*c"),
    )
    if not isinstance(expr, sp.Expr) or isinstance(expr, sp.MatrixBase):
        raise NotYetRight(
            say(
                "at b = {lock}: expected one expression in a and c (the angle "
                "the matrix depends on), got {got}",
                lock=lock,
                got=type(expr).__name__,
            ),
            say("read it off the simplified matrix, e.g. sin(a - 2*c) -> a - 2*c"),
        )
    names = {s.name: s for s in expr.free_symbols}
    if "b" in names:
        raise NotYetRight(
            say("at b = {lock}: your expression {expr} still contains b", lock=lock, expr=expr),
            say("substitute b = ±pi/2 first"),
        )
    if set(names) - {"a", "c"} or not names:
        raise NotYetRight(
            say(
                "at b = {lock}: expected an expression in a and c, got {expr}", lock=lock, expr=expr
            ),
            say("use the symbols a and c of the task"),
        )
    return expr.subs({names[n]: {"a": _A, "c": _C}[n] for n in names})


def _same_up_to_sign(x, y) -> bool:
    return sp.simplify(x - y) == 0 or sp.simplify(x + y) == 0


def _check_sequence_matrix(value) -> None:
    """The student's ``R_xyz`` must be ``Rx(a) Ry(b) Rz(c)``, computed with the symbols a, b, c."""
    from slamcourse import symbolic as sym

    from ._symbolic import derived_from, sympy_answer, vanishes

    R = sympy_answer(value, (_A, _B, _C), "R_xyz")
    if R.shape != (3, 3):
        raise NotYetRight(
            say("R_xyz should be a 3 x 3 matrix, got shape {shape}", shape=R.shape),
            say("the product of three elementary rotations is 3 x 3"),
        )
    derived_from(
        R,
        (_B,),
        "R_xyz",
        say("build R_xyz from sym.rotx, sym.roty and sym.rotz, with b still a symbol"),
    )
    if vanishes(R - sym.rotx(_A) * sym.roty(_B) * sym.rotz(_C), (_A, _B, _C)):
        return
    if vanishes(R - sym.rotz(_C) * sym.roty(_B) * sym.rotx(_A), (_A, _B, _C)):
        raise NotYetRight(
            say("R_xyz is Rz(c) Ry(b) Rx(a), the product in the reversed order"),
            say("the X-Y-Z sequence is R = Rx(a) Ry(b) Rz(c)"),
            "reversed order",
        )
    raise NotYetRight(
        say("R_xyz is not Rx(a) Ry(b) Rz(c)"),
        say(
            "the X-Y-Z sequence is the product of the elementary rotations about x, "
            "y and z, in that order"
        ),
    )


@exercise(
    "04.4",
    kind="derive",
    todo="build R_xyz with sympy and set up and down to the surviving combinations of a "
    "and c, run the check again",
    verified="Rx(a) Ry(b) Rz(c) depends only on a + c at b = +90° and only on a - c at "
    "b = -90°: every sequence locks",
    hints=(
        "Build the product of the three elementary matrices in the order of the "
        "sequence, with b still a symbol",
        "Substitute b = ±pi/2 and simplify: the entries become sines and cosines of one "
        "combination of a and c",
        "R_y(90°) carries the z axis onto ±x, so R_z(c) after it acts like a rotation "
        "about x by ±c, which adds to a",
    ),
)
def _check_locked_combinations(answer):
    require_attempt(answer, parts=True)
    R_xyz, up, down = parts_of(
        answer,
        3,
        say("expected the triple (R_xyz, up, down)"),
        say("check('04.4', (R_xyz, up, down))"),
    )
    _check_sequence_matrix(R_xyz)
    up, down = _as_combination(up, "+pi/2"), _as_combination(down, "-pi/2")
    right_up, right_down = LOCKED_COMBINATIONS
    if _same_up_to_sign(up, right_up) and _same_up_to_sign(down, right_down):
        return
    if _same_up_to_sign(up, right_down) and _same_up_to_sign(down, right_up):
        raise NotYetRight(
            say(
                "you swapped the two: these are the Z-Y-X rules (yaw - roll at "
                "+90°), but for X-Y-Z the signs come out the other way round"
            ),
            say("simplify Rx(a) Ry(pi/2) Rz(c) itself rather than recalling Z-Y-X"),
        )
    for expr, right, lock in ((up, right_up, "+pi/2"), (down, right_down, "-pi/2")):
        if _same_up_to_sign(expr, right):
            continue
        offset = sp.simplify(expr - right)
        if not offset.free_symbols:
            raise NotYetRight(
                say(
                    "at b = {lock} your {expr} is the surviving combination "
                    "plus the constant {offset}: give the combination of a and c "
                    "itself",
                    lock=lock,
                    expr=expr,
                    offset=offset,
                ),
                say("drop the constant: the matrix entries are sin and cos of a ± c"),
            )
        raise NotYetRight(
            say(
                "at b = {lock} the matrix depends on one combination of a and c, "
                "and {expr} is not it",
                lock=lock,
                expr=expr,
            ),
            say(
                "look at the entries of the simplified matrix: which angle appears "
                "inside sin and cos?"
            ),
        )
