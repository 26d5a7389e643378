"""Tests of slamcourse.viz.plot: each helper draws what its docstring says (inspected artists)."""

import io
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from matplotlib.colors import to_rgb
from mpl_toolkits.mplot3d import proj3d
from scipy.spatial.transform import Rotation

from slamcourse.viz import plot
from slamcourse.viz._clear_label import clearest_quadrant
from slamcourse.viz.gimbal import plot_gimbal

RGB = [(1.0, 0.0, 0.0), to_rgb("green"), (0.0, 0.0, 1.0)]


def segments3d(collection):
    """The 3D segments of a Line3DCollection (matplotlib keeps them in ``_segments3d``)."""
    return np.asarray(collection._segments3d)


def triad_segments(triad):
    """The (n, 2, 3) segments of a plot_trajectory triad: one polyline with NaN breaks."""
    (polyline,) = triad._segments3d
    pieces = np.asarray(polyline).reshape(-1, 3, 3)
    assert np.isnan(pieces[:, 2]).all() and not np.isnan(pieces[:, :2]).any()
    return pieces[:, :2]


def line_points(line):
    """The vertices of a Line3D as an (n, 3) array."""
    return np.column_stack(line.get_data_3d())


def helix_poses(n):
    """n poses on a helix, each turned by its yaw about z (numpy only, no slamcourse core)."""
    s = np.linspace(0.0, 20.0, n)
    poses = np.tile(np.eye(4), (n, 1, 1))
    poses[:, :3, :3] = Rotation.from_euler("z", s[:, None]).as_matrix()
    poses[:, :3, 3] = np.column_stack([np.cos(s), np.sin(s), s / 10])
    return poses


def test_import_slamcourse_does_not_load_matplotlib():
    code = "import sys, slamcourse, slamcourse.viz.plot; print('matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_new_3d_axes_keeps_ticks_few_whatever_the_limits(ax3d):
    from matplotlib.figure import Figure

    for ax in (ax3d, plot.new_3d_axes(Figure(figsize=(12, 4.6)), (1, 3, 2))):
        for limits in ((-1, 1), (-3.7, 12.2)):
            ax.set_xlim(*limits), ax.set_ylim(*limits), ax.set_zlim(*limits)
            for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
                ticks = [t for t in axis.get_ticklocs() if limits[0] <= t <= limits[1]]
                assert 3 <= len(ticks) <= plot.MAX_3D_TICKS


def test_new_3d_axes_is_labelled_3d(ax3d):
    assert ax3d.name == "3d"
    assert (ax3d.get_xlabel(), ax3d.get_ylabel(), ax3d.get_zlabel()) == ("x", "y", "z")
    fig = plt.figure()
    ax = plot.new_3d_axes(fig, 122, title="world", labels=("x [m]", "y [m]", "z [m]"))
    assert ax.figure is fig and ax.get_title() == "world" and ax.get_zlabel() == "z [m]"
    assert ax.get_subplotspec().colspan.start == 1
    plt.close(fig)


def test_new_2d_axes_is_labelled_and_equal(ax2d):
    assert (ax2d.get_xlabel(), ax2d.get_ylabel()) == ("x", "y")
    assert ax2d.get_aspect() == 1.0


def test_set_axes_equal_gives_equal_spans_about_each_centre(ax3d):
    ax3d.set_xlim3d(0, 1)
    ax3d.set_ylim3d(-4, 2)
    ax3d.set_zlim3d(10, 10.5)
    assert plot.set_axes_equal(ax3d) is ax3d
    limits = np.array([ax3d.get_xlim3d(), ax3d.get_ylim3d(), ax3d.get_zlim3d()])
    np.testing.assert_allclose(limits[:, 1] - limits[:, 0], 6.0)
    np.testing.assert_allclose(limits.mean(axis=1), [0.5, -1.0, 10.25])
    box = ax3d.get_box_aspect()
    np.testing.assert_allclose(box, box[0])
    plot.set_axes_equal(ax3d, margin=0.5)
    np.testing.assert_allclose(np.diff(ax3d.get_ylim3d()), 9.0)


