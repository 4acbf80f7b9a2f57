"""The drawings of notebook 09, "Is three masses enough?": one function (or class) per figure.

- :class:`BeamRunFigure` — the girder along the span at a time t, the deflection under the trolley
  q1(t) and the bending moment under it M(t), the beam beside a three-mass model; the explorer of
  :mod:`crane.notebook.beam` updates it, the export bar saves it.
- :func:`convergence_figure` — ψ of the deflections and of the moment against the number of modes N.
- :func:`trolley_figure` — the factors and moments against the trolley position a/L.
- :func:`mode_shapes_figure` — the first modes of girder, rope and drum, the girder drawn along the span.

Lengths in mm, moments in kN m, times in s or ms on screen; SI in the data.
"""
import numpy as np

from crane.figures.plotting import fit_y, lecture_mode, lecture_text, live_figure, text_size
from crane.params.units import KN, MM

BEAM_COLOR = "#2c5d9e"
THREE_COLOR = "#d08a2e"
STATIC_COLOR = "0.45"


def _time_panel(ax, ylabel, three_label, static_label):
    """A panel of an output against time: the beam's curve, the three masses' (dashed, on top: where they
    agree both stay visible), the static value and a marker of the drawn time; the legend above it."""
    (beam,) = ax.plot([], [], color=BEAM_COLOR, lw=2.0, label="beam, $N$ modes")
    (three,) = ax.plot([], [], color=THREE_COLOR, lw=1.6, ls="--", label=three_label)
    static = ax.axhline(0.0, color=STATIC_COLOR, ls=":", lw=1.0, label=static_label)
    now = ax.axvline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel("Time $t$ [s]")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8.5, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=2, frameon=False, borderaxespad=0.2)
    return beam, three, static, now


