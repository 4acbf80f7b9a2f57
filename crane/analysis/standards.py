r"""Hoisting dynamic factors of the main crane design codes: each code's rule as a function.

The factor that multiplies the hoist load to cover the dynamic effect of lifting
it off the ground, as given by EN 13001-2 (:math:`\varphi_2`), FEM 1.001
(:math:`\psi`), CMAA 70 (:math:`1 + HLF`) and DIN 15018-1 (:math:`\psi`).

The coefficients live in ``data/standards.csv``, read and checked by
:func:`crane.params.standards_table.load_standards`; every function here takes the
rows it returned (or reads the file itself). Speeds are in m/s everywhere in the
interface; each code's own unit (ft/min, m/min) is used only inside, where its
formula needs it. What the four codes say, how their classes are chosen and where
the paper's 1.15 can come from: ``docs/standards.md``.

.. warning::
   Every coefficient and rule here comes from secondary transcriptions of the
   standards (public calculation notes and code), not from the standard texts.
   Check them against the standard you design to before you rely on them.

No function here prints, plots or changes global state; importing the module
reads no file.
"""
import math
import re

import numpy as np
import pandas as pd

from crane.analysis.stress import DYNAMIC_COEFFICIENT_PAPER
from crane.params.errors import CraneInputError, check_array_in_range
from crane.params.parameters import RANGES
# The table's names, used here and imported from here by the notebooks, the CLI and the tests.
from crane.params.standards_table import (  # noqa: F401
    CMAA_70, CODES, DIN_15018, EN_13001, FEM_1001, M_S_PER_FT_MIN, SLOPE_UNITS, SPEED_UNITS, STANDARDS_CSV,
    StandardRow, load_standards)

#: What each code calls the class that selects its coefficients.
CLASS_KIND = {
    EN_13001: "hoisting class",
    FEM_1001: "crane type",
    CMAA_70: "service class",
    DIN_15018: "hoisting class",
}

#: EN 13001-2 hoist drive classes.
DRIVE_CLASSES = ("HD1", "HD2", "HD3", "HD4", "HD5")
#: Drive classes that hoist at creep speed, so need ``creep_speed``.
CREEP_DRIVE_CLASSES = ("HD2", "HD3")
#: Drive classes whose phi2,min is that of ``intercept_hd3_hd5`` (1.05).
LOW_MIN_DRIVE_CLASSES = ("HD3", "HD5")

#: The dynamic coefficient and hoisting speed of the paper's bridge crane (ϑ = 1.15: :mod:`crane.analysis.stress`).
PAPER_DYNAMIC_FACTOR = DYNAMIC_COEFFICIENT_PAPER
PAPER_HOISTING_SPEED = 0.14  # m/s

#: Fastest hoisting speed the codes are evaluated at [m/s]: the model's range of v_diz.
MAX_SPEED = RANGES["v_diz"][1]


def _out(array):
    """A 0-d result as a numpy scalar, anything else as the array."""
    return array[()] if np.ndim(array) == 0 else array


def canonical_code(code):
    """Return the canonical name of a design code given loosely.

    Parameters
    ----------
    code : str
        Code name; case, spaces, dots and dashes do not matter, and the short
        forms ``EN``, ``FEM``, ``CMAA`` and ``DIN`` are accepted.

    Returns
    -------
    str
        One of :data:`CODES`.

    Raises
    ------
    crane.params.errors.CraneInputError
        Unknown code; the message lists the valid ones.

    Examples
    --------
    >>> canonical_code("din15018")
    'DIN 15018-1'
    """
    squashed = re.sub(r"[^0-9A-Z]", "", str(code).upper())
    aliases = {
        "EN": EN_13001, "EN13001": EN_13001, "EN130012": EN_13001,
        "FEM": FEM_1001, "FEM1001": FEM_1001,
        "CMAA": CMAA_70, "CMAA70": CMAA_70,
        "DIN": DIN_15018, "DIN15018": DIN_15018, "DIN150181": DIN_15018,
    }
    if squashed not in aliases:
        raise CraneInputError(f"unknown code {code!r}; valid: {', '.join(CODES)}")
    return aliases[squashed]


