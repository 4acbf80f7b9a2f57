"""The three-mass model of the paper: lifting, eqs. (23)-(24), and braking
while lowering, eqs. (27)-(28), built from the kinematics.

Coordinates (model notes): q1 girder deflection at the suspension point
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
ẋ = A x + b(τ), b a polynomial of degree <= 2 in the phase's local time τ.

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


@dataclass(frozen=True, eq=False)
class Phase:
    """One stretch of time in which ẋ = A x + b(τ) holds with fixed A.

    Attributes
    ----------
    name : str
        E.g. ``"start"``, ``"steady"``, ``"braking"``, ``"held"``.
    A : ndarray, shape (6, 6)
        System matrix [1/s, 1/s^2].
    forcing : ndarray, shape (6, 3)
        Columns are the coefficients of 1, τ, τ² of b(τ); τ is the time since
        the phase began [s].
    generalized_force : ndarray, shape (3, 3)
        Columns: coefficients of 1, τ, τ² of f(τ) [N, N/s, N/s^2].
    duration : float
        Longest the phase lasts [s] (``inf``: until its event or the end).
    event : ndarray, shape (6,) or None
        The phase ends when event·x falls through zero (e.g. q̇3 for the drum stop).
    on_event : callable or None
        Maps the state at the event to the next phase's initial state.
    event_name : str
        Key of the event time in ``Result.events`` (e.g. ``"drum_stop"``).
    """

    name: str
    A: np.ndarray
    forcing: np.ndarray
    generalized_force: np.ndarray
    duration: float = math.inf
    event: np.ndarray | None = None
    on_event: object = None
    event_name: str = ""

    def rhs(self, tau, x):
        """ẋ at local time τ [s] and state x (x may be (6,) or (6, n))."""
        b = self.forcing @ np.array([1.0, tau, tau * tau])
        return self.A @ x + (b if x.ndim == 1 else b[:, None])


def first_order(M, B, K, f_coeffs, locked=()):
    """System matrix A and forcing coefficients of ẋ = A x + b for M q̈ + B q̇ + K q = f.

    Parameters
    ----------
    M, B, K : ndarray, shape (3, 3)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices.
    f_coeffs : ndarray, shape (3, 3)
        Polynomial coefficients (columns 1, τ, τ²) of the generalized forces [N].
    locked : tuple of int
        Coordinates held fixed (a brake holding the drum): their acceleration
        is zero and their own equation (which carries the holding reaction) is
        dropped.
    """
    n = M.shape[0]
    free = [i for i in range(n) if i not in locked]
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    forcing = np.zeros((2 * n, f_coeffs.shape[1]))
    Minv = np.linalg.inv(M[np.ix_(free, free)])
    rows = [n + i for i in free]
    A[np.ix_(rows, range(n))] = -Minv @ K[free, :]
    A[np.ix_(rows, range(n, 2 * n))] = -Minv @ B[free, :]
    forcing[rows, :] = Minv @ f_coeffs[free, :]
    for i in locked:  # a held coordinate keeps its (zero) velocity
        A[i, :] = 0.0
    return A, forcing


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
        object.__setattr__(self, "mass_matrix", self.kinematics.T @ np.diag(self.masses) @ self.kinematics)

    # -- the three matrices ----------------------------------------------------
    @property
    def masses(self):
        """(m1, m2, m3) [kg] of this case."""
        p = self.params
        return np.array([p.m1, p.m2, p.m3(self.case)])

    @property
    def kinematics(self):
        """A_kin with v = A_kin q̇ (eq. 12 for lifting) [-]."""
        return np.array(KINEMATICS[(self.case, self.variant)], dtype=float)

    @property
    def damping_matrix(self):
        """B = diag(b1, b2, 0) [N s/m], from the dissipation function (22)."""
        return np.diag([self.params.b1, self.params.b2, 0.0])

    @property
    def stiffness_matrix(self):
        """K = diag(c1, c_ue, 0) [N/m], from the potential energy (21)/(26)."""
        return np.diag([self.params.c1, self.params.c_ue, 0.0])

    @property
    def sign(self):
        """+1 for lifting (q3 reels in), −1 for lowering (q3 pays out)."""
        return 1.0 if self.case == "lifting" else -1.0

    @property
    def gravity_force(self):
        """f_g = −∂E_p^ter/∂q = [m2 g, 0, ∓m2 g] [N], eqs. (20) and (26)."""
        w = self.params.m2 * self.params.g
        return np.array([w, 0.0, -self.sign * w])

    # -- forcing and phases --------------------------------------------------
    def initial_state(self):
        """x(0) = [q1st, 0, 0, 0, 0, v0]: eq. (24) (v0 = 0) or eq. (28) (v0 = v_diz)."""
        p = self.params
        v0 = 0.0 if self.case == "lifting" else p.v_diz
        return np.array([p.q1_static, 0.0, 0.0, 0.0, 0.0, v0])

    def phases(self):
        """The phases of the motion, in order.

        Lifting: ``start`` for 0 <= t <= T with F_p of eq. (5), then ``steady``
        with F_p = Q. Lowering: ``braking`` with the constant F_k (eq. 6) until
        the drum stops (q̇3 falls through 0), then ``held``: the friction brake
        holds the drum (q3 fixed) while girder and rope ring down.
        """
        p = self.params
        M, B, K = self.mass_matrix, self.damping_matrix, self.stiffness_matrix
        coeffs = np.zeros((3, 3))
        coeffs[:, 0] = self.gravity_force
        if self.case == "lifting":
            start = coeffs.copy()
            start[2, 0] += p.Q + p.F_din   # eq. (5): Q + F_din (1 − τ²/T²)
            start[2, 2] -= p.F_din / p.T**2
            steady = coeffs.copy()
            steady[2, 0] += p.Q
            return (
                Phase("start", *first_order(M, B, K, start), start, duration=p.T),
                Phase("steady", *first_order(M, B, K, steady), steady),
            )
        braking = coeffs.copy()
        braking[2, 0] -= p.F_k             # Q3 = −F_k
        held = coeffs.copy()               # the brake's reaction is not known in advance
        drum_speed = np.zeros(6)
        drum_speed[5] = 1.0
        return (
            Phase("braking", *first_order(M, B, K, braking), braking,
                  event=drum_speed, on_event=_stop_drum, event_name="drum_stop"),
            Phase("held", *first_order(M, B, K, held, locked=(2,)), held),
        )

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
        """Rope force S = c_ue (q2 + f_st) + b2 q̇2 [N] (model notes)."""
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


def _stop_drum(x):
    """State at the drum stop: the brake sticks, q̇3 = 0 exactly."""
    x = np.array(x, dtype=float)
    x[5] = 0.0
    return x


def girder_identity_residual(model, t, q1, q1d, q1dd, hoist_force):
    """Residual of m1 q̈1 + b1 q̇1 + c1 q1 − F [N], zero in the paper's model.

    F is F_p for lifting, F_k for lowering while the brake slips (model notes,
    "A consequence worth teaching").
    """
    p = model.params
    return p.m1 * q1dd + p.b1 * q1d + p.c1 * q1 - hoist_force
