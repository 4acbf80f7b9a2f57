"""Explorers of notebook 08: the dynamic factor of the model beside the standards'.

The lecturer's notebook (served by Voila, ``scripts/lecture.sh``). Three live
figures, each with one message, large fonts and few controls:

- :class:`FactorBars`: ψ of the three cases on one chart: lifting with the load
  hanging and braking while lowering (the paper's model, eqs. 23 and 27), and
  lift-off from the ground with a speed and a force drive (the rope-loaded
  extension, :mod:`crane.physics.liftoff`), each as the girder factor
  ψ = q1,max/q1st and the rope factor ψ_rope = S_max/(m2 g).
- :class:`SpeedExplorer`: the codes' hoisting factors over the hoisting speed
  (EN 13001-2 HC1-HC4 under HD1, FEM 1.001 bridge cranes, CMAA 70, DIN 15018-1
  H1-H4; :mod:`crane.analysis.standards`) with the model's factors over the same speeds
  (the slider rules of :meth:`CraneParameters.varied`); a speed slider moves a
  marker on every curve and a readout of every code's factor at that speed.
- :class:`MapExplorer`: the sweep maps of :mod:`crane.numerics.sweeps` (T × load for
  lifting, t_k × speed for braking, speed × rope length for lift-off), one
  chosen with a dropdown.

The helpers without plotting (factors over speed, the numbers of the paper's
claim, the tables) are tested in ``tests/test_explore_factor.py``. The
standards' coefficients are secondary transcriptions of the standards
(:mod:`crane.analysis.standards`), not the standard texts.
"""
from dataclasses import dataclass
import math
import time

import numpy as np
import pandas as pd

from crane.analysis import standards as st
from crane.analysis.stress import (DYNAMIC_COEFFICIENT_PAPER, SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER,
                       SIGMA_STANDARDS_PAPER, paper_stress_comparison)
from crane.params.errors import CraneInputError
from crane.physics.liftoff import rope_factor_rigid_girder
from crane.params.parameters import SLIDERS, CraneParameters
from crane.figures.plotting import label, live_figure, text_size
from crane.numerics.solvers import solve
from crane.numerics.sweeps import sweep
from crane.params.units import MM, MPA
from crane.notebook.widgets import LiveFigure, SliderSpec, make_slider

# -- what is compared -----------------------------------------------------------

