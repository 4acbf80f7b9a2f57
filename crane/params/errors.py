"""Errors raised for bad user input.

One exception type so that the command line can turn every bad value into
exit status 2 with a single line, and notebooks can show it as it is.
"""


class CraneInputError(ValueError):
    """A parameter, option or data file has a value that is not allowed.

    The message names the parameter, its value, its unit and what is allowed,
    e.g. ``"rope_length must be a finite number > 0 m, got -1.0 m"``.
    """


class DataFileError(CraneInputError):
    """A data file is malformed; the message names the file, the line and the problem."""


def range_message(name, low, high, unit, got):
    """The one line that says ``name`` must lie in [``low``, ``high``] and what it ``got`` [unit].

    A ratio's unit ``"-"`` is left out of the sentence (it reads as punctuation there).

    Examples
    --------
    >>> range_message("m2 (load mass)", 1, 1e6, "kg", 1e-300)
    'm2 (load mass) must be between 1 and 1e+06 kg, got 1e-300 kg'
    >>> range_message("a_over_L (trolley position a/L)", 0.01, 0.99, "-", 1.5)
    'a_over_L (trolley position a/L) must be between 0.01 and 0.99, got 1.5'
    """
    unit = "" if unit in ("-", "") else f" {unit}"
    return f"{name} must be between {low:g} and {high:g}{unit}, got {got:g}{unit}"


def check_positive(name, value, unit, *, allow_zero=False):
    """Return ``float(value)`` if it is finite and > 0 (or >= 0), else raise.

    Parameters
    ----------
    name : str
        Name shown to the user, e.g. ``"T"`` or ``"rope_length"``.
    value : float
        Value to check.
    unit : str
        Unit the value is given in, e.g. ``"s"``.
    allow_zero : bool
        Accept 0 (damping, for example, may be zero).
    """
    bound = ">= 0" if allow_zero else "> 0"
    if isinstance(value, bool):  # True is 1.0 to float(); never what was meant
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise CraneInputError(
            f"{name} must be a finite number {bound} {unit}, got {value!r}"
        ) from None
    finite = number == number and number not in (float("inf"), float("-inf"))
    ok = finite and (number >= 0 if allow_zero else number > 0)
    if not ok:
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {number!r} {unit}")
    return number


def check_array(name, value, unit, *, allow_zero=False):
    """``numpy.asarray(value, float)`` if every entry is finite and > 0 (or >= 0), else raise.

    The array form of :func:`check_positive`, for formulas that broadcast.
    """
    import numpy as np

    bound = ">= 0" if allow_zero else "> 0"
    if isinstance(value, bool):
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {value!r}")
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {value!r}") from None
    bad = ~np.isfinite(array) | ((array < 0) if allow_zero else (array <= 0))
    if bad.any():
        first = float(array[bad].flat[0]) if array.ndim else float(array)
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {first!r} {unit}")
    return array


def check_in_range(name, value, unit, low, high):
    """Return ``float(value)`` if it is finite and ``low <= value <= high``, else raise.

    Parameters
    ----------
    name : str
        Name shown to the user, e.g. ``"H (lifting height)"``.
    value : float
        Value to check [unit].
    unit : str
        Unit of ``value``, ``low`` and ``high``, e.g. ``"m"``.
    low, high : float
        Smallest and largest value allowed [unit].
    """
    bounds = f"between {low:g} and {high:g} {unit}"
    if isinstance(value, bool):
        raise CraneInputError(f"{name} must be a finite number {bounds}, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise CraneInputError(f"{name} must be a finite number {bounds}, got {value!r}") from None
    if not low <= number <= high:  # NaN fails too
        raise CraneInputError(f"{name} must be a finite number {bounds}, got {number!r} {unit}")
    return number


def check_choice(name, value, allowed):
    """Return ``value`` if it is one of ``allowed``, else raise a CraneInputError listing them.

    Parameters
    ----------
    name : str
        Name shown to the user, e.g. ``"case"`` or ``"method"``.
    value : object
        The choice made, e.g. ``"lifting"``.
    allowed : sequence of str
        The valid choices, in the order the message lists them.
    """
    if value not in allowed:
        raise CraneInputError(f"unknown {name} {value!r}; valid: {', '.join(allowed)}")
    return value


def check_array_in_range(name, value, unit, low, high):
    """``numpy.asarray(value, float)`` if every entry is finite and ``low <= entry <= high``, else raise.

    The array form of :func:`check_in_range`, for formulas that broadcast (a speed or a
    deflection given as one number or as an array).

    Parameters
    ----------
    name : str
        Name shown to the user, e.g. ``"hoisting speed"``.
    value : float or array_like
        Value(s) to check [unit].
    unit : str
        Unit of ``value``, ``low`` and ``high``, e.g. ``"m/s"``.
    low, high : float
        Smallest and largest value allowed [unit]; ``high`` may be ``math.inf``
        (the message then reads ``>= low``).
    """
    import numpy as np

    bound = f">= {low:g}" if high == float("inf") else f"between {low:g} and {high:g}"
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {value!r}") from None
    bad = ~np.isfinite(array) | (array < low) | (array > high)
    if bad.any():
        first = float(array[bad].flat[0])
        raise CraneInputError(f"{name} must be a finite number {bound} {unit}, got {first!r} {unit}")
    return array
