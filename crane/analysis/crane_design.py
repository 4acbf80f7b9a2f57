r"""From a crane's data sheet to the model's parameters (notebook 10, ``python -m crane assess``).

:func:`derive` turns a :class:`~crane.params.crane_file.CraneSpec` (a crane file or a preset)
into the three-mass model's :class:`~crane.params.parameters.CraneParameters`, each derived
quantity with its formula, unit and source (:attr:`Design.rows`):

- the girder: mass :math:`m_{nk} = (n\,\rho A + \mu_{extra}) L`, reduced mass
  :math:`m_1 = 0.493\,m_{nk} + m_{kol}` (eq. 1), stiffness :math:`c_1 = 48\,E\,(n I_y)/L^3`
  (eq. 2; n girders side by side share the load), damping :math:`b_1` from the logarithmic
  decrement (eq. 4);
- the rope: :math:`c_{ue} = z\,E_u A_u / l` (eq. 3 with z falls in parallel: each carries
  1/z of the load and stretches over its length l), :math:`A_u = \kappa\pi d^2/4`, and
  :math:`b_2 = 2\zeta_2\sqrt{c_{ue} m_2}`;
- the hoist: the mechanism's mass reduced to the hook, from the rotor's inertia by the
  kinetic energy of eqs. (8) and (9), :math:`m_3 = 1.1\,J_1\omega^2/(\eta v^2)` lifting and
  :math:`1.1\,J_1\omega^2\eta/v^2` braking (:math:`\omega = 2\pi n_{em}/60`), or Table 1's
  ratios m3/m2 when the data sheet gives no inertia; the drive force that brings the model
  to the speed in T and the brake force that stops it in t_k
  (:func:`crane.analysis.forces.drive_force_for_speed`, :func:`~crane.analysis.forces.brake_force_for_stop`).

It refuses a crane the girder cannot carry (the static bending stress at midspan above the
file's stress limit) and states the static deflection under load and trolley as L/δ beside the
limits commonly quoted (:data:`DEFLECTION_LIMITS`). :func:`beam_inputs` gives the continuous
girder's inputs (span, EI, μ, trolley mass) for the beam model of the continuous-girder issue.

No plotting, no printing; the notebook's explorer is in :mod:`crane.notebook.your_crane`.
"""
from dataclasses import dataclass
from types import SimpleNamespace
import math

from crane.analysis.forces import brake_force_for_stop, drive_force_for_speed
from crane.analysis.structure import SPAN_ASSUMED
from crane.params.crane_file import TABLE1_PRESET, load_preset
from crane.params.errors import CraneInputError
from crane.params.parameters import CraneParameters
from crane.params.table1 import load_table1
from crane.physics import formulas

G = 9.81
#: Factor on the motor's inertia for the other rotating masses (gears, drum), eqs. (8)-(9).
ROTATING_FACTOR = 1.1
#: Deflection limits L/δ under rated load and trolley at midspan, as commonly quoted (not checked
#: against the texts): name -> the ratio L/δ the crane must reach at least.
DEFLECTION_LIMITS = {
    "L/500 (light cranes, common European practice)": 500.0,
    "L/750 (bridge cranes, common European practice)": 750.0,
    "L/888 (CMAA 70, classes A-D, as quoted)": 888.0,
    "L/1000 (precise or heavy-duty cranes)": 1000.0,
}


@dataclass(frozen=True)
class Row:
    """One derived quantity: ``symbol``, ``value`` [SI], ``unit``, ``formula`` (numbers put in), ``source``."""

    symbol: str
    value: float
    unit: str
    formula: str
    source: str


@dataclass(frozen=True)
class Design:
    """A crane's model parameters and where each comes from.

    Attributes
    ----------
    name, description : str
    params : CraneParameters
        The model's parameter set (SI).
    rows : tuple of Row
        Every derived quantity with its formula and source, in order.
    drive_class : str
        EN 13001-2 hoist drive class.
    creep_speed : float or None
        [m/s].
    span : float
        L [m] (Table 1: the workbook's assumed 5 m, the paper gives none).
    rated_load, trolley_mass : float
        [kg].
    deflection_girder : float
        Static midspan deflection under rated load and trolley, (m2 + m_kol) g / c1 [m].
    stress_static : float or None
        Static bending stress at midspan, load, trolley and own weight [Pa] (None: Table 1).
    stress_limit : float or None
        [Pa].
    beam : dict
        :func:`beam_inputs`.
    spec : CraneSpec or None
    """

    name: str
    description: str
    params: CraneParameters
    rows: tuple
    drive_class: str
    creep_speed: float | None
    span: float
    rated_load: float
    trolley_mass: float
    deflection_girder: float
    stress_static: float | None
    stress_limit: float | None
    beam: dict
    spec: object = None

    @property
    def span_over_deflection(self):
        """L/δ of the girder under rated load and trolley [-] (NaN without a span)."""
        return math.nan if self.span is None else self.span / self.deflection_girder

    def deflection_limits(self):
        """[(limit name, L/δ required, met?)] of :data:`DEFLECTION_LIMITS`."""
        ratio = self.span_over_deflection
        return [(name, need, bool(ratio >= need)) for name, need in DEFLECTION_LIMITS.items()]


