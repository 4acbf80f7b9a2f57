"""Every number the notebooks' text quotes, with the computation that gives it.

Read by ``tests/notebooks/test_notebook_claims.py``. ``CLAIMS[nn]`` lists the numbers notebook ``nn`` quotes
in its markdown (readouts quoted in prose, the answers of "Try this", the summaries): each is a
snippet of the cell's text that holds the number as printed, and a function that recomputes it in
the printed unit with the package, with Table 1 (``P``) and the slider rules
(``CraneParameters.varied``), or by hand from the inputs where the text does arithmetic. The number
must agree to the printed digits. ``INPUTS[nn]`` lists what the model is given rather than what it
computes (slider settings a question asks for, assumptions, a code's coefficients), and
``TABLE1_AND_PAPER`` the values of Table 1 and the paper's own numbers, which may appear anywhere.

Solves are cached, so the whole registry is recomputed in seconds.
"""
from dataclasses import dataclass
from functools import lru_cache
import math
from typing import Callable

import numpy as np

from crane.analysis import standards as st
from crane.analysis import factor as fa
from crane.analysis.damping import psi_step_estimate, psi_versus_girder_damping, rope_damping_table
from crane.analysis.forces import (brake_force_for_stop, drive_force_for_speed, drive_parabola_continued, drum_speed_at_T,
                                   girder_equation_check)
from crane.analysis.motion import (braking_height, girder_stress, ground_advice, ground_clearance, lifting_clearance,
                                   own_weight_offset, rk4_versus_exact)
from crane.analysis.stress import (SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER, SIGMA_STANDARDS_PAPER,
                                   paper_stress_comparison)
from crane.analysis.structure import (E_STEEL, ROPE_DIAMETER, SPAN_ASSUMED, frequency_matching_factor,
                                      girder_frequency, inferred_second_moment, mode_frequencies,
                                      rope_modulus_table1, shape_mass_factor, structure_parameters)
from crane.numerics.rk4_stability import max_amplification, stiffest_mode
from crane.numerics.solvers import default_t_end, solve
from crane.params.parameters import SLIDERS, CraneParameters
from crane.physics import decay, formulas
from crane.physics.model import CraneModel, drum_stop_estimate
from crane.physics.liftoff import rope_factor_rigid_girder

P = CraneParameters.from_table1()
MM, KN, MPA = 1e3, 1e-3, 1e-6


@dataclass(frozen=True)
class Claim:
    """A number the text quotes: ``text`` (unique in markdown cell ``cell``) holds it as printed.

    ``compute()`` gives it in the printed unit. ``value`` names the number when ``text`` holds more
    than one. ``op``: ``"="`` (to the printed digits, or within ``tol``), ``"<"``/``">"`` (the
    text says "less than"/"more than"), ``"order"`` (the text gives a power of ten).
    """

    cell: str
    text: str
    compute: Callable[[], float]
    value: str | None = None
    op: str = "="
    tol: float | None = None


@dataclass(frozen=True)
class Input:
    """Numbers the model is given, not computes: every number inside ``text`` of cell ``cell``."""

    cell: str
    text: str
    why: str


@dataclass(frozen=True)
class Size:
    """A claim of size in words ("much smaller", "close to"): ``text`` (unique in markdown cell ``cell``)
    holds the word, ``compute()`` gives the number behind it and ``holds(number)`` says whether the word fits.

    A size word needs an entry here only when its sentence quotes no claimed number itself
    (``tests/notebooks/test_notebook_claims.py``, ``test_size_words_are_backed``).
    """

    cell: str
    text: str
    compute: Callable[[], float]
    holds: Callable[[float], bool]
    why: str


C = Claim

#: Table 1 as printed (and its SI forms the text uses), g, and the paper's own numbers.
TABLE1_AND_PAPER = {
    "75 kg", "250 kg", "4150 kg", "2980 kg", "2 m", "1.5 m", "2.5 kN", "1 kN", "18.90 kN/cm", "6.25 kN/cm",
    "0.12 kNs/cm", "0.12 kN s/cm", "0.0375", "2.53 kN", "1.5 s", "1 s", "0.14 m/s", "0.14", "9.81 m/s",
    "80.64 MPa", "80.64", "60.48 MPa", "60.48", "83.19 MPa", "83.19", "1.15", "3.07 %", "0.493", "4 mm",
}


# -- cached solves -----------------------------------------------------------------------------
@lru_cache(maxsize=None)
def run(case="lifting", variant="paper", drive="speed", **sliders):
    """A solve of Table 1 with the slider values ``sliders`` (slider rules), default run length."""
    q = P.varied(**sliders) if sliders else P
    if case == "liftoff":
        return solve(q, "liftoff", liftoff={"drive": drive})
    return solve(q, case, variant=variant, t_end=default_t_end(q, case))


def lift(**sliders):
    return run("lifting", **sliders).summary


def brake(**sliders):
    return run("braking", **sliders).summary


@lru_cache(maxsize=None)
def comparison():
    return paper_stress_comparison(P)


@lru_cache(maxsize=None)
def numbers():
    return fa.paper_claim_numbers(P)


def value_at(result, row, t):
    return float(np.interp(t, result.t, result.x[row]))


def load_rise_mm(t_end):
    """How far the load rises [mm] from t = 0 to t_end at the start of lifting (down is q1 + q2 - q3, eq. 12)."""
    r = run("lifting")
    m = r.t <= t_end + 1e-12
    down = (r.x[0] - r.x[0][0]) + r.x[1] - r.x[2]
    return float(-down[m][-1]) * MM


def girder_swing_mm(t_end):
    """The girder's largest excursion beyond q1st [mm] between t = 0 and t_end at the start of lifting."""
    r = run("lifting")
    m = r.t <= t_end + 1e-12
    return float(np.max(r.x[0][m]) - r.x[0][0]) * MM


def zeta1(p=P):
    return float(formulas.damping_ratio(p.b1, p.m1, p.c1))


def overshoot(p=P):
    z = zeta1(p)
    return 1.0 + math.exp(-math.pi * z / math.sqrt(1.0 - z * z))


# -- 01: the mass explorer's runs ----------------------------------------------------------------
def mass_set(m_nk=round(75.0 / 0.493, 2), m_kol=0.0, factor=0.493, rule="b1"):
    """The mass explorer's parameter set (crane.notebook.structure.MassReductionExplorer)."""
    m1 = float(formulas.reduced_girder_mass(m_nk, m_kol, factor))
    delta = float(formulas.log_decrement(P.b1, P.m1, P.c1))
    b1 = P.b1 if rule == "b1" else float(formulas.girder_damping(m1, P.c1, delta))
    return P.with_values(m1=m1, b1=b1)


@lru_cache(maxsize=None)
def mass_run(**kw):
    return solve(mass_set(**kw), "lifting", t_end=0.5, dt=5e-4).summary


def f1(p):
    return float(girder_frequency(p.c1, p.m1))


# -- 02: the stiffness explorer's sets ------------------------------------------------------------
I_REF = inferred_second_moment(P.c1, E_STEEL, SPAN_ASSUMED)


def stiff_set(L=SPAN_ASSUMED, I=I_REF, d=ROPE_DIAMETER, l=1.5):
    return structure_parameters(P, L, I, d, l)


def modes(p, case="lifting"):
    return {k: f for k, (f, _) in mode_frequencies(p, case).items()}


def rope_length_for_rope_mode(f_hz, d):
    """Rope length [m] whose rope mode (lifting) rings at f_hz with a rope of diameter d."""
    m_r = P.m2 * P.m3_lifting / (P.m2 + P.m3_lifting)
    c = (2 * math.pi * f_hz) ** 2 * m_r
    return rope_modulus_table1(P) * math.pi * d**2 / 4 / c


CLAIMS = {}
INPUTS = {}

# ==== 00 · Overview ============================================================================
CLAIMS["00"] = [
    C("nb00-04", r"$\sigma_u$ is 3.07 % below it", lambda: 100 * (1 - SIGMA_LIFTING_PAPER / SIGMA_STANDARDS_PAPER)),
    C("nb00-04", "3.16 % above", lambda: 100 * (SIGMA_STANDARDS_PAPER / SIGMA_LIFTING_PAPER - 1)),
    C("nb00-07", "not: 1.42 against", lambda: comparison()["ratio_model"]),
    C("nb00-07", "against 1.33, 7", lambda: comparison()["ratio_paper"]),
    C("nb00-07", "7 % apart", lambda: 100 * (comparison()["ratio_model"] / comparison()["ratio_paper"] - 1)),
    C("nb00-08", r"factor is $\psi = 1.473$", lambda: lift().psi_girder),
    C("nb00-08", r"That gives $\psi \approx 1.04$", lambda: lift(variant="rope-loaded").psi_girder),
    C("nb00-14", r"9.81\ \mathrm{m/s^2} = 2452.5$ N", lambda: P.Q, value="2452.5"),
    C("nb00-14", "an unbalanced 47.5 N", lambda: 2500 - P.Q),
    C("nb00-14", "$Q = m_2 g = 2452.5$ N everywhere", lambda: P.Q),
    C("nb00-16", r"$Q = m_2 g = 2452.5$ N", lambda: P.Q),
    C("nb00-17", r"$\delta = 3.17$ means", lambda: formulas.log_decrement(P.b1, P.m1, P.c1)),
    C("nb00-17", r"$\zeta \approx 0.5$", zeta1),
    C("nb00-18", "about 0.1 m in this second", lambda: value_at(run("lifting"), 2, 1.0)),
    C("nb00-21", "within about 0.02 s", lambda: lift().t_q1_max_s),
    C("nb00-21", "by less than 2 %", lambda: 100 * (2500 - P.Q) / P.Q, op="<"),
    C("nb00-21", "$2500 - 2452.5 = 47.5$ N", lambda: P.Q, value="2452.5"),
    C("nb00-21", "= 47.5$ N", lambda: 2500 - P.Q),
    C("nb00-21", r"$\psi = 1.47$", lambda: lift().psi_girder),
    C("nb00-21", "And the 1.47 itself", lambda: lift().psi_girder),
    C("nb00-21", "by 0.16 mm in the first", lambda: load_rise_mm(0.05)),
    C("nb00-21", "girder swings 0.61 mm", lambda: girder_swing_mm(0.05)),
    C("nb00-21", "03_damping.ipynb)), 11 to 63 times", lambda: zeta1() / decay.damping_ratio_from_decrement(0.3), value="11"),
    C("nb00-21", "11 to 63 times the typical", lambda: zeta1() / decay.damping_ratio_from_decrement(0.05), value="63"),
    C("nb00-21", "be 17 times the load", lambda: P.m3_lifting / P.m2),
    C("nb00-22", "$Q = m_2 g = 2452.5$ N.", lambda: P.Q),
]
INPUTS["00"] = [
    Input("nb00-12", "1 kN/cm = 10⁵ N/m", "a unit conversion"),
    Input("nb00-16", r"$2 m_1 \dot q_1 \dot q_2$ | $2 m_2 \dot q_1 \dot q_2$", "terms of eq. (13)"),
    Input("nb00-21", "through the first 0.05 s", "the question's window"),
    Input("nb00-21", "mm in the first 0.05 s", "the question's window"),
    Input("nb00-22", r"$m_1 = 0.493\,m_{nk}", "eq. (1)"),
    "2500 N",
]

