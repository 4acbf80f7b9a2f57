"""Explorers a student can steer: exact start values, a reset, a typed value out of range answered.

Kernel side, as the browser talks to it: a value from the browser is applied the way ipywidgets
applies it (the property locked, so nothing is echoed), a value typed into a slider's box
outside its range arrives as the figure view's ``typed`` message (sent by figure_view.js before
ipywidgets clips it).
"""
import math

import ipywidgets as W
import numpy as np
import pytest

from crane.notebook.widgets import slider_range
from crane.params.parameters import CraneParameters
from crane.physics.decay import decrement_from_damping_ratio
from explorer_classes import explorers

STEERED = [c for c in explorers() if c.__name__ != "FactorBars"]  # FactorBars has nothing to steer


def from_browser(slider, value):
    """Apply a value as ipywidgets applies one the browser sent."""
    with slider._lock_property(value=value):
        slider.value = value


def _untimed(readout):
    """A readout without how long its computation took (the map's "computed in 420 ms")."""
    import re

    return re.sub(r"computed in [\d.]+ ms|from the cache", "", readout)


def on_grid(slider, value):
    """The value the browser's slider shows for ``value``: the nearest point of its step grid."""
    if isinstance(slider, W.FloatLogSlider):
        k = round((math.log(value, slider.base) - slider.min) / slider.step)
        return slider.base ** (slider.min + k * slider.step)
    return slider.min + round((value - slider.min) / slider.step) * slider.step


def test_damping_explorer_starts_at_table1_also_after_the_browser_snapped_it():
    """03: ζ = 0.50395 shows as 0.504 on its slider; b1 stays 12.00 kN s/m and δ is the cell's."""
    from crane.notebook.forces import DampingExplorer

    p = CraneParameters.from_table1()
    e = DampingExplorer()
    zeta = e.sliders["zeta"]
    exact = zeta.value
    from_browser(zeta, on_grid(zeta, exact))  # what the page sends back when it draws the slider
    assert f"{on_grid(zeta, exact):.3f}" == "0.504" == f"{exact:.3f}"
    assert zeta.value == exact
    assert e.b1_true == pytest.approx(p.b1, rel=1e-12)
    cell_delta = decrement_from_damping_ratio(p.b1 / (2 * np.sqrt(p.c1 * p.m1)))
    assert f"{cell_delta:.4f}" == "3.6660"
    assert "12.00 kN s/m" in e.readout.value and f"{cell_delta:.3f}" in e.readout.value
    assert "12.02" not in e.readout.value and "3.676" not in e.readout.value
    # a step away is a step away
    from_browser(zeta, on_grid(zeta, exact) + zeta.step)
    assert zeta.value == pytest.approx(0.505)


@pytest.mark.parametrize("cls", STEERED, ids=lambda c: c.__name__)
def test_every_start_value_survives_the_browser_grid_and_reset_restores_it(cls):
    e = cls()
    e.widget
    widgets = [*e.sliders.values(), *e._controls]
    start = [w.value for w in widgets]
    start_readout = e.readout.value
    for w in e.sliders.values():
        if isinstance(w, (W.FloatSlider, W.FloatLogSlider)):
            from_browser(w, on_grid(w, w.value))
    assert [w.value for w in widgets] == start, "a start value moved to the slider's grid"
    assert e.readout.value == start_readout
    for w in e.sliders.values():  # everything to its top end
        if isinstance(w, (W.FloatSlider, W.FloatLogSlider, W.IntSlider)):
            w.value = slider_range(w)[1]
    for c in e._controls:
        options = [o[1] if isinstance(o, tuple) else o for o in getattr(c, "options", ())]
        if options:
            c.value = options[-1]
        elif isinstance(c.value, bool):
            c.value = not c.value
    n = len(e.update_times_ms)
    assert e.reset_button.description == "Reset"
    e.reset_button.click()
    assert [w.value for w in widgets] == start
    assert _untimed(e.readout.value) == _untimed(start_readout)
    assert len(e.update_times_ms) == n + 1, "reset should update the figure once"


def test_a_typed_value_outside_the_range_is_answered():
    from crane.notebook.motion import LiftingExplorer

    e = LiftingExplorer()
    e.widget
    names = list(e.sliders)
    T = e.sliders["T"]
    index = e._inputs.index(T)
    e.view._on_view_msg(e.view, {"kind": "typed", "index": index, "value": 10.0}, [])
    assert not e.view.ignored
    assert "10 s is outside this slider's range" in e.notice.value and f"{T.max:.2f} s" in e.notice.value
    from_browser(T, T.max)  # ipywidgets clips it: the notice stays, it explains this value
    assert "outside" in e.notice.value
    other = e.sliders[[n for n in names if n != "T"][0]]
    other.value = other.min  # the next change clears it
    assert e.notice.value == ""
    # malformed messages are ignored and counted, never raised
    e.view._on_view_msg(e.view, {"kind": "typed", "index": 99, "value": 1.0}, [])
    e.view._on_view_msg(e.view, {"kind": "typed", "index": index, "value": "x"}, [])
    assert e.view.ignored == {"bad index": 1, "bad value": 1}


