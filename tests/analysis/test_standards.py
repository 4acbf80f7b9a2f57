"""Tests of crane.analysis.standards (hoisting dynamic factors) and its command line glue."""
import csv
import dataclasses
import doctest
import io
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import crane.analysis.standards as std
from crane.cli.standards import main
from crane.params.errors import CraneInputError, DataFileError

ROWS = std.load_standards()


# ------------------------------------------------------------------ data file


def test_data_file_is_found_relative_to_the_package():
    expected = Path(std.__file__).resolve().parent.parent / "data" / "standards.csv"
    assert std.STANDARDS_CSV == expected
    assert expected.is_file()


def test_table_has_one_row_per_code_and_class():
    keys = [(r.code, r.cls) for r in ROWS]
    assert keys == [
        ("EN 13001-2", "HC1"), ("EN 13001-2", "HC2"), ("EN 13001-2", "HC3"), ("EN 13001-2", "HC4"),
        ("FEM 1.001", "bridge"), ("FEM 1.001", "jib"), ("CMAA 70", "A-F"),
        ("DIN 15018-1", "H1"), ("DIN 15018-1", "H2"), ("DIN 15018-1", "H3"), ("DIN 15018-1", "H4"),
    ]


def test_every_source_says_secondary_transcription_and_units_are_explicit():
    for row in ROWS:
        assert "secondary transcription" in row.source
        assert row.unit_note
        assert row.slope_unit == std.SLOPE_UNITS[row.speed_unit]


def _original_records():
    with std.STANDARDS_CSV.open(encoding="utf-8", newline="") as handle:
        return list(csv.reader(handle))


def _write(path, records):
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerows(records)
    path.write_text(buffer.getvalue(), encoding="utf-8")
    return path


def test_a_clean_copy_loads(tmp_path):
    rows = std.load_standards(_write(tmp_path / "good.csv", _original_records()))
    assert [dataclasses.replace(r, path="", line=0) for r in rows] == [
        dataclasses.replace(r, path="", line=0) for r in ROWS]


def test_missing_column_names_file_line_and_column(tmp_path):
    records = _original_records()
    drop = records[0].index("slope")
    bad = _write(tmp_path / "no_slope.csv", [r[:drop] + r[drop + 1:] for r in records])
    with pytest.raises(DataFileError, match=r"no_slope\.csv, line 1: missing column\(s\) slope"):
        std.load_standards(bad)


def test_non_number_names_file_line_and_column(tmp_path):
    records = _original_records()
    records[2][records[0].index("slope")] = "0,34"  # decimal comma: a typical slip
    bad = _write(tmp_path / "comma.csv", records)
    with pytest.raises(DataFileError, match=r"comma\.csv, line 3: column 'slope' is not a number: '0,34'"):
        std.load_standards(bad)


def test_data_file_error_is_a_value_error(tmp_path):
    records = _original_records()
    records[5][records[0].index("intercept")] = "nan"
    with pytest.raises(ValueError, match=r"line 6: column 'intercept' must be finite"):
        std.load_standards(_write(tmp_path / "nan.csv", records))


@pytest.mark.parametrize(
    "column, value, message",
    [
        ("source", "FEM 1.001 booklet 2", r"line 6: source must say the values come from a secondary transcription"),
        ("speed_unit", "km/h", r"line 6: unknown speed_unit 'km/h'"),
        ("code", "ISO 8686", r"line 6: unknown code 'ISO 8686'"),
        ("unit_note", "", r"line 6: empty unit_note"),
        ("speed_cap", "-1", r"line 6: speed_cap must be > 0"),
    ],
)
def test_bad_values_name_the_line(tmp_path, column, value, message):
    records = _original_records()
    records[5][records[0].index(column)] = value  # line 6: FEM bridge
    with pytest.raises(DataFileError, match=message):
        std.load_standards(_write(tmp_path / "bad.csv", records))


def test_wrong_slope_unit_is_caught(tmp_path):
    records = _original_records()
    records[8][records[0].index("slope_unit")] = "s/m"  # line 9: DIN H1, speed in m/min
    with pytest.raises(DataFileError, match=r"line 9: slope_unit 's/m' does not go with speed_unit 'm/min'"):
        std.load_standards(_write(tmp_path / "unit.csv", records))


def test_duplicate_row_and_wrong_field_count(tmp_path):
    records = _original_records()
    with pytest.raises(DataFileError, match=r"line 13: DIN 15018-1 H4 is given twice \(first on line 12\)"):
        std.load_standards(_write(tmp_path / "dup.csv", records + [records[-1]]))
    with pytest.raises(DataFileError, match=r"line 12: expected 14 fields, got 13"):
        std.load_standards(_write(tmp_path / "short.csv", records[:-1] + [records[-1][:-1]]))


