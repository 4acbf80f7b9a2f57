"""A crane described the way a data sheet does: the crane file (TOML) and the presets.

One documented schema (:data:`SCHEMA`, printed by ``python -m crane assess --schema``)::

    name = "workshop crane 5 t x 16 m"
    span_m = 16.0
    rated_load_kg = 5000
    trolley_mass_kg = 450            # trolley with hoist, riding on the girder
    lifting_height_m = 8.0           # optional; default the rope length
    [girder]
    profile = "HEB 500"              # a rolled section of crane/data/sections.csv, or
    # box = {height_mm = 900, width_mm = 320, web_mm = 6, flange_mm = 14}
    girders = 1                      # girders sharing the load
    E_GPa = 210
    extra_mass_kg_per_m = 35         # rail, walkway
    [rope]
    diameter_mm = 12
    falls = 4
    fill_factor = 0.58               # metallic area over pi d^2 / 4
    E_GPa = 100
    length_m = 7.5
    [hoist]
    speed_m_s = 0.133
    creep_speed_m_s = 0.02
    drive_class = "HD2"              # EN 13001-2 HD1..HD5
    acceleration_time_s = 1.0

Every number has a unit in its key's name and a range (:data:`SCHEMA`); optional keys have a
default that the derivation states (``crane.analysis.crane_design``). A malformed file, an
unknown key, a missing section or key, a value of the wrong type or out of its range is refused
with one line (:class:`~crane.params.errors.CraneInputError`) naming the file, the key, the
value, the unit and the range. Read with :mod:`tomllib` (Python 3.11+) or ``tomli`` (3.10).

The presets are crane files shipped in ``crane/data/cranes/`` (:func:`preset_names`,
:func:`load_preset`); the one named ``table1`` is Table 1 of the paper itself, whose model
parameters are printed, not derived.
"""
from dataclasses import dataclass
import math
from pathlib import Path

try:  # Python 3.11+
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib

from crane.params.errors import CraneInputError, check_choice
from crane.params.sections import STEEL_DENSITY, box_section, rolled_section
from crane.params.table1 import DATA_DIR

#: Folder of the preset crane files.
PRESETS_DIR = DATA_DIR / "cranes"
#: The preset that is Table 1 of the paper (model parameters as printed).
TABLE1_PRESET = "table1"
#: EN 13001-2 hoist drive classes (as :data:`crane.analysis.standards.DRIVE_CLASSES`).
DRIVE_CLASSES = ("HD1", "HD2", "HD3", "HD4", "HD5")


@dataclass(frozen=True)
class Key:
    """One key of the schema: its kind, unit, range, default (None: required) and meaning."""

    kind: str            # "number", "int", "text", "choice", "table"
    unit: str = ""
    low: float = -math.inf
    high: float = math.inf
    default: object = None
    meaning: str = ""
    choices: tuple = ()


