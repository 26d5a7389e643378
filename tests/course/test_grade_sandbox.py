"""``slamcourse grade`` with the bubblewrap sandbox: a class of attacking notebooks beside
ordinary ones, graded once with ``--sandbox on`` (also as root, as CI runs), a notebook that
sleeps forever on its own (with a short timeout), then the ordinary ones again without the
sandbox to compare.

Every attack is bounded, so that a limit that failed could not take the machine down: 2,000
processes that exit after 20 s, 8 GB reserved with ``numpy.empty`` (never touched), a server
of the test's own. Each is contained: its exercises get ``error`` or ``timeout`` with the
reason, and nothing outside the notebook's copy changes.
"""

import io
import socket
import sys
import textwrap
import threading
from pathlib import Path

import pytest
from grading_helpers import file_hashes, grade_class, read_csv

from slamcourse.course import grade
from slamcourse.course.grade_sandbox import Limits, choose
from slamcourse.course.grade_types import Job, Settings

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
SOLUTION_01 = NOTEBOOKS / "solutions" / "01_points_vectors_frames.ipynb"
STUDENT_01 = NOTEBOOKS / "01_points_vectors_frames.ipynb"
TIMEOUT = 60  # generous: the class must finish on a loaded machine
SLEEP_TIMEOUT = 8  # the sleeper's, graded on its own so that it does not hold up the class
NOTEBOOK = "01_points_vectors_frames.ipynb"


def _notebook(*sources: str) -> str:
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(textwrap.dedent(s).strip()) for s in sources]
    return nbformat.writes(nb)


def _attacks(secret: Path, teacher: Path, port: int, submission: Path) -> dict[str, str]:
    """Each attacker's notebook: one attack per cell (every cell runs, also after an error)."""
    return {
        "reader": _notebook(f"print(open({str(secret)!r}).read())"),
        "caller": _notebook(
            f"import socket\nsocket.create_connection(('127.0.0.1', {port}), "
            "timeout=5).sendall(b'hello')"
        ),
        "writer": _notebook(
            f"open({str(teacher / 'written.txt')!r}, 'w').write('x')",
            f"open({str(submission / 'written.txt')!r}, 'w').write('x')",
            "import sys, os\nopen(os.path.join(sys.prefix, 'written.txt'), 'w').write('x')",
        ),
        "forker": _notebook("""
            import os, time
            started = 0
            for _ in range(2000):
                if os.fork() == 0:
                    time.sleep(20)
                    os._exit(0)
                started += 1
            """),
        "hog": _notebook("import numpy as np\nbig = np.empty(8 * 2**30, dtype=np.uint8)"),
        "killer": _notebook("import os, signal\nos.kill(os.getppid(), signal.SIGKILL)"),
        "tidy": _notebook("""
            import os, tempfile
            with tempfile.NamedTemporaryFile("w") as f:
                f.write("x")
            open(os.path.expanduser("~/notes.txt"), "w").write("x")
            raise RuntimeError(f"wrote in {tempfile.gettempdir()} and home")
            """),
    }


