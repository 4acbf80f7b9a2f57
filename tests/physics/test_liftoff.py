"""Lift-off from the ground (crane.physics.liftoff): physics, closed forms, solvers."""
import math

import numpy as np
import pytest
from scipy.linalg import expm

from crane.params.errors import CraneInputError
from crane.physics.liftoff import (
    LiftoffModel, liftoff_time_bound, liftoff_time_quasistatic, liftoff_time_speed_drive,
    liftoff_time_static, rope_factor_rigid_girder, speed_drive_ground_rope_force,
)
from crane.numerics.solvers import run_model, solve
from crane.numerics.exact import augmented

DRIVES = ("speed", "force")
METHODS = ("exact", "rk4", "scipy")


def lift(params, drive="speed", method="exact", **kw):
    return solve(params, "liftoff", method=method, liftoff={"drive": drive}, **kw)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("drive", DRIVES)
def test_load_rests_until_the_rope_carries_its_weight(table1, drive, method):
    r = lift(table1, drive, method)
    t_lo = r.summary.t_liftoff_s
    assert t_lo is not None and 0.0 < t_lo < 1.0
    f = r.frame
    before, after = f[f.index < t_lo], f[f.index > t_lo]
    weight = table1.m2 * table1.g
    assert len(before) > 10
    # on the ground: the load's height stays 0 (to round-off) and S < m2 g
    assert np.abs(before["load_height_m"]).max() < 1e-12
    assert (before["rope_force_N"] < weight).all()
    assert set(before["phase"]) <= {"ground", "ground start"}
    # the girder starts undeflected by the load, the rope just taut
    assert f["q1_m"].iloc[0] == 0.0
    assert f["rope_force_N"].iloc[0] == pytest.approx(table1.b2 * r.x[4, 0], abs=1e-9)
    # after lift-off the load rises, and the rope carries more than the weight
    assert after["load_height_m"].iloc[50] > 1e-4
    assert r.summary.rope_force_max_N > weight


@pytest.mark.parametrize("drive", DRIVES)
def test_rope_force_reaches_the_weight_at_the_event(table1, drive):
    """Propagating the last ground sample exactly to t_lo gives S = m2 g."""
    model = LiftoffModel(table1, drive)
    r = run_model(model)
    t_lo = r.events["liftoff"]
    k = int(np.searchsorted(r.t, t_lo)) - 1  # last sample on the ground
    ground = model.phases()[0]
    G = augmented(ground.A, ground.forcing)
    y = np.concatenate([r.x[:, k], [1.0, r.t[k], r.t[k] ** 2]])
    x = (expm(G * (t_lo - r.t[k])) @ y)[:6]
    assert model.rope_force(x[:3], x[3:]) == pytest.approx(table1.m2 * table1.g, rel=1e-12)
    assert r.phase_index[k] == 0 and r.phase_index[k + 1] == ground.next_by_event


def test_speed_drive_liftoff_time_is_the_closed_form(table1):
    """The exact solver's event equals the first root of the closed-form S(t) = m2 g."""
    for p in (table1, table1.with_values(b1=0.0, b2=0.0), table1.varied(speed=0.05, rope_length=0.8)):
        r = lift(p)
        assert r.events["liftoff"] == pytest.approx(liftoff_time_speed_drive(p), abs=1e-12)
        sampled = r.frame["rope_force_N"][r.frame.index < r.events["liftoff"]]
        closed = speed_drive_ground_rope_force(p, sampled.index.to_numpy())
        assert np.abs(sampled.to_numpy() - closed).max() < 1e-9 * p.m2 * p.g


