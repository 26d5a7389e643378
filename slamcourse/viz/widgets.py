"""What the interactive views of the course share: sliders, a live readout and a redrawn figure.

A view (the gimbal of notebook 04, the pose viewer of notebook 06) is a :class:`SliderView`:
a column of ``ipywidgets.FloatSlider`` with an ``ipywidgets.HTML`` readout under them and an
``ipywidgets.Output`` holding one PNG beside them. On every slider change the view's
:meth:`SliderView.render` returns the new readout and figure. The figure is drawn with
:func:`figure_png` on a pyplot-free matplotlib ``Figure`` (Agg canvas), so it works whatever the
backend and leaves no open figure behind, in JupyterLab and in tests alike.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Callable
from dataclasses import dataclass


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


class SliderView:
    """Sliders, a live readout and a figure; subclasses say what to show in :meth:`render`.

    Attributes
    ----------
    sliders : dict of str -> ipywidgets.FloatSlider
        By name, in the order of ``spec``; descriptions ``"name (unit)"``.
    readout : ipywidgets.HTML
        The readout of the current values.
    figure : ipywidgets.Output
        Holds one PNG, replaced on every change.
    layout : ipywidgets.HBox
        Sliders and readout on the left, the figure on the right: display this.
    """

    def __init__(self, spec: dict[str, Slider], start: dict[str, float]):
        import ipywidgets as widgets

        self.sliders = {
            name: widgets.FloatSlider(
                value=start[name], min=s.low, max=s.high, step=s.step,
                description=f"{name} ({s.unit})", continuous_update=False,
                readout_format=s.readout_format, style={"description_width": "80px"},
                layout=widgets.Layout(width="340px"),
            )
            for name, s in spec.items()
        }
        self.readout = widgets.HTML()
        self.figure = widgets.Output(layout=widgets.Layout(width="400px", height="400px"))
        self.layout = widgets.HBox(
            [widgets.VBox([*self.sliders.values(), self.readout]), self.figure]
        )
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
        html, png = self.render()
        self.readout.value = html
        self.figure.outputs = ({
            "output_type": "display_data",
            "data": {"image/png": base64.b64encode(png).decode("ascii"),
                     "text/plain": f"<{type(self).__name__} figure>"},
            "metadata": {},
        },)
