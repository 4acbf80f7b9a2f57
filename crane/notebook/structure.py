"""Explorers of the structure: mass reduction, eq. (1), and stiffness, eqs. (2)-(3).

Used by ``notebooks/01_mass_reduction.ipynb`` and ``notebooks/02_stiffness.ipynb``.
The notebooks explain and ask; the explorers live here, what they compute in
:mod:`crane.analysis.structure`:

- :class:`MassReductionExplorer`: sliders for the girder mass m_nk and the
  trolley mass m_kol; the girder frequency f = √(c1/m1)/2π and the girder's
  response to the start of lifting (paper's model, eq. 23).
- :class:`StiffnessExplorer`: sliders for span L, second moment of area I,
  rope diameter d and rope length l; static deflections and the natural
  frequencies and mode shapes.
"""
import numpy as np

from crane.analysis.structure import (DAMPING_RULES, E_STEEL, FACTORS, MODE_NAMES, ROPE_DIAMETER, SPAN_ASSUMED,
                                      frequencies_vs_rope_length, girder_frequency, inferred_second_moment,
                                      mode_frequencies, rope_modulus_table1, structure_parameters)
from crane.figures.plotting import freeze_layout, live_figure
from crane.figures.structure import draw_mass_reduction, draw_stiffness, show_mass_reduction, show_stiffness
from crane.numerics.solvers import solve
from crane.params.parameters import CraneParameters
from crane.params.sliders import SLIDER_REGISTRY
from crane.params.units import MM
from crane.physics import formulas
from crane.notebook.widgets import SLIDERS, LiveFigure, make_slider


class MassReductionExplorer(LiveFigure):
    """Girder mass and trolley mass, eq. (1), and what they do to the girder.

    Sliders: ``m_nk`` girder and cabin mass [kg], ``m_kol`` trolley mass
    [kg], ``factor`` (eq. 1's 0.493, 48/π⁴, 17/35 or 1/2; see
    :data:`crane.analysis.structure.FACTORS`) and ``damping`` (keep
    Table 1's b1, or keep eq. (4)'s logarithmic decrement δ so that b1
    follows m1). The default reproduces Table 1's m1 = 75 kg with
    m_kol = 0 (m_nk = 75 kg / 0.493, rounded to 0.01 kg).

    Left: girder frequency f = √(c1/m1)/2π [Hz] against m1 [kg]; the marker
    is the current m1. Right: the girder deflection q1(t) [mm] at the start
    of lifting (paper's model, eq. 23), Table 1's curve in grey and the
    quasi-static F_p(t)/c1 dotted: by the girder identity
    m1 q̈1 + b1 q̇1 + c1 q1 = F_p, m1 enters only this curve's dynamics.

    Attributes
    ----------
    result : Result
        The current run (lifting, 0.5 s).
    values : dict
        The numbers shown in the readout (SI).
    """

    case = "lifting"
    KEY_ROWS = {0: "m<sub>1</sub>:", 1: "f<sub>1</sub>:", 4: "ψ:"}
    T_END = 0.5     # [s] the girder's overshoot is over by then for any slider value
    DT = 5e-4       # [s]

    def __init__(self, params=None, m_nk=None, m_kol=0.0):
        import ipywidgets as W

        self.base = params or CraneParameters.from_table1()
        p = self.base
        self.delta = float(formulas.log_decrement(p.b1, p.m1, p.c1))   # eq. (4)'s δ of Table 1
        m_nk = round(p.m1 / 0.493, 2) if m_nk is None else m_nk
        sliders = {
            "m_nk": make_slider("m_nk", m_nk, spec=SLIDER_REGISTRY["m_nk"]),
            "m_kol": make_slider("m_kol", m_kol, spec=SLIDER_REGISTRY["m_kol"]),
            "factor": W.Dropdown(options=list(FACTORS.items()), value=0.493, description="factor in eq. (1)",
                                 style={"description_width": "14em"}, layout=W.Layout(width="32em")),
            "damping": W.ToggleButtons(options=list(DAMPING_RULES.items()), value="b1",
                                       description="when m1 changes", style={"description_width": "14em",
                                                                             "button_width": "14em"}),
        }
        fig = live_figure(figsize=(8.8, 3.8), layout="constrained")
        self.drawing = draw_mass_reduction(fig, self._solve(p), self.T_END)
        super().__init__(sliders, fig)
        self.update()
        freeze_layout(fig)

    def _solve(self, params):
        return solve(params, "lifting", t_end=self.T_END, dt=self.DT)

    def parameters(self):
        """The parameter set of the current slider values (SI)."""
        s = self.sliders
        m1 = float(formulas.reduced_girder_mass(s["m_nk"].value, s["m_kol"].value, s["factor"].value))
        b1 = self.base.b1 if s["damping"].value == "b1" else float(formulas.girder_damping(m1, self.base.c1,
                                                                                            self.delta))
        return self.base.with_values(m1=m1, b1=b1)

    def update(self):
        p = self.parameters()
        self.result = self._solve(p)
        summary = self.result.summary
        f1 = float(girder_frequency(p.c1, p.m1))
        zeta = float(formulas.damping_ratio(p.b1, p.m1, p.c1))
        show_mass_reduction(self.drawing, self.result)
        self.values = dict(m1=p.m1, f1=f1, zeta=zeta, b1=p.b1, psi=summary.psi_girder,
                           q1_max=summary.q1_max_m, t_max=summary.t_q1_max_s)
        self.show_readout([
            ("reduced mass m<sub>1</sub> = factor·m<sub>nk</sub> + m<sub>kol</sub>, eq. (1)", f"{p.m1:.1f} kg"),
            ("girder frequency f<sub>1</sub> = √(c<sub>1</sub>/m<sub>1</sub>)/2π", f"{f1:.2f} Hz"),
            ("damping b<sub>1</sub> / ratio ζ = b<sub>1</sub>/(2√(c<sub>1</sub>m<sub>1</sub>))",
             f"{p.b1 * 1e-5:.4f} kNs/cm / {zeta:.3f}"),
            ("peak deflection q<sub>1,max</sub> at t", f"{summary.q1_max_m * MM:.3f} mm at {summary.t_q1_max_s:.4f} s"),
            ("girder dynamic factor ψ = q<sub>1,max</sub>/q<sub>1st</sub>", f"{summary.psi_girder:.3f}"),
        ])

    def slider_values(self):
        s = self.sliders
        return {"m_nk": (s["m_nk"].value, "kg"), "m_kol": (s["m_kol"].value, "kg"), "factor": (s["factor"].value, "")}

    def describe(self):
        case, values, params, frame = super().describe()
        rule = "b1-kept" if self.sliders["damping"].value == "b1" else "delta-kept"
        return f"{case}-{rule}", values, params, frame