#: Section (None: top level) -> key -> Key. The ranges are those of any bridge crane, from a
#: laboratory model to a heavy workshop crane; the model's own ranges (RANGES) are checked after.
SCHEMA = {
    None: {
        "name": Key("text", meaning="what the crane is called"),
        "description": Key("text", default="", meaning="one line on what it is (presets: an illustrative design)"),
        "span_m": Key("number", "m", 1.0, 60.0, meaning="span L between the rails"),
        "rated_load_kg": Key("number", "kg", 1.0, 500_000.0, meaning="rated load m2 (the hoist load)"),
        "trolley_mass_kg": Key("number", "kg", 0.0, 200_000.0, meaning="trolley with hoist, m_kol of eq. (1)"),
        "lifting_height_m": Key("number", "m", 0.1, 200.0, default="rope length",
                                meaning="lifting height H (default: the rope length, the load on the ground)"),
    },
    "girder": {
        "profile": Key("text", default="", meaning="a rolled section of the table, e.g. 'HEB 500' (or box)"),
        "box": Key("table", default=None, meaning="a welded box: height_mm, width_mm, web_mm, flange_mm"),
        "girders": Key("int", "", 1, 4, default=1, meaning="girders sharing the load"),
        "E_GPa": Key("number", "GPa", 50.0, 300.0, default=210.0, meaning="Young's modulus of the girder"),
        "density_kg_m3": Key("number", "kg/m^3", 1000.0, 20000.0, default=STEEL_DENSITY,
                             meaning="density of the girder's material"),
        "extra_mass_kg_per_m": Key("number", "kg/m", 0.0, 5000.0, default=0.0,
                                   meaning="rail, walkway, drives, per metre of span (all girders)"),
        "stress_limit_MPa": Key("number", "MPa", 20.0, 1000.0, default=160.0,
                                meaning="allowed static bending stress of the girder"),
        "log_decrement": Key("number", "", 0.0, 1.0, default=0.1,
                             meaning="logarithmic decrement of the girder's free vibration, eq. (4)"),
    },
    "box": {
        "height_mm": Key("number", "mm", 100.0, 4000.0, meaning="overall depth of the box"),
        "width_mm": Key("number", "mm", 50.0, 2000.0, meaning="flange width"),
        "web_mm": Key("number", "mm", 3.0, 60.0, meaning="web thickness (two webs)"),
        "flange_mm": Key("number", "mm", 3.0, 120.0, meaning="flange thickness (two flanges)"),
    },
    "rope": {
        "diameter_mm": Key("number", "mm", 1.0, 80.0, meaning="rope diameter d"),
        "falls": Key("int", "", 1, 16, meaning="falls carrying the hook block"),
        "fill_factor": Key("number", "", 0.3, 1.0, default=0.58, meaning="metallic area over pi d^2/4"),
        "E_GPa": Key("number", "GPa", 30.0, 210.0, default=100.0, meaning="rope modulus E_u"),
        "length_m": Key("number", "m", 0.1, 200.0, meaning="length l of each fall at the start of the lift"),
        "damping_ratio": Key("number", "", 0.0, 0.9, default=0.15,
                             meaning="damping ratio of the load on its rope (Table 1: 0.150)"),
    },
    "hoist": {
        "speed_m_s": Key("number", "m/s", 0.001, 5.0, meaning="rated hoisting speed v_h,max"),
        "creep_speed_m_s": Key("number", "m/s", 0.001, 5.0, default=None,
                               meaning="creep speed v_h,cs (needed for HD2, HD3)"),
        "drive_class": Key("choice", choices=DRIVE_CLASSES, meaning="EN 13001-2 hoist drive class"),
        "acceleration_time_s": Key("number", "s", 0.01, 60.0, meaning="time T to reach the speed"),
        "braking_time_s": Key("number", "s", 0.01, 60.0, default="acceleration time",
                              meaning="time t_k to stop the load (default: the acceleration time)"),
        "motor_speed_rpm": Key("number", "1/min", 100.0, 6000.0, default=1440.0, meaning="motor speed n_em"),
        "motor_inertia_kg_m2": Key("number", "kg m^2", 1e-5, 100.0, default=None,
                                   meaning="rotor and brake inertia J1 (default: Table 1's m3/m2)"),
        "gear_efficiency": Key("number", "", 0.3, 1.0, default=0.85, meaning="hoist gearbox efficiency"),
    },
}
#: Sections a crane file must have.
REQUIRED_SECTIONS = ("girder", "rope", "hoist")
#: Keys that may be absent: the defaults named "..." are derived from another key.
_OPTIONAL_DEFAULT = object()


@dataclass(frozen=True)
class CraneSpec:
    """A crane from its data sheet, checked, in SI.

    Attributes: ``name``, ``description``, ``source`` (file or preset), ``span`` [m],
    ``rated_load`` [kg], ``trolley_mass`` [kg], ``lifting_height`` [m]; girder: ``section``
    (:class:`~crane.params.sections.Section`), ``girders``, ``E`` [Pa], ``density`` [kg/m³],
    ``extra_mass`` [kg/m], ``stress_limit`` [Pa], ``log_decrement`` [-]; rope: ``rope_diameter``
    [m], ``falls``, ``fill_factor`` [-], ``rope_E`` [Pa], ``rope_length`` [m],
    ``rope_damping_ratio`` [-]; hoist: ``speed`` [m/s], ``creep_speed`` [m/s] or None,
    ``drive_class``, ``T`` [s], ``t_k`` [s], ``motor_speed_rpm`` [1/min], ``motor_inertia``
    [kg m²] or None, ``gear_efficiency`` [-]; ``defaulted``: the optional keys the file left out.
    """

    name: str
    description: str
    source: str
    span: float
    rated_load: float
    trolley_mass: float
    lifting_height: float
    section: object
    girders: int
    E: float
    density: float
    extra_mass: float
    stress_limit: float
    log_decrement: float
    rope_diameter: float
    falls: int
    fill_factor: float
    rope_E: float
    rope_length: float
    rope_damping_ratio: float
    speed: float
    creep_speed: float | None
    drive_class: str
    T: float
    t_k: float
    motor_speed_rpm: float
    motor_inertia: float | None
    gear_efficiency: float
    defaulted: tuple = ()


def _where(section, key):
    return key if section is None else f"{section}.{key}"


