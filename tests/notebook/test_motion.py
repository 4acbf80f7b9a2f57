"""What notebooks 06 and 07 compute (``crane.analysis.motion``, ``crane.numerics.rk4_stability``)
and their explorers (``crane.notebook.motion``), under Agg."""
import contextlib
import io
import itertools
import math
import warnings

import matplotlib.pyplot as plt
import numpy as np
import pytest

from crane.analysis import motion as am
from crane.notebook import motion as nm
from crane.analysis.modes import natural_frequencies
from crane.params.errors import CraneInputError
from crane.numerics import rk4_stability as rs
from crane.numerics.solvers import default_t_end, solve
from crane.physics.model import CraneModel, drum_stop_estimate
from crane.notebook.widgets import SLIDERS


# -- RK4 stability and convergence -------------------------------------------------

def test_real_axis_limit_is_the_known_value():
    assert rs.RK4_REAL_AXIS_LIMIT == pytest.approx(2.785293563405282, rel=1e-12)
    assert abs(rs.rk4_amplification(-rs.RK4_REAL_AXIS_LIMIT)) == pytest.approx(1.0, abs=1e-12)


def test_ray_limit_on_the_axes_and_for_a_damped_mode():
    assert rs.ray_limit(-10.0) == pytest.approx(rs.RK4_REAL_AXIS_LIMIT / 10, rel=1e-10)
    assert rs.ray_limit(2j) == pytest.approx(2 * math.sqrt(2) / 2, rel=1e-8)  # |R(iy)| = 1 at y = 2√2
    assert rs.ray_limit(0.0) == math.inf
    lam = 158.745 * np.exp(1j * np.radians(120))  # ζ = 0.5
    h = rs.ray_limit(lam)
    assert abs(rs.rk4_amplification(0.999 * h * lam)) < 1 < abs(rs.rk4_amplification(1.001 * h * lam))
    assert h * abs(lam) < rs.RK4_REAL_AXIS_LIMIT  # the real-axis bound is too optimistic here


def test_stiffest_mode_is_the_girder(table1):
    model = CraneModel(table1, "lifting")
    mode = rs.stiffest_mode(model)
    # paper's model: m1 q̈1 + b1 q̇1 + c1 q1 = F_p, so |λ|² = c1/m1
    assert mode["omega_max"] ** 2 == pytest.approx(table1.c1 / table1.m1, rel=1e-10)
    assert mode["omega_max"] == pytest.approx(natural_frequencies(model).angular.max(), rel=1e-9)
    assert mode["h_limit"] == pytest.approx(16.51e-3, abs=0.01e-3)
    assert mode["h_real_axis"] == pytest.approx(2.7853 / mode["omega_max"], rel=1e-4)
    h = mode["h_limit"]
    assert rs.max_amplification(model, 0.99 * h) <= 1.0 + 1e-12 < rs.max_amplification(model, 1.01 * h)


def test_rk4_converges_with_order_four(table1):
    h, err = am.convergence(table1, (0.2, 0.4, 0.8, 1.6))
    assert am.observed_order(h, err) == pytest.approx(4.0, abs=0.15)
    assert err[0] < 1e-11  # m, against a peak of 1.9e-3 m


def test_rk4_blow_up_is_quiet_and_reported(table1):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning would fail here
        _, _, stable = am.rk4_versus_exact(table1, 10e-3)
        rk4, _, error = am.rk4_versus_exact(table1, 20e-3, window=40.0)  # overflows
    assert stable < 1e-4
    assert error == math.inf
    assert np.isnan(rk4.x[0, -1])


# -- braking: drum stop, masses, stress --------------------------------------------

@pytest.mark.parametrize("changes", [{}, {"t_k": 2.0}, {"load": 500.0, "speed": 0.3}, {"t_k": 0.4, "load": 50.0}])
def test_drum_stop_estimate_matches_the_solution(table1, changes):
    p = table1.varied(**changes)
    solved = solve(p, "braking", t_end=default_t_end(p, "braking")).summary.drum_stop_s
    assert solved is not None
    assert solved == pytest.approx(drum_stop_estimate(p), rel=2e-3)


def test_drum_stops_at_t_k_times_the_mass_ratio(table1):
    masses = am.braking_masses(table1)
    assert masses["model"] == pytest.approx(3230.0)
    assert masses["brake_rule"] == pytest.approx(553.57, abs=0.01)
    for t_k in (0.5, 1.0, 3.0):
        p = table1.varied(t_k=t_k)
        assert drum_stop_estimate(p) == pytest.approx(t_k * masses["model"] / masses["brake_rule"], rel=1e-12)


