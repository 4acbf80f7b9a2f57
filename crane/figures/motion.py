"""The motion figure: the girder deflection q1(t) of a lifting start or a braking run (the paper's
Figs. 5 and 6), drawn once for notebook 06's and 07's explorers and for the report's export.

Two functions, as for every figure of the workbook:

- :func:`draw_motion` builds the figure's axes and artists once (empty) and returns their handles,
  a :class:`MotionFigure`;
- :func:`show_motion` moves those artists for a new :class:`~crane.numerics.results.Result`
  (``set_data``, limits, texts), as often as a slider moves.

``panels="all"`` is the explorers' five panels: q1 over the whole run and its first
:data:`ZOOM_S` s (top), the rope force S, the rope elongation q2 and the drum's speed q̇3 and
travel q3 (bottom). ``panels="q1"`` is the top row alone (the report's Figs. 5 and 6). The lifting
case marks the end of the start t = T and the nominal speed; the braking case the drum stop on
every time axis, t = t_k, the phases "braking (brake slips)" and "held", and where the load ends
above the floor (:func:`crane.analysis.motion.ground_clearance`).

Examples
--------
>>> from matplotlib.figure import Figure
>>> from crane.numerics.solvers import solve
>>> from crane.params.parameters import CraneParameters
>>> r = solve(CraneParameters.from_table1(), "lifting")
>>> drawing = draw_motion(Figure(figsize=(8.8, 4.2)), "lifting", panels="q1")
>>> show_motion(drawing, r)
>>> round(float(drawing.peak_marker.get_ydata()[0]), 3)  # the peak q1,max [mm]
1.911
"""
from matplotlib.ticker import MaxNLocator
import numpy as np

from crane.analysis.motion import ground_clearance
from crane.figures.plotting import axis_label, fit_y, label, lecture_mode, screen, text_size
from crane.params.units import KN, MM

#: Zoom on the start of the motion [s] (the girder's peak comes at about 0.02 s).
ZOOM_S = 0.25
#: The figure's titles: the case and its equations.
CASE_TITLES = {"lifting": "Acceleration while lifting, eqs. (23)-(24)",
               "braking": "Braking while lowering, eqs. (27)-(28)"}
#: The model in the title.
VARIANT_TITLES = {"paper": "the paper's model", "rope-loaded": "rope-loaded extension (not the paper's model)"}


def motion_title(case, variant="paper"):
    """The figure's title: ``"Acceleration while lifting, eqs. (23)-(24): the paper's model"``."""
    return f"{CASE_TITLES[case]}: {VARIANT_TITLES[variant]}"


class MotionFigure:
    """The handles of a motion figure (:func:`draw_motion`): its axes and artists by name.

    Attributes
    ----------
    fig, case, panels
    ax_q1, ax_zoom : Axes
        q1 over the run and over its first :data:`ZOOM_S` s.
    ax_S, ax_q2, ax_drum, ax_q3 : Axes or None
        Rope force, rope elongation, drum speed and (twin) drum travel; None for ``panels="q1"``.
    q1_line, static_line, peak_marker, zoom_line, zoom_static, zoom_peak : Line2D
    S_line, weight_line, q2_line, q3dot_line, q3_line : Line2D or None
    weight_text : Annotation or None
    reference_lines : list of Line2D
        The grey reference run (the crane's own values) in both q1 panels; empty without one.
    T_line, speed_line
        Lifting: the end of the start and the nominal speed.
    stop_lines, tk_line, held_spans, phase_texts, floor_note
        Braking: the drum stop on every time axis, t = t_k, the "held" phase (shaded), the
        phases' names and where the load ends above the floor.
    """

    def __init__(self, fig, case, panels):
        self.fig, self.case, self.panels = fig, case, panels
        self.ax_S = self.ax_q2 = self.ax_drum = self.ax_q3 = None
        self.S_line = self.weight_line = self.q2_line = self.q3dot_line = self.q3_line = None
        self.weight_text = None
        self.reference_lines, self.ref_t, self.ref_q1 = [], np.zeros(0), np.zeros(0)
        self.T_line = self.speed_line = None
        self.stop_lines, self.tk_line, self.held_spans, self.phase_texts, self.floor_note = [], None, [], (), None

    @property
    def time_axes(self):
        """Every axes with time along x (the zoom has its own fixed range)."""
        return [ax for ax in (self.ax_q1, self.ax_S, self.ax_q2, self.ax_drum, self.ax_q3) if ax is not None]


def _layout(fig, panels):
    """The grid: room between the rows for the top's time label and the rope panel's two-line
    label, at the left for the two-line y labels, and above for the legend's row."""
    if panels == "q1":
        return fig.add_gridspec(1, 3, left=0.11, right=0.97, bottom=0.2, top=0.72, wspace=0.75)
    return fig.add_gridspec(2, 3, height_ratios=(1.25, 1.0), **(
        dict(left=0.125, right=0.9, bottom=0.12, top=0.815, wspace=0.72, hspace=0.75) if lecture_mode()
        else dict(left=0.13, right=0.895, bottom=0.115, top=0.825, wspace=0.75, hspace=0.75)))


