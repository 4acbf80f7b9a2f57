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
#: Smallest text inside a figure on the lecture page [pt]: 18.75 px at 100 dpi, at least the
#: lecture page's body text (18 px, ``share/jupyter/voila/templates/lecture``) on screen, where
#: the view shows the figure at least at its own size (``FigureView.fit``) from 1280 px on.
LECTURE_MIN_TEXT_PT = 13.5
#: On the lecture page a live figure is this much wider and taller [-] than in a notebook
#: (:func:`lecture_figsize`): 8.8 in become 11.9 in, 1188 px, the width of the lecture page's
#: output area at 1280 x 720 (about 1200 px); the height grows less, so that a figure and its
#: sliders fit a 720 px screen together. Wider screens scale the figure up (``FigureView.fit``).
LECTURE_FIGURE_SCALE = (1.35, 1.15)
#: Gap between an axis and its x tick labels on the lecture page [pt] (Matplotlib's is 3.5).
LECTURE_TICK_PAD_PT = 6.0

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


def axis_label(name, two_lines=None):
    """:func:`label` for an axis; in two lines, the quantity's words over its symbol and unit
    (``"Rope force\n$S$ [kN]"``), so that it fits a small panel's side: ``two_lines`` True, or
    None (the default) for two lines on the lecture page only (:func:`lecture_mode`)."""
    text = LABELS[name]
    if (lecture_mode() if two_lines is None else two_lines) and " $" in text:
        words, _, rest = text.partition(" $")
        return f"{words}\n${rest}"
    return text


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


def keep_ylim(ax, lo, hi, fill=0.8, ahead=0.25):
    """Set ``ax``'s y-limits to hold ``lo``..``hi``, keeping the limits it has while they hold
    that range and it fills at least ``fill`` of them.

    A slider drag changes the wanted range a little at every step; new limits mean new ticks,
    a third of a live figure's scene. Limits that must grow grow by ``ahead`` of the range more,
    on the side that grows, so that the next steps of the drag keep them. What a limit covers
    beyond ``lo``..``hi`` is empty, so a legend placed in the wanted range's headroom stays off
    the data.
    """
    span = hi - lo
    now_lo, now_hi = ax.get_ylim()
    if getattr(ax, "_crane_kept", False):  # limits this function set before
        if now_lo <= lo and hi <= now_hi and span >= fill * (now_hi - now_lo):
            return
        lo, hi = lo - (ahead * span if lo < now_lo else 0.0), hi + (ahead * span if hi > now_hi else 0.0)
    ax._crane_kept = True
    ax.set_ylim(lo, hi)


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
    :func:`freeze_layout` does). A figure not made by :func:`live_figure` (a notebook's
    own) grows to :func:`lecture_figsize` first, once, so that the larger text fits it. Tick labels are raised through
    ``tick_params``, so that the ticks made at later draws keep the size.
    Does nothing outside lecture mode (:func:`lecture_mode`); returns ``fig``.
    """
    if not lecture_mode():
        return fig
    from matplotlib.text import Text

    min_pt = LECTURE_MIN_TEXT_PT if min_pt is None else min_pt
    if not getattr(fig, "_crane_lecture_size", False):  # a notebook's own figure: as large as a live one
        fig.set_size_inches(lecture_figsize(fig.get_size_inches()), forward=True)
        fig._crane_lecture_size = True
    fig.draw_without_rendering()  # tick labels exist only after a draw
    for ax in fig.axes:
        for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y")):
            sizes = [t.get_fontsize() for t in axis.get_ticklabels(which="both")]
            if sizes and min(sizes) < min_pt:
                ax.tick_params(axis=name, which="both", labelsize=min_pt)
        # the x tick labels a little lower: at this size the first one would touch the lowest
        # y tick label in the axes' corner
        ax.tick_params(axis="x", which="both", pad=max(ax.xaxis.get_major_ticks()[0].get_pad()
                                                       if ax.xaxis.get_major_ticks() else 0.0, LECTURE_TICK_PAD_PT))
    for text in fig.findobj(Text):
        if text.get_fontsize() < min_pt:
            text.set_fontsize(min_pt)
    return fig


def lecture_figsize(figsize):
    """A live figure's size [in]: ``figsize`` in a notebook, scaled by :data:`LECTURE_FIGURE_SCALE`
    on the lecture page (:func:`lecture_mode`), where the text is larger (:func:`lecture_text`).

    Examples
    --------
    >>> import os; saved = os.environ.get("CRANE_LECTURE"); os.environ["CRANE_LECTURE"] = "1"
    >>> [round(v, 2) for v in lecture_figsize((8.8, 4.2))]
    [11.88, 4.83]
    >>> os.environ["CRANE_LECTURE"] = "0"; lecture_figsize((8.8, 4.2))
    (8.8, 4.2)
    >>> _ = os.environ.pop("CRANE_LECTURE") if saved is None else os.environ.update(CRANE_LECTURE=saved)
    """
    if not lecture_mode():
        return tuple(figsize)
    return (figsize[0] * LECTURE_FIGURE_SCALE[0], figsize[1] * LECTURE_FIGURE_SCALE[1])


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

    fig = Figure(figsize=lecture_figsize(figsize), layout=layout)
    fig._crane_lecture_size = lecture_mode()  # sized for the lecture page already (lecture_text)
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


#: The corners :func:`place_legend` chooses from, and their boxes' anchors in axes fraction.
_CORNERS = {"upper right": (1.0, 1.0), "upper left": (0.0, 1.0), "lower right": (1.0, 0.0),
            "lower left": (0.0, 0.0), "upper center": (0.5, 1.0), "lower center": (0.5, 0.0),
            "center left": (0.0, 0.5), "center right": (1.0, 0.5)}


def _is_guide(line, xy):
    """An unlabelled straight line without markers (t = T, a zero line): a legend may lie on it."""
    if not line.get_label().startswith("_") or line.get_marker() not in (None, "None", "none", " ", ""):
        return False
    return bool(np.ptp(xy[:, 0]) == 0 or np.ptp(xy[:, 1]) == 0)


def _envelope(xy, chunks=512):
    """A long curve as the lowest and the highest point of each of ``chunks`` runs of its points,
    in turn (at each run's first x): what a box can cover of it, at a fraction of the points."""
    n = len(xy)
    k = -(-n // chunks)  # points a run
    if k < 3 or not np.isfinite(xy).all():
        return xy
    starts = np.arange(0, n, k)
    env = np.empty((2 * len(starts), 2))
    env[0::2, 0] = env[1::2, 0] = xy[starts, 0]
    env[0::2, 1] = np.minimum.reduceat(xy[:, 1], starts)
    env[1::2, 1] = np.maximum.reduceat(xy[:, 1], starts)
    return env


def _points_in_axes(ax, step=0.01):
    """Every line of ``ax`` in axes fraction, with points inserted so that no two neighbours are
    more than ``step`` apart (a two-point guide crosses a box without a vertex in it); a curve of
    thousands of points as its envelope (:func:`_envelope`)."""
    to_axes = ax.transAxes.inverted()
    parts = []
    for line in ax.get_lines():
        xy = line.get_xydata()
        if not line.get_visible() or not len(xy) or _is_guide(line, xy):
            continue
        f = to_axes.transform(line.get_transform().transform(_envelope(np.asarray(xy, dtype=float))))
        f = f[np.isfinite(f).all(axis=1)]
        if len(f) > 1:
            d = np.diff(f, axis=0)
            n = np.maximum(1, np.ceil(np.hypot(d[:, 0], d[:, 1]) / step)).astype(int)
            if n.max() > 1:
                seg = np.repeat(np.arange(len(d)), n)
                frac = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)) / np.repeat(n, n)
                f = np.vstack([f[seg] + d[seg] * frac[:, None], f[-1:]])
        parts.append(f)
    return np.vstack(parts) if parts else np.empty((0, 2))


