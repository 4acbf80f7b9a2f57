"""The figures of notebook 08, the dynamic factor of the model beside the standards', each drawn
once for its explorer (:mod:`crane.notebook.factor`).

Two functions per figure, as for every figure of the workbook: ``draw_*`` builds the figure's
axes and artists once and returns their handles; ``show_*`` moves those artists for a new result,
as often as a slider or the dropdown moves. What they show is computed in
:mod:`crane.analysis.factor` (the factors of the cases, the curves over speed, the maps).

- **The factors of the cases** (figure 1; :func:`draw_bars`, :class:`BarsFigure`): one bar chart,
  for each of lifting (load hanging), braking while lowering (the paper's model) and lift-off with
  a speed and a force drive (rope-loaded extension) the girder factor ψ = q1,max/q1st and the rope
  factor ψ_rope = S_max/(m2 g) as bars on a base of 1, their values on top, the paper's
  ϑ = 1.15 dashed and the closed form of a speed-driven lift-off with a rigid girder and an
  undamped rope (◆). It has no slider: drawn once, never moved.
- **Factors over the hoisting speed** (figure 2; :func:`draw_speed`, :func:`show_speed`,
  :class:`SpeedFigure`): the codes' hoisting factors (EN 13001-2 HC1-HC4 under HD1 in blues,
  FEM 1.001 bridge cranes, CMAA 70, DIN 15018-1 H1-H4 in greens) and the model's series
  (:data:`SPEED_SERIES`) over 0-1.5 m/s, the paper's 0.14 m/s and ϑ = 1.15 dotted, where lifting
  leaves the frame and where the speed-driven lift-off's rope goes slack; two legends at the
  right. The slider's speed: a vertical line, a marker on every code's curve and on every model
  series, the factors in the title.
- **Sweep maps** (figure 3; :func:`draw_map`, :func:`show_map`, :class:`MapFigure`): a factor over
  two of the slider rules' quantities (``pcolormesh`` on a log(ψ − 1) colour scale,
  :func:`increment_norm`; grey outside the model), labelled contours (:data:`CONTOUR_LEVELS`),
  the paper's 1.15 as a white dashed contour, ★ at the crane's values and, for lift-off, the line
  b2 v = m2 g beyond which the speed drive jerks the load off; a colour bar at the right.

Examples
--------
>>> from matplotlib.figure import Figure
>>> drawing = draw_map(Figure(figsize=(8.8, 5.0)), "Table 1")
>>> drawing.star.get_label(), drawing.mesh is None
('Table 1', True)
"""
import numpy as np

from crane.analysis import standards as st
from crane.analysis.factor import PLOTTED_CODES, SCENARIOS, code_column
from crane.analysis.stress import DYNAMIC_COEFFICIENT_PAPER
from crane.figures.plotting import label, labelled_contours, text_size

# -- map styles ----------------------------------------------------------------------

AXIS_LABELS = {
    "T": "Acceleration time $T$ [s]", "t_k": "Braking time $t_k$ [s]", "load": "Load $m_2$ [kg]",
    "speed": "Hoisting speed $v$ [m/s]", "rope_length": "Rope length $l$ [m]",
}
QUANTITY_LABELS = {"psi_girder": r"Girder factor $\psi$ [-]", "psi_rope": r"Rope factor $\psi_{rope}$ [-]"}


def increment_norm(lo, hi):
    """Colour norm on log(ψ − 1): the dynamic part ψ − 1 grows like v/T or v/t_k.

    A linear scale would spend the colours on a small corner of the map;
    equal colour steps here are equal ratios of the dynamic increment.
    ``lo`` and ``hi`` are the factor's range [-] (``lo`` > 1).
    """
    from matplotlib.colors import FuncNorm

    def forward(x):
        return np.log(np.maximum(np.asarray(x, dtype=float) - 1.0, 1e-9))

    def inverse(y):
        return 1.0 + np.exp(y)

    return FuncNorm((forward, inverse), vmin=lo, vmax=hi)


