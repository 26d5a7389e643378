"""How an exercise check works: a registry of checks and the tools they are written with.

A check is a function ``check_fn(answer)`` registered with :func:`exercise` (with ``function=``,
``check_fn(the student's function)``). It returns normally when the answer is right, and raises
:class:`NotYetRight` (a diagnosis, and perhaps a tip) or :class:`NotAttempted` when it is not.
:func:`run_check` turns that into the one line the student reads, and makes sure that nothing
the student wrote can make the check itself raise.

The line of a wrong answer says what is wrong, never the answer::

    Exercise 03.1: not yet right - <what is wrong>. Tip: <the mistake's tip>.
    Ask for a hint: hint("03.1")

(on one line; the tip only for a catalogued :class:`~._diagnosis.Mistake`). In exam mode
(``_hints.exam_mode``) it is ``Exercise 03.1: not yet right - <what is wrong>.`` alone: no tip,
no hint, no explanation.
The exercise's graded ``hints`` are shown one by one by ``hint("03.1")`` (``_hints.py``).

Tools for writing checks:

- :func:`call` calls the student's function on a *copy* of the test input and turns a placeholder
  result (``...`` or ``None``) into :class:`NotAttempted` and an exception into a diagnosis;
  :func:`require_attempt` does the same for an answer that is a value, and :func:`parts_of`
  takes an answer handed over as a tuple apart;
- ``_diagnosis.py``: :func:`~._diagnosis.as_result_array` turns what came back into a float
  array of the expected shape; :class:`~._diagnosis.Mistake` and
  :func:`~._diagnosis.diagnose` compare a wrong answer with the typical mistakes, so the
  feedback says *which* mistake was made ("you returned R^T instead of R").

The no-leak rule: nothing a wrong answer is told gives the answer away. A diagnosis names the
mistake and the case; :func:`~._diagnosis.diagnose`'s generic mismatch says which entry is off
and by how much but never prints the expected value, and for a compute or predict exercise
(whose answer *is* a value) only the relative size of the error in decades ("off by more than
10 %") and a wrong sign. Tips and hints name ideas and formulas, never the solution's code.

Tools for the instructions of a task: :func:`require_no_loop` (no Python loop in the student's
function, read from its source), :func:`expect_refusal` (the error the task asks for, and what its
message must say), :func:`prescribed_tolerance` (the tolerance the task prescribes, probed on both
sides), and the groups of equivalent shortcuts in ``_shortcuts.py`` (``INVERSES``) for
``forbidden=``.

Two options of :func:`exercise` keep an exercise honest:

- ``reveal``: the explanation of the answer (what a predict exercise shows afterwards). It is
  part of the feedback only once the student handed over an answer in the task's form (not the
  placeholder, not a :class:`WrongForm`, not one the check could not use), so a notebook run
  top to bottom untouched shows no answer, and a slip of form can be mended before it shows;
- ``forbidden``: the library functions the student's code re-derives (dotted names). While
  :func:`call` runs the student's function, they raise, and the feedback says to write the
  formula (see ``_shortcuts.py``).
"""

from __future__ import annotations

import contextvars
import copy
import functools
import html
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ._hints import exam_mode
from ._language import ENGLISH, Text, language, say, translate, untranslated
from ._shortcuts import ShortcutUsed, SourceUnavailable, loops_in, shortcuts_blocked

KINDS = ("implement", "compute", "derive", "predict")
#: The kinds whose answer is a value: their generic mismatch gives no number (see diagnose).
VALUE_KINDS = ("compute", "predict")
#: How many graded hints an exercise has: a nudge, the idea, the formula (and perhaps one more).
HINTS_PER_EXERCISE = (2, 4)


class NotYetRight(Exception):  # it is an outcome, not an error
    """The answer is wrong: ``diagnosis`` says what is wrong, ``hint`` (a tip) how to get on.

    ``mistake`` names the catalogued :class:`~._diagnosis.Mistake` that was recognised, if any.
    The tip names the idea that was missed, never the solution's code; exam mode does not show
    it.
    """

    def __init__(self, diagnosis: str, hint: str | None = None, mistake: str | None = None):
        if language() != ENGLISH:  # a text not written with say() cannot be translated
            untranslated.update(t for t in (diagnosis, hint) if t and not isinstance(t, Text))
        super().__init__(diagnosis)
        self.diagnosis = diagnosis
        self.hint = hint
        self.mistake = mistake


