"""Round-off never decides a refusal: the step checks on eigenvalues that LAPACK returns with
±1e-14 real parts (as one processor returns the drum's rigid-body mode and another does not),
and on system matrices perturbed by round-off, give the same decision and the same numbers."""
import math
from types import SimpleNamespace

import numpy as np
import pytest

from crane.numerics import rk4_stability as rs
from crane.numerics.solvers import check_step, solve
from crane.params.errors import CraneInputError
from crane.physics.liftoff import LiftoffModel
from crane.physics.model import CraneModel


def block_matrix(real_parts, pairs):
    """A real matrix whose eigenvalues are known exactly: a 2x2 Jordan block with the eigenvalue
    ``real_parts`` (the drum's free position and speed) and one rotation block a ± ib per pair."""
    blocks = [np.array([[r, 1.0], [0.0, r]]) for r in real_parts]
    blocks += [np.array([[a, b], [-b, a]]) for a, b in pairs]
    n = 2 * len(blocks)
    A = np.zeros((n, n))
    for k, block in enumerate(blocks):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = block
    return A


#: Table 1's lifting phase: the rigid-body mode, the girder and the rope mode [1/s].
PAIRS = [(-80.0, 137.11309201), (-7.95180723, 50.86620854)]


def phases_of(*matrices):
    return tuple(SimpleNamespace(A=A) for A in matrices)


def decision(phases, dt, method="rk4"):
    """None (accepted) or the refusal's message (its numbers to 4 digits)."""
    try:
        check_step(phases, method, dt)
    except CraneInputError as error:
        return str(error)
    return None


@pytest.mark.parametrize("zero", [0.0, 1e-14, -1e-14, 1.8e-14, 1e-9])
def test_a_rigid_body_mode_with_round_off_is_zero(zero):
    A = block_matrix([zero], PAIRS)
    raw = np.linalg.eigvals(A)
    assert np.sort(raw.real)[-1] == pytest.approx(zero, abs=1e-20)  # fed as it is
    if zero > 0:
        assert rs.ray_limit(zero) == 0.0  # taken as given, +1e-14 is a growing mode ...
    lams = rs.phase_eigenvalues(A)
    assert np.count_nonzero(lams == 0) == 2  # ... but the phase's check sees λ = 0
    reference = rs.step_limit(rs.phase_eigenvalues(block_matrix([0.0], PAIRS)))
    assert rs.step_limit(lams) == reference
    exact = phases_of(block_matrix([0.0], PAIRS))
    for dt in (1e-3, 5.7e-3, 5.8e-3, 20e-3):  # accepted and refused as with exact zeros
        assert decision(phases_of(A), dt) == decision(exact, dt)
    assert decision(phases_of(A), 1e-3) is None


@pytest.mark.parametrize("sign", [1, -1])
def test_near_zero_real_part_of_an_undamped_mode_counts_as_zero(sign):
    """An undamped oscillation with a real part of ±1e-14 1/s: on the imaginary axis, where RK4 is
    stable up to h|λ| = 2√2 (+1e-14 alone would mean no stable step at all)."""
    A = block_matrix([0.0], [(sign * 1e-14, 100.0), *PAIRS])
    lams = rs.phase_eigenvalues(A)
    assert lams[np.argmin(np.abs(np.abs(lams) - 100.0))].real == 0.0
    h = rs.step_limit(lams)
    assert h == rs.step_limit(rs.phase_eigenvalues(block_matrix([0.0], [(0.0, 100.0), *PAIRS])))
    assert h == pytest.approx(min(2 * math.sqrt(2) / 100.0, rs.ray_limit(complex(*PAIRS[0]))), rel=1e-9)


def test_a_real_growing_mode_is_still_refused():
    """Beyond the tolerance a positive real part is a mode the equations themselves let grow."""
    A = block_matrix([0.0], [(1e-3 * 158.0, 100.0), *PAIRS])
    with pytest.raises(CraneInputError, match="growing mode"):
        check_step(phases_of(A), "rk4", 1e-3)


def test_the_tolerance_is_relative_to_the_phase():
    """A slow phase keeps its own small eigenvalues: the scale is each phase's largest |λ|."""
    slow = block_matrix([0.0], [(-1e-4, 1e-3)])  # |λ| ~ 1e-3 1/s, far from zero for its phase
    fast = block_matrix([1e-14], PAIRS)
    lams = rs.eigenvalues_of(phases_of(slow, fast))
    assert np.count_nonzero(lams == 0) == 4
    assert np.any(np.isclose(lams, -1e-4 + 1e-3j, rtol=1e-12, atol=0))


