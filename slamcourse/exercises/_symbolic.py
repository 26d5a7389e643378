"""Checking answers that are sympy expressions: the tools of the "derive" exercises."""

from __future__ import annotations

from collections.abc import Callable

from ._framework import NotYetRight, WrongForm, expected_got, require_attempt
from ._language import say

#: The name under which a result typed in (or simplified away) is reported.
TYPED_RESULT = "typed result"


def read_by_sympy(convert: Callable, value, expected: str, tip: str):
    """``convert(value)``: the student's value read by sympy (``sp.Matrix``, ``sp.sympify``).

    Where sympy cannot read it (a ``TypeError`` or a ``ValueError``, of which sympy's
    ``SympifyError`` is one), :class:`~._framework.WrongForm` with ``tip``; its diagnosis is
    ``expected`` (what the check asked for, ``"expected a sympy Matrix"``) and the type that
    came instead.
    """
    try:
        return convert(value)
    except (TypeError, ValueError):
        raise WrongForm(expected_got(expected, type(value).__name__), tip) from None


def _as_matrix(value):
    """``value`` as a sympy Matrix: a list, tuple or matrix as it is, one expression as 1x1."""
    import sympy as sp

    if isinstance(value, list | tuple | sp.MatrixBase):
        return sp.Matrix(value)
    return sp.Matrix([sp.sympify(value, strict=True)])


def sympy_answer(value, symbols, what: str):
    """A student's sympy answer as a ``sympy.Matrix``, its symbols replaced by the check's.

    A student may make ``a1`` with or without ``real=True``; two sympy symbols of one name but
    other assumptions are different symbols, so every free symbol is replaced by the check's
    symbol of the same name.

    Parameters
    ----------
    value : sympy Matrix, expression, or list of them
        What the student handed over.
    symbols : iterable of sympy.Symbol
        The symbols the task defines.
    what : str
        What the answer is, for the diagnosis ("your a x b").

    Raises
    ------
    NotAttempted
        For the placeholder.
    NotYetRight
        If ``value`` is no sympy expression or uses symbols the task does not define.
    """
    require_attempt(value)
    expr = read_by_sympy(
        _as_matrix,
        value,
        say("{what} should be a sympy expression", what=what),
        say("build it from sympy symbols, e.g. with sp.Matrix([...])"),
    )
    by_name = {s.name: s for s in symbols}
    unknown = sorted(s.name for s in expr.free_symbols if s.name not in by_name)
    if unknown:
        raise NotYetRight(
            say(
                "{what} contains symbols the task does not define: {names}",
                what=what,
                names=", ".join(unknown),
            ),
            say("use only {names}", names=", ".join(sorted(by_name))),
        )
    return expr.xreplace({s: by_name[s.name] for s in expr.free_symbols})


def vanishes(expr, angles) -> bool:
    r"""True if the sympy expression (or matrix) ``expr`` is zero for all values of ``angles``.

    Each :math:`\sin\alpha, \cos\alpha` becomes a pair of symbols :math:`s, c`, the result is
    expanded into a polynomial and reduced modulo :math:`s^2 + c^2 - 1` (these polynomials form
    a Groebner basis, so the remainder is zero exactly when the expression vanishes on the unit
    circles). That is exact and fast where ``sp.simplify`` of a 3x3 product of rotations takes
    seconds; an expression with other functions of the angles (``sin(2 a)``, ``tan a``) goes to
    ``sp.trigsimp``.
    """
    import sympy as sp

    terms = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    sines = sp.symbols(f"s0:{len(angles)}")
    cosines = sp.symbols(f"c0:{len(angles)}")
    to_polynomial = {}
    for a, s, c in zip(angles, sines, cosines, strict=True):
        to_polynomial[sp.sin(a)], to_polynomial[sp.cos(a)] = s, c
    circles = [s**2 + c**2 - 1 for s, c in zip(sines, cosines, strict=True)]
    for term in terms:
        poly = sp.expand(sp.sympify(term).subs(to_polynomial))
        if poly == 0:
            continue
        if poly.has(*angles):
            if sp.trigsimp(sp.expand(term)) != 0:
                return False
            continue
        if sp.reduced(poly, circles, *sines, *cosines)[1] != 0:
            return False
    return True


def derived_from(expr, given, what: str, how: str) -> None:
    """Require that ``expr`` was computed from the task's symbols, not typed in.

    A derivation hands over what sympy computes, before any simplification: ``R.T * R`` is a
    matrix of sines and cosines of the angles, ``R.trace()`` of a Rodrigues matrix still holds
    the axis components, which only the unit-axis constraint removes. A result typed in
    (``sp.eye(3)``, ``1``, ``1 + 2*cos(theta)``) or simplified to the answer contains none of
    ``given``, and is "not yet right".

    Parameters
    ----------
    expr : sympy expression or Matrix
        The student's answer (after :func:`sympy_answer`).
    given : iterable of sympy.Symbol
        The symbols that appear in every honest derivation and cancel only in its simplification.
    what : str
        What the answer is, for the diagnosis ("gram").
    how : str
        The hint: how to compute it from the given objects ("gram = R.T * R").

    Raises
    ------
    NotYetRight
        Named :data:`TYPED_RESULT`, if ``expr`` contains none of ``given``.
    """
    import sympy as sp

    names = sorted(s.name for s in given)
    free = (
        sp.sympify(expr).free_symbols if not isinstance(expr, sp.MatrixBase) else expr.free_symbols
    )
    if not {s.name for s in free} & set(names):
        raise NotYetRight(
            say(
                "{what} contains none of {names}: it was typed in (or "
                "simplified), not computed from the task's objects",
                what=what,
                names=", ".join(names),
            ),
            say("{how}, and hand it over unsimplified: the check does the simplification", how=how),
            TYPED_RESULT,
        )
