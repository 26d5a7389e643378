r"""The interactive pose viewer of notebook 06 (the book's ``visualizeGeometry``).

:func:`pose_viewer` returns an ipywidgets layout: six sliders, yaw, pitch, roll (degrees) and
x, y, z (metres), set one pose

.. math::
    T_{WB} = \begin{bmatrix} R_z(\text{yaw}) R_y(\text{pitch}) R_x(\text{roll}) & t \\
    0^T & 1 \end{bmatrix}, \qquad t = (x, y, z)^T,

the pose of a body frame B in the world frame W, so that :math:`p_W = T_{WB}\, p_B`. Beside the
sliders, a 3D view (:func:`draw_pose`: the world frame, the body frame, the translation ``t``)
and a live readout of ``T``, the quaternion in both storage orders, the rotation vector, the
axis and angle, and the Euler angles read back from ``R`` (with a note at gimbal lock).

The readout is a pure function, :func:`pose_readout` (built on the conversion calculator,
:func:`slamcourse.calculator.convert`), shown by :func:`pose_readout_html`, so it is tested without
a browser. The figure is rendered to a PNG with matplotlib's Agg canvas (no pyplot, whatever the
backend) and put into an ``ipywidgets.Output``; each slider change replaces it.

Like the rest of slamcourse the functions take radians; only the sliders speak degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import as_array, check_positive
from ..calculator import convert
from ..transform import make_transform
from .widgets import Slider, SliderView, angles_title, figure_png, fixed, readout_html
from .words import translated

#: Slider limits: angles in degrees (yaw, roll in [-180, 180], pitch in [-90, 90]), x, y, z in
#: metres.
SLIDER_LIMITS = {
    "yaw": (-180.0, 180.0),
    "pitch": (-90.0, 90.0),
    "roll": (-180.0, 180.0),
    "x": (-1.5, 1.5),
    "y": (-1.5, 1.5),
    "z": (-1.5, 1.5),
}

#: Half the side of the fixed, equal-aspect cube the viewer draws in (metres): the sliders'
#: 1.5 m plus most of the body frame's axes.
VIEW_LIMIT = 2.0

_ANGLES = ("yaw", "pitch", "roll")


@dataclass(frozen=True)
class PoseReadout:
    """Everything the pose viewer shows for one pose ``T_world_body``.

    Attributes
    ----------
    T : numpy.ndarray, shape (4, 4)
        ``[[R, t], [0, 1]]`` with ``R = Rz(yaw) Ry(pitch) Rx(roll)``.
    quat_wxyz : numpy.ndarray, shape (4,)
        The unit quaternion of ``R``, ``w >= 0``, scalar first (slamcourse, Eigen's constructor).
    quat_xyzw : numpy.ndarray, shape (4,)
        The same, scalar last (Eigen ``coeffs()``, SciPy's default, ROS, TUM files).
    rotvec : numpy.ndarray, shape (3,)
        The rotation vector ``θ n``, ``θ`` in [0, pi].
    axis : numpy.ndarray, shape (3,)
        The unit axis ``n`` (any axis when ``θ = 0``).
    angle : float
        ``θ`` in radians.
    euler : numpy.ndarray, shape (3,)
        (yaw, pitch, roll) in radians read back from ``R`` by
        :func:`slamcourse.matrix_to_euler_zyx`: the sliders' values, except where the
        representation is not unique (yaw or roll at ±180°, gimbal lock).
    gimbal_lock : bool
        True at pitch = ±90°, where roll is set to 0 and yaw carries yaw ∓ roll.
    notes : tuple of str
        The calculator's notes (gimbal lock, near lock, angle 0 or 180°).
    """

    T: np.ndarray
    quat_wxyz: np.ndarray
    quat_xyzw: np.ndarray
    rotvec: np.ndarray
    axis: np.ndarray
    angle: float
    euler: np.ndarray
    gimbal_lock: bool
    notes: tuple[str, ...]


def pose_readout(yaw, pitch, roll, x, y, z) -> PoseReadout:
    r"""The readout of the pose viewer for one pose: T and every rotation representation.

    Parameters
    ----------
    yaw, pitch, roll : float
        Intrinsic Z-Y-X Euler angles in radians, :math:`R = R_z(\text{yaw}) R_y(\text{pitch})
        R_x(\text{roll})`.
    x, y, z : float
        The translation ``t``: the body origin in world coordinates.

    Returns
    -------
    PoseReadout

    Raises
    ------
    ValueError
        If a value is not a finite number.
    """
    angles = as_array([yaw, pitch, roll], "yaw, pitch, roll", (3,))
    t = as_array([x, y, z], "x, y, z", (3,))
    rotation = convert("euler-zyx", angles.tolist(), degrees=False)
    R = np.array(rotation["matrix"])
    return PoseReadout(
        T=make_transform(R, t),
        quat_wxyz=np.array(rotation["quat_wxyz"]),
        quat_xyzw=np.array(rotation["quat_xyzw"]),
        rotvec=np.array(rotation["rotvec"]),
        axis=np.array(rotation["axis"]),
        angle=rotation["angle_rad"],
        euler=np.array([rotation["euler_zyx_rad"][name] for name in _ANGLES]),
        gimbal_lock=rotation["gimbal_lock"],
        notes=tuple(rotation["notes"]),
    )


def _numbers(values, decimals: int = 4) -> str:
    """``[a, b, c]`` with fixed decimals and no ``-0.0000``."""
    return "[" + ", ".join(fixed(v, decimals) for v in values) + "]"


def pose_readout_html(readout: PoseReadout) -> str:
    """The readout as a compact table: T beside one row per representation, and the notes;
    the labels in the notebook's language (:mod:`slamcourse.viz.words`), the notes (the core
    calculator's) in English."""
    yaw, pitch, roll = np.rad2deg(readout.euler)
    rows = [
        ("quaternion [w, x, y, z]", _numbers(readout.quat_wxyz)),
        ("[x, y, z, w] (Eigen coeffs(), SciPy, TUM)", _numbers(readout.quat_xyzw)),
        ("rotation vector θn", f"{_numbers(readout.rotvec)}, |θn| = {readout.angle:.4f} rad"),
        ("axis n, angle θ", f"{_numbers(readout.axis)}, {np.rad2deg(readout.angle):.2f}&deg;"),
        (
            "Euler Z-Y-X read back from R",
            translated("yaw {:.2f}&deg;, pitch {:.2f}&deg;, roll {:.2f}&deg;").format(
                yaw, pitch, roll
            ),
        ),
    ]
    rows = [(translated(label), value) for label, value in rows]
    return readout_html(
        "T_world_body", readout.T, rows, [f"&#9888; {note}" for note in readout.notes]
    )


def draw_pose(ax, T, body_length=0.8, limit=VIEW_LIMIT):
    """Draw the world frame W, the body frame B at ``T = T_world_body`` and the translation.

    The world axes have length 1, the body axes ``body_length`` (both red, green, blue for x, y,
    z); a grey arrow runs from W's origin to B's origin (the translation ``t``, its name beside
    its middle) and a dotted line drops from B's origin to the ground plane z = 0, so that the
    height can be read; the frames' names keep clear of their axes, of the arrow and of the
    dotted line (:func:`slamcourse.viz.plot.plot_label`). The view is
    the fixed cube ``[-limit, limit]^3`` with equal aspect, so that poses can be compared.

    Parameters
    ----------
    ax : Axes3D
        The axes to draw in (clear it first when redrawing).
    T : array_like, shape (4, 4)
        The body's pose in the world frame.
    body_length : float, optional
        Length of the body frame's axes.
    limit : float, optional
        Half the side of the view cube.

    Returns
    -------
    dict
        ``"world"`` and ``"body"``: the x, y, z axis lines of each frame (as
        :func:`slamcourse.viz.plot.plot_frame`); ``"translation"``: the arrow.
    """
    from .plot import plot_frame, plot_label, plot_path, plot_vector

    T = as_array(T, "T", (4, 4))
    if T.ndim != 2:
        raise ValueError(f"T: expected a single pose of shape (4, 4), got {T.shape}")
    T = make_transform(T[:3, :3], T[:3, 3])  # checks that R is a rotation
    limit = check_positive(limit, "limit")
    t = T[:3, 3]
    ground = np.array([t[0], t[1], 0.0])
    artists = {
        "world": plot_frame(ax, np.eye(4), label="{W}", length=1.0, label_avoid=t),
        "translation": plot_vector(ax, t, color="0.35", linewidth=1.5),
        "body": plot_frame(
            ax, T, label="{B}", length=body_length, linewidth=3.0, label_avoid=[-t, ground - t]
        ),
    }
    plot_label(ax, t / 2, "t", avoid=[t, -t], color="0.35")  # beside the arrow's middle
    plot_path(ax, np.stack([t, ground]), color="0.6", linestyle=":", linewidth=1.0)
    ticks = np.arange(-np.floor(limit), np.floor(limit) + 1.0)  # whole metres
    for set_limits, set_ticks in (
        (ax.set_xlim3d, ax.set_xticks),
        (ax.set_ylim3d, ax.set_yticks),
        (ax.set_zlim3d, ax.set_zticks),
    ):
        set_limits(-limit, limit)
        set_ticks(ticks)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    return artists


def pose_png(T, title=None, size=4.8, dpi=80) -> bytes:
    """A PNG of :func:`draw_pose` at ``T``."""
    return figure_png(
        lambda ax: draw_pose(ax, T),
        title=title,
        labels=("x [m]", "y [m]", "z [m]"),
        size=size,
        dpi=dpi,
    )


class PoseView(SliderView):
    """The pose viewer: sliders ``"yaw"``, ``"pitch"``, ``"roll"`` in degrees and ``"x"``,
    ``"y"``, ``"z"`` in metres, the :func:`pose_readout_html` of the pose and its
    :func:`pose_png` drawing."""

    def __init__(self, yaw=30.0, pitch=20.0, roll=10.0, x=1.2, y=0.8, z=1.0):
        spec = {
            name: Slider(low, high, 0.5, "deg")
            if name in _ANGLES
            else Slider(low, high, 0.05, "m", ".2f")
            for name, (low, high) in SLIDER_LIMITS.items()
        }
        super().__init__(spec, {"yaw": yaw, "pitch": pitch, "roll": roll, "x": x, "y": y, "z": z})

    def pose(self) -> tuple[float, ...]:
        """The slider values as (yaw, pitch, roll) in radians and (x, y, z) in metres."""
        values = self.values()
        angles = np.deg2rad([values[name] for name in _ANGLES])
        return (*(float(a) for a in angles), values["x"], values["y"], values["z"])

    def render(self) -> tuple[str, bytes]:
        """Readout and drawing of the current pose."""
        readout = pose_readout(*self.pose())
        title = angles_title(*(self.sliders[name].value for name in _ANGLES))
        return pose_readout_html(readout), pose_png(readout.T, title=title)


def pose_viewer(yaw=30.0, pitch=20.0, roll=10.0, x=1.2, y=0.8, z=1.0):
    """The interactive pose viewer: sliders, a live readout and a 3D view of the body frame.

    Parameters
    ----------
    yaw, pitch, roll : float, optional
        Start angles in degrees.
    x, y, z : float, optional
        Start translation in metres.

    Returns
    -------
    PoseView
        The last expression of a cell shows the six sliders, the readout (``T`` and its
        rotation in every representation) and the body frame in 3D; a PNG of that view stands
        in for it where no kernel runs. Code can move the pose through its ``sliders`` (the
        angles and ``x``, ``y``, ``z``).
    """
    return PoseView(yaw, pitch, roll, x, y, z)
