"""Fixtures of the figure tests: fresh axes, closed after each test."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from slamcourse.viz import plot


@pytest.fixture
def ax3d():
    """3D axes of :func:`slamcourse.viz.plot.new_3d_axes`."""
    ax = plot.new_3d_axes()
    yield ax
    plt.close(ax.figure)


@pytest.fixture
def ax2d():
    """2D axes of :func:`slamcourse.viz.plot.new_2d_axes`."""
    ax = plot.new_2d_axes()
    yield ax
    plt.close(ax.figure)