# ==== 01 · Mass reduction ======================================================================
CLAIMS["01"] = [
    C("nb01-02", r"= 17/35 = 0.4857$", lambda: formulas.mass_reduction_factor("static")),
    C("nb01-02", r"= 0.4928\,m_{nk}", frequency_matching_factor),
    C("nb01-02", "differ by less than 3 %", lambda: 100 * (0.5 / (17 / 35) - 1), op="<"),
    C("nb01-07", "$m_{nk} = 152$ kg", lambda: P.m1 / 0.493),
    C("nb01-07", "already weighs 150 kg", lambda: 30 * 5.0),
    C("nb01-07", r"/2\pi = 25.3$ Hz", lambda: f1(P)),
    C("nb01-07", "$m_{nk} = 152.13$ kg", lambda: P.m1 / 0.493),
    C("nb01-08", r"Table 1's $\delta = 3.17$", lambda: formulas.log_decrement(P.b1, P.m1, P.c1)),
    C("nb01-08", "Table 1's 0.50", zeta1),
    C("nb01-08", r"why $\delta = 3.17$ means", lambda: formulas.log_decrement(P.b1, P.m1, P.c1)),
    C("nb01-08", r"$\zeta \approx 0.5$", zeta1),
    C("nb01-10", "so that $m_1 = 300$ kg", lambda: mass_set(m_kol=225.0).m1),
    C("nb01-10", "from 25.27 Hz", lambda: f1(mass_set())),
    C("nb01-10", "to 12.63 Hz", lambda: f1(mass_set(m_kol=225.0))),
    C("nb01-10", "(0.50 to", lambda: zeta1(mass_set())),
    C("nb01-10", "to 0.25)", lambda: zeta1(mass_set(m_kol=225.0))),
    C("nb01-10", r"$\psi$ rises from 1.473", lambda: mass_run().psi_girder),
    C("nb01-10", "about 1.59,", lambda: mass_run(m_kol=225.0).psi_girder),
    C("nb01-10", "(0.041 s instead of 0.023 s).", lambda: mass_run(m_kol=225.0).t_q1_max_s, value="0.041"),
    C("nb01-10", "instead of 0.023 s).", lambda: mass_run().t_q1_max_s),
    C("nb01-10", "rise (0.046 s instead", lambda: mass_run(m_kol=225.0, rule="delta").t_q1_max_s),
    C("nb01-10", "instead of 0.023 s to the peak", lambda: mass_run().t_q1_max_s),
    C("nb01-10", "By 0.0001:", lambda: mass_run().psi_girder - mass_run(m_kol=225.0, rule="delta").psi_girder),
    C("nb01-10", r"$\zeta$ stays at 0.50.", lambda: zeta1(mass_set(m_kol=225.0, rule="delta"))),
    C("nb01-10", r"$\psi = 1.4728$", lambda: mass_run(m_kol=225.0, rule="delta").psi_girder),
    C("nb01-10", "against 1.4729.", lambda: mass_run().psi_girder),
    C("nb01-10", "$m_1 = 73.9$ kg", lambda: mass_set(factor=17 / 35).m1),
    C("nb01-10", "$f_1 = 25.45$ Hz", lambda: f1(mass_set(factor=17 / 35))),
    C("nb01-10", "gives 76.1 kg", lambda: mass_set(factor=0.5).m1),
    C("nb01-10", "and 25.09 Hz", lambda: f1(mass_set(factor=0.5))),
    C("nb01-10", "gives 74.96 kg", lambda: mass_set(factor=frequency_matching_factor()).m1),
    C("nb01-10", "75 kg to 0.05 %", value="0.05", compute=lambda: 100 * abs(mass_set(factor=frequency_matching_factor()).m1 / P.m1 - 1)),
    C("nb01-10", "less than 1 % in frequency",
      lambda: 100 * max(abs(f1(mass_set(factor=k)) / f1(P) - 1) for k in (17 / 35, 0.5, 48 / math.pi**4)), op="<"),
    C("nb01-10", "$m_1 = 793$ kg", lambda: mass_set(m_nk=1000.0, m_kol=300.0).m1),
    C("nb01-10", "$f_1 = 7.77$ Hz", lambda: f1(mass_set(m_nk=1000.0, m_kol=300.0))),
    C("nb01-10", r"$\zeta = 0.155$", lambda: zeta1(mass_set(m_nk=1000.0, m_kol=300.0))),
    C("nb01-10", r"$\psi \approx 1.66$", lambda: mass_run(m_nk=1000.0, m_kol=300.0).psi_girder),
    C("nb01-10", r"$\zeta$ falls to 0.155 only", lambda: zeta1(mass_set(m_nk=1000.0, m_kol=300.0))),
    C("nb01-10", "of 0.008–", lambda: decay.damping_ratio_from_decrement(0.05)),
    C("nb01-10", "–0.05, assumed", lambda: decay.damping_ratio_from_decrement(0.3)),
    C("nb01-10", "= 8/15 = 0.5333$", lambda: shape_mass_factor(lambda xi: 1 - (2 * xi - 1) ** 2)),
    C("nb01-11", r"$48/\pi^4 = 0.4928$", frequency_matching_factor),
    C("nb01-11", "alone weighs 150 kg", lambda: 30 * SPAN_ASSUMED),
]
INPUTS["01"] = [
    Input("nb01-00", r"$$m_1 = 0.493\,m_{nk}", "eq. (1)"),
    Input("nb01-07", "30 kg/m over a span of 5 m", "an example beam"),
    Input("nb01-11", "30 kg/m beam over 5 m", "the example beam of §2"),
    Input("nb01-07", r"$c_1 = 1.89\times10^6$ N/m", "Table 1's c1 in SI"),
    Input("nb01-10", "mass to $m_{kol} = 225$ kg", "the question's setting"),
    Input("nb01-10", "Keep $m_{kol} = 225$ kg", "the question's setting"),
    Input("nb01-10", "With $m_{nk} = 152.13$ kg", "the explorer's default (above)"),
    Input("nb01-10", "$m_{nk} = 1000$ kg and $m_{kol} = 300$ kg", "the question's setting"),
]

# ==== 02 · Stiffness ===========================================================================
CLAIMS["02"] = [
    C("nb02-00", "rigid-body mode at 0 Hz", lambda: modes(P)["rigid"]),
    C("nb02-02", r"$= 1.89\times10^6$ N/m", lambda: P.c1 / 1e6),
    C("nb02-04", r"$10^{1/3} = 2.15$", lambda: 10 ** (1 / 3)),
    C("nb02-06", r"$E_u\kappa = 74.6$ GPa", lambda: rope_modulus_table1(P) / 1e9),
    C("nb02-10", "rope mode (8.28 Hz)", lambda: modes(P, "braking")["rope"]),
    C("nb02-10", "the same 25.27 Hz", lambda: modes(P, "braking")["girder"]),
    C("nb02-12", "to 2.36 kN/cm", lambda: stiff_set(L=10.0).c1 / 1e5),
    C("nb02-12", "by 8 to 10.38 mm", lambda: stiff_set(L=10.0).q1_static * MM, value="10.38"),
    C("nb02-12", r"$\sqrt 8$ to 8.93 Hz", lambda: modes(stiff_set(L=10.0))["girder"]),
    C("nb02-12", "stays at 8.19 Hz", lambda: modes(stiff_set(L=10.0))["rope"]),
    C("nb02-12", "(9.375 to", lambda: stiff_set(l=1.0).c_ue / 1e5),
    C("nb02-12", "to 4.69 kN/cm)", lambda: stiff_set(l=2.0).c_ue / 1e5),
    C("nb02-12", "doubles, 2.616", lambda: stiff_set(l=1.0).f_st * MM),
    C("nb02-12", "to 5.232 mm", lambda: stiff_set(l=2.0).f_st * MM),
    C("nb02-12", "(10.04 to", lambda: modes(stiff_set(l=1.0))["rope"]),
    C("nb02-12", "to 7.10 Hz)", lambda: modes(stiff_set(l=2.0))["rope"]),
    C("nb02-12", "The girder mode stays at 25.27 Hz", lambda: modes(stiff_set(l=2.0))["girder"]),
    C("nb02-12", "rigid-body mode at 0 Hz.", lambda: modes(stiff_set(l=2.0))["rigid"]),
    C("nb02-12", "frequency of Table 1, 25.27 Hz", lambda: f1(P)),
    C("nb02-12", r"(2\pi\cdot 25.27\ \mathrm{Hz})", lambda: f1(P)),
    C("nb02-12", r"= 5.94\times10^6$ N/m",
      lambda: (2 * math.pi * f1(P)) ** 2 * P.m2 * P.m3_lifting / (P.m2 + P.m3_lifting) / 1e6),
    C("nb02-12", "$l = 0.16$ m", lambda: rope_length_for_rope_mode(f1(P), 4e-3)),
    C("nb02-12", "$l = 0.63$ m", lambda: rope_length_for_rope_mode(f1(P), 8e-3)),
    C("nb02-12", r"10^{1/3} = 10.8$ m", lambda: SPAN_ASSUMED * 10 ** (1 / 3)),
    C("nb02-12", "the 2343.75 cm⁴", lambda: I_REF * 1e8),
    C("nb02-12", "mode at 0 Hz, and", lambda: modes(P)["rigid"]),
    C("nb02-12", "a frequency of 0 Hz", lambda: modes(P)["rigid"]),
    C("nb02-13", "$I = 2343.75$ cm⁴", lambda: I_REF * 1e8),
    C("nb02-13", r"$E_u\kappa = 74.6$ GPa", lambda: rope_modulus_table1(P) / 1e9),
    C("nb02-13", "$q_{1st} = 1.298$ mm", lambda: P.q1_static * MM),
    C("nb02-13", "$f_{st} = 3.924$ mm", lambda: P.f_st * MM),
    C("nb02-13", "rigid-body mode at 0 Hz", lambda: modes(P)["rigid"]),
    C("nb02-13", "(8.19 Hz while lifting)", lambda: modes(P)["rope"]),
    C("nb02-13", "mode (25.27 Hz)", lambda: modes(P)["girder"]),
]
INPUTS["02"] = [
    "210 GPa", "5 m", "10 m", "1.0 m", "2.0 m", "8 mm", "2770 cm⁴",
    Input("nb02-04", "(about 0.5 to 0.6, a typical value", "a rope's fill factor, assumed without a source"),
    Input("nb02-04", "IPE 220 beam (220 mm deep)", "the name and depth of a rolled section"),
]

# ==== 03 · Damping =============================================================================
DELTA_EQ4 = float(formulas.log_decrement(P.b1, P.m1, P.c1))     # what eq. (4) assigns to Table 1's b1


def delta_decay(z=None):
    """The decrement a free decay of the girder shows, 2πζ/√(1−ζ²)."""
    return float(decay.decrement_from_damping_ratio(zeta1() if z is None else z))


@lru_cache(maxsize=None)
def psi_for_decrement(delta):
    """Lifting ψ of the paper's model with a girder of logarithmic decrement δ (notebook 03's table)."""
    return float(psi_versus_girder_damping(P, [float(decay.damping_ratio_from_decrement(delta))])[0])


def rope_zeta(case, column="zeta2"):
    return float(rope_damping_table(P, [P.l], case)[column].iloc[0])


def furthest(printed, values):
    """Of several values that one rounded number stands for ("about 20 %" for a range), the one furthest from it."""
    return max(values, key=lambda v: abs(v - printed))


def swing_back():
    """(depth [fraction of x0], time [s]) of Table 1's girder's first swing past rest in its free decay."""
    t = np.arange(0.0, 0.1, 1e-6)
    x = decay.free_decay(t, P.m1, P.b1, P.c1, P.q1_static) / P.q1_static
    i = int(np.argmin(x))
    return float(-x[i]), float(t[i])


def real_girders(f):
    """f(ψ) for the steel girders of notebook 03 (δ = 0.1 and 0.3): the one furthest from ``printed``."""
    return [f(psi_for_decrement(d)) for d in (0.1, 0.3)]


def reading_c_stress(psi):
    """σ [MPa] at girder factor ψ if σ_u = σ_g + ψ σ_Q with notebook 08's reading C."""
    n = numbers()
    sigma_q = n["excess_reading_c"] / (n["psi_lifting"] - 1)
    sigma_g = n["sigma_static_implied"] - sigma_q
    return (sigma_g + psi * sigma_q) * MPA