def _find_row(rows, code, cls):
    """The row of ``code`` and ``cls``; an unknown class lists the valid ones."""
    rows = load_standards() if rows is None else rows
    candidates = [r for r in rows if r.code == code]
    key = "" if cls is None else str(cls).strip()
    if code == CMAA_70 and (key == "" or (len(key) == 1 and key.upper() in "ABCDEF")):
        key = "A-F"  # CMAA 70's HLF is the same for every service class
    for row in candidates:
        if row.cls.lower() == key.lower():
            return row
    valid = ", ".join(r.cls for r in candidates) or "none in the table"
    raise CraneInputError(f"unknown {code} {CLASS_KIND[code]} {cls!r}; valid: {valid}")


def _check_drive_class(drive_class):
    key = str(drive_class).strip().upper()
    if key not in DRIVE_CLASSES:
        raise CraneInputError(
            f"unknown {EN_13001} drive class {drive_class!r}; valid: {', '.join(DRIVE_CLASSES)}"
        )
    return key


def _evaluate(row, speed_m_s, intercept=None, speed_cap=None):
    """intercept + slope * min(v, cap), clipped to the row's bounds; v in the row's unit."""
    speed = np.asarray(speed_m_s, dtype=float) / SPEED_UNITS[row.speed_unit]
    cap = row.speed_cap if speed_cap is None else speed_cap
    if cap is not None:
        speed = np.minimum(speed, cap)
    value = (row.intercept if intercept is None else intercept) + row.slope * speed
    if row.factor_min is not None or row.factor_max is not None:
        low = -np.inf if row.factor_min is None else row.factor_min
        high = np.inf if row.factor_max is None else row.factor_max
        value = np.clip(value, low, high)
    return value


# ------------------------------------------------------------------ EN 13001-2


def characteristic_hoisting_speed(max_speed, drive_class="HD1", creep_speed=None):
    r"""Characteristic hoisting speed :math:`v_h` of EN 13001-2 for a drive class.

    Parameters
    ----------
    max_speed : numeric
        Maximum steady hoisting speed :math:`v_{h,max}` [m/s].
    drive_class : str, default "HD1"
        Hoist drive class, HD1 to HD5.
    creep_speed : numeric, optional
        Steady creep hoisting speed :math:`v_{h,cs}` [m/s]; required for HD2 and
        HD3, checked but not used otherwise. Must not exceed ``max_speed``.

    Returns
    -------
    numeric
        :math:`v_h` [m/s], with the shape of the inputs.

    Raises
    ------
    crane.params.errors.CraneInputError
        A speed is negative or not finite, the drive class is unknown,
        ``creep_speed`` is missing for HD2/HD3 or exceeds ``max_speed``.

    Notes
    -----
    Rule implemented, for the load combinations A1 and B1 (regular hoisting),
    EN 13001-2:2014 Table 2b as commonly transcribed:

    .. math::

       v_h = \begin{cases}
         v_{h,max} & \text{HD1 (no creep speed)} \\
         v_{h,cs} & \text{HD2, HD3 (creep speed)} \\
         0.5\, v_{h,max} & \text{HD4 (stepless, started at half speed)} \\
         0 & \text{HD5 (the drive picks the load up at zero speed)}
       \end{cases}

    The exceptional combination C1 (e.g. starting at full speed with a slack
    rope) uses other speeds and is not implemented.

    .. warning::
       Secondary transcription: the rule matches two independent public
       transcriptions [2]_ [3]_ but was not checked against the standard text.

    References
    ----------
    .. [1] EN 13001-2:2014, Crane safety - General design - Part 2: Load actions.
       Values here are from secondary transcriptions, not from the standard.
    .. [2] AS 5221.1:2021 (same scheme) as transcribed in a public engineering
       script, ``hoisted_load_dyn_factor`` (HD1: v_hmax, HD2/HD3: v_hcs,
       HD4: 0.5 v_hmax, HD5: 0).
    .. [3] a-givertzman/cdt-math, design/docs/algorithm/part02/chapter_01_choose_hook.md,
       Table 2 (A1/B1 and C1 rows).

    Examples
    --------
    >>> print(f"{characteristic_hoisting_speed(0.14, 'HD4'):.3f}")
    0.070
    """
    max_speed = check_array_in_range("speed", max_speed, "m/s", 0.0, MAX_SPEED)
    drive_class = _check_drive_class(drive_class)
    if creep_speed is None:
        if drive_class in CREEP_DRIVE_CLASSES:
            raise CraneInputError(
                f"creep_speed is required for {EN_13001} drive class {drive_class}, where "
                f"v_h = v_h,cs (the steady creep hoisting speed); pass creep_speed in m/s"
            )
    else:
        creep_speed = check_array_in_range("creep_speed", creep_speed, "m/s", 0.0, MAX_SPEED)
        creep, top = np.broadcast_arrays(creep_speed, max_speed)
        too_fast = creep > top
        if np.any(too_fast):
            raise CraneInputError(
                f"creep_speed must not exceed the maximum hoisting speed: creep_speed "
                f"{float(creep[too_fast].flat[0])!r} m/s > speed {float(top[too_fast].flat[0])!r} m/s"
            )
    if drive_class == "HD1":
        speed = max_speed
    elif drive_class in CREEP_DRIVE_CLASSES:
        speed = np.broadcast_to(creep_speed, np.broadcast_shapes(np.shape(creep_speed), max_speed.shape))
    elif drive_class == "HD4":
        speed = 0.5 * max_speed
    else:  # HD5
        speed = np.zeros_like(max_speed)
    return _out(np.array(speed, dtype=float))


