r"""The girder as a beam: a simply supported Euler-Bernoulli beam in N modes, the trolley anywhere.

The paper replaces the girder by one mass m1 = 0.493 m_nk + m_kol on one spring c1 = 48EI/L³
(eqs. 1, 2) with the trolley at midspan. Here the girder is a uniform, simply supported beam of
span L, bending stiffness EI and mass per length μ (the girder with what rides along it: rail,
walkway), deflecting (down positive) as

.. math:: w(x, t) = \sum_{n=1}^{N} \eta_n(t)\, \sin\frac{n\pi x}{L},

the bare beam's own modes (they satisfy w = w'' = 0 at both supports). The trolley with the
hoist is a point mass m_t at x = a and carries the rope there; the deflection under it is

.. math:: q_1 = w(a, t) = \sum_n \varphi_n \eta_n, \quad \varphi_n = \sin\frac{n\pi a}{L}.

Energies (the beam's; Clough & Penzien, *Dynamics of Structures*, 2nd ed., 1993, §§ 8-2, 18-3;
Timoshenko, Young & Weaver, *Vibration Problems in Engineering*, 5th ed., 1990, § 5.3):

.. math:: E_k = \tfrac12 \int_0^L \mu \dot w^2\,dx = \tfrac12 \sum_n m_n \dot\eta_n^2, \quad
          m_n = \frac{\mu L}{2}; \qquad
          E_p = \tfrac12 \int_0^L EI\, w''^2\,dx = \tfrac12 \sum_n k_n \eta_n^2, \quad
          k_n = \frac{EI L}{2} \left(\frac{n\pi}{L}\right)^4,

the modes being orthogonal. The trolley, the load and the mechanism enter through the paper's
kinematics with q̇1 = φ·η̇ (:func:`crane.physics.model.system_matrices`): the same eqs. (11)-(22),
the same phases, the same solvers. With N = 1 and a = L/2 the beam *is* a three-mass model with

.. math:: m_1 = \frac{\mu L}{2} + m_t = 0.5\, m_{nk} + m_t, \qquad
          c_1 = \frac{\pi^4}{2} \frac{EI}{L^3} = 48.7\, \frac{EI}{L^3},

beside the paper's 0.493 and 48 (eq. 1 and 2): the sine's kinetic energy and the sine's strain
energy, where eq. (2) takes the static stiffness 48EI/L³ (:func:`lumped_equivalent`).

Damping (a documented choice): modal damping, one ratio ζ for every mode,
b_n = 2 ζ √(k_n (m_n + m_t φ_n²)), a diagonal B_g in the modes. With N = 1 at midspan this is
eq. (4)'s b1 = 2 ζ √(c1 m1) exactly, so the default ζ of Table 1, b1/(2√(c1 m1)) = 0.504,
carries the paper's damping to the beam. :data:`STEEL_ZETA` is a steel girder's.

Outputs: the midspan deflection w(L/2) and the bending moment under the trolley (sagging
positive), M(a) = −EI w''(a) = EI Σ (nπ/L)² φ_n η_n; the stress is σ = M/W. The modal sums
converge as n⁻⁴ for the deflection (the static deflection's sine coefficients fall as n⁻⁴)
and only as n⁻² for the moment (its coefficients under a point load fall as n⁻²: the moment
diagram has a kink under the load), so the moment needs many more modes
(:func:`static_deflection_exact`, :func:`static_moment_exact`).

Coordinates as in :mod:`crane.physics.model`: q1 (the deflection under the trolley) measured
from the girder deflected by its own weight and the trolley's, q2 and q3 of the rope and drum.
"""
from dataclasses import dataclass
import math

import numpy as np

from crane.params.errors import CraneInputError
from crane.params.parameters import check_beam_field

#: Modal damping ratio of a steel girder [-]: δ = 0.05 (EN 1991-1-4:2005, Table F.2, steel bridges
#: with ordinary bolts; welded 0.02, high-strength bolts 0.03), ζ = δ/2π.
STEEL_ZETA = 0.05 / (2.0 * math.pi)
#: The span the workbook assumes for Table 1's crane [m] (notebook 02: E = 210 GPa, L = 5 m).
TABLE1_SPAN = 5.0
#: Eq. (1)'s reduction factor, with which Table 1's m1 gives the girder's mass.
PAPER_FACTOR = 0.493


