"""Mass reduction (eq. 1), stiffness (eqs. 2-3) and the modes of the three-mass model."""

import json

import matplotlib.pyplot as plt
import numpy as np
import pytest

from crane.analysis import structure as X
from crane.figures.structure import draw_shape_factors
from crane.notebook import structure as NX
from crane.physics import formulas
from crane.analysis.modes import natural_frequencies
from crane.physics.model import CraneModel
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import solve



@pytest.fixture(scope="module")
def p():
    return CraneParameters.from_table1()


def test_shape_factors_are_the_squared_shape_integrals():
    xi, static, sine = X.shape_functions(2001)
    assert static[1000] == pytest.approx(1.0) and sine[1000] == pytest.approx(1.0)
    assert np.trapezoid(static**2, xi) == pytest.approx(17 / 35, rel=1e-5)
    assert np.trapezoid(sine**2, xi) == pytest.approx(0.5, rel=1e-5)
    fig, (a, b) = plt.subplots(1, 2)
    made = draw_shape_factors(a, b)
    labels = [t.get_text() for t in b.get_legend().get_texts()]
    assert any("0.4857" in s for s in labels) and any("0.5000" in s for s in labels)
    assert made and a.get_xlabel().endswith("[-]") and b.get_ylabel().startswith(r"$\varphi^2$")


def test_shape_mass_factor_of_any_shape():
    """Equal kinetic energy for a given shape: the static shape's 17/35, the sine's 1/2, a parabola's 8/15."""
    half = lambda xi: np.minimum(xi, 1 - xi)  # noqa: E731
    assert abs(X.shape_mass_factor(lambda xi: 3 * half(xi) - 4 * half(xi) ** 3) - 17 / 35) < 1e-9
    assert abs(X.shape_mass_factor(lambda xi: np.sin(np.pi * xi)) - 0.5) < 1e-9
    assert abs(X.shape_mass_factor(lambda xi: 1 - (2 * xi - 1) ** 2) - 8 / 15) < 1e-12
    from crane.params.errors import CraneInputError
    with pytest.raises(CraneInputError, match="1 at midspan"):
        X.shape_mass_factor(lambda xi: 2 * np.sin(np.pi * xi))
    with pytest.raises(CraneInputError, match="odd whole number"):
        X.shape_mass_factor(np.sin, n=100)


