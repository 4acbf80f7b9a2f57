"""Sweeps (crane.numerics.sweeps) agree point by point with single simulations (correctness only).

Tolerance. A single simulation samples every dt and refines the largest
sample with a cubic Hermite interpolant evaluated on 65 points
(crane.numerics.results.hermite_peak). For an oscillation of amplitude R and angular
frequency ω its error is at most the interpolation error (ω dt)^4/384 R plus
the grid error ½ (ω dt/64)² R / 4 of the 65 points; R is at most the peak
itself. The sweep refines its peaks to round-off, so the two must agree to
that bound, computed below from the scenario's fastest natural frequency. At
dt = 0.25 ms it is about 1e-7; the agreement found is about 1e-9.
"""
import math

import numpy as np
import pytest
from scipy.linalg import expm

from crane.analysis.modes import natural_frequencies
from crane.params.errors import CraneInputError
from crane.physics.liftoff import LiftoffModel
from crane.physics.model import CraneModel
from crane.numerics.exact import augmented
from crane.numerics.sweep_batch import taylor_matrix
from crane.numerics.solvers import DEFAULT_T_END, solve
from crane.numerics.sweeps import (
    sweep, sweep_speed_rope_length, sweep_T_load, sweep_tk_speed,
)

DT = 2.5e-4


def single(params, case, variant="paper", drive="speed", **kw):
    kw.setdefault("t_end", DEFAULT_T_END[case])  # the sweep's window
    if case == "liftoff":
        return solve(params, "liftoff", liftoff={"drive": drive}, dt=DT, **kw)
    return solve(params, case, variant=variant, dt=DT, **kw)


def tolerance(params, case, variant):
    """Bound on a single simulation's relative peak error at DT (module docstring)."""
    kin = "lifting" if case == "liftoff" else case
    model = CraneModel(params, kin, "rope-loaded" if case == "liftoff" else variant)
    omega = natural_frequencies(model).angular.max()
    if case == "liftoff":   # the girder on the ground: c1 and c_ue in parallel
        omega = max(omega, math.sqrt((params.c1 + params.c_ue) / params.m1))
    x = omega * DT
    return 2 * (x**4 / 384 + 0.5 * (x / 64) ** 2 / 4)


def check_against_single(s, params, case, variant="paper", drive="speed"):
    for i, a in enumerate(s.x):
        for j, b in enumerate(s.y):
            q = params.varied(**{s.x_name: float(a), s.y_name: float(b)})
            ref = single(q, case, variant, drive)
            r = ref.summary
            tol = tolerance(q, case, variant)
            assert s.psi_girder[i, j] == pytest.approx(r.psi_girder, rel=tol)
            assert s.q1_max_m[i, j] == pytest.approx(r.q1_max_m, rel=tol)
            assert s.psi_rope[i, j] == pytest.approx(r.psi_rope, rel=tol)
            assert s.rope_force_max_N[i, j] == pytest.approx(r.rope_force_max_N, rel=tol)
            assert s.q1_static_m[i, j] == pytest.approx(r.q1_static_m, rel=1e-15)
            # the time of the peak: the Hermite grid is dt/64 apart
            assert abs(s.t_q1_max_s[i, j] - r.t_q1_max_s) <= DT / 32
            for name, times in s.events.items():
                expected = ref.events.get(name)
                if expected is None:
                    assert np.isnan(times[i, j])
                else:
                    assert times[i, j] == pytest.approx(expected, abs=1e-9)


def test_sweep_points_are_varied_sets(table1):
    """The sweep's scenarios are params.varied(...) (one slider function, vary, behind both)."""
    s = sweep(table1, "braking", t_k=[0.5, 2.0], load=[100.0, 600.0])
    for i, t_k in enumerate(s.x):
        for j, load in enumerate(s.y):
            q = table1.varied(t_k=float(t_k), load=float(load))
            assert s.q1_static_m[i, j] == q.q1_static


