"""Lift-off from the ground: the case the standards' hoisting factor is made for.

The load rests on the ground, the rope is taut at zero force and the drum
reels in. The load lifts off when the rope force S reaches its weight m2 g and
then hangs freely on the rope. The model is built on the kinematics of the
``"rope-loaded"`` variant of :mod:`crane.physics.model` (lifting: v1 = q̇1,
v2 = q̇1 + q̇2 − q̇3, v3 = q̇3), in which the girder carries the rope tension:
m1 q̈1 + b1 q̇1 + c1 q1 = S. It is an extension of the paper, whose lifting
case starts with the load already hanging (model notes, "Dynamic factors").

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
(:func:`constrained_first_order`). The model assumes the rope stays taut
(S >= 0) after lift-off, as the paper's linear rope does. The undamped
rigid-girder estimate S_min = m2 g − v sqrt(c_ue m2) gives the sufficient
condition v_diz < g sqrt(m2/c_ue) (0.196 m/s with Table 1). It is a
conservative bound, exact only for an undamped rope on a rigid girder: the
rope's damping and the girder's compliance shrink the undershoot, and with
Table 1 the speed-driven rope stays taut up to 0.4196 m/s (the minimum rope
force of the solver), about 2.1 times the bound. It does not model the load
touching down again.
"""
from functools import cached_property
import math

import numpy as np

from crane.params.errors import CraneInputError
from crane.physics.model import CraneModel, Phase, check_choice

DRIVES = ("speed", "force")


def constrained_first_order(M, B, K, f_coeffs, constraints=None):
    """ẋ = A x + b for M q̈ + B q̇ + K q = f + Gᵀλ with the constraint G q̈ = 0.

    Parameters
    ----------
    M, B, K : ndarray, shape (..., 3, 3)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices; leading
        dimensions broadcast (a batch of scenarios).
    f_coeffs : ndarray, shape (..., 3, m)
        Polynomial coefficients (columns 1, τ, τ², ...) of the generalized
        forces [N, N/s, N/s^2].
    constraints : array_like, shape (r, 3), optional
        Rows g with g·q̈ = 0: g·q̇ keeps its initial value (a load held by
        the ground, g = (1, 1, −1); a drum at prescribed speed, g = (0, 0, 1)).
        None: no constraint.

    Returns
    -------
    A : ndarray, shape (..., 6, 6)
        System matrix for x = [q, q̇] [1/s, 1/s^2].
    forcing : ndarray, shape (..., 6, m)
        Coefficients of b(τ) [m/s^2, m/s^3, m/s^4].

    Notes
    -----
    With the multipliers λ, M q̈ = f − B q̇ − K q + Gᵀλ and G q̈ = 0 give

    .. math:: \\ddot q = Z\\,(f - B\\dot q - K q), \\quad
              Z = M^{-1} - M^{-1}G^T (G M^{-1} G^T)^{-1} G M^{-1},

    (G Z = 0, so the constraint holds for all time when it holds at t = 0).
    For G = (0, 0, 1) Z is the inverse of the free block padded with zeros,
    so this equals :func:`crane.physics.model.first_order` with q3 locked, except
    that q3 keeps moving at its (prescribed) speed.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> m = CraneModel(CraneParameters.from_table1(), "lifting", "rope-loaded")
    >>> A, b = constrained_first_order(m.mass_matrix, m.damping_matrix,
    ...     m.stiffness_matrix, np.zeros((3, 1)), [[0.0, 0.0, 1.0]])
    >>> round(float(A[5, 1]), 12)  # the drum's acceleration does not depend on q2
    0.0
    """
    M, B, K = (np.asarray(a, dtype=float) for a in (M, B, K))
    f_coeffs = np.asarray(f_coeffs, dtype=float)
    Minv = np.linalg.inv(M)
    Z = Minv
    if constraints is not None and len(constraints):
        G = np.asarray(constraints, dtype=float)
        MG = Minv @ G.T                                   # (..., 3, r)
        S = G @ MG                                        # (..., r, r)
        Z = Minv - MG @ np.linalg.solve(S, np.swapaxes(MG, -1, -2))
    lead = np.broadcast_shapes(Z.shape[:-2], K.shape[:-2], B.shape[:-2], f_coeffs.shape[:-2])
    A = np.zeros(lead + (6, 6))
    A[..., :3, 3:] = np.eye(3)
    A[..., 3:, :3] = -Z @ K
    A[..., 3:, 3:] = -Z @ B
    forcing = np.zeros(lead + (6, f_coeffs.shape[-1]))
    forcing[..., 3:, :] = Z @ f_coeffs
    return A, forcing


#: Constraint rows of the phases: the load held by the ground, the drum's speed prescribed.
GROUND = (1.0, 1.0, -1.0)
DRUM = (0.0, 0.0, 1.0)