class WrongForm(NotYetRight):
    """The answer is not in the form the task asks for (another type or number of parts, a
    choice that is not offered): nothing is predicted yet, so the exercise's ``reveal`` text
    stays hidden until the answer is put in the task's form."""


class NotAttempted(Exception):
    """The answer is still the placeholder of the student notebook."""


@dataclass(frozen=True)
class Exercise:
    """One registered exercise: its id ``NN.k``, kind, task, what a pass verifies, and hints.

    ``hints`` are the graded hints ``hint("NN.k")`` shows one by one; ``reveal`` explains the
    answer once one is given; ``forbidden`` names the library functions that raise while the
    student's function runs.
    """

    id: str
    kind: str
    todo: str
    verified: str
    hints: tuple[str, ...]
    check: Callable[[object], None]
    reveal: str | None = None
    forbidden: tuple[str, ...] = ()


REGISTRY: dict[str, Exercise] = {}

#: The exercise whose check is running (read by :func:`call` and :func:`~._diagnosis.diagnose`).
_RUNNING: contextvars.ContextVar[Exercise | None] = contextvars.ContextVar("running", default=None)


def running() -> Exercise | None:
    """The exercise whose check is running (``None`` outside :func:`run_check`)."""
    return _RUNNING.get()


def exercise(
    exercise_id: str,
    *,
    kind: str,
    todo: str,
    verified: str,
    hints: Sequence[str],
    reveal: str | None = None,
    forbidden: Sequence[str] = (),
    function: str | None = None,
):
    """Register the decorated function as the check of exercise ``exercise_id``.

    Parameters
    ----------
    exercise_id : str
        ``"NN.k"``: notebook number and exercise number.
    kind : {"implement", "compute", "derive", "predict"}
        What the student does.
    todo : str
        What to fill in, shown while the answer is still the placeholder.
    verified : str
        What a pass has verified, shown with ``correct``. It claims only what the check proves
        on the exercise's whole domain.
    hints : sequence of 2 to 4 str
        The graded hints ``hint(exercise_id)`` shows one per call: a nudge, then the idea, then
        the formula (plain text), written for this exercise; never code or a recipe.
    reveal : str, optional
        The explanation of the answer, shown below the feedback line once the answer is no
        longer the placeholder (right or wrong), never before, never in exam mode.
    forbidden : sequence of str, optional
        Dotted names of the library functions or classes the exercise re-derives, e.g.
        ``("slamcourse.rotvec_to_matrix", "scipy.spatial.transform.Rotation")`` or
        ``_shortcuts.INVERSES``. While :func:`call` runs the student's function, each raises
        under every name it has; the feedback then says to write the formula.
    function : str, optional
        The name of the function the task asks the student to write (``"quat_product"``). The
        check is then called with that function, once :func:`student_function` has made sure
        that the answer is one (the placeholder is not attempted, anything else not a function
        is not yet right).
    """
    if kind not in KINDS:
        raise ValueError(f"kind: expected one of {KINDS}, got {kind!r}")
    if exercise_id in REGISTRY:
        raise ValueError(f"exercise {exercise_id} is registered twice")
    hints = tuple(hints) if not isinstance(hints, str) else (hints,)
    low, high = HINTS_PER_EXERCISE
    if not low <= len(hints) <= high or not all(isinstance(h, str) and h for h in hints):
        raise ValueError(
            f"hints of {exercise_id}: expected {low} to {high} texts (a nudge, the "
            f"idea, the formula), got {len(hints)}"
        )

    def register(check_fn):
        checks = check_fn if function is None else _given_function(check_fn, function)
        REGISTRY[exercise_id] = Exercise(
            exercise_id, kind, todo, verified, hints, checks, reveal, tuple(forbidden)
        )
        return check_fn

    return register


