"""The parameter set of the three-mass model, in SI, validated and immutable.

Made from Table 1 of the paper (``CraneParameters.from_table1()``). The load
weight is ``Q = m2*g``: Table 1's Q = 2.5 kN is m2*g rounded, and the initial
states (24) and (28) are equilibria only with Q = m2*g (see docs/model-notes.md).

The slider method :meth:`CraneParameters.varied` applies one documented set of
propagation rules (docs/model-notes.md, "Slider propagation") so that a change of rope
length, load, acceleration time, braking time or speed moves the derived
quantities with it; at the reference values it returns the set unchanged.
"""
from dataclasses import dataclass, fields, replace
import math

import numpy as np

from crane.params.errors import CraneInputError, DataFileError, check_array, check_choice, check_positive, range_message
from crane.params.sliders import SLIDER_REGISTRY, VARIED_SLIDERS, Slider, nice_step  # noqa: F401 (importers use Slider, nice_step)
from crane.params.table1 import SI_UNITS, TABLE1_CSV, load_table1

#: What each field is, its SI unit (that of its Table 1 symbol) and whether zero is allowed.
FIELDS = {
    "m1": ("reduced girder and trolley mass", SI_UNITS["m1"], False),
    "m2": ("load mass", SI_UNITS["m2"], False),
    "m3_lifting": ("mechanism mass reduced to the rope, lifting", SI_UNITS["m3"], False),
    "m3_braking": ("mechanism mass reduced to the rope, braking", SI_UNITS["m3"], False),
    "c1": ("girder stiffness", SI_UNITS["c1"], False),
    "c_ue": ("rope stiffness", SI_UNITS["c_ue"], False),
    "b1": ("girder damping", SI_UNITS["b1"], True),
    "b2": ("rope damping", SI_UNITS["b2"], True),
    "F_din": ("dynamic part of the drive force", SI_UNITS["F_din"], True),
    "F_k": ("brake force", SI_UNITS["F_k"], False),
    "T": ("acceleration time", SI_UNITS["T"], False),
    "t_k": ("braking time", SI_UNITS["t_k"], False),
    "v_diz": ("hoisting speed", SI_UNITS["v_diz"], False),
    "H": ("lifting height", SI_UNITS["H"], False),
    "l": ("initial rope length", SI_UNITS["l"], False),
    "g": ("gravitational acceleration", SI_UNITS["g"], False),
}

#: Where the model means something, per field [SI unit of FIELDS]: (smallest, largest).
#: Wide enough for any bridge crane, from a laboratory model (Table 1: a 250 kg load) to a
#: foundry crane, and narrow enough that every solver stays finite. A value outside is an input
#: error, named with its range (the API, the command line and the sliders alike).
RANGES = {
    "m1": (1.0, 1e6),         # reduced girder mass: 1 kg .. 1000 t
    "m2": (1.0, 1e6),         # load: 1 kg .. 1000 t
    "m3_lifting": (1.0, 1e7),  # drive reduced to the rope (rotating parts times i², large)
    "m3_braking": (1.0, 1e7),
    "c1": (1e3, 1e10),        # girder: 1 kN/m (a rubber band) .. 10 GN/m (stiffer than any girder)
    "c_ue": (1e3, 1e10),      # rope: likewise
    "b1": (0.0, 1e7),         # damping: none .. far beyond critical for any of the masses above
    "b2": (0.0, 1e7),
    "F_din": (0.0, 1e7),      # dynamic drive force: 0 .. 10 MN
    "F_k": (1.0, 1e8),        # brake force: 1 N .. 100 MN
    "T": (0.01, 60.0),        # acceleration time: 10 ms .. 1 min
    "t_k": (0.01, 60.0),      # braking time
    "v_diz": (1e-3, 5.0),     # hoisting speed: 1 mm/s .. 5 m/s (the fastest hoists: about 2 m/s)
    "H": (0.1, 200.0),        # lifting height
    "l": (0.01, 200.0),       # rope length
    "g": (0.1, 30.0),         # gravity: any planet a crane might stand on
    # the girder as a beam (crane.physics.beam.BeamGirder): BEAM_FIELDS
    "span": (1.0, 100.0),     # span L: a laboratory rig .. beyond the longest bridge cranes (about 50 m)
    "EI": (1e3, 1e12),        # bending stiffness: a steel strip .. a heavy box girder (about 1e11 N m^2)
    "mu": (0.1, 1e5),         # mass per length: a light profile .. a 100 t/m girder
    "trolley_mass": (0.0, 1e6),  # the point mass riding at x = a: none .. 1000 t
    "a_over_L": (0.01, 0.99),  # trolley position: strictly inside the span
    "modes": (1, 64),         # beam modes N: 64 resolve the moment under the trolley to well below 1 %
    "zeta": (0.0, 2.0),       # modal damping ratio: none .. overdamped
}