#: Contour levels offered on a map (those inside the map's range are drawn).
CONTOUR_LEVELS = (1.01, 1.02, 1.05, 1.1, 1.15, 1.2, 1.3, 1.5, 2.0, 2.5, 3.0, 4.0)


# -- figure 1: the factors of the cases ----------------------------------------------

class BarsFigure:
    """The handles of :func:`draw_bars`: ``fig``, ``ax``, ``girder_bars`` and ``rope_bars``
    (BarContainer; bar heights are ψ − 1 on a base of 1)."""


def draw_bars(fig, factors, closed, speed):
    """Build figure 1 of notebook 08 in ``fig`` and return its :class:`BarsFigure`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    factors : pandas.DataFrame
        :func:`crane.analysis.factor.case_factors` (``psi_girder``, ``psi_rope`` [-] by case).
    closed : float
        The rope factor of a speed-driven lift-off with a rigid girder and no damping
        (:func:`crane.physics.liftoff.rope_factor_rigid_girder`) [-].
    speed : float
        The hoisting speed v [m/s], for the title.
    """
    h = BarsFigure()
    h.fig = fig
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.2, top=0.9)
    ax = h.ax = fig.add_subplot()
    f = factors
    x = np.arange(len(f))
    w = 0.36
    h.girder_bars = ax.bar(x - w / 2, f["psi_girder"] - 1.0, w, bottom=1.0, color="#2c5d9e",
                           label=r"girder $\psi = q_{1,max}/q_{1st}$")
    h.rope_bars = ax.bar(x + w / 2, f["psi_rope"] - 1.0, w, bottom=1.0, color="#e08a1e",
                         label=r"rope $\psi_{rope} = S_{max}/(m_2 g)$")
    for bars, values in ((h.girder_bars, f["psi_girder"]), (h.rope_bars, f["psi_rope"])):
        for bar, value in zip(bars, values):
            ax.text(bar.get_x() + bar.get_width() / 2, value + 0.012, f"{value:.3f}", ha="center",
                    va="bottom", fontsize=12, weight="bold")
    ax.axhline(DYNAMIC_COEFFICIENT_PAPER, color="#c0392b", ls="--", lw=2.2,
               label=r"paper's $\vartheta = 1.15$ (standards)")
    k = list(f.index).index("liftoff_speed")
    ax.plot([k + w / 2], [closed], "D", color="k", ms=10,
            label=f"rigid girder, no damping: $1 + (v/g)\\sqrt{{c_{{ue}}/m_2}}$ = {closed:.3f}")
    ax.set_xticks(x, [SCENARIOS[key][3] for key in f.index])
    ax.set_ylabel(label("psi"))
    ax.set_ylim(1.0, 1.9)
    ax.set_xlim(-0.6, len(f) - 0.4)
    ax.grid(axis="y", lw=0.5, alpha=0.5)
    ax.legend(loc="upper left", fontsize=10, framealpha=0.95)
    ax.set_title(f"Dynamic factors of the three cases, Table 1 (v = {speed:g} m/s)")
    return h


# -- figure 2: factors over the hoisting speed ---------------------------------------

#: The model's series over speed: key -> (label, scenario key, factor, line style).
SPEED_SERIES = {
    "lifting": (r"lifting, load hanging: girder $\psi$", "lifting", "psi_girder",
                dict(color="#c0392b", lw=4.0)),
    "braking": (r"braking while lowering: girder $\psi$", "braking", "psi_girder",
                dict(color="#16a085", lw=4.0)),
    "liftoff_rope": (r"lift-off, speed drive: rope $\psi_{rope}$", "liftoff_speed", "psi_rope",
                     dict(color="k", lw=4.0)),
    "liftoff_girder": (r"lift-off, speed drive: girder $\psi$", "liftoff_speed", "psi_girder",
                       dict(color="k", lw=3.0, ls="--")),
    "liftoff_force_rope": (r"lift-off, force drive: rope $\psi_{rope}$", "liftoff_force", "psi_rope",
                           dict(color="0.45", lw=3.0, ls="-.")),
}
#: The factor axis of figure 2 [-].
SPEED_YLIM = (1.0, 2.8)


