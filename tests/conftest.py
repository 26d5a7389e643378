"""Shared test configuration: one hypothesis profile, used in CI and by default.

``derandomize=True`` makes every run test the same examples (a CI failure reproduces locally; it
also implies no example database, so nothing is written into the checkout), ``deadline=None``
because timings on a shared 2-core machine are noisy, and ``max_examples=100`` keeps the whole
suite fast. ``print_blob`` prints the reproduction blob of any failure. Set
``HYPOTHESIS_PROFILE=default`` to explore with fresh random examples instead.
"""

import os

from hypothesis import settings

settings.register_profile(
    "slamcourse", derandomize=True, deadline=None, max_examples=100, print_blob=True
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "slamcourse"))
