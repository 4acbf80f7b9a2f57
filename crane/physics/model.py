"""The three-mass model of the paper: lifting, eqs. (23)-(24), and braking
while lowering, eqs. (27)-(28), built from the kinematics.

Coordinates (docs/model-notes.md): q1 girder deflection at the suspension point
(down positive) [m], q2 rope elongation beyond its static stretch f_st [m],
q3 drum travel reduced to the rope [m] (lifting: reeled in; lowering: paid out).

With the velocities of the three masses v = A_kin q̇ (eq. 12 for lifting), the
kinetic energy (11) is ½ q̇ᵀ M q̇ with M = A_kinᵀ diag(m1, m2, m3) A_kin. This
gives eqs. (13) and (25) with their misprints corrected (2·m2·q̇1·q̇2 in (13);
+2(m2+m3)·q̇1·q̇3 in (25)). The potential energy (21)/(26), the dissipation
function (22) and Q3 = F_p (lifting) or Q3 = −F_k (lowering) in Lagrange's
equation (10) then give (23) and (27), the latter with accelerations in its
third line. ``crane.physics.derivation`` repeats this symbolically.

The equations are written M q̈ + B q̇ + K q = f(t) with f = f_g + [0, 0, Q3],
f_g = [m2 g, 0, ∓m2 g] the load's weight (the rope's static stretch cancels
it in the q2 line). As a first-order system, x = [q, q̇]:
ẋ = A x + b(t), b a polynomial of degree <= 2 in the time t of the run, one
system per phase (:class:`Phase`); the phases and how each hands over to the
next are built by :func:`crane_phases` for one parameter set or for arrays of
them (the sweeps) alike.

Variants
--------
``"paper"`` (default): the paper's kinematics. Adding (lifting) or
subtracting (lowering) the first and third lines gives
m1 q̈1 + b1 q̇1 + c1 q1 = F_p(t) or F_k: the girder answers to the drive or
brake force alone (:func:`girder_identity_residual`).
``"rope-loaded"`` (an extension, not the paper's model): the mechanism's
reduced mass rotates with the drum, v3 = q̇3, so that the girder carries the
rope tension: m1 q̈1 + b1 q̇1 + c1 q1 = S.
"""
from dataclasses import dataclass, field
import math

import numpy as np

from crane.params.errors import CraneInputError

CASES = ("lifting", "braking")
VARIANTS = ("paper", "rope-loaded")

#: Velocities of (m1, m2, m3) in terms of (q̇1, q̇2, q̇3).
KINEMATICS = {
    ("lifting", "paper"): ((1, 0, 0), (1, 1, -1), (-1, 0, 1)),        # eq. (12)
    ("lifting", "rope-loaded"): ((1, 0, 0), (1, 1, -1), (0, 0, 1)),
    ("braking", "paper"): ((1, 0, 0), (1, 1, 1), (1, 0, 1)),          # implied by (27)
    ("braking", "rope-loaded"): ((1, 0, 0), (1, 1, 1), (0, 0, 1)),
}


def check_choice(name, value, allowed):
    """Raise a CraneInputError listing the allowed values if ``value`` is not one."""
    if value not in allowed:
        raise CraneInputError(f"unknown {name} {value!r}; valid: {', '.join(allowed)}")
    return value


#: Constraint rows g (g·q̈ = 0): the load held by the ground (v2 = q̇1 + q̇2 − q̇3 = 0 on the
#: lifting kinematics, :mod:`crane.physics.liftoff`), and the drum held or driven at a set speed.
GROUND = (1.0, 1.0, -1.0)
DRUM = (0.0, 0.0, 1.0)


# -- the matrices, array-first -----------------------------------------------------
def kinematics(case, variant="paper"):
    """A_kin [-] with (v1, v2, v3) = A_kin q̇: eq. (12) for lifting, implied by (27) for lowering.

    ``case`` ``"liftoff"`` uses the lifting kinematics.
    """
    kin_case = "lifting" if case == "liftoff" else check_choice("case", case, CASES)
    return np.array(KINEMATICS[(kin_case, check_choice("variant", variant, VARIANTS))], dtype=float)


