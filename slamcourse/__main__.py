"""``python -m slamcourse``: see :mod:`slamcourse.course.cli`."""

from .course.cli import main

raise SystemExit(main())
