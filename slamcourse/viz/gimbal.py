r"""The interactive gimbal of notebook 04: three sliders drive a Z-Y-X gimbal and a live readout.

:func:`gimbal_widget` returns an ipywidgets layout: sliders for yaw, pitch and roll in degrees,
beside them the 3D drawing of :func:`plot_gimbal` and a readout of

- the matrix :math:`R = R_z(\text{yaw}) R_y(\text{pitch}) R_x(\text{roll})`,
- the rank and the smallest singular value of the Jacobian of (yaw, pitch, roll) -> R
  (:func:`slamcourse.euler.euler_zyx_jacobian`), and
- a warning within 1° of the gimbal lock at pitch = ±90°, where the rank drops from 3 to 2.

The readout is a pure function (:func:`gimbal_readout` computes it, :func:`gimbal_readout_html`
shows it), so it is tested without a browser. The figure is rendered to a PNG with matplotlib's Agg
canvas (no pyplot, whatever the backend) and put into an ``ipywidgets.Output``; each slider
change replaces it, which works with the inline backend and in a static page alike.

Like the rest of slamcourse the functions take radians; only the sliders speak degrees.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import as_array, check_positive
from ..euler import euler_zyx_jacobian, euler_zyx_to_matrix
from ..rotation import rotx, roty, rotz
from .widgets import Slider, SliderView, angles_title, figure_png, readout_html
from .words import translated

#: How close to pitch = ±90° the readout warns of gimbal lock (radians, = 1°).
LOCK_MARGIN = np.deg2rad(1.0)

#: A singular value of the Jacobian counts towards its rank if it is larger than this times the
#: largest one. The smallest is ``sqrt(2 (1 - |sin(pitch)|))``, about ``cos(pitch)`` near the lock
#: (1.7e-6 at 89.9999°); at ±90° in float64 it is rounding, about 2e-16.
RANK_TOL = 1e-10

#: Camera of the drawing, (elevation, azimuth) in degrees: all three rings are seen obliquely at
#: the start values, and the yaw and pitch rings visibly share a plane at the lock.
VIEW = (20.0, -110.0)

#: Slider limits in degrees: yaw and roll in [-180, 180], pitch in [-90, 90].
SLIDER_LIMITS = {"yaw": (-180.0, 180.0), "pitch": (-90.0, 90.0), "roll": (-180.0, 180.0)}


@dataclass(frozen=True)
class GimbalReadout:
    """What the gimbal readout shows for one (yaw, pitch, roll).

    Attributes
    ----------
    R : numpy.ndarray, shape (3, 3)
        The rotation matrix ``Rz(yaw) Ry(pitch) Rx(roll)``.
    singular_values : numpy.ndarray, shape (3,)
        Singular values of the Jacobian (:func:`euler_zyx_jacobian`), largest first.
    rank : int
        How many of them exceed ``rank_tol`` times the largest: 3, or 2 at the lock.
    degrees_from_lock : float
        ``90 - |pitch|`` in degrees.
    near_lock : bool
        True within the lock margin (1° by default) of pitch = ±90°.
    pitch_sign : int
        +1 for pitch >= 0, -1 below: which lock is near (+90° or -90°).
    """

    R: np.ndarray
    singular_values: np.ndarray
    rank: int
    degrees_from_lock: float
    near_lock: bool
    pitch_sign: int

    @property
    def smallest_singular_value(self) -> float:
        """The smallest singular value of the Jacobian, ``sqrt(2 (1 - |sin(pitch)|))``."""
        return float(self.singular_values[-1])


def gimbal_readout(yaw, pitch, roll, lock_margin=LOCK_MARGIN, rank_tol=RANK_TOL) -> GimbalReadout:
    r"""The readout of the gimbal at one (yaw, pitch, roll): R, the Jacobian's rank, the lock.

    Parameters
    ----------
    yaw, pitch, roll : float
        Intrinsic Z-Y-X Euler angles in radians.
    lock_margin : float, optional
        Warn when :math:`\pi/2 - |\text{pitch}|` is at most this (radians); default 1°.
    rank_tol : float, optional
        Relative threshold of the numerical rank, see :data:`RANK_TOL`.

    Returns
    -------
    GimbalReadout
    """
    angles = as_array([yaw, pitch, roll], "yaw, pitch, roll", (3,))
    lock_margin = check_positive(lock_margin, "lock_margin")
    rank_tol = check_positive(rank_tol, "rank_tol")
    yaw, pitch, roll = angles
    R = euler_zyx_to_matrix(yaw, pitch, roll)
    singular_values = np.linalg.svd(euler_zyx_jacobian(yaw, pitch, roll), compute_uv=False)
    rank = int(np.count_nonzero(singular_values > rank_tol * singular_values[0]))
    from_lock = 0.5 * np.pi - abs(pitch)
    return GimbalReadout(
        R,
        singular_values,
        rank,
        float(np.rad2deg(from_lock)),
        bool(from_lock <= lock_margin),
        1 if pitch >= 0 else -1,
    )


def gimbal_readout_html(readout: GimbalReadout) -> str:
    """The readout as a compact table: the matrix, the rank and the lock warning, in the
    notebook's language (:mod:`slamcourse.viz.words`)."""
    rows = [
        (translated("rank of the Jacobian d(R)/d(yaw, pitch, roll)"), f"<b>{readout.rank}</b>"),
        (translated("smallest singular value"), f"<b>{readout.smallest_singular_value:.2e}</b>"),
    ]
    notes = []
    if readout.near_lock:
        combination = translated("yaw - roll" if readout.pitch_sign > 0 else "yaw + roll")
        notes.append(
            translated(
                "<b>&#9888; Gimbal lock</b>: pitch is {:.2f}&deg; from {:+d}&deg;. The roll axis "
                "lies (almost) on the yaw axis: the matrix depends (almost) only on {}, and one "
                "degree of freedom is lost."
            ).format(readout.degrees_from_lock, 90 * readout.pitch_sign, combination)
        )
    return readout_html(
        translated("R = Rz(yaw) Ry(pitch) Rx(roll)"),
        readout.R,
        rows,
        notes,
        note_style="background:#fde2e2;color:#8b0000;border:1px solid #8b0000",
    )


