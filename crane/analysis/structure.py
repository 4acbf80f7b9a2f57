"""The structure of the crane: mass reduction, eq. (1), and stiffness, eqs. (2)-(3).

What notebooks 01 and 02 compute (their explorers: :mod:`crane.notebook.structure`):

- :func:`shape_functions`, :func:`frequency_matching_factor`, :func:`shape_mass_factor`: where a factor
  near eq. (1)'s 0.493 comes from (equivalent kinetic energy of a deflection
  shape; the picture: :func:`crane.figures.structure.draw_shape_factors`).
- :func:`girder_frequency`, :func:`paper_model_frequencies`: the girder
  frequency f = √(c1/m1)/2π and the paper's model's frequencies in closed form.
- :func:`inferred_second_moment`, :func:`rope_modulus_table1`,
  :func:`structure_parameters`: span L, second moment of area I, rope
  diameter d and rope length l turned into c1 and c_ue.
- :func:`mode_frequencies`, :func:`frequencies_vs_rope_length`: the natural
  frequencies and mode shapes, named by what moves.

Assumptions the paper does not give (stated where they are used): the
girder's Young's modulus E = 210 GPa (structural steel) and a span of 5 m;
the second moment of area then follows from Table 1's c1 through eq. (2).
The rope's E_u·κ (κ the metallic fill factor) follows from Table 1's c_ue,
l = 1.5 m and the paper's d = 4 mm through eq. (3).
"""
import numpy as np

from crane.analysis.modes import natural_frequencies, natural_frequencies_of
from crane.params.errors import CraneInputError
from crane.params.parameters import CraneParameters
from crane.physics import formulas
from crane.physics.model import CraneModel, system_matrices

#: Young's modulus of the girder's steel [Pa] (assumed; the paper gives EI only as a symbol).
E_STEEL = 210e9
#: Span of the crane [m] (assumed; not in the paper). With E_STEEL it fixes I from c1.
SPAN_ASSUMED = 5.0
#: Rope diameter [m], given in the paper's Section 2.
ROPE_DIAMETER = 4e-3

#: Choices of the reduction factor of eq. (1) [-] (the mass explorer offers them): label -> value.
FACTORS = {
    "0.493 (eq. 1, paper)": 0.493,
    "48/π⁴ = 0.4928 (exact first frequency)": 48.0 / np.pi**4,
    "17/35 = 0.486 (static shape)": 17.0 / 35.0,
    "1/2 (half sine, first mode)": 0.5,
}

#: How the girder damping follows a change of m1 (label -> rule): keep Table 1's b1, or keep eq. (4)'s
#: logarithmic decrement δ so that b1 follows m1.
DAMPING_RULES = {
    "b1 kept (Table 1)": "b1",
    "δ kept: b1 from eq. (4)": "delta",
}


# -- eq. (1): the reduction factor --------------------------------------------------
def shape_functions(n=401):
    """Two deflection shapes of a simply supported beam, 1 at midspan.

    Parameters
    ----------
    n : int
        Number of points along the span.

    Returns
    -------
    xi : ndarray
        Position along the span x/L [-].
    static : ndarray
        Static deflection under a midspan point load, φ = 3ξ − 4ξ³ for
        ξ <= 1/2 (mirrored) [-].
    sine : ndarray
        First mode of vibration, φ = sin(πξ) [-].
    """
    xi = np.linspace(0.0, 1.0, n)
    half = np.minimum(xi, 1.0 - xi)
    return xi, 3.0 * half - 4.0 * half**3, np.sin(np.pi * xi)


def frequency_matching_factor():
    """The factor κ = 48/π⁴ [-] that makes m1 = κ m_nk on c1 = 48EI/L³ ring at the beam's frequency.

    A uniform simply supported beam of mass m and bending stiffness EI has
    the first natural frequency ω² = π⁴ EI/(m L³). A single mass on the
    midspan stiffness of eq. (2) has ω² = 48 EI/(L³ m1); equal frequencies
    need m1 = (48/π⁴) m = 0.4928 m, eq. (1)'s 0.493 to three digits. (The
    paper does not say how it found 0.493.)

    Examples
    --------
    >>> round(frequency_matching_factor(), 4)
    0.4928
    """
    return 48.0 / np.pi**4


