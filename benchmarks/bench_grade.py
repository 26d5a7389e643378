"""Time ``python -m slamcourse grade`` on a synthetic class.

Run from the repository root::

    python benchmarks/bench_grade.py --students 100 --jobs 2   # the README's class (long)
    python benchmarks/bench_grade.py --students 4 --jobs 2     # a few minutes, extrapolated

Each student gets the eight course notebooks that have exercises or not (all of
``notebooks/*.ipynb``): even-numbered students the solved versions, odd-numbered ones the
student versions (every check "not attempted"), so the class mixes full runs with empty ones.
It prints the wall time, the time per notebook, and that time scaled to 100 students.
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def make_class(root: Path, students: int) -> int:
    """Write the class into ``root``; return the number of notebooks."""
    count = 0
    for number in range(students):
        source = NOTEBOOKS / "solutions" if number % 2 == 0 else NOTEBOOKS
        folder = root / f"student{number:03d}"
        shutil.copytree(NOTEBOOKS / "data", folder / "data")
        for notebook in sorted(source.glob("*.ipynb")):
            shutil.copy(notebook, folder / notebook.name)
            count += 1
    return count


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=4)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        count = make_class(root / "class", args.students)
        began = time.perf_counter()
        subprocess.run([sys.executable, "-m", "slamcourse", "grade", str(root / "class"),
                        "--out", str(root / "out"), "--jobs", str(args.jobs)], check=True)
        seconds = time.perf_counter() - began
    per_notebook = seconds / count
    print(f"{args.students} students x {count // args.students} notebooks = {count} notebooks, "
          f"--jobs {args.jobs}: {seconds:.0f} s, {per_notebook:.2f} s per notebook; "
          f"100 students: about {per_notebook * 100 * count / args.students / 60:.0f} min")


if __name__ == "__main__":
    main()