def test_plot_frame_draws_red_green_blue_columns_of_r_at_t(ax3d):
    R = Rotation.from_rotvec([0.3, -0.5, 1.1]).as_matrix()
    t = np.array([1.0, 2.0, -0.5])
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    lines = plot.plot_frame(ax3d, T, label="{B}", length=0.5)
    assert [to_rgb(line.get_color()) for line in lines] == RGB
    for k, line in enumerate(lines):
        np.testing.assert_allclose(line_points(line), [t, t + 0.5 * R[:, k]], atol=1e-15)
    (text,) = ax3d.texts
    assert text.get_text() == "{B}"
    np.testing.assert_allclose(text.get_position_3d(), t)
    same = plot.plot_frame(ax3d, (R, t), length=0.5, alpha=0.3)
    for a, b in zip(lines, same, strict=True):
        np.testing.assert_array_equal(line_points(a), line_points(b))
        assert b.get_alpha() == 0.3


#: Views (elevation, azimuth) the label tests draw in: the default, the notebooks' own, from
#: below, from nearly straight above and edge on.
VIEWS = [(30, -60), (20, 20), (22, -70), (-40, 135), (85, 10), (0, 0)]


def screen_points(ax, points):
    """Display pixels of 3D (after a draw: in the view as drawn) or 2D data points."""
    points = np.asarray(points, dtype=float)
    if ax.name == "3d":
        x, y, _ = proj3d.proj_transform(*points.T, ax.get_proj())
        points = np.column_stack([x, y])
    return ax.transData.transform(points)


def unit_cube(ax):
    """View the cube [-1, 1]^3 with equal aspect."""
    ax.set_xlim3d(-1, 1), ax.set_ylim3d(-1, 1), ax.set_zlim3d(-1, 1)
    plot.set_axes_equal(ax)


def gap_to_box(box, points):
    """Smallest distance in pixels from the points to the box (0 for a point inside it)."""
    dx = np.maximum(np.maximum(box.x0 - points[:, 0], points[:, 0] - box.x1), 0.0)
    dy = np.maximum(np.maximum(box.y0 - points[:, 1], points[:, 1] - box.y1), 0.0)
    return np.hypot(dx, dy).min()


