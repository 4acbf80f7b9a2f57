# Checks of notebook 04, run in its kernel after the notebook (tests/notebooks/test_notebooks.py).
import re as _re

import numpy as _np

from crane.params.parameters import CraneParameters as _CP
from crane.numerics.solvers import solve as _solve

_p = _CP.from_table1()
_paper_before = explorer.drawing.lines["paper"].get_ydata().copy()

for _l in (0.25, 0.8, 2.0):
    explorer.set(rope_length=_l)
    _q = _p.varied(rope_length=_l)
    _paper = _solve(_q, "lifting", t_end=2.0, dt=5e-4)
    _rope = _solve(_q, "lifting", variant="rope-loaded", t_end=2.0, dt=5e-4)
    # plotted curves are the solver's (mm)
    assert _np.allclose(explorer.drawing.lines["paper"].get_ydata(), _paper.x[0] * 1e3, rtol=0, atol=1e-12)
    assert _np.allclose(explorer.drawing.lines["rope"].get_ydata(), _rope.x[0] * 1e3, rtol=0, atol=1e-12)
    # the paper curve does not move with the rope; the rope-loaded one does
    assert _np.max(_np.abs(explorer.drawing.lines["paper"].get_ydata() - _paper_before)) < 1e-11
    # the girder equation alone: m1 q1'' + b1 q1' + c1 q1 = F_p, checked here by its residual
    _girder = explorer.drawing.lines["girder"].get_ydata() / 1e3
    _t = explorer.drawing.lines["girder"].get_xdata()
    _h = _t[1] - _t[0]
    _acc = _np.gradient(_np.gradient(_girder, _h), _h)
    _F = _q.Q + _q.F_din * _np.where(_t <= _q.T, 1 - (_t / _q.T) ** 2, 0.0)
    _res = _q.m1 * _acc + _q.b1 * _np.gradient(_girder, _h) + _q.c1 * _girder - _F
    _inner = (_t > 0.05) & (_np.abs(_t - _q.T) > 0.01) & (_t < 1.95)
    assert _np.max(_np.abs(_res[_inner])) < 1.0, _np.max(_np.abs(_res[_inner]))   # N, finite differences
    assert _np.max(explorer.drawing.lines["diff_paper"].get_ydata()) < 1e-11                 # mm: round-off
    assert _np.max(explorer.drawing.lines["diff_rope"].get_ydata()) > 1e-2                   # mm: not the same
    _text = _re.sub("<[^>]+>", " ", explorer.readout.value)
    assert f"ψ = {_paper.summary.psi_girder:.3f}" in _text and f"ψ = {_rope.summary.psi_girder:.3f}" in _text

_rope_short = _solve(_p.varied(rope_length=0.25), "lifting", variant="rope-loaded", t_end=2.0, dt=5e-4)
assert abs(_rope_short.summary.psi_girder - _rope.summary.psi_girder) > 1e-3
assert len(explorer.update_times_ms) == 3
print("04_equations_of_motion checks passed")
