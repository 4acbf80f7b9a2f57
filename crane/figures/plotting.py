"""Plot helpers: axis labels with units, engineering units on screen.

No global style is changed: functions take an ``ax`` or return a new figure,
and the lecture page raises the text of each figure (:func:`lecture_text`).
"""
import os

import numpy as np

from crane.params.units import KN, MM

#: Widest figure [px] (at 100 dpi) that fits, with its toolbar beside it, in a
#: notebook next to JupyterLab's file browser on a 1366 px wide laptop screen
#: (the output area is 934 px there).
MAX_FIGURE_WIDTH_PX = 880
#: Smallest text inside a figure on the lecture page [pt]: 14.6 px at 100 dpi,
#: readable on a projector next to the page's 18-20 px text.
LECTURE_MIN_TEXT_PT = 10.5

LABELS = {
    "t": "Time $t$ [s]",
    "q1": "Girder deflection $q_1$ [mm]",
    "q2": "Rope elongation $q_2$ [mm]",
    "q3": "Drum travel $q_3$ [mm]",
    "q3_dot": r"Drum speed $\dot q_3$ [m/s]",
    "S": "Rope force $S$ [kN]",
    "F": "Force [kN]",
    "psi": r"Dynamic factor $\psi$ [-]",
    "f": "Frequency [Hz]",
}


def label(name):
    """Axis label of a quantity, e.g. ``label("q1")`` -> ``'Girder deflection $q_1$ [mm]'``."""
    return LABELS[name]


def screen(result):
    """The series of a result in screen units: t [s], q [mm], forces [kN]."""
    return {
        "t": result.t,
        "q1": result.x[0] * MM, "q2": result.x[1] * MM, "q3": result.x[2] * MM,
        "q3_dot": result.x[5],
        "S": result.rope_force * KN, "F": result.hoist_force * KN,
        "girder": result.girder_force * KN,
    }


def plot_q1(ax, result, **style):
    """Girder deflection q1(t) [mm] with the static deflection dashed; returns (line, static_line)."""
    data = screen(result)
    (line,) = ax.plot(data["t"], data["q1"], **style)
    static = ax.axhline(result.params.q1_static * MM, color="0.5", ls="--", lw=1, label="static $q_{1st}$")
    ax.set_xlabel(label("t"))
    ax.set_ylabel(label("q1"))
    return line, static


def autoscale(ax, margin=0.05):
    """Rescale y to the data of the visible lines (after ``set_data``)."""
    ys = [np.asarray(line.get_ydata()) for line in ax.get_lines() if line.get_visible() and len(line.get_ydata())]
    if not ys:
        return
    lo = min(float(np.nanmin(y)) for y in ys)
    hi = max(float(np.nanmax(y)) for y in ys)
    pad = (hi - lo) * margin or abs(hi) * margin or 1.0
    ax.set_ylim(lo - pad, hi + pad)


def fit_y(ax, *arrays, margin=0.08, floor=None, sticky=True):
    """Set y-limits to the range of the given arrays (NaN ignored) with a margin.

    ``sticky``: keep the current limits while the data stays inside them and
    fills at least 60 % of them, so that most slider moves keep the frame and
    the axes keep their ticks.
    """
    values = [np.asarray(a, dtype=float).ravel() for a in arrays if np.size(a)]
    values = np.concatenate(values) if values else np.array([0.0])
    values = values[np.isfinite(values)]
    lo, hi = (float(values.min()), float(values.max())) if values.size else (0.0, 1.0)
    if floor is not None:
        lo = min(lo, floor)
    pad = (hi - lo) * margin or abs(hi) * margin or 1e-3
    if sticky and getattr(ax, "_crane_fitted", False):
        now_lo, now_hi = ax.get_ylim()
        inside = now_lo <= lo - 0.3 * pad and hi + 0.3 * pad <= now_hi  # not touching the frame
        if inside and (hi - lo) + 2 * pad >= 0.6 * (now_hi - now_lo):
            return
        # the curve left the frame: leave room on that side for the next steps of the drag,
        # so that the axes do not jump at every step 
        ahead = 2.5 * pad
        ax.set_ylim(lo - pad - (ahead if lo < now_lo else 0.0), hi + pad + (ahead if hi > now_hi else 0.0))
        return
    ax._crane_fitted = True
    ax.set_ylim(lo - pad, hi + pad)


def lecture_mode():
    """True on the lecture page: ``CRANE_LECTURE=1`` (``scripts/lecture.sh``) or a Voila kernel.

    ``CRANE_LECTURE=0`` turns it off under Voila too.
    """
    flag = os.environ.get("CRANE_LECTURE")
    if flag is not None:
        return flag not in ("", "0")
    return "VOILA_KERNEL_ID" in os.environ


