"""The sweeps' batched path: many scenarios stepped together through the model's phases.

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

Peaks are refined as described in :mod:`crane.numerics.sweeps`: every sampled
local maximum that could hide a higher value is refined by bisection and
Newton's method on the slope of the Taylor polynomial of the output about that
sample, on the segments on either side.
"""
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from crane.numerics.exact import augmented, power_apply
from crane.physics.liftoff import liftoff_initial_state, liftoff_phases
from crane.physics.model import DRUM, crane_initial_state, crane_phases, mass_matrix

_TAYLOR_ORDER = 20      # terms of the Taylor series of exp(G s), ρ s <= 0.4
_RHO_STEP = 0.4         # ρ(A) h of the batched path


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


def taylor_matrix(G, h):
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


def stages_of(phases, n):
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


def run_batch(stages, x0, t0, t_end, P, M, prior=None, t_anchor=None):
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
    Phis = np.stack([taylor_matrix(s.G, h) for s in stages])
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


def batch_peaks(P, case, variant, drive, t_end):
    p = SimpleNamespace(**P)
    n = len(P["m2"])
    if case == "liftoff":
        phases, x0 = liftoff_phases(p, drive), liftoff_initial_state(p, drive)
        M = mass_matrix(p.m1, p.m2, p.m3_lifting, "lifting", "rope-loaded")
    else:
        phases, x0 = crane_phases(p, case, variant), crane_initial_state(p, case)
        M = mass_matrix(p.m1, p.m2, p.m3_lifting if case == "lifting" else p.m3_braking, case, variant)
    stages = stages_of(phases, n)
    # the drive law switches at T: T must fall on the grid
    anchor = P["T"] if any(ph.next_by_time is not None for ph in phases) else None
    x0 = np.broadcast_to(x0, (n, 6)).copy()
    r = run_batch(stages, x0, np.zeros(n), np.full(n, float(t_end)), P, M, t_anchor=anchor)
    if case == "braking":
        r["events"].setdefault("drum_stop", np.full(n, np.nan))
    if case == "liftoff":
        r["events"].setdefault("liftoff", np.full(n, np.nan))
    return r
