"""Explorers of notebooks 06 and 07: the hoist starting (lifting) and braking
(lowering), and RK4 set beside the exact solution.

- :class:`LiftingExplorer`: eqs. (23)-(24), the girder deflection q1(t) (the
  paper's Fig. 5), the rope force S(t), rope elongation q2, drum speed and
  travel; sliders T, rope length, load, speed and a toggle between the paper's
  model and the rope-loaded extension. The readout says, in red, when the
  rope is so long that the load would start on the floor
  (:func:`crane.analysis.motion.lifting_clearance`).
- :class:`BrakingExplorer`: eqs. (27)-(28), q1(t) (the paper's Fig. 6), the
  drum stop and the brake holding it; sliders t_k, rope length, load, speed
  and the lifting height H (the floor under the load:
  :func:`crane.analysis.motion.braking_height`,
  :func:`~crane.analysis.motion.ground_clearance`,
  :func:`~crane.analysis.motion.ground_advice`).
- :class:`RK4Explorer`: the paper's classical Runge-Kutta method with a fixed
  step h beside the exact solution; its convergence (order 4) and, past the
  stability limit of the stiffest mode, its blow-up.

What the explorers compute lives below: the stability limit in
:mod:`crane.numerics.rk4_stability`, the RK4 comparison, the stress
calibration and the floor under a lowering load in :mod:`crane.analysis.motion`
(tested in ``tests/notebook/test_motion.py``), the drum-stop estimate in
:mod:`crane.physics.model`. Each explorer builds its figure once; a slider
change re-solves (exact solver, about 1-2 ms) and moves the artists with
``set_data``.
"""
import math

import numpy as np

from crane.analysis.motion import (RK4_STEPS_MS, RK4_WINDOW_S, braking_height, braking_masses, convergence,
                                   girder_stress, ground_advice, ground_clearance, lifting_clearance,
                                   lifting_reference_peak, rk4_versus_exact)
from crane.analysis.stress import SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER
from crane.figures.plotting import live_figure
from crane.figures.motion import draw_motion, motion_title, show_motion
from crane.figures.rk4 import draw_rk4, show_rk4
from crane.numerics.rk4_stability import max_amplification, stiffest_mode
from crane.numerics.solvers import default_t_end, solve
from crane.params.errors import CraneInputError, check_choice, check_in_range
from crane.params.parameters import CraneParameters
from crane.params.units import KN, MM, MPA
from crane.physics.model import CraneModel, drum_stop_estimate
from crane.notebook.widgets import SLIDERS, LiveFigure, make_slider, slider_specs

#: The paper's model and the extension, as shown on the toggle.
VARIANT_LABELS = {
    "paper": "paper's model, eqs. (23)/(27)",
    "rope-loaded": "rope-loaded (extension, not the paper)",
}


