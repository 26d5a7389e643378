"""Checking answers that are sympy expressions: the tools of the "derive" exercises."""

from __future__ import annotations

from ._framework import NotAttempted, NotYetRight, is_placeholder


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
    import sympy as sp

    if is_placeholder(value):
        raise NotAttempted
    try:
        expr = sp.Matrix(value) if isinstance(value, list | tuple | sp.MatrixBase) else \
            sp.Matrix([sp.sympify(value, strict=True)])
    except (TypeError, ValueError, sp.SympifyError):
        raise NotYetRight(f"{what} should be a sympy expression, got {type(value).__name__}",
                          "build it from sympy symbols, e.g. with sp.Matrix([...])") from None
    by_name = {s.name: s for s in symbols}
    unknown = sorted(s.name for s in expr.free_symbols if s.name not in by_name)
    if unknown:
        raise NotYetRight(f"{what} contains symbols the task does not define: "
                          f"{', '.join(unknown)}",
                          f"use only {', '.join(sorted(by_name))}")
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