def place_legend(ax, corners, size=None, pad=0.02):
    """Move ``ax``'s legend to the one of ``corners`` whose box covers the fewest points of its
    labelled lines (the first on a tie), and return that corner.

    What Matplotlib's ``loc="best"`` does, but among a few corners and with numpy: "best" walks
    every segment of every curve at every draw, a third of a live figure's update where the
    curves have thousands of points. Markers count as data; unlabelled straight guides do not.

    ``size`` is the legend's (width, height) in axes fraction; by default it is measured once and
    kept on the legend (its texts do not change). Returns None, and moves nothing, when ``ax`` has
    no legend or no size yet.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> _ = ax.plot([0, 1], [0, 1], label="rising")
    >>> _ = ax.legend()
    >>> place_legend(ax, ("upper right", "lower right"))
    'lower right'
    """
    legend = ax.get_legend()
    if legend is None or not ax.bbox.width or not ax.bbox.height:
        return None  # nothing to place, or axes not laid out yet
    if size is None:
        key = (tuple(ax.bbox.size), legend.get_texts()[0].get_fontsize() if legend.get_texts() else None)
        kept = getattr(legend, "_crane_size", None)
        if kept is None or kept[0] != key:
            legend.set_loc(corners[0])
            box = legend.get_window_extent()  # Matplotlib finds the figure's renderer
            kept = legend._crane_size = (key, (box.width / ax.bbox.width, box.height / ax.bbox.height))
        size = kept[1]
    w, h = size[0] + pad, size[1] + pad
    pts = _points_in_axes(ax)

    def covered(corner):
        ax_, ay_ = _CORNERS[corner]
        x0 = ax_ - w if ax_ == 1.0 else (0.5 - w / 2 if ax_ == 0.5 else 0.0)
        y0 = ay_ - h if ay_ == 1.0 else (0.5 - h / 2 if ay_ == 0.5 else 0.0)
        inside = (pts[:, 0] >= x0) & (pts[:, 0] <= x0 + w) & (pts[:, 1] >= y0) & (pts[:, 1] <= y0 + h)
        return int(inside.sum())

    best = min(corners, key=lambda c: (covered(c), corners.index(c)))
    legend.set_loc(best)
    return best
