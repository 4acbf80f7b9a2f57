"""Load Table 1 of the paper from ``data/table1.csv`` and convert it to SI.

The file holds Table 1 as printed (units as printed). A malformed file raises
:class:`crane.params.errors.DataFileError` naming the file, the line and the problem.
"""
from importlib import resources
import math
from pathlib import Path

from crane.params.errors import DataFileError
from crane.params.files import csv_rows, read_text
from crane.params.units import SI_UNIT, TO_SI

#: Folder of the reference data, shipped inside the package (``crane/data``; the repository's
#: top-level ``data`` is a link to it). A Path wherever the package is installed as files.
DATA_DIR = resources.files("crane") / "data"
TABLE1_CSV = DATA_DIR / "table1.csv"

REQUIRED_COLUMNS = ("symbol", "value", "unit", "meaning", "case")

#: The SI unit (the dimension) of each symbol of Table 1: a row in another dimension is refused.
SI_UNITS = {
    "m1": "kg", "m2": "kg", "m3": "kg", "H": "m", "l": "m", "Q": "N", "F_din": "N", "F_k": "N",
    "c1": "N/m", "c_ue": "N/m", "b1": "N s/m", "b2": "N s/m", "T": "s", "t_k": "s",
    "v_diz": "m/s", "g": "m/s^2",
}
CASES = ("", "lifting", "braking")
#: Symbols that may be zero (no damping, no dynamic drive force); every other value is > 0.
ZERO_ALLOWED = ("b1", "b2", "F_din")
#: The longest field of Table 1 [characters] (its longest meaning has 80).
MAX_FIELD = 500


def _short(text, n=40):
    """``repr`` of a value for a message, at most about ``n`` characters."""
    return repr(text if len(text) <= n else text[:n] + "...")


def read_table1(path=TABLE1_CSV):
    """Read Table 1 as printed.

    Parameters
    ----------
    path : str or Path
        CSV file with the columns symbol, value, unit, meaning, case.

    Returns
    -------
    list of dict
        One dict per row with keys ``symbol``, ``value`` (float, as printed),
        ``unit`` (as printed), ``value_si``, ``unit_si``, ``meaning``, ``case``
        and ``line`` (line number in the file).

    Raises
    ------
    DataFileError
        Naming the file, the line and what to change: not a regular file of at most 1 MB
        (:func:`crane.params.files.read_text`), text not in UTF-8 (a byte-order mark is fine)
        or binary; a column missing, repeated or unknown; a row with too few or too many
        fields; an unknown symbol, an empty value, a non-number, a non-finite or negative
        number (zero only for b1, b2, F_din), an unknown unit, a unit of another dimension
        than the symbol's (:data:`SI_UNITS`), an unknown case, a symbol given twice for the
        same case or both for all cases and for one; no rows.
    """
    path, text = read_text(path, what="Table 1 data file")
    header, table = csv_rows(path, text, REQUIRED_COLUMNS, header_hint=f"write the header {','.join(REQUIRED_COLUMNS)}",
                             row_hint="; a field missing, or a comma too many (quote a meaning with a comma)")
    rows, seen = [], {}
    for line, fields in table:
        where = f"{path}, line {line}"
        raw = dict(zip(header, fields))
        long = [c for c in header if len(raw[c]) > MAX_FIELD]
        if long:
            raise DataFileError(f"{where}: column {long[0]!r} is longer than {MAX_FIELD} characters")
        symbol = raw["symbol"].strip()
        if not symbol:
            raise DataFileError(f"{where}: empty symbol")
        if symbol not in SI_UNITS:
            raise DataFileError(f"{where}: unknown symbol {_short(symbol)}; Table 1's symbols are "
                                f"{', '.join(SI_UNITS)}")
        try:
            value = float(raw["value"])
        except ValueError:
            raise DataFileError(f"{where}: value of {symbol} is not a number: {_short(raw['value'])}") from None
        if not math.isfinite(value):
            raise DataFileError(f"{where}: value of {symbol} must be finite, got {_short(raw['value'])}")
        if value < 0 or (value == 0 and symbol not in ZERO_ALLOWED):
            bound = ">= 0" if symbol in ZERO_ALLOWED else "> 0"
            raise DataFileError(f"{where}: value of {symbol} must be {bound}, got {_short(raw['value'])}")
        unit = raw["unit"].strip()
        if unit not in TO_SI:
            raise DataFileError(
                f"{where}: unknown unit {_short(unit)} for {symbol}; known: {', '.join(TO_SI)}"
            )
        expected = SI_UNITS[symbol]
        if SI_UNIT[unit] != expected:
            fitting = ", ".join(u for u in TO_SI if SI_UNIT[u] == expected)
            raise DataFileError(f"{where}: {symbol} is in {expected}, not in {SI_UNIT[unit]}: unit {unit!r} "
                                f"does not fit; use one of {fitting}")
        case = raw["case"].strip()
        if case not in CASES:
            raise DataFileError(f"{where}: unknown case {_short(case)} for {symbol}; allowed: lifting, braking or empty")
        if (symbol, case) in seen:
            raise DataFileError(f"{where}: {symbol} is given twice" + (f" for {case}" if case else "")
                                + f" (first on line {seen[symbol, case]}); keep one row")
        other = [seen[k] for k in seen if k[0] == symbol and (k[1] == "") != (case == "")]
        if other:
            raise DataFileError(f"{where}: {symbol} is given both for all cases and for one (line {other[0]}); "
                                "give it once with an empty case, or once per case")
        seen[symbol, case] = line
        rows.append(dict(symbol=symbol, value=value, unit=unit, value_si=float(f"{value * TO_SI[unit]:.12g}"),
                         unit_si=SI_UNIT[unit], meaning=raw["meaning"].strip(), case=case, line=line))
    if not rows:
        raise DataFileError(f"{path}: no data rows after the header")
    return rows


