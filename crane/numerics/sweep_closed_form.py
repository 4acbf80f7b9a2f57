"""The sweeps' closed form of the paper's model (lifting, and lowering while the brake slips).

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
"""
from types import SimpleNamespace

import numpy as np

from crane.numerics.sweep_batch import run_batch, stages_of
from crane.physics.model import crane_phases, mass_matrix
from crane.physics.oscillator import Oscillator

_SAMPLES_PER_PERIOD = 16  # samples per undamped period
_CLOSED_BISECTIONS = 36  # interval/2^36: the value is exact to round-off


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


def paper_lifting(P, t_end):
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


def paper_braking(P, t_end):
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
        stages = stages_of((held_phase,), len(held))
        M = mass_matrix(sub["m1"], sub["m2"], sub["m3_braking"], "braking", "paper")
        prior = np.stack([q1_max[held], S_max[held]], axis=1)
        r = run_batch(stages, x0, ts, np.full(len(held), float(t_end)), sub, M, prior)
        better = r["q1_max"] > q1_max[held]
        result["q1_max"][held] = np.where(better, r["q1_max"], q1_max[held])
        result["t_q1"][held] = np.where(better, r["t_q1"], t_q1[held])
        result["S_max"][held] = np.maximum(S_max[held], r["S_max"])
        result["slack"][held] |= r["slack"]
    return result


def _v(osc, t, sel):
    return osc.state(t, sel)[1]
