# In-kernel checks of notebook 10, appended to it by tests/notebooks/test_notebooks.py.
import math as _math
import os as _os
from pathlib import Path as _Path

from crane.analysis import standards as _st

_e = crane
assert _e.error == "" and _e.design.name == "workshop crane 5 t x 16 m"
_a = _e.assessment
assert _a["hoisting_class"]["class"] == "HC4" and _a["v_h_m_s"] == 0.02
assert "1.214" in _e.readout.value and "HC4" in _e.readout.value
# the figure shows the run and the curves of this crane
assert len(_e.drawing.girder_line.get_xdata()) > 100 and _e.drawing.model_points.get_xdata()[0] == 0.02
# a field the reader refuses: one line in the readout, the last good crane kept
_e.fields[("rope", "diameter_mm")].value = 500.0
assert "rope.diameter_mm must be between 1 and 80 mm, got 500 mm" in _e.error and "refused" in _e.readout.value
assert _e.design.name == "workshop crane 5 t x 16 m"
_e.fields[("rope", "diameter_mm")].value = 12.0
assert _e.error == ""
# HD1: the full speed, the code's and the model's factors rise
_e.fields[("hoist", "drive_class")].value = "HD1"
assert _e.assessment["v_h_m_s"] == 0.133
assert _math.isclose(_e.assessment["phi2"][_st.EN_13001]["factor"], 1.20 + 0.68 * 0.133)
assert _e.assessment["model"]["psi_girder"] > _a["model"]["psi_girder"]
# every preset loads; Table 1 disables the form
for _name in preset_names():
    _e.preset.value = _name
    assert _e.error == "", (_name, _e.error)
    assert all(w.disabled for w in _e.fields.values()) == (_name == "table1")
# the one-page summary: written atomically, never over a file
_folder = _Path(_os.environ["CRANE_EXPORT_DIR"])
_p1, _p2 = _e.write_summary(_folder), _e.write_summary(_folder)
assert _p1 != _p2 and _p1.read_bytes().startswith(b"%PDF") and _p2.stat().st_size > 10_000
assert not [p for p in _folder.iterdir() if p.name.endswith(".tmp")]
_written = _e.export_bar.export()
assert {p.suffix for p in _written} == {".png", ".pdf", ".svg", ".csv"}
