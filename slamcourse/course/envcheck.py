"""Is this environment fit for the course? The check that ``00_start_here`` runs first.

For every package the course uses, the installed version is read with :mod:`importlib.metadata`
(the version pip installed, without importing the package) and compared with the minimum in
:data:`MINIMUM_VERSIONS`: the major.minor of the pins in ``environment.txt``, which is what the
course is tested with (a test keeps the two in step). Only major.minor is compared, so any patch
release of a pinned version, and anything newer, is fine.

In a notebook::

    from slamcourse.course.envcheck import check_environment
    check_environment()

prints ``all 12 packages present and recent enough``, or one line per problem and what to do.
From a shell, ``python -m slamcourse.course.envcheck`` prints the same and exits 1 if something
is wrong. The lines are in the notebook's language, the one the views speak
(:func:`slamcourse.viz.words.language`: ``setup(lang="zh")`` in a Chinese notebook, else
``SLAMCOURSE_LANG``), from :data:`MESSAGES`; English where a language has no table there.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from importlib import metadata

#: Distribution name -> lowest major.minor the course works with (the pins of environment.txt).
MINIMUM_VERSIONS = {
    "jupyterlab": "4.6",
    "numpy": "2.4",
    "matplotlib": "3.11",
    "sympy": "1.14",
    "nbval": "0.11",
    "ipywidgets": "8.1",
    "pytest": "9.2",
    "pytest-xdist": "3.9",
    "hypothesis": "6.173",
    "scipy": "1.17",
    "mpmath": "1.3",
    "threadpoolctl": "3.8",
}

#: Lowest Python the course runs on (``requires-python`` in pyproject.toml).
MINIMUM_PYTHON = (3, 11)

#: What to do about any problem, from the repository root.
FIX = "run `python -m pip install -r environment.txt` from the repository root"

#: The lines of the check in other languages: English template -> translation, per language.
MESSAGES = {
    "zh": {
        "all {n} packages present and recent enough": "全部 {n} 个软件包都已安装，且版本足够新",
        "{name}: missing (the course needs {name} >= {minimum})": "{name}：未安装（课程需要 "
        "{name} >= {minimum}）",
        "{name}: version {installed!r} not understood (the course needs >= {minimum})": "{name}："
        "无法识别版本号 {installed!r}（课程需要 >= {minimum}）",
        "{name}: {installed} is too old (the course needs >= {minimum})": "{name}：{installed} "
        "版本太旧（课程需要 >= {minimum}）",
        "Python {have} is too old (the course needs >= {need})": "Python {have} 版本太旧（课程"
        "需要 >= {need}）",
        "{count} problem(s): {fix}": "{count} 个问题：{fix}",
        FIX: "在仓库根目录下运行 `python -m pip install -r environment.txt`",
    },
}

_RELEASE = re.compile(r"(\d+)(?:\.(\d+))?")


def _said(template: str, **fields) -> str:
    """``template`` in the notebook's language (:data:`MESSAGES`), formatted."""
    from ..viz.words import language

    return MESSAGES.get(language(), {}).get(template, template).format(**fields)


def release(version: str) -> tuple[int, int]:
    """``(major, minor)`` of a version string: ``"2.4.6"`` -> ``(2, 4)``.

    Pre-release and local suffixes are ignored: ``"9.2.0rc1"`` counts as 9.2. A version without a
    minor part counts as ``.0``.

    Raises
    ------
    ValueError
        If the string does not start with a number.
    """
    match = _RELEASE.match(version.strip())
    if match is None:
        raise ValueError(f"version: expected a string like '2.4.6', got {version!r}")
    return int(match.group(1)), int(match.group(2) or 0)


def installed_version(distribution: str) -> str | None:
    """The installed version of ``distribution`` (as pip reports it), or None if it is missing."""
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return None


def package_problem(name: str, minimum: str, installed: str | None) -> str | None:
    """The one-line problem with one package, or None if ``installed`` is at least ``minimum``."""
    if installed is None:
        return _said(
            "{name}: missing (the course needs {name} >= {minimum})", name=name, minimum=minimum
        )
    try:
        too_old = release(installed) < release(minimum)
    except ValueError:
        return _said(
            "{name}: version {installed!r} not understood (the course needs >= {minimum})",
            name=name,
            installed=installed,
            minimum=minimum,
        )
    if too_old:
        return _said(
            "{name}: {installed} is too old (the course needs >= {minimum})",
            name=name,
            installed=installed,
            minimum=minimum,
        )
    return None


def environment_problems(
    minimums: dict[str, str] | None = None,
    version_of: Callable[[str], str | None] | None = None,
    python: tuple[int, ...] | None = None,
) -> list[str]:
    """Every problem of the environment, one line each, in the order of ``minimums``.

    Parameters
    ----------
    minimums : dict, optional
        Distribution name -> minimum version; :data:`MINIMUM_VERSIONS` by default.
    version_of : callable, optional
        Distribution name -> installed version or None; :func:`installed_version` by default
        (the tests pass a stand-in).
    python : tuple of int, optional
        The Python version; ``sys.version_info`` by default.

    Returns
    -------
    list of str
        Empty when everything is present and recent enough.
    """
    minimums = MINIMUM_VERSIONS if minimums is None else minimums
    version_of = installed_version if version_of is None else version_of
    python = tuple(sys.version_info[:2]) if python is None else tuple(python[:2])
    problems = []
    if python < MINIMUM_PYTHON:
        have, need = (".".join(map(str, v)) for v in (python, MINIMUM_PYTHON))
        problems.append(
            _said("Python {have} is too old (the course needs >= {need})", have=have, need=need)
        )
    for name, minimum in minimums.items():
        problem = package_problem(name, minimum, version_of(name))
        if problem is not None:
            problems.append(problem)
    return problems


def report(problems: list[str], n_packages: int) -> list[str]:
    """The lines :func:`check_environment` prints for ``problems`` among ``n_packages``."""
    if not problems:
        return [_said("all {n} packages present and recent enough", n=n_packages)]
    return [*problems, _said("{count} problem(s): {fix}", count=len(problems), fix=_said(FIX))]


def _print_report() -> list[str]:
    """Print the report of :func:`environment_problems` and return the problems."""
    problems = environment_problems()
    for line in report(problems, len(MINIMUM_VERSIONS)):
        print(line)
    return problems


def check_environment() -> None:
    """Print whether every package of the course is installed and recent enough.

    One line ``all N packages present and recent enough`` when all is well; otherwise one line
    per missing or too old package (or too old Python) and a last line saying how to fix it.
    """
    _print_report()


def main() -> int:
    """``python -m slamcourse.course.envcheck``: print the check; exit 0 if all is well, else 1."""
    return 1 if _print_report() else 0


if __name__ == "__main__":
    raise SystemExit(main())
