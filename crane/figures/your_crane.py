"""Figures of notebook 10, "Your own crane": the lift-off run and the factors over speed, and the one-page summary.

- The explorer's figure (:func:`draw_assessment` builds it once and returns its handles, an
  :class:`AssessmentFigure`; :func:`show_assessment` moves them for another crane, on each change of
  :class:`crane.notebook.your_crane.CraneExplorer`'s form), two panels. Left: the lift-off at the
  drive class's speed, the girder's q1/q1st and the rope's S/(m2 g) over time, the instant the load
  leaves the ground (dotted) and the ψ of both in the panel's title. Right: the model's lift-off
  factors (girder ψ, rope ψ_rope) over the speed of the drum at lift-off beside EN 13001-2's φ2 of
  the crane's hoisting class and drive class, the crane's v_h (dashed) with the model's factors and
  the beam's (8 modes) there, and the other codes' factors at the rated speed, labelled; the legend
  above the panel, the crane, its class, v_h and φ2 in the figure's title.
- :func:`summary_page`: an A4 page with the crane, its derived parameters, the class, the
  codes' factors and the model's, and the plot over speed; :func:`write_summary_pdf` writes it
  atomically (a temporary file, then linked to a name no file has: nothing is overwritten).
"""
import os
from pathlib import Path
import tempfile

import numpy as np

from crane.analysis import standards as st
from crane.params.errors import CraneInputError

#: Colours of the series.
GIRDER, ROPE, CODE = "#2c5d9e", "#e08a1e", "#c0392b"


class AssessmentFigure:
    """The handles of :func:`draw_assessment`.

    Attributes
    ----------
    fig : Figure
    ax_run : Axes
        The lift-off run: ``girder_line`` (q1/q1st), ``rope_line`` (S/(m2 g)), ``liftoff_line``
        (the load leaves the ground), ``run_title``.
    ax_speed : Axes
        The factors over speed: ``model_girder``, ``model_rope`` (the model's ψ and ψ_rope),
        ``en_line`` (EN 13001-2's φ2 of the crane's class), ``model_points`` and ``beam_points``
        (the model and the beam at the drive class's speed), ``code_points`` (EN 13001-2 there),
        ``speed_line`` (v_h), ``other_points`` and ``code_labels`` (the other codes at the rated
        speed).
    title : Text
        The figure's title: the crane, its class, v_h and φ2.
    """


def draw_assessment(fig):
    """Build notebook 10's figure in ``fig`` (empty artists) and return its :class:`AssessmentFigure`."""
    h = AssessmentFigure()
    h.fig = fig
    grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 1.15), wspace=0.28, left=0.075, right=0.97,
                            bottom=0.12, top=0.78)
    h.ax_run = ax = fig.add_subplot(grid[0, 0])
    (h.girder_line,) = ax.plot([], [], color=GIRDER, lw=2.2, label=r"girder $q_1/q_{1st}$")
    (h.rope_line,) = ax.plot([], [], color=ROPE, lw=2.2, label=r"rope $S/(m_2 g)$")
    h.liftoff_line = ax.axvline(np.nan, color="0.4", ls=":", lw=1.5)
    ax.axhline(1.0, color="0.6", lw=0.8)
    ax.set_xlabel("Time after the drum starts $t$ [s]")
    ax.set_ylabel("Load's share, dynamic [-]")
    ax.grid(True, lw=0.5, alpha=0.5)
    ax.legend(loc="lower right", fontsize=9, framealpha=0.9)
    h.run_title = ax.set_title("", loc="left", fontsize=10)
    h.ax_speed = bx = fig.add_subplot(grid[0, 1])
    (h.model_girder,) = bx.plot([], [], color=GIRDER, lw=2.6, label=r"model: girder $\psi$")
    (h.model_rope,) = bx.plot([], [], color=ROPE, lw=2.6, label=r"model: rope $\psi_{rope}$")
    (h.en_line,) = bx.plot([], [], color=CODE, lw=2.0, label=r"EN 13001-2 $\varphi_2$")
    (h.model_points,) = bx.plot([], [], "o", ms=9, color="k", mfc="white", mew=1.8, zorder=5)
    (h.code_points,) = bx.plot([], [], "s", ms=8, color=CODE, zorder=5)
    (h.beam_points,) = bx.plot([], [], "D", ms=5, color="k", zorder=6, label="beam, 8 modes")
    h.speed_line = bx.axvline(np.nan, color="k", lw=1.0, ls="--")
    (h.other_points,) = bx.plot([], [], "s", ms=7, mfc="white", mec="0.3", mew=1.5, zorder=5,
                                label="other codes at the rated v")
    h.code_labels = [bx.text(np.nan, np.nan, "", fontsize=8.5, color="0.25", va="center", ha="right")
                     for _ in range(3)]
    bx.set_xlabel("Speed of the drum at lift-off $v_h$ [m/s]")
    bx.set_ylabel(r"Dynamic factor $\psi$, $\varphi_2$ [-]")
    bx.grid(True, lw=0.5, alpha=0.5)
    _legend(h)
    h.title = fig.suptitle("", x=0.075, y=0.985, ha="left", fontsize=11.5)
    return h


