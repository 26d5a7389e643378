"""A label written beside a point, in the screen quadrant clear of the lines that leave it.

:func:`slamcourse.viz.plot.plot_label` is the public way to draw one. This module subclasses
matplotlib's 3D text, so importing it loads matplotlib; :mod:`slamcourse.viz.plot` imports it
inside the functions that draw.
"""

from __future__ import annotations

import numpy as np
from matplotlib import cbook
from matplotlib.text import Text
from mpl_toolkits.mplot3d import proj3d
from mpl_toolkits.mplot3d.art3d import Text3D

#: The four screen quadrants around a point, as the signs (right, up) of their diagonals, in the
#: order of preference (as text reads: right before left, up before down): a label in quadrant
#: ``(sx, sy)`` has its corner nearest the point at ``(sx pad, sy pad)``.
QUADRANTS = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, 1.0], [-1.0, -1.0]])

#: Quadrants whose clearance is within this angle of the best count as equally clear, and the
#: preferred one of them is taken: a vertical arrow seen in perspective, a little off vertical,
#: gets its label on the right whichever way it leans.
TIE_DEGREES = 5.0


def clearest_quadrant(directions) -> tuple[float, float]:
    """The screen quadrant farthest in angle from every direction: its signs ``(sx, sy)``.

    A quadrant's clearance is the smallest angle between its diagonal ``(sx, sy) / sqrt(2)`` and
    the directions; the quadrant of the largest clearance is chosen, the first of
    :data:`QUADRANTS` among those within :data:`TIE_DEGREES` of it. A quadrant that none of the
    directions enters has a clearance of at least 45°, one that a direction enters less, and it
    ties only with another such quadrant, so one that no direction enters is chosen whenever
    there is one (always, for at most three directions). Zero directions (a line seen end on)
    are ignored; with none left, the first quadrant, right and up.

    Parameters
    ----------
    directions : array_like, shape (k, 2)
        Screen directions (x right, y up) of the lines that leave the point.

    Returns
    -------
    tuple of two float
        ``sx, sy`` in {-1, 1}: right (1) or left (-1), up (1) or down (-1) of the point.
    """
    d = np.asarray(directions, dtype=float).reshape(-1, 2)
    norms = np.linalg.norm(d, axis=1)
    seen = norms > 1e-9 * max(norms.max(initial=0.0), 1.0)
    if not seen.any():
        sx, sy = QUADRANTS[0]
        return float(sx), float(sy)
    cosines = (QUADRANTS / np.sqrt(2.0)) @ (d[seen] / norms[seen, None]).T
    clearance = np.degrees(np.arccos(np.clip(cosines.max(axis=1), -1.0, 1.0)))
    best = clearance.max()
    enough = max(best - TIE_DEGREES, min(best, 45.0))  # a free quadrant only ties with a free one
    sx, sy = QUADRANTS[np.argmax(clearance >= enough)]
    return float(sx), float(sy)


def alignment(sx: float, sy: float) -> dict[str, str]:
    """The text alignment that puts a label's box in quadrant ``(sx, sy)`` of its anchor."""
    return {
        "horizontalalignment": "left" if sx > 0 else "right",
        "verticalalignment": "bottom" if sy > 0 else "top",
    }


class ClearLabel3D(Text3D):
    """A 3D text beside a point, in the screen quadrant clear of given 3D directions.

    The quadrant is chosen each time the figure is drawn, from the directions as projected in
    the current view, so the label follows ``view_init`` and interactive rotation. Its
    ``get_position_3d`` is the point itself; it is drawn ``pad`` points from it diagonally.
    """

    def __init__(self, point, text, avoid, pad, **text_kwargs):
        super().__init__(*point, text, zdir=None, **text_kwargs)
        self._avoid = np.asarray(avoid, dtype=float).reshape(-1, 3)
        self._pad = float(pad)

    def _placed(self, renderer):
        """A context in which ``_x, _y`` and the alignment are those drawn in this view."""
        point = np.array(self.get_position_3d(), dtype=float)
        ends = np.vstack([point, point + self._avoid])
        x, y, _ = proj3d.proj_transform(*ends.T, self.axes.get_proj())
        screen = self.axes.transData.transform(np.column_stack([x, y]))
        sx, sy = clearest_quadrant(screen[1:] - screen[0])
        offset = renderer.points_to_pixels(self._pad) * np.array([sx, sy])
        anchor = self.axes.transData.inverted().transform(screen[0] + offset)
        align = alignment(sx, sy)
        return cbook._setattr_cm(
            self,
            _x=anchor[0],
            _y=anchor[1],
            _horizontalalignment=align["horizontalalignment"],
            _verticalalignment=align["verticalalignment"],
        )

    def draw(self, renderer):
        with self._placed(renderer):
            Text.draw(self, renderer)
        self.stale = False

    def get_window_extent(self, renderer=None, dpi=None):
        """The box of the text as drawn in the current view, in display pixels."""
        renderer = renderer if renderer is not None else self.figure.canvas.get_renderer()
        with self._placed(renderer):
            return Text.get_window_extent(self, renderer, dpi)
