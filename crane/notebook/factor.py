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
speed, the numbers of the paper's claim, the tables, the maps); the figures are
drawn by :mod:`crane.figures.factor` (``draw_bars``; ``draw_speed`` and
``show_speed``; ``draw_map`` and ``show_map``); here are the sliders, the
dropdown, the readouts and the large HTML tables of the lecture page
(:func:`show_table`).
"""
import math
import time

import numpy as np
import pandas as pd

from crane.analysis import standards as st
from crane.analysis.factor import (MAP_POINTS, MAPS, PLOTTED_CODES, SPEED_GRID, STANDARDS_GRID, case_factors,
                                   factor_map, factors_over_speed, liftoff_jerk_speed, map_values,
                                   simulated_at_speed, standards_over_speed)
from crane.analysis.stress import DYNAMIC_COEFFICIENT_PAPER
from crane.figures.factor import SPEED_SERIES, SPEED_YLIM, draw_bars, draw_map, draw_speed, show_map, show_speed
# the maps' styles, also where this module had them (notebook 08's readers, the tests)
from crane.figures.factor import AXIS_LABELS, CONTOUR_LEVELS, QUANTITY_LABELS, increment_norm  # noqa: F401
from crane.figures.plotting import live_figure
from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError
from crane.params.parameters import RANGES, SLIDERS, CraneParameters
from crane.params.sliders import SLIDER_REGISTRY
from crane.physics.liftoff import rope_factor_rigid_girder
from crane.notebook.widgets import LiveFigure, make_slider

#: The hoisting-speed slider: the standards' range 0-1.5 m/s (the model needs v > 0).
#: The speed slider of :class:`SpeedExplorer`, made for Table 1's 0.14 m/s; for another crane it
#: follows its speed (:meth:`crane.params.parameters.Slider.around`).
SPEED_SLIDER = SLIDER_REGISTRY["speed_codes"]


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
    drawing : crane.figures.factor.BarsFigure
        The figure's handles (:func:`crane.figures.factor.draw_bars`): ``drawing.girder_bars``,
        ``drawing.rope_bars`` (bar heights are ψ − 1 on a base of 1).
    """

    case = "factors"

    def __init__(self, params=None, figsize=(8.8, 4.6)):
        self.base = params or CraneParameters.from_table1()
        self.factors = case_factors(self.base)
        fig = live_figure(figsize=figsize)
        self.drawing = draw_bars(fig, self.factors, rope_factor_rigid_girder(self.base), self.base.v_diz)
        super().__init__({}, fig)
        self.update()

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
    slider ``speed`` [m/s] moves the drawing's ``code_markers`` (one point per plotted code,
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
    slack_speed : float
        The lowest speed of the curves at which the speed-driven lift-off's rope goes slack [m/s].
    drawing : crane.figures.factor.SpeedFigure
        The figure's handles (:func:`crane.figures.factor.draw_speed`, moved by
        :func:`~crane.figures.factor.show_speed`): ``code_lines``, ``model_lines``,
        ``code_markers``, ``model_markers``, ``speed_line``, ``title``.
    """

    case = "factor_over_speed"
    #: The model's series: (label, scenario key, factor, style) (:data:`crane.figures.factor.SPEED_SERIES`).
    SERIES = SPEED_SERIES
    YLIM = SPEED_YLIM

    def __init__(self, params=None, speed=None, figsize=(8.8, 5.0)):
        self.base = params or CraneParameters.from_table1()
        self.rows = st.load_standards()
        self.standards = standards_over_speed(STANDARDS_GRID)
        self.curves = factors_over_speed(self.base, SPEED_GRID)
        import ipywidgets as W

        spec = SPEED_SLIDER.around(self.base.v_diz, CraneParameters.from_table1().v_diz, RANGES["v_diz"][0],
                                   SPEED_SLIDER.max)   # the codes' axis ends at 1.5 m/s
        slider = make_slider("speed", self.base.v_diz if speed is None else speed, spec=spec,
                             layout=W.Layout(width="48em"), style={"description_width": "12em"})
        vs = self.curves.index.to_numpy()
        ok = self.curves["liftoff_speed_in_model"].to_numpy()
        end = float(vs[ok][-1])
        self.slack_speed = float(vs[~ok & (vs > end)][0]) if (~ok & (vs > end)).any() else math.nan
        fig = live_figure(figsize=figsize)
        self.drawing = draw_speed(fig, self.standards, self.curves, self.slack_speed)
        super().__init__({"speed": slider}, fig)
        self.update()

    @property
    def speed(self):
        """Slider speed [m/s]."""
        return float(self.sliders["speed"].value)

    def _update(self):
        v = self.speed
        self.codes = st.dynamic_factors(v, rows=self.rows)
        self.simulated = simulated_at_speed(self.base, v)
        plotted = [float(self.codes.loc[(self.codes["code"] == c) & (self.codes["class"] == k), "factor"].item())
                   for c, k in PLOTTED_CODES]
        show_speed(self.drawing, v, plotted, self.simulated)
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


#: SI units of the maps' axes (:data:`crane.analysis.factor.MAPS`), for the export's header.
MAP_AXIS_UNITS = {"T": "s", "t_k": "s", "load": "kg", "speed": "m/s", "rope_length": "m"}


def _axis_text(axis):
    """A map axis as the export's header writes it, with its unit: ``'T 0.5..5 s'``."""
    name, low, high = axis
    return f"{name} {low:g}..{high:g} {MAP_AXIS_UNITS[name]}"


