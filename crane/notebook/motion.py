"""Explorers of notebooks 06 and 07: the hoist starting (lifting) and braking
(lowering), and RK4 set beside the exact solution.

- :class:`LiftingExplorer`: eqs. (23)-(24), the girder deflection q1(t) (the
  paper's Fig. 5), the rope force S(t), rope elongation q2, drum speed and
  travel; sliders T, rope length, load, speed and a toggle between the paper's
  model and the rope-loaded extension.
- :class:`BrakingExplorer`: eqs. (27)-(28), q1(t) (the paper's Fig. 6), the
  drum stop and the brake holding it; sliders t_k, rope length, load, speed
  and the lifting height H (the floor under the load: :func:`braking_height`,
  :func:`ground_clearance`, :func:`ground_advice`).
- :class:`RK4Explorer`: the paper's classical Runge-Kutta method with a fixed
  step h beside the exact solution; its convergence (order 4) and, past the
  stability limit of the stiffest mode, its blow-up.

The physics helpers (stability limit, drum-stop estimate, stress calibration,
the floor under a lowering load) are plain functions without matplotlib, tested in ``tests/test_explore_motion.py``.
Each explorer builds its figure once; a slider change re-solves (exact solver,
about 1-2 ms) and moves the artists with ``set_data``.
"""
from functools import lru_cache
import itertools
import math

import numpy as np
from scipy.optimize import brentq

from crane.analysis.stress import SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER, stress
from crane.params.errors import CraneInputError, check_in_range
from crane.physics.model import CraneModel, check_choice, drum_stop_estimate  # noqa: F401 (used by the notebooks)
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import default_t_end, solve
from crane.params.units import KN, MM, MPA
from crane.figures.plotting import label, live_figure, screen
from crane.notebook.widgets import SLIDERS, LiveFigure, make_slider, readout_table

#: The paper's model and the extension, as shown on the toggle.
VARIANT_LABELS = {
    "paper": "paper's model, eqs. (23)/(27)",
    "rope-loaded": "rope-loaded (extension, not the paper)",
}

#: Length of the zoom on the start of the motion [s]: the peak comes at ~0.02 s.
ZOOM_S = 0.25

#: RK4 comparison window [s]: short, so that a step of 0.1 ms stays under ~60 ms.
RK4_WINDOW_S = 0.3

#: Step sizes [ms] of the precomputed convergence curve (multiples of the
#: slider's 0.1 ms step, denser near the stability limit).
RK4_STEPS_MS = (0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0,
                10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 15.5, 16.0, 16.5, 17.0, 17.5, 18.0, 18.5,
                19.0, 19.5, 20.0)


# -- physics helpers (no plotting) -------------------------------------------------

def rk4_amplification(z):
    """Amplification factor of one classical RK4 step for ẋ = λx, z = hλ [-].

    Notes
    -----
    :math:`R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24`; the method is stable for a
    mode while :math:`|R(h\\lambda)| \\le 1`.

    Examples
    --------
    >>> bool(abs(rk4_amplification(-2.785293563405282)) <= 1.0 + 1e-12)
    True
    """
    z = np.asarray(z, dtype=complex)
    return 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24


def _real_axis_limit():
    """Root x of |R(-x)| = 1 beyond 0: RK4's stability interval on the negative real axis."""
    return brentq(lambda x: abs(rk4_amplification(-x)) - 1.0, 2.0, 3.0, xtol=1e-14)


#: RK4 is stable for a real eigenvalue λ < 0 while h|λ| <= 2.7853.
RK4_REAL_AXIS_LIMIT = _real_axis_limit()