class SpeedFigure:
    """The handles of :func:`draw_speed`.

    Attributes
    ----------
    fig, ax
    code_lines : list of Line2D
        The codes' curves, in :data:`crane.analysis.factor.PLOTTED_CODES` order.
    model_lines, model_markers : dict of Line2D
        The model's curves and their markers at the slider speed, by :data:`SPEED_SERIES` key.
    code_markers : Line2D
        One point per plotted code at the slider speed.
    speed_line : Line2D
        The slider speed.
    title : Text
    """


def draw_speed(fig, standards, curves, slack_speed):
    """Build figure 2 of notebook 08 in ``fig`` and return its :class:`SpeedFigure`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    standards : pandas.DataFrame
        :func:`crane.analysis.factor.standards_over_speed`: the codes' factors [-] over speed [m/s].
    curves : pandas.DataFrame
        :func:`crane.analysis.factor.factors_over_speed`: the model's factors [-] over speed [m/s]
        (``<scenario>_<factor>`` columns, ``liftoff_speed_in_model``).
    slack_speed : float
        The lowest speed of the grid at which the speed-driven lift-off's rope goes slack [m/s]
        (nan: none).
    """
    import matplotlib.pyplot as plt

    h = SpeedFigure()
    h.fig = fig
    fig.subplots_adjust(left=0.075, right=0.655, bottom=0.1, top=0.93)
    ax = h.ax = fig.add_subplot()
    ylim = SPEED_YLIM
    colours = {st.EN_13001: plt.cm.Blues(np.linspace(0.45, 0.95, 4)),
               st.DIN_15018: plt.cm.Greens(np.linspace(0.45, 0.95, 4))}
    count = {st.EN_13001: 0, st.DIN_15018: 0}
    h.code_lines = []
    v = standards.index.to_numpy()
    for code, cls in PLOTTED_CODES:
        name = code_column(code, cls)
        if code in colours:
            colour = colours[code][count[code]]
            count[code] += 1
        else:
            colour = {st.FEM_1001: "#e67e22", st.CMAA_70: "#8e44ad"}[code]
        text = {st.EN_13001: f"EN 13001-2 {cls} (HD1)", st.FEM_1001: "FEM 1.001 bridge crane",
                st.CMAA_70: "CMAA 70", st.DIN_15018: f"DIN 15018-1 {cls}"}[code]
        (line,) = ax.plot(v, standards[name], color=colour, lw=2.0, label=text)
        h.code_lines.append(line)
    vs = curves.index.to_numpy()
    h.model_lines = {}
    for key, (text, scenario, quantity, style) in SPEED_SERIES.items():
        (h.model_lines[key],) = ax.plot(vs, curves[f"{scenario}_{quantity}"], label=text, **style)
    top = curves["lifting_psi_girder"].to_numpy()
    top_v = float(vs[np.argmax(top > ylim[1])])   # where lifting leaves the frame
    ax.annotate(f"lifting goes on rising:\n$\\psi$ = {top[-1]:.1f} at {vs[-1]:g} m/s",
                xy=(top_v, ylim[1]), xytext=(0.72, ylim[1] - 0.04), fontsize=10,
                color="#c0392b", va="top", arrowprops=dict(arrowstyle="->", color="#c0392b"))
    ok = curves["liftoff_speed_in_model"].to_numpy()
    end = float(vs[ok][-1])
    ax.annotate(f"speed-driven lift-off:\nrope goes slack from\n{slack_speed:.2f} m/s (outside the model)",
                xy=(end, float(curves["liftoff_speed_psi_rope"].to_numpy()[ok][-1])),
                xytext=(0.72, ylim[1] - 0.36), fontsize=10, va="top",
                arrowprops=dict(arrowstyle="->", color="k"))
    ax.axhline(DYNAMIC_COEFFICIENT_PAPER, color="#c0392b", ls=":", lw=2.0)
    ax.axvline(st.PAPER_HOISTING_SPEED, color="0.35", ls=":", lw=2.0)
    ax.text(st.PAPER_HOISTING_SPEED - 0.012, ylim[1] - 0.05, "paper: 0.14 m/s", fontsize=10,
            color="0.3", rotation=90, ha="right", va="top")
    ax.text(1.48, DYNAMIC_COEFFICIENT_PAPER - 0.01, r"paper's $\vartheta$ = 1.15", fontsize=10,
            color="#c0392b", ha="right", va="top")
    h.speed_line = ax.axvline(np.nan, color="k", lw=1.2)
    (h.code_markers,) = ax.plot([], [], "o", ms=10, mfc="white", mec="k", mew=1.8, zorder=5)
    h.model_markers = {}
    for key, (text, scenario, quantity, style) in SPEED_SERIES.items():
        (h.model_markers[key],) = ax.plot([], [], "o", ms=13, color=style["color"], mec="white",
                                          mew=1.5, zorder=6)
    ax.set(xlim=(0.0, 1.5), ylim=ylim, xlabel="Hoisting speed $v$ [m/s]",
           ylabel=r"Dynamic factor $\psi$, $\varphi_2$ [-]")
    ax.grid(True, lw=0.5, alpha=0.5)
    codes_legend = ax.legend(handles=h.code_lines, loc="upper left", bbox_to_anchor=(1.015, 1.0),
                             fontsize=9, title="design codes", title_fontsize=10, frameon=False)
    ax.add_artist(codes_legend)
    ax.legend(handles=list(h.model_lines.values()), loc="lower left", bbox_to_anchor=(1.015, 0.0),
              fontsize=9, title="this model (slider rules)", title_fontsize=10, frameon=False)
    h.title = ax.set_title("", loc="left")
    return h


