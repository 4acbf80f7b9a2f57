"""Dynamic factors over a grid of two slider parameters, fast.

A sweep solves every scenario of a grid (``T × load`` for lifting, ``t_k ×
speed`` for braking, ``speed × rope_length`` for lifting and lift-off, or any
two of the sliders) and returns the girder factor ψ = q1,max/q1st, the peak
deflection [m], the rope factor ψ_rope = S_max/(m2 g), the time of the peak
and the event times (drum stop, lift-off). The parameters of each scenario
follow the slider rules of :func:`crane.params.parameters.vary`, the one
function behind :meth:`~crane.params.parameters.CraneParameters.varied` too. Each scenario gives what
``crane.numerics.solvers.solve(params.varied(...), case, variant=...).summary`` gives,
over the same window [0, t_end].

Fast paths
----------
**Closed form, the paper's model** (``variant="paper"``, lifting and the
braking phase of lowering). Adding the first and third lines of eq. (23)
(subtracting them for eq. 27) gives m1 q̈1 + b1 q̇1 + c1 q1 = F(t) (model
notes). Eliminating q̈1 + q̈3 between the second and third lines gives, in the
same way, a second oscillator for the rope (my derivation):

.. math:: m_r \\ddot q_2 + b_2 \\dot q_2 + c_{ue} q_2 = \\kappa\\,(F(t) - m_2 g),
          \\quad m_r = \\frac{m_2 m_3}{m_2 + m_3}, \\quad \\kappa = \\frac{m_2}{m_2 + m_3},

with F = F_p of eq. (5) (lifting) or F_k (braking), q2(0) = q̇2(0) = 0. The
paper's model is thus two uncoupled 1-DOF oscillators with polynomial forcing
plus the rigid drum; each has a closed-form solution (a quadratic particular
solution plus the free damped response), evaluated on the whole grid at once
with numpy broadcasting. It is exact, not an approximation: the identity holds
for every parameter set. The window where the peak can occur is limited
exactly: once the forcing is constant (after T, or while the brake slips) the
response is e^{−στ} R cos(ω_d τ − φ) about the equilibrium, whose local maxima
fall by e^{−σ P_d} from one to the next, so the largest value after the last
change of forcing is its value there or the first local maximum within one
damped period P_d. Braking: the drum speed follows from integrating the third
line of eq. (27),
q̇3 = v − (F_k − m2 g) t/(m2 + m3) − q̇1 − κ q̇2, and the drum stop (its
first zero) is bracketed with an energy bound on q̇1 and q̇2; once the brake
holds the drum, girder and rope are coupled and the batched path below takes
over.

**Batched matrix exponentials** (the rope-loaded variant, lift-off, the held
drum, and the paper's model on request, ``fast_path="batch"``). Each phase is
ẋ = A x + b(t) with b a polynomial in time; with w = (1, t, t²) the augmented
state y = (x, w) obeys ẏ = G y exactly (Van Loan 1978, as in
:mod:`crane.numerics.exact`). All scenarios step together on their own grids
t0 + k h with y ← Φ y, Φ = exp(G h) computed for all of them at once by the
Taylor series (h is chosen so that ρ(A) h <= 0.4, where 20 terms reach
round-off). Phase switches at T fall on grid points (h is shortened to divide
T); events (lift-off, drum stop) are located inside their step as roots of the
Taylor polynomial of the event function. Time is limited to where the peak
can occur by an energy bound: in the last phase the forcing is constant and
the energy about the (moving) equilibrium,
E = ½ uᵀ M u + ½ c1 (q1 − q1eq)² + ½ c_ue q2², u = q̇ − V e3 (V the drum
speed that keeps the conserved drum momentum, or the locked/prescribed drum
speed), cannot grow (dE/dt = −q̇ᵀ B q̇); so q1 <= q1eq + sqrt(2E/c1) and
|S − m2 g| <= sqrt(2E) (sqrt(c_ue) + b2 sqrt((M⁻¹)22)) for all later times.
A scenario stops when these bounds cannot beat the peaks found. While the
brake slips the forcing is constant too: the same energy about the uniformly
decelerating motion bounds q1 and S, and, since the drum's momentum
p3 = M3·q̇ changes at exactly the rate F3, bounds q̇3 from below; a scenario
whose bounds cannot beat its peaks jumps (Φ^k, by binary powers) to shortly
before its drum can stop.

**Peaks.** Single simulations refine the largest sample with a cubic Hermite
interpolant (:func:`crane.numerics.results.hermite_peak`, accurate to about 1e-6 of the
oscillation at 1 ms, 1e-7 at 0.25 ms). Here the samples are at most 1/16 of
a period apart (closed form) or ρ h <= 0.4 (batched). Every sampled local
maximum that lies within 2|Δ²y| of the best value (near a maximum the true
value exceeds the sample by at most ½|ÿ|h², and |Δ²y| ≈ |ÿ|h²) is refined to
round-off: by bisection on the sign of the closed form's slope, or by
bisection and Newton's method on the slope of the Taylor polynomial of the
output about that sample, on the segments on either side. So a peak hidden
between samples, or the largest of nearly equal maxima of beating modes, is
found; the sweep's peaks are more accurate than a single simulation's.

The model assumes a taut rope (the paper's linear rope); ``rope_slack`` marks
scenarios in which S falls below zero in the window (found on the samples),
where the results are outside the model.
"""
from dataclasses import dataclass, field
import math

import numpy as np

from types import SimpleNamespace

from crane.numerics.exact import augmented, power_apply
from crane.numerics.solvers import DEFAULT_T_END
from crane.params.errors import CraneInputError
from crane.params.parameters import SLIDERS, vary
from crane.physics.liftoff import DRIVES, liftoff_initial_state, liftoff_phases
from crane.physics.model import DRUM, VARIANTS, check_choice, crane_initial_state, crane_phases, mass_matrix
from crane.physics.oscillator import Oscillator

CASES = ("lifting", "braking", "liftoff")   # the model's two and the lift-off
FAST_PATHS = ("auto", "closed-form", "batch")


_TAYLOR_ORDER = 20      # terms of the Taylor series of exp(G s), ρ s <= 0.4
_RHO_STEP = 0.4         # ρ(A) h of the batched path
_SAMPLES_PER_PERIOD = 16  # closed form: samples per undamped period
_CLOSED_BISECTIONS = 36  # interval/2^36: the value is exact to round-off


