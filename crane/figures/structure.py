"""The structure figures of notebooks 01 and 02, each drawn once and moved for new values.

- :func:`draw_shape_factors` (notebook 01): the deflection shapes behind eq. (1)'s reduction
  factor, the static shape under a midspan load and the half sine, and their squares with
  κ = ∫φ² dξ (numbers from :mod:`crane.analysis.structure` and
  :func:`crane.physics.formulas.mass_reduction_factor`); drawn once, nothing moves it.
- :func:`draw_mass_reduction` / :func:`show_mass_reduction` (notebook 01): left, the girder
  frequency f1 = √(c1/m1)/2π against the reduced mass m1 of eq. (1) on log-log axes, Table 1's
  m1 and the current one marked; right, the girder deflection q1(t) at the start of lifting
  (eq. 23) for the current m1 beside Table 1's run (grey), the quasi-static F_p(t)/c1 (dotted)
  and the static deflection.
- :func:`draw_stiffness` / :func:`show_stiffness` (notebook 02): left, the three natural
  frequencies against the rope length (eqs. 2-3 through the model's eigenvalues), the current
  rope length marked, the rope-loaded extension dashed on request; right, the three mode shapes
  over (q1, q2, q3), largest entry 1.
"""
from matplotlib.lines import Line2D
import numpy as np

from crane.analysis.structure import MODE_NAMES, frequency_matching_factor, girder_frequency, shape_functions
from crane.figures.plotting import place_legend
from crane.params.units import MM
from crane.physics import formulas

#: Colours of the coordinates q1, q2, q3 (girder, load, mechanism) in the mode pictures.
COORD_COLORS = ("#2c5d9e", "#d08a2e", "#4e9a4e")
#: Where the frequency panel's legend may go, most likely first (:func:`place_legend`).
STIFFNESS_LEGEND_CORNERS = ("upper left", "upper right", "upper center")
MODE_COLORS = {"rigid": "0.45", "rope": "#d08a2e", "girder": "#2c5d9e"}
MODE_TITLES = {"rigid": "drum rigid-body mode", "rope": "rope mode (load vs. $m_3$)", "girder": "girder mode"}
#: The same, broken where a mode panel's title would run into its neighbour's.
MODE_PANEL_TITLES = {"rigid": "drum\nrigid-body mode", "rope": "rope mode\n(load vs. $m_3$)", "girder": "girder\nmode"}


class Handles:
    """The axes and artists of a drawn figure, by name (what its ``show_*`` function moves)."""


def draw_mass_reduction(fig, reference, t_end):
    """Notebook 01's figure in ``fig`` (two axes ``ax_f``, ``ax_q``); returns its handles.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure with a constrained layout (the explorers' ``live_figure(..., layout="constrained")``).
    reference : Result
        The start of lifting with the reference set (Table 1), drawn in grey; its parameters
        give c1 for the frequency line and Table 1's m1.
    t_end : float
        The plotted time [s].
    """
    h = Handles()
    p = reference.params
    h.ax_f, h.ax_q = fig.subplots(1, 2, gridspec_kw={"width_ratios": (1.0, 1.35)})
    m1_axis = np.geomspace(3.0, 3000.0, 200)
    f_axis = girder_frequency(p.c1, m1_axis)
    h.ax_f.loglog(m1_axis, f_axis, color="0.45", lw=1.5, label=r"$f_1 = \sqrt{c_1/m_1}\,/\,2\pi$, $c_1$ of Table 1")
    # room above the falling line for the legend (upper right), in the notebook and the lecture's text
    h.ax_f.set_ylim(f_axis.min() / 1.3, f_axis.max() * 8.0)
    h.ax_f.plot([p.m1], [girder_frequency(p.c1, p.m1)], "o", mfc="white", mec="0.3", ms=8,
                label=f"Table 1: $m_1$ = {p.m1:g} kg")
    (h.marker,) = h.ax_f.plot([], [], "o", color="#c0392b", ms=8, label="current $m_1$")
    h.ax_f.set_xlabel("Reduced mass $m_1$ [kg]")
    h.ax_f.set_ylabel("Girder frequency $f_1$ [Hz]")
    h.ax_f.grid(alpha=0.3, which="both")
    h.ax_f.legend(fontsize=8.5, loc="upper right")

    t = reference.t
    h.ax_q.plot(t, reference.x[0] * MM, color="0.6", lw=1.5, label=f"Table 1 ($m_1$ = {p.m1:g} kg)")
    quasi = formulas.drive_force(t, p.Q, p.F_din, p.T) / p.c1  # eq. (5) over c1: no inertia
    h.ax_q.plot(t, quasi * MM, color="0.3", lw=1.0, ls=":", label=r"quasi-static $F_p(t)/c_1$")
    h.ax_q.axhline(p.q1_static * MM, color="0.5", ls="--", lw=1.0, label="static $q_{1st}$")
    (h.line,) = h.ax_q.plot([], [], color="#2c5d9e", lw=2.0, label="current $m_1$")
    h.ax_q.set_xlim(0.0, t_end)
    h.ax_q.set_xlabel("Time $t$ [s]")
    h.ax_q.set_ylabel("Girder deflection $q_1$ [mm]")
    h.ax_q.grid(alpha=0.3)
    # under the figure, never on the curves: a heavy m1 swings over the whole panel
    fig.legend(*h.ax_q.get_legend_handles_labels(), loc="outside lower right", ncols=4, fontsize=8.5)
    return h


