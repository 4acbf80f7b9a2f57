"""The explorers' sliders follow the chosen crane (issue 19, item 5).

One rule (:meth:`crane.params.parameters.Slider.around`): Table 1's ranges scaled by the crane's
value over Table 1's, the step rounded to 1, 2, 2.5 or 5 x 10^k, the ends on the grid through the
crane's value, within RANGES. Each explorer built on each preset starts at the preset's values,
its sliders contain them with room on both sides, and a slider moved to its extremes gives a
finite result or one clear error line.
"""
import itertools
import math

import numpy as np
import pytest

from crane.analysis.crane_design import preset_design
from crane.analysis.motion import GROUND_SLIDERS, braking_height, ground_sliders
from crane.params.crane_file import preset_names
from crane.params.errors import CraneInputError
from crane.params.parameters import RANGES, SLIDERS, CraneParameters, Slider, crane_sliders, nice_step

PRESETS = preset_names()
OTHERS = [name for name in PRESETS if name != "table1"]
P0 = CraneParameters.from_table1()
#: Slider name -> how a crane's value is read from its parameter set.
FIELD = {name: s.field for name, s in SLIDERS.items()}


def _params(name):
    return preset_design(name).params


def _on_grid(value, spec):
    k = (value - spec.min) / spec.step
    return abs(k - round(k)) < 1e-6


def test_table1_keeps_its_sliders():
    assert crane_sliders(P0) == SLIDERS
    assert crane_sliders(None) == SLIDERS
    assert ground_sliders(P0) == GROUND_SLIDERS
    from crane.notebook.widgets import SLIDERS as SPECS, slider_specs

    assert slider_specs(P0) == SPECS and slider_specs(None) is SPECS


@pytest.mark.parametrize("step, nice", [(0.05, 0.05), (25.0, 25.0), (0.0667, 0.05), (0.0714, 0.1), (0.07, 0.05),
                                        (0.3, 0.25), (0.45, 0.5), (2000.0, 2000.0), (6.9, 5.0), (7.2, 10.0)])
def test_nice_step(step, nice):
    assert nice_step(step) == pytest.approx(nice)


def test_around_scales_and_starts_on_the_grid():
    s = Slider("m2", "load m2", "kg", 25.0, 1000.0, 25.0, fmt=".0f").around(20000.0, 250.0, *RANGES["m2"])
    assert (s.min, s.max, s.step) == (2000.0, 80000.0, 2000.0)
    # a value off the reference's grid: the grid goes through it
    s = SLIDERS["speed"].around(0.133, 0.14, *RANGES["v_diz"])
    assert s.min <= 0.133 <= s.max and _on_grid(0.133, s) and s.fmt == ".3f"
    # RANGES and the caller's bounds hold: a huge load stops at 1e6 kg, on the grid
    s = SLIDERS["load"].around(400_000.0, 250.0, *RANGES["m2"])
    assert s.max <= RANGES["m2"][1] and _on_grid(s.max, s) and s.min < 400_000.0 < s.max


@pytest.mark.parametrize("name", PRESETS)
def test_sliders_contain_the_crane_with_room(name):
    p = _params(name)
    sliders = ground_sliders(p)
    values = {n: getattr(p, FIELD[n]) for n in SLIDERS} | {"H": braking_height(p)}
    for n, s in sliders.items():
        v = values[n]
        assert s.min < v <= s.max, (n, v, s)
        assert _on_grid(v, s), (n, v, s)
        assert RANGES[s.field][0] <= s.min and s.max <= RANGES[s.field][1]
        assert s.step > 0 and (s.max - s.min) / s.step <= 2000
        if n == "rope_length":
            assert s.max <= p.H
        elif n == "H":
            assert s.min >= sliders["rope_length"].max
        else:   # room on both sides: at least Table 1's share below and above, less one step
            ref = SLIDERS[n]
            v0 = getattr(P0, FIELD[n])
            assert s.min <= v * ref.min / v0 + s.step and s.max >= v * ref.max / v0 - s.step, (n, s)


