"""Where the course's files are, and how the course tools write them.

Shared by :mod:`~slamcourse.course.build`, :mod:`~slamcourse.course.site` and
:mod:`~slamcourse.course.start`: the ``notebooks/`` folder of the checkout the package is
installed from, and a write that never leaves a half-written file behind.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def course_root() -> Path:
    """The ``notebooks/`` folder of the checkout this package is installed from."""
    return Path(__file__).resolve().parents[2] / "notebooks"


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder and a rename."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