#: The gimbal's rings, outermost first: (name, elementary rotation, its axis, the ring's plane
#: in its own frame: the axis and the next ring's axis).
_GIMBAL_RINGS = (("yaw", rotz, 2, (1, 2)), ("pitch", roty, 1, (0, 1)), ("roll", rotx, 0, (0, 2)))


def plot_gimbal(ax, yaw, pitch, roll, radii=(1.0, 0.82, 0.64), body_length=0.45):
    r"""Draw a Z-Y-X gimbal at ``(yaw, pitch, roll)``: three nested rings and the body's axes.

    Each ring turns about one axis of the frame it hangs in: the yaw ring (outermost) about the
    world z axis, the pitch ring about the y axis of :math:`R_z(\text{yaw})`, the roll ring
    about the x axis of :math:`R_z(\text{yaw}) R_y(\text{pitch})`; the body carries
    :math:`R = R_z(\text{yaw}) R_y(\text{pitch}) R_x(\text{roll})`. Each ring is drawn in the
    colour of its rotation axis (yaw blue, pitch green, roll red), with that axis as a dashed
    line, and lies in the plane of its own axis and the next ring's axis, so at pitch = 0 the
    three rings are mutually perpendicular. At pitch = ±90° the roll axis falls onto the yaw
    axis and the yaw and pitch rings become coplanar: gimbal lock. Limits are fixed and equal.

    Parameters
    ----------
    ax : Axes3D
        The axes to draw in (clear it first when redrawing from a slider).
    yaw, pitch, roll : float
        The intrinsic Z-Y-X Euler angles in radians.
    radii : tuple of three float, optional
        Radii of the yaw, pitch and roll rings, outermost first.
    body_length : float, optional
        Length of the body's x, y, z axes.

    Returns
    -------
    dict
        ``"yaw"``, ``"pitch"``, ``"roll"``: each ring's Line3D; ``"body"``: the body's x, y, z
        axis lines (as :func:`slamcourse.viz.plot.plot_frame`).
    """
    from .plot import AXIS_COLORS, plot_frame, plot_path

    s = np.linspace(0.0, 2.0 * np.pi, 121)
    frame = np.eye(3)
    artists = {}
    angles = as_array([yaw, pitch, roll], "yaw, pitch, roll", (3,))
    radii = as_array(radii, "radii", (3,))
    for (name, rotation, axis, plane), angle, radius in zip(
        _GIMBAL_RINGS, angles, radii, strict=True
    ):
        frame = frame @ rotation(angle)
        circle = np.zeros((len(s), 3))
        circle[:, plane[0]], circle[:, plane[1]] = radius * np.cos(s), radius * np.sin(s)
        color = AXIS_COLORS[axis]
        artists[name] = plot_path(ax, circle @ frame.T, color=color, linewidth=3.0, alpha=0.7)
        shaft = 1.1 * radius * np.outer([-1.0, 1.0], frame[:, axis])
        plot_path(ax, shaft, color=color, linestyle="--", linewidth=1.0)
    artists["body"] = plot_frame(ax, (frame, np.zeros(3)), length=body_length)
    limit = 1.1 * max(radii)
    ax.set_xlim3d(-limit, limit)
    ax.set_ylim3d(-limit, limit)
    ax.set_zlim3d(-limit, limit)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    return artists


