"""Equations (1)-(9) of the paper as documented functions.

Source for every function, unless a docstring says otherwise:

.. [1] "Mathematical modelling of bridge crane dynamics for the time of
   non-stationary regimes of working hoist mechanism" (the paper of this
   workbook), Section 2.

All arguments and results are SI; numpy arrays broadcast.
"""
import numpy as np

from crane.params.errors import CraneInputError, check_choice
from crane.params.errors import check_array as _pos


def reduced_girder_mass(m_nk, m_kol, factor=0.493):
    """Mass of girder and trolley reduced to the suspension point, eq. (1).

    Parameters
    ----------
    m_nk : float or array
        Mass of the main girder(s) and the crane cabin [kg].
    m_kol : float or array
        Mass of the crane trolley [kg].
    factor : float
        Reduction factor [-]; 0.493 in [1]. The kinetic energy of a simply
        supported beam deflecting in its static shape gives 17/35 = 0.486,
        in a half sine 1/2 (see :func:`mass_reduction_factor`).

    Returns
    -------
    m1 : float or array
        Reduced mass [kg].

    Notes
    -----
    .. math:: m_1 = 0.493\\,m_{nk} + m_{kol} \\qquad (1)

    Eq. (1) in [1]_.

    Examples
    --------
    >>> round(float(reduced_girder_mass(100.0, 25.0)), 3)
    74.3
    """
    m_nk = _pos("m_nk", m_nk, "kg")
    m_kol = _pos("m_kol", m_kol, "kg", allow_zero=True)
    return _pos("factor", factor, "-") * m_nk + m_kol


def mass_reduction_factor(shape="static", n=2001):
    """Share of a uniform simply supported beam's mass that moves with its midspan.

    Equivalent kinetic energy: a beam of mass m and length L deflecting as
    w(x, t) = q(t)·φ(x) with φ(L/2) = 1 has kinetic energy ½·(κ m)·q̇² with
    κ = (1/L)∫φ² dx.

    Parameters
    ----------
    shape : {"static", "sine"}
        ``"static"``: the static deflection shape under a midspan point load
        (κ = 17/35 ≈ 0.486); ``"sine"``: the first mode, a half sine (κ = 1/2).
    n : int
        Number of points of the numerical integration (Simpson).

    Returns
    -------
    kappa : float
        Reduction factor [-], to set beside eq. (1)'s 0.493.

    Examples
    --------
    >>> round(mass_reduction_factor("static"), 4), round(17 / 35, 4)
    (0.4857, 0.4857)
    """
    from scipy.integrate import simpson

    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 3:
        raise CraneInputError(f"n must be a whole number >= 3 (points of the integration), got {n!r}")
    xi = np.linspace(0.0, 1.0, n)
    if check_choice("deflection shape", shape, ("static", "sine")) == "static":
        half = np.minimum(xi, 1.0 - xi)  # symmetric: use the left half's formula
        phi = (3.0 * half - 4.0 * half**3)  # w(x)/w(L/2) for a midspan point load
    else:
        phi = np.sin(np.pi * xi)
    return float(simpson(phi**2, x=xi))


def girder_stiffness(E, I, L):
    """Stiffness of a simply supported girder at midspan, eq. (2).

    Parameters
    ----------
    E : float or array
        Young's modulus of the girder [Pa].
    I : float or array
        Second moment of area in the vertical plane [m^4].
    L : float or array
        Span of the bridge crane [m].

    Returns
    -------
    c1 : float or array
        Stiffness at the suspension point [N/m].

    Notes
    -----
    .. math:: c_1 = \\frac{48 E I}{L^3} \\qquad (2)

    Eq. (2) in [1]_.

    Examples
    --------
    >>> round(float(girder_stiffness(210e9, 1e-5, 10.0)))
    100800
    """
    return 48.0 * _pos("E", E, "Pa") * _pos("I", I, "m^4") / _pos("L", L, "m") ** 3


def rope_stiffness(E_u, A_u, L_u):
    """Axial stiffness of the hoist rope, eq. (3).

    Parameters
    ----------
    E_u : float or array
        Elastic modulus of the rope [Pa].
    A_u : float or array
        Cross-sectional area of the rope [m^2].
    L_u : float or array
        Rope length at the start of lifting [m].

    Returns
    -------
    c_ue : float or array
        Rope stiffness [N/m].

    Notes
    -----
    .. math:: c_{ue} = \\frac{E_u A_u}{L_u} \\qquad (3)

    Eq. (3) in [1]_.

    Examples
    --------
    >>> round(float(rope_stiffness(100e9, 1e-5, 2.0)))
    500000
    """
    return _pos("E_u", E_u, "Pa") * _pos("A_u", A_u, "m^2") / _pos("L_u", L_u, "m")


