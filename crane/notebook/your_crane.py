"""The explorer of notebook 10, "Your own crane": pick a preset or edit its data sheet, see what follows.

:class:`CraneExplorer` shows a preset dropdown and a form of the data sheet's main fields (span,
load, trolley, section, girders, rope, falls, hoist speed, creep speed, drive class). On every
change it reads the fields as a crane file (:func:`crane.params.crane_file.parse_crane`), derives
the model's parameters (:func:`crane.analysis.crane_design.derive`), assesses the standards' case
(:func:`crane.analysis.assessment.assess`) and moves the figure (drawn once by
:func:`crane.figures.your_crane.draw_assessment`, moved by :func:`~crane.figures.your_crane.show_assessment`)
and the readout: the derived parameters with
their formulas, the class, the codes' φ2 and the model's factors. A crane the file reader refuses
is shown as its one line, the last good crane stays on the figure. The export bar writes the
figure (PNG, PDF, SVG, the curves as CSV); the summary button writes a one-page PDF.

``explorer.params`` is the chosen crane's parameter set, for the other notebooks' explorers.
"""
import html

import ipywidgets as W

from crane.analysis.assessment import assess, factors_over_speed, liftoff_window
from crane.analysis.crane_design import derive, table1_design
from crane.figures.plotting import live_figure
from crane.figures.your_crane import draw_assessment, show_assessment, summary_page, write_summary_pdf
from crane.numerics.solvers import solve
from crane.params.crane_file import TABLE1_PRESET, DRIVE_CLASSES, parse_crane, preset_data, preset_names
from crane.params.errors import CraneInputError
from crane.params.sections import rolled_table
from crane.notebook.widgets import LiveFigure

#: The form: (key path, label, kind).
FORM = (
    (("span_m",), "span L [m]", "float"),
    (("rated_load_kg",), "rated load m2 [kg]", "float"),
    (("trolley_mass_kg",), "trolley m_kol [kg]", "float"),
    (("girder", "profile"), "girder section", "section"),
    (("girder", "girders"), "girders", "girders"),
    (("rope", "diameter_mm"), "rope d [mm]", "float"),
    (("rope", "falls"), "falls", "falls"),
    (("rope", "length_m"), "rope length l [m]", "float"),
    (("hoist", "speed_m_s"), "speed v [m/s]", "float"),
    (("hoist", "creep_speed_m_s"), "creep speed [m/s]", "float"),
    (("hoist", "drive_class"), "drive class", "drive"),
)
BOX = "welded box (as in the preset)"


def _get(data, path, default=None):
    for key in path:
        if not isinstance(data, dict) or key not in data:
            return default
        data = data[key]
    return data