class MotionExplorer(LiveFigure):
    """Common part of the lifting and braking explorers (not used alone).

    Layout: the girder deflection q1(t) over the whole run and zoomed on its
    first 0.25 s (top); rope force S, rope elongation q2 and the drum (bottom).

    Parameters
    ----------
    params : CraneParameters, optional
        Reference set (default Table 1); the sliders vary it with
        :meth:`CraneParameters.varied`. Their ranges follow it
        (:func:`crane.notebook.widgets.slider_specs`, ``specs``): they start at its values.
    variant : {"paper", "rope-loaded"}
    method : {"exact", "rk4", "scipy"}
    dt : float
        Output step [s].
    **values
        Initial slider values in screen units (e.g. ``T=1.5``).
    """

    case = "lifting"
    KEY_ROWS = {2: "ψ =", 0: "q<sub>1,max</sub> ="}
    slider_names = ()
    #: A lifting run lasts whole steps of this [s], so that most moves of T keep the time axis.
    AXIS_STEP_S = 1.5

    def __init__(self, params=None, *, variant="paper", method="exact", dt=1e-3, figsize=(8.8, 4.2), **values):
        import ipywidgets as W

        self.base = params or CraneParameters.from_table1()
        self.is_table1 = self.base == CraneParameters.from_table1()
        self.specs = slider_specs(self.base)
        self.method, self.dt = method, dt
        unknown = set(values) - set(self.slider_names)
        if unknown:
            raise CraneInputError(f"unknown slider {sorted(unknown)[0]!r}; valid: {', '.join(self.slider_names)}")
        defaults = self.default_values()
        sliders = {name: make_slider(name, values.get(name, defaults[name]), spec=self.specs[name])
                   for name in self.slider_names}
        self.variant = W.ToggleButtons(
            options=[(text, key) for key, text in VARIANT_LABELS.items()],
            value=check_choice("variant", variant, tuple(VARIANT_LABELS)),
            description="model", style={"button_width": "auto", "description_width": "4em"})
        self.reference = solve(self.base, self.case, method="exact", dt=dt)
        fig = live_figure(figsize=figsize)
        self._build(fig)
        super().__init__(sliders, fig, controls=(self.variant,))
        self.update()

    def default_values(self):
        """Slider values (screen units) of the reference set."""
        p = self.base
        return {"T": p.T, "t_k": p.t_k, "rope_length": p.l, "load": p.m2, "speed": p.v_diz}

    # -- state ------------------------------------------------------------------
    def params(self):
        """The parameter set of the sliders (propagation rules of ``varied``)."""
        return self.base.varied(**{name: s.value for name, s in self.sliders.items()})

    def run_length(self, params):
        """Length of the plotted run [s]: :func:`crane.numerics.solvers.default_t_end` (the start and
        its ring-down, or the drum stop and 2 s more), for lifting rounded up to :data:`AXIS_STEP_S`."""
        t_end = default_t_end(params, self.case)
        if self.case == "lifting":
            return self.AXIS_STEP_S * math.ceil(t_end / self.AXIS_STEP_S - 1e-9)
        return t_end

    def solve(self):
        p = self.params()
        return solve(p, self.case, variant=self.variant.value, method=self.method,
                     t_end=self.run_length(p), dt=self.dt)

    def describe(self):
        """(case, slider values, parameters with variant and method, time series) for the export."""
        case, values, params, frame = super().describe()
        if self.variant.value != "paper":
            case = f"{case}_{self.variant.value}"
        params = {**params, "variant": self.variant.value, "method": self.method}
        return case, values, params, frame

    # -- figure -----------------------------------------------------------------
    def _build(self, fig):
        # the figure is the figures layer's (crane.figures.motion), as the report's Figs. 5 and 6
        self.drawing = draw_motion(fig, self.case, self.reference, reference_label=(
            "Table 1, paper's model" if self.is_table1 else "the crane's values, paper's model"))

    def title(self):
        return motion_title(self.case, self.variant.value)

    def update(self):
        """Re-solve and move the artists (called on every slider change)."""
        self.result = r = self.solve()
        show_motion(self.drawing, r, title=self.title())
        self.show_readout(self.readout_rows(r))

    def readout_rows(self, result):  # pragma: no cover - overridden
        return []

    def common_rows(self, result):
        """Readout rows both cases share: peak, its time, ψ, rope factor, stress."""
        s = result.summary
        sigma = girder_stress(s.q1_max_m)
        q1_ref = lifting_reference_peak() * MM
        stress = ("girder stress σ at the peak",
                  f"{sigma * MPA:.2f} MPa <small>(scale calibrated: the paper's σ<sub>u</sub> = "
                  f"{SIGMA_LIFTING_PAPER * MPA:.2f} MPa "
                  f"at the Table-1 lifting peak {q1_ref:.3f} mm; measured from the girder deflected "
                  f"by its own weight)</small>") if self.is_table1 else (
                  "girder stress σ at the peak", "<small>not shown: the workbook's stress scale is calibrated "
                  "on Table 1's girder, not this crane's (notebook 10 gives its static stress)</small>")
        return [
            ("peak girder deflection q<sub>1,max</sub>", f"{s.q1_max_m * MM:.3f} mm at t = {s.t_q1_max_s:.3f} s"),
            ("static deflection q<sub>1st</sub> = m<sub>2</sub>g/c<sub>1</sub>", f"{s.q1_static_m * MM:.3f} mm"),
            ("girder dynamic factor ψ = q<sub>1,max</sub>/q<sub>1st</sub>", f"{s.psi_girder:.3f}"),
            ("rope factor S<sub>max</sub>/(m<sub>2</sub>g)", f"{s.psi_rope:.3f}"),
            stress,
            ("rope stiffness c<sub>ue</sub> = E<sub>u</sub>A<sub>u</sub>/l (eq. 3)",
             f"{result.params.c_ue * 1e-5:.3f} kN/cm"),
        ]


