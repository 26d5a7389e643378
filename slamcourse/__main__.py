"""``python -m slamcourse``: see :mod:`slamcourse.cli`."""

from .cli import main

raise SystemExit(main())
