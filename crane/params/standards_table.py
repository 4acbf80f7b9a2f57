r"""Load the coefficient table of the hoisting dynamic factors, ``data/standards.csv``, and check it.

The table holds, per design code and class, the coefficients of the factor that
multiplies the hoist load for lifting it off the ground: EN 13001-2
(:math:`\varphi_2`), FEM 1.001 (:math:`\psi`), CMAA 70 (:math:`1 + HLF`) and
DIN 15018-1 (:math:`\psi`). The codes' rules, which combine the coefficients with
the hoisting speed, are in :mod:`crane.analysis.standards`; what the columns mean
and where their values come from is in ``docs/standards.md``. A malformed file
raises :class:`crane.params.errors.DataFileError` naming the file, the line and the
problem. Importing the module reads no file.
"""
import math
from dataclasses import dataclass

from crane.params.errors import DataFileError
from crane.params.files import csv_rows, read_text
from crane.params.table1 import DATA_DIR

#: The coefficient table shipped with the workbook.
STANDARDS_CSV = DATA_DIR / "standards.csv"

EN_13001 = "EN 13001-2"
FEM_1001 = "FEM 1.001"
CMAA_70 = "CMAA 70"
DIN_15018 = "DIN 15018-1"
#: The codes, in the order :func:`crane.analysis.standards.dynamic_factors` lists them.
CODES = (EN_13001, FEM_1001, CMAA_70, DIN_15018)

#: 1 ft/min in m/s, exact: 0.3048 m / 60 s.
M_S_PER_FT_MIN = 0.00508
#: Speed units a code's formula may use, as the factor that converts them to m/s.
SPEED_UNITS = {"m/s": 1.0, "m/min": 1.0 / 60.0, "ft/min": M_S_PER_FT_MIN}
#: The slope unit that goes with each speed unit (the slope multiplies the speed).
SLOPE_UNITS = {"m/s": "s/m", "m/min": "min/m", "ft/min": "min/ft"}

REQUIRED_COLUMNS = (
    "code", "class", "intercept", "slope", "slope_unit", "speed_unit",
    "speed_cap", "factor_min", "factor_max", "intercept_hd3_hd5",
    "deflection_min_m", "deflection_max_m", "unit_note", "source",
)
_NUMBER_COLUMNS = ("intercept", "slope")
_OPTIONAL_NUMBER_COLUMNS = (
    "speed_cap", "factor_min", "factor_max", "intercept_hd3_hd5",
    "deflection_min_m", "deflection_max_m",
)
_SECONDARY = "secondary transcription"


@dataclass(frozen=True)
class StandardRow:
    """One (code, class) row of ``data/standards.csv``, checked.

    Attributes
    ----------
    code : str
        Design code, one of :data:`CODES`.
    cls : str
        Class within the code (hoisting class, crane type or service class).
    intercept : float
        Factor at zero speed [-] (EN 13001-2: phi2,min under HD1/HD2/HD4).
    slope : float
        Increase of the factor per unit speed [1/(speed_unit)], e.g. beta2 [s/m].
    slope_unit : str
        Unit of ``slope``, the reciprocal of ``speed_unit``.
    speed_unit : str
        Unit the code's formula takes the speed in: m/s, m/min or ft/min.
    speed_cap : float or None
        Speed above which the factor stays constant [speed_unit], or None.
    factor_min, factor_max : float or None
        Bounds of the factor [-], or None.
    intercept_hd3_hd5 : float or None
        EN 13001-2 phi2,min under drive classes HD3 and HD5 [-].
    deflection_min_m, deflection_max_m : float or None
        EN 13001-2 range of the characteristic vertical deflection that selects
        this hoisting class [m], lower bound included; None above: no upper bound.
    unit_note : str
        How the columns combine and in which units.
    source : str
        Where the values come from.
    line : int
        Line of the row in the file.
    path : str
        File the row was read from.
    """

    code: str
    cls: str
    intercept: float
    slope: float
    slope_unit: str
    speed_unit: str
    speed_cap: float | None
    factor_min: float | None
    factor_max: float | None
    intercept_hd3_hd5: float | None
    deflection_min_m: float | None
    deflection_max_m: float | None
    unit_note: str
    source: str
    line: int
    path: str


