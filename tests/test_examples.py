"""Every public function of the core has a numpydoc Examples section (run as doctests by pytest,
``--doctest-modules`` in pyproject.toml)."""

import inspect

import pytest

import slamcourse as sc
from slamcourse import euler, quaternion, rotation, rotvec, skew, transform

CORE = (skew, rotation, rotvec, euler, quaternion, transform)
PUBLIC = sorted(
    {
        (module.__name__, name): obj
        for module in CORE
        for name, obj in vars(module).items()
        if inspect.isfunction(obj)
        and not name.startswith("_")
        and obj.__module__ == module.__name__
    }.items()
)


def test_every_exported_function_is_covered():
    covered = {name for (_, name), _ in PUBLIC}
    exported = {name for name in sc.__all__ if inspect.isfunction(getattr(sc, name))}
    assert exported <= covered


@pytest.mark.parametrize(("where", "function"), PUBLIC, ids=[f"{m}.{n}" for (m, n), _ in PUBLIC])
def test_public_function_has_an_examples_section(where, function):
    doc = inspect.getdoc(function)
    assert "\nExamples\n--------\n>>> " in doc, where
