"""Sliders with units, readouts, an export bar and a base for live figures.

Reused by every notebook. A live figure is built once; a slider change
re-solves and updates the artists in place (``line.set_data`` then
``fig.canvas.draw_idle()``). Slider ranges keep every value valid. The
physics never imports this module.
"""
import contextlib
from dataclasses import dataclass
import os
from pathlib import Path
import time

import ipywidgets as W
import numpy as np

from crane.analysis.motion import GROUND_SLIDERS
from crane.figures.exports import export_figure, parameter_stem
from crane.figures.plotting import canvas_shown, lecture_text, screen_figure


@dataclass(frozen=True)
class SliderSpec:
    """A slider on screen: label, screen unit, range, step and factor to SI."""

    label: str
    unit: str
    min: float
    max: float
    step: float
    to_si: float = 1.0
    fmt: str = ".2f"


#: The workbook's sliders: the five of the slider rules (:data:`crane.params.parameters.SLIDERS`,
#: ranges valid for every combination), the braking explorer's floor H
#: (:data:`crane.analysis.motion.GROUND_SLIDERS`) and the RK4 step.
SLIDERS = {
    **{name: SliderSpec(s.label, s.unit, s.min, s.max, s.step, fmt=s.fmt) for name, s in GROUND_SLIDERS.items()},
    "dt": SliderSpec("RK4 step h", "ms", 0.1, 20.0, 0.1, to_si=1e-3, fmt=".1f"),
}


def make_slider(name, value, spec=None, **overrides):
    """A FloatSlider for ``name`` showing its unit; ``value`` in screen units.

    Fires on release (``continuous_update=False``) so that one drag gives one
    re-solve.
    """
    spec = spec or SLIDERS[name]
    options = dict(min=spec.min, max=spec.max, step=spec.step, value=float(np.clip(value, spec.min, spec.max)),
                   description=f"{spec.label} [{spec.unit}]", readout_format=spec.fmt,
                   continuous_update=False, style={"description_width": "14em"},
                   layout=W.Layout(width="32em"))
    options.update(overrides)
    slider = W.FloatSlider(**options)
    slider.unit = spec.unit  # for export file names; not a trait, never synced
    return slider


def under_test():
    """True when the notebooks run under the test suite (``CRANE_TESTING=1``)."""
    return os.environ.get("CRANE_TESTING", "") not in ("", "0")


class ExportBar:
    """An export button: PNG (300 dpi), PDF, SVG and the time series as CSV.

    Files go to ``folder`` (default: ``$CRANE_EXPORT_DIR``, else ``exports/``
    relative to the working directory, i.e. ``notebooks/exports/`` for a
    notebook run from ``notebooks/``; ignored by git); names carry the case
    and the parameter values; an existing file is never overwritten (a ``-2``
    suffix is added). After an export the status line names the absolute
    folder really written to and the files; the button keeps its label and
    icon. An error of a click (a folder that cannot be made, say) is shown in
    the status line instead of being lost in the kernel's log.

    Parameters
    ----------
    fig : Figure
    describe : callable
        Returns ``(case, slider_values, parameters_dict, frame_or_None)``;
        slider_values maps a name to ``(value, unit)``.
    folder : str or Path, optional
        Where the files go (see above).
    prepare : callable, optional
        A context manager that readies the figure for saving.
    """

    def __init__(self, fig, describe, folder=None, prepare=None):
        self.fig, self.describe = fig, describe
        self.prepare = prepare  # a context manager that readies the figure for saving
        self.folder = folder or os.environ.get("CRANE_EXPORT_DIR", "exports")
        self.button = W.Button(description="Export PNG, PDF, SVG, CSV", icon="download",
                               layout=W.Layout(width="18em"))
        self.status = W.HTML()
        self.button.on_click(self._on_click)
        self.widget = W.HBox([self.button, self.status])
        self.last_written = []

    def export(self):
        """Write the files; returns their paths (list of Path) and names them in the status line."""
        case, values, parameters, frame = self.describe()
        stem = parameter_stem(case, **values)
        with (self.prepare() if self.prepare else contextlib.nullcontext()):
            self.last_written = export_figure(self.fig, self.folder, stem, parameters, frame=frame)
        self.status.value = self.status_text(self.last_written)
        return self.last_written

    @staticmethod
    def status_text(written):
        """Status line (HTML) naming the absolute folder of ``written`` and the file names."""
        import html

        if not written:
            return "nothing written"
        folder = Path(written[0]).resolve().parent
        names = ", ".join(html.escape(Path(p).name) for p in written)
        return f"written to <code>{html.escape(str(folder) + os.sep)}</code>: {names}"

    def _on_click(self, _button):
        try:
            self.export()
        except (OSError, ValueError) as error:  # CraneInputError is a ValueError
            import html

            self.status.value = f"<span style='color:#c00'>export failed: {html.escape(str(error))}</span>"