def test_run_length_covers_the_slowest_stop(table1):
    p = table1.varied(t_k=5.0, load=25.0)
    t_end = default_t_end(p, "braking")
    assert t_end > drum_stop_estimate(p) + 1.5


def test_lifting_runs_last_whole_steps_of_the_time_axis(table1):
    with explorer(nm.LiftingExplorer) as ex:
        assert ex.run_length(table1.varied(T=4.0)) == pytest.approx(6.0)  # steps of 1.5 s
        assert ex.run_length(table1.varied(T=1.5)) == pytest.approx(3.0)
        assert ex.run_length(table1.varied(T=2.0)) == pytest.approx(4.5)
        quiet_set(ex, T=2.0)
        assert ex.result.t[-1] == pytest.approx(4.5)
    with explorer(nm.BrakingExplorer) as ex:
        p = table1.varied(t_k=2.0)
        assert ex.run_length(p) == default_t_end(p, "braking")


def test_brake_that_cannot_stop(table1):
    weak = table1.with_values(F_k=0.9 * table1.m2 * table1.g)
    assert drum_stop_estimate(weak) == math.inf
    assert default_t_end(weak, "braking") == 8.0


def test_stress_calibration(table1):
    lifting = solve(table1, "lifting").summary.q1_max_m
    braking = solve(table1, "braking").summary.q1_max_m
    assert am.lifting_reference_peak() == pytest.approx(1.9113e-3, rel=1e-4)
    assert am.girder_stress(lifting) == pytest.approx(80.64e6, rel=1e-12)
    assert am.girder_stress(braking) == pytest.approx(56.76e6, rel=1e-3)


def test_own_weight_offset_fits_both_paper_stresses():
    s0, k = am.own_weight_offset(1.9113e-3, 1.3452e-3)
    assert s0 + k * 1.9113e-3 == pytest.approx(80.64e6)
    assert s0 + k * 1.3452e-3 == pytest.approx(60.48e6)
    assert 12e6 < s0 < 13e6


# -- explorers ---------------------------------------------------------------------

@contextlib.contextmanager
def explorer(cls, **kw):
    with contextlib.redirect_stdout(io.StringIO()):  # the inline fallback prints the figure
        ex = cls(**kw)
    try:
        yield ex
    finally:
        plt.close(ex.fig)


def quiet_set(ex, **values):
    with contextlib.redirect_stdout(io.StringIO()):
        ex.set(**values)


def test_lifting_explorer_physics(table1):
    with explorer(nm.LiftingExplorer) as ex:
        base_q1 = np.array(ex.drawing.q1_line.get_ydata())
        base_S = np.array(ex.drawing.S_line.get_ydata())
        assert np.max(base_q1) == pytest.approx(1.9113, abs=2e-3)  # mm, sampled
        assert "1.911 mm" in ex.readout.value and "80.64 MPa" in ex.readout.value

        quiet_set(ex, rope_length=2.0)   # longer rope: softer, girder unchanged
        assert np.allclose(ex.drawing.q1_line.get_ydata(), base_q1, rtol=1e-12, atol=0)
        assert not np.allclose(ex.drawing.S_line.get_ydata(), base_S, rtol=1e-6)
        assert f"{table1.c_ue * 1.5 / 2.0 * 1e-5:.3f} kN/cm" in ex.readout.value

        quiet_set(ex, rope_length=1.5, T=0.75)   # shorter start: higher peak
        ref = solve(table1.varied(T=0.75), "lifting", t_end=default_t_end(table1, "lifting")).summary
        assert np.max(ex.drawing.q1_line.get_ydata()) > np.max(base_q1) + 0.1
        assert f"{ref.q1_max_m * 1e3:.3f} mm" in ex.readout.value

        quiet_set(ex, T=1.5, load=500.0)   # heavier: the static line moves up
        assert ex.drawing.static_line.get_ydata()[0] == pytest.approx(500 * table1.g / table1.c1 * 1e3)

        quiet_set(ex, load=250.0)
        ex.variant.value = "rope-loaded"
        short = np.array(ex.drawing.q1_line.get_ydata())
        with contextlib.redirect_stdout(io.StringIO()):
            ex.set(rope_length=0.5)
        assert not np.allclose(ex.drawing.q1_line.get_ydata(), short, rtol=1e-4)
        case, values, params, frame = ex.describe()
        assert case == "lifting_rope-loaded" and params["variant"] == "rope-loaded"
        assert params["c_ue"] == pytest.approx(table1.c_ue * 3) and len(frame) == len(ex.result.t)
        assert len(ex.update_times_ms) == 8  # one per slider or toggle change


