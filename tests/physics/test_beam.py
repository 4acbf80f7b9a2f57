"""The girder as a beam (crane.physics.beam): closed forms of the beam theory, the three-mass limit,
energy, the girder identity, and the three solvers on one model."""
import math

import numpy as np
import pytest

from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError
from crane.physics.beam import (STEEL_ZETA, BeamGirder, lumped_equivalent, quasi_static_stiffness,
                                static_deflection_exact, static_moment_exact)
from crane.physics.model import CraneModel


@pytest.fixture(scope="module")
def beam(table1):
    return BeamGirder.from_params(table1)


def observed_order(errors, modes):
    """The slope of log(error) against log(N) between the first and the last N."""
    return -math.log(errors[-1] / errors[0]) / math.log(modes[-1] / modes[0])


# -- statics ------------------------------------------------------------------------------
@pytest.mark.parametrize("a_over_L", [0.5, 0.3, 0.1])
def test_static_deflection_under_the_trolley_tends_to_the_closed_form(beam, a_over_L):
    """Σ φ_n² P/k_n → P a² b²/(3EIL), the error falling as N⁻³ (the tail Σ 1/n⁴)."""
    P = 2452.5
    exact = static_deflection_exact(P, a_over_L * beam.span, a_over_L * beam.span, beam.span, beam.EI)
    a, b = a_over_L * beam.span, (1 - a_over_L) * beam.span
    assert exact == pytest.approx(P * a**2 * b**2 / (3 * beam.EI * beam.span), rel=1e-14)
    modes = [8, 16, 32, 64]
    errors = [abs(beam.with_options(a_over_L=a_over_L, modes=N).static_outputs(None, P)["q1_m"] - exact) / exact
              for N in modes]
    assert all(e2 < e1 for e1, e2 in zip(errors, errors[1:]))
    assert 2.6 < observed_order(errors, modes) < 3.4
    assert errors[-1] < 1e-5


def test_static_moment_converges_only_as_one_over_N(beam):
    """M(a) = Σ EI (nπ/L)² φ_n η_n → P a b / L, the error falling as N⁻¹: the moment needs far more modes."""
    P, a_over_L = 2452.5, 0.3
    exact = static_moment_exact(P, a_over_L * beam.span, beam.span)
    modes = [8, 16, 32, 64]
    errors = [abs(beam.with_options(a_over_L=a_over_L, modes=N).static_outputs(None, P)["moment_N_m"] - exact) / exact
              for N in modes]
    assert 0.8 < observed_order(errors, modes) < 1.2
    deflection_error = abs(beam.with_options(a_over_L=a_over_L, modes=8).static_outputs(None, P)["q1_m"]
                           / static_deflection_exact(P, 1.5, 1.5, 5.0, beam.EI) - 1)
    assert errors[0] > 100 * deflection_error


def test_quasi_static_stiffness_is_eq2_at_midspan_and_the_closed_form_elsewhere(beam):
    assert quasi_static_stiffness(beam.EI, beam.span, 0.5 * beam.span) == pytest.approx(48 * beam.EI / beam.span**3)
    for x in (0.1, 0.3, 0.45):
        c = quasi_static_stiffness(beam.EI, beam.span, x * beam.span)
        assert c == pytest.approx(1.0 / static_deflection_exact(1.0, x * beam.span, x * beam.span, beam.span, beam.EI))
        # the many-mode beam agrees
        fine = beam.with_options(a_over_L=x, modes=64).static_outputs(None, 1.0)["q1_m"]
        assert fine * c == pytest.approx(1.0, rel=1e-5)


# -- frequencies --------------------------------------------------------------------------
def test_bare_beam_frequencies_are_the_closed_form():
    """(nπ/L)² √(EI/μ)/2π; L = 10 m, EI = 1e8 N m², μ = 100 kg/m: f1 = π²/100 · 1000/2π = 15.708 Hz."""
    g = BeamGirder(span=10.0, EI=1e8, mu=100.0, trolley_mass=0.0, a_over_L=0.37, modes=5)
    f = g.girder_frequencies_hz()
    assert f[0] == pytest.approx(math.pi / 20 * 100, rel=1e-12)
    assert f == pytest.approx([n**2 * math.pi / 20 * 100 for n in range(1, 6)], rel=1e-12)
    assert g.bare_frequencies_hz() == pytest.approx(f, rel=1e-12)


