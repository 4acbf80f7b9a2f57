# Checks of notebook 03, run in its kernel after the notebook (tests/notebooks/test_notebooks.py).
import json as _json
import os as _os
import re as _re

import numpy as _np
from PIL import Image as _Image

from crane.params.parameters import CraneParameters as _CP
from crane.numerics.solvers import solve as _solve

_p = _CP.from_table1()


def _girder_decay(t, m1, c1, zeta, x0):
    """Exact free decay written out here, independent of crane.physics.decay."""
    wn = _np.sqrt(c1 / m1)
    wd = wn * _np.sqrt(1 - zeta**2)
    return x0 * _np.exp(-zeta * wn * t) * (_np.cos(wd * t) + zeta / _np.sqrt(1 - zeta**2) * _np.sin(wd * t))


# Table 1's girder: the decay shows δ = 3.666, eq. (4) gives b1 15.8 % too big
_text = _re.sub("<[^>]+>", " ", explorer.readout.value)
assert "3.666" in _text and "3.166" in _text and "+15.8 %" in _text, _text
assert abs(explorer.psi_lifting - _solve(_p, "lifting").summary.psi_girder) < 1e-12

# a student sets a realistic girder
explorer.set(zeta=0.03, m1=120.0)
_b1 = 2 * 0.03 * _np.sqrt(_p.c1 * 120.0)
_x = _girder_decay(explorer.t, 120.0, _p.c1, 0.03, _p.q1_static)
assert _np.allclose(explorer.drawing.lines["decay"].get_ydata(), _x * 1e3, rtol=0, atol=1e-12)
_tp, _xp = explorer.drawing.lines["peaks"].get_data()
_delta = 2 * _np.pi * 0.03 / _np.sqrt(1 - 0.03**2)
assert len(_tp) >= 5
assert _np.allclose(_np.log(_xp[:-1] / _xp[1:]), _delta, rtol=1e-4)
_Td = 2 * _np.pi / (_np.sqrt(_p.c1 / 120.0) * _np.sqrt(1 - 0.03**2))
assert _np.allclose(_np.diff(_tp), _Td, rtol=1e-4)
_text = _re.sub("<[^>]+>", " ", explorer.readout.value)
assert f"{_delta:.3f}" in _text and "+0.0 %" in _text, _text
_psi = _solve(_p.with_values(m1=120.0, b1=_b1), "lifting").summary.psi_girder
assert f"{_psi:.3f}" in _text and _psi > 1.7
assert len(explorer.update_times_ms) == 2

# heavy damping at the slider's end still gives a measurement
explorer.set(zeta=0.7)
assert abs(explorer.measurement.delta - 2 * _np.pi * 0.7 / _np.sqrt(1 - 0.49)) < 1e-4

# export: PNG/PDF/SVG/CSV with the girder's parameters in them
_files = explorer.export_bar.export()
assert sorted(f.suffix for f in _files) == [".csv", ".pdf", ".png", ".svg"]
assert all(str(f).startswith(_os.environ["CRANE_EXPORT_DIR"]) for f in _files)
assert all("zeta-0.7" in f.name and "m1-120kg" in f.name for f in _files)  # m1 = 120 kg, not 1120
_meta = _json.loads(_Image.open(next(f for f in _files if f.suffix == ".png")).text["Description"])
assert abs(_meta["zeta"] - 0.7) < 1e-12 and abs(_meta["m1"] - 120.0) < 1e-12
assert b"delta_measured" in next(f for f in _files if f.suffix == ".pdf").read_bytes()
assert "delta_measured" in next(f for f in _files if f.suffix == ".svg").read_text()
_csv = next(f for f in _files if f.suffix == ".csv").read_text()
assert "# zeta = 0.7" in _csv and "t_s,x_m" in _csv
print("03_damping checks passed")