class BeamRunFigure:
    """Girder along the span (top), q1(t) and M(t) under the trolley (bottom), beam and three masses.

    Parameters
    ----------
    figsize : tuple
        Inches at 100 dpi (880 px wide fits beside JupyterLab's file browser).

    Attributes
    ----------
    fig : matplotlib Figure
    """

    def __init__(self, figsize=(8.8, 5.6)):
        fig = live_figure(figsize=figsize, layout="constrained")
        grid = fig.add_gridspec(2, 2, height_ratios=(1.0, 1.15))
        self.ax_span = fig.add_subplot(grid[0, :])
        self.ax_q = fig.add_subplot(grid[1, 0])
        self.ax_m = fig.add_subplot(grid[1, 1])
        self.fig = fig
        ax = self.ax_span
        (self.static,) = ax.plot([], [], color=STATIC_COLOR, ls="--", lw=1.2, label="static, load at rest")
        (self.shape,) = ax.plot([], [], color=BEAM_COLOR, lw=2.4, label="girder at time $t$")
        (self.peak_shape,) = ax.plot([], [], color=BEAM_COLOR, lw=1.0, alpha=0.35, label="at the peak under the trolley")
        (self.trolley,) = ax.plot([], [], marker="v", ms=11, color="#c0392b", ls="none", label="trolley at $a$")
        ax.plot([0.0, 1.0], [0.0, 0.0], color="0.2", lw=0.8)
        ax.plot([0.0, 1.0], [0.0, 0.0], marker="^", ms=9, color="0.2", ls="none")
        ax.set_xlim(-0.02, 1.02)
        ax.invert_yaxis()                          # down is down
        ax.set_xlabel("Position along the span $x/L$ [-]")
        ax.set_ylabel("Deflection $w$ [mm]\n(down)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8.5, loc="lower center", ncols=4, bbox_to_anchor=(0.5, 1.0), frameon=False)

        self.q_beam, self.q_three, self.q_static, self.q_now = _time_panel(
            self.ax_q, "Deflection under\nthe trolley $q_1$ [mm]", "three masses at $a$", "static $q_{1st}$")
        self.m_beam, self.m_three, self.m_static, self.m_now = _time_panel(
            self.ax_m, "Moment under\nthe trolley $M$ [kN m]", r"three masses: $\psi(t)\,Pab/L$", "static $Pab/L$")
        # above the legend, which stands on the axes' top (taller in the lecture's larger text)
        self.title = self.ax_span.set_title("", fontsize=text_size(10), loc="left", pad=30 if lecture_mode() else 26)

    def show(self, beam, three, t_index):
        """Draw a beam run and a three-mass run (:class:`crane.numerics.results.Result`) at sample ``t_index``.

        The three-mass run's moment is its deflection ratio times the static moment P a b/L: how
        the paper's model gives the stress (σ = ψ σ_static).
        """
        g = beam.model.girder
        p = beam.params
        x = np.linspace(0.0, g.span, 201)
        eta = beam.q[: g.modes]
        statics = g.static_outputs(p, p.Q)
        k = int(np.clip(t_index, 0, len(beam.t) - 1))
        w_now = g.deflection_along(eta[:, k], x) * MM
        s = beam.summary
        k_peak = int(np.argmin(np.abs(beam.t - s.t_q1_max_s)))
        w_static = g.deflection_along(g.shape_at_trolley() * p.Q / g.modal_stiffness(), x) * MM
        w_peak = g.deflection_along(eta[:, k_peak], x) * MM
        self.static.set_data(x / g.span, w_static)
        self.shape.set_data(x / g.span, w_now)
        self.peak_shape.set_data(x / g.span, w_peak)
        a = float(g.a_over_L)
        self.trolley.set_data([a], [float(beam.q1[k]) * MM])
        # the frame of the run, the same for every t: the girder moves in it; down is down
        every = g.deflection_along(eta[:, ::max(1, len(beam.t) // 400)], x) * MM
        lo, hi = min(0.0, float(every.min())), max(0.0, float(every.max()), float(w_static.max()))
        pad = 0.12 * (hi - lo) or 1e-3
        self.ax_span.set_ylim(hi + pad, lo - pad)

        t = beam.t
        # at most about 1000 points a curve, more than one a pixel column (the peaks are the solver's, not these)
        every = slice(None, None, max(1, len(t) // 1000))
        q1_three = three.q1 * MM
        self.q_beam.set_data(t[every], beam.q1[every] * MM)
        self.q_three.set_data(three.t, q1_three)
        self.q_static.set_ydata([s.q1_static_m * MM] * 2)
        self.q_now.set_xdata([t[k]] * 2)
        self.ax_q.set_xlim(0.0, t[-1])
        fit_y(self.ax_q, beam.q1 * MM, q1_three, [s.q1_static_m * MM])

        moment = g.moment_shape() @ eta[:, every] * KN
        m_three = three.q1 / three.params.q1_static * statics["moment_exact_N_m"] * KN
        self.m_beam.set_data(t[every], moment)
        self.m_three.set_data(three.t, m_three)
        self.m_static.set_ydata([statics["moment_exact_N_m"] * KN] * 2)
        self.m_now.set_xdata([t[k]] * 2)
        self.ax_m.set_xlim(0.0, t[-1])
        fit_y(self.ax_m, moment, m_three, [statics["moment_exact_N_m"] * KN])
        self.title.set_text(f"Beam of {g.modes} mode{'s' if g.modes > 1 else ''}, trolley at a/L = {a:.2f}, "
                            f"span {g.span:g} m: "
                            f"$\\psi_{{q1}}$ = {s.psi_girder:.3f}, $\\psi_M$ = {s.psi_moment:.3f}; "
                            f"three masses $\\psi$ = {three.summary.psi_girder:.3f}")


def convergence_figure(studies, fig=None, figsize=(8.8, 3.9)):
    """ψ against N (left) and the distance from the converged value (right), for each study.

    Parameters
    ----------
    studies : list of dict
        :func:`crane.analysis.beam.convergence` results.
    fig : matplotlib Figure, optional
        Drawn into (a notebook's ``plt.figure``); default a new one.

    Returns
    -------
    matplotlib Figure
    """
    fig = fig if fig is not None else live_figure(figsize=figsize, layout="constrained")
    ax_psi, ax_err = fig.subplots(1, 2)
    styles = {"psi_q1": ("o", "-", r"$\psi$ of $q_1$"), "psi_moment": ("s", "--", r"$\psi_M$ of the moment")}
    colors = (BEAM_COLOR, "#7b3294")
    for study, color in zip(studies, colors):
        N = np.array([r["modes"] for r in study["rows"]])
        for key, (marker, ls, what) in styles.items():
            psi = np.array([r[key] for r in study["rows"]])
            ax_psi.plot(N, psi, marker=marker, ls=ls, color=color, label=f"{study['crane'].split(' (')[0]}: {what}")
            err = np.abs(psi / study["converged"][key] - 1.0)
            keep = err[:-1] > 0            # the largest N is the reference of the deflections
            ax_err.plot(N[:-1][keep], err[:-1][keep], marker=marker, ls=ls, color=color)
        ax_psi.axhline(study["three_mass"], color=color, lw=1.0, ls=":",
                       label=f"{study['crane'].split(' (')[0]}: three masses")
    N_ref = np.array([4.0, 64.0])
    ax_err.plot(N_ref, 0.25 * (N_ref / 4.0) ** -1.0, color="0.5", lw=1.0)
    ax_err.text(16, 0.25 / 4.0 * 1.4, r"$\propto N^{-1}$", color="0.4", fontsize=text_size(9))
    ax_err.axhline(0.01, color="#c0392b", lw=1.0, ls=":")
    ax_err.text(1.05, 0.0125, "1 %", color="#c0392b", fontsize=text_size(9))
    for ax in (ax_psi, ax_err):
        ax.set_xscale("log", base=2)
        ax.set_xticks([1, 2, 4, 8, 16, 32, 64], ["1", "2", "4", "8", "16", "32", "64"])
    ax_err.set_yscale("log")
    ax_psi.set_xlabel("Number of modes $N$")
    ax_psi.set_ylabel(r"Dynamic factor $\psi$ [-]")
    ax_err.set_xlabel("Number of modes $N$")
    ax_err.set_ylabel(r"$|\psi(N)/\psi_\infty - 1|$ [-]")
    for ax in (ax_psi, ax_err):
        ax.grid(alpha=0.3, which="both")
    fig.legend(*ax_psi.get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize=text_size(8.5),
               frameon=False)
    return lecture_text(fig)


def trolley_figure(rows, fig=None, figsize=(8.8, 3.8)):
    """Factors (left) and peak moments (right) against the trolley position a/L.

    Parameters
    ----------
    rows : list of dict
        :func:`crane.analysis.beam.trolley_positions`.
    fig : matplotlib Figure, optional
        Drawn into; default a new one.
    """
    fig = fig if fig is not None else live_figure(figsize=figsize, layout="constrained")
    ax_psi, ax_m = fig.subplots(1, 2)
    a = np.array([r["a_over_L"] for r in rows])
    ax_psi.plot(a, [r["psi_q1"] for r in rows], "o-", color=BEAM_COLOR, label=r"beam: $\psi$ of $q_1$")
    ax_psi.plot(a, [r["psi_moment_converged"] for r in rows], "s--", color=BEAM_COLOR,
                label=r"beam: $\psi_M$ of the moment (converged)")
    ax_psi.plot(a, [r["psi_three_mass"] for r in rows], "^:", color=THREE_COLOR, label=r"three masses with $c(a)$")
    ax_psi.set_xlabel("Trolley position $a/L$ [-]")
    ax_psi.set_ylabel(r"Dynamic factor $\psi$ [-]")
    ax_psi.legend(fontsize=8, loc="lower right")
    ax_m.plot(a, [r["moment_max_N_m"] * KN for r in rows], "o-", color=BEAM_COLOR, label="under the trolley")
    ax_m.plot(a, [r["moment_mid_max_N_m"] * KN for r in rows], "s--", color="#7b3294", label="at midspan")
    ax_m.set_xlabel("Trolley position $a/L$ [-]")
    ax_m.set_ylabel("Peak bending moment $M$ [kN m]")
    ax_m.legend(fontsize=8, loc="lower right")
    for ax in (ax_psi, ax_m):
        ax.grid(alpha=0.3)
    return lecture_text(fig)


def mode_shapes_figure(model, count=4, fig=None, figsize=(8.8, 3.4)):
    """The first ``count`` undamped modes (drum free, rigid-body mode left out), the girder along the span.

    Each panel draws the girder's deflection w(x) of the mode, scaled to 1 at its largest, and
    names the rope's and the drum's share (q2 and q3 of the mode on the same scale).
    """
    from scipy.linalg import eigh

    omega2, vectors = eigh(model.stiffness_matrix, model.mass_matrix)
    keep = omega2 > 1e-9 * np.max(np.abs(omega2))
    omega2, vectors = omega2[keep][:count], vectors[:, keep][:, :count]
    g = model.girder
    x = np.linspace(0.0, g.span, 201)
    fig = fig if fig is not None else live_figure(figsize=figsize, layout="constrained")
    axes = fig.subplots(1, len(omega2), sharey=True)
    for ax, w2, v in zip(np.atleast_1d(axes), omega2, vectors.T):
        w = g.deflection_along(v[: g.modes], x)
        scale = max(np.max(np.abs(w)), abs(v[-2]), abs(v[-1]))
        ax.plot(x / g.span, w / scale, color=BEAM_COLOR, lw=2.0)
        ax.axhline(0.0, color="0.2", lw=0.8)
        ax.plot([float(g.a_over_L)], [float(g.shape_at_trolley() @ v[: g.modes]) / scale], "v", color="#c0392b", ms=8)
        ax.set_title(f"{np.sqrt(w2) / (2 * np.pi):.4g} Hz\nrope {v[-2] / scale:+.2f}, drum {v[-1] / scale:+.2f}",
                     fontsize=text_size(9))
        ax.set_xlabel("$x/L$ [-]")
        ax.grid(alpha=0.3)
        ax.invert_yaxis() if not ax.yaxis_inverted() else None
    np.atleast_1d(axes)[0].set_ylabel("Girder shape (down) [-]")
    return lecture_text(fig)