def mass_matrix(m1, m2, m3, case="lifting", variant="paper"):
    """M = A_kinᵀ diag(m1, m2, m3) A_kin [kg], shape (..., 3, 3): the kinetic energy (11), ½ q̇ᵀMq̇.

    Parameters
    ----------
    m1, m2, m3 : float or ndarray
        Reduced girder mass, load, mechanism mass of the case [kg]; arrays broadcast.
    case, variant : str
        Which kinematics (:data:`KINEMATICS`).

    Examples
    --------
    >>> mass_matrix(75.0, 250.0, 4150.0).tolist()
    [[4475.0, 250.0, -4400.0], [250.0, 250.0, -250.0], [-4400.0, -250.0, 4400.0]]
    """
    kin = kinematics(case, variant)
    masses = np.stack(np.broadcast_arrays(*(np.asarray(m, dtype=float) for m in (m1, m2, m3))), axis=-1)
    return np.einsum("ki,...k,kj->...ij", kin, masses, kin)


def _diagonal(a, b):
    """diag(a, b, 0), shape (..., 3, 3)."""
    a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    D = np.zeros(a.shape + (3, 3))
    D[..., 0, 0], D[..., 1, 1] = a, b
    return D


def damping_matrix(b1, b2):
    """B = diag(b1, b2, 0) [N s/m], from the dissipation function (22); shape (..., 3, 3)."""
    return _diagonal(b1, b2)


def stiffness_matrix(c1, c_ue):
    """K = diag(c1, c_ue, 0) [N/m], from the potential energy (21)/(26); shape (..., 3, 3)."""
    return _diagonal(c1, c_ue)


def case_sign(case):
    """+1 where q3 reels in (lifting, lift-off), −1 where it pays out (lowering)."""
    return -1.0 if case == "braking" else 1.0


def gravity_force(m2, g, case="lifting"):
    """f_g = −∂E_p^ter/∂q = [m2 g, 0, ∓m2 g] [N], eqs. (20) and (26); shape (..., 3).

    The rope's static stretch cancels the load's weight in the q2 line.
    """
    w = np.asarray(m2, dtype=float) * g
    return np.stack([w, np.zeros_like(w), -case_sign(case) * w], axis=-1)


