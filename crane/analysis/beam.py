"""Is three masses enough? The beam against the paper's model: convergence in N, the trolley anywhere.

What notebook 09 and ``python -m crane.cli.bench`` compute from :mod:`crane.physics.beam`:

- :func:`convergence` — ψ of the deflection under the trolley, of the midspan deflection and of
  the bending moment under the trolley as the number of modes N grows, with the three-mass
  model's ψ beside them and the N that brings each within 1 % of the converged value.
- :func:`trolley_positions` — a/L from 0.05 to 0.5: the quasi-static spring c(a), the beam's
  factors and moments, and a three-mass model at a with c(a) and the static shape's reduced mass.
- :data:`LONG_SPAN` — the second crane of the comparison (a long span).

Definitions (SI). ψ_q1 = q1,max / q1st with the N modes' own static deflection (as the paper's ψ);
ψ_mid likewise at midspan; ψ_M = M_max / (P a b / L), the peak moment under the trolley over the
beam theory's static moment, the factor the stress σ = M/W is designed with. With N modes the
static moment itself is short by a share that falls as 1/N (:mod:`crane.physics.beam`), so ψ_M
converges slowly: the table shows it.
"""
from dataclasses import dataclass
import math

import numpy as np
from scipy.integrate import quad

from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError
from crane.physics.beam import BeamGirder, quasi_static_stiffness, static_deflection_exact

#: The modes of the convergence study (each doubles the last).
MODES = (1, 2, 4, 8, 16, 32, 64)
#: Within this of the converged value a quantity counts as converged [-].
TOLERANCE = 0.01
#: The trolley positions of the position study [-].
POSITIONS = (0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5)


@dataclass(frozen=True)
class Crane:
    """A crane of the comparison: its three-mass parameters and its beam."""

    name: str
    params: object
    girder: BeamGirder
    window: float      # end of the run [s]: the lifting peak comes within it
    note: str = ""


def table1_crane(params):
    """Table 1's crane on the span the workbook assumes, 5 m (EI from c1, μ from m1; no trolley mass)."""
    # the lifting peak comes in the girder's first swing, at 23 ms (its period is 40 ms): 50 ms hold it
    return Crane("Table 1 (L = 5 m assumed)", params, BeamGirder.from_params(params), 0.05,
                 "EI = c1 L³/48 = 4.92e6 N m², μ = m1/(0.493 L) = 30.4 kg/m, m_kol = 0")


def chosen_crane(design):
    """The crane of notebook 09 for a :class:`~crane.analysis.crane_design.Design` (``load_design``).

    Table 1: :func:`table1_crane`. Any other crane: its three-mass parameters and its own beam
    (:func:`crane.analysis.crane_design.beam_inputs`: span, EI of the girders together, μ, trolley
    mass), the run 1.25 periods of the girder's first mode long, as Table 1's 50 ms are of its 40 ms.
    """
    if design.spec is None:
        return table1_crane(design.params)
    girder = BeamGirder(**design.beam)
    window = 1.25 / float(girder.girder_frequencies_hz()[0])
    return Crane(design.name, design.params, girder, window,
                 f"L = {girder.span:g} m, EI = {girder.EI:.3g} N m², μ = {girder.mu:.1f} kg/m, "
                 f"trolley {girder.trolley_mass:g} kg (its crane file)")


def long_span_crane(params):
    """Table 1's hoist on a long span: an IPE 330 (I_y = 11770 cm⁴, 49.1 kg/m; EN 10365) over 20 m.

    E = 210 GPa, so EI = 2.47e7 N m²; the deflection under the 250 kg load at midspan is L/1208.
    The three-mass parameters follow from eqs. (1) and (2): m1 = 0.493 μ L, c1 = 48 EI/L³, b1 with
    Table 1's damping ratio ζ = 0.504 (eq. 4), so that only the girder differs from Table 1.
    """
    L, EI, mu = 20.0, 210e9 * 11770e-8, 49.1
    zeta = params.b1 / (2.0 * math.sqrt(params.c1 * params.m1))
    m1, c1 = 0.493 * mu * L, 48.0 * EI / L**3
    three = params.with_values(m1=m1, c1=c1, b1=2.0 * zeta * math.sqrt(c1 * m1))
    girder = BeamGirder(span=L, EI=EI, mu=mu, trolley_mass=0.0)
    # its first swing peaks at 0.21 s (period 0.36 s)
    return Crane("long span (IPE 330, L = 20 m)", three, girder, 0.4,
                 "Table 1's hoist; EI = 2.47e7 N m², μ = 49.1 kg/m, ζ = 0.504")


def beam_run(crane, modes, a_over_L=0.5, case="lifting", zeta=None, **options):
    """One exact run of the crane's beam with N modes at a/L, at the step that resolves its fastest mode."""
    girder = crane.girder.with_options(modes=modes, a_over_L=a_over_L, zeta=zeta)
    return solve(crane.params, case, girder=girder, dt=None, t_end=crane.window, **options)