@pytest.mark.parametrize("length", [0.25, 1.5, 1.9, 1.95, 2.0])
@pytest.mark.parametrize("load", [25.0, 250.0, 1000.0])
def test_lifting_clearance_tells_a_hanging_load_from_one_on_the_floor(table1, length, load):
    q = table1.varied(rope_length=length, load=load)
    run = solve(q, "lifting", t_end=default_t_end(q, "lifting"))
    c = am.lifting_clearance(run)
    assert c["start_m"] == pytest.approx(q.H - q.l - q.f_st - q.q1_static, rel=1e-12, abs=1e-15)
    assert c["lowest_m"] == run.summary.load_height_min_m <= c["start_m"]
    assert c["hangs"] == (c["lowest_m"] > 0)
    # the longest rope that lets the load hang: the start height is zero there (stretch ∝ l, eq. 3)
    at = table1.varied(load=load).with_values(l=c["rope_max_m"], c_ue=q.c_ue * q.l / c["rope_max_m"])
    assert at.H - at.l - at.f_st - at.q1_static == pytest.approx(0.0, abs=1e-12)
    if c["hangs"]:
        assert c["rope_advice_m"] is None
    else:
        advised = table1.varied(rope_length=c["rope_advice_m"], load=load)
        fixed = am.lifting_clearance(solve(advised, "lifting", t_end=default_t_end(advised, "lifting")))
        assert fixed["hangs"] and c["rope_advice_m"] == pytest.approx(1.95)
    # Table 1's 2 m lifting height: only the longest rope puts the load on the floor
    assert c["hangs"] == (length < 2.0)


def test_lifting_explorer_flags_a_load_on_the_floor(table1):
    with explorer(nm.LiftingExplorer) as ex:
        assert "below the floor" not in ex.readout.value and "0.495 m" in ex.readout.value
        for variant in ("paper", "rope-loaded"):
            ex.variant.value = variant
            quiet_set(ex, rope_length=2.0)
            text = ex.readout.value
            assert "color:#c00'>the load starts 6.5 mm below the floor" in text, text
            assert "lift-off (notebook 08)" in text and "shorten the rope to 1.95 m" in text
            quiet_set(ex, rope_length=1.95)
            assert "below the floor" not in ex.readout.value
        quiet_set(ex, rope_length=1.5)


def test_unknown_slider_is_refused():
    with pytest.raises(CraneInputError, match="valid: T, rope_length, load, speed"):
        nm.LiftingExplorer(t_k=2.0)


def test_braking_explorer_marks_the_drum_stop(table1):
    with explorer(nm.BrakingExplorer) as ex:
        first = ex.drawing.stop_lines[0].get_xdata()[0]
        assert first == pytest.approx(solve(table1, "braking").summary.drum_stop_s, rel=1e-9)
        assert "1.421" in ex.readout.value and "56.76 MPa" in ex.readout.value
        quiet_set(ex, t_k=2.0)
        stop = solve(table1.varied(t_k=2.0), "braking", t_end=20.0).summary.drum_stop_s
        assert ex.drawing.stop_lines[0].get_xdata()[0] == pytest.approx(stop, rel=1e-6)
        assert ex.drawing.held_spans[0].get_x() == pytest.approx(stop, rel=1e-6)
        assert ex.drawing.ax_q1.get_xlim()[1] > stop
        assert f"{stop:.3f} s" in ex.readout.value


def test_rk4_explorer_stable_and_unstable():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with explorer(nm.RK4Explorer) as ex:
            assert ex.stable and "stable" in ex.readout.value
            assert ex.error_m == pytest.approx(np.interp(1e-3, ex.steps, ex.errors), rel=1e-9)
            quiet_set(ex, dt=18.0)
            assert not ex.stable and "unstable" in ex.readout.value
            assert ex.drawing.status_text.get_text() == "unstable"
            lo, hi = ex.drawing.ax_t.get_ylim()
            y = np.asarray(ex.drawing.rk4_line.get_ydata())
            assert np.nanmax(np.abs(y)) <= 6 * (hi - lo) + abs(hi)  # clipped, drawable
            quiet_set(ex, dt=0.1)
            assert ex.stable and ex.error_m < 1e-12