CLAIMS["03"] = [
    C("3aaeace2", r"$\zeta_1 \approx 0.50$", zeta1),
    C("3aaeace2", r"call it $\delta = 3.17$", lambda: DELTA_EQ4),
    C("3aaeace2", r"shows $\delta = 3.67$", delta_decay),
    C("3aaeace2", "$e^{3.67} \\approx 39$", delta_decay, value="3.67"),
    C("3aaeace2", "\\approx 39$ times", lambda: math.exp(delta_decay()), value="39"),
    C("3aaeace2", "about 16 % too big", lambda: 100 * (1 / math.sqrt(1 - zeta1() ** 2) - 1)),
    C("3aaeace2", "Table 1's 0.504", zeta1),
    C("a9c09f3d", r"With $\zeta = 0.5$ the girder", zeta1),
    C("a9c09f3d", "to −16 % of", lambda: 100 * swing_back()[0], value="16"),
    C("a9c09f3d", "of $x_0$ at 0.023 s", lambda: swing_back()[1]),
    C("a9c09f3d", "the same 16 % overshoot", lambda: 100 * (overshoot() - 1)),
    C("a9c09f3d", "is 1/39 of", lambda: math.exp(delta_decay()), value="39"),
    C("a9c09f3d", "after it 1/1500", lambda: math.exp(2 * delta_decay()), value="1500", tol=50),
    C("a9c09f3d", "about 23 samples a period", lambda: 2 * math.pi / (math.sqrt(P.c1 / P.m1) * math.sqrt(1 - zeta1() ** 2)) / 2e-3),
    C("3279ab5a", r"Is $\zeta = 0.5$ plausible", zeta1),
    C("3279ab5a", r"is $\zeta \approx 0.008$", lambda: decay.damping_ratio_from_decrement(0.05)),
    C("3279ab5a", r"–$0.05$.", lambda: decay.damping_ratio_from_decrement(0.3)),
    C("3279ab5a", "is 11 times the top", lambda: zeta1() / decay.damping_ratio_from_decrement(0.3)),
    C("3279ab5a", "and 63 times its bottom", lambda: zeta1() / decay.damping_ratio_from_decrement(0.05)),
    C("3279ab5a", r"implies $\delta = 3.17$", lambda: DELTA_EQ4),
    C("3279ab5a", r"shows $\delta = 3.67$ (§1)", delta_decay),
    C("3279ab5a", "(the peak at 0.023 s", lambda: lift().t_q1_max_s),
    C("3279ab5a", r"Table 1's girder $\delta = 3.67$ gives", delta_decay),
    C("3279ab5a", r"$\psi \approx 1.473$, what", lambda: float(psi_step_estimate(P, [zeta1()])[0])),
    C("3279ab5a", r"eq. (4)'s $\delta = 3.17$ put", lambda: DELTA_EQ4),
    C("3279ab5a", "would give 1.491", lambda: 1 + P.F_din / P.Q * (1 + math.exp(-DELTA_EQ4 / 2))),
    C("e3fcabba", r"$\psi \approx 1.76$", lambda: psi_for_decrement(0.3)),
    C("e3fcabba", "–$1.80$ instead", lambda: psi_for_decrement(0.1)),
    C("e3fcabba", "instead of 1.473", lambda: lift().psi_girder),
    C("e3fcabba", "about 20 % larger", lambda: furthest(20, real_girders(lambda x: 100 * (x / lift().psi_girder - 1))),
      tol=2.5),
    C("e3fcabba", "about 60–70 % larger", lambda: 100 * ((psi_for_decrement(0.3) - 1) / (lift().psi_girder - 1) - 1),
      value="60", tol=5),
    C("e3fcabba", "–70 % larger", lambda: 100 * ((psi_for_decrement(0.1) - 1) / (lift().psi_girder - 1) - 1),
      tol=5),
    C("e3fcabba", "$m_r = 235.8$ kg", lambda: P.m2 * P.m3_lifting / (P.m2 + P.m3_lifting)),
    C("e3fcabba", "$230.7$ kg", lambda: P.m2 * P.m3_braking / (P.m2 + P.m3_braking)),
    C("e3fcabba", "0.150 at $l", lambda: rope_zeta("lifting", "zeta2_fixed_support")),
    C("18ba27d4", r"$\zeta_2 = 0.1545$ while lifting", lambda: rope_zeta("lifting")),
    C("18ba27d4", "and $0.1562$ while braking", lambda: rope_zeta("braking")),
    C("18ba27d4", "(0.150 on a fixed", lambda: rope_zeta("braking", "zeta2_fixed_support")),
    C("18ba27d4", "loses about 63 %", lambda: 100 * (1 - math.exp(-delta_decay(rope_zeta("lifting"))))),
    C("18ba27d4", "($e^{-0.98}$ lifting", lambda: delta_decay(rope_zeta("lifting"))),
    C("18ba27d4", "$e^{-0.99}$ braking", lambda: delta_decay(rope_zeta("braking"))),
    C("18ba27d4", "off by 1.2 % here", lambda: 100 * (1 / math.sqrt(1 - rope_zeta("lifting") ** 2) - 1)),
    C("18ba27d4", r"($\delta \approx 0.31$", lambda: delta_decay(0.05)),
    C("18ba27d4", "about +0.1 %", lambda: 100 * (1 / math.sqrt(1 - 0.05**2) - 1)),
    C("18ba27d4", r"= 1.0013$", lambda: 1 / math.sqrt(1 - 0.05**2)),
    C("18ba27d4", "is off by 0.11 % or less", lambda: 100 * (1 / math.sqrt(1 - decay.damping_ratio_from_decrement(0.3) ** 2) - 1)),
    C("18ba27d4", r"for Table 1's $\zeta = 0.5$ it", zeta1),
    C("18ba27d4", "it is 16 % off", lambda: 100 * (1 / math.sqrt(1 - zeta1() ** 2) - 1)),
    C("18ba27d4", r"3. Set $\zeta = 0.02$", lambda: 0.02),
    C("18ba27d4", r"$\delta = 0.126$ and", lambda: delta_decay(0.02)),
    C("18ba27d4", "that is 5.5 periods", lambda: math.log(2) / delta_decay(0.02)),
    C("18ba27d4", r"girder ($\delta = 3.67$) takes", delta_decay),
    C("18ba27d4", "takes 0.19 of a period", lambda: math.log(2) / delta_decay()),
    C("18ba27d4", "80.64 MPa × $\\psi$/1.473", lambda: lift().psi_girder, value="1.473"),
    C("18ba27d4", "gives 96–98 MPa", lambda: SIGMA_LIFTING_PAPER * MPA * psi_for_decrement(0.3) / lift().psi_girder,
      value="96"),
    C("18ba27d4", "–98 MPa, above", lambda: SIGMA_LIFTING_PAPER * MPA * psi_for_decrement(0.1) / lift().psi_girder),
    C("18ba27d4", "MPa the paper's $\\sigma_u$ is 3 %", lambda: 100 * (1 - SIGMA_LIFTING_PAPER / SIGMA_STANDARDS_PAPER), value="3"),
    C("18ba27d4", r"\psi$, about 86 MPa", lambda: furthest(86, real_girders(reading_c_stress))),
    C("18ba27d4", r"With $\zeta = 0.5$, how many", zeta1),
    C("18ba27d4", "is 2.6 % of", lambda: 100 * math.exp(-delta_decay())),
    C("18ba27d4", "the second 0.07 %", lambda: 100 * math.exp(-2 * delta_decay())),
    C("18ba27d4", r"means $\zeta_1 = 0.50$", zeta1),
    C("18ba27d4", r"shows $\delta = 3.67$", delta_decay),
    C("18ba27d4", "not eq. (4)'s 3.17", lambda: DELTA_EQ4),
    C("18ba27d4", "is 16 % too big", lambda: 100 * (1 / math.sqrt(1 - zeta1() ** 2) - 1)),
    C("18ba27d4", r"$\psi$ is 1.76–", lambda: psi_for_decrement(0.3)),
    C("18ba27d4", "–1.80, not", lambda: psi_for_decrement(0.1)),
    C("18ba27d4", "not 1.473.", lambda: lift().psi_girder),
    C("18ba27d4", r"is $\zeta_2 = 0.1545$ (lifting)", lambda: rope_zeta("lifting")),
    C("18ba27d4", "and $0.1562$\n  (braking)", lambda: rope_zeta("braking")),
]
INPUTS["03"] = [
    Input("3aaeace2", "every 0.5 ms", "the explorer's sampling"),
    Input("a9c09f3d", "(2 ms,", "the sampling of the example"),
    Input("3279ab5a", r"$\delta \approx 0.05$–$0.3$, that", "a typical range for steel girders, assumed without a source"),
    Input("3279ab5a", "$T = 1.5$ s)", "Table 1's T"),
    Input("3279ab5a", "decrements of 0.02 (welded) to 0.05 (ordinary bolts)", "EN 1991-1-4, Table F.2, steel bridges"),
    Input("3279ab5a", "uses its 0.05.", "EN 1991-1-4, Table F.2"),
    Input("e3fcabba", r"(the table's $\delta = 0.1$ and $0.3$;", "two values inside the range above"),
    Input("18ba27d4", r"Set $\zeta = 0.05$", "the question's setting"),
    Input("18ba27d4", r"(the table's $\delta = 0.1$ and $0.3$)", "two values inside the typical range"),
    Input("18ba27d4", "noise of 1 %", "the question's setting"),
    Input("18ba27d4", r"periods. With $\zeta = 0.02$,", "the question's setting"),
    Input("18ba27d4", r"assumes $\delta \approx 0.05$–$0.3$, a typical", "the typical range, assumed without a source"),
    Input("18ba27d4", r"With $\delta = 0.1$–$0.3$ the", "two values inside the typical range"),
    "3 %",
]

# ==== 04 · Equations of motion =================================================================
@lru_cache(maxsize=None)
def identity_check(variant, length, case="lifting"):
    """The girder identity explorer's comparison (t_end 2 s, dt 0.5 ms) at one rope length."""
    q = P.varied(rope_length=length)
    if case == "braking":
        return girder_equation_check(q, variant, "braking", t_end=5.5, dt=5e-4)
    return girder_equation_check(q, variant)


LENGTHS_04 = (0.25, 0.5, 1.0, 1.5, 2.0)


def identity_diff_mm(variant):
    return max(identity_check(variant, l)["max_diff"] for l in LENGTHS_04) * MM


CLAIMS["04"] = [
    C("28db6e56", r"lifting factor is $\psi = 1.473$", lambda: lift().psi_girder),
    C("28db6e56", r"$S$: $\psi \approx 1.04$", lambda: lift(variant="rope-loaded").psi_girder),
    C("f38e9585", "by about $10^{-15}$ mm", lambda: identity_check("paper", P.l)["max_diff"] * MM, value="10^{-15}", op="order"),
    C("f38e9585", "i.e. $10^{-18}$ m", lambda: identity_check("paper", P.l)["max_diff"], value="10^{-18}", op="order"),
    C("f38e9585", "differs by 0.60 mm", lambda: identity_check("rope-loaded", P.l)["max_diff"] * MM),
    C("f38e9585", "stops at 5.83 s", lambda: brake().drum_stop_s),
    C("a5ae2df5", "stays at $10^{-15}$ mm at every length", lambda: identity_diff_mm("paper"), value="10^{-15}", op="order"),
    C("a5ae2df5", "goes from 0.590 mm", lambda: identity_check("rope-loaded", 0.25)["max_diff"] * MM),
    C("a5ae2df5", "to 0.604 mm at 2 m", value="0.604", compute=lambda: identity_check("rope-loaded", 2.0)["max_diff"] * MM),
    C("a5ae2df5", "(about 1.04 against", lambda: lift(variant="rope-loaded").psi_girder),
    C("a5ae2df5", "against 1.47)", lambda: lift().psi_girder),
    C("a5ae2df5", r"to about $1.04\,m_2 g$", lambda: lift(variant="rope-loaded").psi_rope),
    C("a5ae2df5", "by about $10^{-15}$ mm", lambda: identity_diff_mm("paper"), value="10^{-15}", op="order"),
    C("a5ae2df5", r"$J_d = 10\,464$ kg", lambda: P.drive_inertia, value=r"10\,464"),
    C("a5ae2df5", "grows by 2.3 %", lambda: 100 * (P.varied(load=500.0).F_din / P.F_din - 1)),
    C("a5ae2df5", "to 1.023 kN;", lambda: P.varied(load=500.0).F_din * KN),
    C("a5ae2df5", "falls from 0.408", lambda: P.F_din / P.Q),
    C("a5ae2df5", "to 0.209, so", lambda: P.varied(load=500.0).F_din / P.varied(load=500.0).Q),
    C("a5ae2df5", r"$\psi$ falls from 1.473", lambda: lift().psi_girder),
    C("a5ae2df5", "to 1.242 (notebook", lambda: lift(load=500.0).psi_girder),
    C("a5ae2df5", "to about $10^{-15}$ of the deflection", lambda: identity_diff_mm("paper") / (lift().q1_max_m * MM),
      value="10^{-15}", op="order"),
]
INPUTS["04"] = [
    Input("a5ae2df5", "from 0.25 m to 2 m", "the slider's range"),
    Input("a5ae2df5", "at 0.25 m to", "the slider's end"),
    Input("a5ae2df5", "the load to 500 kg", "the question's setting"),
]

# ==== 05 · Drive and brake forces ==============================================================
def held_mode(which):
    """(frequency [Hz], damping ratio [-]) of the held phase's girder (slow) or rope (fast) mode."""
    held = [ph for ph in CraneModel(P, "braking").phases() if ph.name == "held"][0]
    ev = sorted((e for e in np.linalg.eigvals(held.A) if e.imag > 0), key=abs)
    e = ev[0] if which == "girder" else ev[1]
    return abs(e) / (2 * math.pi), -e.real / abs(e)


@lru_cache(maxsize=None)
def stop_with_brake_force(F_k):
    return solve(P.with_values(F_k=F_k), "braking").summary.drum_stop_s


CLAIMS["05"] = [
    C("608c257d", "$Q = m_2 g = 2452.5$ N", lambda: P.Q),
    C("c9e19824", "excess is 77.5 N", lambda: P.F_k - P.Q),
    C("c9e19824", "3.2 % of the weight", lambda: 100 * (P.F_k - P.Q) / P.Q),
    C("85f2a7cb", "for 10 714 kg", lambda: P.m2 + P.drive_inertia, value="10 714"),
    C("85f2a7cb", "accelerates 4400 kg", lambda: P.m2 + P.m3_lifting),
    C("85f2a7cb", "eq. (9) for 553.6 kg", lambda: P.m2 + P.brake_inertia),
    C("85f2a7cb", "stops 3230 kg", lambda: P.m2 + P.m3_braking),
    C("85f2a7cb", r"\frac{1000\cdot 1.5}{4400}", lambda: P.m2 + P.m3_lifting, value="4400"),
    C("85f2a7cb", r"= 0.227\ \text{m/s}", lambda: drum_speed_at_T(P)),
    C("85f2a7cb", r"\frac{3230\cdot 0.14}{77.5}", lambda: P.F_k - P.Q, value="77.5"),
    C("85f2a7cb", r"{3230\cdot", lambda: P.m2 + P.m3_braking, value="3230"),
    C("85f2a7cb", r"= 5.83\ \text{s}", lambda: drum_stop_estimate(P)),
    C("32e6d357", "after\n5.83 s", lambda: brake().drum_stop_s),
    C("32e6d357", "in about 1 s", lambda: stop_with_brake_force(brake_force_for_stop(P))),
    C("32e6d357", "is 2904.7 N", lambda: brake_force_for_stop(P)),
    C("06a81eeb", r"\cdot v = 1.62\,v$", lambda: 2 / 3 * (P.m2 + P.drive_inertia) / (P.m2 + P.m3_lifting)),
    C("06a81eeb", r"(m_2+J_k) = 5.83\,t_k$", lambda: (P.m2 + P.m3_braking) / (P.m2 + P.brake_inertia)),
    C("06a81eeb", "needs 5.83 times", lambda: brake().drum_stop_s / P.t_k),
    C("06a81eeb", "(1.62 $v$", lambda: run("lifting", speed=0.28).x[5, -1] / 0.28),
    C("06a81eeb", "5.83 $t_k$)", lambda: run("braking", speed=0.28).summary.drum_stop_s / P.t_k),
    C("06a81eeb", "in its 25 Hz mode", lambda: f1(P)),
    C("06a81eeb", "swings at 3.8 Hz", lambda: held_mode("girder")[0]),
    C("06a81eeb", r"($\zeta = 0.075$ in this mode)", lambda: held_mode("girder")[1]),
    C("06a81eeb", "v/T = 308$ N", lambda: drive_force_for_speed(P.varied(T=3.0))),
    C("06a81eeb", "rule gives 500 N", lambda: P.varied(T=3.0).F_din),
    C("06a81eeb", "= 1675$ N", lambda: drive_parabola_continued(P, 2.0)),
    C("06a81eeb", "N, 778 N less", lambda: P.Q - drive_parabola_continued(P, 2.0)),
    C("06a81eeb", "= 7143$ kg", lambda: 2 / 3 * (P.m2 + P.drive_inertia)),
    C("06a81eeb", "m_2 + J_k = 553.6$ kg", lambda: P.m2 + P.brake_inertia),
    C("06a81eeb", r"$J_d = 10\,464$ kg", lambda: P.drive_inertia, value=r"10\,464"),
    C("06a81eeb", "$J_k = 303.6$ kg", lambda: P.brake_inertia),
    C("06a81eeb", "drum to 0.227 m/s", lambda: run("lifting").x[5, -1]),
    C("06a81eeb", "after 5.83 s, not", lambda: brake().drum_stop_s),
    C("06a81eeb", "$m_2 + m_3 = 3230$ kg while", lambda: P.m2 + P.m3_braking),
    C("06a81eeb", "sized for 553.6 kg", lambda: P.m2 + P.brake_inertia),
    C("06a81eeb", "says: 616 N", lambda: drive_force_for_speed(P)),
    C("06a81eeb", "and 2904.7 N.", lambda: brake_force_for_stop(P)),
]
INPUTS["05"] = [
    Input("608c257d", r"+ 1.1\,\frac{J_1 n_{em}}{9.55\,T}", "eq. (8)"),
    Input("608c257d", r"+ 1.1\,\frac{J_1 n_{em} i_m \eta_m}{9.55\,t_k}", "eq. (9)"),
    Input("85f2a7cb", r"\frac{1000\cdot 1.5}", "Table 1's F_din and T"),
    Input("06a81eeb", "6. Set $T = 3$ s.", "the question's setting"),
    Input("06a81eeb", "at $t = 2$ s with", "the question's time"),
]

# ==== 06 · Lifting start =======================================================================
def stiffest():
    return stiffest_mode(CraneModel(P, "lifting"))


def rk4_error(h):
    return rk4_versus_exact(P, h)[2]


