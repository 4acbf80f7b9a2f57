"""The models and the three solvers: equilibrium, the girder identity,
energy, convergence, agreement between methods."""
import numpy as np
import pytest

from crane.numerics.results import energy_balance
from crane.params.errors import CraneInputError
from crane.physics.model import CraneModel, first_order
from crane.numerics.solvers import solve

CASES = ["lifting", "braking"]
VARIANTS = ["paper", "rope-loaded"]


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("variant", VARIANTS)
def test_mass_matrix_symmetric_positive_definite(table1, case, variant):
    M = CraneModel(table1, case, variant).mass_matrix
    assert np.allclose(M, M.T)
    assert np.all(np.linalg.eigvalsh(M) > 0)


def test_mass_matrices_are_those_of_eqs_23_and_27(table1):
    m1, m2 = 75.0, 250.0
    m3 = 4150.0
    assert CraneModel(table1, "lifting").mass_matrix.tolist() == [
        [m1 + m2 + m3, m2, -(m2 + m3)], [m2, m2, -m2], [-(m2 + m3), -m2, m2 + m3]]
    m3 = 2980.0
    assert CraneModel(table1, "braking").mass_matrix.tolist() == [
        [m1 + m2 + m3, m2, m2 + m3], [m2, m2, m2], [m2 + m3, m2, m2 + m3]]


def test_unknown_case_variant_method(table1):
    with pytest.raises(CraneInputError, match="unknown case 'hoisting'; valid: lifting, braking"):
        CraneModel(table1, "hoisting")
    with pytest.raises(CraneInputError, match="unknown variant 'x'; valid: paper, rope-loaded"):
        CraneModel(table1, "lifting", "x")
    with pytest.raises(CraneInputError, match="unknown method 'euler'; valid: exact, rk4, scipy"):
        solve(table1, method="euler")


@pytest.mark.parametrize("method", ["exact", "rk4", "scipy"])
@pytest.mark.parametrize("variant", VARIANTS)
def test_without_drive_force_nothing_moves(table1, method, variant):
    r = solve(table1.with_values(F_din=0.0), "lifting", variant=variant, method=method, t_end=1.0)
    # 1e-12 m: round-off over 1000 steps, a millionth of the static deflection
    assert np.abs(r.x[0] - table1.q1_static).max() < 1e-12
    assert np.abs(r.x[1:]).max() < 1e-12


@pytest.mark.parametrize("variant", VARIANTS)
def test_initial_state_is_equilibrium(table1, variant):
    for case in CASES:
        model = CraneModel(table1, case, variant)
        x0 = model.initial_state()
        qdd = (model.phases()[0].rhs(0.0, x0))[3:]
        if case == "lifting":  # drive force Q alone would hold it: remove F_din
            qdd = CraneModel(table1.with_values(F_din=0.0), case, variant).phases()[0].rhs(0.0, x0)[3:]
            assert np.abs(qdd).max() < 1e-12
        else:  # lowering at constant speed with F_k = m2 g: no acceleration
            p = table1.with_values(F_k=table1.Q)
            qdd = CraneModel(p, case, variant).phases()[0].rhs(0.0, x0)[3:]
            assert np.abs(qdd).max() < 1e-12


@pytest.mark.parametrize("case", CASES)
def test_girder_identity_holds_to_round_off(table1, case):
    """m1 q̈1 + b1 q̇1 + c1 q1 = F_p (lifting) / F_k (lowering), paper model."""
    p = table1
    r = solve(p, case, t_end=4.0)
    slipping = r.frame["phase"].isin(["start", "steady", "braking"]).to_numpy()
    F = r.hoist_force
    # the forcing as the model prescribes it, not as recovered from the solution
    if case == "lifting":
        F_law = np.where(r.t <= p.T, p.Q + p.F_din * (1 - (r.t / p.T) ** 2), p.Q)
    else:
        F_law = np.full_like(r.t, p.F_k)
    assert np.abs(F[slipping] - F_law[slipping]).max() < 1e-9 * p.Q
    residual = p.m1 * r.qdd[0] + p.b1 * r.x[3] + p.c1 * r.x[0] - F_law
    assert np.abs(residual[slipping]).max() < 1e-9 * p.Q
    # and the 1-DOF girder alone gives the same curve (independent method)
    from scipy.integrate import solve_ivp

    def girder(t, y):
        Fp = (p.Q + p.F_din * (1 - (t / p.T) ** 2) if t <= p.T else p.Q) if case == "lifting" else p.F_k
        return [y[1], (Fp - p.b1 * y[1] - p.c1 * y[0]) / p.m1]

    end = r.t[slipping][-1]
    sol = solve_ivp(girder, (0, end), [p.q1_static, 0.0], t_eval=r.t[slipping], rtol=1e-11, atol=1e-15,
                    method="DOP853", max_step=0.01)
    assert np.abs(sol.y[0] - r.x[0][slipping]).max() < 1e-9 * p.q1_static