def _check_value(origin, section, key, spec, value):
    """The value of one key checked against its Key, or a one-line CraneInputError."""
    name = _where(section, key)
    if spec.kind == "text":
        if not isinstance(value, str):
            raise CraneInputError(f"{origin}: {name} must be text in quotes, got {value!r}")
        return value
    if spec.kind == "choice":
        text = str(value).strip().upper() if isinstance(value, str) else None
        if text not in spec.choices:
            raise CraneInputError(f"{origin}: {name} must be one of {', '.join(spec.choices)}, got {value!r}")
        return text
    if spec.kind == "table":
        if not isinstance(value, dict):
            raise CraneInputError(f"{origin}: {name} must be a table {{...}}, got {value!r}")
        return value
    unit = f" {spec.unit}" if spec.unit else ""
    bounds = f"between {spec.low:g} and {spec.high:g}{unit}"
    if spec.kind == "int":
        if isinstance(value, bool) or not (isinstance(value, int) or (isinstance(value, float)
                                                                     and value.is_integer())):
            raise CraneInputError(f"{origin}: {name} must be a whole number {bounds}, got {value!r}")
        value = int(value)
    else:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise CraneInputError(f"{origin}: {name} must be a number {bounds}, got {value!r}")
        value = float(value)
    if not (math.isfinite(value) and spec.low <= value <= spec.high):
        raise CraneInputError(f"{origin}: {name} must be {bounds}, got {value:g}{unit}")
    return value


def _read_section(origin, section, table):
    """{key: checked value or default} of one section; unknown keys and missing required ones refused."""
    keys = SCHEMA[section]
    where = "at the top level" if section is None else f"in [{section}]" if section != "box" else "in girder.box"
    for key in table:
        if key not in keys and not (section is None and key in REQUIRED_SECTIONS):
            raise CraneInputError(f"{origin}: unknown key {_where(section if section != 'box' else 'girder.box', key)!r} "
                                  f"{where}; valid: {', '.join(keys)}")
    values, defaulted = {}, []
    for key, spec in keys.items():
        prefix = "girder.box" if section == "box" else section
        if key in table:
            values[key] = _check_value(origin, prefix, key, spec, table[key])
        elif spec.default is None and spec.kind != "table" and key not in ("creep_speed_m_s", "motor_inertia_kg_m2"):
            unit = f" [{spec.unit}]" if spec.unit else ""
            raise CraneInputError(f"{origin}: missing key {_where(prefix, key)}{unit} {where} ({spec.meaning})")
        else:
            values[key] = spec.default
            if key not in ("profile", "box"):
                defaulted.append(_where(prefix, key))
    return values, defaulted


