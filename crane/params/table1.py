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
        Missing file or column, empty value, non-number, non-finite number,
        unknown unit or case, a symbol given twice for the same case.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the data file ({exc.strerror})") from None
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