class CraneExplorer(LiveFigure):
    """A crane from its data sheet, its parameters, the codes' factors and the model's (notebook 10).

    Parameters
    ----------
    preset : str
        One-word name of the first crane (:func:`crane.params.crane_file.preset_names`).

    Attributes
    ----------
    preset : ipywidgets.Dropdown
    fields : dict
        Key path (tuple) -> the form's widget.
    design : Design
        The crane on screen.
    assessment : dict
        :func:`crane.analysis.assessment.assess` of it.
    curves : pandas.DataFrame
        :func:`crane.analysis.assessment.factors_over_speed` of it.
    error : str
        The one line of a refused crane ("" when the fields are good).
    drawing : crane.figures.your_crane.AssessmentFigure
        The figure's handles (:func:`crane.figures.your_crane.draw_assessment`): ``girder_line``,
        ``rope_line``, ``model_points``, ``en_line``, ...
    """

    case = "your_crane"

    def __init__(self, preset="workshop-5t", figsize=(8.8, 4.3)):
        names = preset_names()
        if preset not in names:
            raise CraneInputError(f"unknown preset {preset!r}; valid: {', '.join(names)}")
        self.preset = W.Dropdown(options=list(names), value=preset, description="preset",
                                 style={"description_width": "5em"}, layout=W.Layout(width="22em"))
        sections = list(rolled_table())
        self.fields = {}
        for path, text, kind in FORM:
            style = {"description_width": "11em"}
            layout = W.Layout(width="19em")
            if kind == "section":
                widget = W.Dropdown(options=[BOX] + sections, description=text, style=style, layout=layout)
            elif kind == "girders":
                widget = W.Dropdown(options=[1, 2], description=text, style=style, layout=layout)
            elif kind == "falls":
                widget = W.Dropdown(options=[1, 2, 4, 6, 8], description=text, style=style, layout=layout)
            elif kind == "drive":
                widget = W.Dropdown(options=list(DRIVE_CLASSES), description=text, style=style, layout=layout)
            else:
                widget = W.BoundedFloatText(min=0.0, max=1e6, step=0.001, description=text, style=style,
                                            layout=layout)
            self.fields[path] = widget
        self.error = ""
        self._loading = False
        fig = live_figure(figsize=figsize)
        self.drawing = draw_assessment(fig)
        self.summary_button = W.Button(description="One-page summary (PDF)", icon="file-pdf-o",
                                       layout=W.Layout(width="18em"))
        self.summary_status = W.HTML()
        self.summary_button.on_click(self._on_summary)
        super().__init__({}, fig, controls=())
        self.preset.observe(self._on_preset, names="value")
        for widget in self.fields.values():
            widget.observe(self._on_field, names="value")
        form = W.GridBox(list(self.fields.values()),
                         layout=W.Layout(grid_template_columns="repeat(3, 19.5em)", grid_gap="2px 6px"))
        # the superclass's box (a FigureBox: its figure as a picture for a viewer without a kernel)
        self._widget.children = (self.preset, form, self.view, self.readout, self.export_bar.widget,
                                 W.HBox([self.summary_button, self.summary_status]))
        self._load(preset)

    # -- state ------------------------------------------------------------------
    @property
    def params(self):
        """The chosen crane's :class:`~crane.params.parameters.CraneParameters`."""
        return self.design.params

    def _load(self, name):
        """Fill the form from a preset (Table 1: no data sheet, the form is disabled) and update."""
        self._loading = True
        try:
            self.data = None if name == TABLE1_PRESET else preset_data(name)
            for path, _, kind in FORM:
                widget = self.fields[path]
                widget.disabled = self.data is None
                if self.data is None:
                    continue
                value = _get(self.data, path)
                if kind == "section":
                    value = BOX if value is None else str(value)
                elif kind == "girders":
                    value = int(_get(self.data, path, 1))
                elif kind == "float":
                    value = 0.0 if value is None else float(value)
                widget.value = value
        finally:
            self._loading = False
        self._refresh()

    def crane_data(self):
        """The crane file (a dict) of the form: the preset's file with the form's values put in."""
        import copy

        data = copy.deepcopy(self.data)
        for path, _, kind in FORM:
            value = self.fields[path].value
            section = data if len(path) == 1 else data.setdefault(path[0], {})
            key = path[-1]
            if kind == "section":
                if value == BOX:
                    if "box" not in data["girder"]:
                        raise CraneInputError("girder section: this preset has no box; pick a rolled section")
                    data["girder"].pop("profile", None)
                else:
                    data["girder"].pop("box", None)
                    data["girder"]["profile"] = value
            elif key == "creep_speed_m_s" and not value:
                section.pop(key, None)
            else:
                section[key] = value
        return data

    def update(self):
        try:
            if self.data is None:
                design = table1_design()
            else:
                design = derive(parse_crane(self.crane_data(), f"form ({self.preset.value})"))
            self.error = ""
        except CraneInputError as exc:
            self.error = str(exc)
            if getattr(self, "design", None) is None:
                raise
            self.readout.value = (f"<div style='color:#c0392b; font-size:115%'><b>refused:</b> "
                                  f"{html.escape(self.error)}</div>" + self._tables())
            return
        self.design = design
        self.assessment = assess(design)
        m = self.assessment["model"]
        self.run = None
        if m["status"] == "ok":
            q = design.params.with_values(v_diz=m["speed_m_s"])
            self.run = solve(q, "liftoff", liftoff={"drive": "speed"},
                             t_end=liftoff_window(q, m["speed_m_s"]))
        self.curves = factors_over_speed(design)
        show_assessment(self.drawing, design, self.assessment, self.run, self.curves)
        self.readout.value = self._tables()

    def _tables(self):
        """The readout: parameters with formulas, then class, codes and model."""
        d, a = self.design, self.assessment
        rows = "".join(f"<tr><td><b>{html.escape(r.symbol)}</b></td><td style='text-align:right; white-space:nowrap'>"
                       f"{'' if r.value != r.value else f'{r.value:.5g} {html.escape(r.unit)}'}</td>"
                       f"<td>{html.escape(r.formula)}</td><td><i>{html.escape(r.source)}</i></td></tr>"
                       for r in d.rows)
        params = (f"<table style='font-size:95%'><tr><th>symbol</th><th>value</th><th>formula</th>"
                  f"<th>source</th></tr>{rows}</table>")
        codes = "".join(f"<tr><td style='white-space:nowrap; padding-right:1em'>{html.escape(c)}</td><td>{f['class']}</td><td><b>{f['factor']:.3f}</b></td>"
                        f"<td>at {f['speed_m_s']:.3f} m/s</td></tr>" for c, f in a["phi2"].items())
        m = a["model"]
        model = (f"girder ψ = <b>{m['psi_girder']:.3f}</b>, rope ψ<sub>rope</sub> = <b>{m['psi_rope']:.3f}</b> "
                 f"at {m['speed_m_s']:.3f} m/s" if m["status"] == "ok" else f"outside the model ({m['status']})")
        b = a["model_beam"]
        if b["status"] == "ok":
            model += (f"; the girder as a beam of {b['modes']} modes: ψ = {b['psi_girder']:.3f}, "
                      f"ψ<sub>rope</sub> = {b['psi_rope']:.3f}")
        limits = ", ".join(f"{x['limit'].split(' ')[0]} {'✔' if x['met'] else '✘'}" for x in a["deflection_limits"])
        stress = ("" if a["stress_static_Pa"] is None else f"; static stress {a['stress_static_Pa'] / 1e6:.0f} MPa "
                  f"(limit {a['stress_limit_Pa'] / 1e6:g} MPa)")
        girder = (f"girder under load and trolley {a['deflection_girder_m'] * 1e3:.1f} mm, "
                  f"L/δ = <b>{a['span_over_deflection']:.0f}</b> ({limits}){stress}<br>")
        head = (f"<div style='font-size:110%'>{html.escape(d.description)}<br>{girder}"
                f"δ = m<sub>2</sub>g(1/c<sub>1</sub> + 1/c<sub>ue</sub>) = <b>{a['deflection_m'] * 1e3:.1f} mm</b> → "
                f"EN 13001-2 <b>{a['hoisting_class']['class']}</b>; drive class {d.drive_class}: "
                f"v<sub>h</sub> = {a['v_h_m_s']:.3f} m/s<br>model (lift-off, speed drive): {model}</div>")
        return (f"{head}<table style='font-size:105%; margin:0.4em 0'><tr><th style='text-align:left'>code</th>"
                f"<th>class</th><th>factor</th><th></th></tr>{codes}</table>"
                f"<small>the codes: secondary transcriptions, not checked against the standard texts</small>"
                f"<div style='margin-top:0.5em'>{params}</div>")

    # -- events ------------------------------------------------------------------
    def _on_preset(self, change):
        self._load(change["new"])

    def _on_field(self, change):
        if not self._loading:
            self._refresh()

    def describe(self):
        """(case, {}, parameters with the crane's name and class, the curves over speed) for the export bar."""
        a = self.assessment
        params = {**self.design.params.as_dict(), "crane": self.design.name, "drive_class": self.design.drive_class,
                  "hoisting_class": a["hoisting_class"]["class"], "v_h": a["v_h_m_s"]}
        return f"{self.case}_{self.preset.value}", {}, params, self.curves

    def write_summary(self, folder=None):
        """Write the one-page summary PDF (atomically, never over a file); returns its path."""
        folder = folder or self.export_bar.folder
        fig = summary_page(self.design, self.assessment, self.curves)
        return write_summary_pdf(fig, folder, f"summary_{self.preset.value}",
                                 metadata={"Title": self.design.name, "Creator": "crane-dynamics"})

    def _on_summary(self, _button):
        try:
            path = self.write_summary()
            self.summary_status.value = f"written: <code>{html.escape(str(path.resolve()))}</code>"
        except (OSError, ValueError) as error:
            self.summary_status.value = f"<span style='color:#c00'>failed: {html.escape(str(error))}</span>"
