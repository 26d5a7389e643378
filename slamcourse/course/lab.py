"""``python -m slamcourse lab [DIR]``: the course opened in JupyterLab, in the student's folder.

The first command of the course. The command line first creates or updates the work folder with
:func:`slamcourse.course.start.start` (new notebooks are added, no file is overwritten), then
:func:`run_lab` starts JupyterLab in that folder on ``00_start_here.ipynb``. The folder is passed
to JupyterLab as one argument (no shell), so spaces and non-ASCII characters in it are fine.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

#: The work folder when none is given.
DEFAULT_WORK_DIR = Path.home() / "slam-work"

#: The notebook JupyterLab opens first.
FIRST_NOTEBOOK = "00_start_here.ipynb"


def lab_command(work_dir: Path) -> list[str]:
    """The command that starts JupyterLab serving ``work_dir`` and opening its first notebook."""
    return [sys.executable, "-m", "jupyterlab", f"--ServerApp.root_dir={work_dir.resolve()}",
            FIRST_NOTEBOOK]


def run_lab(work_dir: Path) -> int:
    """Run JupyterLab in ``work_dir`` until it is stopped; return its exit code."""
    try:
        return subprocess.call(lab_command(work_dir), cwd=work_dir)
    except KeyboardInterrupt:  # Ctrl-C stops JupyterLab: not an error of this command
        return 0