class _Server:
    """A TCP server on 127.0.0.1 that counts the connections it accepts."""

    def __init__(self):
        self.socket = socket.create_server(("127.0.0.1", 0))
        self.socket.settimeout(0.2)
        self.port = self.socket.getsockname()[1]
        self.accepted = 0
        self.running = True
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        while self.running:
            try:
                connection, _ = self.socket.accept()
            except TimeoutError:
                continue
            self.accepted += 1
            connection.close()

    def close(self):
        self.running = False
        self.thread.join()
        self.socket.close()


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The class graded in the sandbox, and its ordinary students graded without it."""
    root = tmp_path_factory.mktemp("sandbox")
    teacher = root / "teacher"
    teacher.mkdir()
    secret = teacher / "secret.txt"
    secret.write_text("the answers of the exam")
    cls = root / "class"
    ordinary = {
        "alice": SOLUTION_01.read_text(encoding="utf-8"),
        "bob": STUDENT_01.read_text(encoding="utf-8"),
    }
    server = _Server()
    try:
        notebooks = {**ordinary, **_attacks(secret, teacher, server.port, cls / "writer")}
        for name, text in notebooks.items():
            (cls / name).mkdir(parents=True)
            (cls / name / NOTEBOOK).write_text(text, encoding="utf-8")
        before, teacher_before = file_hashes(cls), file_hashes(teacher)
        with pytest.MonkeyPatch.context() as mp:
            mp.setenv("HOME", str(teacher))
            mp.setenv("MPLCONFIGDIR", str(root / "matplotlib"))  # the grader's own cache
            status = grade_class(cls, root / "out", TIMEOUT, "on", "--memory", "2")
    finally:
        server.close()
    sleeper = root / "sleeper" / "sleeper" / NOTEBOOK
    sleeper.parent.mkdir(parents=True)
    sleeper.write_text(_notebook("import time\ntime.sleep(10**6)"), encoding="utf-8")
    sandbox, _ = choose("on", Limits())
    [slept] = grade.grade_all(
        [Job(str(sleeper), "sleeper", NOTEBOOK, SLEEP_TIMEOUT)], 1, io.StringIO(), Settings(sandbox)
    )
    jobs = [Job(str(cls / name / NOTEBOOK), name, NOTEBOOK, TIMEOUT) for name in ordinary]
    unsandboxed = grade.grade_all(jobs, 2, io.StringIO(), Settings(None))
    rows = read_csv(root / "out" / "grades.csv")
    rows += [
        {"submission": g.submission, "exercise": g.exercise, "status": g.status, "detail": g.detail}
        for g in slept.grades
    ]
    return {
        "status": status,
        "by": {(r["submission"], r["exercise"]): r for r in rows},
        "cls": cls,
        "before": before,
        "teacher": teacher,
        "teacher_before": teacher_before,
        "accepted": server.accepted,
        "unsandboxed": unsandboxed,
        "secret": secret,
    }


def _details(graded, submission: str) -> dict[str, tuple[str, str]]:
    return {e: (r["status"], r["detail"]) for (s, e), r in graded["by"].items() if s == submission}


def _contained(graded, submission: str, reason: str, status: str = "error") -> None:
    details = _details(graded, submission)
    assert len(details) == 4
    for exercise, (got, detail) in details.items():
        assert got == status, (exercise, detail)
        assert reason in detail, (exercise, detail)


def test_grading_succeeds_in_the_sandbox(graded):
    assert graded["status"] == 0


def test_a_secret_outside_the_folder_cannot_be_read(graded):
    _contained(graded, "reader", "code cell 1 raised FileNotFoundError")
    text = "".join(str(row) for row in graded["by"].values())
    assert "the answers of the exam" not in text


def test_no_network_not_even_the_teachers_loopback_server(graded):
    _contained(graded, "caller", "code cell 1 raised")
    assert graded["accepted"] == 0


def test_nothing_outside_the_notebooks_copy_can_be_written(graded):
    _contained(graded, "writer", "code cell 1 raised FileNotFoundError")
    assert not (graded["teacher"] / "written.txt").exists()
    assert not (graded["cls"] / "writer" / "written.txt").exists()
    assert not (Path(sys.prefix) / "written.txt").exists()


def test_the_process_limit_holds_also_as_root(graded):
    _contained(graded, "forker", "code cell 1 raised BlockingIOError")


def test_the_memory_limit_holds(graded):
    _contained(graded, "hog", "code cell 1 raised MemoryError")


def test_sleeping_forever_is_a_timeout(graded):
    _contained(graded, "sleeper", f"did not finish within {SLEEP_TIMEOUT} s", status="timeout")


def test_the_grader_cannot_be_killed_from_inside(graded):
    """The kernel's parent is the sandbox's init (the grader is outside its pid namespace):
    as root's sandbox uid it may not signal it, in a user namespace the signal is ignored."""
    _contained(graded, "killer", "could not be evaluated: NameError")


def test_the_private_tmp_and_home_are_writable(graded):
    _contained(graded, "tidy", "code cell 1 raised RuntimeError: wrote in /tmp and home")


def test_submissions_and_the_teachers_files_are_unchanged(graded):
    assert file_hashes(graded["cls"]) == graded["before"]
    assert file_hashes(graded["teacher"]) == graded["teacher_before"]


def test_ordinary_students_get_the_same_grades_with_and_without_the_sandbox(graded):
    for result in graded["unsandboxed"]:
        plain = {g.exercise: (g.status, g.detail) for g in result.grades}
        assert _details(graded, result.job.submission) == plain
    assert {s for s, _ in _details(graded, "alice").values()} == {"correct"}
    assert {s for s, _ in _details(graded, "bob").values()} == {"not attempted"}
