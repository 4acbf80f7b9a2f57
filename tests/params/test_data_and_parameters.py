"""Table 1 file, its loader and the validated parameter set."""
import math

import pytest

from crane.params.table1 import TABLE1_CSV, load_table1, read_table1, table1_frame
from crane.params.errors import CraneInputError, DataFileError
from crane.params.parameters import FIELDS, CraneParameters


def test_table1_in_si_as_the_notes_convert_it(table1):
    # docs/model-notes.md, "Units": kN/cm -> 1e5 N/m, kNs/cm -> 1e5 N s/m, kN -> 1e3 N
    assert table1.c1 == 1.890e6 and table1.c_ue == 6.25e5
    assert table1.b1 == 1.2e4 and table1.b2 == 3.75e3
    assert table1.F_din == 1e3 and table1.F_k == 2.53e3
    assert (table1.m1, table1.m2, table1.m3_lifting, table1.m3_braking) == (75, 250, 4150, 2980)
    assert (table1.T, table1.t_k, table1.v_diz, table1.H, table1.l) == (1.5, 1.0, 0.14, 2.0, 1.5)


def test_Q_is_m2_g_not_the_rounded_table_value(table1):
    printed = {r["symbol"]: r["value_si"] for r in read_table1()}["Q"]
    assert printed == 2500.0
    assert table1.Q == pytest.approx(250 * 9.81)
    assert table1.f_st == pytest.approx(2452.5 / 6.25e5)
    assert table1.q1_static == pytest.approx(2452.5 / 1.89e6)


def test_frame_shows_printed_units_beside_si():
    frame = table1_frame()
    row = frame[frame.symbol == "c1"].iloc[0]
    assert (row["printed"], row["printed unit"], row["SI"], row["SI unit"]) == (18.9, "kN/cm", 1.89e6, "N/m")
    assert set(frame[frame.symbol == "m3"]["case"]) == {"lifting", "braking"}


def _write(tmp_path, text):
    path = tmp_path / "table.csv"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace("symbol,value,unit,meaning,case", "symbol,value,meaning,case"), "line 1: missing column(s) unit"),
    (lambda s: s.replace("c1,18.90,kN/cm", "c1,18.9x,kN/cm"), "line 10: value of c1 is not a number"),
    (lambda s: s.replace("c1,18.90,kN/cm", "c1,18.90,kN/inch"), "line 10: unknown unit 'kN/inch'"),
    (lambda s: s.replace("c1,18.90,kN/cm", "c1,nan,kN/cm"), "line 10: value of c1 must be finite"),
    (lambda s: s.replace("m3,2980,kg,hoist mechanism mass reduced to the rope,braking",
                         "m3,2980,kg,hoist mechanism mass reduced to the rope,lowering"), "line 5: unknown case 'lowering'"),
    (lambda s: s.replace("T,1.5,s,acceleration time,\n", ""), "missing symbol(s) T"),
    (lambda s: s.replace("t_k,1,s,braking time,", "t_k,1,s,braking time,,extra"), "line 16: expected 5 fields"),
    (lambda s: s + "m1,80,kg,again,\n", "m1 is given twice"),
])
def test_malformed_file_names_file_line_and_problem(tmp_path, edit, message):
    path = _write(tmp_path, edit(TABLE1_CSV.read_text(encoding="utf-8")))
    with pytest.raises(DataFileError) as err:
        load_table1(path)
    assert str(path) in str(err.value) and message in str(err.value)


def test_missing_file(tmp_path):
    with pytest.raises(DataFileError, match="cannot read"):
        load_table1(tmp_path / "nope.csv")


@pytest.mark.parametrize("name, value, allowed", [
    ("m2", -250.0, "> 0 kg"), ("m1", 0.0, "> 0 kg"), ("c1", math.nan, "> 0 N/m"),
    ("T", 0.0, "> 0 s"), ("t_k", math.inf, "> 0 s"), ("l", -1.0, "> 0 m"),
    ("b1", -1.0, ">= 0 N s/m"), ("F_k", 0.0, "> 0 N"), ("v_diz", "fast", "> 0 m/s"),
])
def test_construction_rejects_bad_values(table1, name, value, allowed):
    with pytest.raises(CraneInputError) as err:
        table1.with_values(**{name: value})
    text = str(err.value)
    assert text.startswith(name) and allowed in text and repr(value)[:3] in text


def test_zero_damping_is_allowed(table1):
    assert table1.with_values(b1=0.0, b2=0.0).b1 == 0.0


def test_rope_longer_than_lifting_height_is_rejected(table1):
    with pytest.raises(CraneInputError, match="l .* must be <= H = 2.0 m"):
        table1.varied(rope_length=2.5)


def test_unknown_field_lists_valid_ones(table1):
    with pytest.raises(CraneInputError, match="unknown parameter 'm4'; valid: m1, m2"):
        table1.with_values(m4=1.0)


def test_parameters_are_immutable(table1):
    with pytest.raises(AttributeError):
        table1.m1 = 80.0


def test_varied_at_reference_returns_table1_exactly(table1):
    same = table1.varied(T=1.5, t_k=1.0, rope_length=1.5, load=250.0, speed=0.14)
    assert same == table1


def test_slider_rules_of_the_notes(table1):
    J_d = 1000 * 1.5 / 0.14 - 250
    J_k = (2530 - 2452.5) * 1.0 / 0.14 - 250
    assert table1.drive_inertia == pytest.approx(J_d)
    assert table1.brake_inertia == pytest.approx(J_k)
    p = table1.varied(T=0.5, t_k=2.0, rope_length=0.75, load=500.0, speed=0.2)
    assert p.c_ue == pytest.approx(6.25e5 * 1.5 / 0.75)
    assert p.b2 == pytest.approx(3.75e3 * 2)
    assert p.F_din == pytest.approx(0.2 / 0.5 * (500 + J_d))
    assert p.F_k == pytest.approx(500 * 9.81 + 0.2 / 2.0 * (500 + J_k))
    assert p.Q == pytest.approx(500 * 9.81) and p.f_st == pytest.approx(500 * 9.81 / p.c_ue)
    # machinery unchanged
    assert (p.m1, p.m3_lifting, p.m3_braking, p.c1, p.b1) == (75, 4150, 2980, 1.89e6, 1.2e4)


def test_varying_twice_equals_varying_once(table1):
    twice = table1.varied(T=0.8, load=400).varied(T=2.0, speed=0.3, rope_length=1.0)
    once = table1.varied(T=2.0, load=400, speed=0.3, rope_length=1.0)
    for name in FIELDS:
        assert getattr(twice, name) == pytest.approx(getattr(once, name), rel=1e-12)


@pytest.mark.parametrize("slider, value", [("T", 0), ("t_k", -1), ("rope_length", math.nan), ("load", -5), ("speed", 0)])
def test_varied_rejects_bad_slider_values(table1, slider, value):
    with pytest.raises(CraneInputError, match=slider):
        table1.varied(**{slider: value})
