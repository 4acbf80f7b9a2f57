"""Lift-off from the ground: the case the standards' hoisting factor is made for.

The load rests on the ground, the rope is taut at zero force and the drum
reels in. The load lifts off when the rope force S reaches its weight m2 g and
then hangs freely on the rope. The model is built on the kinematics of the
``"rope-loaded"`` variant of :mod:`crane.physics.model` (lifting: v1 = q̇1,
v2 = q̇1 + q̇2 − q̇3, v3 = q̇3), in which the girder carries the rope tension:
m1 q̈1 + b1 q̇1 + c1 q1 = S. It is an extension of the paper, whose lifting
case starts with the load already hanging (docs/model-notes.md, "Dynamic factors").

Coordinates as in :mod:`crane.physics.model` (SI): q1 girder deflection [m], measured
from the girder deflected by its own weight; q2 rope elongation beyond the
static stretch f_st = m2 g / c_ue [m]; q3 drum travel reduced to the rope,
reeled in [m]. The rope force is S = c_ue (q2 + f_st) + b2 q̇2, so that
S − m2 g = c_ue q2 + b2 q̇2 is linear in the state.

Initial state (t = 0)
---------------------
The rope is just taut, q2(0) = −f_st, so its spring carries nothing; the
girder is undeflected by the load, q1(0) = 0 (relative to the girder under its
own weight), because the rope carries nothing; q̇1(0) = 0 and the load is at
rest on the ground, v2 = q̇1 + q̇2 − q̇3 = 0.

- ``drive="speed"``: the drum turns at the hoisting speed v_diz from t = 0
  (the worst case of a drive without creep speed): q̇3(0) = v_diz, hence
  q̇2(0) = v_diz and S(0+) = b2 v_diz (the rope's dashpot answers at once to
  the velocity step; its spring starts from zero). q3 = v_diz t is prescribed
  (a kinematically driven coordinate: its equation drops out, the drive
  supplies whatever force keeps the speed).
- ``drive="force"``: the drum starts from rest, q̇3(0) = 0, S(0) = 0, and the
  drive force of eq. (5), F_p = Q + F_din (1 − t²/T²) for t <= T and F_p = Q
  after, acts on q3.

Phases
------
``ground``: the ground holds the load, v2 = 0 (a constraint whose reaction,
the ground force N = m2 g − S >= 0, acts on the load only). It ends with the
event ``"liftoff"`` when S rises through m2 g (N falls through 0). The event
is linear in the state: event·x = −(c_ue q2 + b2 q̇2) = m2 g − S, so the
existing :class:`crane.physics.model.Phase` needs no change. At lift-off N = 0, so
the accelerations are continuous and the state carries over unchanged.
``free``: the full rope-loaded lifting equations (with q3 prescribed for the
speed drive). For the force drive the drive law's switch at T splits the
phases further (``ground start``/``free start`` before T).

Constraints are imposed on M q̈ + B q̇ + K q = f by Lagrange multipliers
(:func:`crane.physics.model.first_order`). The model assumes the rope stays taut
(S >= 0) after lift-off, as the paper's linear rope does. The undamped
rigid-girder estimate S_min = m2 g − v sqrt(c_ue m2) gives the sufficient
condition v_diz < g sqrt(m2/c_ue) (0.196 m/s with Table 1). It is a
conservative bound, exact only for an undamped rope on a rigid girder: the
rope's damping and the girder's compliance shrink the undershoot, and with
Table 1 the speed-driven rope stays taut up to 0.4196 m/s (the minimum rope
force of the solver), about 2.1 times the bound. It does not model the load
touching down again.
"""
import math

import numpy as np

from crane.params.errors import CraneInputError, check_choice
from crane.physics.model import (DRUM, GROUND, CraneModel, gravity_force, phase,
                                 state_row, system_matrices)
from crane.physics.oscillator import Oscillator

DRIVES = ("speed", "force")