def ray_limit(lam):
    """Largest h [s] with |R(hλ)| <= 1 for one eigenvalue λ [1/s] (``inf`` for λ = 0).

    Along the ray h·λ the first crossing of |R| = 1 is found by a scan and
    :func:`scipy.optimize.brentq`. For a real λ < 0 this is 2.785/|λ|; for a
    damped oscillation (ζ ≈ 0.5, λ at 120° from the positive real axis) it is
    smaller, about 2.62/|λ|.

    Examples
    --------
    >>> round(ray_limit(-1.0), 4)
    2.7853
    """
    lam = complex(lam)
    size = abs(lam)
    if size == 0.0:
        return math.inf
    if lam.real > 0:  # an unstable mode of the ODE itself: no step is stable
        return 0.0
    hs = np.linspace(1e-9, 3.5, 3501) / size
    excess = np.abs(rk4_amplification(hs * lam)) - 1.0
    above = np.flatnonzero(excess > 1e-13)
    # the first point may sit on |R| = 1 up to round-off (λ on the imaginary axis)
    above = above[hs[above] * size > 1e-3]
    if not len(above):
        return math.inf
    i = above[0]
    return brentq(lambda h: abs(complex(rk4_amplification(h * lam))) - 1.0, hs[i - 1], hs[i], xtol=1e-15)


def stiffest_mode(model):
    """The eigenvalue of largest modulus of the phases' system matrices A.

    Parameters
    ----------
    model : CraneModel

    Returns
    -------
    dict
        ``omega_max`` = max |λ| [rad/s], ``lam`` that λ [1/s], ``h_limit`` the
        largest stable RK4 step over all eigenvalues of all phases [s] (exact,
        :func:`ray_limit`), ``h_real_axis`` = 2.785/ω_max [s] (the bound for a
        real eigenvalue; too optimistic for a damped oscillation),
        ``frequency_hz`` = ω_max/2π [Hz].

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> m = stiffest_mode(CraneModel(CraneParameters.from_table1(), "lifting"))
    >>> round(m["omega_max"], 1), round(m["h_limit"] * 1e3, 2), round(m["h_real_axis"] * 1e3, 2)
    (158.7, 16.51, 17.55)
    """
    lams = np.concatenate([np.linalg.eigvals(phase.A) for phase in model.phases()])
    k = int(np.argmax(np.abs(lams)))
    omega_max = float(abs(lams[k]))
    return {
        "omega_max": omega_max, "lam": complex(lams[k]),
        "h_limit": min(ray_limit(lam) for lam in lams),
        "h_real_axis": RK4_REAL_AXIS_LIMIT / omega_max,
        "frequency_hz": omega_max / (2 * math.pi),
        "eigenvalues": lams,
    }


def max_amplification(model, h):
    """max over the phases' eigenvalues of |R(hλ)| for an RK4 step h [s] [-]; > 1: unstable."""
    lams = np.concatenate([np.linalg.eigvals(phase.A) for phase in model.phases()])
    return float(np.max(np.abs(rk4_amplification(h * lams))))


def rk4_versus_exact(params, h, case="lifting", variant="paper", window=RK4_WINDOW_S):
    """RK4 with step h and the exact solution on the same grid 0, h, ..., ≈window.

    Overflow in an unstable run is not an error here: it is silenced and the
    samples from the first non-finite one on are returned as NaN.

    Parameters
    ----------
    params : CraneParameters
    h : float
        RK4 step (= output step) [s].
    case, variant : str
    window : float
        End of the comparison [s].

    Returns
    -------
    (rk4, exact, error) : (Result, Result, float)
        ``error`` = max |q1,RK4 − q1,exact| over the window [m] (``inf`` if
        RK4 overflowed).
    """
    exact = solve(params, case, variant=variant, method="exact", t_end=window, dt=h)
    with np.errstate(over="ignore", invalid="ignore"):
        rk4 = solve(params, case, variant=variant, method="rk4", t_end=window, dt=h)
        diff = np.abs(rk4.x[0] - exact.x[0])
    if not np.all(np.isfinite(rk4.x)):
        bad = np.flatnonzero(~np.all(np.isfinite(rk4.x), axis=0))[0]
        rk4.x[:, bad:] = np.nan
        return rk4, exact, math.inf
    return rk4, exact, float(np.max(diff))


def convergence(params, steps_ms=RK4_STEPS_MS, case="lifting", variant="paper", window=RK4_WINDOW_S):
    """RK4's error max |Δq1| [m] for each step of ``steps_ms`` [ms]; returns (h [s], error [m])."""
    h = np.asarray(steps_ms, dtype=float) * 1e-3
    errors = np.array([rk4_versus_exact(params, hi, case, variant, window)[2] for hi in h])
    return h, errors