def test_gap_in_deflection_ranges_is_caught(tmp_path):
    records = _original_records()
    records[3][records[0].index("deflection_min_m")] = "0.2"  # HC3 from 0.2 m: gap 0.15..0.2
    with pytest.raises(DataFileError, match=r"line 4: deflection range of HC3 starts at 0.2 m, expected 0.15 m"):
        std.load_standards(_write(tmp_path / "gap.csv", records))


def test_missing_file_names_the_file(tmp_path):
    with pytest.raises(DataFileError, match=r"nowhere\.csv: cannot read the data file"):
        std.load_standards(tmp_path / "nowhere.csv")


# ------------------------------------------------------------------ EN 13001-2


@pytest.mark.parametrize(
    "cls, expected",
    [("HC1", 1.05 + 0.17 * 0.14), ("HC2", 1.1476), ("HC3", 1.15 + 0.51 * 0.14), ("HC4", 1.20 + 0.68 * 0.14)],
)
def test_en_phi2_hd1_at_paper_speed(cls, expected):
    assert std.en13001_phi2(0.14, cls) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("cls", ["HC1", "HC2", "HC3", "HC4"])
def test_en_hd3_and_hd5_use_phi2_min_1_05(cls):
    assert std.en13001_phi2(0.5, cls, "HD5") == pytest.approx(1.05, abs=1e-15)
    assert std.en13001_phi2(0.5, cls, "HD3", creep_speed=0.0) == pytest.approx(1.05, abs=1e-15)
    beta2 = {"HC1": 0.17, "HC2": 0.34, "HC3": 0.51, "HC4": 0.68}[cls]
    assert std.en13001_phi2(0.5, cls, "HD3", creep_speed=0.1) == pytest.approx(1.05 + beta2 * 0.1)


def test_en_hd2_uses_creep_speed_and_phi2_min_of_the_class():
    assert std.en13001_phi2(0.5, "HC3", "HD2", creep_speed=0.1) == pytest.approx(1.15 + 0.51 * 0.1)


def test_en_hd4_uses_half_the_maximum_speed():
    assert std.en13001_phi2(0.14, "HC2", "hd4") == pytest.approx(1.10 + 0.34 * 0.07)


@pytest.mark.parametrize(
    "drive_class, creep, expected",
    [("HD1", None, 0.4), ("HD2", 0.1, 0.1), ("HD3", 0.1, 0.1), ("HD4", None, 0.2), ("HD5", None, 0.0)],
)
def test_characteristic_hoisting_speed(drive_class, creep, expected):
    assert std.characteristic_hoisting_speed(0.4, drive_class, creep) == pytest.approx(expected)


@pytest.mark.parametrize("drive_class", ["HD2", "HD3"])
def test_creep_speed_is_required_only_where_needed(drive_class):
    with pytest.raises(CraneInputError, match=rf"creep_speed is required for EN 13001-2 drive class {drive_class}"):
        std.en13001_phi2(0.14, "HC2", drive_class)
    std.en13001_phi2(0.14, "HC2", "HD1")  # no creep speed needed


def test_creep_speed_above_maximum_speed_is_refused():
    with pytest.raises(CraneInputError, match=r"creep_speed must not exceed .* 0.2 m/s > speed 0.14 m/s"):
        std.en13001_phi2(0.14, "HC2", "HD2", creep_speed=0.2)
    with pytest.raises(CraneInputError, match=r"creep_speed must be a finite number between 0 and 5 m/s, got -0.1 m/s"):
        std.en13001_phi2(0.14, "HC2", "HD2", creep_speed=-0.1)


@pytest.mark.parametrize(
    "delta, expected",
    [(0.0, "HC4"), (0.149, "HC4"), (0.15, "HC3"), (0.299, "HC3"), (0.3, "HC2"),
     (0.799, "HC2"), (0.8, "HC1"), (100.0, "HC1")],
)
def test_hoisting_class_from_deflection(delta, expected):
    assert std.hoisting_class_from_deflection(delta) == expected


def test_hoisting_class_from_deflection_array_and_bad_input():
    classes = std.hoisting_class_from_deflection(np.array([0.05, 0.2, 0.5, 1.0]))
    assert list(classes) == ["HC4", "HC3", "HC2", "HC1"]
    with pytest.raises(CraneInputError, match=r"^deflection must be a finite number >= 0 m, got -0.1 m$"):
        std.hoisting_class_from_deflection(-0.1)


# ------------------------------------------------------------------ FEM 1.001