@pytest.mark.parametrize("bad, match", [
    (dict(T=[1.0, -1.0]), r"T \(acceleration time\) must be a finite number > 0 s, got -1.0 s"),
    (dict(rope_length=[2.5]), r"rope_length sets l .* must be <= H = 2.0 m"),
    (dict(load=[np.nan]), r"load \(load mass\) must be a finite number > 0 kg"),
    (dict(height=[1.0]), r"unknown slider 'height'"),
])
def test_sweep_rejects_bad_slider_values(table1, bad, match):
    axes = {**bad, **({"speed": [0.14]} if "speed" not in bad else {"T": [1.5]})}
    with pytest.raises(CraneInputError, match=match):
        sweep(table1, **axes)


@pytest.mark.parametrize("variant", ["paper", "rope-loaded"])
def test_T_load_lifting_agrees_with_single_simulations(table1, variant):
    s = sweep_T_load(table1, [0.3, 1.5, 4.0], [60.0, 250.0], variant=variant)
    assert s.psi_girder.shape == (3, 2) and s.x_name == "T" and s.y_name == "load"
    assert s.fast_path == ("closed-form" if variant == "paper" else "batch")
    check_against_single(s, table1, "lifting", variant)


@pytest.mark.parametrize("variant", ["paper", "rope-loaded"])
def test_tk_speed_braking_agrees_with_single_simulations(table1, variant):
    # t_k = 0.3 s with 0.05 m/s: the drum stops within the 8 s window; 3 s at 0.3 m/s: it does not
    s = sweep_tk_speed(table1, [0.3, 1.0, 3.0], [0.05, 0.3], variant=variant)
    stops = s.events["drum_stop"]
    assert np.isfinite(stops).any() and np.isnan(stops).any()
    check_against_single(s, table1, "braking", variant)


@pytest.mark.parametrize("variant", ["paper", "rope-loaded"])
def test_speed_rope_length_lifting_agrees_with_single_simulations(table1, variant):
    s = sweep_speed_rope_length(table1, [0.05, 0.3], [0.4, 1.5, 2.0], variant=variant)
    check_against_single(s, table1, "lifting", variant)
    if variant == "paper":   # the girder does not see the rope (docs/model-notes.md)
        assert np.ptp(s.psi_girder, axis=1).max() < 1e-12
        assert np.ptp(s.psi_rope, axis=1).min() > 1e-3


@pytest.mark.parametrize("drive", ["speed", "force"])
def test_speed_rope_length_liftoff_agrees_with_single_simulations(table1, drive):
    s = sweep_speed_rope_length(table1, [0.05, 0.14], [0.5, 1.5], case="liftoff", drive=drive)
    assert s.variant == "rope-loaded" and s.drive == drive
    check_against_single(s, table1, "liftoff", drive=drive)


def test_liftoff_sweep_over_T_and_load(table1):
    # the force drive's law switches at T: before and after lift-off
    s = sweep(table1, "liftoff", drive="force", T=[0.02, 1.5], load=[100.0, 400.0])
    t_lo = s.events["liftoff"]
    assert t_lo[0, 0] < 0.02 < t_lo[0, 1] and (t_lo[1] < 1.5).all()
    check_against_single(s, table1, "liftoff", drive="force")


@pytest.mark.parametrize("case, axes", [
    ("lifting", dict(T=[0.2, 1.5, 3.0], load=[25.0, 500.0, 1000.0])),
    ("braking", dict(t_k=[0.2, 1.0, 5.0], speed=[0.02, 0.14, 0.5])),
    ("lifting", dict(speed=[0.02, 0.5], rope_length=[0.25, 2.0])),
])
def test_closed_form_equals_batched_exponentials(table1, case, axes):
    """Two independent fast paths for the paper's model."""
    a = sweep(table1, case, **axes)
    b = sweep(table1, case, fast_path="batch", **axes)
    assert a.fast_path == "closed-form" and b.fast_path == "batch"
    for name in ("psi_girder", "psi_rope", "t_q1_max_s"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-11, atol=1e-12)
    for name in a.events:
        np.testing.assert_allclose(a.events[name], b.events[name], rtol=0, atol=1e-9)


