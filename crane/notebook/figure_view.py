"""A live figure on screen: the browser draws the matplotlib figure's scene.

:class:`FigureView` is an anywidget whose view (``figure_view.js``) paints
the scene of :func:`crane.figures.scene.figure_scene` on a canvas. A change
sends the new scene (a few kB: the lines simplified to what the pixels show)
and the browser repaints in a few milliseconds; matplotlib neither lays out
text nor rasterises on a change. The figure object stays the one the
explorer builds, updates and exports, so the export shows what is on screen.
It works wherever ipywidgets do (JupyterLab, Notebook 7, Voila), offline:
the script travels with the widget, nothing is fetched.
"""
from pathlib import Path

import anywidget
import traitlets

from crane.figures.scene import figure_scene


class FigureView(anywidget.AnyWidget):
    """The view of one matplotlib figure; :meth:`show` sends its current state.

    Attributes
    ----------
    fig : matplotlib Figure
    scene : dict
        The last scene sent (synced to the browser).
    frame : int
        How many scenes were sent (the browser writes it into ``data-frame``).
    """

    _esm = Path(__file__).with_name("figure_view.js")
    _css = ".crane-figure { line-height: 0; margin: 2px 0; } .crane-figure canvas { display: block; }"
    scene = traitlets.Dict().tag(sync=True)
    frame = traitlets.Int(0).tag(sync=True)

    def __init__(self, fig, **kwargs):
        super().__init__(**kwargs)
        self.fig = fig
        self._cache = {}  # the axes' parts of the last scene (crane.figures.scene.figure_scene)
        self.show()

    def show(self):
        """Send the figure as it is now; returns the scene."""
        scene = figure_scene(self.fig, self._cache)
        with self.hold_sync():
            self.frame += 1
            self.scene = scene
        return scene