@dataclass(frozen=True, eq=False)
class BeamGirder:
    """A simply supported girder of N modes with the trolley at x = a (module notes).

    Parameters
    ----------
    span : float
        L [m].
    EI : float
        Bending stiffness of the girder(s) together [N m^2].
    mu : float
        Mass per length of the girder with what rides along it [kg/m].
    trolley_mass : float
        The trolley with the hoist's frame, a point mass at x = a [kg] (the load and the
        mechanism's reduced mass m3 come from the crane's parameters).
    a_over_L : float or ndarray
        Trolley position a/L [-], in (0, 1) (:data:`crane.params.parameters.RANGES`); an array
        gives a batch (the sweeps).
    modes : int
        N.
    zeta : float, optional
        Modal damping ratio of every mode [-]; None: the crane's own,
        ζ = b1/(2√(c1 m1)) of its parameters (Table 1: 0.504). :data:`STEEL_ZETA` for steel.

    Examples
    --------
    >>> g = BeamGirder(span=5.0, EI=4.921875e6, mu=30.43, trolley_mass=0.0, modes=1)
    >>> round(float(g.modal_stiffness()[0]) / 1.89e6, 4)     # π⁴/2 / 48
    1.0147
    """

    span: float
    EI: float
    mu: float
    trolley_mass: float = 0.0
    a_over_L: object = 0.5
    modes: int = 8
    zeta: float | None = None

    name = "beam"

    def __post_init__(self):
        for name in ("span", "EI", "mu", "trolley_mass", "a_over_L", "modes"):
            object.__setattr__(self, name, check_beam_field(name, getattr(self, name)))
        for name in ("span", "EI", "mu", "trolley_mass"):
            if np.ndim(getattr(self, name)) != 0:
                raise CraneInputError(f"{name} of a beam must be one number, got an array")
        if self.zeta is not None:
            object.__setattr__(self, "zeta", check_beam_field("zeta", self.zeta))

    # -- construction ----------------------------------------------------------------
    @classmethod
    def from_params(cls, p, span=TABLE1_SPAN, trolley_mass=0.0, factor=PAPER_FACTOR, **options):
        """The beam behind a three-mass parameter set: EI from c1 = 48EI/L³ (eq. 2), μ from m1 (eq. 1).

        Parameters
        ----------
        p : CraneParameters
        span : float
            L [m]; Table 1 gives none, the workbook assumes 5 m (:data:`TABLE1_SPAN`).
        trolley_mass : float
            m_kol [kg] of eq. (1); the rest of m1 is the girder, m_nk = (m1 − m_kol)/0.493.
        factor : float
            Eq. (1)'s reduction factor.
        **options
            ``a_over_L``, ``modes``, ``zeta``.

        Notes
        -----
        :math:`EI = c_1 L^3 / 48`, :math:`\\mu = (m_1 - m_{kol}) / (0.493 L)`. Table 1 (L = 5 m,
        m_kol = 0): EI = 4.92e6 N m² (I = 2343.75 cm⁴ of steel), μ = 30.4 kg/m.

        Examples
        --------
        >>> from crane.params.parameters import CraneParameters
        >>> g = BeamGirder.from_params(CraneParameters.from_table1())
        >>> round(g.EI), round(g.mu, 2)
        (4921875, 30.43)
        """
        if not 0.0 <= trolley_mass < p.m1:
            raise CraneInputError(f"trolley_mass (m_kol of eq. 1) must be >= 0 kg and below m1 = {p.m1:g} kg, "
                                  f"got {trolley_mass:g} kg")
        return cls(span=span, EI=p.c1 * span**3 / 48.0, mu=(p.m1 - trolley_mass) / (factor * span),
                   trolley_mass=trolley_mass, **options)

    def with_options(self, **changes):
        """A copy with fields replaced (``a_over_L``, ``modes``, ``zeta``, ...)."""
        values = {name: getattr(self, name) for name in
                  ("span", "EI", "mu", "trolley_mass", "a_over_L", "modes", "zeta")}
        values.update(changes)
        return BeamGirder(**values)

    # -- modes -----------------------------------------------------------------------
    @property
    def n(self):
        """Mode numbers 1..N."""
        return np.arange(1, self.modes + 1)

    @property
    def wavenumbers(self):
        """nπ/L [1/m]."""
        return self.n * math.pi / self.span

    @property
    def a(self):
        """Trolley position a [m]."""
        return np.asarray(self.a_over_L) * self.span

    def shape(self, x):
        """Mode shapes sin(nπx/L) [-] at positions x [m], shape (..., N)."""
        return np.sin(np.asarray(x, dtype=float)[..., None] * self.wavenumbers)

    def modal_mass(self):
        """m_n = μL/2 [kg], shape (N,): the bare beam's, from ∫ μ sin² = μL/2."""
        return np.full(self.modes, 0.5 * self.mu * self.span)

    def modal_stiffness(self):
        """k_n = (EI L/2)(nπ/L)⁴ [N/m], shape (N,): from ∫ EI (w'')² dx."""
        return 0.5 * self.EI * self.span * self.wavenumbers**4

    def bare_frequencies_hz(self):
        """f_n = (nπ/L)² √(EI/μ) / 2π [Hz] of the bare beam (Clough & Penzien eq. 18-31)."""
        return self.wavenumbers**2 * math.sqrt(self.EI / self.mu) / (2.0 * math.pi)

    def damping_ratio(self, p):
        """ζ [-]: the given one, or the crane's ζ = b1/(2√(c1 m1)) (eq. 4)."""
        if self.zeta is not None:
            return self.zeta
        return p.b1 / (2.0 * np.sqrt(p.c1 * p.m1))

    # -- the interface the model uses (crane.physics.model.system_matrices) -------------
    def shape_at_trolley(self, p=None):
        """φ_n = sin(nπa/L) [-], shape (..., N)."""
        return self.shape(self.a)

    def point_mass(self, p):
        """The trolley m_t [kg]: the mass that moves with q1 in the kinematics (eq. 12)."""
        return self.trolley_mass + 0.0 * np.asarray(p.m2, dtype=float)

    def matrices(self, p):
        """(M_g, B_g, K_g) [kg, N s/m, N/m], shape (..., N, N): the modes' own, diagonal.

        b_n = 2 ζ √(k_n (m_n + m_t φ_n²)) (module notes, "Damping").
        """
        phi = self.shape_at_trolley(p)
        m_n, k_n = self.modal_mass(), self.modal_stiffness()
        zeta = np.asarray(self.damping_ratio(p), dtype=float)[..., None]
        b_n = 2.0 * zeta * np.sqrt(k_n * (m_n + self.trolley_mass * phi**2))
        lead = np.broadcast_shapes(phi.shape[:-1], zeta.shape[:-1], np.shape(np.asarray(p.m2)))
        eye = np.eye(self.modes)
        M_g = np.broadcast_to(m_n * eye, lead + eye.shape)
        K_g = np.broadcast_to(k_n * eye, lead + eye.shape)
        B_g = np.broadcast_to(b_n, lead + (self.modes,))[..., None] * eye
        return M_g, B_g, K_g

    # -- outputs ---------------------------------------------------------------------
    def moment_shape(self):
        """EI (nπ/L)² φ_n [N]: the bending moment under the trolley per modal amplitude, (..., N)."""
        return self.EI * self.wavenumbers**2 * self.shape_at_trolley()

    def output_rows(self, p, size):
        """Rows on y = (r, ṙ, 1, t, t²) of size ``size``: ``q_mid_m`` w(L/2) [m], ``moment_N_m`` M(a) [N m]."""
        rows = {}
        for name, values in (("q_mid_m", self.shape(0.5 * self.span)), ("moment_N_m", self.moment_shape())):
            row = np.zeros(size)
            row[: self.modes] = values
            rows[name] = row
        return rows

    def deflection_along(self, eta, x):
        """w(x) = Σ η_n sin(nπx/L) [m] for modal amplitudes η (N, k) at positions x [m]: (len(x), k)."""
        return self.shape(x) @ np.asarray(eta)

    def static_outputs(self, p, load):
        """Static deflections and moments under a load [N] at the trolley: the N modes' and the exact.

        Returns
        -------
        dict
            ``q1_m``, ``q_mid_m``, ``moment_N_m`` of the N modes (η_n = φ_n P / k_n), and
            ``q1_exact_m``, ``q_mid_exact_m``, ``moment_exact_N_m`` of the beam theory
            (:func:`static_deflection_exact`, :func:`static_moment_exact`).
        """
        phi = self.shape_at_trolley()
        eta = phi * load / self.modal_stiffness()
        a, L = float(self.a), self.span
        return {
            "q1_m": float(phi @ eta), "q_mid_m": float(self.shape(0.5 * L) @ eta),
            "moment_N_m": float(self.moment_shape() @ eta),
            "q1_exact_m": static_deflection_exact(load, a, a, L, self.EI),
            "q_mid_exact_m": static_deflection_exact(load, a, 0.5 * L, L, self.EI),
            "moment_exact_N_m": static_moment_exact(load, a, L),
        }

    def quasi_static_stiffness(self):
        """c(a) = 3EIL / (a²(L − a)²) [N/m]: the exact static stiffness under the trolley (eq. 2 at a = L/2)."""
        return quasi_static_stiffness(self.EI, self.span, self.a)

    def girder_frequencies_hz(self):
        """Undamped frequencies [Hz] of the beam with the trolley's mass (no rope), from the N modes."""
        from scipy.linalg import eigh

        phi = self.shape_at_trolley()
        M = np.diag(self.modal_mass()) + self.trolley_mass * np.outer(phi, phi)
        return np.sqrt(eigh(np.diag(self.modal_stiffness()), M, eigvals_only=True)) / (2.0 * math.pi)

    def rayleigh_frequency_hz(self):
        r"""Rayleigh's quotient with the first bare mode as the trial shape [Hz]: an upper bound.

        .. math:: \omega_R^2 = \frac{\int EI\,\varphi''^2}{\int \mu \varphi^2 + m_t \varphi(a)^2}
                  = \frac{k_1}{\mu L/2 + m_t \sin^2(\pi a/L)}

        (Clough & Penzien § 8-5; Rayleigh's principle: the true first frequency is lower).
        """
        phi1 = math.sin(math.pi * float(self.a_over_L))
        k1, m1 = self.modal_stiffness()[0], self.modal_mass()[0]
        return math.sqrt(k1 / (m1 + self.trolley_mass * phi1**2)) / (2.0 * math.pi)

    def __repr__(self):
        zeta = "crane's" if self.zeta is None else f"{self.zeta:.4g}"
        return (f"BeamGirder(span={self.span:g} m, EI={self.EI:.4g} N m^2, mu={self.mu:.4g} kg/m, "
                f"trolley_mass={self.trolley_mass:g} kg, a/L={np.round(self.a_over_L, 4)}, modes={self.modes}, "
                f"zeta={zeta})")