def floor(**sliders):
    return lifting_clearance(run("lifting", **sliders))


def step_psi(p):
    """ψ ≈ 1 + (F_din/Q)(1 + e^(−πζ/√(1−ζ²))), the estimate of notebook 06."""
    return 1 + p.F_din / p.Q * overshoot(p)


CLAIMS["06"] = [
    C("57c4eac4", "after about 0.023 s", lambda: lift().t_q1_max_s),
    C("57c4eac4", r"is $\psi = 1.47$", lambda: lift().psi_girder),
    C("2a7f89ba", "$Q = m_2 g = 2.4525$ kN", lambda: P.Q * KN),
    C("2a7f89ba", "= 158.7$ rad/s", lambda: math.sqrt(P.c1 / P.m1)),
    C("2a7f89ba", "rad/s (25.3 Hz)", lambda: f1(P)),
    C("2a7f89ba", r"\sqrt{c_1 m_1}) = 0.50$", zeta1),
    C("2a7f89ba", "damping, 11 to 63 times", lambda: zeta1() / decay.damping_ratio_from_decrement(0.3), value="11"),
    C("2a7f89ba", "11 to 63 times the typical", lambda: zeta1() / decay.damping_ratio_from_decrement(0.05), value="63"),
    C("2a7f89ba", r"$\psi = 1.76$–", lambda: psi_for_decrement(0.3)),
    C("2a7f89ba", r"–$1.80$).", lambda: psi_for_decrement(0.1)),
    C("2a7f89ba", r"$\pi/\omega_d = 0.023$ s", lambda: fa.lifting_step_estimate(P)["t_peak_s"]),
    C("2a7f89ba", r"\sqrt{1-\zeta^2}} = 1.16$.", overshoot),
    C("2a7f89ba", "only $(0.023/1.5)^2$", lambda: fa.lifting_step_estimate(P)["t_peak_s"], value="0.023"),
    C("2a7f89ba", r"= 1 + 0.408 \times", lambda: P.F_din / P.Q),
    C("2a7f89ba", r"\times 1.160 = 1.473", overshoot, value="1.160"),
    C("2a7f89ba", "= 1.473 .", lambda: step_psi(P)),
    C("2a7f89ba", "lifting peak (1.911 mm)", lambda: lift().q1_max_m * MM),
    C("a0da34f2", "reaches **0.227 m/s**", lambda: value_at(run("lifting"), 5, P.T)),
    C("a0da34f2", "= 1000 N s", lambda: 2 / 3 * P.F_din * P.T),
    C("a0da34f2", "$m_2 + m_3 = 4400$ kg", lambda: P.m2 + P.m3_lifting),
    C("5ec0d495", r"\omega_{max} = 158.7$ rad/s", lambda: stiffest()["omega_max"]),
    C("5ec0d495", r"$h\,\omega_{max} \le 2.785$", lambda: stiffest()["h_real_axis"] * stiffest()["omega_max"]),
    C("5ec0d495", r"$\lambda = -80", lambda: -stiffest()["lam"].real, value="80"),
    C("5ec0d495", r"\pm 137\,i$", lambda: stiffest()["lam"].imag, value="137"),
    C("5ec0d495", r"($\zeta = 0.5$)", zeta1),
    C("5ec0d495", r"$h\,\omega_{max} = 2.62$", lambda: stiffest()["h_limit"] * stiffest()["omega_max"]),
    C("5ec0d495", r"$h \le 16.5$ ms", lambda: stiffest()["h_limit"] * 1e3),
    C("5ec0d495", "not 17.5 ms", lambda: stiffest()["h_real_axis"] * 1e3),
    C("dd7c9bd4", "doubles to 2 kN", lambda: P.varied(T=0.75).F_din * KN),
    C("dd7c9bd4", r"1 + 0.815 \times", lambda: P.varied(T=0.75).F_din / P.Q),
    C("dd7c9bd4", r"\times 1.16 = 1.946$", overshoot, value="1.16"),
    C("dd7c9bd4", r"1.16 = 1.946$", lambda: step_psi(P.varied(T=0.75)), value="1.946"),
    C("dd7c9bd4", "$q_{1,max} = 2.525$ mm", lambda: lift(T=0.75).q1_max_m * MM),
    C("dd7c9bd4", r"mm, $\psi = 1.946$", lambda: lift(T=0.75).psi_girder),
    C("dd7c9bd4", "σ ≈ 106.5 MPa", lambda: girder_stress(lift(T=0.75).q1_max_m) * MPA),
    C("dd7c9bd4", "stays at 0.023 s", lambda: lift(T=0.75).t_q1_max_s),
    C("dd7c9bd4", r"gives $\psi = 1.236$", lambda: lift(T=3.0).psi_girder),
    C("dd7c9bd4", "goes to 18.75 and", lambda: P.varied(rope_length=0.5).c_ue / 1e5),
    C("dd7c9bd4", "and 4.69 kN/cm", lambda: P.varied(rope_length=2.0).c_ue / 1e5),
    C("dd7c9bd4", "force is 2.537 and", lambda: lift(rope_length=0.5).rope_force_max_N * KN),
    C("dd7c9bd4", "   2.548 kN", lambda: lift(rope_length=2.0).rope_force_max_N * KN),
    C("dd7c9bd4", "start 6.5 mm below", lambda: -floor(rope_length=2.0)["start_m"] * MM),
    C("dd7c9bd4", "Up to 1.95 m the load", lambda: floor(rope_length=2.0)["rope_advice_m"]),
    C("dd7c9bd4", "factor: about 1.04", lambda: lift(variant="rope-loaded", rope_length=0.5).psi_girder),
    C("dd7c9bd4", "instead of 1.473 (1.345", lambda: lift().psi_girder, value="1.473"),
    C("dd7c9bd4", "(1.345 mm", lambda: lift(variant="rope-loaded", rope_length=0.5).q1_max_m * MM),
    C("dd7c9bd4", "1.349 mm at 2.0 m", lambda: lift(variant="rope-loaded", rope_length=2.0).q1_max_m * MM, value="1.349"),
    C("dd7c9bd4", "by 0.004 mm over", lambda: (lift(variant="rope-loaded", rope_length=2.0).q1_max_m
                                              - lift(variant="rope-loaded", rope_length=0.5).q1_max_m) * MM),
    C("dd7c9bd4", "$q_{1st} = 2.595$ mm", lambda: P.varied(load=500.0).q1_static * MM),
    C("dd7c9bd4", "grows by 2.3 % only", lambda: 100 * (P.varied(load=500.0).F_din / P.F_din - 1)),
    C("dd7c9bd4", "(1.023 kN:", lambda: P.varied(load=500.0).F_din * KN),
    C("dd7c9bd4", r"$J_d = 10\,464$ kg is", lambda: P.drive_inertia, value=r"10\,464"),
    C("dd7c9bd4", "is 42 times the load", lambda: P.drive_inertia / P.m2),
    C("dd7c9bd4", "falls to 1.242", lambda: lift(load=500.0).psi_girder),
    C("dd7c9bd4", "rises to 3.223 mm", lambda: lift(load=500.0).q1_max_m * MM),
    C("dd7c9bd4", "σ ≈ 136 MPa", lambda: girder_stress(lift(load=500.0).q1_max_m) * MPA),
    C("dd7c9bd4", r"($\psi = 1.946$ in both", lambda: furthest(1.946, [lift(T=0.75).psi_girder, lift(speed=0.28).psi_girder])),
    C("dd7c9bd4", "($|R| = 1.10$)", lambda: max_amplification(CraneModel(P, "lifting"), 0.017)),
    C("dd7c9bd4", r"$h\,\omega_{max} = 2.70 <", lambda: 0.017 * stiffest()["omega_max"]),
    C("dd7c9bd4", "< 2.785$", lambda: stiffest()["h_real_axis"] * stiffest()["omega_max"]),
    C("dd7c9bd4", r"about $2\times10^{-6}$ mm", lambda: rk4_error(1e-3) * MM / 1e-6, value="2"),
    C("dd7c9bd4", "0.5 ms 16 times less", lambda: rk4_error(1e-3) / rk4_error(5e-4), value="16"),
    C("dd7c9bd4", "error is $10^{-6}$ of the 1.911", lambda: rk4_error(1e-3) / lift().q1_max_m, value="10^{-6}", op="order"),
    C("dd7c9bd4", "of the 1.911 mm peak", lambda: lift().q1_max_m * MM),
    C("9e8a9c6c", "on a 25 Hz oscillator", lambda: f1(P)),
    C("9e8a9c6c", r"$\zeta = 0.5$, which", zeta1),
    C("9e8a9c6c", "once, at 0.023 s", lambda: lift().t_q1_max_s),
    C("9e8a9c6c", r"to $\psi = 1.473$", lambda: lift().psi_girder),
    C("9e8a9c6c", "($q_{1,max} = 1.911$ mm", lambda: lift().q1_max_m * MM),
    C("9e8a9c6c", r"gives $\psi \approx 1.04$", lambda: lift(variant="rope-loaded").psi_girder),
    C("9e8a9c6c", "ropes up to 1.95 m", lambda: floor(rope_length=2.0)["rope_advice_m"]),
    C("9e8a9c6c", "$h \\le 16.5$ ms here", lambda: stiffest()["h_limit"] * 1e3),
    C("9e8a9c6c", "the bound 2.785/ω_max", lambda: stiffest()["h_real_axis"] * stiffest()["omega_max"]),
]
INPUTS["06"] = [
    "0.75 s", "3 s", "0.5 m", "2.0 m", "0.28 m/s", "17 ms", "1 ms", "0.5 ms", "0.25 s", "0.3 s",
    Input("dd7c9bd4", "to 500 kg", "the question's setting"),
    Input("2a7f89ba", r"$\delta = 0.1$–$0.3$", "the steel girders of notebook 03"),
    Input("5ec0d495", "range, 0.1–20 ms", "the slider's range"),
]

# ==== 07 · Braking while lowering ==============================================================
H_EXPLORER = 13.5   # the braking explorer's default floor (braking_height(), checked below)


@lru_cache(maxsize=None)
def on_floor(H=H_EXPLORER, **sliders):
    """(ground_clearance, ground_advice) of a braking run with the floor at H."""
    q = P.varied(**sliders).with_values(H=H)
    r = solve(q, "braking", t_end=default_t_end(q, "braking"))
    return ground_clearance(r), dict(ground_advice(r))


def ringdown_shift_um(length):
    """How far the paper's girder curve moves after the stop when the rope length changes [μm]."""
    return float(np.max(np.abs(run("braking").x[0] - run("braking", rope_length=length).x[0]))) * 1e6


def rope_grid():
    """The rope slider's values other than Table 1's."""
    spec = SLIDERS["rope_length"]
    n = round((spec.max - spec.min) / spec.step)
    return [v for v in (round(spec.min + k * spec.step, 10) for k in range(n + 1)) if abs(v - P.l) > 1e-9]


def drum_balance_velocity(after=0.0):
    """max |q̇1 + m2 q̇2/(m2 + m3)| [m/s] while the brake slips, from ``after`` seconds on (the drum-stop balance)."""
    r = run("braking")
    m = (r.t < r.summary.drum_stop_s) & (r.t >= after)
    w = r.x[3] + P.m2 * r.x[4] / (P.m2 + P.m3_braking)
    return float(np.max(np.abs(w[m])))


def first_below_floor(name):
    """The first value of a slider, up from Table 1's on its grid, that takes the load below Table 1's floor."""
    spec = SLIDERS[name]
    k = round((getattr(P, spec.field) - spec.min) / spec.step)
    while True:
        k += 1
        value = round(spec.min + k * spec.step, 10)
        if on_floor(2.0, **{name: value})[0]["lowest_m"] < 0:
            return value


SLOW = dict(t_k=5.0, speed=0.5, load=25.0, rope_length=2.0)
OFFSET = lambda: own_weight_offset(comparison()["q1_max_lifting_m"], comparison()["q1_max_braking_m"])  # noqa: E731