@pytest.mark.parametrize(
    "speed, crane_type, expected",
    [(0.14, "bridge", 1.15), (0.25, "bridge", 1.15), (0.3, "bridge", 1.18), (0.5, "bridge", 1.3),
     (1.0, "bridge", 1.6), (2.0, "bridge", 1.6), (0.14, "jib", 1.15), (0.8, "jib", 1.24), (2.0, "jib", 1.3)],
)
def test_fem_psi(speed, crane_type, expected):
    assert std.fem1001_psi(speed, crane_type) == pytest.approx(expected, rel=1e-12)


def test_fem_floor_is_what_gives_1_15_at_paper_speed():
    raw = 1 + 0.6 * 0.14
    assert raw == pytest.approx(1.084)
    assert std.fem1001_psi(0.14) == max(1.15, raw)


# ------------------------------------------------------------------ CMAA 70


def test_cmaa_unit_conversion_is_exact():
    assert std.M_S_PER_FT_MIN == pytest.approx(0.3048 / 60, rel=1e-15)
    assert 0.14 / std.M_S_PER_FT_MIN == pytest.approx(27.559055, rel=1e-7)


@pytest.mark.parametrize(
    "speed, expected",
    [(0.14, 1.15), (30 * 0.00508, 1.15), (0.3, 1 + 0.005 * 0.3 / 0.00508), (100 * 0.00508, 1.5), (0.6, 1.5),
     (5.0, 1.5)],
)
def test_cmaa_factor(speed, expected):
    assert std.cmaa70_factor(speed) == pytest.approx(expected, rel=1e-12)


def test_cmaa_hoist_load_factor_is_clipped():
    assert 0.005 * 0.14 / 0.00508 == pytest.approx(0.1378, abs=1e-4)  # below the minimum
    assert std.cmaa70_hoist_load_factor(0.14) == pytest.approx(0.15)
    assert 0.005 * 0.6 / 0.00508 == pytest.approx(0.5906, abs=1e-4)  # above the maximum
    assert std.cmaa70_hoist_load_factor(0.6) == pytest.approx(0.5)


@pytest.mark.parametrize("service_class", [None, "", "A-F", "a", "D", "F"])
def test_cmaa_is_the_same_for_every_service_class(service_class):
    assert std.cmaa70_factor(0.3, service_class) == std.cmaa70_factor(0.3)


# ------------------------------------------------------------------ DIN 15018-1


@pytest.mark.parametrize(
    "cls, a, b", [("H1", 1.1, 0.0022), ("H2", 1.2, 0.0044), ("H3", 1.3, 0.0066), ("H4", 1.4, 0.0088)]
)
def test_din_psi_in_m_per_min(cls, a, b):
    assert std.din15018_psi(0.14, cls) == pytest.approx(a + b * 8.4, rel=1e-12)
    assert std.din15018_psi(1.5, cls) == pytest.approx(a + b * 90, rel=1e-12)


def test_din_h2_at_paper_speed():
    assert std.din15018_psi(0.14, "H2") == pytest.approx(1.23696, rel=1e-12)


def test_din_has_no_cap_unless_asked():
    assert std.din15018_psi(3.0, "H1") == pytest.approx(1.1 + 0.0022 * 180)
    assert std.din15018_psi(3.0, "H1", speed_cap=90) == pytest.approx(1.1 + 0.0022 * 90)
    with pytest.raises(CraneInputError, match=r"speed_cap must be a finite number > 0 m/min"):
        std.din15018_psi(3.0, "H1", speed_cap=0)


# ------------------------------------------------------------------ all codes


ALL_CASES = [(r.code, r.cls, {}) for r in ROWS if r.code != std.EN_13001] + [
    (std.EN_13001, cls, {"drive_class": hd, "creep_speed": 0.05})
    for cls in ("HC1", "HC2", "HC3", "HC4") for hd in std.DRIVE_CLASSES
]


@pytest.mark.parametrize("code, cls, options", ALL_CASES)
def test_factors_do_not_decrease_with_speed_and_stay_above_one(code, cls, options):
    speeds = np.linspace(0.05, 3.0, 300)  # creep 0.05 m/s stays below every speed
    values = std.factor(code, cls, speeds, **options)
    assert values.shape == speeds.shape
    assert np.all(np.diff(values) >= -1e-15)
    assert np.all(values >= 1.0)


