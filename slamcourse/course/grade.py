"""``python -m slamcourse grade PATH...``: grade a class's notebooks with the course's checks.

Each notebook found under the PATHs runs top to bottom in a fresh Jupyter kernel, in a temporary
copy of its folder (:mod:`slamcourse.course.grade_notebook`); the grade of each exercise comes from
the course's own checks, run in that kernel on the answers the notebook defines
(:mod:`slamcourse.course.grade_inside`), never from what the notebook prints. It writes, in
``--out`` (default ``./grades``):

- ``grades.csv``: ``submission,notebook,exercise,status,mistake,detail,hints``, one row per
  exercise;
- ``summary.csv``: per submission and notebook, the exercises correct out of the total, the
  score and percent (:mod:`slamcourse.course.grade_scores`, ``--points``);
- ``scores.csv``: per submission, its score over every exercise graded in the class;
- ``report.html``: the class at a glance, per exercise a bar of the class's statuses and its
  most frequent mistakes, then a table per student (:mod:`slamcourse.course.grade_report`);
- with ``--feedback``, ``feedback/<submission>.html``: one page per student
  (:mod:`slamcourse.course.grade_feedback`).

``--lang zh`` writes ``report.html``, the feedback pages and the summary line in Chinese
(:mod:`slamcourse.course.grade_language`); the CSV files are the same in every language. A
class's notebooks may be English or Chinese (``notebooks/zh/``): the exercise ids, statuses and
mistake names are the same, and the check lines quoted are in the notebook's language.

Each kernel runs in a bubblewrap sandbox where one works (``--sandbox``,
:mod:`slamcourse.course.grade_sandbox`).

The submission of a notebook is, for a folder PATH, the first path component below it (the
notebook's name without ``.ipynb`` for a notebook right in PATH), for a file PATH the name of
the file's folder. Folders named ``solutions`` and hidden folders (``.ipynb_checkpoints``,
``.git``) are skipped, and so are symbolic links.

Exit status: 0 when every notebook was graded (whatever the students scored), 1 if the grader
could not run some notebook (its rows say why), 2 on a usage error.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from ..exercises import load_all
from .grade_language import ENGLISH, LANGUAGES, Said, in_language, words
from .grade_notebook import grade_notebook
from .grade_plan import load_course
from .grade_report import write_outputs
from .grade_sandbox import Limits, SandboxError, choose
from .grade_scores import PointsError, read_points
from .grade_types import PLAIN, Grade, Job, Result, Settings
from .progress import progress

SKIPPED_FOLDERS = ("solutions",)
DEFAULT_TIMEOUT = 120.0
DEFAULT_MEMORY_GIB = 2.0
CPU_MARGIN = 30  # seconds of CPU a sandboxed process may use beyond --timeout


class UsageError(Exception):
    """A PATH that does not exist, or nothing to grade."""


def _skipped(name: str) -> bool:
    return name.startswith(".") or name in SKIPPED_FOLDERS


def _notebooks_below(folder: Path) -> list[Path]:
    """Every ``*.ipynb`` below ``folder``, without skipped folders and symbolic links."""
    found = []
    for top, folders, files in os.walk(folder):
        folders[:] = sorted(f for f in folders if not _skipped(f))
        found += [
            Path(top, f)
            for f in sorted(files)
            if f.endswith(".ipynb") and not Path(top, f).is_symlink()
        ]
    return sorted(found)


def find_jobs(paths: list[str], timeout: float) -> list[Job]:
    """The notebooks to grade under ``paths``, each with its submission and notebook name.

    Raises
    ------
    UsageError
        If a path does not exist or no notebook is found.
    """
    jobs, seen = [], set()
    for given in paths:
        path = Path(given)
        if path.is_file():
            named = [(path, path.resolve().parent.name, path.name)]
        elif path.is_dir():
            named = []
            for notebook in _notebooks_below(path):
                parts = notebook.relative_to(path).parts
                submission = parts[0] if len(parts) > 1 else notebook.stem
                named.append((notebook, submission, "/".join(parts[1:]) or notebook.name))
        else:
            raise UsageError(f"no such file or folder: {given}")
        for notebook, submission, name in named:
            if notebook.resolve() not in seen:
                seen.add(notebook.resolve())
                jobs.append(Job(str(notebook), submission, name, timeout))
    if not jobs:
        raise UsageError(f"no notebooks (*.ipynb) found in {' '.join(paths)}")
    return jobs


def describe(result: Result, tr: Callable[..., str] = ENGLISH) -> str:
    """How the progress report names a graded notebook: ``alice 01_x.ipynb: 3 of 4 correct``
    (in the report's language, ``tr``)."""
    correct = sum(g.status == "correct" for g in result.grades)
    said = in_language(result.note, tr) or tr(
        "{correct} of {total} correct", correct=correct, total=len(result.grades)
    )
    return f"{result.job.submission} {result.job.notebook}: {said}"


def _failed(job: Job, error: BaseException) -> Result:
    """The result of a notebook whose grading process itself failed."""
    detail = Said(
        "the grader could not grade it: {error}", error=f"{type(error).__name__}: {error}"
    )
    return Result(job, [Grade(job.submission, job.notebook, "", "error", "", detail)], failed=True)


def _as_graded(futures: dict, jobs: list[Job]):
    """``(number, result)`` of each job as its notebook is graded (a failure is a result too)."""
    for future in as_completed(futures):
        number = futures[future]
        try:
            yield number, future.result()
        except Exception as exc:  # one broken notebook must not stop the run
            yield number, _failed(jobs[number], exc)


def grade_all(
    jobs: list[Job],
    n_jobs: int,
    stream=None,
    settings: Settings = PLAIN,
    tr: Callable[..., str] = ENGLISH,
) -> list[Result]:
    """Grade every job with ``n_jobs`` notebooks at once; results in the order of ``jobs``.

    Each notebook is reported on ``stream`` (default stderr) as it is graded, by
    :func:`~slamcourse.course.progress.progress`: a bar on a terminal, else a line each, in the
    language of ``tr``.
    """
    course = load_course()
    results: dict[int, Result] = {}
    with ProcessPoolExecutor(max_workers=n_jobs) as pool:
        futures = {
            pool.submit(grade_notebook, job, course, settings): number
            for number, job in enumerate(jobs)
        }
        graded = progress(
            _as_graded(futures, jobs),
            len(jobs),
            "grade",
            lambda item: describe(item[1], tr),
            stream,
        )
        for number, result in graded:
            results[number] = result
    return [results[number] for number in range(len(jobs))]


def add_arguments(parser) -> None:
    """The arguments of ``grade`` on an ``argparse`` parser."""
    parser.add_argument(
        "paths",
        nargs="+",
        metavar="PATH",
        help="notebooks, or folders searched for *.ipynb (one folder below a "
        "folder PATH per student)",
    )
    parser.add_argument(
        "--out",
        default="grades",
        help="folder for grades.csv, summary.csv, scores.csv, report.html (default: grades)",
    )
    parser.add_argument(
        "--timeout",
        type=float,
        default=DEFAULT_TIMEOUT,
        help=f"seconds each notebook may run (default: {DEFAULT_TIMEOUT:g})",
    )
    parser.add_argument(
        "--jobs",
        type=int,
        default=os.cpu_count() or 1,
        help="notebooks graded at once (default: the number of cores)",
    )
    parser.add_argument(
        "--sandbox",
        choices=("auto", "on", "off"),
        default="auto",
        help="run each kernel in a bubblewrap sandbox (Linux): auto (default) "
        "where bwrap works, on (or fail), off",
    )
    parser.add_argument(
        "--points",
        metavar="FILE",
        help='points per exercise, a .toml ("03.1" = 2) or .csv '
        "(exercise,points) file (default: one point each)",
    )
    parser.add_argument(
        "--feedback",
        action="store_true",
        help="also write feedback/<submission>.html, one page per student",
    )
    parser.add_argument(
        "--exam",
        action="store_true",
        help="run the notebooks in the checks' exam mode (no tips, hints off)",
    )
    parser.add_argument(
        "--lang",
        choices=LANGUAGES,
        default="en",
        help="the language of report.html, the feedback pages and the summary "
        "line (default: en; the CSV files are the same in every language)",
    )
    parser.add_argument(
        "--memory",
        type=float,
        default=DEFAULT_MEMORY_GIB,
        metavar="GIB",
        help="in the sandbox, GiB of memory each process may use (default: "
        f"{DEFAULT_MEMORY_GIB:g})",
    )


def summary_line(
    results: list[Result], out: Path, sandbox: str, feedback: bool, lang: str = "en"
) -> str:
    """What the command prints at the end, in ``lang``: the counts and the files written."""
    tr = words(lang)
    jobs = [r.job for r in results]
    files = [str(out / name) for name in ("grades.csv", "summary.csv", "scores.csv", "report.html")]
    files += [str(out / "feedback")] if feedback else []
    return tr(
        "{notebooks} notebooks of {submissions} submissions ({graded} with exercises): "
        "{correct} of {total} exercises correct. Wrote {files}. Sandbox: {sandbox}.",
        notebooks=len(jobs),
        submissions=len({j.submission for j in jobs}),
        graded=sum(bool(r.grades) for r in results),
        correct=sum(g.status == "correct" for r in results for g in r.grades),
        total=sum(len(r.grades) for r in results),
        sandbox=sandbox,
        files=tr("{files} and {last}", files=tr(", ").join(files[:-1]), last=files[-1]),
    )


def run(args) -> int:
    """Grade, write the outputs, print where they are; return the exit status."""
    try:
        if args.timeout <= 0 or args.jobs < 1 or args.memory <= 0:
            raise UsageError(
                f"--timeout and --memory must be > 0 and --jobs >= 1, got "
                f"--timeout {args.timeout:g} --memory {args.memory:g} "
                f"--jobs {args.jobs}"
            )
        jobs = find_jobs(args.paths, args.timeout)
        points = read_points(Path(args.points), tuple(load_all())) if args.points else {}
        limits = Limits(
            memory_bytes=int(args.memory * 2**30), cpu_seconds=int(args.timeout) + CPU_MARGIN
        )
        sandbox, said = choose(args.sandbox, limits, words(args.lang))
    except (UsageError, SandboxError, PointsError) as exc:
        print(f"slamcourse grade: {exc}", file=sys.stderr)
        return 2
    results = grade_all(jobs, args.jobs, settings=Settings(sandbox, args.exam), tr=words(args.lang))
    out = Path(args.out)
    write_outputs(out, results, points, said, args.feedback, args.lang)
    print(summary_line(results, out, said, args.feedback, args.lang))
    return 1 if any(r.failed for r in results) else 0