@pytest.mark.parametrize("case", CASES)
def test_girder_curve_independent_of_rope_length_in_paper_model_only(table1, case):
    short = solve(table1.varied(rope_length=0.5), case, t_end=1.0)
    long = solve(table1.varied(rope_length=2.0), case, t_end=1.0)
    assert np.abs(short.x[0] - long.x[0]).max() < 1e-12 * table1.q1_static
    assert np.abs(short.rope_force - long.rope_force).max() > 1.0  # the rope does change
    short = solve(table1.varied(rope_length=0.5), case, variant="rope-loaded", t_end=1.0)
    long = solve(table1.varied(rope_length=2.0), case, variant="rope-loaded", t_end=1.0)
    assert np.abs(short.x[0] - long.x[0]).max() > 1e-3 * table1.q1_static


def test_rope_loaded_girder_carries_rope_tension(table1):
    r = solve(table1, "lifting", variant="rope-loaded", t_end=2.0)
    p = table1
    lhs = p.m1 * r.qdd[0] + p.b1 * r.x[3] + p.c1 * r.x[0]
    assert np.abs(lhs - r.rope_force).max() < 1e-9 * p.Q


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("variant", VARIANTS)
def test_energy_balance_closes(table1, case, variant):
    r = solve(table1, case, variant=variant, dt=5e-4)
    e = energy_balance(r)
    assert abs(e["work_J"]).max() > 100  # the drive or brake does real work
    assert abs(e["residual_J"]).max() < 1e-8 * abs(e["work_J"]).max()
    assert abs(e["residual_J"]).max() < max(1e-2 * e["dissipated_J"].iloc[-1], 1e-9 * abs(e["work_J"]).max())
    assert e["dissipated_J"].iloc[-1] > 0


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("variant", VARIANTS)
def test_scipy_agrees_with_exact(table1, case, variant):
    exact = solve(table1, case, variant=variant)
    ivp = solve(table1, case, variant=variant, method="scipy", rtol=1e-10, atol=1e-14)
    assert np.abs(exact.x[0] - ivp.x[0]).max() < 1e-7 * exact.summary.q1_max_m
    assert exact.summary.psi_girder == pytest.approx(ivp.summary.psi_girder, rel=1e-7)
    if case == "braking":
        assert exact.summary.drum_stop_s == pytest.approx(ivp.summary.drum_stop_s, abs=1e-6)


def test_rk4_is_fourth_order_against_exact(table1):
    errors = []
    steps = [4e-3, 2e-3, 1e-3, 5e-4]
    exact = solve(table1, "lifting", t_end=0.4, dt=steps[-1])
    for h in steps:
        rk = solve(table1, "lifting", method="rk4", t_end=0.4, dt=h)
        stride = int(round(h / steps[-1]))
        errors.append(np.abs(rk.x[0] - exact.x[0][::stride]).max())
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all((orders > 3.7) & (orders < 4.3)), orders


def test_rk4_keeps_order_through_the_drum_stop(table1):
    """The stop is located inside its step, so the held phase starts right."""
    exact = solve(table1, "braking", t_end=6.2, dt=1e-3)
    errors = []
    for h in (4e-3, 2e-3, 1e-3):
        rk = solve(table1, "braking", method="rk4", t_end=6.2, dt=h)
        assert rk.summary.drum_stop_s == pytest.approx(exact.summary.drum_stop_s, abs=1e-9)
        stride = int(round(h / 1e-3))
        after = exact.t[::stride] > exact.summary.drum_stop_s
        errors.append(np.abs(rk.x[0][after] - exact.x[0][::stride][after]).max())
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(orders > 3.5), orders


def test_drum_stops_then_brake_holds(table1):
    r = solve(table1, "braking")
    stop = r.summary.drum_stop_s
    # momentum estimate: (m2 + m3) v / (F_k − m2 g)
    assert stop == pytest.approx((250 + 2980) * 0.14 / (2530 - 2452.5), rel=1e-3)
    after = r.t > stop
    assert np.all(r.x[5][after] == 0.0) and np.ptp(r.x[2][after]) == 0.0
    assert np.all(r.x[5][~after][:-1] > 0)
    # after the stop the brake carries about the load's weight, less than F_k
    assert r.hoist_force[-1] == pytest.approx(table1.Q, rel=1e-3)