def convergence(crane, modes=MODES, a_over_L=0.5, case="lifting"):
    """ψ_q1, ψ_mid, ψ_M as N grows, the converged values, and the N within 1 %.

    Returns
    -------
    dict
        ``rows``: one dict per N (``modes``, ``psi_q1``, ``psi_mid``, ``psi_moment``,
        ``moment_static_modes`` = the N modes' static moment over P a b / L, ``frequency_hz``
        of the girder's lowest mode with the hoist); ``converged``: the values of the largest N for
        the deflections and, for the moment, the Richardson extrapolation 2ψ(2N) − ψ(N) of the two
        largest N (its error falls as 1/N); ``within``: the first N within 1 % of them;
        ``three_mass``: the paper's model's ψ (one ψ for all three); ``three_mass_error``: its
        relative error against each converged value.
    """
    modes = tuple(modes)
    rows = []
    for N in modes:
        s = beam_run(crane, N, a_over_L, case).summary
        statics = crane.girder.with_options(modes=N, a_over_L=a_over_L).static_outputs(None, crane.params.Q)
        rows.append(dict(modes=N, psi_q1=s.psi_girder, psi_mid=s.psi_mid, psi_moment=s.psi_moment,
                         moment_static_modes=statics["moment_N_m"] / statics["moment_exact_N_m"],
                         frequencies_hz=s.frequencies_hz[:3]))
    last, before = rows[-1], rows[-2]
    converged = dict(psi_q1=last["psi_q1"], psi_mid=last["psi_mid"],
                     psi_moment=2.0 * last["psi_moment"] - before["psi_moment"])
    within = {k: _first_within([r[k] for r in rows], modes, converged[k]) for k in converged}
    three = solve(crane.params, case, t_end=crane.window).summary.psi_girder
    return dict(crane=crane.name, rows=rows, converged=converged, within=within, three_mass=three,
                three_mass_error={k: three / v - 1.0 for k, v in converged.items()})


def _first_within(values, modes, reference, tolerance=TOLERANCE):
    for k in range(len(values)):
        if all(abs(v / reference - 1.0) <= tolerance for v in values[k:]):
            return modes[k]
    return None


def static_shape_factor(a_over_L):
    r"""κ(a) [-]: the girder's share that moves with the point under the trolley, static shape.

    .. math:: \kappa(a) = \frac{1}{L} \int_0^L \left(\frac{w(x)}{w(a)}\right)^2 dx

    with w the static deflection under a point load at a (:func:`crane.physics.beam.static_deflection_exact`):
    the reduced mass κ μ L of a three-mass model at a (eq. (1)'s reasoning, equal kinetic energy;
    17/35 = 0.486 at midspan, notebook 01).
    """
    a = float(a_over_L)
    if not 0.0 < a < 1.0:
        raise CraneInputError(f"a/L must be in (0, 1), got {a}")
    w_a = static_deflection_exact(1.0, a, a, 1.0, 1.0)
    value, _ = quad(lambda x: (static_deflection_exact(1.0, a, x, 1.0, 1.0) / w_a) ** 2, 0.0, 1.0,
                    points=[a], epsabs=1e-13, epsrel=1e-12)
    return value


def three_mass_at(crane, a_over_L, zeta=None):
    """The three-mass model at a/L: c1 = c(a) = 3EIL/(a²(L − a)²), m1 = κ(a) μ L + m_t, b1 = 2ζ√(c1 m1)."""
    g = crane.girder
    c = float(quasi_static_stiffness(g.EI, g.span, a_over_L * g.span))
    m1 = static_shape_factor(a_over_L) * g.mu * g.span + g.trolley_mass
    z = float(g.damping_ratio(crane.params)) if zeta is None else zeta
    return crane.params.with_values(m1=m1, c1=c, b1=2.0 * z * math.sqrt(c * m1))


def trolley_positions(crane, positions=POSITIONS, modes=32, case="lifting", zeta=None):
    """The trolley anywhere: for each a/L the beam's factors and moments beside a three-mass model at a.

    The moments are extrapolated from N and N/2 modes, M∞ = 2 M(N) − M(N/2) (their error falls
    as 1/N, :func:`convergence`); the deflection is the N modes' (converged long before).

    Returns
    -------
    list of dict
        ``a_over_L``, ``c_a_N_m`` (c(a)), ``psi_q1`` of the beam (N modes), ``psi_moment`` (N modes)
        and ``psi_moment_converged`` (extrapolated), ``moment_max_N_m`` under the trolley and
        ``moment_mid_max_N_m`` at midspan (extrapolated; the stress there is σ = M/W),
        ``psi_three_mass`` of the three-mass model at a and its errors against the beam's ψ_q1
        (``error_q1``) and the converged ψ_M (``error_moment``).
    """
    out = []
    for a in positions:
        runs = [beam_run(crane, n, a, case, zeta=zeta) for n in (modes // 2, modes)]
        peaks = []
        for r in runs:
            g = r.model.girder
            mid_row = np.zeros(2 * r.n + 3)
            mid_row[: g.modes] = g.EI * g.wavenumbers**2 * g.shape(0.5 * g.span)
            peaks.append((r.summary.psi_moment, r.summary.moment_max_N_m, r.peak(mid_row)[1]))
        (psi_h, M_h, mid_h), (psi_n, M_n, mid_n) = peaks
        s = runs[1].summary
        three = solve(three_mass_at(crane, a, zeta), case, t_end=crane.window).summary.psi_girder
        psi_inf = 2.0 * psi_n - psi_h
        out.append(dict(a_over_L=a, c_a_N_m=float(runs[1].model.girder.quasi_static_stiffness()),
                        psi_q1=s.psi_girder, psi_moment=psi_n, psi_moment_converged=psi_inf,
                        moment_max_N_m=2.0 * M_n - M_h, moment_mid_max_N_m=2.0 * mid_n - mid_h,
                        psi_three_mass=three, error_q1=three / s.psi_girder - 1.0,
                        error_moment=three / psi_inf - 1.0))
    return out
