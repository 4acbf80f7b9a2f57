"""What notebook 08 computes (``crane.analysis.factor``) and its explorers (``crane.notebook.factor``),
under Agg."""
import math

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from crane.analysis import factor as af  # noqa: E402
from crane.notebook import factor as nf  # noqa: E402
from crane.analysis import standards as st  # noqa: E402
from crane.figures import claim_tables as ct  # noqa: E402
from crane.params.errors import CraneInputError  # noqa: E402
from crane.physics.liftoff import rope_factor_rigid_girder  # noqa: E402
from crane.numerics.solvers import solve  # noqa: E402
from crane.numerics.sweeps import sweep  # noqa: E402


def _solve(q, key):
    if key.startswith("liftoff"):
        return solve(q, "liftoff", liftoff={"drive": key.split("_")[1]})
    return solve(q, key)


# -- the factors of the cases ---------------------------------------------------------

def test_case_factors_are_the_table1_numbers(table1):
    f = af.case_factors(table1)
    assert list(f.index) == ["lifting", "braking", "liftoff_speed", "liftoff_force"]
    assert f["psi_girder"].round(3).tolist() == [1.473, 1.037, 1.526, 1.281]
    assert f["psi_rope"].round(3).tolist() == [1.038, 1.004, 1.506, 1.271]
    assert f.loc["liftoff_speed", "t_liftoff_s"] == pytest.approx(31.2e-3, abs=0.05e-3)
    assert f.loc["liftoff_force", "t_liftoff_s"] == pytest.approx(116e-3, abs=0.5e-3)
    assert math.isnan(f.loc["lifting", "t_liftoff_s"])
    for key in f.index:
        s = _solve(table1, key).summary
        assert f.loc[key, "psi_girder"] == s.psi_girder and f.loc[key, "psi_rope"] == s.psi_rope


def test_scenario_factors_say_when_the_model_does_not_apply(table1):
    assert af.liftoff_jerk_speed(table1) == pytest.approx(table1.m2 * table1.g / table1.b2)
    jerk = af.scenario_factors(table1.varied(speed=0.7), "liftoff_speed")
    assert jerk["status"] == "jerk" and math.isnan(jerk["psi_rope"])
    slack = af.scenario_factors(table1.varied(speed=0.5), "liftoff_speed")
    assert slack["status"] == "slack" and math.isnan(slack["psi_girder"])
    assert solve(table1.varied(speed=0.5), "liftoff", liftoff={"drive": "speed"}).rope_force.min() < 0
    assert af.scenario_factors(table1.varied(speed=0.5), "liftoff_force")["status"] == "ok"
    with pytest.raises(CraneInputError, match="unknown scenario"):
        af.scenario_factors(table1, "hoisting")


@pytest.mark.parametrize("v", [0.02, 0.14, 0.3, 0.41, 0.5, 0.9, 1.5])
def test_factor_over_speed_agrees_point_by_point_with_single_solves(table1, v):
    curves = af.factors_over_speed(table1, af.SPEED_GRID)
    row = curves.loc[v]
    for key in af.SCENARIOS:
        f = af.scenario_factors(table1.varied(speed=v), key)
        assert bool(row[f"{key}_in_model"]) == (f["status"] == "ok"), (key, v)
        if f["status"] == "ok":
            # the sweep refines its peaks further than a 1 ms run: agree to 1e-6
            assert row[f"{key}_psi_girder"] == pytest.approx(f["psi_girder"], rel=1e-6), key
            assert row[f"{key}_psi_rope"] == pytest.approx(f["psi_rope"], rel=1e-6), key
        else:
            assert math.isnan(row[f"{key}_psi_girder"]) and math.isnan(row[f"{key}_psi_rope"])


def test_factor_over_speed_stays_below_the_jerk_limit(table1):
    curves = af.factors_over_speed(table1)
    v = curves.index.to_numpy()
    inside = curves["liftoff_speed_in_model"].to_numpy()
    assert inside[v < 0.4].all()
    assert not inside[v >= af.liftoff_jerk_speed(table1)].any()
    assert curves["lifting_in_model"].all() and curves["liftoff_force_in_model"].all()
    # the slider rule F_din ∝ v makes the hanging-load factor exactly linear in v
    psi = curves["lifting_psi_girder"].to_numpy()
    assert np.allclose((psi - 1) / v, (psi[13] - 1) / v[13], rtol=1e-6)


