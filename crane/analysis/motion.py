"""The hoist starting (lifting) and braking (lowering): what notebooks 06 and 07 compute.

- RK4 beside the exact solution: :func:`rk4_versus_exact`, :func:`convergence`,
  :func:`observed_order` (the stability limit itself: :mod:`crane.numerics.rk4_stability`).
- The girder stress of a peak, calibrated on the paper's σ_u
  (:func:`girder_stress`), the masses behind the drum stop
  (:func:`braking_masses`) and the own-weight hypothesis (:func:`own_weight_offset`).
- The floor under a lowering load: :func:`ground_clearance`,
  :func:`ground_advice`, :func:`braking_height`; under a load about to be
  lifted: :func:`lifting_clearance`.

No plotting here; the explorers are in :mod:`crane.notebook.motion`.
"""
from functools import lru_cache
import itertools
import math

import numpy as np

from crane.analysis.stress import SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER, stress
from crane.numerics.solvers import default_t_end, solve
from crane.params.parameters import RANGES, SLIDERS, CraneParameters, crane_sliders
from crane.params.sliders import SLIDER_REGISTRY

#: RK4 comparison window [s]: short, so that a step of 0.1 ms stays under ~60 ms.
RK4_WINDOW_S = 0.3

#: Step sizes [ms] of the precomputed convergence curve (multiples of the
#: slider's 0.1 ms step, denser near the stability limit).
RK4_STEPS_MS = (0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0,
                10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 15.5, 16.0, 16.5, 17.0, 17.5, 18.0, 18.5,
                19.0, 19.5, 20.0)


# -- RK4 against the exact solution ----------------------------------------------

def rk4_versus_exact(params, h, case="lifting", variant="paper", window=RK4_WINDOW_S):
    """RK4 with step h and the exact solution on the same grid 0, h, ..., ≈window.

    Overflow in an unstable run is not an error here: it is silenced and the
    samples from the first non-finite one on are returned as NaN.

    Parameters
    ----------
    params : CraneParameters
    h : float
        RK4 step (= output step) [s].
    case, variant : str
    window : float
        End of the comparison [s].

    Returns
    -------
    (rk4, exact, error) : (Result, Result, float)
        ``error`` = max |q1,RK4 − q1,exact| over the window [m] (``inf`` if
        RK4 overflowed).
    """
    # the demonstration of an unstable step: solve where solve() would refuse h (allow_coarse)
    exact = solve(params, case, variant=variant, method="exact", t_end=window, dt=h, allow_coarse=True)
    with np.errstate(over="ignore", invalid="ignore"):
        rk4 = solve(params, case, variant=variant, method="rk4", t_end=window, dt=h, allow_coarse=True)
        diff = np.abs(rk4.x[0] - exact.x[0])
    if not np.all(np.isfinite(rk4.x)):
        bad = np.flatnonzero(~np.all(np.isfinite(rk4.x), axis=0))[0]
        rk4.x[:, bad:] = np.nan
        return rk4, exact, math.inf
    return rk4, exact, float(np.max(diff))


def convergence(params, steps_ms=RK4_STEPS_MS, case="lifting", variant="paper", window=RK4_WINDOW_S):
    """RK4's error max |Δq1| [m] for each step of ``steps_ms`` [ms]; returns (h [s], error [m])."""
    h = np.asarray(steps_ms, dtype=float) * 1e-3
    errors = np.array([rk4_versus_exact(params, hi, case, variant, window)[2] for hi in h])
    return h, errors


def observed_order(h, error):
    """Slope of log(error) over log(h) by least squares [-] (4 for RK4)."""
    return float(np.polyfit(np.log(h), np.log(error), 1)[0])


# -- stress, drum stop, own weight -------------------------------------------------

@lru_cache(maxsize=None)
def _reference_peak(params):
    return solve(params, "lifting").summary.q1_max_m


@lru_cache(maxsize=1)
def _table1():
    return CraneParameters.from_table1()


def lifting_reference_peak(params=None):
    """The Table-1 lifting peak q1,max [m] of the paper's model (1.911 mm).

    It is where the stress scale is calibrated on the paper's σ_u = 80.64 MPa.
    """
    return _reference_peak(params or _table1())


