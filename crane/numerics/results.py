"""Results of a simulation: the time series as a DataFrame and a summary.

Columns (SI, unit in the name): ``q1_m``, ``q2_m``, ``q3_m``, ``q1_dot_m_s``,
``q2_dot_m_s``, ``q3_dot_m_s``, ``rope_force_N`` (S = c_ue (q2 + f_st) + b2 q̇2),
``girder_force_N`` (c1 q1, the force the girder spring carries),
``hoist_force_N`` (drive force F_p, or brake force F_k, or the brake's holding
force once the drum has stopped) and ``load_height_m``. Index: time ``t_s``.
"""
from dataclasses import dataclass, asdict
from functools import cached_property
import math

import numpy as np
from scipy.integrate import cumulative_simpson

from crane.numerics.exact import peak_in_step, state_at
from crane.params.units import KN, MM

COLUMNS = ("q1_m", "q2_m", "q3_m", "q1_dot_m_s", "q2_dot_m_s", "q3_dot_m_s")


def hermite_peak(t, y, ydot):
    """Largest value of a sampled curve, refined between samples.

    Uses the cubic Hermite interpolant through the samples and their slopes
    (fourth-order accurate), on the two intervals beside the largest sample.

    Parameters
    ----------
    t : ndarray
        Times [s].
    y, ydot : ndarray
        Values and their time derivatives.

    Returns
    -------
    (t_peak, y_peak) : tuple of float
    """
    k = int(np.argmax(y))
    best_t, best_y = float(t[k]), float(y[k])
    for i in (k - 1, k):
        if i < 0 or i + 1 >= len(t):
            continue
        h = t[i + 1] - t[i]
        if h <= 0:
            continue
        s = np.linspace(0.0, 1.0, 65)
        h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
        h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
        curve = h00 * y[i] + h10 * h * ydot[i] + h01 * y[i + 1] + h11 * h * ydot[i + 1]
        j = int(np.argmax(curve))
        if curve[j] > best_y:
            best_t, best_y = float(t[i] + s[j] * h), float(curve[j])
    return best_t, best_y


#: How a :class:`Summary` shows each field: quantity, screen unit, factor SI -> screen unit, format.
SUMMARY_DISPLAY = {
    "case": ("case", "", None, ""),
    "method": ("solver", "", None, ""),
    "variant": ("model variant", "", None, ""),
    "q1_static_m": ("static girder deflection q1st = m2 g/c1", "mm", MM, ".4f"),
    "q1_max_m": ("peak girder deflection q1,max", "mm", MM, ".4f"),
    "t_q1_max_s": ("time of the peak", "s", 1.0, ".4f"),
    "psi_girder": ("girder dynamic factor ψ = q1,max/q1st", "-", 1.0, ".4f"),
    "rope_force_max_N": ("peak rope force S_max", "kN", KN, ".4f"),
    "psi_rope": ("rope factor S_max/(m2 g)", "-", 1.0, ".4f"),
    "drum_stop_s": ("drum stops (braking)", "s", 1.0, ".3f"),
    "t_liftoff_s": ("load lifts off the ground (lift-off)", "s", 1.0, ".4f"),
    "load_height_min_m": ("lowest load height above the ground y2", "mm", MM, ".1f"),
    "holding_force_max_N": ("largest holding force of the stopped brake", "kN", KN, ".4f"),
    "girder": ("girder model", "", None, ""),
    "modes": ("modes of the beam N", "", None, ""),
    "trolley_a_over_L": ("trolley position a/L", "-", 1.0, ".3f"),
    "span_m": ("span L", "m", 1.0, ".3f"),
    "q_mid_static_m": ("static midspan deflection", "mm", MM, ".4f"),
    "q_mid_max_m": ("peak midspan deflection", "mm", MM, ".4f"),
    "psi_mid": ("midspan dynamic factor", "-", 1.0, ".4f"),
    "moment_static_N_m": ("static bending moment at the trolley P a b / L", "kN m", KN, ".4f"),
    "moment_max_N_m": ("peak bending moment at the trolley", "kN m", KN, ".4f"),
    "psi_moment": ("moment dynamic factor M_max / (P a b / L)", "-", 1.0, ".4f"),
    "frequencies_hz": ("natural frequencies (free drum)", "Hz", None, ""),
}

