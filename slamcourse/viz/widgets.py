"""What the interactive views of the course share: sliders, a live readout and a redrawn figure.

A view (the gimbal of notebook 04, the pose viewer of notebook 06) is a :class:`SliderView`:
a column of ``ipywidgets.FloatSlider`` with an ``ipywidgets.HTML`` readout under them and an
``ipywidgets.Output`` holding one PNG beside them. On every slider change the view's
:meth:`SliderView.render` returns the new readout and figure. The figure is drawn with
:func:`figure_png` on a pyplot-free matplotlib ``Figure`` (Agg canvas), so it works whatever the
backend and leaves no open figure behind, in JupyterLab and in tests alike.

Where no widget can be drawn (GitHub, nbviewer, ``slamcourse site``, and JupyterLab before the
notebook is run, as long as it is not trusted) a view must still show something: every view is a
:class:`StaticView`, whose output carries, beside the widget, a static form of its state when it
was displayed (a PNG of the figure for a :class:`SliderView`). A renderer with a live kernel
shows the widget; one without shows the picture.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Callable
from dataclasses import dataclass

#: Width of the sliders and of the readout under them (CSS).
CONTROLS_WIDTH = "340px"
#: Width and height of the figure beside them (CSS): the PNG of :func:`figure_png`, 4.8 in at
#: 80 dpi, is 384 px square.
FIGURE_WIDTH = "400px"


def fixed(x: float, decimals: int = 4) -> str:
    """``x`` with ``decimals`` decimals for a readout; ``-0.0000`` (a tiny negative number, or
    -0) is shown as ``0.0000``."""
    return f"{round(float(x), decimals) + 0.0:.{decimals}f}"


def figure_png(draw: Callable, title: str | None = None,
               labels: tuple[str, str, str] = ("x", "y", "z"), size: float = 4.8,
               dpi: int = 80) -> bytes:
    """PNG bytes of a square figure with one labelled 3D axes on which ``draw(ax)`` drew."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from .plot import new_3d_axes

    fig = Figure(figsize=(size, size), dpi=dpi)
    FigureCanvasAgg(fig)
    draw(new_3d_axes(fig, title=title, labels=labels))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    return buffer.getvalue()


@dataclass(frozen=True)
class Slider:
    """One slider of a view: its limits, step, unit (shown in the description) and format."""

    low: float
    high: float
    step: float
    unit: str
    readout_format: str = ".1f"


class StaticView:
    """An interactive view that is displayed with a static form of its state beside it.

    Subclasses set ``layout`` (the widget to display) and implement :meth:`static_bundle`.
    """

    layout = None

    def static_bundle(self) -> dict[str, str]:
        """The static form of the current state: MIME type -> data, as in a notebook output."""
        raise NotImplementedError

    def _repr_mimebundle_(self, **kwargs) -> dict:
        """One output: the widget view (and its ``text/plain``) plus :meth:`static_bundle`."""
        return {**self.layout._repr_mimebundle_(**kwargs), **self.static_bundle()}


class SliderView(StaticView):
    """Sliders, a live readout and a figure; subclasses say what to show in :meth:`render`.

    Attributes
    ----------
    sliders : dict of str -> ipywidgets.FloatSlider
        By name, in the order of ``spec``; descriptions ``"name (unit)"``.
    readout : ipywidgets.HTML
        The readout of the current values.
    figure : ipywidgets.Output
        Holds one PNG, replaced on every change.
    png : bytes
        That PNG.
    layout : ipywidgets.HBox
        Sliders and readout on the left, the figure on the right. Display the view itself (it
        shows this layout, with the PNG as its static form).
    """

    def __init__(self, spec: dict[str, Slider], start: dict[str, float]):
        import ipywidgets as widgets

        self.sliders = {
            name: widgets.FloatSlider(
                value=start[name], min=s.low, max=s.high, step=s.step,
                description=f"{name} ({s.unit})", continuous_update=False,
                readout_format=s.readout_format, style={"description_width": "80px"},
                layout=widgets.Layout(width=CONTROLS_WIDTH),
            )
            for name, s in spec.items()
        }
        # the figure keeps its size (flex none) and the readout wraps within the sliders' width,
        # so a long line (the gimbal-lock warning) never squeezes the figure
        self.readout = widgets.HTML(layout=widgets.Layout(width=CONTROLS_WIDTH))
        self.figure = widgets.Output(layout=widgets.Layout(
            width=FIGURE_WIDTH, min_width=FIGURE_WIDTH, height=FIGURE_WIDTH, flex="none"))
        self.layout = widgets.HBox([
            widgets.VBox([*self.sliders.values(), self.readout],
                         layout=widgets.Layout(width=CONTROLS_WIDTH, flex="none")),
            self.figure,
        ])
        for slider in self.sliders.values():
            slider.observe(self.update, names="value")
        self.update()

    def values(self) -> dict[str, float]:
        """The slider values by name, in the sliders' units."""
        return {name: slider.value for name, slider in self.sliders.items()}

    def render(self) -> tuple[str, bytes]:
        """The readout HTML and the figure PNG for the current slider values."""
        raise NotImplementedError

    def update(self, change=None) -> None:
        """Recompute the readout and redraw the figure from the sliders (the observer)."""
        html, self.png = self.render()
        self.readout.value = html
        self.figure.outputs = ({
            "output_type": "display_data",
            "data": {**self.static_bundle(), "text/plain": f"<{type(self).__name__} figure>"},
            "metadata": {},
        },)

    def static_bundle(self) -> dict[str, str]:
        """The figure of the current values as a base64 PNG."""
        return {"image/png": base64.b64encode(self.png).decode("ascii")}