def girder_stress(q1_max, params_ref=None):
    """Stress σ [Pa] at a peak deflection q1_max [m], calibrated on σ_u = 80.64 MPa.

    σ = σ_u · q1_max / q1_max,ref with the Table-1 lifting peak as reference
    (:func:`crane.analysis.stress.stress`). Stress per deflection is a property of the
    girder, so one calibration serves every slider setting and both cases.
    Like q1, σ is measured from the girder already deflected by its own weight.
    """
    return float(stress(q1_max, lifting_reference_peak(params_ref)))


def braking_masses(params):
    """Masses [kg] behind the drum stop: the model's m2 + m3 and eq. (9)'s m2 + J_k."""
    return {"model": params.m2 + params.m3_braking, "brake_rule": params.m2 + params.brake_inertia}


def own_weight_offset(q1_lifting, q1_braking, sigma_u=SIGMA_LIFTING_PAPER, sigma_k=SIGMA_BRAKING_PAPER):
    """The constant stress σ0 [Pa] that would make σ = σ0 + k·q1 fit both of the paper's stresses.

    A hypothesis, not a finding: the paper does not say whether its σ_u and
    σ_k include a part that does not scale with the model's q1 (the crane's
    own weight, docs/model-notes.md). Solving σ0 + k q1,l = σ_u, σ0 + k q1,b = σ_k
    gives the σ0 and k [Pa/m] such an offset would need.

    Returns
    -------
    (sigma0, k) : tuple of float
        [Pa], [Pa/m]
    """
    k = (sigma_u - sigma_k) / (q1_lifting - q1_braking)
    return sigma_u - k * q1_lifting, k


# -- the floor under a lowering load --------------------------------------------

#: The braking explorer's derived lifting height is rounded up to this step [m].
HEIGHT_ROUNDING_M = 0.5

#: Sliders the derived lifting height must leave room for (all their extremes).
BRAKING_BOX = ("t_k", "rope_length", "load", "speed")

#: The lifting height H the braking explorer offers [m], its range and step: from
#: the longest rope (the load then hangs at the floor) to above the lowest point of
#: the slowest braking run of the other sliders. Not a slider of ``varied()``: H
#: only places the ground under the load (:data:`crane.params.sliders.SLIDER_REGISTRY`).
HEIGHT_SLIDER = SLIDER_REGISTRY["H"]

#: The slider grids :func:`ground_advice` rounds to: the five of ``varied()`` and H (Table 1's;
#: :func:`ground_sliders` gives them for any crane).
GROUND_SLIDERS = {**SLIDERS, "H": HEIGHT_SLIDER}


def ground_sliders(params=None):
    """:data:`GROUND_SLIDERS` for a crane: the five of :func:`crane.params.parameters.crane_sliders`
    and H by the same rule, :meth:`Slider.around` the value H starts at, the crane's
    :func:`braking_height` (Table 1's 13.5 m the reference), from at least the longest rope up.
    Table 1 (or None): :data:`GROUND_SLIDERS` itself.

    Examples
    --------
    >>> ground_sliders(CraneParameters.from_table1()) == GROUND_SLIDERS
    True
    """
    params = params or _table1()
    sliders = crane_sliders(params)
    low, high = RANGES["H"]
    height = HEIGHT_SLIDER.around(braking_height(params), braking_height(_table1()),
                                  max(low, sliders["rope_length"].max), high)
    return {**sliders, "H": height}


