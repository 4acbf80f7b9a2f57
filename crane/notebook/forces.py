"""Helpers and interactive figures of notebooks 03-05: damping, the equations of
motion, and the drive and brake forces.

Three parts:

- Pure helpers (numpy, sympy; no plotting): what Table 1's forces do in the
  model (the drum speed reached at T from the momentum balance, the forces
  that would reach the speed v in T or stop the drum in t_k, the time the drum
  really stops), the girder's dynamic factor against its damping, the rope's
  damping ratio against rope length, the sympy mass matrix from the
  kinematics and a LaTeX printer with dots for time derivatives.
- :class:`DampingExplorer` (notebook 03): the girder's free decay with the
  peaks marked, the decrement measured on it and b1 recovered through eq. (4)
  and exactly.
- :class:`GirderIdentityExplorer` (notebook 04): q1 of the three-mass model
  beside q1 of the girder equation m1 q̈1 + b1 q̇1 + c1 q1 = F_p alone, for
  the paper's model and the rope-loaded extension, with a rope-length slider.
- :class:`ForcesExplorer` (notebook 05): drive and brake forces and the drum
  speed they produce, with sliders T, t_k and v.

Each figure is built once; a slider change re-solves and updates the artists
in place (:class:`crane.notebook.widgets.LiveFigure`).

References
----------
.. [1] The paper of this workbook, "Mathematical modelling of bridge crane
   dynamics for the time of non-stationary regimes of working hoist mechanism".
.. [2] Notebook 04 and ``crane/physics/derivation.py`` (misprints, the girder identity);
   ``CraneParameters.varied`` (the slider rules).
"""
import numpy as np

from crane.physics.decay import (decrement_from_damping_ratio, free_decay, girder_response,
                    measure_log_decrement)
from crane.params.errors import CraneInputError
from crane.physics.formulas import damping_ratio, drive_force, girder_damping, log_decrement
from crane.params.parameters import CraneParameters
from crane.figures.plotting import live_figure
from crane.params.units import KN, MM
from crane.notebook.widgets import LiveFigure, SliderSpec, make_slider, readout_table


# =============================================================================
# What the forces do: momentum balance of the drum coordinate
# =============================================================================
def drive_impulse(params, t):
    """Impulse of the excess drive force, ∫₀ᵗ (F_p − Q) dt' [N s].

    With eq. (5) held at Q after T: F_din (t − t³/(3T²)) for t <= T and
    (2/3) F_din T afterwards.

    Parameters
    ----------
    params : CraneParameters
    t : float or array
        Time [s].

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> float(drive_impulse(p, 1.5)), float(drive_impulse(p, 9.0))
    (1000.0, 1000.0)
    """
    p = params
    t = np.minimum(np.asarray(t, dtype=float), p.T)
    return p.F_din * (t - t**3 / (3.0 * p.T**2))


def q3_momentum(result):
    """Generalized momentum of the drum coordinate, p3 = ∂E_k/∂q̇3 [N s].

    p3 = (M q̇)_3, the third row of the mass matrix times the velocities;
    for the paper's lifting model p3 = (m2 + m3)(q̇3 − q̇1) − m2 q̇2. No
    spring or damper acts on q3, so the third Lagrange equation (10) reads
    dp3/dt = F_p − Q (lifting) or m2 g − F_k (lowering, while the brake
    slips): p3 is the impulse of the net drive or brake force, exactly.

    Parameters
    ----------
    result : Result
        A solution of :func:`crane.numerics.solvers.solve`.

    Returns
    -------
    p3 : ndarray
        [N s] at ``result.t``.
    """
    return result.model.mass_matrix[2] @ result.qd


