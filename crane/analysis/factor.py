"""The dynamic factor of the model beside the standards' (notebook 08).

- The four scenarios (:data:`SCENARIOS`): lifting with the load hanging and
  braking while lowering (the paper's model, eqs. 23 and 27), and lift-off
  from the ground with a speed and a force drive (the rope-loaded extension,
  :mod:`crane.physics.liftoff`), each as the girder factor ψ = q1,max/q1st
  and the rope factor ψ_rope = S_max/(m2 g): :func:`scenario_factors`,
  :func:`case_factors`.
- The factors over the hoisting speed, the model's (:func:`factors_over_speed`,
  the slider rules of :meth:`CraneParameters.varied`) and the codes'
  (:func:`standards_over_speed`: EN 13001-2 HC1-HC4 under HD1, FEM 1.001
  bridge cranes, CMAA 70, DIN 15018-1 H1-H4; :mod:`crane.analysis.standards`),
  and how steeply each rises (:func:`curve_slopes`).
- The paper's claim in numbers: :func:`paper_claim_numbers` (SI); the tables that
  put them into words are :mod:`crane.figures.claim_tables`.
- The sweep maps (:data:`MAPS`, :func:`factor_map`, :func:`map_values`) of
  :mod:`crane.numerics.sweeps`.

No plotting here; the explorers are in :mod:`crane.notebook.factor`, tested
with these functions in ``tests/notebook/test_factor.py``. The standards'
coefficients are secondary transcriptions of the standards
(:mod:`crane.analysis.standards`), not the standard texts.
"""
from dataclasses import dataclass, replace
import math

import numpy as np
import pandas as pd

from crane.analysis import standards as st
from crane.analysis.damping import psi_step_estimate
from crane.analysis.stress import (DYNAMIC_COEFFICIENT_PAPER, SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER,
                                   SIGMA_STANDARDS_PAPER, paper_stress_comparison)
from crane.numerics.solvers import solve
from crane.numerics.sweeps import sweep
from crane.params.errors import CraneInputError
from crane.params.parameters import SLIDERS, CraneParameters, crane_sliders
from crane.params.units import MM
from crane.physics.formulas import damping_ratio
from crane.physics.liftoff import rope_factor_rigid_girder

# -- what is compared -----------------------------------------------------------

#: The four scenarios compared (notebook 08's first figure): key -> (case, variant, drive, label).
SCENARIOS = {
    "lifting": ("lifting", "paper", None, "Lifting, load hanging\n(paper's model)"),
    "braking": ("braking", "paper", None, "Braking while lowering\n(paper's model)"),
    "liftoff_speed": ("liftoff", "rope-loaded", "speed", "Lift-off, speed drive\n(rope-loaded)"),
    "liftoff_force": ("liftoff", "rope-loaded", "force", "Lift-off, force drive\n(rope-loaded)"),
}

#: The codes' curves drawn over speed: (code, class) in the order of the legend.
PLOTTED_CODES = (
    (st.EN_13001, "HC1"), (st.EN_13001, "HC2"), (st.EN_13001, "HC3"), (st.EN_13001, "HC4"),
    (st.FEM_1001, "bridge"), (st.CMAA_70, "A-F"),
    (st.DIN_15018, "H1"), (st.DIN_15018, "H2"), (st.DIN_15018, "H3"), (st.DIN_15018, "H4"),
)

#: Speeds of the curves [m/s]: 0.01 m/s apart, so every value of notebook 08's speed slider is a grid point.
SPEED_GRID = np.round(np.arange(0.01, 1.5 + 1e-9, 0.01), 10)

#: Codes' speeds [m/s] (they are defined at v = 0 too).
STANDARDS_GRID = np.round(np.arange(0.0, 1.5 + 1e-9, 0.01), 10)

#: Points per axis of a sweep map (50 x 50: ~0.1 s paper's model, ~0.3-0.5 s lift-off).
MAP_POINTS = 50


def code_column(code, cls):
    """Column name of a code's curve, e.g. ``"EN 13001-2 HC2"``."""
    return f"{code} {cls}"


# -- the factors of the cases ----------------------------------------------------

