r"""Sweeps of the girder as a beam: ψ of the deflection and of the moment over a/L × T, fast.

The paper's kinematics give the beam the girder identity (``tests/physics/test_beam.py`` checks it on the
solver's runs): adding the q3 line to the girder's lines leaves the girder driven by the drive force
alone,

.. math:: (M_g + m_t \varphi\varphi^T)\,\ddot\eta + B_g \dot\eta + K_g \eta = \varphi\,F_p(t),

with F_p = Q + F_din (1 − t²/T²) for t <= T and Q after (eq. 5), η(0) the static deflection under
Q, η̇(0) = 0 (eq. 24). It is an N-mode system with a regular stiffness and polynomial forcing, so
its solution is a quadratic particular solution plus the free response Σ c_j e^{λ_j t} of its 2N
eigenvalues: the beam's form of :mod:`crane.numerics.sweep_closed_form` (which does the same for
three masses), evaluated for every scenario of the grid at once.

Each scenario is sampled at 1/8 of the fastest damped period of the grid (the workbook's rule for
an output step) from 0 to ``t_end``, and the largest sample of q1 and of the moment under the
trolley M(a) is refined by Newton's method on the closed form's slope. The default window is the
girder's first swing (2.5 periods of the slowest girder mode of the grid): with the drive law (5)
the force only falls after t = 0, so the first overshoot is the peak (checked against the solver's
full runs in the tests).

Only the paper's kinematics (``variant="paper"``) and lifting: the rope-loaded reading and
lift-off couple the girder to the rope, and are solved by :func:`crane.numerics.solvers.solve`.
"""
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from crane.params.errors import CraneInputError
from crane.params.parameters import vary

SAMPLES_PER_PERIOD = 8
NEWTON_STEPS = 6


@dataclass(frozen=True, eq=False)
class BeamSweep:
    """Dynamic factors of lifting on a beam over a/L × T. Arrays are indexed [i, j] = (a_over_L[i], T[j]).

    Attributes
    ----------
    a_over_L, T : ndarray
        Trolley positions [-] and acceleration times [s].
    modes : int
    psi_q1 : ndarray
        q1,max / q1st, q1st the N modes' static deflection under the trolley [-].
    q1_max_m, t_q1_max_s : ndarray
        Peak deflection under the trolley [m] and its time [s].
    psi_moment : ndarray
        M_max / (P a b / L) under the trolley [-].
    moment_max_N_m : ndarray
        Peak bending moment under the trolley [N m].
    t_end, dt : float
        Window and sampling step [s].
    """

    a_over_L: np.ndarray
    T: np.ndarray
    modes: int
    psi_q1: np.ndarray
    q1_max_m: np.ndarray
    t_q1_max_s: np.ndarray
    psi_moment: np.ndarray
    moment_max_N_m: np.ndarray
    t_end: float
    dt: float


def _particular(M, B, K, phi, f0, f2):
    """η_p = u0 + u2 t² (+ u1 t) of M η̈ + B η̇ + K η = φ (f0 + f2 t²); each (n, N)."""
    rhs = phi * f2[:, None]
    u2 = np.linalg.solve(K, rhs[..., None])[..., 0]
    u1 = np.linalg.solve(K, -2.0 * np.einsum("kij,kj->ki", B, u2)[..., None])[..., 0]
    u0 = np.linalg.solve(K, (phi * f0[:, None] - np.einsum("kij,kj->ki", B, u1)
                             - 2.0 * np.einsum("kij,kj->ki", M, u2))[..., None])[..., 0]
    return u0, u1, u2