#: The four scenarios of the first figure: key -> (case, variant, drive, label).
CASES = {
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

#: The hoisting-speed slider: the standards' range 0-1.5 m/s (the model needs v > 0).
SPEED_SLIDER = SliderSpec("hoisting speed v", "m/s", 0.02, 1.5, 0.01)

#: Speeds of the curves [m/s]: 0.01 m/s apart, so every slider value is a grid point.
SPEED_GRID = np.round(np.arange(0.01, 1.5 + 1e-9, 0.01), 10)

#: Codes' speeds [m/s] (they are defined at v = 0 too).
STANDARDS_GRID = np.round(np.arange(0.0, 1.5 + 1e-9, 0.01), 10)

#: Points per axis of a sweep map (50 x 50: ~0.1 s paper's model, ~0.3-0.5 s lift-off).
MAP_POINTS = 50


def _code_name(code, cls):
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
    """One solve of a scenario of :data:`CASES`; the Result."""
    case, variant, drive, _ = CASES[key]
    if case == "liftoff":
        return solve(params, "liftoff", liftoff={"drive": drive})
    return solve(params, case, variant=variant)


def scenario_factors(params, key):
    """Girder and rope factor of one scenario of :data:`CASES` from one solve.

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
    if key not in CASES:
        raise CraneInputError(f"unknown scenario {key!r}; valid: {', '.join(CASES)}")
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
    """The factors of the four scenarios of :data:`CASES` (figure 1).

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
    for key, (case, variant, drive, text) in CASES.items():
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
    return {key: scenario_factors(q, key) for key in CASES}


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
    for key, (case, variant, drive, _) in CASES.items():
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
        data[_code_name(code, cls)] = np.asarray(st.factor(code, cls, v, rows=rows, **options), dtype=float)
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
        rows.append((_code_name(row.code, row.cls), row.slope / st.SPEED_UNITS[row.speed_unit], row.intercept))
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

    In the paper's model m1 q̈1 + b1 q̇1 + c1 q1 = F_p(t) (model notes). F_p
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
    from crane.notebook.forces import psi_step_estimate  # the one formula, of notebook 03
    from crane.physics.formulas import damping_ratio

    p = params
    zeta = float(damping_ratio(p.b1, p.m1, p.c1))
    ratio = p.F_din / p.Q
    psi = float(psi_step_estimate(p, zeta, "lifting"))
    w_d = math.sqrt(p.c1 / p.m1) * math.sqrt(1.0 - zeta**2)
    overshoot = 1.0 + math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta**2))  # 1 + e^(−δ/2)
    return {"step_ratio": ratio, "zeta": zeta, "overshoot": overshoot, "psi": psi,
            "t_peak_s": math.pi / w_d}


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
        ``psi_rope_liftoff_force``, ``psi_rope_rigid_girder`` (closed form);
        ``ratio_paper`` = σ_u/σ_k, ``ratio_model`` = q1,max lifting/braking;
        ``sigma_k_model`` [Pa] (braking on the scale calibrated at σ_u);
        ``sigma_static_model`` = σ_u/ψ_lifting [Pa] (the load's static stress
        on that scale), ``sigma_theta_model`` = ϑ σ_u/ψ_lifting [Pa];
        ``step`` (:func:`lifting_step_estimate`);
        ``deflection`` [m] and ``hoisting_class`` (EN 13001-2, from it) with
        ``phi2_class`` at the paper's speed; ``standards_at_speed`` (the
        :func:`crane.analysis.standards.dynamic_factors` table at v);
        ``excess_reading_c`` = σ_u − σ/ϑ and ``deficit_reading_b`` = σ − σ_u [Pa]
        for :func:`paper_readings`.
    """
    p = params or CraneParameters.from_table1()
    cmp = paper_stress_comparison(p)
    cases = case_factors(p)
    theta = DYNAMIC_COEFFICIENT_PAPER
    sigma_static = SIGMA_STANDARDS_PAPER / theta
    delta = characteristic_deflection(p)
    hc = st.hoisting_class_from_deflection(delta)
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
        "ratio_paper": cmp["ratio_paper"], "ratio_model": cmp["ratio_model"],
        "sigma_k_model": cmp["sigma_braking_model_Pa"],
        "sigma_static_model": SIGMA_LIFTING_PAPER / cmp["psi_lifting"],
        "sigma_theta_model": theta * SIGMA_LIFTING_PAPER / cmp["psi_lifting"],
        "step": lifting_step_estimate(p),
        "deflection": delta, "hoisting_class": hc,
        "phi2_class": float(st.en13001_phi2(p.v_diz, hc)),
        "standards_at_speed": st.dynamic_factors(p.v_diz),
        "excess_reading_c": SIGMA_LIFTING_PAPER - sigma_static,
        "deficit_reading_b": SIGMA_STANDARDS_PAPER - SIGMA_LIFTING_PAPER,
        "speed": p.v_diz,
    }


def paper_claim_table(numbers):
    """The paper's claim beside the model, as a table to show (strings).

    Parameters
    ----------
    numbers : dict
        From :func:`paper_claim_numbers`.

    Returns
    -------
    pandas.DataFrame
        Columns ``quantity``, ``paper``, ``this model``, ``note``.
    """
    n = numbers
    f3 = "{:.3f}".format
    mpa = (lambda x: f"{x * MPA:.2f} MPa")
    rows = [
        ("stress, start of lifting σ_u", mpa(n["sigma_u"]), mpa(n["sigma_u"]),
         "the model's stress scale is calibrated here (σ ∝ q1): put in, not predicted"),
        ("stress by the standards, ϑ = 1.15", mpa(n["sigma_standards"]), "–", "paper: BAS ISO 9374-5, EN 1993-1-1"),
        ("σ_u below the standards' value, 1 − σ_u/σ", f"{100 * n['margin']:.2f} %", "–", "the paper's conclusion"),
        ("static stress implied, σ/ϑ = 83.19/1.15", mpa(n["sigma_static_implied"]), "–",
         "if ϑ multiplies the whole stress"),
        ("dynamic factor implied, σ_u/(σ/ϑ)", f3(n["psi_paper_implied"]),
         f"{f3(n['psi_lifting'])} (girder ψ, load hanging)",
         "the paper's lifting case: the load hangs, the drive steps by F_din at t = 0"),
        ("  … from a step of F_din on the girder, ζ = " + f"{n['step']['zeta']:.2f}", "–",
         f"1 + {n['step']['step_ratio']:.3f} × {n['step']['overshoot']:.3f} = {f3(n['step']['psi'])}",
         "ψ ≈ 1 + (F_din/Q)(1 + e^(−πζ/√(1−ζ²)))"),
        ("lift-off, speed drive: girder ψ / rope ψ_rope", "–",
         f"{f3(n['psi_liftoff_speed'])} / {f3(n['psi_rope_liftoff_speed'])}",
         f"the case the codes' factor is made for (rigid girder, no damping: {f3(n['psi_rope_rigid_girder'])})"),
        ("lift-off, force drive: girder ψ / rope ψ_rope", "–",
         f"{f3(n['psi_liftoff_force'])} / {f3(n['psi_rope_liftoff_force'])}", "drive force of eq. (5) from rest"),
        ("braking while lowering: girder ψ", "–", f3(n["psi_braking"]), "the small step F_k − m2 g"),
        ("stress, braking σ_k", mpa(n["sigma_k"]), mpa(n["sigma_k_model"]), "on the scale calibrated at σ_u"),
        ("ratio lifting/braking, σ_u/σ_k", f3(n["ratio_paper"]), f3(n["ratio_model"]),
         "a ratio of peaks if stress ∝ q1"),
        ("static stress of the load, σ_u/ψ", "–", mpa(n["sigma_static_model"]),
         "on the calibrated scale; the paper implies 72.34 MPa"),
        ("ϑ × that static stress, 1.15 σ_u/ψ", "–", mpa(n["sigma_theta_model"]),
         "what 1.15 would allow if ψ were the model's: below σ_u"),
        (f"EN 13001-2 class from δ = m2 g(1/c1 + 1/c_ue) = {n['deflection'] * MM:.2f} mm", "–",
         f"{n['hoisting_class']}: φ2 = {n['phi2_class']:.3f} at {n['speed']:.2f} m/s",
         "δ < 0.15 m: HC4 (secondary transcription)"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "paper", "this model", "note"])


def paper_readings(numbers):
    """What the paper's three stresses imply for its dynamic factor, by reading.

    σ_g is a stress from the girder's own weight (not amplified), σ_Q the
    static stress of the load. The paper gives neither.

    Parameters
    ----------
    numbers : dict
        From :func:`paper_claim_numbers`.

    Returns
    -------
    pandas.DataFrame
        Columns ``reading``, ``assumption``, ``factor on the load``.

    Notes
    -----
    A: σ = ϑ σ_st, σ_u = ψ σ_st: ψ = σ_u ϑ/σ = 1.115.
    B: ϑ multiplies the load only, σ = σ_g + ϑ σ_Q, σ_u = σ_g + ψ σ_Q:
    ψ = ϑ − (σ − σ_u)/σ_Q < ϑ for every σ_Q > 0.
    C: σ/ϑ = σ_g + σ_Q, σ_u = σ_g + ψ σ_Q: ψ = 1 + (σ_u − σ/ϑ)/σ_Q; the
    model's ψ would need σ_Q = (σ_u − σ/ϑ)/(ψ − 1) (a what-if, not a finding).
    """
    n = numbers
    excess, deficit = n["excess_reading_c"] * MPA, n["deficit_reading_b"] * MPA
    psi = n["psi_lifting"]
    sigma_q = excess / (psi - 1.0)
    sigma_g = n["sigma_static_implied"] * MPA - sigma_q
    rows = [
        ("A", "ϑ multiplies the whole stress; no own weight",
         f"ψ = σ_u/(σ/ϑ) = 80.64/{n['sigma_static_implied'] * MPA:.2f} = {n['psi_paper_implied']:.3f}"),
        ("B", "ϑ multiplies the load only: σ = σ_g + ϑσ_Q",
         f"ψ = 1.15 − {deficit:.2f} MPa/σ_Q: below 1.15 for any σ_Q"),
        ("C", "σ/ϑ = σ_g + σ_Q is the static total",
         f"ψ = 1 + {excess:.2f} MPa/σ_Q; our ψ = {psi:.3f} would need σ_Q = {sigma_q:.2f} MPa, "
         f"σ_g = {sigma_g:.2f} MPa (a what-if)"),
    ]
    return pd.DataFrame(rows, columns=["reading", "assumption", "factor on the load"])


def where_1_15_table(speed=st.PAPER_HOISTING_SPEED):
    """Where a factor of 1.15 comes from in each code (:func:`crane.analysis.standards.where_1_15_comes_from`).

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