def liftoff_event(params, transform=None):
    """Event vector e with e·x = m2 g − S [N]: falls through 0 when S reaches m2 g.

    Parameters
    ----------
    params : CraneParameters
    transform : ndarray, shape (..., 3, n), optional
        The girder's T (:func:`crane.physics.model.system_matrices`); None: the three masses.

    Returns
    -------
    ndarray, shape (..., 6) (or (..., 2n) with a transform)
        [N/m, N/m, N/m, N s/m, N s/m, N s/m]; arrays of c_ue, b2 give a batch.

    Notes
    -----
    :math:`S - m_2 g = c_{ue}(q_2 + f_{st}) + b_2\\dot q_2 - m_2 g
    = c_{ue} q_2 + b_2 \\dot q_2` because :math:`c_{ue} f_{st} = m_2 g`.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> p = CraneParameters.from_table1()
    >>> e = liftoff_event(p)
    >>> x = np.array([0.0, -p.f_st, 0.0, 0.0, 0.0, 0.0])   # rope just taut
    >>> round(float(e @ x), 6)                              # = m2 g: S = 0
    2452.5
    """
    c_ue, b2 = np.broadcast_arrays(np.asarray(params.c_ue, dtype=float), np.asarray(params.b2, dtype=float))
    event = np.zeros(c_ue.shape + (6,))
    event[..., 1] = -c_ue
    event[..., 4] = -b2
    return event if transform is None else state_row(event, transform)


def liftoff_phases(p, drive="speed", girder=None):
    """The phases of a lift-off, for one parameter set or arrays of them.

    Parameters
    ----------
    p : CraneParameters, or any object with its fields as attributes (floats or
        arrays that broadcast: the sweeps' scenarios).
    drive : {"speed", "force"}
    girder : LumpedGirder or crane.physics.beam.BeamGirder, optional
        The paper's girder (default) or the beam.

    Returns
    -------
    tuple of :class:`crane.physics.model.Phase`
        Speed drive: ``ground`` (load held, q3 prescribed) until the event
        ``"liftoff"``, then ``free`` (q3 prescribed). Force drive: ``ground
        start`` (eq. 5 on the ground) hands over at T to ``ground`` (F_p = Q)
        or, at a lift-off before T, to ``free start`` (eq. 5, load free),
        which hands over at T to ``free`` (F_p = Q); ``ground`` ends with the
        lift-off in ``free``. At lift-off the ground force is zero, so the
        state carries over unchanged. The forcing is a polynomial in the time
        of the run, so that ``free start`` continues eq. (5) wherever it begins.
    """
    check_choice("drive", drive, DRIVES)
    M, B, K, T = system_matrices(p, "liftoff", "rope-loaded", girder)
    Tt = np.swapaxes(T, -1, -2)
    gravity = np.zeros(np.shape(np.asarray(p.m2 * p.g)) + (3, 3))
    gravity[..., :, 0] = gravity_force(p.m2, p.g, "lifting")
    event = dict(event=liftoff_event(p, T), event_name="liftoff")
    if drive == "speed":
        gravity = Tt @ gravity
        return (phase("ground", M, B, K, gravity, [GROUND, DRUM], T, next_by_event=1, **event),
                phase("free", M, B, K, gravity, [DRUM], T))
    Q = p.m2 * p.g
    drive_law, steady = gravity.copy(), gravity.copy()
    drive_law[..., 2, 0] += Q + p.F_din        # eq. (5): Q + F_din (1 − t²/T²)
    drive_law[..., 2, 2] -= p.F_din / p.T**2
    steady[..., 2, 0] += Q
    drive_law, steady = Tt @ drive_law, Tt @ steady
    return (phase("ground start", M, B, K, drive_law, [GROUND], T, until=p.T, next_by_time=1,
                  next_by_event=2, **event),
            phase("ground", M, B, K, steady, [GROUND], T, next_by_event=3, **event),
            phase("free start", M, B, K, drive_law, until=p.T, next_by_time=3),
            phase("free", M, B, K, steady))


