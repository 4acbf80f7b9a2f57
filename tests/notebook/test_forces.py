"""What notebooks 03-05 compute (crane.analysis.forces, crane.analysis.damping, the sympy
helpers of crane.physics.derivation) and their explorers (crane.notebook.forces)."""
import json
import math

import numpy as np
import pytest
import sympy as sp

from crane.analysis import damping as ad
from crane.analysis import forces as af
from crane.notebook import forces as nf
from crane.physics import derivation
from crane.physics.decay import decrement_from_damping_ratio, free_decay
from crane.params.errors import CraneInputError
from crane.physics.formulas import damping_ratio, drive_force
from crane.physics.model import CraneModel, KINEMATICS, drum_stop_estimate
from crane.numerics.solvers import solve


def q3dot_at(result, t0):
    return float(np.interp(t0, result.t, result.x[5]))


# -- momentum balance -----------------------------------------------------------------
def test_drive_impulse(table1):
    assert af.drive_impulse(table1, 0.0) == 0.0
    assert af.drive_impulse(table1, table1.T) == pytest.approx(2 / 3 * table1.F_din * table1.T)
    t = np.linspace(0.0, table1.T, 2001)
    numeric = np.trapezoid(drive_force(t, table1.Q, table1.F_din, table1.T) - table1.Q, t)
    assert af.drive_impulse(table1, 5.0) == pytest.approx(numeric, rel=1e-6)


@pytest.mark.parametrize("variant", ["paper", "rope-loaded"])
def test_q3_momentum_is_the_impulse_of_the_excess_drive_force(table1, variant):
    r = solve(table1, "lifting", variant=variant, dt=1e-3)
    assert np.max(np.abs(af.q3_momentum(r) - af.drive_impulse(table1, r.t))) < 1e-9


def test_q3_momentum_while_braking(table1):
    r = solve(table1, "braking", dt=1e-3)
    slipping = r.t < r.summary.drum_stop_s
    p3 = af.q3_momentum(r)
    expected = p3[0] + (table1.m2 * table1.g - table1.F_k) * r.t
    assert np.max(np.abs(p3[slipping] - expected[slipping])) < 1e-9


def test_table1_drum_speed_at_T(table1):
    assert af.drum_speed_at_T(table1) == pytest.approx(0.2273, abs=1e-4)
    r = solve(table1, "lifting", dt=1e-3)
    assert q3dot_at(r, table1.T) == pytest.approx(af.drum_speed_at_T(table1), rel=5e-3)
    assert r.x[5, -1] == pytest.approx(af.drum_speed_at_T(table1), rel=1e-6)  # settled after T
    assert q3dot_at(r, table1.T) > 1.6 * table1.v_diz  # not the 0.14 m/s of Table 1


@pytest.mark.parametrize("T, v", [(0.5, 0.1), (1.5, 0.14), (3.0, 0.4)])
def test_drive_force_for_speed_reaches_v_at_T(table1, T, v):
    p = table1.varied(T=T, speed=v)
    F = af.drive_force_for_speed(p)
    r = solve(p.with_values(F_din=F), "lifting", t_end=T + 2.0, dt=1e-3)
    assert r.x[5, -1] == pytest.approx(v, rel=1e-5)          # once the start is over
    assert q3dot_at(r, T) == pytest.approx(v, rel=3e-2)      # at T itself, q̇1 and q̇2 add a little


def test_table1_forces_that_would_do_what_table1_says(table1):
    assert af.drive_force_for_speed(table1) == pytest.approx(616.0)
    assert af.brake_force_for_stop(table1) == pytest.approx(2904.7)
    assert af.drive_effective_mass(table1) == pytest.approx(10714.29, abs=0.01)
    assert af.brake_effective_mass(table1) == pytest.approx(553.57, abs=0.01)
    assert table1.m2 + table1.m3_braking == 3230.0