@pytest.mark.parametrize("a_over_L,within", [(0.5, 0.01), (0.25, 0.04)])
def test_a_heavy_trolley_lowers_the_first_frequency_as_rayleigh_predicts(a_over_L, within):
    """Rayleigh's quotient with the first bare mode bounds f1 from above; more modes lower f1 (Ritz)."""
    g = BeamGirder(span=10.0, EI=1e8, mu=100.0, trolley_mass=2000.0, a_over_L=a_over_L, modes=1)
    bare = g.bare_frequencies_hz()[0]
    rayleigh = g.rayleigh_frequency_hz()
    assert rayleigh < 0.8 * bare           # the trolley of twice the girder's mass lowers it much
    first = [g.with_options(modes=N).girder_frequencies_hz()[0] for N in (1, 2, 4, 8, 16)]
    assert first[0] == pytest.approx(rayleigh, rel=1e-12)    # one mode: the quotient itself
    assert all(f2 <= f1 * (1 + 1e-12) for f1, f2 in zip(first, first[1:]))
    assert first[-1] <= rayleigh
    # the sine is a good trial shape at midspan, less so off it (the point mass bends the shape)
    assert first[-1] > (1 - within) * rayleigh
    # the point mass on a massless beam: sqrt(c(a)/m_t) bounds it from above as well
    c_a = float(g.quasi_static_stiffness())
    assert first[-1] < math.sqrt(c_a / 2000.0) / (2 * math.pi)


# -- the three-mass limit -------------------------------------------------------------------
def test_one_mode_at_midspan_has_the_sine_mass_and_stiffness(beam):
    m1, c1 = lumped_equivalent(beam)
    assert m1 == pytest.approx(0.5 * beam.mu * beam.span)
    assert c1 / (beam.EI / beam.span**3) == pytest.approx(math.pi**4 / 2)
    assert math.pi**4 / 2 == pytest.approx(48.705, abs=1e-3)


@pytest.mark.parametrize("case,variant", [("lifting", "paper"), ("lifting", "rope-loaded"),
                                          ("braking", "paper"), ("braking", "rope-loaded"),
                                          ("liftoff", "rope-loaded")])
def test_one_mode_at_midspan_is_a_three_mass_model(table1, case, variant):
    """N = 1, a = L/2 with a trolley: the same run as three masses with m1 = μL/2 + m_t, c1 = π⁴EI/2L³,
    b1 = 2ζ√(c1 m1)."""
    g = BeamGirder(span=5.0, EI=4.9e6, mu=25.0, trolley_mass=12.0, a_over_L=0.5, modes=1)
    m1, c1 = lumped_equivalent(g)
    zeta = float(g.damping_ratio(table1))
    three = table1.with_values(m1=m1, c1=c1, b1=2 * zeta * math.sqrt(c1 * m1))
    r_beam = solve(table1, case, variant=variant, girder=g, dt=5e-4)
    r_three = solve(three, case, variant=variant, dt=5e-4)
    assert np.allclose(r_beam.lumped, r_three.x, rtol=1e-9, atol=1e-12)
    assert r_beam.summary.psi_girder == pytest.approx(r_three.summary.psi_girder, rel=1e-9)
    assert r_beam.summary.psi_rope == pytest.approx(r_three.summary.psi_rope, rel=1e-9)


def test_table1_beam_keeps_the_papers_damping_ratio(table1, beam):
    zeta = table1.b1 / (2 * math.sqrt(table1.c1 * table1.m1))
    assert float(beam.damping_ratio(table1)) == pytest.approx(zeta)
    assert zeta == pytest.approx(0.504, abs=5e-4)
    steel = beam.with_options(zeta=STEEL_ZETA)
    assert steel.damping_ratio(table1) == pytest.approx(0.05 / (2 * math.pi))