def table_html(frame, font="125%", index=False, digits=3):
    """A DataFrame as HTML with large text, no truncation, floats to ``digits`` decimals."""
    with pd.option_context("display.max_colwidth", None):
        body = frame.to_html(index=index, border=0, escape=True, float_format=lambda x: f"{x:.{digits}f}")
    return f"<div style='font-size:{font}; line-height:1.35'>{body}</div>"


def show_table(frame, font="125%", index=False, digits=3):
    """Display a DataFrame in a notebook as large HTML (returns an IPython HTML object)."""
    from IPython.display import HTML

    return HTML(table_html(frame, font=font, index=index, digits=digits))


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


#: The maps of the dropdown.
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

AXIS_LABELS = {
    "T": "Acceleration time $T$ [s]", "t_k": "Braking time $t_k$ [s]", "load": "Load $m_2$ [kg]",
    "speed": "Hoisting speed $v$ [m/s]", "rope_length": "Rope length $l$ [m]",
}
QUANTITY_LABELS = {"psi_girder": r"Girder factor $\psi$ [-]", "psi_rope": r"Rope factor $\psi_{rope}$ [-]"}


def factor_map(params, key, n=MAP_POINTS):
    """The sweep of a map of :data:`MAPS` (:func:`crane.numerics.sweeps.sweep`).

    Returns
    -------
    (MapSpec, Sweep)
    """
    if key not in MAPS:
        raise CraneInputError(f"unknown map {key!r}; valid: {', '.join(MAPS)}")
    spec = MAPS[key]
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


def increment_norm(lo, hi):
    """Colour norm on log(ψ − 1): the dynamic part ψ − 1 grows like v/T or v/t_k.

    A linear scale would spend the colours on a small corner of the map;
    equal colour steps here are equal ratios of the dynamic increment.
    ``lo`` and ``hi`` are the factor's range [-] (``lo`` > 1).
    """
    from matplotlib.colors import FuncNorm

    def forward(x):
        return np.log(np.maximum(np.asarray(x, dtype=float) - 1.0, 1e-9))

    def inverse(y):
        return 1.0 + np.exp(y)

    return FuncNorm((forward, inverse), vmin=lo, vmax=hi)