def test_no_drum_stop_within_a_short_run(table1):
    assert solve(table1, "braking", t_end=2.0).summary.drum_stop_s is None


def test_phase_boundary_off_the_grid(table1):
    p = table1.varied(T=1.2345)
    exact = solve(p, "lifting", t_end=1.5)
    rk = solve(p, "lifting", method="rk4", t_end=1.5, dt=5e-4)
    assert np.abs(exact.x[:, -1] - rk.x[:, -1]).max() < 1e-8


def test_summary_peak_refined_between_samples(table1):
    fine = solve(table1, "lifting", t_end=0.1, dt=1e-5).summary
    coarse = solve(table1, "lifting", t_end=0.1, dt=2e-3).summary
    assert coarse.q1_max_m == pytest.approx(fine.q1_max_m, rel=1e-5)
    assert coarse.t_q1_max_s == pytest.approx(fine.t_q1_max_s, abs=1e-4)


def test_frame_columns_and_index(table1):
    frame = solve(table1, "braking", t_end=1.0).frame
    assert frame.index.name == "t_s" and frame.index[-1] == pytest.approx(1.0)
    for col in ["q1_m", "q2_m", "q3_m", "q1_dot_m_s", "q2_dot_m_s", "q3_dot_m_s", "rope_force_N", "girder_force_N"]:
        assert col in frame
    assert frame["rope_force_N"].iloc[0] == pytest.approx(table1.Q)
    assert frame["girder_force_N"].iloc[0] == pytest.approx(table1.Q)


def test_bad_time_grid(table1):
    with pytest.raises(CraneInputError, match=r"dt \(output step\) must be a finite number > 0 s"):
        solve(table1, dt=0)
    with pytest.raises(CraneInputError, match=r"t_end \(end of the run\) must be a finite number between 1e-06 and 3600 s, got -1.0 s"):
        solve(table1, t_end=-1)


def test_a_held_coordinate_does_not_accelerate():
    """First-order form with q2 held (g = (0, 1)): q̈2 = 0 and q1 obeys its own 1-DOF equation."""
    M = np.array([[2.0, 1.0], [1.0, 3.0]])
    A, forcing = first_order(M, np.zeros((2, 2)), np.diag([4.0, 0.0]), np.array([[1.0], [5.0]]), [[0.0, 1.0]])
    assert np.abs(A[3]).max() < 1e-15 and abs(forcing[3, 0]) < 1e-15
    assert A[2, 0] == pytest.approx(-4.0 / 2.0) and forcing[2, 0] == pytest.approx(1.0 / 2.0)


def test_brake_holds_table1_with_little_margin(table1):
    """Once held, the brake must carry the load's ring-down; a friction brake of
    capacity F_k holds only while that force stays below F_k."""
    s = solve(table1, "braking").summary
    assert s.holding_force_max_N is not None
    assert table1.Q < s.holding_force_max_N < table1.F_k  # Table 1: 2528.2 N against 2530 N
    assert solve(table1, "lifting").summary.holding_force_max_N is None


def test_lowest_load_height_follows_eqs_18_19(table1):
    r = solve(table1, "braking")
    p = table1
    y2 = p.H - r.x[0] - (p.l + r.x[2]) - r.x[1] - p.f_st  # lowering pays the rope out
    assert r.summary.load_height_min_m == pytest.approx(y2.min())
    assert 0 < r.summary.load_height_min_m < p.H - p.l
    # a faster lowering goes further than the 2 m lifting height allows: reported, not hidden
    assert solve(p.varied(speed=0.3), "braking").summary.load_height_min_m < 0


def test_default_run_reaches_the_drum_stop(table1):
    p = table1.varied(t_k=2.0)
    r = solve(p, "braking")
    assert r.summary.drum_stop_s == pytest.approx(2 * 5.835, rel=2e-3)
    assert r.t[-1] > r.summary.drum_stop_s + 1.5


def test_output_times_are_the_solved_samples(table1):
    r = solve(table1, "braking", t_end=7.0, dt=1e-3)
    assert np.allclose(np.diff(r.t), 1e-3) and r.t[0] == 0.0 and r.t[-1] == pytest.approx(7.0)
    held = r.frame["phase"] == "held"
    assert r.t[held.to_numpy()][0] > r.summary.drum_stop_s
