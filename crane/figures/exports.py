"""Exports: file names, the figures and CSVs of the export bar, the CSV header and its reader.

Every file is written whole or not at all (:mod:`crane.params.files`): nothing a user made is
overwritten, and a kill or a full disk never leaves a part of a file under its name."""
import ast
import math
from pathlib import Path
import re

from crane.params.errors import CraneInputError, DataFileError, check_choice
from crane.params.files import check_regular_file, decode_text, target_path, write_new, write_unique
from crane.params.parameters import BEAM_FIELDS, FIELDS, RANGES


def safe_path(path, *, overwrite=False, option="path"):
    """Return ``Path(path)`` if a file may be written there, else raise CraneInputError
    (:func:`crane.params.files.target_path`; the file is written by :func:`write_file`)."""
    return target_path(path, overwrite=overwrite, option=option)


def write_file(path, write, *, overwrite=False, binary=False, option="path"):
    """Write a file whole or not at all (:func:`crane.params.files.write_new`); returns its Path."""
    return write_new(path, write, overwrite=overwrite, binary=binary, option=option)


def unique_path(folder, stem, suffix):
    """``folder/stem.suffix``, or ``stem-2.suffix``, ``stem-3`` ... if taken (for display; the
    export itself takes its name as it is written, :func:`crane.params.files.write_unique`)."""
    folder = Path(folder)
    candidate = folder / f"{stem}{suffix}"
    n = 2
    while candidate.exists():
        candidate = folder / f"{stem}-{n}{suffix}"
        n += 1
    return candidate


def parameter_stem(case, **values):
    """File stem carrying the case and the parameter values, each as ``name-valueunit``, e.g.
    ``lifting_T-1.5s_rope_length-1.5m`` or ``decay_zeta-0.05_m1-75kg``.

    The ``-`` between a name and its value keeps a name that ends in a digit apart from the
    value (``m1-75kg`` is m1 = 75 kg; without it ``m175kg`` reads as 175 kg). A negative value
    shows as ``name--1.5m``. Names written before (``m175kg``) stay as they are: no file is
    renamed, and the readers read a file's header, not its name.

    Examples
    --------
    >>> parameter_stem("lifting", T=(1.5, "s"), rope_length=(1.5, "m"))
    'lifting_T-1.5s_rope_length-1.5m'
    >>> parameter_stem("decay", zeta=(0.05, ""), m1=(75, "kg"))
    'decay_zeta-0.05_m1-75kg'
    """
    parts = [case]
    for name, (value, unit) in values.items():
        parts.append(f"{name}-{value:g}{unit}")
    stem = "_".join(parts)
    return re.sub(r"[^A-Za-z0-9_.+-]", "-", stem.replace("/", "p"))


#: Significant digits of a number in a CSV header: enough to read it back
#: within 5e-13 relative, few enough to drop float noise (300.00000000000006).
HEADER_DIGITS = 13