# -- dynamics: energy, identity, solvers --------------------------------------------------------
@pytest.mark.parametrize("case,variant", [("lifting", "paper"), ("lifting", "rope-loaded"), ("braking", "paper"),
                                          ("liftoff", "rope-loaded")])
def test_energy_balance_of_the_beam(table1, beam, case, variant):
    g = beam.with_options(modes=4, a_over_L=0.3)
    r = solve(table1, case, variant=variant, girder=g, dt=None, t_end=1.0 if case != "braking" else 7.0)
    e = r.energy_balance()
    scale = max(e["work_J"].abs().max(), e["dissipated_J"].abs().max(), 1.0)
    assert e["residual_J"].abs().max() < 1e-6 * scale


def test_girder_identity_of_the_beam(table1, beam):
    """Paper's kinematics: M_g η̈ + B_g η̇ + K_g η = φ (F_p − m_t q̈1), the beam's form of m1 q̈1 + b1 q̇1 + c1 q1 = F_p."""
    g = BeamGirder(span=5.0, EI=4.9e6, mu=25.0, trolley_mass=12.0, a_over_L=0.3, modes=4)
    r = solve(table1, "lifting", girder=g, dt=None, t_end=0.5)
    M_g, B_g, K_g = g.matrices(table1)
    phi = g.shape_at_trolley()
    eta, eta_d, eta_dd = r.q[:4], r.qd[:4], r.qdd[:4]
    q1_dd = phi @ eta_dd
    lhs = M_g @ eta_dd + B_g @ eta_d + K_g @ eta
    rhs = np.outer(phi, r.hoist_force - g.trolley_mass * q1_dd)
    assert np.max(np.abs(lhs - rhs)) < 1e-8 * np.max(np.abs(rhs))


def test_exact_rk4_and_scipy_agree_on_the_beam(table1, beam):
    g = beam.with_options(modes=3, a_over_L=0.3)
    exact = solve(table1, "lifting", girder=g, dt=2e-4, t_end=0.3)
    rk4 = solve(table1, "lifting", girder=g, dt=2e-4, t_end=0.3, method="rk4")
    ivp = solve(table1, "lifting", girder=g, dt=2e-4, t_end=0.3, method="scipy", rtol=1e-10, atol=1e-13)
    scale = np.max(np.abs(exact.q1 - exact.q1[0]))
    assert np.max(np.abs(rk4.q1 - exact.q1)) < 1e-6 * scale
    assert np.max(np.abs(ivp.q1 - exact.q1)) < 1e-6 * scale
    assert rk4.summary.psi_moment == pytest.approx(exact.summary.psi_moment, rel=1e-5)


def test_rk4_on_the_beam_is_fourth_order(table1, beam):
    g = beam.with_options(modes=2, a_over_L=0.3)
    exact = solve(table1, "lifting", girder=g, dt=1e-4, t_end=0.1)
    errs = []
    for h in (1e-4, 5e-5):
        r = solve(table1, "lifting", girder=g, dt=h, t_end=0.1, method="rk4")
        errs.append(abs(r.q1[-1] - exact.q1[-1]))
    assert 3.6 < math.log2(errs[0] / errs[1]) < 4.4


def test_beam_run_starts_in_equilibrium_without_the_drive_step(table1, beam):
    """With F_din = 0 the load hangs still: the static deflection of the N modes is an equilibrium."""
    still = table1.with_values(F_din=0.0)
    r = solve(still, "lifting", girder=beam.with_options(modes=6, a_over_L=0.2), dt=None, t_end=0.2)
    assert np.max(np.abs(r.q1 - r.q1[0])) < 1e-12 * r.q1[0]
    assert r.summary.psi_girder == pytest.approx(1.0, abs=1e-12)


def test_summary_of_the_beam_has_the_three_mass_keys_and_its_own(table1, beam):
    r = solve(table1, "lifting", girder=beam.with_options(modes=2, a_over_L=0.3), dt=None)
    d = r.summary.as_dict()
    three = solve(table1, "lifting").summary.as_dict()
    assert set(three) < set(d)
    assert {"q_mid_max_m", "psi_moment", "frequencies_hz", "modes", "trolley_a_over_L"} <= set(d)
    assert "modes" not in three
    assert d["modes"] == 2 and d["trolley_a_over_L"] == 0.3
    assert d["q1_static_m"] == pytest.approx(beam.with_options(modes=2, a_over_L=0.3).static_outputs(None, table1.Q)["q1_m"])
    frame = r.frame
    assert {"q_mid_m", "moment_N_m"} <= set(frame.columns)