def drum_speed_at_T(params):
    """Drum speed [m/s] the drive of eq. (5) gives the paper's model, from the momentum balance.

    Integrating the third line of (23) from 0 to T (see :func:`q3_momentum`):
    (m2 + m3)(q̇3 − q̇1) − m2 q̇2 = ∫(F_p − Q) dt = (2/3) F_din T. The girder
    and rope velocities q̇1, q̇2 are small, so

    .. math:: \\dot q_3(T) \\approx \\frac{2}{3}\\,\\frac{F_{din} T}{m_2 + m_3}.

    After T the drive holds F_p = Q, the momentum stays constant and, once
    the girder and the rope have settled, the drum runs at exactly this
    speed. At T itself q̇3 differs from it by q̇1 + m2 q̇2/(m2 + m3): 0.3 %
    with Table 1, a few per cent for short T (the girder is still unloading).

    With Table 1: (2/3)·1000 N·1.5 s / 4400 kg = 0.227 m/s, not the
    hoisting speed v = 0.14 m/s: eq. (8) sizes F_din as a *mean* excess force
    for an effective mass m2 + J_d = 10714 kg, while eq. (5) has the mean
    (2/3) F_din and the model accelerates m2 + m3 = 4400 kg.

    Examples
    --------
    >>> round(drum_speed_at_T(CraneParameters.from_table1()), 4)
    0.2273
    """
    p = params
    return float(2.0 / 3.0 * p.F_din * p.T / (p.m2 + p.m3_lifting))


def drive_force_for_speed(params, v=None):
    """F_din [N] with which eq. (5) brings the paper's model to the speed v in T.

    .. math:: F_{din} = \\frac{3}{2}\\,\\frac{(m_2 + m_3)\\,v}{T}

    (momentum balance, :func:`drum_speed_at_T`): the drum runs at v once the
    start is over. Table 1: 616 N instead of its 1000 N.

    Parameters
    ----------
    params : CraneParameters
    v : float, optional
        Target speed [m/s]; default the hoisting speed v_diz.

    Examples
    --------
    >>> round(drive_force_for_speed(CraneParameters.from_table1()), 1)
    616.0
    """
    p = params
    v = p.v_diz if v is None else float(v)
    return float(1.5 * (p.m2 + p.m3_lifting) * v / p.T)


def brake_force_for_stop(params, v=None):
    """Brake force F_k [N] that stops the lowering load from speed v in t_k.

    Integrating the third line of (27) (accelerations) while the brake
    slips: (m2 + m3)(q̇3 + q̇1) + m2 q̇2 changes by (m2 g − F_k) t. To take
    q̇3 from v to 0 in t_k, with the small girder and rope velocities
    neglected:

    .. math:: F_k = m_2 g + \\frac{(m_2 + m_3)\\,v}{t_k}

    Table 1 (m3 = 2980 kg for braking): 2904.7 N, where eq. (9)'s rule gives
    2530 N.

    Examples
    --------
    >>> round(brake_force_for_stop(CraneParameters.from_table1()), 1)
    2904.7
    """
    p = params
    v = p.v_diz if v is None else float(v)
    return float(p.m2 * p.g + (p.m2 + p.m3_braking) * v / p.t_k)


def drum_stop_time(params):
    """Time [s] at which the brake force F_k stops the drum, from the momentum balance.

    .. math:: t_{stop} \\approx \\frac{(m_2 + m_3)\\,v}{F_k - m_2 g}

    (see :func:`brake_force_for_stop`). With the slider rule
    F_k = m2 g + (v/t_k)(m2 + J_k) this is t_k (m2 + m3)/(m2 + J_k):
    5.83 t_k with Table 1, whatever the speed.

    Raises
    ------
    CraneInputError
        If F_k <= m2 g: the brake cannot stop the load.

    Examples
    --------
    >>> round(drum_stop_time(CraneParameters.from_table1()), 3)
    5.835
    """
    p = params
    excess = p.F_k - p.m2 * p.g
    if excess <= 0:
        raise CraneInputError(f"F_k = {p.F_k} N does not exceed the load weight m2 g = {p.m2 * p.g} N; "
                              "the brake never stops the drum")
    return float((p.m2 + p.m3_braking) * p.v_diz / excess)


def drive_effective_mass(params):
    """m2 + J_d [kg]: the mass eq. (8) accelerates to v in T, F_din T / v (slider rule)."""
    return params.m2 + params.drive_inertia


def brake_effective_mass(params):
    """m2 + J_k [kg]: the mass eq. (9) stops from v in t_k, (F_k − m2 g) t_k / v (slider rule)."""
    return params.m2 + params.brake_inertia


def value_at(t, y, t0):
    """Linear interpolation of a sampled series y(t) at t0 (the sample itself on the grid)."""
    return float(np.interp(t0, t, y))


