"""The figures of notebooks 03-05: the girder's free decay (03), the girder equation beside the
three-mass model (04) and the drive and brake forces (05), each drawn once for its explorer.

Two functions per figure, as for every figure of the workbook: ``draw_*`` builds the figure's
axes and artists once (empty) and returns their handles; ``show_*`` moves those artists for a new
result (``set_data``, limits, texts), as often as a slider moves. What they show is computed
below (:mod:`crane.physics.decay`, :mod:`crane.analysis.forces`, the solvers); the explorers of
:mod:`crane.notebook.forces` call the two and wire the sliders.

- **Free decay** (notebook 03; :func:`draw_decay`, :func:`show_decay`, :class:`DecayFigure`).
  Top: the girder's deflection from rest x(t) [mm], released from x0, its envelope
  ±x0 e^(−ζ ω_n t)/√(1−ζ²) and the peaks found; the title gives x0, ζ and f_n. Bottom: |x(t)| on a
  log scale with the peaks and the line x_k = x_1 e^(−(k−1)δ) of the measured decrement δ.
- **Girder identity** (notebook 04; :func:`draw_identity`, :func:`show_identity`,
  :class:`IdentityFigure`). Top: q1 [mm] of the paper's three-mass model, of the girder equation
  m1 q̈1 + b1 q̇1 + c1 q1 = F_p alone and of the rope-loaded variant, with the static q1st.
  Bottom: |q1,model − q1,girder| [mm] on a log scale (round-off for the paper's model,
  millimetres for the rope-loaded one), drawn at :data:`IDENTITY_FLOOR_MM` where they agree exactly.
- **Drive and brake forces** (notebook 05; :func:`draw_forces`, :func:`show_forces`,
  :class:`ForcesFigure`). Left column lifting, right column lowering. Top: the force on the rope
  [kN]: F_p of eq. (5) held at Q after T and F_p with the F_din that reaches v in T; the brake's
  F_k while it slips, then its holding force, and the F_k that stops the drum in t_k; Q = m2 g.
  Bottom: the drum speed q̇3 [m/s] of the paper's model, the hoisting speed v and the momentum
  balance's speed at T (lifting); the intended stop v(1 − t/t_k) and the simulated drum stop
  (lowering). Thin grey lines mark t = T and t = t_k.

Examples
--------
>>> from matplotlib.figure import Figure
>>> from crane.params.parameters import CraneParameters
>>> drawing = draw_forces(Figure(figsize=(8.8, 4.8)), CraneParameters.from_table1())
>>> sorted(drawing.lines)[:3]
['F_k', 'F_k_needed', 'F_p']
"""
import numpy as np

from crane.figures.plotting import keep_ylim, place_legend
from crane.params.units import KN, MM

#: Where exact agreement of notebook 04's two q1 is drawn on the log scale [mm].
IDENTITY_FLOOR_MM = 1e-16
#: Where each panel's legend may go, most likely first: :func:`place_legend` picks the emptiest
#: at each update (Matplotlib's "best" costs a third of an update, searching 3001-point curves).
DECAY_LEGEND_CORNERS = (("upper center", "upper right", "upper left"), ("upper right", "lower left", "lower right"))
IDENTITY_LEGEND_CORNERS = (("upper right", "lower right", "upper left"),
                           ("center left", "lower left", "upper right", "lower right"))
FORCES_LEGEND_CORNERS = (("upper right", "upper left", "lower right"), ("upper right", "upper left", "lower right"),
                         ("lower right", "upper right", "upper left"), ("upper right", "lower left", "upper left"))


class DecayFigure:
    """The handles of :func:`draw_decay`.

    Attributes
    ----------
    fig : Figure
    axes : tuple of Axes
        (linear panel, logarithmic panel).
    lines : dict of Line2D
        ``"decay"``, ``"peaks"``, ``"envelope"`` (linear panel) and
        ``"log_decay"``, ``"log_peaks"``, ``"log_fit"`` (logarithmic panel).
    """