def ground_clearance(result):
    r"""How far a lowering run takes the load, and what keeps it above the ground.

    The lifting height H (floor to the rope's upper end, eqs. 18-19) does not
    enter the equations of motion (27); it only shifts the load height
    :math:`y_2 = H - q_1 - (l + q_3) - q_2 - f_{st}`. The load starts at
    :math:`y_2(0) = H - l - f_{st} - q_{1st}` and sinks by
    :math:`d = y_2(0) - y_{2,min}`, nearly all of it the drum's travel
    :math:`q_3 \approx v\,t_{stop}/2` up to the drum stop. With the slider
    rule of eq. (9), :math:`t_{stop} = t_k (m_2 + m_3)/(m_2 + J_k)` does not
    depend on v, so d grows in proportion to :math:`v\,t_k`.

    Parameters
    ----------
    result : Result
        A braking run.

    Returns
    -------
    dict
        ``lowest_m``: :math:`y_{2,min}` [m]; ``start_m``: :math:`y_2(0)` [m];
        ``sink_m``: d [m]; ``H_needed_m``: :math:`H - y_{2,min}`, the
        smallest lifting height for which this very run stays above the
        ground [m] (exact, H moves nothing else); ``t_k_max_s`` and
        ``speed_max_m_s``: the longest braking time [s] and highest speed
        [m/s] that keep the load above the ground at this H, each alone,
        from the proportionality :math:`d \propto v t_k`
        (:math:`t_k\,y_2(0)/d`, an estimate; None if the load starts at or
        below the ground); ``rope_max_m``: the longest rope for which it
        stays above, :math:`l + y_{2,min}` [m] (a shorter rope also
        stretches less; None if <= 0).

    Examples
    --------
    >>> c = ground_clearance(solve(CraneParameters.from_table1().varied(t_k=2.0), "braking"))
    >>> round(c["lowest_m"], 3), round(c["H_needed_m"], 3), round(c["t_k_max_s"], 2)
    (-0.322, 2.322, 1.21)
    """
    p, s = result.params, result.summary
    lowest = float(s.load_height_min_m)
    start = p.H - p.l - p.f_st - p.q1_static
    sink = start - lowest
    can_scale = start > 0 and sink > 0
    rope = p.l + lowest
    return {
        "lowest_m": lowest, "start_m": start, "sink_m": sink, "H_needed_m": p.H - lowest,
        "t_k_max_s": p.t_k * start / sink if can_scale else None,
        "speed_max_m_s": p.v_diz * start / sink if can_scale else None,
        "rope_max_m": rope if rope > 0 else None,
    }


def _on_grid(value, spec, up):
    """``value`` rounded up or down to a slider's grid (min + k*step)."""
    k = (value - spec.min) / spec.step
    k = math.ceil(k - 1e-9) if up else math.floor(k + 1e-9)
    return round(spec.min + k * spec.step, 10)


def ground_advice(result, specs=None):
    """Slider settings, each alone, that keep the load of a braking run above the ground.

    Parameters
    ----------
    result : Result
        A braking run.
    specs : dict, optional
        Slider ranges and steps by name, each with ``min``, ``max`` and
        ``step`` in screen units (default :data:`GROUND_SLIDERS`, the
        workbook's sliders; :data:`crane.notebook.widgets.SLIDERS` has the
        same ranges).

    Returns
    -------
    list of (str, float)
        Empty if the load stays above the ground. Otherwise ``("H", value)``
        first (:func:`ground_clearance`'s ``H_needed_m`` rounded up to the
        slider's step; it may exceed the slider's range, so check), then
        those of ``("t_k", ...)``, ``("speed", ...)``, ``("rope_length", ...)``
        rounded down to their steps that lie within their sliders' ranges, in
        screen units [m], [s], [m/s], [m].
    """
    specs = specs or GROUND_SLIDERS
    c = ground_clearance(result)
    if c["lowest_m"] >= 0:
        return []
    advice = [("H", _on_grid(c["H_needed_m"], specs["H"], up=True))]
    for name, key in (("t_k", "t_k_max_s"), ("speed", "speed_max_m_s"), ("rope_length", "rope_max_m")):
        if c[key] is None:
            continue
        value = _on_grid(c[key], specs[name], up=False)
        if value >= specs[name].min:
            advice.append((name, value))
    return advice


