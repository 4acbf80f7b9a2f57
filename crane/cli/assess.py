"""Command line glue for ``python -m crane assess``: a crane's dynamic factor beside the codes'.

::

    python -m crane assess --list                    # the presets, one a line, the one-word name first
    python -m crane assess --preset workshop-5t      # a readable report; --json for one JSON object
    python -m crane assess my-crane.toml --json      # a crane file (schema: --schema)

A malformed file, an unknown key, a missing section or a value out of range exits with status 2
and one line naming the key, the value, the unit and the range (the entry point of
:mod:`crane.cli.main` turns the :class:`~crane.params.errors.CraneInputError` into it). ``--json``
is strict JSON (a quantity the model cannot give is ``null``).
"""
import json
import math

from crane.analysis.assessment import assess
from crane.analysis.crane_design import derive, preset_design
from crane.params.crane_file import load_preset, preset_names, read_crane_file, schema_text, TABLE1_PRESET
from crane.params.errors import CraneInputError
from crane.params.parameters import check_beam_field


def add_parser(subparsers):
    """Add the ``assess`` subcommand to ``subparsers`` (what ``add_subparsers()`` returned)."""
    parser = subparsers.add_parser(
        "assess", help="a crane from its data sheet: model parameters, hoisting class, the codes' phi2 and "
                       "the model's lift-off factors",
        description="A crane described by a crane file (TOML) or a preset: the model's parameters derived "
                    "from it, the EN 13001-2 hoisting class from its deflection, the codes' hoisting factors "
                    "(secondary transcriptions) and the model's factors of a lift-off at the drive class's speed.")
    parser.add_argument("file", nargs="?", metavar="CRANE.toml", help="a crane file (see --schema)")
    parser.add_argument("--preset", metavar="NAME", help="a preset crane (see --list)")
    parser.add_argument("--list", action="store_true", help="list the presets, one a line")
    parser.add_argument("--schema", action="store_true", help="print the crane file's keys, units and ranges")
    parser.add_argument("--modes", type=int, default=8, metavar="N",
                        help="modes of the beam girder computed beside the three-mass model (default 8)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    return parser


def _clean(value):
    """NaN and infinities as None (strict JSON), recursively; numpy scalars as floats."""
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    if isinstance(value, int):
        return value
    return number if math.isfinite(number) else None


def preset_lines():
    """One line per preset: its one-word name, then what it is."""
    lines = []
    for name in preset_names():
        if name == TABLE1_PRESET:
            lines.append(f"{name:<13} Table 1 of the paper (250 kg laboratory hoist): model parameters as printed")
        else:
            s = load_preset(name)
            lines.append(f"{name:<13} {s.name}: {s.description}")
    return lines


def report_text(a):
    """The readable report of :func:`crane.analysis.assessment.assess`'s dictionary."""
    p = a["parameters"]
    lines = [a["name"], f"  ({a['description']})", "", "Model parameters (SI)"]
    for row in a["derived"]:
        value = "" if row["value"] is None else f"{row['value']:.6g} {row['unit']}"
        lines.append(f"  {row['symbol']:<11} {value:<18} {row['formula']}  [{row['source']}]")
    lines.append(f"  T = {p['T']:g} s, t_k = {p['t_k']:g} s, v = {p['v_diz']:g} m/s, m2 = {p['m2']:g} kg")
    lines.append("")
    lines.append(f"Characteristic deflection δ = m2 g (1/c1 + 1/c_ue) = {a['deflection_m'] * 1e3:.1f} mm: "
                 f"EN 13001-2 {a['hoisting_class']['class']}")
    if a["span_over_deflection"] is not None:
        limits = ", ".join(f"{d['limit'].split(' ')[0]} {'met' if d['met'] else 'not met'}"
                           for d in a["deflection_limits"])
        lines.append(f"Girder under load and trolley: {a['deflection_girder_m'] * 1e3:.1f} mm, "
                     f"L/δ = {a['span_over_deflection']:.0f} ({limits})")
        if a["stress_static_Pa"] is not None:
            lines.append(f"Static bending stress at midspan {a['stress_static_Pa'] / 1e6:.0f} MPa "
                         f"(limit {a['stress_limit_Pa'] / 1e6:g} MPa)")
    lines.append("")
    lines.append(f"Drive class {a['drive_class']}: v_h = {a['v_h_m_s']:.3f} m/s")
    for code, f in a["phi2"].items():
        lines.append(f"  {code:<12} {f['class']:<7} {f['factor']:.3f}   {f['formula']}")
    m = a["model"]
    if m["status"] == "ok":
        lines.append(f"  model        lift-off at {m['speed_m_s']:.3f} m/s (speed drive, rope-loaded): "
                     f"girder ψ = {m['psi_girder']:.3f}, rope ψ = {m['psi_rope']:.3f}, "
                     f"load off at {m['t_liftoff_s']:.3f} s")
    else:
        lines.append(f"  model        lift-off at {m['speed_m_s']:.3f} m/s: outside the model ({m['status']})")
    b = a["model_beam"]
    if b["status"] == "ok":
        lines.append(f"  beam         {b['modes']} modes, trolley at midspan: girder ψ = {b['psi_girder']:.3f} "
                     f"(under the trolley), rope ψ = {b['psi_rope']:.3f}; lowest frequencies "
                     + ", ".join(f"{f:.2f}" for f in b["frequencies_hz"]) + " Hz")
    if "note" in m:
        lines.append(f"  note: {m['note']}")
    lines.append(f"Girder model: {a['girder_model']}")
    lines.append("The codes' coefficients are secondary transcriptions, not checked against the standard texts.")
    return "\n".join(lines)


def run(args):
    """Run ``assess`` for parsed ``args``; returns the exit status (0), or raises CraneInputError."""
    if args.list:
        print("\n".join(preset_lines()))
        return 0
    if args.schema:
        print(schema_text())
        return 0
    if (args.file is None) == (args.preset is None):
        raise CraneInputError("assess needs exactly one of a crane file (CRANE.toml) or --preset NAME "
                              f"(presets: {', '.join(preset_names())}), or --list")
    if args.preset is not None:
        if args.preset not in preset_names():
            raise CraneInputError(f"--preset: unknown preset {args.preset!r}; valid: {', '.join(preset_names())}")
        design = preset_design(args.preset)
    else:
        design = derive(read_crane_file(args.file))
    check_beam_field("modes", args.modes)
    result = _clean(assess(design, modes=args.modes))
    if args.json:
        print(json.dumps(result, indent=2, allow_nan=False, ensure_ascii=False))
    else:
        print(report_text(result))
    return 0
