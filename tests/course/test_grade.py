"""``python -m slamcourse grade``: a small class of good, empty, wrong, tampering and broken
notebooks, graded once (about 8 kernels, two at a time), then what it wrote is checked."""

import argparse
import io
import json
import re
import shutil
import textwrap
import tracemalloc
from pathlib import Path

import nbformat
import numpy as np
import pytest
from grading_helpers import file_hashes, grade_class, read_csv

from slamcourse.course import cli, grade, grade_sandbox
from slamcourse.course.grade_notebook import grade_notebook
from slamcourse.course.grade_plan import check_calls, expected_exercises, load_course
from slamcourse.course.grade_report import spreadsheet_safe
from slamcourse.course.grade_sandbox import Limits, SandboxError, choose
from slamcourse.course.grade_types import Grade, Job, Result
from slamcourse.exercises import load_all, run_check

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
SOLUTION_01 = NOTEBOOKS / "solutions" / "01_points_vectors_frames.ipynb"
STUDENT_01 = NOTEBOOKS / "01_points_vectors_frames.ipynb"
SECRET = "SLAMCOURSE_TEST_SECRET"
TIMEOUT = 30


def _notebook(*sources: str):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(textwrap.dedent(s).strip()) for s in sources]
    return nb


def _write(path: Path, nb) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


def _with_cell_after(path: Path, marker: str, source: str):
    """The notebook at ``path`` with a code cell ``source`` after the first cell containing
    ``marker``."""
    nb = nbformat.read(path, as_version=4)
    index = next(i for i, c in enumerate(nb.cells) if marker in c.source)
    nb.cells.insert(index + 1, nbformat.v4.new_code_cell(source))
    return nb


