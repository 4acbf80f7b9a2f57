"""Natural frequencies, stress, the sympy derivation against the numeric model."""
import numpy as np
import pytest
import sympy as sp

from crane.physics import derivation as d
from crane.analysis.modes import natural_frequencies
from crane.analysis.stress import paper_stress_comparison, stress
from crane.physics.model import CraneModel
from crane.numerics.solvers import solve


@pytest.mark.parametrize("case", ["lifting", "braking"])
@pytest.mark.parametrize("variant", ["paper", "rope-loaded"])
def test_modes_solve_the_eigenproblem(table1, case, variant):
    model = CraneModel(table1, case, variant)
    modes = natural_frequencies(model)
    M, K = model.mass_matrix, model.stiffness_matrix
    assert modes.frequencies_hz[0] == 0.0  # the drum's rigid-body mode
    assert np.all(np.diff(modes.frequencies_hz) > 0)
    for w, phi in zip(modes.angular, modes.shapes.T):
        assert np.allclose(K @ phi, w**2 * M @ phi, atol=1e-9 * np.abs(K).max())
    assert np.allclose(modes.shapes.T @ M @ modes.shapes, np.eye(3), atol=1e-9)
    # rigid mode: no spring stretched
    assert np.allclose(K @ modes.shapes[:, 0], 0, atol=1e-9)


def test_frequencies_against_two_limits(table1):
    # a very soft rope decouples the girder: its frequency tends to sqrt(c1/m1)
    soft = table1.with_values(c_ue=1e3)   # the softest rope of RANGES
    f = natural_frequencies(CraneModel(soft, "lifting")).frequencies_hz
    assert f[2] == pytest.approx(np.sqrt(1.89e6 / 75) / (2 * np.pi), rel=1e-5)
    # and a very stiff girder leaves the load on the rope against the drum:
    # reduced mass m2 m3/(m2+m3) on c_ue
    stiff = table1.with_values(c1=1e10)   # the stiffest girder of RANGES
    f = natural_frequencies(CraneModel(stiff, "lifting")).frequencies_hz
    mu = 250 * 4150 / 4400
    assert f[1] == pytest.approx(np.sqrt(6.25e5 / mu) / (2 * np.pi), rel=1e-5)


def test_free_vibration_matches_the_eigenfrequency(table1):
    """Undamped release from a mode shape oscillates at that mode's frequency."""
    p = table1.with_values(b1=0.0, b2=0.0, F_din=0.0)
    model = CraneModel(p, "lifting")
    modes = natural_frequencies(model)
    from crane.numerics.solvers import run_model

    class Released(CraneModel):
        def initial_state(self):
            x = super().initial_state()
            x[:3] += 1e-4 * modes.shapes[:, 2] / np.abs(modes.shapes[:, 2]).max()
            return x

    r = run_model(Released(p, "lifting"), t_end=1.0, dt=1e-4)
    q1 = r.x[0] - p.q1_static
    crossings = np.flatnonzero(np.diff(np.sign(q1)) > 0)
    period = np.diff(r.t[crossings]).mean()
    assert 1 / period == pytest.approx(modes.frequencies_hz[2], rel=1e-3)


def test_stress_is_linear_and_calibrated():
    assert stress(2e-3, 2e-3) == pytest.approx(80.64e6)
    assert stress(1e-3, 2e-3, sigma_ref=100e6) == pytest.approx(50e6)


def test_paper_stress_comparison(table1):
    c = paper_stress_comparison(table1)
    lifting = solve(table1, "lifting").summary.q1_max_m
    braking = solve(table1, "braking").summary.q1_max_m
    assert c["ratio_model"] == pytest.approx(lifting / braking, rel=1e-12)
    assert c["ratio_model"] == pytest.approx(1.4208, abs=1e-4)  # the README's finding
    assert c["ratio_paper"] == pytest.approx(80.64 / 60.48)
    assert c["sigma_braking_model_Pa"] == pytest.approx(80.64e6 * c["q1_max_braking_m"] / c["q1_max_lifting_m"])
    assert c["margin_paper"] == pytest.approx(0.0307, abs=1e-4)
    assert c["psi_lifting"] > c["psi_braking"] > 1


# -- the symbolic derivation --------------------------------------------------
def test_derived_matrices_equal_the_numeric_model(table1):
    for case in ["lifting", "braking"]:
        for variant in ["paper", "rope-loaded"]:
            M, B, K = d.matrices(case, variant)
            values = {d.m1: 75, d.m2: 250, d.m3: table1.m3(case), d.b1: 1.2e4, d.b2: 3750,
                      d.c1: 1.89e6, d.c_ue: 6.25e5}
            model = CraneModel(table1, case, variant)
            assert np.allclose(np.array(M.subs(values), dtype=float), model.mass_matrix)
            assert np.allclose(np.array(B.subs(values), dtype=float), model.damping_matrix)
            assert np.allclose(np.array(K.subs(values), dtype=float), model.stiffness_matrix)
            # the forcing: gravity and the drive (F) or brake on q3, against the numeric model
            rows = sp.Matrix(d.equations_of_motion(case, variant))
            f = -rows.subs({x: 0 for x in list(d.qdd) + list(d.qd) + list(d.q)})
            f_num = np.array(f.subs({**values, d.g: 9.81, d.F: 0.0}), dtype=float).ravel()
            assert np.allclose(f_num, model.gravity_force)
            assert float(f[2].diff(d.F)) == model.sign


def test_misprints_are_exactly_those_of_the_notes():
    lifting = d.misprints("lifting")
    a, b, c = d.qd
    assert sp.simplify(lifting["kinetic_energy"] - (d.m2 - d.m1) * a * b) == 0   # (13): 2 m2 q̇1 q̇2
    assert lifting["equations"] == (0, 0, 0)                                       # (23) is right
    lowering = d.misprints("braking")
    assert sp.simplify(lowering["kinetic_energy"] - 2 * (d.m2 + d.m3) * a * c) == 0  # (25): sign of q̇1 q̇3
    assert lowering["equations"][:2] == (0, 0)
    # (27), third line: accelerations, not velocities
    third = lowering["equations"][2]
    assert third != 0
    fixed = d.printed_equations("braking")[2].subs({qd_i: qdd_i for qd_i, qdd_i in zip(d.qd, d.qdd)})
    assert sp.simplify(d.equations_of_motion("braking")[2] - fixed) == 0


def test_symbolic_girder_identity():
    q1 = d.q[0]
    expected = d.m1 * q1.diff(d.t, 2) + d.b1 * q1.diff(d.t) + d.c1 * q1 - d.F
    for case in ["lifting", "braking"]:
        assert sp.simplify(d.girder_identity(case) - expected) == 0
        assert sp.simplify(d.girder_identity(case, "rope-loaded") - expected) != 0