@pytest.mark.parametrize("name", OTHERS)
def test_other_cranes_are_not_clipped_to_table1(name):
    """Every preset's load and rope are outside Table 1's sliders: the rule is what lets them in."""
    p = _params(name)
    assert p.m2 > SLIDERS["load"].max and p.l > SLIDERS["rope_length"].max


def _explorers(p):
    from crane.notebook.motion import BrakingExplorer, LiftingExplorer

    return LiftingExplorer(p), BrakingExplorer(p)


@pytest.mark.parametrize("name", PRESETS)
def test_motion_explorers_start_at_the_crane(name):
    p = _params(name)
    for explorer in _explorers(p):
        for n, slider in explorer.sliders.items():
            spec = explorer.specs[n]
            assert (slider.min, slider.max, slider.step) == (spec.min, spec.max, spec.step)
            if n == "H":
                assert slider.value == braking_height(p)
            else:
                assert slider.value == getattr(p, FIELD[n]), (n, slider.value)
        if explorer.case == "lifting":   # at its values the explorer's set is the crane's own
            assert explorer.params() == p
        else:
            assert explorer.params() == p.with_values(H=braking_height(p))
        assert explorer.result.summary.q1_max_m == pytest.approx(
            __import__("crane").solve(explorer.params(), explorer.case).summary.q1_max_m, rel=1e-9)
        if name != "table1":
            assert "80.64" not in explorer.readout.value and "MPa" not in explorer.readout.value


@pytest.mark.parametrize("name", PRESETS)
def test_motion_explorers_at_the_extremes(name):
    """Every corner of the sliders: finite numbers on the figure, or one line in red, never a traceback."""
    p = _params(name)
    for explorer in _explorers(p):
        names = [n for n in explorer.slider_names]
        for corner in itertools.product(*[(explorer.sliders[n].min, explorer.sliders[n].max) for n in names]):
            try:
                q = explorer.base.varied(**{n: v for n, v in zip(names, corner) if n != "H"})
            except CraneInputError as error:   # the rules refuse it: the explorer says so in one line
                explorer.set(**dict(zip(names, corner)))
                assert "could not update" in explorer.readout.value and "\n" not in str(error)
                continue
            explorer.set(**dict(zip(names, corner)))
            y = np.asarray(explorer.drawing.q1_line.get_ydata())
            assert y.size and np.all(np.isfinite(y)), (name, explorer.case, corner)
            s = explorer.result.summary
            assert math.isfinite(s.psi_girder) and s.psi_girder > 0.5 and abs(s.q1_max_m) < 1.0, (name, corner, s)
            assert "could not update" not in explorer.readout.value


@pytest.mark.parametrize("name", ["heavy-20t", "light-2t"])
def test_factor_and_beam_explorers_start_at_the_crane(name):
    from crane.analysis.beam import chosen_crane
    from crane.analysis.crane_design import load_design
    from crane.notebook.beam import BeamExplorer
    from crane.notebook.factor import MapExplorer, SpeedExplorer

    design = load_design(name)
    p = design.params
    speed = SpeedExplorer(p).sliders["speed"]
    assert speed.value == p.v_diz and speed.min < p.v_diz < speed.max and _on_grid(p.v_diz, speed)
    crane = chosen_crane(design)
    assert crane.name == design.name and crane.girder.span == design.span
    beam = BeamExplorer(p, span=crane.girder.span)
    for key, value in (("T", p.T), ("load", p.m2), ("span", design.span)):
        s = beam.sliders[key]
        assert s.value == value and s.min < value < s.max and _on_grid(value, s), (key, s)
    assert math.isfinite(beam.values["psi_q1"]) and beam.values["psi_q1"] > 1.0
    assert "Table 1" not in str(beam.damping.options[0])
    maps = MapExplorer(p, n=12)
    for key in ("lifting", "liftoff_rope"):
        maps.choice.value = key
        x, y = maps.drawing.star.get_data()
        assert maps.spec.x[1] < x[0] < maps.spec.x[2] and maps.spec.y[1] < y[0] < maps.spec.y[2], (key, maps.spec)
        assert "Table 1" not in maps.readout.value and maps.drawing.star.get_label() == "the crane"


