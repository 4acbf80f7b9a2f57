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
(tested in ``tests/test_motion.py``), the drum-stop estimate in
:mod:`crane.physics.model`. Each explorer builds its figure once; a slider
change re-solves (exact solver, about 1-2 ms) and moves the artists with
``set_data``.
"""
import math

from matplotlib.ticker import MaxNLocator
import numpy as np

from crane.analysis.motion import (RK4_STEPS_MS, RK4_WINDOW_S, braking_height, braking_masses, convergence,
                                   girder_stress, ground_advice, ground_clearance, lifting_clearance,
                                   lifting_reference_peak, rk4_versus_exact)
from crane.analysis.stress import SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER
from crane.figures.plotting import fit_y, label, lecture_mode, live_figure, screen
from crane.figures.report import ZOOM_S
from crane.numerics.rk4_stability import max_amplification, stiffest_mode
from crane.numerics.solvers import default_t_end, solve
from crane.params.errors import CraneInputError, check_in_range
from crane.params.parameters import CraneParameters
from crane.params.units import KN, MM, MPA
from crane.physics.model import CraneModel, check_choice, drum_stop_estimate
from crane.notebook.widgets import SLIDERS, LiveFigure, make_slider, readout_table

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
        :meth:`CraneParameters.varied`.
    variant : {"paper", "rope-loaded"}
    method : {"exact", "rk4", "scipy"}
    dt : float
        Output step [s].
    **values
        Initial slider values in screen units (e.g. ``T=1.5``).
    """

    case = "lifting"
    slider_names = ()
    #: A lifting run lasts whole steps of this [s], so that most moves of T keep the time axis.
    AXIS_STEP_S = 1.5

    def __init__(self, params=None, *, variant="paper", method="exact", dt=1e-3, figsize=(8.8, 4.2), **values):
        import ipywidgets as W

        self.base = params or CraneParameters.from_table1()
        self.method, self.dt = method, dt
        unknown = set(values) - set(self.slider_names)
        if unknown:
            raise CraneInputError(f"unknown slider {sorted(unknown)[0]!r}; valid: {', '.join(self.slider_names)}")
        defaults = self.default_values()
        sliders = {name: make_slider(name, values.get(name, defaults[name])) for name in self.slider_names}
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
        grid = fig.add_gridspec(2, 3, height_ratios=(1.25, 1.0), left=0.085, right=0.93, bottom=0.115,
                                top=0.84 if lecture_mode() else 0.87, wspace=0.5,
                                # room between the rows for the top's time label and the rope panel's label
                                hspace=0.8 if lecture_mode() else 0.7)
        self.ax_q1 = fig.add_subplot(grid[0, :2])
        self.ax_zoom = fig.add_subplot(grid[0, 2])
        self.ax_S = fig.add_subplot(grid[1, 0])
        self.ax_q2 = fig.add_subplot(grid[1, 1])
        self.ax_drum = fig.add_subplot(grid[1, 2])
        self.ax_q3 = self.ax_drum.twinx()
        ref = screen(self.reference)
        grey = dict(color="0.65", lw=1.2, label="Table 1, paper's model")
        for ax in (self.ax_q1, self.ax_zoom):
            ax.plot(ref["t"], ref["q1"], **grey)
        (self.q1_line,) = self.ax_q1.plot([], [], color="C0", lw=1.8, label="$q_1(t)$")
        self.static_line = self.ax_q1.axhline(np.nan, color="0.3", ls="--", lw=1, label="static $q_{1st}$")
        (self.peak_marker,) = self.ax_q1.plot([], [], "v", color="C3", ms=8, label="peak")
        (self.zoom_line,) = self.ax_zoom.plot([], [], color="C0", lw=1.8)
        self.zoom_static = self.ax_zoom.axhline(np.nan, color="0.3", ls="--", lw=1)
        (self.zoom_peak,) = self.ax_zoom.plot([], [], "v", color="C3", ms=8)
        (self.S_line,) = self.ax_S.plot([], [], color="C1", lw=1.5, label="$S(t)$")
        self.weight_line = self.ax_S.axhline(np.nan, color="0.3", ls="--", lw=1, label="$m_2 g$")
        (self.q2_line,) = self.ax_q2.plot([], [], color="C2", lw=1.5)
        (self.q3dot_line,) = self.ax_drum.plot([], [], color="C4", lw=1.5, label=r"$\dot q_3$")
        (self.q3_line,) = self.ax_q3.plot([], [], color="C5", lw=1.2, ls="-.", label="$q_3$")

        self.ax_q1.set(xlabel=label("t"), ylabel=label("q1"))
        self.ax_q1.legend(loc="upper right", fontsize="small", ncols=2)
        self.ax_zoom.set(xlabel=label("t"), ylabel=label("q1"), xlim=(0, ZOOM_S),
                         title=f"first {ZOOM_S:g} s")
        self.ax_S.set(xlabel=label("t"), ylabel=label("S"))
        self.weight_text = self.ax_S.annotate("$m_2 g$", (1.0, np.nan), xycoords=("axes fraction", "data"),
                                              xytext=(-4, 3), textcoords="offset points", ha="right",
                                              va="bottom", color="0.3", fontsize="small")
        self.ax_q2.set(xlabel=label("t"), ylabel=label("q2"))
        self.ax_drum.set_xlabel(label("t"))
        self.ax_drum.set_ylabel(label("q3_dot"), color="C4")
        self.ax_q3.set_ylabel(label("q3"), color="C5")
        # no legend: the y-labels carry the colours of their curves
        for ax in (self.ax_q1, self.ax_zoom, self.ax_S, self.ax_q2, self.ax_drum, self.ax_q3):
            # few tick labels: the small panels stay readable
            ax.yaxis.set_major_locator(MaxNLocator(nbins=5))
            if ax is not self.ax_q3:  # one grid per panel
                ax.grid(True, lw=0.4, alpha=0.5)

    def title(self):
        return ""

    def update(self):
        """Re-solve and move the artists (called on every slider change)."""
        self.result = r = self.solve()
        s = r.summary
        d = screen(r)
        t_end = float(r.t[-1])
        q1st = s.q1_static_m * MM
        zoom = r.t <= ZOOM_S
        self.q1_line.set_data(d["t"], d["q1"])
        self.static_line.set_ydata([q1st, q1st])
        self.peak_marker.set_data([s.t_q1_max_s], [s.q1_max_m * MM])
        self.zoom_line.set_data(d["t"][zoom], d["q1"][zoom])
        self.zoom_static.set_ydata([q1st, q1st])
        self.zoom_peak.set_data([s.t_q1_max_s], [s.q1_max_m * MM])
        self.S_line.set_data(d["t"], d["S"])
        weight = r.params.m2 * r.params.g * KN
        self.weight_line.set_ydata([weight, weight])
        self.weight_text.xy = (1.0, weight)
        self.q2_line.set_data(d["t"], d["q2"])
        self.q3dot_line.set_data(d["t"], d["q3_dot"])
        self.q3_line.set_data(d["t"], d["q3"])

        for ax in (self.ax_q1, self.ax_S, self.ax_q2, self.ax_drum, self.ax_q3):
            ax.set_xlim(0, t_end)
        # scaled to the current curve; the grey Table-1 curve may leave the frame
        fit_y(self.ax_q1, d["q1"], q1st, s.q1_max_m * MM)
        fit_y(self.ax_zoom, d["q1"][zoom], q1st)
        fit_y(self.ax_S, d["S"], weight)
        fit_y(self.ax_q2, d["q2"])
        fit_y(self.ax_drum, d["q3_dot"], floor=0.0)
        fit_y(self.ax_q3, d["q3"], floor=0.0)
        self.update_case(r, d)
        if self.fig.get_suptitle() != self.title():  # a new title only when the variant changes
            self.fig.suptitle(self.title())
        self.readout.value = readout_table(self.readout_rows(r))

    def update_case(self, result, data):  # pragma: no cover - overridden
        pass

    def readout_rows(self, result):  # pragma: no cover - overridden
        return []

    def common_rows(self, result):
        """Readout rows both cases share: peak, its time, ψ, rope factor, stress."""
        s = result.summary
        sigma = girder_stress(s.q1_max_m)
        q1_ref = lifting_reference_peak() * MM
        return [
            ("peak girder deflection q<sub>1,max</sub>", f"{s.q1_max_m * MM:.3f} mm at t = {s.t_q1_max_s:.3f} s"),
            ("static deflection q<sub>1st</sub> = m<sub>2</sub>g/c<sub>1</sub>", f"{s.q1_static_m * MM:.3f} mm"),
            ("girder dynamic factor ψ = q<sub>1,max</sub>/q<sub>1st</sub>", f"{s.psi_girder:.3f}"),
            ("rope factor S<sub>max</sub>/(m<sub>2</sub>g)", f"{s.psi_rope:.3f}"),
            ("girder stress σ at the peak",
             f"{sigma * MPA:.2f} MPa <small>(scale calibrated: the paper's σ<sub>u</sub> = 80.64 MPa "
             f"at the Table-1 lifting peak {q1_ref:.3f} mm; measured from the girder deflected "
             f"by its own weight)</small>"),
            ("rope stiffness c<sub>ue</sub> = E<sub>u</sub>A<sub>u</sub>/l (eq. 3)",
             f"{result.params.c_ue * 1e-5:.3f} kN/cm"),
        ]


