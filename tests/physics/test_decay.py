"""The single-mass oscillator of crane.physics.decay: closed form, girder equation, δ measurement."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from crane.physics import decay as d
from crane.params.errors import CraneInputError
from crane.physics.formulas import girder_damping
from crane.numerics.solvers import solve

M1, C1, B1 = 75.0, 1.89e6, 1.2e4  # Table 1 girder, SI


def synthetic_decay(t, zeta, omega_n, amplitude=1.0, phase=0.3):
    """A e^{−ζω t} cos(ω_d t − φ): a decay with known δ, independent of crane.physics.decay."""
    omega_d = omega_n * np.sqrt(1 - zeta**2)
    return amplitude * np.exp(-zeta * omega_n * t) * np.cos(omega_d * t - phase)


# -- the exact relations --------------------------------------------------------------
@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.1, 0.5039526, 0.9])
def test_decrement_and_damping_ratio_are_inverse(zeta):
    delta = d.decrement_from_damping_ratio(zeta)
    assert d.damping_ratio_from_decrement(delta) == pytest.approx(zeta, abs=1e-14)


def test_table1_girder_numbers():
    zeta = B1 / (2 * np.sqrt(C1 * M1))
    assert zeta == pytest.approx(0.50395, abs=1e-5)
    delta = d.decrement_from_damping_ratio(zeta)
    assert delta == pytest.approx(3.666, abs=1e-3)
    # eq. (4) through the measured δ: too big by 1/√(1−ζ²) = +15.8 %
    assert girder_damping(M1, C1, delta) / B1 == pytest.approx(1 / np.sqrt(1 - zeta**2))
    assert girder_damping(M1, C1, delta) / B1 == pytest.approx(1.158, abs=1e-3)
    assert d.damping_from_decrement(M1, C1, delta) == pytest.approx(B1, rel=1e-12)


def test_decrement_rejects_damping_without_peaks():
    with pytest.raises(CraneInputError, match="damping ratio"):
        d.decrement_from_damping_ratio(1.0)


# -- closed-form response ----------------------------------------------------------------
@pytest.mark.parametrize("b", [0.0, 1.2e3, 1.2e4, 2 * np.sqrt(C1 * M1), 4e4])  # light .. critical .. over
def test_oscillator_response_matches_a_numerical_solution(b):
    force = (3000.0, -200.0, -450.0)
    t = np.linspace(0.0, 0.3, 301)
    x, v = d.oscillator_response(t, M1, b, C1, x0=1e-3, v0=-0.05, force=force)

    def rhs(s, y):
        f = force[0] + force[1] * s + force[2] * s * s
        return [y[1], (f - b * y[1] - C1 * y[0]) / M1]

    ref = solve_ivp(rhs, (0.0, 0.3), [1e-3, -0.05], t_eval=t, method="DOP853", rtol=1e-12, atol=1e-15)
    assert np.max(np.abs(x - ref.y[0])) < 1e-11
    assert np.max(np.abs(v - ref.y[1])) < 1e-9


def test_constant_force_settles_at_the_static_deflection():
    x, v = d.oscillator_response([5.0], M1, B1, C1, force=(2452.5,))
    assert x[0] == pytest.approx(2452.5 / C1, rel=1e-12)
    assert abs(v[0]) < 1e-12


def test_piecewise_response_carries_the_state_across_pieces():
    with pytest.raises(CraneInputError, match="first piece"):
        d.piecewise_response([0.0], M1, B1, C1, 0.0, 0.0, [(0.1, (1.0,))])
    t = np.linspace(0.0, 0.2, 201)
    x, v = d.piecewise_response(t, M1, B1, C1, 1e-3, 0.0, [(0.0, (1000.0, 0.0, -2e4)), (0.1, (0.0,))])

    def rhs(force):
        return lambda s, y: [y[1], (force(s) - B1 * y[1] - C1 * y[0]) / M1]

    first = solve_ivp(rhs(lambda s: 1000.0 - 2e4 * s * s), (0.0, 0.1), [1e-3, 0.0], rtol=1e-12, atol=1e-15,
                      method="DOP853", t_eval=t[t <= 0.1])
    second = solve_ivp(rhs(lambda s: 0.0), (0.1, 0.2), first.y[:, -1], rtol=1e-12, atol=1e-15,
                       method="DOP853", t_eval=t[t > 0.1])
    ref = np.concatenate([first.y, second.y], axis=1)
    assert np.max(np.abs(x - ref[0])) < 1e-12
    assert np.max(np.abs(v - ref[1])) < 1e-9


def test_free_decay_peaks_are_exp_delta_apart():
    zeta = B1 / (2 * np.sqrt(C1 * M1))
    omega_d = np.sqrt(C1 / M1) * np.sqrt(1 - zeta**2)
    Td = 2 * np.pi / omega_d
    x = d.free_decay(np.array([0.0, Td, 2 * Td]), M1, B1, C1, 1e-3)
    assert x[0] / x[1] == pytest.approx(np.exp(d.decrement_from_damping_ratio(zeta)), rel=1e-10)
    assert x[1] / x[2] == pytest.approx(x[0] / x[1], rel=1e-10)


# -- the girder equation against the three-mass model -----------------------------------
def test_girder_equation_reproduces_the_paper_model_lifting(table1):
    r = solve(table1, "lifting", dt=5e-4)
    q1 = d.girder_response(table1, r.t, "lifting")
    assert np.max(np.abs(q1 - r.x[0])) < 1e-14


def test_girder_equation_reproduces_the_paper_model_braking_until_the_drum_stops(table1):
    r = solve(table1, "braking", dt=1e-3)
    stop = r.summary.drum_stop_s
    q1 = d.girder_response(table1, r.t, "braking")
    slipping = r.t < stop
    assert np.max(np.abs(q1[slipping] - r.x[0][slipping])) < 1e-14
    # after the stop the brake holds the drum: the force on the girder is no longer F_k
    assert np.max(np.abs(q1[~slipping] - r.x[0][~slipping])) > 1e-6


def test_girder_equation_does_not_describe_the_rope_loaded_variant(table1):
    r = solve(table1, "lifting", variant="rope-loaded", dt=1e-3)
    assert np.max(np.abs(d.girder_response(table1, r.t) - r.x[0])) > 1e-4


def test_girder_response_rejects_an_unknown_case(table1):
    with pytest.raises(CraneInputError, match="valid: lifting, braking"):
        d.girder_response(table1, [0.0], "liftoff")


# -- measuring δ ---------------------------------------------------------------------------
@pytest.mark.parametrize("zeta", [0.005, 0.05, 0.2, 0.5, 0.7])
def test_measured_decrement_of_a_synthetic_decay(zeta):
    omega_n = 2 * np.pi * 25.0
    t = np.arange(0.0, 0.5, 1e-3)           # 1 kHz, 40 samples a period
    x = 2e-3 + synthetic_decay(t, zeta, omega_n, amplitude=1.3e-3)  # rest at 2 mm
    m = d.measure_log_decrement(t, x, rest=2e-3, rel_floor=1e-9)
    delta = 2 * np.pi * zeta / np.sqrt(1 - zeta**2)
    assert m.t_peaks.size >= 2
    assert m.delta == pytest.approx(delta, rel=1e-5)
    assert np.allclose(m.deltas, delta, rtol=1e-4)
    assert m.period_s == pytest.approx(2 * np.pi / (omega_n * np.sqrt(1 - zeta**2)), rel=1e-5)
    assert m.zeta == pytest.approx(zeta, rel=1e-5)


def test_measurement_on_the_exact_girder_decay_recovers_b1_only_exactly():
    t = np.arange(0.0, 0.4, 5e-4)
    x = d.free_decay(t, M1, B1, C1, 1.2976e-3)
    m = d.measure_log_decrement(t, x)
    assert m.delta == pytest.approx(3.666, abs=1e-3)
    assert m.b_exact(M1, C1) == pytest.approx(B1, rel=1e-6)
    assert m.b_eq4(M1, C1) == pytest.approx(1.158 * B1, rel=1e-3)


def test_measurement_is_not_fooled_by_coarse_sampling():
    # 20 samples a period: the peaks fall between the samples
    omega_n, zeta = 2 * np.pi * 25.0, 0.1
    t = np.arange(0.0, 0.6, 2e-3)
    m = d.measure_log_decrement(t, synthetic_decay(t, zeta, omega_n))
    assert m.delta == pytest.approx(2 * np.pi * zeta / np.sqrt(1 - zeta**2), rel=1e-3)
    naive = np.log(np.max(synthetic_decay(t, zeta, omega_n)[5:25]) / np.max(synthetic_decay(t, zeta, omega_n)[25:45]))
    assert naive != pytest.approx(m.delta, rel=1e-3)  # the raw samples would not do


def test_measurement_needs_two_peaks():
    t = np.linspace(0.0, 0.2, 401)
    overdamped = d.free_decay(t, M1, 3 * np.sqrt(C1 * M1), C1, 1e-3)
    with pytest.raises(CraneInputError, match="at least two peaks"):
        d.measure_log_decrement(t, overdamped)
    with pytest.raises(CraneInputError, match="ascending"):
        d.measure_log_decrement(t[::-1], overdamped)
    with pytest.raises(CraneInputError, match="same length"):
        d.measure_log_decrement(t, overdamped[:-1])
