# Checks of notebook 05, run in its kernel after the notebook (tests/notebooks/test_notebooks.py).
import json as _json
import re as _re

import numpy as _np
from PIL import Image as _Image

from crane.params.parameters import CraneParameters as _CP
from crane.numerics.solvers import solve as _solve

_p = _CP.from_table1()

# Table 1: 0.227 m/s at T, drum stop at 5.83 s
_text = _re.sub("<[^>]+>", " ", explorer.readout.value)
assert "0.227" in _text and "616 N" in _text and "2904.7 N" in _text and "5.83 s" in _text, _text

explorer.set(T=0.8, t_k=2.5, speed=0.25)
_q = _p.varied(T=0.8, t_k=2.5, speed=0.25)
assert abs(_q.F_din - 0.25 / 0.8 * (250 + 10464.2857)) < 0.01
assert abs(_q.F_k - (250 * 9.81 + 0.25 / 2.5 * (250 + 303.5714))) < 0.01
_t, _F = explorer.drawing.lines["F_p"].get_data()
assert abs(_F[0] - (_q.Q + _q.F_din) / 1e3) < 1e-12 and abs(_F[-1] - _q.Q / 1e3) < 1e-12
_lift = _solve(_q, "lifting", t_end=3.0, dt=1e-3)
assert _np.allclose(explorer.drawing.lines["q3dot_lift"].get_ydata(), _lift.x[5], rtol=0, atol=1e-12)
# the diamond: the momentum balance, close to the simulated speed at T
_xT, _yT = explorer.drawing.lines["momentum_T"].get_data()
_vT = 2 / 3 * _q.F_din * 0.8 / (_q.m2 + _q.m3_lifting)
assert abs(_xT[0] - 0.8) < 1e-12 and abs(_yT[0] - _vT) < 1e-12
assert abs(_np.interp(0.8, _lift.t, _lift.x[5]) / _vT - 1) < 0.03
assert abs(_lift.x[5, -1] / _vT - 1) < 1e-4
# braking: the drum stops at 5.83 t_k, the simulation agrees
_stop = (_q.m2 + _q.m3_braking) * 0.25 / (_q.F_k - _q.m2 * _q.g)
assert abs(_stop - 5.835 * 2.5) < 0.01
_brake = _solve(_q, "braking", t_end=max(8.0, 1.15 * _stop), dt=1e-3)
assert abs(explorer.drawing.lines["stop"].get_xdata()[0] - _brake.summary.drum_stop_s) < 1e-9
assert abs(_brake.summary.drum_stop_s - _stop) < 0.01
assert _np.allclose(explorer.drawing.lines["q3dot_brake"].get_ydata(), _brake.x[5], rtol=0, atol=1e-12)
_text = _re.sub("<[^>]+>", " ", explorer.readout.value)
assert f"{_brake.summary.drum_stop_s:.2f} s" in _text
assert f"{1.5 * (_q.m2 + _q.m3_lifting) * 0.25 / 0.8:.0f} N" in _text
assert f"{_q.m2 * _q.g + (_q.m2 + _q.m3_braking) * 0.25 / 2.5:.1f} N" in _text
assert explorer.drawing.axes[0][1].get_xlim()[1] >= _brake.summary.drum_stop_s   # the stop is on screen
assert len(explorer.update_times_ms) == 3

# export with the parameters in every file
_files = explorer.export_bar.export()
assert sorted(f.suffix for f in _files) == [".csv", ".pdf", ".png", ".svg"]
assert all("T-0.8s" in f.name and "t_k-2.5s" in f.name and "speed-0.25mps" in f.name for f in _files), _files
_meta = _json.loads(_Image.open(next(f for f in _files if f.suffix == ".png")).text["Description"])
assert abs(_meta["F_din"] - _q.F_din) < 1e-9 and abs(_meta["F_k"] - _q.F_k) < 1e-9
assert b"F_din" in next(f for f in _files if f.suffix == ".pdf").read_bytes()
assert "F_din" in next(f for f in _files if f.suffix == ".svg").read_text()
_csv = next(f for f in _files if f.suffix == ".csv").read_text()
# the header: 13 significant digits (no float noise) and the unit; it reads back within 1e-12
from crane.figures.exports import read_header as _read_header
_head = _read_header(next(f for f in _files if f.suffix == ".csv"))
assert _head["F_din"][1] == "N" and abs(_head["F_din"][0] - _q.F_din) <= 1e-12 * abs(_q.F_din), _head["F_din"]
assert "lifting_q3_dot_m_s" in _csv
print("05_drive_and_brake_forces checks passed")
