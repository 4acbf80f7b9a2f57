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

from crane.numerics.rk4_stability import ZERO_RTOL, eigenvalues_of, step_limit
from crane.params.errors import CraneInputError, check_choice, check_in_range, check_positive
from crane.physics.liftoff import LiftoffModel
from crane.physics.model import CraneModel, drum_stop_estimate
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
#: Longest run [s]: the ring-down of any crane is over long before.
MAX_T_END = 3600.0
#: Samples per period of the fastest oscillation: the peaks between samples are then found on
#: the solution (the exact solver) or by its cubic Hermite interpolant, within 1e-3 of the
#: oscillation's amplitude ((ω dt)⁴/384 at ω dt = 2π/8).
SAMPLES_PER_PERIOD = 8
#: The options of method "scipy" and the solve_ivp methods it accepts.
SCIPY_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def time_grid(t_end, dt):
    """Output times 0, dt, 2 dt, ... and t_end itself [s] (the last step is shorter if dt does not divide t_end).

    Examples
    --------
    >>> time_grid(3.0, 1.25).tolist()
    [0.0, 1.25, 2.5, 3.0]
    """
    t_end = check_in_range("t_end (end of the run)", t_end, "s", 1e-6, MAX_T_END)
    dt = check_positive("dt (output step)", dt, "s")
    n = math.floor(t_end / dt * (1 + 1e-12))
    if n > MAX_SAMPLES:
        raise CraneInputError(f"dt (output step) must give at most {MAX_SAMPLES} steps up to t_end = "
                              f"{t_end:g} s, got dt = {dt:g} s; use dt >= {t_end / MAX_SAMPLES:.3g} s")
    grid = dt * np.arange(n + 1)
    if t_end - grid[-1] > 1e-9 * dt:
        grid = np.append(grid, t_end)
    else:
        grid[-1] = t_end
    return grid


def check_step(phases, method, dt):
    """Refuse an output step too coarse for the run, or an RK4 step beyond its stability limit.

    Parameters
    ----------
    phases : tuple of Phase
    method : str
    dt : float
        Output step (and RK4 step) [s].

    Raises
    ------
    CraneInputError
        If dt exceeds 1/:data:`SAMPLES_PER_PERIOD` of the period of the fastest
        oscillation of any phase (its peaks would fall between the samples), or,
        for ``"rk4"``, the largest step with |R(hλ)| <= 1 for every eigenvalue λ
        of every phase (:func:`crane.numerics.rk4_stability.ray_limit`): beyond it
        RK4's solution grows without bound.

    Notes
    -----
    Any number of states: the eigenvalues are those of each phase's A, whatever its size.
    Round-off does not decide: parts of an eigenvalue within
    :data:`~crane.numerics.rk4_stability.ZERO_RTOL` (1e-6) of the phase's largest |λ| count as
    zero (:func:`crane.numerics.rk4_stability.eigenvalues_of`), so the drum's rigid-body mode,
    which LAPACK returns as +1.8e-14 1/s on one processor and -3e-15 1/s on another, is
    λ = 0 on every machine, and the same inputs get the same decision everywhere.
    """
    lams = eigenvalues_of(phases, ZERO_RTOL)
    if not len(lams) or not np.all(np.isfinite(lams)):
        raise CraneInputError("the system matrix of this run is not finite; check the parameters' values")
    omega = float(np.abs(lams.imag).max())
    if omega > 0.0:
        period = 2.0 * math.pi / omega
        limit = period / SAMPLES_PER_PERIOD
        if dt > limit * (1.0 + 1e-9):
            raise CraneInputError(
                f"dt = {dt * 1e3:.4g} ms is too coarse for the fastest oscillation of this run "
                f"({omega / (2 * math.pi):.4g} Hz, period {period * 1e3:.4g} ms): its peaks would fall "
                f"between the samples; use dt <= {limit * 1e3:.4g} ms ({SAMPLES_PER_PERIOD} samples a period)")
    if method == "rk4":
        h_limit = step_limit(lams)
        if h_limit == 0.0:  # a mode that grows in the equations themselves, beyond round-off
            grow = lams[int(np.argmax(lams.real))]
            raise CraneInputError(
                f"this run has a growing mode (λ = {grow.real:.4g}{grow.imag:+.4g}j 1/s): no RK4 step is "
                "stable for it; check the parameters (damping b1, b2 >= 0), or use method 'exact'")
        if dt > h_limit:
            stiffest = float(np.abs(lams).max()) / (2 * math.pi)
            raise CraneInputError(
                f"dt = {dt * 1e3:.4g} ms is beyond RK4's stability limit for these parameters, "
                f"h <= {h_limit * 1e3:.4g} ms (stiffest mode |λ|/2π = {stiffest:.4g} Hz): its solution "
                f"would grow without bound; use dt <= {h_limit * 1e3:.4g} ms, or method 'exact'")


