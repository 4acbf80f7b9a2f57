"""The paper's claim beside the model, as the tables notebook 08 shows (text, engineering units).

The numbers come from :func:`crane.analysis.factor.paper_claim_numbers` (SI) and
:func:`crane.analysis.standards.where_1_15_comes_from`; here they are only put into words:
stresses in MPa, deflections in mm, factors with three decimals. The paper's values
(σ_u = 80.64 MPa, σ = 83.19 MPa with ϑ = 1.15, :mod:`crane.analysis.stress`) are read from
the numbers, never written out, so a table cannot say another number than the one computed.
"""
import pandas as pd

from crane.analysis import standards as st
from crane.params.units import MM, MPA


def _f3(x):
    return f"{x:.3f}"


def _mpa(x):
    """A stress [Pa] as ``"72.34 MPa"``."""
    return f"{x * MPA:.2f} MPa"


def deflection_range_text(low, high):
    """A hoisting class's deflection range [m] as text: ``"δ < 0.15 m"``, ``"0.15 ≤ δ < 0.3 m"``, ``"δ ≥ 0.8 m"``."""
    if high is None:
        return f"δ ≥ {low:g} m"
    if low == 0:
        return f"δ < {high:g} m"
    return f"{low:g} ≤ δ < {high:g} m"


def paper_claim_table(numbers):
    """The paper's claim beside the model, as a table to show (strings).

    Parameters
    ----------
    numbers : dict
        From :func:`crane.analysis.factor.paper_claim_numbers`.

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity``, ``paper``, ``this model``, ``note``.
    """
    n = numbers
    theta = f"{n['theta']:.2f}"
    step = n["step"]
    rows = [
        ("stress, start of lifting σ_u", _mpa(n["sigma_u"]), _mpa(n["sigma_u"]),
         "the model's stress scale is calibrated here (σ ∝ q1): put in, not predicted"),
        (f"stress by the standards, ϑ = {theta}", _mpa(n["sigma_standards"]), "–",
         "paper: BAS ISO 9374-5, EN 1993-1-1"),
        ("σ_u below the standards' value, 1 − σ_u/σ", f"{100 * n['margin']:.2f} %", "–", "the paper's conclusion"),
        (f"static stress implied, σ/ϑ = {n['sigma_standards'] * MPA:.2f}/{theta}", _mpa(n["sigma_static_implied"]),
         "–", "if ϑ multiplies the whole stress"),
        ("dynamic factor implied, σ_u/(σ/ϑ)", _f3(n["psi_paper_implied"]),
         f"{_f3(n['psi_lifting'])} (girder ψ, load hanging)",
         "the paper's lifting case: the load hangs, the drive steps by F_din at t = 0"),
        (f"  … from a step of F_din on the girder, ζ = {step['zeta']:.2f}", "–",
         f"1 + {step['step_ratio']:.3f} × {step['overshoot']:.3f} = {_f3(step['psi'])}",
         "ψ ≈ 1 + (F_din/Q)(1 + e^(−πζ/√(1−ζ²)))"),
        ("lift-off, speed drive: girder ψ / rope ψ_rope", "–",
         f"{_f3(n['psi_liftoff_speed'])} / {_f3(n['psi_rope_liftoff_speed'])}",
         f"the case the codes' factor is made for (rigid girder, no damping: {_f3(n['psi_rope_rigid_girder'])})"),
        ("lift-off, force drive: girder ψ / rope ψ_rope", "–",
         f"{_f3(n['psi_liftoff_force'])} / {_f3(n['psi_rope_liftoff_force'])}", "drive force of eq. (5) from rest"),
        ("braking while lowering: girder ψ", "–", _f3(n["psi_braking"]), "the small step F_k − m2 g"),
        ("stress, braking σ_k", _mpa(n["sigma_k"]), _mpa(n["sigma_k_model"]), "on the scale calibrated at σ_u"),
        ("ratio lifting/braking, σ_u/σ_k", _f3(n["ratio_paper"]), _f3(n["ratio_model"]),
         "a ratio of peaks if stress ∝ q1"),
        ("static stress of the load, σ_u/ψ", "–", _mpa(n["sigma_static_model"]),
         f"on the calibrated scale; the paper implies {_mpa(n['sigma_static_implied'])}"),
        (f"ϑ × that static stress, {theta} σ_u/ψ", "–", _mpa(n["sigma_theta_model"]),
         f"what {theta} would allow if ψ were the model's: below σ_u"),
        (f"EN 13001-2 class from δ = m2 g(1/c1 + 1/c_ue) = {n['deflection'] * MM:.2f} mm", "–",
         f"{n['hoisting_class']}: φ2 = {n['phi2_class']:.3f} at {n['speed']:.2f} m/s",
         f"{deflection_range_text(*n['hoisting_class_range'])}: {n['hoisting_class']} (secondary transcription)"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "paper", "this model", "note"])


