r"""A crane's dynamic factor beside the codes': the standards' case simulated (notebook 10, ``assess``).

The standards' hoisting factor is made for a load lifted off the ground. For a crane
(:class:`~crane.analysis.crane_design.Design`) this module

- finds the EN 13001-2 hoisting class from the crane's characteristic deflection
  :math:`\delta = m_2 g (1/c_1 + 1/c_{ue})` (:func:`crane.analysis.factor.characteristic_deflection`,
  :func:`crane.analysis.standards.hoisting_class_from_deflection`);
- takes the characteristic hoisting speed of its drive class (HD1: full speed; HD2/HD3:
  creep speed; HD4: half speed; HD5: zero; :func:`crane.analysis.standards.characteristic_hoisting_speed`)
  and gives :math:`\varphi_2 = \varphi_{2,min} + \beta_2 v_h` for that class, beside the other
  codes the workbook has (FEM 1.001 bridge cranes, CMAA 70, DIN 15018-1 in the class of the
  same number, at the rated speed; they have no drive-class rule);
- simulates the lift-off at :math:`v_h` (rope-loaded kinematics, the girder carries the rope,
  the drum at speed from t = 0: :mod:`crane.physics.liftoff`) and gives the girder's and the
  rope's factors, and the same over a range of speeds (:func:`factors_over_speed`).

At :math:`v_h = 0` (HD5) the speed-driven model has no dynamic part; it is run at the smallest
speed of its range (1 mm/s) and says so. The codes' coefficients are secondary transcriptions
(:mod:`crane.analysis.standards`).
"""
import math

import numpy as np
import pandas as pd

from crane.analysis import standards as st
from crane.analysis.factor import characteristic_deflection, liftoff_jerk_speed
from crane.numerics.solvers import solve
from crane.numerics.sweeps import sweep
from crane.params.parameters import RANGES
from crane.physics.beam import BeamGirder

#: The smallest speed the model is run at [m/s] (its range of v_diz).
MIN_SPEED = RANGES["v_diz"][0]
#: Modes of the beam girder beside the three-mass model (the deflection under the trolley of 4 and 8
#: modes agree within 5e-4 for the presets; the bending moment needs more, see notebook 09).
BEAM_MODES = 8
#: The DIN 15018-1 class set beside EN 13001-2's HCn: Hn (an assumption: the EN classes took over DIN's).
DIN_CLASS = {"HC1": "H1", "HC2": "H2", "HC3": "H3", "HC4": "H4"}


def liftoff_window(params, speed):
    """Length of a lift-off run [s] at drum speed ``speed`` [m/s]: 1.25 δ/v + 2 s.

    The drum must take up the girder's and the rope's stretch δ (:func:`characteristic_deflection`)
    before the load leaves the ground, t ≈ δ/v; the peak follows within a period of the slower
    mode, and 2 s hold it for any crane of the presets. Capped at 120 s.
    """
    return float(min(1.25 * characteristic_deflection(params) / speed + 2.0, 120.0))


def liftoff_factors(params, speed):
    """The model's girder and rope factors of a speed-driven lift-off at ``speed`` [m/s].

    Returns
    -------
    dict
        ``speed_m_s`` (the speed run), ``psi_girder`` = q1,max/q1st, ``psi_rope`` = S_max/(m2 g),
        ``t_liftoff_s``, ``t_peak_s``, ``status``: ``"ok"``; ``"jerk"`` (b2 v >= m2 g: the rope's
        damper alone jerks the load off at t = 0) or ``"slack"`` (S < 0 after lift-off): outside
        the model, factors NaN.
    """
    v = max(float(speed), MIN_SPEED)
    out = dict(speed_m_s=v, psi_girder=math.nan, psi_rope=math.nan, t_liftoff_s=math.nan, t_peak_s=math.nan)
    if v >= liftoff_jerk_speed(params):
        return {**out, "status": "jerk"}
    q = params.with_values(v_diz=v)
    r = solve(q, "liftoff", liftoff={"drive": "speed"}, t_end=liftoff_window(q, v))
    if np.min(r.rope_force) < 0.0:
        return {**out, "status": "slack"}
    s = r.summary
    return {**out, "psi_girder": s.psi_girder, "psi_rope": s.psi_rope, "t_peak_s": s.t_q1_max_s,
            "t_liftoff_s": s.t_liftoff_s if s.t_liftoff_s is not None else math.nan, "status": "ok"}


def beam_step(beam, modes):
    """Output step [s] of a beam run: a tenth of the period of its highest mode, at most 1 ms.

    .. math:: \\omega_N = \\left(\\frac{N\\pi}{L}\\right)^2 \\sqrt{EI/\\mu}

    (the bare beam's N-th frequency; the trolley only lowers it).
    """
    omega = (modes * math.pi / beam["span"]) ** 2 * math.sqrt(beam["EI"] / beam["mu"])
    return min(1e-3, 2.0 * math.pi / omega / 10.0)


