"""Sliders with units, readouts, an export bar and a base for live figures.

Reused by every notebook. A live figure is built once; a slider change
re-solves and updates the artists in place (``line.set_data``); the browser
draws the figure (:mod:`crane.notebook.figure_view`). Slider ranges keep every value valid. The
physics never imports this module.
"""
import contextlib
import math
import os
import re
from pathlib import Path
import time

import ipywidgets as W
import numpy as np

from crane.analysis.motion import GROUND_SLIDERS, ground_sliders
from crane.figures.exports import export_figure, parameter_stem
from crane.figures.plotting import lecture_mode, lecture_text
from crane.notebook.figure_view import FigureView
from crane.notebook.static import FigureBox
from crane.params.sliders import SLIDER_REGISTRY


#: The workbook's sliders: the five of the slider rules (:data:`crane.params.parameters.SLIDERS`,
#: ranges valid for every combination), the braking explorer's floor H
#: (:data:`crane.analysis.motion.GROUND_SLIDERS`) and the RK4 step, all entries of
#: :data:`crane.params.sliders.SLIDER_REGISTRY`.
SLIDERS = {**GROUND_SLIDERS, "dt": SLIDER_REGISTRY["dt"]}


def slider_specs(params=None):
    """:data:`SLIDERS` for a crane: the ranges follow its values (:func:`crane.analysis.motion.ground_sliders`,
    the one rule :meth:`crane.params.sliders.Slider.around`), so that an explorer given a preset
    or a crane file starts at its values, with room on both sides. Table 1 (or None): :data:`SLIDERS`.
    """
    if params is None:
        return SLIDERS
    return {**SLIDERS, **ground_sliders(params)}


def make_slider(name, value, spec=None, **overrides):
    """A FloatSlider for ``name`` showing its unit; ``value`` in screen units.

    Fires while it is dragged (``continuous_update=True``): the live figures
    follow the hand (:class:`LiveFigure`).
    """
    spec = spec or SLIDERS[name]
    options = dict(min=spec.min, max=spec.max, step=spec.step, value=float(np.clip(value, spec.min, spec.max)),
                   description=f"{spec.label} [{spec.unit}]", readout_format=spec.fmt,
                   continuous_update=True, style={"description_width": "14em"},
                   layout=W.Layout(width="32em"))
    options.update(overrides)
    slider = W.FloatSlider(**options)
    slider.unit = spec.unit  # for export file names; not a trait, never synced
    return slider


def under_test():
    """True when the notebooks run under the test suite (``CRANE_TESTING=1``)."""
    return os.environ.get("CRANE_TESTING", "") not in ("", "0")


#: CSS class of every export bar: the lecture page's template hides the elements that carry it
#: (``share/jupyter/voila/templates/lecture``); an audience does not export.
EXPORT_CLASS = "crane-export"


