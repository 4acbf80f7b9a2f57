"""The RK4 figure of notebook 06: the paper's integrator with a fixed step h beside the exact
solution, drawn once (:func:`draw_rk4`) and moved for each step (:func:`show_rk4`).

Left: q1(t) over the window, exact (fine line) and RK4 (markers at the steps while they can be
told apart); the path is clipped, so a blown-up run leaves the frame. Right: max |Δq1| over the
window against h on log-log axes (the convergence curve of
:func:`crane.analysis.motion.convergence`), a slope-4 reference (RK4's order), the current h, and
the stability limit of the stiffest mode, |R(hλ)| = 1 (:func:`crane.numerics.rk4_stability.stiffest_mode`),
with the real-axis estimate h·ω_max = 2.785 beside it.
"""
import math

import numpy as np

from crane.figures.plotting import label, lecture_mode, screen
from crane.params.units import MM

#: The step slider's range [ms], the error plot's x range.
H_RANGE_MS = (0.1, 20.0)


class RK4Figure:
    """The handles of :func:`draw_rk4`: ``ax_t``, ``ax_err``, ``exact_line``, ``rk4_line``,
    ``current_point``, ``status_text`` and ``ylim``, the q1 panel's fixed limits [mm]."""


def draw_rk4(fig, exact, steps, errors, stiffest, case, window):
    """Build the RK4 figure in ``fig`` and return its :class:`RK4Figure`.

    Parameters
    ----------
    exact : Result
        The exact solution on a fine grid over the window.
    steps, errors : ndarray
        The convergence curve: h [s], max |Δq1| over the window [m].
    stiffest : dict
        :func:`crane.numerics.rk4_stability.stiffest_mode` (``h_limit``, ``h_real_axis`` [s],
        ``frequency_hz``, ``omega_max`` [rad/s]).
    case : str
    window : float
        The compared time [s].
    """
    h = RK4Figure()
    h.ax_t, h.ax_err = fig.subplots(1, 2, width_ratios=(1.35, 1.0), gridspec_kw=dict(
        left=0.065, right=0.985, bottom=0.16 if lecture_mode() else 0.12, top=0.8 if lecture_mode() else 0.83,
        wspace=0.2))
    fine = screen(exact)
    (h.exact_line,) = h.ax_t.plot(fine["t"], fine["q1"], color="0.2", lw=1.6, label="exact")
    (h.rk4_line,) = h.ax_t.plot([], [], "o-", color="C1", ms=3.5, lw=1, label="RK4, step $h$")
    lo, hi = float(np.min(fine["q1"])), float(np.max(fine["q1"]))
    span = hi - lo
    h.ylim = (lo - 0.45 * span, hi + 0.45 * span)
    h.ax_t.set(xlabel=label("t"), ylabel=label("q1"), xlim=(0, window), ylim=h.ylim)
    # above the axes: an unstable step's curve runs over all of the axes
    h.ax_t.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=2, fontsize="small", frameon=False,
                  borderaxespad=0.2)
    h.status_text = h.ax_t.text(0.5, 0.5, "", transform=h.ax_t.transAxes, ha="center", va="center",
                                fontsize=20, color="C3", weight="bold",
                                bbox=dict(facecolor="white", edgecolor="C3", alpha=0.85))
    h.ax_t.grid(True, lw=0.4, alpha=0.5)

    ax = h.ax_err
    err_mm = errors * MM
    ax.loglog(steps * 1e3, err_mm, ".-", color="C0", lw=1, label=r"max $|\Delta q_1|$ over the window")
    at_1ms = float(np.interp(1.0, steps * 1e3, err_mm))
    h_ref = np.array([0.1, 10.0])
    ax.loglog(h_ref, at_1ms * h_ref**4 / 3, color="0.5", ls="--", lw=1)  # slope 4, a third below
    ax.text(2.0, at_1ms * 16 / 3 / 4, "slope 4", color="0.4", ha="left", va="top", rotation=0)
    h_lim = stiffest["h_limit"] * 1e3
    h_axis = stiffest["h_real_axis"] * 1e3
    ax.axvspan(h_lim, H_RANGE_MS[1], color="C3", alpha=0.12, lw=0)
    ax.axvline(h_lim, color="C3", lw=1.2, label=f"stability limit $|R(h\\lambda)|=1$: {h_lim:.2f} ms")
    ax.axvline(h_axis, color="C3", ls=":", lw=1.2, label=rf"$h\,\omega_{{max}} = 2.785$: {h_axis:.2f} ms")
    (h.current_point,) = ax.loglog([], [], "o", color="C1", ms=9, mec="k", label="current $h$")
    finite = err_mm[np.isfinite(err_mm)]
    ax.set(xlabel="RK4 step $h$ [ms]", ylabel=r"Error max $|\Delta q_1|$ [mm]",
           xlim=H_RANGE_MS, ylim=(finite.min() / 10, max(finite.max(), 1.0) * 10))
    ax.legend(loc="upper left", fontsize="x-small")
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    fig.suptitle(f"RK4 against the exact solution, {case}, first {window:g} s "
                 f"(stiffest mode {stiffest['frequency_hz']:.1f} Hz, "
                 f"$\\omega_{{max}}$ = {stiffest['omega_max']:.1f} rad/s)")
    return h


def show_rk4(h, rk4, step, error, stable):
    """Move ``h`` (:func:`draw_rk4`) to the RK4 run ``rk4`` of step ``step`` [s] whose largest error
    over the window is ``error`` [m] (inf or nan: overflow), ``stable`` or not."""
    lo, hi = h.ylim
    span = hi - lo
    with np.errstate(invalid="ignore"):
        y = np.clip(rk4.x[0] * MM, lo - 5 * span, hi + 5 * span)  # keep the path drawable
    h.rk4_line.set_data(rk4.t, y)
    # markers at every step while they can be told apart, a plain line after
    h.rk4_line.set_marker("o" if len(rk4.t) <= 80 else "None")
    top = h.ax_err.get_ylim()[1]
    shown = min(error * MM, top) if math.isfinite(error) else top
    h.current_point.set_data([step * 1e3], [shown])
    h.status_text.set_text("" if stable else "unstable")