def rope_area(d, fill_factor=1.0):
    """Cross-sectional area of a rope of diameter d [m]: fill_factor·π·d²/4 [m^2].

    ``fill_factor`` [-] is the metallic share of the circle (about 0.5 to 0.6
    for stranded wire rope; 1 treats the rope as a solid bar).
    """
    return _pos("fill_factor", fill_factor, "-") * np.pi * _pos("d", d, "m") ** 2 / 4.0


def rope_stiffness_from_diameter(d, E_u, L_u, fill_factor=1.0):
    """Rope stiffness, eq. (3), from the rope diameter.

    Parameters
    ----------
    d : float or array
        Rope diameter [m] (4 mm in the paper).
    E_u : float or array
        Elastic modulus of the rope [Pa].
    L_u : float or array
        Rope length [m].
    fill_factor : float
        Metallic share of the circle of diameter d [-].

    Returns
    -------
    c_ue : float or array
        Rope stiffness [N/m].

    Notes
    -----
    .. math:: c_{ue} = \\frac{E_u\\,\\kappa\\,\\pi d^2/4}{L_u} \\qquad (3)

    Table 1's c_ue = 6.25 kN/cm with l = 1.5 m and d = 4 mm implies
    E_u·κ = 74.6 GPa (see :func:`rope_modulus_from_stiffness`).

    Examples
    --------
    >>> round(float(rope_stiffness_from_diameter(0.004, 74.6e9, 1.5)) / 1e5, 2)
    6.25
    """
    return rope_stiffness(E_u, rope_area(d, fill_factor), L_u)


def rope_modulus_from_stiffness(c_ue, d, L_u, fill_factor=1.0):
    """Inverse of eq. (3): rope modulus E_u [Pa] from stiffness [N/m], diameter [m] and length [m]."""
    return _pos("c_ue", c_ue, "N/m") * _pos("L_u", L_u, "m") / rope_area(d, fill_factor)


def girder_damping(m1, c1, delta):
    """Damping coefficient of the girder from its logarithmic decrement, eq. (4).

    Parameters
    ----------
    m1 : float or array
        Reduced girder mass [kg].
    c1 : float or array
        Girder stiffness [N/m].
    delta : float or array
        Logarithmic decrement of the unloaded bridge's free vibration [-].

    Returns
    -------
    b1 : float or array
        Damping coefficient [N s/m].

    Notes
    -----
    .. math:: b_1 = \\frac{m_1 \\delta \\sqrt{c_1/m_1}}{\\pi} \\qquad (4)

    Eq. (4) in [1]_. It is the light-damping form: the exact decrement of a
    damped oscillator is δ = 2πζ/√(1−ζ²) with ζ = b1/(2√(c1 m1)); eq. (4)
    drops the root (see :func:`log_decrement_exact`).

    Examples
    --------
    >>> round(float(girder_damping(75.0, 1.89e6, 3.16636)))
    12000
    """
    m1 = _pos("m1", m1, "kg")
    return m1 * _pos("delta", delta, "-", allow_zero=True) * np.sqrt(_pos("c1", c1, "N/m") / m1) / np.pi


def log_decrement(b1, m1, c1):
    """Inverse of eq. (4): the logarithmic decrement δ [-] that eq. (4) assigns to b1.

    Parameters
    ----------
    b1 : float or array
        Damping coefficient [N s/m].
    m1 : float or array
        Reduced mass [kg].
    c1 : float or array
        Stiffness [N/m].

    Returns
    -------
    delta : float or array
        :math:`\\delta = \\pi b_1 / (m_1\\sqrt{c_1/m_1}) = \\pi b_1/\\sqrt{c_1 m_1}` [-].

    Examples
    --------
    >>> round(float(log_decrement(1.2e4, 75.0, 1.89e6)), 4)
    3.1664
    """
    return np.pi * _pos("b1", b1, "N s/m", allow_zero=True) / np.sqrt(_pos("c1", c1, "N/m") * _pos("m1", m1, "kg"))


def damping_ratio(b, m, c):
    """Damping ratio ζ = b/(2√(c m)) [-] of an oscillator with b [N s/m], m [kg], c [N/m]."""
    return _pos("b", b, "N s/m", allow_zero=True) / (2.0 * np.sqrt(_pos("c", c, "N/m") * _pos("m", m, "kg")))


