"""Exact solution of a phase through the matrix exponential.

In a phase, ẋ = A x + c0 + c1 t + c2 t². With w = (1, t, t²), ẇ = N w, the
augmented state y = (x, w) obeys ẏ = G y with G = [[A, C], [0, N]], so
y(t0 + τ) = exp(G τ) y(t0) exactly (the forcing is a polynomial). On a uniform
grid the solution is propagated by Φ = exp(G Δt): y_{k+1} = Φ y_k, evaluated for
all samples at once by doubling (Φ, Φ², Φ⁴, ... applied to blocks of samples).
The sweeps (:mod:`crane.numerics.sweeps`) step batches of scenarios with the
same augmented matrices (:func:`augmented`) and jump ahead with :func:`power_apply`.

Reference: C. Van Loan, "Computing integrals involving the matrix
exponential", IEEE Trans. Automatic Control 23 (1978) 395-404.
"""
import numpy as np
from scipy.linalg import expm
from scipy.optimize import brentq

#: ẇ = N w for w = (1, τ, τ²).
_N = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 2.0, 0.0]])


def augmented(A, forcing):
    """G = [[A, C], [0, N]], shape (..., 9, 9), for a phase's A (..., 6, 6) and forcing (..., 6, m)."""
    n, m = A.shape[-1], forcing.shape[-1]
    lead = np.broadcast_shapes(A.shape[:-2], forcing.shape[:-2])
    G = np.zeros(lead + (n + m, n + m))
    G[..., :n, :n] = A
    G[..., :n, n:] = forcing
    G[..., n:, n:] = _N[:m, :m]
    return G