def liftoff_initial_state(p, drive="speed", girder=None):
    """x(0) = [0, −f_st, 0, 0, v0, v0] [m, m/s], v0 = v_diz (speed) or 0 (force); shape (..., 2n).

    Rope just taut (q2 = −f_st, S = b2 q̇2), girder undeflected by the load
    (q1 = 0; on a beam every η = 0), load at rest on the ground (q̇1 + q̇2 − q̇3 = 0).
    """
    n = 3 if girder is None else girder.modes + 2
    f_st = np.asarray(p.m2 * p.g / p.c_ue, dtype=float)
    x = np.zeros(np.broadcast_shapes(f_st.shape, np.shape(p.v_diz)) + (2 * n,))
    x[..., n - 2] = -f_st
    if drive == "speed":
        x[..., 2 * n - 2] = x[..., 2 * n - 1] = p.v_diz
    return x


class LiftoffModel(CraneModel):
    """The load lifted off the ground, on the rope-loaded kinematics.

    A :class:`crane.physics.model.CraneModel` of the rope-loaded lifting
    equations (its matrices, rope force, energy) with the lift-off's own
    initial state, phases and forces; runs with
    :func:`crane.numerics.solvers.run_model` (and ``solve(params, "liftoff",
    liftoff={"drive": ...})``).

    Parameters
    ----------
    params : CraneParameters
    drive : {"speed", "force"}
        ``"speed"``: the drum turns at v_diz from t = 0 (q3 prescribed);
        ``"force"``: the drive force of eq. (5) acts on the drum from rest.

    Attributes
    ----------
    params, drive
    case : str
        ``"liftoff"``.
    variant : str
        ``"rope-loaded"``.
    mass_matrix : ndarray, shape (3, 3)
        M = A_kinᵀ diag(m1, m2, m3) A_kin [kg], m3 of lifting.

    Raises
    ------
    CraneInputError
        For an unknown drive, or for the speed drive when the rope's damping
        force at the velocity step, b2 v_diz, already exceeds m2 g (the load
        would be jerked off at t = 0, outside what the velocity-step
        idealization can describe).

    Notes
    -----
    Lift-off time of the speed drive (derivation in
    :func:`liftoff_time_speed_drive`): in the quasi-static limit
    :math:`t_{lo} = m_2 g (1/c_1 + 1/c_{ue}) / v - b_{eff}/k`; the rope
    factor of an undamped speed-driven lift with a rigid girder is
    :math:`\\psi_{rope} = 1 + v\\sqrt{c_{ue}/m_2}/g`
    (:func:`rope_factor_rigid_girder`).

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> from crane.numerics.solvers import run_model
    >>> r = run_model(LiftoffModel(CraneParameters.from_table1(), "speed"))
    >>> round(float(r.events["liftoff"]), 5)
    0.03125
    """

    def __init__(self, params, drive="speed", girder=None):
        check_choice("drive", drive, DRIVES)
        for name, value in (("params", params), ("case", "liftoff"), ("variant", "rope-loaded"),
                            ("drive", drive), ("girder", girder)):
            object.__setattr__(self, name, value)   # a frozen CraneModel
        self._build()
        if drive == "speed" and params.b2 * params.v_diz >= params.m2 * params.g:
            raise CraneInputError(
                f"drive 'speed': the rope's damping force at the velocity step, b2*v_diz = "
                f"{params.b2 * params.v_diz:.6g} N, is >= the load's weight m2*g = "
                f"{params.m2 * params.g:.6g} N, so the load would be jerked off the ground at "
                f"t = 0 s; allowed: v_diz < m2*g/b2 = {params.m2 * params.g / params.b2:.6g} m/s "
                f"(or use drive='force')"
            )

    def __repr__(self):
        return f"LiftoffModel(drive={self.drive!r})"

    # -- initial state and phases ----------------------------------------------
    def initial_state(self):
        """x(0) (:func:`liftoff_initial_state`)."""
        return liftoff_initial_state(self.params, self.drive, self.girder)

    def phases(self):
        """The phases of the motion (:func:`liftoff_phases`)."""
        return liftoff_phases(self.params, self.drive, self.girder)

    # -- quantities from a solution -------------------------------------------
    def hoist_force(self, q, qd, qdd):
        """Drive force on the rope F = m3 q̈3 + S [N].

        The drum's equation m3 q̈3 = F − S is the sum of the second and third
        rope-loaded lifting equations; the ground reaction drops out of it
        (it acts along (1, 1, −1) and the sum is along (0, 1, 1)), so it holds
        on the ground too. Speed drive: q̈3 = 0, F = S is the force the drive
        must supply to hold v_diz. Force drive: F = F_p of eq. (5).
        """
        return self.params.m3_lifting * qdd[-1] + self.rope_force(q, qd)

    def ground_force(self, q, qd, phase_names):
        """Ground reaction on the load N = m2 g − S [N] on the ground, 0 when free.

        Parameters
        ----------
        q, qd : ndarray, shape (3, n)
            Coordinates [m] and velocities [m/s].
        phase_names : sequence of str
            The phase of each sample (``Result.frame["phase"]``).
        """
        on_ground = np.array([name.startswith("ground") for name in phase_names])
        return np.where(on_ground, self.params.m2 * self.params.g - self.rope_force(q, qd), 0.0)

    def load_height(self, q):
        """Height of the load above the ground y2 = q3 − q1 − q2 − f_st [m].

        Zero while the load rests on the ground (from x(0) and the constraint
        q̇1 + q̇2 − q̇3 = 0); H and l of Table 1 do not enter (the ground is
        where the load rests).
        """
        return q[-1] - self.q1(q) - q[-2] - self.params.f_st