#: The fields a beam adds to the summary (:class:`crane.physics.beam.BeamGirder`); absent for the
#: paper's girder, whose summary keeps the three-mass fields only.
BEAM_FIELDS = ("girder", "modes", "trolley_a_over_L", "span_m", "q_mid_static_m", "q_mid_max_m", "psi_mid",
               "moment_static_N_m", "moment_max_N_m", "psi_moment", "frequencies_hz")


@dataclass(frozen=True)
class Summary:
    """What a lecturer reads off a run (SI).

    q1_static_m : static girder deflection q1st = m2 g / c1 [m]
    q1_max_m, t_q1_max_s : peak girder deflection [m] and its time [s]
    psi_girder : girder dynamic factor ψ = q1,max / q1st [-]
    rope_force_max_N : peak rope force [N]
    psi_rope : rope factor S_max / (m2 g) [-]
    drum_stop_s : time the drum stops [s] (braking; None if not within the run)
    t_liftoff_s : time the load lifts off the ground [s] (liftoff; None if not within the run)
    load_height_min_m : lowest height of the load above the ground y2 [m]
        (below 0: the run has the load go through the floor; H or l too small)
    holding_force_max_N : largest force the brake must hold once the drum has
        stopped [N] (None if it never stopped); above F_k the brake would slip

    On a beam (:class:`crane.physics.beam.BeamGirder`) q1 is the deflection under the trolley
    and q1st the N modes' own static deflection there; the summary adds (:data:`BEAM_FIELDS`)
    ``girder`` ("beam"), ``modes`` N, ``trolley_a_over_L``, ``span_m`` [m],
    ``q_mid_static_m``, ``q_mid_max_m`` [m] and ``psi_mid`` at midspan, ``moment_static_N_m``
    (the beam theory's P a b / L [N m]), ``moment_max_N_m`` [N m] and ``psi_moment`` (their
    ratio) under the trolley, and ``frequencies_hz`` (undamped, drum free) [Hz].
    """

    case: str
    method: str
    variant: str
    q1_static_m: float
    q1_max_m: float
    t_q1_max_s: float
    psi_girder: float
    rope_force_max_N: float
    psi_rope: float
    drum_stop_s: float | None
    t_liftoff_s: float | None = None
    load_height_min_m: float | None = None
    holding_force_max_N: float | None = None
    girder: str = "lumped"
    modes: int | None = None
    trolley_a_over_L: float | None = None
    span_m: float | None = None
    q_mid_static_m: float | None = None
    q_mid_max_m: float | None = None
    psi_mid: float | None = None
    moment_static_N_m: float | None = None
    moment_max_N_m: float | None = None
    psi_moment: float | None = None
    frequencies_hz: list | None = None

    def _shown(self):
        """The field names of this summary: the three-mass fields, and a beam's where it is one."""
        names = list(self.__dataclass_fields__)
        return names if self.girder != "lumped" else [n for n in names if n not in BEAM_FIELDS]

    def as_dict(self):
        full = asdict(self)
        return {name: full[name] for name in self._shown()}

    # -- display: a table in a notebook, aligned text in a terminal -------------
    def rows(self):
        """(quantity, value with its engineering unit, field name) for each field.

        Lengths in mm, forces in kN, times in s (:data:`SUMMARY_DISPLAY`); a
        field that does not apply to the run (None) shows as "–".
        """
        out = []
        for name in self._shown():
            quantity, unit, factor, fmt = SUMMARY_DISPLAY.get(name, (name, "", None, ""))
            value = getattr(self, name)
            if value is None:
                text = "–"
            elif name == "frequencies_hz":
                text = ", ".join(f"{f:.4g}" for f in value[:6]) + (" …" if len(value) > 6 else "") + " Hz"
            elif factor is None:
                text = str(value)
            else:
                text = f"{value * factor:{fmt}}" + ("" if unit == "-" else f" {unit}")
                if name == "load_height_min_m" and value < 0:
                    text += " (below the ground)"
            out.append((quantity, text, name))
        return out

    def __str__(self):
        rows = [("quantity", "value", "field"), *self.rows()]
        widths = [max(len(row[i]) for row in rows) for i in range(2)]
        lines = [f"{q:<{widths[0]}}  {v:>{widths[1]}}  {f}" for q, v, f in rows]
        return "\n".join(["Summary", *lines])

    def _repr_pretty_(self, printer, cycle):
        """IPython's text form: the aligned table of :meth:`__str__`."""
        printer.text("Summary(...)" if cycle else str(self))

    def _repr_html_(self):
        """A notebook's form: an HTML table of quantity, value, field name."""
        import html

        head = "<tr><th style='text-align:left'>quantity</th><th style='text-align:right'>value</th>" \
               "<th style='text-align:left'>field</th></tr>"
        body = "".join(
            f"<tr><td style='text-align:left'>{html.escape(q)}</td><td style='text-align:right'>"
            f"{html.escape(v)}</td><td style='text-align:left'><code>{html.escape(f)}</code></td></tr>"
            for q, v, f in self.rows())
        return (f"<table class='crane-summary'><caption>Summary</caption><thead>{head}</thead>"
                f"<tbody>{body}</tbody></table>")


