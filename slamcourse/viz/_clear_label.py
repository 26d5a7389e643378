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


def clear_quadrants(directions) -> list[tuple[float, float]]:
    """The screen quadrants a label may take beside a point, best first: their signs ``(sx, sy)``.

    A quadrant's clearance is the smallest angle between its diagonal ``(sx, sy) / sqrt(2)`` and
    the directions. A quadrant that none of the directions enters has a clearance of at least
    45°, one that a direction enters less. The candidates are the quadrants that no direction
    enters (always at least one, for at most three directions), or, when every quadrant is
    entered, the clearest one alone. They are ranked by clearance, the first of
    :data:`QUADRANTS` among those within :data:`TIE_DEGREES` of the best of the rest coming
    next. Zero directions (a line seen end on) are ignored.

    Parameters
    ----------
    directions : array_like, shape (k, 2)
        Screen directions (x right, y up) of the lines that leave the point.

    Returns
    -------
    list of tuple of two float
        ``(sx, sy)`` in {-1, 1}: right (1) or left (-1), up (1) or down (-1) of the point.
    """
    d = np.asarray(directions, dtype=float).reshape(-1, 2)
    norms = np.linalg.norm(d, axis=1)
    seen = norms > 1e-9 * max(norms.max(initial=0.0), 1.0)
    cosines = (QUADRANTS / np.sqrt(2.0)) @ (d[seen] / norms[seen, None]).T
    clearance = np.degrees(np.arccos(np.clip(cosines.max(axis=1, initial=-1.0), -1.0, 1.0)))
    left = list(np.flatnonzero(clearance >= 45.0)) or [int(np.argmax(clearance))]
    ranked = []
    while left:  # the preferred one of those within TIE_DEGREES of the clearest left
        best = max(clearance[k] for k in left)
        ranked.append(next(k for k in left if clearance[k] >= best - TIE_DEGREES))
        left.remove(ranked[-1])
    return [(float(QUADRANTS[k, 0]), float(QUADRANTS[k, 1])) for k in ranked]


def clearest_quadrant(directions) -> tuple[float, float]:
    """The first of :func:`clear_quadrants`: with no direction at all, right and up."""
    return clear_quadrants(directions)[0]


def alignment(sx: float, sy: float) -> dict[str, str]:
    """The text alignment that puts a label's box in quadrant ``(sx, sy)`` of its anchor."""
    return {
        "horizontalalignment": "left" if sx > 0 else "right",
        "verticalalignment": "bottom" if sy > 0 else "top",
    }


class ClearLabel3D(Text3D):
    """A 3D text beside a point, in the screen quadrant clear of given 3D directions.

    The quadrant is chosen each time the figure is drawn, from the directions as projected in
    the current view, so the label follows ``view_init`` and interactive rotation: the first of
    :func:`clear_quadrants` in which the label stays ``pad`` inside the screen extent of the
    axes' box (the projection of its limits), else the first. Its ``get_position_3d`` is the point
    itself; it is drawn ``pad`` points from it diagonally.
    """

    def __init__(self, point, text, avoid, pad, **text_kwargs):
        super().__init__(*point, text, zdir=None, **text_kwargs)
        self._avoid = np.asarray(avoid, dtype=float).reshape(-1, 3)
        self._pad = float(pad)

    def _screen(self, points):
        """Display pixels of 3D data points in the current view."""
        x, y, _ = proj3d.proj_transform(*np.asarray(points).T, self.axes.get_proj())
        return self.axes.transData.transform(np.column_stack([x, y]))

    def _quadrant(self, renderer, origin):
        """The quadrant to draw in: the first clear one that keeps the label in the box."""
        point = np.array(self.get_position_3d(), dtype=float)
        candidates = clear_quadrants(self._screen(point + self._avoid) - origin)
        limits = (self.axes.get_xlim3d(), self.axes.get_ylim3d(), self.axes.get_zlim3d())
        corners = self._screen(np.array(np.meshgrid(*limits)).reshape(3, -1).T)
        box = Text.get_window_extent(self, renderer)  # its size: the same in every quadrant
        pad = renderer.points_to_pixels(self._pad)
        inset = pad - 1e-6  # clear of the edges (a label that only touches the inset counts)
        low, high = corners.min(axis=0) + inset, corners.max(axis=0) - inset
        for sx, sy in candidates:
            near = origin + pad * np.array([sx, sy])
            far = near + np.array([sx * box.width, sy * box.height])
            if (np.minimum(near, far) >= low).all() and (np.maximum(near, far) <= high).all():
                return sx, sy
        return candidates[0]

    def _placed(self, renderer):
        """A context in which ``_x, _y`` and the alignment are those drawn in this view."""
        origin = self._screen(np.array([self.get_position_3d()], dtype=float))[0]
        sx, sy = self._quadrant(renderer, origin)
        offset = renderer.points_to_pixels(self._pad) * np.array([sx, sy])
        anchor = self.axes.transData.inverted().transform(origin + offset)
        align = alignment(sx, sy)
        # matplotlib's own Text3D.draw places its text the same way: the public setters would
        # mark the label stale, and an interactive canvas would draw the figure again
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