def _given_function(check_fn: Callable, name: str) -> Callable[[object], None]:
    """``check_fn`` as a check of the answer: called with the student's function ``name``."""

    @functools.wraps(check_fn)
    def check(answer) -> None:
        check_fn(student_function(answer, name))

    return check


def one_line(text: str) -> str:
    """Fold a message onto one line (exception messages may span several)."""
    return " ".join(str(text).split())


def fmt(value) -> str:
    """Short one-line rendering of a number or an array (an input or the student's own value)."""
    if isinstance(value, (np.ndarray, list, tuple)):
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            return one_line(repr(value))
        if arr.ndim == 0:
            return fmt(float(arr))
        return "[" + ", ".join(fmt(row) for row in arr) + "]"
    if isinstance(value, (float, np.floating)):
        return f"{round(float(value), 12) + 0.0:.4g}"
    return one_line(repr(value))


def fmt_size(size: float) -> str:
    """A size of an error to one significant digit: ``3e-09`` as ``3e-9``, 0.04 as ``0.04``.

    A size whose first digit is 1 gets two (``1.4e-13``), so that it differs from a tolerance
    of ``1e-13`` that it exceeds.
    """
    digits = 1 if f"{float(size):.0e}"[0] == "1" else 0
    text = (
        f"{float(size):.{digits}e}".replace(".0e", "e")
        if size < 1e-3 or size >= 1e4
        else f"{float(size):.{digits + 1}g}"
    )
    return re.sub(r"e([+-])0*(\d)", lambda m: f"e{m[1].replace('+', '')}{m[2]}", text)


def is_placeholder(value) -> bool:
    """True for what the student notebook leaves to fill in: ``...`` or ``None``."""
    return value is Ellipsis or value is None


def require_attempt(answer, *, parts: bool = False) -> None:
    """Raise :class:`NotAttempted` while ``answer`` is still the placeholder.

    With ``parts``, a tuple or list that still holds a placeholder (``(R, ...)``) is not
    attempted either.
    """
    if is_placeholder(answer) or (
        parts and isinstance(answer, tuple | list) and any(is_placeholder(a) for a in answer)
    ):
        raise NotAttempted


def expected_got(expected: str, got: str) -> Text:
    """The diagnosis of a value of the wrong kind: ``"{expected}, got {got}"``."""
    return say("{expected}, got {got}", expected=expected, got=got)


def _what_came(value, count: int, each: type | tuple[type, ...]) -> str:
    """What a value that :func:`parts_of` refuses is: its type, its length, or its odd part."""
    if not isinstance(value, tuple | list):
        return type(value).__name__
    if len(value) != count:
        return say("a {type} of length {n}", type=type(value).__name__, n=len(value))
    odd = next(i for i, part in enumerate(value) if not isinstance(part, each))
    return say(
        "a {type} whose item {i} is {item}",
        type=type(value).__name__,
        i=odd + 1,
        item=type(value[odd]).__name__,
    )


def parts_of(
    value, count: int, expected: str, tip: str, *, each: type | tuple[type, ...] = object
) -> tuple:
    """The ``count`` parts of an answer (or a result) handed over as a tuple or list.

    Anything else, another number of parts, or a part that is no instance of ``each`` (``str``
    for letters) is :class:`WrongForm` with ``tip``; its diagnosis is ``expected`` (what the
    check asked for, ``"expected a pair (axis, angle)"``) followed by what came instead: the
    type, the length of a tuple or list of another length, or the first part of another type.
    """
    if not (
        isinstance(value, tuple | list)
        and len(value) == count
        and all(isinstance(part, each) for part in value)
    ):
        raise WrongForm(expected_got(expected, _what_came(value, count, each)), tip)
    return tuple(value)


def student_function(answer, name: str):
    """Return ``answer`` if it is a function; the placeholder gives :class:`NotAttempted`."""
    if is_placeholder(answer):
        raise NotAttempted
    if not callable(answer):
        raise NotYetRight(
            say("expected the function {name}, got {got}", name=name, got=type(answer).__name__),
            say("pass the function itself: check(..., {name})", name=name),
        )
    return answer