class Result:
    """A solved scenario: arrays, a lazily built DataFrame and a summary.

    Attributes
    ----------
    model : CraneModel
    method : str
    t : ndarray, shape (n,)
        Output times [s].
    x : ndarray, shape (6, n)
        State [q1, q2, q3, q̇1, q̇2, q̇3] in SI.
    phase_index : ndarray of int, shape (n,)
        Which of ``model.phases()`` each sample belongs to.
    phase_starts : list of float
        Start time of each of ``model.phases()`` [s], NaN for a phase not reached.
    events : dict
        Event times [s], e.g. ``{"drum_stop": 5.83}``.
    """

    def __init__(self, model, method, t, x, phase_index, phase_starts, events, phases=None):
        self.model, self.method = model, method
        self.t, self.x = np.asarray(t), np.asarray(x)
        self.phase_index = np.asarray(phase_index)
        self.phase_starts = list(phase_starts)
        self.events = dict(events)
        self._phases = phases if phases is not None else model.phases()

    @property
    def params(self):
        return self.model.params

    @property
    def n(self):
        """Number of the model's coordinates (3 for the paper's girder, N + 2 for a beam of N modes)."""
        return self.x.shape[0] // 2

    @property
    def q(self):
        """The model's coordinates r [m], shape (n, k): (q1, q2, q3), or (η1..ηN, q2, q3) on a beam."""
        return self.x[: self.n]

    @property
    def qd(self):
        """Their velocities [m/s], shape (n, k)."""
        return self.x[self.n:]

    @cached_property
    def lumped(self):
        """(q1, q2, q3, q̇1, q̇2, q̇3) [m, m/s], shape (6, k): q1 the deflection at the suspension point."""
        T = self.model.transform
        return np.concatenate([T @ self.q, T @ self.qd])

    @cached_property
    def qdd(self):
        """Accelerations [m/s^2] from each sample's phase equations."""
        return _accelerations(self._phases, self.t, self.x, self.phase_index)

    @property
    def q1(self):
        """Girder deflection at the suspension point [m]."""
        return self.lumped[0]

    @cached_property
    def rope_force(self):
        """S [N]."""
        return self.model.rope_force(self.q, self.qd)

    @cached_property
    def girder_force(self):
        """c1 q1 [N] (:meth:`crane.physics.model.CraneModel.girder_force`)."""
        return self.model.girder_force(self.q)

    @cached_property
    def hoist_force(self):
        """F_p, F_k or the holding force [N]."""
        return self.model.hoist_force(self.q, self.qd, self.qdd)

    @cached_property
    def frame(self):
        """The time series as a pandas DataFrame indexed by ``t_s``."""
        import pandas as pd

        data = dict(zip(COLUMNS, self.lumped))
        data["rope_force_N"] = self.rope_force
        data["girder_force_N"] = self.girder_force
        data["hoist_force_N"] = self.hoist_force
        data["load_height_m"] = self.model.load_height(self.q)
        data["phase"] = [self._phases[k].name for k in self.phase_index]
        for name, row in self._girder_outputs().items():
            data[name] = row[: 2 * self.n] @ self.x
        return pd.DataFrame(data, index=pd.Index(self.t, name="t_s"))

    def _girder_outputs(self):
        """Rows (on y = (x, 1, t, t²)) of the girder's own outputs, e.g. ``q_mid_m``, ``moment_N_m``."""
        rows = getattr(self.model.girder, "output_rows", None)
        return {} if rows is None else rows(self.params, 2 * self.n + 3)

    @property
    def drum_stop_s(self):
        """When the drum stops [s] (braking), None when not within the run: the summary's
        ``drum_stop_s`` without its peaks (what an explorer asks for at every slider step)."""
        stop = self.events.get("drum_stop")
        return None if stop is None or not math.isfinite(stop) else float(stop)

    @cached_property
    def summary(self):
        """The :class:`Summary` of the run; peaks refined between samples."""
        p, n, model = self.params, self.n, self.model
        S = self.rope_force
        q1, q1d = self.lumped[0], self.lumped[3]
        # S is not a state; its slope is c_ue q̇2 + b2 q̈2
        S_dot = p.c_ue * self.qd[-2] + p.b2 * self.qdd[-2]
        q1_row = np.zeros(2 * n + 3)
        q1_row[:n] = model.transform[0]
        S_row = np.zeros(2 * n + 3)
        S_row[n - 2], S_row[2 * n - 2], S_row[2 * n] = p.c_ue, p.b2, p.c_ue * p.f_st
        t_peak, q1_max = self.peak(q1_row, q1, q1d)
        _, S_max = self.peak(S_row, S, S_dot)
        q1_static = model.q1_static
        extra = {}
        girder = model.girder
        if girder.name != "lumped":
            rows = self._girder_outputs()
            q_mid_max = self.peak(rows["q_mid_m"])[1]
            M_max = self.peak(rows["moment_N_m"])[1]
            statics = girder.static_outputs(p, p.m2 * p.g)
            extra = dict(girder=girder.name, modes=girder.modes, trolley_a_over_L=float(girder.a_over_L),
                         span_m=float(girder.span), q_mid_static_m=statics["q_mid_m"], q_mid_max_m=q_mid_max,
                         psi_mid=q_mid_max / statics["q_mid_m"], moment_static_N_m=statics["moment_exact_N_m"],
                         moment_max_N_m=M_max, psi_moment=M_max / statics["moment_exact_N_m"],
                         frequencies_hz=[float(f) for f in model.natural_frequencies_hz()])
        return Summary(
            case=model.case, method=self.method, variant=model.variant,
            q1_static_m=q1_static, q1_max_m=q1_max, t_q1_max_s=t_peak,
            psi_girder=q1_max / q1_static, rope_force_max_N=S_max,
            psi_rope=S_max / (p.m2 * p.g),
            drum_stop_s=self.drum_stop_s,
            t_liftoff_s=None if self.events.get("liftoff") is None else float(self.events["liftoff"]),
            load_height_min_m=float(np.min(model.load_height(self.q))),
            holding_force_max_N=self._holding_force_max(),
            **extra,
        )

    def peak(self, row, y=None, ydot=None):
        """(t, value) of the largest value of an output row·y, y = (x, 1, t, t²), over the run.

        The exact solver's peak is found on the solution itself; the others' by the cubic
        Hermite interpolant of the samples. ``y`` and ``ydot`` (the samples of the output and
        its slope) are computed from the row where not given (a row on the coordinates alone).
        """
        n = self.n
        if y is None:
            y = row[:2 * n] @ self.x + row[2 * n]
            ydot = row[:n] @ self.qd          # the row's coordinates' rates: a row on r alone
        if self.method == "exact":   # the peaks of the solution itself, between the samples
            return self._exact_peak(y, ydot, row)
        return hermite_peak(self.t, y, ydot)

    def _exact_peak(self, y, ydot, row):
        """(t, value) of the largest value of an output on the exact solution.

        Every sampled local maximum within 2|Δ²y| of the largest sample (near a maximum the
        true value exceeds a sample by at most ½|ÿ|h², and |Δ²y| ≈ |ÿ|h²) is a candidate;
        on the steps beside it where the slope changes sign the maximum is found on the
        solution (:func:`crane.numerics.exact.peak_in_step`), the phase switch inside a
        step included.
        """
        t, n = self.t, len(self.t)
        best = (float(t[int(np.argmax(y))]), float(np.max(y)))
        if n < 3:
            return best
        curvature = np.zeros(n)
        curvature[1:-1] = np.abs(y[2:] - 2 * y[1:-1] + y[:-2])
        curvature[0], curvature[-1] = curvature[1], curvature[-2]
        local = np.ones(n, dtype=bool)
        local[1:] &= y[1:] >= y[:-1]
        local[:-1] &= y[:-1] >= y[1:]
        candidates = np.flatnonzero(local & (y >= best[1] - 2.0 * curvature))
        steps = {i for k in candidates for i in (k - 1, k) if 0 <= i < n - 1 and ydot[i] > 0 >= ydot[i + 1]}
        for i in sorted(steps):
            for phase, t0, x0, width in self._pieces(i):
                found = peak_in_step(phase, t0, x0, width, row)
                if found[1] > best[1]:
                    best = found
        return best

    def _pieces(self, i):
        """The step [t_i, t_i+1] as (phase, t0, x0, width): one piece, or two across a phase switch."""
        pa, pb = int(self.phase_index[i]), int(self.phase_index[i + 1])
        t_a, t_b, x_a = float(self.t[i]), float(self.t[i + 1]), self.x[:, i]
        if pa == pb:
            return [(self._phases[pa], t_a, x_a, t_b - t_a)]
        t_s = float(self.phase_starts[pb])
        left = self._phases[pa]
        x_s = state_at(left, t_a, x_a, t_s - t_a)
        if left.event is not None and left.next_by_event == pb and left.event_name in self.events:
            x_s = left.on_event(x_s)
        return [(left, t_a, x_a, t_s - t_a), (self._phases[pb], t_s, x_s, t_b - t_s)]

    def _holding_force_max(self):
        """Largest holding force [N] while the brake holds the drum, or None."""
        names = [phase.name for phase in self._phases]
        if "held" not in names:
            return None
        held = self.phase_index == names.index("held")
        return float(self.hoist_force[held].max()) if held.any() else None

    def energy_balance(self):
        """Energy terms over time [J]; see :func:`energy_balance`."""
        return energy_balance(self)


