# Checks for notebooks/07_braking_lowering.ipynb, run in its kernel after the notebook.
# The explorer is `explorer` (BrakingExplorer).
import json
import os
from pathlib import Path

import numpy as np
from PIL import Image

from crane.analysis.stress import paper_stress_comparison
from crane.analysis.motion import braking_height, girder_stress, ground_advice, ground_clearance
from crane.figures.exports import read_header
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import default_t_end, solve
from crane.notebook.widgets import SLIDERS

P0 = CraneParameters.from_table1()


def _independent(**values):
    q = P0.varied(**values)
    return q, solve(q, "braking", t_end=default_t_end(q, "braking"))


# -- the drum stop marker moves with t_k ---------------------------------------------
explorer.variant.value = "paper"
explorer.set(t_k=1.0, rope_length=1.5, load=250.0, speed=0.14)
_, r1 = _independent()
stop1 = r1.summary.drum_stop_s
assert 5.8 < stop1 < 5.9, stop1
x1 = explorer.drawing.stop_lines[0].get_xdata()[0]
assert abs(x1 - stop1) < 1e-9, (x1, stop1)
assert f"{stop1:.3f} s" in explorer.readout.value
assert "braking, then held" in explorer.readout.value
phases = explorer.result.frame["phase"]
assert set(phases) == {"braking", "held"}
assert abs(phases.index[phases == "held"][0] - stop1) < 2e-3

explorer.set(t_k=2.0)
_, r2 = _independent(t_k=2.0)
stop2 = r2.summary.drum_stop_s
x2 = explorer.drawing.stop_lines[0].get_xdata()[0]
assert abs(x2 - stop2) < 1e-9 and x2 > x1 + 5.0, (x1, x2)
assert abs(stop2 / 2.0 - stop1 / 1.0) < 1e-3 * stop1  # the stop scales with t_k
assert all(abs(line.get_xdata()[0] - stop2) < 1e-9 for line in explorer.drawing.stop_lines)
assert abs(explorer.drawing.held_spans[0].get_x() - stop2) < 1e-9
assert explorer.drawing.ax_q1.get_xlim()[1] > stop2 + 1.0           # the run covers the stop
assert abs(explorer.drawing.tk_line.get_xdata()[0] - 2.0) < 1e-12
assert f"{stop2:.3f} s" in explorer.readout.value
# and the plotted drum speed is zero after the marker, positive before
t = np.array(explorer.drawing.q3dot_line.get_xdata())
v = np.array(explorer.drawing.q3dot_line.get_ydata())
assert np.all(v[t > stop2 + 1e-3] == 0.0) and np.all(v[t < stop2 - 0.05] > 0)
explorer.set(t_k=1.0)

# -- the plotted girder curve and readout are the independent solution ----------------
y = np.array(explorer.drawing.q1_line.get_ydata())
assert np.allclose(y, r1.x[0] * 1e3, rtol=1e-12, atol=0)
s = r1.summary
text = explorer.readout.value
assert f"{s.q1_max_m * 1e3:.3f} mm at t = {s.t_q1_max_s:.3f} s" in text
assert f"{s.psi_girder:.3f}" in text
assert f"{girder_stress(s.q1_max_m) / 1e6:.2f} MPa" in text

# -- the comparison of the two cases -----------------------------------------------------
cmp = paper_stress_comparison(P0)
assert abs(cmp["ratio_model"] - 1.421) < 5e-4 and abs(cmp["sigma_braking_model_Pa"] - 56.76e6) < 0.01e6
assert f"{cmp['ratio_model']:.3f}" in text and "1.333" in text
assert f"{cmp['sigma_braking_model_Pa'] / 1e6:.2f} MPa" in text

# -- rope length: the paper's girder curve and drum stop stay, the rope force changes ---
# (while the brake slips; once it holds, m3 rides with the girder and the rope couples in)
S_ref = np.array(explorer.drawing.S_line.get_ydata())
explorer.set(rope_length=0.5)
t_plot = np.array(explorer.drawing.q1_line.get_xdata())
slipping = t_plot < stop1
y_short = np.array(explorer.drawing.q1_line.get_ydata())
assert np.max(np.abs(y_short[slipping] - y[slipping])) <= 1e-12 * np.max(y)
assert 0 < np.max(np.abs(y_short - y)) < 1e-2   # mm: the ring-down after the stop moves a little
assert abs(explorer.drawing.stop_lines[0].get_xdata()[0] - stop1) < 1e-6
S_short = np.array(explorer.drawing.S_line.get_ydata())
assert S_short.shape == S_ref.shape and np.max(np.abs(S_short - S_ref)) > 1e-4  # kN