def header_value(value):
    """Text of a parameter value in a CSV header line.

    A real number is rounded to :data:`HEADER_DIGITS` significant digits and
    written in Python's shortest form that reads back to the rounded float
    (``300.00000000000006`` -> ``300.0``, ``0.30000000000000004`` -> ``0.3``);
    ``float(text)`` is within 5e-13 relative of the value. Anything else
    (a string, None, a bool) is written with ``repr``.

    Examples
    --------
    >>> header_value(300.00000000000006), header_value(2530), header_value("paper")
    ('300.0', '2530', "'paper'")
    """
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return repr(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    return repr(float(f"{float(value):.{HEADER_DIGITS}g}"))


#: SI units of the quantities the explorers export besides the parameter set (``FIELDS``) and a
#: beam's (``BEAM_FIELDS``): every number in a CSV header carries its unit ("-": dimensionless).
EXPORT_UNITS = {
    "x0": "m",                 # initial deflection of the free decay (notebook 03)
    "delta_measured": "-",     # logarithmic decrement measured on the decay
    "b1_eq4": "N s/m",         # b1 from delta by eq. (4)
    "b1_exact": "N s/m",       # b1 from delta, exact for a damped oscillator
    "J_d": "kg",               # drive inertia reduced to the rope, eq. (8)
    "J_k": "kg",               # brake inertia reduced to the rope, eq. (9)
    "E_Pa": "Pa",              # Young's modulus of the girder
    "I_m4": "m^4",             # second moment of area of the girder
    "L_m": "m",                # span
    "d_m": "m",                # rope diameter
    "E_u_kappa_Pa": "Pa",      # the rope's modulus times fill factor
    "v_h": "m/s",              # hoisting speed of the drive class
    "points": "-",             # grid points per axis of a sweep map
}


def header_line(name, value):
    """``# name = value unit``: the SI unit of a parameter field from
    :data:`crane.params.parameters.FIELDS`, of a beam's from ``BEAM_FIELDS``, or of
    :data:`EXPORT_UNITS`; a text, True, False or None has none.

    Raises
    ------
    ValueError
        A number whose name has no unit in these tables (an export must not write a bare number).
    """
    import numbers

    value_text = header_value(value)
    if isinstance(value, bool) or value is None or not isinstance(value, numbers.Real):
        return f"# {name} = {value_text}"
    known = FIELDS.get(name) or BEAM_FIELDS.get(name)
    unit = known[1] if known else EXPORT_UNITS.get(name)
    if not unit:
        raise ValueError(f"export header: {name} = {value_text} has no unit; add it to "
                         "crane.figures.exports.EXPORT_UNITS")
    return f"# {name} = {value_text} {unit}"


#: Most ``#`` lines a header may have, and the longest line [characters]: an export has one per
#: parameter (17) and a title.
MAX_HEADER_LINES = 500
MAX_HEADER_LINE = 10_000
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def read_header(path):
    """The ``# name = value [unit]`` lines of an exported CSV as {name: (value, unit)}.

    A number with a unit comes back as float (an integer written without a point,
    ``# points = 8 -``, as int), one without as it was written (int, float), a quoted string
    as the string, ``True``/``False``/``None`` as themselves; ``unit`` is "" where none was
    written. The first line may be the title (``# text``, no ``=``): it is skipped.

    Only what can be trusted is read; anything else raises
    :class:`crane.params.errors.DataFileError` naming the file, the line and what to change:

    - the file: a regular file (not a folder, pipe or device), UTF-8 text (a byte-order mark is
      fine), no NUL byte (not an image or a spreadsheet);
    - the structure: after the title, every ``#`` line is ``# name = value [unit]`` with a name
      of letters, digits and ``_``; no name twice; at most :data:`MAX_HEADER_LINES` lines of
      :data:`MAX_HEADER_LINE` characters; the header ends with a complete line and the time
      series' column line follows (a file cut inside the header is refused, not read short);
      when a parameter of :data:`crane.params.parameters.FIELDS` is there, all are;
    - each value: finite (``nan``, ``inf``, ``1e999`` refused); a parameter of ``FIELDS`` or of
      a beam (``BEAM_FIELDS``) in its SI unit exactly (``# c1 = 18`` with the unit missing is
      refused: a cut line) and within :data:`crane.params.parameters.RANGES` (a beam's integer,
      ``modes``, comes back as an int).
    """
    path = check_regular_file(path, max_bytes=None, what="exported CSV")
    out, first_line = {}, {}
    try:
        handle = open(path, "rb")
    except OSError as exc:
        raise DataFileError(f"{path}: cannot read the exported CSV ({exc.strerror or exc})") from None
    with handle:
        number = 0
        while True:
            raw = handle.readline(MAX_HEADER_LINE + 2)
            number += 1
            where = f"{path}, line {number}"
            if not raw:
                if number == 1:
                    raise DataFileError(f"{path}: the file is empty; export it again")
                raise DataFileError(f"{where}: the file ends after its header, without the time series: "
                                    "it is cut; export it again")
            if not raw.startswith(b"#") and not (number == 1 and raw.startswith(b"\xef\xbb\xbf#")):
                decode_text(raw, path, number)  # the column line: text too
                break
            if number > MAX_HEADER_LINES:
                raise DataFileError(f"{where}: more than {MAX_HEADER_LINES} header lines; not an export "
                                    "of the workbook")
            if len(raw) > MAX_HEADER_LINE:
                raise DataFileError(f"{where}: a header line longer than {MAX_HEADER_LINE} characters; "
                                    "not an export of the workbook")
            line = decode_text(raw, path, number)
            if not line.endswith("\n"):
                raise DataFileError(f"{where}: the file ends inside this header line: it is cut; export it again")
            line = line.rstrip("\r\n")
            if number == 1 and " = " not in line:
                continue  # the title
            if " = " not in line:
                raise DataFileError(f"{where}: not a '# name = value unit' line: {line[:60]!r}")
            name, text = line[1:].split(" = ", 1)
            name, text = name.strip(), text.strip()
            if not _NAME.match(name):
                raise DataFileError(f"{where}: {'no' if not name else 'a bad'} parameter name {name!r} before "
                                    "' = '; write it as '# name = value unit'")
            if name in out:
                raise DataFileError(f"{where}: {name} is given twice (first on line {first_line[name]}); "
                                    "keep one line per parameter")
            out[name] = _header_value(name, text, where)
            first_line[name] = number
    present = [n for n in FIELDS if n in out]
    if present:
        missing = [n for n in FIELDS if n not in out]
        if missing:
            raise DataFileError(f"{path}: the header lacks the parameter(s) {', '.join(missing)}; "
                                "it is incomplete (export it again)")
    return out


def _short(text, n=40):
    """``repr`` of a text for a message, at most about ``n`` characters."""
    return repr(text if len(text) <= n else text[:n] + "...")


def _header_value(name, text, where):
    """(value, unit) of one header line, checked (see :func:`read_header`)."""
    known = FIELDS.get(name) or BEAM_FIELDS.get(name)
    if known:
        unit = known[1]
        number, _, written_unit = text.partition(" ")
        written_unit = written_unit.strip()
        if written_unit != unit:
            got = f"unit {written_unit!r}" if written_unit else "no unit"
            raise DataFileError(f"{where}: {name} needs its unit {unit!r}, got {got} in {_short(text)}; "
                                f"write it as '# {name} = VALUE {unit}' (a line cut short?)")
        try:
            value = int(number) if name not in FIELDS and re.fullmatch(r"[-+]?\d{1,18}", number) else float(number)
        except ValueError:
            raise DataFileError(f"{where}: {name} is not a number: {_short(number)}") from None
        low, high = RANGES[name]
        if not math.isfinite(value) or not low <= value <= high:
            raise DataFileError(f"{where}: {name} = {number} {unit} must be a finite number between "
                                f"{low:g} and {high:g} {unit}")
        return value, unit
    try:
        value = ast.literal_eval(text)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        value = None
    else:
        if isinstance(value, bool) or value is None or isinstance(value, str):
            return value, ""
        if isinstance(value, (int, float)) and abs(value) <= 1.7976931348623157e308 and math.isfinite(value):
            return value, ""
        if isinstance(value, (int, float)):
            raise DataFileError(f"{where}: {name} must be a finite number, got {_short(text)}")
        raise DataFileError(f"{where}: {name} must be a number, a quoted text, True, False or None, got {_short(text)}")
    number, _, unit = text.partition(" ")
    unit = unit.strip()
    try:
        value = int(number) if re.fullmatch(r"[-+]?\d{1,18}", number) else float(number)
    except ValueError:
        raise DataFileError(f"{where}: {name} must be a number (with a unit), a quoted text, True, False or "
                            f"None, got {_short(text)}") from None
    if not math.isfinite(value):
        raise DataFileError(f"{where}: {name} must be a finite number, got {_short(text)}")
    if not unit or not unit.isprintable():
        raise DataFileError(f"{where}: {name}: a bad unit in {_short(text)}")
    return value, unit


#: Formats an export button writes, with the savefig options of each.
FIGURE_FORMATS = {"png": {"dpi": 300}, "pdf": {}, "svg": {}}


def figure_metadata(fmt, title, parameters):
    """savefig metadata carrying the parameters, in the keys each format supports."""
    import json

    text = json.dumps(parameters, sort_keys=True)
    if fmt == "png":
        return {"Title": title, "Description": text, "Software": "crane-dynamics"}
    if fmt == "pdf":
        return {"Title": title, "Subject": text, "Creator": "crane-dynamics"}
    check_choice("figure format", fmt, FIGURE_FORMATS)
    return {"Title": title, "Description": text, "Creator": "crane-dynamics"}  # svg


def export_figure(fig, folder, stem, parameters, formats=("png", "pdf", "svg"), frame=None, title=None):
    """Write a figure (and optionally its time series as CSV) without overwriting.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    folder : str or Path
        Created if missing.
    stem : str
        File name stem, e.g. from :func:`parameter_stem`; an existing name
        gets ``-2``, ``-3`` ... appended.
    parameters : dict
        The SI parameter set (stored in each file's metadata and the CSV header).
    formats : sequence of {"png", "pdf", "svg"}
    frame : pandas.DataFrame, optional
        Time series written as CSV after a ``# title`` line and one
        ``# name = value unit`` line per parameter (:func:`header_line`: 13
        significant digits, SI unit of :data:`crane.params.parameters.FIELDS`, e.g.
        ``# m2 = 300.0 kg``); ``pandas.read_csv(path, comment="#")`` reads
        the series back, :func:`read_header` the parameters.

    Returns
    -------
    list of Path
        The files written.
    """
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CraneInputError(f"export: cannot make the folder {folder}: {exc.strerror or exc}; "
                              "choose another folder (CRANE_EXPORT_DIR)") from None
    title = title or stem
    for fmt in formats:
        check_choice("figure format", fmt, FIGURE_FORMATS)
    written = []
    for fmt in formats:
        def save(handle, fmt=fmt):
            fig.savefig(handle, format=fmt, metadata=figure_metadata(fmt, title, parameters),
                        bbox_inches="tight", **FIGURE_FORMATS[fmt])
        written.append(write_unique(folder, stem, f".{fmt}", save, binary=True))
    if frame is not None:
        def save_csv(handle):
            handle.write(f"# {title}\n")
            for name, value in parameters.items():
                handle.write(header_line(name, value) + "\n")
            frame.to_csv(handle)
        written.append(write_unique(folder, stem, ".csv", save_csv))
    return written
