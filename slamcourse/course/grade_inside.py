"""The grader's side inside the notebook's process: pin the checks first, grade answers later.

``python -m slamcourse grade`` runs a student notebook in a Jupyter kernel (a Python process of
its own) with cells of its own added (in memory, :mod:`~slamcourse.course.grade_cells`):

- a first cell calls :func:`start` before any of the student's code runs. It limits the
  output a cell sends (the grader keeps none), and imports the course's
  checks (``slamcourse.exercises``) from the grader's private copy of the package, never from
  the student's folder, and keeps a reference to every object the checks rely on: the
  attributes of the ``slamcourse`` modules (functions with their code, defaults and closures,
  the classes of the course with their methods, dict entries such as the registry of checks)
  and of ``builtins``, ``copy``, ``json``, ``math``, ``numpy``, ``numpy.linalg`` and ``sympy``.
- after each cell with a ``check("NN.k", answer)`` call (and at the end for an exercise without
  one), a cell calls :func:`grade`. It first compares that state with the pinned one: an object
  replaced since the start (``check`` redefined, ``slamcourse.exercises`` or ``numpy.allclose``
  patched, a module swapped in ``sys.modules``) makes the exercise ``tampered``. Otherwise it
  evaluates the answer expression in the notebook's namespace and runs the pinned check on it.
  The results (and how many hints the notebook asked for so far, per exercise:
  :func:`slamcourse.exercises.hint_counts`) go back as JSON, through :func:`result`, which the
  grader asks for with the
  cell's execute request (a user expression, answered on the shell channel): what the notebook
  prints plays no part.

This closes the obvious ways of faking a grade within the process; what the process can reach
outside it is the sandbox's business (:mod:`~slamcourse.course.grade_sandbox`).
"""

from __future__ import annotations

import dataclasses
import json
import sys
import types
from collections.abc import Callable

from .grade_language import Said

#: Modules whose attributes the checks rely on, besides the ``slamcourse`` modules.
WATCHED_MODULES = ("builtins", "copy", "json", "math", "numpy", "numpy.linalg", "sympy")
#: Names rebound by ipykernel itself while it runs (ipykernel sets ``input`` for each cell).
KERNEL_REBOUND = ("builtins.input",)
#: How deep :func:`_state` follows attributes: module -> registry -> exercise -> its check.
DEPTH = 3
#: Characters of stream output a cell keeps, and of one displayed value: the grader needs no
#: output, and a cell printing gigabytes must not make the process send them.
OUTPUT_LIMIT = 2_000_000
CUT = "\n[output cut by the grader]\n"
_NOT_DEFINED = object()


@dataclasses.dataclass
class Setup:
    """What :func:`start` keeps of the course and the notebook, before any student code runs:
    the functions the grading calls (so that rebinding the names does not reach them), the
    notebook's namespace, what was wrong already at the start, and the last results."""

    dumps: Callable[[object], str]
    eval: Callable[..., object]
    check: Callable[..., object]
    run_check: Callable[[str, object], object]
    hint_counts: Callable[[], dict[str, int]]
    namespace: dict[str, object]
    problems: list[str]
    results: str | None = None


_pinned: dict[str, object] = {}
_setup: Setup | None = None


def _watched(name: str) -> bool:
    return name != __name__ and (
        name in WATCHED_MODULES or name == "slamcourse" or name.startswith("slamcourse.")
    )


def _parts(name: str, obj, depth: int):
    """``(name, object)`` for ``obj`` and, up to ``depth`` levels, what it is made of."""
    yield name, obj
    if depth == 0:
        return
    if isinstance(obj, types.FunctionType):
        yield f"{name}.__code__", obj.__code__
        yield f"{name}.__defaults__", obj.__defaults__
        yield f"{name}.__kwdefaults__", obj.__kwdefaults__
        for number, cell in enumerate(obj.__closure__ or ()):
            try:
                contents = cell.cell_contents
            except ValueError:  # an empty cell
                continue
            yield from _parts(f"{name}.<closure {number}>", contents, depth - 1)
        return
    if isinstance(obj, type):
        attributes = vars(obj) if obj.__module__.startswith("slamcourse") else {}
    elif isinstance(obj, dict):
        attributes = obj
    elif dataclasses.is_dataclass(obj):
        attributes = vars(obj)
    else:
        return
    for key, value in list(attributes.items()):
        yield from _parts(f"{name}[{key!r}]", value, depth - 1)


def _state() -> dict[str, object]:
    """Every object the checks rely on, by a name saying where it was found."""
    state = {}
    for module_name, module in sorted(sys.modules.items()):
        if not _watched(module_name) or module is None:
            continue
        state[f"sys.modules[{module_name!r}]"] = module
        for attribute, value in list(vars(module).items()):
            if (
                attribute.startswith("__")
                and attribute != "__import__"
                or f"{module_name}.{attribute}" in KERNEL_REBOUND
            ):
                continue
            state.update(_parts(f"{module_name}.{attribute}", value, DEPTH))
    return state


def _size(data: dict) -> int:
    return sum(len(v) if isinstance(v, (str, bytes)) else len(str(v)) for v in data.values())


