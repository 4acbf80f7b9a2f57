"""The parameter set of the three-mass model, in SI, validated and immutable.

Made from Table 1 of the paper (``CraneParameters.from_table1()``). The load
weight is ``Q = m2*g``: Table 1's Q = 2.5 kN is m2*g rounded, and the initial
states (24) and (28) are equilibria only with Q = m2*g (see the model notes).

The slider method :meth:`CraneParameters.varied` applies one documented set of
propagation rules (model notes, "Slider propagation") so that a change of rope
length, load, acceleration time, braking time or speed moves the derived
quantities with it; at the reference values it returns the set unchanged.
"""
from dataclasses import dataclass, fields, replace
import math

from crane.params.table1 import TABLE1_CSV, load_table1
from crane.params.errors import CraneInputError, check_positive

#: What each field is, its SI unit and whether zero is allowed (damping only).
FIELDS = {
    "m1": ("reduced girder and trolley mass", "kg", False),
    "m2": ("load mass", "kg", False),
    "m3_lifting": ("mechanism mass reduced to the rope, lifting", "kg", False),
    "m3_braking": ("mechanism mass reduced to the rope, braking", "kg", False),
    "c1": ("girder stiffness", "N/m", False),
    "c_ue": ("rope stiffness", "N/m", False),
    "b1": ("girder damping", "N s/m", True),
    "b2": ("rope damping", "N s/m", True),
    "F_din": ("dynamic part of the drive force", "N", True),
    "F_k": ("brake force", "N", False),
    "T": ("acceleration time", "s", False),
    "t_k": ("braking time", "s", False),
    "v_diz": ("hoisting speed", "m/s", False),
    "H": ("lifting height", "m", False),
    "l": ("initial rope length", "m", False),
    "g": ("gravitational acceleration", "m/s^2", False),
}

#: Slider names of :meth:`CraneParameters.varied` and the field each one sets.
SLIDERS = {"T": "T", "t_k": "t_k", "rope_length": "l", "load": "m2", "speed": "v_diz"}


@dataclass(frozen=True)
class CraneParameters:
    """Parameters of the three-mass model of the paper, in SI.

    Attributes (all SI): ``m1`` [kg], ``m2`` [kg], ``m3_lifting`` [kg],
    ``m3_braking`` [kg], ``c1`` [N/m], ``c_ue`` [N/m], ``b1`` [N s/m],
    ``b2`` [N s/m], ``F_din`` [N], ``F_k`` [N], ``T`` [s], ``t_k`` [s],
    ``v_diz`` [m/s], ``H`` [m], ``l`` [m], ``g`` [m/s^2].

    Construction rejects non-finite values, non-positive masses, stiffnesses,
    forces, times and lengths, and negative damping, with a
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
        for name, (meaning, unit, zero_ok) in FIELDS.items():
            value = check_positive(f"{name} ({meaning})", getattr(self, name), unit, allow_zero=zero_ok)
            object.__setattr__(self, name, value)
        if self.l > self.H:
            raise CraneInputError(
                f"l (initial rope length) must be <= H = {self.H} m (the load hangs above "
                f"the ground), got {self.l} m"
            )

    # -- construction --------------------------------------------------------
    @classmethod
    def from_table1(cls, path=TABLE1_CSV, g=9.81):
        """Table 1 of the paper in SI, with Q = m2*g (the printed Q is not used)."""
        values = load_table1(path)
        return cls(**{f.name: values[f.name] for f in fields(cls) if f.name != "g"}, g=g)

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

    def varied(self, *, T=None, t_k=None, rope_length=None, load=None, speed=None):
        """A copy for the sliders, with the propagation rules of the model notes.

        Parameters
        ----------
        T : float, optional
            Acceleration time [s].
        t_k : float, optional
            Braking time [s].
        rope_length : float, optional
            Initial rope length l [m].
        load : float, optional
            Load mass m2 [kg].
        speed : float, optional
            Hoisting speed v_diz [m/s].

        Returns
        -------
        CraneParameters

        Notes
        -----
        Rope reeving ratio i_k = 1 and the machinery fixed; this set is the
        reference (index ref). Eq. (3): the rope's E_u*A_u = c_ue,ref*l_ref is
        kept, so :math:`c_{ue} = E_u A_u / l`; b2 scales like c_ue (same loss
        factor). Every term of eq. (8) is proportional to v/T, so
        :math:`F_{din} = (v/T)(m_2 + J_d)` with
        :math:`J_d = F_{din,ref} T_{ref}/v_{ref} - m_{2,ref}`; the inertia terms
        of eq. (9) are proportional to v/t_k, so
        :math:`F_k = m_2 g + (v/t_k)(m_2 + J_k)` with
        :math:`J_k = (F_{k,ref} - m_{2,ref} g)\\,t_{k,ref}/v_{ref} - m_{2,ref}`.
        Q = m2*g, q1st and f_st follow from m2. J_d and J_k are invariant, so
        varying twice equals varying once.

        Examples
        --------
        >>> p = CraneParameters.from_table1()
        >>> p.varied(T=1.5, t_k=1.0, rope_length=1.5, load=250.0, speed=0.14) == p
        True
        >>> round(p.varied(T=0.75).F_din)
        2000
        """
        T = self.T if T is None else check_positive("T (acceleration time)", T, "s")
        t_k = self.t_k if t_k is None else check_positive("t_k (braking time)", t_k, "s")
        l = self.l if rope_length is None else check_positive("rope_length", rope_length, "m")
        m2 = self.m2 if load is None else check_positive("load", load, "kg")
        v = self.v_diz if speed is None else check_positive("speed", speed, "m/s")
        changes = dict(T=T, t_k=t_k, l=l, m2=m2, v_diz=v)
        if l != self.l:
            changes["c_ue"] = self.c_ue * self.l / l
            changes["b2"] = self.b2 * self.l / l
        if (T, v, m2) != (self.T, self.v_diz, self.m2):
            changes["F_din"] = (v / T) * (m2 + self.drive_inertia)
        if (t_k, v, m2) != (self.t_k, self.v_diz, self.m2):
            changes["F_k"] = m2 * self.g + (v / t_k) * (m2 + self.brake_inertia)
        return replace(self, **changes)

    # -- derived quantities ---------------------------------------------------
    def m3(self, case):
        """Mechanism mass m3 [kg] of the case, ``"lifting"`` or ``"braking"``."""
        if case in ("lifting", "liftoff"):
            return self.m3_lifting
        if case == "braking":
            return self.m3_braking
        raise CraneInputError(f"unknown case {case!r}; valid: lifting, braking, liftoff")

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


def units_of(name):
    """SI unit of a parameter field, e.g. ``units_of("c1") == "N/m"``."""
    return FIELDS[name][1]


def is_close(a, b, rel=1e-12):
    """True where two parameter sets agree field by field to ``rel``."""
    return all(math.isclose(getattr(a, f), getattr(b, f), rel_tol=rel) for f in FIELDS)