def liftoff_event(params):
    """Event vector e with e·x = m2 g − S [N]: falls through 0 when S reaches m2 g.

    Parameters
    ----------
    params : CraneParameters

    Returns
    -------
    ndarray, shape (6,)
        [N/m, N/m, N/m, N s/m, N s/m, N s/m].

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
    event = np.zeros(6)
    event[1] = -params.c_ue
    event[4] = -params.b2
    return event


def _carry_over(x):
    """State at lift-off: unchanged (the ground force has fallen to zero)."""
    return np.array(x, dtype=float)


class LiftoffModel:
    """The load lifted off the ground, on the rope-loaded kinematics.

    Runs with :func:`crane.numerics.solvers.run_model` (and ``solve(params,
    "liftoff", liftoff={"drive": ...})``) like :class:`crane.physics.model.CraneModel`.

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

    case = "liftoff"
    variant = "rope-loaded"

    def __init__(self, params, drive="speed"):
        check_choice("drive", drive, DRIVES)
        self.params, self.drive = params, drive
        self._base = CraneModel(params, "lifting", "rope-loaded")
        self.mass_matrix = self._base.mass_matrix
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

    # -- the matrices of the rope-loaded lifting equations ----------------------
    @property
    def masses(self):
        """(m1, m2, m3) [kg], m3 of lifting."""
        return self._base.masses

    @property
    def kinematics(self):
        """A_kin with v = A_kin q̇ (rope-loaded lifting) [-]."""
        return self._base.kinematics

    @property
    def damping_matrix(self):
        """B = diag(b1, b2, 0) [N s/m], eq. (22)."""
        return self._base.damping_matrix

    @property
    def stiffness_matrix(self):
        """K = diag(c1, c_ue, 0) [N/m], eq. (21)."""
        return self._base.stiffness_matrix

    @property
    def gravity_force(self):
        """f_g = [m2 g, 0, −m2 g] [N], eq. (20)."""
        return self._base.gravity_force

    @property
    def sign(self):
        """+1: q3 reels in."""
        return 1.0

    # -- initial state and phases ----------------------------------------------
    def initial_state(self):
        """x(0) = [0, −f_st, 0, 0, v0, v0], v0 = v_diz (speed) or 0 (force).

        Rope just taut (q2 = −f_st, S = b2 q̇2), girder undeflected by the load
        (q1 = 0), load at rest on the ground (q̇1 + q̇2 − q̇3 = 0).
        """
        p = self.params
        v0 = p.v_diz if self.drive == "speed" else 0.0
        return np.array([0.0, -p.f_st, 0.0, 0.0, v0, v0])

    def _phase(self, name, f_coeffs, constraints, **kw):
        A, forcing = constrained_first_order(self.mass_matrix, self.damping_matrix,
                                             self.stiffness_matrix, f_coeffs, constraints)
        return Phase(name, A, forcing, f_coeffs, **kw)

    def _drive_coeffs(self, t_from=0.0):
        """Generalized forces [N]: f_g plus the drive force on q3 from t_from on.

        Columns 1, τ, τ² with τ = t − t_from: eq. (5) shifted,
        F_p = Q + F_din (1 − (t_from + τ)²/T²).
        """
        p = self.params
        c = np.zeros((3, 3))
        c[:, 0] = self.gravity_force
        if self.drive == "force":
            c[2, 0] += p.Q + p.F_din * (1.0 - t_from**2 / p.T**2)
            c[2, 1] -= 2.0 * p.F_din * t_from / p.T**2
            c[2, 2] -= p.F_din / p.T**2
        return c

    def _steady_coeffs(self):
        c = np.zeros((3, 3))
        c[:, 0] = self.gravity_force
        c[2, 0] += self.params.Q
        return c

    @cached_property
    def liftoff_time_before_T(self):
        """Force drive: the exact lift-off time [s] if it falls before T, else None.

        The phase list must know in advance whether the drive law switches
        before or after lift-off (the forcing of a phase is a polynomial in
        its own time). The ground phase is solved exactly on [0, T]
        (:func:`crane.numerics.exact.run_phase`, 1 ms samples and a root
        refined to round-off). The solver that later runs the phases finds
        the event itself; the two agree to that solver's accuracy.
        """
        if self.drive != "force":
            return None
        from crane.numerics.solvers import exact

        p = self.params
        ground = self._phase("ground start", self._drive_coeffs(), [GROUND],
                             duration=p.T, event=liftoff_event(p), on_event=_carry_over,
                             event_name="liftoff")
        n = max(2, int(math.ceil(p.T / 1e-3)) + 1)
        _, t_done, _, hit = exact.run_phase(ground, 0.0, self.initial_state(),
                                            np.linspace(0.0, p.T, n), p.T)
        return float(t_done) if hit else None

    def phases(self):
        """The phases of the motion, in order (tuple of :class:`crane.physics.model.Phase`).

        Speed drive: ``ground`` (load held, q3 prescribed) until the event
        ``"liftoff"``, then ``free`` (q3 prescribed). Force drive, lift-off
        before T: ``ground start`` (eq. 5, event, at most T), ``free start``
        (eq. 5 continued in the phase's own time, until T), ``free``
        (F_p = Q). Lift-off after T: ``ground start`` (until T, no event),
        ``ground`` (F_p = Q, event), ``free``. Which of the two lists applies
        is decided by :attr:`liftoff_time_before_T`; a lift-off within a
        solver's error of T itself may then be taken at T.
        """
        p = self.params
        event = dict(event=liftoff_event(p), on_event=_carry_over, event_name="liftoff")
        if self.drive == "speed":
            coeffs = self._drive_coeffs()
            return (
                self._phase("ground", coeffs, [GROUND, DRUM], **event),
                self._phase("free", coeffs, [DRUM]),
            )
        t_lo = self.liftoff_time_before_T
        if t_lo is not None:
            return (
                self._phase("ground start", self._drive_coeffs(), [GROUND], duration=p.T, **event),
                self._phase("free start", self._drive_coeffs(t_lo), None, duration=max(p.T - t_lo, 0.0)),
                self._phase("free", self._steady_coeffs(), None),
            )
        return (
            self._phase("ground start", self._drive_coeffs(), [GROUND], duration=p.T),
            self._phase("ground", self._steady_coeffs(), [GROUND], **event),
            self._phase("free", self._steady_coeffs(), None),
        )

    # -- quantities from a solution -------------------------------------------
    def rope_force(self, q, qd):
        """Rope force S = c_ue (q2 + f_st) + b2 q̇2 [N]."""
        return self._base.rope_force(q, qd)

    def hoist_force(self, q, qd, qdd):
        """Drive force on the rope F = m3 q̈3 + S [N].

        The drum's equation m3 q̈3 = F − S is the sum of the second and third
        rope-loaded lifting equations; the ground reaction drops out of it
        (it acts along (1, 1, −1) and the sum is along (0, 1, 1)), so it holds
        on the ground too. Speed drive: q̈3 = 0, F = S is the force the drive
        must supply to hold v_diz. Force drive: F = F_p of eq. (5).
        """
        return self.params.m3_lifting * qdd[2] + self.rope_force(q, qd)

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

    def energy(self, q, qd):
        """Kinetic, potential [J]: ½ q̇ᵀMq̇ and E_p of eq. (21)."""
        return self._base.energy(q, qd)

    def dissipation_power(self, qd):
        """2Φ = b1 q̇1² + b2 q̇2² [W], eq. (22)."""
        return self._base.dissipation_power(qd)

    def load_height(self, q):
        """Height of the load above the ground y2 = q3 − q1 − q2 − f_st [m].

        Zero while the load rests on the ground (from x(0) and the constraint
        q̇1 + q̇2 − q̇3 = 0); H and l of Table 1 do not enter (the ground is
        where the load rests).
        """
        return q[2] - q[0] - q[1] - self.params.f_st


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


