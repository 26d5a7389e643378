"""The command line: ``python -m slamcourse`` (installed as ``slamcourse`` too).

Each subcommand lives in the module of its concept, which provides ``add_command(subparsers)``
registering its parser and a ``func(args) -> exit code``:

- ``build`` (:mod:`slamcourse.build`): the student notebooks from the solutions, all executed;
- ``convert`` (:mod:`slamcourse.convert`): one rotation in any form, printed in every other form;
- ``start`` (:mod:`slamcourse.start`): copy the student notebooks into a work folder;
- ``site`` (:mod:`slamcourse.site`): the course as static HTML pages;
- ``grade`` (:mod:`slamcourse.course.grade`): grade a class's notebooks with the course's checks.
"""

from __future__ import annotations

import argparse
import importlib

from . import __version__

#: Modules that provide a subcommand, in the order ``--help`` lists them.
COMMAND_MODULES = ("build", "convert", "start", "site")


def make_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="slamcourse",
        description="Rigid-body motion in 3D: the command-line tools of the slamcourse course.",
    )
    parser.add_argument("--version", action="version", version=f"slamcourse {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(f"{__package__}.{name}").add_command(sub)
    from .course import grade

    grade_parser = sub.add_parser("grade", help="grade a class's notebooks with the course's "
                                  "checks: grades.csv, summary.csv, report.html")
    grade.add_arguments(grade_parser)
    grade_parser.set_defaults(func=grade.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Parse ``argv`` and run the subcommand; return its exit code."""
    parser = make_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    return args.func(args)
