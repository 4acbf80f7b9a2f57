# Checks for notebooks/08_dynamic_factor.ipynb, run in its kernel after the notebook.
# The explorers are `bars` (FactorBars), `speeds` (SpeedExplorer) and `maps` (MapExplorer);
# `numbers` holds the paper's claim. Expected values are computed here, independently,
# with crane.numerics.solvers.solve, crane.numerics.sweeps.sweep and crane.analysis.standards.
import json
import os
from pathlib import Path

import numpy as np
from PIL import Image

from crane.analysis import standards as st
from crane.analysis.factor import PLOTTED_CODES
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import solve
from crane.numerics.sweeps import sweep

P0 = CraneParameters.from_table1()


def _summary(q, key):
    if key.startswith("liftoff"):
        return solve(q, "liftoff", liftoff={"drive": key.split("_")[1]}).summary
    return solve(q, key).summary


# -- figure 1: the bars are the factors of single solves -------------------------------
expected = {key: _summary(P0, key) for key in ("lifting", "braking", "liftoff_speed", "liftoff_force")}
girder = [b.get_y() + b.get_height() for b in bars.drawing.girder_bars]
rope = [b.get_y() + b.get_height() for b in bars.drawing.rope_bars]
assert np.allclose(girder, [s.psi_girder for s in expected.values()], rtol=0, atol=1e-12), girder
assert np.allclose(rope, [s.psi_rope for s in expected.values()], rtol=0, atol=1e-12), rope
# the numbers quoted in the notebook's text
assert [round(g, 3) for g in girder] == [1.473, 1.037, 1.526, 1.281], girder
assert [round(r, 3) for r in rope] == [1.038, 1.004, 1.506, 1.271], rope
assert round(expected["liftoff_speed"].t_liftoff_s * 1e3, 1) == 31.2
assert round(expected["liftoff_force"].t_liftoff_s * 1e3) == 116
for s in expected.values():
    assert f"{s.psi_girder:.3f}" in bars.readout.value and f"{s.psi_rope:.3f}" in bars.readout.value

# -- figure 2: the speed slider moves the markers and the readout ----------------------
jerk_speed = P0.m2 * P0.g / P0.b2
assert abs(jerk_speed - 0.654) < 1e-3
status_seen = set()
for v in (0.14, 0.30, 0.50, 1.00, 0.02, 1.50, 0.41, 0.42):
    speeds.set(speed=v)
    table = st.dynamic_factors(v)
    x, y = speeds.drawing.code_markers.get_data()
    want = [float(table.loc[(table["code"] == c) & (table["class"] == k), "factor"].item()) for c, k in PLOTTED_CODES]
    assert np.allclose(x, v, rtol=0, atol=1e-12) and np.allclose(y, want, rtol=0, atol=1e-12), (v, y, want)
    assert list(speeds.drawing.speed_line.get_xdata()) == [v, v]
    text = speeds.readout.value
    assert f"v = {v:.2f} m/s" in text
    for value in table["factor"]:
        assert f"{value:.3f}" in text, (v, value)
    q = P0.varied(speed=v)
    for name, key, quantity in (("lifting", "lifting", "psi_girder"), ("braking", "braking", "psi_girder"),
                                ("liftoff_rope", "liftoff_speed", "psi_rope"),
                                ("liftoff_girder", "liftoff_speed", "psi_girder"),
                                ("liftoff_force_rope", "liftoff_force", "psi_rope")):
        shown = speeds.drawing.model_markers[name].get_ydata()[0]
        if key == "liftoff_speed" and q.b2 * v >= q.m2 * q.g:
            assert np.isnan(shown) and "jerked off" in text
            status_seen.add("jerk")
            continue
        r = solve(q, "liftoff", liftoff={"drive": key.split("_")[1]}) if key.startswith("liftoff") else solve(q, key)
        if r.rope_force.min() < 0:
            assert np.isnan(shown) and "slack" in text
            status_seen.add("slack")
            continue
        truth = getattr(r.summary, quantity)
        assert abs(shown - truth) < 1e-12, (v, name, shown, truth)
        assert f"{truth:.3f}" in text
        status_seen.add("ok")
assert status_seen == {"ok", "slack", "jerk"}, status_seen
# 0.30 m/s: the answer of "Try this" 1
speeds.set(speed=0.30)
assert round(speeds.simulated["lifting"]["psi_girder"], 3) == 2.013
assert round(speeds.simulated["liftoff_speed"]["psi_rope"], 3) == 2.090
# the sweep curves under the markers agree with single solves
curve = speeds.drawing.model_lines["liftoff_rope"]
for v in (0.05, 0.14, 0.3):
    k = int(np.argmin(np.abs(np.asarray(curve.get_xdata()) - v)))
    truth = solve(P0.varied(speed=v), "liftoff", liftoff={"drive": "speed"}).summary.psi_rope
    assert abs(curve.get_ydata()[k] - truth) < 1e-5 * truth, (v, curve.get_ydata()[k], truth)
# every slider value gives a drawable state (no exception, the readout names the speed)
slider = speeds.sliders["speed"]
for v in np.round(np.arange(slider.min, slider.max + 1e-9, 0.07), 2):
    speeds.set(speed=float(v))
    assert f"v = {float(v):.2f} m/s" in speeds.readout.value
speeds.set(speed=0.14)

