"""Explorers of notebook 08: the dynamic factor of the model beside the standards'.

The lecturer's notebook (served by Voila, ``scripts/lecture.sh``). Three live
figures, each with one message, large fonts and few controls:

- :class:`FactorBars`: ψ of the three cases on one chart: lifting with the load
  hanging and braking while lowering (the paper's model, eqs. 23 and 27), and
  lift-off from the ground with a speed and a force drive (the rope-loaded
  extension, :mod:`crane.physics.liftoff`), each as the girder factor
  ψ = q1,max/q1st and the rope factor ψ_rope = S_max/(m2 g).
- :class:`SpeedExplorer`: the codes' hoisting factors over the hoisting speed
  (EN 13001-2 HC1-HC4 under HD1, FEM 1.001 bridge cranes, CMAA 70, DIN 15018-1
  H1-H4; :mod:`crane.analysis.standards`) with the model's factors over the same speeds
  (the slider rules of :meth:`CraneParameters.varied`); a speed slider moves a
  marker on every curve and a readout of every code's factor at that speed.
- :class:`MapExplorer`: the sweep maps of :mod:`crane.numerics.sweeps` (T × load for
  lifting, t_k × speed for braking, speed × rope length for lift-off), one
  chosen with a dropdown.

What they show is computed in :mod:`crane.analysis.factor` (factors over
speed, the numbers of the paper's claim, the tables, the maps); here are the
figures and the large HTML tables of the lecture page (:func:`show_table`).
"""
import math
import time

import numpy as np
import pandas as pd

from crane.analysis import standards as st
from crane.analysis.factor import (MAP_POINTS, MAPS, PLOTTED_CODES, SCENARIOS, SPEED_GRID, STANDARDS_GRID,
                                   case_factors, code_column, factor_map, factors_over_speed, liftoff_jerk_speed,
                                   map_values, simulated_at_speed, standards_over_speed)
from crane.analysis.stress import DYNAMIC_COEFFICIENT_PAPER
from crane.figures.plotting import label, labelled_contours, live_figure, text_size
from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError
from crane.params.parameters import SLIDERS, CraneParameters
from crane.physics.liftoff import rope_factor_rigid_girder
from crane.notebook.widgets import LiveFigure, SliderSpec, make_slider

#: The hoisting-speed slider: the standards' range 0-1.5 m/s (the model needs v > 0).
SPEED_SLIDER = SliderSpec("hoisting speed v", "m/s", 0.02, 1.5, 0.01)


# -- tables of the lecture page --------------------------------------------------------

def table_html(frame, font="125%", index=False, digits=3):
    """A DataFrame as HTML with large text, no truncation, floats to ``digits`` decimals."""
    with pd.option_context("display.max_colwidth", None):
        body = frame.to_html(index=index, border=0, escape=True, float_format=lambda x: f"{x:.{digits}f}")
    return f"<div style='font-size:{font}; line-height:1.35'>{body}</div>"


def show_table(frame, font="125%", index=False, digits=3):
    """Display a DataFrame in a notebook as large HTML (returns an IPython HTML object)."""
    from IPython.display import HTML

    return HTML(table_html(frame, font=font, index=index, digits=digits))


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


# -- figures -------------------------------------------------------------------------

def _cell(text, bold=False, align="left", color=None):
    style = f"padding:0.1em 0.9em 0.1em 0; text-align:{align}"
    if color:
        style += f"; color:{color}"
    inner = f"<b>{text}</b>" if bold else text
    return f"<td style='{style}'>{inner}</td>"


def big_table(rows, header=None, font="135%"):
    """HTML table with large text for the readouts: rows of cell texts."""
    head = ""
    if header:
        head = "<tr>" + "".join(f"<th style='text-align:left; padding-right:0.9em'>{h}</th>" for h in header) + "</tr>"
    body = "".join("<tr>" + "".join(rows_i) + "</tr>" for rows_i in rows)
    return f"<table style='font-size:{font}; border-collapse:collapse'>{head}{body}</table>"