def _run(fn, args):
    """``fn(*deep copies of args)`` with the running exercise's shortcuts blocked."""
    running = _RUNNING.get()
    try:
        with shortcuts_blocked(running.forbidden if running else (), fn) as allowed:
            return allowed(*copy.deepcopy(args))
    except ShortcutUsed as used:
        raise NotYetRight(
            say(
                "your code calls {name}, the library function this exercise asks you to write",
                name=used.name,
            ),
            say("write the formula yourself, as the task asks"),
            "library shortcut",
        ) from None


def call(fn, *args):
    """Call the student's ``fn`` on deep copies of ``args`` and return what it returns.

    A placeholder result raises :class:`NotAttempted`; an exception inside the student's code
    becomes :class:`NotYetRight` naming its type and message. While ``fn`` runs, the running
    exercise's ``forbidden`` library functions raise; using one is "not yet right" too.
    """
    try:
        result = _run(fn, args)
    except NotYetRight:
        raise
    except Exception as exc:  # any error of the student's code is feedback
        shown = ", ".join(fmt(a) for a in args)
        raise NotYetRight(
            say(
                "your code raised {error}: {message} (for input {input})",
                error=type(exc).__name__,
                message=one_line(exc),
                input=shown,
            )
        ) from None
    if is_placeholder(result):
        raise NotAttempted
    return result


def expect_refusal(
    fn,
    *args,
    where: str,
    error: type[Exception] = ValueError,
    mentions: Sequence[tuple[str, Callable[[str], bool]]] = (),
) -> str:
    """Call ``fn(*args)``, which the task says must raise ``error``; return its message.

    Parameters
    ----------
    fn : callable
        The student's function.
    *args
        An input the task says to refuse.
    where : str
        The input, for the diagnosis ("for M = ..., not skew-symmetric (max |M + M^T| = 0.2)").
    error : exception class
        What the task asks to raise.
    mentions : sequence of (str, callable)
        What the message must say: ``(what, test)`` pairs, e.g. :func:`number_near`'s; a message
        for which ``test(message)`` is false is "not yet right" and told ``what`` it lacks.

    Raises
    ------
    NotYetRight
        Named ``"not refused"`` if ``fn`` returns, ``"wrong exception"`` if it raises another
        exception, ``"error message"`` if the message lacks something.
    """
    name = error.__name__
    try:
        result = _run(fn, args)
    except NotYetRight:
        raise
    except error as exc:
        message = one_line(exc)
        for what, test in mentions:
            if not test(message):
                raise NotYetRight(
                    say(
                        "{where}, your {error} says {message}, which does not say {what}",
                        where=where,
                        error=name,
                        message=repr(message),
                        what=what,
                    ),
                    say("the task asks that the message say {what}", what=what),
                    "error message",
                ) from None
        return message
    except Exception as exc:  # any error of the student's code is feedback
        raise NotYetRight(
            say(
                "{where}, your code raised {got}: {message}; the task asks for a {error}",
                where=where,
                got=type(exc).__name__,
                message=one_line(exc),
                error=name,
            ),
            say("raise {error}(...) yourself", error=name),
            "wrong exception",
        ) from None
    if is_placeholder(result):
        raise NotAttempted
    raise NotYetRight(
        say(
            "{where}, your code returned {result} instead of raising {error}",
            where=where,
            result=fmt(result),
            error=name,
        ),
        say("check the condition first and raise before computing"),
        "not refused",
    )


def number_near(size: float, factor: float = 3.0) -> tuple[str, Callable[[str], bool]]:
    """A ``mentions`` entry of :func:`expect_refusal`: the message states ``size`` roughly.

    True if some number in the message lies within ``factor`` of ``size`` (so ``0.2``, ``0.1``
    and ``2.0e-01`` all state a deviation of 0.2, and a message without a number does not).
    """
    numbers = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")

    def states(message: str) -> bool:
        for text in numbers.findall(message):
            value = abs(float(text))
            if size / factor <= value <= size * factor:
                return True
        return False

    return say("how large it is (about {size})", size=fmt_size(size)), states