def augmented_state(x, t):
    """y = (x, 1, t, t²) for states x (..., 6) at times t [s]."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    t = np.broadcast_to(t, x.shape[:-1])
    return np.concatenate([x, np.ones(t.shape + (1,)), t[..., None], (t * t)[..., None]], axis=-1)


def propagate(Phi, y_first, count):
    """Columns y_first, Φ y_first, ..., Φ^(count-1) y_first, by doubling."""
    Y = np.empty((y_first.shape[0], count))
    if count == 0:
        return Y
    Y[:, 0] = y_first
    power, filled = Phi, 1
    while filled < count:
        take = min(filled, count - filled)
        Y[:, filled:filled + take] = power @ Y[:, :take]
        filled += take
        power = power @ power
    return Y


def power_apply(Phi, y, k):
    """Φ^k y for a batch (Φ (c, 9, 9), y (c, 9), k (c,) whole numbers >= 0), by binary powers.

    The same squarings as :func:`propagate`, kept only where k has a bit set.
    """
    out, power, k = y.copy(), Phi.copy(), np.asarray(k).astype(np.int64).copy()
    while True:
        odd = np.flatnonzero(k & 1)
        if len(odd):
            out[odd] = np.einsum("kij,kj->ki", power[odd], out[odd])
        k >>= 1
        if not k.any():
            return out
        power = power @ power


def state_at(phase, t0, x0, s):
    """The exact state [m, m/s] a time s [s] after (t0, x0) in a phase: exp(G s) y(t0)."""
    G = augmented(phase.A, phase.forcing)
    return (expm(G * s) @ augmented_state(x0, t0))[: x0.shape[0]]


def peak_in_step(phase, t0, x0, width, row):
    """Largest value of an output row·y over [t0, t0 + width] of one phase, on the exact solution.

    Parameters
    ----------
    phase : Phase
    t0 : float
        Start of the interval [s].
    x0 : ndarray, shape (6,)
        State at t0.
    width : float
        Length of the interval [s], inside the phase.
    row : ndarray, shape (9,)
        The output as a linear function of y = (x, 1, t, t²): e.g. q1 = (1, 0, ...), the rope
        force S = c_ue (q2 + f_st) + b2 q̇2.

    Returns
    -------
    (t_peak, value) : (float, float)
        Where the output's slope row·G·y falls through zero inside the interval, found by
        Brent's method on the exact solution (as the drum stop is); else the larger end.
    """
    G = augmented(phase.A, phase.forcing)
    y0 = augmented_state(x0, t0)
    slope_row = row @ G
    y_end = expm(G * width) @ y0
    ends = [(t0, float(row @ y0)), (t0 + width, float(row @ y_end))]
    best = max(ends, key=lambda e: e[1])
    if width > 0.0 and slope_row @ y0 > 0.0 > slope_row @ y_end:
        s, y_s = _falls_through_zero(G, slope_row, y0, width, y_end)
        value = float(row @ y_s)
        if value > best[1]:
            best = (t0 + s, value)
    return best


def _falls_through_zero(G, row, y_a, width, y_b):
    """Time s in [0, width] where row·y(s) falls through zero, y(s) = exp(G s) y_a, and y(s);
    ``y_b`` is y(width), which the callers have already.

    ``row`` is an output on the augmented state (an event, a peak's slope), positive at s = 0
    and not at ``width``. Newton's method from the secant guess, with the output's rate row·G·y
    (it is smooth inside one output step, so two or three iterations reach round-off); Brent's
    method on the bracket if Newton leaves it.
    """
    rate = row @ G
    g_a = row @ y_a
    g_b = row @ y_b
    s = width * g_a / (g_a - g_b) if g_a != g_b else width
    for _ in range(8):
        y = expm(G * s) @ y_a
        g, slope = row @ y, rate @ y
        if slope == 0.0:
            break
        step = g / slope
        s -= step
        if not 0.0 <= s <= width:
            break
        if abs(step) <= 1e-14 * width:
            return s, expm(G * s) @ y_a
    s = brentq(lambda s_: row @ (expm(G * s_) @ y_a), 0.0, width, xtol=1e-15, rtol=1e-15)
    return s, expm(G * s) @ y_a


def _locate_event(G, event, y_a, width, y_b):
    """Time s in (0, width] where event·x(s) falls through zero, x(s) = exp(G s) y_a, and the
    augmented state then (:func:`_falls_through_zero`; ``y_b`` = exp(G width) y_a)."""
    row = np.zeros(len(y_a))
    row[:event.shape[0]] = event
    return _falls_through_zero(G, row, y_a, width, y_b)


def run_phase(phase, t0, x0, t_out, t_stop):
    """Solve one phase exactly.

    Parameters
    ----------
    phase : Phase
    t0 : float
        Start of the phase [s].
    x0 : ndarray, shape (6,)
        State at t0.
    t_out : ndarray
        Uniform output times in [t0, t_stop] [s].
    t_stop : float
        Latest end of the phase [s].

    Returns
    -------
    X : ndarray, shape (6, k)
        States at the first k output times (k < len(t_out) if the event hit).
    t_done : float
        End of the phase [s]: t_stop or the event time.
    x_end : ndarray, shape (6,)
        State at t_done.
    hit : bool
        Whether the phase's event ended it.
    """
    G = augmented(phase.A, phase.forcing)
    n = x0.shape[0]
    y0 = augmented_state(x0, t0)
    taus = t_out - t0
    if len(taus):
        y_first = expm(G * taus[0]) @ y0
        dt = taus[1] - taus[0] if len(taus) > 1 else 0.0
        # the grid is uniform but for a shorter last step, where dt does not divide t_end
        short = len(taus) > 2 and abs((taus[-1] - taus[-2]) - dt) > 1e-9 * dt
        Y = propagate(expm(G * dt), y_first, len(taus) - short)
        if short:
            Y = np.column_stack([Y, expm(G * (taus[-1] - taus[-2])) @ Y[:, -1]])
    else:
        Y = np.empty((G.shape[0], 0))
    # the end of the phase, from the last sample (short steps keep expm accurate)
    tau_last, y_last = (taus[-1], Y[:, -1]) if len(taus) else (0.0, y0)
    y_stop = expm(G * (t_stop - t0 - tau_last)) @ y_last

    if phase.event is not None:
        g = phase.event @ Y[:n]
        below = np.flatnonzero(g <= 0.0)
        if len(below) or phase.event @ y_stop[:n] <= 0.0:
            i = below[0] if len(below) else len(taus)
            tau_a, y_a = (taus[i - 1], Y[:, i - 1]) if i > 0 else (0.0, y0)
            tau_b, y_b = (taus[i], Y[:, i]) if i < len(taus) else (t_stop - t0, y_stop)

            s_hit, y_hit = _locate_event(G, phase.event, y_a, tau_b - tau_a, y_b)
            return Y[:n, :i], t0 + tau_a + s_hit, y_hit[:n], True
    return Y[:n], t_stop, y_stop[:n], False