def _oscillator(m, b, c):
    """σ, ω0², and C(τ), S(τ) of m ü + b u̇ + c u = 0 (any damping)."""
    sigma = b / (2.0 * m)
    w0sq = c / m
    wd2 = w0sq - sigma**2
    return sigma, w0sq, wd2


def _cs(wd2, tau):
    """C = cos(ω_d τ), S = sin(ω_d τ)/ω_d, continued to ω_d² <= 0 (cosh, sinh)."""
    if wd2 > 0:
        w = math.sqrt(wd2)
        return np.cos(w * tau), np.sin(w * tau) / w
    if wd2 < 0:
        w = math.sqrt(-wd2)
        return np.cosh(w * tau), np.sinh(w * tau) / w
    return np.ones_like(tau), tau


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
    v = p.v_diz
    c, b = p.c1 + p.c_ue, p.b1 + p.b2
    alpha = p.c_ue * v / c
    beta = v * (p.b2 * p.c1 - p.b1 * p.c_ue) / c**2
    sigma, w0sq, wd2 = _oscillator(p.m1, b, c)
    C, S = _cs(wd2, t)
    u0, v0 = -beta, -alpha
    decay = np.exp(-sigma * t)
    u = decay * ((C + sigma * S) * u0 + S * v0)
    ud = decay * (-w0sq * S * u0 + (C - sigma * S) * v0)
    q1, q1d = alpha * t + beta + u, alpha + ud
    return p.c_ue * (v * t - q1) + p.b2 * (v - q1d)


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
    v = p.v_diz
    c, b = p.c1 + p.c_ue, p.b1 + p.b2
    k = p.c1 * p.c_ue / c
    alpha = p.c_ue * v / c
    beta = v * (p.b2 * p.c1 - p.b1 * p.c_ue) / c**2
    sigma, w0sq, wd2 = _oscillator(p.m1, b, c)
    if wd2 <= 0:
        return math.inf
    wd = math.sqrt(wd2)
    u0, v0 = -beta, -alpha
    R_u = math.hypot(u0, (v0 + sigma * u0) / wd)
    R_v = math.hypot(v0, (w0sq * u0 + sigma * v0) / wd)
    return math.exp(-sigma * t) * (p.c_ue * R_u + p.b2 * R_v) / (k * v)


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