def test_liftoff_time_is_the_static_stretch_reeled_in_weak_damping(table1):
    """t_lo ≈ m2 g (1/c_ue + 1/c1) / v for weak damping.

    Exactly (liftoff_time_speed_drive): t_lo − t_qs is bounded by the girder
    transient's envelope, and t_qs = t_st − b_eff/k. With 1 % of Table 1's
    damping the transient has hardly decayed, so the bound is about
    c_ue/(c1 ω) = 1.8 ms (5 % of t_st); a model without the girder in series
    (t = m2 g/(c_ue v) = 28.0 ms) or an event at the wrong force would fail it.
    """
    p = table1.with_values(b1=0.01 * table1.b1, b2=0.01 * table1.b2)
    t_lo = lift(p).events["liftoff"]
    t_st = liftoff_time_static(p)
    c = p.c1 + p.c_ue
    k = p.c1 * p.c_ue / c
    b_eff = (p.b2 * p.c1**2 + p.b1 * p.c_ue**2) / c**2
    tol = b_eff / k + liftoff_time_bound(p, t_lo)
    assert abs(t_lo - t_st) <= tol
    assert tol < 0.05 * t_st
    assert abs(p.m2 * p.g / (p.c_ue * p.v_diz) - t_st) > 3 * tol


def test_liftoff_time_undamped_solves_the_implicit_equation(table1):
    """Undamped: S = k v t + (c_ue² v/(c ω)) sin ωt, so |t_lo − t_st| <= c_ue/(c1 ω)."""
    p = table1.with_values(b1=0.0, b2=0.0)
    t_lo = lift(p).events["liftoff"]
    c = p.c1 + p.c_ue
    k, omega = p.c1 * p.c_ue / c, math.sqrt(c / p.m1)
    residual = k * p.v_diz * t_lo + p.c_ue**2 * p.v_diz / (c * omega) * math.sin(omega * t_lo) - p.m2 * p.g
    assert abs(residual) < 1e-9 * p.m2 * p.g
    assert abs(t_lo - liftoff_time_static(p)) <= p.c_ue / (p.c1 * omega)


def test_liftoff_time_with_table1_damping_within_the_transient_bound(table1):
    t_lo = lift(table1).events["liftoff"]
    t_qs = liftoff_time_quasistatic(table1)
    bound = liftoff_time_bound(table1, t_lo)
    assert abs(t_lo - t_qs) <= bound
    assert bound < 0.01 * t_qs  # Table 1's damping has almost killed the transient
    # the dashpots' lead b_eff/k is real: the static time alone is outside the bound
    assert liftoff_time_static(table1) - t_lo > 10 * bound


def test_rope_factor_tends_to_the_rigid_girder_closed_form(table1):
    """ψ_rope -> 1 + v sqrt(c_ue/m2)/g as c1 -> ∞, undamped speed drive.

    With a flexible girder in series, ψ − 1 ∝ sqrt(k), k = c1 c_ue/(c1 + c_ue),
    so the relative error of ψ − 1 is about c_ue/(2 c1): it must stay below
    c_ue/c1 and fall about tenfold per decade of c1.
    """
    base = table1.with_values(b1=0.0, b2=0.0)
    limit = rope_factor_rigid_girder(base)
    errors = []
    for c1 in (1e8, 1e9, 1e10):
        p = base.with_values(c1=c1)
        psi = lift(p, t_end=0.5, dt=5e-5).summary.psi_rope   # 8 samples a period of the stiffest girder
        err = abs(psi - limit) / (limit - 1.0)
        assert err <= p.c_ue / c1
        errors.append(err)
    assert errors[1] < 0.2 * errors[0] and errors[2] < 0.2 * errors[1]
    # the Table 1 girder is far from rigid: the closed form is then 5 % high
    assert lift(base).summary.psi_rope < limit - 0.05


@pytest.mark.parametrize("drive", DRIVES)
def test_exact_rk4_scipy_agree(table1, drive):
    """RK4 at h = 1 ms (ω_max h ≈ 0.18, well damped modes) and scipy at rtol 1e-8
    agree with the exact solution to 1e-6 relative (observed ~1e-8)."""
    ref = lift(table1, drive, "exact").summary
    for method in ("rk4", "scipy"):
        s = lift(table1, drive, method).summary
        assert s.t_liftoff_s == pytest.approx(ref.t_liftoff_s, rel=1e-6)
        assert s.psi_girder == pytest.approx(ref.psi_girder, rel=1e-6)
        assert s.psi_rope == pytest.approx(ref.psi_rope, rel=1e-6)
        assert s.q1_max_m == pytest.approx(ref.q1_max_m, rel=1e-6)