@pytest.mark.parametrize("t_k, v", [(0.5, 0.1), (1.0, 0.14), (3.0, 0.3)])
def test_brake_force_for_stop_stops_the_drum_at_t_k(table1, t_k, v):
    p = table1.varied(t_k=t_k, speed=v)
    r = solve(p.with_values(F_k=af.brake_force_for_stop(p)), "braking", t_end=t_k + 1.0, dt=1e-3)
    assert r.summary.drum_stop_s == pytest.approx(t_k, rel=2e-2)


@pytest.mark.parametrize("t_k, v", [(0.2, 0.02), (1.0, 0.14), (5.0, 0.5)])
def test_drum_stop_estimate_against_the_simulation(table1, t_k, v):
    p = table1.varied(t_k=t_k, speed=v)
    predicted = drum_stop_estimate(p)
    assert predicted == pytest.approx(t_k * (p.m2 + p.m3_braking) / af.brake_effective_mass(p))
    r = solve(p, "braking", t_end=1.2 * predicted + 1.0, dt=1e-3)
    assert r.summary.drum_stop_s == pytest.approx(predicted, abs=5e-3)


def test_table1_drum_stop(table1):
    assert drum_stop_estimate(table1) == pytest.approx(5.835, abs=1e-3)
    assert solve(table1, "braking").summary.drum_stop_s == pytest.approx(5.83, abs=0.01)
    assert drum_stop_estimate(table1.with_values(F_k=2000.0)) == math.inf  # F_k < m2 g: never stops


def test_value_at_interpolates():
    assert af.value_at([0.0, 1.0], [0.0, 2.0], 0.25) == 0.5


# -- damping ----------------------------------------------------------------------------
def test_with_girder_damping(table1):
    zeta = damping_ratio(table1.b1, table1.m1, table1.c1)
    assert ad.with_girder_damping(table1, zeta).b1 == pytest.approx(table1.b1)
    q = ad.with_girder_damping(table1, 0.1, m1=150.0)
    assert q.m1 == 150.0 and damping_ratio(q.b1, q.m1, q.c1) == pytest.approx(0.1)


@pytest.mark.parametrize("case", ["lifting", "braking"])
def test_psi_step_estimate_against_the_solver(table1, case):
    zetas = np.array([0.01, 0.1, 0.3, 0.5039526])
    psi = ad.psi_versus_girder_damping(table1, zetas, case=case)
    assert np.allclose(psi, ad.psi_step_estimate(table1, zetas, case=case), rtol=2e-3)
    assert np.all(np.diff(psi) < 0)  # more damping, smaller ψ


def test_realistic_girder_damping_raises_psi(table1):
    table = ad.psi_versus_girder_damping(table1, [0.5039526])[0]
    realistic = ad.psi_versus_girder_damping(table1, [0.1 / (2 * np.pi)])[0]  # δ ≈ 0.1
    assert table == pytest.approx(1.473, abs=1e-3)
    assert realistic == pytest.approx(1.79, abs=0.01)


@pytest.mark.parametrize("case, m3", [("lifting", 4150.0), ("braking", 2980.0)])
def test_rope_damping_table(table1, case, m3):
    df = ad.rope_damping_table(table1, [0.5, 1.5, 2.0], case=case)
    row = df[df.l_m == 1.5].iloc[0]
    m_r = 250.0 * m3 / (250.0 + m3)
    zeta = 0.15 * np.sqrt(250.0 / m_r)               # the rope mode's mass is m2 m3/(m2 + m3)
    assert row.m_r_kg == pytest.approx(m_r)
    assert row.zeta2 == pytest.approx(zeta)
    assert row.zeta2_fixed_support == pytest.approx(0.15)  # the load on a fixed support
    assert row.delta2_exact == pytest.approx(decrement_from_damping_ratio(zeta))
    assert row.delta2_eq4 == pytest.approx(2 * np.pi * zeta)
    assert df.zeta2.iloc[0] == pytest.approx(zeta * np.sqrt(3.0))  # ζ2 ∝ 1/√l


