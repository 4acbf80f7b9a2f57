"""The workbook's one slider registry: every slider's name, label, unit, range, step and format.

:data:`SLIDER_REGISTRY` holds each slider once: the five of the slider rules
(:data:`VARIED_SLIDERS`: :meth:`crane.params.parameters.CraneParameters.varied` and the sweeps),
the braking explorer's lifting height H (it places the ground under the load), the RK4 step, and
the sliders of single explorers (notebooks 01-03, 08, 09). The analysis layer takes its slider
tables from here (:data:`crane.params.parameters.SLIDERS`,
:data:`crane.analysis.motion.GROUND_SLIDERS`), and the notebook layer turns an entry into an
ipywidget (:func:`crane.notebook.widgets.make_slider`). Every range is made for Table 1's crane;
:meth:`Slider.around` is the one rule by which a slider follows another crane.
"""
from dataclasses import dataclass, replace
import math

@dataclass(frozen=True)
class Slider:
    """One slider of the workbook: the field it sets, its label, unit, range, step and format.

    Attributes
    ----------
    field : str or None
        The parameter it sets (a field of :class:`crane.params.parameters.CraneParameters` or of
        a beam girder), or None for a slider of one explorer (a damping ratio, the RK4 step).
    label : str
        What the slider is, with its symbol, e.g. ``"rope length l"``.
    unit : str
        The unit the slider shows and its range is in (SI unless ``to_si`` says otherwise).
    min, max, step : float
        Range and step [unit]. For the five sliders of the slider rules, a range in which every
        combination of them gives a valid parameter set (the notebooks' sliders and the sweeps'
        default grids use it).
    fmt : str
        Format of the value on screen, e.g. ``".2f"``.
    to_si : float
        Factor from the slider's unit to SI (1e-3 for ms or mm, 1e-8 for cm^4).
    """

    field: str | None
    label: str
    unit: str
    min: float
    max: float
    step: float
    fmt: str = ".2f"
    to_si: float = 1.0

    def around(self, value, reference, low=-math.inf, high=math.inf):
        """This slider for a crane whose value is ``value``; the slider was made for ``reference``.

        The one rule by which the workbook's sliders follow a crane (:func:`crane.params.parameters.crane_sliders`): the
        range is scaled by ``value/reference`` (Table 1's load slider 25-1000 kg around 250 kg
        becomes 2-80 t around a 20 t load), the step likewise and rounded to 1, 2, 2.5 or 5
        × 10^k (:func:`nice_step`), the ends moved inward onto the grid value ± k·step, so that
        the slider starts exactly at ``value`` (a browser puts a slider on min + k·step), and
        kept within [low, high] (:data:`crane.params.parameters.RANGES`). With ``value == reference`` the slider
        returns unchanged.

        Examples
        --------
        >>> from crane.params.parameters import RANGES
        >>> s = SLIDER_REGISTRY["load"].around(20000.0, 250.0, *RANGES["m2"])
        >>> s.min, s.max, s.step
        (2000.0, 80000.0, 2000.0)
        >>> SLIDER_REGISTRY["load"].around(250.0, 250.0) == SLIDER_REGISTRY["load"]
        True
        """
        value, reference = float(value), float(reference)
        if value == reference and low <= self.min and self.max <= high:
            return self
        scale = value / reference
        step = nice_step(self.step * scale)
        lowest, highest = max(self.min * scale, low), min(self.max * scale, high)
        below = math.floor((value - lowest) / step + 1e-9) if value > lowest else 0
        above = math.floor((highest - value) / step + 1e-9) if highest > value else 0
        decimals = max(_decimals(self.fmt), _places(step), _places(value))
        return replace(self, min=_round(value - below * step), max=_round(value + above * step), step=step,
                       fmt=f".{decimals}f")


def nice_step(step):
    """``step`` rounded to the nearest (on a log scale) of 1, 2, 2.5, 5 × 10^k.

    >>> nice_step(25.0), nice_step(0.07), nice_step(0.6)
    (25.0, 0.05, 0.5)
    """
    k = math.floor(math.log10(step))
    candidates = [m * 10.0 ** e for e in (k - 1, k, k + 1) for m in (1.0, 2.0, 2.5, 5.0)]
    return _round(min(candidates, key=lambda c: abs(math.log(c / step))))


def _round(x):
    """``x`` to 12 significant digits (the grid's sums without their last-bit noise)."""
    return float(f"{x:.12g}")


def _places(x, most=4):
    """Decimals that show ``x`` as it is (at most ``most``)."""
    for places in range(most + 1):
        if abs(round(x, places) - x) <= 1e-9 * max(1.0, abs(x)):
            return places
    return most


def _decimals(fmt):
    """The decimals of a format such as ``.2f``."""
    return int(fmt.strip(".f") or 0)


#: The names of the five sliders of the slider rules (docs/model-notes.md, "Slider propagation").
VARIED_SLIDERS = ("T", "t_k", "rope_length", "load", "speed")

#: Every slider of the workbook, by name (Table 1's crane).
SLIDER_REGISTRY = {
    # the slider rules, CraneParameters.varied(): ranges valid for every combination
    "T": Slider("T", "acceleration time T", "s", 0.1, 5.0, 0.05),
    "t_k": Slider("t_k", "braking time t_k", "s", 0.2, 5.0, 0.05),
    "rope_length": Slider("l", "rope length l", "m", 0.25, 2.0, 0.05),
    "load": Slider("m2", "load m2", "kg", 25.0, 1000.0, 25.0, fmt=".0f"),
    "speed": Slider("v_diz", "hoisting speed v", "m/s", 0.02, 0.5, 0.01),
    # the lifting height H of the braking explorer (07): from the longest rope (the load then hangs at
    # the floor) to above the lowest point of the slowest braking run of the other sliders. Not a
    # slider of varied(): H only places the ground under the load.
    "H": Slider("H", "lifting height H", "m", 2.0, 15.0, 0.1, fmt=".1f"),
    # the RK4 explorer's step (06), shown in ms
    "dt": Slider(None, "RK4 step h", "ms", 0.1, 20.0, 0.1, fmt=".1f", to_si=1e-3),
    # notebook 01: the reduced mass of eq. (1), the girder's stiffness and the rope's
    "m_nk": Slider(None, "girder + cabin m_nk", "kg", 10.0, 2000.0, 0.01, fmt=".1f"),
    "m_kol": Slider(None, "trolley m_kol", "kg", 0.0, 1000.0, 1.0, fmt=".0f"),
    "L": Slider(None, "span L", "m", 2.5, 20.0, 0.25),
    "I": Slider(None, "area moment I", "cm^4", 250.0, 10000.0, 0.25, fmt=".0f", to_si=1e-8),
    "d": Slider(None, "rope diameter d", "mm", 2.0, 10.0, 0.25, to_si=1e-3),
    # notebook 03: the girder's damping
    "zeta": Slider(None, "girder damping ratio ζ", "-", 0.005, 0.70, 0.001, fmt=".3f"),
    "m1": Slider(None, "girder mass m1", "kg", 25.0, 300.0, 5.0, fmt=".0f"),
    # notebook 08: the hoisting speed over the codes' range, 0-1.5 m/s (the model needs v > 0)
    "speed_codes": Slider("v_diz", "hoisting speed v", "m/s", 0.02, 1.5, 0.01),
    # notebook 09: the beam girder, its span made for Table 1's assumed 5 m, and the trolley's place
    "span": Slider("span", "span L", "m", 2.5, 15.0, 0.25),
    "a_over_L": Slider(None, "trolley a/L", "-", 0.05, 0.5, 0.01),
}