# -- a heavier load: the static line moves up, the stop comes sooner -------------------
explorer.set(rope_length=1.5, load=500.0)
q_heavy, r_heavy = _independent(load=500.0)
assert abs(explorer.drawing.static_line.get_ydata()[0] - q_heavy.q1_static * 1e3) < 1e-12
assert abs(explorer.drawing.stop_lines[0].get_xdata()[0] - r_heavy.summary.drum_stop_s) < 1e-9
assert r_heavy.summary.drum_stop_s < stop1
explorer.set(load=250.0)

# -- rope-loaded extension: the girder curve responds to the rope length ----------------
explorer.variant.value = "rope-loaded"
explorer.set(rope_length=0.5)
y_a = np.array(explorer.drawing.q1_line.get_ydata())
explorer.set(rope_length=2.0)
y_b = np.array(explorer.drawing.q1_line.get_ydata())
q_b = P0.varied(rope_length=2.0)
ref_b = solve(q_b, "braking", variant="rope-loaded", t_end=default_t_end(q_b, "braking"))
assert np.allclose(y_b, ref_b.x[0] * 1e3, rtol=1e-12, atol=0)
assert ref_b.summary.psi_girder < 1.01 < s.psi_girder   # the girder now carries the rope force
early = np.array(explorer.drawing.q1_line.get_xdata()) < 1.0    # while the brake slips
assert np.max(np.abs(y_a[early] - y_b[early])) > 1e-4  # mm: and the rope length matters

# -- export: PNG, PDF, SVG and CSV with the parameters in them ---------------------------
explorer.variant.value = "paper"
explorer.set(rope_length=1.5, t_k=2.0)
written = explorer.export_bar.export()
assert sorted(p.suffix for p in written) == [".csv", ".pdf", ".png", ".svg"]
assert all(p.parent == Path(os.environ["CRANE_EXPORT_DIR"]) for p in written)
png = next(p for p in written if p.suffix == ".png")
assert png.name.startswith("braking_t_k-2s"), png.name
with Image.open(png) as image:
    meta = json.loads(image.info["Description"])
assert meta["t_k"] == 2.0 and abs(meta["F_k"] - P0.varied(t_k=2.0).F_k) < 1e-9 and meta["variant"] == "paper"
csv_path = next(p for p in written if p.suffix == ".csv")
csv = csv_path.read_text(encoding="utf-8")
assert "# t_k = 2.0 s\n" in csv and "# H = 13.5 m\n" in csv and "# variant = 'paper'\n" in csv and "held" in csv
header = read_header(csv_path)
assert header["F_k"][1] == "N" and abs(header["F_k"][0] - P0.varied(t_k=2.0).F_k) <= 1e-12 * P0.F_k, header["F_k"]
# the status line names the real folder (absolute) and the button keeps its label and icon
folder = str(Path(os.environ["CRANE_EXPORT_DIR"]).resolve())
assert folder in explorer.export_bar.status.value and png.name in explorer.export_bar.status.value
assert explorer.export_bar.button.description == "Export PNG, PDF, SVG, CSV"
assert explorer.export_bar.button.icon == "download"
assert b'"t_k": 2.0' in next(p for p in written if p.suffix == ".pdf").read_bytes()
assert '"t_k": 2.0' in next(p for p in written if p.suffix == ".svg").read_text(encoding="utf-8")
explorer.set(t_k=1.0)

# -- the floor: the default H leaves room for every slider extreme ------------------------
import itertools
import re

H0 = braking_height(P0)
assert H0 == 13.5 and explorer.sliders["H"].value == H0, (H0, explorer.sliders["H"].value)
BOX = ("t_k", "rope_length", "load", "speed")
corners = list(itertools.product(*[(SLIDERS[n].min, SLIDERS[n].max) for n in BOX]))
assert len(corners) == 16
lowest = {}
for corner in corners:
    explorer.set(**dict(zip(BOX, corner)))
    assert explorer.result.params.H == H0
    lowest[corner] = explorer.result.summary.load_height_min_m
    assert lowest[corner] >= 0 and "below the ground" not in explorer.readout.value, (corner, lowest[corner])
worst = min(lowest, key=lowest.get)
assert worst == (5.0, 2.0, 25.0, 0.5) and lowest[worst] < 0.1, (worst, lowest[worst])  # the margin is small
# on Table 1's floor the same run goes through the ground, and the readout says what to change
explorer.set(**dict(zip(BOX, worst)), H=2.0)
text = re.sub("<[^>]+>", "", explorer.readout.value)
c = ground_clearance(explorer.result)
assert c["lowest_m"] < -11.0, c
assert f"below the ground by {-c['lowest_m']:.3f} m: raise H to at least 13.5 m" in text, text
explorer.set(H=13.5)
assert "below the ground" not in explorer.readout.value