# -- inputs -------------------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs,match", [
    (dict(modes=0), r"modes \(number of beam modes N\) must be between 1 and 64, got 0"),
    (dict(modes=1000), r"between 1 and 64, got 1000"),
    (dict(modes=2.5), r"must be a whole number"),
    (dict(a_over_L=1.0), r"a_over_L \(trolley position a/L\) must be between 0.01 and 0.99, got 1"),
    (dict(a_over_L=0.0), r"a_over_L"),
    (dict(span=0.5), r"span \(span of the girder L\) must be between 1 and 100 m, got 0.5 m"),
    (dict(EI=-1.0), r"EI \(bending stiffness of the girder EI\) must be a finite number > 0 N m\^2"),
    (dict(mu=math.nan), r"mu \(mass per length of the girder\)"),
    (dict(zeta=5.0), r"zeta \(modal damping ratio of the girder\) must be between 0 and 2"),
])
def test_bad_beam_inputs_are_refused_with_one_line(kwargs, match):
    values = dict(span=5.0, EI=4.9e6, mu=30.0, trolley_mass=0.0, a_over_L=0.5, modes=4)
    values.update(kwargs)
    with pytest.raises(CraneInputError, match=match):
        BeamGirder(**values)


def test_the_lumped_model_is_unchanged_by_the_girder_interface(table1):
    m = CraneModel(table1, "lifting")
    assert m.n_coordinates == 3
    assert np.array_equal(m.transform, np.eye(3))
    assert m.damping_matrix.tolist() == [[table1.b1, 0, 0], [0, table1.b2, 0], [0, 0, 0]]


# -- the beam's sweep ------------------------------------------------------------------------------
def test_beam_sweep_is_the_solvers_run(table1, beam):
    """Over a/L × T the closed form of the girder identity gives the solver's peaks (its full 3 s runs)."""
    from crane.numerics.sweep_beam import beam_sweep

    g = beam.with_options(modes=6)
    positions, times = [0.5, 0.15], [1.5, 0.05]
    s = beam_sweep(table1, g, positions, times)
    assert s.psi_q1.shape == (2, 2)
    for i, a in enumerate(positions):
        for j, T in enumerate(times):
            r = solve(table1.varied(T=T), "lifting", girder=g.with_options(a_over_L=a), dt=None, t_end=3.0).summary
            assert s.psi_q1[i, j] == pytest.approx(r.psi_girder, rel=1e-10)
            assert s.psi_moment[i, j] == pytest.approx(r.psi_moment, rel=1e-10)
            assert s.t_q1_max_s[i, j] == pytest.approx(r.t_q1_max_s, abs=1e-9)
    # a shorter start raises both factors
    assert np.all(s.psi_q1[:, 1] > s.psi_q1[:, 0] + 0.1)


def test_beam_sweep_refuses_an_empty_grid(table1, beam):
    from crane.numerics.sweep_beam import beam_sweep

    with pytest.raises(CraneInputError, match="non-empty 1-D grids"):
        beam_sweep(table1, beam, [], [1.5])


def test_the_resolving_step_for_rk4_is_one_it_accepts():
    """A beam of 8 modes needs a finer step than 1 ms: the step found for RK4 passes the step
    check and is within RK4's stability limit (it once raised a NameError on this path)."""
    from crane.numerics.rk4_stability import eigenvalues_of, step_limit
    from crane.params.parameters import CraneParameters
    from crane.numerics.solvers import check_step, resolving_step
    from crane.physics.model import CraneModel

    p = CraneParameters.from_table1()
    phases = CraneModel(p, "lifting", "paper", girder=BeamGirder.from_params(p, modes=8)).phases()
    h = resolving_step(phases, "rk4")
    check_step(phases, "rk4", h)
    assert 0 < h <= step_limit(eigenvalues_of(phases)) and h < 1e-3