CLAIMS["07"] = [
    C("aa422f4e", r"about $5.8\,t_k$", lambda: brake().drum_stop_s / P.t_k),
    C("e2ae3b6d", "against\n$m_2 g = 2.4525$ kN", lambda: P.Q * KN),
    C("e2ae3b6d", "so **77.5 N**", lambda: P.F_k - P.Q),
    C("e2ae3b6d", "N**, 3.2 % of the weight", lambda: 100 * (P.F_k - P.Q) / P.Q),
    C("e2ae3b6d", "at most 0.0036 m/s", lambda: drum_balance_velocity()),
    C("e2ae3b6d", "m/s, 2.5 % of $v$", lambda: 100 * drum_balance_velocity() / P.v_diz),
    C("e2ae3b6d", "below $10^{-4}$ m/s after", lambda: drum_balance_velocity(0.1), op="<", value="10^{-4}"),
    C("e2ae3b6d", r"= 1 + 0.0316 \times", lambda: (P.F_k - P.Q) / P.Q),
    C("e2ae3b6d", r"\times 1.16 = 1.037", overshoot, value="1.16"),
    C("e2ae3b6d", "= 1.037,", lambda: brake().psi_girder),
    C("e2ae3b6d", "again at $t = 0.023$ s", lambda: brake().t_q1_max_s),
    C("e2ae3b6d", r"\frac{3230 \times", lambda: P.m2 + P.m3_braking, value="3230"),
    C("e2ae3b6d", r"{77.5}\ \text{s}", lambda: P.F_k - P.Q, value="77.5"),
    C("e2ae3b6d", r"= 5.83\ \text{s}.", lambda: drum_stop_estimate(P)),
    C("e2ae3b6d", "$m_2 + J_k = 554$ kg", lambda: P.m2 + P.brake_inertia),
    C("e2ae3b6d", r"= 5.83\,t_k$.", lambda: (P.m2 + P.m3_braking) / (P.m2 + P.brake_inertia)),
    C("e2ae3b6d", "$m_2 + m_3 = 3230$ kg with", lambda: P.m2 + P.m3_braking),
    C("e2ae3b6d", "meant for 554 kg", lambda: P.m2 + P.brake_inertia),
    C("bcba7558", "rings at 25.3 Hz", lambda: modes(P, "braking")["girder"]),
    C("bcba7558", "slows from 25.3 Hz", lambda: modes(P, "braking")["girder"]),
    C("bcba7558", "to 3.8 Hz:", lambda: held_mode("girder")[0]),
    C("bcba7558", "from 8.28 Hz", lambda: modes(P, "braking")["rope"]),
    C("bcba7558", "to 8.37 Hz.", lambda: held_mode("rope")[0]),
    C("bcba7558", "moves by 1 %, from", lambda: 100 * (held_mode("rope")[0] / modes(P, "braking")["rope"] - 1)),
    C("bcba7558", "0.41 m with Table 1", lambda: on_floor(2.0)[0]["sink_m"]),
    C("bcba7558", "leaves 0.49 m under", lambda: on_floor(2.0)[0]["start_m"]),
    C("bcba7558", "not from $t_k = 1.25$ s", lambda: first_below_floor("t_k")),
    C("bcba7558", "$v = 0.17$ m/s or", lambda: first_below_floor("speed")),
    C("bcba7558", "$l = 1.6$ m on", lambda: first_below_floor("rope_length")),
    C("bcba7558", "starts at $H = 13.5$ m", lambda: braking_height(P)),
    C("bcba7558", "sinks 11.43 m", lambda: on_floor(**SLOW)[0]["sink_m"]),
    C("bcba7558", "in the 45.7 s", lambda: run("braking", **SLOW).summary.drum_stop_s),
    C("4acf4896", "at 1.911 mm)", lambda: lift().q1_max_m * MM),
    C("65f9aec6", "is 1.911 mm against", lambda: lift().q1_max_m * MM),
    C("65f9aec6", "against 1.345 mm", lambda: brake().q1_max_m * MM),
    C("65f9aec6", "come at 0.023 s", lambda: furthest(0.023, [lift().t_q1_max_s, brake().t_q1_max_s])),
    C("65f9aec6", "only\n3.7 %", lambda: 100 * (brake().psi_girder - 1)),
    C("65f9aec6", "lifting 47 %", lambda: 100 * (lift().psi_girder - 1)),
    C("65f9aec6", "is **1.421**", lambda: comparison()["ratio_model"]),
    C("65f9aec6", "is **1.333**", lambda: comparison()["ratio_paper"]),
    C("65f9aec6", "at **56.76 MPa**", lambda: comparison()["sigma_braking_model_Pa"] * MPA),
    C("65f9aec6", "6.2 % below", lambda: 100 * (1 - comparison()["sigma_braking_model_Pa"] / SIGMA_BRAKING_PAPER)),
    C("7fe0e11c", "falls to 2.491 kN", lambda: P.varied(t_k=2.0).F_k * KN),
    C("7fe0e11c", "(only 38.8 N above", lambda: P.varied(t_k=2.0).F_k - P.Q),
    C("7fe0e11c", "the peak to 1.321 mm", lambda: brake(t_k=2.0).q1_max_m * MM),
    C("7fe0e11c", r"($\psi = 1.018$)", lambda: brake(t_k=2.0).psi_girder),
    C("7fe0e11c", "   11.67 s", lambda: brake(t_k=2.0).drum_stop_s),
    C("7fe0e11c", r"11.67 s $= 5.83\,t_k$", lambda: brake(t_k=2.0).drum_stop_s / 2.0, value="5.83"),
    C("7fe0e11c", "with Table 1, 0.82 m", lambda: on_floor(t_k=2.0)[0]["sink_m"]),
    C("7fe0e11c", "(from 11.99 m", lambda: on_floor(t_k=2.0)[0]["start_m"]),
    C("7fe0e11c", "to 11.18 m above the explorer's", lambda: on_floor(t_k=2.0)[0]["lowest_m"]),
    C("7fe0e11c", "starts 0.49 m above the floor and", lambda: on_floor(2.0, t_k=2.0)[0]["start_m"]),
    C("7fe0e11c", "and sinks 0.82 m, so", lambda: on_floor(2.0, t_k=2.0)[0]["sink_m"]),
    C("7fe0e11c", "red: **0.322 m", lambda: -on_floor(2.0, t_k=2.0)[0]["lowest_m"]),
    C("7fe0e11c", "at least 2.4 m", lambda: on_floor(2.0, t_k=2.0)[1]["H"]),
    C("7fe0e11c", "needs 2.32 m", lambda: on_floor(2.0, t_k=2.0)[0]["H_needed_m"]),
    C("7fe0e11c", "   1.20 s, or", lambda: on_floor(2.0, t_k=2.0)[1]["t_k"]),
    C("7fe0e11c", "speed to 0.08 m/s", lambda: on_floor(2.0, t_k=2.0)[1]["speed"]),
    C("7fe0e11c", "rope to 1.15 m", lambda: on_floor(2.0, t_k=2.0)[1]["rope_length"]),
    C("7fe0e11c", "starts at 13.5 m", lambda: braking_height(P)),
    C("7fe0e11c", "$F_k = 2.608$ kN", lambda: P.varied(t_k=0.5).F_k * KN),
    C("7fe0e11c", "the peak is 1.393 mm", lambda: brake(t_k=0.5).q1_max_m * MM),
    C("7fe0e11c", r"($\psi = 1.073$", lambda: brake(t_k=0.5).psi_girder),
    C("7fe0e11c", "σ ≈ 58.8 MPa", lambda: girder_stress(brake(t_k=0.5).q1_max_m) * MPA),
    C("7fe0e11c", "stops at 2.92 s", lambda: brake(t_k=0.5).drum_stop_s),
    C("7fe0e11c", "Lifting (1.911 mm)", lambda: lift().q1_max_m * MM),
    C("7fe0e11c", "sinks only 0.20 m", lambda: on_floor(t_k=0.5)[0]["sink_m"]),
    C("7fe0e11c", "m: 0.29 m left", lambda: on_floor(2.0, t_k=0.5)[0]["lowest_m"]),
    C("7fe0e11c", "Still at 5.83 s", lambda: brake(speed=0.28).drum_stop_s),
    C("7fe0e11c", "rises to 1.393 mm", lambda: brake(speed=0.28).q1_max_m * MM),
    C("7fe0e11c", "twice as far, 0.82 m, as", lambda: on_floor(speed=0.28)[0]["sink_m"]),
    C("7fe0e11c", "ends **0.322 m", lambda: -on_floor(2.0, speed=0.28)[0]["lowest_m"]),
    C("7fe0e11c", "starts 0.49 m above it)", lambda: on_floor(2.0, speed=0.28)[0]["start_m"]),
    C("7fe0e11c", "it ends 11.18 m", lambda: on_floor(speed=0.28)[0]["lowest_m"]),
    C("7fe0e11c", "stays at 5.835 s", lambda: brake(rope_length=0.5).drum_stop_s),
    C("7fe0e11c", "rope of 1.6 m or more", lambda: first_below_floor("rope_length")),
    C("7fe0e11c", "at most 1.85 μm over", lambda: max(ringdown_shift_um(l) for l in rope_grid())),
    C("7fe0e11c", "μm over the rope slider's\n   range (at 0.25 m", lambda: max(rope_grid(), key=ringdown_shift_um), value="0.25"),
    C("7fe0e11c", "0.96 μm at 2.0 m", lambda: ringdown_shift_um(2.0), value="0.96"),
    C("7fe0e11c", "under 0.5 μm within", lambda: max(ringdown_shift_um(l) for l in rope_grid() if abs(l - P.l) <= 0.25 + 1e-9),
      op="<"),
    C("7fe0e11c", "by 0.0005 over", lambda: brake(variant="rope-loaded", rope_length=2.0).psi_girder
      - brake(variant="rope-loaded", rope_length=0.25).psi_girder),
    C("7fe0e11c", r"$\psi \approx 1.004$", lambda: brake(variant="rope-loaded").psi_girder),
    C("7fe0e11c", "becomes 5.018 kN", lambda: P.varied(load=500.0).F_k * KN),
    C("7fe0e11c", "stops at 4.33 s", lambda: brake(load=500.0).drum_stop_s),
    C("7fe0e11c", "(500 + 304)$", lambda: P.brake_inertia, value="304"),
    C("7fe0e11c", "is 2.664 mm", lambda: brake(load=500.0).q1_max_m * MM),
    C("7fe0e11c", "σ ≈ 112 MPa", lambda: girder_stress(brake(load=500.0).q1_max_m) * MPA),
    C("7fe0e11c", "load sinks 0.30 m", lambda: on_floor(load=500.0)[0]["sink_m"]),
    C("7fe0e11c", "ends 0.19 m above", lambda: on_floor(2.0, load=500.0)[0]["lowest_m"]),
    C("7fe0e11c", "about 12.6 MPa", lambda: OFFSET()[0] * MPA),
    C("7fe0e11c", "(with 35.6 MPa per mm", lambda: OFFSET()[1] * MPA / MM),
    C("7fe0e11c", "ratio, 1.421, is", lambda: comparison()["ratio_model"]),
    C("7fe0e11c", "paper's 1.333, and", lambda: comparison()["ratio_paper"]),
    C("7fe0e11c", "stays 37 % higher", lambda: 100 * (lift().q1_max_m / brake(t_k=0.5).q1_max_m - 1)),
    C("7fe0e11c", "155 N here", lambda: P.varied(t_k=0.5).F_k - P.Q),
    C("c6b6669b", "= 77.5$ N gives", lambda: P.F_k - P.Q),
    C("c6b6669b", r"gives $\psi = 1.037$", lambda: brake().psi_girder),
    C("c6b6669b", "at 0.023 s (the", lambda: brake().t_q1_max_s),
    C("c6b6669b", "stops at 5.83 s, i.e.", lambda: brake().drum_stop_s),
    C("c6b6669b", r"i.e. $5.83\,t_k$", lambda: brake().drum_stop_s / P.t_k),
    C("c6b6669b", "= 3230$ kg with", lambda: P.m2 + P.m3_braking),
    C("c6b6669b", "about 554 kg", lambda: P.m2 + P.brake_inertia),
    C("c6b6669b", "at 3.8 Hz instead", lambda: held_mode("girder")[0]),
    C("c6b6669b", "instead of\n  25.3 Hz", lambda: modes(P, "braking")["girder"]),
    C("c6b6669b", "(8.28 Hz to", lambda: modes(P, "braking")["rope"]),
    C("c6b6669b", "moves by 1 % (8.28", value="1", compute=lambda: 100 * (held_mode("rope")[0] / modes(P, "braking")["rope"] - 1)),
    C("c6b6669b", "to 8.37 Hz)", lambda: held_mode("rope")[0]),
    C("c6b6669b", "peaks is 1.421", lambda: comparison()["ratio_model"]),
    C("c6b6669b", "paper's 1.333,", lambda: comparison()["ratio_paper"]),
    C("c6b6669b", "at 56.76 MPa", lambda: comparison()["sigma_braking_model_Pa"] * MPA),
    C("c6b6669b", "0.41 m with Table 1", lambda: on_floor(2.0)[0]["sink_m"]),
    C("c6b6669b", "up to 11.4 m", lambda: on_floor(**SLOW)[0]["sink_m"]),
    C("c6b6669b", r"$t_k \le 1.2$ s", lambda: on_floor(2.0)[0]["t_k_max_s"]),
    C("c6b6669b", "$H = 13.5$ m, and", lambda: braking_height(P)),
]
INPUTS["07"] = [
    "2 s", "0.5 s", "0.28 m/s", "500 kg", "0.25 s", "5 s", "0.5 m/s", "25 kg", "2 m", "2.0 m", "13.5 m",
    Input("7fe0e11c", "(500 + 2980)", "the question's load and Table 1's m3"),
    Input("e2ae3b6d", "m/s after 0.1 s)", "the time from which the bound is given"),
    Input("7fe0e11c", "within 0.25 m of Table 1's 1.5 m", "the window around Table 1's rope length"),
]

# ==== 08 · Dynamic factor ======================================================================
@lru_cache(maxsize=None)
def liftoff(drive="speed", **sliders):
    return run("liftoff", drive=drive, **sliders).summary


@lru_cache(maxsize=None)
def slopes():
    table = fa.curve_slopes(P)
    return dict(zip(table["curve"], table["slope dψ/dv [s/m]"]))


def slope(prefix):
    return next(v for k, v in slopes().items() if k.startswith(prefix))


@lru_cache(maxsize=None)
def code_row(code, cls):
    return next(r for r in st.load_standards() if r.code == code and r.cls == cls)


@lru_cache(maxsize=None)
def codes_at(v):
    """The plotted codes' factors at speed v: (code class) -> factor."""
    return fa.standards_over_speed([v]).iloc[0].to_dict()


@lru_cache(maxsize=None)
def slack_speed():
    """The lowest speed [m/s] at which the speed-driven lift-off's rope goes slack (S < 0), by bisection."""
    def slack(v):
        return float(np.min(run("liftoff", speed=round(v, 6)).rope_force)) < 0
    lo, hi = 0.41, 0.43
    assert not slack(lo) and slack(hi)
    while hi - lo > 2e-5:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if slack(mid) else (mid, hi)
    return hi


def psi_1_15_time():
    """The acceleration time [s] at which the lifting ψ is 1.15 (Table 1's load), by bisection."""
    lo, hi = 4.0, 5.5
    while hi - lo > 5e-3:
        mid = 0.5 * (lo + hi)
        q = P.varied(T=round(mid, 6))     # the peak comes at 0.023 s: a short run finds it
        lo, hi = (mid, hi) if solve(q, "lifting", t_end=0.3).summary.psi_girder > 1.15 else (lo, mid)
    return 0.5 * (lo + hi)


EN, FEM, CMAA, DIN = st.EN_13001, st.FEM_1001, st.CMAA_70, st.DIN_15018
MODEL_AT_014 = lambda: [lift().psi_girder, lift().psi_rope, brake().psi_girder, brake().psi_rope,  # noqa: E731
                        liftoff().psi_girder, liftoff().psi_rope, liftoff("force").psi_girder, liftoff("force").psi_rope]