def shape_mass_factor(shape, n=2001):
    r"""Reduction factor κ [-] of eq. (1) for any assumed deflection shape of the girder.

    Equal kinetic energy (notebook 01, §1): a uniform girder of mass m_nk that
    deflects as w(x, t) = q(t) φ(ξ), ξ = x/L, with φ(1/2) = 1 at midspan, has
    the kinetic energy of one mass κ m_nk moving with the midspan,

    .. math::

       \kappa = \int_0^1 \varphi(\xi)^2\,d\xi .

    :func:`crane.physics.formulas.mass_reduction_factor` gives the two shapes
    of the notebook (static, 17/35; half sine, 1/2); this one takes any shape.

    Parameters
    ----------
    shape : callable
        φ(ξ) [-] for an array ξ in [0, 1]; must be 1 at ξ = 1/2 (the
        coordinate q is the midspan deflection) and finite.
    n : int, default 2001
        Points of the numerical integration (Simpson's rule), odd, >= 3.

    Returns
    -------
    float
        κ [-].

    Raises
    ------
    crane.params.errors.CraneInputError
        ``n`` is not an odd whole number >= 3, or φ is not finite or not 1 at midspan.

    Examples
    --------
    >>> round(shape_mass_factor(lambda xi: 1 - (2 * xi - 1) ** 2), 4)   # a parabola: 8/15
    0.5333
    """
    from scipy.integrate import simpson

    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 3 or n % 2 == 0:
        raise CraneInputError(f"n must be an odd whole number >= 3 (points of the integration), got {n!r}")
    xi = np.linspace(0.0, 1.0, n)
    phi = np.asarray(shape(xi), dtype=float)
    if phi.shape != xi.shape or not np.all(np.isfinite(phi)):
        raise CraneInputError("the deflection shape must give one finite value [-] for each point in [0, 1]")
    mid = float(np.asarray(shape(np.array([0.5])), dtype=float)[0])
    if abs(mid - 1.0) > 1e-9:
        raise CraneInputError(f"the deflection shape must be 1 at midspan (q is the midspan deflection), got {mid!r}")
    return float(simpson(phi**2, x=xi))


def girder_frequency(c1, m1):
    """Natural frequency of the girder alone, f = √(c1/m1)/2π [Hz].

    Parameters
    ----------
    c1 : float or array
        Girder stiffness [N/m], eq. (2).
    m1 : float or array
        Reduced mass [kg], eq. (1).

    Notes
    -----
    In the paper's model this is also the girder mode of the whole system:
    with q1 = q3 and q2 = 0 only m1 moves (see :func:`paper_model_frequencies`).

    Examples
    --------
    >>> round(float(girder_frequency(1.89e6, 75.0)), 3)
    25.265
    """
    return np.sqrt(np.asarray(c1, dtype=float) / np.asarray(m1, dtype=float)) / (2.0 * np.pi)


def paper_model_frequencies(params, case="lifting"):
    """Natural frequencies of the paper's model in closed form [Hz].

    The eigenproblem of eqs. (23)/(27) splits: the girder mode (q1 = ±q3,
    q2 = 0) moves m1 alone, f = √(c1/m1)/2π; the rope mode (q1 = 0) is the
    load against the mechanism on the rope, f = √(c_ue (m2 + m3)/(m2 m3))/2π;
    the drum's rigid-body mode has f = 0.

    Parameters
    ----------
    params : CraneParameters
    case : {"lifting", "braking"}
        Chooses m3.

    Returns
    -------
    dict
        ``{"rigid": 0.0, "rope": f_rope, "girder": f_girder}`` [Hz].

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> {k: round(v, 2) for k, v in paper_model_frequencies(p).items()}
    {'rigid': 0.0, 'rope': 8.19, 'girder': 25.27}
    """
    m2, m3 = params.m2, params.m3(case)
    rope = np.sqrt(params.c_ue * (m2 + m3) / (m2 * m3)) / (2.0 * np.pi)
    return {"rigid": 0.0, "rope": float(rope), "girder": float(girder_frequency(params.c1, params.m1))}


# -- eqs. (2) and (3): the stiffnesses -------------------------------------------
def inferred_second_moment(c1, E=E_STEEL, L=SPAN_ASSUMED):
    """Second moment of area [m^4] that gives the stiffness c1 [N/m], eq. (2) inverted.

    I = c1 L³ / (48 E), with Young's modulus E [Pa] and span L [m].

    Examples
    --------
    >>> round(inferred_second_moment(1.89e6) * 1e8, 2)   # [cm^4] with E = 210 GPa, L = 5 m
    2343.75
    """
    return float(c1) * float(L) ** 3 / (48.0 * float(E))


def rope_modulus_table1(params=None, d=ROPE_DIAMETER):
    """E_u·κ [Pa] implied by Table 1's c_ue and l and the paper's d = 4 mm, eq. (3).

    Examples
    --------
    >>> round(rope_modulus_table1() / 1e9, 1)
    74.6
    """
    p = params or CraneParameters.from_table1()
    return float(formulas.rope_modulus_from_stiffness(p.c_ue, d, p.l))