def first_order(M, B, K, f_coeffs, constraints=None):
    r"""ẋ = A x + b(t) for M q̈ + B q̇ + K q = f(t) + Gᵀλ with the constraints G q̈ = 0.

    Parameters
    ----------
    M, B, K : ndarray, shape (..., n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices; leading
        dimensions broadcast (a batch of scenarios).
    f_coeffs : ndarray, shape (..., n, m)
        Polynomial coefficients (columns 1, t, t², ...) of the generalized
        forces [N, N/s, N/s^2].
    constraints : array_like, shape (r, n), optional
        Rows g with g·q̈ = 0: g·q̇ keeps its value (:data:`GROUND`, a load held
        by the ground; :data:`DRUM`, a drum held by the brake or driven at a set
        speed). None: no constraint.

    Returns
    -------
    A : ndarray, shape (..., 2n, 2n)
        System matrix for x = [q, q̇] [1/s, 1/s^2].
    forcing : ndarray, shape (..., 2n, m)
        Coefficients of b(t) [m/s^2, m/s^3, m/s^4].

    Notes
    -----
    With the multipliers λ (the constraint forces: the ground's reaction, the
    brake's holding force), M q̈ = f − B q̇ − K q + Gᵀλ and G q̈ = 0 give

    .. math:: \ddot q = Z\,(f - B\dot q - K q), \quad
              Z = M^{-1} - M^{-1}G^T (G M^{-1} G^T)^{-1} G M^{-1},

    and G Z = 0, so the constraint holds for all time once it holds at the
    start. For G = (0, 0, 1), Z is the inverse of the free 2×2 block padded
    with zeros: the held drum's own equation, which carries the holding force,
    drops out.

    Examples
    --------
    >>> M = mass_matrix(75.0, 250.0, 4150.0, "lifting", "rope-loaded")
    >>> A, b = first_order(M, damping_matrix(1.2e4, 35.0), stiffness_matrix(1.89e6, 1.7e5),
    ...                    np.zeros((3, 1)), [DRUM])
    >>> float(A[5, 1]), float(A[5, 4])   # a held drum does not accelerate
    (0.0, 0.0)
    """
    M, B, K = (np.asarray(a, dtype=float) for a in (M, B, K))
    f_coeffs = np.asarray(f_coeffs, dtype=float)
    n = M.shape[-1]
    Minv = np.linalg.inv(M)
    Z = Minv
    if constraints is not None and len(constraints):
        G = np.asarray(constraints, dtype=float)
        MG = Minv @ G.T                                   # (..., n, r)
        Z = Minv - MG @ np.linalg.solve(G @ MG, np.swapaxes(MG, -1, -2))
    lead = np.broadcast_shapes(Z.shape[:-2], K.shape[:-2], B.shape[:-2], f_coeffs.shape[:-2])
    A = np.zeros(lead + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -Z @ K
    A[..., n:, n:] = -Z @ B
    forcing = np.zeros(lead + (2 * n, f_coeffs.shape[-1]))
    forcing[..., n:, :] = Z @ f_coeffs
    return A, forcing


# -- phases ------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Phase:
    """One stretch of time in which ẋ = A x + b(t) holds, and how it ends.

    The arrays have leading batch dimensions when the phase was built for
    arrays of parameters (a sweep), none for one parameter set.

    Attributes
    ----------
    name : str
        E.g. ``"start"``, ``"steady"``, ``"braking"``, ``"held"``, ``"ground"``.
    A : ndarray, shape (..., 6, 6)
        System matrix [1/s, 1/s^2].
    forcing : ndarray, shape (..., 6, 3)
        Columns: the coefficients of 1, t, t² of b(t); t is the time of the run [s].
    generalized_force : ndarray, shape (..., 3, 3)
        Columns: coefficients of 1, t, t² of f(t) [N, N/s, N/s^2].
    constraints : tuple of tuple
        The rows G of G q̈ = 0 that hold (:data:`GROUND`, :data:`DRUM`).
    until : float or ndarray
        Time [s] at which the phase hands over to ``next_by_time`` (``inf``: never).
    next_by_time : int or None
        Index of the phase that follows at ``until``.
    event : ndarray, shape (..., 6), or None
        The phase ends when event·x falls through zero (q̇3 for the drum stop,
        m2 g − S for lift-off).
    next_by_event : int or None
        Index of the phase that follows the event.
    event_name : str
        Key of the event time in ``Result.events`` (``"drum_stop"``, ``"liftoff"``).
    stops_drum : bool
        At the event the brake sticks: q̇3 = 0 exactly.
    """

    name: str
    A: np.ndarray
    forcing: np.ndarray
    generalized_force: np.ndarray
    constraints: tuple = ()
    until: object = math.inf
    next_by_time: int | None = None
    event: np.ndarray | None = None
    next_by_event: int | None = None
    event_name: str = ""
    stops_drum: bool = False

    def rhs(self, t, x):
        """ẋ at time t [s] and state x (x may be (6,) or (6, n))."""
        b = self.forcing @ np.array([1.0, t, t * t])
        return self.A @ x + (b if x.ndim == 1 else b[:, None])

    def on_event(self, x):
        """The state with which the next phase starts after the event."""
        x = np.array(x, dtype=float)
        if self.stops_drum:
            x[..., 5] = 0.0
        return x

    @property
    def is_last(self):
        """No phase follows (the run ends in this one)."""
        return self.next_by_time is None and self.next_by_event is None


def phase(name, M, B, K, f_coeffs, constraints=(), **how_it_ends):
    """A :class:`Phase` of M q̈ + B q̇ + K q = f(t) under the constraints (:func:`first_order`)."""
    A, forcing = first_order(M, B, K, f_coeffs, constraints or None)
    return Phase(name, A, forcing, np.asarray(f_coeffs, dtype=float), tuple(constraints), **how_it_ends)


def hoist_forces(p, case, law):
    """Generalized forces f(t) [N] (..., 3, 3), columns 1, t, t²: f_g plus the force on q3.

    ``law``: ``"drive"`` F_p = Q + F_din (1 − t²/T²) of eq. (5) (lifting, 0 <= t <= T),
    ``"steady"`` F_p = Q after T, ``"brake"`` Q3 = −F_k of eq. (6) (lowering), ``"none"``
    (a held or speed-driven drum: its force is a constraint force). Q = m2 g.
    """
    f = np.zeros(np.shape(np.asarray(p.m2 * p.g)) + (3, 3))
    f[..., :, 0] = gravity_force(p.m2, p.g, case)
    Q = p.m2 * p.g
    if law == "drive":
        f[..., 2, 0] += Q + p.F_din
        f[..., 2, 2] -= p.F_din / p.T**2
    elif law == "steady":
        f[..., 2, 0] += Q
    elif law == "brake":
        f[..., 2, 0] -= p.F_k
    return f


def crane_phases(p, case="lifting", variant="paper"):
    """The phases of lifting or lowering, for one parameter set or arrays of them.

    Parameters
    ----------
    p : CraneParameters, or any object with the fields of one as attributes
        (floats or arrays that broadcast: the sweeps' scenarios).
    case : {"lifting", "braking"}
    variant : {"paper", "rope-loaded"}

    Returns
    -------
    tuple of Phase
        Lifting: ``start`` for 0 <= t <= T with F_p of eq. (5), then ``steady``
        with F_p = Q. Lowering: ``braking`` with the constant F_k (eq. 6) until
        the drum stops (q̇3 falls through 0), then ``held``: the friction brake
        holds the drum (q3 fixed) while girder and rope ring down.
    """
    check_choice("case", case, CASES)
    M = mass_matrix(p.m1, p.m2, p.m3_lifting if case == "lifting" else p.m3_braking, case, variant)
    B, K = damping_matrix(p.b1, p.b2), stiffness_matrix(p.c1, p.c_ue)
    if case == "lifting":
        return (phase("start", M, B, K, hoist_forces(p, case, "drive"), until=p.T, next_by_time=1),
                phase("steady", M, B, K, hoist_forces(p, case, "steady")))
    drum_speed = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
    return (phase("braking", M, B, K, hoist_forces(p, case, "brake"), event=drum_speed,
                  next_by_event=1, event_name="drum_stop", stops_drum=True),
            phase("held", M, B, K, hoist_forces(p, case, "none"), [DRUM]))


def crane_initial_state(p, case="lifting"):
    """x(0) = [q1st, 0, 0, 0, 0, v0] [m, m/s]: eq. (24) (v0 = 0) or eq. (28) (v0 = v_diz); (..., 6)."""
    q1st = np.asarray(p.m2 * p.g / p.c1, dtype=float)
    shape = np.broadcast_shapes(q1st.shape, np.shape(p.v_diz))
    x = np.zeros(shape + (6,))
    x[..., 0] = q1st
    if case == "braking":
        x[..., 5] = p.v_diz
    return x


@dataclass(frozen=True, eq=False)
class CraneModel:
    """Equations of motion of one case and variant for one parameter set.

    Parameters
    ----------
    params : CraneParameters
    case : {"lifting", "braking"}
    variant : {"paper", "rope-loaded"}

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> m = CraneModel(CraneParameters.from_table1(), "lifting")
    >>> m.mass_matrix.tolist()
    [[4475.0, 250.0, -4400.0], [250.0, 250.0, -250.0], [-4400.0, -250.0, 4400.0]]
    """

    params: object
    case: str = "lifting"
    variant: str = "paper"
    mass_matrix: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        check_choice("case", self.case, CASES)
        check_choice("variant", self.variant, VARIANTS)
        m = self.masses
        object.__setattr__(self, "mass_matrix", mass_matrix(*m, self.case, self.variant))

    # -- the three matrices ----------------------------------------------------
    @property
    def masses(self):
        """(m1, m2, m3) [kg] of this case."""
        p = self.params
        return np.array([p.m1, p.m2, p.m3(self.case)])

    @property
    def kinematics(self):
        """A_kin with v = A_kin q̇ (eq. 12 for lifting) [-]."""
        return kinematics(self.case, self.variant)

    @property
    def damping_matrix(self):
        """B = diag(b1, b2, 0) [N s/m], from the dissipation function (22)."""
        return damping_matrix(self.params.b1, self.params.b2)

    @property
    def stiffness_matrix(self):
        """K = diag(c1, c_ue, 0) [N/m], from the potential energy (21)/(26)."""
        return stiffness_matrix(self.params.c1, self.params.c_ue)

    @property
    def sign(self):
        """+1 for lifting (q3 reels in), −1 for lowering (q3 pays out)."""
        return case_sign(self.case)

    @property
    def gravity_force(self):
        """f_g = −∂E_p^ter/∂q = [m2 g, 0, ∓m2 g] [N], eqs. (20) and (26)."""
        return gravity_force(self.params.m2, self.params.g, self.case)

    # -- initial state and phases ------------------------------------------------
    def initial_state(self):
        """x(0) = [q1st, 0, 0, 0, 0, v0]: eq. (24) (v0 = 0) or eq. (28) (v0 = v_diz)."""
        return crane_initial_state(self.params, self.case)

    def phases(self):
        """The phases of the motion (:func:`crane_phases`)."""
        return crane_phases(self.params, self.case, self.variant)

    # -- quantities from a solution -------------------------------------------
    def hoist_force(self, q, qd, qdd):
        """Force of the drive (lifting) or brake (lowering) on the rope [N].

        From the third line of (23)/(27): Q3 = M₃·q̈ + B₃·q̇ + K₃·q − f_g,3;
        returns F_p = Q3 (lifting) or F_k = −Q3 (lowering). While the brake
        holds the drum this is the holding force it must supply.
        """
        Q3 = self.mass_matrix[2] @ qdd + self.damping_matrix[2] @ qd + self.stiffness_matrix[2] @ q - self.gravity_force[2]
        return self.sign * Q3

    def rope_force(self, q, qd):
        """Rope force S = c_ue (q2 + f_st) + b2 q̇2 [N] (docs/model-notes.md)."""
        p = self.params
        return p.c_ue * (q[1] + p.f_st) + p.b2 * qd[1]

    def energy(self, q, qd):
        """Kinetic, potential [J]: E_k = ½ q̇ᵀMq̇ (11); E_p of (21)/(26).

        E_p = ½ c1 q1² + ½ c_ue (q2 + f_st)² + m2 g (−q1 − q2 ± q3); arrays of
        shape (3, n) in.
        """
        p = self.params
        kinetic = 0.5 * np.einsum("in,ij,jn->n", qd, self.mass_matrix, qd)
        # eq. (20)/(26): the load's potential m2 g (−q1 − q2 ± q3); its q2 part
        # is what the static stretch f_st cancels in the equations of motion
        load = p.m2 * p.g * (-q[0] - q[1] + self.sign * q[2])
        potential = 0.5 * p.c1 * q[0] ** 2 + 0.5 * p.c_ue * (q[1] + p.f_st) ** 2 + load
        return kinetic, potential

    def dissipation_power(self, qd):
        """2Φ = b1 q̇1² + b2 q̇2² [W], the rate of energy dissipated (22)."""
        return self.params.b1 * qd[0] ** 2 + self.params.b2 * qd[1] ** 2

    def load_height(self, q):
        """Height of the load above the ground y2 [m], eqs. (18)-(19).

        y2 = H − q1 − (l ∓ q3) − q2 − f_st, the rope's static stretch included.
        """
        p = self.params
        return p.H - q[0] - (p.l - self.sign * q[2]) - q[1] - p.f_st


def drum_stop_estimate(params):
    """Time [s] at which the brake stops the lowering drum, from momentum alone.

    The third line of (27) integrated once: (m2 + m3)(q̇1 + q̇3) + m2 q̇2 =
    (m2 + m3) v + (m2 g − F_k) t. Where girder and rope velocities are small,
    q̇3 = 0 at

    .. math:: t_{stop} = \\frac{(m_2 + m_3)\\, v_{diz}}{F_k - m_2 g}.

    ``inf`` if F_k <= m2 g (the brake cannot stop the load).

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(drum_stop_estimate(CraneParameters.from_table1()), 3)
    5.835
    """
    excess = params.F_k - params.m2 * params.g
    if excess <= 0:
        return math.inf
    return (params.m2 + params.m3_braking) * params.v_diz / excess


def girder_identity_residual(model, t, q1, q1d, q1dd, hoist_force):
    """Residual of m1 q̈1 + b1 q̇1 + c1 q1 − F [N], zero in the paper's model.

    F is F_p for lifting, F_k for lowering while the brake slips (docs/model-notes.md,
    "A consequence worth teaching").
    """
    p = model.params
    return p.m1 * q1dd + p.b1 * q1d + p.c1 * q1 - hoist_force
