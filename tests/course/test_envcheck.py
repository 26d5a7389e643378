"""The environment check of 00_start_here: it names every missing or too old package."""

import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from slamcourse.course import envcheck
from slamcourse.viz import words

ENVIRONMENT_TXT = Path(__file__).resolve().parents[2] / "environment.txt"
COURSE_PACKAGES = [
    "jupyterlab",
    "numpy",
    "matplotlib",
    "sympy",
    "nbval",
    "ipywidgets",
    "pytest",
    "pytest-xdist",
    "hypothesis",
    "scipy",
    "mpmath",
    "threadpoolctl",
]


def pins():
    """Name -> pinned version of every ``name==version`` line of environment.txt."""
    text = ENVIRONMENT_TXT.read_text(encoding="utf-8")
    return dict(re.findall(r"^([A-Za-z0-9_.-]+)==(\S+)", text, flags=re.MULTILINE))


def test_every_course_package_is_checked_in_order():
    assert list(envcheck.MINIMUM_VERSIONS) == COURSE_PACKAGES


@pytest.mark.parametrize("name", COURSE_PACKAGES)
def test_minimum_is_the_major_minor_of_the_pin(name):
    pinned = pins()[name]
    assert envcheck.MINIMUM_VERSIONS[name] == ".".join(pinned.split(".")[:2])


def test_the_lowest_python_is_the_one_pyproject_requires():
    project = tomllib.loads((ENVIRONMENT_TXT.parent / "pyproject.toml").read_text("utf-8"))
    lowest = re.search(r">=(\d+)\.(\d+)", project["project"]["requires-python"])
    assert envcheck.MINIMUM_PYTHON == (int(lowest[1]), int(lowest[2]))


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("2.4.6", (2, 4)),
        ("9.2.0rc1", (9, 2)),
        ("1.17.1.dev0+g1234", (1, 17)),
        ("3", (3, 0)),
        (" 0.11.0 ", (0, 11)),
    ],
)
def test_release_is_major_minor(text, expected):
    assert envcheck.release(text) == expected


def test_release_refuses_garbage():
    with pytest.raises(ValueError, match="version: expected"):
        envcheck.release("unknown")


@pytest.mark.parametrize("installed", ["2.4.0", "2.4.6", "2.5.0", "3.0.0", "2.4.0rc1"])
def test_recent_enough_is_no_problem(installed):
    assert envcheck.package_problem("numpy", "2.4", installed) is None


@pytest.mark.parametrize(
    ("minimum", "installed"), [("2.4", "2.3.9"), ("2.4", "1.26.4"), ("1.14", "1.9.0")]
)
def test_too_old_is_named(minimum, installed):
    line = envcheck.package_problem("sympy", minimum, installed)
    assert line == f"sympy: {installed} is too old (the course needs >= {minimum})"


def test_minor_versions_compare_as_numbers_not_text():
    assert envcheck.package_problem("hypothesis", "6.173", "6.99.0") is not None
    assert envcheck.package_problem("hypothesis", "6.99", "6.173.2") is None


def test_missing_is_named():
    line = envcheck.package_problem("mpmath", "1.3", None)
    assert line == "mpmath: missing (the course needs mpmath >= 1.3)"


def test_problems_listed_in_order_with_python():
    installed = {"numpy": "2.4.6", "scipy": "1.10.0"}
    problems = envcheck.environment_problems(
        {"numpy": "2.4", "scipy": "1.17", "mpmath": "1.3"}, installed.get, python=(3, 9, 1)
    )
    assert problems == [
        "Python 3.9 is too old (the course needs >= 3.11)",
        "scipy: 1.10.0 is too old (the course needs >= 1.17)",
        "mpmath: missing (the course needs mpmath >= 1.3)",
    ]


def test_report_of_problems_ends_with_the_fix():
    lines = envcheck.report(["numpy: missing (the course needs numpy >= 2.4)"], 10)
    assert lines[0].startswith("numpy: missing")
    assert lines[-1] == f"1 problem(s): {envcheck.FIX}"


def test_this_environment_passes(capsys):
    envcheck.check_environment()
    assert capsys.readouterr().out == "all 12 packages present and recent enough\n"


def test_main_exit_code_follows_problems(monkeypatch, capsys):
    monkeypatch.setattr(
        envcheck, "installed_version", lambda name: None if name == "ipywidgets" else "99.0"
    )
    assert envcheck.main() == 1
    out = capsys.readouterr().out.splitlines()
    assert out == [
        "ipywidgets: missing (the course needs ipywidgets >= 8.1)",
        f"1 problem(s): {envcheck.FIX}",
    ]


def test_command_line():
    run = subprocess.run(
        [sys.executable, "-m", "slamcourse.course.envcheck"], capture_output=True, text=True
    )
    assert (run.returncode, run.stdout) == (0, "all 12 packages present and recent enough\n")


def test_the_report_speaks_the_notebooks_language(monkeypatch, capsys):
    """In a Chinese notebook (``setup(lang="zh")`` sets the views' language) the lines are
    Chinese, every template of the table keeping its fields; elsewhere English."""
    import string

    for english, chinese in envcheck.MESSAGES["zh"].items():
        fields = [(n, c) for _, n, _, c in string.Formatter().parse(english) if n]
        assert sorted(fields) == sorted(
            (n, c) for _, n, _, c in string.Formatter().parse(chinese) if n
        )
    monkeypatch.setattr(words, "_override", ["zh"])
    envcheck.check_environment()
    assert capsys.readouterr().out == "全部 12 个软件包都已安装，且版本足够新\n"
    monkeypatch.setattr(
        envcheck, "installed_version", lambda name: None if name == "ipywidgets" else "99.0"
    )
    assert envcheck.main() == 1
    assert capsys.readouterr().out.splitlines() == [
        "ipywidgets：未安装（课程需要 ipywidgets >= 8.1）",
        "1 个问题：在仓库根目录下运行 `python -m pip install -r environment.txt`",
    ]
    monkeypatch.setattr(words, "_override", ["en"])
    assert envcheck.main() == 1
    assert capsys.readouterr().out.startswith("ipywidgets: missing")
