"""The girder as a single-mass oscillator: closed-form response, free decay and
the logarithmic decrement measured from a decay curve.

Eq. (4) of the paper gives the girder's damping coefficient from the
logarithmic decrement δ of the unloaded bridge's free vibration,
b1 = m1 δ √(c1/m1)/π. That is the light-damping form δ ≈ 2πζ of the exact
relation for a viscously damped oscillator m ẍ + b ẋ + c x = 0,

    ζ = b / (2√(c m)),   δ = 2πζ/√(1 − ζ²),   ζ = δ/√(4π² + δ²),

which this module uses to measure δ on a sampled decay
(:func:`measure_log_decrement`) and to recover b both ways. The same closed
form solves the girder equation of the paper's model,
m1 q̈1 + b1 q̇1 + c1 q1 = F_p(t) or F_k (docs/model-notes.md), without the
three-mass machinery (:func:`girder_response`).

References
----------
.. [1] The paper of this workbook, "Mathematical modelling of bridge crane
   dynamics for the time of non-stationary regimes of working hoist
   mechanism", eq. (4) and eqs. (5)-(6).
.. [2] D. J. Inman, *Engineering Vibration*, Sec. 1.6 (logarithmic decrement).

No plotting or widgets here: numpy (and scipy's CubicSpline) in, numpy out.
"""
from dataclasses import dataclass

import numpy as np

from crane.params.errors import CraneInputError, check_choice, check_positive
from crane.physics.formulas import decrement_from_damping_ratio, girder_damping  # noqa: F401 (decrement: part of this module's API)
from crane.physics.oscillator import Oscillator


# -- the exact relations between δ, ζ and b ---------------------------------------
def damping_ratio_from_decrement(delta):
    """Exact damping ratio ζ = δ/√(4π² + δ²) [-] of a decay with decrement δ [-].

    Examples
    --------
    >>> round(float(damping_ratio_from_decrement(3.6660)), 4)
    0.504
    """
    delta = np.asarray(delta, dtype=float)
    return delta / np.sqrt(4.0 * np.pi**2 + delta**2)


def damping_from_decrement(m, c, delta):
    """Damping coefficient from a measured decrement, exactly: b = 2ζ√(c m).

    Parameters
    ----------
    m : float or array
        Mass [kg].
    c : float or array
        Stiffness [N/m].
    delta : float or array
        Logarithmic decrement measured on a free decay [-].

    Returns
    -------
    b : float or array
        [N s/m]. Eq. (4) of [1]_ (:func:`crane.physics.formulas.girder_damping`) gives
        b·√(1 + δ²/4π²) instead: too big by 15.8 % at δ = 3.67.

    Examples
    --------
    >>> round(float(damping_from_decrement(75.0, 1.89e6, 3.66599)))
    12000
    """
    zeta = damping_ratio_from_decrement(delta)
    return 2.0 * zeta * np.sqrt(np.asarray(c, dtype=float) * np.asarray(m, dtype=float))


# -- closed-form response of m x'' + b x' + c x = a0 + a1 t + a2 t^2 ---------------
def oscillator_response(t, m, b, c, x0=0.0, v0=0.0, force=(0.0,)):
    """Closed-form solution of m ẍ + b ẋ + c x = a0 + a1 t + a2 t².

    Parameters
    ----------
    t : array
        Times from the start of the motion, t >= 0 [s].
    m : float
        Mass [kg].
    b : float
        Viscous damping [N s/m], >= 0.
    c : float
        Stiffness [N/m].
    x0, v0 : float
        Displacement [m] and velocity [m/s] at t = 0.
    force : sequence of up to three floats
        Coefficients (a0 [N], a1 [N/s], a2 [N/s²]) of the polynomial force.

    Returns
    -------
    x, v : ndarray
        Displacement [m] and velocity [m/s] at ``t``.

    Notes
    -----
    :class:`crane.physics.oscillator.Oscillator` (a quadratic particular
    solution plus the free damped response), valid for any ζ >= 0.

    Examples
    --------
    >>> x, v = oscillator_response([0.0, 1.0], 1.0, 0.0, 4.0, x0=1.0)
    >>> round(float(x[1]), 6), round(float(np.cos(2.0)), 6)
    (-0.416147, -0.416147)
    """
    m = check_positive("m", m, "kg")
    b = check_positive("b", b, "N s/m", allow_zero=True)
    c = check_positive("c", c, "N/m")
    coeffs = np.asarray(force, dtype=float).ravel()
    if coeffs.size > 3:
        raise CraneInputError(f"force has at most three coefficients (a0, a1, a2), got {coeffs.size}")
    a = np.zeros(3)
    a[: coeffs.size] = coeffs
    t = np.asarray(t, dtype=float)
    x, v, _ = Oscillator(m, b, c, *a, x0, v0).state(t.ravel())
    return x.reshape(t.shape), v.reshape(t.shape)