def paper_readings(numbers):
    """What the paper's three stresses imply for its dynamic factor, by reading (strings).

    σ_g is a stress from the girder's own weight (not amplified), σ_Q the static stress of
    the load; the paper gives neither. The readings A, B and C and their formulas are those
    of :func:`crane.analysis.factor.paper_claim_numbers` (``psi_paper_implied``,
    ``deficit_reading_b``, ``excess_reading_c``, ``sigma_q_reading_c``, ``sigma_g_reading_c``).

    Parameters
    ----------
    numbers : dict
        From :func:`crane.analysis.factor.paper_claim_numbers`.

    Returns
    -------
    pandas.DataFrame
        Columns ``reading``, ``assumption``, ``factor on the load``.
    """
    n = numbers
    theta = f"{n['theta']:.2f}"
    excess, deficit = n["excess_reading_c"] * MPA, n["deficit_reading_b"] * MPA
    rows = [
        ("A", "ϑ multiplies the whole stress; no own weight",
         f"ψ = σ_u/(σ/ϑ) = {n['sigma_u'] * MPA:.2f}/{n['sigma_static_implied'] * MPA:.2f} = "
         f"{n['psi_paper_implied']:.3f}"),
        ("B", "ϑ multiplies the load only: σ = σ_g + ϑσ_Q",
         f"ψ = {theta} − {deficit:.2f} MPa/σ_Q: below {theta} for any σ_Q"),
        ("C", "σ/ϑ = σ_g + σ_Q is the static total",
         f"ψ = 1 + {excess:.2f} MPa/σ_Q; our ψ = {n['psi_lifting']:.3f} would need "
         f"σ_Q = {n['sigma_q_reading_c'] * MPA:.2f} MPa, σ_g = {n['sigma_g_reading_c'] * MPA:.2f} MPa (a what-if)"),
    ]
    return pd.DataFrame(rows, columns=["reading", "assumption", "factor on the load"])


def where_1_15_table(speed=st.PAPER_HOISTING_SPEED):
    """Where a factor of 1.15 comes from in each code (:func:`crane.analysis.standards.where_1_15_comes_from`).

    Parameters
    ----------
    speed : float
        Hoisting speed [m/s], default the paper's 0.14 m/s.

    Returns
    -------
    pandas.DataFrame
        Columns ``code``, ``factor at v`` (the code's classes at ``speed``
        [m/s], from :func:`crane.analysis.standards.dynamic_factors`), ``where 1.15
        comes from``.
    """
    why = st.where_1_15_comes_from(speed=speed)
    table = st.dynamic_factors(speed)
    rows = []
    for code, text in why.items():
        mine = table[table["code"] == code]
        values = ", ".join(f"{c} {f:.3f}" for c, f in zip(mine["class"], mine["factor"]))
        rows.append((code, values, text))
    return pd.DataFrame(rows, columns=["code", f"factor at {speed:g} m/s", "where 1.15 comes from"])