def observed_order(h, error):
    """Slope of log(error) over log(h) by least squares [-] (4 for RK4)."""
    return float(np.polyfit(np.log(h), np.log(error), 1)[0])


@lru_cache(maxsize=None)
def _reference_peak(params):
    return solve(params, "lifting").summary.q1_max_m


@lru_cache(maxsize=1)
def _table1():
    return CraneParameters.from_table1()


def lifting_reference_peak(params=None):
    """The Table-1 lifting peak q1,max [m] of the paper's model (1.911 mm).

    It is where the stress scale is calibrated on the paper's σ_u = 80.64 MPa.
    """
    return _reference_peak(params or _table1())


def girder_stress(q1_max, params_ref=None):
    """Stress σ [Pa] at a peak deflection q1_max [m], calibrated on σ_u = 80.64 MPa.

    σ = σ_u · q1_max / q1_max,ref with the Table-1 lifting peak as reference
    (:func:`crane.analysis.stress.stress`). Stress per deflection is a property of the
    girder, so one calibration serves every slider setting and both cases.
    Like q1, σ is measured from the girder already deflected by its own weight.
    """
    return float(stress(q1_max, lifting_reference_peak(params_ref)))


def braking_masses(params):
    """Masses [kg] behind the drum stop: the model's m2 + m3 and eq. (9)'s m2 + J_k."""
    return {"model": params.m2 + params.m3_braking, "brake_rule": params.m2 + params.brake_inertia}


def own_weight_offset(q1_lifting, q1_braking, sigma_u=SIGMA_LIFTING_PAPER, sigma_k=SIGMA_BRAKING_PAPER):
    """The constant stress σ0 [Pa] that would make σ = σ0 + k·q1 fit both of the paper's stresses.

    A hypothesis, not a finding: the paper does not say whether its σ_u and
    σ_k include a part that does not scale with the model's q1 (the crane's
    own weight, model notes). Solving σ0 + k q1,l = σ_u, σ0 + k q1,b = σ_k
    gives the σ0 and k [Pa/m] such an offset would need.

    Returns
    -------
    (sigma0, k) : tuple of float
        [Pa], [Pa/m]
    """
    k = (sigma_u - sigma_k) / (q1_lifting - q1_braking)
    return sigma_u - k * q1_lifting, k


def end_time(params, case):
    """Length of the plotted run [s]: the start and its ring-down, or the drum stop and 2 s more."""
    if case == "lifting":  # in steps of 1.5 s, so that most T moves keep the time axis
        return max(3.0, 1.5 * math.ceil((params.T + 1.5) / 1.5 - 1e-9))
    return default_t_end(params, case)


# -- the floor under a lowering load --------------------------------------------

#: The braking explorer's derived lifting height is rounded up to this step [m].
HEIGHT_ROUNDING_M = 0.5

#: Sliders the derived lifting height must leave room for (all their extremes).
BRAKING_BOX = ("t_k", "rope_length", "load", "speed")