def lifting_clearance(result, specs=None):
    r"""Whether the load of a lifting run hangs above the floor, as the paper's start assumes.

    The paper's lifting case, eqs. (23)-(24), starts with the load hanging at
    rest on the stretched rope. The load hangs at
    :math:`y_2(0) = H - l - f_{st} - q_{1st}` above the floor (eqs. 18-19,
    the static stretches included; H, floor to the rope's upper end, is not a
    slider of the lifting case and stays Table 1's 2 m). A rope as long as H,
    or nearly, puts the load on the floor: it would rest there, and its
    start would be a lift-off from the ground (:mod:`crane.physics.liftoff`,
    notebook 08), not the hanging start the equations describe.

    Parameters
    ----------
    result : Result
        A lifting run.
    specs : dict, optional
        Slider ranges and steps (default :data:`GROUND_SLIDERS`).

    Returns
    -------
    dict
        ``start_m``: :math:`y_2(0)` [m]; ``lowest_m``: the lowest load
        height of the run [m] (the girder's overshoot lowers the load a
        little before the drum lifts it); ``hangs``: True if the load stays
        above the floor all the run; ``rope_max_m``: the longest rope that
        lets this load hang free [m],
        :math:`l_{max} = (H - q_{1st})/(1 + f_{st}/l)` (under the slider
        rule the rope's stretch f_st grows in proportion to l, eq. 3);
        ``rope_advice_m``: that length rounded down to the rope slider's
        grid, None if the load hangs or the length is below the slider's
        range.

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> c = lifting_clearance(solve(p.varied(rope_length=2.0), "lifting"))
    >>> round(c["start_m"] * 1e3, 1), c["hangs"], round(c["rope_max_m"], 4), c["rope_advice_m"]
    (-6.5, False, 1.9935, 1.95)
    """
    specs = specs or GROUND_SLIDERS
    p, s = result.params, result.summary
    start = p.H - p.l - p.f_st - p.q1_static
    lowest = float(s.load_height_min_m)
    hangs = start > 0 and lowest > 0
    rope_max = (p.H - p.q1_static) / (1.0 + p.f_st / p.l)
    advice = None
    if not hangs:
        value = _on_grid(rope_max, specs["rope_length"], up=False)
        if value >= specs["rope_length"].min:
            # the grid value must clear the floor itself (strictly below rope_max)
            advice = value if value < rope_max else round(value - specs["rope_length"].step, 10)
    return {"start_m": start, "lowest_m": lowest, "hangs": hangs, "rope_max_m": rope_max,
            "rope_advice_m": advice}


@lru_cache(maxsize=None)
def _braking_height(params, dt):
    sliders = crane_sliders(params)
    specs = [sliders[name] for name in BRAKING_BOX]
    # H only shifts y2 (H - y2,min does not depend on it): any H that takes the longest rope will do
    params = params.with_values(H=max(params.H, sliders["rope_length"].max))
    needed = 0.0
    for corner in itertools.product(*[(spec.min, spec.max) for spec in specs]):
        p = params.varied(**dict(zip(BRAKING_BOX, corner)))
        run = solve(p, "braking", method="exact", t_end=default_t_end(p, "braking"), dt=dt)
        needed = max(needed, ground_clearance(run)["H_needed_m"])
    return needed


def braking_height(params=None, dt=1e-3):
    """The braking explorer's default lifting height H [m]: room for every slider setting.

    The lowest load height over the 16 extremes of the crane's sliders t_k, rope
    length, load and speed (:func:`ground_sliders`) (the load sinks furthest with the longest t_k,
    the highest speed and, as m3 > J_k, the lightest load), turned into the
    H that keeps every one of those runs above the ground
    (:func:`ground_clearance`), rounded up to :data:`HEIGHT_ROUNDING_M`,
    never below ``params.H``. Table 1: 13.5 m (t_k = 5 s, v = 0.5 m/s,
    m2 = 25 kg, l = 2 m: the drum stops after 45.7 s and 11.4 m); Table 1's
    own H = 2 m leaves room only for its own run (t_k = 1 s sinks 0.41 m of
    the 0.5 m below a 1.5 m rope).

    Parameters
    ----------
    params : CraneParameters, optional
        Reference set (default Table 1).
    dt : float
        Output step of the runs [s].
    """
    params = params or _table1()
    needed = _braking_height(params, dt)
    return max(params.H, HEIGHT_ROUNDING_M * math.ceil(needed / HEIGHT_ROUNDING_M - 1e-9))