CLAIMS["08"] = [
    C("e8cc50b0", r"\sqrt{c_1 m_1} = 0.50$", zeta1),
    C("e8cc50b0", r"= 1 + 0.408 \times", lambda: P.F_din / P.Q),
    C("e8cc50b0", r"\times 1.160 = 1.473", overshoot, value="1.160"),
    C("e8cc50b0", "= 1.473 .", lambda: fa.lifting_step_estimate(P)["psi"]),
    C("e8cc50b0", "$F_k - m_2 g = 77.5$ N", lambda: P.F_k - P.Q),
    C("e8cc50b0", r"so $\psi = 1.037$", lambda: brake().psi_girder),
    C("e8cc50b0", r"= 1.714 \quad", lambda: rope_factor_rigid_girder(P)),
    C("e8cc50b0", r"\sqrt{c_{ue} m_2}) = 0.150$", lambda: formulas.damping_ratio(P.b2, P.m2, P.c_ue)),
    C("e8cc50b0", "= 1.575 .", lambda: fa.rope_factor_rigid_girder_damped(P)),
    C("c772147f", "factor of 1.473", lambda: lift().psi_girder),
    C("c772147f", "factor of 1.038", lambda: lift().psi_rope),
    C("c772147f", "rises 3.8 % above", lambda: 100 * (lift().psi_rope - 1)),
    C("c772147f", "adds 3.7 % to", lambda: 100 * (brake().psi_girder - 1)),
    C("c772147f", "deflection (1.037)", lambda: brake().psi_girder),
    C("c772147f", "and 0.4 % to", lambda: 100 * (brake().psi_rope - 1)),
    C("c772147f", "rope force (1.004)", lambda: brake().psi_rope),
    C("c772147f", "$\\psi$ = 1.526 and", lambda: liftoff().psi_girder),
    C("c772147f", "$\\psi_{rope}$ = 1.506\n", lambda: liftoff().psi_rope),
    C("c772147f", ", 1.281 and", lambda: liftoff("force").psi_girder),
    C("c772147f", "and 1.271 with", lambda: liftoff("force").psi_rope),
    C("c772147f", "after 31.2 ms", lambda: liftoff().t_liftoff_s * 1e3),
    C("c772147f", "or 116 ms", lambda: liftoff("force").t_liftoff_s * 1e3),
    C("c772147f", "form's 1.714 (◆)", lambda: rope_factor_rigid_girder(P)),
    C("c772147f", "to 1.575 on a rigid", lambda: fa.rope_factor_rigid_girder_damped(P)),
    C("c772147f", "on to 1.506.", lambda: liftoff().psi_rope),
    C("c772147f", "from 1.004 to", lambda: min(MODEL_AT_014())),
    C("c772147f", "to 1.526 at the same", lambda: max(MODEL_AT_014())),
    C("a8ab09f0", r"$\beta_2$ = 0.17,", lambda: code_row(EN, "HC1").slope),
    C("a8ab09f0", " 0.34,", lambda: code_row(EN, "HC2").slope),
    C("a8ab09f0", " 0.51,", lambda: code_row(EN, "HC3").slope),
    C("a8ab09f0", " 0.68 s/m;", lambda: code_row(EN, "HC4").slope),
    C("a8ab09f0", "= 1.05,", lambda: code_row(EN, "HC1").intercept),
    C("a8ab09f0", " 1.10,", lambda: code_row(EN, "HC2").intercept),
    C("a8ab09f0", " 1.15, 1.20 |", lambda: code_row(EN, "HC3").intercept, value="1.15"),
    C("a8ab09f0", "1.15, 1.20 |", lambda: code_row(EN, "HC4").intercept, value="1.20"),
    C("a8ab09f0", r"\max\bigl(1.15,", lambda: code_row(FEM, "bridge").factor_min),
    C("a8ab09f0", r"\min(v, 1\ \text{m/s})", lambda: code_row(FEM, "bridge").speed_cap),
    C("a8ab09f0", r"$\xi$ = 0.6 s/m", lambda: code_row(FEM, "bridge").slope),
    C("a8ab09f0", r"$HLF = 0.005\,", lambda: code_row(CMAA, "A-F").slope),
    C("a8ab09f0", r"$0.15 \le", lambda: code_row(CMAA, "A-F").factor_min - 1),
    C("a8ab09f0", r"\le 0.5$", lambda: code_row(CMAA, "A-F").factor_max - 1),
    C("a8ab09f0", "$a$ = 1.1 …", lambda: code_row(DIN, "H1").intercept),
    C("a8ab09f0", "… 1.4, $b$", lambda: code_row(DIN, "H4").intercept),
    C("a8ab09f0", "= 0.0022 …", lambda: code_row(DIN, "H1").slope),
    C("a8ab09f0", "… 0.0088 min/m", lambda: code_row(DIN, "H4").slope),
    C("a8ab09f0", r"HC4 for $\delta < 0.15$ m", lambda: code_row(EN, "HC4").deflection_max_m),
    C("a8ab09f0", "HC3 up to 0.3 m", lambda: code_row(EN, "HC3").deflection_max_m),
    C("a8ab09f0", "HC2 up to 0.8 m", lambda: code_row(EN, "HC2").deflection_max_m),
    C("a8ab09f0", "from 0.42 m/s", lambda: math.ceil(slack_speed() * 100) / 100),
    C("a8ab09f0", "(0.4196 m/s, from", slack_speed),
    C("a8ab09f0", "ends at 0.41 m/s", lambda: math.floor(slack_speed() * 100) / 100),
    C("a8ab09f0", "= 0.654 m/s the", lambda: fa.liftoff_jerk_speed(P)),
    C("c4320d35", "rises at 3.6 s/m, 5.3", value="3.6", compute=lambda: slope("model: lift-off, speed drive")),
    C("c4320d35", "5.3 times EN's", lambda: slope("model: lift-off, speed drive") / code_row(EN, "HC4").slope),
    C("c4320d35", "(HC4, 0.68 s/m)", lambda: code_row(EN, "HC4").slope),
    C("c4320d35", "rises at 0.53 s/m", lambda: slope("model: lift-off, force drive")),
    C("66e9ebe3", "is 3.07 % below", lambda: 100 * numbers()["margin"]),
    C("66e9ebe3", "83.19/1.15 = 72.34$ MPa", lambda: numbers()["sigma_static_implied"] * MPA, value="72.34"),
    C("66e9ebe3", r"\frac{80.64}{72.34}", lambda: numbers()["sigma_static_implied"] * MPA, value="72.34"),
    C("66e9ebe3", "= 1.115 .", lambda: numbers()["psi_paper_implied"]),
    C("45ae6f5f", r"$\psi$ = 1.473 against", lambda: lift().psi_girder),
    C("45ae6f5f", "against 1.037\n", lambda: brake().psi_girder),
    C("45ae6f5f", "between 1.0 and", lambda: min(MODEL_AT_014())),
    C("45ae6f5f", "and 1.53, and", lambda: max(MODEL_AT_014())),
    C("45ae6f5f", "between 1.07 and", lambda: min(codes_at(0.14).values())),
    C("45ae6f5f", "and 1.47; 1.15", lambda: max(codes_at(0.14).values()), value="1.47"),
    C("45ae6f5f", "imply 1.115 (reading A)", lambda: numbers()["psi_paper_implied"]),
    C("45ae6f5f", "gives 1.473 for the paper's", lambda: lift().psi_girder),
    C("45ae6f5f", r"$\zeta = 0.5$.", zeta1),
    C("45ae6f5f", "reading gives 1.04,", lambda: lift(variant="rope-loaded").psi_girder),
    C("45ae6f5f", "damping, 11 to 63 times", lambda: zeta1() / decay.damping_ratio_from_decrement(0.3), value="11"),
    C("45ae6f5f", "11 to 63 times the typical", lambda: zeta1() / decay.damping_ratio_from_decrement(0.05), value="63"),
    C("45ae6f5f", r"be 1.76–1.80", lambda: psi_for_decrement(0.3), value="1.76"),
    C("45ae6f5f", r"1.76–1.80). For", lambda: psi_for_decrement(0.1), value="1.80"),
    C("45ae6f5f", "$\\psi_{rope}$ = 1.506 and", lambda: liftoff().psi_rope),
    C("45ae6f5f", "$\\psi$ = 1.526 (speed", lambda: liftoff().psi_girder),
    C("45ae6f5f", "or 1.271 and", lambda: liftoff("force").psi_rope),
    C("45ae6f5f", "and 1.281 (force", lambda: liftoff("force").psi_girder),
    C("45ae6f5f", "MPa, 22 % below", lambda: 100 * (1 - numbers()["sigma_theta_model"] / SIGMA_LIFTING_PAPER)),
    C("45ae6f5f", "(54.75 MPa on", lambda: numbers()["sigma_static_model"] * MPA),
    C("45ae6f5f", "is 62.96 MPa", lambda: numbers()["sigma_theta_model"] * MPA),
    C("45ae6f5f", ": 1.333 in the paper", lambda: numbers()["ratio_paper"]),
    C("45ae6f5f", "1.421 in the model", lambda: numbers()["ratio_model"]),
    C("45ae6f5f", "(braking at 56.76 MPa", lambda: numbers()["sigma_k_model"] * MPA),
    C("45ae6f5f", "our 1.473 would", lambda: lift().psi_girder),
    C("45ae6f5f", "fit if 54.79 of",
      lambda: (numbers()["sigma_static_implied"] - numbers()["excess_reading_c"] / (numbers()["psi_lifting"] - 1)) * MPA),
    C("45ae6f5f", "of the 72.34 MPa", lambda: numbers()["sigma_static_implied"] * MPA),
    C("83893301", "(below 0.25 m/s)",
      lambda: (code_row(FEM, "bridge").factor_min - code_row(FEM, "bridge").intercept) / code_row(FEM, "bridge").slope),
    C("83893301", "HLF of 0.15", lambda: code_row(CMAA, "A-F").factor_min - 1),
    C("83893301", "(below 0.152 m/s)",
      lambda: (code_row(CMAA, "A-F").factor_min - 1) / code_row(CMAA, "A-F").slope * st.M_S_PER_FT_MIN),
    C("83893301", "(5.22 mm)", lambda: fa.characteristic_deflection(P) * MM),
    C("83893301", "gives 1.295 at", lambda: codes_at(0.14)["EN 13001-2 HC4"]),
    C("0811f359", r"$\psi$ = 2.013", lambda: lift(speed=0.3).psi_girder),
    C("0811f359", "braking 1.079", lambda: brake(speed=0.3).psi_girder),
    C("0811f359", r"$\psi_{rope}$ = 2.090", lambda: liftoff(speed=0.3).psi_rope),
    C("0811f359", "(girder 2.130)", lambda: liftoff(speed=0.3).psi_girder),
    C("0811f359", r"$\psi_{rope}$ = 1.354", lambda: liftoff("force", speed=0.3).psi_rope),
    C("0811f359", "give 1.101 (EN HC1)", lambda: min(codes_at(0.3).values())),
    C("0811f359", "to 1.558 (DIN H4)", lambda: max(codes_at(0.3).values())),
    C("0811f359", "HC4 gives\n   1.404", lambda: codes_at(0.3)["EN 13001-2 HC4"]),
    C("0811f359", "=\n   5.22 mm under", lambda: fa.characteristic_deflection(P) * MM, value="5.22"),
    C("0811f359", "29 times Table 1's deflection", value="29", compute=lambda: code_row(EN, "HC4").deflection_max_m / fa.characteristic_deflection(P)),
    C("0811f359", "2.090 is above every", lambda: liftoff(speed=0.3).psi_rope),
    C("0811f359", "after 1.17 s", lambda: brake(t_k=0.2, speed=0.36).drum_stop_s),
    C("0811f359", r"($5.83\,t_k$, notebook 07)", lambda: brake(t_k=0.2, speed=0.36).drum_stop_s / 0.2),
    C("0811f359", "at 2.6 times its speed", lambda: 0.36 / P.v_diz),
    C("0811f359", r"HC2: $1.10 + 0.34", lambda: code_row(EN, "HC2").intercept, value="1.10"),
    C("0811f359", r"0.34 \times 0.14 = 1.148$", lambda: code_row(EN, "HC2").slope, value="0.34"),
    C("0811f359", "0.14 = 1.148$", lambda: codes_at(0.14)["EN 13001-2 HC2"], value="1.148"),
    C("0811f359", r"$0.3 \le \delta", lambda: code_row(EN, "HC2").deflection_min_m),
    C("0811f359", r"\delta < 0.8$ m", lambda: code_row(EN, "HC2").deflection_max_m),
    C("0811f359", "m, 57 to", lambda: code_row(EN, "HC2").deflection_min_m / fa.characteristic_deflection(P)),
    C("0811f359", "to 153 times", lambda: code_row(EN, "HC2").deflection_max_m / fa.characteristic_deflection(P)),
    C("0811f359", "Table 1's 5.22 mm.", lambda: fa.characteristic_deflection(P) * MM),
    C("0811f359", "that is 4.42 s/m", lambda: slope("undamped lift-off, rope and girder")),
    C("0811f359", "rises at 3.6 s/m. The", lambda: slope("model: lift-off, speed drive")),
    C("0811f359", "slopes (0.13–", lambda: min(v for k, v in slopes().items() if not k.startswith(("model", "undamped")))),
    C("0811f359", "–0.98 s/m)", lambda: max(v for k, v in slopes().items() if not k.startswith(("model", "undamped")))),
    C("0811f359", "limit $\\delta$ = 0.15 m", lambda: code_row(EN, "HC4").deflection_max_m),
    C("0811f359", "formula gives 0.82 s/m", lambda: fa.undamped_liftoff_slope(code_row(EN, "HC4").deflection_max_m)),
    C("0811f359", "rises at 0.53 s/m, like", lambda: slope("model: lift-off, force drive")),
    C("0811f359", "(from 0.42 m/s, 0.4196", value="0.42", compute=lambda: math.ceil(slack_speed() * 100) / 100),
    C("0811f359", "m/s, 0.4196 m/s by the solver", slack_speed),
    C("0811f359", "$b_2 v$ = 3750 N", lambda: P.b2 * 1.0),
    C("0811f359", "$m_2 g$ = 2452.5 N", lambda: P.Q),
    C("0811f359", "(limit 0.654 m/s)", lambda: fa.liftoff_jerk_speed(P)),
    C("0811f359", "= 1.646 at 1.00 m/s", value="1.646", compute=lambda: liftoff("force", speed=1.0).psi_rope),
    C("0811f359", "about $T$ = 4.7 s", psi_1_15_time),
    C("0811f359", r"1.5 \times 0.473/0.15", lambda: lift().psi_girder - 1, value="0.473"),
    C("0811f359", "0.473/0.15 = 4.73$ s", lambda: P.T * (lift().psi_girder - 1) / 0.15, value="4.73"),
    C("0811f359", "gives 1.150.", lambda: lift(T=4.73).psi_girder),
    C("0811f359", "$v/t_k \\approx$ 1.8 m/s²", lambda: P.v_diz / P.t_k * (lift().psi_girder - 1) / (brake().psi_girder - 1)),
    C("0811f359", r"$\psi$ = 1.471, close", lambda: brake(t_k=0.2, speed=0.36).psi_girder),
    C("0811f359", "lifting's 1.473 at", lambda: lift().psi_girder),
    C("0811f359", "($v/t_k$ = 0.14 m/s²)", lambda: P.v_diz / P.t_k),
    C("0811f359", "stays at 1.037.", lambda: brake().psi_girder),
    C("0811f359", "   1.463 at 2.0 m", lambda: liftoff(rope_length=2.0).psi_rope, value="1.463"),
    C("0811f359", "1.565 at 1.0 m", lambda: liftoff(rope_length=1.0).psi_rope, value="1.565"),
    C("0811f359", "1.656 at 0.5 m", lambda: liftoff(rope_length=0.5).psi_rope, value="1.656"),
    C("0811f359", "length: 0.654 m/s", lambda: fa.liftoff_jerk_speed(P)),
    C("0811f359", "0.218 m/s at 0.5 m", lambda: fa.liftoff_jerk_speed(P.varied(rope_length=0.5)), value="0.218"),
    C("0811f359", "load is 1.473, not", lambda: lift().psi_girder),
    C("0811f359", "not 1.115,", lambda: numbers()["psi_paper_implied"]),
    C("0811f359", "step (1.506)", lambda: liftoff().psi_rope),
    C("0811f359", "rest (1.271)", lambda: liftoff("force").psi_rope),
    C("0811f359", "value (1.295)", lambda: codes_at(0.14)["EN 13001-2 HC4"]),
    C("033dcb9e", r"$\psi$ = 1.473 and", lambda: lift().psi_girder),
    C("033dcb9e", "rope's 1.038;", lambda: lift().psi_rope),
    C("033dcb9e", "braking 1.037;", lambda: brake().psi_girder),
    C("033dcb9e", "girder 1.526 /", lambda: liftoff().psi_girder),
    C("033dcb9e", "rope 1.506 (speed", lambda: liftoff().psi_rope),
    C("033dcb9e", "girder 1.281 /", lambda: liftoff("force").psi_girder),
    C("033dcb9e", "rope 1.271\n", lambda: liftoff("force").psi_rope),
    C("033dcb9e", "5.3 times as fast", lambda: slope("model: lift-off, speed drive") / code_row(EN, "HC4").slope),
    C("033dcb9e", "deflects only 5.22 mm", lambda: fa.characteristic_deflection(P) * MM),
    C("033dcb9e", "up to 0.15 m)", lambda: code_row(EN, "HC4").deflection_max_m),
    C("033dcb9e", "give 1.07–", lambda: min(codes_at(0.14).values())),
    C("033dcb9e", "–1.47 at", lambda: max(codes_at(0.14).values())),
    C("033dcb9e", "($\\delta$ = 5.22 mm)", lambda: fa.characteristic_deflection(P) * MM),
    C("033dcb9e", "HC4 (1.295)", lambda: codes_at(0.14)["EN 13001-2 HC4"]),
    C("033dcb9e", "factor of 1.115", lambda: numbers()["psi_paper_implied"]),
    C("033dcb9e", "gives 1.473 for", lambda: lift().psi_girder),
    C("033dcb9e", "(1.76–", lambda: psi_for_decrement(0.3)),
    C("033dcb9e", "–1.80 with", lambda: psi_for_decrement(0.1)),
    C("033dcb9e", "differs (1.421", lambda: numbers()["ratio_model"]),
    C("033dcb9e", "against 1.333)", lambda: numbers()["ratio_paper"]),
    C("033dcb9e", "the 3.07 % margin", lambda: 100 * numbers()["margin"]),
]
INPUTS["08"] = [
    "1.001", "0.30 m/s", "0.50 m/s", "1.00 m/s", "0.2 s", "0.36 m/s", "2.0 m", "1.0 m", "0.5 m", "1.5 s",
    "0.01 m/s",
    Input("e164bac3", "between 0.02 and 0.4 m/s", "the fit range of curve_slopes"),
    Input("033dcb9e", r"with $\delta$ = 0.1–0.3, inside", "two values inside notebook 03's typical steel range"),
    Input("0811f359", "at 0.36 m/s:", "the map's point"),
    Input("0811f359", "a solve at 4.73 s", "the time just computed"),
    Input("45ae6f5f", r"(with $\delta = 0.1$–$0.3$", "the steel girders of notebook 03"),
    Input("0811f359", "to $m_2$ = 250 kg", "Table 1's load"),
    Input("0811f359", "$T = 1.5 \\times", "Table 1's T"),
]

