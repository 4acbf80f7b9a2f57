"""Property test: parameter sets and options drawn across and beyond the valid ranges.

For each draw, either the model gives a finite result on which the invariants of every valid set
hold, or a CraneInputError says what is wrong; never another exception, never a hang
(hypothesis' deadline). The invariants:

- equilibrium at t = 0: c1 q1(0) = m2 g and the rope at its static stretch, q2(0) = 0 (eqs. 24, 28);
- the girder identity of the paper's model while the drive or the slipping brake acts,
  m1 q̈1 + b1 q̇1 + c1 q1 = F_p or F_k (docs/model-notes.md, "A consequence worth teaching");
- ψ within its physical bounds: ψ >= 1 where the load hangs from the start (q1 starts at q1st) and,
  lifting on the paper's model,
  ψ <= 1 + 2 F_din/Q (the undamped response to a step of F_din, the largest the drive gives);
- the energy balance: work of the hoist force = ΔE_k + ΔE_p + dissipated, to the accuracy of
  Simpson's rule on the samples.
"""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings, strategies as st

from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError
from crane.params import parameters
from crane.params.parameters import RANGES, CraneParameters
from crane.physics.model import girder_identity_residual

TABLE1 = CraneParameters.from_table1()
#: Draws per run (derandomized: the same draws every run, so that CI is reproducible).
EXAMPLES = 300


FIELDS = [name for name in parameters.FIELDS if name != "g"]


def near(name):
    """Log-uniform over 1/10 .. 10 times Table 1's value (most inside RANGES)."""
    ref = getattr(TABLE1, name)
    return st.floats(-1.0, 1.0).map(lambda e: ref * 10.0 ** e)


def beyond(name):
    """Anywhere up to 1e4 beyond either end of the field's range, or zero, negative, NaN, inf."""
    ref = getattr(TABLE1, name)
    low, high = RANGES[name]
    low = low or ref * 1e-3
    anywhere = st.floats(math.log10(low) - 4.0, math.log10(high) + 4.0).map(lambda e: 10.0 ** e)
    return st.one_of(anywhere, anywhere, anywhere, st.sampled_from([0.0, -ref, math.nan, math.inf]))


plausible = st.fixed_dictionaries({name: near(name) for name in FIELDS})


@st.composite
def parameter_sets(draw):
    """A plausible set; in about half the draws one or two of its fields replaced by hostile values."""
    values = draw(plausible)
    for _ in range(draw(st.sampled_from([0, 0, 1, 2]))):
        name = draw(st.sampled_from(FIELDS))
        values[name] = draw(beyond(name))
    return values


options = st.fixed_dictionaries({
    "case": st.sampled_from(["lifting", "braking", "liftoff"]),
    "variant": st.sampled_from(["paper", "rope-loaded"]),
    "method": st.sampled_from(["exact", "exact", "rk4", "scipy"]),
    "dt": st.sampled_from([2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 2e-2]),
    "t_end": st.sampled_from([None, 0.5, 1.0, 2.0]),
})


def invariants(p, case, variant, r):
    s = r.summary
    values = np.array([s.q1_max_m, s.psi_girder, s.rope_force_max_N, s.psi_rope, s.t_q1_max_s])
    assert np.all(np.isfinite(values)) and np.all(np.isfinite(r.x))
    if case != "liftoff":          # q1 starts at q1st: ψ >= 1 (lift-off starts unloaded, at 0)
        assert s.psi_girder >= 1.0 - 1e-9
        assert r.x[0, 0] * p.c1 == pytest.approx(p.m2 * p.g, rel=1e-12)
        assert r.x[1, 0] == 0.0
    if variant == "paper" and case != "liftoff":
        acting = r.phase_index == 0   # the drive's start, or the brake while it slips
        force = r.hoist_force[acting]
        res = girder_identity_residual(r.model, r.t[acting], r.x[0, acting], r.x[3, acting],
                                       r.qdd[0, acting], force)
        assert np.abs(res).max() <= 1e-7 * max(np.abs(force).max(), p.m2 * p.g)
        if case == "lifting":
            assert s.psi_girder <= 1.0 + 2.0 * p.F_din / p.Q + 1e-9
    if r.method == "exact":
        energy_balance_holds(p, case, variant, r)


#: Most samples a re-solve for the energy balance may take (keeps a draw under the deadline).
MOST_SAMPLES = 50_000


def energy_balance_holds(p, case, variant, r):
    """Work = ΔE_k + ΔE_p + dissipated, to the accuracy of Simpson's rule on the samples.

    Simpson errs by about (|λ| dt)⁴/180 of the energy of a mode with eigenvalue λ. The exact
    solver is exact at any step, but a draw such as m1 = 1 kg with b1 = 12 kN s/m has an
    overdamped girder pole at b1/m1 = 12 000 1/s, which a 0.5 ms step does not resolve: the
    quadrature of the check, not the solution, would then be wrong. Such a draw is solved again,
    exactly, at a step that resolves its fastest eigenvalue (|λ| dt = 0.5), and checked there.
    """
    lams = np.concatenate([np.linalg.eigvals(phase.A) for phase in r._phases])
    fastest = float(np.abs(lams).max())
    dt = float(r.t[1] - r.t[0])
    if fastest * dt > 0.5:
        fine = 0.5 / fastest
        if r.t[-1] / fine > MOST_SAMPLES:
            event("energy balance: fastest eigenvalue too fast to resolve within the deadline")
            return
        extra = {"liftoff": {"drive": "speed"}} if case == "liftoff" else {}
        r = solve(p, case, variant=variant, method="exact", dt=fine, t_end=float(r.t[-1]), **extra)
        event("energy balance: re-solved at a step that resolves the fastest eigenvalue")
    e = r.energy_balance()
    scale = max(e[["kinetic_J", "potential_J", "dissipated_J", "work_J"]].abs().to_numpy().max(), 1e-300)
    # (|λ| dt)⁴/180 = 3.5e-4 at |λ| dt = 0.5; 8 samples a period (ω dt = 0.79) gives 2e-3
    assert np.abs(e["residual_J"].to_numpy()).max() <= 3e-3 * scale


@settings(max_examples=EXAMPLES, deadline=20_000, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(values=parameter_sets(), how=options)
def test_a_result_is_finite_and_physical_or_an_input_error(values, how):
    try:
        p = CraneParameters(**values, g=9.81)
        if how["case"] == "liftoff" and how["variant"] == "paper":
            how = {**how, "variant": "rope-loaded"}
        extra = {"liftoff": {"drive": "speed"}} if how["case"] == "liftoff" else {}
        r = solve(p, how["case"], variant=how["variant"], method=how["method"], dt=how["dt"],
                  t_end=how["t_end"], **extra)
    except CraneInputError as exc:
        assert str(exc) and "\n" not in str(exc)
        kind = str(exc).split(" must ")[0] if " must " in str(exc) else str(exc).split(":")[0]
        event(f"CraneInputError: {kind[:40]}")
        return
    event("a result")
    invariants(p, how["case"], how["variant"], r)