def en13001_phi2(speed, hoisting_class, drive_class="HD1", creep_speed=None, rows=None):
    r"""Dynamic factor :math:`\varphi_2` of EN 13001-2 for hoisting a grounded load.

    Parameters
    ----------
    speed : numeric
        Maximum steady hoisting speed :math:`v_{h,max}` [m/s].
    hoisting_class : str
        Hoisting class HC1 (most flexible crane) to HC4 (stiffest); see
        :func:`hoisting_class_from_deflection` when it is not known.
    drive_class : str, default "HD1"
        Hoist drive class HD1 to HD5; selects :math:`v_h` and
        :math:`\varphi_{2,min}`.
    creep_speed : numeric, optional
        Steady creep hoisting speed :math:`v_{h,cs}` [m/s]; required for HD2/HD3.
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    numeric
        :math:`\varphi_2` [-].

    Raises
    ------
    crane.params.errors.CraneInputError
        Bad speed, unknown hoisting or drive class, missing creep speed.

    Notes
    -----
    .. math::

       \varphi_2 = \varphi_{2,min} + \beta_2\, v_h

    with :math:`\beta_2` = 0.17, 0.34, 0.51, 0.68 s/m and
    :math:`\varphi_{2,min}` = 1.05, 1.10, 1.15, 1.20 for HC1 to HC4 under HD1,
    HD2 and HD4, and :math:`\varphi_{2,min} = 1.05` for every class under HD3 and
    HD5 (EN 13001-2:2014 Table 2a as transcribed); :math:`v_h` from
    :func:`characteristic_hoisting_speed` (Table 2b as transcribed).

    .. warning::
       Secondary transcription, not checked against the standard text. The
       values of :math:`\beta_2` and :math:`\varphi_{2,min}`, including 1.05
       under HD3/HD5, agree in two public transcriptions [2]_ [3]_.

    References
    ----------
    .. [1] EN 13001-2:2014, Crane safety - General design - Part 2: Load actions.
       Values here are from secondary transcriptions, not from the standard.
    .. [2] skane88/utilityscripts, tests/loads/test_as522x.py: beta2 and
       phi2,min per hoisting and drive class of AS 5221.1:2021 (same scheme).
    .. [3] a-givertzman/cdt-math, design/docs/algorithm/part02/chapter_01_choose_hook.md,
       Table 1 (beta2, phi2,min per hoisting class).

    Examples
    --------
    >>> print(f"{en13001_phi2(0.14, 'HC2'):.4f}")
    1.1476
    """
    row = _find_row(rows, EN_13001, hoisting_class)
    drive_class = _check_drive_class(drive_class)
    v_h = characteristic_hoisting_speed(speed, drive_class, creep_speed)
    phi2_min = row.intercept_hd3_hd5 if drive_class in LOW_MIN_DRIVE_CLASSES else row.intercept
    return _out(_evaluate(row, v_h, intercept=phi2_min))