def girder_mass(spec):
    r"""Mass of the girders with what rides along them, :math:`m_{nk} = (n\rho A + \mu_{extra}) L` [kg]."""
    return (spec.girders * spec.section.mass_per_length(spec.density) + spec.extra_mass) * spec.span


def beam_inputs(design_or_spec):
    r"""The continuous girder's inputs: span L [m], EI [N m²] of the girders together, μ [kg/m], trolley [kg].

    Parameters
    ----------
    design_or_spec : CraneSpec or Design
        A Table 1 design gives the workbook's documented reading: L = 5 m (assumed,
        :data:`crane.analysis.structure.SPAN_ASSUMED`), EI = c1 L³/48 (eq. 2 inverted),
        μ = m1/(0.493 L) (eq. 1 with the trolley in m1: m_kol = 0), trolley 0 kg.

    Returns
    -------
    dict
        ``span`` [m], ``EI`` [N m²], ``mu`` [kg/m], ``trolley_mass`` [kg]: the arguments of the
        beam model (``BeamGirder(span, EI, mu, trolley_mass)``).

    Notes
    -----
    .. math:: EI = n\,E\,I_y, \qquad \mu = n\,\rho A + \mu_{extra}

    n girders side by side bend together under the trolley.
    """
    if isinstance(design_or_spec, Design):
        if design_or_spec.spec is None:
            p = design_or_spec.params
            return {"span": SPAN_ASSUMED, "EI": p.c1 * SPAN_ASSUMED**3 / 48.0,
                    "mu": p.m1 / (0.493 * SPAN_ASSUMED), "trolley_mass": 0.0}
        design_or_spec = design_or_spec.spec
    s = design_or_spec
    return {"span": s.span, "EI": s.girders * s.E * s.section.I_y,
            "mu": s.girders * s.section.mass_per_length(s.density) + s.extra_mass, "trolley_mass": s.trolley_mass}


def static_stress(spec):
    r"""Static bending stress at midspan of one girder [Pa]: load and trolley at midspan, own weight.

    .. math:: \sigma = \frac{M}{W_y}, \qquad
              M = \frac{(m_2 + m_{kol})\,g\,L}{4 n} + \frac{(\rho A + \mu_{extra}/n)\,g\,L^2}{8}

    (simply supported girder, point load at midspan shared by n girders, uniform own weight).
    """
    s = spec
    per_length = s.section.mass_per_length(s.density) + s.extra_mass / s.girders
    moment = (s.rated_load + s.trolley_mass) * G * s.span / (4.0 * s.girders) + per_length * G * s.span**2 / 8.0
    return moment / s.section.W_y