def liftoff_jerk_speed(params):
    """Speed [m/s] at which the speed drive jerks the load off at t = 0: v = m2 g / b2.

    With a velocity step of the drum the rope's dashpot answers at once,
    S(0+) = b2 v (:mod:`crane.physics.liftoff`); at b2 v >= m2 g the load leaves the
    ground at t = 0, outside what the velocity-step model describes
    (:class:`crane.physics.liftoff.LiftoffModel` refuses it). 0.654 m/s with Table 1.

    Examples
    --------
    >>> round(liftoff_jerk_speed(CraneParameters.from_table1()), 3)
    0.654
    """
    return params.m2 * params.g / params.b2


def _run(params, key):
    """One solve of a scenario of :data:`SCENARIOS`; the Result."""
    case, variant, drive, _ = SCENARIOS[key]
    if case == "liftoff":
        return solve(params, "liftoff", liftoff={"drive": drive})
    return solve(params, case, variant=variant)


def scenario_factors(params, key):
    """Girder and rope factor of one scenario of :data:`SCENARIOS` from one solve.

    Parameters
    ----------
    params : CraneParameters
    key : {"lifting", "braking", "liftoff_speed", "liftoff_force"}

    Returns
    -------
    dict
        ``psi_girder`` = q1,max/q1st [-], ``psi_rope`` = S_max/(m2 g) [-],
        ``t_peak_s`` [s], ``t_liftoff_s`` [s] (lift-off, else NaN), ``status``:
        ``"ok"``; ``"jerk"`` for a speed-driven lift-off at b2 v >= m2 g (no
        solve, factors NaN); ``"slack"`` when S < 0 somewhere in the run (the
        rope would push: outside the model's taut rope, factors NaN).
    """
    if key not in SCENARIOS:
        raise CraneInputError(f"unknown scenario {key!r}; valid: {', '.join(SCENARIOS)}")
    nothing = dict(psi_girder=math.nan, psi_rope=math.nan, t_peak_s=math.nan, t_liftoff_s=math.nan)
    if key == "liftoff_speed" and params.v_diz >= liftoff_jerk_speed(params):
        return {**nothing, "status": "jerk"}
    result = _run(params, key)
    if np.min(result.rope_force) < 0.0:
        return {**nothing, "status": "slack"}
    s = result.summary
    t_lo = s.t_liftoff_s if s.t_liftoff_s is not None else math.nan
    return dict(psi_girder=s.psi_girder, psi_rope=s.psi_rope, t_peak_s=s.t_q1_max_s, t_liftoff_s=t_lo,
                status="ok")


def case_factors(params=None):
    """The factors of the four scenarios of :data:`SCENARIOS` (figure 1).

    Parameters
    ----------
    params : CraneParameters, optional
        Default Table 1.

    Returns
    -------
    pandas.DataFrame
        Indexed by scenario key; columns ``label``, ``case``, ``model``,
        ``psi_girder`` [-], ``psi_rope`` [-], ``t_peak_s`` [s] (girder peak),
        ``t_liftoff_s`` [s].

    Notes
    -----
    Table 1: lifting ψ = 1.473 (ψ_rope 1.038), braking 1.037 (1.004),
    lift-off with the speed drive 1.526 (1.506), with the force drive 1.281
    (1.271).

    Examples
    --------
    >>> case_factors()["psi_girder"].round(3).tolist()
    [1.473, 1.037, 1.526, 1.281]
    """
    p = params or CraneParameters.from_table1()
    rows = {}
    for key, (case, variant, drive, text) in SCENARIOS.items():
        f = scenario_factors(p, key)
        model = "paper's model" if variant == "paper" else f"rope-loaded extension, {drive} drive"
        rows[key] = {"label": text.replace("\n", " "), "case": case, "model": model,
                     "psi_girder": f["psi_girder"], "psi_rope": f["psi_rope"],
                     "t_peak_s": f["t_peak_s"], "t_liftoff_s": f["t_liftoff_s"]}
    return pd.DataFrame.from_dict(rows, orient="index")


def simulated_at_speed(params, speed):
    """The model's factors at one hoisting speed, each from a single solve.

    Parameters
    ----------
    params : CraneParameters
        Reference set; the speed is applied with ``params.varied(speed=...)``
        (slider rules: F_din ∝ v, F_k − m2 g ∝ v).
    speed : float
        Hoisting (and lowering) speed [m/s], > 0.

    Returns
    -------
    dict
        Scenario key -> :func:`scenario_factors`.
    """
    q = params.varied(speed=speed)
    return {key: scenario_factors(q, key) for key in SCENARIOS}