def _accelerations(phases, t, x, index):
    """q̈ [m/s^2] of states x (2n, k) at times t in the phases ``index``: the last rows of A x + b(t)."""
    n = x.shape[0] // 2
    out = np.empty((n, len(t)))
    for k, phase in enumerate(phases):
        sel = index == k
        if sel.any():
            ts = t[sel]
            # only the rows of q̈ (the others are q̇, already in x)
            out[:, sel] = phase.A[n:] @ x[:, sel] + phase.forcing[n:] @ np.vstack([np.ones_like(ts), ts, ts * ts])
    return out


def energy_balance(result):
    """Energy balance of a solution [J]: work in = ΔE_k + ΔE_p + dissipated.

    The generalized force on q3 (F_p lifting, −F_k lowering; the brake's
    holding force does no work, q̇3 = 0) does the work
    W = ∫ Q3 q̇3 dt; the dissipation function (22) gives the rate
    b1 q̇1² + b2 q̇2². Integrals by the cumulative Simpson rule on the samples,
    phase by phase (Simpson does not cross a kink). For the exact solver the
    state at each phase switch between two samples (the drum stop, lift-off, T)
    is added to both phases' pieces, so that an event early in a step costs
    no accuracy.

    Returns
    -------
    pandas.DataFrame
        Indexed by time [s], columns ``kinetic_J``, ``potential_J`` (changes
        since t = 0), ``dissipated_J``, ``work_J`` and ``residual_J`` =
        work − (kinetic + potential + dissipated), which should be ~0.
    """
    import pandas as pd  # pandas only when a frame is asked for: `import crane` stays light

    model = result.model
    t, x, index, keep = _with_switch_states(result)
    q, qd = x[: result.n], x[result.n:]
    qdd = _accelerations(result._phases, t, x, index)
    kinetic, potential = model.energy(q, qd)
    power_in = model.sign * model.hoist_force(q, qd, qdd) * qd[-1]
    loss = model.dissipation_power(qd)
    work = _cumulative(power_in, t, index)[keep]
    dissipated = _cumulative(loss, t, index)[keep]
    kinetic, potential = kinetic[keep], potential[keep]
    frame = pd.DataFrame({
        "kinetic_J": kinetic - kinetic[0],
        "potential_J": potential - potential[0],
        "dissipated_J": dissipated,
        "work_J": work,
    }, index=pd.Index(result.t, name="t_s"))
    frame["residual_J"] = frame["work_J"] - frame[["kinetic_J", "potential_J", "dissipated_J"]].sum(axis=1)
    return frame


