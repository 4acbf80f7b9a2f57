# Runs in the kernel of notebooks/01_mass_reduction.ipynb after it has executed.
# Moves the sliders as a student would and checks the plotted physics against
# independent solutions; then checks the export button.
import json as _json
import os as _os
import re as _re
from pathlib import Path as _Path

import numpy as _np
from PIL import Image as _Image

from crane.numerics.solvers import solve as _solve


def _readout_numbers():
    return [float(x) for x in _re.findall(r"<b>([-0-9.]+)", explorer.readout.value)]


_base = CraneParameters.from_table1()

# the default reproduces Table 1: m1 = 75 kg, f1 = 25.27 Hz, psi = 1.473
assert abs(explorer.values["m1"] - 75.0) < 1e-3
_n = _readout_numbers()
assert abs(_n[0] - 75.0) < 0.05 and abs(_n[1] - 25.27) < 0.005 and abs(_n[-1] - 1.473) < 5e-4, _n

# a heavier trolley lowers the girder frequency by the root of the mass ratio
_f0 = explorer.drawing.marker.get_ydata()[0]
_m1_0 = 0.493 * explorer.sliders["m_nk"].value
explorer.set(m_kol=225.0)
_m1 = _m1_0 + 225.0
assert abs(explorer.drawing.marker.get_xdata()[0] - _m1) < 1e-9
assert abs(explorer.drawing.marker.get_ydata()[0] / _f0 - _np.sqrt(_m1_0 / _m1)) < 1e-12
assert abs(_readout_numbers()[1] - _np.sqrt(_base.c1 / _m1) / (2 * _np.pi)) < 0.005

# the plotted girder curve is the paper's model with that m1, solved independently
_ref = _solve(_base.with_values(m1=_m1), "lifting", t_end=0.5, dt=5e-4)
_np.testing.assert_allclose(explorer.drawing.line.get_xdata(), _ref.t)
_np.testing.assert_allclose(explorer.drawing.line.get_ydata(), _ref.x[0] * 1e3, rtol=1e-10)
assert abs(_readout_numbers()[-1] - _ref.summary.psi_girder) < 5e-4
assert _ref.summary.psi_girder > 1.55        # lighter damping ratio, larger overshoot

# "delta kept": b1 follows m1 by eq. (4); zeta and hence psi stay (nearly) those of Table 1
explorer.set(damping="delta")
_b1 = formulas.girder_damping(_m1, _base.c1, formulas.log_decrement(_base.b1, _base.m1, _base.c1))
_ref_delta = _solve(_base.with_values(m1=_m1, b1=float(_b1)), "lifting", t_end=0.5, dt=5e-4)
_np.testing.assert_allclose(explorer.drawing.line.get_ydata(), _ref_delta.x[0] * 1e3, rtol=1e-10)
assert abs(explorer.values["zeta"] - formulas.damping_ratio(_base.b1, _base.m1, _base.c1)) < 1e-4
assert abs(explorer.values["psi"] - 1.473) < 1e-3

# the factor dropdown: 1/2 instead of 0.493
explorer.set(m_kol=0.0, damping="b1", factor=0.5)
assert abs(explorer.values["m1"] - 0.5 * explorer.sliders["m_nk"].value) < 1e-9

# export: PNG, PDF, SVG and CSV with the parameters in them
_written = explorer.export_bar.export()
assert sorted(f.suffix for f in _written) == [".csv", ".pdf", ".png", ".svg"], _written
assert all(_Path(f).parent == _Path(_os.environ["CRANE_EXPORT_DIR"]) for f in _written)
assert all("m_kol-0kg" in f.name and "factor-0.5" in f.name for f in _written)
_png = next(f for f in _written if f.suffix == ".png")
_meta = _json.loads(_Image.open(_png).text["Description"])
assert abs(_meta["m1"] - explorer.values["m1"]) < 1e-9 and _meta["b1"] == _base.b1
_csv = next(f for f in _written if f.suffix == ".csv").read_text()
assert f"# m1 = {explorer.values['m1']!r}" in _csv and "q1_m" in _csv
assert b"crane-dynamics" in next(f for f in _written if f.suffix == ".pdf").read_bytes()
assert "m1" in next(f for f in _written if f.suffix == ".svg").read_text()
# a second export does not overwrite the first
_again = explorer.export_bar.export()
assert not set(_again) & set(_written)
print("01 checks passed")