#: The beam's inputs (:class:`crane.physics.beam.BeamGirder`): what each is, its SI unit and
#: whether zero is allowed; their ranges are in :data:`RANGES`.
BEAM_FIELDS = {
    "span": ("span of the girder L", "m", False),
    "EI": ("bending stiffness of the girder EI", "N m^2", False),
    "mu": ("mass per length of the girder", "kg/m", False),
    "trolley_mass": ("trolley mass riding on the girder", "kg", True),
    "a_over_L": ("trolley position a/L", "-", False),
    "modes": ("number of beam modes N", "-", False),
    "zeta": ("modal damping ratio of the girder", "-", True),
}


def check_field(name, value):
    """``float(value)`` if the field's value is finite and within :data:`RANGES`, else raise.

    The message names the parameter, its meaning, the value, the unit and the range.

    Examples
    --------
    >>> check_field("m2", 250)
    250.0
    >>> check_field("m2", 1e-300)
    Traceback (most recent call last):
    ...
    crane.params.errors.CraneInputError: m2 (load mass) must be between 1 and 1e+06 kg, got 1e-300 kg
    """
    meaning, unit, zero_ok = FIELDS[name]
    value = check_positive(f"{name} ({meaning})", value, unit, allow_zero=zero_ok)
    low, high = RANGES[name]
    if not low <= value <= high:
        raise CraneInputError(range_message(f"{name} ({meaning})", low, high, unit, value))
    return value


def check_beam_field(name, value):
    """``float(value)`` (``int`` for ``modes``) if a beam input is finite and within :data:`RANGES`.

    Examples
    --------
    >>> check_beam_field("a_over_L", 0.3)
    0.3
    >>> check_beam_field("a_over_L", 1.0)
    Traceback (most recent call last):
    ...
    crane.params.errors.CraneInputError: a_over_L (trolley position a/L) must be between 0.01 and 0.99, got 1
    """
    meaning, unit, zero_ok = BEAM_FIELDS[name]
    low, high = RANGES[name]
    if name == "modes":
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) and not (
                isinstance(value, (float, np.floating)) and float(value).is_integer()):
            raise CraneInputError(f"modes ({meaning}) must be a whole number between {low} and {high}, got {value!r}")
        if not low <= int(value) <= high:
            raise CraneInputError(f"modes ({meaning}) must be between {low} and {high}, got {int(value)}")
        return int(value)
    array = check_array(f"{name} ({meaning})", value, unit, allow_zero=zero_ok)
    bad = (array < low) | (array > high)
    if bad.any():
        raise CraneInputError(range_message(f"{name} ({meaning})", low, high, unit,
                                            float(array[bad].flat[0]) if array.ndim else float(array)))
    return float(array) if array.ndim == 0 else array


#: The five sliders of the slider rules (:meth:`CraneParameters.varied`, :func:`vary`), taken
#: from the workbook's one slider registry, :data:`crane.params.sliders.SLIDER_REGISTRY`: name
#: -> the field it sets, label, unit and range (SI). Made for Table 1's crane; :func:`crane_sliders`
#: gives them for any other.
SLIDERS = {name: SLIDER_REGISTRY[name] for name in VARIED_SLIDERS}


