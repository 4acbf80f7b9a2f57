"""A phase solved with :func:`scipy.integrate.solve_ivp`, with an event for the drum stop."""
import numpy as np
from scipy.integrate import solve_ivp


def run_phase(phase, t0, x0, t_out, t_stop, rtol=1e-8, atol=1e-12, ivp_method="RK45"):
    """Integrate one phase with an adaptive solver.

    Same arguments and returns as :func:`crane.numerics.exact.run_phase`, plus
    ``rtol`` [-], ``atol`` [m, m/s] and ``ivp_method`` (any of solve_ivp's).
    """
    span = t_stop - t0
    if span <= 0:
        X = np.repeat(np.asarray(x0, float)[:, None], len(t_out), axis=1)
        return X, t_stop, np.asarray(x0, float), False
    events = None
    if phase.event is not None:
        def event(t, x):
            return phase.event @ x
        event.terminal, event.direction = True, -1
        events = event
    sol = solve_ivp(phase.rhs, (t0, t_stop), x0, method=ivp_method, t_eval=t_out,
                    dense_output=True, events=events, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed in phase {phase.name!r}: {sol.message}")
    if sol.status == 1:  # the event ended the integration
        t_hit = sol.t_events[0][0]
        keep = sol.t <= t_hit
        return sol.y[:, keep], t_hit, sol.y_events[0][0], True
    return sol.y, t_stop, sol.sol(t_stop), False
