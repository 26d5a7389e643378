"""How a check compares the student's result with the right one and with the typical mistakes.

- :func:`as_result_array` turns what the student handed over into a float array of the expected
  shape, or says why it is none;
- :class:`Mistake` and :func:`diagnose` compare a wrong answer with the typical mistakes, so the
  feedback says *which* mistake was made ("you returned R^T instead of R"); an answer that is
  no catalogued mistake gets :func:`mismatch`: where and by how much it is off, never the
  expected value (for a compute or predict exercise, whose answer is a value, no number at all).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ._framework import VALUE_KINDS, NotYetRight, fmt, fmt_size, one_line, running
from ._language import english_of, say


def as_result_array(value, shape: tuple[int, ...], what: str) -> np.ndarray:
    """The student's result as a float array of ``shape``, or :class:`NotYetRight` saying why."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise NotYetRight(
            say("{what} should be numbers, got {got}", what=what, got=type(value).__name__),
            say("return a numpy array"),
        ) from None
    if arr.shape != shape:
        raise NotYetRight(
            say(
                "{what} should have shape {shape}, got {got}", what=what, shape=shape, got=arr.shape
            ),
            say("check the shape of what you return"),
        )
    if not np.all(np.isfinite(arr)):
        raise NotYetRight(
            say("{what} contains NaN or inf: {value}", what=what, value=fmt(arr)),
            say("look for a division by zero (e.g. by sin θ at θ = 0)"),
        )
    return arr


@dataclass(frozen=True)
class Mistake:
    """A typical wrong answer: what it would give, what to tell, a tip, and its name.

    ``diagnosis`` names the mistake and the case; ``hint`` is its tip, the idea that was missed
    (never the solution's code), not shown in exam mode. ``name`` is the short label a teacher's
    class report groups answers by; without one, the diagnosis is the name. ``tol``, if given, is
    the absolute tolerance within which an answer is recognised as this mistake, for a mistake
    that differs from the right answer by less than the check's own tolerance would allow for
    (an unstable formula, off by 1e-8 where the right one is good to 1e-12); without one,
    :func:`diagnose`'s tolerance.
    """

    value: object
    diagnosis: str
    hint: str
    name: str | None = None
    tol: float | None = None

    @property
    def label(self) -> str:
        """The name of the mistake: ``name``, or the diagnosis when it has none."""
        return self.name or one_line(english_of(self.diagnosis))