def _limit_outputs(shell) -> None:
    """Cut each cell's stream output after :data:`OUTPUT_LIMIT` characters, and replace a
    displayed value (or a cell's result) larger than that by a short note.

    Streams are cut where ipykernel's ``OutStream`` hands its buffer over to be sent (IPython
    wraps each cell's ``write`` for its history, so ``write`` itself is not the place).
    """
    stream_class = type(sys.stdout)
    flush_buffers = stream_class._flush_buffers
    sent: dict[tuple, int] = {}

    def limited(stream):
        for parent, data in flush_buffers(stream):
            key = (stream.name, parent.get("msg_id"))  # one count per stream and cell
            room = OUTPUT_LIMIT - sent.get(key, 0)
            sent[key] = sent.get(key, 0) + len(data)
            yield parent, data if len(data) <= room else data[: max(room, 0)] + CUT * (room > 0)

    stream_class._flush_buffers = limited
    publish, result = shell.display_pub.publish, shell.displayhook.write_format_data

    def small(data):
        return data if _size(data) <= OUTPUT_LIMIT else {"text/plain": CUT.strip()}

    shell.display_pub.publish = lambda data, *a, **k: publish(small(data), *a, **k)
    shell.displayhook.write_format_data = lambda data, *a, **k: result(small(data), *a, **k)


def start(package_dir: str) -> None:
    """Import the checks (with ``sys.path`` as the caller set it) and pin them.

    A ``slamcourse`` module that came from anywhere but ``package_dir`` (the grader's copy of
    the package) is noted: :func:`tampering` reports it for every exercise.
    """
    import builtins
    import copy  # noqa: F401 (pinned: the checks copy the student's inputs)
    import math  # noqa: F401

    import numpy.linalg  # noqa: F401
    from IPython import get_ipython

    import slamcourse.exercises

    slamcourse.exercises.load_all()
    problems = [
        Said(
            "{name} was imported from {file}, not from the course", name=name, file=module.__file__
        )
        for name, module in sys.modules.items()
        if name.startswith("slamcourse")
        and getattr(module, "__file__", None)
        and not module.__file__.startswith(package_dir)
    ]
    _limit_outputs(get_ipython())
    global _setup
    _setup = Setup(
        dumps=json.dumps,
        eval=builtins.eval,
        check=slamcourse.exercises.check,
        run_check=slamcourse.exercises._framework.run_check,
        hint_counts=slamcourse.exercises.hint_counts,
        namespace=get_ipython().user_ns,
        problems=problems,
    )
    _pinned.update(_state())


def tampering() -> list[str]:
    """What the notebook changed of what the checks rely on, since :func:`start`."""
    if not _pinned or _setup is None:
        return [Said("the grader's first cell did not run")]
    problems = list(_setup.problems)
    user_check = _setup.namespace.get("check", _NOT_DEFINED)
    if user_check is not _NOT_DEFINED and user_check is not _setup.check:
        problems.append(
            Said("the notebook's `check` is not slamcourse.exercises.check: it was redefined")
        )
    now = _state()
    changed = []
    for name, obj in _pinned.items():  # parents come before their parts: report the parent
        if now.get(name, _NOT_DEFINED) is not obj and not any(
            name.startswith(parent) and name[len(parent)] in ".[" for parent in changed
        ):
            changed.append(name)
    if changed:
        shown = ", ".join(changed[:3])
        if len(changed) > 3:
            shown = Said("{names} and {more} more", names=shown, more=len(changed) - 3)
        problems.append(Said("the notebook replaced {names}", names=shown))
    return problems


def evaluate(exercise_id: str, expression: str) -> dict:
    """The pinned check's verdict on ``expression`` evaluated in the notebook's namespace."""
    try:
        answer = _setup.eval(expression, _setup.namespace)
    except Exception as exc:  # an undefined answer is the student's error
        text = " ".join(str(exc).split())
        said = Said(
            "`{expression}` could not be evaluated: {error}",
            expression=expression,
            error=f"{type(exc).__name__}: {text}",
        )
        return {"status": "error", "mistake": None, "detail": said, "said": said.to_json()}
    feedback = _setup.run_check(exercise_id, answer)
    return {"status": feedback.status, "mistake": feedback.mistake, "detail": str(feedback)}


def grade(items: list[tuple[str, str, str | None]]) -> None:
    """Grade each ``(exercise_id, expression, other)``; :func:`result` gives the results.

    ``expression`` is what the course's check cell passes; ``other``, if not ``None``, is what
    the notebook's own check cell passes instead, graded too, for the teacher to see.
    """
    problems = tampering()
    results = []
    for exercise_id, expression, other in items:
        if problems:
            said = Said("{problems}", problems=problems)
            result = {"status": "tampered", "mistake": None, "detail": said, "said": said.to_json()}
        else:
            result = evaluate(exercise_id, expression)
            if other is not None:
                result["other"] = evaluate(exercise_id, other)
        results.append({"exercise": exercise_id, **result})
    _setup.results = _setup.dumps({"grades": results, "hints": _setup.hint_counts()})


def result() -> str:
    """The JSON of the last :func:`grade`'s results, ``{"grades": [...], "hints": {...}}`` (the
    grader asks for it with each cell)."""
    text, _setup.results = _setup.results, None
    return text