def test_any_number_of_states():
    """check_step is not tied to the six states of the three-mass model (8 and 10 here)."""
    for extra in ([(-3000.0, 0.0)], [(-3000.0, 0.0), (-1.0, 20.0)]):  # an overdamped mode: RK4 decides
        A = block_matrix([1e-14], [*PAIRS, *extra])
        assert A.shape[0] in (8, 10)
        h = rs.step_limit(rs.phase_eigenvalues(A))
        assert h == pytest.approx(rs.ray_limit(complex(*extra[0])), rel=1e-12)
        assert decision(phases_of(A), 0.99 * h) is None
        assert "stability limit" in decision(phases_of(A), 1.01 * h)


def perturbed(A, rng, size):
    """A with round-off of relative size ``size`` of ‖A‖ in every entry, zeros too: a harsher
    backward error than LAPACK's (the entries 1 of q̇ = v get 1e-16 ‖A‖ ≈ 4e-12 each)."""
    return A + size * np.linalg.norm(A) * rng.standard_normal(A.shape)


def perturbed_entries(A, rng, size):
    """A with each entry off by ``size`` of itself (round-off of the parameters and of building A)."""
    return A * (1 + size * rng.standard_normal(A.shape))


def model_of(name, params):
    if name.startswith("liftoff"):
        return LiftoffModel(params, drive=name.split("-")[1])
    if name == "rope-loaded":
        return CraneModel(params, "lifting", variant="rope-loaded")
    return CraneModel(params, name)


MODELS = ["lifting", "braking", "rope-loaded", "liftoff-speed", "liftoff-force"]


@pytest.mark.parametrize("model", MODELS)
def test_perturbed_matrices_give_the_same_decision(table1, model):
    """Round-off of 1e-16 to 1e-13 of ‖A‖ in every entry splits the double zero of the rigid-body
    mode into ±2e-9..2e-6 1/s (1e-11..1e-8 of |λ|max) with either sign; the decisions, and their
    numbers to the 4 digits of the messages, stay those of the exact matrices."""
    phases = tuple(model_of(model, table1).phases())
    lams = rs.eigenvalues_of(phases)
    reference = rs.step_limit(lams)
    coarse = 2 * math.pi / np.abs(lams.imag).max() / 8  # the sampling limit
    assert 1e-3 < coarse < reference < 0.1
    dts = [1e-3, coarse * (1 - 1e-6), coarse * (1 + 1e-6), 0.5 * (coarse + reference), 1.01 * reference]
    expected = [decision(phases, dt) for dt in dts]
    assert expected[:2] == [None, None] and all(expected[2:])
    rng = np.random.default_rng(20)
    positive = 0
    for size in (1e-16, 1e-15, 1e-14, 1e-13):
        for _ in range(25):
            noisy = phases_of(*(perturbed(p.A, rng, size) for p in phases))
            raw = np.concatenate([np.linalg.eigvals(p.A) for p in noisy])
            positive += bool(raw.real.max() > 0)
            assert rs.step_limit(rs.eigenvalues_of(noisy)) == pytest.approx(reference, rel=1e-6)
            assert [decision(noisy, dt) for dt in dts] == expected
    assert positive > 50  # most draws had a "growing" round-off mode, which once meant a refusal


@pytest.mark.parametrize("model", MODELS)
def test_perturbed_entries_give_the_same_numbers_to_1e_9(table1, model):
    phases = tuple(model_of(model, table1).phases())
    reference = rs.step_limit(rs.eigenvalues_of(phases))
    rng = np.random.default_rng(21)
    for size in (1e-16, 1e-14, 1e-12):
        for _ in range(10):
            noisy = phases_of(*(perturbed_entries(p.A, rng, size) for p in phases))
            assert rs.step_limit(rs.eigenvalues_of(noisy)) == pytest.approx(reference, rel=1e-9)


def test_liftoff_rk4_runs_whatever_the_sign_of_the_round_off(table1, monkeypatch):
    """The case of the report: lift-off with RK4 at 1 ms, the ground phase's rigid-body eigenvalues
    as +1.8e-14 (as LAPACK returned them on one machine). It runs, and gives the exact numbers."""
    real_eigvals = np.linalg.eigvals

    def eigvals_with_round_off(A):
        lams = real_eigvals(A)
        lams[np.abs(lams) < 1e-9] = 1.8e-14
        return lams

    exact = solve(table1, "liftoff", variant="rope-loaded", method="exact").summary
    monkeypatch.setattr(np.linalg, "eigvals", eigvals_with_round_off)
    assert np.any(rs.phase_eigenvalues(next(iter(LiftoffModel(table1).phases())).A) == 0)
    r = solve(table1, "liftoff", variant="rope-loaded", method="rk4", dt=1e-3).summary
    assert r.psi_girder == pytest.approx(exact.psi_girder, rel=1e-4)