class LiftingExplorer(MotionExplorer):
    """Acceleration while lifting, eqs. (23)-(24): notebook 06.

    Sliders ``T`` [s], ``rope_length`` [m], ``load`` [kg], ``speed`` [m/s]
    and the toggle ``variant``. The figure is ``drawing``, the handles of
    :func:`crane.figures.motion.draw_motion` (``drawing.q1_line``, ``drawing.S_line``, ...),
    moved by :func:`~crane.figures.motion.show_motion`; ``result`` is the current
    :class:`~crane.numerics.results.Result`.

    The floor. The paper's start has the load hanging on the rope. With
    Table 1's lifting height H = 2 m a rope of nearly 2 m puts the load on
    the floor (its static stretch included); the readout then says so in red,
    and which rope length lets it hang (:func:`floor_text`,
    :func:`crane.analysis.motion.lifting_clearance`).

    Examples
    --------
    ``LiftingExplorer(T=1.0).widget`` in a notebook cell shows it;
    ``explorer.set(rope_length=2.0)`` moves a slider as a student would.
    """

    case = "lifting"
    slider_names = ("T", "rope_length", "load", "speed")

    def drum_speed_after_start(self, result):
        """Drum speed q̇3 at t = T [m/s] (the drive has then stopped accelerating)."""
        return float(np.interp(result.params.T, result.t, result.x[5]))

    def floor_text(self, result):
        """Readout of the load's height above the floor at the start (HTML), in red if it does not hang free."""
        c = lifting_clearance(result, self.specs)
        text = (f"{c['start_m']:.3f} m <small>(y<sub>2</sub>(0) = H − l − f<sub>st</sub> − q<sub>1st</sub>, "
                f"H = {result.params.H:g} m)</small>")
        if c["hangs"]:
            return text
        where = (f"starts {-c['start_m'] * MM:.1f} mm below the floor" if c["start_m"] <= 0 else
                 f"dips {-c['lowest_m'] * MM:.1f} mm below the floor")
        change = ("" if c["rope_advice_m"] is None else
                  f"; shorten the rope to {c['rope_advice_m']:.2f} m for the paper's start")
        return (text + f" <span style='color:#c00'>the load {where}: it would rest on the ground, and the start "
                f"would be a lift-off (notebook 08), not the paper's start with the load hanging{change}</span>")

    def readout_rows(self, result):
        p = result.params
        rows = self.common_rows(result)
        rows += [
            ("dynamic drive force F<sub>din</sub> (eq. 8, slider rule)", f"{p.F_din * KN:.3f} kN"),
            ("drum speed at t = T", f"{self.drum_speed_after_start(result):.3f} m/s "
                                   f"<small>(nominal v = {p.v_diz:.2f} m/s)</small>"),
            ("load above the floor at the start (eqs. 18-19)", self.floor_text(result)),
            ("model", VARIANT_LABELS[self.variant.value]),
        ]
        return rows