#: Contour levels offered on a map (those inside the map's range are drawn).
CONTOUR_LEVELS = (1.01, 1.02, 1.05, 1.1, 1.15, 1.2, 1.3, 1.5, 2.0, 2.5, 3.0, 4.0)


# -- figures -------------------------------------------------------------------------

def _cell(text, bold=False, align="left", color=None):
    style = f"padding:0.1em 0.9em 0.1em 0; text-align:{align}"
    if color:
        style += f"; color:{color}"
    inner = f"<b>{text}</b>" if bold else text
    return f"<td style='{style}'>{inner}</td>"


def big_table(rows, header=None, font="135%"):
    """HTML table with large text for the readouts: rows of cell texts."""
    head = ""
    if header:
        head = "<tr>" + "".join(f"<th style='text-align:left; padding-right:0.9em'>{h}</th>" for h in header) + "</tr>"
    body = "".join("<tr>" + "".join(rows_i) + "</tr>" for rows_i in rows)
    return f"<table style='font-size:{font}; border-collapse:collapse'>{head}{body}</table>"


class LectureFigure(LiveFigure):
    """A LiveFigure of notebook 08; on the lecture page its text is raised to
    :data:`crane.figures.plotting.LECTURE_MIN_TEXT_PT` (:func:`crane.figures.plotting.lecture_text`)."""

    def update(self):
        self._update()

    def _update(self):  # pragma: no cover - abstract
        raise NotImplementedError


class FactorBars(LectureFigure):
    """ψ of the four scenarios on one bar chart (notebook 08, figure 1).

    For each of lifting (load hanging), braking while lowering (both the
    paper's model) and lift-off with a speed and a force drive (rope-loaded
    extension): the girder factor ψ = q1,max/q1st and the rope factor
    ψ_rope = S_max/(m2 g), with the paper's ϑ = 1.15 and the closed form of a
    speed-driven lift-off with a rigid girder (1.714) for comparison. No
    sliders; the export bar writes the figure and the table of factors.

    Attributes
    ----------
    factors : pandas.DataFrame
        :func:`case_factors` of the parameter set.
    girder_bars, rope_bars : BarContainer
        Bar heights are ψ − 1 on a base of 1.
    """

    case = "factors"

    def __init__(self, params=None, figsize=(8.8, 4.6)):
        self.base = params or CraneParameters.from_table1()
        self.factors = case_factors(self.base)
        fig = live_figure(figsize=figsize, margins=dict(left=0.08, right=0.98, bottom=0.2, top=0.9))
        self._build(fig)
        super().__init__({}, fig)
        self.update()

    def _build(self, fig):
        ax = self.ax = fig.add_subplot()
        f = self.factors
        x = np.arange(len(f))
        w = 0.36
        self.girder_bars = ax.bar(x - w / 2, f["psi_girder"] - 1.0, w, bottom=1.0, color="#2c5d9e",
                                  label=r"girder $\psi = q_{1,max}/q_{1st}$")
        self.rope_bars = ax.bar(x + w / 2, f["psi_rope"] - 1.0, w, bottom=1.0, color="#e08a1e",
                                label=r"rope $\psi_{rope} = S_{max}/(m_2 g)$")
        for bars, values in ((self.girder_bars, f["psi_girder"]), (self.rope_bars, f["psi_rope"])):
            for bar, value in zip(bars, values):
                ax.text(bar.get_x() + bar.get_width() / 2, value + 0.012, f"{value:.3f}", ha="center",
                        va="bottom", fontsize=12, weight="bold")
        ax.axhline(DYNAMIC_COEFFICIENT_PAPER, color="#c0392b", ls="--", lw=2.2,
                   label=r"paper's $\vartheta = 1.15$ (standards)")
        k = list(f.index).index("liftoff_speed")
        closed = rope_factor_rigid_girder(self.base)
        ax.plot([k + w / 2], [closed], "D", color="k", ms=10,
                label=f"rigid girder, no damping: $1 + (v/g)\\sqrt{{c_{{ue}}/m_2}}$ = {closed:.3f}")
        ax.set_xticks(x, [CASES[key][3] for key in f.index])
        ax.set_ylabel(label("psi"))
        ax.set_ylim(1.0, 1.9)
        ax.set_xlim(-0.6, len(f) - 0.4)
        ax.grid(axis="y", lw=0.5, alpha=0.5)
        ax.legend(loc="upper left", fontsize=10, framealpha=0.95)
        ax.set_title(f"Dynamic factors of the three cases, Table 1 (v = {self.base.v_diz:g} m/s)")

    def _update(self):
        f = self.factors
        rows = []
        for key, r in f.iterrows():
            t_lo = "–" if not np.isfinite(r["t_liftoff_s"]) else f"{r['t_liftoff_s'] * 1e3:.1f} ms"
            rows.append([_cell(r["label"]), _cell(r["model"]), _cell(f"{r['psi_girder']:.3f}", True, "right"),
                         _cell(f"{r['psi_rope']:.3f}", True, "right"), _cell(f"{r['t_peak_s'] * 1e3:.1f} ms", align="right"),
                         _cell(t_lo, align="right")])
        self.readout.value = big_table(rows, header=["case", "model", "girder ψ", "rope ψ<sub>rope</sub>",
                                                     "girder peak at", "lift-off at"], font="120%")

    def describe(self):
        """(case, {}, parameters, the table of factors) for the export bar."""
        return self.case, {}, self.base.as_dict(), self.factors