class _Closed:
    """The free response of the girder system in its eigenvectors, for a batch of scenarios."""

    def __init__(self, M, B, K):
        n, N = M.shape[0], M.shape[-1]
        Minv = np.linalg.inv(M)
        A = np.zeros((n, 2 * N, 2 * N))
        A[:, :N, N:] = np.eye(N)
        A[:, N:, :N] = -Minv @ K
        A[:, N:, N:] = -Minv @ B
        self.lam, self.V = np.linalg.eig(A)
        self.Vinv = np.linalg.inv(self.V)
        self.N = N

    def coefficients(self, s):
        """z = V⁻¹ s for states s (n, 2N)."""
        return np.einsum("kij,kj->ki", self.Vinv, s.astype(complex))

    def rows(self, c):
        """Output rows c (n, N) on η as rows on z (n, 2N): c·η = Re(Σ_j (c V)_j z_j)."""
        return np.einsum("ki,kij->kj", c.astype(complex), self.V[:, : self.N, :])


def beam_sweep(params, girder, a_over_L, T, t_end=None):
    """ψ of q1 and of the moment under the trolley over a/L × T, lifting, the paper's kinematics.

    Parameters
    ----------
    params : CraneParameters
        The reference; each scenario is ``params.varied(T=...)`` (the slider rules).
    girder : crane.physics.beam.BeamGirder
        The beam (its ``a_over_L`` is replaced by the grid's, its ``modes`` used).
    a_over_L, T : array_like
        1-D grids [-] and [s].
    t_end : float, optional
        Window [s]; default the girder's first swing (module notes).

    Returns
    -------
    BeamSweep

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> from crane.physics.beam import BeamGirder
    >>> p = CraneParameters.from_table1()
    >>> s = beam_sweep(p, BeamGirder.from_params(p, modes=1), [0.5], [1.5])
    >>> round(float(s.psi_q1[0, 0]), 4)
    1.4729
    """
    a = np.atleast_1d(np.asarray(a_over_L, dtype=float))
    Tg = np.atleast_1d(np.asarray(T, dtype=float))
    if a.ndim != 1 or Tg.ndim != 1 or not a.size or not Tg.size:
        raise CraneInputError("a_over_L and T of a beam sweep must be non-empty 1-D grids")
    A_, T_ = np.meshgrid(a, Tg, indexing="ij")
    P = SimpleNamespace(**{k: v.ravel() for k, v in vary(params, T=T_.ravel()).items()})
    g = girder.with_options(a_over_L=A_.ravel())
    n, N = A_.size, g.modes
    phi = g.shape_at_trolley()                                   # (n, N)
    M_g, B_g, K_g = (np.broadcast_to(m, (n, N, N)) for m in g.matrices(P))
    M = M_g + g.trolley_mass * phi[:, :, None] * phi[:, None, :]
    closed = _Closed(M, B_g, K_g)
    if t_end is None:
        slowest = min(float(g.with_options(a_over_L=x).girder_frequencies_hz()[0]) for x in a)
        t_end = 2.5 / slowest
    fastest = float(np.max(np.abs(closed.lam.imag)))
    steps = int(np.ceil(t_end * fastest * SAMPLES_PER_PERIOD / (2.0 * np.pi)))
    h = t_end / steps

    Q, F_din, T_s = P.m2 * P.g, P.F_din, P.T
    c_q1 = closed.rows(phi)
    c_M = closed.rows(g.EI * g.wavenumbers**2 * phi)
    eta0 = np.linalg.solve(K_g, (phi * Q[:, None])[..., None])[..., 0]   # eq. (24): static under Q
    start = _particular(M, B_g, K_g, phi, Q + F_din, -F_din / T_s**2)
    steady = _particular(M, B_g, K_g, phi, Q, np.zeros(n))

    def state_p(part, t):
        u0, u1, u2 = part
        return np.concatenate([u0 + u1 * t[:, None] + u2 * (t * t)[:, None], u1 + 2.0 * u2 * t[:, None]], axis=1)

    zero = np.zeros(n)
    z_start = closed.coefficients(np.concatenate([eta0, np.zeros((n, N))], axis=1) - state_p(start, zero))
    # at T the state is continuous: the steady phase's free response from the start phase's state there
    s_T = np.real(np.einsum("kij,kj->ki", closed.V, z_start * np.exp(closed.lam * T_s[:, None]))) + state_p(start, T_s)
    z_steady = closed.coefficients(s_T - state_p(steady, T_s))

    def outputs(t):
        """q1, M and their slopes at times t (n,) on the closed form."""
        before = t <= T_s
        since = np.where(before, t, t - T_s)                 # time in the phase the scenario is in
        z = np.where(before[:, None], z_start, z_steady) * np.exp(closed.lam * since[:, None])
        part = [np.where(before[:, None], s, w) for s, w in zip(start, steady)]
        u0, u1, u2 = part
        eta_p, eta_dp = u0 + u1 * t[:, None] + u2 * (t * t)[:, None], u1 + 2.0 * u2 * t[:, None]
        out = []
        for c, row in ((c_q1, phi), (c_M, g.EI * g.wavenumbers**2 * phi)):
            value = np.real(np.sum(c * z, axis=1)) + np.sum(row * eta_p, axis=1)
            slope = np.real(np.sum(c * closed.lam * z, axis=1)) + np.sum(row * eta_dp, axis=1)
            out.append((value, slope))
        return out

    # the samples: z advances by e^{λh} a step (a running product); the particular part is a polynomial
    C = np.stack([c_q1, c_M], axis=1)                                   # (n, 2, 2N)
    rows = np.stack([phi, g.EI * g.wavenumbers**2 * phi], axis=1)       # (n, 2, N)
    poly = [np.einsum("kon,kn->ko", rows, u) for u in start], [np.einsum("kon,kn->ko", rows, u) for u in steady]
    w = np.exp(closed.lam * h)
    z = z_start.copy()
    switched = np.zeros(n, dtype=bool)
    best = np.full((n, 2), -np.inf)
    best_k = np.zeros((n, 2), dtype=int)
    for k in range(steps + 1):
        t_k = k * h
        if k:
            z *= w
            now = ~switched & (t_k > T_s)                      # T fell inside this step
            if now.any():
                z[now] = z_steady[now] * np.exp(closed.lam[now] * (t_k - T_s[now])[:, None])
                switched |= now
        p0, p1, p2 = (np.where(switched[:, None], b_, a_) for a_, b_ in zip(*poly))
        value = np.real(np.einsum("koj,kj->ko", C, z)) + p0 + p1 * t_k + p2 * t_k * t_k
        up = value > best
        best = np.where(up, value, best)
        best_k = np.where(up, k, best_k)
    best, best_k = list(best.T), list(best_k.T)
    peaks, times = [], []
    for j in (0, 1):
        lo, hi = np.maximum(best_k[j] - 1, 0) * h, np.minimum(best_k[j] + 1, steps) * h
        t = best_k[j] * h
        for _ in range(NEWTON_STEPS):   # the slope's root next to the largest sample, kept in the bracket
            value, slope = outputs(t)[j]
            _, curvature = outputs(t + 1e-3 * h)[j]
            d = (curvature - slope) / (1e-3 * h)
            step = np.divide(slope, d, out=np.zeros(n), where=d < 0)
            t = np.clip(t - step, lo, hi)
        value = outputs(t)[j][0]
        keep = value > best[j]
        peaks.append(np.where(keep, value, best[j]))
        times.append(np.where(keep, t, best_k[j] * h))
    statics = np.sum(phi * eta0, axis=1)
    moment_exact = Q * g.a * (g.span - g.a) / g.span
    shape = A_.shape
    return BeamSweep(a_over_L=a, T=Tg, modes=N, psi_q1=(peaks[0] / statics).reshape(shape),
                     q1_max_m=peaks[0].reshape(shape), t_q1_max_s=times[0].reshape(shape),
                     psi_moment=(peaks[1] / moment_exact).reshape(shape), moment_max_N_m=peaks[1].reshape(shape),
                     t_end=float(t_end), dt=float(h))
