"""Equations (1)-(9): values, identities, inverses."""
import re

import numpy as np
import pytest

from crane.physics import formulas as f


def test_eq1_reduced_mass():
    assert f.reduced_girder_mass(1000.0, 200.0) == pytest.approx(693.0)
    assert f.reduced_girder_mass(1000.0, 200.0, factor=0.5) == pytest.approx(700.0)


@pytest.mark.parametrize("shape, exact", [("static", 17 / 35), ("sine", 0.5)])
def test_mass_reduction_factor_closed_forms(shape, exact):
    assert f.mass_reduction_factor(shape) == pytest.approx(exact, rel=1e-9)


def test_eq2_scaling():
    c = f.girder_stiffness(210e9, 2e-4, 10.0)
    assert c == pytest.approx(48 * 210e9 * 2e-4 / 1000)
    assert f.girder_stiffness(210e9, 2e-4, 20.0) == pytest.approx(c / 8)


def test_eq3_and_its_inverse():
    c = f.rope_stiffness_from_diameter(0.004, 100e9, 1.5)
    assert c == pytest.approx(100e9 * np.pi * 0.004**2 / 4 / 1.5)
    assert f.rope_modulus_from_stiffness(c, 0.004, 1.5) == pytest.approx(100e9)
    assert f.rope_stiffness(1e11, 1e-5, 3.0) == pytest.approx(f.rope_stiffness(1e11, 1e-5, 1.5) / 2)


def test_eq4_and_its_inverse_round_trip():
    b1 = f.girder_damping(75.0, 1.89e6, 0.4)
    assert f.log_decrement(b1, 75.0, 1.89e6) == pytest.approx(0.4)
    # eq. (4) is δ ≈ 2πζ; the exact decrement is larger
    zeta = f.damping_ratio(1.2e4, 75.0, 1.89e6)
    assert f.log_decrement(1.2e4, 75.0, 1.89e6) == pytest.approx(2 * np.pi * zeta)
    assert f.log_decrement_exact(1.2e4, 75.0, 1.89e6) > f.log_decrement(1.2e4, 75.0, 1.89e6)


def test_exact_decrement_is_the_ratio_of_successive_peaks():
    m, c, b = 75.0, 1.89e6, 2.0e3
    wn = np.sqrt(c / m); zeta = b / (2 * np.sqrt(c * m)); wd = wn * np.sqrt(1 - zeta**2)
    t = np.linspace(0, 0.2, 200001)
    x = np.exp(-zeta * wn * t) * np.cos(wd * t)
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] > x[2:])) + 1
    measured = np.log(x[peaks[0]] / x[peaks[1]])
    assert measured == pytest.approx(f.log_decrement_exact(b, m, c), rel=1e-6)


def test_eq5_drive_force_start_and_hold():
    F = f.drive_force(np.array([0.0, 0.75, 1.5, 2.0]), 2452.5, 1000.0, 1.5)
    assert F.tolist() == pytest.approx([3452.5, 3202.5, 2452.5, 2452.5])
    # the mean excess over the start is (2/3) F_din
    t = np.linspace(0, 1.5, 30001)
    assert np.trapezoid(F_exc := f.drive_force(t, 0.0, 1000.0, 1.5), t) / 1.5 == pytest.approx(2000 / 3, rel=1e-6)
    assert F_exc.min() >= 0


def test_eqs6_to_9_chain_gives_forces():
    # eq. (8) -> (7): F_din = m v /(T i_k) + 2.2 J1 n i_m η /(9.55 T D)
    args = dict(m_q=250.0, v_diz=0.14, D_d=0.36, i_k=1.0, i_m=20.0, eta_m=0.9, J1=0.05, n_em=1440.0)
    dM = f.starting_torque(T=1.5, **args)
    F_din = f.dynamic_drive_force(dM, 20.0, 0.9, 0.36)
    assert F_din == pytest.approx(250 * 0.14 / 1.5 + 2.2 * 0.05 * 1440 * 20 * 0.9 / (9.55 * 1.5 * 0.36))
    # every term of eq. (8) is proportional to 1/T (slider rule)
    assert f.starting_torque(T=0.75, **args) == pytest.approx(2 * dM)
    # eq. (9) -> (6): static holding torque plus inertia torques ∝ 1/t_k
    Mk = f.brake_torque(2452.5, 0.36, 250.0, 0.14, 1.0, 1.0, 0.05, 1440.0, 20.0, 0.9)
    Fk = f.brake_force(Mk, 0.36)
    inertia = Fk - 2452.5
    Fk2 = f.brake_force(f.brake_torque(2452.5, 0.36, 250.0, 0.14, 1.0, 2.0, 0.05, 1440.0, 20.0, 0.9), 0.36)
    assert Fk2 - 2452.5 == pytest.approx(inertia / 2)
    # with no motion the brake holds exactly the load
    still = f.brake_torque(2452.5, 0.36, 250.0, 0.0, 1.0, 1.0, 0.0, 1440.0, 20.0, 0.9)
    assert f.brake_force(still, 0.36) == pytest.approx(2452.5)


@pytest.mark.parametrize("call, message", [
    (lambda: f.girder_stiffness(210e9, 1e-5, 0.0), "L must be a finite number > 0 m, got 0.0 m"),
    (lambda: f.rope_stiffness(1e11, 1e-5, -1.0), "L_u must be a finite number > 0 m, got -1.0 m"),
    (lambda: f.girder_damping(75.0, 1.89e6, -1.0), "delta must be a finite number >= 0 -, got -1.0"),
    (lambda: f.drive_force(0.5, 2452.5, 1000.0, float("nan")), "T must be a finite number > 0 s, got nan"),
    (lambda: f.drive_force(0.5, 2452.5, 1000.0, 0.0), "T must be a finite number > 0 s"),
    (lambda: f.rope_area([0.004, -0.001]), "d must be a finite number > 0 m, got -0.001 m"),
    (lambda: f.brake_force(500.0, 0.0), "D_d must be a finite number > 0 m"),
    (lambda: f.log_decrement_exact(1e6, 75.0, 1.89e6), "damping ratio < 1"),
    (lambda: f.mass_reduction_factor("static", n=2), "n must be a whole number >= 3"),
    (lambda: f.reduced_girder_mass(True, 10.0), "m_nk must be a finite number > 0 kg, got True"),
])
def test_formulas_reject_bad_input(call, message):
    from crane.params.errors import CraneInputError

    with pytest.raises(CraneInputError, match=re.escape(message)):
        call()
