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

from crane.params.errors import CraneInputError, check_choice

CASES = ("lifting", "braking")
VARIANTS = ("paper", "rope-loaded")

#: Velocities of (m1, m2, m3) in terms of (q̇1, q̇2, q̇3).
KINEMATICS = {
    ("lifting", "paper"): ((1, 0, 0), (1, 1, -1), (-1, 0, 1)),        # eq. (12)
    ("lifting", "rope-loaded"): ((1, 0, 0), (1, 1, -1), (0, 0, 1)),
    ("braking", "paper"): ((1, 0, 0), (1, 1, 1), (1, 0, 1)),          # implied by (27)
    ("braking", "rope-loaded"): ((1, 0, 0), (1, 1, 1), (0, 0, 1)),
}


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
    constraints : array_like, shape (..., r, n), optional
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
        G = np.asarray(constraints, dtype=float)          # (..., r, n): rows may differ by scenario
        MG = Minv @ np.swapaxes(G, -1, -2)                # (..., n, r)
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
    A : ndarray, shape (..., 2n, 2n)
        System matrix [1/s, 1/s^2]; n = 3 for the three-mass model, N + 2 for the beam
        (:mod:`crane.physics.beam`).
    forcing : ndarray, shape (..., 2n, 3)
        Columns: the coefficients of 1, t, t² of b(t); t is the time of the run [s].
    generalized_force : ndarray, shape (..., n, 3)
        Columns: coefficients of 1, t, t² of f(t) [N, N/s, N/s^2].
    constraints : tuple of tuple
        The rows G of G q̈ = 0 that hold (:data:`GROUND`, :data:`DRUM`), in (q1, q2, q3).
    until : float or ndarray
        Time [s] at which the phase hands over to ``next_by_time`` (``inf``: never).
    next_by_time : int or None
        Index of the phase that follows at ``until``.
    event : ndarray, shape (..., 2n), or None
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
            x[..., -1] = 0.0      # q̇3, the last state of every model
        return x

    @property
    def is_last(self):
        """No phase follows (the run ends in this one)."""
        return self.next_by_time is None and self.next_by_event is None


def phase(name, M, B, K, f_coeffs, constraints=(), transform=None, **how_it_ends):
    """A :class:`Phase` of M q̈ + B q̇ + K q = f(t) under the constraints (:func:`first_order`).

    ``constraints`` are rows in (q1, q2, q3) (:data:`GROUND`, :data:`DRUM`); with a
    ``transform`` T (the girder's, :func:`system_matrices`) they act as G T on the model's
    own coordinates.
    """
    G = None
    if constraints:
        G = np.asarray(constraints, dtype=float)
        if transform is not None:
            G = G @ transform
    A, forcing = first_order(M, B, K, f_coeffs, G)
    return Phase(name, A, forcing, np.asarray(f_coeffs, dtype=float), tuple(constraints), **how_it_ends)


# -- the girder: one mass on one spring, or a beam ------------------------------------
class LumpedGirder:
    """The paper's girder: one mass m1 on one spring c1 with one damper b1, eqs. (1), (2), (4).

    A girder description gives the model its own coordinates (here one, q1 itself), their
    mass, damping and stiffness matrices, the point mass that moves with the suspension point
    (here m1, the trolley and the reduced girder mass) and the shape φ that maps the girder's
    coordinates to q1 = φ·η. The beam (:class:`crane.physics.beam.BeamGirder`) gives N modes.
    """

    name = "lumped"
    modes = 1

    def shape_at_trolley(self, p):
        """φ [-], shape (..., 1): q1 is the girder's coordinate itself."""
        return np.ones(np.shape(np.asarray(p.m1, dtype=float)) + (1,))

    def point_mass(self, p):
        """The mass that moves with q1 in the kinematics [kg]: m1 of eq. (1)."""
        return p.m1

    def matrices(self, p):
        """(M_g, B_g, K_g), shape (..., 1, 1): 0 (m1 is the point mass), b1 [N s/m], c1 [N/m]."""
        b1, c1 = np.broadcast_arrays(np.asarray(p.b1, dtype=float), np.asarray(p.c1, dtype=float))
        return np.zeros(c1.shape + (1, 1)), b1[..., None, None], c1[..., None, None]

    def __repr__(self):
        return "LumpedGirder()"


LUMPED = LumpedGirder()


def girder_transform(phi):
    """T [-], shape (..., 3, N + 2): (q1, q2, q3) = T (η1..ηN, q2, q3), q1 = φ·η.

    Examples
    --------
    >>> girder_transform(np.ones(1)).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    """
    phi = np.asarray(phi, dtype=float)
    n_g = phi.shape[-1]
    T = np.zeros(phi.shape[:-1] + (3, n_g + 2))
    T[..., 0, :n_g] = phi
    T[..., 1, n_g] = 1.0
    T[..., 2, n_g + 1] = 1.0
    return T