def beam_liftoff_factors(design, speed, modes=BEAM_MODES):
    """The lift-off of :func:`liftoff_factors` with the girder as a beam of ``modes`` modes, trolley at midspan.

    The beam is :class:`crane.physics.beam.BeamGirder` with the crane's span, EI, μ and trolley
    (:func:`crane.analysis.crane_design.beam_inputs`) and the crane's own damping ratio
    ζ = b1/(2√(c1 m1)).

    Returns
    -------
    dict
        ``modes``, ``a_over_L``, ``speed_m_s``, ``psi_girder`` (the deflection under the trolley),
        ``psi_rope``, ``frequencies_hz`` (the lowest three nonzero), ``status``. The bending moment's
        factor is left out: its modal sum converges as n⁻² and is not converged at a few modes (notebook 09).
    """
    p = design.params
    v = max(float(speed), MIN_SPEED)
    out = dict(modes=int(modes), a_over_L=0.5, speed_m_s=v, psi_girder=math.nan, psi_rope=math.nan,
               frequencies_hz=[])
    if v >= liftoff_jerk_speed(p):
        return {**out, "status": "jerk"}
    q = p.with_values(v_diz=v)
    girder = BeamGirder(**design.beam, modes=modes)
    r = solve(q, "liftoff", liftoff={"drive": "speed"}, girder=girder, t_end=liftoff_window(q, v),
              dt=beam_step(design.beam, modes))
    if np.min(r.rope_force) < 0.0:
        return {**out, "status": "slack"}
    s = r.summary
    return {**out, "psi_girder": s.psi_girder, "psi_rope": s.psi_rope, "frequencies_hz": [f for f in s.frequencies_hz if f > 1e-6][:3],
            "status": "ok"}


def code_factors(design, rows=None):
    """φ2 of EN 13001-2 for the crane's class and drive class, and the other codes' factors.

    Returns
    -------
    dict
        Code -> ``{"class", "factor", "speed_m_s", "formula", "source"}``: EN 13001-2 at the
        characteristic speed of the drive class; FEM 1.001 (bridge crane), CMAA 70 and
        DIN 15018-1 (class :data:`DIN_CLASS` of the EN class) at the rated speed.
    """
    rows = st.load_standards() if rows is None else rows
    p = design.params
    hc = st.hoisting_class_from_deflection(characteristic_deflection(p), rows=rows)
    table = st.dynamic_factors(p.v_diz, drive_class=design.drive_class, creep_speed=design.creep_speed, rows=rows)
    v_h = float(st.characteristic_hoisting_speed(p.v_diz, design.drive_class, design.creep_speed))
    out = {}
    for code, cls, speed in ((st.EN_13001, hc, v_h), (st.FEM_1001, "bridge", p.v_diz), (st.CMAA_70, "A-F", p.v_diz),
                             (st.DIN_15018, DIN_CLASS[hc], p.v_diz)):
        row = table[(table["code"] == code) & (table["class"] == cls)].iloc[0]
        out[code] = {"class": cls, "factor": float(row["factor"]), "speed_m_s": speed, "formula": row["formula"],
                     "source": row["source"]}
    return out


def assess(design, rows=None, modes=BEAM_MODES):
    """Everything ``python -m crane assess`` prints for one crane (SI; JSON-ready but for NaN).

    Returns
    -------
    dict
        ``name``, ``description``, ``parameters`` (the model's fields, SI), ``derived`` (rows of
        the derivation), ``deflection_m`` (characteristic δ), ``deflection_girder_m`` (under load and
        trolley), ``span_m``, ``span_over_deflection``, ``deflection_limits``, ``stress_static_Pa``,
        ``stress_limit_Pa``, ``hoisting_class`` (class, rule, source), ``drive_class``,
        ``speed_m_s``, ``creep_speed_m_s``, ``v_h_m_s``, ``phi2`` (:func:`code_factors`), ``model``
        (:func:`liftoff_factors` at v_h: ``psi_girder``, ``psi_rope``, the speed used), ``model_beam``
        (:func:`beam_liftoff_factors` at v_h with ``modes`` modes), ``girder_model`` and ``beam``
        (:func:`crane.analysis.crane_design.beam_inputs`).
    """
    rows = st.load_standards() if rows is None else rows
    p = design.params
    delta = characteristic_deflection(p)
    hc = st.hoisting_class_from_deflection(delta, rows=rows)
    v_h = float(st.characteristic_hoisting_speed(p.v_diz, design.drive_class, design.creep_speed))
    model = liftoff_factors(p, v_h)
    model = {"case": "liftoff", "drive": "speed", "kinematics": "rope-loaded", **model}
    if v_h < MIN_SPEED:
        model["note"] = f"v_h = 0 ({design.drive_class}); the model is run at its smallest speed, {MIN_SPEED:g} m/s"
    return {
        "name": design.name, "description": design.description,
        "parameters": p.as_dict(),
        "derived": [{"symbol": r.symbol, "value": None if math.isnan(r.value) else r.value, "unit": r.unit,
                     "formula": r.formula, "source": r.source} for r in design.rows],
        "deflection_m": delta,
        "deflection_girder_m": design.deflection_girder,
        "span_m": design.span,
        "span_over_deflection": None if design.span is None else design.span_over_deflection,
        "deflection_limits": [{"limit": name, "L_over_delta": need, "met": met}
                              for name, need, met in design.deflection_limits()] if design.span else [],
        "stress_static_Pa": design.stress_static, "stress_limit_Pa": design.stress_limit,
        "hoisting_class": {"class": hc, "rule": "EN 13001-2 class from the characteristic deflection δ = m2 g "
                           "(1/c1 + 1/c_ue): HC4 below 0.15 m, HC3 to 0.3 m, HC2 to 0.8 m, HC1 above",
                           "source": "crane.analysis.standards.hoisting_class_from_deflection (secondary "
                           "transcription, not checked against the standard text)"},
        "drive_class": design.drive_class, "speed_m_s": p.v_diz, "creep_speed_m_s": design.creep_speed,
        "v_h_m_s": v_h,
        "phi2": code_factors(design, rows),
        "model": model,
        "model_beam": beam_liftoff_factors(design, v_h, modes),
        "girder_model": f"three-mass (eqs. 1 and 2) in 'model'; a beam of {modes} modes, trolley at midspan, "
                        "in 'model_beam'",
        "beam": design.beam,
    }