def test_rope_damping_table_matches_the_rope_mode_of_the_model(table1):
    for case, expected in (("lifting", 0.1545), ("braking", 0.1562)):
        for l in (0.5, 1.5):
            q = table1.varied(rope_length=l)
            m = CraneModel(q, case)
            M, B, K = m.mass_matrix, m.damping_matrix, m.stiffness_matrix
            A = np.block([[np.zeros((3, 3)), np.eye(3)],
                          [-np.linalg.solve(M, K), -np.linalg.solve(M, B)]])
            zetas = sorted(-e.real / abs(e) for e in np.linalg.eigvals(A) if e.imag > 0)
            girder = damping_ratio(q.b1, q.m1, q.c1)
            rope = [z for z in zetas if abs(z - girder) > 1e-9]
            assert len(rope) == 1
            row = ad.rope_damping_table(table1, [l], case=case).iloc[0]
            assert row.zeta2 == pytest.approx(rope[0], rel=1e-9)
        assert ad.rope_damping_table(table1, [1.5], case=case).zeta2[0] == pytest.approx(expected, abs=5e-5)
    with pytest.raises(CraneInputError, match="unknown case"):
        ad.rope_damping_table(table1, [1.5], case="liftoff")


# -- equations of motion -----------------------------------------------------------------
@pytest.mark.parametrize("case, variant", list(KINEMATICS))
def test_symbolic_mass_matrix(table1, case, variant):
    A, M = derivation.symbolic_mass_matrix(case, variant)
    assert sp.simplify(M - derivation.matrices(case, variant)[0]) == sp.zeros(3, 3)
    values = {derivation.m1: table1.m1, derivation.m2: table1.m2, derivation.m3: table1.m3(case)}
    numeric = np.array(M.subs(values), dtype=float)
    assert np.allclose(numeric, CraneModel(table1, case, variant).mass_matrix)


def test_latex_of_uses_dots():
    text = derivation.latex_of(derivation.girder_identity("lifting"), 0)
    assert r"\ddot{q}_{1}" in text and r"\dot{q}_{1}" in text and "Derivative" not in text
    assert text.endswith("= 0")


@pytest.mark.parametrize("case, t_end", [("lifting", 2.0), ("braking", 5.0)])
def test_girder_equation_check(table1, case, t_end):
    paper = af.girder_equation_check(table1, "paper", case, t_end=t_end)
    rope = af.girder_equation_check(table1, "rope-loaded", case, t_end=t_end)
    assert paper["max_diff"] < 1e-14 and paper["residual_F"] < 1e-6
    assert rope["max_diff"] > 1e-5 and rope["residual_S"] < 1e-6 and rope["residual_F"] > 10.0


# -- explorers ------------------------------------------------------------------------------
def test_damping_explorer(tmp_path, table1):
    ex = nf.DampingExplorer()
    assert ex.measurement.delta == pytest.approx(3.666, abs=1e-3)
    assert ex.b1_eq4 / table1.b1 == pytest.approx(1.158, abs=1e-3)
    assert ex.psi_lifting == pytest.approx(1.473, abs=1e-3)
    assert "+15.8 %" in ex.readout.value and "3.166" in ex.readout.value
    ex.set(zeta=0.02, m1=150.0)
    m1, c1, b1, zeta = ex.girder()
    x = free_decay(ex.t, 150.0, 2 * 0.02 * np.sqrt(c1 * 150.0), c1, table1.q1_static)
    assert np.allclose(ex.drawing.lines["decay"].get_ydata(), x * 1e3)
    assert ex.measurement.delta == pytest.approx(decrement_from_damping_ratio(0.02), rel=1e-5)
    assert abs(ex.b1_eq4 / b1 - 1) < 3e-4  # light damping: eq. (4) is fine
    assert len(ex.update_times_ms) == 2
    ex.export_bar.folder = str(tmp_path)
    written = ex.export_bar.export()
    assert sorted(p.suffix for p in written) == [".csv", ".pdf", ".png", ".svg"]
    assert all("zeta-0.02" in p.name and "m1-150kg" in p.name for p in written)  # m1 = 150 kg, not 1150
    csv = next(p for p in written if p.suffix == ".csv").read_text()
    assert "# zeta = 0.02 -\n" in csv and "# m1 = 150.0 kg\n" in csv
    for line in [l for l in csv.splitlines() if l.startswith("# ")][1:]:  # after the title
        name, value = line[2:].split(" = ")
        assert len(value.split(" ", 1)) == 2, f"a header line without its unit: {line}"