class ExportBar:
    """An export button: PNG (300 dpi), PDF, SVG and the time series as CSV.

    Files go to ``folder`` (default: ``$CRANE_EXPORT_DIR``, else ``exports/``
    relative to the working directory, i.e. ``notebooks/exports/`` for a
    notebook run from ``notebooks/``; ignored by git); names carry the case
    and the parameter values; an existing file is never overwritten (a ``-2``
    suffix is added). After an export the status line names the absolute
    folder really written to and the files, until the figure changes (a slider,
    a control, another map: :meth:`forget`); the button keeps its label and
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
        self.widget.add_class(EXPORT_CLASS)  # the lecture page hides it (its template's rule)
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

    def forget(self):
        """The figure changed: the status line no longer names files of another picture."""
        if self.status.value:
            self.status.value = ""

    def _on_click(self, _button):
        try:
            self.export()
        except (OSError, ValueError) as error:  # CraneInputError is a ValueError
            import html

            self.status.value = f"<span style='color:#c00'>export failed: {html.escape(str(error))}</span>"


#: How long a live figure waits, after a value from the browser, before it updates [s] (see
#: :meth:`LiveFigure._refresh_soon`).
ANSWER_FIRST_S = 0.003


class LiveFigure:
    """Base of an interactive figure: sliders, a figure, a readout, an export bar.

    Subclasses build the figure once and implement ``update()``, which
    re-solves and updates the artists (``set_data``, limits, text). The figure
    is a plain matplotlib figure; on screen it is a :class:`FigureView`, which
    the browser draws from the figure's scene, so a change costs the solve and
    a few milliseconds, and the sliders update the figure while they are
    dragged. ipywidgets sends one slider value at a time and merges the values
    that arrive meanwhile, so the figure skips what it could not keep up with
    and never lags behind the hand. Each update's duration [ms] (value change
    to the scene sent) is kept in ``update_times_ms``.

    Attributes
    ----------
    sliders : dict of FloatSlider
    readout : ipywidgets.HTML
    reset_button : ipywidgets.Button
        Back to the start values (:meth:`reset`); there when the explorer has sliders or controls.
    notice : ipywidgets.HTML
        Below the sliders: the answer to a value typed outside a slider's range.
    key : ipywidgets.HTML
        Beside the sliders: the readout's key numbers (:attr:`KEY_ROWS`, :meth:`show_readout`),
        in sight while the hand is on a slider.
    fig : matplotlib Figure
        What the export bar saves.
    view : FigureView
        The figure on screen.
    widget : crane.notebook.static.FigureBox
        What the notebook displays (a VBox whose display also carries a picture of the figure).
    """

    case = "lifting"
    #: The readout rows also shown beside the sliders: {row index: short name}.
    KEY_ROWS = {}

    def __init__(self, sliders, fig, controls=()):
        self.sliders = sliders
        self.fig = lecture_text(fig)
        self.readout = W.HTML(layout=W.Layout(min_height="3em"))
        self.key = W.HTML(layout=W.Layout(margin="0 0 0 2em", min_width="10em", flex="1 1 auto"))
        self.key.add_class("crane-key")
        self.export_bar = ExportBar(fig, self.describe)
        self.update_times_ms = []
        self._pending = False
        self.view = FigureView(fig, send=False, fit=lecture_mode())
        # the sliders' values come straight from the view as they move (see _on_input)
        self._inputs = [s for s in sliders.values() if isinstance(s, (W.FloatSlider, W.IntSlider, W.FloatLogSlider))]
        self.view.inputs = [s.model_id for s in self._inputs]
        self.view.on_input = self._on_input
        for slider in sliders.values():
            slider.observe(self._on_change, names="value")
        for control in controls:  # toggles, dropdowns: re-solve on change too
            control.observe(self._on_change, names="value")
        # the values it starts with (exact, also where a start is not on its slider's step grid):
        # the reset button and :meth:`_start_value` go back to them
        self._controls = list(controls)
        self._start = {id(w): w.value for w in (*sliders.values(), *controls)}
        self._resetting = False
        # the value the page shows for a slider whose exact start the kernel kept (its grid point)
        self._on_page = {}
        self.notice = W.HTML(layout=W.Layout(min_height="0"))  # a typed value outside a range, answered
        self.view.on_typed = self._on_typed
        rows = [*sliders.values(), *controls]
        if rows:
            self.reset_button = W.Button(description="Reset", icon="undo", tooltip="back to the values "
                                         "this explorer started with", layout=W.Layout(width="7em"))
            self.reset_button.on_click(lambda _button: self.reset())
            rows[0] = W.HBox([rows[0], self.reset_button])
        # the sliders right above the figure they drive; the readout below it; displayed with a
        # static picture of the figure for a viewer without a kernel (crane.notebook.static)
        # one row: the key numbers take the room right of the sliders and wrap inside it, never
        # below them (the sliders and the figure they drive fit one screen)
        controls_box = W.HBox([W.VBox([*rows, self.notice]), self.key], layout=W.Layout(align_items="flex-start"))
        self._widget = FigureBox([controls_box, self.view, self.readout, self.export_bar.widget])

    @property
    def widget(self):
        """What the notebook displays; the figure on it as it is now (subclasses update it after
        ``__init__`` has built the view)."""
        self.redraw()
        return self._widget

    # -- for subclasses -------------------------------------------------------
    def show_readout(self, rows):
        """Show ``rows`` of (quantity, value HTML) as the readout below the figure, and those of
        :attr:`KEY_ROWS` beside the sliders."""
        rows = list(rows)
        self.readout.value = readout_table(rows)
        self.key.value = key_numbers(rows, self.KEY_ROWS)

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
        """A slider or control changed: update now, or, for a value from the browser, right after
        this message (see :meth:`_refresh_soon`)."""
        if self._resetting:
            return  # reset(): one update after all values are back
        self.export_bar.forget()  # the files it names show the picture before this change
        if change is not None and self.notice.value and (change["owner"], change["new"]) != self._noticed:
            self.notice.value = ""  # answered a typed value; this change is another one
        if change is not None and _from_browser(change):
            owner = change["owner"]
            start = self._start_value(owner, change["new"])
            if start != change["new"]:
                self._on_page[id(owner)] = change["new"]
                with owner._lock_property(value=start):
                    owner.value = start  # observed again, with the exact start value
                return
            if change["new"] != self._start.get(id(owner)):
                self._on_page.pop(id(owner), None)
        elif change is not None:
            self._on_page.pop(id(change["owner"]), None)  # set in the kernel: the page gets this value
        loop = _running_loop()
        if loop is not None and change is not None and _from_browser(change):
            self._refresh_soon(loop)
        else:
            self._refresh()

    def _on_input(self, index, value):
        """A slider value the figure's view sent as the hand moved it.

        ipywidgets sends a dragged slider's value only when the kernel has
        answered the last one, so the last value of a drag waits for the one in
        flight; the view sends every value at once. It is applied as ipywidgets
        applies a value from the browser (nothing is sent back), and the
        slider's own message that follows carries the same value or a newer one
        (one connection keeps the order), so the figure never steps back.

        ``index`` and ``value`` come checked by the view (:meth:`FigureView._handle`: a slider's
        index, a finite number); the value is clipped to the slider's range (and rounded for an
        IntSlider) as ipywidgets would, so no value from the browser leaves the slider's range.
        """
        slider = self._inputs[index]
        low, high = slider_range(slider)
        value = min(max(value, low), high)
        if isinstance(slider, W.IntSlider):
            value = int(round(value))
        start = self._start_value(slider, value)
        if start != value:
            self._on_page[id(slider)] = value
        elif value != self._start.get(id(slider)):
            self._on_page.pop(id(slider), None)
        value = start
        with slider._lock_property(value=value):
            slider.value = value

    def _refresh_soon(self, loop):
        """Update once the kernel has answered this message, with the newest values then.

        ipywidgets sends a dragged slider's next value only when the kernel is
        done with the last one. Answering at once and updating right after
        lets the next value come while the figure is computed; values that
        arrive meanwhile are merged into one update (the newest values), so the
        figure skips what it could not keep up with and never lags behind the
        hand.
        """
        if self._pending:
            return
        self._pending = True
        # a moment first for the kernel's output thread to send the answer to this message (while the
        # update runs it would wait for the interpreter), so that the browser sends the next value meanwhile
        loop.call_later(ANSWER_FIRST_S, self._refresh)

    def _refresh(self):
        self._pending = False
        start = time.perf_counter()
        try:
            self.view.own_limits()  # a zoomed plot: the update starts from the explorer's own limits
            self.update()
            self.redraw(since=start)
        except Exception as error:  # shown where the student looks, not lost in the kernel's log
            import html

            self.readout.value = (f"<span style='color:#c00'>could not update the figure: "
                                  f"{html.escape(type(error).__name__)}: {html.escape(str(error))}</span>")
            if not _in_ipython():
                raise
        self.update_times_ms.append(1e3 * (time.perf_counter() - start))

    def redraw(self, since=None):
        """Send the figure as it is now to the browser (:meth:`FigureView.show`)."""
        # the values as the page shows them (a kept start value as its grid point), so that a page
        # can see which of its slider settings the figure shows
        self.view.show(since=since, values=[self._on_page.get(id(s), s.value) for s in self._inputs])

    def _start_value(self, slider, value):
        """The slider's exact start value when ``value`` from the browser is within half a step
        of it, else ``value``.

        The browser puts a slider on its step grid (min + k step), also its start: 03's ζ
        slider, step 0.001, shows Table 1's ζ = 0.503953 as 0.504 and sends 0.504 back, which
        would make b1 12.001 kN s/m and δ 3.6665 instead of 12.000 and 3.6660. So the grid
        point nearest to the start value is the start value, exactly (also when the hand comes
        back to it, and after :meth:`reset`)."""
        start = self._start.get(id(slider))
        step = getattr(slider, "step", None)
        if isinstance(start, bool) or not isinstance(start, float) or not step or not isinstance(value, (int, float)):
            return value
        if isinstance(slider, W.FloatLogSlider):  # the step is one of the exponent
            if value <= 0 or start <= 0:
                return value
            return start if abs(math.log(value / start, slider.base)) <= 0.5 * step * (1 + 1e-9) else value
        return start if abs(value - start) <= 0.5 * step * (1 + 1e-9) else value

    def reset(self):
        """Every slider and control back to the value this explorer started with; one update."""
        self._resetting = True
        self._on_page.clear()
        try:
            for widget in (*self.sliders.values(), *self._controls):
                widget.value = self._start[id(widget)]
        finally:
            self._resetting = False
        self.notice.value = ""
        self.export_bar.forget()
        self._refresh()
        return self

    def _on_typed(self, index, value):
        """A value typed into a slider's box outside its range (sent by the figure's view): the
        browser puts the slider at the end of its range; say so beside the sliders, with the range."""
        import html

        slider = self._inputs[index]
        name = next((n for n, s in self.sliders.items() if s is slider), "")
        spec = SLIDERS.get(name)
        unit = getattr(slider, "unit", spec.unit if spec else "")
        unit = "" if unit == "-" else f" {unit}"
        label = slider.description.split(" [")[0] or name
        low, high = slider_range(slider)
        end = high if value > high else low
        fmt = slider.readout_format or ".2f"
        self._noticed = (slider, end)
        self.notice.value = (
            f"<span style='color:#b00;font-weight:bold'>{html.escape(label)}: "
            f"{html.escape(f'{value:g}')}{html.escape(unit)} is outside this slider's range "
            f"{low:{fmt}} to {high:{fmt}}{html.escape(unit)}; it is set to "
            f"{end:{fmt}}{html.escape(unit)}, the end of the range.</span>")

    def set(self, **values):
        """Set slider values (screen units) as a student would; returns self."""
        for name, value in values.items():
            self.sliders[name].value = value
        return self


def slider_range(slider):
    """(lowest, highest) value of a slider; a FloatLogSlider's ``min``/``max`` are exponents."""
    if isinstance(slider, W.FloatLogSlider):
        return slider.base ** slider.min, slider.base ** slider.max
    return slider.min, slider.max