def piecewise_response(t, m, b, c, x0, v0, pieces):
    """Closed-form response to a force that is a polynomial on each of a few pieces.

    Parameters
    ----------
    t : array
        Output times, ascending, from 0 [s].
    m, b, c : float
        Mass [kg], damping [N s/m], stiffness [N/m].
    x0, v0 : float
        State at t = 0 [m], [m/s].
    pieces : sequence of (t_start, coefficients)
        Each piece starts at ``t_start`` [s] (the first at 0) and has the force
        a0 + a1 τ + a2 τ² in its local time τ = t − t_start; it lasts until
        the next piece starts.

    Returns
    -------
    x, v : ndarray
        [m], [m/s] at ``t``.
    """
    t = np.asarray(t, dtype=float)
    x, v = np.empty_like(t), np.empty_like(t)
    starts = [float(s) for s, _ in pieces] + [np.inf]
    if starts[0] != 0.0:
        raise CraneInputError(f"the first piece must start at t = 0 s, got {starts[0]} s")
    for k, (start, coeffs) in enumerate(pieces):
        end = starts[k + 1]
        sel = (t >= start) & (t < end) if k + 1 < len(pieces) else t >= start
        x[sel], v[sel] = oscillator_response(t[sel] - start, m, b, c, x0, v0, coeffs)
        if np.isfinite(end):  # carry the state to the next piece
            xe, ve = oscillator_response([end - start], m, b, c, x0, v0, coeffs)
            x0, v0 = float(xe[0]), float(ve[0])
    return x, v


def free_decay(t, m, b, c, x0):
    """Free decay from a deflection x0 [m] released at rest: x(t) [m].

    The experiment behind eq. (4): the unloaded bridge is deflected (for
    example by a test weight that is cut loose) and rings down about its rest
    position. Closed form (:func:`oscillator_response` without force).

    Examples
    --------
    >>> x = free_decay([0.0], 75.0, 1.2e4, 1.89e6, 1e-3)
    >>> float(x[0])
    0.001
    """
    return oscillator_response(t, m, b, c, x0=x0, v0=0.0)[0]


def girder_response(params, t, case="lifting"):
    """q1(t) [m] from the girder equation alone, m1 q̈1 + b1 q̇1 + c1 q1 = F(t).

    In the paper's model the first and third lines of (23) add up (and of
    (27) subtract) to this equation, with F = F_p of eq. (5) held at Q after
    T (lifting) or the constant brake force F_k (lowering, valid while the
    brake slips, i.e. until the drum stops). Starts from eq. (24)/(28):
    q1(0) = q1st, q̇1(0) = 0. Closed form, independent of the three-mass
    solvers, so that the two can be compared.

    Parameters
    ----------
    params : CraneParameters
    t : array
        Times [s] from the start.
    case : {"lifting", "braking"}

    Returns
    -------
    q1 : ndarray
        Girder deflection [m].
    """
    p = params
    if check_choice("case", case, ("lifting", "braking")) == "lifting":
        pieces = [(0.0, (p.Q + p.F_din, 0.0, -p.F_din / p.T**2)), (p.T, (p.Q,))]
    else:
        pieces = [(0.0, (p.F_k,))]
    return piecewise_response(t, p.m1, p.b1, p.c1, p.q1_static, 0.0, pieces)[0]


# -- measuring δ on a sampled decay -------------------------------------------------
@dataclass(frozen=True)
class DecayMeasurement:
    """Peaks of a decay curve and the logarithmic decrement read from them.

    Attributes
    ----------
    t_peaks : ndarray
        Times of the peaks used [s].
    x_peaks : ndarray
        Their values above the rest position (unit of the signal).
    deltas : ndarray
        ln(x_k / x_{k+1}) for each pair of successive peaks [-].
    delta : float
        ln(x_first / x_last)/(n − 1): the mean decrement over the peaks [-].
    period_s : float
        Mean spacing of the peaks, the damped period T_d [s].
    """

    t_peaks: np.ndarray
    x_peaks: np.ndarray
    deltas: np.ndarray
    delta: float
    period_s: float

    @property
    def zeta(self):
        """Exact damping ratio ζ = δ/√(4π² + δ²) [-]."""
        return float(damping_ratio_from_decrement(self.delta))

    def b_eq4(self, m, c):
        """Damping [N s/m] from the measured δ through eq. (4), b = m δ √(c/m)/π."""
        return float(girder_damping(m, c, self.delta))

    def b_exact(self, m, c):
        """Damping [N s/m] from the measured δ exactly, b = 2ζ√(c m)."""
        return float(damping_from_decrement(m, c, self.delta))