def structure_parameters(base, L, I, d, l, E=E_STEEL, E_u_kappa=None):
    """A parameter set with c1 from eq. (2) and c_ue from eq. (3).

    Parameters
    ----------
    base : CraneParameters
        Supplies everything else (masses, b1, forces, H).
    L : float
        Span [m].
    I : float
        Second moment of area of the girder [m^4].
    d : float
        Rope diameter [m].
    l : float
        Rope length [m] (<= H).
    E : float
        Young's modulus of the girder [Pa].
    E_u_kappa : float, optional
        Rope modulus times fill factor [Pa]; default from Table 1
        (:func:`rope_modulus_table1`).

    Returns
    -------
    CraneParameters
        c1 = 48EI/L³, c_ue = E_u κ π d²/(4 l), l = l; b2 scaled with c_ue
        (same rope loss factor, as in ``CraneParameters.varied``). m1 is
        kept: the sliders change stiffness only.

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> q = structure_parameters(p, 5.0, inferred_second_moment(p.c1), 4e-3, 1.5)
    >>> round(q.c1 / p.c1, 12), round(q.c_ue / p.c_ue, 12)
    (1.0, 1.0)
    """
    E_u_kappa = rope_modulus_table1(base) if E_u_kappa is None else E_u_kappa
    c1 = float(formulas.girder_stiffness(E, I, L))
    c_ue = float(formulas.rope_stiffness_from_diameter(d, E_u_kappa, l))
    return base.with_values(c1=c1, c_ue=c_ue, b2=base.b2 * c_ue / base.c_ue, l=float(l))


MODE_NAMES = ("rigid", "rope", "girder")


def mode_frequencies(params, case="lifting", variant="paper"):
    """Natural frequencies and mode shapes, named by what moves.

    Uses :func:`crane.analysis.modes.natural_frequencies`. The mode with ω = 0 is
    the drum's rigid-body mode; of the other two, the "girder" mode is the
    one whose kinetic energy lies most in m1 (the mass velocities are
    v = A_kin φ), the other is the "rope" mode (load against mechanism).

    Parameters
    ----------
    params : CraneParameters
    case : {"lifting", "braking"}
    variant : {"paper", "rope-loaded"}

    Returns
    -------
    dict
        name -> ``(frequency [Hz], shape)`` with the shape over (q1, q2, q3)
        scaled so that its largest entry is +1.

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> {k: round(f, 2) for k, (f, _) in mode_frequencies(p).items()}
    {'rigid': 0.0, 'rope': 8.19, 'girder': 25.27}
    """
    model = CraneModel(params, case, variant)
    modes = natural_frequencies(model)
    order = _mode_order(model, modes.frequencies_hz, modes.shapes)
    out = {}
    for name, k in zip(MODE_NAMES, order):
        phi = modes.shapes[:, k]
        out[name] = (float(modes.frequencies_hz[k]), phi / phi[np.argmax(np.abs(phi))])
    return out


def _mode_order(model, freqs, shapes):
    """The columns (rigid, rope, girder) of one or a stack of three-mode solutions of ``model``'s
    case: rigid is the lowest frequency, girder the other mode with the larger share of its
    kinetic energy in m1 (mass velocities v = A_kin φ), rope the third. Shape (3, ...)."""
    rigid = np.argmin(freqs, axis=-1)
    v = model.kinematics @ shapes
    energy = model.masses[:, None] * v**2
    share_m1 = energy[..., 0, :] / energy.sum(axis=-2)
    share_m1 = np.where(np.arange(3) == rigid[..., None], -np.inf, share_m1)
    girder = np.argmax(share_m1, axis=-1)
    return np.stack([rigid, 3 - rigid - girder, girder])


class _RopeVaried:
    """``params`` with c_ue an array: :func:`crane.physics.model.system_matrices` broadcasts it."""

    def __init__(self, params, c_ue):
        self._params, self.c_ue = params, c_ue

    def __getattr__(self, name):
        return getattr(self._params, name)


def frequencies_vs_rope_length(params, lengths, case="lifting", variant="paper", E_u_A_u=None):
    """Natural frequencies [Hz] of the three modes over rope lengths [m].

    The rope keeps its axial stiffness E_u·A_u (default c_ue·l of
    ``params``), so c_ue = E_u A_u / l, eq. (3); everything else is kept.

    Returns
    -------
    pandas.DataFrame
        Index ``rope_length_m``; columns ``rigid_Hz``, ``rope_Hz``,
        ``girder_Hz``.
    """
    import pandas as pd

    lengths = np.asarray(lengths, dtype=float)
    EA = params.c_ue * params.l if E_u_A_u is None else E_u_A_u
    c_ue = EA / lengths
    # the stiffest and the softest rope checked as any c_ue is (l itself is not checked against H)
    model = CraneModel(params.with_values(c_ue=float(c_ue.max())), case, variant)
    params.with_values(c_ue=float(c_ue.min()))
    # one stack of eigenproblems: only K changes with the rope's length
    M, _, K, _ = system_matrices(_RopeVaried(params, c_ue), case, variant)
    modes = natural_frequencies_of(M, K)
    order = _mode_order(model, modes.frequencies_hz, modes.shapes)
    freqs = np.take_along_axis(modes.frequencies_hz, order.T, axis=-1)
    return pd.DataFrame(freqs, columns=[f"{n}_Hz" for n in MODE_NAMES],
                        index=pd.Index(lengths, name="rope_length_m"))