def test_factor_dispatches_by_name_and_alias():
    assert std.factor("EN 13001-2", "HC2", 0.14) == std.en13001_phi2(0.14, "HC2")
    assert std.factor("en13001", "hc2", 0.14, drive_class="HD4") == std.en13001_phi2(0.14, "HC2", "HD4")
    assert std.factor("FEM", "bridge", 2.0) == pytest.approx(1.6)
    assert std.factor("cmaa", None, 0.6) == pytest.approx(1.5)
    assert std.factor("DIN 15018", "H2", 0.14) == pytest.approx(1.23696)
    with pytest.raises(TypeError):
        std.factor("FEM", "bridge", 0.14, drive_class="HD1")


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: std.en13001_phi2(-1.0, "HC2"), "speed must be a finite number between 0 and 5 m/s, got -1.0 m/s"),
        (lambda: std.fem1001_psi(float("nan")), "speed must be a finite number between 0 and 5 m/s, got nan m/s"),
        (lambda: std.cmaa70_factor(float("inf")), "speed must be a finite number between 0 and 5 m/s, got inf m/s"),
        (lambda: std.din15018_psi([0.1, -2.0], "H1"), "speed must be a finite number between 0 and 5 m/s, got -2.0 m/s"),
        (lambda: std.fem1001_psi("fast"), "speed must be a finite number between 0 and 5 m/s, got 'fast'"),
        (lambda: std.en13001_phi2(0.14, "HC7"), "unknown EN 13001-2 hoisting class 'HC7'; valid: HC1, HC2, HC3, HC4"),
        (lambda: std.din15018_psi(0.14, "H5"), "unknown DIN 15018-1 hoisting class 'H5'; valid: H1, H2, H3, H4"),
        (lambda: std.fem1001_psi(0.14, "tower"), "unknown FEM 1.001 crane type 'tower'; valid: bridge, jib"),
        (lambda: std.cmaa70_factor(0.14, "G"), "unknown CMAA 70 service class 'G'; valid: A-F"),
        (lambda: std.en13001_phi2(0.14, "HC2", "HD9"),
         "unknown EN 13001-2 drive class 'HD9'; valid: HD1, HD2, HD3, HD4, HD5"),
        (lambda: std.factor("ISO 8686", "HC2", 0.14),
         "unknown code 'ISO 8686'; valid: EN 13001-2, FEM 1.001, CMAA 70, DIN 15018-1"),
    ],
)
def test_bad_input_says_parameter_value_unit_and_what_is_allowed(call, message):
    with pytest.raises(ValueError) as caught:
        call()
    assert isinstance(caught.value, CraneInputError)
    assert str(caught.value) == message


def test_scalar_in_scalar_out_array_in_array_out():
    assert np.ndim(std.fem1001_psi(0.5)) == 0
    assert isinstance(std.fem1001_psi(0.5), np.floating)
    out = std.en13001_phi2(np.array([[0.1, 0.2], [0.3, 0.4]]), "HC1")
    assert out.shape == (2, 2)
    assert out[1, 1] == pytest.approx(1.05 + 0.17 * 0.4)


def test_dynamic_factors_table():
    table = std.dynamic_factors(0.14)
    assert list(table.columns) == ["code", "class", "factor", "formula", "source"]
    assert len(table) == len(ROWS) == 11
    got = dict(zip(zip(table["code"], table["class"]), table["factor"]))
    assert got[("EN 13001-2", "HC2")] == pytest.approx(1.1476)
    assert got[("FEM 1.001", "bridge")] == pytest.approx(1.15)
    assert got[("CMAA 70", "A-F")] == pytest.approx(1.15)
    assert got[("DIN 15018-1", "H2")] == pytest.approx(1.23696)
    assert table["source"].str.contains("secondary transcription").all()
    assert "27.56 ft/min" in table.loc[table["code"] == "CMAA 70", "formula"].item()
    assert "8.40 m/min" in table.loc[table["class"] == "H2", "formula"].item()


def test_dynamic_factors_drive_class_and_bad_input():
    table = std.dynamic_factors(0.14, drive_class="HD5")
    en = table[table["code"] == "EN 13001-2"]
    assert np.allclose(en["factor"], 1.05)
    with pytest.raises(CraneInputError, match="creep_speed is required"):
        std.dynamic_factors(0.14, drive_class="HD3")
    with pytest.raises(CraneInputError, match=r"speed must be a single finite number >= 0 m/s, got an array"):
        std.dynamic_factors([0.1, 0.2])
    with pytest.raises(CraneInputError, match=r"^speed must be a finite number between 0 and 5 m/s, got -1.0 m/s$"):
        std.dynamic_factors(-1.0)