def test_girder_identity_explorer(table1):
    ex = nf.GirderIdentityExplorer()
    before = ex.drawing.lines["paper"].get_ydata().copy()
    rope_before = ex.drawing.lines["rope"].get_ydata().copy()
    ex.set(rope_length=0.5)
    assert np.allclose(ex.drawing.lines["paper"].get_ydata(), before, rtol=0, atol=1e-12)  # paper curve unchanged [mm]
    assert np.max(np.abs(ex.drawing.lines["rope"].get_ydata() - rope_before)) > 0.01  # mm
    r = solve(table1.varied(rope_length=0.5), "lifting", variant="rope-loaded", t_end=2.0, dt=5e-4)
    assert np.allclose(ex.drawing.lines["rope"].get_ydata(), r.x[0] * 1e3)
    assert np.max(ex.drawing.lines["diff_paper"].get_ydata()) < 1e-11
    _, values, params, frame = ex.describe()
    assert params["l"] == 0.5 and list(frame.columns)[0] == "q1_paper_m"


def test_forces_explorer(table1):
    ex = nf.ForcesExplorer()
    assert ex.values["v_T_momentum"] == pytest.approx(0.2273, abs=1e-4)
    assert ex.values["stop_simulated"] == pytest.approx(5.83, abs=0.01)
    ex.set(T=0.75, t_k=2.0, speed=0.3)
    p = table1.varied(T=0.75, t_k=2.0, speed=0.3)
    assert p.F_din == pytest.approx(0.3 / 0.75 * (250 + 10464.2857))
    t, F = ex.drawing.lines["F_p"].get_data()
    assert np.allclose(F, drive_force(t, p.Q, p.F_din, 0.75) * 1e-3)
    r = solve(p, "lifting", t_end=3.0, dt=1e-3)
    assert np.allclose(ex.drawing.lines["q3dot_lift"].get_ydata(), r.x[5])
    assert ex.values["v_T_simulated"] == pytest.approx(q3dot_at(r, 0.75))
    rb = solve(p, "braking", t_end=max(8.0, 1.15 * drum_stop_estimate(p)), dt=1e-3)
    assert ex.values["stop_simulated"] == pytest.approx(rb.summary.drum_stop_s)
    assert ex.drawing.lines["stop"].get_xdata()[0] == pytest.approx(rb.summary.drum_stop_s)
    case, values, params, frame = ex.describe()
    assert case == "forces" and values["T"] == (0.75, "s")
    assert json.dumps(params) and "lifting_q1_m" in frame.columns and "braking_q3_dot_m_s" in frame.columns


def test_drive_parabola_continued_falls_below_the_weight_after_T():
    """Eq. (5) continued: equal to the held force up to T, Q − 3 F_din at 2T, below Q after T."""
    from crane.analysis.forces import drive_parabola_continued
    from crane.params.errors import CraneInputError
    from crane.params.parameters import CraneParameters
    from crane.physics.formulas import drive_force
    p = CraneParameters.from_table1()
    t = np.linspace(0.0, p.T, 7)
    assert np.allclose(drive_parabola_continued(p, t), drive_force(t, p.Q, p.F_din, p.T), rtol=0, atol=1e-9)
    assert abs(drive_parabola_continued(p, 2 * p.T) - (p.Q - 3 * p.F_din)) < 1e-9
    assert np.all(drive_parabola_continued(p, np.linspace(1.01 * p.T, 3 * p.T, 20)) < p.Q)
    with pytest.raises(CraneInputError, match="t must be"):
        drive_parabola_continued(p, -1.0)