def _fmt(value):
    return "outside the model" if not np.isfinite(value) else f"{value:.3f}"


def show_speed(h, speed, plotted, simulated):
    """Move ``h`` (:func:`draw_speed`) to the slider speed.

    Parameters
    ----------
    speed : float
        [m/s].
    plotted : list of float
        The plotted codes' factors at ``speed`` [-], in :data:`~crane.analysis.factor.PLOTTED_CODES` order.
    simulated : dict
        :func:`crane.analysis.factor.simulated_at_speed` at ``speed`` (scenario -> factors, nan
        outside the model).
    """
    v = speed
    h.code_markers.set_data(np.full(len(plotted), v), plotted)
    h.speed_line.set_xdata([v, v])
    for key, (_, scenario, quantity, _) in SPEED_SERIES.items():
        y = simulated[scenario][quantity]
        h.model_markers[key].set_data([v], [y])
    s = simulated
    h.title.set_text(f"v = {v:.2f} m/s:   lifting $\\psi$ = {s['lifting']['psi_girder']:.3f}   "
                     f"lift-off $\\psi_{{rope}}$ = {_fmt(s['liftoff_speed']['psi_rope'])}   "
                     f"codes {min(plotted):.2f}–{max(plotted):.2f}")


# -- figure 3: sweep maps ------------------------------------------------------------

class MapFigure:
    """The handles of :func:`draw_map`.

    Attributes
    ----------
    fig, ax, cax : the figure, the map's axes and the colour bar's
    cbar : Colorbar
    star : Line2D
        ★ at the crane's values.
    jerk_line : Line2D
        Lift-off: b2 v = m2 g (empty on the other maps).
    title : Text
    mesh : QuadMesh or None
        The map shown (array = the factor transposed, masked outside the model); None before
        the first :func:`show_map`.
    contours, highlight : ContourSet or None
        The labelled contours and the paper's 1.15 (None when it is not on the map).
    """


