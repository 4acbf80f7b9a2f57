"""Unit conversion between Table 1's printed units, SI and the screen.

SI inside, engineering units on screen: lengths in mm, forces in kN, time in s.
"""

#: Factor that converts a value in the given unit to SI.
TO_SI = {
    "kg": 1.0,
    "m": 1.0,
    "mm": 1e-3,
    "cm": 1e-2,
    "s": 1.0,
    "m/s": 1.0,
    "m/s2": 1.0,
    "m/s^2": 1.0,
    "N": 1.0,
    "kN": 1e3,
    "N/m": 1.0,
    "kN/cm": 1e5,  # 1 kN/cm = 1000 N / 0.01 m
    "kN/m": 1e3,
    "N*s/m": 1.0,
    "Ns/m": 1.0,
    "kNs/cm": 1e5,
    "kN*s/cm": 1e5,
    "Pa": 1.0,
    "MPa": 1e6,
    "GPa": 1e9,
    "-": 1.0,
}

#: SI unit of each unit, used to show both side by side.
SI_UNIT = {
    "kg": "kg", "m": "m", "mm": "m", "cm": "m", "s": "s", "m/s": "m/s",
    "m/s2": "m/s^2", "m/s^2": "m/s^2", "N": "N", "kN": "N", "N/m": "N/m",
    "kN/cm": "N/m", "kN/m": "N/m", "N*s/m": "N s/m", "Ns/m": "N s/m",
    "kNs/cm": "N s/m", "kN*s/cm": "N s/m", "Pa": "Pa", "MPa": "Pa", "GPa": "Pa",
    "-": "-",
}

MM = 1e3   #: m -> mm on screen
KN = 1e-3  #: N -> kN on screen
MPA = 1e-6  #: Pa -> MPa on screen


def to_si(value, unit):
    """Convert ``value`` given in ``unit`` to SI; unknown units raise KeyError."""
    return float(value) * TO_SI[unit]