def test_table1_maps_and_speed_slider_unchanged():
    from crane.analysis.factor import MAPS
    from crane.notebook.factor import SPEED_SLIDER

    assert all(spec.around(P0) == spec for spec in MAPS.values())
    assert SPEED_SLIDER.around(P0.v_diz, P0.v_diz, RANGES["v_diz"][0], SPEED_SLIDER.max) is SPEED_SLIDER


# -- one registry -------------------------------------------------------------------------------

def test_every_slider_table_is_taken_from_the_registry():
    """The slider rules' five, the braking explorer's H and the widgets' table are the registry's entries."""
    from crane.analysis.motion import HEIGHT_SLIDER
    from crane.notebook.widgets import SLIDERS as SPECS
    from crane.params.sliders import SLIDER_REGISTRY, VARIED_SLIDERS

    assert list(SLIDERS) == list(VARIED_SLIDERS)
    assert all(SLIDERS[n] is SLIDER_REGISTRY[n] for n in SLIDERS)
    assert HEIGHT_SLIDER is SLIDER_REGISTRY["H"] and GROUND_SLIDERS["H"] is SLIDER_REGISTRY["H"]
    assert all(SPECS[n] is SLIDER_REGISTRY[n] for n in SPECS) and list(SPECS) == [*VARIED_SLIDERS, "H", "dt"]
    # what the workbook showed before the registry: the same ranges, steps and formats
    assert (HEIGHT_SLIDER.min, HEIGHT_SLIDER.max, HEIGHT_SLIDER.step, HEIGHT_SLIDER.fmt) == (2.0, 15.0, 0.1, ".1f")
    dt = SPECS["dt"]
    assert (dt.label, dt.unit, dt.min, dt.max, dt.step, dt.to_si, dt.fmt) == ("RK4 step h", "ms", 0.1, 20.0, 0.1,
                                                                              1e-3, ".1f")


def test_the_explorers_sliders_are_the_registrys():
    """Every explorer's own slider (01, 03, 08, 09) is on screen as its registry entry says, for Table 1."""
    from crane.notebook.beam import SPAN_SLIDER, BeamExplorer
    from crane.notebook.factor import SPEED_SLIDER, SpeedExplorer
    from crane.notebook.forces import DAMPING_SLIDERS, DampingExplorer
    from crane.notebook.structure import MassReductionExplorer, StiffnessExplorer
    from crane.params.sliders import SLIDER_REGISTRY as REG

    assert DAMPING_SLIDERS == {"zeta": REG["zeta"], "m1": REG["m1"]}
    assert SPAN_SLIDER == REG["span"] and SPEED_SLIDER == REG["speed_codes"]
    shown = {}
    for explorer, names in ((MassReductionExplorer(), {"m_nk": "m_nk", "m_kol": "m_kol"}),
                            (StiffnessExplorer(), {"L": "L", "I": "I", "d": "d", "rope_length": "rope_length"}),
                            (DampingExplorer(), {"zeta": "zeta", "m1": "m1"}),
                            (SpeedExplorer(), {"speed": "speed_codes"}),
                            (BeamExplorer(), {"a_over_L": "a_over_L", "span": "span", "T": "T", "load": "load"})):
        for key, name in names.items():
            s = explorer.sliders[key]
            shown[name] = (s.description, s.min, s.max, s.step, s.readout_format)
    for name, seen in shown.items():
        r = REG[name]
        assert seen == (f"{r.label} [{r.unit}]", r.min, r.max, r.step, r.fmt), name


def test_no_slider_is_written_out_beside_the_registry():
    """Outside crane/params/sliders.py the package makes no Slider from its numbers: every module
    takes its sliders from SLIDER_REGISTRY (or from a registry entry's ``around``)."""
    import re
    from pathlib import Path

    package = Path(__file__).resolve().parents[2] / "crane"
    written = [f"{path.relative_to(package.parent)}:{k}" for path in sorted(package.rglob("*.py"))
               if path.name != "sliders.py"
               for k, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
               if re.search(r"\bSlider(Spec)?\(", line)]
    assert not written, f"sliders written out beside the registry: {written}"