def draw_map(fig, where):
    """Build figure 3 of notebook 08 in ``fig`` (no map yet) and return its :class:`MapFigure`;
    ``where`` names the crane's values at the ★ ("Table 1", "the crane")."""
    from matplotlib.cm import ScalarMappable

    h = MapFigure()
    h.fig = fig
    # the top band holds the title and, under it, the legend: nothing is written on the map
    grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 0.03), wspace=0.03, left=0.085, right=0.89,
                            bottom=0.11, top=0.85)
    h.ax = fig.add_subplot(grid[0, 0])
    h.cax = fig.add_subplot(grid[0, 1])
    h.ax.set_facecolor("0.82")   # masked cells (outside the model) show this grey
    h.cbar = fig.colorbar(ScalarMappable(cmap="viridis"), cax=h.cax)
    (h.star,) = h.ax.plot([], [], "*", ms=24, color="white", mec="k", mew=1.5, zorder=6, label=where)
    (h.jerk_line,) = h.ax.plot([], [], color="#c0392b", lw=3.0, zorder=5,
                               label=r"$b_2 v = m_2 g$: load jerked off (grey: outside the model)")
    h.title = h.ax.set_title("", pad=2.6 * text_size(9) + 4.0)  # above the legend's row (show_map)
    h.mesh = h.contours = h.highlight = None
    return h


def show_map(h, spec, sweep, values, reference, jerk=None):
    """Show one map on ``h`` (:func:`draw_map`): the mesh, contours and colour bar are made anew,
    the ★, the jerk line, the labels, limits, legend and title moved.

    Parameters
    ----------
    spec : crane.analysis.factor.MapSpec
        The map (``x``, ``y`` axes as (name, low, high), ``quantity``, ``case``, ``label``).
    sweep : crane.numerics.sweeps.Sweep
        Its sweep (``x``, ``y`` grids in SI).
    values : numpy.ma.MaskedArray
        The factor [i, j] [-], masked outside the model (:func:`crane.analysis.factor.map_values`).
    reference : (float, float)
        The crane's values on the map's axes (the ★).
    jerk : (ndarray, ndarray), optional
        The line b2 v = m2 g (speed [m/s], rope length [m]) of a lift-off map; None: none.
    """
    s = sweep
    ax = h.ax
    for artist in (h.mesh, h.contours, h.highlight):
        if artist is not None:
            artist.remove()
    lo, hi = float(values.min()), float(values.max())
    h.mesh = ax.pcolormesh(s.x, s.y, values.T, shading="nearest", cmap="viridis",
                           norm=increment_norm(lo, hi), rasterized=True)
    levels = [c for c in CONTOUR_LEVELS if lo < c < hi and c != DYNAMIC_COEFFICIENT_PAPER]
    h.contours = labelled_contours(ax, s.x, s.y, values.T, levels, "%.2f", text_size(9), colors="k",
                                   linewidths=1.2)
    h.highlight = None
    if lo < DYNAMIC_COEFFICIENT_PAPER < hi:
        h.highlight = ax.contour(s.x, s.y, values.T, levels=[DYNAMIC_COEFFICIENT_PAPER], colors="white",
                                 linewidths=3.0, linestyles="--")
        ax.clabel(h.highlight, fmt="1.15 (paper)", fontsize=text_size(10), colors="white")
    h.cbar.update_normal(h.mesh)
    h.cbar.set_ticks([c for c in CONTOUR_LEVELS if lo <= c <= hi])
    h.cbar.set_ticklabels([f"{c:g}" for c in CONTOUR_LEVELS if lo <= c <= hi])
    h.cbar.set_label(QUANTITY_LABELS[spec.quantity] + r"   (colours: log of $\psi - 1$)")
    ax.set_xlabel(AXIS_LABELS[spec.x[0]])
    ax.set_ylabel(AXIS_LABELS[spec.y[0]])
    ax.set_xlim(s.x[0], s.x[-1])
    ax.set_ylim(s.y[0], s.y[-1])
    h.star.set_data([reference[0]], [reference[1]])
    if jerk is not None:
        h.jerk_line.set_data(*jerk)
    else:
        h.jerk_line.set_data([], [])
    handles = [h.star] + ([h.jerk_line] if spec.case == "liftoff" else [])
    legend = ax.get_legend()
    if legend is not None:
        legend.remove()
    size = text_size(9)
    ax.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=len(handles),
              fontsize=size, frameon=False, borderaxespad=0.3, handlelength=1.5, markerscale=0.6)
    h.title.set_text(spec.label)
