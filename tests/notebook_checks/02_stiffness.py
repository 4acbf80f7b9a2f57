# Runs in the kernel of notebooks/02_stiffness.ipynb after it has executed.
# Moves the sliders as a student would and checks the plotted physics against
# numbers computed independently (eqs. 2-3 and the eigenproblem).
import re as _re

import numpy as _np

from crane.analysis.modes import natural_frequencies as _natural_frequencies
from crane.physics.model import CraneModel as _CraneModel


def _readout():
    """The readout's numbers: c1 [kN/cm], c_ue [kN/cm], q1st [mm], f_st [mm] and the frequencies [Hz]."""
    text = _re.sub(r"<[^>]+>", " ", explorer.readout.value)
    c1 = float(_re.search(r"eq\. \(2\)\s+([0-9.]+) kN/cm", text).group(1))
    c_ue = float(_re.search(r"eq\. \(3\)\s+([0-9.]+) kN/cm", text).group(1))
    q1st = float(_re.search(r"c 1\s+([0-9.]+) mm", text).group(1))
    f_st = float(_re.search(r"c ue\s+([0-9.]+) mm", text).group(1))
    freqs = [float(x) for x in _re.search(r"girder\s+([0-9.]+) / ([0-9.]+) / ([0-9.]+) Hz", text).groups()]
    return c1, c_ue, q1st, f_st, freqs


def _eigen(c1, c_ue):
    """Frequencies [Hz] of the paper's model (lifting) with these stiffnesses, independently."""
    return _natural_frequencies(_CraneModel(p.with_values(c1=c1, c_ue=c_ue), "lifting")).frequencies_hz


_g, _m2 = p.g, p.m2
_L = explorer.LENGTHS

# the defaults reproduce Table 1
_c1, _cue, _q1st, _fst, _f = _readout()
assert (_c1, _cue) == (18.9, 6.25), (_c1, _cue)
assert abs(_q1st - 1.298) < 6e-4 and abs(_fst - 3.924) < 6e-4
_np.testing.assert_allclose(_f, [0.0, 8.19, 25.27], atol=0.006)

# doubling the span divides c1 by 8: q1st x 8, girder frequency / sqrt(8), rope mode unchanged
explorer.set(L=10.0)
_c1b, _, _q1stb, _, _fb = _readout()
assert abs(_c1b - 18.9 / 8) < 6e-4 and abs(_q1stb - _m2 * _g / (p.c1 / 8) * 1e3) < 6e-4
_girder_line = explorer.drawing.lines["girder"].get_ydata()
_np.testing.assert_allclose(_girder_line, _np.sqrt(p.c1 / 8 / p.m1) / (2 * _np.pi), rtol=1e-10)
# the plotted rope and girder lines are, length by length, the eigenproblem's two nonzero frequencies
for _k, _l in enumerate(_L):
    _pair = sorted([explorer.drawing.lines["rope"].get_ydata()[_k], _girder_line[_k]])
    _np.testing.assert_allclose(_pair, _eigen(p.c1 / 8, p.c_ue * p.l / _l)[1:], rtol=1e-9)
assert abs(_fb[1] - 8.19) < 0.006 and abs(_fb[2] - 25.27 / _np.sqrt(8)) < 0.006
assert abs(explorer.drawing.markers["girder"].get_ydata()[0] - 25.265064 / _np.sqrt(8)) < 1e-5
explorer.set(L=5.0)

# a longer rope: c_ue falls as 1/l and f_st rises in proportion; the girder frequency stays
explorer.set(rope_length=1.0)
_, _cue1, _, _fst1, _f1 = _readout()
explorer.set(rope_length=2.0)
_, _cue2, _, _fst2, _f2 = _readout()
assert abs(_cue1 - 9.375) < 6e-4 and abs(_cue2 - 4.688) < 6e-4
assert abs(_fst2 / _fst1 - 2.0) < 1e-3
_np.testing.assert_allclose(explorer.values["f_st"], _m2 * _g / (p.c_ue * p.l / 2.0), rtol=1e-12)
assert _f1[2] == _f2[2] == 25.27                 # girder mode: independent of the rope
assert _f1[0] == _f2[0] == 0.0                   # the drum's rigid-body mode stays at 0 Hz
_exp = _eigen(p.c1, p.c_ue * p.l / 2.0)
assert abs(explorer.values["f_rope"] - _exp[1]) < 1e-9 and abs(explorer.values["f_girder"] - _exp[2]) < 1e-9
assert abs(_f1[1] / _f2[1] - _np.sqrt(2.0)) < 2e-3
assert explorer.drawing.cursor.get_xdata()[0] == 2.0 and explorer.drawing.markers["rope"].get_xdata()[0] == 2.0

# the mode-shape bars: girder mode q1 = q3, q2 = 0; rigid mode q3 only
_np.testing.assert_allclose([b.get_height() for b in explorer.drawing.bars["girder"]], [1.0, 0.0, 1.0], atol=1e-9)
_np.testing.assert_allclose([b.get_height() for b in explorer.drawing.bars["rigid"]], [0.0, 0.0, 1.0], atol=1e-9)
_rope_bars = [b.get_height() for b in explorer.drawing.bars["rope"]]
assert abs(_rope_bars[0]) < 1e-9 and _rope_bars[1] == 1.0
assert abs(_rope_bars[2] - _m2 / (_m2 + p.m3_lifting)) < 1e-9   # m2 v2 = m3 v3 with v2 = q2' - q3'

# a thicker rope: c_ue ~ d^2
explorer.set(rope_length=1.5, d=8.0)
assert abs(explorer.values["c_ue"] - 4 * p.c_ue) < 1e-6 * p.c_ue
assert abs(explorer.values["f_girder"] - 25.265064) < 1e-5

# the extension is shown only when asked for, and is not the paper's model
explorer.set(d=4.0, extension=True)
assert all(line.get_visible() for line in explorer.drawing.ext_lines.values())
assert "rope-loaded extension (not the paper)" in explorer.readout.value
explorer.set(extension=False)
assert not any(line.get_visible() for line in explorer.drawing.ext_lines.values())
print("02 checks passed")