class SpeedExplorer(LectureFigure):
    """The codes' hoisting factors and the model's factors over the hoisting speed.

    Curves (computed once): EN 13001-2 φ2 for HC1-HC4 under HD1, FEM 1.001
    ψ for bridge cranes, CMAA 70 1 + HLF, DIN 15018-1 ψ for H1-H4
    (:func:`standards_over_speed`); the model's girder ψ for lifting (load
    hanging) and braking (paper's model), and ψ_girder and ψ_rope for a
    speed-driven lift-off (rope-loaded), all with the slider rules over speed
    (:func:`factors_over_speed`), cut where the model does not apply. The
    slider ``speed`` [m/s] moves ``code_markers`` (one point per plotted code,
    in :data:`PLOTTED_CODES` order) and ``model_markers`` (dict by series,
    values from single solves, :func:`simulated_at_speed`); the readout lists
    every code's factor at that speed (:func:`crane.analysis.standards.dynamic_factors`).

    Attributes
    ----------
    standards, curves : pandas.DataFrame
        The codes' and the model's curves over speed.
    codes : pandas.DataFrame
        ``dynamic_factors`` at the slider speed.
    simulated : dict
        :func:`simulated_at_speed` at the slider speed.
    """

    case = "factor_over_speed"
    #: The model's series: (label, scenario key, factor, style).
    SERIES = {
        "lifting": (r"lifting, load hanging: girder $\psi$", "lifting", "psi_girder",
                    dict(color="#c0392b", lw=4.0)),
        "braking": (r"braking while lowering: girder $\psi$", "braking", "psi_girder",
                    dict(color="#16a085", lw=4.0)),
        "liftoff_rope": (r"lift-off, speed drive: rope $\psi_{rope}$", "liftoff_speed", "psi_rope",
                         dict(color="k", lw=4.0)),
        "liftoff_girder": (r"lift-off, speed drive: girder $\psi$", "liftoff_speed", "psi_girder",
                           dict(color="k", lw=3.0, ls="--")),
        "liftoff_force_rope": (r"lift-off, force drive: rope $\psi_{rope}$", "liftoff_force", "psi_rope",
                               dict(color="0.45", lw=3.0, ls="-.")),
    }
    YLIM = (1.0, 2.8)

    def __init__(self, params=None, speed=None, figsize=(8.8, 5.0)):
        self.base = params or CraneParameters.from_table1()
        self.rows = st.load_standards()
        self.standards = standards_over_speed(STANDARDS_GRID)
        self.curves = factors_over_speed(self.base, SPEED_GRID)
        import ipywidgets as W

        slider = make_slider("speed", self.base.v_diz if speed is None else speed, spec=SPEED_SLIDER,
                             layout=W.Layout(width="48em"), style={"description_width": "12em"})
        fig = live_figure(figsize=figsize, margins=dict(left=0.075, right=0.655, bottom=0.1, top=0.93))
        self._build(fig)
        super().__init__({"speed": slider}, fig)
        self.update()

    @property
    def speed(self):
        """Slider speed [m/s]."""
        return float(self.sliders["speed"].value)

    def _build(self, fig):
        import matplotlib.pyplot as plt

        ax = self.ax = fig.add_subplot()
        colours = {st.EN_13001: plt.cm.Blues(np.linspace(0.45, 0.95, 4)),
                   st.DIN_15018: plt.cm.Greens(np.linspace(0.45, 0.95, 4))}
        count = {st.EN_13001: 0, st.DIN_15018: 0}
        self.code_lines = []
        v = self.standards.index.to_numpy()
        for code, cls in PLOTTED_CODES:
            name = _code_name(code, cls)
            if code in colours:
                colour = colours[code][count[code]]
                count[code] += 1
            else:
                colour = {st.FEM_1001: "#e67e22", st.CMAA_70: "#8e44ad"}[code]
            text = {st.EN_13001: f"EN 13001-2 {cls} (HD1)", st.FEM_1001: "FEM 1.001 bridge crane",
                    st.CMAA_70: "CMAA 70", st.DIN_15018: f"DIN 15018-1 {cls}"}[code]
            (line,) = ax.plot(v, self.standards[name], color=colour, lw=2.0, label=text)
            self.code_lines.append(line)
        vs = self.curves.index.to_numpy()
        self.model_lines = {}
        for key, (text, scenario, quantity, style) in self.SERIES.items():
            (self.model_lines[key],) = ax.plot(vs, self.curves[f"{scenario}_{quantity}"], label=text, **style)
        top = self.curves["lifting_psi_girder"].to_numpy()
        top_v = float(vs[np.argmax(top > self.YLIM[1])])   # where lifting leaves the frame
        ax.annotate(f"lifting goes on rising:\n$\\psi$ = {top[-1]:.1f} at {vs[-1]:g} m/s",
                    xy=(top_v, self.YLIM[1]), xytext=(0.72, self.YLIM[1] - 0.04), fontsize=10,
                    color="#c0392b", va="top", arrowprops=dict(arrowstyle="->", color="#c0392b"))
        ok = self.curves["liftoff_speed_in_model"].to_numpy()
        end = float(vs[ok][-1])
        self.slack_speed = float(vs[~ok & (vs > end)][0]) if (~ok & (vs > end)).any() else math.nan
        ax.annotate(f"speed-driven lift-off:\nrope goes slack from\n{self.slack_speed:.2f} m/s (outside the model)",
                    xy=(end, float(self.curves["liftoff_speed_psi_rope"].to_numpy()[ok][-1])),
                    xytext=(0.72, self.YLIM[1] - 0.36), fontsize=10, va="top",
                    arrowprops=dict(arrowstyle="->", color="k"))
        ax.axhline(DYNAMIC_COEFFICIENT_PAPER, color="#c0392b", ls=":", lw=2.0)
        ax.axvline(st.PAPER_HOISTING_SPEED, color="0.35", ls=":", lw=2.0)
        ax.text(st.PAPER_HOISTING_SPEED - 0.012, self.YLIM[1] - 0.05, "paper: 0.14 m/s", fontsize=10,
                color="0.3", rotation=90, ha="right", va="top")
        ax.text(1.48, DYNAMIC_COEFFICIENT_PAPER - 0.01, r"paper's $\vartheta$ = 1.15", fontsize=10,
                color="#c0392b", ha="right", va="top")
        self.speed_line = ax.axvline(np.nan, color="k", lw=1.2)
        (self.code_markers,) = ax.plot([], [], "o", ms=10, mfc="white", mec="k", mew=1.8, zorder=5)
        self.model_markers = {}
        for key, (text, scenario, quantity, style) in self.SERIES.items():
            (self.model_markers[key],) = ax.plot([], [], "o", ms=13, color=style["color"], mec="white",
                                                 mew=1.5, zorder=6)
        ax.set(xlim=(0.0, 1.5), ylim=self.YLIM, xlabel="Hoisting speed $v$ [m/s]",
               ylabel=r"Dynamic factor $\psi$, $\varphi_2$ [-]")
        ax.grid(True, lw=0.5, alpha=0.5)
        codes_legend = ax.legend(handles=self.code_lines, loc="upper left", bbox_to_anchor=(1.015, 1.0),
                                 fontsize=9, title="design codes", title_fontsize=10, frameon=False)
        ax.add_artist(codes_legend)
        ax.legend(handles=list(self.model_lines.values()), loc="lower left", bbox_to_anchor=(1.015, 0.0),
                  fontsize=9, title="this model (slider rules)", title_fontsize=10, frameon=False)
        self.title = ax.set_title("", loc="left")

    def _update(self):
        v = self.speed
        self.codes = st.dynamic_factors(v, rows=self.rows)
        self.simulated = simulated_at_speed(self.base, v)
        plotted = [float(self.codes.loc[(self.codes["code"] == c) & (self.codes["class"] == k), "factor"].item())
                   for c, k in PLOTTED_CODES]
        self.code_markers.set_data(np.full(len(plotted), v), plotted)
        self.speed_line.set_xdata([v, v])
        for key, (_, scenario, quantity, _) in self.SERIES.items():
            y = self.simulated[scenario][quantity]
            self.model_markers[key].set_data([v], [y])
        s = self.simulated
        self.title.set_text(f"v = {v:.2f} m/s:   lifting $\\psi$ = {s['lifting']['psi_girder']:.3f}   "
                            f"lift-off $\\psi_{{rope}}$ = {_fmt(s['liftoff_speed']['psi_rope'])}   "
                            f"codes {min(plotted):.2f}–{max(plotted):.2f}")
        self.readout.value = self.readout_html()

    def readout_html(self):
        """Two big tables: every code's factor at v, and the model's factors at v."""
        v = self.speed
        code_rows = [[_cell(r["code"]), _cell(r["class"]), _cell(f"{r['factor']:.3f}", True, "right")]
                     for _, r in self.codes.iterrows()]
        codes = big_table(code_rows, header=["code", "class", "factor"], font="125%")
        status = {"jerk": f"outside the model: b<sub>2</sub>v ≥ m<sub>2</sub>g, the load is jerked off at t = 0 "
                          f"(v ≥ {liftoff_jerk_speed(self.base):.3f} m/s)",
                  "slack": "outside the model: the rope would go slack (S &lt; 0)"}
        model_rows = []
        for key, text in (("lifting", "lifting, load hanging (paper)"), ("braking", "braking while lowering (paper)"),
                          ("liftoff_speed", "lift-off, speed drive (rope-loaded)"),
                          ("liftoff_force", "lift-off, force drive (rope-loaded)")):
            f = self.simulated[key]
            if f["status"] == "ok":
                model_rows.append([_cell(text), _cell(f"{f['psi_girder']:.3f}", True, "right"),
                                   _cell(f"{f['psi_rope']:.3f}", True, "right")])
            else:
                model_rows.append([_cell(text), f"<td colspan=2 style='color:#c0392b'>{status[f['status']]}</td>"])
        model = big_table(model_rows, header=["this model", "girder ψ", "rope ψ<sub>rope</sub>"], font="125%")
        head = (f"<div style='font-size:190%; font-weight:bold; margin-bottom:0.2em'>v = {v:.2f} m/s "
                f"<span style='font-size:60%; font-weight:normal'>(EN 13001-2: drive class HD1, v<sub>h</sub> = v; "
                f"codes: secondary transcriptions)</span></div>")
        return (f"{head}<div style='display:flex; gap:3em; align-items:flex-start'>"
                f"<div>{codes}</div><div>{model}</div></div>")

    def describe(self):
        """(case, slider values, parameters at v, the curves over speed) for the export bar."""
        q = self.base.varied(speed=self.speed)
        frame = self.standards.join(self.curves, how="outer")
        params = {**q.as_dict(), "drive_class": "HD1"}
        return self.case, self.slider_values(), params, frame