# -- the result ------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Sweep:
    """Dynamic factors over a grid (SI). Arrays are indexed [i, j] = (x[i], y[j]).

    Attributes
    ----------
    case, variant, drive : str
        As for :func:`crane.numerics.solvers.solve` (``drive`` only for lift-off).
    x_name, y_name : str
        Slider names of the axes, e.g. ``"T"`` and ``"load"``.
    x, y : ndarray
        Axis values [SI unit of the slider, :data:`crane.params.parameters.SLIDERS`].
    psi_girder : ndarray
        q1,max / q1st [-].
    q1_max_m : ndarray
        Peak girder deflection [m].
    t_q1_max_s : ndarray
        Time of the peak deflection [s].
    q1_static_m : ndarray
        q1st = m2 g / c1 [m].
    rope_force_max_N : ndarray
        Peak rope force [N].
    psi_rope : ndarray
        S_max / (m2 g) [-].
    rope_slack : ndarray of bool
        S < 0 somewhere in the window (outside the model's taut rope).
    events : dict
        ``"drum_stop"`` (braking) or ``"liftoff"`` [s] -> ndarray, NaN where
        not within the window.
    fast_path : str
        ``"closed-form"`` or ``"batch"``.
    t_end : float
        End of the window [s].
    """

    case: str
    variant: str
    drive: str | None
    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    psi_girder: np.ndarray
    q1_max_m: np.ndarray
    t_q1_max_s: np.ndarray
    q1_static_m: np.ndarray
    rope_force_max_N: np.ndarray
    psi_rope: np.ndarray
    rope_slack: np.ndarray
    events: dict = field(default_factory=dict)
    fast_path: str = ""
    t_end: float = math.nan

    def frame(self):
        """The grid as a long pandas DataFrame, one row per scenario."""
        import pandas as pd

        X, Y = np.meshgrid(self.x, self.y, indexing="ij")
        data = {self.x_name: X.ravel(), self.y_name: Y.ravel(),
                "psi_girder": self.psi_girder.ravel(), "q1_max_m": self.q1_max_m.ravel(),
                "t_q1_max_s": self.t_q1_max_s.ravel(), "psi_rope": self.psi_rope.ravel(),
                "rope_force_max_N": self.rope_force_max_N.ravel(),
                "rope_slack": self.rope_slack.ravel()}
        for name, values in self.events.items():
            data[f"{name}_s"] = values.ravel()
        return pd.DataFrame(data)


# -- closed form: outputs of the oscillators ------------------------------------------
def _output(osc, alpha, beta, tau, sel):
    """y = α x + β ẋ and ẏ for the scenarios ``sel`` at τ (accurate; τ of shape (k,) or (k, K))."""
    tau = np.asarray(tau, dtype=float)
    col = (lambda a: a[sel]) if tau.ndim == 1 else (lambda a: a[sel][:, None])
    a, b = col(alpha), col(beta)
    if osc.all_under:
        # u = Re(Cu e^{λτ}), λ = −σ + iω_d: y = α p + β p' + Re(Cu (α + βλ) e^{λτ})
        lam = col(osc.lam)
        Z = np.exp(lam * tau)
        Cy = col(osc.Cu) * (a + b * lam)
        p0, p1, p2 = col(osc.p0), col(osc.p1), col(osc.p2)
        y = a * (p0 + tau * (p1 + tau * p2)) + b * (p1 + 2.0 * p2 * tau) + (Cy * Z).real
        yd = a * (p1 + 2.0 * p2 * tau) + 2.0 * b * p2 + (Cy * lam * Z).real
        return y, yd
    x, xd, xdd = osc.state(tau, sel)
    return a * x + b * xd, a * xd + b * xdd


def _coarse(osc, alpha, beta, tb, K, sel):
    """y, ẏ on K uniform samples of [0, tb] (cheap: e^{λτ_k} = z^k by a running product)."""
    if not osc.all_under:
        tau = tb[sel][:, None] * np.linspace(0.0, 1.0, K)[None, :]
        return _output(osc, alpha, beta, tau, sel) + (tau,)
    h = tb[sel] / max(K - 1, 1)
    tau = h[:, None] * np.arange(K)[None, :]
    lam = osc.lam[sel]
    Z = np.empty((len(sel), K), dtype=complex)
    Z[:, 0] = 1.0
    Z[:, 1:] = np.exp(lam * h)[:, None]
    np.cumprod(Z, axis=1, out=Z)
    a, b = alpha[sel], beta[sel]
    Cy = osc.Cu[sel] * (a + b * lam)
    Cd = Cy * lam
    p0, p1, p2 = osc.p0[sel], osc.p1[sel], osc.p2[sel]
    c0, c1, c2 = (a * p0 + b * p1)[:, None], (a * p1 + 2 * b * p2)[:, None], (a * p2)[:, None]
    d0, d1 = (a * p1 + 2 * b * p2)[:, None], (2 * a * p2)[:, None]
    Zr, Zi = Z.real, Z.imag
    y = c0 + tau * (c1 + tau * c2) + Cy.real[:, None] * Zr - Cy.imag[:, None] * Zi
    yd = d0 + tau * d1 + Cd.real[:, None] * Zr - Cd.imag[:, None] * Zi
    return y, yd, tau