def prescribed_tolerance(
    fn,
    make_args: Callable[[float], tuple],
    tol: float,
    what: str,
    *,
    error: type[Exception] = ValueError,
) -> None:
    """The task prescribes the tolerance ``tol``: inputs on both sides of it are tried.

    ``make_args(deviation)`` builds an input that is off by ``deviation`` in the measure the task
    defines (e.g. ``max |M + M^T|``). Deviations of ``tol / 10`` and ``tol / 2`` must be accepted,
    ``2 tol`` and ``10 tol`` refused with ``error``: a student's tolerance a factor 2 or more
    from the prescribed one fails.

    Raises
    ------
    NotYetRight
        Named ``"tolerance too tight"`` or ``"tolerance too loose"``.
    """
    name = error.__name__
    tip = say("use the tolerance the task prescribes, {tol}", tol=fmt_size(tol))

    def off_by(deviation: float) -> dict[str, str]:
        """The fields of a diagnosis for an input off by ``deviation``."""
        return {"what": what, "deviation": fmt_size(deviation), "tol": fmt_size(tol), "error": name}

    for deviation in (tol / 10, tol / 2):
        try:
            _run(fn, make_args(deviation))
        except NotYetRight:
            raise
        except error as exc:
            raise NotYetRight(
                say(
                    "for {what} off by {deviation}, within the prescribed "
                    "tolerance {tol}, your code raised {error}: {message}",
                    **off_by(deviation),
                    message=one_line(exc),
                ),
                tip,
                "tolerance too tight",
            ) from None
        except Exception:  # other errors are the other cases' business
            pass
    for deviation in (2 * tol, 10 * tol):
        try:
            _run(fn, make_args(deviation))
        except NotYetRight:
            raise
        except Exception:  # refused as asked; another error is the other cases' business
            continue
        raise NotYetRight(
            say(
                "for {what} off by {deviation}, beyond the prescribed tolerance "
                "{tol}, your code did not raise {error}",
                **off_by(deviation),
            ),
            tip,
            "tolerance too loose",
        )


def require_no_loop(fn, name: str) -> None:
    """The task asks for ``name`` without a Python loop: read its source and make sure.

    ``for`` and ``while`` loops, comprehensions and generator expressions, and the loops in
    disguise (``map``, ``np.vectorize``, ``np.apply_along_axis``, ...) count, in ``fn`` and in
    the functions of the student's own namespace that it calls.

    Raises
    ------
    NotYetRight
        Named ``"loop"``, or ``"source unavailable"`` if the source of ``fn`` cannot be read.
    """
    try:
        found = loops_in(fn)
    except SourceUnavailable as missing:
        raise NotYetRight(
            say(
                "the check cannot read the source of {source}, which it needs "
                "to see that {name} has no loop",
                source=missing.name,
                name=name,
            ),
            say(
                "define the function with def in a notebook cell (or a .py "
                "file), not with exec or as a compiled object"
            ),
            "source unavailable",
        ) from None
    if found:
        raise NotYetRight(
            say(
                "{name} uses a Python loop ({loop}): the task asks for it without one",
                name=name,
                loop=found[0],
            ),
            say(
                "let numpy work on whole arrays at once: arithmetic, slicing and "
                "broadcasting act on every row"
            ),
            "loop",
        )


#: What a check can say of an answer.
STATUSES = ("correct", "not attempted", "wrong")


