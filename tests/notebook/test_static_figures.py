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


@pytest.fixture
def static_on(monkeypatch):
    """Static pictures on, as in a kernel of the book build; off again afterwards."""
    monkeypatch.delenv("CRANE_STATIC_FIGURES", raising=False)
    static.enable()
    yield
    static.disable()


@pytest.fixture
def static_off(monkeypatch):
    """A live kernel's state (JupyterLab, Voila): no extension, no environment variable."""
    monkeypatch.delenv("CRANE_STATIC_FIGURES", raising=False)
    static.disable()


def test_explorer_display_carries_its_figure_beside_the_widget(static_on):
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


def test_live_display_renders_no_picture(static_off, monkeypatch):
    """JupyterLab and Voila pay nothing for the pictures: no render, the VBox's own bundle."""
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()

    def render(*args, **kwargs):
        raise AssertionError("a live display rendered a static picture")

    monkeypatch.setattr(static, "figure_png", render)
    bundle = explorer.widget._repr_mimebundle_()
    data = bundle[0] if isinstance(bundle, tuple) else bundle  # (data, metadata) or data alone
    assert WIDGET_VIEW in data and "image/png" not in data
    assert not static.enabled()
    for value, on in (("1", True), ("yes", True), ("0", False), ("", False), (" ", False)):
        monkeypatch.setenv("CRANE_STATIC_FIGURES", value)
        assert static.enabled() is on, value


def test_every_explorer_is_a_figure_box():
    """Every explorer displays a FigureBox (its figure inside it), also those that rebuild their box."""
    from crane.notebook.beam import BeamExplorer
    from crane.notebook.your_crane import CraneExplorer

    for explorer in (BeamExplorer(), CraneExplorer()):
        assert isinstance(explorer.widget, static.FigureBox), type(explorer).__name__
        assert static.figures_in(explorer.widget) == [explorer.fig], type(explorer).__name__


def test_every_figure_inside_is_found_in_order(static_on):
    import ipywidgets as W
    from matplotlib.figure import Figure

    from crane.notebook.figure_view import FigureView

    a, b = Figure(), Figure()
    box = static.FigureBox([W.HBox([W.Label("x"), FigureView(a)]), W.VBox([FigureView(b), FigureView(a)])])
    assert static.figures_in(box) == [a, b]
    assert static.figures_in(W.Label("no figure")) == []
    data, metadata = static.FigureBox([W.Label("no figure")])._repr_mimebundle_()
    assert "image/png" not in data and WIDGET_VIEW in data


def test_ipympl_canvas_gets_a_print_resolution_picture_from_the_extension(static_off):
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
    assert static.enabled()  # the extension turns the explorers' pictures on too
    data, metadata = formatter.format(canvas)
    assert WIDGET_VIEW in data
    assert _picture(data).size == (4 * static.STATIC_DPI, 3 * static.STATIC_DPI)
    assert metadata["image/png"]["width"] == 400
    static.disable()


def test_static_dpi_from_the_environment(monkeypatch):
    monkeypatch.setenv("CRANE_STATIC_DPI", "300")
    assert static.static_dpi() == 300
    for bad in ("", "many", "5", "5000", "nan"):
        monkeypatch.setenv("CRANE_STATIC_DPI", bad)
        assert static.static_dpi() == static.STATIC_DPI
