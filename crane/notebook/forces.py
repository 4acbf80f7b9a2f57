"""Interactive figures of notebooks 03-05: damping, the equations of motion,
and the drive and brake forces.

- :class:`DampingExplorer` (notebook 03): the girder's free decay with the
  peaks marked, the decrement measured on it and b1 recovered through eq. (4)
  and exactly.
- :class:`GirderIdentityExplorer` (notebook 04): q1 of the three-mass model
  beside q1 of the girder equation m1 q̈1 + b1 q̇1 + c1 q1 = F_p alone, for
  the paper's model and the rope-loaded extension, with a rope-length slider.
- :class:`ForcesExplorer` (notebook 05): drive and brake forces and the drum
  speed they produce, with sliders T, t_k and v.

What they compute lives below: the momentum balance and the girder identity
in :mod:`crane.analysis.forces`, the girder's ψ against its damping and the
rope's damping ratio in :mod:`crane.analysis.damping`, the sympy mass matrix
and the LaTeX printer in :mod:`crane.physics.derivation`, the drum stop in
:func:`crane.physics.model.drum_stop_estimate`.

Each figure is drawn once by the figures layer (:mod:`crane.figures.forces`: ``draw_decay``,
``draw_identity``, ``draw_forces``); a slider change re-solves here and moves its artists there
(``show_decay``, ``show_identity``, ``show_forces``; :class:`crane.notebook.widgets.LiveFigure`).
"""
import numpy as np

from crane.analysis.damping import with_girder_damping
from crane.analysis.forces import (brake_force_for_stop, drive_force_for_speed, drum_speed_at_T,
                                   girder_equation_check, value_at)
from crane.figures.forces import (IDENTITY_FLOOR_MM, draw_decay, draw_forces, draw_identity, show_decay,
                                  show_forces, show_identity)
from crane.figures.plotting import live_figure
from crane.numerics.solvers import solve
from crane.params.parameters import CraneParameters
from crane.params.sliders import SLIDER_REGISTRY
from crane.params.units import KN, MM
from crane.physics.decay import decrement_from_damping_ratio, free_decay, measure_log_decrement
from crane.physics.formulas import damping_ratio, drive_force, log_decrement
from crane.physics.model import drum_stop_estimate
from crane.notebook.widgets import SLIDERS, LiveFigure, make_slider


class _SpecSliders(LiveFigure):
    """LiveFigure whose file names take the units from this explorer's own slider specs."""

    specs = {}

    def slider_values(self):
        out = {}
        for name, slider in self.sliders.items():
            spec = self.specs.get(name) or SLIDERS.get(name)
            out[name] = (slider.value, spec.unit if spec and spec.unit != "-" else "")
        return out


#: Sliders of :class:`DampingExplorer` (screen units).
DAMPING_SLIDERS = {
    # step 0.001: the browser shows Table 1's ζ = 0.50395 as 0.504 (the grid point nearest it is
    # the exact start value, LiveFigure._start_value), not as 0.505 with b1 = 12.02 kN s/m
    "zeta": SLIDER_REGISTRY["zeta"],
    "m1": SLIDER_REGISTRY["m1"],
}