def hoisting_class_from_deflection(deflection, rows=None):
    r"""EN 13001-2 hoisting class from the characteristic vertical deflection.

    Parameters
    ----------
    deflection : numeric
        Characteristic vertical displacement :math:`\delta` of the hoist load
        due to the elasticity of the crane (structure and ropes) under the hoist
        load [m].
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    str or numpy.ndarray of str
        HC1 to HC4; an array of class names for array input.

    Raises
    ------
    crane.params.errors.CraneInputError
        The deflection is negative or not finite.

    Notes
    -----
    Rule implemented, as transcribed (lower bounds included):

    .. math::

       \text{class} = \begin{cases}
         \text{HC1} & 0.8 \le \delta \\
         \text{HC2} & 0.3 \le \delta < 0.8 \\
         \text{HC3} & 0.15 \le \delta < 0.3 \\
         \text{HC4} & \delta < 0.15
       \end{cases} \quad [\delta \text{ in m}]

    The thresholds and the side on which each bound falls agree with the test
    cases of a public AS 5221.1:2021 transcription [2]_ (0.149 m: HC4, 0.150 m:
    HC3, 0.299 m: HC3, 0.300 m: HC2, 0.799 m: HC2, 0.800 m: HC1).

    .. warning::
       Not verified that EN 13001-2 itself gives this rule, nor in which clause; a
       secondary transcription to check (``docs/standards.md``).

    References
    ----------
    .. [1] EN 13001-2:2014, Crane safety - General design - Part 2: Load actions.
       Values here are from secondary transcriptions, not from the standard.
    .. [2] skane88/utilityscripts, src/utilityscripts/loads/as522x.py
       (``s6_1_2_1_hoist_class``) and tests/loads/test_as522x.py.

    Examples
    --------
    >>> hoisting_class_from_deflection(0.2)
    'HC3'
    """
    deflection = check_array_in_range("deflection", deflection, "m", 0.0, math.inf)
    rows = load_standards() if rows is None else rows
    names = np.full(deflection.shape, "", dtype=object)
    for row in (r for r in rows if r.code == EN_13001):
        upper = np.inf if row.deflection_max_m is None else row.deflection_max_m
        names[(deflection >= row.deflection_min_m) & (deflection < upper)] = row.cls
    if np.any(names == ""):
        raise CraneInputError("the EN 13001-2 rows do not cover every deflection; check the table")
    return str(names[()]) if names.ndim == 0 else names.astype(str)


# ------------------------------------------------------------------- FEM 1.001


def fem1001_psi(speed, crane_type="bridge", rows=None):
    r"""Dynamic coefficient :math:`\psi` of FEM 1.001 for hoisting the load.

    Parameters
    ----------
    speed : numeric
        Hoisting speed :math:`V_L` [m/s].
    crane_type : str, default "bridge"
        ``"bridge"`` for overhead travelling (bridge) cranes, ``"jib"`` for jib
        cranes.
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    numeric
        :math:`\psi` [-].

    Raises
    ------
    crane.params.errors.CraneInputError
        Bad speed or unknown crane type.

    Notes
    -----
    .. math::

       \psi = \max\bigl(1.15,\; 1 + \xi \min(V_L, 1\ \mathrm{m/s})\bigr)

    with :math:`\xi` = 0.6 s/m for bridge cranes and 0.3 s/m for jib cranes
    (FEM 1.001 3rd ed. rev. 1998, booklet 2, 2.2.2.1.1, as transcribed). So a
    bridge crane gets the floor 1.15 up to 0.25 m/s and the ceiling 1.6 from
    1 m/s on.

    .. warning::
       Secondary transcription, not checked against the standard text.
       :math:`\xi` and the 1.15 floor are quoted in [2]_, the 1 m/s cap and the
       bridge-crane limits 1.15 (below 0.25 m/s) and 1.6 (above 1 m/s) in [3]_.

    References
    ----------
    .. [1] FEM 1.001, Rules for the design of hoisting appliances, 3rd edition
       revised 1998.10.01, booklet 2. Values here are from secondary
       transcriptions, not from the standard.
    .. [2] A public crane-calculation repository (TypeScript), table card
       "FEM 1.001 §2.2.2.1.1": xi 0.6 bridge, 0.3 jib; psi never below 1.15.
    .. [3] The same repository, calculation-to-standard cross-reference notes:
       "psi = 1 + xi*VL; xi = 0.6 bridge crane; VL <= 1 m/s; psi >= 1.15".

    Examples
    --------
    >>> print(f"{fem1001_psi(0.5):.2f}")
    1.30
    """
    speed = check_array_in_range("speed", speed, "m/s", 0.0, MAX_SPEED)
    row = _find_row(rows, FEM_1001, crane_type)
    return _out(_evaluate(row, speed))


# --------------------------------------------------------------------- CMAA 70