@pytest.mark.parametrize("cls, name, values", [
    ("LiftingExplorer", "T", [1.3, 1.1, 0.9, 0.7, 0.5, 0.3, 0.1, 0.9, 2.0, 3.0, 4.0, 4.5, 5.0]),
    ("LiftingExplorer", "load", [300.0, 400.0, 100.0, 50.0, 800.0]),
    ("LiftingExplorer", "speed", [0.3, 0.05, 0.5]),
    ("BrakingExplorer", "t_k", [0.5, 2.0, 3.0, 0.3]),
])
def test_sticky_axes_never_clip_the_current_curves(cls, name, values):
    """The frame may stay while a slider moves (for blitting), but never cuts a curve, neither
    the current run's nor the grey reference's (Table 1's curve, for comparison: 06 at T = 4.5 s
    kept its 1.911 mm peak off the top)."""
    explorer = getattr(nm, cls)()
    for value in values:
        explorer.set(**{name: value})
        for ax in explorer.fig.axes:
            lo, hi = ax.get_ylim()
            for line in ax.get_lines():
                x, y = np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)
                if y.size < 3:
                    continue
                shown = (x >= ax.get_xlim()[0]) & (x <= ax.get_xlim()[1]) & np.isfinite(y)
                edge = 0.01 * (hi - lo)  # a curve touching the frame looks cut by it
                assert lo + edge < y[shown].min() and y[shown].max() < hi - edge, (name, value, ax.get_ylabel())


# -- the floor under a lowering load (lifting height H) ------------------------------

BOX = am.BRAKING_BOX
CORNERS = [dict(zip(BOX, corner)) for corner in
           itertools.product(*[(SLIDERS[n].min, SLIDERS[n].max) for n in BOX])]


def _braking(p):
    return solve(p, "braking", t_end=default_t_end(p, "braking"))


def test_ground_clearance_table1_and_the_exact_height(table1):
    c = am.ground_clearance(_braking(table1))
    assert c["start_m"] == pytest.approx(table1.H - table1.l - table1.f_st - table1.q1_static, rel=1e-12)
    assert c["sink_m"] == pytest.approx(0.408, abs=1e-3) and c["lowest_m"] == pytest.approx(0.086, abs=1e-3)
    assert am.ground_advice(_braking(table1)) == []
    # H moves nothing but the floor: at H_needed the lowest point touches the ground
    long = table1.varied(t_k=2.0)
    c = am.ground_clearance(_braking(long))
    assert c["lowest_m"] < 0
    at = _braking(long.with_values(H=c["H_needed_m"]))
    assert at.summary.load_height_min_m == pytest.approx(0.0, abs=1e-12)
    assert np.array_equal(at.x, _braking(long).x)


def test_braking_height_leaves_room_at_every_slider_extreme(table1):
    H = am.braking_height(table1)
    assert H == 13.5 and H % am.HEIGHT_ROUNDING_M == 0
    lowest = {tuple(c.values()): _braking(table1.varied(**c).with_values(H=H)).summary.load_height_min_m
              for c in CORNERS}
    assert len(lowest) == 16 and min(lowest.values()) >= 0, lowest
    # and it is the smallest such height on its 0.5 m grid: the worst corner does not fit at H - 0.5
    worst = min(lowest, key=lowest.get)
    assert worst == (5.0, 2.0, 25.0, 0.5)
    assert _braking(table1.varied(**dict(zip(BOX, worst))).with_values(H=H - 0.5)).summary.load_height_min_m < 0
    assert am.braking_height(table1.with_values(H=14.0)) == 14.0  # never below the set's own H
    assert am.braking_height(table1.with_values(H=1.6)) == 13.5   # a floor under the 2 m rope slider's reach


@pytest.mark.parametrize("changes", [
    dict(t_k=2.0), dict(speed=0.3), dict(rope_length=1.8), dict(t_k=5.0, speed=0.5, load=25.0, rope_length=2.0),
    dict(t_k=3.0, load=1000.0), dict(t_k=1.5, speed=0.2, load=100.0, rope_length=0.25), dict(rope_length=2.0),
    dict(t_k=5.0, speed=0.05, load=500.0, rope_length=1.0),
])
@pytest.mark.parametrize("H", [2.0, 3.0])
def test_each_advised_change_keeps_the_load_above_the_ground(table1, changes, H):
    p = table1.varied(**changes).with_values(H=H)
    run = _braking(p)
    advice = am.ground_advice(run)
    if run.summary.load_height_min_m >= 0:
        assert advice == []
        return
    assert advice and advice[0][0] == "H"
    values = {**changes, "H": H}
    for name, value in advice:
        spec = SLIDERS[name]
        assert spec.min <= value <= spec.max, (name, value)
        assert abs((value - spec.min) / spec.step - round((value - spec.min) / spec.step)) < 1e-9  # on the grid
        new = {**values, name: value}
        q = table1.varied(**{k: v for k, v in new.items() if k != "H"}).with_values(H=new["H"])
        assert _braking(q).summary.load_height_min_m >= 0, (name, value)
    # the height is the least on the slider's grid that fits
    H_adv = dict(advice)["H"]
    below = table1.varied(**changes).with_values(H=round(H_adv - SLIDERS["H"].step, 10))
    assert _braking(below).summary.load_height_min_m < 0