def screen_figure(fig):
    """How every figure of the workbook sits on the page; returns ``fig``.

    An ipympl canvas gets no "Figure 3" title bar and its toolbar beside the
    figure (on the right), where it covers no axis label. Usable as a pyplot
    figure hook for a notebook's own figures:
    ``plt.rcParams["figure.hooks"] = ["crane.figures.plotting:screen_figure"]``.
    Other canvases (Agg, inline) are left as they are.
    """
    canvas = fig.canvas
    if hasattr(canvas, "toolbar_position"):  # ipympl
        canvas.header_visible = False
        canvas.toolbar_position = "right"
    return fig


def lecture_text(fig, min_pt=None):
    """On the lecture page, raise every text of ``fig`` to at least ``min_pt`` [pt].

    Call it once the figure is built and before its layout is fixed (as
    :func:`freeze_layout` does). Tick labels are raised through
    ``tick_params``, so that the ticks made at later draws keep the size.
    Does nothing outside lecture mode (:func:`lecture_mode`); returns ``fig``.
    """
    if not lecture_mode():
        return fig
    from matplotlib.text import Text

    min_pt = LECTURE_MIN_TEXT_PT if min_pt is None else min_pt
    fig.draw_without_rendering()  # tick labels exist only after a draw
    for ax in fig.axes:
        for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y")):
            sizes = [t.get_fontsize() for t in axis.get_ticklabels(which="both")]
            if sizes and min(sizes) < min_pt:
                ax.tick_params(axis=name, which="both", labelsize=min_pt)
    for text in fig.findobj(Text):
        if text.get_fontsize() < min_pt:
            text.set_fontsize(min_pt)
    return fig


def text_size(pt):
    """A font size [pt] for text made while a figure updates: ``pt``, at least
    :data:`LECTURE_MIN_TEXT_PT` on the lecture page (:func:`lecture_text`
    raises only the text that exists when it runs)."""
    return max(pt, LECTURE_MIN_TEXT_PT) if lecture_mode() else pt


def labelled_contours(ax, x, y, values, levels, fmt, fontsize, **style):
    """``ax.contour`` with ``ax.clabel`` labels, leaving out the levels whose labels would cover
    another's (where contours crowd, in a corner of a map); returns the ContourSet.

    The labels are first placed without breaking the lines and measured; a level is kept when its
    labels overlap none of the levels kept before it (in the order of ``levels``). Then the kept
    levels are labelled for good, inline. Every contour line is drawn; only labels are left out.
    """
    kept = []
    if levels:
        trial = ax.contour(x, y, values, levels=levels, **style)
        texts = ax.clabel(trial, fmt=fmt, fontsize=fontsize, inline=False)
        renderer = ax.figure.canvas.get_renderer()
        boxes = {}
        for text, index in zip(texts, trial.labelCValues):  # the index of each label's level
            boxes.setdefault(float(trial.levels[index]), []).append(text.get_window_extent(renderer).padded(2.0))
        trial.remove()
        taken = []
        for level in levels:
            mine = boxes.get(float(level), [])
            if not any(a.overlaps(b) for a in mine for b in taken):
                kept.append(level)
                taken.extend(mine)
    contours = ax.contour(x, y, values, levels=levels, **style)
    if kept:
        ax.clabel(contours, levels=kept, fmt=fmt, fontsize=fontsize)
    return contours


def live_figure(nrows=None, ncols=1, figsize=(8.0, 5.0), margins=None, layout=None, **kwargs):
    """A figure for a live widget: a plain matplotlib figure (Agg canvas), not pyplot's.

    The explorer shows it through its own view (the browser draws the
    figure's scene: :mod:`crane.figures.scene`), so pyplot neither knows nor
    shows it, and nothing draws it until it is exported. ``margins``
    (``subplots_adjust`` arguments) are set once; a ``layout`` engine
    ("constrained") is run once by :func:`freeze_layout`. ``kwargs`` go to
    ``Figure.subplots``.

    Returns ``fig`` when ``nrows`` is None, else ``(fig, axes)``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout=layout)
    FigureCanvasAgg(fig)
    axes = None if nrows is None else fig.subplots(nrows, ncols, **kwargs)
    if margins:
        fig.subplots_adjust(**margins)
    return fig if nrows is None else (fig, axes)


def freeze_layout(fig):
    """Run the figure's layout engine once, then keep the axes where it put them.

    A constrained layout recomputed on every redraw doubles the draw time of
    a live figure; the artists change, the layout need not. The layout runs
    without rendering (``Figure.draw_without_rendering``).
    """
    lecture_text(fig)
    fig.draw_without_rendering()
    fig.set_layout_engine("none")