def cmaa70_factor(speed, service_class="A-F", rows=None):
    r"""Hoist load multiplier :math:`1 + HLF` of CMAA 70.

    Parameters
    ----------
    speed : numeric
        Hoisting speed [m/s]; converted with 1 ft/min = 0.00508 m/s (exact).
    service_class : str, default "A-F"
        CMAA service class; the hoist load factor is the same for A to F, so
        ``"A-F"``, any single letter A to F, or None.
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    numeric
        :math:`1 + HLF` [-], the factor on the lifted load LL.

    Raises
    ------
    crane.params.errors.CraneInputError
        Bad speed or unknown service class.

    Notes
    -----
    .. math::

       HLF = \min\bigl(0.5,\; \max(0.15,\; 0.005\, v_{ft/min})\bigr), \qquad
       v_{ft/min} = \frac{v}{0.00508\ \mathrm{m/s}}

    and the load combinations use :math:`LL\,(1 + HLF)` (CMAA 70, 3.3.2.1.1.4.2
    and 3.3.2.4 in the numbering of the 1983 edition, as transcribed). Bucket and
    magnet cranes take 50 % of the rated capacity as impact instead; not
    implemented.

    .. warning::
       Secondary transcription, not checked against the standard text; the
       formula and bounds are as quoted in [2]_.

    References
    ----------
    .. [1] CMAA Specification No. 70, Specifications for Top Running Bridge and
       Gantry Type Multiple Girder Electric Overhead Traveling Cranes. Values
       here are from secondary transcriptions, not from the standard.
    .. [2] A public crane-calculation repository, analysis notes on CMAA 70-1983:
       "HLF = 0.005 x (hoist speed, FPM); 0.15 <= HLF <= 0.5".

    Examples
    --------
    >>> print(f"{cmaa70_factor(0.6):.2f}")
    1.50
    """
    speed = check_array_in_range("speed", speed, "m/s", 0.0, MAX_SPEED)
    row = _find_row(rows, CMAA_70, service_class)
    return _out(_evaluate(row, speed))


def cmaa70_hoist_load_factor(speed, service_class="A-F", rows=None):
    r"""Hoist load factor HLF of CMAA 70 (the part above 1).

    Parameters
    ----------
    speed : numeric
        Hoisting speed [m/s].
    service_class : str, default "A-F"
        As in :func:`cmaa70_factor`.
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    numeric
        HLF [-], between 0.15 and 0.5.

    Notes
    -----
    .. math::

       HLF = \min\bigl(0.5,\; \max(0.15,\; 0.005\, v_{ft/min})\bigr)

    See :func:`cmaa70_factor`; same clause, same caveat.

    References
    ----------
    .. [1] CMAA Specification No. 70, 3.3.2.1.1.4.2 (1983 numbering). Values
       here are from secondary transcriptions, not from the standard.

    Examples
    --------
    >>> print(f"{cmaa70_hoist_load_factor(0.14):.2f}")
    0.15
    """
    speed = check_array_in_range("speed", speed, "m/s", 0.0, MAX_SPEED)
    row = _find_row(rows, CMAA_70, service_class)
    return _out(_evaluate(row, speed) - row.intercept)


# ----------------------------------------------------------------- DIN 15018-1


def din15018_psi(speed, hoisting_class, speed_cap=None, rows=None):
    r"""Hoist load coefficient :math:`\psi` of DIN 15018-1.

    Parameters
    ----------
    speed : numeric
        Hoisting speed [m/s]; DIN's formula takes it in m/min (×60).
    hoisting_class : str
        Hubklasse H1 to H4.
    speed_cap : float, optional
        Speed above which :math:`\psi` is held constant [m/min]. Default: the
        table's cap, which is empty (no cap), because no validity limit could be
        verified; pass e.g. 90 to apply the commonly quoted one.
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    numeric
        :math:`\psi` [-].

    Raises
    ------
    crane.params.errors.CraneInputError
        Bad speed or cap, unknown hoisting class.

    Notes
    -----
    .. math::

       \psi = a + b\, v_{m/min}, \qquad (a, b) =
       (1.1, 0.0022),\ (1.2, 0.0044),\ (1.3, 0.0066),\ (1.4, 0.0088)

    for H1 to H4, :math:`b` in min/m (DIN 15018-1 Table 2, as transcribed).

    .. warning::
       Secondary transcription, not checked against the standard text; the
       coefficients are as quoted in [2]_. The validity range (often given as
       speeds up to 90 m/min, :math:`\psi` constant above) could not be verified
       with any source, so no cap is applied unless ``speed_cap`` is given.

    References
    ----------
    .. [1] DIN 15018-1:1984, Cranes; steel structures; verification and analyses.
       Values here are from secondary transcriptions, not from the standard.
    .. [2] A public crane-calculation repository (TypeScript), standards ledger
       entry "DIN 15018 Tablo 2": H1-H4, k = 1.10-1.40, l = 0.0022-0.0088,
       v in m/min.

    Examples
    --------
    >>> print(f"{din15018_psi(0.14, 'H2'):.5f}")
    1.23696
    """
    speed = check_array_in_range("speed", speed, "m/s", 0.0, MAX_SPEED)
    row = _find_row(rows, DIN_15018, hoisting_class)
    if speed_cap is not None:
        speed_cap = float(check_array_in_range("speed_cap", speed_cap, "m/min", 0.0, math.inf))
        if speed_cap == 0:
            raise CraneInputError("speed_cap must be a finite number > 0 m/min, got 0.0 m/min")
    return _out(_evaluate(row, speed, speed_cap=speed_cap))