# -- the notebook's text: its numbers are what the package computes --------------------
explorer.set(t_k=1.0, rope_length=1.5, load=250.0, speed=0.14, H=2.0)
nb = json.loads(Path("07_braking_lowering.ipynb").read_text(encoding="utf-8"))
md = "\n".join("".join(cell["source"]) for cell in nb["cells"] if cell["cell_type"] == "markdown")
table1 = ground_clearance(explorer.result)
assert f"sinks by about $v\\,t_{{stop}}/2$, in proportion to $v\\,t_k$: {table1['sink_m']:.2f} m with Table 1" in md
assert f"leaves {table1['start_m']:.2f} m under the 1.5 m rope" in md
assert table1["lowest_m"] >= 0  # Table 1's own run fits on Table 1's floor
# the first slider steps that go below Table 1's floor, as the text says
for name, fine, bad in (("t_k", 1.2, 1.25), ("speed", 0.16, 0.17), ("rope_length", 1.55, 1.6)):
    explorer.set(**{name: fine})
    assert explorer.result.summary.load_height_min_m >= 0, name
    explorer.set(**{name: bad})
    assert explorer.result.summary.load_height_min_m < 0 and "below the ground" in explorer.readout.value, name
    explorer.set(t_k=1.0, rope_length=1.5, load=250.0, speed=0.14)
assert "not from $t_k = 1.25$ s,\n$v = 0.17$ m/s or $l = 1.6$ m on" in md
q_slow, r_slow = _independent(t_k=5.0, speed=0.5, load=25.0, rope_length=2.0)
slow = ground_clearance(r_slow)
assert f"sinks {slow['sink_m']:.2f} m in the {r_slow.summary.drum_stop_s:.1f} s until the drum stops" in md
assert f"up to {slow['sink_m']:.1f} m at the sliders'" in md
# Try this 1 and 2: t_k = 2 s on the explorer's floor, then on Table 1's
explorer.set(t_k=2.0, H=H0)
c13 = ground_clearance(explorer.result)
assert f"sinks twice as far as with Table 1, {c13['sink_m']:.2f} m (from {c13['start_m']:.2f} m to " \
       f"{c13['lowest_m']:.2f} m above the explorer's floor at $H = 13.5$ m)" in md
explorer.set(H=2.0)
c2 = ground_clearance(explorer.result)
advice = dict(ground_advice(explorer.result))
assert f"The load starts {c2['start_m']:.2f} m above the floor and sinks {c2['sink_m']:.2f} m" in md
assert f"**{-c2['lowest_m']:.3f} m below the ground**" in md
assert (f"raise $H$ to at least {advice['H']:.1f} m (the run needs {c2['H_needed_m']:.2f} m), or shorten $t_k$ to\n"
        f"   {advice['t_k']:.2f} s, or lower the speed to {advice['speed']:.2f} m/s, or shorten the rope to "
        f"{advice['rope_length']:.2f} m") in md
text = re.sub("<[^>]+>", "", explorer.readout.value)
assert (f"below the ground by {-c2['lowest_m']:.3f} m: raise H to at least {advice['H']:.1f} m, or shorten tk to "
        f"{advice['t_k']:.2f} s, or lower the speed to {advice['speed']:.2f} m/s, or shorten the rope to "
        f"{advice['rope_length']:.2f} m") in text, text
for name, value in advice.items():  # each change alone brings the load back above the ground
    explorer.set(**{name: value})
    assert explorer.result.summary.load_height_min_m >= 0 and "below the ground" not in explorer.readout.value, name
    explorer.set(t_k=2.0, rope_length=1.5, speed=0.14, H=2.0)
# Try this 4: double the speed sinks as far as doubling t_k
explorer.set(t_k=1.0, speed=0.28)
assert abs(ground_clearance(explorer.result)["lowest_m"] - c2["lowest_m"]) < 5e-4
assert f"the load ends **{-c2['lowest_m']:.3f} m below the ground**" in md
assert "below the ground" in explorer.readout.value   # on Table 1's floor, as the answer says
explorer.set(t_k=1.0, rope_length=1.5, load=250.0, speed=0.14, H=H0)

print("median update time [ms]:", round(float(np.median(explorer.update_times_ms)), 1))
