"""The standard report figures, written without Jupyter (``python -m crane figures``).

Each figure is a :class:`matplotlib.figure.Figure` drawn by one function of
this module (no pyplot, no global state, Agg when saved) from the Table 1
defaults, with the paper's model and the exact solver:

===================  ==========================================================
``fig5_lifting_q1``  girder deflection q1(t) while lifting (the paper's Fig. 5)
``fig6_braking_q1``  q1(t) while braking a lowering load (the paper's Fig. 6)
``rope_force``       rope force S(t) of both cases
``lifting_vs_braking``  the two peaks side by side, the stresses they imply
                     and the paper's σ_u, σ_k
``fig1_...fig4_``    the schematics of the paper's lost Figs. 1-4, when
                     :mod:`crane.figures.schematics` is installed
===================  ==========================================================

The drawing functions take a figure to draw into, so a notebook can pass an
ipympl figure and show the same picture the report gets. Every file carries
its parameter set in its metadata (:func:`crane.figures.exports.figure_metadata`).
"""
from pathlib import Path

import numpy as np

from crane.analysis.stress import (SIGMA_BRAKING_PAPER, SIGMA_LIFTING_PAPER, SIGMA_STANDARDS_PAPER,
                       paper_stress_comparison)
from crane.params.errors import CraneInputError
from crane.figures import schematics
from crane.figures.exports import FIGURE_FORMATS, figure_metadata
from crane.figures.motion import draw_motion, motion_title, show_motion
from crane.params.files import target_path, write_new
from crane.params.parameters import CraneParameters
from crane.figures.plotting import label, screen
from crane.numerics.solvers import solve
from crane.params.units import MM, MPA



def _runs(params=None):
    """The paper's model solved exactly for both cases, on the default grid."""
    p = params or CraneParameters.from_table1()
    return {"params": p, "lifting": solve(p, "lifting"), "braking": solve(p, "braking")}


def _metadata(runs, figure, cases):
    """Parameters stored in a file: the figure, its cases, the model and the SI set."""
    return {"figure": figure, "cases": list(cases), "variant": "paper", "method": "exact",
            **runs["params"].as_dict()}


def _q1_figure(fig, runs, case):
    """The q1 row of the explorers' motion figure (:func:`crane.figures.motion.draw_motion`, the
    same drawing), for the run of ``case``, with its peak, ψ and static deflection in the title."""
    r = runs[case]
    s = r.summary
    drawing = draw_motion(fig, case, panels="q1")
    show_motion(drawing, r, title=(
        f"{motion_title(case)}\npeak $q_{{1,max}}$ = {s.q1_max_m * MM:.3f} mm at {s.t_q1_max_s:.3f} s, "
        f"static $q_{{1st}}$ = {s.q1_static_m * MM:.3f} mm, $\\psi$ = {s.psi_girder:.3f}"))
    return drawing


def draw_fig5_lifting_q1(fig, runs=None):
    """Fig. 5: the girder deflection q1(t) while lifting, eqs. (23)-(24); returns the metadata."""
    runs = runs or _runs()
    _q1_figure(fig, runs, "lifting")
    return _metadata(runs, "fig5_lifting_q1", ["lifting"])


def draw_fig6_braking_q1(fig, runs=None):
    """Fig. 6: q1(t) while braking a lowering load, eqs. (27)-(28); returns the metadata."""
    runs = runs or _runs()
    _q1_figure(fig, runs, "braking")
    return _metadata(runs, "fig6_braking_q1", ["braking"])