def draw_decay(fig, x0, t_end):
    """Build the free-decay figure of notebook 03 in ``fig`` and return its :class:`DecayFigure`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    x0 : float
        The initial deflection [m] (the linear panel's limits follow it).
    t_end : float
        The record's length [s].
    """
    h = DecayFigure()
    h.fig = fig
    ax, ax_log = fig.subplots(2, 1, sharex=True)
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.11, top=0.94, hspace=0.12)
    x0_mm = x0 * MM
    h.lines = {}
    (h.lines["decay"],) = ax.plot([], [], color="C0", lw=1.8, label="girder deflection $x(t)$")
    (h.lines["envelope"],) = ax.plot([], [], color="0.5", ls=":", lw=1.2,
                                     label=r"envelope $\pm x_0 e^{-\zeta\omega_n t}/\sqrt{1-\zeta^2}$")
    (h.lines["peaks"],) = ax.plot([], [], "o", color="C3", ms=6, label="peaks found")
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.set_ylabel("Deflection from rest $x$ [mm]")
    ax.set_ylim(-1.1 * x0_mm, 1.5 * x0_mm)
    ax.legend(loc=DECAY_LEGEND_CORNERS[0][0], fontsize=9, ncols=3)
    ax.set_title("Free decay of the girder released from $x_0$", fontsize=11)
    (h.lines["log_decay"],) = ax_log.semilogy([], [], color="C0", lw=1.2, label="$|x(t)|$")
    (h.lines["log_fit"],) = ax_log.semilogy([], [], color="C3", ls="--", lw=1.2,
                                            label=r"$x_k = x_1 e^{-(k-1)\delta}$")
    (h.lines["log_peaks"],) = ax_log.semilogy([], [], "o", color="C3", ms=6, label="peaks found")
    ax_log.set_xlim(0.0, t_end)
    ax_log.set_xlabel("Time $t$ [s]")
    ax_log.set_ylabel("$|x|$ [mm] (log scale)")
    ax_log.legend(loc=DECAY_LEGEND_CORNERS[1][0], fontsize=9)
    for a in (ax, ax_log):
        a.grid(True, alpha=0.3)
    h.axes = (ax, ax_log)
    return h


def show_decay(h, t, x, envelope, measurement, x0, zeta, f_n):
    """Move ``h`` (:func:`draw_decay`) to a decay record.

    Parameters
    ----------
    t, x : ndarray
        The record: time [s], deflection from rest [m].
    envelope : ndarray
        x0 e^(−ζ ω_n t)/√(1−ζ²) at ``t`` [m] (drawn at ±).
    measurement : crane.physics.decay.DecayMeasurement
        The peaks found (``t_peaks`` [s], ``x_peaks`` [m]) and the decrement ``delta`` [-].
    x0 : float
        The initial deflection [m].
    zeta, f_n : float
        Damping ratio [-] and natural frequency [Hz], for the title.
    """
    meas = measurement
    h.lines["decay"].set_data(t, x * MM)
    h.lines["envelope"].set_data(np.r_[t, np.nan, t], np.r_[envelope * MM, np.nan, -envelope * MM])
    h.lines["peaks"].set_data(meas.t_peaks, meas.x_peaks * MM)
    h.lines["log_decay"].set_data(t, np.abs(x) * MM)
    h.lines["log_peaks"].set_data(meas.t_peaks, meas.x_peaks * MM)
    k = np.arange(meas.t_peaks.size)
    h.lines["log_fit"].set_data(meas.t_peaks, meas.x_peaks[0] * np.exp(-k * meas.delta) * MM)
    x0_mm = x0 * MM
    h.axes[1].set_ylim(min(1e-7 * x0_mm, 0.2 * float(meas.x_peaks.min()) * MM), 2.0 * x0_mm)
    h.axes[0].set_title(f"Free decay of the girder released from $x_0$ = {x0_mm:.3f} mm "
                        f"(ζ = {zeta:.3f}, $f_n$ = {f_n:.1f} Hz)", fontsize=11)
    for a, corners in zip(h.axes, DECAY_LEGEND_CORNERS):
        place_legend(a, corners)


class IdentityFigure:
    """The handles of :func:`draw_identity`.

    Attributes
    ----------
    fig : Figure
    axes : tuple of Axes
        (q1 panel, difference panel).
    lines : dict of Line2D
        ``"paper"``, ``"girder"``, ``"rope"`` (top), ``"diff_paper"``, ``"diff_rope"`` (bottom).
    """


def draw_identity(fig, q1_static, t_end):
    """Build notebook 04's figure in ``fig`` and return its :class:`IdentityFigure`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    q1_static : float
        The static deflection q1st [m] (a dotted line).
    t_end : float
        The runs' length [s].
    """
    h = IdentityFigure()
    h.fig = fig
    ax, ax_d = fig.subplots(2, 1, sharex=True, height_ratios=(3, 2))
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.11, top=0.945, hspace=0.1)
    h.lines = {}
    (h.lines["paper"],) = ax.plot([], [], color="C0", lw=3.0, alpha=0.6, label="paper's model, 3 masses")
    (h.lines["girder"],) = ax.plot([], [], color="k", ls="--", lw=1.2,
                                   label=r"girder alone: $m_1\ddot q_1+b_1\dot q_1+c_1q_1=F_p$")
    (h.lines["rope"],) = ax.plot([], [], color="C1", lw=1.6, label="rope-loaded variant (extension)")
    ax.axhline(q1_static * MM, color="0.5", ls=":", lw=1, label="static $q_{1st}$")
    ax.set_ylabel("Girder deflection $q_1$ [mm]")
    ax.legend(loc=IDENTITY_LEGEND_CORNERS[0][0], fontsize=9)
    ax.set_title("Lifting: girder deflection", fontsize=11)
    (h.lines["diff_paper"],) = ax_d.semilogy([], [], color="C0", lw=1.4, label="paper's model")
    (h.lines["diff_rope"],) = ax_d.semilogy([], [], color="C1", lw=1.4, label="rope-loaded variant")
    ax_d.set_ylim(IDENTITY_FLOOR_MM / 3, 10.0)
    ax_d.set_xlim(0.0, t_end)
    ax_d.set_xlabel("Time $t$ [s]")
    ax_d.set_ylabel(r"$|q_{1,\mathrm{model}} - q_{1,\mathrm{girder}}|$ [mm]")
    ax_d.legend(loc=IDENTITY_LEGEND_CORNERS[1][0], fontsize=9)
    for a in (ax, ax_d):
        a.grid(True, alpha=0.3)
    h.axes = (ax, ax_d)
    return h