def ground_clearance(result):
    r"""How far a lowering run takes the load, and what keeps it above the ground.

    The lifting height H (floor to the rope's upper end, eqs. 18-19) does not
    enter the equations of motion (27); it only shifts the load height
    :math:`y_2 = H - q_1 - (l + q_3) - q_2 - f_{st}`. The load starts at
    :math:`y_2(0) = H - l - f_{st} - q_{1st}` and sinks by
    :math:`d = y_2(0) - y_{2,min}`, nearly all of it the drum's travel
    :math:`q_3 \approx v\,t_{stop}/2` up to the drum stop. With the slider
    rule of eq. (9), :math:`t_{stop} = t_k (m_2 + m_3)/(m_2 + J_k)` does not
    depend on v, so d grows in proportion to :math:`v\,t_k`.

    Parameters
    ----------
    result : Result
        A braking run.

    Returns
    -------
    dict
        ``lowest_m``: :math:`y_{2,min}` [m]; ``start_m``: :math:`y_2(0)` [m];
        ``sink_m``: d [m]; ``H_needed_m``: :math:`H - y_{2,min}`, the
        smallest lifting height for which this very run stays above the
        ground [m] (exact, H moves nothing else); ``t_k_max_s`` and
        ``speed_max_m_s``: the longest braking time [s] and highest speed
        [m/s] that keep the load above the ground at this H, each alone,
        from the proportionality :math:`d \propto v t_k`
        (:math:`t_k\,y_2(0)/d`, an estimate; None if the load starts at or
        below the ground); ``rope_max_m``: the longest rope for which it
        stays above, :math:`l + y_{2,min}` [m] (a shorter rope also
        stretches less; None if <= 0).

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> from crane.numerics.solvers import solve
    >>> c = ground_clearance(solve(CraneParameters.from_table1().varied(t_k=2.0), "braking"))
    >>> round(c["lowest_m"], 3), round(c["H_needed_m"], 3), round(c["t_k_max_s"], 2)
    (-0.322, 2.322, 1.21)
    """
    p, s = result.params, result.summary
    lowest = float(s.load_height_min_m)
    start = p.H - p.l - p.f_st - p.q1_static
    sink = start - lowest
    can_scale = start > 0 and sink > 0
    rope = p.l + lowest
    return {
        "lowest_m": lowest, "start_m": start, "sink_m": sink, "H_needed_m": p.H - lowest,
        "t_k_max_s": p.t_k * start / sink if can_scale else None,
        "speed_max_m_s": p.v_diz * start / sink if can_scale else None,
        "rope_max_m": rope if rope > 0 else None,
    }


def _on_grid(value, spec, up):
    """``value`` rounded up or down to a slider's grid (min + k*step)."""
    k = (value - spec.min) / spec.step
    k = math.ceil(k - 1e-9) if up else math.floor(k + 1e-9)
    return round(spec.min + k * spec.step, 10)


def ground_advice(result, specs=None):
    """Slider settings, each alone, that keep the load of a braking run above the ground.

    Parameters
    ----------
    result : Result
        A braking run.
    specs : dict of SliderSpec, optional
        Slider ranges and steps (default :data:`crane.notebook.widgets.SLIDERS`).

    Returns
    -------
    list of (str, float)
        Empty if the load stays above the ground. Otherwise ``("H", value)``
        first (:func:`ground_clearance`'s ``H_needed_m`` rounded up to the
        slider's step; it may exceed the slider's range, so check), then
        those of ``("t_k", ...)``, ``("speed", ...)``, ``("rope_length", ...)``
        rounded down to their steps that lie within their sliders' ranges, in
        screen units [m], [s], [m/s], [m].
    """
    specs = specs or SLIDERS
    c = ground_clearance(result)
    if c["lowest_m"] >= 0:
        return []
    advice = [("H", _on_grid(c["H_needed_m"], specs["H"], up=True))]
    for name, key in (("t_k", "t_k_max_s"), ("speed", "speed_max_m_s"), ("rope_length", "rope_max_m")):
        if c[key] is None:
            continue
        value = _on_grid(c[key], specs[name], up=False)
        if value >= specs[name].min:
            advice.append((name, value))
    return advice


@lru_cache(maxsize=None)
def _braking_height(params, dt):
    specs = [SLIDERS[name] for name in BRAKING_BOX]
    # H only shifts y2 (H - y2,min does not depend on it): any H that takes the longest rope will do
    params = params.with_values(H=max(params.H, SLIDERS["rope_length"].max))
    needed = 0.0
    for corner in itertools.product(*[(spec.min, spec.max) for spec in specs]):
        p = params.varied(**dict(zip(BRAKING_BOX, corner)))
        run = solve(p, "braking", method="exact", t_end=end_time(p, "braking"), dt=dt)
        needed = max(needed, ground_clearance(run)["H_needed_m"])
    return needed