def mechanism_masses(spec):
    r"""The hoist mechanism's mass reduced to the hook, lifting and braking [kg], and how.

    Returns
    -------
    (m3_lifting, m3_braking, formula, source) : tuple

    Notes
    -----
    With the rotor's inertia :math:`J_1` [kg m²] at :math:`\omega = 2\pi n_{em}/60` while the hook
    moves at v, the rotating parts' kinetic energy :math:`\tfrac12\,1.1 J_1\omega^2` is that of
    a mass :math:`1.1 J_1 \omega^2 / v^2` at the hook (the factor 1.1 of eqs. 8 and 9 for the
    other rotating parts); the gearbox's efficiency η makes it look heavier to the drive and
    lighter to the brake (eq. 9 has η in the numerator):

    .. math:: m_{3,lifting} = \frac{1.1\,J_1\omega^2}{\eta\,v^2}, \qquad
              m_{3,braking} = \frac{1.1\,J_1\omega^2\,\eta}{v^2}

    Their ratio η² is Table 1's 2980/4150 = 0.718 for η = 0.847. Without :math:`J_1` Table 1's
    ratios to the load are kept (m3/m2 = 16.6 lifting, 11.92 braking), an assumption stated in
    the derivation. The speed-driven lift-off of the standards' case does not depend on m3
    (the drum's speed is prescribed).
    """
    s = spec
    if s.motor_inertia is None:
        t1 = load_table1()
        lift, brake = t1["m3_lifting"] / t1["m2"], t1["m3_braking"] / t1["m2"]
        return (lift * s.rated_load, brake * s.rated_load,
                f"m3 = {lift:.2f}·m2 (lifting), {brake:.2f}·m2 (braking): Table 1's ratios",
                "assumption: no motor inertia given (hoist.motor_inertia_kg_m2)")
    omega = 2.0 * math.pi * s.motor_speed_rpm / 60.0
    energy = ROTATING_FACTOR * s.motor_inertia * omega**2 / s.speed**2
    return (energy / s.gear_efficiency, energy * s.gear_efficiency,
            f"m3 = 1.1 J1 ω²/(η v²) = 1.1 × {s.motor_inertia:g} kg m² × ({omega:.1f} rad/s)² / "
            f"({s.gear_efficiency:g} × ({s.speed:g} m/s)²); braking × η²",
            "kinetic energy of the rotating parts, eqs. (8) and (9)")


def derive(spec):
    """The model's parameters of a crane, each with its formula, unit and source.

    Parameters
    ----------
    spec : CraneSpec
        From :func:`crane.params.crane_file.read_crane_file` or :func:`~crane.params.crane_file.load_preset`.

    Returns
    -------
    Design

    Raises
    ------
    CraneInputError
        The girder cannot carry the load at the file's stress limit, or a derived parameter
        falls outside the model's range (:data:`crane.params.parameters.RANGES`).

    Examples
    --------
    >>> from crane.params.crane_file import load_preset
    >>> d = derive(load_preset("workshop-5t"))
    >>> round(d.params.m1), round(d.params.c1 / 1e6, 3), d.drive_class
    (2204, 2.638, 'HD2')
    """
    s = spec
    sigma = static_stress(s)
    if sigma > s.stress_limit:
        raise CraneInputError(
            f"{s.source}: the girder ({s.section.name}, {s.girders} girder(s)) cannot carry rated_load_kg = "
            f"{s.rated_load:g} kg: its static bending stress at midspan is {sigma / 1e6:.0f} MPa, above "
            f"girder.stress_limit_MPa = {s.stress_limit / 1e6:g} MPa; choose a larger section or more girders")
    m2, m_kol, L, n = s.rated_load, s.trolley_mass, s.span, s.girders
    rho_A = s.section.mass_per_length(s.density)
    m_nk = girder_mass(s)
    m1 = float(formulas.reduced_girder_mass(m_nk, m_kol))
    I_total = n * s.section.I_y
    c1 = float(formulas.girder_stiffness(s.E, I_total, L))
    b1 = float(formulas.girder_damping(m1, c1, s.log_decrement))
    A_u = float(formulas.rope_area(s.rope_diameter, s.fill_factor))
    c_ue = s.falls * float(formulas.rope_stiffness(s.rope_E, A_u, s.rope_length))
    b2 = 2.0 * s.rope_damping_ratio * math.sqrt(c_ue * m2)
    m3_l, m3_b, m3_formula, m3_source = mechanism_masses(s)
    motion = SimpleNamespace(m2=m2, m3_lifting=m3_l, m3_braking=m3_b, v_diz=s.speed, T=s.T, t_k=s.t_k, g=G)
    F_din = drive_force_for_speed(motion)
    F_k = brake_force_for_stop(motion)
    fields = dict(m1=m1, m2=m2, m3_lifting=m3_l, m3_braking=m3_b, c1=c1, c_ue=c_ue, b1=b1, b2=b2, F_din=F_din,
                  F_k=F_k, T=s.T, t_k=s.t_k, v_diz=s.speed, H=s.lifting_height, l=s.rope_length, g=G)
    try:
        params = CraneParameters(**fields)
    except CraneInputError as exc:
        raise CraneInputError(f"{s.source}: derived {exc}") from None
    sec = s.section
    rows = (
        Row("section", math.nan, "", f"{sec.name}: A = {sec.A * 1e4:.1f} cm², I_y = {sec.I_y * 1e8:.0f} cm⁴, "
            f"W_y = {sec.W_y * 1e6:.0f} cm³, {rho_A:.1f} kg/m", "crane.params.sections (from the plates/dimensions)"),
        Row("m_nk", m_nk, "kg", f"(n ρA + μ_extra) L = ({n} × {rho_A:.1f} + {s.extra_mass:g}) kg/m × {L:g} m",
            "girder(s) with rail and walkway"),
        Row("m1", m1, "kg", f"0.493 m_nk + m_kol = 0.493 × {m_nk:.0f} + {m_kol:g} kg", "eq. (1)"),
        Row("c1", c1, "N/m", f"48 E (n I_y)/L³ = 48 × {s.E / 1e9:g} GPa × {I_total * 1e8:.0f} cm⁴ / ({L:g} m)³",
            "eq. (2)"),
        Row("b1", b1, "N s/m", f"m1 δ √(c1/m1)/π, δ = {s.log_decrement:g}", "eq. (4)"),
        Row("c_ue", c_ue, "N/m", f"z E_u A_u / l = {s.falls} × {s.rope_E / 1e9:g} GPa × {A_u * 1e6:.1f} mm² / "
            f"{s.rope_length:g} m, A_u = κπd²/4 (κ = {s.fill_factor:g}, d = {s.rope_diameter * 1e3:g} mm)",
            "eq. (3), z falls in parallel"),
        Row("b2", b2, "N s/m", f"2 ζ2 √(c_ue m2), ζ2 = {s.rope_damping_ratio:g}", "damping ratio of the rope"),
        Row("m3_lifting", m3_l, "kg", m3_formula, m3_source),
        Row("m3_braking", m3_b, "kg", "see m3_lifting", m3_source),
        Row("F_din", F_din, "N", f"(3/2)(m2 + m3) v/T, v = {s.speed:g} m/s, T = {s.T:g} s",
            "eq. (5) reaching v at T (crane.analysis.forces.drive_force_for_speed)"),
        Row("F_k", F_k, "N", f"m2 g + (m2 + m3) v/t_k, t_k = {s.t_k:g} s",
            "stop from v in t_k (crane.analysis.forces.brake_force_for_stop)"),
        Row("l", s.rope_length, "m", "rope.length_m", "crane file"),
        Row("H", s.lifting_height, "m", "lifting_height_m" + (" (default: the rope length)"
                                                                 if "lifting_height_m" in s.defaulted else ""),
            "crane file"),
    )
    deflection = (m2 + m_kol) * G / c1
    return Design(name=s.name, description=s.description, params=params, rows=rows, drive_class=s.drive_class,
                  creep_speed=s.creep_speed, span=L, rated_load=m2, trolley_mass=m_kol,
                  deflection_girder=deflection, stress_static=sigma, stress_limit=s.stress_limit,
                  beam=beam_inputs(s), spec=s)