def show_mass_reduction(h, result):
    """Move ``h`` (:func:`draw_mass_reduction`) to ``result``, a start of lifting with the current m1."""
    p, s = result.params, result.summary
    f1 = float(girder_frequency(p.c1, p.m1))
    h.marker.set_data([p.m1], [f1])
    h.line.set_data(result.t, result.x[0] * MM)
    lines = [np.asarray(line.get_ydata()) for line in h.ax_q.get_lines() if len(line.get_ydata())]
    lo, hi = min(y.min() for y in lines), max(y.max() for y in lines)
    h.ax_q.set_ylim(lo - 0.05 * (hi - lo), hi + 0.08 * (hi - lo))
    h.ax_q.set_title(f"Start of lifting, paper's model (eq. 23)\n$m_1$ = {p.m1:.1f} kg, "
                     f"$f_1$ = {f1:.2f} Hz, $\\psi$ = {s.psi_girder:.3f}", fontsize=10)


def draw_stiffness(fig, lengths, rope_length):
    """Notebook 02's figure in ``fig`` (``ax_f`` and three mode panels ``ax_modes``); returns its
    handles. ``lengths`` [m] is the frequency plot's rope-length axis, ``rope_length`` [m] the
    marked one."""
    h = Handles()
    grid = fig.add_gridspec(1, 4, width_ratios=(2.1, 1.0, 1.0, 1.0))
    h.ax_f = fig.add_subplot(grid[0, 0])
    h.ax_modes = [fig.add_subplot(grid[0, k + 1]) for k in range(3)]
    h.lengths = np.asarray(lengths, float)
    h.lines, h.markers, h.ext_lines = {}, {}, {}
    for name in ("girder", "rope", "rigid"):
        (h.lines[name],) = h.ax_f.plot([], [], color=MODE_COLORS[name], lw=2.0,
                                       label=MODE_TITLES[name].replace(" (load vs. $m_3$)", ""))
        (h.markers[name],) = h.ax_f.plot([], [], "o", color=MODE_COLORS[name], ms=7)
        (h.ext_lines[name],) = h.ax_f.plot([], [], color=MODE_COLORS[name], lw=1.3, ls="--", visible=False)
    h.cursor = h.ax_f.axvline(rope_length, color="0.3", lw=1.0, ls=":")
    h.ax_f.set_xlim(h.lengths[0], h.lengths[-1])
    h.ax_f.set_xlabel("Rope length $l$ [m]")
    h.ax_f.set_ylabel("Natural frequency $f$ [Hz]")
    h.ax_f.grid(alpha=0.3)
    handles = [h.lines[n] for n in ("girder", "rope", "rigid")]
    handles.append(Line2D([], [], color="0.3", lw=1.3, ls="--", label="rope-loaded extension"))
    h.ax_f.legend(handles=handles, fontsize=8.5, loc=STIFFNESS_LEGEND_CORNERS[0])
    h.bars = {}
    for ax, name in zip(h.ax_modes, MODE_NAMES):
        h.bars[name] = ax.bar([0, 1, 2], [0.0, 0.0, 0.0], color=COORD_COLORS, width=0.6)
        ax.axhline(0.0, color="0.3", lw=0.8)
        ax.set_xticks([0, 1, 2], ["$q_1$", "$q_2$", "$q_3$"])
        ax.set_ylim(-1.15, 1.15)
        ax.set_xlabel("Coordinate")
        ax.grid(alpha=0.3, axis="y")
    h.ax_modes[0].set_ylabel("Mode shape (largest = 1) [-]")
    for ax in h.ax_modes[1:]:
        ax.tick_params(labelleft=False)
    return h