class LiftingExplorer(MotionExplorer):
    """Acceleration while lifting, eqs. (23)-(24): notebook 06.

    Sliders ``T`` [s], ``rope_length`` [m], ``load`` [kg], ``speed`` [m/s]
    and the toggle ``variant``. Artists for checks: ``q1_line``,
    ``static_line``, ``peak_marker``, ``S_line``, ``q2_line``, ``q3dot_line``,
    ``q3_line``; ``result`` is the current :class:`~crane.numerics.results.Result`.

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

    def _build(self, fig):
        super()._build(fig)
        self.T_line = self.ax_q1.axvline(np.nan, color="C2", ls=":", lw=1.2, label="end of start $t = T$")
        self.speed_line = self.ax_drum.axhline(np.nan, color="C4", ls=":", lw=1, label="nominal $v$")
        self.ax_q1.legend(loc="upper right", fontsize="small", ncols=2)
        self.speed_text = self.ax_drum.annotate("nominal $v$", (0.0, np.nan), xycoords=("axes fraction", "data"),
                                                xytext=(4, 3), textcoords="offset points", ha="left",
                                                va="bottom", color="C4", fontsize="small")


    def update_case(self, result, data):
        p = result.params
        self.T_line.set_xdata([p.T, p.T])
        self.speed_line.set_ydata([p.v_diz, p.v_diz])
        self.speed_text.xy = (0.0, p.v_diz)
        fit_y(self.ax_drum, data["q3_dot"], p.v_diz, floor=0.0)

    def title(self):
        which = ("the paper's model" if self.variant.value == "paper"
                 else "rope-loaded extension (not the paper's model)")
        return f"Acceleration while lifting, eqs. (23)-(24): {which}"

    def drum_speed_after_start(self, result):
        """Drum speed q̇3 at t = T [m/s] (the drive has then stopped accelerating)."""
        return float(np.interp(result.params.T, result.t, result.x[5]))

    def floor_text(self, result):
        """Readout of the load's height above the floor at the start (HTML), in red if it does not hang free."""
        c = lifting_clearance(result)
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
    the lifting height ``H`` [m] and the toggle ``variant``. Besides the
    artists of :class:`LiftingExplorer`: ``stop_lines`` (the drum stop on
    every time axis), ``held_span`` (the "held" phase), ``tk_line``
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
    slider_names = ("t_k", "rope_length", "load", "speed", "H")

    def __init__(self, params=None, **kwargs):
        if kwargs.get("H") is not None:
            spec = SLIDERS["H"]
            kwargs["H"] = check_in_range("H (lifting height)", kwargs["H"], spec.unit, spec.min, spec.max)
        super().__init__(params, **kwargs)

    def default_values(self):
        """Slider values of the reference set; H from :func:`braking_height` (at most the slider's 15 m)."""
        return {**super().default_values(), "H": min(braking_height(self.base), SLIDERS["H"].max)}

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
        advice = ground_advice(result)
        if not advice:
            return text
        changes = []
        for name, value in advice:
            spec = SLIDERS[name]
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

    def _build(self, fig):
        super()._build(fig)
        style = dict(color="C3", ls="--", lw=1.2)
        self.stop_lines = [ax.axvline(np.nan, **style) for ax in (self.ax_q1, self.ax_S, self.ax_q2, self.ax_drum)]
        self.stop_lines[0].set_label("drum stops")
        self.tk_line = self.ax_q1.axvline(np.nan, color="C2", ls=":", lw=1.2, label="$t = t_k$")
        self.held_span = self.ax_q1.axvspan(0.0, 1.0, color="C3", alpha=0.07, lw=0)
        self.held_span_drum = self.ax_drum.axvspan(0.0, 1.0, color="C3", alpha=0.07, lw=0)
        where = self.ax_q1.get_xaxis_transform()
        self.phase_texts = (
            self.ax_q1.text(0.0, 0.04, "braking (brake slips)", transform=where, ha="center", color="0.25"),
            self.ax_q1.text(0.0, 0.04, "held", transform=where, ha="center", color="C3"),
        )
        self.ax_q1.legend(loc="upper right", fontsize="small", ncols=2)
        # where the load ends (the slider H moves the floor), above the deflection panel
        self.floor_note = self.ax_q1.set_title("", loc="right", fontsize="medium")

    def update_case(self, result, data):
        stop = result.summary.drum_stop_s
        t_end = float(result.t[-1])
        visible = stop is not None
        x = stop if visible else np.nan
        for line in self.stop_lines:
            line.set_xdata([x, x])
        t_k = result.params.t_k
        self.tk_line.set_xdata([t_k, t_k])
        for span in (self.held_span, self.held_span_drum):
            span.set_visible(visible)
            if visible:
                span.set_x(stop)
                span.set_width(t_end - stop)
        braking_text, held_text = self.phase_texts
        braking_text.set_x(0.5 * (stop if visible else t_end))
        held_text.set_visible(visible)
        if visible:
            held_text.set_x(0.5 * (stop + t_end))
        lowest = ground_clearance(result)["lowest_m"]
        self.floor_note.set_text(f"the load ends {-lowest:.2f} m below the floor" if lowest < 0
                                 else f"the load ends {lowest:.2f} m above the floor")
        self.floor_note.set_color("#c00" if lowest < 0 else "0.2")

    def title(self):
        which = ("the paper's model" if self.variant.value == "paper"
                 else "rope-loaded extension (not the paper's model)")
        return f"Braking while lowering, eqs. (27)-(28): {which}"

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
             f"<small>(paper σ<sub>u</sub>/σ<sub>k</sub> = 80.64/60.48 = "
             f"{SIGMA_LIFTING_PAPER / SIGMA_BRAKING_PAPER:.3f})</small>"),
            ("model", VARIANT_LABELS[self.variant.value]),
        ]
        return rows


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
    rk4_line, exact_line, current_point : Line2D
    error_m, amplification, stable : float, float, bool
        Of the current step.
    """

    case = "lifting"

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
        super().__init__({"dt": make_slider("dt", h_ms)}, fig)
        self.update()

    @property
    def h(self):
        """Current step [s]."""
        return self.sliders["dt"].value * 1e-3

    def _build(self, fig):
        self.ax_t, self.ax_err = fig.subplots(1, 2, width_ratios=(1.35, 1.0), gridspec_kw=dict(
            left=0.065, right=0.985, bottom=0.12, top=0.9, wspace=0.2))
        fine = screen(self.exact_fine)
        (self.exact_line,) = self.ax_t.plot(fine["t"], fine["q1"], color="0.2", lw=1.6, label="exact")
        (self.rk4_line,) = self.ax_t.plot([], [], "o-", color="C1", ms=3.5, lw=1, label="RK4, step $h$")
        lo, hi = float(np.min(fine["q1"])), float(np.max(fine["q1"]))
        span = hi - lo
        self.ylim = (lo - 0.45 * span, hi + 0.45 * span)
        self.ax_t.set(xlabel=label("t"), ylabel=label("q1"), xlim=(0, self.window), ylim=self.ylim)
        self.ax_t.legend(loc="upper right", fontsize="small")
        self.status_text = self.ax_t.text(0.5, 0.5, "", transform=self.ax_t.transAxes, ha="center",
                                          va="center", fontsize=20, color="C3", weight="bold",
                                          bbox=dict(facecolor="white", edgecolor="C3", alpha=0.85))
        self.ax_t.grid(True, lw=0.4, alpha=0.5)

        ax = self.ax_err
        err_mm = self.errors * MM
        ax.loglog(self.steps * 1e3, err_mm, ".-", color="C0", lw=1, label=r"max $|\Delta q_1|$ over the window")
        h_ref = np.array([0.1, 10.0])
        e_ref = float(np.interp(1.0, self.steps * 1e3, err_mm)) * h_ref**4 / 1.0**4
        ax.loglog(h_ref, e_ref / 3, color="0.5", ls="--", lw=1)
        ax.text(2.0, float(np.interp(1.0, self.steps * 1e3, err_mm)) * 16 / 3 / 4, "slope 4",
                color="0.4", ha="left", va="top", rotation=0)
        h_lim = self.stiffest["h_limit"] * 1e3
        h_axis = self.stiffest["h_real_axis"] * 1e3
        ax.axvspan(h_lim, 20.0, color="C3", alpha=0.12, lw=0)
        ax.axvline(h_lim, color="C3", lw=1.2, label=f"stability limit $|R(h\\lambda)|=1$: {h_lim:.2f} ms")
        ax.axvline(h_axis, color="C3", ls=":", lw=1.2,
                   label=rf"$h\,\omega_{{max}} = 2.785$: {h_axis:.2f} ms")
        (self.current_point,) = ax.loglog([], [], "o", color="C1", ms=9, mec="k", label="current $h$")
        finite = err_mm[np.isfinite(err_mm)]
        ax.set(xlabel="RK4 step $h$ [ms]", ylabel=r"Error max $|\Delta q_1|$ [mm]",
               xlim=(0.1, 20.0), ylim=(finite.min() / 10, max(finite.max(), 1.0) * 10))
        ax.legend(loc="upper left", fontsize="x-small")
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        fig.suptitle(f"RK4 against the exact solution, {self.case}, first {self.window:g} s "
                     f"(stiffest mode {self.stiffest['frequency_hz']:.1f} Hz, "
                     f"$\\omega_{{max}}$ = {self.stiffest['omega_max']:.1f} rad/s)")

    def update(self):
        """Re-run RK4 with the slider's step; clip what leaves the frame."""
        h = self.h
        rk4, _, error = rk4_versus_exact(self.base, h, self.case, self.variant, self.window)
        self.result = rk4
        self.error_m = error
        self.amplification = max_amplification(self.model, h)
        self.stable = self.amplification <= 1.0 + 1e-12
        lo, hi = self.ylim
        span = hi - lo
        with np.errstate(invalid="ignore"):
            y = np.clip(rk4.x[0] * MM, lo - 5 * span, hi + 5 * span)  # keep the path drawable
        self.rk4_line.set_data(rk4.t, y)
        # markers at every step while they can be told apart, a plain line after
        self.rk4_line.set_marker("o" if len(rk4.t) <= 80 else "None")
        top = self.ax_err.get_ylim()[1]
        shown = min(error * MM, top) if math.isfinite(error) else top
        self.current_point.set_data([h * 1e3], [shown])
        self.status_text.set_text("" if self.stable else "unstable")
        self.readout.value = readout_table(self.readout_rows())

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
