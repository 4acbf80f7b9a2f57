"""Command line glue for ``python -m crane standards``.

``add_parser(subparsers)`` adds the subcommand, ``run(args)`` prints the hoisting
dynamic factors of every code at one speed, as a table or as one JSON object.
Bad values raise :class:`crane.params.errors.CraneInputError` (from
:mod:`crane.analysis.standards`); the entry point turns it into exit status 2.
No side effects on import.
"""
import argparse
import json

from crane.analysis.standards import DRIVE_CLASSES, MAX_SPEED, dynamic_factors
from crane.params.errors import CraneInputError, check_in_range


def _speed(option):
    """argparse type: a finite speed between 0 and MAX_SPEED m/s, checked and worded as every
    input is (:func:`crane.params.errors.check_in_range`)."""
    def convert(text):
        try:
            return check_in_range(option, text, "m/s", 0.0, MAX_SPEED)
        except CraneInputError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return convert


def add_parser(subparsers):
    """Add the ``standards`` subcommand.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        What ``ArgumentParser.add_subparsers()`` returned.

    Returns
    -------
    argparse.ArgumentParser
        The new subparser; its ``func`` default is :func:`run`.
    """
    parser = subparsers.add_parser(
        "standards",
        help="hoisting dynamic factors of EN 13001-2, FEM 1.001, CMAA 70, DIN 15018-1",
        description=(
            "Hoisting dynamic factors of EN 13001-2, FEM 1.001, CMAA 70 and DIN 15018-1 "
            "at one hoisting speed. The coefficients are secondary transcriptions of the "
            "standards (data/standards.csv), not checked against the standard texts."
        ),
    )
    parser.add_argument("--speed", type=_speed("--speed"), required=True, metavar="M/S",
                        help="hoisting speed [m/s]; for EN 13001-2 the maximum steady speed v_h,max")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object instead of a table")
    parser.add_argument("--drive-class", default="HD1", metavar="HD1..HD5",
                        help=f"EN 13001-2 hoist drive class, one of {', '.join(DRIVE_CLASSES)} (default HD1)")
    parser.add_argument("--creep-speed", type=_speed("--creep-speed"), default=None, metavar="M/S",
                        help="EN 13001-2 steady creep hoisting speed v_h,cs [m/s]; required for HD2 and HD3")
    parser.set_defaults(func=run)
    return parser


def run(args):
    """Print the factors for parsed ``args``; return the exit status.

    Parameters
    ----------
    args : argparse.Namespace
        With ``speed`` [m/s], ``json``, ``drive_class`` and ``creep_speed`` [m/s].

    Returns
    -------
    int
        0.

    Raises
    ------
    crane.params.errors.CraneInputError
        A speed is negative or not finite, the drive class is unknown, or the
        creep speed is missing (HD2, HD3) or above the speed.
    """
    table = dynamic_factors(args.speed, drive_class=args.drive_class, creep_speed=args.creep_speed)
    if args.json:
        factors = [
            {"code": r["code"], "class": r["class"], "factor": float(r["factor"]),
             "formula": r["formula"], "source": r["source"]}
            for r in table.to_dict("records")
        ]
        print(json.dumps({"speed_m_s": float(args.speed), "factors": factors}, allow_nan=False))
    else:
        print(format_table(table, args.speed, args.drive_class.strip().upper()))
    return 0


def format_table(table, speed, drive_class):
    """The factors as aligned text: code, class, factor (3 decimals), formula, then sources.

    Parameters
    ----------
    table : pandas.DataFrame
        What :func:`crane.analysis.standards.dynamic_factors` returned.
    speed : float
        Hoisting speed [m/s], for the title.
    drive_class : str
        EN 13001-2 drive class, for the title.

    Returns
    -------
    str
    """
    code_width = max(len("code"), *(len(c) for c in table["code"]))
    class_width = max(len("class"), *(len(c) for c in table["class"]))
    lines = [
        f"Hoisting dynamic factors at {speed:.3f} m/s (EN 13001-2 drive class {drive_class})",
        f"{'code':<{code_width}}  {'class':<{class_width}}  factor  formula",
    ]
    for row in table.to_dict("records"):
        lines.append(f"{row['code']:<{code_width}}  {row['class']:<{class_width}}  "
                     f"{row['factor']:6.3f}  {row['formula']}")
    lines.append("")
    lines.append("Sources (secondary transcriptions, not checked against the standard texts):")
    for source in dict.fromkeys(table["source"]):
        lines.append(f"- {source}")
    return "\n".join(lines)


def main(argv=None):
    """Run the subcommand alone, e.g. ``main(["standards", "--speed", "0.14"])``.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status of :func:`run`.
    """
    parser = argparse.ArgumentParser(prog="crane")
    add_parser(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    return args.func(args)