def factors_over_speed(params, speeds=SPEED_GRID):
    """The model's factors over the hoisting speed, by sweeps (vectorised).

    Parameters
    ----------
    params : CraneParameters
        Reference set (rope length, load, T, t_k fixed).
    speeds : array_like
        Speeds [m/s], > 0.

    Returns
    -------
    pandas.DataFrame
        Index ``speed_m_s``; per scenario ``<key>_psi_girder`` and
        ``<key>_psi_rope`` [-], NaN where outside the model (a speed-driven
        lift-off at b2 v >= m2 g, or a rope that would go slack, S < 0), and
        ``<key>_in_model`` (bool).

    Notes
    -----
    Each column is :func:`crane.numerics.sweeps.sweep` over ``speed`` with the
    reference rope length as the second (single-valued) axis, so each value
    equals ``solve(params.varied(speed=v), ...).summary`` to the solver's
    peak accuracy (tested point by point).
    """
    v = np.asarray(speeds, dtype=float)
    out = {}
    for key, (case, variant, drive, _) in SCENARIOS.items():
        s = sweep(params, case, variant=variant, drive=drive or "speed", speed=v, rope_length=[params.l])
        ok = np.isfinite(s.psi_girder[:, 0]) & ~s.rope_slack[:, 0]
        out[f"{key}_psi_girder"] = np.where(ok, s.psi_girder[:, 0], np.nan)
        out[f"{key}_psi_rope"] = np.where(ok, s.psi_rope[:, 0], np.nan)
        out[f"{key}_in_model"] = ok
    return pd.DataFrame(out, index=pd.Index(v, name="speed_m_s"))


def standards_over_speed(speeds=STANDARDS_GRID, codes=PLOTTED_CODES, drive_class="HD1"):
    """The codes' hoisting factors over speed, one column per (code, class).

    Parameters
    ----------
    speeds : array_like
        Hoisting speeds [m/s], >= 0.
    codes : sequence of (code, class)
        Default :data:`PLOTTED_CODES`.
    drive_class : str
        EN 13001-2 hoist drive class (default HD1: v_h = v).

    Returns
    -------
    pandas.DataFrame
        Index ``speed_m_s``, columns ``"<code> <class>"`` [-], from
        :func:`crane.analysis.standards.factor` (secondary transcriptions).

    Examples
    --------
    >>> round(float(standards_over_speed([0.14])["EN 13001-2 HC2"].iloc[0]), 4)
    1.1476
    """
    v = np.asarray(speeds, dtype=float)
    rows = st.load_standards()
    data = {}
    for code, cls in codes:
        options = {"drive_class": drive_class} if code == st.EN_13001 else {}
        data[code_column(code, cls)] = np.asarray(st.factor(code, cls, v, rows=rows, **options), dtype=float)
    return pd.DataFrame(data, index=pd.Index(v, name="speed_m_s"))


def undamped_liftoff_slope(deflection, g=9.81):
    """Slope dψ/dv [s/m] of an undamped, speed-driven lift-off on a spring of static deflection δ.

    A load on a spring that deflects δ under its weight (ω² = g/δ), lifted off
    by a velocity step v: ψ − 1 = v ω / g = v / √(g δ)
    (:func:`crane.physics.liftoff.rope_factor_rigid_girder` with δ = f_st).

    Parameters
    ----------
    deflection : float or array
        Static deflection δ of the hoist load [m], > 0.
    g : float
        [m/s^2]

    Returns
    -------
    float or array
        1/√(g δ) [s/m].

    Examples
    --------
    >>> round(float(undamped_liftoff_slope(0.15)), 3)   # EN 13001-2's HC3/HC4 boundary
    0.824
    """
    return 1.0 / np.sqrt(g * np.asarray(deflection, dtype=float))


#: Columns of :func:`curve_slopes`.
SLOPE_COLUMNS = ("curve", "slope dψ/dv [s/m]", "ψ at v → 0 [-]")