def decrement_from_damping_ratio(zeta):
    """Logarithmic decrement a free decay shows, δ = 2πζ/√(1−ζ²) [-].

    Parameters
    ----------
    zeta : float or array
        Damping ratio, 0 <= ζ < 1 [-].

    Returns
    -------
    delta : float or array
        ln of the ratio of two successive peaks [-]. Eq. (4) uses the light-damping
        form δ ≈ 2πζ.

    Examples
    --------
    >>> round(float(decrement_from_damping_ratio(0.5)), 4)
    3.6276
    """
    zeta = np.asarray(zeta, dtype=float)
    if np.any((zeta < 0) | (zeta >= 1)):
        raise CraneInputError(f"damping ratio must be in [0, 1) for a decay with peaks, got {zeta}")
    return 2.0 * np.pi * zeta / np.sqrt(1.0 - zeta**2)


def log_decrement_exact(b, m, c):
    """Logarithmic decrement δ = 2πζ/√(1−ζ²) [-] measured on a free decay (ζ < 1).

    Two successive peaks of a damped oscillator with b [N s/m], m [kg],
    c [N/m] have the ratio exp(δ): :func:`decrement_from_damping_ratio` of
    ζ = :func:`damping_ratio`.
    """
    zeta = damping_ratio(b, m, c)
    if np.any(zeta >= 1.0):
        raise CraneInputError(
            f"b must be below the critical damping 2*sqrt(c*m) (damping ratio < 1) for a decay with "
            f"peaks, got a damping ratio of {float(np.max(zeta)):.4g}")
    return decrement_from_damping_ratio(zeta)


def drive_force(t, Q, F_din, T):
    """Drive force of the hoist during the start, eq. (5), held at Q after T.

    Parameters
    ----------
    t : float or array
        Time from the start [s].
    Q : float
        Load weight [N] (the workbook uses Q = m2·g).
    F_din : float
        Dynamic part of the drive force [N], eq. (7).
    T : float
        Acceleration time [s].

    Returns
    -------
    F_p : float or array
        Drive force reduced to the rope [N].

    Notes
    -----
    .. math:: F_p = Q + F_{din}\\left(1 - \\frac{t^2}{T^2}\\right),\\quad 0 \\le t \\le T \\qquad (5)

    Eq. (5) in [1]_. The law describes the start; after T the motor holds
    steady hoisting, F_p = Q (continuing the polynomial would brake the load).

    Examples
    --------
    >>> drive_force([0.0, 0.75, 1.5, 3.0], 2452.5, 1000.0, 1.5).round(1).tolist()
    [3452.5, 3202.5, 2452.5, 2452.5]
    """
    t = _pos("t", t, "s", allow_zero=True)
    _pos("Q", Q, "N", allow_zero=True)
    _pos("F_din", F_din, "N", allow_zero=True)
    T = _pos("T", T, "s")
    return Q + F_din * np.where(t <= T, 1.0 - (t / T) ** 2, 0.0)


def brake_force(M_k, D_d):
    """Brake force reduced to the rope, eq. (6).

    Parameters
    ----------
    M_k : float or array
        Brake torque at the drum [N m], eq. (9).
    D_d : float or array
        Drum diameter [m].

    Returns
    -------
    F_k : float or array
        Brake force [N].

    Notes
    -----
    .. math:: F_k = \\frac{2 M_k}{D_d} \\qquad (6)

    Examples
    --------
    >>> float(brake_force(506.0, 0.4))
    2530.0
    """
    return 2.0 * _pos("M_k", M_k, "N m") / _pos("D_d", D_d, "m")


def dynamic_drive_force(dM_sr, i_m, eta_m, D_d):
    """Dynamic part of the drive force, eq. (7).

    Parameters
    ----------
    dM_sr : float or array
        Mean excess starting torque of the motor, eq. (8) [N m].
    i_m : float
        Gear ratio of the hoist gearbox [-].
    eta_m : float
        Efficiency of the hoist gearbox [-].
    D_d : float
        Drum diameter [m].

    Returns
    -------
    F_din : float or array
        [N].

    Notes
    -----
    .. math:: F_{din} = \\frac{2\\,\\Delta M'_{sr}\\, i_m \\eta_m}{D_d} \\qquad (7)

    Examples
    --------
    >>> float(dynamic_drive_force(10.0, 20.0, 0.9, 0.36))
    1000.0
    """
    return 2.0 * _pos("dM_sr", dM_sr, "N m", allow_zero=True) * _pos("i_m", i_m, "-") * _pos("eta_m", eta_m, "-") / _pos("D_d", D_d, "m")