# ----------------------------------------------------------------- all at once

_FUNCTIONS = {
    EN_13001: en13001_phi2,
    FEM_1001: fem1001_psi,
    CMAA_70: cmaa70_factor,
    DIN_15018: din15018_psi,
}


def factor(code, cls, speed, **options):
    r"""Hoisting dynamic factor of any code, chosen by name.

    Parameters
    ----------
    code : str
        Design code, e.g. ``"EN 13001-2"``, ``"FEM"``, ``"CMAA 70"``, ``"DIN"``
        (see :func:`canonical_code`).
    cls : str or None
        Class within the code: EN HC1-HC4, FEM ``bridge``/``jib``, CMAA
        ``A-F`` (or None), DIN H1-H4.
    speed : numeric
        Hoisting speed [m/s] (EN 13001-2: the maximum steady speed).
    **options
        Passed on: ``drive_class``, ``creep_speed`` [m/s] for EN 13001-2,
        ``speed_cap`` [m/min] for DIN 15018-1, ``rows`` for all.

    Returns
    -------
    numeric
        The factor [-].

    Raises
    ------
    crane.params.errors.CraneInputError
        Unknown code or class, bad speed or option value.
    TypeError
        An option the code does not take.

    Notes
    -----
    Dispatches to :func:`en13001_phi2` (:math:`\varphi_2`),
    :func:`fem1001_psi` (:math:`\psi`), :func:`cmaa70_factor` (:math:`1+HLF`)
    and :func:`din15018_psi` (:math:`\psi`); see them for the formulas.

    References
    ----------
    .. [1] EN 13001-2:2014; FEM 1.001 (1998) booklet 2; CMAA 70; DIN 15018-1.
       Values here are from secondary transcriptions, not from the standards.

    Examples
    --------
    >>> print(f"{factor('FEM', 'bridge', 2.0):.2f}")
    1.60
    """
    return _FUNCTIONS[canonical_code(code)](speed, cls, **options)


_HD_RULE = {"HD1": "v_h = v_h,max", "HD2": "v_h = v_h,cs", "HD3": "v_h = v_h,cs",
            "HD4": "v_h = 0.5·v_h,max", "HD5": "v_h = 0"}


def _formula(row, speed, drive_class, creep_speed):
    """Readable formula of one row at ``speed`` [m/s], with the numbers put in."""
    if row.code == EN_13001:
        v_h = float(characteristic_hoisting_speed(speed, drive_class, creep_speed))
        phi2_min = row.intercept_hd3_hd5 if drive_class in LOW_MIN_DRIVE_CLASSES else row.intercept
        return (f"φ2 = φ2,min + β2·v_h = {phi2_min:.2f} + {row.slope:.2f} s/m × {v_h:.3f} m/s"
                f" ({drive_class}: {_HD_RULE[drive_class]})")
    native = speed / SPEED_UNITS[row.speed_unit]
    # The table may be edited: show a cap or bound only where the row has one.
    if row.code == FEM_1001:
        law = f"{row.intercept:g} + {row.slope:g} s/m × " + (
            "V_L" if row.speed_cap is None else f"min(V_L, {row.speed_cap:g} m/s)")
        law = law if row.factor_min is None else f"max({row.factor_min:g}, {law})"
        return f"ψ = {law}, V_L = {speed:.3f} m/s"
    if row.code == CMAA_70:
        low = "" if row.factor_min is None else f"{row.factor_min - row.intercept:.2f}"
        high = "" if row.factor_max is None else f"{row.factor_max - row.intercept:.2f}"
        return (f"1 + HLF, HLF = {row.slope:g} min/ft × {native:.2f} ft/min = "
                f"{row.slope * native:.4f}, kept within {low or '-inf'}..{high or 'inf'}")
    cap = "" if row.speed_cap is None else f", v ≤ {row.speed_cap:g} m/min"
    return f"ψ = {row.intercept:g} + {row.slope:g} min/m × {native:.2f} m/min{cap}"