class StiffnessExplorer(LiveFigure):
    """Girder and rope stiffness, eqs. (2)-(3), static deflections and the modes.

    Sliders (screen units): ``L`` span [m], ``I`` second moment of area
    [cm^4], ``d`` rope diameter [mm], ``rope_length`` l [m], and ``extension``
    (also draw the frequencies of the rope-loaded extension, dashed; not the
    paper's model). The defaults reproduce Table 1's c1 and c_ue with the
    assumed E = 210 GPa and L = 5 m (I inferred, 2343.75 cm^4) and the rope's
    E_u·κ = 74.6 GPa implied by Table 1. m1, m2 and m3 (lifting) are Table 1's.

    Left: natural frequencies [Hz] against rope length [m], the current l
    marked. Right: the three mode shapes over (q1, q2, q3), largest entry 1.

    Attributes
    ----------
    params : CraneParameters
        The current set.
    modes : dict
        :func:`crane.analysis.structure.mode_frequencies` of the current set (paper's model).
    table : pandas.DataFrame
        The plotted frequencies against rope length (paper's model).
    values : dict
        The numbers shown in the readout (SI).
    """

    case = "lifting"
    KEY_ROWS = {4: "f rigid / rope / girder:"}
    LENGTHS = np.linspace(0.25, 2.0, 71)   # [m], the rope-length slider's range

    def __init__(self, params=None, E=E_STEEL, span=SPAN_ASSUMED):
        import ipywidgets as W

        self.base = params or CraneParameters.from_table1()
        p = self.base
        self.E = E
        self.E_u_kappa = rope_modulus_table1(p)
        self.I_ref = inferred_second_moment(p.c1, E, span)
        sliders = {
            "L": make_slider("L", span, spec=SLIDER_REGISTRY["L"]),
            "I": make_slider("I", self.I_ref * 1e8, spec=SLIDER_REGISTRY["I"]),
            "d": make_slider("d", ROPE_DIAMETER * 1e3, spec=SLIDER_REGISTRY["d"]),
            "rope_length": make_slider("rope_length", p.l, spec=SLIDERS["rope_length"]),
            "extension": W.Checkbox(value=False, description="compare: rope-loaded extension (dashed)",
                                    indent=False),
        }
        fig = live_figure(figsize=(8.8, 3.9), layout="constrained")
        self.drawing = draw_stiffness(fig, self.LENGTHS, p.l)
        super().__init__(sliders, fig)
        self.update()
        # lay out with the widest tick labels the sliders can produce (f up to ~200 Hz)
        self.drawing.ax_f.set_ylim(-5.0, 150.0)
        freeze_layout(fig)
        self.update()

    def parameters(self):
        """The parameter set of the current slider values (SI)."""
        s = self.sliders
        return structure_parameters(self.base, s["L"].value, s["I"].value * 1e-8, s["d"].value * 1e-3,
                                    s["rope_length"].value, E=self.E, E_u_kappa=self.E_u_kappa)

    def update(self):
        p = self.params = self.parameters()
        l = p.l
        self.modes = mode_frequencies(p)
        self.table = frequencies_vs_rope_length(p, self.LENGTHS)
        show_ext = bool(self.sliders["extension"].value)
        ext = frequencies_vs_rope_length(p, self.LENGTHS, variant="rope-loaded") if show_ext else None
        s = self.sliders
        show_stiffness(self.drawing, self.table, self.modes, l,
                       f"Lifting: $L$ = {s['L'].value:g} m, $I$ = {s['I'].value:.0f} cm$^4$, "
                       f"$d$ = {s['d'].value:g} mm, $l$ = {l:g} m", extension=ext)
        ext_modes = mode_frequencies(p, variant="rope-loaded") if show_ext else None
        self.values = dict(c1=p.c1, c_ue=p.c_ue, q1_static=p.q1_static, f_st=p.f_st,
                           **{f"f_{n}": self.modes[n][0] for n in MODE_NAMES})
        rows = [
            ("girder stiffness c<sub>1</sub> = 48EI/L³, eq. (2)", f"{p.c1 * 1e-5:.3f} kN/cm ({p.c1:.4g} N/m)"),
            ("rope stiffness c<sub>ue</sub> = E<sub>u</sub>κ·πd²/4/l, eq. (3)",
             f"{p.c_ue * 1e-5:.3f} kN/cm ({p.c_ue:.4g} N/m)"),
            ("static girder deflection q<sub>1st</sub> = m<sub>2</sub>g/c<sub>1</sub>", f"{p.q1_static * MM:.3f} mm"),
            ("static rope stretch f<sub>st</sub> = m<sub>2</sub>g/c<sub>ue</sub>", f"{p.f_st * MM:.3f} mm"),
            ("natural frequencies: rigid / rope / girder",
             " / ".join(f"{self.modes[n][0]:.2f}" for n in MODE_NAMES) + " Hz"),
        ]
        if show_ext:
            rows.append(("rope-loaded extension (not the paper): rigid / rope / girder",
                         " / ".join(f"{ext_modes[n][0]:.2f}" for n in MODE_NAMES) + " Hz"))
        self.show_readout(rows)

    def slider_values(self):
        s = self.sliders
        return {"L": (s["L"].value, "m"), "I": (s["I"].value, "cm4"), "d": (s["d"].value, "mm"),
                "l": (s["rope_length"].value, "m")}

    def describe(self):
        """Export: the frequencies against rope length, with E, I, d and E_u·κ in the parameters."""
        s = self.sliders
        params = {**self.params.as_dict(), "E_Pa": self.E, "I_m4": s["I"].value * 1e-8,
                  "L_m": s["L"].value, "d_m": s["d"].value * 1e-3, "E_u_kappa_Pa": self.E_u_kappa}
        return "modes", self.slider_values(), params, self.table