def curve_slopes(params=None, curves=None, fit_range=(0.02, 0.4)):
    """How steeply each factor rises with the hoisting speed, dψ/dv [s/m].

    Codes: the slope of their linear law converted to s/m (EN 13001-2 β2,
    FEM 1.001 ξ, CMAA 70 0.005 per ft/min, DIN 15018-1 b per m/min), from
    the coefficient table (secondary transcriptions). Model: a least-squares
    line through the curve of :func:`factors_over_speed` over ``fit_range``
    [m/s] (where every curve is inside the model). Closed forms: the
    undamped lift-off on the rope alone (rigid girder) and on rope and girder
    in series (:func:`undamped_liftoff_slope`).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`SLOPE_COLUMNS`: the curve, its slope [s/m] and the
        factor at v → 0 [-] (the codes' intercept before any floor).
    """
    p = params or CraneParameters.from_table1()
    rows = []
    for row in st.load_standards():
        if (row.code, row.cls) not in PLOTTED_CODES:
            continue
        rows.append((code_column(row.code, row.cls), row.slope / st.SPEED_UNITS[row.speed_unit], row.intercept))
    curves = factors_over_speed(p) if curves is None else curves
    v = curves.index.to_numpy()
    inside = (v >= fit_range[0] - 1e-12) & (v <= fit_range[1] + 1e-12)
    for key, text in (("lifting_psi_girder", "model: lifting, load hanging, girder ψ"),
                      ("braking_psi_girder", "model: braking while lowering, girder ψ"),
                      ("liftoff_speed_psi_rope", "model: lift-off, speed drive, rope ψ_rope"),
                      ("liftoff_force_psi_rope", "model: lift-off, force drive, rope ψ_rope")):
        slope, intercept = np.polyfit(v[inside], curves[key].to_numpy()[inside], 1)
        rows.append((text, float(slope), float(intercept)))
    rows.append(("undamped lift-off, rope only: √(c_ue/m2)/g", math.sqrt(p.c_ue / p.m2) / p.g, 1.0))
    rows.append((f"undamped lift-off, rope and girder: 1/√(g δ), δ = {characteristic_deflection(p) * MM:.2f} mm",
                 float(undamped_liftoff_slope(characteristic_deflection(p), p.g)), 1.0))
    return pd.DataFrame(rows, columns=list(SLOPE_COLUMNS))


# -- the paper's claim, in numbers ---------------------------------------------------

def lifting_step_estimate(params):
    """ψ of the paper's lifting case as a step of F_din on the girder oscillator.

    In the paper's model m1 q̈1 + b1 q̇1 + c1 q1 = F_p(t) (docs/model-notes.md). F_p
    jumps by F_din at t = 0 and hardly falls before the peak (t ≈ π/ω_d ≪ T),
    so the girder overshoots like a damped oscillator after a step.

    Returns
    -------
    dict
        ``step_ratio`` = F_din/Q [-], ``zeta`` = b1/(2√(c1 m1)) [-],
        ``overshoot`` = 1 + exp(−πζ/√(1−ζ²)) [-], ``psi`` = 1 + step_ratio ·
        overshoot [-], ``t_peak_s`` = π/ω_d [s].

    Notes
    -----
    .. math:: \\psi \\approx 1 + \\frac{F_{din}}{Q}\\left(1 + e^{-\\pi\\zeta/\\sqrt{1-\\zeta^2}}\\right)
              = 1 + 0.408 \\times 1.160 = 1.473 \\quad\\text{(Table 1)}.

    Examples
    --------
    >>> round(lifting_step_estimate(CraneParameters.from_table1())["psi"], 3)
    1.473
    """
    p = params
    zeta = float(damping_ratio(p.b1, p.m1, p.c1))
    ratio = p.F_din / p.Q
    psi = float(psi_step_estimate(p, zeta, "lifting"))
    w_d = math.sqrt(p.c1 / p.m1) * math.sqrt(1.0 - zeta**2)
    overshoot = 1.0 + math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta**2))  # 1 + e^(−δ/2)
    return {"step_ratio": ratio, "zeta": zeta, "overshoot": overshoot, "psi": psi,
            "t_peak_s": math.pi / w_d}