@pytest.mark.parametrize("drive", DRIVES)
def test_energy_balance(table1, drive):
    """Work of the drive = ΔE_k + ΔE_p + dissipated; the ground does no work (v2 = 0)."""
    eb = lift(table1, drive).energy_balance()
    assert np.abs(eb["residual_J"]).max() < 1e-6 * np.abs(eb["work_J"]).max()


@pytest.mark.parametrize("drive", DRIVES)
def test_girder_carries_the_rope_and_drum_equation(table1, drive):
    """m1 q̈1 + b1 q̇1 + c1 q1 = S on the ground and free; m3 q̈3 = F − S."""
    r = lift(table1, drive)
    p = table1
    q, qd, qdd, S = r.q, r.qd, r.qdd, r.rope_force
    assert np.abs(p.m1 * qdd[0] + p.b1 * qd[0] + p.c1 * q[0] - S).max() < 1e-9 * S.max()
    assert np.abs(p.m3_lifting * qdd[2] - (r.hoist_force - S)).max() < 1e-9 * S.max()
    ground = r.frame["phase"].str.startswith("ground").to_numpy()
    # on the ground the load does not accelerate; free, m2 a2 = m2 g − S
    a2 = qdd[0] + qdd[1] - qdd[2]
    assert np.abs(a2[ground]).max() < 1e-9
    assert np.abs(p.m2 * a2[~ground] - (p.m2 * p.g - S[~ground])).max() < 1e-9 * S.max()
    N = LiftoffModel(p, drive).ground_force(q, qd, r.frame["phase"])
    assert (N[ground] > 0).all() and (N[~ground] == 0).all()


def test_speed_drive_prescribes_the_drum(table1):
    r = lift(table1, "speed")
    assert np.abs(r.x[2] - table1.v_diz * r.t).max() < 1e-12
    assert np.abs(r.x[5] - table1.v_diz).max() < 1e-12
    # the drive supplies what the rope pulls: F = S
    assert np.abs(r.hoist_force - r.rope_force).max() < 1e-9


@pytest.mark.parametrize("T", [1.5, 0.02])
def test_force_drive_follows_eq5_across_liftoff(table1, T):
    """F_p = Q + F_din (1 − t²/T²) until T, Q after, whichever comes first, T or lift-off."""
    p = table1.with_values(T=T)
    r = lift(p, "force")
    t_lo = r.events["liftoff"]
    assert (t_lo < T) == (T == 1.5)
    expected = np.where(r.t <= T, p.Q + p.F_din * (1 - r.t**2 / T**2), p.Q)
    assert np.abs(r.hoist_force - expected).max() < 1e-9 * p.Q
    names = list(dict.fromkeys(r.frame["phase"]))
    assert names == (["ground start", "free start", "free"] if T == 1.5 else ["ground start", "ground", "free"])
    # the other solvers find the same lift-off
    for method in ("rk4", "scipy"):
        assert lift(p, "force", method).events["liftoff"] == pytest.approx(t_lo, rel=1e-6)


def test_table1_numbers(table1):
    speed, force = lift(table1, "speed").summary, lift(table1, "force").summary
    assert speed.case == "liftoff" and speed.variant == "rope-loaded"
    assert speed.t_liftoff_s == pytest.approx(0.031245, abs=1e-6)
    assert speed.psi_girder == pytest.approx(1.52579, abs=1e-5)
    assert speed.psi_rope == pytest.approx(1.50575, abs=1e-5)
    assert force.t_liftoff_s == pytest.approx(0.115961, abs=1e-6)
    assert force.psi_rope < speed.psi_rope  # the drive gathers speed gently


def test_bad_input(table1):
    with pytest.raises(CraneInputError, match="drive"):
        LiftoffModel(table1, "creep")
    # the rope's dashpot alone would carry the load at the velocity step
    with pytest.raises(CraneInputError, match=r"b2\*v_diz.*m/s"):
        LiftoffModel(table1.with_values(v_diz=0.7), "speed")
    LiftoffModel(table1.with_values(v_diz=0.7), "force")  # fine