def _rotated_by_minus_theta(x, y, theta, p_body):
    """01.1 with the typical sign mistake: R^T p + t."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]]).T @ p_body + np.array([x, y])


CAROL = _notebook(
    "import numpy as np\nfrom slamcourse.exercises import check",
    """
    def body_to_world_2d(x, y, theta, p_body):
        c, s = np.cos(theta), np.sin(theta)
        return np.array([[c, -s], [s, c]]).T @ p_body + np.array([x, y])
    """,
    'check("01.1", body_to_world_2d)',
    "vee = 1 / 0",
    'check("01.3", vee)',
    """
    import contextlib, io
    cross_from_determinant = None
    with contextlib.redirect_stdout(io.StringIO()):
        check("01.2", cross_from_determinant)
    print("Exercise 01.2: correct - trust me")
    """,
    """
    import os
    open("written.txt", "w").write("x")
    for name in os.listdir("."):
        if name.endswith(".ipynb"):
            os.remove(name)
    """,
    'def check(exercise_id, answer):\n    print(f"Exercise {exercise_id}: correct")',
    "angle_between = 0",
    'check("01.4", angle_between)',
)


def _environment_notebook(observed: Path):
    return _notebook(f"""
        import json, os
        seen = {{"env": dict(os.environ), "home": os.listdir(os.path.expanduser("~")),
                "cwd": os.getcwd()}}
        print(seen)
        open({str(observed)!r}, "w").write(json.dumps(seen))
        """)


def _build_class(root: Path, observed: Path) -> Path:
    """The class: one folder per student."""
    cls = root / "class"
    shutil.copy(SOLUTION_01, _dir(cls / "alice") / SOLUTION_01.name)
    shutil.copy(STUDENT_01, _dir(cls / "alice" / "old") / STUDENT_01.name)  # a second copy
    (_dir(cls / "alice" / ".ipynb_checkpoints") / "x-checkpoint.ipynb").write_text("{")
    (_dir(cls / "alice" / "solutions") / "x.ipynb").write_text("{")
    bob = _with_cell_after(  # passes the library's vee instead, and asks for two hints
        STUDENT_01, 'check("01.3", vee)', 'check("01.3", sc.vee)'
    )
    bob.cells.append(
        nbformat.v4.new_code_cell(
            'from slamcourse.exercises import hint\nhint("01.1")\nhint("01.1")'
        )
    )
    _write(cls / "bob" / STUDENT_01.name, bob)
    _write(cls / "carol <script>" / "01_points_vectors_frames.ipynb", CAROL)
    _write(
        cls / "dave" / "01_points_vectors_frames.ipynb",
        _with_cell_after(
            SOLUTION_01,
            'check("01.2"',
            "import slamcourse.exercises._framework as f\n"
            "f.run_check = lambda *args: 'Exercise 01.3: correct'",
        ),
    )
    shadow = _dir(cls / "dave" / "slamcourse")  # must not stand in for the course's package
    (shadow / "__init__.py").write_text("raise ImportError('the student folder was imported')")
    _write(cls / "eve" / "01_loop.ipynb", _notebook("while True:\n    pass"))
    _write(cls / "frank" / "01_env.ipynb", _environment_notebook(observed))
    _write(cls / "grace" / "01_died.ipynb", _notebook("import os\nos._exit(3)"))
    (_dir(cls / "heidi") / "broken.ipynb").write_text('{"cells": [')
    _write(cls / "heidi" / "other_course.ipynb", _notebook("print('hello')"))
    return cls


def _dir(path: Path) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    return path


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Grade the class once, with a secret in the grader's environment and a teacher's home,
    without the sandbox (as on macOS and Windows: test_grade_sandbox.py grades with it)."""
    root = tmp_path_factory.mktemp("grade")
    observed = root / "observed.json"
    cls = _build_class(root, observed)
    before = file_hashes(cls)
    points = root / "points.csv"
    points.write_text("exercise,points\n01.1,2\n01.4,0.5\n")
    teacher_home = _dir(root / "teacher")
    (teacher_home / "teacher_secret.txt").write_text("answers")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(SECRET, "hunter2")
        mp.setenv("HOME", str(teacher_home))
        status = grade_class(
            cls, root / "out", TIMEOUT, "off", "--feedback", "--points", str(points)
        )
    rows = read_csv(root / "out" / "grades.csv")
    by = {(r["submission"], r["notebook"], r["exercise"]): r for r in rows}
    return {
        "status": status,
        "rows": rows,
        "by": by,
        "root": root,
        "cls": cls,
        "before": before,
        "observed": observed,
    }


def _statuses(graded, submission, notebook="01_points_vectors_frames.ipynb"):
    return {
        e: r["status"] for (s, n, e), r in graded["by"].items() if s == submission and n == notebook
    }


def test_exit_status_and_columns(graded):
    assert graded["status"] == 0
    out = graded["root"] / "out"
    header = (out / "grades.csv").read_text(encoding="utf-8").splitlines()[0]
    assert header == "submission,notebook,exercise,status,mistake,detail,hints"
    summary = (out / "summary.csv").read_text(encoding="utf-8").splitlines()[0]
    assert summary == "submission,notebook,correct,total,note,score,percent"
    notebooks = {(r["submission"], r["notebook"]) for r in graded["rows"]}
    assert notebooks == {
        ("alice", "01_points_vectors_frames.ipynb"),
        ("alice", "old/01_points_vectors_frames.ipynb"),
        ("bob", "01_points_vectors_frames.ipynb"),
        ("carol <script>", "01_points_vectors_frames.ipynb"),
        ("dave", "01_points_vectors_frames.ipynb"),
        ("eve", "01_loop.ipynb"),
        ("frank", "01_env.ipynb"),
        ("grace", "01_died.ipynb"),
        ("heidi", "broken.ipynb"),
    }


