"""Stability of the paper's classical Runge-Kutta method (RK4) on the crane's equations.

One RK4 step of size h multiplies a mode ẋ = λx by the amplification factor
R(hλ); the method is stable for the model while |R(hλ)| <= 1 for every
eigenvalue λ of every phase's system matrix A (:class:`crane.physics.model.Phase`).
Used by notebook 06 (:class:`crane.notebook.motion.RK4Explorer`) and by the step check of every
run (:func:`crane.numerics.solvers.check_step`).

Round-off never decides a refusal. LAPACK returns the eigenvalues of a phase
only up to round-off, and by how much depends on the processor and the BLAS:
the drum's rigid-body mode (λ = 0, twice: a free position and a constant
speed) comes out as +1.8e-14 1/s on one machine and -3e-15 1/s on another, and
a positive real part means "unstable" to the stability test. So, per phase,
every part of an eigenvalue within :data:`ZERO_RTOL` of the largest |λ| of
that phase is set to zero before it is judged (:func:`phase_eigenvalues`).
"""
import math

import numpy as np
from scipy.optimize import brentq


def rk4_amplification(z):
    """Amplification factor of one classical RK4 step for ẋ = λx, z = hλ [-].

    Notes
    -----
    :math:`R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24`; the method is stable for a
    mode while :math:`|R(h\\lambda)| \\le 1`.

    Examples
    --------
    >>> bool(abs(rk4_amplification(-2.785293563405282)) <= 1.0 + 1e-12)
    True
    """
    z = np.asarray(z, dtype=complex)
    return 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24


def _real_axis_limit():
    """Root x of |R(-x)| = 1 beyond 0: RK4's stability interval on the negative real axis."""
    return brentq(lambda x: abs(rk4_amplification(-x)) - 1.0, 2.0, 3.0, xtol=1e-14)


#: RK4 is stable for a real eigenvalue λ < 0 while h|λ| <= 2.7853.
RK4_REAL_AXIS_LIMIT = _real_axis_limit()


def ray_limit(lam):
    """Largest h [s] with |R(hλ)| <= 1 for one eigenvalue λ [1/s] (``inf`` for λ = 0).

    λ is taken as given: a real part of +1e-14 is an unstable mode (0.0). Eigenvalues from
    LAPACK go through :func:`snap_to_zero` first (:func:`eigenvalues_of`).

    Along the ray h·λ the first crossing of |R| = 1 is found by a scan and
    :func:`scipy.optimize.brentq`. For a real λ < 0 this is 2.785/|λ|; for a
    damped oscillation (ζ ≈ 0.5, λ at 120° from the positive real axis) it is
    smaller, about 2.62/|λ|.

    Examples
    --------
    >>> round(ray_limit(-1.0), 4)
    2.7853
    """
    lam = complex(lam)
    size = abs(lam)
    if size == 0.0:
        return math.inf
    if lam.real > 0:  # an unstable mode of the ODE itself: no step is stable
        return 0.0
    hs = np.linspace(1e-9, 3.5, 3501) / size
    excess = np.abs(rk4_amplification(hs * lam)) - 1.0
    above = np.flatnonzero(excess > 1e-13)
    # the first point may sit on |R| = 1 up to round-off (λ on the imaginary axis)
    above = above[hs[above] * size > 1e-3]
    if not len(above):
        return math.inf
    i = above[0]
    return brentq(lambda h: abs(complex(rk4_amplification(h * lam))) - 1.0, hs[i - 1], hs[i], xtol=1e-15)


#: Relative tolerance below which a real or imaginary part of an eigenvalue counts as zero [-],
#: relative to the largest |λ| of the same phase (:func:`snap_to_zero`).
#:
#: Why 1e-6: a simple eigenvalue is perturbed by round-off of about ε‖A‖ (ε = 2.2e-16), but the
#: drum's rigid-body mode is a double zero with one eigenvector (a Jordan block: position and
#: speed), which round-off splits into ±√(ε‖A‖·|λ|max) — 4e-9 relative to |λ|max for Table 1
#: (‖A‖ ≈ c1/m1 = 2.5e4 1/s², |λ|max = 159 1/s), up to ~1e-7 for the stiffest cranes of the
#: ranges. 1e-6 lies above any such split and far below any damping a crane has (a mode with
#: |Re λ| < 1e-6 |λ|max would need a damping ratio below 1e-6): such a mode is undamped to the
#: stability test, which is then decided by its imaginary part alone.
ZERO_RTOL = 1e-6


