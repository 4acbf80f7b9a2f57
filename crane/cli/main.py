"""The command line, ``python -m crane``.

Subcommands: ``params`` (Table 1 in SI with derived quantities), ``simulate``
(one case, a readable table or ``--json``), ``standards`` (the codes' hoisting
factors) and ``figures`` (the standard report figures without Jupyter).
A bad value exits with status 2 and one line that names the option, the
value, the unit and what is allowed.
"""
import argparse
import json
import os
import sys
from pathlib import Path

from crane.cli import assess as cli_assess
from crane.cli import standards as cli_standards
from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError, DataFileError, check_positive
from crane.params.files import target_path, write_new
from crane.params.parameters import BEAM_FIELDS, FIELDS, CraneParameters
from crane.physics.beam import STEEL_ZETA, TABLE1_SPAN, BeamGirder

#: Paper symbols accepted by ``--set`` and the parameter field each sets.
SET_NAMES = {
    "m1": "m1", "m2": "m2", "c1": "c1", "c_ue": "c_ue", "b1": "b1", "b2": "b2",
    "F_din": "F_din", "F_k": "F_k", "T": "T", "t_k": "t_k", "v_diz": "v_diz",
    "H": "H", "l": "l", "g": "g",
}
CASE_CHOICES = ("lifting", "braking", "liftoff")
#: Beam inputs accepted by ``--set`` with ``--girder beam`` (SI): :data:`crane.params.parameters.BEAM_FIELDS`.
BEAM_SET_NAMES = ("EI", "mu", "trolley_mass", "zeta")
#: The options that only the beam takes.
BEAM_OPTIONS = ("modes", "trolley", "span", "damping")


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad option in one line with exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _number(name, unit, zero_ok=False):
    """An argparse type: a finite float > 0 (or >= 0), checked and worded as every input is
    (:func:`crane.params.errors.check_positive`)."""
    def convert(text):
        try:
            return check_positive(name, text, unit, allow_zero=zero_ok)
        except CraneInputError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return convert