def _with_switch_states(result):
    """(t, x, phase index, positions of the samples): the samples, and for the exact solver
    the exact state at each phase switch between two samples, once for each side of it, with
    the states halfway to the samples on either side."""
    t, x, index = result.t, result.x, result.phase_index
    if result.method != "exact":
        return t, x, index, np.arange(len(t))
    extra_t, extra_x, extra_i, after = [], [], [], []
    for i in np.flatnonzero(np.diff(index)):
        pieces = result._pieces(int(i))
        (left, t_a, x_a, width), (right, t_s, x_s, rest) = pieces
        tiny = 1e-9 * (width + rest)
        if width <= tiny:        # the switch falls on sample i (T on the grid): the next phase starts there
            extra_t.append(t_a); extra_x.append(x_s); extra_i.append(index[i + 1]); after.append(i)
            continue
        # each side's end and middle: Simpson's rule then holds on the parts of the step too
        extra_t += [t_a + width / 2, t_s]
        extra_x += [state_at(left, t_a, x_a, width / 2), state_at(left, t_a, x_a, width)]
        extra_i += [index[i], index[i]]
        after += [i, i]
        if rest > tiny:
            extra_t += [t_s, t_s + rest / 2]
            extra_x += [x_s, state_at(right, t_s, x_s, rest / 2)]
            extra_i += [index[i + 1], index[i + 1]]
            after += [i, i]
    if not extra_t:
        return t, x, index, np.arange(len(t))
    at = np.searchsorted(np.arange(len(t)), np.array(after), side="right")
    t_all = np.insert(t, at, extra_t)
    x_all = np.insert(x, at, np.array(extra_x).T, axis=1)
    i_all = np.insert(index, at, extra_i)
    keep = np.arange(len(t)) + np.searchsorted(at, np.arange(len(t)), side="right")
    return t_all, x_all, i_all, keep


def _cumulative(rate, t, index):
    """∫ rate dt from 0, piecewise over phases (Simpson does not cross a kink).

    A piece that starts where the last one ended (the same time: a switch state) starts
    from there; otherwise it takes the last sample of the piece before as its start.
    """
    out = np.zeros_like(rate)
    offset = 0.0
    boundaries = np.flatnonzero(np.diff(index)) + 1
    edges = [0, *boundaries.tolist(), len(t)]
    for a, b in zip(edges[:-1], edges[1:]):
        joined = a > 0 and t[a] == t[a - 1]
        start = a if (a == 0 or joined) else a - 1
        seg_t, seg_r = t[start:b], rate[start:b]
        if len(seg_t) >= 3:
            part = cumulative_simpson(seg_r, x=seg_t, initial=0.0)
        elif len(seg_t) == 2:
            part = np.array([0.0, 0.5 * (seg_r[0] + seg_r[1]) * (seg_t[1] - seg_t[0])])
        else:
            part = np.zeros(len(seg_t))
        out[start:b] = offset + part
        offset = out[b - 1]
    return out
