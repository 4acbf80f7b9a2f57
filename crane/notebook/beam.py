"""The explorer of notebook 09, "Is three masses enough?": the girder as a beam, the trolley anywhere.

:class:`BeamExplorer` — sliders for the number of modes N, the trolley position a/L, the span
(the section kept), the acceleration time T and the load, the modal damping (the crane's ζ or a
steel girder's) and the time t at which the girder is drawn along the span (a play button runs
it). It solves lifting from rest with the beam (:mod:`crane.physics.beam`) and with a three-mass
model at a (:func:`crane.analysis.beam.three_mass_at`) and draws :class:`crane.figures.beam.BeamRunFigure`.
"""
import math

import ipywidgets as W
import numpy as np

from crane.analysis.beam import three_mass_at, Crane
from crane.figures.beam import BeamRunFigure
from crane.figures.plotting import freeze_layout
from crane.numerics.solvers import solve
from crane.params.parameters import RANGES, CraneParameters
from crane.params.sliders import SLIDER_REGISTRY
from crane.params.units import KN, MM
from crane.physics.beam import STEEL_ZETA, TABLE1_SPAN, BeamGirder
from crane.notebook.widgets import LiveFigure, make_slider, slider_specs

DAMPING = {"Table 1's ζ = 0.504": "crane", f"steel, ζ = {STEEL_ZETA:.4f}": "steel"}
#: Two columns of sliders, so that every slider is on screen with the figure it drives (1366 × 768).
#: The span slider, made for Table 1's assumed 5 m; for another crane it follows its span
#: (:meth:`crane.params.parameters.Slider.around`).
SPAN_SLIDER = SLIDER_REGISTRY["span"]
_NARROW = dict(style={"description_width": "12.5em"}, layout={"width": "29em"})