def load_standards(path=None):
    """Read and check the coefficient table of the hoisting dynamic factors.

    Parameters
    ----------
    path : str or Path, optional
        CSV file with the columns of :data:`REQUIRED_COLUMNS`. Default:
        ``data/standards.csv`` beside the ``crane`` package.

    Returns
    -------
    tuple of StandardRow
        The rows in file order.

    Raises
    ------
    crane.params.errors.DataFileError
        The file cannot be read or is not a regular file of at most 1 MB in UTF-8 text
        (:func:`crane.params.files.read_text`), a column is missing, repeated or unknown, a
        row has the wrong number of fields, a number is not a finite number, a code, unit or
        class is unknown or repeated, a code has no row, a factor (intercept, factor_min,
        factor_max, intercept_hd3_hd5) is outside :data:`FACTOR_RANGE` (below 1: the load
        lighter than at rest), a slope is negative or steeper than :data:`MAX_SLOPE`, a
        ``source`` does not say the values are a secondary transcription, or the EN 13001-2
        deflection ranges leave a gap. The message names the file, the line and the problem.

    Examples
    --------
    >>> rows = load_standards()
    >>> [(r.code, r.cls) for r in rows][:2]
    [('EN 13001-2', 'HC1'), ('EN 13001-2', 'HC2')]
    """
    path, text = read_text(STANDARDS_CSV if path is None else path, what="data file")
    header, table = csv_rows(path, text, REQUIRED_COLUMNS)
    rows, seen = [], {}
    for line, fields in table:
        where = f"{path}, line {line}"
        raw = {name: field.strip() for name, field in zip(header, fields)}
        rows.append(_parse_row(raw, where, line, path))
        key = (rows[-1].code, rows[-1].cls)
        if key in seen:
            raise DataFileError(f"{where}: {key[0]} {key[1]} is given twice (first on line {seen[key]})")
        seen[key] = line
    if not rows:
        raise DataFileError(f"{path}: no data rows")
    absent = [code for code in CODES if not any(r.code == code for r in rows)]
    if absent:
        raise DataFileError(f"{path}: no row for {', '.join(absent)}; every code of {', '.join(CODES)} "
                            "needs at least one row")
    _check_deflection_ranges(rows, path)
    return tuple(rows)


#: What a dynamic factor of the table may be [-]: at least 1 (the static load), at most 3.
FACTOR_RANGE = (1.0, 3.0)
#: Steepest slope of a factor over the hoisting speed [s/m] (the table's steepest: CMAA's 0.98).
MAX_SLOPE = 2.0
#: Largest characteristic deflection of an EN 13001-2 class bound [m].
MAX_DEFLECTION = 10.0


def _short(text, n=40):
    """``repr`` of a field for a message, at most about ``n`` characters."""
    return repr(text if len(text) <= n else text[:n] + "...")