def braking_height(params=None, dt=1e-3):
    """The braking explorer's default lifting height H [m]: room for every slider setting.

    The lowest load height over the 16 extremes of the sliders t_k, rope
    length, load and speed (the load sinks furthest with the longest t_k,
    the highest speed and, as m3 > J_k, the lightest load), turned into the
    H that keeps every one of those runs above the ground
    (:func:`ground_clearance`), rounded up to :data:`HEIGHT_ROUNDING_M`,
    never below ``params.H``. Table 1: 13.5 m (t_k = 5 s, v = 0.5 m/s,
    m2 = 25 kg, l = 2 m: the drum stops after 45.7 s and 11.4 m); Table 1's
    own H = 2 m leaves room only for its own run (t_k = 1 s sinks 0.41 m of
    the 0.5 m below a 1.5 m rope).

    Parameters
    ----------
    params : CraneParameters, optional
        Reference set (default Table 1).
    dt : float
        Output step of the runs [s].
    """
    params = params or _table1()
    needed = _braking_height(params, dt)
    return max(params.H, HEIGHT_ROUNDING_M * math.ceil(needed / HEIGHT_ROUNDING_M - 1e-9))


# -- figures --------------------------------------------------------------------



def fit_y(ax, *arrays, margin=0.08, floor=None, sticky=True):
    """Set y-limits to the range of the given arrays (NaN ignored) with a margin.

    ``sticky``: keep the current limits while the data stays inside them and
    fills at least 60 % of them, so that most slider moves keep the frame and
    only the curves are redrawn (blitting).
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
        # so that the axes do not jump at every step (and the frame can stay, see use_blit)
        ahead = 2.5 * pad
        ax.set_ylim(lo - pad - (ahead if lo < now_lo else 0.0), hi + pad + (ahead if hi > now_hi else 0.0))
        return
    ax._crane_fitted = True
    ax.set_ylim(lo - pad, hi + pad)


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
        self.use_blit(self.moving_artists())
        self.update()

    def default_values(self):
        """Slider values (screen units) of the reference set."""
        p = self.base
        return {"T": p.T, "t_k": p.t_k, "rope_length": p.l, "load": p.m2, "speed": p.v_diz}

    # -- state ------------------------------------------------------------------
    def params(self):
        """The parameter set of the sliders (propagation rules of ``varied``)."""
        return self.base.varied(**{name: s.value for name, s in self.sliders.items()})

    def solve(self):
        p = self.params()
        return solve(p, self.case, variant=self.variant.value, method=self.method,
                     t_end=end_time(p, self.case), dt=self.dt)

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
                                top=0.87, wspace=0.45, hspace=0.5)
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
        # no legend: the y-labels carry the colours of their curves (legends are slow to redraw)
        from matplotlib.ticker import MaxNLocator  # here: the physics helpers need no matplotlib

        for ax in (self.ax_q1, self.ax_zoom, self.ax_S, self.ax_q2, self.ax_drum, self.ax_q3):
            # few tick labels: text is most of the cost of a redraw
            ax.yaxis.set_major_locator(MaxNLocator(nbins=5))
            if ax is not self.ax_q3:  # one grid per panel
                ax.grid(True, lw=0.4, alpha=0.5)

    def title(self):
        return ""

    def moving_artists(self):
        """The artists an update moves (redrawn alone while the frame stays)."""
        return [self.q1_line, self.static_line, self.peak_marker, self.zoom_line, self.zoom_static,
                self.zoom_peak, self.S_line, self.weight_line, self.weight_text, self.q2_line,
                self.q3dot_line, self.q3_line]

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

    def moving_artists(self):
        return [*super().moving_artists(), self.T_line, self.speed_line, self.speed_text]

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

    def readout_rows(self, result):
        p = result.params
        rows = self.common_rows(result)
        rows += [
            ("dynamic drive force F<sub>din</sub> (eq. 8, slider rule)", f"{p.F_din * KN:.3f} kN"),
            ("drum speed at t = T", f"{self.drum_speed_after_start(result):.3f} m/s "
                                   f"<small>(nominal v = {p.v_diz:.2f} m/s)</small>"),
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

    def moving_artists(self):
        return [*super().moving_artists(), *self.stop_lines, self.tk_line, self.held_span,
                self.held_span_drum, *self.phase_texts]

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