def show_assessment(h, design, assessment, run, curves):
    """Move ``h`` (:func:`draw_assessment`) to one crane: ``design`` (:func:`crane.analysis.crane_design.derive`),
    ``assessment`` of :func:`crane.analysis.assessment.assess`, ``run`` the lift-off Result at v_h (or None
    outside the model), ``curves`` of :func:`~crane.analysis.assessment.factors_over_speed`."""
    a, m = assessment, assessment["model"]
    p = design.params
    if run is not None:
        t = run.t
        q1 = run.x[0] / p.q1_static
        S = run.rope_force / (p.m2 * p.g)
        h.girder_line.set_data(t, q1)
        h.rope_line.set_data(t, S)
        h.liftoff_line.set_xdata([m["t_liftoff_s"]] * 2)
        top = max(float(np.max(q1)), float(np.max(S)))
        h.ax_run.set_xlim(0.0, float(t[-1]))
        h.ax_run.set_ylim(-0.05, max(1.1, top + 0.08))
        h.run_title.set_text(f"lift-off at {m['speed_m_s']:.3f} m/s: load off at {m['t_liftoff_s']:.2f} s, "
                             f"ψ = {m['psi_girder']:.3f} / {m['psi_rope']:.3f}")
    else:
        h.girder_line.set_data([], [])
        h.rope_line.set_data([], [])
        h.liftoff_line.set_xdata([np.nan] * 2)
        h.run_title.set_text(f"lift-off at {m['speed_m_s']:.3f} m/s: outside the model ({m['status']})")
    v = curves.index.to_numpy()
    hc = a["hoisting_class"]["class"]
    h.model_girder.set_data(v, curves["model_psi_girder"].to_numpy())
    h.model_rope.set_data(v, curves["model_psi_rope"].to_numpy())
    h.en_line.set_data(v, curves[f"{st.EN_13001} {hc}"].to_numpy())
    h.en_line.set_label(rf"EN 13001-2 {hc}, {design.drive_class}")
    _legend(h)
    h.model_points.set_data([m["speed_m_s"]] * 2, [m["psi_girder"], m["psi_rope"]])
    b = a.get("model_beam", {})
    if b.get("status") == "ok":
        h.beam_points.set_data([b["speed_m_s"]] * 2, [b["psi_girder"], b["psi_rope"]])
        h.beam_points.set_label(f"beam, {b['modes']} modes")
    else:
        h.beam_points.set_data([], [])
    codes = a["phi2"]
    h.code_points.set_data([codes[st.EN_13001]["speed_m_s"]], [codes[st.EN_13001]["factor"]])
    h.speed_line.set_xdata([a["v_h_m_s"]] * 2)
    finite = np.concatenate([curves[c].to_numpy() for c in ("model_psi_girder", "model_psi_rope",
                                                          f"{st.EN_13001} {hc}")])
    finite = finite[np.isfinite(finite)]
    others = [codes[c]["factor"] for c in (st.FEM_1001, st.CMAA_70, st.DIN_15018)]
    top = max(float(finite.max()) if finite.size else 1.5, *others)
    h.ax_speed.set_xlim(0.0, float(v[-1]))
    h.ax_speed.set_ylim(1.0, top + 0.08)
    groups = {}   # codes with the same factor share one label, left of their marker at the rated speed
    short = {st.FEM_1001: "FEM", st.CMAA_70: "CMAA", st.DIN_15018: "DIN"}
    for code in (st.FEM_1001, st.CMAA_70, st.DIN_15018):
        f = codes[code]
        name = short[code] + (f" {f['class']}" if code == st.DIN_15018 else "")
        groups.setdefault(round(f["factor"], 3), []).append(name)
    rated = float(design.params.v_diz)
    h.other_points.set_data([rated] * len(others), others)
    labels = list(groups.items()) + [(np.nan, [])] * (len(h.code_labels) - len(groups))
    for text, (value, names) in zip(h.code_labels, labels):
        text.set_position((rated - 0.02 * float(v[-1]), value))
        text.set_text(f"{', '.join(names)} {value:.3f}" if names else "")
    h.title.set_text(f"{design.name}:  {hc} (δ = {a['deflection_m'] * 1e3:.1f} mm), {design.drive_class}, "
                     f"v_h = {a['v_h_m_s']:.3f} m/s, φ2 = {codes[st.EN_13001]['factor']:.3f}")


def _legend(h):
    """The right panel's legend, above it in two columns (the curves and labels stay free)."""
    h.ax_speed.legend(loc="lower left", bbox_to_anchor=(0.0, 1.01), ncol=2, fontsize=8.5, frameon=False,
                      borderaxespad=0.0, handlelength=1.6, columnspacing=1.0)