def test_standards_over_speed_equals_dynamic_factors():
    frame = af.standards_over_speed(af.STANDARDS_GRID)
    assert list(frame.columns) == [f"{c} {k}" for c, k in af.PLOTTED_CODES]
    for v in (0.0, 0.14, 0.25, 0.73, 1.5):
        table = st.dynamic_factors(v)
        for code, cls in af.PLOTTED_CODES:
            want = table.loc[(table["code"] == code) & (table["class"] == cls), "factor"].item()
            assert frame.loc[v, f"{code} {cls}"] == pytest.approx(want, abs=1e-12)
    assert frame.loc[0.14, "FEM 1.001 bridge"] == pytest.approx(1.15)       # the floor
    assert frame.loc[1.5, "CMAA 70 A-F"] == pytest.approx(1.5)              # the cap


# -- closed forms and slopes -------------------------------------------------------------

def test_lifting_step_estimate_is_close_to_the_solve(table1):
    step = af.lifting_step_estimate(table1)
    assert step["zeta"] == pytest.approx(0.504, abs=1e-3)
    assert step["overshoot"] == pytest.approx(1.160, abs=1e-3)
    s = solve(table1, "lifting").summary
    assert step["psi"] == pytest.approx(s.psi_girder, abs=1e-3)
    assert step["t_peak_s"] == pytest.approx(s.t_q1_max_s, abs=1e-3)


def test_characteristic_deflection_selects_hc4(table1):
    delta = af.characteristic_deflection(table1)
    assert delta == pytest.approx(table1.q1_static + table1.f_st)
    assert st.hoisting_class_from_deflection(delta) == "HC4"


def test_undamped_slope_is_the_rigid_girder_closed_form(table1):
    slope = af.undamped_liftoff_slope(table1.f_st, table1.g)
    assert 1 + slope * table1.v_diz == pytest.approx(rope_factor_rigid_girder(table1), rel=1e-12)
    assert af.undamped_liftoff_slope(0.15) == pytest.approx(1 / math.sqrt(9.81 * 0.15))


def test_curve_slopes(table1):
    t = af.curve_slopes(table1).set_index("curve")
    slope = t[af.SLOPE_COLUMNS[1]]
    assert slope["EN 13001-2 HC4"] == pytest.approx(0.68)
    assert slope["DIN 15018-1 H1"] == pytest.approx(0.0022 * 60)
    assert slope["CMAA 70 A-F"] == pytest.approx(0.005 / 0.00508)
    lifting = solve(table1, "lifting").summary.psi_girder
    assert slope["model: lifting, load hanging, girder ψ"] == pytest.approx((lifting - 1) / 0.14, rel=1e-5)
    speed_drive = slope["model: lift-off, speed drive, rope ψ_rope"]
    assert 3.0 < speed_drive < af.undamped_liftoff_slope(af.characteristic_deflection(table1))
    assert 0.4 < slope["model: lift-off, force drive, rope ψ_rope"] < 0.7


# -- the paper's claim --------------------------------------------------------------------

def test_paper_claim_numbers(table1):
    n = af.paper_claim_numbers(table1)
    assert n["sigma_static_implied"] == pytest.approx(83.19e6 / 1.15)
    assert round(n["sigma_static_implied"] / 1e6, 2) == 72.34
    assert n["psi_paper_implied"] == pytest.approx(80.64 / (83.19 / 1.15))
    assert round(n["psi_paper_implied"], 3) == 1.115
    assert round(100 * n["margin"], 2) == 3.07
    assert round(n["psi_lifting"], 3) == 1.473 and round(n["psi_braking"], 3) == 1.037
    assert round(n["ratio_model"], 3) == 1.421 and round(n["ratio_paper"], 3) == 1.333
    assert round(n["sigma_k_model"] / 1e6, 2) == 56.76
    assert n["sigma_static_model"] * n["psi_lifting"] == pytest.approx(80.64e6)
    assert n["sigma_theta_model"] == pytest.approx(1.15 * n["sigma_static_model"])
    assert n["hoisting_class"] == "HC4" and n["phi2_class"] == pytest.approx(1.2 + 0.68 * 0.14)
    table = ct.paper_claim_table(n)
    assert list(table.columns) == ["quantity", "paper", "this model", "note"]
    assert "1.115" in table.to_string() and "62.96 MPa" in table.to_string()
    assert n["hoisting_class_range"] == (0.0, 0.15)
    cells = "\n".join(table.to_numpy().ravel())
    assert "static stress implied, σ/ϑ = 83.19/1.15" in cells and "δ < 0.15 m: HC4 (secondary transcription)" in cells