def table1_design():
    """Table 1 of the paper as a :class:`Design`: its printed parameters, hoist drive class HD1.

    The paper gives no span, section or rope data sheet: the span is the workbook's assumed 5 m
    (:data:`crane.analysis.structure.SPAN_ASSUMED`, for L/δ), the beam's inputs its documented
    reading (:func:`beam_inputs`), the drive class HD1 (no creep speed given); no stress check.
    """
    p = CraneParameters.from_table1()
    rows = tuple(Row(name, getattr(p, name), unit, "Table 1 as printed (SI)", "the paper, Table 1")
                 for name, unit in (("m1", "kg"), ("c1", "N/m"), ("b1", "N s/m"), ("c_ue", "N/m"), ("b2", "N s/m"),
                                    ("m3_lifting", "kg"), ("m3_braking", "kg"), ("F_din", "N"), ("F_k", "N"),
                                    ("l", "m"), ("H", "m")))
    design = Design(name="Table 1 of the paper (250 kg laboratory hoist)",
                    description="the paper's crane: model parameters as printed, no data sheet; span assumed "
                                f"{SPAN_ASSUMED:g} m (notebook 02)",
                    params=p, rows=rows, drive_class="HD1", creep_speed=None, span=SPAN_ASSUMED, rated_load=p.m2,
                    trolley_mass=0.0, deflection_girder=p.m2 * p.g / p.c1, stress_static=None, stress_limit=None,
                    beam={})
    return Design(**{**design.__dict__, "beam": beam_inputs(design)})


def preset_design(name):
    """The :class:`Design` of a preset by its one-word name (``table1``, ``workshop-5t``, ...)."""
    return table1_design() if name == TABLE1_PRESET else derive(load_preset(name))
