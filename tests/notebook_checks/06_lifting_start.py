# Checks for notebooks/06_lifting_start.ipynb, run in its kernel after the notebook.
# The explorers are `explorer` (LiftingExplorer) and `rk4` (RK4Explorer).
import json
import os
from pathlib import Path

import numpy as np
from PIL import Image

from crane.analysis.motion import girder_stress, lifting_clearance
from crane.numerics.rk4_stability import stiffest_mode
from crane.physics.model import CraneModel
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import default_t_end, solve

P0 = CraneParameters.from_table1()


def _independent(**values):
    """The slider set solved here, not by the explorer."""
    q = P0.varied(**values)
    return q, solve(q, "lifting", t_end=default_t_end(q, "lifting")).summary


# -- a shorter T raises the lifting peak -------------------------------------------
explorer.variant.value = "paper"
explorer.set(T=1.5, rope_length=1.5, load=250.0, speed=0.14)
y_ref = np.array(explorer.drawing.q1_line.get_ydata())
_, s_ref = _independent()
assert abs(y_ref.max() - s_ref.q1_max_m * 1e3) < 2e-3, (y_ref.max(), s_ref.q1_max_m)
assert f"{s_ref.q1_max_m * 1e3:.3f} mm" in explorer.readout.value

explorer.set(T=0.75)
_, s_short = _independent(T=0.75)
y_short = np.array(explorer.drawing.q1_line.get_ydata())
assert s_short.q1_max_m > s_ref.q1_max_m * 1.25
assert y_short.max() > y_ref.max() + 0.5, (y_short.max(), y_ref.max())    # mm, plotted
assert abs(y_short.max() - s_short.q1_max_m * 1e3) < 2e-3
text = explorer.readout.value
assert f"{s_short.q1_max_m * 1e3:.3f} mm at t = {s_short.t_q1_max_s:.3f} s" in text, text
assert f"{s_short.psi_girder:.3f}" in text and f"{s_short.psi_rope:.3f}" in text
assert f"{girder_stress(s_short.q1_max_m) / 1e6:.2f} MPa" in text
assert "80.64 MPa" in text  # the calibration is stated beside the stress
explorer.set(T=1.5)

# -- a longer rope: softer, the paper's girder curve unchanged, the rope force changed --
S_ref = np.array(explorer.drawing.S_line.get_ydata())
q2_ref = np.array(explorer.drawing.q2_line.get_ydata())
explorer.set(rope_length=2.0)
q_long, s_long = _independent(rope_length=2.0)
assert q_long.c_ue < P0.c_ue
assert f"{q_long.c_ue * 1e-5:.3f} kN/cm" in explorer.readout.value
y_long = np.array(explorer.drawing.q1_line.get_ydata())
assert y_long.shape == y_ref.shape
assert np.max(np.abs(y_long - y_ref)) <= 1e-12 * np.max(np.abs(y_ref)), np.max(np.abs(y_long - y_ref))
S_long = np.array(explorer.drawing.S_line.get_ydata())
assert np.max(np.abs(S_long - S_ref)) > 1e-3  # kN
assert np.max(S_long) > np.max(S_ref)          # a softer rope lets the load swing further
assert np.max(np.abs(np.array(explorer.drawing.q2_line.get_ydata()) - q2_ref)) > 1e-3  # mm
assert abs(np.max(S_long) - s_long.rope_force_max_N * 1e-3) < 2e-4
# Try this 2: with Table 1's H = 2 m a 2 m rope puts the load on the floor, and the readout says so in red
floor = lifting_clearance(explorer.result)
assert not floor["hangs"] and floor["rope_advice_m"] == 1.95
assert (f"the load starts {-floor['start_m'] * 1e3:.1f} mm below the floor" in explorer.readout.value
        and "color:#c00" in explorer.readout.value)
explorer.set(rope_length=1.95)
assert "below the floor" not in explorer.readout.value
explorer.set(rope_length=1.5)

# -- a heavier load raises the static deflection: the static line moves -------------
static_ref = explorer.drawing.static_line.get_ydata()[0]
explorer.set(load=500.0)
q_heavy, s_heavy = _independent(load=500.0)
static_heavy = explorer.drawing.static_line.get_ydata()[0]
assert abs(static_ref - P0.q1_static * 1e3) < 1e-12
assert abs(static_heavy - q_heavy.q1_static * 1e3) < 1e-12 and static_heavy > 1.9 * static_ref
assert f"{q_heavy.q1_static * 1e3:.3f} mm" in explorer.readout.value
explorer.set(load=250.0)