def speed_grid(design, points=36):
    """Speeds [m/s] for :func:`factors_over_speed`: 0.01 m/s to 1.5 × the rated speed (at least 0.3 m/s)."""
    top = max(1.5 * design.params.v_diz, 0.3)
    return np.round(np.linspace(0.01, top, points), 6)


def factors_over_speed(design, speeds=None, rows=None):
    """The model's lift-off factors and the codes' over the speed of the lift-off [m/s].

    Parameters
    ----------
    design : Design
    speeds : array_like, optional
        Drum speeds at lift-off = characteristic hoisting speeds v_h [m/s]; default :func:`speed_grid`.

    Returns
    -------
    pandas.DataFrame
        Index ``v_h_m_s``; ``model_psi_girder``, ``model_psi_rope`` (speed-driven lift-off, one
        sweep; NaN outside the model), ``EN 13001-2 <class>`` (φ2,min + β2 v_h of the crane's
        class, φ2,min of its drive class) and the EN classes HC1-HC4 under HD1 for reference.
    """
    rows = st.load_standards() if rows is None else rows
    p = design.params
    v = speed_grid(design) if speeds is None else np.asarray(speeds, dtype=float)
    s = sweep(p, "liftoff", drive="speed", speed=v, rope_length=[p.l], t_end=liftoff_window(p, float(v.min())))
    ok = np.isfinite(s.psi_girder[:, 0]) & ~s.rope_slack[:, 0]
    frame = pd.DataFrame({"model_psi_girder": np.where(ok, s.psi_girder[:, 0], np.nan),
                          "model_psi_rope": np.where(ok, s.psi_rope[:, 0], np.nan)},
                         index=pd.Index(v, name="v_h_m_s"))
    hc = st.hoisting_class_from_deflection(characteristic_deflection(p), rows=rows)
    low = design.drive_class in st.LOW_MIN_DRIVE_CLASSES
    for row in (r for r in rows if r.code == st.EN_13001):
        phi2_min = row.intercept_hd3_hd5 if low and row.cls == hc else row.intercept
        frame[f"{st.EN_13001} {row.cls}"] = phi2_min + row.slope * v
    return frame


def summary_table(designs, rows=None):
    """One row per crane: derived parameters, class, the codes' φ2 and the model's factors (the closing table).

    Parameters
    ----------
    designs : dict
        One-word name -> Design.

    Returns
    -------
    pandas.DataFrame
    """
    rows = st.load_standards() if rows is None else rows
    out = []
    for key, d in designs.items():
        a = assess(d, rows)
        p, codes, m = d.params, a["phi2"], a["model"]
        out.append({
            "crane": key, "m1 [kg]": p.m1, "c1 [kN/mm]": p.c1 * 1e-6, "b1 [kN s/m]": p.b1 * 1e-3,
            "c_ue [kN/mm]": p.c_ue * 1e-6, "m2 [kg]": p.m2, "L/δ": a["span_over_deflection"],
            "δ [mm]": a["deflection_m"] * 1e3, "class": a["hoisting_class"]["class"], "drive": d.drive_class,
            "v_h [m/s]": a["v_h_m_s"],
            "EN φ2": codes[st.EN_13001]["factor"], "FEM ψ": codes[st.FEM_1001]["factor"],
            "CMAA 1+HLF": codes[st.CMAA_70]["factor"],
            f"DIN ψ": codes[st.DIN_15018]["factor"],
            "model ψ girder": m["psi_girder"], "model ψ rope": m["psi_rope"],
        })
    return pd.DataFrame(out)