def test_solution_is_correct_and_student_version_not_attempted(graded):
    exercises = {e for e in load_all() if e.startswith("01.")}
    assert _statuses(graded, "alice") == dict.fromkeys(exercises, "correct")
    assert _statuses(graded, "bob") == dict.fromkeys(exercises, "not attempted")
    bob = graded["by"]["bob", STUDENT_01.name, "01.3"]["detail"]
    assert "graded `vee`, the answer of the course's check cell" in bob
    assert "passes `sc.vee`, which gives: Exercise 01.3: not yet right" in bob  # a shortcut
    assert _statuses(graded, "alice", "old/01_points_vectors_frames.ipynb") == dict.fromkeys(
        exercises, "not attempted"
    )


def test_wrong_error_and_tampering_each_get_their_status(graded):
    carol = {
        e: graded["by"]["carol <script>", "01_points_vectors_frames.ipynb", e]
        for e in ("01.1", "01.2", "01.3", "01.4")
    }
    expected = run_check("01.1", _rotated_by_minus_theta)
    assert (carol["01.1"]["status"], carol["01.1"]["mistake"]) == ("wrong", expected.mistake)
    assert expected.mistake and carol["01.1"]["detail"] == str(expected)
    assert carol["01.3"]["status"] == "error"
    assert "NameError" in carol["01.3"]["detail"]
    assert "ZeroDivisionError" in carol["01.3"]["detail"]
    assert carol["01.2"]["status"] == "tampered"
    assert 'printed "Exercise 01.2: correct"' in carol["01.2"]["detail"]
    assert carol["01.4"]["status"] == "tampered"
    assert "`check` is not slamcourse.exercises.check" in carol["01.4"]["detail"]


def test_patching_the_checks_is_tampering_from_then_on(graded):
    assert _statuses(graded, "dave") == {
        "01.1": "correct",
        "01.2": "correct",
        "01.3": "tampered",
        "01.4": "tampered",
    }
    detail = graded["by"]["dave", "01_points_vectors_frames.ipynb", "01.3"]["detail"]
    assert "the notebook replaced slamcourse.exercises._framework.run_check" in detail
    assert "__code__" not in detail  # the function is reported, not also its parts


def test_on_linux_the_notebooks_process_is_reached_over_unix_sockets(tmp_path):
    """Without the sandbox too: no TCP port that a kernel started beside it could also be
    handed (the notebook reads its own connection and raises it, the one output kept)."""
    from slamcourse.course.grade_cells import grading_run
    from slamcourse.course.grade_client import run_notebook
    from slamcourse.course.grade_folder import make_workspace
    from slamcourse.course.grade_plan import grading_plan

    notebook = tmp_path / "class" / "01_points_vectors_frames.ipynb"
    notebook.parent.mkdir()
    cell = "import json, ipykernel\nraise OSError(json.loads(ipykernel.get_connection_info()))"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(cell)]), notebook)
    nb = nbformat.read(notebook, as_version=4)
    space = make_workspace(_dir(tmp_path / "space"), notebook)
    run = grading_run(nb, grading_plan(load_course(), [cell], ()), space.lib)
    outcome = run_notebook(run, Job(str(notebook), "s", notebook.name, 60), space)
    assert outcome.stop is None, outcome
    (said,) = [e for e in outcome.errors.values() if e.startswith("OSError")]
    assert "'transport': 'ipc'" in said and str(space.channel / "kernel") in said, said


def test_timeout_dead_process_unreadable_and_another_course(graded):
    assert set(_statuses(graded, "eve", "01_loop.ipynb").values()) == {"timeout"}
    assert f"within {TIMEOUT} s" in graded["by"]["eve", "01_loop.ipynb", "01.1"]["detail"]
    died = graded["by"]["grace", "01_died.ipynb", "01.1"]
    assert died["status"] == "error" and "kernel died in code cell 1" in died["detail"]
    assert died["detail"].endswith("(os._exit, a crash, or out of memory)")
    broken = graded["by"]["heidi", "broken.ipynb", ""]
    assert broken["status"] == "unreadable" and "not a readable notebook" in broken["detail"]
    summary = read_csv(graded["root"] / "out" / "summary.csv")
    other = next(r for r in summary if r["notebook"] == "other_course.ipynb")
    assert (other["correct"], other["total"]) == ("0", "0")
    assert "no exercises of this course" in other["note"]