@pytest.mark.parametrize("case, variant, drive", [
    ("braking", "paper", "speed"), ("braking", "rope-loaded", "speed"), ("liftoff", "", "speed"),
])
def test_undamped_beating_finds_the_global_maximum(table1, case, variant, drive):
    """Without damping the modes beat and many maxima are nearly equal: the sweep must
    find the largest (a single simulation at a fine step is the reference)."""
    p = table1.with_values(b1=0.0, b2=0.0)
    if case == "liftoff":
        s = sweep(p, case, drive=drive, speed=[p.v_diz], rope_length=[p.l])
        ref = solve(p, case, liftoff={"drive": drive}, dt=5e-5, t_end=DEFAULT_T_END[case]).summary
    else:
        s = sweep(p, case, variant=variant, t_k=[p.t_k], speed=[p.v_diz])
        ref = solve(p, case, variant=variant, dt=5e-5, t_end=DEFAULT_T_END[case]).summary
    assert s.q1_max_m[0, 0] == pytest.approx(ref.q1_max_m, rel=1e-9)
    assert s.rope_force_max_N[0, 0] == pytest.approx(ref.rope_force_max_N, rel=1e-9)
    assert abs(s.t_q1_max_s[0, 0] - ref.t_q1_max_s) < 1e-5


def test_rope_slack_is_flagged(table1):
    p = table1.with_values(b1=0.0, b2=0.0)
    s = sweep(p, "liftoff", speed=[0.1, 0.3], rope_length=[1.5])
    for k, v in enumerate((0.1, 0.3)):
        low = solve(p.varied(speed=v), "liftoff").rope_force.min()
        assert bool(s.rope_slack[k, 0]) == (low < 0)
    assert not s.rope_slack[0, 0] and s.rope_slack[1, 0]


def test_immediate_liftoff_is_outside_the_speed_drive(table1):
    # b2 v >= m2 g at 0.7 m/s: LiftoffModel refuses it, the sweep leaves NaN
    s = sweep(table1, "liftoff", speed=[0.14, 0.5], rope_length=[0.25, 1.5])
    for i, v in enumerate((0.14, 0.5)):
        for j, l in enumerate((0.25, 1.5)):
            q = table1.varied(speed=v, rope_length=l)
            if q.b2 * q.v_diz >= q.m2 * q.g:
                assert np.isnan(s.psi_girder[i, j])
                with pytest.raises(CraneInputError):
                    LiftoffModel(q, "speed")
            else:
                assert np.isfinite(s.psi_girder[i, j])
    assert 0 < np.isnan(s.psi_girder).sum() < 4


def test_taylor_exponential_matches_expm(table1):
    for case, variant in (("lifting", "paper"), ("braking", "rope-loaded")):
        phase = CraneModel(table1, case, variant).phases()[0]
        G = augmented(phase.A[None], phase.forcing[None])
        rho = np.abs(np.linalg.eigvals(phase.A)).max()
        h = np.array([0.4 / rho])
        Phi = taylor_matrix(G, h)[0]
        ref = expm(G[0] * h[0])
        assert np.abs(Phi - ref).max() <= 1e-13 * np.abs(ref).max()


def test_sweep_frame_and_bad_input(table1):
    s = sweep_T_load(table1, [1.0, 1.5], [100.0, 200.0, 300.0])
    f = s.frame()
    assert len(f) == 6 and {"T", "load", "psi_girder", "q1_max_m", "psi_rope"} <= set(f.columns)
    assert f["psi_girder"].iloc[4] == s.psi_girder[1, 1]
    with pytest.raises(CraneInputError, match="exactly two sliders"):
        sweep(table1, "lifting", T=[1.0])
    with pytest.raises(CraneInputError, match="closed-form"):
        sweep(table1, "lifting", variant="rope-loaded", fast_path="closed-form", T=[1.0], load=[250.0])
    with pytest.raises(CraneInputError, match="case"):
        sweep(table1, "hoisting", T=[1.0], load=[250.0])
    with pytest.raises(CraneInputError, match="t_end"):
        sweep(table1, "lifting", t_end=-1.0, T=[1.0], load=[250.0])
