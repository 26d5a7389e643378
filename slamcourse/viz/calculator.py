"""The conversion calculator of notebook 07 as a widget: a form, its numbers, every other form.

The widget is a thin layer over :func:`slamcourse.convert.convert` and
:func:`slamcourse.convert.format_text`, which print the same on the command line
(``python -m slamcourse convert``).
"""

from __future__ import annotations

from ..convert import FORMS, ConversionError, convert, format_text


def calculator_widget(form: str = "euler-zyx", numbers: str = "-30 20 10", degrees: bool = True):
    """The calculator as an ipywidgets widget: pick a form, type the numbers, read the rest.

    Every change of the form, the numbers or the angle unit reruns :func:`convert` and shows
    :func:`format_text`, or the reason the input was refused.

    Returns
    -------
    ipywidgets.VBox
        Children: a row with the form (Dropdown), the unit (Checkbox) and the numbers the form
        takes (HTML); the numbers (Text); the result (HTML).
    """
    import html

    import ipywidgets as widgets

    form_box = widgets.Dropdown(options=list(FORMS), value=form, description="form")
    degrees_box = widgets.Checkbox(value=degrees, description="angles in degrees")
    expects = widgets.HTML()
    numbers_box = widgets.Text(value=numbers, description="numbers",
                               layout=widgets.Layout(width="60%"))
    result = widgets.HTML()

    def refresh(_change=None):
        expects.value = f"<code>{form_box.value} {FORMS[form_box.value][0]}</code>"
        try:
            result_dict = convert(form_box.value, numbers_box.value, degrees=degrees_box.value)
            text = format_text(result_dict)
        except ConversionError as exc:
            text = f"refused: {exc}"
        result.value = f"<pre>{html.escape(text)}</pre>"

    for box in (form_box, numbers_box, degrees_box):
        box.observe(refresh, names="value")
    refresh()
    return widgets.VBox([widgets.HBox([form_box, degrees_box, expects]), numbers_box, result])