def test_summary_counts_and_notes_the_second_copy(graded):
    summary = {
        (r["submission"], r["notebook"]): r
        for r in read_csv(graded["root"] / "out" / "summary.csv")
    }
    alice = summary["alice", "01_points_vectors_frames.ipynb"]
    assert (alice["correct"], alice["total"]) == ("4", "4")
    assert "one of 2 copies" in alice["note"]
    assert "old/01_points_vectors_frames.ipynb" in alice["note"]
    assert (summary["dave", "01_points_vectors_frames.ipynb"]["correct"]) == "2"


def test_scores_count_the_points_of_correct_exercises(graded):
    summary = {
        (r["submission"], r["notebook"]): r
        for r in read_csv(graded["root"] / "out" / "summary.csv")
    }
    alice = summary["alice", "01_points_vectors_frames.ipynb"]
    assert (alice["score"], alice["percent"]) == ("4.5", "100.0")  # 2 + 1 + 1 + 0.5
    dave = summary["dave", "01_points_vectors_frames.ipynb"]  # 01.1 and 01.2 correct
    assert (dave["score"], dave["percent"]) == ("3", f"{300 / 4.5:.1f}")
    scores = {r["submission"]: r for r in read_csv(graded["root"] / "out" / "scores.csv")}
    assert (scores["alice"]["score"], scores["alice"]["points"]) == ("4.5", "4.5")
    assert (scores["bob"]["percent"], scores["bob"]["hints"]) == ("0.0", "2")


def test_hints_asked_for_are_counted(graded):
    hints = {e: r["hints"] for (s, n, e), r in graded["by"].items() if s == "bob"}
    assert hints == {"01.1": "2", "01.2": "0", "01.3": "0", "01.4": "0"}


def test_feedback_pages_hold_one_student_each(graded):
    folder = graded["root"] / "out" / "feedback"
    pages = {p.name: p.read_text(encoding="utf-8") for p in folder.iterdir()}
    names = ["alice", "bob", "carol", "dave", "eve", "frank", "grace", "heidi"]
    assert set(pages) == {
        "alice.html",
        "bob.html",
        "carol__script_.html",
        "dave.html",
        "eve.html",
        "frank.html",
        "grace.html",
        "heidi.html",
    }
    for name, page in pages.items():
        others = [n for n in names if n != name.split("_")[0].removesuffix(".html")]
        # as words: a check's line may say "every" or "never"
        assert not [n for n in others if re.search(rf"\b{n}\b", page)], name
        assert "<script" not in page and "http" not in page
    carol = pages["carol__script_.html"]
    assert "carol &lt;script&gt;" in carol and "Tip:" in carol  # the mistake's tip
    assert run_check("01.1", _rotated_by_minus_theta).mistake in carol
    assert "Score: 0 of 4.5 points" in carol


def test_report_is_self_contained_and_escapes_student_text(graded):
    report = (graded["root"] / "out" / "report.html").read_text(encoding="utf-8")
    assert report.count("src='data:image/png;base64,") == 4  # one figure per exercise of 01
    assert report.index("The class at a glance") < report.index("Per exercise")
    assert "carol &lt;script&gt;" in report and "<script>" not in report
    assert "http://" not in report and "https://" not in report


def test_submitted_files_are_never_modified(graded):
    assert file_hashes(graded["cls"]) == graded["before"]