def find_peaks_interpolated(t, x, rest=0.0, rel_floor=1e-6):
    """Maxima of a sampled signal, located between the samples.

    Parameters
    ----------
    t : array
        Sample times, strictly ascending [s].
    x : array
        Samples (any unit).
    rest : float
        Rest position the signal decays to (same unit as x).
    rel_floor : float
        Peaks less than ``rel_floor`` times the largest |x − rest| above rest are
        ignored (they are round-off or sensor noise, not the decay).

    Returns
    -------
    t_peaks, x_peaks : ndarray
        Interior maxima above rest; x_peaks measured from ``rest``.

    Notes
    -----
    A cubic spline through the samples is differentiated and its slope's
    zeros with negative curvature are the maxima (error ∝ (ω h)⁴ for
    samples h apart and ω the decay's |s|). Maxima in the first or last
    sample interval are left out: the spline's end conditions are least
    accurate there, and a peak at the very start is not seen between samples.
    """
    from scipy.interpolate import CubicSpline

    t = np.asarray(t, dtype=float)
    y = np.asarray(x, dtype=float) - rest
    if t.ndim != 1 or t.shape != y.shape or t.size < 4:
        raise CraneInputError(f"t and x must be 1-D of the same length >= 4, got {t.shape} and {y.shape}")
    if np.any(np.diff(t) <= 0):
        raise CraneInputError("t must be strictly ascending")
    spline = CubicSpline(t, y)
    slope = spline.derivative()
    roots = slope.roots(extrapolate=False)
    roots = roots[np.isfinite(roots) & (roots > t[1]) & (roots < t[-2])]
    roots = roots[spline(roots, 2) < 0]
    values = spline(roots)
    floor = rel_floor * float(np.max(np.abs(y)))
    keep = values > floor
    return roots[keep], values[keep]


def measure_log_decrement(t, x, rest=0.0, rel_floor=1e-6):
    """Logarithmic decrement of a sampled free decay, δ = ln(x_k / x_{k+1}).

    Parameters
    ----------
    t : array
        Sample times [s], strictly ascending.
    x : array
        Decay curve (any unit), decaying to ``rest``.
    rest : float
        Rest position (same unit as x).
    rel_floor : float
        Relative size below which peaks are ignored (see
        :func:`find_peaks_interpolated`).

    Returns
    -------
    DecayMeasurement
        Peaks, the decrement of each pair and their mean; ``.zeta``,
        ``.b_eq4(m, c)`` and ``.b_exact(m, c)`` turn it into damping.

    Raises
    ------
    CraneInputError
        If fewer than two peaks rise above the floor (too short a record, or
        damping so heavy that the decay does not oscillate).

    Notes
    -----
    For viscous damping successive maxima are exactly one damped period apart
    and their ratio is exp(δ) with δ = 2πζ/√(1−ζ²) at any ζ < 1, so the
    measurement is exact up to the interpolation error. Eq. (4) of [1]_
    then assumes δ = 2πζ, which holds only for light damping.

    Examples
    --------
    >>> t = np.linspace(0.0, 0.4, 801)
    >>> x = free_decay(t, 75.0, 1.2e4, 1.89e6, 1.3e-3)
    >>> m = measure_log_decrement(t, x)
    >>> round(m.delta, 3), round(m.b_exact(75.0, 1.89e6)), round(m.b_eq4(75.0, 1.89e6) / 1.2e4, 3)
    (3.666, 12000, 1.158)
    """
    t_peaks, x_peaks = find_peaks_interpolated(t, x, rest, rel_floor)
    if t_peaks.size < 2:
        raise CraneInputError(
            f"need at least two peaks above {rel_floor:g} of the largest deflection to measure "
            f"a decrement, found {t_peaks.size} (record too short or the decay does not oscillate)"
        )
    deltas = np.log(x_peaks[:-1] / x_peaks[1:])
    n = t_peaks.size - 1
    return DecayMeasurement(
        t_peaks=t_peaks, x_peaks=x_peaks, deltas=deltas,
        delta=float(np.log(x_peaks[0] / x_peaks[-1]) / n),
        period_s=float((t_peaks[-1] - t_peaks[0]) / n),
    )
