"""Natural frequencies and mode shapes of the three-mass model: K φ = ω² M φ."""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Modes:
    """Natural frequencies [Hz] (ascending) and mass-normalised mode shapes (columns)."""

    frequencies_hz: np.ndarray
    shapes: np.ndarray
    angular: np.ndarray


def natural_frequencies(model):
    """Undamped natural frequencies and mode shapes of the three-mass model.

    Solves the generalized eigenproblem K φ = ω² M φ with M = A_kinᵀ diag(m) A_kin
    and K = diag(c1, c_ue, 0). K has no stiffness on q3: the drum's rigid-body
    mode (the whole system moving with the rope reeled) has ω = 0, reported as
    0 Hz.

    Parameters
    ----------
    model : CraneModel

    Returns
    -------
    Modes
        ``frequencies_hz`` [Hz], ``angular`` ω [rad/s], ``shapes`` φ with
        φᵀ M φ = I (each column scaled so its largest entry is positive).

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> from crane.physics.model import CraneModel
    >>> m = natural_frequencies(CraneModel(CraneParameters.from_table1(), "lifting"))
    >>> m.frequencies_hz.round(2).tolist()
    [0.0, 8.19, 25.27]
    """
    return natural_frequencies_of(model.mass_matrix, model.stiffness_matrix)


#: Where an eigenvalue ω² counts as the rigid-body mode's zero [-], relative to the largest
#: |ω²| of its problem: round-off leaves it at about 1e-16 of that, of either sign.
RIGID_TOLERANCE = 1e-9


def natural_frequencies_of(M, K):
    r"""K φ = ω² M φ for one or a stack of symmetric problems, M positive definite.

    With the Cholesky factor M = L Lᵀ the problem is the ordinary symmetric one
    (L⁻¹ K L⁻ᵀ) y = ω² y with φ = L⁻ᵀ y, solved by numpy for a whole stack at once (a
    slider of notebook 02 asks for 72 of them per step). Eigenvalues within
    :data:`RIGID_TOLERANCE` of zero, relative to the problem's largest, are the drum's rigid-body
    mode: ω = 0.

    Parameters
    ----------
    M, K : ndarray, shape (..., n, n)
        Mass [kg] and stiffness [N/m] matrices; they broadcast against each other.

    Returns
    -------
    Modes
        As :func:`natural_frequencies`, each field with the stack's leading shape: ``frequencies_hz``
        and ``angular`` (..., n), ``shapes`` (..., n, n) with φᵀ M φ = I, each column's largest
        entry positive.

    Examples
    --------
    >>> M, K = np.diag([2.0, 1.0]), np.array([[[8.0, 0.0], [0.0, 0.0]], [[2.0, 0.0], [0.0, 9.0]]])
    >>> natural_frequencies_of(M, K).angular.round(12).tolist()
    [[0.0, 2.0], [1.0, 3.0]]
    """
    M, K = np.broadcast_arrays(np.asarray(M, dtype=float), np.asarray(K, dtype=float))
    L_inv = np.linalg.inv(np.linalg.cholesky(M))
    A = L_inv @ K @ np.swapaxes(L_inv, -1, -2)
    omega2, y = np.linalg.eigh(0.5 * (A + np.swapaxes(A, -1, -2)))  # ascending
    shapes = np.swapaxes(L_inv, -1, -2) @ y
    omega2 = np.where(np.abs(omega2) < RIGID_TOLERANCE * np.abs(omega2).max(axis=-1, keepdims=True), 0.0, omega2)
    largest = np.take_along_axis(shapes, np.abs(shapes).argmax(axis=-2)[..., None, :], axis=-2)
    shapes = shapes * np.sign(largest)
    omega = np.sqrt(np.clip(omega2, 0.0, None))
    return Modes(frequencies_hz=omega / (2 * np.pi), shapes=shapes, angular=omega)