class BeamExplorer(LiveFigure):
    """Lifting from rest on a girder of N modes with the trolley at a/L, beside three masses.

    Sliders (screen units): ``modes`` N, ``a_over_L`` trolley position [-], ``span`` L [m] (EI
    and μ of Table 1's assumed section kept: c1 falls as 1/L³), ``T`` [s] and ``load`` [kg] (the
    slider rules), ``t_ms`` the time at which the girder is drawn [ms]; ``damping`` the modal
    damping ratio of every mode. Default: Table 1's crane, 8 modes, midspan.

    Attributes
    ----------
    result : Result
        The beam's run.
    three : Result
        The three-mass model at a: c1 = c(a), m1 = κ(a) μL + m_t (:func:`crane.analysis.beam.three_mass_at`).
    values : dict
        The numbers of the readout (SI).
    """

    case = "lifting"

    def __init__(self, params=None, modes=8, a_over_L=0.5, span=None):
        self.base = params or CraneParameters.from_table1()
        self.girder0 = BeamGirder.from_params(self.base) if span is None else BeamGirder.from_params(self.base, span)
        g = self.girder0
        specs = slider_specs(self.base)   # the sliders follow the crane (widgets.slider_specs)
        self.figure = BeamRunFigure(figsize=(8.8, 4.5))
        self.window_ms = 200
        sliders = {
            "modes": W.IntSlider(value=modes, min=1, max=16, step=1, description="modes N",
                                 continuous_update=True, **_NARROW),
            "a_over_L": make_slider("a_over_L", a_over_L, spec=SLIDER_REGISTRY["a_over_L"],
                                    **_NARROW),
            "span": make_slider("span", g.span, spec=SPAN_SLIDER.around(g.span, TABLE1_SPAN, *RANGES["span"]),
                                **_NARROW),
            "T": make_slider("T", self.base.T, spec=specs["T"], **_NARROW),
            "load": make_slider("load", self.base.m2, spec=specs["load"], **_NARROW),
            "t_ms": W.IntSlider(value=0, min=0, max=self.window_ms, step=1, description="girder at t [ms]",
                                continuous_update=True, **_NARROW),
        }
        sliders["modes"].unit = ""
        sliders["t_ms"].unit = "ms"
        options = list(DAMPING.items())
        if self.base != CraneParameters.from_table1():   # the crane's own damping ratio, named as such
            options[0] = (f"the crane's ζ = {float(g.damping_ratio(self.base)):.4f}", "crane")
        self.damping = W.ToggleButtons(options=options, value="crane", description="modal damping",
                                       style={"description_width": "12.5em", "button_width": "13em"})
        self.play = W.Play(value=0, min=0, max=self.window_ms, step=2, interval=60, description="run the girder",
                           layout={"width": "9em"})
        W.jslink((self.play, "value"), (sliders["t_ms"], "value"))
        self.result = self.three = None
        self._key = None
        super().__init__(sliders, self.figure.fig, controls=(self.damping,))
        s = sliders
        controls = W.VBox([W.HBox([W.VBox([s["modes"], s["a_over_L"], s["span"]]),
                                   W.VBox([s["T"], s["load"], s["t_ms"]])]),
                           W.HBox([self.damping, self.play])])
        self._widget.children = (controls, *self._widget.children[1:])
        self.update()
        # the layout runs once, with tick labels as wide as the sliders make them (six characters,
        # "-101.0": a long span's 145 mm with a half-step decimal, "142.5", is five), so that the
        # two-line y labels stay inside the figure at every other setting
        f = self.figure
        limits = [(ax, ax.get_ylim()) for ax in (f.ax_span, f.ax_q, f.ax_m)]
        for ax, _ in limits:
            ax.set_ylim(-101.0, -99.0)
        freeze_layout(self.fig)
        for ax, _ in limits:
            ax._crane_fitted = False  # fit_y fits afresh, not to the layout's limits
        self.update()

    # -- the model of the sliders ------------------------------------------------------
    def crane(self):
        """The crane of the current sliders: parameters (slider rules) and its beam."""
        s = self.sliders
        p = self.base.varied(T=s["T"].value, load=s["load"].value)
        zeta = STEEL_ZETA if self.damping.value == "steel" else None
        g = self.girder0.with_options(span=float(s["span"].value), modes=int(s["modes"].value),
                                      a_over_L=float(s["a_over_L"].value), zeta=zeta)
        # the run lasts until the girder's first swing is well over: 2.5 periods, at least 0.2 s
        window = max(0.2, 2.5 / float(g.girder_frequencies_hz()[0]))
        return Crane("sliders", p, g, window)

    def update(self):
        crane = self.crane()
        key = (id(self.base), crane.girder.span, crane.girder.modes, float(crane.girder.a_over_L),
               crane.girder.zeta, crane.params.T, crane.params.m2)
        if key != self._key:      # the time slider alone only redraws the girder
            self.result = solve(crane.params, "lifting", girder=crane.girder, dt=None, t_end=crane.window)
            zeta = crane.girder.zeta
            self.three = solve(three_mass_at(crane, float(crane.girder.a_over_L), zeta), "lifting",
                               t_end=crane.window, dt=min(1e-3, float(self.result.t[1])))
            self._key = key
            ms = int(math.floor(crane.window * 1e3))
            for w in (self.sliders["t_ms"], self.play):
                if w.max != ms:
                    w.max = ms
        r, three = self.result, self.three
        k = int(np.searchsorted(r.t, self.sliders["t_ms"].value * 1e-3))
        self.figure.show(r, three, k)
        s, g = r.summary, r.model.girder
        f_girder = float(g.girder_frequencies_hz()[0])
        self.values = dict(psi_q1=s.psi_girder, psi_moment=s.psi_moment, psi_three=three.summary.psi_girder,
                           q1_max=s.q1_max_m, moment_max=s.moment_max_N_m, f_girder=f_girder,
                           dt=float(r.t[1] - r.t[0]), modes=g.modes, a_over_L=float(g.a_over_L))
        self.show_readout([
            ("deflection under the trolley: peak q<sub>1,max</sub> / factor ψ",
             f"{s.q1_max_m * MM:.3f} mm / {s.psi_girder:.3f}"),
            ("moment under the trolley: peak M<sub>max</sub> / factor ψ<sub>M</sub> = M<sub>max</sub>/(Pab/L)",
             f"{s.moment_max_N_m * KN:.3f} kN m / {s.psi_moment:.3f}"),
            ("three masses at a (c(a), κ(a)): ψ", f"{three.summary.psi_girder:.3f}"),
            ("girder's first frequency with the trolley (no rope)", f"{f_girder:.2f} Hz"),
            ("step that resolves the fastest mode", f"{self.values['dt'] * 1e3:.3g} ms"),
        ])

    def slider_values(self):
        s = self.sliders
        return {"N": (s["modes"].value, ""), "a_over_L": (s["a_over_L"].value, ""), "span": (s["span"].value, "m"),
                "T": (s["T"].value, "s"), "load": (s["load"].value, "kg")}

    def describe(self):
        case, values, params, frame = super().describe()
        g = self.result.model.girder
        params = {**params, "span": g.span, "EI": g.EI, "mu": g.mu, "trolley_mass": g.trolley_mass,
                  "a_over_L": float(g.a_over_L), "modes": g.modes, "zeta": float(g.damping_ratio(self.result.params))}
        return f"{case}-beam", values, params, frame