def show_identity(h, paper, rope):
    """Move ``h`` (:func:`draw_identity`) to the checks ``paper`` and ``rope`` (the dicts of
    :func:`crane.analysis.forces.girder_equation_check` for the paper's model and the rope-loaded
    variant: ``t`` [s], ``q1_model``, ``q1_girder`` [m])."""
    t = paper["t"]
    h.lines["paper"].set_data(t, paper["q1_model"] * MM)
    h.lines["girder"].set_data(t, paper["q1_girder"] * MM)
    h.lines["rope"].set_data(t, rope["q1_model"] * MM)
    floor = IDENTITY_FLOOR_MM
    h.lines["diff_paper"].set_data(t, np.maximum(np.abs(paper["q1_model"] - paper["q1_girder"]) * MM, floor))
    h.lines["diff_rope"].set_data(t, np.maximum(np.abs(rope["q1_model"] - rope["q1_girder"]) * MM, floor))
    ys = np.r_[paper["q1_model"], rope["q1_model"]] * MM
    lo, hi = float(ys.min()), float(ys.max())
    pad = 0.08 * (hi - lo)
    h.axes[0].set_ylim(lo - pad, hi + 2.5 * pad)
    for a, corners in zip(h.axes, IDENTITY_LEGEND_CORNERS):
        place_legend(a, corners)


class ForcesFigure:
    """The handles of :func:`draw_forces`.

    Attributes
    ----------
    fig : Figure
    axes : ndarray of Axes, 2 × 2
        ``[[lifting force, lowering force], [lifting drum speed, lowering drum speed]]``.
    lines : dict of Line2D
        ``"F_p"``, ``"F_p_needed"``, ``"q3dot_lift"``, ``"v_target_lift"``,
        ``"momentum_T"`` (marker), ``"F_k"`` (simulated force on the rope:
        F_k while the brake slips, then its holding force), ``"F_k_needed"``,
        ``"q3dot_brake"``, ``"intended_brake"`` (v(1 − t/t_k)), ``"stop"`` (marker).
    q_lines, T_lines, tk_lines : list of Line2D
        Q = m2 g in both force panels; t = T and t = t_k in their columns.
    """


def draw_forces(fig, params):
    """Build notebook 05's figure in ``fig`` and return its :class:`ForcesFigure`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    params : CraneParameters
        Its Q = m2 g [N] (fixed), T and t_k [s] (where the marks start).
    """
    p = params
    h = ForcesFigure()
    h.fig = fig
    axes = fig.subplots(2, 2, sharex="col")
    fig.subplots_adjust(left=0.08, right=0.985, bottom=0.11, top=0.95, wspace=0.2, hspace=0.1)
    (af, ab), (vf, vb) = axes
    h.lines = {}
    (h.lines["F_p"],) = af.plot([], [], color="C0", lw=2.0, label="$F_p$, eq. (5), held at $Q$ after $T$")
    (h.lines["F_p_needed"],) = af.plot([], [], color="C2", ls="--", lw=1.4,
                                       label=r"$F_p$ with $F_{din}=\frac{3}{2}(m_2+m_3)v/T$")
    h.q_lines = [af.axhline(p.Q * KN, color="0.5", ls=":", lw=1, label="$Q = m_2 g$"),
                 ab.axhline(p.Q * KN, color="0.5", ls=":", lw=1, label="$Q = m_2 g$")]
    h.T_lines = [af.axvline(p.T, color="0.6", lw=0.8), vf.axvline(p.T, color="0.6", lw=0.8)]
    af.set_title("Lifting: drive force", fontsize=11)
    (h.lines["q3dot_lift"],) = vf.plot([], [], color="C0", lw=2.0, label=r"$\dot q_3$, paper's model")
    (h.lines["v_target_lift"],) = vf.plot([], [], color="k", ls="--", lw=1.0, label="hoisting speed $v$")
    (h.lines["momentum_T"],) = vf.plot([], [], "D", color="C3", ms=7, label="momentum balance at $T$")
    (h.lines["F_k"],) = ab.plot([], [], color="C1", lw=2.0, label="brake: $F_k$, then holding force")
    (h.lines["F_k_needed"],) = ab.plot([], [], color="C2", ls="--", lw=1.4,
                                       label=r"$F_k = m_2g+(m_2+m_3)v/t_k$")
    ab.set_title("Lowering: brake force", fontsize=11)
    (h.lines["q3dot_brake"],) = vb.plot([], [], color="C1", lw=2.0, label=r"$\dot q_3$, paper's model")
    (h.lines["intended_brake"],) = vb.plot([], [], color="k", ls="--", lw=1.0, label="stop in $t_k$ (intended)")
    (h.lines["stop"],) = vb.plot([], [], "D", color="C3", ms=7, label="drum stops (simulated)")
    h.tk_lines = [ab.axvline(p.t_k, color="0.6", lw=0.8), vb.axvline(p.t_k, color="0.6", lw=0.8)]
    for a in (af, ab):
        a.set_ylabel("Force on the rope [kN]")
    for a in (vf, vb):
        a.set_ylabel(r"Drum speed $\dot q_3$ [m/s]")
        a.set_xlabel("Time $t$ [s]")
    for a, corners in zip(axes.flat, FORCES_LEGEND_CORNERS):
        a.grid(True, alpha=0.3)
        a.legend(loc=corners[0], fontsize=8.5)
    h.axes = axes
    return h


