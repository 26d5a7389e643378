"""Exercise checks for the course notebooks.

In a notebook, after the answer cell::

    from slamcourse.exercises import check
    check("03.1", rodrigues)

shows exactly one line: ``Exercise 03.1: correct - ...``, ``... not attempted yet - ...`` or
``... not yet right - <diagnosis>. Hint: <hint>`` (in a notebook with a coloured mark; an
exercise with an explanation shows it below the line once an answer is given). The checks of
notebook ``NN`` live in the module ``slamcourse/exercises/nbNN.py``; how a check is written is in
``_framework.py``.
"""

from __future__ import annotations

import importlib

from ._framework import REGISTRY, run_check

__all__ = ["check", "load_all"]


def _load_notebook_checks(exercise_id: str) -> None:
    """Import the module with the checks of the exercise's notebook (``"03.1"`` -> ``nb03``)."""
    notebook = str(exercise_id).split(".")[0]
    if notebook.isdigit():
        try:
            importlib.import_module(f"{__name__}.nb{notebook}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.nb{notebook}":
                raise  # a broken check module is a bug of the course, not of the student
            # no such notebook: run_check reports the unknown id


def load_all() -> dict:
    """Import every notebook's checks and return the registry (id -> Exercise)."""
    for number in range(100):
        _load_notebook_checks(f"{number:02d}.0")
    return REGISTRY


def check(exercise_id: str, answer) -> None:
    """Show the feedback on ``answer`` to exercise ``exercise_id``.

    In a notebook it is displayed: a coloured mark and line in HTML, and as ``text/plain`` the
    one line (with the exercise's explanation below it once an answer is given); elsewhere that
    text is printed. It never raises, also when the student's code does; it does not change the
    student's objects (functions are called on copies of the test inputs); and it shows the
    same text every run.
    """
    _load_notebook_checks(exercise_id)
    feedback = run_check(exercise_id, answer)
    shell = _ipython()
    if shell is None:
        print(feedback.plain())
    else:
        shell.display_pub.publish({"text/plain": feedback.plain(),
                                   "text/html": feedback._repr_html_()})


def _ipython():
    """The running IPython shell, or ``None`` outside IPython."""
    try:
        from IPython import get_ipython
    except ImportError:
        return None
    return get_ipython()