def test_braking_explorer_default_floor_at_every_slider_extreme(table1):
    with explorer(nm.BrakingExplorer) as ex:
        assert ex.sliders["H"].value == 13.5 and ex.result.params.H == 13.5
        assert "11.586 m" in ex.readout.value  # Table 1's run, 13.5 m floor
        for corner in CORNERS:
            quiet_set(ex, **corner)
            assert ex.result.summary.load_height_min_m >= 0, corner
            assert "below the ground" not in ex.readout.value, corner
        # on Table 1's 2 m floor the slowest run goes 11.4 m into the ground: the readout says what to change
        quiet_set(ex, t_k=5.0, speed=0.5, load=25.0, rope_length=2.0, H=2.0)
        assert "below the ground by 11.433 m: raise H to at least 13.5 m</span>" in ex.readout.value
        quiet_set(ex, t_k=2.0, speed=0.14, load=250.0, rope_length=1.5)
        text = ex.readout.value
        assert ("below the ground by 0.322 m: raise H to at least 2.4 m, or shorten t<sub>k</sub> to 1.20 s, "
                "or lower the speed to 0.08 m/s, or shorten the rope to 1.15 m (any one of these)") in text
        q1 = np.array(ex.drawing.q1_line.get_ydata())
        quiet_set(ex, H=2.4)  # the floor is geometry: the curves stay
        assert "below the ground" not in ex.readout.value
        assert np.array_equal(ex.drawing.q1_line.get_ydata(), q1)
        case, values, params, _ = ex.describe()
        assert values["H"] == (2.4, "m") and params["H"] == 2.4 and params["t_k"] == 2.0


def test_braking_explorer_height_is_validated():
    with pytest.raises(CraneInputError, match=r"H \(lifting height\) must be a finite number between 2 and 15 m, "
                                              r"got 1.0 m"):
        nm.BrakingExplorer(H=1.0)
    with pytest.raises(CraneInputError, match="between 2 and 15 m"):
        nm.BrakingExplorer(H=float("nan"))
    with pytest.raises(CraneInputError, match="valid: t_k, rope_length, load, speed, H"):
        nm.BrakingExplorer(T=1.0)
    with explorer(nm.BrakingExplorer, H=2.0) as ex:
        assert ex.result.params.H == 2.0 and "0.086 m" in ex.readout.value


def test_drum_speed_panel_plots_q3_dot_whose_early_ripple_is_the_girders(table1):
    """The lifting explorer's drum-speed panel plots q̇3 (its label), and what 06's text says of it
    holds: in the paper's kinematics m3's velocity v3 = q̇3 − q̇1 rises without a ripple over the
    first 0.2 s, while q̇3 has one (it carries q̇1), and q̇3 is zero where the braking drum stops."""
    from crane.figures.plotting import LABELS, axis_label
    from crane.notebook.motion import BrakingExplorer, LiftingExplorer

    ex = LiftingExplorer(table1)
    r = ex.result
    assert np.allclose(ex.drawing.q3dot_line.get_ydata(), r.x[5])
    assert ex.drawing.ax_drum.get_ylabel() == axis_label("q3_dot", two_lines=True) and r"\dot q_3" in LABELS["q3_dot"]
    early = r.t < 0.2
    v3 = (r.x[5] - r.x[3])[early]
    assert np.all(np.diff(v3) > 0)                       # m3 speeds up smoothly
    assert np.any(np.diff(r.x[5][early]) < 0)            # q̇3 does not: the girder's swing
    assert np.max(np.abs(r.x[5][early] - v3 - r.x[3][early])) < 1e-15
    braking = BrakingExplorer(table1).result
    stop = braking.summary.drum_stop_s
    assert stop is not None and np.max(np.abs(braking.x[5][braking.t > stop])) < 1e-12  # held: q̇3 = 0
