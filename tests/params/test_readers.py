"""Readers that refuse what they cannot trust: the header of an exported CSV (read_header), Table 1
(load_table1) and the standards table (load_standards).

First the cases once read wrongly, then property tests (hypothesis, the same draws every run):
a file cut, mutated or made of random bytes is either read to values that hold the readers'
promises (finite, in range, in their unit, as written) or refused with a DataFileError that names
the file and the line; never another exception, never a value that was not in the file.
"""
import csv
import io
import math
import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, event, given, settings, strategies as st

from crane.analysis import standards as std
from crane.figures.exports import EXPORT_UNITS, export_figure, header_line, read_header
from crane.params.errors import DataFileError
from crane.params.parameters import BEAM_FIELDS, FIELDS, RANGES, CraneParameters
from crane.params.table1 import TABLE1_CSV, load_table1

TABLE1_TEXT = Path(TABLE1_CSV).read_text(encoding="utf-8")
STANDARDS_TEXT = Path(std.STANDARDS_CSV).read_text(encoding="utf-8")
P = CraneParameters.from_table1()


def header_file(tmp_path, text, name="h.csv"):
    path = tmp_path / name
    path.write_bytes(text.encode("utf-8") if isinstance(text, str) else text)
    return path


def _line(name, value):
    """A header line as an export writes it; a number of no known unit as exports before units
    were required wrote it (``# rule = 0.7``): such files are the user's and must stay readable."""
    try:
        return header_line(name, value)
    except ValueError:
        return f"# {name} = {value!r}"


def export_text(params=None, title="lifting_T1.5s"):
    """The text of an export's CSV as the export bar writes it (header and two samples)."""
    params = P.as_dict() if params is None else params
    lines = [f"# {title}"] + [_line(n, v) for n, v in params.items()]
    return "\n".join(lines) + "\nt_s,q1_m\n0.0,0.0012976\n0.001,0.0012977\n"


# -- read_header: the cases of the report ---------------------------------------------------

@pytest.mark.parametrize("text, words", [
    ("# run\n# c1 = 18\n", "line 2: c1 needs its unit 'N/m', got no unit"),          # cut inside a value
    ("# run\n# c1 = 1890000.0 N/", "line 2: the file ends inside this header line"),  # cut inside a unit
    ("# run\n#  = 5\nt_s\n", "line 2: no parameter name ''"),                          # once a ValueError
    ("# run\n# rule = 1e999\nt_s\n", "line 2: rule must be a finite number, got '1e999'"),  # once inf
    ("# run\n# rule = nan\nt_s\n", "line 2: rule must be a finite number, got 'nan'"),      # once nan
    ("# run\n# rule = " + "9" * 401 + "\nt_s\n", "line 2: rule must be a finite number"),
    ("# run\n# m2 = 250.0 g\nt_s\n", "line 2: m2 needs its unit 'kg', got unit 'g'"),
    ("# run\n# zeta = 0.7\nt_s\n", "line 2: zeta needs its unit '-', got no unit"),      # a beam's
    ("# run\n# modes = 900 -\nt_s\n", "modes = 900 - must be a finite number between 1 and 64 -"),
    ("# run\n# m2 = -250.0 kg\nt_s\n", "m2 = -250.0 kg must be a finite number between 1 and 1e+06 kg"),
    ("# run\n# rule = 0.7\n# rule = 0.8\nt_s\n", "line 3: rule is given twice (first on line 2)"),
    ("# run\n# rule = 0.7\n", "line 3: the file ends after its header, without the time series"),
    ("# run\n# m2 = 250.0 kg\nt_s\n", "the header lacks the parameter(s) m1, m3_lifting"),
    ("# run\n# just a remark\nt_s\n", "line 2: not a '# name = value unit' line"),
    ("# run\n# rule = (1, 2)\nt_s\n", "line 2: rule must be a number, a quoted text"),
    ("", "the file is empty"),
])
def test_read_header_refuses_with_file_and_line(tmp_path, text, words):
    path = header_file(tmp_path, text)
    with pytest.raises(DataFileError) as error:
        read_header(path)
    message = str(error.value)
    assert message.startswith(str(path)) and words in message and "\n" not in message


