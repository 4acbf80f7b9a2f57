"""Load Table 1 of the paper from ``data/table1.csv`` and convert it to SI.

The file holds Table 1 as printed (units as printed). A malformed file raises
:class:`crane.params.errors.DataFileError` naming the file, the line and the problem.
"""
import csv
from importlib import resources
import math
from pathlib import Path

from crane.params.errors import DataFileError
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
        Missing file or column, text not in UTF-8 (a byte-order mark is fine),
        empty value, non-number, non-finite number, unknown unit, a unit of
        another dimension than the symbol's (:data:`SI_UNITS`), unknown case, a
        symbol given twice for the same case.
    """
    path = Path(path)
    try:
        raw_bytes = path.read_bytes()
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the data file ({exc.strerror})") from None
    try:
        text = raw_bytes.decode("utf-8-sig")   # UTF-8, with or without a byte-order mark
    except UnicodeDecodeError as exc:
        line = raw_bytes[: exc.start].count(b"\n") + 1
        raise DataFileError(f"{path}, line {line}: not UTF-8 text (byte {raw_bytes[exc.start]:#04x}); "
                            "save the file as UTF-8") from None
    reader = csv.DictReader(text.splitlines())
    header = reader.fieldnames or []
    missing = [c for c in REQUIRED_COLUMNS if c not in header]
    if missing:
        raise DataFileError(
            f"{path}, line 1: missing column(s) {', '.join(missing)}; "
            f"required: {', '.join(REQUIRED_COLUMNS)}"
        )
    rows, seen = [], set()
    for line, raw in enumerate(reader, start=2):
        where = f"{path}, line {line}"
        if None in raw or any(raw[c] is None for c in REQUIRED_COLUMNS):
            raise DataFileError(f"{where}: expected {len(header)} fields")
        symbol = raw["symbol"].strip()
        if not symbol:
            raise DataFileError(f"{where}: empty symbol")
        try:
            value = float(raw["value"])
        except ValueError:
            raise DataFileError(f"{where}: value of {symbol} is not a number: {raw['value']!r}") from None
        if not math.isfinite(value):
            raise DataFileError(f"{where}: value of {symbol} must be finite, got {raw['value']!r}")
        unit = raw["unit"].strip()
        if unit not in TO_SI:
            raise DataFileError(
                f"{where}: unknown unit {unit!r} for {symbol}; known: {', '.join(TO_SI)}"
            )
        expected = SI_UNITS.get(symbol)
        if expected is not None and SI_UNIT[unit] != expected:
            fitting = ", ".join(u for u in TO_SI if SI_UNIT[u] == expected)
            raise DataFileError(f"{where}: {symbol} is in {expected}, not in {SI_UNIT[unit]}: unit {unit!r} "
                                f"does not fit; use one of {fitting}")
        case = raw["case"].strip()
        if case not in CASES:
            raise DataFileError(f"{where}: unknown case {case!r} for {symbol}; allowed: lifting, braking or empty")
        if (symbol, case) in seen:
            raise DataFileError(f"{where}: {symbol} is given twice" + (f" for {case}" if case else ""))
        seen.add((symbol, case))
        rows.append(dict(symbol=symbol, value=value, unit=unit, value_si=float(f"{value * TO_SI[unit]:.12g}"),
                         unit_si=SI_UNIT[unit], meaning=raw["meaning"].strip(), case=case, line=line))
    return rows


def load_table1(path=TABLE1_CSV):
    """Table 1 in SI as a dict ``{name: value}``.

    The two values of m3 become ``m3_lifting`` and ``m3_braking``; a symbol
    without a case applies to both.

    Raises
    ------
    DataFileError
        As :func:`read_table1`, and when a symbol the model needs is missing.
    """
    rows = read_table1(path)
    values = {}
    for row in rows:
        key = row["symbol"] + (f"_{row['case']}" if row["case"] else "")
        values[key] = row["value_si"]
    needed = ("m1", "m2", "m3_lifting", "m3_braking", "H", "l", "F_din", "c1",
              "c_ue", "b1", "b2", "F_k", "T", "t_k", "v_diz")
    missing = [n for n in needed if n not in values]
    if missing:
        raise DataFileError(f"{Path(path)}: missing symbol(s) {', '.join(missing)}")
    return values


def table1_frame(path=TABLE1_CSV):
    """Table 1 as a pandas DataFrame: printed value and unit beside SI (for display)."""
    import pandas as pd

    rows = read_table1(path)
    frame = pd.DataFrame(rows)[["symbol", "case", "value", "unit", "value_si", "unit_si", "meaning"]]
    return frame.rename(columns={"value": "printed", "unit": "printed unit", "value_si": "SI", "unit_si": "SI unit"})
