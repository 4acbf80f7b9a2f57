"""What the drive and brake forces do in the model (notebooks 04 and 05).

- The momentum balance of the drum coordinate: the impulse of the excess
  drive force (:func:`drive_impulse`, :func:`q3_momentum`), the drum speed it
  gives at T (:func:`drum_speed_at_T`), the forces that would reach the speed
  v in T or stop the drum in t_k (:func:`drive_force_for_speed`,
  :func:`brake_force_for_stop`) and the masses the slider rules of eqs. (8)
  and (9) assume (:func:`drive_effective_mass`, :func:`brake_effective_mass`).
  The time the drum really stops: :func:`crane.physics.model.drum_stop_estimate`.
- The girder identity: q1 of the three-mass model beside q1 of the girder
  equation m1 q̈1 + b1 q̇1 + c1 q1 = F_p alone (:func:`girder_equation_check`).

No plotting here; the explorers are in :mod:`crane.notebook.forces`.

References
----------
.. [1] The paper of this workbook, "Mathematical modelling of bridge crane
   dynamics for the time of non-stationary regimes of working hoist mechanism".
.. [2] Notebook 04 and ``crane/physics/derivation.py`` (misprints, the girder identity);
   ``CraneParameters.varied`` (the slider rules).
"""
import numpy as np

from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError
from crane.physics.decay import girder_response


# -- momentum balance of the drum coordinate ----------------------------------------
def drive_impulse(params, t):
    """Impulse of the excess drive force, ∫₀ᵗ (F_p − Q) dt' [N s].

    With eq. (5) held at Q after T: F_din (t − t³/(3T²)) for t <= T and
    (2/3) F_din T afterwards.

    Parameters
    ----------
    params : CraneParameters
    t : float or array
        Time [s].

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> p = CraneParameters.from_table1()
    >>> float(drive_impulse(p, 1.5)), float(drive_impulse(p, 9.0))
    (1000.0, 1000.0)
    """
    p = params
    t = np.minimum(np.asarray(t, dtype=float), p.T)
    return p.F_din * (t - t**3 / (3.0 * p.T**2))


def q3_momentum(result):
    """Generalized momentum of the drum coordinate, p3 = ∂E_k/∂q̇3 [N s].

    p3 = (M q̇)_3, the third row of the mass matrix times the velocities;
    for the paper's lifting model p3 = (m2 + m3)(q̇3 − q̇1) − m2 q̇2. No
    spring or damper acts on q3, so the third Lagrange equation (10) reads
    dp3/dt = F_p − Q (lifting) or m2 g − F_k (lowering, while the brake
    slips): p3 is the impulse of the net drive or brake force, exactly.

    Parameters
    ----------
    result : Result
        A solution of :func:`crane.numerics.solvers.solve`.

    Returns
    -------
    p3 : ndarray
        [N s] at ``result.t``.
    """
    return result.model.mass_matrix[2] @ result.qd


def drum_speed_at_T(params):
    """Drum speed [m/s] the drive of eq. (5) gives the paper's model, from the momentum balance.

    Integrating the third line of (23) from 0 to T (see :func:`q3_momentum`):
    (m2 + m3)(q̇3 − q̇1) − m2 q̇2 = ∫(F_p − Q) dt = (2/3) F_din T. The girder
    and rope velocities q̇1, q̇2 are small, so

    .. math:: \\dot q_3(T) \\approx \\frac{2}{3}\\,\\frac{F_{din} T}{m_2 + m_3}.

    After T the drive holds F_p = Q, the momentum stays constant and, once
    the girder and the rope have settled, the drum runs at exactly this
    speed. At T itself q̇3 differs from it by q̇1 + m2 q̇2/(m2 + m3): 0.3 %
    with Table 1, a few per cent for short T (the girder is still unloading).

    With Table 1: (2/3)·1000 N·1.5 s / 4400 kg = 0.227 m/s, not the
    hoisting speed v = 0.14 m/s: eq. (8) sizes F_din as a *mean* excess force
    for an effective mass m2 + J_d = 10714 kg, while eq. (5) has the mean
    (2/3) F_din and the model accelerates m2 + m3 = 4400 kg.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(drum_speed_at_T(CraneParameters.from_table1()), 4)
    0.2273
    """
    p = params
    return float(2.0 / 3.0 * p.F_din * p.T / (p.m2 + p.m3_lifting))


def drive_force_for_speed(params, v=None):
    """F_din [N] with which eq. (5) brings the paper's model to the speed v in T.

    .. math:: F_{din} = \\frac{3}{2}\\,\\frac{(m_2 + m_3)\\,v}{T}

    (momentum balance, :func:`drum_speed_at_T`): the drum runs at v once the
    start is over. Table 1: 616 N instead of its 1000 N.

    Parameters
    ----------
    params : CraneParameters
    v : float, optional
        Target speed [m/s]; default the hoisting speed v_diz.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(drive_force_for_speed(CraneParameters.from_table1()), 1)
    616.0
    """
    p = params
    v = p.v_diz if v is None else float(v)
    return float(1.5 * (p.m2 + p.m3_lifting) * v / p.T)