class LectureFigure(LiveFigure):
    """A LiveFigure of notebook 08; on the lecture page its text is raised to
    :data:`crane.figures.plotting.LECTURE_MIN_TEXT_PT` (:func:`crane.figures.plotting.lecture_text`)."""

    def update(self):
        self._update()

    def _update(self):  # pragma: no cover - abstract
        raise NotImplementedError


class FactorBars(LectureFigure):
    """ψ of the four scenarios on one bar chart (notebook 08, figure 1).

    For each of lifting (load hanging), braking while lowering (both the
    paper's model) and lift-off with a speed and a force drive (rope-loaded
    extension): the girder factor ψ = q1,max/q1st and the rope factor
    ψ_rope = S_max/(m2 g), with the paper's ϑ = 1.15 and the closed form of a
    speed-driven lift-off with a rigid girder and an undamped rope (1.714) for
    comparison. No sliders; the export bar writes the figure and the table of
    factors.

    Attributes
    ----------
    factors : pandas.DataFrame
        :func:`case_factors` of the parameter set.
    girder_bars, rope_bars : BarContainer
        Bar heights are ψ − 1 on a base of 1.
    """

    case = "factors"

    def __init__(self, params=None, figsize=(8.8, 4.6)):
        self.base = params or CraneParameters.from_table1()
        self.factors = case_factors(self.base)
        fig = live_figure(figsize=figsize, margins=dict(left=0.08, right=0.98, bottom=0.2, top=0.9))
        self._build(fig)
        super().__init__({}, fig)
        self.update()

    def _build(self, fig):
        ax = self.ax = fig.add_subplot()
        f = self.factors
        x = np.arange(len(f))
        w = 0.36
        self.girder_bars = ax.bar(x - w / 2, f["psi_girder"] - 1.0, w, bottom=1.0, color="#2c5d9e",
                                  label=r"girder $\psi = q_{1,max}/q_{1st}$")
        self.rope_bars = ax.bar(x + w / 2, f["psi_rope"] - 1.0, w, bottom=1.0, color="#e08a1e",
                                label=r"rope $\psi_{rope} = S_{max}/(m_2 g)$")
        for bars, values in ((self.girder_bars, f["psi_girder"]), (self.rope_bars, f["psi_rope"])):
            for bar, value in zip(bars, values):
                ax.text(bar.get_x() + bar.get_width() / 2, value + 0.012, f"{value:.3f}", ha="center",
                        va="bottom", fontsize=12, weight="bold")
        ax.axhline(DYNAMIC_COEFFICIENT_PAPER, color="#c0392b", ls="--", lw=2.2,
                   label=r"paper's $\vartheta = 1.15$ (standards)")
        k = list(f.index).index("liftoff_speed")
        closed = rope_factor_rigid_girder(self.base)
        ax.plot([k + w / 2], [closed], "D", color="k", ms=10,
                label=f"rigid girder, no damping: $1 + (v/g)\\sqrt{{c_{{ue}}/m_2}}$ = {closed:.3f}")
        ax.set_xticks(x, [SCENARIOS[key][3] for key in f.index])
        ax.set_ylabel(label("psi"))
        ax.set_ylim(1.0, 1.9)
        ax.set_xlim(-0.6, len(f) - 0.4)
        ax.grid(axis="y", lw=0.5, alpha=0.5)
        ax.legend(loc="upper left", fontsize=10, framealpha=0.95)
        ax.set_title(f"Dynamic factors of the three cases, Table 1 (v = {self.base.v_diz:g} m/s)")

    def _update(self):
        f = self.factors
        rows = []
        for key, r in f.iterrows():
            t_lo = "–" if not np.isfinite(r["t_liftoff_s"]) else f"{r['t_liftoff_s'] * 1e3:.1f} ms"
            rows.append([_cell(r["label"]), _cell(r["model"]), _cell(f"{r['psi_girder']:.3f}", True, "right"),
                         _cell(f"{r['psi_rope']:.3f}", True, "right"), _cell(f"{r['t_peak_s'] * 1e3:.1f} ms", align="right"),
                         _cell(t_lo, align="right")])
        self.readout.value = big_table(rows, header=["case", "model", "girder ψ", "rope ψ<sub>rope</sub>",
                                                     "girder peak at", "lift-off at"], font="120%")

    def describe(self):
        """(case, {}, parameters, the table of factors) for the export bar."""
        return self.case, {}, self.base.as_dict(), self.factors


