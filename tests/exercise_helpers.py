"""Find the exercises of a notebook and evaluate a student's (or the reference) answer to one.

An exercise is a code cell with the answer followed by a check cell ``check("NN.k", EXPR)``. The
answer cell may use ``np``, ``sp``, ``sc`` (slamcourse) and ``math``, and names it defines itself.
"""

import math
import re
from pathlib import Path

import nbformat
import numpy as np
import sympy as sp

import slamcourse as sc

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
CHECK_CALL = re.compile(r"""^check\(\s*["'](\d\d\.\d+)["']\s*,\s*(.+)\)\s*$""", re.MULTILINE)


def solution_notebooks():
    return sorted((NOTEBOOKS / "solutions").glob("[0-9][0-9]_*.ipynb"))


def exercises_in(path):
    """(exercise id, answer cell source, answer expression) for each check cell, in order."""
    nb = nbformat.read(path, as_version=4)
    code = [c.source for c in nb.cells if c.cell_type == "code"]
    found = []
    for i, src in enumerate(code):
        for match in CHECK_CALL.finditer(src):
            before = src[: match.start()].strip()
            found.append((match.group(1), before or code[i - 1], match.group(2)))
    return found


def evaluate_answer(cell_source, expression):
    """Run an answer cell in a fresh namespace and return the value of ``expression``."""
    namespace = {"np": np, "sp": sp, "sc": sc, "math": math}
    exec(compile(cell_source, "<answer cell>", "exec"), namespace)
    return eval(expression, namespace)
