"""Girder stress from deflection, and the paper's stresses and dynamic coefficient."""
import numpy as np

from crane.numerics.solvers import solve
from crane.params.errors import check_positive

#: The paper's stresses [Pa] (Section 5 and the Conclusion).
SIGMA_LIFTING_PAPER = 80.64e6
SIGMA_BRAKING_PAPER = 60.48e6
SIGMA_STANDARDS_PAPER = 83.19e6   # with the dynamic coefficient 1.15
DYNAMIC_COEFFICIENT_PAPER = 1.15


def stress(q1, q1_ref, sigma_ref=SIGMA_LIFTING_PAPER):
    """Girder stress from deflection, σ = σ_ref · q1 / q1_ref [Pa].

    Linear elasticity: the midspan stress of the girder is proportional to its
    midspan deflection. By default calibrated on the paper's
    σ_u = 80.64 MPa at the lifting peak (pass that peak as ``q1_ref``), so the
    braking peak can be set beside the paper's σ_k = 60.48 MPa.

    Parameters
    ----------
    q1 : float or array
        Deflection [m].
    q1_ref : float
        Deflection at which the stress is ``sigma_ref`` [m].
    sigma_ref : float
        Stress at ``q1_ref`` [Pa].

    Returns
    -------
    sigma : float or array
        [Pa]

    Notes
    -----
    Both deflections are measured in the model's coordinate, from the girder
    already deflected by its own weight (docs/model-notes.md); a stress that includes
    the own weight would not scale with q1 alone.

    Examples
    --------
    >>> round(float(stress(1.0e-3, 2.0e-3)) / 1e6, 2)
    40.32
    """
    q1_ref = check_positive("q1_ref", q1_ref, "m")
    sigma_ref = check_positive("sigma_ref", sigma_ref, "Pa")
    return sigma_ref * np.asarray(q1) / q1_ref


def paper_stress_comparison(params, variant="paper", method="exact"):
    """The paper's σ_u/σ_k = 80.64/60.48 set beside the model's ratio of peaks.

    Returns
    -------
    dict
        Peak deflections [m] of lifting and braking, the model's ratio, the
        paper's ratio, the braking stress the model implies when lifting is
        calibrated at 80.64 MPa [Pa], and the standards' 83.19 MPa with its
        3.07 % margin.
    """
    lifting = solve(params, "lifting", variant=variant, method=method).summary
    braking = solve(params, "braking", variant=variant, method=method).summary
    sigma_k = float(stress(braking.q1_max_m, lifting.q1_max_m))
    return {
        "q1_max_lifting_m": lifting.q1_max_m,
        "q1_max_braking_m": braking.q1_max_m,
        "psi_lifting": lifting.psi_girder,
        "psi_braking": braking.psi_girder,
        "ratio_model": lifting.q1_max_m / braking.q1_max_m,
        "ratio_paper": SIGMA_LIFTING_PAPER / SIGMA_BRAKING_PAPER,
        "sigma_lifting_Pa": SIGMA_LIFTING_PAPER,
        "sigma_braking_model_Pa": sigma_k,
        "sigma_braking_paper_Pa": SIGMA_BRAKING_PAPER,
        "sigma_standards_Pa": SIGMA_STANDARDS_PAPER,
        "margin_paper": 1 - SIGMA_LIFTING_PAPER / SIGMA_STANDARDS_PAPER,
    }