def draw_rope_force(fig, runs=None):
    """Rope force S(t) = c_ue (q2 + f_st) + b2 q̇2 of both cases; returns the metadata."""
    runs = runs or _runs()
    axes = fig.subplots(1, 2)
    titles = {"lifting": "Acceleration while lifting", "braking": "Braking while lowering"}
    for ax, case in zip(axes, ("lifting", "braking")):
        r = runs[case]
        d, s = screen(r), r.summary
        weight = r.params.m2 * r.params.g * 1e-3
        ax.plot(d["t"], d["S"], color="C1", lw=1.4, label="$S(t)$")
        ax.axhline(weight, color="0.3", ls="--", lw=1, label=f"$m_2 g$ = {weight:.4f} kN")
        ax.set(xlabel=label("t"), ylabel=label("S"), xlim=(0, r.t[-1]), title=titles[case])
        ax.text(0.98, 0.96, f"$S_{{max}}$ = {s.rope_force_max_N * 1e-3:.4f} kN\n"
                            f"$S_{{max}}/(m_2 g)$ = {s.psi_rope:.3f}",
                transform=ax.transAxes, ha="right", va="top", fontsize="small",
                bbox=dict(facecolor="white", edgecolor="0.8"))
        if case == "braking" and s.drum_stop_s is not None:
            ax.axvline(s.drum_stop_s, color="C3", ls="--", lw=1.2, label="drum stops")
        # where each curve leaves room: right of the start, under the plateau
        where = dict(loc="center right") if case == "lifting" else dict(loc="lower center",
                                                                          bbox_to_anchor=(0.4, 0.03))
        ax.legend(fontsize="small", **where)
        ax.grid(True, lw=0.4, alpha=0.5)
    return _metadata(runs, "rope_force", ["lifting", "braking"])


def draw_lifting_vs_braking(fig, runs=None, comparison=None):
    """The two cases compared: q1 over the first 0.3 s and the stresses; returns the metadata.

    The stress scale is calibrated on the paper's σ_u = 80.64 MPa at the
    lifting peak (:func:`crane.analysis.stress.paper_stress_comparison`); the bars
    set the braking stress this implies beside the paper's σ_k = 60.48 MPa
    and the standards' 83.19 MPa.
    """
    runs = runs or _runs()
    cmp = comparison or paper_stress_comparison(runs["params"])
    ax, bars = fig.subplots(1, 2, width_ratios=(1.5, 1.0))
    for case, color, text in (("lifting", "C0", "lifting (start, eq. 23)"),
                              ("braking", "C1", "lowering (brake, eq. 27)")):
        r = runs[case]
        d, s = screen(r), r.summary
        keep = r.t <= 0.3
        ax.plot(d["t"][keep], d["q1"][keep], color=color, lw=1.6,
                label=f"{text}: peak {s.q1_max_m * MM:.3f} mm, $\\psi$ = {s.psi_girder:.3f}")
        ax.plot([s.t_q1_max_s], [s.q1_max_m * MM], "v", color=color, ms=8)
    q1st = runs["params"].q1_static * MM
    ax.axhline(q1st, color="0.3", ls="--", lw=1, label=f"static $q_{{1st}}$ = {q1st:.3f} mm")
    ax.set(xlabel=label("t"), ylabel=label("q1"), xlim=(0, 0.3),
           title=f"Peaks: model ratio {cmp['ratio_model']:.3f}, paper's $\\sigma_u/\\sigma_k$ = "
                 f"{cmp['ratio_paper']:.3f}")
    ax.legend(loc="center right", fontsize="small")
    ax.grid(True, lw=0.4, alpha=0.5)

    names = ["lifting\n(calibrated)", "braking\nmodel", "braking\npaper", "standards\n$\\vartheta$ = 1.15"]
    values = np.array([SIGMA_LIFTING_PAPER, cmp["sigma_braking_model_Pa"], SIGMA_BRAKING_PAPER,
                       SIGMA_STANDARDS_PAPER]) * MPA
    colors = ["C0", "C1", "0.6", "0.35"]
    drawn = bars.bar(names, values, color=colors, width=0.65)
    for rect, value in zip(drawn, values):
        bars.text(rect.get_x() + rect.get_width() / 2, value + 1.0, f"{value:.2f}", ha="center", va="bottom",
                  fontsize="small")
    bars.set(ylabel=r"Girder stress $\sigma$ [MPa]", ylim=(0, 1.15 * values.max()),
             title="Stress at the peak\n(80.64 MPa at the lifting peak,\nown weight excluded)")
    bars.tick_params(axis="x", labelsize="small")
    bars.grid(True, axis="y", lw=0.4, alpha=0.5)
    return _metadata(runs, "lifting_vs_braking", ["lifting", "braking"])


