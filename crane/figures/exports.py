"""Exports: file names, the figures and CSVs of the export bar, the CSV header and its reader.

Every file is written whole or not at all (:mod:`crane.params.files`): nothing a user made is
overwritten, and a kill or a full disk never leaves a part of a file under its name."""
from pathlib import Path
import re

from crane.params.errors import CraneInputError
from crane.params.files import target_path, write_new, write_unique
from crane.params.parameters import FIELDS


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
    """File stem carrying the case and the parameter values, e.g.
    ``lifting_T1.5s_l1.5m_m2-250kg``.

    Examples
    --------
    >>> parameter_stem("lifting", T=(1.5, "s"), rope_length=(1.5, "m"))
    'lifting_T1.5s_rope_length1.5m'
    """
    parts = [case]
    for name, (value, unit) in values.items():
        parts.append(f"{name}{value:g}{unit}")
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


def header_line(name, value):
    """``# name = value unit``: the unit of a parameter field from
    :data:`crane.params.parameters.FIELDS` (none for other names)."""
    unit = FIELDS[name][1] if name in FIELDS and not isinstance(value, str) else ""
    return f"# {name} = {header_value(value)}" + (f" {unit}" if unit else "")


def read_header(path):
    """The ``# name = value [unit]`` lines of an exported CSV as {name: (value, unit)}.

    A number with a unit comes back as float, one without as it was
    written (int, float), a quoted string as the string; ``unit`` is ""
    where none was written; anything else as the text. The title line is
    skipped.
    """
    import ast

    out = {}
    with open(path, encoding="utf-8") as handle:
        for line in handle:
            if not line.startswith("#"):
                break
            if " = " not in line:
                continue
            name, text = line[1:].strip().split(" = ", 1)
            try:
                out[name] = (ast.literal_eval(text), "")
                continue
            except (ValueError, SyntaxError):
                pass
            number, _, unit = text.partition(" ")
            try:
                out[name] = (float(number), unit)
            except ValueError:
                out[name] = (text, "")
    return out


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
    if fmt == "svg":
        return {"Title": title, "Description": text, "Creator": "crane-dynamics"}
    raise CraneInputError(f"unknown figure format {fmt!r}; valid: {', '.join(FIGURE_FORMATS)}")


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
        if fmt not in FIGURE_FORMATS:
            raise CraneInputError(f"unknown figure format {fmt!r}; valid: {', '.join(FIGURE_FORMATS)}")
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