# =============================================================================
# Damping: the girder's ψ against its damping, the rope's damping ratio
# =============================================================================
def with_girder_damping(params, zeta, m1=None):
    """A copy of the parameters whose girder has the damping ratio ζ [-] (and mass m1 [kg]).

    b1 = 2ζ√(c1 m1) [N s/m].
    """
    m1 = params.m1 if m1 is None else float(m1)
    return params.with_values(m1=m1, b1=2.0 * float(zeta) * np.sqrt(params.c1 * m1))


def psi_versus_girder_damping(params, zetas, case="lifting", dt=1e-3):
    """Girder dynamic factor ψ = q1,max / q1st for each girder damping ratio.

    Parameters
    ----------
    params : CraneParameters
    zetas : array
        Girder damping ratios ζ = b1/(2√(c1 m1)) [-].
    case : {"lifting", "braking"}
    dt : float
        Output step of the solver [s] (peaks are refined between samples).

    Returns
    -------
    psi : ndarray
        [-], from :func:`crane.numerics.solvers.solve` (exact method).
    """
    from crane.numerics.solvers import solve

    return np.array([solve(with_girder_damping(params, z), case, dt=dt).summary.psi_girder
                     for z in np.atleast_1d(zetas)])


def psi_step_estimate(params, zeta, case="lifting"):
    """ψ of the girder equation for a sudden force step, 1 + (ΔF/Q)(1 + e^{−δ/2}).

    In the paper's model the girder obeys m1 q̈1 + b1 q̇1 + c1 q1 = F (model
    notes). At t = 0 the force jumps from Q by ΔF = F_din (lifting) or
    F_k − Q (lowering) and then changes slowly compared with the girder's
    period, so the first peak, half a damped period later, overshoots the
    new static deflection by the fraction e^{−δ/2} with the exact decrement
    δ = 2πζ/√(1−ζ²).

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> round(float(psi_step_estimate(p, damping_ratio(p.b1, p.m1, p.c1))), 3)
    1.473
    """
    p = params
    step = p.F_din if case == "lifting" else p.F_k - p.Q
    delta = decrement_from_damping_ratio(zeta)
    return 1.0 + step / p.Q * (1.0 + np.exp(-delta / 2.0))


def rope_damping_table(params, lengths, case="lifting"):
    """Rope stiffness, damping and damping ratio of the rope mode against rope length (slider rule).

    In the paper's model the rope mode is uncoupled from the girder (model
    notes; notebook 02): the load m2 and the mechanism m3 swing against each
    other on the rope, so the mode's mass is the reduced mass
    m_r = m2 m3/(m2 + m3) of the case (m3 of Table 1 for acceleration or for
    braking), and its damping ratio is

    .. math:: \\zeta_2 = \\frac{b_2}{2\\sqrt{c_{ue}\\,m_r}}, \\qquad
              m_r = \\frac{m_2 m_3}{m_2 + m_3}.

    Table 1 (l = 1.5 m): ζ2 = 0.1545 lifting, 0.1562 braking. The load on a
    fixed support (m3 → ∞, m_r → m2) would give b2/(2√(c_ue m2)) = 0.150:
    column ``zeta2_fixed_support``. c_ue = E_u A_u / l (eq. 3) and b2 scales
    like c_ue, so both ratios grow like 1/√l.

    Parameters
    ----------
    params : CraneParameters
    lengths : array
        Rope lengths l [m].
    case : {"lifting", "braking"}
        Which m3 of Table 1 enters the reduced mass.

    Returns
    -------
    pandas.DataFrame
        Columns ``l_m``, ``c_ue_kN_cm``, ``b2_kNs_cm``, ``m_r_kg`` (the rope
        mode's reduced mass), ``zeta2`` [-] (the rope mode's damping ratio,
        with m_r), ``zeta2_fixed_support`` [-] (with m2 alone),
        ``delta2_exact`` (the decrement a free decay of the rope mode shows,
        2πζ2/√(1−ζ2²)) and ``delta2_eq4`` (what eq. (4)'s form π b2/√(c_ue m_r)
        assigns, 2πζ2).

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> df = rope_damping_table(p, [1.5])
    >>> round(float(df.zeta2[0]), 4), round(float(df.zeta2_fixed_support[0]), 4)
    (0.1545, 0.15)
    >>> round(float(rope_damping_table(p, [1.5], case="braking").zeta2[0]), 4)
    0.1562
    """
    import pandas as pd

    from crane.physics.model import CASES, check_choice

    check_choice("case", case, CASES)
    rows = []
    for l in np.atleast_1d(lengths):
        q = params.varied(rope_length=float(l))
        m3 = q.m3(case)
        m_r = q.m2 * m3 / (q.m2 + m3)
        zeta = float(damping_ratio(q.b2, m_r, q.c_ue))
        rows.append({"l_m": float(l), "c_ue_kN_cm": q.c_ue / 1e5, "b2_kNs_cm": q.b2 / 1e5, "m_r_kg": m_r,
                     "zeta2": zeta, "zeta2_fixed_support": float(damping_ratio(q.b2, q.m2, q.c_ue)),
                     "delta2_exact": float(decrement_from_damping_ratio(zeta)),
                     "delta2_eq4": float(log_decrement(q.b2, m_r, q.c_ue))})
    return pd.DataFrame(rows)