def check_scipy_options(options):
    """The options of method ``"scipy"`` checked: ``rtol`` in [1e-13, 1e-2], ``atol`` in [0, 1e-3] m,
    ``ivp_method`` one of :data:`SCIPY_METHODS`; returns them as floats and a name."""
    unknown = sorted(set(options) - {"rtol", "atol", "ivp_method"})
    if unknown:
        raise CraneInputError(f"unknown option {unknown[0]!r} for method 'scipy'; valid: rtol, atol, ivp_method")
    checked = dict(options)
    if "rtol" in options:
        checked["rtol"] = check_in_range("rtol (relative tolerance)", options["rtol"], "-", 1e-13, 1e-2)
    if "atol" in options:
        checked["atol"] = check_in_range("atol (absolute tolerance)", options["atol"], "m", 0.0, 1e-3)
    if "ivp_method" in options:
        check_choice("ivp_method", options["ivp_method"], SCIPY_METHODS)
    return checked


def run_model(model, method="exact", t_end=None, dt=1e-3, allow_coarse=False, **options):
    """Solve a model phase by phase on a uniform output grid.

    Parameters
    ----------
    model : CraneModel (or any object with ``phases()``, ``initial_state()``,
        ``case``, ``params`` and the methods :class:`~crane.numerics.results.Result` uses)
    method : {"exact", "rk4", "scipy"}
    t_end : float, optional
        End of the run [s]; default by case (:func:`default_t_end`).
    dt : float
        Output step [s]; also the fixed step of ``"rk4"``. The run ends at
        ``t_end`` exactly (a last, shorter step where dt does not divide it).
    allow_coarse : bool
        Solve even where :func:`check_step` refuses dt (too coarse for the
        fastest oscillation, or beyond RK4's stability limit): for the
        notebooks' demonstration of an unstable RK4 step, which says so on screen.
    **options
        For ``"scipy"``: ``rtol``, ``atol``, ``ivp_method`` (:func:`check_scipy_options`).

    Returns
    -------
    Result

    Raises
    ------
    CraneInputError
        A bad choice or option, a step refused by :func:`check_step`, or a
        solution that is not finite (it names the time and the method).
    """
    check_choice("method", method, tuple(METHODS))
    if options and method != "scipy":
        raise CraneInputError(f"options {sorted(options)} apply only to method 'scipy'")
    options = check_scipy_options(options)
    run_phase = METHODS[method]
    t_end = default_t_end(model.params, model.case) if t_end is None else t_end
    grid = time_grid(t_end, dt)
    dt, t_end = float(dt), grid[-1]
    phases = model.phases()
    if not allow_coarse:
        check_step(phases, method, dt)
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
    t = np.concatenate(times)
    bad = ~np.all(np.isfinite(X), axis=0)
    if bad.any() and not allow_coarse:
        raise CraneInputError(
            f"the {method} solution is not finite from t = {t[np.argmax(bad)]:.4g} s: these parameters "
            f"are beyond what the solver can follow; bring them back towards Table 1 (see "
            f"crane.params.parameters.RANGES) or use method 'exact'")
    return Result(model, method, t, X, np.concatenate(index), starts, events, phases)


def solve(params, case="lifting", *, variant="paper", method="exact", t_end=None, dt=1e-3, allow_coarse=False,
          girder=None, **options):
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
        Output step (and RK4 step) [s]; refused where too coarse for the run
        or beyond RK4's stability limit (:func:`check_step`).
    allow_coarse : bool
        Solve with such a step anyway (demonstrations only).
    girder : crane.physics.beam.BeamGirder, optional
        The girder as a beam of N modes with the trolley at a/L (:mod:`crane.physics.beam`);
        None: the paper's one mass on one spring. ``dt=None`` takes the coarsest step that
        resolves the run's fastest oscillation (:func:`resolving_step`), at most 1 ms.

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
        model = LiftoffModel(params, **options.pop("liftoff", {}), girder=girder)
    else:
        model = CraneModel(params, case, variant, girder)
    if dt is None:
        dt = resolving_step(model.phases(), method)
    return run_model(model, method=method, t_end=t_end, dt=dt, allow_coarse=allow_coarse, **options)


def resolving_step(phases, method="exact", largest=1e-3):
    """The coarsest output step [s] up to ``largest`` that :func:`check_step` accepts for these phases.

    1/:data:`SAMPLES_PER_PERIOD` of the fastest oscillation's period (and, for ``"rk4"``, within
    its stability limit), rounded down to 3 significant digits so that the check holds.
    """
    step = largest
    for _ in range(3):
        try:
            check_step(phases, method, step)
            return step
        except CraneInputError:
            lams = eigenvalues_of(phases)  # round-off snapped: a rigid-body mode is exactly zero
            omega = float(np.abs(lams.imag).max())
            limits = [2.0 * math.pi / omega / SAMPLES_PER_PERIOD] if omega > 0 else []
            if method == "rk4":
                limits.append(step_limit(lams))
            raw = 0.999 * min(limits + [step])
            digits = 10 ** (math.floor(math.log10(raw)) - 2)
            step = math.floor(raw / digits) * digits
    check_step(phases, method, step)
    return step