class LiveFigure:
    """Base of an interactive figure: sliders, a readout, a figure, an export bar.

    Subclasses build the figure once in ``build()`` and implement
    ``update()``, which re-solves and updates the artists. Each update's
    duration [ms] (value change to redrawn canvas) is kept in
    ``update_times_ms``.

    Attributes
    ----------
    sliders : dict of FloatSlider
    readout : ipywidgets.HTML
    fig : matplotlib Figure
    widget : ipywidgets.VBox
        What the notebook displays.
    """

    case = "lifting"

    def __init__(self, sliders, fig, controls=()):
        self.sliders = sliders
        self.fig = lecture_text(screen_figure(fig))
        self.readout = W.HTML(layout=W.Layout(min_height="3em"))
        self.export_bar = ExportBar(fig, self.describe, prepare=self.all_artists_drawn)
        self._moving, self._background, self._static = (), None, None
        self.update_times_ms = []
        for slider in sliders.values():
            slider.observe(self._on_change, names="value")
        if isinstance(fig.canvas, W.DOMWidget):  # ipympl: the canvas is a widget
            canvas = fig.canvas
        else:  # inline backend: show the figure in an Output and re-show it
            canvas = W.Output()
            if _in_ipython():
                with canvas:
                    from IPython.display import display

                    display(fig)
        self._display_canvas = canvas
        for control in controls:  # toggles, dropdowns: re-solve on change too
            control.observe(self._on_change, names="value")
        # the sliders right above the figure they drive; the readout below it
        self.widget = W.VBox([W.VBox([*sliders.values(), *controls]), canvas, self.readout,
                              self.export_bar.widget])

    # -- for subclasses -------------------------------------------------------
    def update(self):  # pragma: no cover - abstract
        raise NotImplementedError

    def slider_values(self):
        """Slider name -> (value, unit) on screen, for file names."""
        def unit(name, slider):
            return getattr(slider, "unit", SLIDERS[name].unit if name in SLIDERS else "")

        return {name: (s.value, unit(name, s)) for name, s in self.sliders.items()}

    def describe(self):
        """(case, slider values, SI parameters, time series) for the export bar."""
        result = getattr(self, "result", None)
        params = result.params.as_dict() if result is not None else {}
        frame = result.frame if result is not None else None
        return self.case, self.slider_values(), params, frame

    # -- machinery ------------------------------------------------------------
    def _on_change(self, change=None):
        start = time.perf_counter()
        self.update()
        self.redraw()
        self.update_times_ms.append(1e3 * (time.perf_counter() - start))

    # -- blitting: redraw only what moves while the frame stays ---------------
    def use_blit(self, artists):
        """Redraw only ``artists`` on a slider change while the rest stays.

        The rest of the figure (axes, ticks, labels, legends) is drawn once
        into a background image; a change that keeps every axis limit and the
        title restores that image and draws the moving artists on it, which
        is several times faster than a full redraw (text is most of a draw).
        A full draw (limits changed, window resized) captures a new background
        (matplotlib's blitting pattern, the ``draw_event`` hook).
        """
        self._moving = tuple(artists)
        for artist in self._moving:
            artist.set_animated(True)
        self._screen_canvas = self.fig.canvas  # savefig swaps in a canvas of its own
        self.fig.canvas.mpl_connect("draw_event", self._capture_background)

    def static_state(self):
        """What, if changed, needs a full redraw: axis limits and the title."""
        limits = tuple((ax.get_xlim(), ax.get_ylim()) for ax in self.fig.axes)
        title = self.fig.get_suptitle() if hasattr(self.fig, "get_suptitle") else ""
        return limits, title

    def _capture_background(self, event):
        canvas = self._screen_canvas
        if event is not None and event.canvas is not canvas or self.fig.canvas is not canvas:
            return  # a draw by savefig, into another canvas
        self._background = canvas.copy_from_bbox(self.fig.bbox)
        self._static = self.static_state()
        for artist in self._moving:
            self.fig.draw_artist(artist)

    @contextlib.contextmanager
    def all_artists_drawn(self):
        """Within: the moving artists are ordinary artists again (for savefig)."""
        for artist in self._moving:
            artist.set_animated(False)
        try:
            yield
        finally:
            for artist in self._moving:
                artist.set_animated(True)

    def _blit(self):
        canvas = self.fig.canvas
        canvas.restore_region(self._background)
        for artist in self._moving:
            self.fig.draw_artist(artist)
        canvas.blit(self.fig.bbox)

    def redraw(self):
        """Redraw in place: blit the moving artists, or draw the whole figure.

        ipympl's canvas is a widget that shows each draw; under the inline
        backend the figure is shown again in an Output widget.
        """
        if not canvas_shown(self.fig.canvas):
            return  # ipympl, no browser view yet: it draws the current state when it starts
        if isinstance(self._display_canvas, W.Output) and _in_ipython():  # inline backend
            from IPython.display import display

            with self.all_artists_drawn():
                self.fig.canvas.draw()
                with self._display_canvas:
                    self._display_canvas.clear_output(wait=True)
                    display(self.fig)
        elif self._moving and self._background is not None and self.static_state() == self._static:
            self._blit()
        elif self._moving or isinstance(self._display_canvas, W.Output):
            self.fig.canvas.draw()  # captures a new background for the next change
        else:
            self.fig.canvas.draw_idle()

    def set(self, **values):
        """Set slider values (screen units) as a student would; returns self."""
        for name, value in values.items():
            self.sliders[name].value = value
        return self


def _in_ipython():
    """True inside an IPython kernel or shell (where ``display`` shows a figure)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipywidgets
        return False
    return get_ipython() is not None


def readout_table(rows):
    """HTML of a small readout: rows of (quantity, value text)."""
    cells = "".join(f"<tr><td style='padding-right:1.5em'>{q}</td><td><b>{v}</b></td></tr>" for q, v in rows)
    return f"<table style='font-size:115%'>{cells}</table>"