class DampingExplorer(_SpecSliders):
    """Free decay of the girder; δ measured on it; b1 back through eq. (4) and exactly.

    The girder (m1, c1 of Table 1, damping ratio ζ from the slider, so
    b1 = 2ζ√(c1 m1)) is released at rest from the deflection x0 (default
    q1st, as if a test weight equal to the load were cut loose) and rings
    down (closed form, :func:`crane.physics.decay.free_decay`). Its peaks are found
    between the samples and δ = ln(x_k/x_{k+1}) is measured
    (:func:`crane.physics.decay.measure_log_decrement`); b1 is recovered through
    eq. (4) and through ζ = δ/√(4π²+δ²), b1 = 2ζ√(c1 m1). The readout also
    gives the girder's ψ in the lifting case with this girder.

    Parameters
    ----------
    params : CraneParameters, optional
        Default Table 1.
    zeta : float, optional
        Initial damping ratio [-]; default Table 1's b1/(2√(c1 m1)) = 0.504.
    t_end, dt : float
        Length and sampling step of the decay record [s].
    x0 : float, optional
        Initial deflection [m]; default q1st.

    Attributes
    ----------
    drawing : crane.figures.forces.DecayFigure
        The figure's handles (:func:`~crane.figures.forces.draw_decay`): ``drawing.lines``
        ``"decay"``, ``"peaks"``, ``"envelope"`` (linear panel) and
        ``"log_decay"``, ``"log_peaks"``, ``"log_fit"`` (logarithmic panel), ``drawing.axes``.
    measurement : DecayMeasurement
    b1_true, b1_eq4, b1_exact : float
        [N s/m].
    psi_lifting : float
    """

    case = "decay"
    KEY_ROWS = {0: "ζ, b<sub>1</sub>:", 4: "lifting ψ:"}
    specs = DAMPING_SLIDERS
    REL_FLOOR = 1e-10  # smallest peak measured, relative to x0

    def __init__(self, params=None, zeta=None, t_end=0.4, dt=5e-4, x0=None):
        self.params = params or CraneParameters.from_table1()
        p = self.params
        zeta = float(damping_ratio(p.b1, p.m1, p.c1)) if zeta is None else zeta
        self.t = dt * np.arange(int(round(t_end / dt)) + 1)
        self.x0 = p.q1_static if x0 is None else float(x0)
        sliders = {"zeta": make_slider("zeta", zeta, spec=DAMPING_SLIDERS["zeta"]),
                   "m1": make_slider("m1", p.m1, spec=DAMPING_SLIDERS["m1"])}
        fig = live_figure(figsize=(8.5, 4.8))
        self.drawing = draw_decay(fig, self.x0, self.t[-1])
        super().__init__(sliders, fig)
        self.update()

    def girder(self):
        """(m1 [kg], c1 [N/m], b1 [N s/m], ζ [-]) of the sliders' girder."""
        zeta, m1 = self.sliders["zeta"].value, self.sliders["m1"].value
        c1 = self.params.c1
        return m1, c1, 2.0 * zeta * np.sqrt(c1 * m1), zeta

    def update(self):
        m1, c1, b1, zeta = self.girder()
        x = free_decay(self.t, m1, b1, c1, self.x0)
        self.x = x
        # the record is exact (closed form, no noise): peaks down to 1e-10 x0 are real
        self.measurement = meas = measure_log_decrement(self.t, x, rel_floor=self.REL_FLOOR)
        self.b1_true, self.b1_eq4, self.b1_exact = b1, meas.b_eq4(m1, c1), meas.b_exact(m1, c1)
        self.delta_exact = float(decrement_from_damping_ratio(zeta))
        self.delta_eq4 = float(log_decrement(b1, m1, c1))  # what eq. (4) assigns to b1: 2πζ
        self.result = solve(with_girder_damping(self.params, zeta, m1), "lifting")
        self.psi_lifting = self.result.summary.psi_girder
        omega_n = np.sqrt(c1 / m1)
        envelope = self.x0 * np.exp(-zeta * omega_n * self.t) / np.sqrt(1.0 - zeta**2)
        show_decay(self.drawing, self.t, x, envelope, meas, self.x0, zeta, omega_n / (2 * np.pi))
        # rounded first (+ 0.0 turns −0.0 into 0.0) so that round-off never shows as "-0.0 %"
        err4 = round(100.0 * (self.b1_eq4 / b1 - 1.0), 1) + 0.0
        errx = round(100.0 * (self.b1_exact / b1 - 1.0), 1) + 0.0
        self.show_readout([
            ("girder: ζ, b1 = 2ζ√(c1 m1)", f"ζ = {zeta:.3f}, b1 = {b1 / 1e3:.2f} kN s/m ({b1 / 1e5:.4f} kN s/cm)"),
            (f"δ measured on {meas.t_peaks.size} peaks", f"{meas.delta:.3f}  (exact 2πζ/√(1−ζ²) = "
                                                          f"{self.delta_exact:.3f}; eq. (4) assumes 2πζ = {self.delta_eq4:.3f})"),
            ("b1 back through eq. (4)", f"{self.b1_eq4 / 1e3:.2f} kN s/m ({err4:+.1f} %)"),
            ("b1 back through ζ = δ/√(4π²+δ²)", f"{self.b1_exact / 1e3:.2f} kN s/m ({errx:+.1f} %)"),
            ("lifting with this girder: ψ = q1max/q1st", f"{self.psi_lifting:.3f}"),
        ])

    def describe(self):
        import pandas as pd

        m1, c1, b1, zeta = self.girder()
        params = {"m1": m1, "c1": c1, "b1": b1, "zeta": zeta, "x0": self.x0,
                  "delta_measured": self.measurement.delta, "b1_eq4": self.b1_eq4, "b1_exact": self.b1_exact}
        frame = pd.DataFrame({"x_m": self.x}, index=pd.Index(self.t, name="t_s"))
        return self.case, self.slider_values(), params, frame


