"""``python -m slamcourse start DIR``: a work folder of the student's own.

Students work in a copy of the student notebooks, outside the repository, so that updating the
course (``git pull``) never conflicts with or overwrites their answers. Run again after an update,
``start`` adds the notebooks (and data files) that are new and never overwrites a file that
exists; it says what it copied and what it skipped. With ``--solutions`` it also copies the solved
notebooks into ``DIR/solutions/`` (to compare with once the exercises are done).
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from pathlib import Path

from .files import course_root


@dataclass
class StartReport:
    """Files copied into the work folder, and files left as they were."""

    copied: list[Path] = field(default_factory=list)
    skipped: list[Path] = field(default_factory=list)


def course_files(root: Path, solutions: bool = False) -> list[Path]:
    """The files a student works with, relative to ``root``: notebooks and their data, and with
    ``solutions`` the solved notebooks too (``solutions/NN_name.ipynb``)."""
    notebooks = sorted(p.relative_to(root) for p in root.glob("[0-9][0-9]_*.ipynb"))
    data = sorted(p.relative_to(root) for p in (root / "data").glob("*") if p.is_file())
    solved = sorted(p.relative_to(root) for p in root.glob("solutions/[0-9][0-9]_*.ipynb"))
    return notebooks + data + (solved if solutions else [])


def start(work_dir: Path, root: Path | None = None, solutions: bool = False) -> StartReport:
    """Copy the student notebooks and data (and with ``solutions`` the solved notebooks) into
    ``work_dir``, never overwriting a file.

    Raises
    ------
    FileNotFoundError
        If the course's notebooks are not where the installed package expects them.
    """
    root = root or course_root()
    if not (root / "00_start_here.ipynb").is_file():
        raise FileNotFoundError(f"the course notebooks are not in {root}; install slamcourse "
                                "from a checkout of the course (pip install -e .)")
    report = StartReport()
    for rel in course_files(root, solutions):
        target = work_dir / rel
        if target.exists():
            report.skipped.append(target)
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(root / rel, target)
        report.copied.append(target)
    return report