def build_parser():
    parser = _Parser(prog="python -m crane", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser("params", help="Table 1 in SI with the derived quantities")
    p.add_argument("--json", action="store_true", help="print one JSON object")

    s = sub.add_parser("simulate", help="simulate one case")
    s.add_argument("case", choices=CASE_CHOICES)
    s.add_argument("--T", type=_number("--T", "s"), metavar="S", help="acceleration time [s]")
    s.add_argument("--t-k", type=_number("--t-k", "s"), metavar="S", help="braking time [s]")
    s.add_argument("--rope-length", type=_number("--rope-length", "m"), metavar="M", help="rope length [m]")
    s.add_argument("--load", type=_number("--load", "kg"), metavar="KG", help="load mass m2 [kg]")
    s.add_argument("--speed", type=_number("--speed", "m/s"), metavar="M/S", help="hoisting speed [m/s]")
    s.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a parameter in SI after the slider rules: " + ", ".join(["m3", *SET_NAMES]))
    s.add_argument("--t-end", type=_number("--t-end", "s"), metavar="S", help="end of the run [s]")
    s.add_argument("--dt", type=_number("--dt", "s"), metavar="S", default=None,
                   help="output (and RK4) step [s]; default 1 ms, on a beam the coarsest step that resolves "
                        "its fastest mode (at most 1 ms)")
    s.add_argument("--method", choices=("exact", "rk4", "scipy"), default="exact")
    s.add_argument("--variant", choices=("paper", "rope-loaded"), default=None,
                   help="the paper's model (default) or the rope-loaded extension; lift-off is always rope-loaded")
    s.add_argument("--drive", choices=("speed", "force"), default=None,
                   help="lift-off only: drum at hoisting speed (default), or the force law (5)")
    s.add_argument("--girder", choices=("lumped", "beam"), default="lumped",
                   help="the paper's one mass on one spring (default), or the girder as a beam of N modes")
    s.add_argument("--modes", type=int, metavar="N", default=None, help="beam: number of modes N (default 8)")
    s.add_argument("--trolley", type=float, metavar="A/L", default=None,
                   help="beam: trolley position a/L in (0, 1) (default 0.5, midspan)")
    s.add_argument("--span", type=float, metavar="M", default=None,
                   help=f"beam: span L [m] (default {TABLE1_SPAN:g} m, the span assumed for Table 1; "
                        "EI follows from c1 = 48EI/L^3 and mu from m1 = 0.493 mu L unless --set)")
    s.add_argument("--damping", choices=("crane", "steel"), default=None,
                   help="beam: modal damping ratio of every mode, the crane's b1/(2 sqrt(c1 m1)) (default) "
                        f"or a steel girder's {STEEL_ZETA:.4f}")
    s.add_argument("--json", action="store_true", help="print one JSON object")
    s.add_argument("--csv", metavar="FILE", help="write the time series to FILE")
    s.add_argument("--force", action="store_true", help="overwrite an existing --csv file")

    f = sub.add_parser("figures", help="write the standard report figures")
    f.add_argument("--out", default="exports/figures", metavar="DIR", help="output folder")
    f.add_argument("--format", default="png,pdf,svg", metavar="LIST", help="comma-separated: png, pdf, svg")
    f.add_argument("--force", action="store_true", help="overwrite existing files")

    n = sub.add_parser("notebooks", help="run notebooks 06-09 on a chosen crane into copies (the course's stay as they are)",
                       description="Execute notebooks 06-09 with CRANE set to a preset or a crane file, into copies "
                                   "in their own folder; each copy says on top which crane it runs on.")
    n.add_argument("crane", metavar="CRANE", help="a preset (python -m crane assess --list) or a crane file (.toml)")
    n.add_argument("--out", default=None, metavar="DIR", help="output folder (default crane-runs/CRANE)")
    n.add_argument("--only", default=None, metavar="LIST", help="comma-separated numbers, e.g. 06,08 (default: 06-09)")

    cli_standards.add_parser(sub)
    cli_assess.add_parser(sub)
    return parser


def parameters_from_args(args):
    """The parameter set of ``simulate``: Table 1, the slider options, then ``--set``."""
    params = CraneParameters.from_table1().varied(
        T=args.T, t_k=args.t_k, rope_length=args.rope_length, load=args.load, speed=args.speed)
    overrides = {}
    m3_field = "m3_braking" if args.case == "braking" else "m3_lifting"
    for item in args.set:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep:
            raise CraneInputError(f"--set expects NAME=VALUE, got {item!r}")
        if name in BEAM_SET_NAMES:
            continue        # the beam's (beam_from_args)
        field = m3_field if name == "m3" else SET_NAMES.get(name)
        if field is None:
            raise CraneInputError(f"--set: unknown parameter {name!r}; valid: m3, {', '.join(SET_NAMES)}, "
                                  f"and with --girder beam {', '.join(BEAM_SET_NAMES)}")
        unit = FIELDS[field][1]
        if field in overrides:
            raise CraneInputError(f"--set {name} is given twice; give each parameter once")
        try:
            overrides[field] = float(text)
        except ValueError:
            raise CraneInputError(f"--set {name} must be a finite number in SI ({unit}), got {text!r}") from None
    return params.with_values(**overrides) if overrides else params


def beam_from_args(args, params):
    """The beam of ``simulate --girder beam`` (None for the paper's girder): Table 1's beam at the span,
    then ``--modes``, ``--trolley``, ``--damping`` and the beam's ``--set`` values (SI)."""
    beam_set = {}
    for item in args.set:
        name, _, text = item.partition("=")
        name = name.strip()
        if name in BEAM_SET_NAMES:
            if args.girder != "beam":
                raise CraneInputError(f"--set {name} applies only to --girder beam")
            if name in beam_set:
                raise CraneInputError(f"--set {name} is given twice; give each parameter once")
            try:
                beam_set[name] = float(text)
            except ValueError:
                raise CraneInputError(f"--set {name} must be a finite number in SI ({BEAM_FIELDS[name][1]}), "
                                      f"got {text!r}") from None
    given = [f"--{name}" for name in BEAM_OPTIONS if getattr(args, name) is not None]
    if args.girder != "beam":
        if given:
            raise CraneInputError(f"{given[0]} applies only to --girder beam")
        return None
    span = TABLE1_SPAN if args.span is None else args.span
    options = dict(a_over_L=0.5 if args.trolley is None else args.trolley,
                   modes=8 if args.modes is None else args.modes,
                   zeta=STEEL_ZETA if args.damping == "steel" else None)
    if "zeta" in beam_set:
        if args.damping is not None:
            raise CraneInputError("give --damping or --set zeta=..., not both")
        options["zeta"] = beam_set.pop("zeta")
    trolley_mass = beam_set.pop("trolley_mass", 0.0)
    if 0.0 <= trolley_mass < params.m1 and not {"EI", "mu"} & set(beam_set):
        return BeamGirder.from_params(params, span=span, trolley_mass=trolley_mass, **options)
    base = dict(span=span, EI=params.c1 * span**3 / 48.0, mu=params.m1 / (0.493 * span), trolley_mass=trolley_mass)
    base.update(beam_set)
    return BeamGirder(**base, **options)


def summary_json(result):
    """The ``simulate --json`` object (exactly the documented keys)."""
    s = result.summary
    out = {
        "case": s.case, "method": s.method, "variant": s.variant,
        "q1_static_m": s.q1_static_m, "q1_max_m": s.q1_max_m, "t_q1_max_s": s.t_q1_max_s,
        "psi_girder": s.psi_girder, "rope_force_max_N": s.rope_force_max_N,
        "psi_rope": s.psi_rope, "drum_stop_s": s.drum_stop_s,
    }
    if s.case == "liftoff":
        out["t_liftoff_s"] = getattr(s, "t_liftoff_s", None)
    if s.girder != "lumped":
        for name in ("girder", "modes", "trolley_a_over_L", "span_m", "q_mid_static_m", "q_mid_max_m", "psi_mid",
                     "moment_static_N_m", "moment_max_N_m", "psi_moment", "frequencies_hz"):
            out[name] = getattr(s, name)
        g = result.model.girder
        out["beam"] = {"span": g.span, "EI": g.EI, "mu": g.mu, "trolley_mass": g.trolley_mass,
                       "a_over_L": float(g.a_over_L), "modes": g.modes,
                       "zeta": float(g.damping_ratio(result.params)), "dt": float(result.t[1] - result.t[0])}
    out["parameters"] = result.params.as_dict()
    return out


def _print_params(as_json):
    p = CraneParameters.from_table1()
    values, derived = p.as_dict(), p.derived()
    if as_json:
        print(json.dumps({"parameters": values, "derived": derived}, indent=2, allow_nan=False))
        return
    units = {"Q": "N", "f_st": "m", "q1_static": "m", "rope_EA": "N", "J_d": "kg", "J_k": "kg"}
    print("Table 1 in SI (Q = m2*g)")
    for name, value in values.items():
        print(f"  {name:<12} {value:>14.6g} {FIELDS[name][1]:<7} {FIELDS[name][0]}")
    print("Derived")
    for name, value in derived.items():
        print(f"  {name:<12} {value:>14.6g} {units[name]}")


def _print_summary(data):
    s = data
    lines = [
        f"case {s['case']}, method {s['method']}, variant {s['variant']}",
        f"  static girder deflection q1st   {s['q1_static_m'] * 1e3:10.4f} mm",
        f"  peak girder deflection q1,max   {s['q1_max_m'] * 1e3:10.4f} mm at t = {s['t_q1_max_s']:.4f} s",
        f"  girder dynamic factor psi       {s['psi_girder']:10.4f}",
        f"  peak rope force S_max           {s['rope_force_max_N'] / 1e3:10.4f} kN",
        f"  rope factor S_max/(m2 g)        {s['psi_rope']:10.4f}",
    ]
    if s["case"] == "braking":
        stop = s["drum_stop_s"]
        lines.append("  drum stops at                   " + (f"{stop:10.4f} s" if stop is not None else "   not within the run"))
    # a load resting on the ground (lift-off) sits at 0 up to round-off: warn from 0.5 mm down
    if s.get("load_height_min_m") is not None and s["load_height_min_m"] < -0.5e-3:
        lines.append(f"  warning: the load goes {-s['load_height_min_m'] * 1e3:.0f} mm below the ground "
                     f"in this run (lifting height H too small for it)")
    if s.get("holding_force_max_N") is not None and s["holding_force_max_N"] > s["parameters"]["F_k"]:
        lines.append(f"  warning: holding the drum needs {s['holding_force_max_N'] / 1e3:.3f} kN, more than "
                     f"F_k; a real brake would slip again")
    if "t_liftoff_s" in s:
        lo = s["t_liftoff_s"]
        lines.append("  load lifts off at               " + (f"{lo:10.4f} s" if lo is not None else "   not within the run"))
    if "beam" in s:
        b = s["beam"]
        lines[0] += f", girder: beam of {b['modes']} modes, trolley at a/L = {b['a_over_L']:g}, span {b['span']:g} m"
        lines[1] = f"  static deflection under trolley {s['q1_static_m'] * 1e3:10.4f} mm"
        lines[2] = f"  peak deflection under trolley   {s['q1_max_m'] * 1e3:10.4f} mm at t = {s['t_q1_max_s']:.4f} s"
        lines += [
            f"  peak midspan deflection         {s['q_mid_max_m'] * 1e3:10.4f} mm (factor {s['psi_mid']:.4f})",
            f"  peak moment under the trolley   {s['moment_max_N_m'] / 1e3:10.4f} kN m",
            f"  moment factor M_max/(P a b/L)   {s['psi_moment']:10.4f}",
            "  natural frequencies             " + ", ".join(f"{f:.4g}" for f in s["frequencies_hz"][:4]) + " Hz"
            + (" ..." if len(s["frequencies_hz"]) > 4 else ""),
            f"  (step {b['dt'] * 1e3:.4g} ms, modal damping ratio {b['zeta']:.4f})",
        ]
    print("\n".join(lines))


def _simulate(args):
    if args.case == "liftoff" and args.variant == "paper":
        raise CraneInputError("--variant paper does not apply to liftoff: lift-off is built on the "
                              "rope-loaded variant; allowed: rope-loaded or no --variant")
    if args.case != "liftoff" and args.drive is not None:
        raise CraneInputError(f"--drive applies only to liftoff, not to {args.case}")
    params = parameters_from_args(args)
    options = {"liftoff": {"drive": args.drive or "speed"}} if args.case == "liftoff" else {}
    variant = "rope-loaded" if args.case == "liftoff" else (args.variant or "paper")
    csv_path = target_path(args.csv, overwrite=args.force, option="--csv") if args.csv is not None else None
    girder = beam_from_args(args, params)
    dt = args.dt if args.dt is not None else (None if girder is not None else 1e-3)
    result = solve(params, args.case, variant=variant, method=args.method,
                   t_end=args.t_end, dt=dt, girder=girder, **options)
    data = summary_json(result)
    text = {**data, "load_height_min_m": result.summary.load_height_min_m,
            "holding_force_max_N": result.summary.holding_force_max_N}
    if csv_path is not None:   # whole or not at all; without --force a file that appeared meanwhile is kept
        write_new(csv_path, result.frame.to_csv, overwrite=args.force, option="--csv", checked=True)
    if args.json:
        print(json.dumps(data, indent=2, allow_nan=False))
    else:
        _print_summary(text)
        if csv_path is not None:
            print(f"time series written to {csv_path}")
    return 0


def main(argv=None):
    """Run the command line; returns the exit status.

    0: done. 2: an input the workbook cannot use (a value out of range, a file that
    cannot be read or written, ...), in one line on stderr. 1: an unexpected failure,
    in one line with the advice to report it. No traceback reaches the user.
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return _run(parser, args)
    except (CraneInputError, DataFileError) as exc:
        print(f"python -m crane: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:   # `python -m crane ... | head`: the reader has gone
        sys.stdout = open(os.devnull, "w")
        return 0
    except OSError as exc:
        where = f" {exc.filename}" if exc.filename else ""
        print(f"python -m crane: error: cannot use{where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, no traceback
        print(f"python -m crane: internal error: {type(exc).__name__}: {exc}; please report it with the "
              "command that gave it (the issues of crane-dynamics)", file=sys.stderr)
        return 1


def _run(parser, args):
    if args.command == "params":
        _print_params(args.json)
        return 0
    if args.command == "simulate":
        return _simulate(args)
    if args.command == "figures":
        from crane.figures.report import write_report_figures  # Matplotlib only for this command

        formats = [f.strip() for f in args.format.split(",") if f.strip()]
        out = Path(args.out) if args.out.strip() else None
        for path in write_report_figures(out, formats, overwrite=args.force):
            print(path)
        return 0
    if args.command == "notebooks":
        from crane.notebook.chosen_crane import CRANE_NOTEBOOKS, run_notebooks  # Jupyter only for this command

        stems = CRANE_NOTEBOOKS
        if args.only:
            wanted = [w.strip() for w in args.only.split(",") if w.strip()]
            stems = tuple(s for s in CRANE_NOTEBOOKS if s[:2] in wanted)
            if len(stems) != len(wanted):
                raise CraneInputError(f"--only: {args.only!r}; valid: {', '.join(s[:2] for s in CRANE_NOTEBOOKS)}")
        for path in run_notebooks(args.crane, args.out, stems):
            print(path)
        return 0
    if args.command == "standards":
        return cli_standards.run(args)
    if args.command == "assess":
        return cli_assess.run(args)
    parser.error(f"unknown command {args.command!r}")  # pragma: no cover