class GirderIdentityExplorer(LiveFigure):
    """q1 of the three-mass model and of the girder equation alone, against rope length.

    For each rope length l (slider; c_ue and b2 follow the slider rule) the
    lifting case is solved for the paper's model and for the rope-loaded
    extension; the girder equation m1 q̈1 + b1 q̇1 + c1 q1 = F_p(t) is solved
    alone in closed form (:func:`crane.physics.decay.girder_response`). Top: the
    three q1 curves; bottom: |q1,model − q1,girder| on a log scale (round-off
    for the paper's model, millimetre-scale for the rope-loaded variant).

    Parameters
    ----------
    params : CraneParameters, optional
    rope_length : float, optional
        Initial rope length [m].
    t_end, dt : float
        Length and step of the runs [s].

    Attributes
    ----------
    drawing : crane.figures.forces.IdentityFigure
        The figure's handles (:func:`~crane.figures.forces.draw_identity`): ``drawing.lines``
        ``"paper"``, ``"girder"``, ``"rope"`` (top), ``"diff_paper"``,
        ``"diff_rope"`` (bottom), ``drawing.axes``.
    checks : dict
        ``"paper"`` and ``"rope-loaded"``: the dicts of :func:`crane.analysis.forces.girder_equation_check`.
    """

    case = "lifting"
    KEY_ROWS = {1: "paper's model, max |Δq<sub>1</sub>|, ψ:"}
    FLOOR_MM = IDENTITY_FLOOR_MM  # where exact agreement is drawn on the log scale

    def __init__(self, params=None, rope_length=None, t_end=2.0, dt=5e-4):
        self.params = params or CraneParameters.from_table1()
        self.t_end, self.dt = t_end, dt
        rope_length = self.params.l if rope_length is None else rope_length
        sliders = {"rope_length": make_slider("rope_length", rope_length)}
        fig = live_figure(figsize=(8.5, 4.8))
        self.drawing = draw_identity(fig, self.params.q1_static, t_end)
        super().__init__(sliders, fig)
        self.update()

    def current_params(self):
        """The parameter set of the slider (propagation rules of ``varied``)."""
        return self.params.varied(rope_length=self.sliders["rope_length"].value)

    def update(self):
        p = self.current_params()
        paper = girder_equation_check(p, "paper", t_end=self.t_end, dt=self.dt)
        rope = girder_equation_check(p, "rope-loaded", t_end=self.t_end, dt=self.dt)
        self.checks = {"paper": paper, "rope-loaded": rope}
        self.result = paper["result"]
        show_identity(self.drawing, paper, rope)
        sp, sr = paper["result"].summary, rope["result"].summary
        self.show_readout([
            ("rope: l, c_ue = E_u A_u / l", f"{p.l:.2f} m, {p.c_ue / 1e5:.2f} kN/cm"),
            ("paper's model: max |Δq1|, ψ", f"{paper['max_diff'] * MM:.1e} mm, ψ = {sp.psi_girder:.3f}"),
            ("rope-loaded: max |Δq1|, ψ", f"{rope['max_diff'] * MM:.3f} mm, ψ = {sr.psi_girder:.3f}"),
            ("residual of m1q̈1+b1q̇1+c1q1 − F_p | − S, paper",
             f"{paper['residual_F']:.1e} N | {paper['residual_S']:.0f} N"),
            ("residual of m1q̈1+b1q̇1+c1q1 − F_p | − S, rope-loaded",
             f"{rope['residual_F']:.0f} N | {rope['residual_S']:.1e} N"),
        ])

    def describe(self):
        import pandas as pd

        paper, rope = self.checks["paper"], self.checks["rope-loaded"]
        frame = pd.DataFrame({"q1_paper_m": paper["q1_model"], "q1_girder_equation_m": paper["q1_girder"],
                              "q1_rope_loaded_m": rope["q1_model"]}, index=pd.Index(paper["t"], name="t_s"))
        return self.case, self.slider_values(), self.current_params().as_dict(), frame