def dynamic_factors(speed, drive_class="HD1", creep_speed=None, rows=None):
    r"""Table of the hoisting dynamic factors of every code and class at one speed.

    Parameters
    ----------
    speed : float
        Hoisting speed [m/s] (EN 13001-2: the maximum steady speed
        :math:`v_{h,max}`).
    drive_class : str, default "HD1"
        EN 13001-2 hoist drive class for the EN rows.
    creep_speed : float, optional
        Steady creep hoisting speed [m/s]; required for HD2 and HD3.
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    pandas.DataFrame
        One row per (code, class) in table order, columns ``code``, ``class``,
        ``factor`` [-], ``formula`` (with the numbers put in) and ``source``.

    Raises
    ------
    crane.params.errors.CraneInputError
        ``speed`` is not a single finite number >= 0, bad drive class or creep speed.

    Notes
    -----
    The factors are :math:`\varphi_2 = \varphi_{2,min} + \beta_2 v_h`
    (EN 13001-2), :math:`\psi = \max(1.15, 1 + \xi \min(V_L, 1))` (FEM 1.001),
    :math:`1 + HLF` (CMAA 70) and :math:`\psi = a + b\,v` (DIN 15018-1); see
    the functions of each code for clauses and caveats.

    References
    ----------
    .. [1] EN 13001-2:2014; FEM 1.001 (1998) booklet 2; CMAA 70; DIN 15018-1.
       Values here are from secondary transcriptions, not from the standards.

    Examples
    --------
    >>> table = dynamic_factors(0.14)
    >>> print(f"{table.loc[table['class'] == 'HC2', 'factor'].item():.4f}")
    1.1476
    """
    if np.ndim(speed) != 0:
        raise CraneInputError(
            f"speed must be a single finite number >= 0 m/s, got an array of shape {np.shape(speed)}"
        )
    speed = float(check_array_in_range("speed", speed, "m/s", 0.0, MAX_SPEED))
    drive_class = _check_drive_class(drive_class)
    rows = load_standards() if rows is None else rows
    records = []
    for row in rows:
        options = {"drive_class": drive_class, "creep_speed": creep_speed} if row.code == EN_13001 else {}
        value = float(_FUNCTIONS[row.code](speed, row.cls, rows=rows, **options))
        records.append({"code": row.code, "class": row.cls, "factor": value,
                        "formula": _formula(row, speed, drive_class, creep_speed),
                        "source": row.source})
    return pd.DataFrame.from_records(records, columns=["code", "class", "factor", "formula", "source"])


def where_1_15_comes_from(speed=PAPER_HOISTING_SPEED, target=PAPER_DYNAMIC_FACTOR, rows=None):
    r"""Where a dynamic factor of 1.15 can come from in each code.

    The paper takes a dynamic coefficient of 1.15 for its bridge crane hoisting at
    0.14 m/s without naming the code; this says, per code, which rule yields it.

    Parameters
    ----------
    speed : float, default 0.14
        Hoisting speed to evaluate the codes at [m/s].
    target : float, default 1.15
        The factor to explain [-].
    rows : sequence of StandardRow, optional
        Coefficients from :func:`load_standards`; default: read ``data/standards.csv``.

    Returns
    -------
    dict of str to str
        One short explanation per code in :data:`CODES`, computed from the table.

    Notes
    -----
    Each explanation solves the code's linear law for the speed at which it
    reaches ``target``, e.g. :math:`v = (\varphi - \varphi_{2,min})/\beta_2` or
    :math:`V_L = (1.15 - 1)/\xi`, and reports the floors that equal ``target``.

    References
    ----------
    .. [1] EN 13001-2:2014; FEM 1.001 (1998) booklet 2; CMAA 70; DIN 15018-1.
       Values here are from secondary transcriptions, not from the standards.

    Examples
    --------
    >>> print(where_1_15_comes_from()["CMAA 70"].split(";")[0])
    minimum HLF 0.15 gives 1 + HLF = 1.15 for hoisting speeds up to 30.0 ft/min = 0.152 m/s
    """
    speed = float(check_array_in_range("speed", speed, "m/s", 0.0, MAX_SPEED))
    rows = load_standards() if rows is None else rows
    by_code = {code: [r for r in rows if r.code == code] for code in CODES}
    return {
        EN_13001: _why_en(by_code[EN_13001], speed, target),
        FEM_1001: _why_fem(by_code[FEM_1001], speed, target),
        CMAA_70: _why_cmaa(by_code[CMAA_70], speed, target),
        DIN_15018: _why_din(by_code[DIN_15018], speed, target),
    }