def test_read_header_refuses_what_is_not_a_text_file(tmp_path):
    with pytest.raises(DataFileError, match="is a folder"):
        read_header(tmp_path)
    with pytest.raises(DataFileError, match="no such file"):
        read_header(tmp_path / "nowhere.csv")
    with pytest.raises(DataFileError, match="line 2: a NUL byte: a binary file"):
        read_header(header_file(tmp_path, b"# run\n# x\x00 = 1\nt\n"))
    with pytest.raises(DataFileError, match=r"line 2: not UTF-8 text \(byte 0xe9\)"):
        read_header(header_file(tmp_path, b"# run\n# x = 'caf\xe9'\nt\n"))
    if hasattr(os, "mkfifo"):  # a pipe would block a reader that opened it
        fifo = tmp_path / "pipe.csv"
        os.mkfifo(fifo)
        with pytest.raises(DataFileError, match="not a regular file"):
            read_header(fifo)


def test_read_header_reads_an_export_with_a_bom_and_crlf(tmp_path):
    text = export_text({**P.as_dict(), "variant": "paper", "rule": 0.7, "n": 3, "flag": True, "none": None})
    path = header_file(tmp_path, ("\ufeff" + text).replace("\n", "\r\n"))
    head = read_header(path)
    assert head["m2"] == (250.0, "kg") and head["variant"] == ("paper", "")
    assert read_header(header_file(tmp_path, export_text({**P.as_dict(), "modes": 8, "zeta": 0.02}), "beam.csv"))[
        "modes"] == (8, "-")
    assert head["rule"] == (0.7, "") and head["n"] == (3, "") and head["flag"] == (True, "")
    assert head["none"] == (None, "")


# -- read_header: properties -----------------------------------------------------------------

def in_range(name):
    low, high = RANGES[name]
    low = max(low, 1e-3)
    return st.floats(math.log10(low), math.log10(high)).map(lambda e: 10.0 ** e)


parameters = st.fixed_dictionaries({name: in_range(name) for name in FIELDS})
# extras: any name with a text, True, False or None; a number only under a name with a unit
# (EXPORT_UNITS: an export never writes a bare number)
extras = st.tuples(
    st.dictionaries(
        st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True).filter(
            lambda n: n not in FIELDS and n not in BEAM_FIELDS and n not in EXPORT_UNITS),
        st.one_of(st.text(max_size=20), st.booleans(), st.none()), max_size=3),
    st.dictionaries(st.sampled_from(sorted(EXPORT_UNITS)),
                    st.one_of(st.integers(-10**6, 10**6), st.floats(allow_nan=False, allow_infinity=False)),
                    max_size=3),
).map(lambda pair: {**pair[0], **pair[1]})