# -- closed forms of the beam theory ------------------------------------------------------
def static_deflection_exact(P, a, x, L, EI):
    r"""Deflection [m] at x of a simply supported beam under a point load P [N] at a.

    .. math:: w(x) = \frac{P b x (L^2 - b^2 - x^2)}{6 E I L}, \quad x \le a, \; b = L - a

    and its mirror image for x > a (Roark's Formulas for Stress and Strain, 8th ed., Table 8.1,
    case 1e; Gere & Timoshenko, *Mechanics of Materials*, Appendix G). Under the load:
    P a² b² / (3 E I L); at midspan with a = L/2: P L³/(48 EI), eq. (2).

    Examples
    --------
    >>> round(static_deflection_exact(1.0, 2.5, 2.5, 5.0, 1.0) * 48 / 125, 12)
    1.0
    """
    if x > a:                          # mirror: the load at L − a, the point at L − x
        a, x = L - a, L - x
    b = L - a
    return P * b * x * (L**2 - b**2 - x**2) / (6.0 * EI * L)


def static_moment_exact(P, a, L):
    """Bending moment [N m] under a point load P [N] at a on a simply supported span L: P a (L − a) / L."""
    return P * a * (L - a) / L


def quasi_static_stiffness(EI, L, a):
    """c(a) = 3 E I L / (a² (L − a)²) [N/m]: P over the deflection under the load (Roark Table 8.1, 1e).

    At a = L/2 this is 48 EI/L³, eq. (2).

    Examples
    --------
    >>> round(float(quasi_static_stiffness(1.0, 1.0, 0.5)), 9)
    48.0
    """
    a = np.asarray(a, dtype=float)
    return 3.0 * EI * L / (a**2 * (L - a) ** 2)


def lumped_equivalent(girder):
    """(m1, c1) [kg, N/m] of the three-mass model that a beam of one mode at midspan is.

    m1 = μL/2 + m_t (the sine's kinetic energy: factor 0.5 where eq. (1) has 0.493 and the static
    shape 17/35), c1 = (π⁴/2) EI/L³ (the sine's strain energy: 48.7 where eq. (2) has 48).
    """
    return (0.5 * girder.mu * girder.span + girder.trolley_mass,
            0.5 * math.pi**4 * girder.EI / girder.span**3)