class MapExplorer(LectureFigure):
    """A sweep map of ψ over two sliders, chosen with a dropdown (notebook 08, figure 3).

    Maps (:data:`MAPS`): lifting T × load, braking t_k × speed (girder ψ,
    paper's model) and a speed-driven lift-off over speed × rope length (rope
    ψ_rope or girder ψ, rope-loaded). Each is one
    :func:`crane.numerics.sweeps.sweep` of 50 × 50 scenarios drawn with ``pcolormesh``
    (``drawing.mesh``, array = ψ transposed, masked outside the model), labelled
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
    drawing : crane.figures.factor.MapFigure
        The figure's handles (:func:`crane.figures.factor.draw_map`, moved by
        :func:`~crane.figures.factor.show_map`): ``mesh``, ``contours``, ``highlight``,
        ``cbar``, ``star``, ``jerk_line``, ``title``.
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
        self.where = "Table 1" if self.base == CraneParameters.from_table1() else "the crane"
        self.n, self.cache = n, cache
        self._sweeps = {}
        self.choice = W.Dropdown(options=[(spec.label, key) for key, spec in MAPS.items()], value=map,
                                 description="map", style={"description_width": "4em"},
                                 layout=W.Layout(width="44em"))
        fig = live_figure(figsize=figsize)
        self.drawing = draw_map(fig, self.where)
        super().__init__({}, fig, controls=(self.choice,))
        self.update()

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
        p = self.base
        ref = (getattr(p, SLIDERS[spec.x[0]].field), getattr(p, SLIDERS[spec.y[0]].field))
        jerk = None
        if spec.case == "liftoff" and spec.drive == "speed":
            # b2 ∝ 1/l (slider rule), so b2 v = m2 g on v = m2 g l / (b2,ref l_ref)
            l = np.linspace(spec.y[1], spec.y[2], 200)
            jerk = (p.m2 * p.g * l / (p.b2 * p.l), l)
        show_map(self.drawing, spec, s, values, ref, jerk)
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
            [_cell(f"at {self.where} (★)"), _cell(f"{name} = {self.reference_factor:.3f}", True)],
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
                  "x": _axis_text(spec.x), "y": _axis_text(spec.y),
                  "points": self.n}
        if spec.case == "liftoff":
            params["drive"] = spec.drive
        return f"map_{self.choice.value}", {}, params, self.sweep.frame()
