"""What the grader's tests share: the command that grades a class, and what they read after.

``test_grade.py`` grades its class without the sandbox, ``test_grade_sandbox.py`` with it; both
run the same command line and compare the class folder's files before and after.
"""

import csv
import hashlib
from pathlib import Path

from slamcourse.course import cli


def grade_class(cls: Path, out: Path, timeout: float, sandbox: str, *options: str) -> int:
    """Run ``python -m slamcourse grade CLS --out OUT`` with two jobs; return its exit status.

    Parameters
    ----------
    cls, out : Path
        The class folder (one folder per submission) and the folder the grader writes.
    timeout : float
        Seconds each notebook may run (``--timeout``).
    sandbox : {"on", "off"}
        ``--sandbox``.
    *options : str
        Further command-line options, e.g. ``"--feedback"``.
    """
    return cli.main(
        [
            "grade",
            str(cls),
            "--out",
            str(out),
            "--jobs",
            "2",
            "--timeout",
            str(timeout),
            "--sandbox",
            sandbox,
            *options,
        ]
    )


def file_hashes(folder: Path) -> dict[str, str]:
    """The SHA-256 of every file below ``folder``, by its path relative to ``folder``."""
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def read_csv(path: Path) -> list[dict]:
    """The rows of a CSV file the grader wrote, as dicts keyed by its header."""
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f))
