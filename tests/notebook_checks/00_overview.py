# Runs in the kernel of notebooks/00_overview.ipynb after it has executed.
# The Table 1 view, and the animation's frame slider as a student would drag it.
import numpy as _np

_t1 = table1_frame()
_Q = _t1[_t1["symbol"] == "Q"].iloc[0]
assert (_Q["printed"], _Q["printed unit"], _Q["SI"]) == (2.5, "kN", 2500.0)
assert abs(p.Q - 2452.5) < 1e-9                     # the workbook's Q = m2 g
_c1 = _t1[_t1["symbol"] == "c1"].iloc[0]
assert (_c1["printed"], _c1["printed unit"], _c1["SI"], _c1["SI unit"]) == (18.9, "kN/cm", 1.89e6, "N/m")
assert sorted(_t1[_t1["symbol"] == "m3"]["case"]) == ["braking", "lifting"]

# dragging the time slider (seconds) moves the picture: m1 down by scale*q1, the time label follows
_ref_bottom = 4.6   # m1's bottom at q = 0 [drawing units] (crane.figures.schematics.M1_BOTTOM)
assert anim.slider.description == "time t [s]" and abs(anim.slider.step - 0.004) < 1e-12
assert abs(anim.slider.max - lifting.t[anim.indices[-1]]) < 1e-12
for _i in (0, 5, 60, anim.n_frames - 1):
    anim.slider.value = lifting.t[anim.indices[_i]] + 0.0015  # a little off the frame's time: its frame
    _k = anim.indices[_i]
    assert anim.play.value == _i
    assert anim.current == _i
    assert anim.time_text.get_text() == f"$t$ = {lifting.t[_k]:.3f} s"
    assert abs(anim.drawing.m1.bottom - (_ref_bottom - anim.scale * lifting.x[0, _k])) < 1e-12
    assert abs(anim.marker.get_ydata()[0] - lifting.x[0, _k] * 1e3) < 1e-12
# near the peak (t = 0.023 s) the girder is lowest of the first 0.1 s
_lows = []
for _i in range(0, 26):
    anim.frame(_i)
    _lows.append(anim.drawing.m1.bottom)
assert abs(lifting.t[anim.indices[int(_np.argmin(_lows))]] - lifting.summary.t_q1_max_s) < 0.004
print("00 checks passed")