# =============================================================================
# Equations of motion: sympy helpers for notebook 04
# =============================================================================
def symbolic_mass_matrix(case="lifting", variant="paper"):
    """Kinematic matrix A (v = A q̇) and mass matrix Aᵀ diag(m1, m2, m3) A, in sympy.

    E_k = ½ Σ m_i v_i² (eq. 11) = ½ q̇ᵀ (Aᵀ diag(m) A) q̇, so the mass matrix
    follows from the velocities alone (eq. 12 for lifting).

    Returns
    -------
    (A, M) : tuple of sympy.Matrix
    """
    import sympy as sp

    from crane.physics import derivation as d
    from crane.physics.model import KINEMATICS, check_choice, CASES, VARIANTS

    check_choice("case", case, CASES)
    check_choice("variant", variant, VARIANTS)
    A = sp.Matrix(KINEMATICS[(case, variant)])
    return A, A.T * sp.diag(d.m1, d.m2, d.m3) * A


def dotted(expr):
    """Replace q_i(t) and its time derivatives by symbols q_i, q̇_i, q̈_i (for display)."""
    import sympy as sp

    from crane.physics import derivation as d

    subs = {}
    for i in range(3):
        subs[d.qdd[i]] = sp.Symbol(rf"\ddot{{q}}_{{{i + 1}}}")
        subs[d.qd[i]] = sp.Symbol(rf"\dot{{q}}_{{{i + 1}}}")
    for i in range(3):
        subs[d.q[i]] = sp.Symbol(f"q_{{{i + 1}}}")
    # second derivatives first, so that q̇ is not replaced inside q̈
    out = expr
    for old in list(d.qdd) + list(d.qd) + list(d.q):
        out = out.subs(old, subs[old]) if hasattr(out, "subs") else out
    return out


def latex_of(expr, rhs=None, collect=None):
    """LaTeX of a sympy expression with dots for time derivatives; ``expr = rhs`` if given.

    Parameters
    ----------
    expr : sympy expression
    rhs : sympy expression or number, optional
        Right side; ``"expr = rhs"`` is returned.
    collect : sequence, optional
        Terms to collect by (e.g. ``derivation.qdd``: one coefficient per
        acceleration, as the paper prints its equations).

    Examples
    --------
    >>> from crane.physics import derivation as d
    >>> latex_of(d.m1 * d.qd[0] ** 2)
    '\\\\dot{q}_{1}^{2} m_{1}'
    """
    import sympy as sp

    out = dotted(sp.expand(expr) if collect is not None else expr)
    if collect is not None:
        out = sp.collect(out, [dotted(c) for c in collect])
    text = sp.latex(out)
    if rhs is not None:
        text += " = " + sp.latex(dotted(rhs))
    return text


def kinetic_energy_latex(E_k):
    """E_k as the paper prints (13) and (25): ½[...] with one coefficient per product of velocities."""
    from crane.physics import derivation as d

    a, b, c = d.qd
    products = [a * a, b * b, c * c, a * b, a * c, b * c]
    return r"E_k = \frac{1}{2}\left[" + latex_of(2 * E_k, collect=products) + r"\right]"