# -- the rope-loaded toggle: now the girder curve answers to the rope length ---------
explorer.variant.value = "rope-loaded"
explorer.set(rope_length=0.5)
y_a = np.array(explorer.drawing.q1_line.get_ydata())
explorer.set(rope_length=2.0)
y_b = np.array(explorer.drawing.q1_line.get_ydata())
assert np.max(np.abs(y_a - y_b)) > 1e-3, np.max(np.abs(y_a - y_b))   # mm
ref_b = solve(P0.varied(rope_length=2.0), "lifting", variant="rope-loaded").x[0] * 1e3
assert np.allclose(y_b, ref_b, rtol=1e-12, atol=1e-12)
assert "rope-loaded" in explorer.readout.value and "extension" in explorer.readout.value
assert "extension" in explorer.fig.get_suptitle()

# -- export: PNG, PDF, SVG and CSV with the parameters in them ----------------------
written = explorer.export_bar.export()
suffixes = sorted(p.suffix for p in written)
assert suffixes == [".csv", ".pdf", ".png", ".svg"], suffixes
folder = Path(os.environ["CRANE_EXPORT_DIR"])
assert all(p.parent == folder and p.exists() and p.stat().st_size > 0 for p in written)
png = next(p for p in written if p.suffix == ".png")
assert "rope_length-2m" in png.name and "rope-loaded" in png.name, png.name
with Image.open(png) as image:
    meta = json.loads(image.info["Description"])
assert meta["variant"] == "rope-loaded" and abs(meta["c_ue"] - P0.c_ue * 1.5 / 2.0) < 1e-6
assert abs(meta["l"] - 2.0) < 1e-12
svg = next(p for p in written if p.suffix == ".svg").read_text(encoding="utf-8")
assert '"c_ue": 468750.0' in svg
pdf = next(p for p in written if p.suffix == ".pdf").read_bytes()
assert b'"variant": "rope-loaded"' in pdf
csv = next(p for p in written if p.suffix == ".csv").read_text(encoding="utf-8")
assert "# c_ue = 468750.0" in csv and "q1_m" in csv and "rope_force_N" in csv
explorer.variant.value = "paper"
explorer.set(rope_length=1.5)

# -- RK4 beside the exact solution ----------------------------------------------------
mode = stiffest_mode(CraneModel(P0, "lifting"))
assert abs(rk4.stiffest["omega_max"] - np.sqrt(P0.c1 / P0.m1)) < 1e-6
rk4.set(dt=1.0)
t = np.array(rk4.drawing.rk4_line.get_xdata())
exact = solve(P0, "lifting", t_end=0.3, dt=1e-3)
assert len(t) == len(exact.t) and np.allclose(t, exact.t)
err = np.max(np.abs(np.array(rk4.drawing.rk4_line.get_ydata()) - exact.x[0] * 1e3))
assert 1e-8 < err < 1e-4, err  # mm: accurate, but not the exact solution itself
assert "stable" in rk4.readout.value and "unstable" not in rk4.readout.value
rk4.set(dt=0.5)
err_half = np.max(np.abs(np.array(rk4.drawing.rk4_line.get_ydata()) - solve(P0, "lifting", t_end=0.3, dt=5e-4).x[0] * 1e3))
assert 12 < err / err_half < 20, err / err_half   # fourth order: halving h divides the error by 16
slope = np.polyfit(np.log(rk4.steps[:8]), np.log(rk4.errors[:8]), 1)[0]
assert abs(slope - 4) < 0.2, slope
limit_ms = mode["h_limit"] * 1e3
assert 16.4 < limit_ms < 16.6
assert f"{limit_ms:.2f} ms" in rk4.readout.value
rk4.set(dt=round(limit_ms - 0.6, 1))
assert rk4.stable and "unstable" not in rk4.readout.value
rk4.set(dt=round(limit_ms + 0.6, 1))
assert not rk4.stable and "unstable" in rk4.readout.value and rk4.drawing.status_text.get_text() == "unstable"
lo, hi = rk4.drawing.ax_t.get_ylim()
assert np.all(np.isfinite(rk4.drawing.rk4_line.get_ydata()))
rk4.set(dt=20.0)
assert "unstable" in rk4.readout.value
rk4.set(dt=1.0)

times = {"lifting": float(np.median(explorer.update_times_ms)), "rk4": float(np.median(rk4.update_times_ms))}
print("median update times [ms]:", {k: round(v, 1) for k, v in times.items()})