def _speed_reaching(row, target, intercept=None):
    """Speed [m/s] at which intercept + slope * v reaches ``target``, or None."""
    base = row.intercept if intercept is None else intercept
    if row.slope <= 0 or base > target:
        return None
    return (target - base) / row.slope * SPEED_UNITS[row.speed_unit]


def _why_en(rows, speed, target):
    if not rows:
        return "no EN 13001-2 rows in the table"
    at_min = [r.cls for r in rows if math.isclose(r.intercept, target)]
    parts = []
    if at_min:
        parts.append(f"φ2,min = {target:.2f} for {', '.join(at_min)} under HD1, HD2, HD4"
                     f" (φ2,min = {rows[0].intercept_hd3_hd5:.2f} under HD3, HD5)")
    reach = [(r.cls, _speed_reaching(r, target)) for r in rows]
    reach = [f"{v:.3f} m/s for {cls}" for cls, v in reach if v is not None and v > 0]
    if reach:
        parts.append(f"with HD1, φ2 = {target:.2f} at v_h,max = " + " and ".join(reach))
    values = {r.cls: float(en13001_phi2(speed, r.cls, rows=rows)) for r in rows}
    closest = min(values, key=lambda cls: abs(values[cls] - target))
    parts.append(f"at {speed:.3f} m/s {closest}/HD1 comes closest: {values[closest]:.4f}")
    return "; ".join(parts)


def _why_fem(rows, speed, target):
    floored = [r for r in rows if r.factor_min is not None and math.isclose(r.factor_min, target)]
    if not floored:
        return f"no FEM 1.001 lower bound equals {target:.2f}"
    below = " and ".join(f"V_L = {_speed_reaching(r, target):.3f} m/s for {r.cls} cranes" for r in floored)
    bridge = floored[0]
    raw = bridge.intercept + bridge.slope * min(speed, bridge.speed_cap or math.inf)
    return (f"lower bound ψ ≥ {target:.2f}: it governs below {below}; at {speed:.3f} m/s a "
            f"{bridge.cls} crane gets {bridge.intercept:g} + {bridge.slope:g}·{speed:.3f} = {raw:.3f}"
            f" → {max(raw, bridge.factor_min):.2f}")


def _why_cmaa(rows, speed, target):
    if not rows:
        return "no CMAA 70 rows in the table"
    row = rows[0]
    hlf_min = target - row.intercept
    if row.factor_min is None or not math.isclose(row.factor_min, target):
        return f"CMAA 70 minimum factor is not {target:.2f}"
    limit = _speed_reaching(row, target)
    native = speed / SPEED_UNITS[row.speed_unit]
    return (f"minimum HLF {hlf_min:.2f} gives 1 + HLF = {target:.2f} for hoisting speeds up to "
            f"{limit / M_S_PER_FT_MIN:.1f} ft/min = {limit:.3f} m/s; at {speed:.3f} m/s = {native:.2f} "
            f"ft/min, HLF = {row.slope:g} × {native:.2f} = {row.slope * native:.4f}"
            f" → {float(cmaa70_hoist_load_factor(speed, rows=rows)):.2f}")


def _why_din(rows, speed, target):
    reach = [(r, _speed_reaching(r, target)) for r in rows]
    hits = [f"{r.cls} reaches ψ = {target:.2f} at {v * 60:.1f} m/min = {v:.3f} m/s" for r, v in reach if v is not None]
    above = [f"{r.cls} ({r.intercept:g})" for r, v in reach if v is None]
    parts = hits or [f"no DIN 15018-1 class reaches {target:.2f}"]
    if above:
        parts.append(f"{', '.join(above)} start above {target:.2f}")
    if rows:
        lowest = min(rows, key=lambda r: r.intercept)
        parts.append(f"at {speed:.3f} m/s {lowest.cls} gives {float(din15018_psi(speed, lowest.cls, rows=rows)):.4f}")
    return "; ".join(parts)