# -- closed forms ------------------------------------------------------------
def liftoff_time_static(params):
    """Lift-off time of the speed drive without damping and girder inertia [s].

    Parameters
    ----------
    params : CraneParameters

    Returns
    -------
    float
        :math:`t_{st} = m_2 g\\,(1/c_{ue} + 1/c_1) / v_{diz}` [s].

    Notes
    -----
    Rope and girder are springs in series, k = c1 c_ue/(c1 + c_ue); the drum
    reels in at v, so S = k v t and S = m2 g at t_st: the time to reel in the
    static stretch of rope and girder under the load's weight. Derivation in
    :func:`liftoff_time_speed_drive`.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(liftoff_time_static(CraneParameters.from_table1()), 5)
    0.0373
    """
    p = params
    return p.m2 * p.g * (1.0 / p.c_ue + 1.0 / p.c1) / p.v_diz


def _ground_girder(params):
    """The girder on the ground, speed drive: m1 q̈1 + (b1 + b2) q̇1 + (c1 + c_ue) q1 = c_ue v t + b2 v.

    q1(0) = q̇1(0) = 0 (:func:`speed_drive_ground_rope_force`).
    """
    p = params
    v = p.v_diz
    return Oscillator(p.m1, p.b1 + p.b2, p.c1 + p.c_ue, p.b2 * v, p.c_ue * v, 0.0, 0.0, 0.0)


def speed_drive_ground_rope_force(params, t):
    """Rope force S(t) [N] on the ground for the speed drive, in closed form.

    Parameters
    ----------
    params : CraneParameters
    t : float or ndarray
        Time [s], 0 <= t <= t_lo.

    Returns
    -------
    S : ndarray
        [N]

    Notes
    -----
    On the ground v2 = 0 and q3 = v t, so q2 = v t − q1 − f_st and the girder
    equation m1 q̈1 + b1 q̇1 + c1 q1 = S becomes (my derivation from the
    rope-loaded equations)

    .. math:: m_1\\ddot q_1 + (b_1 + b_2)\\dot q_1 + (c_1 + c_{ue}) q_1
              = c_{ue} v t + b_2 v,\\qquad q_1(0) = \\dot q_1(0) = 0,

    with :math:`S = c_{ue}(v t - q_1) + b_2 (v - \\dot q_1)`. With
    c = c1 + c_ue, b = b1 + b2 the particular solution is q1 = α t + β,
    α = c_ue v / c, β = v (b2 c1 − b1 c_ue)/c², which gives the quasi-static
    force :math:`S_{qs} = k v t + v b_{eff}`, k = c1 c_ue / c,
    :math:`b_{eff} = (b_2 c_1^2 + b_1 c_{ue}^2)/c^2`; the rest,
    :math:`S_{tr} = -c_{ue} u - b_2 \\dot u` with u = q1 − α t − β,
    u(0) = −β, u̇(0) = −α, is a free damped oscillation of the girder
    (frequency sqrt(c/m1), decay rate σ = b/(2 m1)).

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> p = CraneParameters.from_table1()
    >>> round(float(speed_drive_ground_rope_force(p, 0.0)), 6)   # = b2 v
    525.0
    """
    p = params
    t = np.asarray(t, dtype=float)
    q1, q1d, _ = _ground_girder(p).state(t.ravel())
    t_flat = t.ravel()
    S = p.c_ue * (p.v_diz * t_flat - q1) + p.b2 * (p.v_diz - q1d)
    return S.reshape(t.shape)


