"""Damping of the girder and the rope (notebook 03).

- The girder's dynamic factor ψ against its damping ratio: by the solver
  (:func:`psi_versus_girder_damping`, with :func:`with_girder_damping`) and
  as a step of the girder oscillator (:func:`psi_step_estimate`).
- The rope mode's damping ratio against rope length (:func:`rope_damping_table`).

No plotting here; the explorer is :class:`crane.notebook.forces.DampingExplorer`.
"""
import numpy as np

from crane.numerics.solvers import solve
from crane.params.errors import check_choice
from crane.physics.decay import decrement_from_damping_ratio
from crane.physics.formulas import damping_ratio, log_decrement
from crane.physics.model import CASES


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
    >>> from crane.params.parameters import CraneParameters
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
    >>> from crane.params.parameters import CraneParameters
    >>> p = CraneParameters.from_table1()
    >>> df = rope_damping_table(p, [1.5])
    >>> round(float(df.zeta2[0]), 4), round(float(df.zeta2_fixed_support[0]), 4)
    (0.1545, 0.15)
    >>> round(float(rope_damping_table(p, [1.5], case="braking").zeta2[0]), 4)
    0.1562
    """
    import pandas as pd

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