# -- figure 3: the dropdown switches the map; the plotted array is the sweep -----------
maps_expected = {
    "lifting": ("lifting", {}, "T", np.linspace(0.5, 5.0, 50), "load", np.linspace(100.0, 1000.0, 50), "psi_girder"),
    "braking": ("braking", {}, "t_k", np.linspace(0.2, 5.0, 50), "speed", np.linspace(0.02, 0.5, 50), "psi_girder"),
    "liftoff_rope": ("liftoff", {"drive": "speed"}, "speed", np.linspace(0.02, 0.4, 50), "rope_length",
                     np.linspace(0.25, 2.0, 50), "psi_rope"),
    "liftoff_girder": ("liftoff", {"drive": "speed"}, "speed", np.linspace(0.02, 0.4, 50), "rope_length",
                       np.linspace(0.25, 2.0, 50), "psi_girder"),
}
for key in ("braking", "liftoff_rope", "liftoff_girder", "lifting"):
    case, kw, xn, xs, yn, ys, quantity = maps_expected[key]
    maps.choice.value = key
    s = sweep(P0, case, **kw, **{xn: xs, yn: ys})
    truth = getattr(s, quantity).T
    outside = ~np.isfinite(truth) | s.rope_slack.T
    shown = maps.drawing.mesh.get_array()
    data = np.ma.getdata(shown).reshape(truth.shape)
    mask = np.ma.getmaskarray(shown).reshape(truth.shape)
    assert np.array_equal(mask, outside), key
    assert np.allclose(data[~mask], truth[~mask], rtol=1e-12, atol=0), key
    assert maps.drawing.cbar.ax.get_ylabel().count("[-]") == 1 and "psi" in maps.drawing.cbar.ax.get_ylabel()
    ref = {"T": P0.T, "t_k": P0.t_k, "speed": P0.v_diz, "rope_length": P0.l, "load": P0.m2}
    assert list(maps.drawing.star.get_xdata()) == [ref[xn]] and list(maps.drawing.star.get_ydata()) == [ref[yn]]
    at_ref = getattr(solve(P0, case, liftoff=kw) if case == "liftoff" else solve(P0, case), "summary")
    assert f"= {getattr(at_ref, quantity):.3f}" in maps.readout.value, key
    if case == "liftoff":
        # grey exactly where the slider rules give b2 v >= m2 g (b2 ∝ 1/l)
        V, L = np.meshgrid(xs, ys)
        assert np.array_equal(mask, P0.b2 * P0.l / L * V >= P0.m2 * P0.g)
        assert outside.sum() > 0
print("map update times [ms]:", [round(t) for t in maps.update_times_ms])

# -- section 4 and 5: the numbers of the paper's claim --------------------------------
assert round(numbers["sigma_static_implied"] / 1e6, 2) == 72.34
assert round(numbers["psi_paper_implied"], 3) == 1.115
assert round(100 * numbers["margin"], 2) == 3.07
assert round(numbers["psi_lifting"], 3) == 1.473 and round(numbers["step"]["psi"], 3) == 1.473
assert round(numbers["ratio_model"], 3) == 1.421 and round(numbers["sigma_k_model"] / 1e6, 2) == 56.76
assert numbers["hoisting_class"] == st.hoisting_class_from_deflection(P0.m2 * P0.g * (1 / P0.c1 + 1 / P0.c_ue))
claim = paper_claim_table(numbers).to_string()
for text in ("72.34 MPa", "1.115", "1.473", "1.421", "56.76 MPa", "3.07 %", "1.526 / 1.506", "1.281 / 1.271"):
    assert text in claim, text
readings = paper_readings(numbers).to_string()
assert "17.55 MPa" in readings and "54.79 MPa" in readings
why = st.where_1_15_comes_from()
table = where_1_15_table()
assert list(table["code"]) == list(why) and list(table["where 1.15 comes from"]) == list(why.values())

# -- export: PNG, PDF, SVG and CSV with the parameters in them -------------------------
folder = Path(os.environ["CRANE_EXPORT_DIR"])
speeds.set(speed=0.3)
written = speeds.export_bar.export()
assert sorted(p.suffix for p in written) == [".csv", ".pdf", ".png", ".svg"], written
assert all(p.parent == folder and p.stat().st_size > 0 for p in written)
png = next(p for p in written if p.suffix == ".png")
assert "speed-0.3m" in png.name, png.name
with Image.open(png) as image:
    meta = json.loads(image.info["Description"])
assert abs(meta["v_diz"] - 0.3) < 1e-12 and meta["drive_class"] == "HD1"
assert abs(meta["F_din"] - P0.varied(speed=0.3).F_din) < 1e-9
assert b'"v_diz": 0.3' in next(p for p in written if p.suffix == ".pdf").read_bytes()
assert '"v_diz": 0.3' in next(p for p in written if p.suffix == ".svg").read_text(encoding="utf-8")
csv = next(p for p in written if p.suffix == ".csv").read_text(encoding="utf-8")
assert "# v_diz = 0.3" in csv and "EN 13001-2 HC1" in csv and "liftoff_speed_psi_rope" in csv

maps.choice.value = "liftoff_rope"
written = maps.export_bar.export()
assert sorted(p.suffix for p in written) == [".csv", ".pdf", ".png", ".svg"], written
png = next(p for p in written if p.suffix == ".png")
assert "map_liftoff_rope" in png.name
with Image.open(png) as image:
    meta = json.loads(image.info["Description"])
assert meta["map"] == "liftoff_rope" and meta["drive"] == "speed" and meta["quantity"] == "psi_rope"
csv = next(p for p in written if p.suffix == ".csv").read_text(encoding="utf-8")
assert "# x = 'speed 0.02..0.4 m/s'" in csv and "psi_rope" in csv and "rope_length" in csv

written = bars.export_bar.export()
csv = next(p for p in written if p.suffix == ".csv").read_text(encoding="utf-8")
assert "psi_girder" in csv and "# c_ue = 625000.0" in csv
speeds.set(speed=0.14)
maps.choice.value = "lifting"

print("median update times [ms]:", {"speed": round(float(np.median(speeds.update_times_ms)), 1),
                                    "maps": round(float(np.median(maps.update_times_ms)), 1)})