def snap_to_zero(lams, rtol=ZERO_RTOL):
    """The eigenvalues of one phase with their round-off parts set to zero [1/s].

    Parameters
    ----------
    lams : array_like of complex
        The eigenvalues of one phase's system matrix A [1/s].
    rtol : float
        A real or imaginary part with ``|part| <= rtol * max|λ|`` becomes exactly 0
        (:data:`ZERO_RTOL`).

    Returns
    -------
    numpy.ndarray of complex

    Examples
    --------
    >>> snap_to_zero([1.8e-14, -3e-15 + 1e-15j, -79.4 + 137.5j]).tolist()
    [0j, 0j, (-79.4+137.5j)]
    """
    lams = np.array(lams, dtype=complex).ravel()
    if not len(lams):
        return lams
    scale = float(np.abs(lams).max())
    if not np.isfinite(scale):
        return lams
    real, imag = lams.real.copy(), lams.imag.copy()
    real[np.abs(real) <= rtol * scale] = 0.0
    imag[np.abs(imag) <= rtol * scale] = 0.0
    return real + 1j * imag


def phase_eigenvalues(A, rtol=ZERO_RTOL):
    """The eigenvalues λ [1/s] of one phase's system matrix A (any size), round-off parts zero
    (:func:`snap_to_zero`)."""
    return snap_to_zero(np.linalg.eigvals(np.asarray(A, dtype=float)), rtol)


def eigenvalues_of(phases, rtol=ZERO_RTOL):
    """The eigenvalues of the system matrices A of ``phases``, each phase snapped on its own
    scale (:func:`phase_eigenvalues`), in one array [1/s]."""
    return np.concatenate([phase_eigenvalues(phase.A, rtol) for phase in phases])


def step_limit(lams):
    """Largest stable RK4 step [s] for all of ``lams`` [1/s] (already snapped): min of :func:`ray_limit`."""
    return min((ray_limit(lam) for lam in lams), default=math.inf)


def _eigenvalues(model):
    """The eigenvalues λ [1/s] of the system matrices A of all the model's phases, in one array."""
    return eigenvalues_of(model.phases())


def stiffest_mode(model):
    """The eigenvalue of largest modulus of the phases' system matrices A.

    Parameters
    ----------
    model : CraneModel

    Returns
    -------
    dict
        ``omega_max`` = max |λ| [rad/s], ``lam`` that λ [1/s], ``h_limit`` the
        largest stable RK4 step over all eigenvalues of all phases [s] (exact,
        :func:`ray_limit`), ``h_real_axis`` = 2.785/ω_max [s] (the bound for a
        real eigenvalue; too optimistic for a damped oscillation),
        ``frequency_hz`` = ω_max/2π [Hz].

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> from crane.physics.model import CraneModel
    >>> m = stiffest_mode(CraneModel(CraneParameters.from_table1(), "lifting"))
    >>> round(m["omega_max"], 1), round(m["h_limit"] * 1e3, 2), round(m["h_real_axis"] * 1e3, 2)
    (158.7, 16.51, 17.55)
    """
    lams = _eigenvalues(model)
    k = int(np.argmax(np.abs(lams)))
    omega_max = float(abs(lams[k]))
    return {
        "omega_max": omega_max, "lam": complex(lams[k]),
        "h_limit": step_limit(lams),
        "h_real_axis": RK4_REAL_AXIS_LIMIT / omega_max,
        "frequency_hz": omega_max / (2 * math.pi),
        "eigenvalues": lams,
    }


def max_amplification(model, h):
    """max over the phases' eigenvalues of |R(hλ)| for an RK4 step h [s] [-]; > 1: unstable."""
    return float(np.max(np.abs(rk4_amplification(h * _eigenvalues(model)))))
