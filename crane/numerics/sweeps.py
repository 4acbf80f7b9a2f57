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

Two fast paths solve the same model as the single simulations: the closed
form of the paper's model (:mod:`crane.numerics.sweep_closed_form`: two
uncoupled oscillators and the rigid drum), and batched matrix exponentials
through the very phases the solvers walk (:mod:`crane.numerics.sweep_batch`:
the rope-loaded variant, lift-off, the held drum, and the paper's model on
request, ``fast_path="batch"``).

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

from crane.numerics.solvers import DEFAULT_T_END
from crane.numerics.sweep_batch import batch_peaks
from crane.numerics.sweep_closed_form import paper_braking, paper_lifting
from crane.params.errors import CraneInputError, check_choice
from crane.params.parameters import SLIDERS, vary
from crane.physics.liftoff import DRIVES
from crane.physics.model import VARIANTS

CASES = ("lifting", "braking", "liftoff")   # the model's two and the lift-off
FAST_PATHS = ("auto", "closed-form", "batch")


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
        r = (paper_lifting if case == "lifting" else paper_braking)(sub, float(t_end))
    else:
        r = batch_peaks(sub, case, variant, drive, float(t_end))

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