# =============================================================================
# Girder identity: the three-mass model against the girder equation alone
# =============================================================================
def girder_equation_check(params, variant="paper", case="lifting", t_end=2.0, dt=5e-4):
    """q1 of the three-mass model beside q1 of the girder equation alone.

    Parameters
    ----------
    params : CraneParameters
    variant : {"paper", "rope-loaded"}
    case : {"lifting", "braking"}
        For braking the girder equation with F_k holds while the brake
        slips; keep ``t_end`` below the drum stop (5.83 s with Table 1).
    t_end, dt : float
        Length and step of the run [s].

    Returns
    -------
    dict
        ``result`` (the three-mass Result), ``t`` [s], ``q1_model`` and
        ``q1_girder`` [m] (:func:`crane.physics.decay.girder_response`),
        ``max_diff`` [m], and the residuals [N] of m1 q̈1 + b1 q̇1 + c1 q1
        against the hoist force (``residual_F``) and against the rope tension
        S (``residual_S``), each as its largest magnitude.
    """
    from crane.numerics.solvers import solve

    result = solve(params, case, variant=variant, t_end=t_end, dt=dt)
    p = params
    q1_girder = girder_response(p, result.t, case)
    lhs = p.m1 * result.qdd[0] + p.b1 * result.qd[0] + p.c1 * result.x[0]
    return {
        "result": result, "t": result.t, "q1_model": result.x[0], "q1_girder": q1_girder,
        "max_diff": float(np.max(np.abs(result.x[0] - q1_girder))),
        "residual_F": float(np.max(np.abs(lhs - result.hoist_force))),
        "residual_S": float(np.max(np.abs(lhs - result.rope_force))),
    }


# =============================================================================
# Interactive figures
# =============================================================================
class _SpecSliders(LiveFigure):
    """LiveFigure whose file names take the units from this explorer's own slider specs."""

    specs = {}

    def slider_values(self):
        from crane.notebook.widgets import SLIDERS

        out = {}
        for name, slider in self.sliders.items():
            spec = self.specs.get(name) or SLIDERS.get(name)
            out[name] = (slider.value, spec.unit if spec and spec.unit != "-" else "")
        return out