def _fmt(value):
    return "outside the model" if not np.isfinite(value) else f"{value:.3f}"


class MapExplorer(LectureFigure):
    """A sweep map of ψ over two sliders, chosen with a dropdown (notebook 08, figure 3).

    Maps (:data:`MAPS`): lifting T × load, braking t_k × speed (girder ψ,
    paper's model) and a speed-driven lift-off over speed × rope length (rope
    ψ_rope or girder ψ, rope-loaded). Each is one
    :func:`crane.numerics.sweeps.sweep` of 50 × 50 scenarios drawn with ``pcolormesh``
    (``mesh``, array = ψ transposed, masked outside the model), labelled
    contour lines, the paper's 1.15 in white, ★ at Table 1, and for lift-off
    the boundary b2 v = m2 g beyond which the speed drive jerks the load off.

    Parameters
    ----------
    params : CraneParameters, optional
    map : str
        Initial key of :data:`MAPS`.
    n : int
        Points per axis.
    cache : bool
        Keep the sweeps computed so far (switching back is then instant).

    Attributes
    ----------
    choice : ipywidgets.Dropdown
    sweep : Sweep
        Of the current map.
    values : numpy.ma.MaskedArray
        The plotted factor [i, j] (= ``sweep.<quantity>``, masked).
    compute_ms : float
        Time of the last sweep [ms] (0 when it came from the cache).
    """

    case = "map"

    def __init__(self, params=None, map="lifting", n=MAP_POINTS, cache=True, figsize=(8.8, 5.0)):
        import ipywidgets as W

        if map not in MAPS:
            raise CraneInputError(f"unknown map {map!r}; valid: {', '.join(MAPS)}")
        self.base = params or CraneParameters.from_table1()
        self.n, self.cache = n, cache
        self._sweeps = {}
        self.choice = W.Dropdown(options=[(spec.label, key) for key, spec in MAPS.items()], value=map,
                                 description="map", style={"description_width": "4em"},
                                 layout=W.Layout(width="44em"))
        self.mesh = self.contours = self.highlight = None
        fig = live_figure(figsize=figsize)
        self._build(fig)
        super().__init__({}, fig, controls=(self.choice,))
        self.update()

    def _build(self, fig):
        from matplotlib.cm import ScalarMappable

        grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 0.03), wspace=0.03, left=0.085, right=0.89,
                                bottom=0.11, top=0.92)
        self.ax = fig.add_subplot(grid[0, 0])
        self.cax = fig.add_subplot(grid[0, 1])
        self.ax.set_facecolor("0.82")   # masked cells (outside the model) show this grey
        self.cbar = fig.colorbar(ScalarMappable(cmap="viridis"), cax=self.cax)
        (self.star,) = self.ax.plot([], [], "*", ms=24, color="white", mec="k", mew=1.5, zorder=6,
                                    label="Table 1")
        (self.jerk_line,) = self.ax.plot([], [], color="#c0392b", lw=3.0, zorder=5,
                                         label=r"$b_2 v = m_2 g$: load jerked off (grey: outside the model)")
        self.title = self.ax.set_title("")

    def compute(self, key):
        """(spec, sweep, compute time [ms]) of a map, from the cache if allowed."""
        if self.cache and key in self._sweeps:
            spec, s = self._sweeps[key]
            return spec, s, 0.0
        start = time.perf_counter()
        spec, s = factor_map(self.base, key, self.n)
        ms = 1e3 * (time.perf_counter() - start)
        if self.cache:
            self._sweeps[key] = (spec, s)
        return spec, s, ms

    def _update(self):
        key = self.choice.value
        self.spec, self.sweep, self.compute_ms = spec, s, _ = self.compute(key)
        self.values = values = map_values(s, spec.quantity)
        ax = self.ax
        for artist in (self.mesh, self.contours, self.highlight):
            if artist is not None:
                artist.remove()
        lo, hi = float(values.min()), float(values.max())
        self.mesh = ax.pcolormesh(s.x, s.y, values.T, shading="nearest", cmap="viridis",
                                  norm=increment_norm(lo, hi), rasterized=True)
        levels = [c for c in CONTOUR_LEVELS if lo < c < hi and c != DYNAMIC_COEFFICIENT_PAPER]
        self.contours = ax.contour(s.x, s.y, values.T, levels=levels, colors="k", linewidths=1.2)
        ax.clabel(self.contours, fmt="%.2f", fontsize=text_size(9))
        self.highlight = None
        if lo < DYNAMIC_COEFFICIENT_PAPER < hi:
            self.highlight = ax.contour(s.x, s.y, values.T, levels=[DYNAMIC_COEFFICIENT_PAPER], colors="white",
                                        linewidths=3.0, linestyles="--")
            ax.clabel(self.highlight, fmt="1.15 (paper)", fontsize=text_size(10), colors="white")
        self.cbar.update_normal(self.mesh)
        self.cbar.set_ticks([c for c in CONTOUR_LEVELS if lo <= c <= hi])
        self.cbar.set_ticklabels([f"{c:g}" for c in CONTOUR_LEVELS if lo <= c <= hi])
        self.cbar.set_label(QUANTITY_LABELS[spec.quantity] + r"   (colours: log of $\psi - 1$)")
        ax.set_xlabel(AXIS_LABELS[spec.x[0]])
        ax.set_ylabel(AXIS_LABELS[spec.y[0]])
        ax.set_xlim(s.x[0], s.x[-1])
        ax.set_ylim(s.y[0], s.y[-1])
        p = self.base
        ref = (getattr(p, SLIDERS[spec.x[0]].field), getattr(p, SLIDERS[spec.y[0]].field))
        self.star.set_data([ref[0]], [ref[1]])
        if spec.case == "liftoff" and spec.drive == "speed":
            # b2 ∝ 1/l (slider rule), so b2 v = m2 g on v = m2 g l / (b2,ref l_ref)
            l = np.linspace(spec.y[1], spec.y[2], 200)
            self.jerk_line.set_data(p.m2 * p.g * l / (p.b2 * p.l), l)
        else:
            self.jerk_line.set_data([], [])
        handles = [self.star] + ([self.jerk_line] if spec.case == "liftoff" else [])
        legend = ax.get_legend()
        if legend is not None:
            legend.remove()
        ax.legend(handles=handles, loc="upper right", fontsize=text_size(9), framealpha=0.9)
        self.title.set_text(spec.label)
        self.reference_factor = self.table1_factor()
        self.readout.value = self.readout_html()

    def table1_factor(self):
        """The map's factor at Table 1 (★), from one solve."""
        spec = self.spec
        if spec.case == "liftoff":
            r = solve(self.base, "liftoff", liftoff={"drive": spec.drive})
        else:
            r = solve(self.base, spec.case, variant=spec.variant)
        return getattr(r.summary, spec.quantity)

    def readout_html(self):
        s, v = self.sweep, self.values
        i, j = np.unravel_index(int(np.ma.argmax(v)), v.shape)
        above = float(np.ma.mean(v > DYNAMIC_COEFFICIENT_PAPER)) * 100
        outside = int(np.ma.count_masked(v))
        name = "ψ<sub>rope</sub>" if self.spec.quantity == "psi_rope" else "ψ"
        unit = {"T": "s", "t_k": "s", "load": "kg", "speed": "m/s", "rope_length": "m"}
        took = "from the cache" if self.compute_ms == 0.0 else f"computed in {self.compute_ms:.0f} ms"
        rows = [
            [_cell("at Table 1 (★)"), _cell(f"{name} = {self.reference_factor:.3f}", True)],
            [_cell("range on the map"), _cell(f"{float(v.min()):.3f} – {float(v.max()):.3f}", True)],
            [_cell("largest at"), _cell(f"{s.x_name} = {s.x[i]:.3g} {unit[s.x_name]}, "
                                        f"{s.y_name} = {s.y[j]:.3g} {unit[s.y_name]}")],
            [_cell("share of the map above 1.15"), _cell(f"{above:.0f} %", True)],
            [_cell("grid"), _cell(f"{s.x.size} × {s.y.size} scenarios, {took}"
                                  + (f"; {outside} outside the model (grey)" if outside else ""))],
        ]
        return big_table(rows, font="135%")

    def describe(self):
        """(case, {}, parameters and map, the sweep as a long table) for the export bar."""
        spec = self.spec
        params = {**self.base.as_dict(), "map": self.choice.value, "sweep_case": spec.case,
                  "variant": spec.variant, "quantity": spec.quantity,
                  "x": f"{spec.x[0]} {spec.x[1]:g}..{spec.x[2]:g}", "y": f"{spec.y[0]} {spec.y[1]:g}..{spec.y[2]:g}",
                  "points": self.n}
        if spec.case == "liftoff":
            params["drive"] = spec.drive
        return f"map_{self.choice.value}", {}, params, self.sweep.frame()