@settings(max_examples=150, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(values=parameters, extra=extras)
def test_an_export_reads_back_what_was_written(tmp_path, values, extra):
    """Any parameter set within the ranges, with any extra entries, comes back from the export's
    own CSV: each parameter within 5e-13 relative in its SI unit, each extra as written."""
    import pandas as pd

    frame = pd.DataFrame({"q1_m": [0.0, 1e-3]}, index=pd.Index([0.0, 1e-3], name="t_s"))
    folder = tmp_path / f"e{abs(hash((tuple(values.values()), tuple(extra)))) % 10**12}"
    (path,) = export_figure(None, folder, "case", {**values, **extra}, formats=(), frame=frame)
    head = read_header(path)
    assert list(head) == [*values, *extra]
    for name, value in values.items():
        back, unit = head[name]
        assert unit == FIELDS[name][1] and abs(back - value) <= 5e-13 * abs(value)
    for name, value in extra.items():
        back, unit = head[name]
        assert unit == EXPORT_UNITS.get(name, ""), name
        if isinstance(value, float):
            assert abs(back - value) <= 5e-13 * abs(value)
        else:
            assert back == value and type(back) is type(value)


EXPORT = export_text({**P.as_dict(), "variant": "paper"})
HEADER_END = EXPORT.index("t_s,")  # where the column line starts


def mutate(text, draw):
    """One change a file may suffer: cut, a line lost, doubled or swapped, a character changed."""
    lines = text.splitlines(keepends=True)
    kind = draw(st.sampled_from(["cut", "drop", "double", "swap", "char", "insert"]))
    event(f"mutation: {kind}")
    if kind == "cut":
        return text[:draw(st.integers(0, len(text) - 1))], kind
    k = draw(st.integers(0, len(lines) - 1))
    if kind == "drop":
        return "".join(lines[:k] + lines[k + 1:]), kind
    if kind == "double":
        return "".join(lines[:k + 1] + lines[k:]), kind
    if kind == "swap":
        j = draw(st.integers(0, len(lines) - 1))
        lines[k], lines[j] = lines[j], lines[k]
        return "".join(lines), kind
    i = draw(st.integers(0, len(text) - 1))
    c = draw(st.sampled_from(list("0123456789.-+e, =#'\"\n\t") + ["nan", "inf", "\x00", "é", "\ufeff"]))
    if kind == "char":
        return text[:i] + c + text[i + 1:], kind
    return text[:i] + c + text[i:], kind


@settings(max_examples=400, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_mutated_export_header_is_refused_or_read_true(tmp_path, data):
    """Any one change to an export: refused with file and line, or read to values that each are
    finite, within range, in their unit, and the very ones of an intact line of the file."""
    text, kind = mutate(EXPORT, data.draw)
    path = header_file(tmp_path, text)
    try:
        head = read_header(path)
    except DataFileError as error:
        assert str(error).startswith(str(path)) and "\n" not in str(error)
        event("refused")
        return
    event("read")
    if kind == "cut":
        assert len(text) > HEADER_END  # a file cut inside its header is never read short
    original = read_header(header_file(tmp_path, EXPORT, "original.csv"))
    for name, (value, unit) in head.items():
        # the one line of the file that gives it (spaces and tabs around name and value are fine)
        (line,) = [l for l in text.splitlines() if l.startswith("#") and " = " in l
                   and l[1:].split(" = ", 1)[0].strip() == name]
        written = line.split(" = ", 1)[1].strip()
        if name in FIELDS:
            low, high = RANGES[name]
            assert unit == FIELDS[name][1] and math.isfinite(value) and low <= value <= high
            number = written.split()[0]
            assert written[len(number):].strip() == unit and float(number) == value
        elif isinstance(value, float):
            assert math.isfinite(value)
        if name in original and (value, unit) != original[name]:
            event("read a changed value")  # a digit changed into another valid number: what the file says


@settings(max_examples=200, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(raw=st.binary(max_size=400))
def test_random_bytes_are_refused_or_read_never_raise_otherwise(tmp_path, raw):
    path = header_file(tmp_path, b"# t\n" + raw)
    try:
        head = read_header(path)
    except DataFileError:
        return
    for value, unit in head.values():
        assert not isinstance(value, float) or math.isfinite(value)


# -- Table 1 ---------------------------------------------------------------------------------

def table_file(tmp_path, text, name="table1.csv"):
    return header_file(tmp_path, text, name)


@pytest.mark.parametrize("change, words", [
    (lambda t: t.replace("symbol,value,unit,meaning,case", "symbol,value,unit,meaning,case,extra"),
     "line 1: unknown column(s) 'extra'"),
    (lambda t: t.replace("symbol,value,unit,meaning,case", "symbol,value,unit,unit,meaning,case"),
     "line 1: column(s) unit given twice"),
    (lambda t: t.replace("m1,75,kg", "m1,-75,kg"), "line 2: value of m1 must be > 0"),
    (lambda t: t.replace("m1,75,kg", "m1,75e9,kg"), "line 2: m1 = 7.5e+10 kg (7.5e+10 kg) is outside the model's range"),
    (lambda t: t.replace("m1,75,kg", "m_1,75,kg"), "line 2: unknown symbol 'm_1'"),
    (lambda t: t.replace("c1,18.90,kN/cm", "c1,18.90,kN"), "line 10: c1 is in N/m, not in N"),
    (lambda t: t.replace("m2,250,kg,load mass (rated capacity),\n", ""), "missing symbol(s) m2"),
    (lambda t: t + "m1,75,kg,again,\n", "line 18: m1 is given twice (first on line 2)"),
    (lambda t: t + "m3,4150,kg,for both,\n", "line 18: m3 is given both for all cases and for one"),
    (lambda t: t.replace("T,1.5,s,acceleration time,", "T,1.5,s,acceleration time"), "line 15: expected 5 fields"),
    (lambda t: t.replace("T,1.5,s,", 'T,1.5,s,"acceleration'), "not CSV"),
    (lambda t: t.replace("l,1.5,m", "l,3,m"), "l (initial rope length) must be <= H"),
])
def test_table1_refuses_with_file_and_line(tmp_path, change, words):
    path = table_file(tmp_path, change(TABLE1_TEXT))
    with pytest.raises(DataFileError) as error:
        CraneParameters.from_table1(path)
    assert str(path) in str(error.value) and words in str(error.value), str(error.value)


def test_table1_refuses_what_is_not_a_table(tmp_path):
    with pytest.raises(DataFileError, match="larger than any Table 1 data file"):
        load_table1(table_file(tmp_path, TABLE1_TEXT + "#" * 1_000_001))
    with pytest.raises(DataFileError, match="a NUL byte: a binary file"):
        load_table1(table_file(tmp_path, b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"))
    with pytest.raises(DataFileError, match="is a folder"):
        load_table1(tmp_path)
    with pytest.raises(DataFileError, match="is empty"):
        load_table1(table_file(tmp_path, "\n\n"))


def table_mutation(draw):
    lines = TABLE1_TEXT.splitlines(keepends=True)
    return mutate(TABLE1_TEXT, draw) if draw(st.booleans()) else mutate_field(lines, draw)


def mutate_field(lines, draw):
    """One field of one row replaced by a hostile or a plausible value."""
    k = draw(st.integers(1, len(lines) - 1))
    fields = next(csv.reader([lines[k]]))
    j = draw(st.integers(0, len(fields) - 1))
    fields[j] = draw(st.sampled_from(["", "nan", "inf", "-1", "0", "1e999", "1e-300", "2", "1e30", "kN", "cm",
                                      "braking", "lifting", "m3", "m1", "Q", "é", "1,5"]))
    event(f"field {j} replaced")
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerow(fields)
    return "".join(lines[:k] + [out.getvalue()] + lines[k + 1:]), "field"


@settings(max_examples=400, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_mutated_table1_is_refused_or_gives_a_valid_crane(tmp_path, data):
    """Any one change to Table 1: refused with the file (and the line where there is one), or a
    parameter set every value of which is finite, within RANGES, and written in the file."""
    text, _ = table_mutation(data.draw)
    path = table_file(tmp_path, text)
    try:
        p = CraneParameters.from_table1(path)
    except DataFileError as error:
        assert str(path) in str(error) and "\n" not in str(error)
        event("refused")
        return
    event("read" if text != TABLE1_TEXT else "unchanged")
    for name, value in p.as_dict().items():
        low, high = RANGES[name]
        assert math.isfinite(value) and low <= value <= high, name
    assert p.l <= p.H


# -- the standards table ---------------------------------------------------------------------

def rows_of(text):
    return list(csv.reader(io.StringIO(text)))


def write_rows(tmp_path, rows, name="standards.csv"):
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows(rows)
    return header_file(tmp_path, out.getvalue(), name)


@pytest.mark.parametrize("column, value, words", [
    ("slope", "-0.1", "slope = -0.1 s/m (-0.1 s/m) must be between 0 and 2 s/m"),  # once gave 0.965
    ("intercept", "0.9", "intercept = 0.9 is a dynamic factor and must be between 1 and 3"),
    ("factor_min", "0.95", "factor_min = 0.95 is a dynamic factor"),
    ("intercept_hd3_hd5", "0.5", "intercept_hd3_hd5 = 0.5 is a dynamic factor"),
    ("slope", "5", "must be between 0 and 2 s/m"),
    ("deflection_min_m", "-1", "deflection_min_m = -1.0 m must be between 0 and 10 m"),
])
def test_standards_refuse_a_factor_below_1_and_a_negative_slope(tmp_path, column, value, words):
    rows = rows_of(STANDARDS_TEXT)
    rows[1][rows[0].index(column)] = value
    path = write_rows(tmp_path, rows)
    with pytest.raises(DataFileError) as error:
        std.load_standards(path)
    assert f"{path}, line 2: " in str(error.value) and words in str(error.value), str(error.value)


def test_standards_refuse_structure_errors(tmp_path):
    rows = rows_of(STANDARDS_TEXT)
    with pytest.raises(DataFileError, match="unknown column"):
        std.load_standards(write_rows(tmp_path, [rows[0] + ["note"]] + [r + [""] for r in rows[1:]]))
    with pytest.raises(DataFileError, match="given twice; keep one of each"):
        std.load_standards(write_rows(tmp_path, [rows[0] + ["code"]] + [r + [r[0]] for r in rows[1:]]))
    with pytest.raises(DataFileError, match="no row for CMAA 70"):
        std.load_standards(write_rows(tmp_path, [r for r in rows if r[0] != "CMAA 70"]))
    with pytest.raises(DataFileError, match=r"not UTF-8 text \(byte 0xe9\)"):
        std.load_standards(header_file(tmp_path, STANDARDS_TEXT.encode() + b"\xe9\n"))
    with pytest.raises(DataFileError, match="is a folder"):
        std.load_standards(tmp_path)


NUMBER_COLUMNS = ["intercept", "slope", "speed_cap", "factor_min", "factor_max", "intercept_hd3_hd5",
                  "deflection_min_m", "deflection_max_m"]


@settings(max_examples=300, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_changed_standards_table_is_refused_or_every_factor_is_at_least_1(tmp_path, data):
    """Any number of the table changed to any value (or the file mutated as a text): refused with
    file and line, or a table whose every factor, at every speed from 0 to 5 m/s, is finite and >= 1
    and does not fall as the speed rises."""
    rows = rows_of(STANDARDS_TEXT)
    if data.draw(st.booleans()):
        for _ in range(data.draw(st.integers(1, 3))):
            k = data.draw(st.integers(1, len(rows) - 1))
            column = data.draw(st.sampled_from(NUMBER_COLUMNS))
            rows[k][rows[0].index(column)] = data.draw(st.one_of(
                st.floats(-2, 4).map(lambda v: f"{v:.3g}"), st.sampled_from(["", "nan", "-0", "1e999"])))
        path = write_rows(tmp_path, rows)
    else:
        text, _ = mutate(STANDARDS_TEXT, data.draw)
        path = header_file(tmp_path, text, "standards.csv")
    try:
        table = std.load_standards(path)
    except DataFileError as error:
        assert str(path) in str(error) and "\n" not in str(error)
        event("refused")
        return
    event("read")
    speeds = np.linspace(0.0, std.MAX_SPEED, 11)
    for drive_class, creep in (("HD1", None), ("HD3", 0.0), ("HD5", None)):
        values = np.array([std.dynamic_factors(v, drive_class, creep, rows=table)["factor"].to_numpy()
                           for v in speeds])
        assert np.all(np.isfinite(values)) and np.all(values >= 1.0)
        assert np.all(np.diff(values, axis=0) >= -1e-12)