def show_forces(h, params, lifting, braking, *, F_p, F_p_needed, F_din_needed, F_k_needed, v_T, t_lift, t_brake):
    """Move ``h`` (:func:`draw_forces`) to a lifting and a braking run of ``params``.

    Parameters
    ----------
    params : CraneParameters
        The runs' set (Q, F_din, T, t_k [s], v_diz [m/s]).
    lifting, braking : Result
        The paper's model, lifting and braking while lowering (``t``, ``x``, ``hoist_force``,
        ``drum_stop_s``).
    F_p, F_p_needed : ndarray
        The drive force of eq. (5) at ``lifting.t`` with the set's F_din and with the F_din that
        reaches v in T [N].
    F_din_needed, F_k_needed : float
        The F_din that reaches v in T and the brake force that stops the drum in t_k [N].
    v_T : float
        The momentum balance's drum speed at T [m/s].
    t_lift, t_brake : float
        The columns' time ranges [s].
    """
    p, lift, brake = params, lifting, braking
    v = p.v_diz
    stop_sim = brake.drum_stop_s
    t = lift.t
    h.lines["F_p"].set_data(t, F_p * KN)
    h.lines["F_p_needed"].set_data(t, F_p_needed * KN)
    h.lines["q3dot_lift"].set_data(t, lift.x[5])
    h.lines["v_target_lift"].set_data([0.0, t_lift], [v, v])
    h.lines["momentum_T"].set_data([p.T], [v_T])
    tb = brake.t
    h.lines["F_k"].set_data(tb, brake.hoist_force * KN)
    h.lines["F_k_needed"].set_data([0.0, p.t_k, p.t_k, t_brake], np.array([F_k_needed, F_k_needed, p.Q, p.Q]) * KN)
    h.lines["q3dot_brake"].set_data(tb, brake.x[5])
    h.lines["intended_brake"].set_data([0.0, p.t_k, t_brake], [v, 0.0, 0.0])
    h.lines["stop"].set_data([stop_sim] if stop_sim is not None else [], [0.0] if stop_sim is not None else [])
    for line in h.T_lines:
        line.set_xdata([p.T, p.T])
    for line in h.tk_lines:
        line.set_xdata([p.t_k, p.t_k])
    (af, ab), (vf, vb) = h.axes
    af.set_xlim(0.0, t_lift)
    ab.set_xlim(0.0, t_brake)
    forces_l = np.r_[p.Q, p.Q + p.F_din, p.Q + F_din_needed] * KN
    # the room above the curves is the legends'
    keep_ylim(af, 0.95 * forces_l.min(), forces_l.min() + 1.35 * (forces_l.max() - forces_l.min()))
    fb = brake.hoist_force * KN
    lo, hi = min(fb.min(), p.Q * KN), max(fb.max(), F_k_needed * KN)
    keep_ylim(ab, lo - 0.05 * (hi - lo), hi + 0.45 * (hi - lo))
    top_l = max(lift.x[5].max(), v, v_T)
    keep_ylim(vf, -0.05 * top_l, 1.45 * top_l)
    keep_ylim(vb, -0.05 * v, 1.45 * v)
    for a, corners in zip(h.axes.flat, FORCES_LEGEND_CORNERS):
        place_legend(a, corners)