def draw_motion(fig, case, reference=None, *, reference_label="Table 1, paper's model", panels="all"):
    """Build the motion figure in ``fig`` (empty artists) and return its :class:`MotionFigure`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    case : {"lifting", "braking"}
    reference : Result, optional
        A run drawn in grey in both q1 panels (the crane's own values while sliders move).
    reference_label : str
        Its legend entry.
    panels : {"all", "q1"}
        The five panels of the explorers, or the q1 row alone (the report's Figs. 5 and 6).
    """
    h = MotionFigure(fig, case, panels)
    grid = _layout(fig, panels)
    h.ax_q1 = fig.add_subplot(grid[0, :2])
    h.ax_zoom = fig.add_subplot(grid[0, 2])
    if reference is not None:
        ref = screen(reference)
        h.ref_t, h.ref_q1 = ref["t"], ref["q1"]
        h.reference_lines = [ax.plot(ref["t"], ref["q1"], color="0.65", lw=1.2, label=reference_label)[0]
                             for ax in (h.ax_q1, h.ax_zoom)]
    (h.q1_line,) = h.ax_q1.plot([], [], color="C0", lw=1.8, label="$q_1(t)$")
    h.static_line = h.ax_q1.axhline(np.nan, color="0.3", ls="--", lw=1, label="static $q_{1st}$")
    (h.peak_marker,) = h.ax_q1.plot([], [], "v", color="C3", ms=8, label="peak")
    (h.zoom_line,) = h.ax_zoom.plot([], [], color="C0", lw=1.8)
    h.zoom_static = h.ax_zoom.axhline(np.nan, color="0.3", ls="--", lw=1)
    (h.zoom_peak,) = h.ax_zoom.plot([], [], "v", color="C3", ms=8)
    h.ax_q1.set(xlabel=label("t"), ylabel=axis_label("q1", two_lines=True))
    h.ax_zoom.set(xlabel=label("t"), ylabel=axis_label("q1", two_lines=True), xlim=(0, ZOOM_S),
                  title=f"first {ZOOM_S:g} s")
    if panels == "all":
        h.ax_S = fig.add_subplot(grid[1, 0])
        h.ax_q2 = fig.add_subplot(grid[1, 1])
        h.ax_drum = fig.add_subplot(grid[1, 2])
        h.ax_q3 = h.ax_drum.twinx()
        (h.S_line,) = h.ax_S.plot([], [], color="C1", lw=1.5, label="$S(t)$")
        h.weight_line = h.ax_S.axhline(np.nan, color="0.3", ls="--", lw=1, label="$m_2 g$")
        (h.q2_line,) = h.ax_q2.plot([], [], color="C2", lw=1.5)
        (h.q3dot_line,) = h.ax_drum.plot([], [], color="C4", lw=1.5, label=r"$\dot q_3$")
        (h.q3_line,) = h.ax_q3.plot([], [], color="C5", lw=1.2, ls="-.", label="$q_3$")
        h.ax_S.set(xlabel=label("t"), ylabel=axis_label("S", two_lines=True))
        h.weight_text = h.ax_S.annotate("$m_2 g$", (1.0, np.nan), xycoords=("axes fraction", "data"),
                                        xytext=(-4, 3), textcoords="offset points", ha="right",
                                        va="bottom", color="0.3", fontsize="small")
        h.ax_q2.set(xlabel=label("t"), ylabel=axis_label("q2", two_lines=True))
        h.ax_drum.set_xlabel(label("t"))
        # no legend: the y-labels carry the colours of their curves
        h.ax_drum.set_ylabel(axis_label("q3_dot", two_lines=True), color="C4")
        h.ax_q3.set_ylabel(axis_label("q3", two_lines=True), color="C5")
    for ax in (h.ax_q1, h.ax_zoom, h.ax_S, h.ax_q2, h.ax_drum, h.ax_q3):
        if ax is None:
            continue
        ax.yaxis.set_major_locator(MaxNLocator(nbins=5))  # few tick labels: small panels stay readable
        if ax is not h.ax_q3:  # one grid per panel
            ax.grid(True, lw=0.4, alpha=0.5)
    if case == "lifting":
        h.T_line = h.ax_q1.axvline(np.nan, color="C2", ls=":", lw=1.2, label="end of start $t = T$")
        if h.ax_drum is not None:
            # named in the legend row, not by a text on the panel: the curve runs through any
            # place beside the line (at a short T it sits on the line from the panel's left edge)
            h.speed_line = h.ax_drum.axhline(np.nan, color="C4", ls=":", lw=1, label="nominal speed $v$")
    else:
        style = dict(color="C3", ls="--", lw=1.2)
        h.stop_lines = [ax.axvline(np.nan, **style) for ax in (h.ax_q1, h.ax_S, h.ax_q2, h.ax_drum)
                        if ax is not None]
        h.stop_lines[0].set_label("drum stops")
        h.tk_line = h.ax_q1.axvline(np.nan, color="C2", ls=":", lw=1.2, label="$t = t_k$")
        h.held_spans = [ax.axvspan(0.0, 1.0, color="C3", alpha=0.07, lw=0) for ax in (h.ax_q1, h.ax_drum)
                        if ax is not None]
        where = h.ax_q1.get_xaxis_transform()
        h.phase_texts = (h.ax_q1.text(0.0, 0.04, "braking (brake slips)", transform=where, ha="center",
                                      color="0.25"),
                         h.ax_q1.text(0.0, 0.04, "held", transform=where, ha="center", color="C3"))
        # where the load ends (the lifting height H places the floor), above the deflection panel
        h.floor_note = h.ax_q1.set_title("", loc="right", fontsize="medium")
    _legend_row(h)
    return h