def starting_torque(m_q, v_diz, D_d, T, i_k, i_m, eta_m, J1, n_em):
    """Mean excess starting torque of the hoist motor, eq. (8).

    Parameters
    ----------
    m_q : float
        Load mass [kg].
    v_diz : float
        Hoisting speed [m/s].
    D_d : float
        Drum diameter [m].
    T : float or array
        Acceleration time [s].
    i_k : float
        Reeving (pulley) ratio [-].
    i_m : float
        Gear ratio [-].
    eta_m : float
        Gearbox efficiency [-].
    J1 : float
        Moment of inertia of the rotating masses on the motor shaft [kg m^2].
    n_em : float
        Motor speed [1/min].

    Returns
    -------
    dM_sr : float or array
        [N m], at the motor shaft.

    Notes
    -----
    .. math:: \\Delta M'_{sr} = \\frac{m_q v_{diz} D_d}{2 T i_k i_m \\eta_m}
              + 1.1\\,\\frac{J_1 n_{em}}{9.55\\,T} \\qquad (8)

    The factor 1.1 accounts for the rotating masses beyond the motor; 9.55
    converts 1/min to rad/s (60/2π). Both terms are ∝ 1/T.

    Examples
    --------
    >>> round(float(starting_torque(250, 0.14, 0.36, 1.5, 1, 20, 0.9, 0.05, 1440)), 3)
    5.762
    """
    T = _pos("T", T, "s")
    for name, value, unit in (("m_q", m_q, "kg"), ("D_d", D_d, "m"), ("i_k", i_k, "-"), ("i_m", i_m, "-"),
                              ("eta_m", eta_m, "-")):
        _pos(name, value, unit)
    for name, value, unit in (("v_diz", v_diz, "m/s"), ("J1", J1, "kg m^2"), ("n_em", n_em, "1/min")):
        _pos(name, value, unit, allow_zero=True)
    return m_q * v_diz * D_d / (2.0 * T * i_k * i_m * eta_m) + 1.1 * J1 * n_em / (9.55 * T)


def brake_torque(Q, D_d, m_q, v_diz, i_k, t_k, J1, n_em, i_m, eta_m):
    """Brake torque at the drum, eq. (9), with its first term corrected.

    Parameters
    ----------
    Q : float
        Load weight [N].
    D_d : float
        Drum diameter [m].
    m_q : float
        Load mass [kg].
    v_diz : float
        Hoisting (lowering) speed [m/s].
    i_k : float
        Reeving ratio [-].
    t_k : float or array
        Braking time [s].
    J1 : float
        Moment of inertia of the rotating masses [kg m^2].
    n_em : float
        Motor speed [1/min].
    i_m : float
        Gear ratio [-].
    eta_m : float
        Gearbox efficiency [-].

    Returns
    -------
    M_k : float or array
        [N m].

    Notes
    -----
    .. math:: M_k = \\frac{Q D_d}{2} + \\frac{m_q v_{diz} D_d}{2 i_k t_k}
              + 1.1\\,\\frac{J_1 n_{em} i_m \\eta_m}{9.55\\,t_k} \\qquad (9)

    The printed first term Q·D_d/(2t) is not a torque; it is the static
    holding torque Q·D_d/2 (docs/model-notes.md). The other two terms are the inertia
    torques that stop the load and the rotating masses in t_k.

    Examples
    --------
    >>> round(float(brake_torque(2452.5, 0.36, 250, 0.14, 1, 1.0, 0.05, 1440, 20, 0.9)), 2)
    597.03
    """
    t_k = _pos("t_k", t_k, "s")
    for name, value, unit in (("Q", Q, "N"), ("D_d", D_d, "m"), ("i_k", i_k, "-"), ("i_m", i_m, "-"),
                              ("eta_m", eta_m, "-")):
        _pos(name, value, unit)
    for name, value, unit in (("m_q", m_q, "kg"), ("v_diz", v_diz, "m/s"), ("J1", J1, "kg m^2"),
                              ("n_em", n_em, "1/min")):
        _pos(name, value, unit, allow_zero=True)
    return Q * D_d / 2.0 + m_q * v_diz * D_d / (2.0 * i_k * t_k) + 1.1 * J1 * n_em * i_m * eta_m / (9.55 * t_k)