class ForcesExplorer(LiveFigure):
    """Drive and brake forces (eqs. 5-9, slider rules) and the drum speed they produce.

    Sliders T, t_k and v (``CraneParameters.varied``: F_din = (v/T)(m2 + J_d),
    F_k = m2 g + (v/t_k)(m2 + J_k)). Left column lifting, right column
    lowering; top the force on the rope [kN], bottom the drum speed q̇3 [m/s]
    from the paper's model (exact solver). Marked: the momentum-balance
    speed at T (:func:`crane.analysis.forces.drum_speed_at_T`), the target speed v, the forces that
    would reach v in T or stop the drum in t_k (:func:`~crane.analysis.forces.drive_force_for_speed`,
    :func:`~crane.analysis.forces.brake_force_for_stop`) and the drum stop (simulated and from
    :func:`crane.physics.model.drum_stop_estimate`).

    Attributes
    ----------
    drawing : crane.figures.forces.ForcesFigure
        The figure's handles (:func:`~crane.figures.forces.draw_forces`): ``drawing.lines``
        ``"F_p"``, ``"F_p_needed"``, ``"q3dot_lift"``, ``"v_target_lift"``,
        ``"momentum_T"`` (marker), ``"F_k"`` (simulated force on the rope:
        F_k while the brake slips, then its holding force), ``"F_k_needed"``,
        ``"q3dot_brake"``, ``"intended_brake"`` (v(1 − t/t_k)), ``"stop"`` (marker);
        ``drawing.axes`` (2 × 2), ``drawing.q_lines``, ``drawing.T_lines``, ``drawing.tk_lines``.
    lifting, braking : Result
    values : dict
        The readout's numbers in SI (``F_din``, ``F_k``, ``v_T_momentum``,
        ``v_T_simulated``, ``F_din_needed``, ``F_k_needed``, ``stop_predicted``,
        ``stop_simulated``).
    """

    case = "forces"
    KEY_ROWS = {0: "F<sub>din</sub> | F<sub>k</sub>:", 4: "drum stops (balance | simulated | t<sub>k</sub>):"}

    def __init__(self, params=None, dt=1e-3):
        self.params = params or CraneParameters.from_table1()
        self.dt = dt
        p = self.params
        sliders = {"T": make_slider("T", p.T), "t_k": make_slider("t_k", p.t_k),
                   "speed": make_slider("speed", p.v_diz)}
        fig = live_figure(figsize=(8.8, 4.8))
        self.drawing = draw_forces(fig, p)
        super().__init__(sliders, fig)
        self.update()

    def current_params(self):
        """The slider's parameter set (F_din and F_k follow the propagation rules)."""
        s = self.sliders
        return self.params.varied(T=s["T"].value, t_k=s["t_k"].value, speed=s["speed"].value)

    def update(self):
        p = self.current_params()
        stop_pred = drum_stop_estimate(p)
        t_lift = max(3.0, 2.0 * p.T)
        t_brake = max(8.0, 1.15 * stop_pred, 1.5 * p.t_k)
        lift = solve(p, "lifting", t_end=t_lift, dt=self.dt)
        brake = solve(p, "braking", t_end=t_brake, dt=self.dt)
        self.lifting, self.braking, self.result = lift, brake, lift
        v = p.v_diz
        F_needed = drive_force_for_speed(p)
        Fk_needed = brake_force_for_stop(p)
        v_T = drum_speed_at_T(p)
        v_T_sim = value_at(lift.t, lift.x[5], p.T)
        v_settled = float(lift.x[5, -1])  # F_p = Q after T: the momentum is conserved
        stop_sim = brake.drum_stop_s
        t = lift.t
        show_forces(self.drawing, p, lift, brake, F_p=drive_force(t, p.Q, p.F_din, p.T),
                    F_p_needed=drive_force(t, p.Q, F_needed, p.T), F_din_needed=F_needed,
                    F_k_needed=Fk_needed, v_T=v_T, t_lift=t_lift, t_brake=t_brake)
        self.values = {"F_din": p.F_din, "F_k": p.F_k, "v_T_momentum": v_T, "v_T_simulated": v_T_sim,
                       "v_settled_simulated": v_settled,
                       "F_din_needed": F_needed, "F_k_needed": Fk_needed,
                       "stop_predicted": stop_pred, "stop_simulated": stop_sim}
        stop_text = f"{stop_sim:.2f} s" if stop_sim is not None else "not within the run"
        self.show_readout([
            ("F_din = (v/T)(m2 + J_d) | F_k = m2 g + (v/t_k)(m2 + J_k)",
             f"{p.F_din * KN:.3f} kN | {p.F_k * KN:.3f} kN"),
            ("lifting: drum speed, momentum balance | simulated at T | at the end | target v",
             f"{v_T:.3f} | {v_T_sim:.3f} | {v_settled:.3f} | {v:.3f} m/s"),
            ("F_din that reaches v in T: (3/2)(m2+m3)v/T", f"{F_needed:.0f} N"),
            ("F_k that stops the drum in t_k: m2 g + (m2+m3)v/t_k", f"{Fk_needed:.1f} N"),
            ("lowering: drum stops, momentum balance | simulated | intended t_k",
             f"{stop_pred:.2f} s | {stop_text} | {p.t_k:.2f} s"),
        ])

    def describe(self):
        import pandas as pd

        lift = self.lifting.frame.add_prefix("lifting_")
        brake = self.braking.frame.add_prefix("braking_")
        frame = pd.concat([lift, brake], axis=1)
        frame.index.name = "t_s"
        p = self.current_params()
        params = dict(p.as_dict(), J_d=p.drive_inertia, J_k=p.brake_inertia)
        return self.case, self.slider_values(), params, frame