def brake_force_for_stop(params, v=None):
    """Brake force F_k [N] that stops the lowering load from speed v in t_k.

    Integrating the third line of (27) (accelerations) while the brake
    slips: (m2 + m3)(q̇3 + q̇1) + m2 q̇2 changes by (m2 g − F_k) t. To take
    q̇3 from v to 0 in t_k, with the small girder and rope velocities
    neglected:

    .. math:: F_k = m_2 g + \\frac{(m_2 + m_3)\\,v}{t_k}

    Table 1 (m3 = 2980 kg for braking): 2904.7 N, where eq. (9)'s rule gives
    2530 N.

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(brake_force_for_stop(CraneParameters.from_table1()), 1)
    2904.7
    """
    p = params
    v = p.v_diz if v is None else float(v)
    return float(p.m2 * p.g + (p.m2 + p.m3_braking) * v / p.t_k)


def drive_parabola_continued(params, t):
    r"""Eq. (5)'s drive force continued past T [N]: what the workbook does *not* use.

    .. math:: F_p = Q + F_{din}\left(1 - \frac{t^2}{T^2}\right) \qquad (5)

    Eq. (5) of the paper describes the start, 0 <= t <= T;
    :func:`crane.physics.formulas.drive_force` holds F_p = Q after T. This
    function continues the parabola for any t >= 0, to show why: past T it
    falls below the load's weight Q (at t = 2T it is Q − 3 F_din), a drive
    that would brake the hoisting load (notebook 05, §2).

    Parameters
    ----------
    params : CraneParameters
        Uses Q [N], F_din [N] and T [s].
    t : float or array
        Time from the start [s], >= 0.

    Returns
    -------
    float or numpy.ndarray
        The continued parabola [N].

    Examples
    --------
    >>> from crane.params.parameters import CraneParameters
    >>> round(float(drive_parabola_continued(CraneParameters.from_table1(), 3.0)), 1)   # Q - 3 F_din
    -547.5
    """
    t = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(t)) or np.any(t < 0):
        raise CraneInputError(f"t must be finite and >= 0 s (time from the start), got {t!r}")
    out = params.Q + params.F_din * (1.0 - t**2 / params.T**2)
    return float(out) if out.ndim == 0 else out


def drive_effective_mass(params):
    """m2 + J_d [kg]: the mass eq. (8) accelerates to v in T, F_din T / v (slider rule)."""
    return params.m2 + params.drive_inertia


def brake_effective_mass(params):
    """m2 + J_k [kg]: the mass eq. (9) stops from v in t_k, (F_k − m2 g) t_k / v (slider rule)."""
    return params.m2 + params.brake_inertia


def value_at(t, y, t0):
    """Linear interpolation of a sampled series y(t) at t0 (the sample itself on the grid)."""
    return float(np.interp(t0, t, y))


# -- girder identity: the three-mass model against the girder equation alone --------
def girder_equation_check(params, variant="paper", case="lifting", t_end=2.0, dt=5e-4):
    """q1 of the three-mass model beside q1 of the girder equation alone.

    Parameters
    ----------
    params : CraneParameters
    variant : {"paper", "rope-loaded"}
    case : {"lifting", "braking"}
        For braking the girder equation with F_k holds while the brake
        slips; keep ``t_end`` below the drum stop (5.83 s with Table 1).
    t_end, dt : float
        Length and step of the run [s].

    Returns
    -------
    dict
        ``result`` (the three-mass Result), ``t`` [s], ``q1_model`` and
        ``q1_girder`` [m] (:func:`crane.physics.decay.girder_response`),
        ``max_diff`` [m], and the residuals [N] of m1 q̈1 + b1 q̇1 + c1 q1
        against the hoist force (``residual_F``) and against the rope tension
        S (``residual_S``), each as its largest magnitude.
    """
    result = solve(params, case, variant=variant, t_end=t_end, dt=dt)
    p = params
    q1_girder = girder_response(p, result.t, case)
    lhs = p.m1 * result.qdd[0] + p.b1 * result.qd[0] + p.c1 * result.x[0]
    return {
        "result": result, "t": result.t, "q1_model": result.x[0], "q1_girder": q1_girder,
        "max_diff": float(np.max(np.abs(result.x[0] - q1_girder))),
        "residual_F": float(np.max(np.abs(lhs - result.hoist_force))),
        "residual_S": float(np.max(np.abs(lhs - result.rope_force))),
    }
