"""Plot helpers shared by every notebook: frames, points, vectors, trajectories, 2D poses, paths.

Conventions of every figure in the course: a frame's x, y, z axes are drawn red, green, blue
(:data:`AXIS_COLORS`), axes are labelled, and 3D views have equal aspect (:func:`set_axes_equal`).
A pose is given either as a 4x4 transform ``T = [[R, t], [0, 1]]`` or as a pair ``(R, t)``; the
columns of ``R`` are the frame's axes and ``t`` its origin, both in the coordinates of the axes
being drawn in (``T_world_body`` draws the body frame in a world-frame plot).

Everything here is deterministic, and matplotlib is imported only inside the functions that need
it, so ``import slamcourse`` and ``import slamcourse.viz.plot`` never load matplotlib. Pass ``ax``
from :func:`new_3d_axes` / :func:`new_2d_axes` or from ``fig.add_subplot(projection="3d")``.
"""

from __future__ import annotations

import numpy as np

from .._validation import as_array, check_positive
from ..rotvec import step_angles
from .words import translated

#: Colours of a frame's x, y and z axes.
AXIS_COLORS = ("red", "green", "blue")


def _pose_parts(pose, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Split ``pose`` (a ``(..., 4, 4)`` transform or a pair ``(R, t)``) into ``R`` and ``t``."""
    if isinstance(pose, tuple | list) and len(pose) == 2:
        R = as_array(pose[0], f"{name} (R)", (3, 3))
        t = as_array(pose[1], f"{name} (t)", (3,))
        batch = np.broadcast_shapes(R.shape[:-2], t.shape[:-1])
        return np.broadcast_to(R, batch + (3, 3)), np.broadcast_to(t, batch + (3,))
    T = as_array(pose, name, (4, 4))
    return T[..., :3, :3], T[..., :3, 3]


def _triad_segments(R: np.ndarray, t: np.ndarray, length: float) -> np.ndarray:
    """Axis segments of ``n`` frames, shape ``(3, n, 2, 3)``: ``[k, i]`` runs from ``t_i`` to
    ``t_i + length * R_i[:, k]`` (axis ``k`` of frame ``i``)."""
    start = np.broadcast_to(t, (3,) + t.shape)
    end = t + length * np.moveaxis(R, -1, 0)
    return np.stack([start, end], axis=-2)


def _directions(value, name: str, dim: int) -> np.ndarray:
    """``value`` as an ``(k, dim)`` array of directions; empty (``()``, ``[]``) gives ``k = 0``."""
    if np.size(value) == 0:
        return np.zeros((0, dim))
    return as_array(value, name, (dim,)).reshape(-1, dim)


def _is_3d(ax) -> bool:
    """True for a 3D (``mplot3d``) axes."""
    return getattr(ax, "name", "") == "3d"


#: Most ticks on one axis of a 3D plot (matplotlib's default puts 9 on [-1, 1]).
MAX_3D_TICKS = 5


def new_3d_axes(fig=None, position=111, title=None, labels=("x", "y", "z")):
    """Add a 3D axes with labelled x, y, z axes to ``fig`` (a new figure if None).

    Parameters
    ----------
    fig : matplotlib.figure.Figure, optional
        The figure to draw in; by default a new ``pyplot`` figure with the current rc size.
    position : int or tuple, optional
        Subplot position as for ``fig.add_subplot``, e.g. ``121`` for the left of two panels.
    title : str, optional
        Axes title.
    labels : tuple of three str, optional
        Axis labels, e.g. ``("x [m]", "y [m]", "z [m]")``.

    Returns
    -------
    mpl_toolkits.mplot3d.axes3d.Axes3D
        The new axes (its figure is ``ax.figure``). Each axis has at most
        :data:`MAX_3D_TICKS` ticks, whatever its limits, so that the labels stay legible in a
        panel of a multi-panel figure.
    """
    from matplotlib.ticker import MaxNLocator

    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure()
    position = position if isinstance(position, tuple) else (position,)
    ax = fig.add_subplot(*position, projection="3d")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_zlabel(labels[2])
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(nbins=MAX_3D_TICKS - 1))
    if title is not None:
        ax.set_title(title)
    return ax


def new_2d_axes(fig=None, position=111, title=None, labels=("x", "y")):
    """Add a 2D axes with labelled x, y axes and equal aspect to ``fig`` (a new figure if None).

    Parameters are those of :func:`new_3d_axes` with two labels.

    Returns
    -------
    matplotlib.axes.Axes
        The new axes, with ``aspect="equal"`` so that angles look right.
    """
    if fig is None:
        import matplotlib.pyplot as plt

        fig = plt.figure()
    position = position if isinstance(position, tuple) else (position,)
    ax = fig.add_subplot(*position)
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_aspect("equal")
    if title is not None:
        ax.set_title(title)
    return ax


def set_axes_equal(ax, margin=0.0):
    r"""Give a 3D axes equal scale on x, y and z, so that a sphere looks round.

    Every axis gets the same span, the largest of the current three, about its own centre:
    :math:`[c_i - r, c_i + r]` with :math:`r = (1 + \text{margin}) \max_i (hi_i - lo_i) / 2`,
    and the box aspect is set to 1:1:1. Call it after drawing everything.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        The axes; its current limits are read.
    margin : float, optional
        Extra room as a fraction of the half-span, e.g. ``0.1`` for 10 %.

    Returns
    -------
    Axes3D
        ``ax``.
    """
    limits = np.array([ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()])
    centre = limits.mean(axis=1)
    radius = (1.0 + margin) * 0.5 * np.max(limits[:, 1] - limits[:, 0])
    ax.set_xlim3d(centre[0] - radius, centre[0] + radius)
    ax.set_ylim3d(centre[1] - radius, centre[1] + radius)
    ax.set_zlim3d(centre[2] - radius, centre[2] + radius)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    return ax


def plot_frame(ax, T, label=None, length=1.0, label_avoid=(), **line_kwargs):
    """Draw a frame: its x, y, z axes as red, green, blue lines from its origin, and its label.

    Parameters
    ----------
    ax : Axes3D
        The axes to draw in.
    T : array_like, shape (4, 4), or tuple (R, t)
        The frame's pose in the plot's coordinates: axis ``k`` runs from ``t`` to
        ``t + length * R[:, k]``.
    label : str, optional
        Text written beside the frame's origin, e.g. ``"{W}"``, by :func:`plot_label`: on the
        side of the origin that none of the three axes leaves to, in the view as drawn.
    length : float, optional
        Length of each axis line.
    label_avoid : array_like, shape (k, 3), optional
        Directions of further lines that leave the origin (a path through it, an arrow that
        ends there), which the label keeps clear of as well.
    **line_kwargs
        Passed to ``ax.plot`` (e.g. ``linewidth``, ``alpha``, ``linestyle``); not ``color``.

    Returns
    -------
    list of Line3D
        The x, y and z axis lines, in that order.
    """
    R, t = _pose_parts(T, "T")
    if R.ndim != 2:
        raise ValueError(f"T: expected a single pose, got a batch of shape {R.shape[:-2]}")
    length = check_positive(length, "length")
    line_kwargs.setdefault("linewidth", 2.0)
    segments = _triad_segments(R[None], t[None], length)[:, 0]
    pairs = zip(segments, AXIS_COLORS, strict=True)
    lines = [ax.plot(*seg.T, color=c, **line_kwargs)[0] for seg, c in pairs]
    if label is not None:
        avoid = np.concatenate([length * R.T, _directions(label_avoid, "label_avoid", 3)])
        plot_label(ax, t, label, avoid=avoid)
    return lines


def plot_label(ax, position, text, avoid=(), pad=4.0, **text_kwargs):
    """Write ``text`` beside ``position``, on the side of it that the given lines do not take.

    The four screen quadrants around the point (right and up of it, left and up, ...) are
    candidates; the label goes in the one whose diagonal is farthest in angle from every
    direction of ``avoid`` (the lines that leave the point: a frame's axes, an arrow's shaft),
    aligned so that its box lies inside that quadrant with its nearest corner ``pad`` points
    from the point, right and left, up and down. A quadrant that no line enters is at least 45°
    from each, so it is the one chosen when there is one, and then no line crosses the label:
    with up to three lines there always is. In 3D the quadrant is chosen each time the figure is
    drawn, in the view as drawn (``view_init`` after drawing, an interactive rotation), and of the
    quadrants that no line enters the first that keeps the label ``pad`` inside the screen
    extent of the axes' box is taken (a point at the box's right edge gets its label on the
    left).

    Parameters
    ----------
    ax : Axes3D or Axes
        The axes; 3D axes take 3D points and directions, 2D axes 2D ones.
    position : array_like, shape (3,) or (2,)
        The point the label belongs to.
    text : str
        The label.
    avoid : array_like, shape (k, 3) or (k, 2), optional
        The directions of the lines that leave the point, in the plot's coordinates.
    pad : float, optional
        Gap between the point and the label's box, in points, along x and along y.
    **text_kwargs
        Passed to the text (e.g. ``color``, ``fontsize``); not the alignment.

    Returns
    -------
    matplotlib.text.Text
        The label (in 3D a ``Text3D`` whose ``get_position_3d()`` is ``position`` and whose
        ``get_window_extent()`` is its box as drawn).
    """
    dim = 3 if _is_3d(ax) else 2
    position = as_array(position, "position", (dim,))
    avoid = _directions(avoid, "avoid", dim)
    pad = check_positive(pad, "pad")
    if dim == 3:
        from ._clear_label import ClearLabel3D

        label = ClearLabel3D(position, text, avoid, pad, **text_kwargs)
        ax.add_artist(label)
        return label
    from ._clear_label import alignment, clearest_quadrant

    screen = ax.transData.transform(np.vstack([position, position + avoid]))
    sx, sy = clearest_quadrant(screen[1:] - screen[0])
    return ax.annotate(
        text,
        position,
        xytext=(sx * pad, sy * pad),
        textcoords="offset points",
        **alignment(sx, sy),
        **text_kwargs,
    )


def plot_point(ax, p, label=None, color="black", label_avoid=(), **marker_kwargs):
    """Draw one point (or several) as a dot, with an optional label beside it.

    Parameters
    ----------
    ax : Axes3D or Axes
        The axes; 3D axes take points of 3 coordinates, 2D axes points of 2.
    p : array_like, shape (3,) or (n, 3) in 3D; (2,) or (n, 2) in 2D
        The point's coordinates in the plot's frame.
    label : str, optional
        Text written beside the (first) point, by :func:`plot_label`: right of it and up, or in
        another quadrant where ``label_avoid`` is given (or, in 3D, where that one would leave
        the box).
    color : color, optional
        Colour of the dot and of its label.
    label_avoid : array_like, shape (k, 3) or (k, 2), optional
        Directions of the lines that leave the (first) point, which the label keeps clear of.
    **marker_kwargs
        Passed to ``ax.plot`` (e.g. ``marker``, ``markersize``).

    Returns
    -------
    Line2D or Line3D
        The marker-only line holding the point(s).
    """
    dim = 3 if _is_3d(ax) else 2
    points = as_array(p, "p", (dim,)).reshape(-1, dim)
    marker_kwargs.setdefault("marker", "o")
    (line,) = ax.plot(*points.T, linestyle="none", color=color, **marker_kwargs)
    if label is not None:
        plot_label(ax, points[0], label, avoid=label_avoid, color=color)
    return line


def plot_vector(ax, v, origin=None, label=None, color="black", **arrow_kwargs):
    """Draw a vector as an arrow from ``origin`` (default: the plot's origin) to ``origin + v``.

    Parameters
    ----------
    ax : Axes3D or Axes
        The axes; 3D axes take 3-vectors, 2D axes 2-vectors.
    v : array_like, shape (3,) or (2,)
        The vector.
    origin : array_like, optional
        Where the arrow starts; zeros by default.
    label : str, optional
        Text written just beyond the arrow's tip, clear of the arrow (:func:`plot_label`).
    color : color, optional
        Colour of the arrow.
    **arrow_kwargs
        Passed to ``ax.quiver``.

    Returns
    -------
    matplotlib.quiver.Quiver or mpl_toolkits.mplot3d.art3d.Line3DCollection
        The arrow artist.
    """
    dim = 3 if _is_3d(ax) else 2
    v = as_array(v, "v", (dim,))
    origin = np.zeros(dim) if origin is None else as_array(origin, "origin", (dim,))
    if dim == 3:
        arrow_kwargs.setdefault("arrow_length_ratio", 0.1)
    else:
        arrow_kwargs.update(angles="xy", scale_units="xy", scale=1)
    arrow = ax.quiver(*origin, *v, color=color, **arrow_kwargs)
    if label is not None:
        plot_label(ax, origin + v, label, avoid=-v[None], color=color)
    return arrow


def plot_path(ax, points, **line_kwargs):
    """Draw a polyline through ``points`` (a path on the unit sphere, a trajectory's positions).

    Parameters
    ----------
    ax : Axes3D or Axes
        The axes; 3D axes take ``(n, 3)`` points, 2D axes ``(n, 2)``.
    points : array_like, shape (n, 3) or (n, 2)
        The vertices, in order.
    **line_kwargs
        Passed to ``ax.plot`` (e.g. ``color``, ``label``, ``linewidth``).

    Returns
    -------
    Line2D or Line3D
        The one line.
    """
    dim = 3 if _is_3d(ax) else 2
    points = as_array(points, "points", (dim,)).reshape(-1, dim)
    return ax.plot(*points.T, **line_kwargs)[0]


def plot_trajectory(ax, poses, every=None, triad_length=None, color="black", **line_kwargs):
    """Draw a trajectory: its path as one line, and a small x/y/z triad at every k-th pose.

    This is the book's ``plotTrajectory``. The triads are three ``Line3DCollection`` artists,
    one per axis colour, each holding a single polyline: the axis segments of all drawn poses
    separated by NaN breaks. matplotlib's cost is per path (per segment of a collection), so one
    path per colour draws 10,000 triads in a fraction of a second. Call :func:`set_axes_equal`
    afterwards.

    Parameters
    ----------
    ax : Axes3D
        The axes to draw in.
    poses : array_like, shape (N, 4, 4), or tuple (R (N, 3, 3), t (N, 3))
        The poses ``T_world_body``, in order.
    every : int, optional
        Draw a triad at poses ``0, every, 2 every, ...``; by default ``ceil(N / 50)``, about 50
        triads whatever the length.
    triad_length : float, optional
        Length of each triad axis; by default 5 % of the path's largest extent (1 if the path
        is a single point).
    color : color, optional
        Colour of the path.
    **line_kwargs
        Passed to ``ax.plot`` for the path (e.g. ``label``, ``linewidth``).

    Returns
    -------
    path : Line3D
        The path through the N positions.
    triads : list of Line3DCollection
        The x (red), y (green) and z (blue) axes of the drawn poses; segment ``i`` of
        collection ``k`` is rows ``3 i, 3 i + 1`` of its one polyline (row ``3 i + 2`` is NaN).
    """
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    R, t = _pose_parts(poses, "poses")
    if R.ndim != 3 or len(R) == 0:
        got = R.shape[:-2] + (4, 4)
        raise ValueError(f"poses: expected shape (N, 4, 4) with N >= 1, got {got}")
    every = int(np.ceil(len(R) / 50)) if every is None else int(check_positive(every, "every"))
    if triad_length is None:
        extent = np.ptp(t, axis=0).max()
        triad_length = 0.05 * extent if extent > 0 else 1.0
    triad_length = check_positive(triad_length, "triad_length")
    path = plot_path(ax, t, color=color, **line_kwargs)
    segments = _triad_segments(R[::every], t[::every], triad_length)
    breaks = np.full(segments.shape[:2] + (1, 3), np.nan)
    polylines = np.concatenate([segments, breaks], axis=2).reshape(3, -1, 3)
    pairs = zip(polylines, AXIS_COLORS, strict=True)
    triads = [Line3DCollection([line], colors=c) for line, c in pairs]
    for triad in triads:
        ax.add_collection3d(triad)
    return path, triads


def plot_pose_2d(ax, x, y, theta, label=None, length=1.0, label_avoid=(), **line_kwargs):
    r"""Draw a 2D robot pose: a dot at ``(x, y)`` and its body x (red) and y (green) axes.

    The body axes are the columns of the 2D rotation
    :math:`R(\theta) = \begin{bmatrix} \cos\theta & -\sin\theta \\ \sin\theta & \cos\theta
    \end{bmatrix}`, so the red line points where the robot heads.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D axes.
    x, y : float
        The position.
    theta : float
        The heading in radians, counter-clockwise from the plot's x axis.
    label : str, optional
        Text written beside the position, by :func:`plot_label`: on the side of it that
        neither axis leaves to.
    length : float, optional
        Length of each axis line.
    label_avoid : array_like, shape (k, 2), optional
        Directions of further lines that leave the position (an arrow that ends there), which
        the label keeps clear of as well.
    **line_kwargs
        Passed to ``ax.plot`` for the two axis lines.

    Returns
    -------
    list of Line2D
        The body x axis, the body y axis and the position dot.
    """
    origin = as_array([x, y], "x, y", (2,))
    theta = float(as_array(theta, "theta"))
    c, s = np.cos(theta), np.sin(theta)
    R = np.array([[c, -s], [s, c]])
    length = check_positive(length, "length")
    line_kwargs.setdefault("linewidth", 2.0)
    lines = [
        ax.plot(
            *np.stack([origin, origin + length * R[:, k]]).T, color=AXIS_COLORS[k], **line_kwargs
        )[0]
        for k in range(2)
    ]
    avoid = np.concatenate([length * R.T, _directions(label_avoid, "label_avoid", 2)])
    lines.append(plot_point(ax, origin, label=label, label_avoid=avoid))
    return lines


def plot_unit_sphere(ax, n_lines=12, color="0.8", **wire_kwargs):
    r"""Draw the unit sphere as a light wireframe, the stage for paths of a unit vector.

    Meridians and parallels of :math:`(\cos\phi \sin\vartheta, \sin\phi \sin\vartheta,
    \cos\vartheta)`; draw the paths on it with :func:`plot_path`.

    Parameters
    ----------
    ax : Axes3D
        The axes to draw in.
    n_lines : int, optional
        Number of meridians, and of latitude bands between the poles.
    color : color, optional
        Colour of the wireframe.
    **wire_kwargs
        Passed to ``ax.plot_wireframe`` (e.g. ``linewidth``, ``alpha``).

    Returns
    -------
    Line3DCollection
        The wireframe.
    """
    n_lines = int(check_positive(n_lines, "n_lines"))
    azimuth, polar = np.meshgrid(
        np.linspace(0.0, 2.0 * np.pi, 4 * n_lines + 1), np.linspace(0.0, np.pi, 4 * n_lines + 1)
    )
    x, y, z = np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)
    wire_kwargs.setdefault("linewidth", 0.5)
    return ax.plot_wireframe(x, y, z, rstride=4, cstride=4, color=color, **wire_kwargs)


def plot_orientation_paths(paths, t, colors, title=None, view_index=None):
    """Compare interpolated orientation paths: the body x axis tip on the sphere, and the speed.

    Left, in 3D: the tip of each orientation's body x axis (the first column of ``R``) on the
    unit sphere, with the start and the end marked (from the first path). Right: the angle turned
    per step of ``t``, in degrees, against ``t``: a constant speed is a horizontal line.

    Parameters
    ----------
    paths : dict of str to array_like, shape (n, 3, 3)
        The rotation matrices of each path at the parameters ``t``, by legend label.
    t : array_like, shape (n,)
        The interpolation parameter, increasing.
    colors : dict of str to colour
        The colour of each path, by the same labels.
    title : str, optional
        The figure's title.
    view_index : int, optional
        The sample of the first path the 3D view looks down on. By default the view looks at
        the first path face on: along the normal of the plane its tips lie closest to, from the
        side the path is on (a slerp is a circle about one axis, seen as a circle).

    Returns
    -------
    fig : matplotlib.figure.Figure
    speeds : dict of str to ndarray, shape (n - 1,)
        The angle of each step in degrees, by label (to print totals and ranges).
    """
    import matplotlib.pyplot as plt

    t = as_array(t, "t", ())
    paths = {name: as_array(R, f"paths[{name!r}]", (3, 3)) for name, R in paths.items()}
    speeds = {name: np.degrees(step_angles(R)) for name, R in paths.items()}
    first = next(iter(paths.values()))
    fig = plt.figure(figsize=(11, 4.8))
    if title:
        fig.suptitle(title)
    ax = new_3d_axes(fig, 121)
    plot_unit_sphere(ax)
    for name, R in paths.items():
        plot_path(ax, R[:, :, 0], color=colors[name], linewidth=2.5, label=name)
    plot_point(ax, first[0, :, 0], label=translated("start"), color="black")
    plot_point(ax, first[-1, :, 0], label=translated("end"), color="black")
    set_axes_equal(ax)
    tips = first[:, :, 0]
    if view_index is None:
        normal = np.linalg.svd(tips - tips.mean(axis=0))[2][-1]
        camera = normal if tips.mean(axis=0) @ normal >= 0 else -normal
    else:
        camera = tips[view_index]
    ax.view_init(
        elev=np.degrees(np.arcsin(np.clip(camera[2], -1.0, 1.0))),
        azim=np.degrees(np.arctan2(camera[1], camera[0])),
    )
    for set_ticks in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        set_ticks([-1, 0, 1])
    ax2 = fig.add_subplot(122)
    for name, speed in speeds.items():
        ax2.plot(t[1:], speed, color=colors[name], label=name, linewidth=2)
    ax2.set_xlabel("t")
    ax2.set_ylabel(translated("angle turned per step of t = {:.2g} [degrees]").format(t[1] - t[0]))
    ax2.set_title(translated("angular speed"))
    ax2.set_ylim(bottom=0)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    return fig, speeds


def plot_signal_panels(x, panels, xlabel, ylabels, marks=(), ncols=2):
    """A grid of line plots sharing one x axis, e.g. the components of a rotation along a turn.

    Parameters
    ----------
    x : array_like, shape (n,)
        The common abscissa.
    panels : sequence of (str, sequence of line)
        One ``(title, lines)`` per panel, row by row; a line is ``(values, label, color)`` or
        ``(values, label, color, kwargs)``, with ``kwargs`` passed to ``Axes.plot`` (e.g.
        ``{"linestyle": "--"}``).
    xlabel : str
        The label of the x axis, written under the bottom row.
    ylabels : sequence of str
        The y label of each row, written on its first panel.
    marks : sequence of float, optional
        Abscissas marked by thin vertical lines in every panel (e.g. the singularities).
    ncols : int, optional
        Panels per row.

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : ndarray of Axes, shape (rows, ncols)
    """
    import matplotlib.pyplot as plt

    x = as_array(x, "x", ())
    nrows = -(-len(panels) // ncols)
    if len(ylabels) != nrows:
        raise ValueError(f"ylabels: expected one label per row ({nrows}), got {len(ylabels)}")
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(5.5 * ncols, 3.5 * nrows), sharex=True, squeeze=False
    )
    for ax, (title, lines) in zip(axes.flat[: len(panels)], panels, strict=True):
        for values, label, color, *options in lines:
            style = {"linewidth": 2, **(options[0] if options else {})}
            ax.plot(x, values, label=label, color=color, **style)
        for mark in marks:
            ax.axvline(mark, color="0.85", linewidth=1, zorder=0)
        ax.set_title(title)
        ax.legend(fontsize=8, loc="best")  # where it covers the fewest data points
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    for row, label in zip(axes, ylabels, strict=True):
        row[0].set_ylabel(label)
    fig.tight_layout()
    return fig, axes