def close(a, b, tol: float = 1e-9) -> bool:
    """True if ``a`` and ``b`` have one shape and agree within ``tol`` (absolute)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= tol))


def _entry(index: tuple[int, ...]) -> str:
    if not index:
        return say("your value")
    return say("entry [{index}]", index=", ".join(str(i) for i in index))


def _relative_decade(relative: float) -> str:
    """The size of a relative error (at least 1e-3) in words, with no number of the answer."""
    if relative >= 0.1:
        return say("by more than 10 %")
    if relative >= 0.01:
        return say("by 1 % to 10 %")
    return say("by 0.1 % to 1 %")


def mismatch(got, expected, tol: float, conceal: bool) -> str:
    """Where and by how much ``got`` is off ``expected``, never the expected value.

    The entry that is off most is named. An error of less than 0.1 % of the result's largest
    entry is given to one significant digit against ``tol`` ("off by 3e-9, allowed 1e-12"), a
    larger one only as a decade ("off by more than 10 %"), so that a throwaway answer (zeros)
    does not learn the expected entries from the error. With ``conceal`` (an answer that is a
    value), no number is given at all: the decade, and whether the entry's sign is wrong (not
    even how many entries are off).
    """
    got, expected = np.asarray(got, dtype=float), np.asarray(expected, dtype=float)
    if got.shape != expected.shape:
        return say(
            "your result has shape {got}, expected shape {shape}",
            got=got.shape,
            shape=expected.shape,
        )
    error = np.abs(got - expected)
    index = np.unravel_index(int(np.argmax(error)), error.shape) if error.ndim else ()
    worst = float(error[index])
    scale = float(np.max(np.abs(expected))) if expected.size else 0.0
    relative = worst / scale if scale > 0 else math.inf
    off = int(np.sum(error > tol))
    count = (
        say(" ({off} of {size} entries are off)", off=off, size=error.size)
        if error.size > 1 and not conceal
        else ""
    )
    sign = ""
    if got[index] * expected[index] < 0 and min(abs(got[index]), abs(expected[index])) > tol:
        sign = say(" and has the wrong sign")
    allowed = fmt_size(tol)
    if not conceal and (relative < 1e-3 or scale == 0.0):  # small, or all right entries 0
        size = say("by {error}, more than the {tol} allowed", error=fmt_size(worst), tol=allowed)
    elif scale == 0.0:
        size = say("by more than the {tol} allowed", tol=allowed)
    elif relative < 1e-3:
        size = say(
            "by less than 0.1 % but more than the {tol} allowed (hand over the value as "
            "computed, not rounded)",
            tol=allowed,
        )
    else:
        size = _relative_decade(relative)
    return say(
        "{entry} is off {size}{sign}{count}",
        entry=_entry(tuple(int(i) for i in index)),
        size=size,
        sign=sign,
        count=count,
    )


def diagnose(
    got,
    expected,
    mistakes: Sequence[Mistake],
    where: str,
    tol: float = 1e-9,
    *,
    up_to_sign: bool = False,
    conceal: bool | None = None,
    case_first: bool = False,
):
    """Return if ``got`` matches ``expected``; else raise the diagnosis of the matching mistake.

    Parameters
    ----------
    got, expected : array_like
        The student's result and the right one.
    mistakes : sequence of Mistake
        The typical mistakes for this input, checked in order.
    where : str
        The case, for the generic diagnosis ("for v = [0, 0, 1]").
    tol : float
        Absolute tolerance of every comparison (of a mistake's, unless it has its own).
    up_to_sign : bool
        Accept ``-expected`` too, and recognise a mistake up to sign (quaternions: ``q`` and
        ``-q`` are one rotation).
    conceal : bool, optional
        Give no number in the generic diagnosis (see :func:`mismatch`). By default true for a
        compute or predict exercise, whose answer is a value.
    case_first : bool
        Put the case in front of a mistake's diagnosis, ``"{where}: {diagnosis}"``, as the
        generic diagnosis has it, so that each diagnosis of the catalogue says only what is
        wrong. Without it a diagnosis is shown as it is (one that names the case itself, or
        needs none).

    Raises
    ------
    NotYetRight
        With the matching mistake's diagnosis, tip and name; else with the generic mismatch,
        which says where and by how much ``got`` is off, never the expected value.
    """
    expected = np.asarray(expected, dtype=float)
    signs = (1.0, -1.0) if up_to_sign else (1.0,)
    if any(close(got, s * expected, tol) for s in signs):
        return
    for mistake in mistakes:
        m_tol = tol if mistake.tol is None else mistake.tol
        value = np.asarray(mistake.value, dtype=float)
        if any(close(got, s * value, m_tol) for s in signs):
            if case_first:
                diagnosis = say("{where}: {diagnosis}", where=where, diagnosis=mistake.diagnosis)
                mistake = replace(mistake, diagnosis=diagnosis)
            raise NotYetRight(mistake.diagnosis, mistake.hint, mistake.label)
    if up_to_sign and np.vdot(np.asarray(got, dtype=float).ravel(), expected.ravel()) < 0:
        expected = -expected
    if conceal is None:
        checking = running()
        conceal = checking is not None and checking.kind in VALUE_KINDS
    raise NotYetRight(
        say(
            "wrong {where}: {mismatch}", where=where, mismatch=mismatch(got, expected, tol, conceal)
        )
    )
