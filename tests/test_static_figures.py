"""Static pictures of the figures (crane.notebook.static): what a viewer without a kernel shows."""
import base64
import io

import numpy as np
from PIL import Image
import pytest

from crane.notebook import static

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def _picture(data):
    return Image.open(io.BytesIO(base64.b64decode(data["image/png"]))).convert("L")


def test_explorer_display_carries_its_figure_beside_the_widget():
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()
    data, metadata = explorer.widget._repr_mimebundle_()
    assert WIDGET_VIEW in data  # JupyterLab and Voila still show the live figure
    picture = _picture(data)
    fig = explorer.fig
    assert picture.size == (round(fig.get_figwidth() * static.STATIC_DPI), round(fig.get_figheight() * static.STATIC_DPI))
    assert metadata["image/png"]["width"] == round(fig.get_figwidth() * fig.dpi)  # its size on screen
    assert np.asarray(picture).std() > 6.0  # not blank
    # the picture is the figure as it is: another load gives another picture
    explorer.set(load=explorer.sliders["load"].max)
    again = _picture(explorer.widget._repr_mimebundle_()[0])
    assert np.abs(np.asarray(again, float) - np.asarray(picture, float)).mean() > 0.1


def test_every_figure_inside_is_found_in_order():
    import ipywidgets as W
    from matplotlib.figure import Figure

    from crane.notebook.figure_view import FigureView

    a, b = Figure(), Figure()
    box = static.FigureBox([W.HBox([W.Label("x"), FigureView(a)]), W.VBox([FigureView(b), FigureView(a)])])
    assert static.figures_in(box) == [a, b]
    assert static.figures_in(W.Label("no figure")) == []
    data, metadata = static.FigureBox([W.Label("no figure")])._repr_mimebundle_()
    assert "image/png" not in data and WIDGET_VIEW in data


def test_ipympl_canvas_gets_a_print_resolution_picture_from_the_extension():
    pytest.importorskip("ipympl")
    from IPython.core.formatters import DisplayFormatter
    from ipympl.backend_nbagg import Canvas
    from matplotlib.figure import Figure

    fig = Figure(figsize=(4, 3), dpi=100)
    fig.add_subplot().plot([0, 1], [1, 0])
    canvas = Canvas(fig)
    formatter = DisplayFormatter()

    class Shell:
        display_formatter = formatter

    before, _ = formatter.format(canvas)  # ipympl alone: a picture at screen resolution, if any
    assert "image/png" not in before or _picture(before).size[0] < 4 * static.STATIC_DPI
    static.load_ipython_extension(Shell())
    data, metadata = formatter.format(canvas)
    assert WIDGET_VIEW in data
    assert _picture(data).size == (4 * static.STATIC_DPI, 3 * static.STATIC_DPI)
    assert metadata["image/png"]["width"] == 400


def test_static_dpi_from_the_environment(monkeypatch):
    monkeypatch.setenv("CRANE_STATIC_DPI", "300")
    assert static.static_dpi() == 300
    for bad in ("", "many", "5", "5000", "nan"):
        monkeypatch.setenv("CRANE_STATIC_DPI", bad)
        assert static.static_dpi() == static.STATIC_DPI