def _running_loop():
    """The kernel's running asyncio loop, if this runs inside one (else None)."""
    import asyncio

    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


def _from_browser(change):
    """True when a trait change came from the browser (ipywidgets holds the property locked while
    it applies a value the browser sent)."""
    owner = change.get("owner") if isinstance(change, dict) else getattr(change, "owner", None)
    return change["name"] in getattr(owner, "_property_lock", {})


def _in_ipython():
    """True inside an IPython kernel or shell (where ``display`` shows a figure)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipywidgets
        return False
    return get_ipython() is not None


def readout_table(rows):
    """HTML of a small readout: rows of (quantity, value text). Its columns have fixed widths
    (``table-layout: fixed``), so that no label re-wraps and nothing moves while the values change."""
    cells = "".join(f"<tr><td style='padding-right:1.5em; vertical-align:top'>{q}</td><td><b>{v}</b></td></tr>"
                    for q, v in rows)
    return ("<table style='font-size:115%; table-layout:fixed; width:100%; max-width:62em'>"
            "<colgroup><col style='width:45%'><col style='width:55%'></colgroup>"
            f"{cells}</table>")


def key_numbers(rows, key_rows):
    """HTML of the key numbers beside the sliders: for each ``{index: name}`` of ``key_rows`` the
    row's value, without its small print (``<small>``), under its short name."""
    lines = []
    for index, name in key_rows.items():
        if index < len(rows):
            value = re.sub(r"<small>.*?</small>", "", str(rows[index][1]), flags=re.S).strip()
            lines.append(f"<div>{name} <b>{value}</b></div>")
    return f"<div style='font-size:115%; line-height:1.5'>{''.join(lines)}</div>" if lines else ""