class BrakingExplorer(MotionExplorer):
    """Braking while lowering, eqs. (27)-(28): notebook 07.

    Sliders ``t_k`` [s], ``rope_length`` [m], ``load`` [kg], ``speed`` [m/s],
    the lifting height ``H`` [m] and the toggle ``variant``. Its ``drawing``
    (:func:`crane.figures.motion.draw_motion`) also has ``stop_lines`` (the drum stop on
    every time axis), ``held_spans`` (the "held" phase), ``tk_line``
    (t = t_k). The readout gives the drum stop, its estimate from momentum,
    the lowest load height, and the lifting peak of the same load, speed and
    rope beside it (T of the reference set).

    The floor. The lifting height H (floor to the rope's upper end) does not
    enter eqs. (27); it only places the ground under the load, the load
    height y2 of eqs. (18)-(19). Table 1's H = 2 m leaves 0.5 m under the
    1.5 m rope: room for Table 1's own run (the load sinks 0.41 m before the
    drum stops) but not for t_k >= 1.25 s, nor for most of the other sliders'
    ranges, since the drum stops only at about 5.8 t_k and the load sinks
    about v t_stop / 2 (up to 11.4 m at the sliders' extremes). The slider
    ``H`` therefore starts at :func:`braking_height`, the lifting height that
    leaves room for every setting of the other sliders (Table 1: 13.5 m); set
    it to 2 m for Table 1's floor. Should the load still go below the ground,
    the readout says by how much and which single change keeps it above
    (:func:`ground_advice`): raise H to at least the value computed from the
    run's lowest point, or shorten t_k, lower the speed or shorten the rope.

    Parameters
    ----------
    params : CraneParameters, optional
        Reference set (default Table 1).
    H : float, optional
        Initial lifting height [m], within the slider's range 2-15 m (else
        :class:`~crane.params.errors.CraneInputError`); default
        :func:`braking_height` of ``params``.
    **kwargs
        As :class:`MotionExplorer` (``variant``, ``method``, ``dt``, the
        other sliders' initial values).
    """

    case = "braking"
    KEY_ROWS = {2: "ψ =", 0: "q<sub>1,max</sub> ="}
    slider_names = ("t_k", "rope_length", "load", "speed", "H")

    def __init__(self, params=None, **kwargs):
        if kwargs.get("H") is not None:
            spec = slider_specs(params)["H"]
            kwargs["H"] = check_in_range("H (lifting height)", kwargs["H"], spec.unit, spec.min, spec.max)
        super().__init__(params, **kwargs)

    def default_values(self):
        """Slider values of the reference set; H from :func:`braking_height` (at most the slider's 15 m)."""
        return {**super().default_values(), "H": min(braking_height(self.base), self.specs["H"].max)}

    def params(self):
        """The sliders' parameter set: ``varied`` for t_k, rope, load, speed; H as set."""
        values = {name: s.value for name, s in self.sliders.items()}
        height = values.pop("H")
        return self.base.varied(**values).with_values(H=height)

    def ground_text(self, result):
        """Readout of the lowest load height (HTML), with what to change if it is below the ground."""
        c = ground_clearance(result)
        text = (f"{c['lowest_m']:.3f} m <small>(the load starts at {c['start_m']:.3f} m and sinks "
                f"{c['sink_m']:.3f} m; H = {result.params.H:.1f} m)</small>")
        advice = ground_advice(result, self.specs)
        if not advice:
            return text
        changes = []
        for name, value in advice:
            spec = self.specs[name]
            shown = f"{value:{spec.fmt}} {spec.unit}"
            if name == "H":
                beyond = f" (beyond this slider's {spec.max:g} m)" if value > spec.max else ""
                changes.append(f"raise H to at least {shown}{beyond}")
            elif name == "t_k":
                changes.append(f"shorten t<sub>k</sub> to {shown}")
            elif name == "speed":
                changes.append(f"lower the speed to {shown}")
            else:
                changes.append(f"shorten the rope to {shown}")
        return (text + f" <span style='color:#c00'>below the ground by {-c['lowest_m']:.3f} m: "
                + ", or ".join(changes) + (" (any one of these)" if len(changes) > 1 else "") + "</span>")

    def comparison(self, result):
        """Lifting (T of the reference set) with the same load, speed and rope beside this braking run."""
        # the sliders' set already carries the lifting drive of this load and
        # speed (varied() applies the rule of eq. 8 with T of the reference)
        lifting = solve(result.params, "lifting", variant=self.variant.value, method="exact", dt=self.dt).summary
        braking = result.summary
        return {
            "q1_max_lifting_m": lifting.q1_max_m,
            "ratio_model": lifting.q1_max_m / braking.q1_max_m,
            "sigma_braking_Pa": girder_stress(braking.q1_max_m),
        }

    def readout_rows(self, result):
        p = result.params
        s = result.summary
        masses = braking_masses(p)
        estimate = drum_stop_estimate(p)
        cmp = self.comparison(result)
        rows = self.common_rows(result)
        stop = ("not within the run" if s.drum_stop_s is None
                else f"{s.drum_stop_s:.3f} s = {s.drum_stop_s / p.t_k:.2f} t<sub>k</sub> "
                     f"<small>(estimate (m<sub>2</sub>+m<sub>3</sub>)v/(F<sub>k</sub>−m<sub>2</sub>g) "
                     f"= {estimate:.3f} s)</small>")
        rows += [
            ("brake force F<sub>k</sub> (eq. 9, slider rule)", f"{p.F_k * KN:.4f} kN "
             f"<small>(F<sub>k</sub> − m<sub>2</sub>g = {(p.F_k - p.m2 * p.g):.1f} N)</small>"),
            ("drum stops (drum_stop_s); phases", f"{stop}; braking, then held"),
            ("holding force once held / brake force F<sub>k</sub>",
             "–" if s.holding_force_max_N is None else
             f"{s.holding_force_max_N * KN:.4f} kN / {p.F_k * KN:.4f} kN"
             + ("" if s.holding_force_max_N <= p.F_k else
                " <span style='color:#c00'>more than F<sub>k</sub>: a real brake would slip</span>")),
            ("lowest load height y<sub>2</sub> (eqs. 18-19)", self.ground_text(result)),
            ("mass the model decelerates m<sub>2</sub>+m<sub>3</sub> / eq. (9)'s m<sub>2</sub>+J<sub>k</sub>",
             f"{masses['model']:.0f} kg / {masses['brake_rule']:.0f} kg"),
            ("lifting peak, same load, speed, rope (T = "
             f"{self.base.T:g} s)", f"{cmp['q1_max_lifting_m'] * MM:.3f} mm"),
            ("ratio of peaks lifting/braking", f"{cmp['ratio_model']:.3f} "
             + (f"<small>(paper σ<sub>u</sub>/σ<sub>k</sub> = {SIGMA_LIFTING_PAPER * MPA:.2f}/"
                f"{SIGMA_BRAKING_PAPER * MPA:.2f} = {SIGMA_LIFTING_PAPER / SIGMA_BRAKING_PAPER:.3f})</small>"
                if self.is_table1 else "")),
            ("model", VARIANT_LABELS[self.variant.value]),
        ]
        return rows