def _legend_row(h):
    """The deflection panel's legend, one row under the title: never on the data, whatever the
    sliders do (the panel's point is its largest swings, wherever they are)."""
    h.fig.legends.clear()
    handles, labels = h.ax_q1.get_legend_handles_labels()
    if h.speed_line is not None:  # the drum panel's one mark
        handles, labels = handles + [h.speed_line], labels + [h.speed_line.get_label()]
    h.fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.93 if h.panels == "all" else 0.87),
                 ncols=len(handles), frameon=False, fontsize="small", borderaxespad=0.0, columnspacing=1.5)


def show_motion(h, result, title=None):
    """Move the artists of ``h`` (:func:`draw_motion`) to ``result``: curves, markers, limits, the
    case's marks; the figure's title to ``title`` (default :func:`motion_title` of the run's
    case and the paper's model) when it changed."""
    s = result.summary
    d = screen(result)
    t_end = float(result.t[-1])
    q1st, peak = s.q1_static_m * MM, s.q1_max_m * MM
    zoom = result.t <= ZOOM_S
    h.q1_line.set_data(d["t"], d["q1"])
    h.static_line.set_ydata([q1st, q1st])
    h.peak_marker.set_data([s.t_q1_max_s], [peak])
    h.zoom_line.set_data(d["t"][zoom], d["q1"][zoom])
    h.zoom_static.set_ydata([q1st, q1st])
    h.zoom_peak.set_data([s.t_q1_max_s], [peak])
    for ax in h.time_axes:
        ax.set_xlim(0, t_end)
    # scaled to the current curve and to the grey reference over the plotted time, which so
    # stays visible while the sliders move (06 at T = 4.5 s: the reference's 1.911 mm peak)
    fit_y(h.ax_q1, d["q1"], q1st, peak, h.ref_q1[h.ref_t <= t_end])
    fit_y(h.ax_zoom, d["q1"][zoom], q1st, h.ref_q1[h.ref_t <= ZOOM_S])
    if h.panels == "all":
        weight = result.params.m2 * result.params.g * KN
        h.S_line.set_data(d["t"], d["S"])
        h.weight_line.set_ydata([weight, weight])
        h.weight_text.xy = (1.0, weight)
        h.q2_line.set_data(d["t"], d["q2"])
        h.q3dot_line.set_data(d["t"], d["q3_dot"])
        h.q3_line.set_data(d["t"], d["q3"])
        fit_y(h.ax_S, d["S"], weight)
        fit_y(h.ax_q2, d["q2"])
        fit_y(h.ax_q3, d["q3"], floor=0.0)
    p = result.params
    if h.case == "lifting":
        h.T_line.set_xdata([p.T, p.T])
        if h.speed_line is not None:
            h.speed_line.set_ydata([p.v_diz, p.v_diz])
            fit_y(h.ax_drum, d["q3_dot"], p.v_diz, floor=0.0)
    else:
        _show_braking(h, result)
        if h.ax_drum is not None:
            fit_y(h.ax_drum, d["q3_dot"], floor=0.0)
    title = motion_title(h.case) if title is None else title
    if h.fig.get_suptitle() != title:  # a new title only when it changes (the variant)
        h.fig.suptitle(title, fontsize=text_size(12))


def _show_braking(h, result):
    """The drum stop, t_k, the phases and the floor of a braking run."""
    stop = result.drum_stop_s
    t_end = float(result.t[-1])
    stopped = stop is not None
    x = stop if stopped else np.nan
    for line in h.stop_lines:
        line.set_xdata([x, x])
    t_k = result.params.t_k
    h.tk_line.set_xdata([t_k, t_k])
    for span in h.held_spans:
        span.set_visible(stopped)
        if stopped:
            span.set_x(stop)
            span.set_width(t_end - stop)
    braking_text, held_text = h.phase_texts
    braking_text.set_x(0.5 * (stop if stopped else t_end))
    held_text.set_visible(stopped)
    if stopped:
        held_text.set_x(0.5 * (stop + t_end))
    lowest = ground_clearance(result)["lowest_m"]
    h.floor_note.set_text(f"the load ends {-lowest:.2f} m below the floor" if lowest < 0
                          else f"the load ends {lowest:.2f} m above the floor")
    h.floor_note.set_color("#c00" if lowest < 0 else "0.2")