def summary_page(design, assessment, curves):
    """A one-page summary (A4 portrait Figure): the crane, its parameters, the class and factors, the plot."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    a, m, codes = assessment, assessment["model"], assessment["phi2"]
    fig = Figure(figsize=(8.27, 11.69))
    FigureCanvasAgg(fig)
    fig.text(0.07, 0.965, design.name, fontsize=15, weight="bold", va="top")
    fig.text(0.07, 0.94, design.description, fontsize=9.5, style="italic", va="top")
    lines = ["Model parameters (three-mass model, SI)"]
    for row in design.rows:
        value = "" if np.isnan(row.value) else f"{row.value:.5g} {row.unit}"
        formula = row.formula if len(row.formula) <= 86 else row.formula[:83] + "..."
        lines.append(f"  {row.symbol:<11}{value:<17}{formula}")
    lines.append("")
    lines.append(f"Characteristic deflection δ = m2 g (1/c1 + 1/c_ue) = {a['deflection_m'] * 1e3:.1f} mm "
                 f"→ EN 13001-2 {a['hoisting_class']['class']}")
    if a["span_over_deflection"] is not None:
        met = ", ".join(f"{d['limit'].split(' ')[0]} {'met' if d['met'] else 'not met'}" for d in a["deflection_limits"])
        lines.append(f"Girder under load and trolley {a['deflection_girder_m'] * 1e3:.1f} mm: L/δ = "
                     f"{a['span_over_deflection']:.0f} ({met})")
        if a["stress_static_Pa"] is not None:
            lines.append(f"Static bending stress {a['stress_static_Pa'] / 1e6:.0f} MPa "
                         f"(limit {a['stress_limit_Pa'] / 1e6:g} MPa)")
    lines.append("")
    lines.append(f"Hoisting factors, drive class {design.drive_class}, v_h = {a['v_h_m_s']:.3f} m/s")
    for code, f in codes.items():
        lines.append(f"  {code:<13}{f['class']:<8}{f['factor']:.3f}  at {f['speed_m_s']:.3f} m/s")
    if m["status"] == "ok":
        lines.append(f"  model (lift-off, speed drive, rope-loaded) at {m['speed_m_s']:.3f} m/s: girder ψ = "
                     f"{m['psi_girder']:.3f}, rope ψ = {m['psi_rope']:.3f}")
        b = a.get("model_beam", {})
        if b.get("status") == "ok":
            lines.append(f"  the girder as a beam of {b['modes']} modes: girder ψ = {b['psi_girder']:.3f}, "
                         f"rope ψ = {b['psi_rope']:.3f}")
    else:
        lines.append(f"  model at {m['speed_m_s']:.3f} m/s: outside the model ({m['status']})")
    lines.append("")
    lines.append("Codes: secondary transcriptions, not checked against the standard texts.")
    lines.append("Girder: " + a["girder_model"] + ".")
    fig.text(0.07, 0.915, "\n".join(lines), fontsize=7.6, family="monospace", va="top", linespacing=1.35)
    ax = fig.add_axes((0.12, 0.1, 0.82, 0.3))
    v = curves.index.to_numpy()
    hc = a["hoisting_class"]["class"]
    ax.plot(v, curves["model_psi_girder"], color=GIRDER, lw=2, label="model: girder ψ")
    ax.plot(v, curves["model_psi_rope"], color=ROPE, lw=2, label="model: rope ψ_rope")
    ax.plot(v, curves[f"{st.EN_13001} {hc}"], color=CODE, lw=1.8, label=f"EN 13001-2 {hc}, {design.drive_class}")
    ax.axvline(a["v_h_m_s"], color="k", ls="--", lw=1)
    ax.set_xlabel("Speed of the drum at lift-off v_h [m/s]")
    ax.set_ylabel("Dynamic factor [-]")
    ax.grid(True, lw=0.5, alpha=0.5)
    ax.legend(fontsize=8)
    return fig


def write_summary_pdf(fig, folder, stem, metadata=None):
    """Write ``fig`` as PDF to ``folder/stem.pdf`` (or ``stem-2.pdf`` ...) atomically; returns the path.

    The PDF is written to a temporary file in the same folder first and then linked to the
    first free name (:func:`os.link` fails on an existing name, so no file is replaced and a
    reader never sees half a file); the temporary file is removed.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(prefix=f".{stem}-", suffix=".pdf.tmp", dir=folder)
    try:
        with os.fdopen(handle, "wb") as out:
            fig.savefig(out, format="pdf", metadata=metadata or {})
        n = 1
        while True:
            path = folder / (f"{stem}.pdf" if n == 1 else f"{stem}-{n}.pdf")
            try:
                os.link(tmp, path)
                return path
            except FileExistsError:
                n += 1
            except OSError as exc:  # a file system without hard links: an exclusive rename instead
                if n > 1000:
                    raise CraneInputError(f"cannot write the summary into {folder}: {exc}") from None
                if not path.exists():
                    os.replace(tmp, path)
                    return path
                n += 1
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