#: Steps of the RK4 step slider: 10^(k · RK4_LOG_STEP) ms, so that each move changes h by the
#: same factor (4.7 %), as the error plot's logarithmic axis shows it; 0.1, 1 and 10 ms are on it.
RK4_LOG_STEP = 0.02


def rk4_step_slider(h_ms):
    """The RK4 step slider h [ms]: logarithmic over the range of ``SLIDERS["dt"]`` (0.1-20 ms)."""
    import ipywidgets as W

    spec = SLIDERS["dt"]
    low, high = math.log10(spec.min), math.log10(spec.max)
    value = float(np.clip(h_ms, spec.min, spec.max))
    slider = W.FloatLogSlider(value=value, base=10, min=low, max=high, step=RK4_LOG_STEP,
                              description=f"{spec.label} [{spec.unit}]", readout_format=".3g",
                              continuous_update=True, style={"description_width": "14em"},
                              layout=W.Layout(width="32em"))
    slider.unit = spec.unit  # for export file names; not a trait, never synced
    return slider


class RK4Explorer(LiveFigure):
    """RK4 with step h beside the exact solution: convergence and stability.

    Left: q1(t) over 0-0.3 s, exact (fine line) and RK4 (markers at the
    steps); the plot is clipped, so a blown-up run leaves the frame. Right:
    max |Δq1| over the window against h on log-log axes, precomputed for
    :data:`RK4_STEPS_MS`, a slope-4 reference, the current h, and the
    stability limit of the stiffest mode (|R(hλ)| = 1) with the real-axis
    estimate h·ω_max = 2.785 beside it.

    Parameters
    ----------
    params : CraneParameters, optional
        Default Table 1.
    case : {"lifting", "braking"}
    h_ms : float
        Initial step [ms] (slider ``dt``).

    Attributes
    ----------
    stiffest : dict
        :func:`stiffest_mode` of the model.
    steps, errors : ndarray
        The precomputed convergence curve: h [s], max |Δq1| [m].
    drawing : crane.figures.rk4.RK4Figure
        The figure's handles (``rk4_line``, ``exact_line``, ``current_point``, ...).
    error_m, amplification, stable : float, float, bool
        Of the current step.
    """

    case = "lifting"
    KEY_ROWS = {3: "error:", 4: "status:"}

    def __init__(self, params=None, *, case="lifting", variant="paper", h_ms=1.0, window=RK4_WINDOW_S,
                 figsize=(8.8, 3.9)):
        self.base = params or CraneParameters.from_table1()
        self.case, self.variant, self.window = case, variant, window
        self.model = CraneModel(self.base, case, variant)
        self.stiffest = stiffest_mode(self.model)
        self.steps, self.errors = convergence(self.base, RK4_STEPS_MS, case, variant, window)
        self.exact_fine = solve(self.base, case, variant=variant, t_end=window, dt=2e-4)
        fig = live_figure(figsize=figsize)
        self._build(fig)
        super().__init__({"dt": rk4_step_slider(h_ms)}, fig)
        self.update()

    @property
    def h(self):
        """Current step [s]."""
        return self.sliders["dt"].value * 1e-3

    def _build(self, fig):
        self.drawing = draw_rk4(fig, self.exact_fine, self.steps, self.errors, self.stiffest, self.case,
                                self.window)

    def update(self):
        """Re-run RK4 with the slider's step; the figure clips what leaves the frame."""
        h = self.h
        rk4, _, error = rk4_versus_exact(self.base, h, self.case, self.variant, self.window)
        self.result = rk4
        self.error_m = error
        self.amplification = max_amplification(self.model, h)
        self.stable = self.amplification <= 1.0 + 1e-12
        show_rk4(self.drawing, rk4, h, error, self.stable)
        self.show_readout(self.readout_rows())

    def readout_rows(self):
        h = self.h
        w = self.stiffest["omega_max"]
        err = (f"{self.error_m * MM:.3g} mm" if math.isfinite(self.error_m) else "overflow")
        status = ("stable" if self.stable else
                  f"<span style='color:#c00'>unstable</span>: |R(hλ)| = {self.amplification:.3f} > 1, "
                  f"the {self.stiffest['frequency_hz']:.1f} Hz mode grows every step")
        return [
            ("RK4 step h", f"{h * 1e3:.1f} ms ({round(self.window / h)} steps)"),
            ("h·ω<sub>max</sub> (ω<sub>max</sub> = max|λ| of the phase's A)",
             f"{h * w:.3f} <small>(stable up to {self.stiffest['h_limit'] * w:.3f}, i.e. h ≤ "
             f"{self.stiffest['h_limit'] * 1e3:.2f} ms; the real-axis value 2.785 would allow "
             f"{self.stiffest['h_real_axis'] * 1e3:.2f} ms)</small>"),
            ("largest |R(hλ)| over the eigenvalues", f"{self.amplification:.4f}"),
            ("error max |q<sub>1,RK4</sub> − q<sub>1,exact</sub>| over the window", err),
            ("status", status),
        ]

    def describe(self):
        case, values, params, frame = super().describe()
        return f"{case}_rk4", values, {**params, "variant": self.variant, "method": "rk4"}, frame