def _parse_row(raw, where, line, path):
    """Turn one CSV record into a StandardRow, or raise naming the problem."""
    code = raw["code"]
    if code not in CODES:
        raise DataFileError(f"{where}: unknown code {code!r}; valid: {', '.join(CODES)}")
    cls = raw["class"]
    if not cls:
        raise DataFileError(f"{where}: empty class")
    numbers = {}
    for name in _NUMBER_COLUMNS + _OPTIONAL_NUMBER_COLUMNS:
        text = raw[name]
        if not text:
            if name in _NUMBER_COLUMNS:
                raise DataFileError(f"{where}: column {name!r} is empty; a number is required")
            numbers[name] = None
            continue
        try:
            value = float(text)
        except ValueError:
            raise DataFileError(f"{where}: column {name!r} is not a number: {_short(text)}") from None
        if not math.isfinite(value):
            raise DataFileError(f"{where}: column {name!r} must be finite, got {_short(text)}")
        numbers[name] = value
    speed_unit = raw["speed_unit"]
    if speed_unit not in SPEED_UNITS:
        raise DataFileError(
            f"{where}: unknown speed_unit {speed_unit!r}; valid: {', '.join(SPEED_UNITS)}"
        )
    if raw["slope_unit"] != SLOPE_UNITS[speed_unit]:
        raise DataFileError(
            f"{where}: slope_unit {raw['slope_unit']!r} does not go with speed_unit "
            f"{speed_unit!r}; expected {SLOPE_UNITS[speed_unit]!r}"
        )
    if numbers["speed_cap"] is not None and numbers["speed_cap"] <= 0:
        raise DataFileError(f"{where}: speed_cap must be > 0 {speed_unit}, got {numbers['speed_cap']!r}")
    # physical rules: a dynamic factor is at least 1 at every speed, and grows with it
    for name in ("intercept", "intercept_hd3_hd5", "factor_min", "factor_max"):
        low, high = FACTOR_RANGE
        if numbers[name] is not None and not low <= numbers[name] <= high:
            raise DataFileError(f"{where}: {name} = {numbers[name]!r} is a dynamic factor and must be between "
                                f"{low:g} and {high:g} (a factor below 1 would make the load lighter)")
    slope_si = numbers["slope"] / SPEED_UNITS[speed_unit]  # [s/m]
    if not 0 <= slope_si <= MAX_SLOPE:
        raise DataFileError(f"{where}: slope = {numbers['slope']!r} {raw['slope_unit']} ({slope_si:.4g} s/m) must be "
                            f"between 0 and {MAX_SLOPE:g} s/m: the factor grows with the hoisting speed")
    for name in ("deflection_min_m", "deflection_max_m"):
        if numbers[name] is not None and not 0 <= numbers[name] <= MAX_DEFLECTION:
            raise DataFileError(f"{where}: {name} = {numbers[name]!r} m must be between 0 and {MAX_DEFLECTION:g} m")
    low, high = numbers["factor_min"], numbers["factor_max"]
    if low is not None and high is not None and low > high:
        raise DataFileError(f"{where}: factor_min {low!r} is above factor_max {high!r}")
    if code == EN_13001:
        for name in ("intercept_hd3_hd5", "deflection_min_m"):
            if numbers[name] is None:
                raise DataFileError(f"{where}: column {name!r} is empty; EN 13001-2 rows need it")
    if not raw["unit_note"]:
        raise DataFileError(f"{where}: empty unit_note; say the units of the coefficients")
    if _SECONDARY not in raw["source"].lower():
        raise DataFileError(
            f"{where}: source must say the values come from a {_SECONDARY}, got {raw['source']!r}"
        )
    return StandardRow(
        code=code, cls=cls, slope_unit=raw["slope_unit"], speed_unit=speed_unit,
        unit_note=raw["unit_note"], source=raw["source"], line=line, path=str(path), **numbers,
    )


def _check_deflection_ranges(rows, path):
    """EN 13001-2 deflection ranges must cover [0, inf) without gap or overlap."""
    en_rows = sorted((r for r in rows if r.code == EN_13001), key=lambda r: r.deflection_min_m)
    expected_low = 0.0
    for row in en_rows:
        if not math.isclose(row.deflection_min_m, expected_low, abs_tol=1e-12):
            raise DataFileError(
                f"{path}, line {row.line}: deflection range of {row.cls} starts at "
                f"{row.deflection_min_m!r} m, expected {expected_low!r} m (gap or overlap)"
            )
        if row.deflection_max_m is None:
            expected_low = math.inf
            continue
        if row.deflection_max_m <= row.deflection_min_m:
            raise DataFileError(
                f"{path}, line {row.line}: deflection_max_m {row.deflection_max_m!r} m of "
                f"{row.cls} is not above deflection_min_m {row.deflection_min_m!r} m"
            )
        expected_low = row.deflection_max_m
    if en_rows and expected_low != math.inf:
        raise DataFileError(
            f"{path}, line {en_rows[-1].line}: no EN 13001-2 class covers deflections "
            f">= {expected_low!r} m; leave deflection_max_m empty on the most flexible class"
        )