def rope_factor_rigid_girder_damped(params):
    r"""Rope factor of a speed-driven lift-off with a rigid girder and a damped rope [-].

    The closed form :func:`crane.physics.liftoff.rope_factor_rigid_girder`
    (1.714 with Table 1) needs a rigid girder *and* an undamped rope. This is
    the same lift-off with the rope's damper b2 kept (the girder still rigid,
    c1 -> ∞).

    Parameters
    ----------
    params : CraneParameters
        Uses m2 [kg], c_ue [N/m], b2 [N s/m], v_diz [m/s], g [m/s^2].

    Returns
    -------
    float
        :math:`\psi_{rope} = 1 + \frac{v}{g}\sqrt{\frac{c_{ue}}{m_2}}\,
        \exp\Big(-\frac{\zeta_2}{\sqrt{1-\zeta_2^2}}
        \arctan\frac{\sqrt{1-\zeta_2^2}}{\zeta_2}\Big)`,
        :math:`\zeta_2 = b_2/(2\sqrt{c_{ue} m_2})` [-]; b2 = 0 gives the undamped form.

    Notes
    -----
    My derivation (docs/model-notes.md, "Lift-off from the ground"). The drum reels in
    at v from t = 0, so the rope's stretch is x = v t − y (y the load's rise)
    and S = c_ue x + b2 ẋ. On the ground S = c_ue v t + b2 v until S = m2 g;
    the load lifts off at rest. After that, with e = S − m2 g and
    m2 ÿ = e, ė = c_ue (v − ẏ) − (b2/m2) e, so

    .. math:: m_2\ddot e + b_2\dot e + c_{ue} e = 0,\qquad e(0) = 0,\quad \dot e(0) = c_{ue} v,

    :math:`e = (c_{ue} v/\omega_d)\,e^{-\sigma t}\sin\omega_d t`
    (σ = b2/(2 m2), ω_d = ω_n √(1 − ζ2²), ω_n = √(c_ue/m2)). Its first
    maximum, where tan ω_d t = √(1 − ζ2²)/ζ2, is the largest:
    :math:`e_{max} = v\sqrt{c_{ue} m_2}\,e^{-\sigma t^*}`, and
    ψ_rope = 1 + e_max/(m2 g). Needs an underdamped rope (ζ2 < 1) and
    b2 v < m2 g (:func:`liftoff_jerk_speed`).

    Examples
    --------
    >>> round(rope_factor_rigid_girder_damped(CraneParameters.from_table1()), 4)
    1.5752
    >>> p = CraneParameters.from_table1().with_values(b2=0.0)
    >>> round(rope_factor_rigid_girder_damped(p), 4) == round(rope_factor_rigid_girder(p), 4)
    True
    """
    p = params
    zeta = float(damping_ratio(p.b2, p.m2, p.c_ue))
    if not 0.0 <= zeta < 1.0:
        raise CraneInputError(f"the rope must be underdamped (ζ2 < 1), got ζ2 = {zeta:g}")
    root = math.sqrt(1.0 - zeta**2)
    decay = math.exp(-zeta / root * math.atan2(root, zeta))
    return 1.0 + p.v_diz * math.sqrt(p.c_ue / p.m2) / p.g * decay


def characteristic_deflection(params):
    """Displacement of the hoist load under its weight from girder and rope [m].

    δ = m2 g (1/c1 + 1/c_ue): girder and rope are springs in series. It is
    the quantity that selects the EN 13001-2 hoisting class
    (:func:`crane.analysis.standards.hoisting_class_from_deflection`). 5.22 mm with
    Table 1, far below 0.15 m: HC4, the stiffest class.

    Examples
    --------
    >>> round(characteristic_deflection(CraneParameters.from_table1()) * 1e3, 2)
    5.22
    """
    return params.m2 * params.g * (1.0 / params.c1 + 1.0 / params.c_ue)


