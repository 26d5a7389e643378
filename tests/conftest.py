"""Shared test configuration: one hypothesis profile, used in CI and by default, and the tests
that run at one SIMD level only.

``derandomize=True`` makes every run test the same examples (a CI failure reproduces locally; it
also implies no example database, so nothing is written into the checkout), ``deadline=None``
because timings on a shared 2-core machine are noisy, and ``max_examples=100`` keeps the whole
suite fast. ``print_blob`` prints the reproduction blob of any failure. Set
``HYPOTHESIS_PROFILE=default`` to explore with fresh random examples instead.
"""

import itertools
import os
import shutil
import sys
import tempfile
import zlib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

from slamcourse.exercises import _hints, _language
from slamcourse.viz import words

settings.register_profile(
    "slamcourse", derandomize=True, deadline=None, max_examples=100, print_blob=True
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "slamcourse"))


# --- every test in a fresh kernel's state ------------------------------------------------------
# The checks' and the views' language, exam mode and the hints given are per-process state, set
# by ``setup(lang=...)``, ``language(...)``, ``exam_mode(...)`` and ``hint(...)`` as a notebook
# does. Each test starts from a fresh kernel's state and leaves one, so that no test depends on
# which tests ran before it in the same process (pytest-xdist shares a worker among many files).
def _as_a_fresh_kernel():
    _language.reset_language()
    words.reset_language()
    _hints.reset_hints()


@pytest.fixture(autouse=True)
def a_fresh_kernels_state(monkeypatch):
    for variable in (_language.LANGUAGE_VARIABLE, _hints.EXAM_VARIABLE):
        monkeypatch.delenv(variable, raising=False)
    printing = np.get_printoptions()
    _as_a_fresh_kernel()
    yield
    _as_a_fresh_kernel()
    np.set_printoptions(**printing)


@pytest.fixture
def rng(request):
    """A random generator seeded from the test's own id (its module, name and parameters).

    A test's random samples depend on nothing else: not on which tests ran before it in the
    same module or worker, so ``pytest -k``, ``--lf`` and another worker give a failing test
    the very sample it failed on. (A module-wide generator gives each test whatever state the
    tests before it left.)
    """
    return np.random.default_rng(zlib.crc32(request.node.nodeid.encode()))


# --- the tests that do not depend on numpy's SIMD level ------------------------------------
# .ci/run repeats the suite at each SIMD level of numpy (CONTRIBUTING.md, "Every machine") for
# the core tests, doctests and nbval, whose results could depend on the last bits of sin, cos
# and arctan2. The course tools' tests (build, start, lab, site, grade, the command line:
# tests/course/) and the browser test drive processes and files, not numerics: they get the
# marker ``once`` here, by their path, so that a new test there cannot forget it, and the
# repeated levels run ``python -m pytest -m "not once"``.
TESTS = Path(__file__).resolve().parent
ONCE = (TESTS / "course", TESTS / "test_browser.py")


def pytest_collection_modifyitems(config, items):
    for item in items:
        path = Path(item.path).resolve()
        if any(path == place or place in path.parents for place in ONCE):
            item.add_marker(pytest.mark.once)


# --- the notebooks' kernels talk over Unix sockets -------------------------------------------
# nbval starts each notebook's kernel with jupyter_client's defaults, TCP on ports that
# jupyter_client picks by binding and releasing them. Two workers that start kernels at the
# same moment can be handed the same port; ipykernel binds a given port once, so the second
# kernel dies ("Kernel died before replying to kernel_info": a fresh-clone CI run lost
# notebooks/solutions/00 so). Where ZeroMQ has Unix sockets (not on Windows) each kernel gets
# socket files of its own instead, as the grader's do (slamcourse/course/grade_client.py).
def pytest_configure(config):
    if sys.platform == "win32":
        return
    import nbval.kernel
    from jupyter_client.manager import KernelManager

    sockets = Path(tempfile.mkdtemp(prefix="slamcourse-kernels-"))
    config.add_cleanup(lambda: shutil.rmtree(sockets, ignore_errors=True))
    numbers = itertools.count()

    class SocketKernelManager(KernelManager):
        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.transport = "ipc"
            self.ip = str(sockets / f"kernel{next(numbers)}")

    nbval.kernel.KernelManager = SocketKernelManager


# --- the tests of a Linux-only feature ---------------------------------------------------------
# The grader's sandbox is bubblewrap, which exists on Linux only; its attack tests are not
# collected elsewhere (rather than skipped: CI fails on any skipped test). What the grader does
# without bwrap (``--sandbox auto`` grades unsandboxed and says so, ``--sandbox on`` refuses) is
# tested on every platform in tests/course/test_grade.py.
collect_ignore = [] if sys.platform.startswith("linux") else ["course/test_grade_sandbox.py"]