def load_table1(path=TABLE1_CSV, ranges=None):
    """Table 1 in SI as a dict ``{name: value}``.

    The two values of m3 become ``m3_lifting`` and ``m3_braking``; a symbol
    without a case applies to both.

    Parameters
    ----------
    path : str or Path
    ranges : dict, optional
        ``{name: (low, high)}`` in SI (:data:`crane.params.parameters.RANGES`): a value
        outside is refused with its line.

    Raises
    ------
    DataFileError
        As :func:`read_table1`; when a symbol the model needs is missing (m3 needs a row for
        lifting and one for braking, or one for both); a value outside ``ranges``.
    """
    rows = read_table1(path)
    values, lines = {}, {}
    for row in rows:
        keys = [row["symbol"] + f"_{row['case']}"] if row["case"] else (
            ["m3_lifting", "m3_braking"] if row["symbol"] == "m3" else [row["symbol"]])
        for key in keys:
            values[key], lines[key] = row["value_si"], row
    needed = ("m1", "m2", "m3_lifting", "m3_braking", "H", "l", "F_din", "c1",
              "c_ue", "b1", "b2", "F_k", "T", "t_k", "v_diz")
    missing = [n for n in needed if n not in values]
    if missing:
        raise DataFileError(f"{Path(path)}: missing symbol(s) {', '.join(missing)}; add a row for each "
                            "(m3 with the case lifting and braking)")
    for name, (low, high) in (ranges or {}).items():
        if name in values and not low <= values[name] <= high:
            row = lines[name]
            raise DataFileError(f"{Path(path)}, line {row['line']}: {name} = {row['value']:g} {row['unit']} "
                                f"({values[name]:g} {row['unit_si']}) is outside the model's range "
                                f"{low:g} to {high:g} {row['unit_si']}")
    return values


def table1_frame(path=TABLE1_CSV):
    """Table 1 as a pandas DataFrame: printed value and unit beside SI (for display)."""
    import pandas as pd

    rows = read_table1(path)
    frame = pd.DataFrame(rows)[["symbol", "case", "value", "unit", "value_si", "unit_si", "meaning"]]
    return frame.rename(columns={"value": "printed", "unit": "printed unit", "value_si": "SI", "unit_si": "SI unit"})