def paper_claim_numbers(params=None):
    """Every number of the paper's claim and of the model beside it (SI, [-]).

    The paper: σ_u = 80.64 MPa (lifting), σ_k = 60.48 MPa (braking) and
    σ = 83.19 MPa by the standards with ϑ = 1.15, 3.07 % above σ_u.

    Returns
    -------
    dict
        ``sigma_u``, ``sigma_k``, ``sigma_standards``, ``sigma_static_implied``
        = σ/ϑ [Pa]; ``margin`` = 1 − σ_u/σ [-]; ``theta`` = 1.15;
        ``psi_paper_implied`` = σ_u/(σ/ϑ) [-]; the model's ``psi_lifting``,
        ``psi_braking``, ``psi_rope_lifting``, lift-off ``psi_liftoff_speed``,
        ``psi_rope_liftoff_speed``, ``psi_liftoff_force``,
        ``psi_rope_liftoff_force``, ``psi_rope_rigid_girder`` (closed form,
        rigid girder, undamped rope), ``psi_rope_rigid_girder_damped`` (the
        same with the rope's damping, :func:`rope_factor_rigid_girder_damped`);
        ``ratio_paper`` = σ_u/σ_k, ``ratio_model`` = q1,max lifting/braking;
        ``sigma_k_model`` [Pa] (braking on the scale calibrated at σ_u);
        ``sigma_static_model`` = σ_u/ψ_lifting [Pa] (the load's static stress
        on that scale), ``sigma_theta_model`` = ϑ σ_u/ψ_lifting [Pa];
        ``step`` (:func:`lifting_step_estimate`);
        ``deflection`` [m] and ``hoisting_class`` (EN 13001-2, from it) with
        ``phi2_class`` at the paper's speed; ``standards_at_speed`` (the
        :func:`crane.analysis.standards.dynamic_factors` table at v);
        ``hoisting_class_range`` (the class's deflection bounds [m], None above: none);
        ``excess_reading_c`` = σ_u − σ/ϑ and ``deficit_reading_b`` = σ − σ_u [Pa], and
        reading C's ``sigma_q_reading_c`` = (σ_u − σ/ϑ)/(ψ − 1) and ``sigma_g_reading_c``
        = σ/ϑ − σ_Q [Pa] (the load's and the own weight's static stress the model's ψ
        would need: a what-if), for :func:`crane.figures.claim_tables.paper_readings`.

    Notes
    -----
    The paper's three stresses, read three ways (σ_g a stress from the girder's own
    weight, not amplified; σ_Q the static stress of the load; the paper gives neither):
    A: σ = ϑ σ_st, σ_u = ψ σ_st: ψ = σ_u ϑ/σ = 1.115.
    B: ϑ multiplies the load only, σ = σ_g + ϑ σ_Q, σ_u = σ_g + ψ σ_Q:
    ψ = ϑ − (σ − σ_u)/σ_Q < ϑ for every σ_Q > 0.
    C: σ/ϑ = σ_g + σ_Q, σ_u = σ_g + ψ σ_Q: ψ = 1 + (σ_u − σ/ϑ)/σ_Q; the
    model's ψ would need σ_Q = (σ_u − σ/ϑ)/(ψ − 1) (a what-if, not a finding).
    """
    p = params or CraneParameters.from_table1()
    cmp = paper_stress_comparison(p)
    cases = case_factors(p)
    theta = DYNAMIC_COEFFICIENT_PAPER
    sigma_static = SIGMA_STANDARDS_PAPER / theta
    delta = characteristic_deflection(p)
    hc = st.hoisting_class_from_deflection(delta)
    hc_row = next(r for r in st.load_standards() if r.code == st.EN_13001 and r.cls == hc)
    excess = SIGMA_LIFTING_PAPER - sigma_static
    sigma_q = excess / (cmp["psi_lifting"] - 1.0)
    return {
        "sigma_u": SIGMA_LIFTING_PAPER, "sigma_k": SIGMA_BRAKING_PAPER,
        "sigma_standards": SIGMA_STANDARDS_PAPER, "theta": theta,
        "margin": 1.0 - SIGMA_LIFTING_PAPER / SIGMA_STANDARDS_PAPER,
        "sigma_static_implied": sigma_static,
        "psi_paper_implied": SIGMA_LIFTING_PAPER / sigma_static,
        "psi_lifting": cmp["psi_lifting"], "psi_braking": cmp["psi_braking"],
        "psi_rope_lifting": cases.loc["lifting", "psi_rope"],
        "psi_liftoff_speed": cases.loc["liftoff_speed", "psi_girder"],
        "psi_rope_liftoff_speed": cases.loc["liftoff_speed", "psi_rope"],
        "psi_liftoff_force": cases.loc["liftoff_force", "psi_girder"],
        "psi_rope_liftoff_force": cases.loc["liftoff_force", "psi_rope"],
        "psi_rope_rigid_girder": rope_factor_rigid_girder(p),
        "psi_rope_rigid_girder_damped": rope_factor_rigid_girder_damped(p),
        "ratio_paper": cmp["ratio_paper"], "ratio_model": cmp["ratio_model"],
        "sigma_k_model": cmp["sigma_braking_model_Pa"],
        "sigma_static_model": SIGMA_LIFTING_PAPER / cmp["psi_lifting"],
        "sigma_theta_model": theta * SIGMA_LIFTING_PAPER / cmp["psi_lifting"],
        "step": lifting_step_estimate(p),
        "deflection": delta, "hoisting_class": hc,
        "hoisting_class_range": (hc_row.deflection_min_m, hc_row.deflection_max_m),
        "phi2_class": float(st.en13001_phi2(p.v_diz, hc)),
        "standards_at_speed": st.dynamic_factors(p.v_diz),
        "excess_reading_c": excess,
        "sigma_q_reading_c": sigma_q, "sigma_g_reading_c": sigma_static - sigma_q,
        "deficit_reading_b": SIGMA_STANDARDS_PAPER - SIGMA_LIFTING_PAPER,
        "speed": p.v_diz,
    }