def test_the_claim_tables_say_the_numbers_they_are_given(table1):
    """No number of the paper is written into the tables: another ϑ or σ changes what they say."""
    n = dict(af.paper_claim_numbers(table1), theta=1.25, sigma_standards=90.0e6, sigma_u=70.0e6,
             hoisting_class_range=(0.15, 0.3))
    claim = "\n".join(ct.paper_claim_table(n).to_numpy().ravel())
    assert "σ/ϑ = 90.00/1.25" in claim and "ϑ = 1.25" in claim and "0.15 ≤ δ < 0.3 m" in claim
    assert "1.15" not in claim.replace("0.15", "")
    readings = "\n".join(ct.paper_readings(n).to_numpy().ravel())
    assert "(σ/ϑ) = 70.00/72.34" in readings and "ψ = 1.25 − " in readings and "80.64" not in readings
    assert ct.deflection_range_text(0.8, None) == "δ ≥ 0.8 m"


def test_paper_readings_reading_c_is_consistent(table1):
    n = af.paper_claim_numbers(table1)
    text = ct.paper_readings(n).to_string()
    psi = n["psi_lifting"]
    sigma_q = (80.64 - 83.19 / 1.15) / (psi - 1)
    sigma_g = 83.19 / 1.15 - sigma_q
    assert sigma_g + psi * sigma_q == pytest.approx(80.64)
    assert f"{sigma_q:.2f} MPa" in text and f"{sigma_g:.2f} MPa" in text
    assert "2.55 MPa" in text and "1.115" in text


def test_where_1_15_table():
    table = ct.where_1_15_table()
    why = st.where_1_15_comes_from()
    assert list(table["code"]) == list(st.CODES)
    assert list(table["where 1.15 comes from"]) == [why[c] for c in st.CODES]
    assert "HC2 1.148" in table.iloc[0, 1]


def test_table_html_does_not_truncate():
    html = nf.table_html(ct.where_1_15_table())
    for text in st.where_1_15_comes_from().values():
        assert text.replace("→", "&rarr;")[:20] in html or text[:20] in html
    assert "..." not in html


# -- maps -------------------------------------------------------------------------------

def test_factor_map_is_the_sweep(table1):
    spec, s = af.factor_map(table1, "braking", n=7)
    ref = sweep(table1, "braking", t_k=np.linspace(0.2, 5.0, 7), speed=np.linspace(0.02, 0.5, 7))
    assert np.array_equal(s.psi_girder, ref.psi_girder)
    with pytest.raises(CraneInputError, match="unknown map"):
        af.factor_map(table1, "nope")


def test_map_values_mask_outside_the_model(table1):
    _, s = af.factor_map(table1, "liftoff_rope", n=9)
    v = af.map_values(s, "psi_rope")
    V, L = np.meshgrid(s.x, s.y, indexing="ij")
    jerked = table1.b2 * table1.l / L * V >= table1.m2 * table1.g
    assert np.array_equal(np.ma.getmaskarray(v), jerked | s.rope_slack)
    assert jerked.any() and np.isfinite(v.compressed()).all()


def test_increment_norm_is_monotonic_and_invertible():
    norm = nf.increment_norm(1.01, 3.0)
    x = np.array([1.01, 1.05, 1.15, 2.0, 3.0])
    y = norm(x)
    assert y[0] == pytest.approx(0.0) and y[-1] == pytest.approx(1.0) and np.all(np.diff(y) > 0)
    assert np.allclose(np.ma.getdata(norm.inverse(y)), x, rtol=1e-12)


# -- explorers (Agg) -----------------------------------------------------------------------

def test_factor_bars(table1):
    bars = nf.FactorBars(table1)
    heights = [b.get_y() + b.get_height() for b in bars.drawing.girder_bars]
    assert heights == pytest.approx(af.case_factors(table1)["psi_girder"].tolist(), abs=1e-12)
    assert "1.526" in bars.readout.value and "31.2 ms" in bars.readout.value
    case, values, params, frame = bars.describe()
    assert case == "factors" and values == {} and params["c1"] == table1.c1 and "psi_rope" in frame