def _plus_girder(A, A_g):
    """A with the girder's own block A_g added to its leading N × N corner (shapes broadcast)."""
    n_g = A_g.shape[-1]
    lead = np.broadcast_shapes(A.shape[:-2], A_g.shape[:-2])
    out = np.array(np.broadcast_to(A, lead + A.shape[-2:]))
    out[..., :n_g, :n_g] += A_g
    return out


def system_matrices(p, case="lifting", variant="paper", girder=None):
    r"""M, B, K of the hoist on a girder, and the transform T to (q1, q2, q3).

    Parameters
    ----------
    p : CraneParameters, or an object with its fields as attributes (arrays broadcast)
    case : {"lifting", "braking", "liftoff"}
    variant : {"paper", "rope-loaded"}
    girder : LumpedGirder or crane.physics.beam.BeamGirder, optional
        Default: the paper's one mass on one spring (:data:`LUMPED`).

    Returns
    -------
    M, B, K : ndarray, shape (..., n, n)
        [kg], [N s/m], [N/m] in the coordinates r = (η, q2, q3), n = N + 2.
    T : ndarray, shape (..., 3, n)
        (q1, q2, q3) = T r (:func:`girder_transform`).

    Notes
    -----
    The kinetic energy (11) of the point mass at the suspension point, the load and the
    mechanism is ½ q̇ᵀ M₃ q̇ with M₃ = A_kinᵀ diag(m_point, m2, m3) A_kin (:func:`mass_matrix`);
    with q = T r it is ½ ṙᵀ Tᵀ M₃ T ṙ. The girder's own energies add its block:

    .. math:: M = T^T M_3 T + M_g, \quad B = T^T \mathrm{diag}(0, b_2, 0) T + B_g, \quad
              K = T^T \mathrm{diag}(0, c_{ue}, 0) T + K_g.

    For the paper's girder T = I, m_point = m1, B_g = b1, K_g = c1, M_g = 0: the matrices of
    eqs. (23) and (27) exactly.
    """
    girder = LUMPED if girder is None else girder
    kin_case = "lifting" if case == "liftoff" else case
    m3 = p.m3_lifting if kin_case == "lifting" else p.m3_braking
    T = girder_transform(girder.shape_at_trolley(p))
    Tt = np.swapaxes(T, -1, -2)
    M_g, B_g, K_g = girder.matrices(p)
    M = _plus_girder(Tt @ mass_matrix(girder.point_mass(p), p.m2, m3, kin_case, variant) @ T, M_g)
    B = _plus_girder(Tt @ damping_matrix(0.0 * np.asarray(p.b2), p.b2) @ T, B_g)
    K = _plus_girder(Tt @ stiffness_matrix(0.0 * np.asarray(p.c_ue), p.c_ue) @ T, K_g)
    return M, B, K, T


def state_row(row, T):
    """A row on the state (q1, q2, q3, q̇1, q̇2, q̇3), shape (..., 6), as a row on (r, ṙ): (..., 2n)."""
    row = np.asarray(row, dtype=float)
    return np.concatenate([row[..., None, :3] @ T, row[..., None, 3:] @ T], axis=-1)[..., 0, :]


def girder_static(girder, p, load):
    """The girder's coordinates [m] under a static load [N] at the trolley: η = K_g⁻¹ φ P; (..., N).

    For the paper's girder: q1st = m2 g / c1 (eq. 24) with P = m2 g.
    """
    girder = LUMPED if girder is None else girder
    phi = girder.shape_at_trolley(p)
    K_g = girder.matrices(p)[2]
    P = np.asarray(load, dtype=float)[..., None]
    return np.linalg.solve(K_g, (phi * P)[..., None])[..., 0]


