"""Three solvers behind one interface, chosen by name.

- ``"exact"`` (default): each phase is linear with polynomial forcing, so its
  solution is the matrix exponential of an augmented system
  (:mod:`crane.numerics.exact`). The reference the other two are tested against.
- ``"rk4"``: the paper's method, classical fixed-step Runge-Kutta
  (:mod:`crane.numerics.rk4`).
- ``"scipy"``: :func:`scipy.integrate.solve_ivp` with an event for the drum
  stop (:mod:`crane.numerics.scipy_ivp`).

All three walk the same phases (:meth:`crane.physics.model.CraneModel.phases`) and
return samples on the same grid t = 0, dt, 2 dt, ..., t_end.
"""
import math

import numpy as np

from crane.params.errors import CraneInputError, check_positive
from crane.physics.liftoff import LiftoffModel
from crane.physics.model import CraneModel, check_choice, drum_stop_estimate
from crane.numerics.results import Result
from crane.numerics import exact, rk4, scipy_ivp

METHODS = {"exact": exact.run_phase, "rk4": rk4.run_phase, "scipy": scipy_ivp.run_phase}

#: Shortest default run by case [s] (sweeps use these for every grid point).
DEFAULT_T_END = {"lifting": 3.0, "braking": 8.0, "liftoff": 3.0}


def default_t_end(params, case):
    """Default length of a run [s].

    Lifting: the start and 1.5 s of ring-down, at least 3 s. Lowering: the
    drum stop of the momentum estimate (:func:`crane.physics.model.drum_stop_estimate`)
    with 10 % to spare and 2 s of ring-down, in steps of 0.5 s (Table 1: the
    drum stops at 5.8 s, the run lasts 8.5 s); 8 s if the brake cannot stop
    the drum. Lift-off: 3 s.
    """
    shortest = DEFAULT_T_END[case]
    if case == "lifting":
        return max(shortest, params.T + 1.5)
    if case == "braking":
        stop = drum_stop_estimate(params)
        return shortest if not math.isfinite(stop) else 0.5 * math.ceil(2 * (1.1 * stop + 2.0))
    return shortest

#: Most output samples a run may ask for (a memory guard for typos in dt).
MAX_SAMPLES = 2_000_000


def time_grid(t_end, dt):
    """Output times 0, dt, ..., n dt with n = round(t_end/dt) [s]."""
    t_end = check_positive("t_end", t_end, "s")
    dt = check_positive("dt", dt, "s")
    n = int(round(t_end / dt))
    if n < 1 or n > MAX_SAMPLES:
        raise CraneInputError(
            f"dt must give between 1 and {MAX_SAMPLES} steps up to t_end = {t_end} s, got dt = {dt} s"
        )
    return dt * np.arange(n + 1)


def run_model(model, method="exact", t_end=None, dt=1e-3, **options):
    """Solve a model phase by phase on a uniform output grid.

    Parameters
    ----------
    model : CraneModel (or any object with ``phases()``, ``initial_state()``,
        ``case``, ``params`` and the methods :class:`~crane.numerics.results.Result` uses)
    method : {"exact", "rk4", "scipy"}
    t_end : float, optional
        End of the run [s]; default by case (:func:`default_t_end`).
    dt : float
        Output step [s]; also the fixed step of ``"rk4"``.
    **options
        For ``"scipy"``: ``rtol``, ``atol``, ``ivp_method``.

    Returns
    -------
    Result
    """
    check_choice("method", method, tuple(METHODS))
    if options and method != "scipy":
        raise CraneInputError(f"options {sorted(options)} apply only to method 'scipy'")
    run_phase = METHODS[method]
    t_end = default_t_end(model.params, model.case) if t_end is None else t_end
    grid = time_grid(t_end, dt)
    t_end = grid[-1]
    phases = model.phases()
    x = model.initial_state()
    t0, events, starts = 0.0, {}, [math.nan] * len(phases)
    chunks, index, times = [], [], []
    k, first = 0, True
    while k is not None:
        phase = phases[k]
        starts[k] = t0
        t_stop = min(phase.until, t_end)
        lower = grid >= t0 if first else grid > t0
        t_out = grid[lower & (grid <= t_stop)]
        X, t_done, x_end, hit = run_phase(phase, t0, x, t_out, t_stop, **options)
        chunks.append(X)
        times.append(t_out[: X.shape[1]])  # the samples this phase solved, by their own times
        index.append(np.full(X.shape[1], k))
        first, t0 = False, t_done
        if hit:
            events[phase.event_name] = t_done
            x, k = phase.on_event(x_end), phase.next_by_event
        elif t_done < t_end:
            x, k = x_end, phase.next_by_time
        else:
            k = None
    X = np.concatenate(chunks, axis=1)
    return Result(model, method, np.concatenate(times), X, np.concatenate(index), starts, events, phases)


def solve(params, case="lifting", *, variant="paper", method="exact", t_end=None, dt=1e-3, **options):
    """Simulate one case for one parameter set.

    Parameters
    ----------
    params : CraneParameters
    case : {"lifting", "braking", "liftoff"}
        Lifting, eqs. (23)-(24), braking while lowering, eqs. (27)-(28), or
        lift-off from the ground (:mod:`crane.physics.liftoff`, an extension on the
        rope-loaded variant; pass ``liftoff={"drive": "speed"|"force"}``).
    variant : {"paper", "rope-loaded"}
        The paper's model (default) or the extension in which the girder
        carries the rope tension.
    method : {"exact", "rk4", "scipy"}
    t_end : float, optional
        End of the run [s].
    dt : float
        Output step (and RK4 step) [s].

    Returns
    -------
    Result

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> r = solve(CraneParameters.from_table1(), "lifting")
    >>> round(r.summary.psi_girder, 3)
    1.473
    """
    if case == "liftoff":
        model = LiftoffModel(params, **options.pop("liftoff", {}))
    else:
        model = CraneModel(params, case, variant)
    return run_model(model, method=method, t_end=t_end, dt=dt, **options)