def show_stiffness(h, table, modes, rope_length, title, extension=None):
    """Move ``h`` (:func:`draw_stiffness`) to new frequencies.

    Parameters
    ----------
    table : pandas.DataFrame
        Columns ``<mode>_Hz`` over ``h.lengths`` (:func:`crane.analysis.structure.frequencies_vs_rope_length`).
    modes : dict
        {mode: (f [Hz], shape over q1, q2, q3)} at ``rope_length``
        (:func:`crane.analysis.structure.mode_frequencies`).
    rope_length : float
        [m]
    title : str
        The frequency panel's title (the current L, I, d, l).
    extension : pandas.DataFrame, optional
        The rope-loaded extension's table, drawn dashed; None hides it.
    """
    show_ext = extension is not None
    for name in MODE_NAMES:
        h.lines[name].set_data(h.lengths, table[f"{name}_Hz"].to_numpy())
        h.markers[name].set_data([rope_length], [modes[name][0]])
        h.ext_lines[name].set_visible(show_ext)
        if show_ext:
            h.ext_lines[name].set_data(h.lengths, extension[f"{name}_Hz"].to_numpy())
    h.cursor.set_xdata([rope_length, rope_length])
    h.ax_f.set_title(title, fontsize=9.5, pad=9)
    top = max(float(table.to_numpy().max()), float(extension.to_numpy().max()) if show_ext else 0.0)
    h.ax_f.set_ylim(-0.03 * top, 1.6 * top)  # the top band is the legend's
    place_legend(h.ax_f, STIFFNESS_LEGEND_CORNERS)
    for ax, name in zip(h.ax_modes, MODE_NAMES):
        f, phi = modes[name]
        for bar, value in zip(h.bars[name], phi):
            bar.set_height(value)
        ax.set_title(f"{MODE_PANEL_TITLES[name]}\n$f$ = {f:.2f} Hz", fontsize=9.5)


def draw_shape_factors(ax_shape, ax_square):
    """Draw both shapes and their squares with κ = ∫φ² dξ; returns the artists.

    The area under φ² is the share of the beam's mass that, moving with the
    midspan deflection q, carries the same kinetic energy:
    E_k = ½ (κ m_nk) q̇² (see :func:`crane.physics.formulas.mass_reduction_factor`).

    Parameters
    ----------
    ax_shape, ax_square : matplotlib Axes
        For φ(x/L) and for φ²(x/L).
    """
    xi, static, sine = shape_functions()
    made = []
    kappas = {"static": formulas.mass_reduction_factor("static"),
              "sine": formulas.mass_reduction_factor("sine")}
    styles = {"static": dict(color="#2c5d9e", label="static shape under a midspan load"),
              "sine": dict(color="#c0392b", ls="--", label=r"half sine $\sin(\pi x/L)$")}
    for key, phi in (("static", static), ("sine", sine)):
        made += ax_shape.plot(xi, phi, lw=2.0, **styles[key])
        label = f"{styles[key]['label']}: $\\kappa$ = {kappas[key]:.4f}"
        made += ax_square.plot(xi, phi**2, lw=2.0, **{**styles[key], "label": label})
        made.append(ax_square.fill_between(xi, phi**2, color=styles[key]["color"], alpha=0.12))
    made.append(ax_shape.annotate("trolley at midspan:\nfactor 1", xy=(0.5, 1.0), xytext=(0.6, 0.55),
                                  arrowprops=dict(arrowstyle="->", color="0.3"), fontsize=9))
    for ax in (ax_shape, ax_square):
        ax.set_xlabel("Position along the span $x/L$ [-]")
        ax.set_xlim(0.0, 1.0)
        ax.set_ylim(0.0, 1.55)
        ax.grid(alpha=0.3)
    ax_shape.set_ylabel(r"Deflection shape $\varphi = w/q$ [-]")
    ax_square.set_ylabel(r"$\varphi^2$ [-] (area $=\kappa$)")
    ax_shape.legend(loc="upper center", fontsize=8.5)
    ax_square.legend(loc="upper center", fontsize=8.5, title_fontsize=8.5,
                     title=f"eq. (1): 0.493; exact frequency: 48/$\\pi^4$ = {frequency_matching_factor():.4f}")
    return made

