"""Natural frequencies and mode shapes of the three-mass model: K φ = ω² M φ."""
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh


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
    M, K = model.mass_matrix, model.stiffness_matrix
    omega2, shapes = eigh(K, M)
    # the rigid-body eigenvalue is zero up to round-off (of either sign)
    omega2 = np.where(np.abs(omega2) < 1e-9 * np.max(np.abs(omega2)), 0.0, omega2)
    order = np.argsort(omega2)
    omega2, shapes = omega2[order], shapes[:, order]
    signs = np.sign(shapes[np.argmax(np.abs(shapes), axis=0), np.arange(shapes.shape[1])])
    shapes = shapes * signs
    omega = np.sqrt(np.clip(omega2, 0.0, None))
    return Modes(frequencies_hz=omega / (2 * np.pi), shapes=shapes, angular=omega)