# ==== 09 · Is three masses enough? ================================================================
from crane.analysis import beam as bm                                    # noqa: E402
from crane.physics.beam import STEEL_ZETA, lumped_equivalent             # noqa: E402


@lru_cache(maxsize=None)
def beam_crane(span=None):
    crane = bm.table1_crane(P)
    if span is None:
        return crane
    return bm.Crane("span", P, crane.girder.with_options(span=span), max(0.2, 2.5 / crane.girder.with_options(
        span=span).girder_frequencies_hz()[0]))


@lru_cache(maxsize=None)
def beam(modes, a_over_L=0.5, zeta=None, span=None):
    """The summary of a beam run as the notebook makes it."""
    return bm.beam_run(beam_crane(span), modes, a_over_L, zeta=zeta).summary


@lru_cache(maxsize=None)
def beam_study():
    return bm.convergence(bm.table1_crane(P))


@lru_cache(maxsize=None)
def trolley_rows(modes=32, positions=bm.POSITIONS):
    return {r["a_over_L"]: r for r in bm.trolley_positions(bm.table1_crane(P), positions, modes=modes)}


def three_at(a_over_L, zeta=None, span=None):
    crane = beam_crane(span)
    return solve(bm.three_mass_at(crane, a_over_L, zeta), "lifting", t_end=crane.window).summary.psi_girder


CLAIMS["09"] = [
    C("nb09-01", "factor 0.5 |", lambda: lumped_equivalent(bm.table1_crane(P).girder)[0]
      / (bm.table1_crane(P).girder.mu * bm.table1_crane(P).girder.span)),
    C("nb09-01", r"EI/L^3 = 48.7\,EI/L^3$", lambda: math.pi**4 / 2),
    C("nb09-01", "The sine gives 0.5 and 48.7", lambda: 0.5, value="0.5"),
    C("nb09-01", "The sine gives 0.5 and 48.7", lambda: math.pi**4 / 2, value="48.7"),
    C("nb09-01", "17/35 = 0.486", lambda: bm.static_shape_factor(0.5)),
    C("nb09-09", r"$\psi_{q1}$ is 1.473 with one mode", lambda: beam(1).psi_girder),
    C("nb09-09", "and 1.472 with 64", lambda: beam(64).psi_girder),
    C("nb09-09", "within 0.06 % of the beam's", lambda: 100 * beam_study()["three_mass_error"]["psi_q1"]),
    C("nb09-09", r"one mode $\psi_M$ = 1.194", lambda: beam(1).psi_moment),
    C("nb09-09", "one sine is 19 % short", lambda: 100 * (1 - beam(1).psi_moment / beam(1).psi_girder)),
    C("nb09-09", r"$8/\pi^2 = 0.81$", lambda: 8 / math.pi**2),
    C("nb09-09", "With 64 modes it is 1.452", lambda: beam(64).psi_moment),
    C("nb09-09", "converged value is\n  1.461", lambda: beam_study()["converged"]["psi_moment"], value="1.461"),
    C("nb09-09", "within 0.85 %", lambda: 100 * beam_study()["three_mass_error"]["psi_moment"]),
    C("nb09-12", r"the same $\psi$ = 1.473 everywhere", lambda: max(r["psi_three_mass"] for r in trolley_rows().values())),
    C("nb09-12", r"gives $\psi_{q1}$ = 1.451", lambda: trolley_rows()[0.05]["psi_q1"]),
    C("nb09-12", r"and $\psi_M$ = 1.390", lambda: trolley_rows()[0.05]["psi_moment_converged"]),
    C("nb09-12", "deflection factor by 1.5 %", lambda: 100 * trolley_rows()[0.05]["error_q1"]),
    C("nb09-12", "moment factor by 6.0 %", lambda: 100 * trolley_rows()[0.05]["error_moment"]),
    C("nb09-12", "the excess is 4.9 %", lambda: 100 * trolley_rows(64, (0.05,))[0.05]["error_moment"]),
    C("nb09-12", "At midspan it is 0.85 %", lambda: 100 * trolley_rows()[0.5]["error_moment"]),
    C("nb09-15", "stays at 1.194 with two modes", lambda: beam(2).psi_moment),
    C("nb09-15", "jumps to 1.321 with three", lambda: beam(3).psi_moment),
    C("nb09-15", "It falls to 0.317", lambda: beam(1, 0.1).psi_moment),
    C("nb09-15", r"$\psi_{q1}$ stays at 1.473", lambda: beam(1, 0.1).psi_girder),
    C("nb09-15", r"With 16 modes $\psi_M$ = 1.332", lambda: beam(16, 0.1).psi_moment),
    C("nb09-15", r"$\psi_{q1}$ = 1.804 (three", lambda: beam(16, zeta=STEEL_ZETA).psi_girder),
    C("nb09-15", "(three masses: 1.805)", lambda: three_at(0.5, STEEL_ZETA)),
    C("nb09-15", r"$\psi_M$ = 1.734 with 16 modes", lambda: beam(16, zeta=STEEL_ZETA).psi_moment),
    C("nb09-15", "1.760 with 64", lambda: beam(64, zeta=STEEL_ZETA).psi_moment),
    C("nb09-15", "from 25.27 Hz", lambda: bm.table1_crane(P).girder.girder_frequencies_hz()[0]),
    C("nb09-15", "to 2.81 Hz", lambda: beam_crane(15.0).girder.girder_frequencies_hz()[0]),
    C("nb09-15", "grows to 35.02 mm", lambda: beam(8, span=15.0).q1_static_m * MM),
    C("nb09-15", r"$\psi_{q1}$ = 1.469 (three masses: 1.470)", lambda: beam(8, span=15.0).psi_girder, value="1.469"),
    C("nb09-15", r"$\psi_{q1}$ = 1.469 (three masses: 1.470)", lambda: three_at(0.5, span=15.0), value="1.470"),
    C("nb09-16", "the factor 0.5 for the mass", lambda: 0.5),
    C("nb09-16", "48.7 for the stiffness", lambda: math.pi**4 / 2),
    C("nb09-16", "the beam's to\n  0.06 %", lambda: 100 * beam_study()["three_mass_error"]["psi_q1"], value="0.06"),
    C("nb09-16", r"one mode gives $\psi_M$ = 1.194", lambda: beam(1).psi_moment),
    C("nb09-16", "64 modes 1.452", lambda: beam(64).psi_moment),
    C("nb09-16", "within 0.85 % of", lambda: 100 * beam_study()["three_mass_error"]["psi_moment"]),
    C("nb09-16", "by 4.9–6.0 % in the", lambda: 100 * trolley_rows(64, (0.05,))[0.05]["error_moment"], value="4.9"),
    C("nb09-16", "by 4.9–6.0 % in the", lambda: 100 * trolley_rows()[0.05]["error_moment"], value="6.0"),
]
INPUTS["09"] = [
    "0.05", "0.5", "0.1", "15 m", "20 m", "330", "1.5 s",
    Input("nb09-00", r"$m_1 = 0.493\,m_{nk}", "eq. (1) as printed"),
    Input("nb09-01", "decrement of 0.05", "EN 1991-1-4, Table F.2"),
    Input("nb09-01", r"$\zeta = 0.05/2\pi$", "the same decrement"),
    Input("nb09-03", r"$a = 0.3\,L$", "the table's trolley position"),
    Input("nb09-05", r"$a = 0.3\,L$", "the pictures' trolley position"),
    Input("nb09-07", "$N$ = 1, 2, 4, ..., 64", "the study's modes"),
    Input("nb09-07", r"$2\psi(64) - \psi(32)$", "the extrapolation's modes"),
    Input("nb09-10", "for $a/L$ from 0.05 to 0.5", "the study's positions"),
    Input("nb09-12", "from 32\nand 64 modes", "the modes of the extrapolation"),
    Input("nb09-12", "At $a/L$ = 0.05 the", "the study's nearest position"),
    Input("nb09-15", "Set $N$ = 1, then 2, then 3", "the question's settings"),
    Input("nb09-15", "With $N$ = 1, move the trolley to $a/L$ = 0.1", "the question's settings"),
    Input("nb09-15", "with $N$ = 16 at midspan", "the question's setting"),
    Input("nb09-16", "64 modes 1.452", "claimed"),
]


# ==== 10 · Your own crane ==============================================================

@lru_cache(maxsize=None)
def crane_design(name):
    from crane.analysis.crane_design import preset_design

    return preset_design(name)


@lru_cache(maxsize=None)
def crane_assessment(name, drive_class=None):
    """assess() of a preset, optionally with another drive class (the form's change)."""
    from dataclasses import replace

    from crane.analysis.assessment import assess

    d = crane_design(name)
    return assess(d if drive_class is None else replace(d, drive_class=drive_class))


def crane_phi2(name, drive_class=None):
    return crane_assessment(name, drive_class)["phi2"][st.EN_13001]["factor"]


def crane_model(name, key, drive_class=None):
    return crane_assessment(name, drive_class)["model"][key]


def crane_delta_mm(name):
    return crane_assessment(name)["deflection_m"] * 1e3