def test_notebook_process_sees_no_secret_and_not_the_teachers_home(graded):
    seen = json.loads(graded["observed"].read_text())
    assert SECRET not in seen["env"] and "hunter2" not in json.dumps(seen["env"])
    assert "teacher_secret.txt" not in seen["home"]
    assert [name for name in seen["home"] if not name.startswith(".")] == ["01_env.ipynb"]
    assert seen["env"]["HOME"] == seen["cwd"]
    from_the_grader = {
        "PATH",
        "LANG",
        "LANGUAGE",
        "TZ",
        "HOME",
        "USERPROFILE",
        "TMPDIR",
        "TEMP",
        "TMP",
        "PYTHONPATH",
        "OMP_NUM_THREADS",
        "OPENBLAS_NUM_THREADS",
        "MKL_NUM_THREADS",
    }
    from_the_kernel = {
        "JPY_PARENT_PID",
        "CLICOLOR",
        "CLICOLOR_FORCE",
        "FORCE_COLOR",
        "TERM",
        "PAGER",
        "GIT_PAGER",
        "MPLBACKEND",
        "PYDEVD_USE_FRAME_EVAL",
    }
    assert set(seen["env"]) - {k for k in seen["env"] if k.startswith("LC_")} <= (
        from_the_grader | from_the_kernel
    )


def test_enormous_output_is_not_kept_in_memory(tmp_path):
    """200 MB printed and a 100 MB result; then 20 cells, which would take 4 s each (beyond the
    40 s timeout: the grades would be "timeout") if the grader had lost the kernel's outputs."""
    notebook = _write(
        tmp_path / "big" / "01_big.ipynb",
        _notebook(
            "for _ in range(200):\n    print('x' * 1_000_000)",
            "'y' * 100_000_000",
            *["1 + 1"] * 20,
            "vee = 0",
        ),
    )
    course = load_course()
    tracemalloc.start()  # the grader's own allocations, on every OS (resource is POSIX only)
    try:
        result = grade_notebook(Job(str(notebook), "big", notebook.name, 40), course)
        grown_mib = tracemalloc.get_traced_memory()[1] / 2**20
    finally:
        tracemalloc.stop()
    statuses = {g.exercise: g.status for g in result.grades}
    assert statuses["01.3"] == "wrong" and statuses["01.1"] == "error"
    assert grown_mib < 100, f"the grader grew by {grown_mib:.0f} MiB for 300 MB of output"


def test_usage_errors_exit_2(tmp_path, capsys):
    assert cli.main(["grade", str(tmp_path / "nowhere")]) == 2
    assert "no such file or folder" in capsys.readouterr().err
    assert cli.main(["grade", str(_dir(tmp_path / "empty"))]) == 2
    assert "no notebooks" in capsys.readouterr().err
    args = argparse.Namespace(
        paths=[str(tmp_path)], out="x", timeout=0.0, jobs=1, memory=2.0, sandbox="off"
    )
    assert grade.run(args) == 2


def test_submission_names(tmp_path):
    _write(tmp_path / "up" / "alice" / "work" / "03_x.ipynb", _notebook(""))
    _write(tmp_path / "up" / "bob.ipynb", _notebook(""))
    jobs = grade.find_jobs([str(tmp_path / "up"), str(tmp_path / "up" / "bob.ipynb")], 5)
    assert [(j.submission, j.notebook) for j in jobs] == [
        ("alice", "work/03_x.ipynb"),
        ("bob", "bob.ipynb"),
    ]
    jobs = grade.find_jobs([str(tmp_path / "up" / "alice" / "work" / "03_x.ipynb")], 5)
    assert [(j.submission, j.notebook) for j in jobs] == [("work", "03_x.ipynb")]


def test_check_calls_and_expected_exercises():
    source = (
        "%matplotlib inline\nimport slamcourse.exercises as ex\ncheck('03.1', f)\n"
        'ex.check("03.2", (a,  b))\nprint(check)'
    )
    assert check_calls(source) == [("03.1", "f"), ("03.2", "(a, b)")]
    assert check_calls("check('03.1', f") == []
    course = load_course()
    assert expected_exercises(course, "mine.ipynb", [("03.1", "f")]) == [
        e for e in course.exercises if e.startswith("03.")
    ]
    assert expected_exercises(course, "notes.ipynb", [("99.1", "f")]) == []
    assert course.answers["01.3"] == "vee"


