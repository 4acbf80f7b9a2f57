"""Fast paths agree with the plain computation (correctness only, no timing)."""
import numpy as np
from scipy.linalg import expm

from crane.cli.bench import reference_q1
from crane.physics.model import CraneModel
from crane.numerics.solvers import solve
from crane.numerics.exact import augmented, propagate


def test_doubling_equals_step_by_step(table1):
    start = CraneModel(table1, "lifting").phases()[0]
    G = augmented(start.A, start.forcing)
    Phi = expm(G * 1e-3)
    y = np.concatenate([CraneModel(table1, "lifting").initial_state(), [1.0, 0.0, 0.0]])
    fast = propagate(Phi, y, 777)
    slow = [y]
    for _ in range(776):
        slow.append(Phi @ slow[-1])
    slow = np.array(slow).T
    assert np.abs(fast - slow).max() <= 1e-13 * np.abs(slow).max()


def test_exact_solver_agrees_with_multiprecision_reference(table1):
    ref = reference_q1(table1, t_end=0.3, dt=1e-3, digits=25)
    q1 = solve(table1, "lifting", t_end=0.3, dt=1e-3).x[0]
    assert np.abs(q1 - ref).max() < 1e-12 * ref.max()