def crane_sliders(params):
    """The five sliders of :data:`SLIDERS` for a crane: :meth:`Slider.around` its values.

    Each slider is scaled by the crane's value over Table 1's (the reference of
    :data:`SLIDERS`) and kept within :data:`RANGES`, the rope no longer than the crane's lifting
    height H. Table 1 gets :data:`SLIDERS` themselves; any other crane (a preset, a crane file)
    sliders that start at its values, with the room on both sides that Table 1's sliders leave
    around Table 1's values (the rope's upper end: at most H).

    Parameters
    ----------
    params : CraneParameters or None
        None: Table 1.

    Returns
    -------
    dict
        Slider name -> :class:`Slider` (SI units).

    Examples
    --------
    >>> crane_sliders(CraneParameters.from_table1()) == SLIDERS
    True
    """
    ref = _table1_parameters()
    params = params or ref
    out = {}
    for name, slider in SLIDERS.items():
        low, high = RANGES[slider.field]
        if name == "rope_length":
            high = min(high, params.H)
        out[name] = slider.around(getattr(params, slider.field), getattr(ref, slider.field), low, high)
    return out


def vary(params, **sliders):
    r"""The slider rules (docs/model-notes.md, "Slider propagation"), array-first.

    Parameters
    ----------
    params : CraneParameters
        The reference set (index ref).
    **sliders : float or array_like
        Any of ``T`` [s], ``t_k`` [s], ``rope_length`` [m], ``load`` [kg], ``speed`` [m/s]
        (:data:`SLIDERS`); arrays broadcast against each other.

    Returns
    -------
    dict
        Field name -> ndarray of the broadcast shape [SI]: every field of the set, with
        l, m2, T, t_k, v_diz as given and

        .. math:: c_{ue} = c_{ue,ref}\,l_{ref}/l, \quad b_2 = b_{2,ref}\,l_{ref}/l, \quad
                  F_{din} = (v/T)(m_2 + J_d), \quad F_k = m_2 g + (v/t_k)(m_2 + J_k),

        each rule applied only where one of its inputs differs from the reference (so that the
        reference values return the set unchanged, to the bit).

    Raises
    ------
    CraneInputError
        An unknown slider, a value that is not a finite number > 0 in its unit, a rope longer
        than H, or a derived force that the rules make <= 0.

    Notes
    -----
    Rope reeving ratio i_k = 1 and the machinery fixed. Eq. (3): the rope's E_u A_u =
    c_ue,ref l_ref is kept; b2 scales like c_ue (same loss factor). Every term of eq. (8) is
    proportional to v/T, so F_din = (v/T)(m2 + J_d), J_d = F_din,ref T_ref/v_ref − m2,ref
    (:attr:`CraneParameters.drive_inertia`); the inertia terms of eq. (9) are proportional to
    v/t_k, so F_k = m2 g + (v/t_k)(m2 + J_k), J_k = (F_k,ref − m2,ref g) t_k,ref/v_ref − m2,ref
    (:attr:`CraneParameters.brake_inertia`). Q = m2 g, q1st and f_st follow from m2. J_d and J_k
    are invariant, so varying twice equals varying once.

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> vary(p, T=[0.75, 1.5])["F_din"].round(6).tolist()
    [2000.0, 1000.0]
    """
    for name in sliders:
        check_choice("slider", name, tuple(SLIDERS))
    arrays = {name: check_array(f"{name} ({FIELDS[SLIDERS[name].field][0]})", value, SLIDERS[name].unit)
              for name, value in sliders.items()}
    shape = np.broadcast_shapes(*(np.shape(a) for a in arrays.values())) if arrays else ()
    p = params
    out = {k: np.full(shape, v, dtype=float) for k, v in p.as_dict().items()}
    for name, a in arrays.items():
        out[SLIDERS[name].field] = np.broadcast_to(a, shape).astype(float)
    T, t_k, l, m2, v = (out[k] for k in ("T", "t_k", "l", "m2", "v_diz"))
    too_long = l > p.H
    if too_long.any():
        raise CraneInputError(
            f"rope_length sets l (initial rope length), which must be <= H = {p.H} m (the load hangs above the ground), "
            f"got {float(l[too_long].flat[0])} m")
    rope = l != p.l
    out["c_ue"] = np.where(rope, p.c_ue * p.l / l, p.c_ue)
    out["b2"] = np.where(rope, p.b2 * p.l / l, p.b2)
    drive = (T != p.T) | (v != p.v_diz) | (m2 != p.m2)
    out["F_din"] = np.where(drive, (v / T) * (m2 + p.drive_inertia), p.F_din)
    brake = (t_k != p.t_k) | (v != p.v_diz) | (m2 != p.m2)
    out["F_k"] = np.where(brake, m2 * p.g + (v / t_k) * (m2 + p.brake_inertia), p.F_k)
    given = [SLIDERS[s].field for s in arrays]
    for name in given + [f for f in FIELDS if f not in given]:   # the inputs first, then what follows
        a = out[name]
        low, high = RANGES[name]
        bad = ~np.isfinite(a) | (a < low) | (a > high)
        if bad.any():
            meaning, unit, _ = FIELDS[name]
            raise CraneInputError(range_message(f"{name} ({meaning})", low, high, unit, float(a[bad].flat[0]))
                                  + ("" if name in given else " from the slider rules"))
    return out