#: Sliders of :class:`DampingExplorer` (screen units).
DAMPING_SLIDERS = {
    "zeta": SliderSpec("girder damping ratio ζ", "-", 0.005, 0.70, 0.005, fmt=".3f"),
    "m1": SliderSpec("girder mass m1", "kg", 25.0, 300.0, 5.0, fmt=".0f"),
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
    lines : dict of Line2D
        ``"decay"``, ``"peaks"``, ``"envelope"`` (linear panel) and
        ``"log_decay"``, ``"log_peaks"``, ``"log_fit"`` (logarithmic panel).
    measurement : DecayMeasurement
    b1_true, b1_eq4, b1_exact : float
        [N s/m].
    psi_lifting : float
    """

    case = "decay"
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
        fig, (ax, ax_log) = live_figure(2, 1, (8.5, 4.8), margins=dict(left=0.1, right=0.97, bottom=0.11, top=0.94, hspace=0.12),
                                    sharex=True)
        x0_mm = self.x0 * MM
        self.lines = {}
        (self.lines["decay"],) = ax.plot([], [], color="C0", lw=1.8, label="girder deflection $x(t)$")
        (self.lines["envelope"],) = ax.plot([], [], color="0.5", ls=":", lw=1.2,
                                            label=r"envelope $\pm x_0 e^{-\zeta\omega_n t}/\sqrt{1-\zeta^2}$")
        (self.lines["peaks"],) = ax.plot([], [], "o", color="C3", ms=6, label="peaks found")
        ax.axhline(0.0, color="0.7", lw=0.8)
        ax.set_ylabel("Deflection from rest $x$ [mm]")
        ax.set_ylim(-1.1 * x0_mm, 1.5 * x0_mm)
        ax.legend(loc="upper right", fontsize=9, ncols=3)
        ax.set_title("Free decay of the girder released from $x_0$", fontsize=11)
        (self.lines["log_decay"],) = ax_log.semilogy([], [], color="C0", lw=1.2, label="$|x(t)|$")
        (self.lines["log_fit"],) = ax_log.semilogy([], [], color="C3", ls="--", lw=1.2,
                                                   label=r"$x_k = x_1 e^{-(k-1)\delta}$")
        (self.lines["log_peaks"],) = ax_log.semilogy([], [], "o", color="C3", ms=6, label="peaks found")
        ax_log.set_xlim(0.0, self.t[-1])
        ax_log.set_xlabel("Time $t$ [s]")
        ax_log.set_ylabel("$|x|$ [mm] (log scale)")
        ax_log.legend(loc="lower left", fontsize=9)
        for a in (ax, ax_log):
            a.grid(True, alpha=0.3)
        self.axes = (ax, ax_log)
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
        from crane.numerics.solvers import solve

        self.result = solve(with_girder_damping(self.params, zeta, m1), "lifting")
        self.psi_lifting = self.result.summary.psi_girder
        envelope = self.x0 * np.exp(-zeta * np.sqrt(c1 / m1) * self.t) / np.sqrt(1.0 - zeta**2) * MM
        self.lines["decay"].set_data(self.t, x * MM)
        self.lines["envelope"].set_data(np.r_[self.t, np.nan, self.t], np.r_[envelope, np.nan, -envelope])
        self.lines["peaks"].set_data(meas.t_peaks, meas.x_peaks * MM)
        self.lines["log_decay"].set_data(self.t, np.abs(x) * MM)
        self.lines["log_peaks"].set_data(meas.t_peaks, meas.x_peaks * MM)
        k = np.arange(meas.t_peaks.size)
        self.lines["log_fit"].set_data(meas.t_peaks, meas.x_peaks[0] * np.exp(-k * meas.delta) * MM)
        x0_mm = self.x0 * MM
        self.axes[1].set_ylim(min(1e-7 * x0_mm, 0.2 * float(meas.x_peaks.min()) * MM), 2.0 * x0_mm)
        self.axes[0].set_title(f"Free decay of the girder released from $x_0$ = {self.x0 * MM:.3f} mm "
                               f"(ζ = {zeta:.3f}, $f_n$ = {np.sqrt(c1 / m1) / (2 * np.pi):.1f} Hz)", fontsize=11)
        # rounded first (+ 0.0 turns −0.0 into 0.0) so that round-off never shows as "-0.0 %"
        err4 = round(100.0 * (self.b1_eq4 / b1 - 1.0), 1) + 0.0
        errx = round(100.0 * (self.b1_exact / b1 - 1.0), 1) + 0.0
        self.readout.value = readout_table([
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
    lines : dict of Line2D
        ``"paper"``, ``"girder"``, ``"rope"`` (top), ``"diff_paper"``,
        ``"diff_rope"`` (bottom).
    checks : dict
        ``"paper"`` and ``"rope-loaded"``: the dicts of :func:`girder_equation_check`.
    """

    case = "lifting"
    FLOOR_MM = 1e-16  # where exact agreement is drawn on the log scale

    def __init__(self, params=None, rope_length=None, t_end=2.0, dt=5e-4):
        self.params = params or CraneParameters.from_table1()
        self.t_end, self.dt = t_end, dt
        rope_length = self.params.l if rope_length is None else rope_length
        sliders = {"rope_length": make_slider("rope_length", rope_length)}
        fig, (ax, ax_d) = live_figure(2, 1, (8.5, 4.8), margins=dict(left=0.1, right=0.97, bottom=0.11, top=0.945, hspace=0.1),
                                   sharex=True, height_ratios=(3, 2))
        self.lines = {}
        (self.lines["paper"],) = ax.plot([], [], color="C0", lw=3.0, alpha=0.6,
                                         label="paper's model, 3 masses")
        (self.lines["girder"],) = ax.plot([], [], color="k", ls="--", lw=1.2,
                                          label=r"girder alone: $m_1\ddot q_1+b_1\dot q_1+c_1q_1=F_p$")
        (self.lines["rope"],) = ax.plot([], [], color="C1", lw=1.6, label="rope-loaded variant (extension)")
        ax.axhline(self.params.q1_static * MM, color="0.5", ls=":", lw=1, label="static $q_{1st}$")
        ax.set_ylabel("Girder deflection $q_1$ [mm]")
        ax.legend(loc="upper right", fontsize=9)
        ax.set_title("Lifting: girder deflection", fontsize=11)
        (self.lines["diff_paper"],) = ax_d.semilogy([], [], color="C0", lw=1.4, label="paper's model")
        (self.lines["diff_rope"],) = ax_d.semilogy([], [], color="C1", lw=1.4, label="rope-loaded variant")
        ax_d.set_ylim(self.FLOOR_MM / 3, 10.0)
        ax_d.set_xlim(0.0, t_end)
        ax_d.set_xlabel("Time $t$ [s]")
        ax_d.set_ylabel(r"$|q_{1,\mathrm{model}} - q_{1,\mathrm{girder}}|$ [mm]")
        ax_d.legend(loc="lower right", fontsize=9)
        for a in (ax, ax_d):
            a.grid(True, alpha=0.3)
        self.axes = (ax, ax_d)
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
        t = paper["t"]
        self.lines["paper"].set_data(t, paper["q1_model"] * MM)
        self.lines["girder"].set_data(t, paper["q1_girder"] * MM)
        self.lines["rope"].set_data(t, rope["q1_model"] * MM)
        floor = self.FLOOR_MM
        self.lines["diff_paper"].set_data(t, np.maximum(np.abs(paper["q1_model"] - paper["q1_girder"]) * MM, floor))
        self.lines["diff_rope"].set_data(t, np.maximum(np.abs(rope["q1_model"] - rope["q1_girder"]) * MM, floor))
        ys = np.r_[paper["q1_model"], rope["q1_model"]] * MM
        lo, hi = float(ys.min()), float(ys.max())
        pad = 0.08 * (hi - lo)
        self.axes[0].set_ylim(lo - pad, hi + 2.5 * pad)
        sp, sr = paper["result"].summary, rope["result"].summary
        self.readout.value = readout_table([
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
    speed at T (:func:`drum_speed_at_T`), the target speed v, the forces that
    would reach v in T or stop the drum in t_k (:func:`drive_force_for_speed`,
    :func:`brake_force_for_stop`) and the drum stop (simulated and from
    :func:`drum_stop_time`).

    Attributes
    ----------
    lines : dict of Line2D
        ``"F_p"``, ``"F_p_needed"``, ``"q3dot_lift"``, ``"v_target_lift"``,
        ``"momentum_T"`` (marker), ``"F_k"`` (simulated force on the rope:
        F_k while the brake slips, then its holding force), ``"F_k_needed"``,
        ``"q3dot_brake"``, ``"intended_brake"`` (v(1 − t/t_k)), ``"stop"`` (marker).
    lifting, braking : Result
    values : dict
        The readout's numbers in SI (``F_din``, ``F_k``, ``v_T_momentum``,
        ``v_T_simulated``, ``F_din_needed``, ``F_k_needed``, ``stop_predicted``,
        ``stop_simulated``).
    """

    case = "forces"

    def __init__(self, params=None, dt=1e-3):
        self.params = params or CraneParameters.from_table1()
        self.dt = dt
        p = self.params
        sliders = {"T": make_slider("T", p.T), "t_k": make_slider("t_k", p.t_k),
                   "speed": make_slider("speed", p.v_diz)}
        fig, axes = live_figure(2, 2, (8.8, 4.8), margins=dict(left=0.07, right=0.985, bottom=0.11, top=0.95,
                                                         wspace=0.2, hspace=0.1), sharex="col")
        (af, ab), (vf, vb) = axes
        self.lines = {}
        (self.lines["F_p"],) = af.plot([], [], color="C0", lw=2.0, label="$F_p$, eq. (5), held at $Q$ after $T$")
        (self.lines["F_p_needed"],) = af.plot([], [], color="C2", ls="--", lw=1.4,
                                              label=r"$F_p$ with $F_{din}=\frac{3}{2}(m_2+m_3)v/T$")
        self.q_lines = [af.axhline(p.Q * KN, color="0.5", ls=":", lw=1, label="$Q = m_2 g$"),
                        ab.axhline(p.Q * KN, color="0.5", ls=":", lw=1, label="$Q = m_2 g$")]
        self.T_lines = [af.axvline(p.T, color="0.6", lw=0.8), vf.axvline(p.T, color="0.6", lw=0.8)]
        af.set_title("Lifting: drive force", fontsize=11)
        (self.lines["q3dot_lift"],) = vf.plot([], [], color="C0", lw=2.0, label=r"$\dot q_3$, paper's model")
        (self.lines["v_target_lift"],) = vf.plot([], [], color="k", ls="--", lw=1.0, label="hoisting speed $v$")
        (self.lines["momentum_T"],) = vf.plot([], [], "D", color="C3", ms=7,
                                              label=r"momentum balance: $\frac{2}{3}F_{din}T/(m_2+m_3)$")
        (self.lines["F_k"],) = ab.plot([], [], color="C1", lw=2.0, label="brake: $F_k$, then holding force")
        (self.lines["F_k_needed"],) = ab.plot([], [], color="C2", ls="--", lw=1.4,
                                              label=r"$F_k = m_2g+(m_2+m_3)v/t_k$")
        ab.set_title("Lowering: brake force", fontsize=11)
        (self.lines["q3dot_brake"],) = vb.plot([], [], color="C1", lw=2.0, label=r"$\dot q_3$, paper's model")
        (self.lines["intended_brake"],) = vb.plot([], [], color="k", ls="--", lw=1.0,
                                                  label="stop in $t_k$ (intended)")
        (self.lines["stop"],) = vb.plot([], [], "D", color="C3", ms=7, label="drum stops (simulated)")
        self.tk_lines = [ab.axvline(p.t_k, color="0.6", lw=0.8), vb.axvline(p.t_k, color="0.6", lw=0.8)]
        for a in (af, ab):
            a.set_ylabel("Force on the rope [kN]")
        for a in (vf, vb):
            a.set_ylabel(r"Drum speed $\dot q_3$ [m/s]")
            a.set_xlabel("Time $t$ [s]")
        for a in axes.flat:
            a.grid(True, alpha=0.3)
            a.legend(loc="upper right", fontsize=8.5)
        self.axes = axes
        super().__init__(sliders, fig)
        self.update()

    def current_params(self):
        """The slider's parameter set (F_din and F_k follow the propagation rules)."""
        s = self.sliders
        return self.params.varied(T=s["T"].value, t_k=s["t_k"].value, speed=s["speed"].value)

    def update(self):
        from crane.numerics.solvers import solve

        p = self.current_params()
        stop_pred = drum_stop_time(p)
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
        stop_sim = brake.summary.drum_stop_s
        t = lift.t
        self.lines["F_p"].set_data(t, drive_force(t, p.Q, p.F_din, p.T) * KN)
        self.lines["F_p_needed"].set_data(t, drive_force(t, p.Q, F_needed, p.T) * KN)
        self.lines["q3dot_lift"].set_data(t, lift.x[5])
        self.lines["v_target_lift"].set_data([0.0, t_lift], [v, v])
        self.lines["momentum_T"].set_data([p.T], [v_T])
        tb = brake.t
        self.lines["F_k"].set_data(tb, brake.hoist_force * KN)
        self.lines["F_k_needed"].set_data([0.0, p.t_k, p.t_k, t_brake],
                                          np.array([Fk_needed, Fk_needed, p.Q, p.Q]) * KN)
        self.lines["q3dot_brake"].set_data(tb, brake.x[5])
        self.lines["intended_brake"].set_data([0.0, p.t_k, t_brake], [v, 0.0, 0.0])
        self.lines["stop"].set_data([stop_sim] if stop_sim is not None else [], [0.0] if stop_sim is not None else [])
        for line in self.T_lines:
            line.set_xdata([p.T, p.T])
        for line in self.tk_lines:
            line.set_xdata([p.t_k, p.t_k])
        (af, ab), (vf, vb) = self.axes
        af.set_xlim(0.0, t_lift)
        ab.set_xlim(0.0, t_brake)
        forces_l = np.r_[p.Q, p.Q + p.F_din, p.Q + F_needed] * KN
        af.set_ylim(0.95 * forces_l.min(), forces_l.min() + 1.35 * (forces_l.max() - forces_l.min()))
        fb = brake.hoist_force * KN
        lo, hi = min(fb.min(), p.Q * KN), max(fb.max(), Fk_needed * KN)
        ab.set_ylim(lo - 0.05 * (hi - lo), hi + 0.45 * (hi - lo))
        top_l = max(lift.x[5].max(), v, v_T)
        vf.set_ylim(-0.05 * top_l, 1.45 * top_l)
        vb.set_ylim(-0.05 * v, 1.45 * v)
        self.values = {"F_din": p.F_din, "F_k": p.F_k, "v_T_momentum": v_T, "v_T_simulated": v_T_sim,
                       "v_settled_simulated": v_settled,
                       "F_din_needed": F_needed, "F_k_needed": Fk_needed,
                       "stop_predicted": stop_pred, "stop_simulated": stop_sim}
        stop_text = f"{stop_sim:.2f} s" if stop_sim is not None else "not within the run"
        self.readout.value = readout_table([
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