@pytest.mark.parametrize("case", ["lifting", "braking"])
@pytest.mark.parametrize("scale", [(1, 1, 1, 1), (3.0, 0.4, 2.0, 0.2), (0.1, 5.0, 0.3, 10.0)])
def test_closed_form_frequencies_match_the_eigenproblem(p, case, scale):
    sm1, sm2, sc1, scue = scale
    q = p.with_values(m1=p.m1 * sm1, m2=p.m2 * sm2, c1=p.c1 * sc1, c_ue=p.c_ue * scue)
    numeric = natural_frequencies(CraneModel(q, case)).frequencies_hz
    closed = X.paper_model_frequencies(q, case)
    np.testing.assert_allclose(sorted(closed.values()), numeric, rtol=1e-9, atol=1e-9)
    named = X.mode_frequencies(q, case)
    for name in X.MODE_NAMES:
        assert named[name][0] == pytest.approx(closed[name], rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("case, sign", [("lifting", 1.0), ("braking", -1.0)])
def test_mode_shapes_of_the_papers_model(p, case, sign):
    modes = X.mode_frequencies(p, case)
    _, girder = modes["girder"]
    np.testing.assert_allclose(girder, [1.0, 0.0, sign], atol=1e-9)   # q1 = ±q3, q2 = 0: m1 alone
    _, rope = modes["rope"]
    assert rope[0] == pytest.approx(0.0, abs=1e-9) and rope[1] == pytest.approx(1.0)
    _, rigid = modes["rigid"]
    np.testing.assert_allclose(rigid, [0.0, 0.0, 1.0], atol=1e-9)


def test_rope_length_moves_the_rope_mode_not_the_girder_mode(p):
    lengths = np.array([0.25, 0.5, 1.0, 1.5, 2.0])
    table = X.frequencies_vs_rope_length(p, lengths)
    assert np.all(table["rigid_Hz"] == 0.0)
    np.testing.assert_allclose(table["girder_Hz"], X.girder_frequency(p.c1, p.m1), rtol=1e-12)
    # c_ue = E_u A_u / l: f_rope ∝ 1/√l
    np.testing.assert_allclose(table["rope_Hz"] * np.sqrt(lengths), table["rope_Hz"].iloc[3] * np.sqrt(1.5),
                               rtol=1e-10)
    # in the rope-loaded extension the girder mode does depend on the rope
    ext = X.frequencies_vs_rope_length(p, lengths, variant="rope-loaded")
    assert np.ptp(ext["girder_Hz"]) > 1.0


def test_structure_parameters_reproduce_table1_and_scale(p):
    I = X.inferred_second_moment(p.c1)
    assert I == pytest.approx(p.c1 * 5.0**3 / (48 * 210e9))
    assert X.rope_modulus_table1(p) == pytest.approx(p.c_ue * 1.5 / (np.pi * 0.004**2 / 4))
    q = X.structure_parameters(p, 5.0, I, 4e-3, 1.5)
    assert q.c1 == pytest.approx(p.c1, rel=1e-12) and q.c_ue == pytest.approx(p.c_ue, rel=1e-12)
    assert q.b2 == pytest.approx(p.b2) and q.m1 == p.m1
    assert X.structure_parameters(p, 10.0, I, 4e-3, 1.5).c1 == pytest.approx(p.c1 / 8)
    wide = X.structure_parameters(p, 5.0, I, 8e-3, 0.75)
    assert wide.c_ue == pytest.approx(p.c_ue * 8) and wide.b2 == pytest.approx(p.b2 * 8)
    assert wide.f_st == pytest.approx(p.f_st / 8)


def _numbers(html):
    import re

    return [float(x) for x in re.findall(r"<b>([-0-9.]+)", html)]


def test_mass_explorer_heavier_trolley_lowers_the_frequency_by_the_root_of_the_mass_ratio(p):
    ex = NX.MassReductionExplorer()
    assert ex.values["m1"] == pytest.approx(p.m1, rel=1e-5)        # default reproduces Table 1
    f0, m1_0 = ex.drawing.marker.get_ydata()[0], 0.493 * ex.sliders["m_nk"].value
    ex.set(m_kol=225.0)
    m1 = m1_0 + 225.0
    assert ex.drawing.marker.get_xdata()[0] == pytest.approx(m1)
    assert ex.drawing.marker.get_ydata()[0] == pytest.approx(f0 * np.sqrt(m1_0 / m1), rel=1e-12)
    assert ex.drawing.marker.get_ydata()[0] == pytest.approx(np.sqrt(p.c1 / m1) / (2 * np.pi))
    # the plotted curve is the paper's model solved independently
    independent = solve(p.with_values(m1=m1), "lifting", t_end=0.5, dt=5e-4)
    np.testing.assert_allclose(ex.drawing.line.get_ydata(), independent.x[0] * 1e3, rtol=1e-10)
    shown = _numbers(ex.readout.value)
    assert shown[0] == pytest.approx(m1, abs=0.05) and shown[-1] == pytest.approx(independent.summary.psi_girder,
                                                                                 abs=5e-4)
    assert ex.update_times_ms


def test_mass_explorer_damping_rules(p):
    ex = NX.MassReductionExplorer()
    ex.set(m_kol=300.0)
    psi_b1 = ex.values["psi"]
    ex.set(damping="delta")            # eq. (4) with Table 1's δ: ζ stays that of Table 1
    zeta_ref = formulas.damping_ratio(p.b1, p.m1, p.c1)
    assert ex.values["zeta"] == pytest.approx(zeta_ref, rel=1e-4)
    assert ex.values["b1"] == pytest.approx(formulas.girder_damping(ex.values["m1"], p.c1,
                                                                    formulas.log_decrement(p.b1, p.m1, p.c1)))
    assert ex.values["psi"] < psi_b1   # lighter damping (b1 kept) overshoots more
    ex.set(factor=0.5)
    assert ex.values["m1"] == pytest.approx(0.5 * ex.sliders["m_nk"].value + 300.0)


def test_stiffness_explorer_physics(p):
    ex = NX.StiffnessExplorer()
    assert ex.values["c1"] == pytest.approx(p.c1, rel=1e-12)
    assert ex.values["c_ue"] == pytest.approx(p.c_ue, rel=1e-12)
    f_girder, f_rope = ex.values["f_girder"], ex.values["f_rope"]
    ex.set(L=10.0)                                     # doubling the span: c1 / 8
    assert ex.values["c1"] == pytest.approx(p.c1 / 8)
    assert ex.drawing.markers["girder"].get_ydata()[0] == pytest.approx(f_girder / np.sqrt(8))
    assert ex.values["f_rope"] == pytest.approx(f_rope)  # the rope mode ignores the girder
    ex.set(L=5.0, rope_length=1.0)
    f_st_1 = ex.values["f_st"]
    ex.set(rope_length=2.0)                            # longer rope: softer, f_st in proportion
    assert ex.values["c_ue"] == pytest.approx(p.c_ue * 1.5 / 2.0)
    assert ex.values["f_st"] == pytest.approx(2 * f_st_1)
    assert ex.values["f_girder"] == pytest.approx(f_girder, rel=1e-12)
    assert ex.values["f_rigid"] == 0.0
    heights = [b.get_height() for b in ex.drawing.bars["girder"]]
    np.testing.assert_allclose(heights, [1.0, 0.0, 1.0], atol=1e-9)
    ex.set(extension=True)
    assert ex.drawing.ext_lines["girder"].get_visible()
    assert "rope-loaded extension" in ex.readout.value


def test_stiffness_export_writes_figures_and_table(tmp_path, monkeypatch):
    monkeypatch.setenv("CRANE_EXPORT_DIR", str(tmp_path))
    ex = NX.StiffnessExplorer()
    ex.set(L=7.5)
    written = ex.export_bar.export()
    assert sorted(f.suffix for f in written) == [".csv", ".pdf", ".png", ".svg"]
    assert all("L-7.5m" in f.name for f in written)
    csv = next(f for f in written if f.suffix == ".csv").read_text()
    assert "# E_Pa = 210000000000.0" in csv and "rope_length_m,rigid_Hz,rope_Hz,girder_Hz" in csv
    from PIL import Image

    description = json.loads(Image.open(next(f for f in written if f.suffix == ".png")).text["Description"])
    assert description["L_m"] == 7.5 and description["c1"] == pytest.approx(ex.values["c1"])