@dataclass(frozen=True)
class CraneParameters:
    """Parameters of the three-mass model of the paper, in SI.

    Attributes (all SI): ``m1`` [kg], ``m2`` [kg], ``m3_lifting`` [kg],
    ``m3_braking`` [kg], ``c1`` [N/m], ``c_ue`` [N/m], ``b1`` [N s/m],
    ``b2`` [N s/m], ``F_din`` [N], ``F_k`` [N], ``T`` [s], ``t_k`` [s],
    ``v_diz`` [m/s], ``H`` [m], ``l`` [m], ``g`` [m/s^2].

    Construction rejects non-finite values and values outside the field's
    range (:data:`RANGES`: where the model means something), with a
    :class:`~crane.params.errors.CraneInputError` naming the parameter, the value,
    the unit and what is allowed. The rope length must not exceed the
    lifting height (the load hangs above the ground).

    Examples
    --------
    >>> p = CraneParameters.from_table1()
    >>> round(p.Q, 1), round(p.q1_static * 1e3, 4)
    (2452.5, 1.2976)
    """

    m1: float
    m2: float
    m3_lifting: float
    m3_braking: float
    c1: float
    c_ue: float
    b1: float
    b2: float
    F_din: float
    F_k: float
    T: float
    t_k: float
    v_diz: float
    H: float
    l: float
    g: float = 9.81

    def __post_init__(self):
        for name in FIELDS:
            object.__setattr__(self, name, check_field(name, getattr(self, name)))
        if self.l > self.H:
            raise CraneInputError(
                f"l (initial rope length) must be <= H = {self.H} m (the load hangs above "
                f"the ground), got {self.l} m"
            )

    # -- construction --------------------------------------------------------
    @classmethod
    def from_table1(cls, path=TABLE1_CSV, g=9.81):
        """Table 1 of the paper in SI, with Q = m2*g (the printed Q is not used)."""
        values = load_table1(path, ranges=RANGES)
        try:
            return cls(**{f.name: values[f.name] for f in fields(cls) if f.name != "g"}, g=g)
        except DataFileError:
            raise
        except CraneInputError as exc:  # a rule between values (l <= H): the file is what to change
            raise DataFileError(f"{path}: {exc}; change the table") from None

    def with_values(self, **si_values):
        """A copy with fields replaced by SI values (no propagation rules).

        ``m3`` is not a field: name ``m3_lifting`` or ``m3_braking``. An unknown
        name raises an error that lists the valid ones.
        """
        unknown = [k for k in si_values if k not in FIELDS]
        if unknown:
            raise CraneInputError(
                f"unknown parameter {unknown[0]!r}; valid: {', '.join(FIELDS)}"
            )
        return replace(self, **si_values)

    def varied(self, **sliders):
        """A copy for the sliders: :func:`vary`'s rules applied to one value of each.

        Parameters
        ----------
        **sliders : float or None
            Any of ``T`` [s], ``t_k`` [s], ``rope_length`` [m], ``load`` [kg],
            ``speed`` [m/s] (:data:`SLIDERS`); None keeps the reference value.

        Returns
        -------
        CraneParameters

        Examples
        --------
        >>> p = CraneParameters.from_table1()
        >>> p.varied(T=1.5, t_k=1.0, rope_length=1.5, load=250.0, speed=0.14) == p
        True
        >>> round(p.varied(T=0.75).F_din)
        2000
        """
        sliders = {name: value for name, value in sliders.items() if value is not None}
        for name, value in sliders.items():
            if name in SLIDERS and np.ndim(value) != 0:
                raise CraneInputError(f"{name} must be one number for varied(), got {value!r}; "
                                      "vary() takes arrays")
        return replace(self, **{k: float(a) for k, a in vary(self, **sliders).items()})

    # -- derived quantities ---------------------------------------------------
    def m3(self, case):
        """Mechanism mass m3 [kg] of the case, ``"lifting"`` or ``"braking"``."""
        if check_choice("case", case, ("lifting", "braking", "liftoff")) == "braking":
            return self.m3_braking
        return self.m3_lifting

    @property
    def Q(self):
        """Load weight Q = m2*g [N]."""
        return self.m2 * self.g

    @property
    def f_st(self):
        """Static rope stretch f_st = m2*g/c_ue [m]."""
        return self.m2 * self.g / self.c_ue

    @property
    def q1_static(self):
        """Static girder deflection under the load, q1st = m2*g/c1 [m] (eq. 24)."""
        return self.m2 * self.g / self.c1

    @property
    def rope_EA(self):
        """Rope axial stiffness E_u*A_u = c_ue*l [N] (eq. 3)."""
        return self.c_ue * self.l

    @property
    def drive_inertia(self):
        """J_d [kg]: the drive's equivalent mass besides the load, from eq. (8).

        :math:`J_d = F_{din} T / v - m_2` (slider rule, i_k = 1).
        """
        return self.F_din * self.T / self.v_diz - self.m2

    @property
    def brake_inertia(self):
        """J_k [kg]: the brake's equivalent mass besides the load, from eq. (9).

        :math:`J_k = (F_k - m_2 g) t_k / v - m_2` (slider rule, i_k = 1).
        """
        return (self.F_k - self.m2 * self.g) * self.t_k / self.v_diz - self.m2

    def as_dict(self):
        """The SI set as a plain dict (field name -> value)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def derived(self):
        """Derived quantities in SI: Q, f_st, q1st, E_u*A_u, J_d, J_k."""
        return {
            "Q": self.Q, "f_st": self.f_st, "q1_static": self.q1_static,
            "rope_EA": self.rope_EA, "J_d": self.drive_inertia, "J_k": self.brake_inertia,
        }


_TABLE1 = []


def _table1_parameters():
    """Table 1's set, read once (the reference of :data:`SLIDERS`)."""
    if not _TABLE1:
        _TABLE1.append(CraneParameters.from_table1())
    return _TABLE1[0]


def units_of(name):
    """SI unit of a parameter field, e.g. ``units_of("c1") == "N/m"``."""
    return FIELDS[name][1]


def is_close(a, b, rel=1e-12):
    """True where two parameter sets agree field by field to ``rel``."""
    return all(math.isclose(getattr(a, f), getattr(b, f), rel_tol=rel) for f in FIELDS)