def gimbal_png(yaw, pitch, roll, size=4.8, dpi=80) -> bytes:
    """A PNG of :func:`plot_gimbal` at (yaw, pitch, roll) in radians."""

    def draw(ax):
        plot_gimbal(ax, yaw, pitch, roll)
        ax.view_init(elev=VIEW[0], azim=VIEW[1])

    title = angles_title(*np.rad2deg([yaw, pitch, roll]))
    return figure_png(draw, title=title, size=size, dpi=dpi)


class GimbalView(SliderView):
    """The interactive gimbal: sliders ``"yaw"``, ``"pitch"``, ``"roll"`` in degrees, the
    :func:`gimbal_readout_html` of the current angles and the :func:`gimbal_png` drawing."""

    def __init__(self, yaw=30.0, pitch=20.0, roll=10.0, step=0.5):
        spec = {name: Slider(low, high, step, "deg") for name, (low, high) in SLIDER_LIMITS.items()}
        super().__init__(spec, {"yaw": yaw, "pitch": pitch, "roll": roll})

    def angles(self) -> np.ndarray:
        """The slider values as (yaw, pitch, roll) in radians."""
        return np.deg2rad([self.sliders[name].value for name in SLIDER_LIMITS])

    def render(self) -> tuple[str, bytes]:
        """Readout and drawing of the current angles."""
        yaw, pitch, roll = self.angles()
        return gimbal_readout_html(gimbal_readout(yaw, pitch, roll)), gimbal_png(yaw, pitch, roll)


def gimbal_widget(yaw=30.0, pitch=20.0, roll=10.0):
    """The interactive gimbal: sliders for yaw, pitch, roll (degrees), readout and 3D drawing.

    Parameters
    ----------
    yaw, pitch, roll : float, optional
        Start values in degrees.

    Returns
    -------
    GimbalView
        Display it as the last expression of a cell: the three sliders, the readout and the
        gimbal's drawing, with a PNG of the drawing for renderers without a kernel. Its
        ``sliders`` (``yaw``, ``pitch``, ``roll``) can be set from code.
    """
    return GimbalView(yaw, pitch, roll)
