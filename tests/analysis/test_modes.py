"""The eigenproblem K φ = ω² M φ: the stacked solver against SciPy's generalized one, its zero,
and the table of notebook 02 solved as one stack against one problem at a time."""
import numpy as np
import pytest
from scipy.linalg import eigh

from crane.analysis.modes import RIGID_TOLERANCE, natural_frequencies, natural_frequencies_of
from crane.analysis.structure import MODE_NAMES, frequencies_vs_rope_length, mode_frequencies
from crane.physics.model import CraneModel


@pytest.mark.parametrize("case", ["lifting", "braking"])
@pytest.mark.parametrize("variant", ["paper", "rope-loaded"])
def test_stacked_solver_agrees_with_scipy_generalized_eigh(table1, case, variant):
    model = CraneModel(table1, case, variant)
    M, K = model.mass_matrix, model.stiffness_matrix
    ours = natural_frequencies(model)
    omega2 = eigh(K, M, eigvals_only=True)
    assert ours.angular[1:] == pytest.approx(np.sqrt(omega2[1:]), rel=1e-12)
    assert ours.angular[0] == 0.0
    phi = ours.shapes
    assert phi.T @ M @ phi == pytest.approx(np.eye(3), abs=1e-12)  # mass-normalised
    assert K @ phi == pytest.approx(M @ phi @ np.diag(ours.angular**2), rel=1e-9, abs=1e-9 * np.abs(K).max())


def test_round_off_of_either_sign_is_the_rigid_mode_and_a_real_one_is_not():
    """An ω² of ±1e-14 of the largest (LAPACK's round-off differs between CPUs) is zero; one
    above RIGID_TOLERANCE is a frequency."""
    M = np.diag([2.0, 3.0, 5.0])
    top = 1.0e6
    for tiny in (1e-14, -1e-14, 0.0):
        K = np.diag([top, 0.3 * top, tiny * top])
        f = natural_frequencies_of(M, K)
        assert f.angular[0] == 0.0 and np.all(np.isfinite(f.angular))
    K = np.diag([top, 0.3 * top, 10 * RIGID_TOLERANCE * top])
    assert natural_frequencies_of(M, K).angular[0] > 0.0


def test_rope_length_table_is_the_modes_one_rope_at_a_time(table1):
    lengths = np.linspace(0.25, 20.0, 24)
    EA = table1.c_ue * table1.l
    for variant in ("paper", "rope-loaded"):
        table = frequencies_vs_rope_length(table1, lengths, variant=variant)
        for l, row in zip(lengths, table.to_numpy()):
            one = mode_frequencies(table1.with_values(c_ue=EA / l), "lifting", variant)
            assert row == pytest.approx([one[n][0] for n in MODE_NAMES], rel=1e-12, abs=1e-12)
    # and with SciPy's solver, sorted (the names aside)
    for l, row in zip(lengths, frequencies_vs_rope_length(table1, lengths).to_numpy()):
        m = CraneModel(table1.with_values(c_ue=EA / l), "lifting")
        ref = np.sqrt(np.clip(eigh(m.stiffness_matrix, m.mass_matrix, eigvals_only=True), 0, None)) / (2 * np.pi)
        assert np.sort(row)[1:] == pytest.approx(ref[1:], rel=1e-12)