def _schematic_specs():
    """Figs. 1-4, drawn by :mod:`crane.figures.schematics`."""
    wanted = (("fig1_bridge_crane", "draw_bridge_crane", (8.0, 4.6), False,
               "Fig. 1: the bridge crane (schematic)"),
              ("fig2_lifting_model", "draw_lifting_model", (5.5, 7.0), True,
               "Fig. 2: the dynamic model while lifting"),
              ("fig3_vertical_plan", "draw_vertical_plan", (5.5, 6.5), True,
               "Fig. 3: the crane in the vertical plane"),
              ("fig4_lowering_model", "draw_lowering_model", (5.5, 7.0), True,
               "Fig. 4: the dynamic model while lowering"))
    specs = []
    for name, func_name, size, takes_params, title in wanted:
        draw = getattr(schematics, func_name)

        def builder(fig, runs, draw=draw, takes_params=takes_params, name=name):
            ax = fig.add_subplot()
            if takes_params:
                draw(ax, runs["params"])
            else:
                draw(ax)
            return _metadata(runs, name, [])

        specs.append((name, title, size, builder))
    return specs


def report_figures():
    """The report figures in order: (name, title, figsize [in], draw(fig, runs) -> metadata)."""
    return [
        ("fig5_lifting_q1", "Girder deflection q1 while lifting (Fig. 5)", (10.0, 4.2), draw_fig5_lifting_q1),
        ("fig6_braking_q1", "Girder deflection q1 while braking a lowering load (Fig. 6)", (10.0, 4.2),
         draw_fig6_braking_q1),
        ("rope_force", "Rope force S of both cases", (10.0, 4.0), draw_rope_force),
        ("lifting_vs_braking", "Lifting against braking: peaks and stresses", (11.0, 4.4),
         draw_lifting_vs_braking),
        *_schematic_specs(),
    ]


def check_formats(formats):
    """The formats as a list without repeats; raise CraneInputError for an unknown or empty one."""
    valid = ", ".join(FIGURE_FORMATS)
    out = []
    for fmt in formats:
        key = str(fmt).strip().lower().lstrip(".")
        if key not in FIGURE_FORMATS:
            raise CraneInputError(f"--format: unknown figure format {fmt!r}; valid: {valid}")
        if key not in out:
            out.append(key)
    if not out:
        raise CraneInputError(f"--format: no figure format given; valid: {valid}")
    return out


def write_report_figures(out_dir: Path, formats: list[str], overwrite: bool = False, params=None) -> list[Path]:
    """Write the standard report figures into ``out_dir``.

    Parameters
    ----------
    out_dir : Path
        Folder; created if missing.
    formats : list of {"png", "pdf", "svg"}
        PNG at 300 dpi.
    overwrite : bool
        Replace existing files. Without it, if any file to be written
        exists, nothing is written and CraneInputError names the file.
    params : CraneParameters, optional
        Default Table 1.

    Returns
    -------
    list of Path
        The files written, figure by figure, format by format.

    Raises
    ------
    CraneInputError
        Unknown format, an existing file without ``overwrite``, or
        ``out_dir`` being a file.
    """
    formats = check_formats(formats)
    if out_dir is None or not str(out_dir).strip():
        raise CraneInputError("--out needs a folder name, got ''")
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise CraneInputError(f"--out: {out_dir} is a file, not a folder")
    specs = report_figures()
    targets = [[out_dir / f"{name}.{fmt}" for fmt in formats] for name, *_ in specs]
    if not overwrite:  # refuse before anything is written
        existing = [path for paths in targets for path in paths if path.exists()]
        if existing:
            more = f" (and {len(existing) - 1} more)" if len(existing) > 1 else ""
            raise CraneInputError(f"--out: {existing[0]} exists{more}; refusing to overwrite it (use --force)")
    from matplotlib.figure import Figure

    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CraneInputError(f"--out: cannot make the folder {out_dir}: {exc.strerror or exc}; "
                              "choose another folder") from None
    for paths in targets:  # a folder or a device under a figure's name: refused before anything is drawn
        for path in paths:
            target_path(path, overwrite=True, option="--out")
    runs = _runs(params)
    written = []
    for (name, title, size, draw), paths in zip(specs, targets):
        fig = Figure(figsize=size, layout="constrained")
        meta = draw(fig, runs)
        for fmt, path in zip(formats, paths):
            def save(handle, fig=fig, fmt=fmt, title=title, meta=meta):
                fig.savefig(handle, format=fmt, metadata=figure_metadata(fmt, title, meta), **FIGURE_FORMATS[fmt])
            written.append(write_new(path, save, overwrite=overwrite, binary=True, option="--out", checked=True))
    return written