def parse_crane(data, origin="crane file"):
    """A :class:`CraneSpec` from the parsed TOML ``data`` (a dict); ``origin`` names it in errors.

    Raises
    ------
    CraneInputError
        An unknown key or section, a missing section or key, a value of the wrong type or out of
        its range, a girder with both or neither of ``profile`` and ``box``, a rope longer than
        the lifting height, a creep speed missing for HD2/HD3 or above the rated speed.
    """
    if not isinstance(data, dict):
        raise CraneInputError(f"{origin}: expected a TOML table at the top level")
    for section in REQUIRED_SECTIONS:
        if section not in data:
            raise CraneInputError(f"{origin}: missing section [{section}]; a crane file has "
                                  f"{', '.join(f'[{s}]' for s in REQUIRED_SECTIONS)}")
        if not isinstance(data[section], dict):
            raise CraneInputError(f"{origin}: {section} must be a section [{section}], got {data[section]!r}")
    top, defaulted = _read_section(origin, None, {k: v for k, v in data.items() if k not in REQUIRED_SECTIONS})
    girder, d1 = _read_section(origin, "girder", data["girder"])
    rope, d2 = _read_section(origin, "rope", data["rope"])
    hoist, d3 = _read_section(origin, "hoist", data["hoist"])
    defaulted += d1 + d2 + d3
    has_profile, has_box = bool(girder["profile"]), girder["box"] is not None
    if has_profile == has_box:
        raise CraneInputError(f"{origin}: [girder] needs exactly one of profile = \"HEB 500\" (a rolled section) "
                              f"or box = {{height_mm, width_mm, web_mm, flange_mm}}, got "
                              f"{'both' if has_profile else 'neither'}")
    if has_box:
        box, _ = _read_section(origin, "box", girder["box"])
        try:
            section = box_section(box["height_mm"], box["width_mm"], box["web_mm"], box["flange_mm"])
        except CraneInputError as exc:
            raise CraneInputError(f"{origin}: {exc}") from None
    else:
        try:
            section = rolled_section(girder["profile"])
        except CraneInputError as exc:
            raise CraneInputError(f"{origin}: {exc}") from None
    height = top["lifting_height_m"]
    height = rope["length_m"] if height == "rope length" else height
    if rope["length_m"] > height:
        raise CraneInputError(f"{origin}: rope.length_m must be <= lifting_height_m = {height:g} m (the rope "
                              f"hangs from the girder to the load), got {rope['length_m']:g} m")
    drive, creep = hoist["drive_class"], hoist["creep_speed_m_s"]
    if drive in ("HD2", "HD3") and creep is None:
        raise CraneInputError(f"{origin}: hoist.creep_speed_m_s [m/s] is needed for drive_class {drive} "
                              f"(EN 13001-2 takes v_h = the creep speed); between 0.001 and "
                              f"{hoist['speed_m_s']:g} m/s")
    if creep is not None and creep > hoist["speed_m_s"]:
        raise CraneInputError(f"{origin}: hoist.creep_speed_m_s must be between 0.001 and speed_m_s = "
                              f"{hoist['speed_m_s']:g} m/s, got {creep:g} m/s")
    t_k = hoist["braking_time_s"]
    return CraneSpec(
        name=top["name"], description=top["description"], source=origin,
        span=top["span_m"], rated_load=top["rated_load_kg"], trolley_mass=top["trolley_mass_kg"],
        lifting_height=height, section=section, girders=girder["girders"], E=girder["E_GPa"] * 1e9,
        density=girder["density_kg_m3"], extra_mass=girder["extra_mass_kg_per_m"],
        stress_limit=girder["stress_limit_MPa"] * 1e6, log_decrement=girder["log_decrement"],
        rope_diameter=rope["diameter_mm"] * 1e-3, falls=rope["falls"], fill_factor=rope["fill_factor"],
        rope_E=rope["E_GPa"] * 1e9, rope_length=rope["length_m"], rope_damping_ratio=rope["damping_ratio"],
        speed=hoist["speed_m_s"], creep_speed=creep, drive_class=drive, T=hoist["acceleration_time_s"],
        t_k=hoist["acceleration_time_s"] if t_k == "acceleration time" else t_k,
        motor_speed_rpm=hoist["motor_speed_rpm"], motor_inertia=hoist["motor_inertia_kg_m2"],
        gear_efficiency=hoist["gear_efficiency"], defaulted=tuple(defaulted))


def read_crane_text(text, origin="crane file"):
    """A :class:`CraneSpec` from the text of a crane file (TOML)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise CraneInputError(f"{origin}: not a valid TOML file: {exc}") from None
    return parse_crane(data, origin)


def read_crane_file(path):
    """A :class:`CraneSpec` from a crane file (TOML, UTF-8); a file that cannot be read is refused in one line."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise CraneInputError(f"{path}: cannot read the crane file ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise CraneInputError(f"{path}: not UTF-8 text; save the crane file as UTF-8") from None
    return read_crane_text(text, str(path))


def preset_names():
    """The presets' one-word names: ``table1`` first, then the files of ``crane/data/cranes/``."""
    return (TABLE1_PRESET, *sorted(p.stem for p in Path(PRESETS_DIR).glob("*.toml")))


def preset_path(name):
    """Path of a preset's crane file (not for ``table1``, which has none)."""
    names = preset_names()
    check_choice("preset", name, tuple(n for n in names if n != TABLE1_PRESET))  # table1 has no file
    return Path(PRESETS_DIR) / f"{name}.toml"


def preset_data(name):
    """The parsed TOML of a preset's crane file (a dict, for a form to edit and :func:`parse_crane` to read)."""
    return tomllib.loads(preset_path(name).read_text(encoding="utf-8"))


def load_preset(name):
    """The :class:`CraneSpec` of a preset (not ``table1``: see :data:`TABLE1_PRESET`)."""
    return parse_crane(preset_data(name), f"preset {name}")


def schema_text():
    """The schema as text: one line per key with its unit, range, default and meaning."""
    lines = []
    for section, keys in SCHEMA.items():
        lines.append("[top level]" if section is None else ("  girder.box = {...}" if section == "box"
                                                             else f"[{section}]"))
        for key, spec in keys.items():
            if spec.kind in ("number", "int"):
                what = f"{spec.low:g}..{spec.high:g} {spec.unit}".rstrip()
            elif spec.kind == "choice":
                what = "|".join(spec.choices)
            else:
                what = spec.kind
            default = "required" if spec.default is None and key not in (
                "creep_speed_m_s", "motor_inertia_kg_m2", "box") else f"default {spec.default}"
            lines.append(f"  {key:<22} {what:<24} {default:<28} {spec.meaning}")
    return "\n".join(lines)