class Feedback(str):
    """The one line of feedback of a check, with what a grader needs to know about it.

    It is the line itself (a ``str``: printing it prints the line), and carries

    - ``exercise_id``: the exercise, ``"NN.k"``;
    - ``status``: one of :data:`STATUSES`;
    - ``mistake``: the name of the catalogued mistake the check recognised, else ``None``;
    - ``reveal``: the explanation shown below the line, else ``None``.
    """

    exercise_id: str
    status: str
    mistake: str | None
    reveal: str | None

    def __new__(
        cls,
        line: str,
        exercise_id: str,
        status: str,
        mistake: str | None = None,
        reveal: str | None = None,
    ):
        if status not in STATUSES:
            raise ValueError(f"status: expected one of {STATUSES}, got {status!r}")
        feedback = super().__new__(cls, line)
        feedback.exercise_id, feedback.status, feedback.mistake = exercise_id, status, mistake
        feedback.reveal = reveal
        return feedback

    def plain(self) -> str:
        """The text a notebook shows: the line, then the explanation if there is one."""
        return str(self) if self.reveal is None else f"{self}\n{self.reveal}"

    def _repr_pretty_(self, printer, cycle) -> None:
        """``text/plain`` in IPython: :meth:`plain`, without the quotes of a str's repr."""
        printer.text(self.plain())

    def _repr_html_(self) -> str:
        """A coloured mark and line: green correct, grey not attempted, red-orange wrong."""
        mark, colour = _LOOK[self.status]
        reveal = (
            ""
            if self.reveal is None
            else f'<div style="margin:0.3em 0 0 1.6em">{html.escape(self.reveal)}</div>'
        )
        return (
            f'<div class="slamcourse-feedback slamcourse-{self.status.replace(" ", "-")}" '
            f'style="border-left:4px solid {colour};padding:0.2em 0.6em">'
            f'<span style="color:{colour};font-weight:bold">{mark}</span> '
            f"{html.escape(str(self))}{reveal}</div>"
        )


#: The mark and colour of each status in the HTML display of a :class:`Feedback`.
_LOOK = {
    "correct": ("\u2714", "#2e7d32"),
    "not attempted": ("\u25cb", "#757575"),
    "wrong": ("\u2718", "#d84315"),
}


def _sentence(text: str) -> str:
    """One line ending in a full stop (or the ``?``/``!``/``.`` it has; in Chinese ``。``)."""
    text = one_line(text)
    return (
        text
        if text.endswith((".", "?", "!", "。", "？", "！"))
        else say("{sentence}.", sentence=text)
    )


def wrong_line(exercise_id: str, diagnosis: str, tip: str | None = None) -> str:
    """The line of a wrong answer: the diagnosis, then (not in exam mode) the tip and the offer.

    ``Exercise 03.1: not yet right - <diagnosis>. Tip: <tip>. Ask for a hint: hint("03.1")``.
    """
    line = say(
        "Exercise {id}: not yet right - {diagnosis}", id=exercise_id, diagnosis=_sentence(diagnosis)
    )
    if exam_mode():
        return line
    if tip:
        line += say(" Tip: {tip}", tip=_sentence(tip))
    if exercise_id in REGISTRY:
        line += say(' Ask for a hint: hint("{id}")', id=exercise_id)
    return line


def run_check(exercise_id: str, answer) -> Feedback:
    """The :class:`Feedback` on ``answer`` to exercise ``exercise_id``; never raises."""
    ex = REGISTRY.get(exercise_id)
    if ex is None:
        known = ", ".join(sorted(REGISTRY)) or "none loaded"
        return Feedback(
            wrong_line(
                exercise_id,
                say("there is no exercise {id} (known: {known})", id=exercise_id, known=known),
            ),
            exercise_id,
            "wrong",
        )
    reveal = None if exam_mode() or ex.reveal is None else translate(ex.reveal)
    token = _RUNNING.set(ex)
    try:
        ex.check(answer if callable(answer) else copy.deepcopy(answer))
    except NotAttempted:
        return Feedback(
            say(
                "Exercise {id}: not attempted yet - {todo}", id=exercise_id, todo=translate(ex.todo)
            ),
            exercise_id,
            "not attempted",
        )
    except NotYetRight as wrong:
        return Feedback(
            wrong_line(exercise_id, wrong.diagnosis, wrong.hint),
            exercise_id,
            "wrong",
            wrong.mistake,
            None if isinstance(wrong, WrongForm) else reveal,
        )
    except Exception as exc:  # the check must never raise at the student
        return Feedback(
            wrong_line(
                exercise_id,
                say(
                    "the check could not use your answer ({error}: {message})",
                    error=type(exc).__name__,
                    message=one_line(exc),
                ),
            ),
            exercise_id,
            "wrong",
        )
    finally:
        _RUNNING.reset(token)
    return Feedback(
        say("Exercise {id}: correct - {verified}", id=exercise_id, verified=translate(ex.verified)),
        exercise_id,
        "correct",
        reveal=reveal,
    )