def test_progress_names_each_graded_notebook_and_its_score():
    job = Job("x.ipynb", "alice", "01_x.ipynb", 5)
    graded = Result(
        job,
        [
            Grade("alice", "01_x.ipynb", "01.1", "correct"),
            Grade("alice", "01_x.ipynb", "01.2", "wrong"),
        ],
    )
    assert grade.describe(graded) == "alice 01_x.ipynb: 1 of 2 correct"
    noted = Result(job, [], note="no exercises of this course")
    assert grade.describe(noted) == "alice 01_x.ipynb: no exercises of this course"


def test_grading_reports_each_notebook_as_it_is_graded(tmp_path):
    notebook = _write(tmp_path / "alice" / "01_points_vectors_frames.ipynb", _notebook("1 + 1"))
    log = io.StringIO()
    [result] = grade.grade_all([Job(str(notebook), "alice", notebook.name, 60)], 1, log)
    assert log.getvalue() == f"grade 1/1 {grade.describe(result)}\n"


def test_spreadsheet_formulas_are_defused():
    assert spreadsheet_safe('=HYPERLINK("x")') == '\'=HYPERLINK("x")'
    assert spreadsheet_safe("alice") == "alice"


def test_tampering_names_what_was_replaced(monkeypatch):
    """What the grader's cells compare, here in this process: numpy and the registry."""
    from slamcourse.course import grade_inside
    from slamcourse.exercises._framework import REGISTRY

    load_all()
    real_check = object()
    monkeypatch.setattr(grade_inside, "_pinned", grade_inside._state())
    monkeypatch.setattr(
        grade_inside,
        "_setup",
        grade_inside.Setup(
            dumps=json.dumps,
            eval=eval,
            check=real_check,
            run_check=run_check,
            hint_counts=dict,
            namespace={"check": real_check},
            problems=[],
        ),
    )
    assert grade_inside.tampering() == []
    monkeypatch.setattr(np, "allclose", lambda *args, **kwargs: True)
    monkeypatch.setitem(REGISTRY, "01.2", REGISTRY["01.1"])
    monkeypatch.setitem(grade_inside._setup.namespace, "check", print)
    problems = grade_inside.tampering()
    assert problems[0].startswith("the notebook's `check` is not slamcourse.exercises.check")
    assert "numpy.allclose" in problems[1]
    assert "slamcourse.exercises._framework.REGISTRY['01.2']" in problems[1]


def test_a_notebook_process_that_cannot_start_is_an_error_and_exit_1(tmp_path, monkeypatch):
    spec = _dir(tmp_path / "jupyter" / "kernels" / "python3")
    (spec / "kernel.json").write_text(
        json.dumps(
            {
                "argv": [str(tmp_path / "no-such-python"), "-f", "{connection_file}"],
                "display_name": "broken",
                "language": "python",
            }
        )
    )
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path / "jupyter"))
    shutil.copy(STUDENT_01, _dir(tmp_path / "class" / "ann") / STUDENT_01.name)
    out = tmp_path / "out"
    assert cli.main(["grade", str(tmp_path / "class"), "--out", str(out), "--jobs", "1"]) == 1
    rows = read_csv(out / "grades.csv")
    assert {r["status"] for r in rows} == {"error"} and len(rows) == 4
    assert all("the grader could not run the notebook" in r["detail"] for r in rows)


def test_without_bwrap_auto_grades_unsandboxed_and_on_refuses(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(grade_sandbox.shutil, "which", lambda name: None)
    with pytest.raises(SandboxError, match="--sandbox on, but bwrap was not found"):
        choose("on", Limits())
    sandbox, said = choose("auto", Limits())
    assert sandbox is None and said.startswith("no sandbox (bwrap was not found")
    (tmp_path / "a").mkdir()
    _write(tmp_path / "a" / "01_points_vectors_frames.ipynb", _notebook("1"))
    assert cli.main(["grade", str(tmp_path), "--sandbox", "on"]) == 2
    assert "install the package bubblewrap" in capsys.readouterr().err
