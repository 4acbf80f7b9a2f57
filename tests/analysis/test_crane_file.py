"""A crane from its data sheet: the section table, the crane file, the derivation, the assessment, the CLI."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from crane.analysis import standards as st
from crane.analysis.assessment import assess, factors_over_speed, liftoff_factors, summary_table
from crane.analysis.crane_design import (beam_inputs, derive, preset_design, static_stress, table1_design)
from crane.analysis.factor import case_factors, characteristic_deflection
from crane.params.crane_file import (PRESETS_DIR, SCHEMA, load_preset, preset_names, read_crane_file,
                                     read_crane_text)
from crane.params.errors import CraneInputError
from crane.params.parameters import FIELDS, CraneParameters
from crane.params.sections import (HANDBOOK, box_properties, box_section, handbook_check, rolled_properties,
                                   rolled_section, rolled_table)

ISSUE_EXAMPLE = """
name = "workshop crane 5 t x 16 m"
span_m = 16.0
rated_load_kg = 5000
trolley_mass_kg = 450            # trolley with hoist, riding on the girder
[girder]
profile = "HEB 500"              # a rolled section from the workbook's table, or
# box = {height_mm = 900, width_mm = 320, web_mm = 6, flange_mm = 14}
girders = 1                      # girders sharing the load
E_GPa = 210
extra_mass_kg_per_m = 35         # rail, walkway
[rope]
diameter_mm = 12
falls = 4
fill_factor = 0.58               # metallic area over pi d^2 / 4
E_GPa = 100
length_m = 7.5
[hoist]
speed_m_s = 0.133
creep_speed_m_s = 0.02
drive_class = "HD2"              # EN 13001-2 HD1..HD5
acceleration_time_s = 1.0
"""


# -- the section table ------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(HANDBOOK))
def test_rolled_sections_agree_with_the_handbook(name):
    """A, I_y, W_y and mass per metre computed from h, b, tw, tf, r agree with the handbook to 0.3 %."""
    row = next(r for r in handbook_check() if r["section"] == name)
    for key in ("A_cm2", "Iy_cm4", "Wy_cm3", "G_kg_m"):
        assert abs(row[key + "_err"]) < 3e-3, (name, key, row[key], row[key + "_handbook"])


def test_the_fillets_matter_and_are_counted():
    """Without its root fillets the IPE 300 would have 3.6 % less area and 4.3 % less I_y: the handbook check sees them."""
    A, I = rolled_properties(0.300, 0.150, 0.0071, 0.0107, 0.015)
    A0, I0 = rolled_properties(0.300, 0.150, 0.0071, 0.0107, 0.0)
    assert I / I0 - 1 > 0.02 and abs(I * 1e8 / HANDBOOK["IPE 300"][1] - 1) < 1e-3
    assert abs(A0 * 1e4 / HANDBOOK["IPE 300"][0] - 1) > 0.03


def test_section_properties_by_numerical_integration():
    """I_y of a rolled section and of a box equals ∫y² dA over its outline, sampled on a fine grid."""
    for h, b, tw, tf, r in ((0.5, 0.3, 0.0145, 0.028, 0.027), (0.3, 0.15, 0.0071, 0.0107, 0.015)):
        n = 3000
        y = (np.arange(n) + 0.5) / n * h - h / 2
        z = (np.arange(n) + 0.5) / n * b - b / 2
        Y, Z = np.meshgrid(y, z, indexing="ij")
        flange = np.abs(Y) >= h / 2 - tf
        web = np.abs(Z) <= tw / 2
        # fillet: within r of the web face and the flange face, outside the circle of radius r
        dz, dy = np.abs(Z) - tw / 2, (h / 2 - tf) - np.abs(Y)
        fillet = (dz > 0) & (dz < r) & (dy > 0) & (dy < r) & ((dz - r) ** 2 + (dy - r) ** 2 > r * r)
        inside = flange | web | fillet
        dA = (h / n) * (b / n)
        A, I = rolled_properties(h, b, tw, tf, r)
        assert abs(inside.sum() * dA / A - 1) < 2e-3
        assert abs((Y**2 * inside).sum() * dA / I - 1) < 2e-3
    A, I = box_properties(0.9, 0.32, 0.006, 0.014)
    assert math.isclose(A, 2 * 0.32 * 0.014 + 2 * 0.872 * 0.006)
    # the box is the full rectangle less its hollow: its I_y lies between the flanges alone and the rectangle
    assert 2 * 0.32 * 0.014 * (0.45 - 0.007) ** 2 < I < 0.32 * 0.9**3 / 12


def test_the_table_has_the_common_sizes_and_refuses_others():
    table = rolled_table()
    assert {"IPE 80", "IPE 600", "HEA 100", "HEA 1000", "HEB 100", "HEB 1000"} <= set(table)
    assert len(table) == 66
    assert rolled_section("heb500") == rolled_section("HEB 500")
    with pytest.raises(CraneInputError, match="unknown rolled section 'HEB 510'.*HEB 100"):
        rolled_section("HEB 510")
    with pytest.raises(CraneInputError, match="web_mm must be below half of width_mm"):
        box_section(900, 10, 6, 14)


# -- the crane file -----------------------------------------------------------------------------
def test_the_issue_example_is_read():
    s = read_crane_text(ISSUE_EXAMPLE, "example")
    assert s.section.name == "HEB 500" and s.falls == 4 and s.drive_class == "HD2"
    assert s.lifting_height == s.rope_length == 7.5       # default: the rope length
    assert "hoist.motor_inertia_kg_m2" in s.defaulted and "rope.fill_factor" not in s.defaulted


def _bad(text, *args):
    with pytest.raises(CraneInputError) as info:
        read_crane_text(ISSUE_EXAMPLE.replace(*args) if args else text, "my.toml")
    message = str(info.value)
    assert "\n" not in message and message.startswith("my.toml: ")
    return message


def test_bad_files_are_refused_with_one_line_naming_key_value_unit_and_range():
    m = _bad(None, "diameter_mm = 12", "diameter_mm = 500")
    assert "rope.diameter_mm" in m and "between 1 and 80 mm" in m and "500 mm" in m
    m = _bad(None, "span_m = 16.0", "span_m = -3")
    assert "span_m must be between 1 and 60 m, got -3 m" in m
    assert "unknown key 'girder.colour'" in _bad(None, "girders = 1", "girders = 1\ncolour = 'red'")
    assert "unknown key 'paint'" in _bad(None, 'name = "workshop', 'paint = 1\nname = "workshop')
    assert "missing section [rope]" in _bad(None, "[rope]", "[ropes]")
    assert "missing key hoist.speed_m_s [m/s]" in _bad(None, "speed_m_s = 0.133", "")
    assert "not a valid TOML file" in _bad(None, "falls = 4", "falls = = 4")
    assert "drive_class must be one of HD1, HD2, HD3, HD4, HD5, got 'HD7'" in _bad(None, '"HD2"', '"HD7"')
    assert "falls must be a whole number between 1 and 16" in _bad(None, "falls = 4", "falls = 2.5")
    assert "must be a number" in _bad(None, "E_GPa = 100", 'E_GPa = "100"')
    assert "rope.length_m must be <= lifting_height_m = 5 m" in _bad(
        None, "trolley_mass_kg = 450 ", "lifting_height_m = 5\ntrolley_mass_kg = 450 ")
    assert "creep_speed_m_s [m/s] is needed for drive_class HD2" in _bad(None, "creep_speed_m_s = 0.02", "")
    assert "exactly one of profile" in _bad(None, "# box = {", "box = {")
    assert "unknown key 'girder.box.depth_mm'" in _bad(
        None, 'profile = "HEB 500"', "box = {depth_mm = 900, width_mm = 320, web_mm = 6, flange_mm = 14}")


def test_a_section_that_cannot_carry_the_load_is_refused():
    s = read_crane_text(ISSUE_EXAMPLE.replace('"HEB 500"', '"IPE 200"'), "weak.toml")
    with pytest.raises(CraneInputError, match=r"weak.toml: the girder \(IPE 200, 1 girder\(s\)\) cannot carry "
                                              r"rated_load_kg = 5000 kg: its static bending stress at midspan is "
                                              r"\d+ MPa, above girder.stress_limit_MPa = 160 MPa"):
        derive(s)


def test_a_file_on_disk_and_its_errors(tmp_path):
    path = tmp_path / "c.toml"
    path.write_bytes(b"\xef\xbb\xbf" + ISSUE_EXAMPLE.encode())   # a BOM is fine
    assert read_crane_file(path).name == "workshop crane 5 t x 16 m"
    path.write_bytes(b"name = '\xff'")
    with pytest.raises(CraneInputError, match="not UTF-8"):
        read_crane_file(path)
    with pytest.raises(CraneInputError, match="cannot read the crane file"):
        read_crane_file(tmp_path / "missing.toml")


def test_every_key_of_the_schema_has_a_unit_or_is_not_a_number():
    for section, keys in SCHEMA.items():
        for key, spec in keys.items():
            if spec.kind == "number":
                assert spec.low < spec.high and (spec.unit or key in ("fill_factor", "damping_ratio",
                                                                       "log_decrement", "gear_efficiency")), key
                assert key.endswith(("_m", "_kg", "_GPa", "_mm", "_kg_m3", "_per_m", "_MPa", "_s", "_m_s",
                                     "_rpm", "_kg_m2", "_factor", "_ratio", "_decrement", "_efficiency")), key


# -- the derivation ---------------------------------------------------------------------------
def test_the_derivation_follows_eqs_1_to_4():
    s = read_crane_text(ISSUE_EXAMPLE, "example")
    d = derive(s)
    p = d.params
    m_nk = (s.section.mass_per_length() + 35.0) * 16.0
    assert math.isclose(p.m1, 0.493 * m_nk + 450.0)                               # eq. (1)
    assert math.isclose(p.c1, 48 * 210e9 * s.section.I_y / 16.0**3)              # eq. (2)
    assert math.isclose(p.c_ue, 4 * 100e9 * 0.58 * math.pi * 0.012**2 / 4 / 7.5)  # eq. (3), four falls
    # eq. (4): b1 from δ = 0.1, and back
    assert math.isclose(math.pi * p.b1 / math.sqrt(p.c1 * p.m1), 0.1)
    assert math.isclose(p.b2 / (2 * math.sqrt(p.c_ue * p.m2)), 0.15)
    # Table 1's m3/m2 without a motor inertia
    assert math.isclose(p.m3_lifting / p.m2, 4150 / 250) and math.isclose(p.m3_braking / p.m2, 2980 / 250)
    # the drive brings the model to the speed at T, the brake stops it in t_k (momentum balances)
    assert math.isclose(2 / 3 * p.F_din * p.T / (p.m2 + p.m3_lifting), p.v_diz)
    assert math.isclose((p.F_k - p.m2 * p.g) * p.t_k / (p.m2 + p.m3_braking), p.v_diz)
    assert math.isclose(d.deflection_girder, 5450 * 9.81 / p.c1)
    # a derivation row for every field it derives, with its equation
    rows = {r.symbol: r for r in d.rows}
    assert rows["m1"].source == "eq. (1)" and rows["c1"].source == "eq. (2)" and "eq. (3)" in rows["c_ue"].source


def test_the_motor_inertia_gives_m3_by_its_kinetic_energy():
    s = load_preset("workshop-5t")
    p = derive(s).params
    omega = 2 * math.pi * 1440 / 60
    assert math.isclose(p.m3_lifting * 0.85 * 0.133**2 / 2, 1.1 * 0.035 * omega**2 / 2)   # ½ m v² = ½ 1.1 J ω² / η
    assert math.isclose(p.m3_braking / p.m3_lifting, 0.85**2)
    # Table 1's own ratio is η² for η = 0.847
    assert math.isclose(math.sqrt(2980 / 4150), 0.847, abs_tol=5e-4)


def test_the_beam_inputs_give_the_three_mass_model_back():
    """48 EI/L³ of the beam's inputs is the model's c1; μ L is the girder mass m_nk; for every preset."""
    for name in preset_names():
        d = preset_design(name)
        b = d.beam
        assert set(b) == {"span", "EI", "mu", "trolley_mass"}
        assert math.isclose(48 * b["EI"] / b["span"] ** 3, d.params.c1)
        if name != "table1":
            assert math.isclose(0.493 * b["mu"] * b["span"] + b["trolley_mass"], d.params.m1)
            assert b == beam_inputs(d.spec)
        else:
            assert math.isclose(0.493 * b["mu"] * b["span"], d.params.m1)


def test_the_static_stress_of_a_double_girder_is_that_of_one_girder_with_half_the_load():
    s = load_preset("heavy-20t")
    sec = s.section
    M = (20000 + 5000) * 9.81 * 22 / 8 + (sec.mass_per_length() + 75) * 9.81 * 22**2 / 8
    assert math.isclose(static_stress(s), M / sec.W_y)


# -- the presets and the assessment ------------------------------------------------------------
def test_the_presets_are_labelled_and_of_common_sizes():
    names = preset_names()
    assert names[0] == "table1" and len(names) == 5
    for name in names[1:]:
        text = (PRESETS_DIR / f"{name}.toml").read_text()
        assert "illustrative design, not a measured crane" in text
        d = preset_design(name)
        assert 500 <= d.span_over_deflection <= 1500       # between the usual limits L/500 and L/1000-ish
        assert d.stress_static < d.stress_limit
        assert [lim[1] for lim in d.deflection_limits()] == [500.0, 750.0, 888.0, 1000.0]


def test_table1_assessed_as_notebook_08_says():
    a = assess(table1_design())
    assert a["hoisting_class"]["class"] == "HC4"
    assert math.isclose(a["deflection_m"], characteristic_deflection(CraneParameters.from_table1()))
    assert math.isclose(a["phi2"][st.EN_13001]["factor"], float(st.en13001_phi2(0.14, "HC4")))
    cases = case_factors()
    assert math.isclose(a["model"]["psi_girder"], cases.loc["liftoff_speed", "psi_girder"], rel_tol=1e-6)
    assert math.isclose(a["model"]["psi_rope"], cases.loc["liftoff_speed", "psi_rope"], rel_tol=1e-6)


def test_the_drive_class_picks_the_speed_of_the_lift_off():
    d = preset_design("workshop-5t")
    a = assess(d)
    assert a["v_h_m_s"] == 0.02 and a["model"]["speed_m_s"] == 0.02            # HD2: creep speed
    h = assess(preset_design("heavy-20t"))
    assert h["v_h_m_s"] == 0.05 and h["phi2"][st.EN_13001]["factor"] == pytest.approx(1.20 + 0.68 * 0.05)
    # a faster lift-off is harder on girder and rope; the peak comes after the load leaves the ground
    slow, fast = liftoff_factors(d.params, 0.02), liftoff_factors(d.params, 0.2)
    assert 1.0 < slow["psi_rope"] < fast["psi_rope"] and slow["t_peak_s"] > slow["t_liftoff_s"]
    # the load leaves the ground once the drum has taken up girder and rope: t ≈ δ/v
    assert slow["t_liftoff_s"] == pytest.approx(characteristic_deflection(d.params) / 0.02, rel=0.1)


def test_the_factors_over_speed_are_single_solves():
    d = preset_design("process-10t")
    f = factors_over_speed(d, speeds=[0.05, 0.2])
    for v in (0.05, 0.2):
        one = liftoff_factors(d.params, v)
        assert f.loc[v, "model_psi_rope"] == pytest.approx(one["psi_rope"], rel=1e-3)
        assert f.loc[v, "model_psi_girder"] == pytest.approx(one["psi_girder"], rel=1e-3)
    assert f.loc[0.2, "EN 13001-2 HC4"] == pytest.approx(1.20 + 0.68 * 0.2)


def test_the_summary_table_has_one_row_per_preset():
    table = summary_table({n: preset_design(n) for n in preset_names()})
    assert list(table["crane"]) == list(preset_names())
    assert table[["EN φ2", "model ψ girder", "model ψ rope"]].notna().all().all()


# -- the command line ---------------------------------------------------------------------------
def _cli(*args):
    return subprocess.run([sys.executable, "-m", "crane", "assess", *args], capture_output=True, text=True,
                          timeout=120)


def test_cli_list_and_json():
    out = _cli("--list")
    assert out.returncode == 0
    assert [line.split()[0] for line in out.stdout.splitlines()] == list(preset_names())
    out = _cli("--preset", "workshop-5t", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout, parse_constant=lambda c: pytest.fail(f"not strict JSON: {c}"))
    assert set(data["parameters"]) == set(FIELDS)
    assert data["hoisting_class"]["class"] == "HC4" and data["deflection_m"] > 0
    assert set(data["phi2"]) == set(st.CODES)
    assert {"psi_girder", "psi_rope", "speed_m_s"} <= set(data["model"])
    assert set(data["beam"]) == {"span", "EI", "mu", "trolley_mass"}


def test_cli_file_and_errors(tmp_path):
    good = tmp_path / "mine.toml"
    good.write_text(ISSUE_EXAMPLE)
    out = _cli(str(good), "--json")
    assert out.returncode == 0 and json.loads(out.stdout)["name"] == "workshop crane 5 t x 16 m"
    bad = tmp_path / "bad.toml"
    bad.write_text(ISSUE_EXAMPLE.replace("falls = 4", "falls = 40"))
    for args, want in (([str(bad)], "rope.falls must be between 1 and 16, got 40"),
                       ([str(tmp_path / "none.toml")], "cannot read the crane file"),
                       (["--preset", "crane-x"], "unknown preset 'crane-x'"),
                       ([], "exactly one of a crane file")):
        out = _cli(*args, "--json")
        assert out.returncode == 2 and out.stdout == ""
        assert len(out.stderr.strip().splitlines()) == 1 and want in out.stderr, out.stderr


# -- the beam beside the three masses ---------------------------------------------------------
def test_the_beam_of_the_crane_file_agrees_with_the_three_masses_and_converges():
    """With the crane's span, EI, μ and trolley the beam's lift-off factors equal the three-mass model's
    to 0.1 % (eq. 1's 0.493 = 48/π⁴ matches the first frequency), and 4 and 8 modes agree to 5e-4."""
    from crane.analysis.assessment import beam_liftoff_factors

    for name in ("workshop-5t", "process-10t"):
        d = preset_design(name)
        v = d.params.v_diz
        lumped = liftoff_factors(d.params, v)
        four, eight = beam_liftoff_factors(d, v, modes=4), beam_liftoff_factors(d, v, modes=8)
        for key in ("psi_girder", "psi_rope"):
            assert eight[key] == pytest.approx(lumped[key], rel=1e-3), (name, key)
            assert eight[key] == pytest.approx(four[key], rel=5e-4), (name, key)
        # the beam's first frequency is the three-mass girder's √(c1/m1)/2π coupled to the rope: between the
        # bare girder's and the load on the rope's, within a factor of two
        f_girder = math.sqrt(d.params.c1 / d.params.m1) / (2 * math.pi)
        assert 0.2 * f_girder < eight["frequencies_hz"][0] < 2.0 * f_girder


def test_cli_modes_and_beam_in_json():
    out = _cli("--preset", "light-2t", "--json", "--modes", "4")
    data = json.loads(out.stdout)
    assert data["model_beam"]["modes"] == 4 and data["model_beam"]["status"] == "ok"
    out = _cli("--preset", "light-2t", "--modes", "0")
    assert out.returncode == 2 and "modes (number of beam modes N) must be between 1 and 64, got 0" in out.stderr


def test_notebook_08s_cases_take_a_preset_crane():
    """The four cases of notebook 08 (FactorBars) on the workshop crane: finite, and the lift-off's factors
    those of the assessment at the rated speed."""
    d = preset_design("workshop-5t")
    cases = case_factors(d.params)
    assert np.isfinite(cases[["psi_girder", "psi_rope"]].to_numpy()).all()
    at_speed = liftoff_factors(d.params, d.params.v_diz)
    assert cases.loc["liftoff_speed", "psi_rope"] == pytest.approx(at_speed["psi_rope"], rel=1e-6)