# -- maps ----------------------------------------------------------------------------

@dataclass(frozen=True)
class MapSpec:
    """One sweep map: the case, its two sliders and ranges, and the factor shown.

    ``x``/``y`` are (slider name, low, high) in the sliders' SI units;
    ``quantity`` is ``"psi_girder"`` or ``"psi_rope"``.
    """

    label: str
    case: str
    x: tuple
    y: tuple
    quantity: str = "psi_girder"
    variant: str = "paper"
    drive: str = "speed"

    def axes(self, n=MAP_POINTS):
        """The grid values of both axes (n points each)."""
        return (np.linspace(self.x[1], self.x[2], n), np.linspace(self.y[1], self.y[2], n))

    def around(self, params):
        """This map for a crane: each axis by the sliders' one rule (:meth:`Slider.around`), scaled
        by the crane's value over Table 1's, within the crane's sliders (:func:`crane_sliders`).
        Table 1: the map unchanged."""
        ref, sliders = CraneParameters.from_table1(), crane_sliders(params)

        def axis(name, low, high):
            field = SLIDERS[name].field
            s = replace(SLIDERS[name], min=low, max=high).around(getattr(params, field), getattr(ref, field),
                                                                 sliders[name].min, sliders[name].max)
            return (name, s.min, s.max)

        return replace(self, x=axis(*self.x), y=axis(*self.y))


#: The sweep maps (notebook 08's third figure, one at a time): key -> MapSpec.
MAPS = {
    "lifting": MapSpec("Lifting, load hanging: T × load (girder ψ)", "lifting",
                       ("T", 0.5, 5.0), ("load", 100.0, 1000.0)),
    "braking": MapSpec("Braking while lowering: t_k × speed (girder ψ)", "braking",
                       ("t_k", 0.2, 5.0), ("speed", 0.02, 0.5)),
    "liftoff_rope": MapSpec("Lift-off, speed drive: speed × rope length (rope ψ_rope)", "liftoff",
                            ("speed", 0.02, 0.4), ("rope_length", 0.25, 2.0), "psi_rope", "rope-loaded"),
    "liftoff_girder": MapSpec("Lift-off, speed drive: speed × rope length (girder ψ)", "liftoff",
                              ("speed", 0.02, 0.4), ("rope_length", 0.25, 2.0), "psi_girder", "rope-loaded"),
}


def factor_map(params, key, n=MAP_POINTS):
    """The sweep of a map of :data:`MAPS` (:func:`crane.numerics.sweeps.sweep`).

    Returns
    -------
    (MapSpec, Sweep)
    """
    if key not in MAPS:
        raise CraneInputError(f"unknown map {key!r}; valid: {', '.join(MAPS)}")
    spec = MAPS[key].around(params)   # the crane's ranges (Table 1: MAPS[key] itself)
    xs, ys = spec.axes(n)
    s = sweep(params, spec.case, variant=spec.variant, drive=spec.drive, **{spec.x[0]: xs, spec.y[0]: ys})
    return spec, s


def map_values(s, quantity):
    """The factor of a sweep as a masked array [i, j]; masked where outside the model.

    Outside: NaN (a speed-driven lift-off at b2 v >= m2 g) or a rope that
    would go slack (S < 0 in the window).
    """
    values = getattr(s, quantity)
    return np.ma.masked_array(values, mask=~np.isfinite(values) | s.rope_slack)

