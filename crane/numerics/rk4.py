"""The classical fourth-order Runge-Kutta method with a fixed step, as the paper used.

Written to be read: one function for one step, one loop over the steps. A
phase boundary or an event that falls inside a step is reached exactly by a
shorter step, so the method keeps its fourth order.
"""
import numpy as np
from scipy.optimize import brentq


def rk4_step(rhs, t, x, h):
    """One RK4 step of size h [s] from (t, x) for ẋ = rhs(t, x)."""
    k1 = rhs(t, x)
    k2 = rhs(t + h / 2, x + h / 2 * k1)
    k3 = rhs(t + h / 2, x + h / 2 * k2)
    k4 = rhs(t + h, x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def run_phase(phase, t0, x0, t_out, t_stop):
    """Integrate one phase with RK4 from sample to sample (step = output step).

    Same arguments and returns as :func:`crane.numerics.exact.run_phase`.
    The event (drum stop) is located inside its step by solving
    event·rk4_step(x, h') = 0 for h'.
    """
    targets = list(t_out)
    if not targets or t_stop > targets[-1]:
        targets.append(t_stop)  # finish the phase exactly at its end
    x, t = np.array(x0, dtype=float), t0
    samples = []
    for t_next in targets:
        h = t_next - t
        x_next = rk4_step(phase.rhs, t, x, h) if h > 0 else x
        if phase.event is not None and phase.event @ x_next <= 0.0 < phase.event @ x:
            def event_value(h_try):
                return phase.event @ rk4_step(phase.rhs, t, x, h_try)

            h_hit = brentq(event_value, 0.0, h, xtol=1e-15, rtol=1e-15)
            return _columns(samples, x), t + h_hit, rk4_step(phase.rhs, t, x, h_hit), True
        x, t = x_next, t_next
        if len(samples) < len(t_out):
            samples.append(x)
    return _columns(samples, x), t, x, False


def _columns(samples, like):
    return np.array(samples).T if samples else np.empty((like.shape[0], 0))