def test_rk4_step_slider_is_logarithmic():
    from crane.notebook.motion import RK4Explorer

    e = RK4Explorer()
    s = e.sliders["dt"]
    assert isinstance(s, W.FloatLogSlider)
    low, high = slider_range(s)
    assert low == pytest.approx(0.1) and high == pytest.approx(20.0)
    # equal moves of the hand change h by equal factors, as the error plot's axis shows it
    grid = [on_grid(s, 10 ** (s.min + k * s.step)) for k in range(round((s.max - s.min) / s.step) + 1)]
    ratios = np.diff(np.log10(grid))
    assert np.allclose(ratios, s.step)
    assert any(abs(g - 1.0) < 1e-12 for g in grid) and any(abs(g - 10.0) < 1e-9 for g in grid)
    e._on_input(e._inputs.index(s), 5.0)  # a value from the figure's view is not clipped to the exponents
    assert s.value == pytest.approx(5.0) and e.h == pytest.approx(5e-3)


KEYED = [c for c in explorers() if c.KEY_ROWS]


@pytest.mark.parametrize("cls", KEYED, ids=lambda c: c.__name__)
def test_the_key_numbers_beside_the_sliders_are_the_readouts_and_follow_them(cls):
    """Beside the sliders (in the same box, right of them) the explorer repeats its readout's key
    rows; each value there is the readout's, also after a slider moved."""
    import re

    explorer = cls()
    box = explorer.widget.children[0]
    assert explorer.key in box.children, "the key numbers are not beside the sliders"

    def values():
        key = explorer.key.value
        shown = re.findall(r"<b>(.*?)</b></div>", key, flags=re.S)
        assert len(shown) == len(cls.KEY_ROWS) and all(v.strip() for v in shown), key
        plain = lambda html: " ".join(re.sub(r"<small>.*?</small>", "", html, flags=re.S).split())
        readout = plain(explorer.readout.value)
        for value in shown:
            assert f"<b>{plain(value)}</b>" in readout, (value, readout)
        return shown

    values()
    for slider in explorer.sliders.values():
        if isinstance(slider, (W.FloatSlider, W.FloatLogSlider)):
            low, high = slider_range(slider)
            slider.value = high if slider.value != high else low
            values()  # still the readout's


def test_the_lifting_key_shows_psi_and_the_peak_of_the_result():
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()
    s = explorer.result.summary
    assert f"ψ = <b>{s.psi_girder:.3f}</b>" in explorer.key.value
    assert f"{s.q1_max_m * 1e3:.3f} mm" in explorer.key.value
    explorer.sliders["T"].value = 4.5
    s = explorer.result.summary
    assert f"ψ = <b>{s.psi_girder:.3f}</b>" in explorer.key.value and f"{s.psi_girder:.3f}" != "1.473"


def test_the_readout_table_keeps_its_columns_while_values_change():
    """Fixed column widths: the label column cannot re-wrap when a value gets longer."""
    from crane.notebook.widgets import readout_table

    short = readout_table([("peak girder deflection q<sub>1,max</sub>", "1.9 mm")])
    long = readout_table([("peak girder deflection q<sub>1,max</sub>", "1.911 mm at t = 0.023 s " * 4)])
    for html in (short, long):
        assert "table-layout:fixed" in html and "<col style='width:45%'>" in html


def test_each_key_number_is_the_quantity_its_name_says():
    """The key rows are picked by their place in the readout: each name beside the sliders must
    sit on the row of that quantity (03's "lifting ψ" once showed b1's row)."""
    from crane.notebook.forces import DampingExplorer, ForcesExplorer
    from crane.notebook.motion import BrakingExplorer, LiftingExplorer
    from crane.notebook.structure import MassReductionExplorer

    damping = DampingExplorer()
    assert f"lifting ψ: <b>{damping.psi_lifting:.3f}</b>" in damping.key.value
    lifting = LiftingExplorer()
    assert f"ψ = <b>{lifting.result.summary.psi_girder:.3f}</b>" in lifting.key.value
    braking = BrakingExplorer()
    assert f"ψ = <b>{braking.result.summary.psi_girder:.3f}</b>" in braking.key.value
    mass = MassReductionExplorer()
    assert f"ψ: <b>{mass.values['psi']:.3f}</b>" in mass.key.value
    assert f"m<sub>1</sub>: <b>{mass.values['m1']:.1f} kg</b>" in mass.key.value
    forces = ForcesExplorer()
    assert f"{forces.values['F_din'] * 1e-3:.3f} kN" in forces.key.value