def liftoff_time_speed_drive(params):
    """Exact lift-off time of the speed drive [s] (first root of S(t) = m2 g).

    Parameters
    ----------
    params : CraneParameters

    Returns
    -------
    float
        [s]

    Notes
    -----
    With :func:`speed_drive_ground_rope_force`, S = S_qs + S_tr. The
    quasi-static part reaches m2 g at

    .. math:: t_{qs} = \\frac{m_2 g}{k v} - \\frac{b_{eff}}{k}
              = \\frac{m_2 g}{v}\\Big(\\frac{1}{c_1} + \\frac{1}{c_{ue}}\\Big)
              - \\frac{b_2 c_1^2 + b_1 c_{ue}^2}{c_1 c_{ue} (c_1 + c_{ue})},

    which is :func:`liftoff_time_static` less the lead that the dashpots
    give (weak damping: t_qs -> t_st). The transient is bounded by its
    envelope, :math:`|S_{tr}(t)| \\le e^{-\\sigma t}(c_{ue} R_u + b_2 R_v)`
    (R_u, R_v the amplitudes of u and u̇), so at the lift-off time
    :math:`|t_{lo} - t_{qs}| \\le e^{-\\sigma t_{lo}}(c_{ue}R_u + b_2R_v)/(k v)`
    (:func:`liftoff_time_bound`); undamped, S = k v t + (c_ue α/ω) sin ωt and
    the bound is c_ue/(c1 ω), ω = sqrt((c1 + c_ue)/m1). The exact time is the
    first root of the closed form, bracketed on a grid of 1/32 of the
    girder's period and refined by Brent's method (my derivation).

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(liftoff_time_speed_drive(CraneParameters.from_table1()), 5)
    0.03125
    """
    from scipy.optimize import brentq

    p = params
    w = p.m2 * p.g

    def excess(t):
        return float(speed_drive_ground_rope_force(p, t)) - w

    if excess(0.0) >= 0.0:
        return 0.0
    h = 2 * math.pi / math.sqrt((p.c1 + p.c_ue) / p.m1) / 32
    # S_qs reaches m2 g by t_st and the transient delays that by at most the bound
    t_hi = liftoff_time_static(p) + min(liftoff_time_bound(p), liftoff_time_static(p)) + 10 * h
    while True:
        grid = np.arange(0.0, t_hi + h, h)
        above = np.flatnonzero(speed_drive_ground_rope_force(p, grid) - w >= 0.0)
        if len(above):
            k = int(above[0])
            return brentq(excess, grid[k - 1], grid[k], xtol=1e-16, rtol=4 * np.finfo(float).eps)
        t_hi *= 2.0


def liftoff_time_quasistatic(params):
    """t_qs = m2 g/(k v) − b_eff/k [s]: the lift-off time without the girder's transient.

    Parameters
    ----------
    params : CraneParameters

    Returns
    -------
    float
        [s]

    Notes
    -----
    See :func:`liftoff_time_speed_drive`; k = c1 c_ue/(c1 + c_ue),
    b_eff = (b2 c1² + b1 c_ue²)/(c1 + c_ue)².

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(liftoff_time_quasistatic(CraneParameters.from_table1()), 5)
    0.03121
    """
    p = params
    c = p.c1 + p.c_ue
    k = p.c1 * p.c_ue / c
    b_eff = (p.b2 * p.c1**2 + p.b1 * p.c_ue**2) / c**2
    return p.m2 * p.g / (k * p.v_diz) - b_eff / k