def assert_label_clear(ax, label, point, segments, pad=4.0):
    """The label's box, as drawn, touches none of the segments (drawn from ``point``, each
    sampled at 200 points) by less than ``pad`` points, and its corner nearest ``point`` is
    ``pad`` points from it along x and y: beside the point, not just anywhere."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    box = label.get_window_extent(renderer)
    pad_px = renderer.points_to_pixels(pad)
    s = np.linspace(0.0, 1.0, 200)[:, None]
    for start, end in segments:
        line = screen_points(ax, start + s * (np.asarray(end) - start))
        assert gap_to_box(box, line) >= 0.999 * pad_px
    origin = screen_points(ax, [point])[0]
    corner_gaps = [
        min(abs(box.x0 - origin[0]), abs(box.x1 - origin[0])),
        min(abs(box.y0 - origin[1]), abs(box.y1 - origin[1])),
    ]
    np.testing.assert_allclose(corner_gaps, pad_px, rtol=1e-6)


#: A screen direction of up to 100 pixels, not one seen end on (clearest_quadrant ignores those
#: shorter than 1e-9 pixels).
SCREEN_DIRECTION = st.tuples(st.floats(-100, 100), st.floats(-100, 100)).filter(
    lambda d: np.hypot(*d) > 1e-6
)


@given(st.lists(SCREEN_DIRECTION, max_size=3))
def test_clearest_quadrant_is_one_no_direction_enters(directions):
    """No direction enters the chosen quadrant, but for one along its edge to within 1e-9 of its
    length (a line that would reach a label pad pixels off its edge after 1e9 pad pixels)."""
    sx, sy = clearest_quadrant(np.array(directions).reshape(-1, 2))
    for dx, dy in directions:
        edge = 1e-9 * np.hypot(dx, dy)
        assert sx * dx <= edge or sy * dy <= edge


def test_clearest_quadrant_prefers_right_and_up_among_equals():
    assert clearest_quadrant(np.zeros((0, 2))) == (1.0, 1.0)
    assert clearest_quadrant([[0.0, -1.0]]) == (1.0, 1.0)  # below: right-up and left-up tie
    assert clearest_quadrant([[0.03, -1.0]]) == (1.0, 1.0)  # leaning by 2 degrees: still a tie
    assert clearest_quadrant([[0.0, 1.0]]) == (1.0, -1.0)
    assert clearest_quadrant([[1.0, 0.0], [0.0, 1.0]]) == (-1.0, -1.0)
    assert clearest_quadrant([[1.0, 1.0], [-1.0, 1.0], [1.0, -1.0]]) == (-1.0, -1.0)


@pytest.mark.parametrize("seed", range(6))
def test_plot_frame_label_clears_its_axes_in_every_view(ax3d, seed):
    R = Rotation.random(random_state=seed).as_matrix()
    t = np.array([0.3, -0.2, 0.1])
    plot.plot_frame(ax3d, (R, t), label="{C}", length=0.6)
    (label,) = ax3d.texts
    np.testing.assert_array_equal(label.get_position_3d(), t)
    unit_cube(ax3d)
    for elev, azim in VIEWS:
        ax3d.view_init(elev=elev, azim=azim)  # after drawing: the label follows the view
        assert_label_clear(ax3d, label, t, [(t, t + 0.6 * R[:, k]) for k in range(3)])


def test_plot_frame_label_clears_the_extra_directions_too(ax3d):
    along = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # two lines leaving the origin
    plot.plot_frame(ax3d, np.eye(4), label="{W}", length=0.5, label_avoid=[[0.0, 0.0, -1.0]])
    for direction in along:
        plot.plot_path(ax3d, [np.zeros(3), direction])
    (label,) = ax3d.texts
    unit_cube(ax3d)
    for elev, azim in VIEWS[:3]:
        ax3d.view_init(elev=elev, azim=azim)
        axes = [(np.zeros(3), 0.5 * np.eye(3)[k]) for k in range(3)]
        assert_label_clear(ax3d, label, np.zeros(3), [*axes, (np.zeros(3), [0.0, 0.0, -1.0])])


def test_a_3d_label_at_the_edge_of_the_box_stays_inside_it(ax3d):
    unit_cube(ax3d)
    corners = np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).reshape(3, -1).T
    labels = [plot.plot_label(ax3d, corner, "a long label") for corner in corners]
    for elev, azim in VIEWS:
        ax3d.view_init(elev=elev, azim=azim)
        ax3d.figure.canvas.draw()
        screen = screen_points(ax3d, corners)
        pad = ax3d.figure.canvas.get_renderer().points_to_pixels(4.0)  # plot_label's pad
        low, high = screen.min(axis=0) + 0.999 * pad, screen.max(axis=0) - 0.999 * pad
        for k in (np.argmax(screen[:, 0]), np.argmin(screen[:, 0])):  # the left and right ends
            box = labels[k].get_window_extent()
            assert (low[0] <= box.x0) and (box.x1 <= high[0])


def test_plot_vector_label_sits_beyond_the_tip(ax3d, ax2d):
    origin, v = np.array([0.2, 0.1, -0.3]), np.array([-0.6, 0.5, 0.4])
    plot.plot_vector(ax3d, v, origin=origin, label="v")
    unit_cube(ax3d)
    for elev, azim in VIEWS:
        ax3d.view_init(elev=elev, azim=azim)
        assert_label_clear(ax3d, ax3d.texts[0], origin + v, [(origin, origin + v)])
    for v2 in ([1.0, 0.3], [-1.0, 0.3], [-0.2, -1.0], [0.0, 1.0]):
        label_count = len(ax2d.texts)
        plot.plot_vector(ax2d, v2, label="a long label")
        ax2d.set_xlim(-1.5, 1.5), ax2d.set_ylim(-1.5, 1.5)
        assert_label_clear(ax2d, ax2d.texts[label_count], v2, [(np.zeros(2), v2)])


def test_plot_pose_2d_label_clears_its_axes_and_the_extra_directions(ax2d):
    ax2d.set_xlim(-2, 4), ax2d.set_ylim(-2, 3)
    for k, theta in enumerate(np.radians([0.0, 30.0, 135.0, -100.0])):
        origin = np.array([k * 0.5, 0.0])
        arrow = np.array([-1.0, -0.6])  # an arrow that arrives at the pose from below left
        plot.plot_pose_2d(ax2d, *origin, theta, label="robot", length=0.8, label_avoid=[arrow])
        R = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])
        segments = [(origin, origin + 0.8 * R[:, 0]), (origin, origin + 0.8 * R[:, 1])]
        assert_label_clear(ax2d, ax2d.texts[k], origin, [*segments, (origin, origin + arrow)])


def test_plot_point_label_is_beside_the_dot_and_clear_of_the_given_lines(ax2d):
    ax2d.set_xlim(-2, 2), ax2d.set_ylim(-2, 2)
    point = np.array([np.cos(0.5), np.sin(0.5)])  # on the unit circle: tangents and a diameter
    tangent = np.array([-point[1], point[0]])
    lines = [tangent, -tangent, -2 * point]
    plot.plot_point(ax2d, point, label="θ = 420°", color="purple", label_avoid=lines)
    (label,) = ax2d.texts
    assert to_rgb(label.get_color()) == to_rgb("purple")
    assert_label_clear(ax2d, label, point, [(point, point + d) for d in lines])


def test_plot_label_refuses_bad_directions(ax3d, ax2d):
    with pytest.raises(ValueError, match=r"avoid: expected shape \(\.\.\., 3\)"):
        plot.plot_label(ax3d, np.zeros(3), "p", avoid=[1.0, 0.0])
    with pytest.raises(ValueError, match="label_avoid: expected shape"):
        plot.plot_pose_2d(ax2d, 0.0, 0.0, 0.0, label="r", label_avoid=[[1.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="pad: expected a finite number > 0"):
        plot.plot_label(ax2d, np.zeros(2), "p", pad=0)


def test_plot_frame_refuses_bad_poses(ax3d):
    with pytest.raises(ValueError, match=r"T: expected shape \(\.\.\., 4, 4\), got \(3, 4\)"):
        plot.plot_frame(ax3d, np.zeros((3, 4)))
    with pytest.raises(ValueError, match="T: expected a single pose"):
        plot.plot_frame(ax3d, np.tile(np.eye(4), (2, 1, 1)))
    with pytest.raises(ValueError, match="length: expected a finite number > 0"):
        plot.plot_frame(ax3d, np.eye(4), length=0)


def test_plot_point_in_3d_and_2d(ax3d, ax2d):
    line = plot.plot_point(ax3d, [1.0, 2.0, 3.0], label="p", color="purple")
    np.testing.assert_array_equal(line_points(line), [[1.0, 2.0, 3.0]])
    assert line.get_linestyle() == "None" and line.get_marker() == "o"
    assert ax3d.texts[0].get_text().strip() == "p"
    line = plot.plot_point(ax2d, [[0.0, 1.0], [2.0, 3.0]])
    np.testing.assert_array_equal(np.column_stack(line.get_data()), [[0.0, 1.0], [2.0, 3.0]])
    with pytest.raises(ValueError, match="p: expected shape"):
        plot.plot_point(ax3d, [1.0, 2.0])


def test_plot_vector_runs_from_origin_to_tip(ax3d, ax2d):
    arrow = plot.plot_vector(ax3d, [1.0, 0.0, 2.0], origin=[0.0, 1.0, 0.0], label="v")
    shaft = segments3d(arrow)[0]  # matplotlib stores it tip first
    np.testing.assert_allclose(shaft, [[1.0, 1.0, 2.0], [0.0, 1.0, 0.0]], atol=1e-15)
    np.testing.assert_allclose(ax3d.texts[0].get_position_3d(), [1.0, 1.0, 2.0])
    quiver = plot.plot_vector(ax2d, [2.0, -1.0], color="red")
    assert (quiver.U[0], quiver.V[0], *quiver.X, *quiver.Y) == (2.0, -1.0, 0.0, 0.0)
    assert quiver.scale == 1 and quiver.scale_units == "xy"


def test_plot_path_is_one_line_through_the_points(ax3d):
    points = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    line = plot.plot_path(ax3d, points, color="orange")
    np.testing.assert_array_equal(line_points(line), points)
    assert list(ax3d.lines) == [line]


def test_plot_trajectory_draws_path_and_one_collection_per_axis(ax3d):
    poses = helix_poses(101)
    before = poses.copy()
    path, triads = plot.plot_trajectory(ax3d, poses, every=10, triad_length=0.2, label="gt")
    np.testing.assert_array_equal(poses, before)
    assert list(ax3d.lines) == [path] and path.get_label() == "gt"
    np.testing.assert_array_equal(line_points(path), poses[:, :3, 3])
    assert list(ax3d.collections) == triads
    drawn = poses[::10]
    for k, triad in enumerate(triads):
        assert to_rgb(triad.get_colors()[0]) == RGB[k] and len(triad.get_colors()) == 1
        expected = np.stack([drawn[:, :3, 3], drawn[:, :3, 3] + 0.2 * drawn[:, :3, k]], axis=1)
        np.testing.assert_allclose(triad_segments(triad), expected, atol=1e-15)
    assert [len(triad_segments(triad)) for triad in triads] == [11, 11, 11]


def test_plot_trajectory_defaults_and_rt_input(ax3d):
    poses = helix_poses(1000)
    _, triads = plot.plot_trajectory(ax3d, (poses[:, :3, :3], poses[:, :3, 3]))
    assert [len(triad_segments(triad)) for triad in triads] == [50, 50, 50]
    extent = np.ptp(poses[:, :3, 3], axis=0).max()
    lengths = np.linalg.norm(np.diff(triad_segments(triads[0]), axis=1), axis=-1)
    np.testing.assert_allclose(lengths, 0.05 * extent)
    _, single = plot.plot_trajectory(ax3d, poses[:1])
    np.testing.assert_allclose(np.linalg.norm(np.diff(triad_segments(single[2]), axis=1)), 1.0)


def test_plot_trajectory_refuses_bad_input(ax3d):
    match = r"poses: expected shape \(N, 4, 4\) with N >= 1, got \(4, 4\)"
    with pytest.raises(ValueError, match=match):
        plot.plot_trajectory(ax3d, np.eye(4))
    with pytest.raises(ValueError, match="every: expected a finite number > 0"):
        plot.plot_trajectory(ax3d, helix_poses(5), every=0)


def test_plot_trajectory_of_10000_poses_draws_in_under_2_seconds():
    poses = helix_poses(10_000)
    start = time.perf_counter()
    ax = plot.new_3d_axes()
    _, triads = plot.plot_trajectory(ax, poses, every=1)
    plot.set_axes_equal(ax)
    ax.figure.canvas.draw()
    elapsed = time.perf_counter() - start
    plt.close(ax.figure)
    assert [len(triad_segments(triad)) for triad in triads] == [10_000] * 3
    assert elapsed < 2.0
    tips = np.concatenate([triad_segments(triad)[:, 1] for triad in triads])
    limits = np.array([ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d()])
    assert (limits[:, 0] <= tips.min(axis=0)).all() and (tips.max(axis=0) <= limits[:, 1]).all()


def test_plot_pose_2d_draws_heading_red_and_left_green(ax2d):
    x_axis, y_axis, dot = plot.plot_pose_2d(ax2d, 1.0, 2.0, np.pi / 6, label="robot", length=2)
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    np.testing.assert_allclose(np.column_stack(x_axis.get_data()), [[1, 2], [1 + 2 * c, 2 + 2 * s]])
    np.testing.assert_allclose(np.column_stack(y_axis.get_data()), [[1, 2], [1 - 2 * s, 2 + 2 * c]])
    assert [to_rgb(x_axis.get_color()), to_rgb(y_axis.get_color())] == RGB[:2]
    np.testing.assert_array_equal(np.column_stack(dot.get_data()), [[1.0, 2.0]])
    assert ax2d.texts[0].get_text().strip() == "robot"


def test_plot_unit_sphere_lies_on_the_sphere(ax3d):
    wire = plot.plot_unit_sphere(ax3d, n_lines=8)
    points = np.concatenate(list(wire._segments3d))
    np.testing.assert_allclose(np.linalg.norm(points, axis=-1), 1.0, atol=1e-15)
    assert len(wire._segments3d) == 2 * (8 + 1)


def ring_points(artists, name):
    return line_points(artists[name])


@pytest.mark.parametrize("angles", [(0.0, 0.0, 0.0), (0.6, -0.5, 2.4), (-2.0, np.pi / 2, 0.7)])
def test_plot_gimbal_rings_and_body_follow_z_y_x(ax3d, angles):
    artists = plot_gimbal(ax3d, *angles)
    frames = [
        Rotation.from_euler(seq, angles[: len(seq)]).as_matrix() for seq in ("Z", "ZY", "ZYX")
    ]
    # ring: (name, radius, rotation axis, frame, normal axis of the ring's plane)
    for name, radius, axis, frame, normal in [
        ("yaw", 1.0, 2, frames[0], 0),
        ("pitch", 0.82, 1, frames[1], 2),
        ("roll", 0.64, 0, frames[2], 1),
    ]:
        points = ring_points(artists, name)
        np.testing.assert_allclose(np.linalg.norm(points, axis=1), radius, atol=1e-15)
        np.testing.assert_allclose(points @ frame[:, normal], 0.0, atol=1e-15)
        assert to_rgb(artists[name].get_color()) == RGB[axis]
    for k, line in enumerate(artists["body"]):
        np.testing.assert_allclose(line_points(line)[1], 0.45 * frames[2][:, k], atol=1e-15)
        assert to_rgb(line.get_color()) == RGB[k]
    limits = np.array([ax3d.get_xlim3d(), ax3d.get_ylim3d(), ax3d.get_zlim3d()])
    np.testing.assert_allclose(limits, [[-1.1, 1.1]] * 3)


def test_plot_gimbal_at_lock_makes_yaw_and_pitch_rings_coplanar(ax3d):
    artists = plot_gimbal(ax3d, 0.4, np.pi / 2, -0.3)
    yaw_normal = Rotation.from_euler("Z", 0.4).as_matrix()[:, 0]
    np.testing.assert_allclose(ring_points(artists, "pitch") @ yaw_normal, 0.0, atol=1e-15)


def render(draw):
    """Draw into a fresh figure and return its PNG bytes."""
    fig = plt.figure(figsize=(6, 3), dpi=50)
    draw(plot.new_3d_axes(fig, 121), plot.new_2d_axes(fig, 122))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return buffer.getvalue()


def test_figures_are_deterministic():
    def draw(ax, ax2):
        plot.plot_unit_sphere(ax)
        plot_gimbal(ax, 0.3, 0.2, 0.1)
        plot.plot_trajectory(ax, helix_poses(50))
        plot.plot_pose_2d(ax2, 0.0, 0.0, 1.0, label="r")

    assert render(draw) == render(draw)


def z_turn(angles):
    """Rotations about z by ``angles`` (scipy, independent of slamcourse's conversions)."""
    return Rotation.from_rotvec(np.outer(angles, [0.0, 0.0, 1.0])).as_matrix()


def test_plot_orientation_paths_draws_tips_and_speeds():
    t = np.linspace(0.0, 1.0, 11)
    paths = {"even": z_turn(t), "uneven": z_turn(t**2)}
    fig, speeds = plot.plot_orientation_paths(
        paths, t, {"even": "tab:blue", "uneven": "red"}, title="T"
    )
    ax3d, ax2 = fig.axes
    tips = [line for line in ax3d.get_lines() if line.get_label() == "even"]
    assert np.allclose(line_points(tips[0]), paths["even"][:, :, 0])
    assert np.allclose(speeds["even"], np.degrees(0.1)) and np.allclose(
        speeds["uneven"], np.degrees(np.diff(t**2))
    )
    curves = {line.get_label(): line for line in ax2.get_lines()}
    assert np.allclose(curves["uneven"].get_ydata(), speeds["uneven"])
    assert ax2.get_xlabel() == "t" and "degrees" in ax2.get_ylabel()
    assert fig._suptitle.get_text() == "T"
    plt.close(fig)


def test_plot_signal_panels_lays_out_panels_and_styles():
    x = np.linspace(0.0, 1.0, 5)
    panels = [
        ("a", [(x, "up", "red")]),
        ("b", [(-x, "down", "blue", {"linestyle": "--"})]),
        ("c", [(x**2, "square", "green")]),
    ]
    fig, axes = plot.plot_signal_panels(x, panels, "x [m]", ["top", "bottom"], marks=(0.5,))
    assert axes.shape == (2, 2)
    assert [ax.get_title() for ax in axes.flat[:3]] == ["a", "b", "c"]
    down = [line for line in axes[0, 1].get_lines() if line.get_label() == "down"][0]
    assert down.get_linestyle() == "--" and np.allclose(down.get_ydata(), -x)
    assert 0.5 in [line.get_xdata()[0] for line in axes[1, 0].get_lines()]
    assert axes[1, 0].get_xlabel() == "x [m]" and axes[1, 0].get_ylabel() == "bottom"
    plt.close(fig)
    with pytest.raises(ValueError, match="one label per row"):
        plot.plot_signal_panels(x, panels, "x", ["only one"])