def hoist_forces(p, case, law):
    """Generalized forces f(t) [N] (..., 3, 3), columns 1, t, t²: f_g plus the force on q3.

    ``law``: ``"drive"`` F_p = Q + F_din (1 − t²/T²) of eq. (5) (lifting, 0 <= t <= T),
    ``"steady"`` F_p = Q after T, ``"brake"`` Q3 = −F_k of eq. (6) (lowering), ``"none"``
    (a held or speed-driven drum: its force is a constraint force). Q = m2 g.
    On a girder with its own coordinates the forces act through Tᵀ (:func:`crane_phases`).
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


def crane_phases(p, case="lifting", variant="paper", girder=None):
    """The phases of lifting or lowering, for one parameter set or arrays of them.

    Parameters
    ----------
    p : CraneParameters, or any object with the fields of one as attributes
        (floats or arrays that broadcast: the sweeps' scenarios).
    case : {"lifting", "braking"}
    variant : {"paper", "rope-loaded"}
    girder : LumpedGirder or crane.physics.beam.BeamGirder, optional
        The paper's girder (default) or the beam (:func:`system_matrices`).

    Returns
    -------
    tuple of Phase
        Lifting: ``start`` for 0 <= t <= T with F_p of eq. (5), then ``steady``
        with F_p = Q. Lowering: ``braking`` with the constant F_k (eq. 6) until
        the drum stops (q̇3 falls through 0), then ``held``: the friction brake
        holds the drum (q3 fixed) while girder and rope ring down.
    """
    check_choice("case", case, CASES)
    M, B, K, T = system_matrices(p, case, variant, girder)
    Tt = np.swapaxes(T, -1, -2)

    def forces(law):
        return Tt @ hoist_forces(p, case, law)

    if case == "lifting":
        return (phase("start", M, B, K, forces("drive"), until=p.T, next_by_time=1),
                phase("steady", M, B, K, forces("steady")))
    drum_speed = np.zeros(2 * M.shape[-1])
    drum_speed[-1] = 1.0                     # q̇3, the last state
    return (phase("braking", M, B, K, forces("brake"), event=drum_speed,
                  next_by_event=1, event_name="drum_stop", stops_drum=True),
            phase("held", M, B, K, forces("none"), [DRUM], transform=T))


def crane_initial_state(p, case="lifting", girder=None):
    """x(0) = [q1st, 0, 0, 0, 0, v0] [m, m/s]: eq. (24) (v0 = 0) or eq. (28) (v0 = v_diz); (..., 2n).

    On a girder with N coordinates the girder starts deflected statically by the load,
    η = K_g⁻¹ φ m2 g (:func:`girder_static`); q2, q3 and the velocities as for three masses.
    """
    eta = girder_static(girder, p, p.m2 * p.g)
    n = eta.shape[-1] + 2
    shape = np.broadcast_shapes(eta.shape[:-1], np.shape(p.v_diz))
    x = np.zeros(shape + (2 * n,))
    x[..., : n - 2] = eta
    if case == "braking":
        x[..., -1] = p.v_diz
    return x


@dataclass(frozen=True, eq=False)
class CraneModel:
    """Equations of motion of one case and variant for one parameter set.

    Parameters
    ----------
    params : CraneParameters
    case : {"lifting", "braking"}
    variant : {"paper", "rope-loaded"}
    girder : LumpedGirder or crane.physics.beam.BeamGirder, optional
        The paper's one mass on one spring (default), or the girder as a beam.

    Notes
    -----
    The model's coordinates are r = (η1..ηN, q2, q3) (N = 1 and η1 = q1 for the paper's
    girder); the state is x = (r, ṙ). Its methods take r and ṙ, arrays of shape (n, k);
    :attr:`transform` maps them to (q1, q2, q3).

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
    girder: object = None
    mass_matrix: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        check_choice("case", self.case, CASES)
        check_choice("variant", self.variant, VARIANTS)
        self._build()

    def _build(self):
        """The matrices of this case, variant and girder (:func:`system_matrices`)."""
        if self.girder is None:
            object.__setattr__(self, "girder", LUMPED)
        M, B, K, T = system_matrices(self.params, self.case, self.variant, self.girder)
        for name, value in (("mass_matrix", M), ("_B", B), ("_K", K), ("transform", T)):
            object.__setattr__(self, name, value)

    # -- the three matrices ----------------------------------------------------
    @property
    def masses(self):
        """(m1, m2, m3) [kg] of this case (m1: the point mass at the suspension point)."""
        p = self.params
        return np.array([self.girder.point_mass(p), p.m2, p.m3(self.case)])

    @property
    def n_coordinates(self):
        """n: the girder's N coordinates and q2, q3."""
        return self.mass_matrix.shape[-1]

    @property
    def kinematics(self):
        """A_kin with v = A_kin q̇ (eq. 12 for lifting) [-]."""
        return kinematics(self.case, self.variant)

    @property
    def damping_matrix(self):
        """B [N s/m], from the dissipation function (22): diag(b1, b2, 0) for the paper's girder."""
        return self._B

    @property
    def stiffness_matrix(self):
        """K [N/m], from the potential energy (21)/(26): diag(c1, c_ue, 0) for the paper's girder."""
        return self._K

    @property
    def sign(self):
        """+1 for lifting (q3 reels in), −1 for lowering (q3 pays out)."""
        return case_sign(self.case)

    @property
    def gravity_force(self):
        """f_g = −∂E_p^ter/∂r [N], eqs. (20) and (26): Tᵀ [m2 g, 0, ∓m2 g]."""
        return self.transform.T @ gravity_force(self.params.m2, self.params.g, self.case)

    # -- from the model's coordinates to what is shown ------------------------------
    def q1(self, q):
        """Girder deflection at the suspension point q1 = φ·η [m] (q: the model's coordinates)."""
        return self.transform[0] @ q

    def lumped(self, q):
        """(q1, q2, q3) [m] of the model's coordinates, shape (3, k)."""
        return self.transform @ q

    @property
    def q1_static(self):
        """Static deflection at the suspension point under the load m2 g [m]: m2 g/c1 (eq. 24)."""
        p = self.params
        if self.girder is LUMPED:
            return p.q1_static
        return float(self.transform[0] @ np.concatenate([girder_static(self.girder, p, p.m2 * p.g), [0.0, 0.0]]))

    def girder_force(self, q):
        """The force the girder carries at the suspension point as a spring, c q1 [N].

        c1 q1 for the paper's girder; for a beam its static stiffness at the trolley,
        m2 g / q1st (the N modes' own).
        """
        if self.girder is LUMPED:
            return self.params.c1 * q[0]
        return self.params.m2 * self.params.g / self.q1_static * self.q1(q)

    def natural_frequencies_hz(self):
        """Undamped natural frequencies f = ω/2π [Hz] of M r̈ + K r = 0, the drum free, ascending.

        The drum's rigid-body mode (ω = 0) is left out: an ω² within 1e-9 of the largest
        counts as zero, so that round-off never decides what is a mode.
        """
        from scipy.linalg import eigh

        omega2 = eigh(self.stiffness_matrix, self.mass_matrix, eigvals_only=True)
        keep = omega2 > 1e-9 * np.max(np.abs(omega2))
        return np.sqrt(omega2[keep]) / (2.0 * math.pi)

    # -- initial state and phases ------------------------------------------------
    def initial_state(self):
        """x(0) = [q1st, 0, 0, 0, 0, v0]: eq. (24) (v0 = 0) or eq. (28) (v0 = v_diz)."""
        return crane_initial_state(self.params, self.case, self.girder)

    def phases(self):
        """The phases of the motion (:func:`crane_phases`)."""
        return crane_phases(self.params, self.case, self.variant, self.girder)

    # -- quantities from a solution -------------------------------------------
    def hoist_force(self, q, qd, qdd):
        """Force of the drive (lifting) or brake (lowering) on the rope [N].

        From the q3 line (the last) of (23)/(27): Q3 = M₃·q̈ + B₃·q̇ + K₃·q − f_g,3;
        returns F_p = Q3 (lifting) or F_k = −Q3 (lowering). While the brake
        holds the drum this is the holding force it must supply.
        """
        Q3 = (self.mass_matrix[-1] @ qdd + self.damping_matrix[-1] @ qd + self.stiffness_matrix[-1] @ q
              - self.gravity_force[-1])
        return self.sign * Q3

    def rope_force(self, q, qd):
        """Rope force S = c_ue (q2 + f_st) + b2 q̇2 [N] (docs/model-notes.md)."""
        p = self.params
        return p.c_ue * (q[-2] + p.f_st) + p.b2 * qd[-2]

    def energy(self, q, qd):
        """Kinetic, potential [J]: E_k = ½ q̇ᵀMq̇ (11); E_p of (21)/(26).

        E_p = ½ ηᵀK_gη + ½ c_ue (q2 + f_st)² + m2 g (−q1 − q2 ± q3), ½ c1 q1² the girder's
        part for the paper's girder; arrays of shape (n, k) in.
        """
        p = self.params
        kinetic = 0.5 * np.einsum("in,ij,jn->n", qd, self.mass_matrix, qd)
        n_g = self.n_coordinates - 2
        K_g = self.girder.matrices(p)[2]
        girder = 0.5 * np.einsum("in,ij,jn->n", q[:n_g], K_g, q[:n_g])
        # eq. (20)/(26): the load's potential m2 g (−q1 − q2 ± q3); its q2 part
        # is what the static stretch f_st cancels in the equations of motion
        load = p.m2 * p.g * (-self.q1(q) - q[-2] + self.sign * q[-1])
        potential = girder + 0.5 * p.c_ue * (q[-2] + p.f_st) ** 2 + load
        return kinetic, potential

    def dissipation_power(self, qd):
        """2Φ = q̇ᵀBq̇ [W] (b1 q̇1² + b2 q̇2² for the paper's girder), the rate of energy dissipated (22)."""
        return np.einsum("in,ij,jn->n", qd, self.damping_matrix, qd)

    def load_height(self, q):
        """Height of the load above the ground y2 [m], eqs. (18)-(19).

        y2 = H − q1 − (l ∓ q3) − q2 − f_st, the rope's static stretch included.
        """
        p = self.params
        return p.H - self.q1(q) - (p.l - self.sign * q[-1]) - q[-2] - p.f_st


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