def liftoff_time_bound(params, t=0.0):
    """Bound on |t_lo − t_qs| [s] from the girder transient's envelope at time t.

    Parameters
    ----------
    params : CraneParameters
    t : float
        Time [s] at which the envelope is taken; the bound holds for a
        lift-off at any time >= t (pass the lift-off time itself).

    Returns
    -------
    float
        :math:`e^{-\\sigma t}(c_{ue} R_u + b_2 R_v)/(k v)` [s].

    Notes
    -----
    u(τ) = e^{−στ}[u0 cos ω_d τ + ((u̇0 + σ u0)/ω_d) sin ω_d τ], so
    :math:`|u| \\le e^{-\\sigma\\tau} R_u`,
    :math:`R_u = \\sqrt{u_0^2 + ((\\dot u_0 + \\sigma u_0)/\\omega_d)^2}`, and
    :math:`|\\dot u| \\le e^{-\\sigma\\tau} R_v`,
    :math:`R_v = \\sqrt{\\dot u_0^2 + ((\\omega_0^2 u_0 + \\sigma \\dot u_0)/\\omega_d)^2}`;
    S_qs rises at k v (my derivation; see :func:`liftoff_time_speed_drive`).
    Needs an underdamped girder (ω_d² > 0); otherwise returns inf.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> p = CraneParameters.from_table1()
    >>> round(liftoff_time_bound(p.with_values(b1=0.0, b2=0.0)) * 1e3, 4)  # c_ue/(c1 ω) [ms]
    1.8058
    """
    p = params
    osc = _ground_girder(p)
    if not osc.all_under:
        return math.inf
    sigma, w0sq, wd = float(osc.sigma[0]), float(osc.w0sq[0]), float(osc.wd[0])
    u0, v0 = float(osc.u0[0]), float(osc.ud0[0])     # the free response about q1 = α t + β
    R_u = math.hypot(u0, (v0 + sigma * u0) / wd)
    R_v = math.hypot(v0, (w0sq * u0 + sigma * v0) / wd)
    k = p.c1 * p.c_ue / (p.c1 + p.c_ue)
    return math.exp(-sigma * t) * (p.c_ue * R_u + p.b2 * R_v) / (k * p.v_diz)


def rope_factor_rigid_girder(params):
    """Rope factor of an undamped speed-driven lift-off with a rigid girder [-].

    Parameters
    ----------
    params : CraneParameters
        Uses m2 [kg], c_ue [N/m], v_diz [m/s], g [m/s^2].

    Returns
    -------
    float
        :math:`\\psi_{rope} = 1 + v\\sqrt{c_{ue}/m_2}/g`.

    Notes
    -----
    Rigid girder (c1 -> ∞), b1 = b2 = 0 (my derivation). On the ground the
    rope stretches at v until S = m2 g; the load lifts off with velocity 0.
    After that, with y the load's rise and z = v t' − y the rope's stretch
    beyond m2 g / c_ue, m2 ÿ = c_ue z, so z̈ = −Ω² z with Ω² = c_ue/m2,
    z(0) = 0, ż(0) = v: z = (v/Ω) sin Ωt'. Hence S = m2 g + c_ue z and

    .. math:: S_{max} = m_2 g + v\\sqrt{c_{ue} m_2}, \\qquad
              \\psi_{rope} = 1 + \\frac{v}{g}\\sqrt{\\frac{c_{ue}}{m_2}}.

    A flexible girder puts c1 in series: sqrt(c_ue) becomes sqrt(k) to first
    order, k = c1 c_ue/(c1 + c_ue), so (ψ − 1) is smaller by about
    c_ue/(2 c1) relative.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(rope_factor_rigid_girder(CraneParameters.from_table1()), 4)
    1.7136
    """
    p = params
    return 1.0 + p.v_diz * math.sqrt(p.c_ue / p.m2) / p.g