def test_speed_explorer_markers_follow_the_slider(table1):
    e = nf.SpeedExplorer(table1)
    e.set(speed=0.3)
    table = st.dynamic_factors(0.3)
    y = e.drawing.code_markers.get_ydata()
    want = [table.loc[(table["code"] == c) & (table["class"] == k), "factor"].item() for c, k in af.PLOTTED_CODES]
    assert np.allclose(y, want, atol=1e-12)
    lifting = solve(table1.varied(speed=0.3), "lifting").summary.psi_girder
    assert e.drawing.model_markers["lifting"].get_ydata()[0] == pytest.approx(lifting, abs=1e-12)
    e.set(speed=1.0)
    assert np.isnan(e.drawing.model_markers["liftoff_rope"].get_ydata()[0]) and "jerked off" in e.readout.value
    e.set(speed=0.5)
    assert "slack" in e.readout.value
    assert len(e.update_times_ms) == 3   # one per slider move
    case, values, params, frame = e.describe()
    assert values == {"speed": (0.5, "m/s")} and params["v_diz"] == 0.5 and params["drive_class"] == "HD1"
    assert "EN 13001-2 HC4" in frame and "lifting_psi_girder" in frame


def test_speed_explorer_export(table1, tmp_path):
    e = nf.SpeedExplorer(table1)
    e.export_bar.folder = str(tmp_path)
    written = e.export_bar.export()
    assert sorted(p.suffix for p in written) == [".csv", ".pdf", ".png", ".svg"]
    assert "speed-0.14mps" in written[0].name


def test_map_explorer_switches_maps(table1):
    m = nf.MapExplorer(table1, n=12)
    for key in ("liftoff_girder", "braking", "lifting"):
        m.choice.value = key
        spec, s = af.factor_map(table1, key, n=12)
        shown = m.drawing.mesh.get_array()
        truth = getattr(s, spec.quantity).T
        assert np.ma.getdata(shown).reshape(truth.shape)[np.isfinite(truth)] == pytest.approx(
            truth[np.isfinite(truth)], rel=1e-12)
        assert m.drawing.cbar.ax.get_ylabel().startswith(nf.QUANTITY_LABELS[spec.quantity])
    assert m.compute_ms == 0.0                 # "lifting" came from the cache
    m.cache = False
    m.choice.value = "braking"
    assert m.compute_ms > 0.0
    case, values, params, frame = m.describe()
    assert case == "map_braking" and params["x"] == "t_k 0.2..5 s" and len(frame) == 144
    assert params["y"] == "speed 0.02..0.5 m/s"


def test_map_export_status_names_only_the_map_shown(table1, tmp_path):
    """After a map switch the status line no longer names the previous map's files."""
    m = nf.MapExplorer(table1, n=8)
    m.export_bar.folder = str(tmp_path)
    written = m.export_bar.export()
    assert all(p.name.startswith("map_lifting") for p in written)
    assert "map_lifting" in m.export_bar.status.value
    m.choice.value = "braking"
    assert "map_lifting" not in m.export_bar.status.value
    written = m.export_bar.export()
    assert all(p.name.startswith("map_braking") for p in written)
    assert "map_braking" in m.export_bar.status.value and "map_lifting" not in m.export_bar.status.value
    csv = next(p for p in written if p.suffix == ".csv").read_text(encoding="utf-8")
    assert "# x = 't_k 0.2..5 s'\n" in csv and "# points = 8 -\n" in csv


def _smallest_text_pt(fig):
    from matplotlib.text import Text

    fig.draw_without_rendering()
    return min(t.get_fontsize() for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip())


@pytest.mark.parametrize("make", [lambda p: nf.FactorBars(p), lambda p: nf.SpeedExplorer(p),
                                  lambda p: nf.MapExplorer(p, n=8)], ids=["bars", "speed", "map"])
def test_lecture_page_raises_every_figure_text_to_the_floor(table1, monkeypatch, make):
    """On the lecture page every text, also text made by an update, is >= LECTURE_MIN_TEXT_PT;
    in JupyterLab the figures keep their smaller text (so the mode is what makes the difference)."""
    from crane.figures.plotting import LECTURE_MIN_TEXT_PT

    monkeypatch.setenv("CRANE_LECTURE", "0")
    assert _smallest_text_pt(make(table1).fig) < LECTURE_MIN_TEXT_PT
    monkeypatch.setenv("CRANE_LECTURE", "1")
    explorer = make(table1)
    if isinstance(explorer, nf.MapExplorer):
        explorer.choice.value = "liftoff_rope"   # new contour labels and legend
    assert _smallest_text_pt(explorer.fig) >= LECTURE_MIN_TEXT_PT