class SpeedExplorer(LectureFigure):
    """The codes' hoisting factors and the model's factors over the hoisting speed.

    Curves (computed once): EN 13001-2 φ2 for HC1-HC4 under HD1, FEM 1.001
    ψ for bridge cranes, CMAA 70 1 + HLF, DIN 15018-1 ψ for H1-H4
    (:func:`standards_over_speed`); the model's girder ψ for lifting (load
    hanging) and braking (paper's model), and ψ_girder and ψ_rope for a
    speed-driven lift-off (rope-loaded), all with the slider rules over speed
    (:func:`factors_over_speed`), cut where the model does not apply. The
    slider ``speed`` [m/s] moves ``code_markers`` (one point per plotted code,
    in :data:`PLOTTED_CODES` order) and ``model_markers`` (dict by series,
    values from single solves, :func:`simulated_at_speed`); the readout lists
    every code's factor at that speed (:func:`crane.analysis.standards.dynamic_factors`).

    Attributes
    ----------
    standards, curves : pandas.DataFrame
        The codes' and the model's curves over speed.
    codes : pandas.DataFrame
        ``dynamic_factors`` at the slider speed.
    simulated : dict
        :func:`simulated_at_speed` at the slider speed.
    """

    case = "factor_over_speed"
    #: The model's series: (label, scenario key, factor, style).
    SERIES = {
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
    YLIM = (1.0, 2.8)

    def __init__(self, params=None, speed=None, figsize=(8.8, 5.0)):
        self.base = params or CraneParameters.from_table1()
        self.rows = st.load_standards()
        self.standards = standards_over_speed(STANDARDS_GRID)
        self.curves = factors_over_speed(self.base, SPEED_GRID)
        import ipywidgets as W

        slider = make_slider("speed", self.base.v_diz if speed is None else speed, spec=SPEED_SLIDER,
                             layout=W.Layout(width="48em"), style={"description_width": "12em"})
        fig = live_figure(figsize=figsize, margins=dict(left=0.075, right=0.655, bottom=0.1, top=0.93))
        self._build(fig)
        super().__init__({"speed": slider}, fig)
        self.update()

    @property
    def speed(self):
        """Slider speed [m/s]."""
        return float(self.sliders["speed"].value)

    def _build(self, fig):
        import matplotlib.pyplot as plt

        ax = self.ax = fig.add_subplot()
        colours = {st.EN_13001: plt.cm.Blues(np.linspace(0.45, 0.95, 4)),
                   st.DIN_15018: plt.cm.Greens(np.linspace(0.45, 0.95, 4))}
        count = {st.EN_13001: 0, st.DIN_15018: 0}
        self.code_lines = []
        v = self.standards.index.to_numpy()
        for code, cls in PLOTTED_CODES:
            name = code_column(code, cls)
            if code in colours:
                colour = colours[code][count[code]]
                count[code] += 1
            else:
                colour = {st.FEM_1001: "#e67e22", st.CMAA_70: "#8e44ad"}[code]
            text = {st.EN_13001: f"EN 13001-2 {cls} (HD1)", st.FEM_1001: "FEM 1.001 bridge crane",
                    st.CMAA_70: "CMAA 70", st.DIN_15018: f"DIN 15018-1 {cls}"}[code]
            (line,) = ax.plot(v, self.standards[name], color=colour, lw=2.0, label=text)
            self.code_lines.append(line)
        vs = self.curves.index.to_numpy()
        self.model_lines = {}
        for key, (text, scenario, quantity, style) in self.SERIES.items():
            (self.model_lines[key],) = ax.plot(vs, self.curves[f"{scenario}_{quantity}"], label=text, **style)
        top = self.curves["lifting_psi_girder"].to_numpy()
        top_v = float(vs[np.argmax(top > self.YLIM[1])])   # where lifting leaves the frame
        ax.annotate(f"lifting goes on rising:\n$\\psi$ = {top[-1]:.1f} at {vs[-1]:g} m/s",
                    xy=(top_v, self.YLIM[1]), xytext=(0.72, self.YLIM[1] - 0.04), fontsize=10,
                    color="#c0392b", va="top", arrowprops=dict(arrowstyle="->", color="#c0392b"))
        ok = self.curves["liftoff_speed_in_model"].to_numpy()
        end = float(vs[ok][-1])
        self.slack_speed = float(vs[~ok & (vs > end)][0]) if (~ok & (vs > end)).any() else math.nan
        ax.annotate(f"speed-driven lift-off:\nrope goes slack from\n{self.slack_speed:.2f} m/s (outside the model)",
                    xy=(end, float(self.curves["liftoff_speed_psi_rope"].to_numpy()[ok][-1])),
                    xytext=(0.72, self.YLIM[1] - 0.36), fontsize=10, va="top",
                    arrowprops=dict(arrowstyle="->", color="k"))
        ax.axhline(DYNAMIC_COEFFICIENT_PAPER, color="#c0392b", ls=":", lw=2.0)
        ax.axvline(st.PAPER_HOISTING_SPEED, color="0.35", ls=":", lw=2.0)
        ax.text(st.PAPER_HOISTING_SPEED - 0.012, self.YLIM[1] - 0.05, "paper: 0.14 m/s", fontsize=10,
                color="0.3", rotation=90, ha="right", va="top")
        ax.text(1.48, DYNAMIC_COEFFICIENT_PAPER - 0.01, r"paper's $\vartheta$ = 1.15", fontsize=10,
                color="#c0392b", ha="right", va="top")
        self.speed_line = ax.axvline(np.nan, color="k", lw=1.2)
        (self.code_markers,) = ax.plot([], [], "o", ms=10, mfc="white", mec="k", mew=1.8, zorder=5)
        self.model_markers = {}
        for key, (text, scenario, quantity, style) in self.SERIES.items():
            (self.model_markers[key],) = ax.plot([], [], "o", ms=13, color=style["color"], mec="white",
                                                 mew=1.5, zorder=6)
        ax.set(xlim=(0.0, 1.5), ylim=self.YLIM, xlabel="Hoisting speed $v$ [m/s]",
               ylabel=r"Dynamic factor $\psi$, $\varphi_2$ [-]")
        ax.grid(True, lw=0.5, alpha=0.5)
        codes_legend = ax.legend(handles=self.code_lines, loc="upper left", bbox_to_anchor=(1.015, 1.0),
                                 fontsize=9, title="design codes", title_fontsize=10, frameon=False)
        ax.add_artist(codes_legend)
        ax.legend(handles=list(self.model_lines.values()), loc="lower left", bbox_to_anchor=(1.015, 0.0),
                  fontsize=9, title="this model (slider rules)", title_fontsize=10, frameon=False)
        self.title = ax.set_title("", loc="left")

    def _update(self):
        v = self.speed
        self.codes = st.dynamic_factors(v, rows=self.rows)
        self.simulated = simulated_at_speed(self.base, v)
        plotted = [float(self.codes.loc[(self.codes["code"] == c) & (self.codes["class"] == k), "factor"].item())
                   for c, k in PLOTTED_CODES]
        self.code_markers.set_data(np.full(len(plotted), v), plotted)
        self.speed_line.set_xdata([v, v])
        for key, (_, scenario, quantity, _) in self.SERIES.items():
            y = self.simulated[scenario][quantity]
            self.model_markers[key].set_data([v], [y])
        s = self.simulated
        self.title.set_text(f"v = {v:.2f} m/s:   lifting $\\psi$ = {s['lifting']['psi_girder']:.3f}   "
                            f"lift-off $\\psi_{{rope}}$ = {_fmt(s['liftoff_speed']['psi_rope'])}   "
                            f"codes {min(plotted):.2f}–{max(plotted):.2f}")
        self.readout.value = self.readout_html()

    def readout_html(self):
        """Two big tables: every code's factor at v, and the model's factors at v."""
        v = self.speed
        code_rows = [[_cell(r["code"]), _cell(r["class"]), _cell(f"{r['factor']:.3f}", True, "right")]
                     for _, r in self.codes.iterrows()]
        codes = big_table(code_rows, header=["code", "class", "factor"], font="125%")
        status = {"jerk": f"outside the model: b<sub>2</sub>v ≥ m<sub>2</sub>g, the load is jerked off at t = 0 "
                          f"(v ≥ {liftoff_jerk_speed(self.base):.3f} m/s)",
                  "slack": "outside the model: the rope would go slack (S &lt; 0)"}
        model_rows = []
        for key, text in (("lifting", "lifting, load hanging (paper)"), ("braking", "braking while lowering (paper)"),
                          ("liftoff_speed", "lift-off, speed drive (rope-loaded)"),
                          ("liftoff_force", "lift-off, force drive (rope-loaded)")):
            f = self.simulated[key]
            if f["status"] == "ok":
                model_rows.append([_cell(text), _cell(f"{f['psi_girder']:.3f}", True, "right"),
                                   _cell(f"{f['psi_rope']:.3f}", True, "right")])
            else:
                model_rows.append([_cell(text), f"<td colspan=2 style='color:#c0392b'>{status[f['status']]}</td>"])
        model = big_table(model_rows, header=["this model", "girder ψ", "rope ψ<sub>rope</sub>"], font="125%")
        head = (f"<div style='font-size:190%; font-weight:bold; margin-bottom:0.2em'>v = {v:.2f} m/s "
                f"<span style='font-size:60%; font-weight:normal'>(EN 13001-2: drive class HD1, v<sub>h</sub> = v; "
                f"codes: secondary transcriptions)</span></div>")
        return (f"{head}<div style='display:flex; gap:3em; align-items:flex-start'>"
                f"<div>{codes}</div><div>{model}</div></div>")

    def describe(self):
        """(case, slider values, parameters at v, the curves over speed) for the export bar."""
        q = self.base.varied(speed=self.speed)
        frame = self.standards.join(self.curves, how="outer")
        params = {**q.as_dict(), "drive_class": "HD1"}
        return self.case, self.slider_values(), params, frame


def _fmt(value):
    return "outside the model" if not np.isfinite(value) else f"{value:.3f}"


class MapExplorer(LectureFigure):
    """A sweep map of ψ over two sliders, chosen with a dropdown (notebook 08, figure 3).

    Maps (:data:`MAPS`): lifting T × load, braking t_k × speed (girder ψ,
    paper's model) and a speed-driven lift-off over speed × rope length (rope
    ψ_rope or girder ψ, rope-loaded). Each is one
    :func:`crane.numerics.sweeps.sweep` of 50 × 50 scenarios drawn with ``pcolormesh``
    (``mesh``, array = ψ transposed, masked outside the model), labelled
    contour lines, the paper's 1.15 in white, ★ at Table 1, and for lift-off
    the boundary b2 v = m2 g beyond which the speed drive jerks the load off.

    Parameters
    ----------
    params : CraneParameters, optional
    map : str
        Initial key of :data:`MAPS`.
    n : int
        Points per axis.
    cache : bool
        Keep the sweeps computed so far (switching back is then instant).

    Attributes
    ----------
    choice : ipywidgets.Dropdown
    sweep : Sweep
        Of the current map.
    values : numpy.ma.MaskedArray
        The plotted factor [i, j] (= ``sweep.<quantity>``, masked).
    compute_ms : float
        Time of the last sweep [ms] (0 when it came from the cache).
    """

    case = "map"

    def __init__(self, params=None, map="lifting", n=MAP_POINTS, cache=True, figsize=(8.8, 5.0)):
        import ipywidgets as W

        if map not in MAPS:
            raise CraneInputError(f"unknown map {map!r}; valid: {', '.join(MAPS)}")
        self.base = params or CraneParameters.from_table1()
        self.n, self.cache = n, cache
        self._sweeps = {}
        self.choice = W.Dropdown(options=[(spec.label, key) for key, spec in MAPS.items()], value=map,
                                 description="map", style={"description_width": "4em"},
                                 layout=W.Layout(width="44em"))
        self.mesh = self.contours = self.highlight = None
        fig = live_figure(figsize=figsize)
        self._build(fig)
        super().__init__({}, fig, controls=(self.choice,))
        self.update()

    def _build(self, fig):
        from matplotlib.cm import ScalarMappable

        grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 0.03), wspace=0.03, left=0.085, right=0.89,
                                bottom=0.11, top=0.92)
        self.ax = fig.add_subplot(grid[0, 0])
        self.cax = fig.add_subplot(grid[0, 1])
        self.ax.set_facecolor("0.82")   # masked cells (outside the model) show this grey
        self.cbar = fig.colorbar(ScalarMappable(cmap="viridis"), cax=self.cax)
        (self.star,) = self.ax.plot([], [], "*", ms=24, color="white", mec="k", mew=1.5, zorder=6,
                                    label="Table 1")
        (self.jerk_line,) = self.ax.plot([], [], color="#c0392b", lw=3.0, zorder=5,
                                         label=r"$b_2 v = m_2 g$: load jerked off (grey: outside the model)")
        self.title = self.ax.set_title("")

    def compute(self, key):
        """(spec, sweep, compute time [ms]) of a map, from the cache if allowed."""
        if self.cache and key in self._sweeps:
            spec, s = self._sweeps[key]
            return spec, s, 0.0
        start = time.perf_counter()
        spec, s = factor_map(self.base, key, self.n)
        ms = 1e3 * (time.perf_counter() - start)
        if self.cache:
            self._sweeps[key] = (spec, s)
        return spec, s, ms

    def _update(self):
        key = self.choice.value
        self.spec, self.sweep, self.compute_ms = spec, s, _ = self.compute(key)
        self.values = values = map_values(s, spec.quantity)
        ax = self.ax
        for artist in (self.mesh, self.contours, self.highlight):
            if artist is not None:
                artist.remove()
        lo, hi = float(values.min()), float(values.max())
        self.mesh = ax.pcolormesh(s.x, s.y, values.T, shading="nearest", cmap="viridis",
                                  norm=increment_norm(lo, hi), rasterized=True)
        levels = [c for c in CONTOUR_LEVELS if lo < c < hi and c != DYNAMIC_COEFFICIENT_PAPER]
        self.contours = labelled_contours(ax, s.x, s.y, values.T, levels, "%.2f", text_size(9), colors="k",
                                          linewidths=1.2)
        self.highlight = None
        if lo < DYNAMIC_COEFFICIENT_PAPER < hi:
            self.highlight = ax.contour(s.x, s.y, values.T, levels=[DYNAMIC_COEFFICIENT_PAPER], colors="white",
                                        linewidths=3.0, linestyles="--")
            ax.clabel(self.highlight, fmt="1.15 (paper)", fontsize=text_size(10), colors="white")
        self.cbar.update_normal(self.mesh)
        self.cbar.set_ticks([c for c in CONTOUR_LEVELS if lo <= c <= hi])
        self.cbar.set_ticklabels([f"{c:g}" for c in CONTOUR_LEVELS if lo <= c <= hi])
        self.cbar.set_label(QUANTITY_LABELS[spec.quantity] + r"   (colours: log of $\psi - 1$)")
        ax.set_xlabel(AXIS_LABELS[spec.x[0]])
        ax.set_ylabel(AXIS_LABELS[spec.y[0]])
        ax.set_xlim(s.x[0], s.x[-1])
        ax.set_ylim(s.y[0], s.y[-1])
        p = self.base
        ref = (getattr(p, SLIDERS[spec.x[0]].field), getattr(p, SLIDERS[spec.y[0]].field))
        self.star.set_data([ref[0]], [ref[1]])
        if spec.case == "liftoff" and spec.drive == "speed":
            # b2 ∝ 1/l (slider rule), so b2 v = m2 g on v = m2 g l / (b2,ref l_ref)
            l = np.linspace(spec.y[1], spec.y[2], 200)
            self.jerk_line.set_data(p.m2 * p.g * l / (p.b2 * p.l), l)
        else:
            self.jerk_line.set_data([], [])
        handles = [self.star] + ([self.jerk_line] if spec.case == "liftoff" else [])
        legend = ax.get_legend()
        if legend is not None:
            legend.remove()
        ax.legend(handles=handles, loc="upper right", fontsize=text_size(9), framealpha=0.9)
        self.title.set_text(spec.label)
        self.reference_factor = self.table1_factor()
        self.readout.value = self.readout_html()

    def table1_factor(self):
        """The map's factor at Table 1 (★), from one solve."""
        spec = self.spec
        if spec.case == "liftoff":
            r = solve(self.base, "liftoff", liftoff={"drive": spec.drive})
        else:
            r = solve(self.base, spec.case, variant=spec.variant)
        return getattr(r.summary, spec.quantity)

    def readout_html(self):
        s, v = self.sweep, self.values
        i, j = np.unravel_index(int(np.ma.argmax(v)), v.shape)
        above = float(np.ma.mean(v > DYNAMIC_COEFFICIENT_PAPER)) * 100
        outside = int(np.ma.count_masked(v))
        name = "ψ<sub>rope</sub>" if self.spec.quantity == "psi_rope" else "ψ"
        unit = {"T": "s", "t_k": "s", "load": "kg", "speed": "m/s", "rope_length": "m"}
        took = "from the cache" if self.compute_ms == 0.0 else f"computed in {self.compute_ms:.0f} ms"
        rows = [
            [_cell("at Table 1 (★)"), _cell(f"{name} = {self.reference_factor:.3f}", True)],
            [_cell("range on the map"), _cell(f"{float(v.min()):.3f} – {float(v.max()):.3f}", True)],
            [_cell("largest at"), _cell(f"{s.x_name} = {s.x[i]:.3g} {unit[s.x_name]}, "
                                        f"{s.y_name} = {s.y[j]:.3g} {unit[s.y_name]}")],
            [_cell("share of the map above 1.15"), _cell(f"{above:.0f} %", True)],
            [_cell("grid"), _cell(f"{s.x.size} × {s.y.size} scenarios, {took}"
                                  + (f"; {outside} outside the model (grey)" if outside else ""))],
        ]
        return big_table(rows, font="135%")

    def describe(self):
        """(case, {}, parameters and map, the sweep as a long table) for the export bar."""
        spec = self.spec
        params = {**self.base.as_dict(), "map": self.choice.value, "sweep_case": spec.case,
                  "variant": spec.variant, "quantity": spec.quantity,
                  "x": f"{spec.x[0]} {spec.x[1]:g}..{spec.x[2]:g}", "y": f"{spec.y[0]} {spec.y[1]:g}..{spec.y[2]:g}",
                  "points": self.n}
        if spec.case == "liftoff":
            params["drive"] = spec.drive
        return f"map_{self.choice.value}", {}, params, self.sweep.frame()