def _window_peaks(osc, alpha, beta, tb, spacing, chunk=1 << 16):
    """Largest y = α x + β ẋ over τ in [0, tb] per scenario, refined to round-off.

    Samples at most ``spacing`` apart; every sampled local maximum within
    2|Δ²y| of the largest sample (a safe bound on how much higher the true
    maximum near it can be) is refined by bisection on the sign of ẏ (the
    true maximum near a sampled one lies within one sample of it). Returns
    (τ_max, y_max, y_min) [s, unit of y]; y_min is the smallest sample (for
    the slack flag). Scenarios with tb < 0 give −inf (empty window).
    """
    n = len(tb)
    t_best = np.zeros(n)
    y_best = np.full(n, -np.inf)
    y_low = np.full(n, np.inf)
    alpha = np.broadcast_to(np.asarray(alpha, float), (n,))
    beta = np.broadcast_to(np.asarray(beta, float), (n,))
    valid = np.flatnonzero(tb >= 0)
    if not len(valid):
        return t_best, y_best, y_low
    counts = np.ceil(tb[valid] / spacing[valid]).astype(int) + 1
    order = valid[np.argsort(counts, kind="stable")]
    counts = np.sort(counts, kind="stable")
    start, picks = 0, []
    while start < len(order):
        # scenarios sorted by their number of samples: chunks of about `chunk` values
        stop = min(len(order), start + max(1, chunk // int(counts[start])))
        while stop - start > 1 and (stop - start) * int(counts[stop - 1]) > chunk:
            stop = start + max(1, chunk // int(counts[stop - 1]))
        K = int(counts[stop - 1])
        sel = order[start:stop]
        start = stop
        y, yd, tau = _coarse(osc, alpha, beta, tb, K, sel)
        y_low[sel] = y.min(axis=1)
        # local maxima of the samples (ends count if the curve falls away from them)
        score = y.copy()
        if K > 1:
            score[:, 1:][y[:, 1:] < y[:, :-1]] = -np.inf
            score[:, :-1][y[:, :-1] < y[:, 1:]] = -np.inf
        # candidates: sampled local maxima that could hide the true maximum.
        # Near a maximum y(t*) − y_k <= ½|ÿ| h², and |Δ²y_k| ≈ |ÿ| h²; 2|Δ²y| is safe.
        score = y >= y  # all True
        if K > 1:
            score[:, 1:] &= y[:, 1:] >= y[:, :-1]
            score[:, :-1] &= y[:, :-1] >= y[:, 1:]
        d2 = np.zeros_like(y)
        if K > 2:
            d2[:, 1:-1] = np.abs(y[:, 2:] - 2.0 * y[:, 1:-1] + y[:, :-2])
            d2[:, 0], d2[:, -1] = d2[:, 1], d2[:, -2]
        top = y.max(axis=1)
        r_i, k = np.nonzero(score & (y >= top[:, None] - 2.0 * d2))
        tau_k, y_k, yd_k = tau[r_i, k], y[r_i, k], yd[r_i, k]
        go_right = (yd_k > 0) & (k < K - 1)
        go_left = (yd_k < 0) & (k > 0)
        lo = np.where(go_left, tau[r_i, np.maximum(k - 1, 0)], tau_k)
        hi = np.where(go_right, tau[r_i, np.minimum(k + 1, K - 1)], tau_k)
        picks.append((sel[r_i], tau_k, y_k, lo, hi))
    # refine all candidates together: bisection on the sign of ẏ
    sel = np.concatenate([c[0] for c in picks])
    tau_k, y_k, a, b = (np.concatenate([c[i] for c in picks]) for i in (1, 2, 3, 4))
    width = b - a
    for _ in range(_CLOSED_BISECTIONS):
        width = 0.5 * width
        mid = a + width
        _, slope = _output(osc, alpha, beta, mid, sel)
        a = np.where(slope > 0, mid, a)
    t_ref = a + 0.5 * width
    y_ref, _ = _output(osc, alpha, beta, t_ref, sel)
    better = y_ref > y_k
    y_c = np.where(better, y_ref, y_k)
    t_c = np.where(better, t_ref, tau_k)
    # the best candidate of each scenario
    order = np.lexsort((-y_c, sel))
    first = np.ones(len(order), dtype=bool)
    first[1:] = sel[order][1:] != sel[order][:-1]
    win = order[first]
    y_best[sel[win]] = y_c[win]
    t_best[sel[win]] = t_c[win]
    return t_best, y_best, y_low


def _free_window(osc, length):
    """Window after the last change of forcing: one damped period (exact, see module notes)."""
    return np.where(osc.under, np.minimum(length, osc.damped_period), length)


def _paper_lifting(P, t_end):
    """Closed form of the paper's lifting case (eqs. 23-24 with eq. 5)."""
    m1, b1, c1, m2, m3 = P["m1"], P["b1"], P["c1"], P["m2"], P["m3_lifting"]
    c_ue, b2, g, T, F_din = P["c_ue"], P["b2"], P["g"], P["T"], P["F_din"]
    n = len(m2)
    Q = m2 * g
    q1st = Q / c1
    kappa = m2 / (m2 + m3)
    m_r = m2 * m3 / (m2 + m3)
    zero, one = np.zeros(n), np.ones(n)
    t_a = np.minimum(T, t_end)
    after = T < t_end
    peaks = []
    for osc_a, alpha, beta, offset, make_b in (
        (Oscillator(m1, b1, c1, Q + F_din, 0.0, -F_din / T**2, q1st, 0.0), one, zero, 0.0,
         lambda x, v: Oscillator(m1, b1, c1, Q, 0.0, 0.0, x, v)),
        (Oscillator(m_r, b2, c_ue, kappa * F_din, 0.0, -kappa * F_din / T**2, 0.0, 0.0), c_ue, b2, Q,
         lambda x, v: Oscillator(m_r, b2, c_ue, 0.0, 0.0, 0.0, x, v)),
    ):
        spacing = osc_a.period / _SAMPLES_PER_PERIOD
        t1, y1, low1 = _window_peaks(osc_a, alpha, beta, t_a, spacing)
        x_T, v_T, _ = osc_a.state(T)
        osc_b = make_b(x_T, v_T)
        t_b = np.where(after, _free_window(osc_b, t_end - T), -1.0)
        t2, y2, low2 = _window_peaks(osc_b, alpha, beta, t_b, osc_b.period / _SAMPLES_PER_PERIOD)
        second = y2 > y1
        peaks.append((np.where(second, T + t2, t1), np.where(second, y2, y1) + offset,
                      np.minimum(low1, low2) + offset))
    (t_q1, q1_max, _), (_, S_max, S_low) = peaks
    return dict(q1_max=q1_max, t_q1=t_q1, S_max=S_max, slack=S_low < 0, events={})


def _paper_braking(P, t_end):
    """Closed form of the paper's braking case while the brake slips; then the held drum."""
    m1, b1, c1, m2, m3 = P["m1"], P["b1"], P["c1"], P["m2"], P["m3_braking"]
    c_ue, b2, g, F_k, v = P["c_ue"], P["b2"], P["g"], P["F_k"], P["v_diz"]
    n = len(m2)
    W = m2 * g
    q1st = W / c1
    kappa = m2 / (m2 + m3)
    m_r = m2 * m3 / (m2 + m3)
    girder = Oscillator(m1, b1, c1, F_k, 0.0, 0.0, q1st, 0.0)
    rope = Oscillator(m_r, b2, c_ue, kappa * (F_k - W), 0.0, 0.0, 0.0, 0.0)
    # drum speed q̇3 = v − a t − q̇1 − κ q̇2 (third line of eq. 27 integrated)
    a = (F_k - W) / (m2 + m3)
    # energy bounds on the free responses: |u̇| <= sqrt(2 E0 / m)
    V = (np.sqrt(c1 / m1) * np.abs(q1st - girder.p0)
         + kappa * np.sqrt(c_ue / m_r) * np.abs(rope.p0))
    stops = a > 0
    a_safe = np.where(stops, a, 1.0)
    lo = np.where(stops, np.maximum(0.0, (v - V) / a_safe), np.inf)
    hi = np.where(stops, np.minimum(t_end, (v + V) / a_safe), -np.inf)
    t_stop = np.full(n, np.inf)

    def drum_speed(t, sel):
        col = (lambda arr: arr[sel][:, None]) if t.ndim == 2 else (lambda arr: arr[sel])
        return col(v) - col(a) * t - _v(girder, t, sel) - col(kappa) * _v(rope, t, sel)

    look = np.flatnonzero(stops & (lo <= hi))
    spacing = np.minimum(girder.period, rope.period) / _SAMPLES_PER_PERIOD
    counts = np.ceil((hi - lo)[look] / spacing[look]).astype(int) + 2
    look, counts = look[np.argsort(counts, kind="stable")], np.sort(counts, kind="stable")
    start, found, brackets = 0, [], []
    while start < len(look):   # chunks of about 2^16 samples, as in _window_peaks
        stop = min(len(look), start + max(1, (1 << 16) // int(counts[start])))
        while stop - start > 1 and (stop - start) * int(counts[stop - 1]) > 1 << 16:
            stop = start + max(1, (1 << 16) // int(counts[stop - 1]))
        sel, K = look[start:stop], int(counts[stop - 1])
        start = stop
        tt = lo[sel][:, None] + (hi - lo)[sel][:, None] * np.linspace(0.0, 1.0, K)[None, :]
        hit = drum_speed(tt, sel) <= 0.0
        has, k = hit.any(axis=1), np.argmax(hit, axis=1)
        t_stop[sel[has & (k == 0)]] = lo[sel[has & (k == 0)]]
        ok = has & (k > 0)
        found.append(sel[ok])
        brackets.append((tt[ok, k[ok] - 1], tt[ok, k[ok]]))
    if found and sum(len(f) for f in found):
        # the first sample with q̇3 <= 0 and the one before bracket the drum stop
        sel = np.concatenate(found)
        ta, tb = (np.concatenate([b[i] for b in brackets]) for i in (0, 1))
        for _ in range(_CLOSED_BISECTIONS):
            mid = 0.5 * (ta + tb)
            pos = drum_speed(mid, sel) > 0
            ta, tb = np.where(pos, mid, ta), np.where(pos, tb, mid)
        t_stop[sel] = 0.5 * (ta + tb)
    t_e = np.minimum(t_stop, t_end)
    out = []
    for osc, alpha, beta, offset in ((girder, np.ones(n), np.zeros(n), 0.0), (rope, c_ue, b2, W)):
        tw = _free_window(osc, t_e)
        t1, y1, low = _window_peaks(osc, alpha, beta, tw, osc.period / _SAMPLES_PER_PERIOD)
        out.append((t1, y1 + offset, low + offset))
    (t_q1, q1_max, _), (_, S_max, S_low) = out
    result = dict(q1_max=q1_max, t_q1=t_q1, S_max=S_max, slack=S_low < 0,
                  events={"drum_stop": np.where(t_stop <= t_end, t_stop, np.nan)})
    held = np.flatnonzero(t_stop < t_end)
    if len(held):
        sub = {name: val[held] for name, val in P.items()}
        ts = t_stop[held]
        x1, v1, _ = girder.state(ts, held)
        x2, v2, _ = rope.state(ts, held)
        q3 = v[held] * ts - 0.5 * a[held] * ts**2 - (x1 - q1st[held]) - kappa[held] * x2
        x0 = np.stack([x1, x2, q3, v1, v2, np.zeros(len(held))], axis=1)
        held_phase = crane_phases(SimpleNamespace(**sub), "braking", "paper")[1]
        stages = _stages((held_phase,), len(held))
        M = mass_matrix(sub["m1"], sub["m2"], sub["m3_braking"], "braking", "paper")
        prior = np.stack([q1_max[held], S_max[held]], axis=1)
        r = _run_batch(stages, x0, ts, np.full(len(held), float(t_end)), sub, M, prior)
        better = r["q1_max"] > q1_max[held]
        result["q1_max"][held] = np.where(better, r["q1_max"], q1_max[held])
        result["t_q1"][held] = np.where(better, r["t_q1"], t_q1[held])
        result["S_max"][held] = np.maximum(S_max[held], r["S_max"])
        result["slack"][held] |= r["slack"]
    return result


def _v(osc, t, sel):
    return osc.state(t, sel)[1]


# -- batched matrix exponentials ----------------------------------------------------
@dataclass
class _Stage:
    """One phase for all scenarios: ẏ = G y, y = (x, 1, t, t²), t the time [s]."""

    name: str
    G: np.ndarray                       # (n, 9, 9)
    t_switch: np.ndarray | None = None  # (n,) time of the hand-over by time [s]
    next_time: int = -1
    event: np.ndarray | None = None     # (n, 6): the phase ends when event·x falls through 0
    next_event: int = -1
    event_name: str = ""
    stop_drum: bool = False             # at the event q̇3 = 0 (the brake sticks)
    locked: bool | None = None          # last phase: drum locked/prescribed (True) or free (False)
    f: np.ndarray | None = None         # (n, 3, 3) generalized forces, columns 1, t, t² [N, N/s, N/s^2]


def _taylor_matrix(G, h):
    """exp(G h) for a batch by its Taylor series (Horner), ρ h <= 0.4."""
    X = G * h[:, None, None]
    eye = np.eye(G.shape[-1])
    R = eye + X / _TAYLOR_ORDER
    for j in range(_TAYLOR_ORDER - 1, 0, -1):
        R = eye + (X @ R) / j
    return R


def _terms(G, y):
    """Y[:, j] = G^j y / j!, j = 0..order: exp(G s) y = Σ s^j Y_j."""
    Y = np.empty((y.shape[0], _TAYLOR_ORDER + 1, y.shape[1]))
    Y[:, 0] = y
    for j in range(1, _TAYLOR_ORDER + 1):
        Y[:, j] = np.einsum("kij,kj->ki", G, Y[:, j - 1]) / j
    return Y


def _horner(C, s):
    """Σ_j C[:, j] s^j for each row; C (k, J+1[, d]), s (k,)."""
    powers = s[:, None] ** np.arange(C.shape[1])[None, :]
    if C.ndim == 2:
        return np.einsum("kj,kj->k", C, powers)
    return np.einsum("kjd,kj->kd", C, powers)


def _poly_root(c, width):
    """s in [0, width] where Σ c_j s^j falls through 0, for c(0) > 0 >= c(width).

    Bisection to width/4096, then Newton's method kept inside the bracket
    (quadratic convergence: three steps reach round-off).
    """
    lo, span = np.zeros(len(width)), width.copy()
    for _ in range(12):
        span = 0.5 * span
        mid = lo + span
        lo = np.where(_horner(c, mid) > 0, mid, lo)
    hi = lo + span
    d = _slope_coeffs(c)
    s = lo + 0.5 * span
    for _ in range(3):
        slope = _horner(d, s)
        step = np.divide(_horner(c, s), slope, out=np.zeros_like(s), where=slope != 0)
        s = np.clip(s - step, lo, hi)
    return s


def _slope_coeffs(c):
    """Coefficients of d/ds of Σ c_j s^j."""
    return c[:, 1:] * np.arange(1, c.shape[1])[None, :]


def _stages(phases, n):
    """The model's phases (:mod:`crane.physics.model`, :mod:`crane.physics.liftoff`) as stages
    of a batch of n scenarios: their augmented matrices (:func:`crane.numerics.exact.augmented`)
    and hand-overs, broadcast to the batch."""
    stages = []
    for ph in phases:
        G = np.broadcast_to(augmented(ph.A, ph.forcing), (n, 9, 9))
        stages.append(_Stage(
            ph.name, G,
            t_switch=None if ph.next_by_time is None else np.broadcast_to(np.asarray(ph.until, float), (n,)),
            next_time=-1 if ph.next_by_time is None else ph.next_by_time,
            event=None if ph.event is None else np.broadcast_to(ph.event, (n, 6)),
            next_event=-1 if ph.next_by_event is None else ph.next_by_event,
            event_name=ph.event_name, stop_drum=ph.stops_drum,
            locked=(DRUM in ph.constraints) if ph.is_last else None,
            f=np.broadcast_to(ph.generalized_force, (n, 3, 3))))
    return stages


def _first_root(c, width):
    """s in (0, width] where the event polynomial Σ c_j s^j falls through 0."""
    return _poly_root(c, width)


def _energy(x, M, c1, c_ue, q1_eq, q2_eq, V):
    """E = ½ uᵀMu + ½ c1 (q1 − q1eq)² + ½ c_ue (q2 − q2eq)², u = q̇ − V e3 [J]."""
    u = x[:, 3:6].copy()
    u[:, 2] -= V
    E = (0.5 * np.einsum("ki,kij,kj->k", u, M, u)
         + 0.5 * c1 * (x[:, 0] - q1_eq) ** 2 + 0.5 * c_ue * (x[:, 1] - q2_eq) ** 2)
    return np.maximum(E, 0.0)


class _Active:
    """Per-scenario arrays of the scenarios still stepping (compressed together)."""

    def __init__(self, **arrays):
        self.__dict__.update(arrays)

    def keep(self, mask):
        for name, value in self.__dict__.items():
            setattr(self, name, value[mask])


def _run_batch(stages, x0, t0, t_end, P, M, prior=None, t_anchor=None):
    """Step all scenarios through their stages; peaks of q1 and S, event times.

    Parameters
    ----------
    stages : list of _Stage
    x0 : ndarray, shape (n, 6)
        State at t0 [m, m/s].
    t0, t_end : ndarray, shape (n,)
        Start and end of each scenario's window [s].
    P : dict
        Parameter arrays (n,) of the scenarios.
    M : ndarray, shape (n, 3, 3)
        Mass matrix [kg] (energy bounds).
    prior : ndarray, shape (n, 2), optional
        Peaks of q1 [m] and S [N] found before t0 (they let the bounds stop early).
    t_anchor : ndarray, shape (n,), optional
        A time [s] that must fall on the grid (T, where the drive law switches).

    Notes
    -----
    Samples are the grid points t0 + k h, the events and t_end. A sampled
    local maximum of an output that could hide a value above the best so far
    (within 2|Δ²y| of it) is refined at once, on the segments on either side,
    by bisection on the slope of the Taylor polynomial about that sample. Scenarios leave the loop at t_end or
    when an energy bound shows that no later value can beat their peaks;
    a scenario whose drum is braking (constant forcing, event q̇3 = 0) jumps
    ahead to shortly before the drum can stop once its bounds allow it.
    """
    n = x0.shape[0]
    c1, c_ue, b2 = P["c1"], P["c_ue"], P["b2"]
    W = P["m2"] * P["g"]
    off_S = c_ue * (W / c_ue)            # S = c_ue (q2 + f_st) + b2 q̇2, f_st = m2 g / c_ue
    rows = np.zeros((n, 2, 6))
    rows[:, 0, 0] = 1.0
    rows[:, 1, 1], rows[:, 1, 4] = c_ue, b2
    offset = np.stack([np.zeros(n), off_S], axis=1)
    prior = np.full((n, 2), -np.inf) if prior is None else np.asarray(prior, dtype=float)

    Gs = np.stack([s.G for s in stages])                       # (stages, n, 9, 9)
    rho = np.max([np.abs(np.linalg.eigvals(s.G[:, :6, :6])).max(axis=1) for s in stages], axis=0)
    h = _RHO_STEP / np.maximum(rho, 1e-12)
    h = np.minimum(h, np.maximum(t_end - t0, 1e-12))
    if t_anchor is not None:
        span = t_anchor - t0
        fit = np.isfinite(span) & (span > 0)
        h = np.where(fit, span / np.ceil(np.where(fit, span, 1.0) / h), h)
    Phis = np.stack([_taylor_matrix(s.G, h) for s in stages])
    events = np.stack([s.event if s.event is not None else np.zeros((n, 6)) for s in stages])
    t_switch = np.stack([s.t_switch if s.t_switch is not None else np.full(n, np.inf) for s in stages])
    next_time = np.array([s.next_time for s in stages])
    next_event = np.array([s.next_event for s in stages])
    stop_drum = np.array([s.stop_drum for s in stages])
    final = np.array([s.locked is not None for s in stages])
    locked = np.array([bool(s.locked) for s in stages])
    # a braking drum: constant forcing, event q̇3 falls through 0 (jumps allowed)
    coast = np.array([s.stop_drum and s.t_switch is None and s.f is not None
                      and not np.any(s.f[:, :, 1:]) for s in stages])
    names = sorted({s.event_name for s in stages if s.event_name})
    stage_event = np.array([s.event_name for s in stages], dtype=object)
    event_t = {name: np.full(n, np.nan) for name in names}
    q1_eq = W / c1
    Minv = np.linalg.inv(M)
    inv22_free = Minv[:, 1, 1]
    inv22_locked = M[:, 0, 0] / (M[:, 0, 0] * M[:, 1, 1] - M[:, 0, 1] ** 2)
    w_drum = np.stack([M[:, 2, 0], M[:, 2, 1], np.zeros(n)], axis=1)
    drum_mix = np.sqrt(np.einsum("ki,kij,kj->k", w_drum, Minv, w_drum))   # sqrt(wᵀM⁻¹w)

    # results (full size) and the scenarios still stepping (compressed)
    res = dict(best=np.full((n, 2), -np.inf), bt=np.zeros((n, 2)), low=np.full(n, np.inf))
    y0 = np.concatenate([x0, np.ones((n, 1)), t0[:, None], t0[:, None] ** 2], axis=1)
    a = _Active(i=np.arange(n), y=y0, t=t0.copy(), ph=np.zeros(n, dtype=int), steps=np.zeros(n),
                t0=t0.copy(), h=h.copy(), te=t_end.copy(), Phi=Phis[0].copy(), ev=events[0].copy(),
                tsw=t_switch[0].copy(), c_ue=c_ue.copy(), b2=b2.copy(), off=off_S.copy(),
                best=res["best"].copy(), bt=res["bt"].copy(), low=res["low"].copy(),
                # the previous sample: state, time, values, the segment before it
                yp=y0.copy(), tp=t0.copy(), pbp=np.full(n, -1), lbp=np.zeros(n),
                vp=np.full((n, 2), -np.inf), vpp=np.full((n, 2), -np.inf),
                g=np.einsum("kj,kj->k", events[0], x0), dead=np.zeros(n, dtype=bool))

    def outputs(k, y):
        return y[:, 0], a.c_ue[k] * y[:, 1] + a.b2[k] * y[:, 4] + a.off[k]

    def refine(k, j, right_stage, right_len):
        """Peak of output j near the previous sample of scenarios k (both segments)."""
        gi = a.i[k]
        val, t_c = a.vp[k, j].copy(), a.tp[k].copy()
        for side, stage, width in ((+1, right_stage, right_len), (-1, a.pbp[k], a.lbp[k])):
            look = np.flatnonzero((width > 0) & (stage >= 0))
            if not len(look):
                continue
            Y = _terms(Gs[stage[look], gi[look]], a.yp[k[look]])
            c = np.einsum("kjm,km->kj", Y[:, :, :6], rows[gi[look], j])
            if side < 0:   # σ = −s: the polynomial in the time before the sample
                c = c * (-1.0) ** np.arange(c.shape[1])[None, :]
            d = _slope_coeffs(c)
            w = width[look]
            rising = d[:, 0] > 0
            at_end = _horner(d, w) > 0
            s = w.copy()
            inner = np.flatnonzero(rising & ~at_end)
            if len(inner):
                s[inner] = _poly_root(d[inner], w[inner])
            v = _horner(c, s) + offset[gi[look], j]
            better = rising & (v > val[look])
            val[look[better]] = v[better]
            t_c[look[better]] = a.tp[k[look[better]]] + side * s[better]
        up = val > a.best[k, j]
        a.best[k[up], j], a.bt[k[up], j] = val[up], t_c[up]

    def sample(k, y, t, stage, length):
        """A new sample at positions k (None: all); [tp, t] was governed by ``stage``
        (``length`` 0: not to be refined across, nothing there can beat the peaks).

        A sampled local maximum is refined when it could hide a peak above the
        best so far: near a maximum y(t*) − y_k <= ½|ÿ|h² and |Δ²y| ≈ |ÿ|h².
        """
        sel = slice(None) if k is None else k
        for j, val in enumerate(outputs(sel, y)):
            vp, vpp = a.vp[sel, j], a.vpp[sel, j]
            curv = np.abs(val - 2.0 * vp + np.where(np.isfinite(vpp), vpp, vp))
            cand = np.flatnonzero((vp >= vpp) & (vp >= val) & (vp >= a.best[sel, j] - 2.0 * curv))
            if len(cand):
                refine(cand if k is None else k[cand], j, stage[cand], length[cand])
            a.vpp[sel, j], a.vp[sel, j] = vp, val
            if j == 1:
                a.low[sel] = np.minimum(a.low[sel], val)
        a.yp[sel], a.tp[sel], a.pbp[sel], a.lbp[sel] = y, t, stage, length

    def set_stage(k, stage):
        a.ph[k] = stage
        a.Phi[k] = Phis[stage, a.i[k]]
        a.ev[k] = events[stage, a.i[k]]
        a.tsw[k] = t_switch[stage, a.i[k]]

    a.vp[:, 0], a.vp[:, 1] = outputs(slice(None), y0)
    a.low = np.minimum(a.low, a.vp[:, 1])
    count = 0
    while len(a.i):
        count += 1
        t_next = np.minimum(a.t0 + (a.steps + 1) * a.h, a.te)
        r = t_next - a.t
        y_new = np.einsum("kij,kj->ki", a.Phi, a.y)
        part = np.flatnonzero(np.abs(r - a.h) > 1e-9 * a.h)
        if len(part):
            y_new[part] = _horner(_terms(Gs[a.ph[part], a.i[part]], a.y[part]), r[part])
        pb_end, lb_end = a.ph.copy(), r.copy()
        g1 = np.einsum("kj,kj->k", a.ev, y_new[:, :6])
        cross = np.flatnonzero((a.g > 0) & (g1 <= 0))
        if len(cross):
            gi, old = a.i[cross], a.ph[cross]
            Y = _terms(Gs[old, gi], a.y[cross])
            s = _first_root(np.einsum("kjm,km->kj", Y[:, :, :6], a.ev[cross]), r[cross])
            y_ev = _horner(Y, s)
            y_ev[stop_drum[old], 5] = 0.0
            for name in names:
                mine = stage_event[old] == name
                event_t[name][gi[mine]] = a.t[cross][mine] + s[mine]
            new = next_event[old]
            sample(cross, y_ev, a.t[cross] + s, old, s)
            set_stage(cross, new)
            rem = r[cross] - s
            y_new[cross] = _horner(_terms(Gs[new, gi], y_ev), rem)
            pb_end[cross], lb_end[cross] = new, rem
        a.t = t_next
        a.steps += 1
        a.y = y_new
        a.g = g1
        a.y[:, 7], a.y[:, 8] = a.t, a.t * a.t
        sw = np.flatnonzero(a.t >= a.tsw - 1e-9 * a.h)
        if len(sw):
            set_stage(sw, next_time[a.ph[sw]])
        changed = np.union1d(cross, sw) if len(cross) and len(sw) else (cross if len(cross) else sw)
        if len(changed):   # the event function of the new stage
            a.g[changed] = np.einsum("kj,kj->k", a.ev[changed], a.y[changed, :6])
        sample(None, a.y, a.t, pb_end, lb_end)
        done = a.t >= a.te - 1e-12 * np.maximum(a.te, 1.0)
        if count % 8 == 0:
            top = np.maximum(a.best, prior[a.i])
            # the last stage: no later value can beat the peaks
            cand = np.flatnonzero(final[a.ph] & ~done)
            if len(cand):
                gi, x = a.i[cand], a.y[cand, :6]
                lk = locked[a.ph[cand]]
                V = np.where(lk, x[:, 5], np.einsum("kj,kj->k", M[gi, 2, :], x[:, 3:6]) / M[gi, 2, 2])
                E = _energy(x, M[gi], c1[gi], c_ue[gi], q1_eq[gi], 0.0, V)
                inv22 = np.where(lk, inv22_locked[gi], inv22_free[gi])
                dS = np.sqrt(2 * E) * (np.sqrt(c_ue[gi]) + b2[gi] * np.sqrt(inv22))
                ok = ((q1_eq[gi] + np.sqrt(2 * E / c1[gi]) <= top[cand, 0]) & (W[gi] + dS <= top[cand, 1])
                      & ((W[gi] - dS >= 0) | (a.low[cand] < 0)))
                done[cand[ok]] = True
            # a braking drum: jump to shortly before it can stop
            cand = np.flatnonzero(coast[a.ph] & ~done)
            if len(cand):
                gi, x, st = a.i[cand], a.y[cand, :6], a.ph[cand]
                f = np.stack([stages[s_].f[g_, :, 0] for s_, g_ in zip(st, gi)])
                Mi = M[gi]
                acc = f[:, 2] / Mi[:, 2, 2]                       # rigid deceleration of the drum
                q1e = (f[:, 0] - Mi[:, 0, 2] * acc) / c1[gi]
                q2e = (f[:, 1] - Mi[:, 1, 2] * acc) / c_ue[gi]
                p3 = np.einsum("kj,kj->k", Mi[:, 2, :], x[:, 3:6])
                E = _energy(x, Mi, c1[gi], c_ue[gi], q1e, q2e, p3 / Mi[:, 2, 2])
                dS = np.sqrt(2 * E) * (np.sqrt(c_ue[gi]) + b2[gi] * np.sqrt(inv22_free[gi]))
                S_e = W[gi] + c_ue[gi] * q2e
                ok = ((q1e + np.sqrt(2 * E / c1[gi]) <= top[cand, 0]) & (S_e + dS <= top[cand, 1])
                      & ((S_e - dS >= 0) | (a.low[cand] < 0)) & (f[:, 2] < 0))
                # q̇3 >= (p3 + f3 (t − t_now) − sqrt(2E wᵀM⁻¹w)) / M33 > 0 until t_safe
                spare = (p3 - np.sqrt(2 * E) * drum_mix[gi]) / np.where(f[:, 2] < 0, -f[:, 2], 1.0)
                t_safe = np.minimum(a.t[cand] + spare, a.te[cand])
                k = np.floor((t_safe - a.t[cand]) / a.h[cand]) - 1
                jump = ok & (k >= 4) & (a.t[cand] + k * a.h[cand] < a.tsw[cand])
                if jump.any():
                    j_ = cand[jump]
                    a.y[j_] = power_apply(a.Phi[j_], a.y[j_], k[jump])
                    a.steps[j_] += k[jump]
                    a.t[j_] = np.minimum(a.t0[j_] + a.steps[j_] * a.h[j_], a.te[j_])
                    a.y[j_, 7], a.y[j_, 8] = a.t[j_], a.t[j_] ** 2
                    # nothing in between can beat the peaks: the segment is not refined
                    sample(j_, a.y[j_], a.t[j_], a.ph[j_], np.zeros(len(j_)))
        newly = np.flatnonzero(done & ~a.dead)
        if len(newly):
            for j in (0, 1):   # the last sample, if the curve rose into it
                rising = newly[a.vp[newly, j] >= a.vpp[newly, j]]
                if len(rising):
                    refine(rising, j, np.full(len(rising), -1), np.zeros(len(rising)))
            gi = a.i[newly]
            for name in ("best", "bt", "low"):
                res[name][gi] = getattr(a, name)[newly]
            a.dead[newly] = True
            # finished scenarios ride along until a quarter of them can be dropped
            if 4 * a.dead.sum() >= len(a.dead):
                a.keep(~a.dead)
    return dict(q1_max=res["best"][:, 0], t_q1=res["bt"][:, 0], S_max=res["best"][:, 1],
                slack=res["low"] < 0, events=event_t)


def _batch(P, case, variant, drive, t_end):
    p = SimpleNamespace(**P)
    n = len(P["m2"])
    if case == "liftoff":
        phases, x0 = liftoff_phases(p, drive), liftoff_initial_state(p, drive)
        M = mass_matrix(p.m1, p.m2, p.m3_lifting, "lifting", "rope-loaded")
    else:
        phases, x0 = crane_phases(p, case, variant), crane_initial_state(p, case)
        M = mass_matrix(p.m1, p.m2, p.m3_lifting if case == "lifting" else p.m3_braking, case, variant)
    stages = _stages(phases, n)
    # the drive law switches at T: T must fall on the grid
    anchor = P["T"] if any(ph.next_by_time is not None for ph in phases) else None
    x0 = np.broadcast_to(x0, (n, 6)).copy()
    r = _run_batch(stages, x0, np.zeros(n), np.full(n, float(t_end)), P, M, t_anchor=anchor)
    if case == "braking":
        r["events"].setdefault("drum_stop", np.full(n, np.nan))
    if case == "liftoff":
        r["events"].setdefault("liftoff", np.full(n, np.nan))
    return r


# -- public ---------------------------------------------------------------------------
def sweep(params, case="lifting", *, variant="paper", drive="speed", t_end=None,
          fast_path="auto", **axes):
    """Dynamic factors of ``case`` over the grid of two sliders.

    Parameters
    ----------
    params : CraneParameters
        The reference set; each scenario is ``params.varied(**point)``.
    case : {"lifting", "braking", "liftoff"}
    variant : {"paper", "rope-loaded"}
        Lifting and braking; lift-off is always rope-loaded
        (:class:`crane.physics.liftoff.LiftoffModel`).
    drive : {"speed", "force"}
        Lift-off only.
    t_end : float, optional
        End of the window [s]; default as :func:`crane.numerics.solvers.solve`.
    fast_path : {"auto", "closed-form", "batch"}
        ``"auto"``: the closed form for the paper's model, batched matrix
        exponentials otherwise (see the module notes).
    **axes : array_like
        Exactly two sliders (``T`` [s], ``t_k`` [s], ``rope_length`` [m],
        ``load`` [kg], ``speed`` [m/s]) with 1-D values; the first is the
        row axis.

    Returns
    -------
    Sweep

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> s = sweep(CraneParameters.from_table1(), "lifting", T=[1.5], load=[250.0])
    >>> round(float(s.psi_girder[0, 0]), 3)
    1.473
    """
    check_choice("case", case, CASES)
    check_choice("fast_path", fast_path, FAST_PATHS)
    if case == "liftoff":
        check_choice("drive", drive, DRIVES)
        variant = "rope-loaded"
    else:
        check_choice("variant", variant, VARIANTS)
    if len(axes) != 2:
        raise CraneInputError(f"sweep needs exactly two sliders, got {sorted(axes)}; valid: {', '.join(SLIDERS)}")
    (x_name, x), (y_name, y) = axes.items()
    x = np.atleast_1d(np.asarray(x, dtype=float))
    y = np.atleast_1d(np.asarray(y, dtype=float))
    if x.ndim != 1 or y.ndim != 1:
        raise CraneInputError(f"the values of {x_name} and {y_name} must be 1-D")
    t_end = DEFAULT_T_END[case] if t_end is None else t_end
    if not (isinstance(t_end, (int, float)) and math.isfinite(t_end) and t_end > 0):
        raise CraneInputError(f"t_end must be a finite number > 0 s, got {t_end!r}")
    X, Y = np.meshgrid(x, y, indexing="ij")
    grid = vary(params, **{x_name: X, y_name: Y})
    P = {k: v.ravel() for k, v in grid.items()}
    n = X.size
    closed = variant == "paper" and case in ("lifting", "braking")
    if fast_path == "closed-form" and not closed:
        raise CraneInputError(f"fast_path 'closed-form' applies to the paper's lifting and braking, "
                              f"not to case {case!r}, variant {variant!r}")
    use_closed = closed and fast_path != "batch"
    valid = np.ones(n, dtype=bool)
    if case == "liftoff" and drive == "speed":
        # LiftoffModel rejects these: the dashpot alone carries the load at the step
        valid = P["b2"] * P["v_diz"] < P["m2"] * P["g"]
    sub = {k: v[valid] for k, v in P.items()}
    if not valid.any():
        r = None
    elif use_closed:
        r = (_paper_lifting if case == "lifting" else _paper_braking)(sub, float(t_end))
    else:
        r = _batch(sub, case, variant, drive, float(t_end))

    def full(key, fill=np.nan, dtype=float):
        out = np.full(n, fill, dtype=dtype)
        if r is not None:
            out[valid] = r[key]
        return out.reshape(X.shape)

    q1st = (P["m2"] * P["g"] / P["c1"]).reshape(X.shape)
    W = (P["m2"] * P["g"]).reshape(X.shape)
    q1_max, S_max = full("q1_max"), full("S_max")
    names = {"braking": ("drum_stop",), "liftoff": ("liftoff",)}.get(case, ())
    events = {}
    for name in names:
        out = np.full(n, np.nan)
        if r is not None:
            out[valid] = r["events"][name]
        events[name] = out.reshape(X.shape)
    return Sweep(case=case, variant=variant, drive=drive if case == "liftoff" else None,
                 x_name=x_name, y_name=y_name, x=x, y=y,
                 psi_girder=q1_max / q1st, q1_max_m=q1_max, t_q1_max_s=full("t_q1"),
                 q1_static_m=q1st, rope_force_max_N=S_max, psi_rope=S_max / W,
                 rope_slack=full("slack", False, bool), events=events,
                 fast_path="closed-form" if use_closed else "batch", t_end=float(t_end))


def sweep_T_load(params, T, load, *, variant="paper", t_end=None, fast_path="auto"):
    """Lifting over acceleration time T [s] × load m2 [kg]; see :func:`sweep`.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> s = sweep_T_load(CraneParameters.from_table1(), [0.75, 1.5], [250.0])
    >>> s.psi_girder.round(3).ravel().tolist()
    [1.946, 1.473]
    """
    return sweep(params, "lifting", variant=variant, t_end=t_end, fast_path=fast_path, T=T, load=load)


def sweep_tk_speed(params, t_k, speed, *, variant="paper", t_end=None, fast_path="auto"):
    """Braking while lowering over braking time t_k [s] × speed v [m/s]; see :func:`sweep`.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> s = sweep_tk_speed(CraneParameters.from_table1(), [1.0], [0.14])
    >>> round(float(s.psi_girder[0, 0]), 3), round(float(s.events["drum_stop"][0, 0]), 2)
    (1.037, 5.83)
    """
    return sweep(params, "braking", variant=variant, t_end=t_end, fast_path=fast_path, t_k=t_k, speed=speed)


def sweep_speed_rope_length(params, speed, rope_length, *, case="lifting", variant="paper",
                            drive="speed", t_end=None, fast_path="auto"):
    """Lifting or lift-off over hoisting speed v [m/s] × rope length l [m]; see :func:`sweep`.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> s = sweep_speed_rope_length(CraneParameters.from_table1(), [0.14], [1.5], case="liftoff")
    >>> round(float(s.psi_rope[0, 0]), 4), round(float(s.events["liftoff"][0, 0]), 5)
    (1.5057, 0.03125)
    """
    return sweep(params, case, variant=variant, drive=drive, t_end=t_end, fast_path=fast_path,
                 speed=speed, rope_length=rope_length)