def test_where_1_15_comes_from_each_code():
    why = std.where_1_15_comes_from()
    assert list(why) == list(std.CODES)
    assert "HC3 under HD1, HD2, HD4" in why["EN 13001-2"]
    assert "0.147 m/s for HC2" in why["EN 13001-2"]
    assert "V_L = 0.250 m/s for bridge cranes" in why["FEM 1.001"]
    assert "1.084 → 1.15" in why["FEM 1.001"]
    assert "minimum HLF 0.15" in why["CMAA 70"] and "0.152 m/s" in why["CMAA 70"]
    assert "H1 reaches ψ = 1.15 at 22.7 m/min = 0.379 m/s" in why["DIN 15018-1"]


def test_where_1_15_comes_from_is_computed_from_the_table():
    rows = tuple(dataclasses.replace(r, slope=0.5) if (r.code, r.cls) == ("FEM 1.001", "bridge") else r
                 for r in ROWS)
    assert "V_L = 0.300 m/s for bridge cranes" in std.where_1_15_comes_from(rows=rows)["FEM 1.001"]


def test_docstring_examples_run():
    result = doctest.testmod(std)
    assert result.attempted >= 10
    assert result.failed == 0


def test_import_has_no_plotting_and_reads_no_file():
    code = ("import sys, builtins, pathlib; opened = []; "
            "real = pathlib.Path.read_text; "
            "pathlib.Path.read_text = lambda self, *a, **k: opened.append(self) or real(self, *a, **k); "
            "import crane.analysis.standards, crane.cli.standards; "
            "print('matplotlib' in sys.modules, len([p for p in opened if p.suffix == '.csv']))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=Path(std.__file__).resolve().parent.parent, check=True).stdout.split()
    assert out == ["False", "0"]


# ------------------------------------------------------------------ command line


def test_cli_table(capsys):
    assert main(["standards", "--speed", "0.14"]) == 0
    out = capsys.readouterr().out
    assert "Hoisting dynamic factors at 0.140 m/s (EN 13001-2 drive class HD1)" in out
    hc2 = next(line for line in out.splitlines() if line.startswith("EN 13001-2") and " HC2 " in line)
    assert " 1.148 " in hc2
    assert "secondary transcriptions" in out


def test_cli_json(capsys):
    assert main(["standards", "--speed", "0.14", "--json", "--drive-class", "HD2", "--creep-speed", "0.1"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["speed_m_s"] == 0.14
    assert len(data["factors"]) == 11
    assert set(data["factors"][0]) == {"code", "class", "factor", "formula", "source"}
    hc1 = data["factors"][0]
    assert (hc1["code"], hc1["class"]) == ("EN 13001-2", "HC1")
    assert hc1["factor"] == pytest.approx(1.05 + 0.17 * 0.1)


@pytest.mark.parametrize(
    "argv, message",
    [
        (["standards", "--speed", "0.14", "--drive-class", "HD3"], "creep_speed is required"),
        (["standards", "--speed", "0.14", "--drive-class", "HD7"], "unknown EN 13001-2 drive class 'HD7'"),
    ],
)
def test_cli_bad_values_raise_crane_input_error(argv, message):
    with pytest.raises(CraneInputError, match=message):
        main(argv)


def test_math_of_the_paper_speed_in_other_units():
    # 0.14 m/s = 8.4 m/min = 27.56 ft/min; the tests above rely on these.
    assert 0.14 * 60 == pytest.approx(8.4)
    assert math.isclose(0.14 / 0.00508, 27.5590551, rel_tol=1e-8)


def test_the_standards_page_says_what_the_table_gives():
    """docs/standards.md's numbers of "Where 1.15 can come from" are those the table computes."""
    page = (Path(std.__file__).resolve().parents[2] / "docs" / "standards.md").read_text(encoding="utf-8")
    why = std.where_1_15_comes_from()
    table = std.dynamic_factors(std.PAPER_HOISTING_SPEED)
    for code, shown in ((std.EN_13001, ("0.147 m/s", "0.588 m/s", "1.1476")),
                        (std.FEM_1001, ("0.250 m/s", "0.500 m/s", "1.084")),
                        (std.CMAA_70, ("30.0 ft/min", "0.152 m/s", "27.56 ft/min")),
                        (std.DIN_15018, ("22.7 m/min", "0.379 m/s"))):
        for text in shown:
            assert text in why[code], (code, text)
            assert text.replace(".250", ".25").replace(".500", ".5").replace("30.0 ", "30 ") in page, (code, text)
    en = table[table["code"] == std.EN_13001]["factor"]
    din = table[table["code"] == std.DIN_15018]["factor"]
    assert f"HC1–HC4 (HD1) {en.min():.3f}–{en.max():.3f}" in page
    assert f"H1–H4\n{din.min():.3f}–{din.max():.3f}" in page or f"H1–H4 {din.min():.3f}–{din.max():.3f}" in page