def crossing_speed(name="workshop-5t"):
    """Speed [m/s] at which the model's girder curve meets the EN class's line (bisection on single solves)."""
    from crane.analysis.assessment import liftoff_factors

    d = crane_design(name)
    hc = crane_assessment(name)["hoisting_class"]["class"]
    row = next(r for r in st.load_standards() if r.code == st.EN_13001 and r.cls == hc)

    def gap(v):
        return liftoff_factors(d.params, v)["psi_girder"] - (row.intercept + row.slope * v)

    lo, hi = 0.02, 0.3
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gap(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def heavy_on_rolled(profile="HEB 400"):
    """Static stress [MPa] of the heavy crane on two rolled girders; the derivation must refuse it (> 160)."""
    from crane.analysis.crane_design import derive, static_stress
    from crane.params.crane_file import parse_crane, preset_data
    from crane.params.errors import CraneInputError

    data = preset_data("heavy-20t")
    data["girder"].pop("box")
    data["girder"]["profile"] = profile
    spec = parse_crane(data, "heavy on rolled girders")
    try:
        derive(spec)
    except CraneInputError:
        return static_stress(spec) * 1e-6
    return 0.0


CLAIMS["10"] = [
    C("nb10-03", "= 32.6 mm under its", lambda: crane_delta_mm("workshop-5t")),
    C("nb10-03", "$v_h$ = 0.020 m/s", lambda: crane_assessment("workshop-5t")["v_h_m_s"]),
    C("nb10-03", "0.68 \\times 0.020$ = 1.214", lambda: crane_phi2("workshop-5t"), value="1.214"),
    C("nb10-03", "model gives 1.040 (girder)", lambda: crane_model("workshop-5t", "psi_girder")),
    C("nb10-03", "and 1.031 (rope)", lambda: crane_model("workshop-5t", "psi_rope")),
    C("nb10-05", "(28.8 mm for the light crane", lambda: crane_delta_mm("light-2t")),
    C("nb10-05", "50.5 mm\nfor the 20 t crane", lambda: crane_delta_mm("heavy-20t"), value="50.5"),
    C("nb10-05", "is close to 1 (1.040 for", lambda: crane_model("workshop-5t", "psi_girder")),
    C("nb10-05", "at 0.2 m/s: the model", lambda: crane_assessment("process-10t")["v_h_m_s"]),
    C("nb10-05", "the model gives 1.379 on", lambda: crane_model("process-10t", "psi_girder")),
    C("nb10-05", "and 1.262 on the rope, EN", lambda: crane_model("process-10t", "psi_rope")),
    C("nb10-05", "on the rope, EN 1.336", lambda: crane_phi2("process-10t"), value="1.336"),
    C("nb10-05", "1.768 s/m for", lambda: fa.undamped_liftoff_slope(crane_assessment("workshop-5t")["deflection_m"])),
    C("nb10-05", "workshop crane's 32.6 mm", lambda: crane_delta_mm("workshop-5t")),
    C("nb10-09", "full speed, 0.133 m/s", lambda: crane_assessment("workshop-5t", "HD1")["v_h_m_s"]),
    C("nb10-09", "= 1.290 (HC4)", lambda: crane_phi2("workshop-5t", "HD1")),
    C("nb10-09", "the model 1.262 on the girder", lambda: crane_model("workshop-5t", "psi_girder", "HD1")),
    C("nb10-09", "and 1.200\n   on the rope", lambda: crane_model("workshop-5t", "psi_rope", "HD1"), value="1.200"),
    C("nb10-09", "workshop crane's 32.6 mm: a", lambda: crane_delta_mm("workshop-5t")),
    C("nb10-09", "stress limit of 160 MPa", lambda: heavy_on_rolled(), op=">"),
    C("nb10-09", "HC4's line at 0.154 m/s", crossing_speed),
]
INPUTS["10"] = [
    "0.15 m", "0.68 s/m", "1.20", "0.1", "1.001",
    Input("nb10-01", "$m_1 = 0.493\\,m_{nk}", "eq. (1)'s factor"),
    Input("nb10-03", "(HEB 500, 16 m, 5 t", "the workshop preset's data sheet"),
    Input("nb10-03", "0.68 \\times 0.020$", "the creep speed just claimed, in the formula"),
    Input("nb10-09", "HC3 starts at $\\delta$ = 0.15 m", "EN 13001-2's class limit (data/standards.csv)"),
    Input("nb10-09", "over 22 m at the", "the heavy preset's span"),
    Input("nb10-05", "$\\varphi_{2,min}$ = 1.20 for HC4", "EN 13001-2's coefficient"),
    Input("nb10-03", "$\\varphi_2 = 1.20 + 0.68", "EN 13001-2's coefficients for HC4"),
]


def beam_lumped_gap_percent():
    """Largest |beam/three-mass − 1| of the girder and rope factors over the presets [%]."""
    from crane.params.crane_file import preset_names

    gaps = []
    for name in preset_names():
        a = crane_assessment(name)
        for key in ("psi_girder", "psi_rope"):
            gaps.append(abs(a["model_beam"][key] / a["model"][key] - 1.0) * 100)
    return max(gaps)


CLAIMS["10"].append(C("nb10-06", "by less than 0.03 %", beam_lumped_gap_percent, op="<"))
INPUTS["10"].append(Input("nb10-06", "eq. (1)'s 0.493 agrees with $48/\\pi^4$", "eq. (1)'s factor"))


# ==== claims of size in words, whose sentence quotes no claimed number =========================
from crane.analysis import crane_design as cd                            # noqa: E402
from crane.params import crane_file as cf                                # noqa: E402
from crane.params import sections as sc                                  # noqa: E402
from crane.physics.beam import static_deflection_exact, static_moment_exact  # noqa: E402


def midspan_is_worst():
    """How far [a/L] from midspan the static moment P a(L − a)/L and the deflection under the load
    P a² b²/(3 E I L) peak, over trolley positions a/L = 0.01 … 0.99 (0 if both peak at midspan)."""
    a = np.linspace(0.01, 0.99, 99)
    moment = [static_moment_exact(1.0, x, 1.0) for x in a]
    deflection = [static_deflection_exact(1.0, x, x, 1.0, 1.0) for x in a]
    return max(abs(a[int(np.argmax(moment))] - 0.5), abs(a[int(np.argmax(deflection))] - 0.5))


def presets():
    """The package's illustrative cranes (notebook 10), by name: their crane files' specifications."""
    return {n: cf.load_preset(n) for n in cf.preset_names() if n != cf.TABLE1_PRESET}


def table1_against_presets():
    """Table 1's load and girder mass over the smallest of the presets' (the larger of the two ratios)."""
    specs = presets().values()
    return max(P.m2 / min(s.rated_load for s in specs), (P.m1 / 0.493) / min(cd.girder_mass(s) for s in specs))


def preset_keys():
    """The most keys any preset's crane file holds."""
    def leaves(d):
        return sum(leaves(v) if isinstance(v, dict) else 1 for v in d.values())
    return max(leaves(cf.preset_data(n)) for n in presets())


def share_of_rolled_sections_below(name):
    """The share of the section table's rolled sections with a smaller I_y than ``name``."""
    I = sc.rolled_section(name).I_y
    table = sc.rolled_table()
    return sum(sc.rolled_section(k).I_y < I for k in table) / len(table)


def maxima_above(zeta, noise=0.01):
    """How many maxima of a free decay after release stand above ``noise`` (a share of x0)."""
    d = float(decay.decrement_from_damping_ratio(zeta))
    return sum(1 for k in range(1, 10_000) if math.exp(-k * d) > noise)


def held_force_over_Q():
    """The brake's mean holding force over Q once the drum has stopped (braking, Table 1)."""
    r = run("braking")
    held = r.phase_index == [ph.name for ph in r._phases].index("held")
    return float(r.hoist_force[held].mean()) / P.Q


def smaller_psi_larger_peak():
    """Peak deflection with a 500 kg load over Table 1's, if its ψ is smaller (else 0)."""
    heavy = lift(load=500.0)
    return heavy.q1_max_m / lift().q1_max_m if heavy.psi_girder < lift().psi_girder else 0.0


def few_modes_against_three_masses(most=8):
    """The smallest error of the beam's ψ_M with 1 … ``most`` modes against the converged ψ_M, over the
    three-mass model's error against it."""
    study = beam_study()
    conv, three = study["converged"]["psi_moment"], study["three_mass_error"]["psi_moment"]
    return min(abs(beam(n).psi_moment / conv - 1) for n in range(1, most + 1)) / three


def moment_where_three_masses_are_furthest_off():
    """The peak moment at the trolley position where three masses overestimate ψ_M most, over the largest."""
    rows = trolley_rows()
    worst = max(rows, key=lambda a: rows[a]["error_moment"])
    return rows[worst]["moment_max_N_m"] / max(r["moment_max_N_m"] for r in rows.values())


def position_of_the_largest_moment():
    rows = trolley_rows()
    return max(rows, key=lambda a: rows[a]["moment_max_N_m"])


SIZES = {key: [] for key in CLAIMS}
SIZES["00"] = [
    Size("nb00-02", "is stressed most", midspan_is_worst, lambda r: r < 0.006,
         "of all trolley positions, the static moment and the deflection under the load peak at midspan"),
    Size("nb00-04", "pulls with more than the", lambda: P.F_din, lambda r: r > 0,
         "F_p − Q = F_din (1 − t²/T²) > 0 for t < T: Table 1's F_din = 1 kN"),
    Size("nb00-04", "$F_k$ larger than the", lambda: P.F_k / P.Q, lambda r: r > 1,
         "Table 1's F_k over Q = m2 g: 1.03"),
    Size("nb00-21", "the square of a large gear ratio makes a small motor rotor look heavy",
         lambda: cd.mechanism_masses(presets()["workshop-5t"])[0] / presets()["workshop-5t"].rated_load,
         lambda r: r > 1, "notebook 10's workshop-5t preset: a 0.035 kg m² rotor at 1440 rpm geared to a hook at "
         "0.133 m/s appears at the rope as 58 t, 12 times the 5 t load"),
]
SIZES["01"] = [
    Size("nb01-07", "looks like a small, light crane", table1_against_presets, lambda r: r < 0.25,
         "Table 1's 250 kg load and 152 kg girder against the smallest of the package's four illustrative "
         "cranes (2 t, a 771 kg girder): an eighth and a fifth"),
]
SIZES["02"] = [
    Size("nb02-04", "such a small rolled beam", lambda: share_of_rolled_sections_below("IPE 220"),
         lambda r: r < 0.25, "of the section table's 66 rolled sections (IPE, HEA, HEB), 16 have a smaller I_y "
         "than the IPE 220 (its bottom quarter); the inferred I is 0.85 of its 2770 cm⁴"),
    Size("nb02-06", "stretches more than a straight bar", lambda: rope_modulus_table1(P) / E_STEEL,
         lambda r: r < 1, "Table 1's rope modulus on its metallic area over steel's 210 GPa: 0.36"),
]
SIZES["03"] = [
    Size("63c16d89", "whose decrement is small", lambda: delta_decay(0.02) / delta_decay(), lambda r: r < 0.1,
         "the lightly damped girder's δ (ζ = 0.02: 0.126) against Table 1's girder's 3.67: 1/29"),
    Size("18ba27d4", "gives few maxima above the noise", lambda: maxima_above(zeta1()), lambda n: n <= 2,
         "maxima after release above a noise of 1 % of x0: 1 with ζ = 0.5, 14 with ζ = 0.05 (the 'many')"),
]
SIZES["05"] = [
    Size("608c257d", "pull less than the weight", lambda: (P.Q - 3 * P.F_din) / P.Q, lambda r: r < 0,
         "eq. (5) continued to t = 2T: Q − 3 F_din, negative with Table 1 (−547.5 N)"),
    Size("608c257d", "needs a larger $F_{din}$", lambda: P.varied(T=P.T / 2).F_din / P.F_din, lambda r: r > 1,
         "the slider rule's F_din with T halved over Table 1's: 2"),
    Size("06a81eeb", "to about $Q$ and rings", held_force_over_Q, lambda r: abs(r - 1) < 0.05,
         "the mean holding force once the drum has stopped, over Q: 1.000"),
]
SIZES["06"] = [
    Size("57c4eac4", "deflects more than under the load at rest", lambda: lift().psi_girder, lambda r: r > 1,
         "the lifting start's ψ = q1,max/q1st: 1.473"),
    Size("dd7c9bd4", "Most of\n   $F_{din}$ accelerates", lambda: P.m3_lifting / (P.m2 + P.m3_lifting),
         lambda r: r > 0.5, "the mechanism's share of the accelerated mass, m3/(m2 + m3): 0.94"),
    Size("dd7c9bd4", "A smaller dynamic factor does not mean a smaller deflection", smaller_psi_larger_peak,
         lambda r: r > 1, "with 500 kg ψ falls (1.473 to 1.242) while the peak rises (1.911 to 3.223 mm): 1.69"),
]
SIZES["07"] = [
    Size("e2ae3b6d", "stop a much smaller mass", lambda: (P.m2 + P.m3_braking) / (P.m2 + P.brake_inertia),
         lambda r: r > 3, "the model's m2 + m3 over eq. (9)'s m2 + J_k: 5.83"),
]
SIZES["09"] = [
    Size("nb09-09", "a beam model of a few modes", few_modes_against_three_masses, lambda r: r > 1,
         "with 1 to 8 modes the beam's ψ_M is at least 4.9 % off the converged 1.461, three masses 0.85 %"),
    Size("nb09-12", "where the moment is small", moment_where_three_masses_are_furthest_off, lambda r: r < 0.25,
         "at a/L = 0.05, where three masses are furthest off, the peak moment is 0.18 of the largest (midspan)"),
    Size("nb09-12", "the largest moment comes with the trolley at midspan", position_of_the_largest_moment,
         lambda a: a == 0.5, "of the trolley positions 0.05 … 0.5, the peak moment is largest at a/L = 0.5"),
]
SIZES["10"] = [
    Size("nb10-01", "a small TOML file", preset_keys, lambda n: n < 30,
         "the presets' crane files hold 19 to 23 keys each"),
    Size("nb10-07", "values for a few sizes", lambda: len(sc.HANDBOOK), lambda n: n <= 10,
         "7 handbook sizes beside the table's 66 rolled sections"),
]
