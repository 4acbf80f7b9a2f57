"""The schematics of Figs. 1-4 and the model animation."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from crane.figures import schematics as S
from crane.notebook.animation import animation_player
from crane.params.errors import CraneInputError
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import solve



@pytest.fixture(scope="module")
def p():
    return CraneParameters.from_table1()


@pytest.fixture(scope="module")
def lifting(p):
    return solve(p, "lifting", t_end=1.0)


@pytest.fixture(scope="module")
def braking(p):
    return solve(p, "braking", t_end=7.0)


@pytest.mark.parametrize("draw", [S.draw_bridge_crane, S.draw_lifting_model, S.draw_lowering_model,
                                  S.draw_vertical_plan])
def test_each_schematic_draws_on_the_given_axes_and_returns_its_artists(draw):
    fig, ax = plt.subplots()
    made = draw(ax)
    assert len(made) > 10
    assert all(a.axes is ax for a in made)
    assert not ax.axison                       # a schematic hides its axes
    fig.canvas.draw()


def test_values_with_units_appear_when_parameters_are_given(p):
    fig, ax = plt.subplots()
    texts = [a.get_text() for a in S.draw_lifting_model(ax, p) if hasattr(a, "get_text")]
    assert "75 kg" in texts and "4150 kg" in texts and "250 kg" in texts
    assert any("18.9 kN/cm" in t for t in texts) and any("0.0375 kNs/cm" in t for t in texts)
    fig, ax = plt.subplots()
    texts = [a.get_text() for a in S.draw_lowering_model(ax, p) if hasattr(a, "get_text")]
    assert "2980 kg" in texts and any("v_{diz}" in t for t in texts) and "$F_k$" in texts
    fig, ax = plt.subplots()
    texts = [a.get_text() for a in S.draw_vertical_plan(ax, p) if hasattr(a, "get_text")]
    assert "$H$ = 2 m" in texts and "$l$ = 1.5 m" in texts
    assert any("(18)" in t for t in texts) and any("(19)" in t for t in texts)


def test_unknown_case_is_refused():
    fig, ax = plt.subplots()
    with pytest.raises(CraneInputError, match="lifting, braking"):
        S.ThreeMassDrawing(ax, "hoisting")


@pytest.mark.parametrize("y0, y1", [(0.0, 1.0), (2.0, 0.5), (0.0, 0.1)])
def test_zigzag_ends_where_asked_and_stays_within_its_width(y0, y1):
    xs, ys = S.zigzag(1.0, y0, y1, coils=4, width=0.2)
    assert (xs[0], ys[0]) == (1.0, y0) and (xs[-1], ys[-1]) == (1.0, y1)
    assert np.all(np.abs(xs - 1.0) <= 0.1 + 1e-12)
    assert np.all(np.diff(ys) * np.sign(y1 - y0) >= 0)     # monotone along the spring


def test_dashpot_keeps_its_cylinder_while_the_piston_slides():
    fig, ax = plt.subplots()
    d = S.Dashpot(ax, 0.0, 0.0, 1.0)
    body0 = np.array(d.body.get_ydata(), dtype=float)
    d.update(0.0, 1.2)
    body1 = np.array(d.body.get_ydata(), dtype=float)
    np.testing.assert_allclose(body1, body0, equal_nan=True)      # cylinder fixed to the y0 end
    plate = d.piston.get_ydata()[0]
    assert plate == pytest.approx(1.2 - d.rod)


def _spring_length(spring):
    y = np.asarray(spring.line.get_ydata())
    return y[-1] - y[0]


@pytest.mark.parametrize("case", ["lifting", "braking"])
def test_animation_positions_follow_the_papers_kinematics(case, lifting, braking):
    result = lifting if case == "lifting" else braking
    anim = S.ModelAnimation(result, scale=150.0, rope_scale=1500.0, travel_scale=1.0)
    ref = S.ModelAnimation(result, scale=150.0, rope_scale=1500.0, travel_scale=1.0)
    ref.drawing.place(0.0, 0.0, 0.0)            # all coordinates zero: the reference
    up = 1.0 if case == "lifting" else -1.0
    for i in (0, anim.n_frames // 3, anim.n_frames - 1):
        anim.frame(i)
        q1, q2, q3 = result.x[:3, anim.indices[i]]
        d = anim.drawing
        # absolute displacements (up positive), docs/model-notes.md / eq. (12) / eq. (27)
        assert d.m1.bottom - ref.drawing.m1.bottom == pytest.approx(-150.0 * q1)
        assert d.m3.bottom - ref.drawing.m3.bottom == pytest.approx(up * q3 - 150.0 * q1)
        assert d.m2.bottom - ref.drawing.m2.bottom == pytest.approx(-150.0 * q1 - 1500.0 * q2 + up * q3)
        # the springs' lengths change by the elastic coordinates alone
        assert _spring_length(d.c1) - _spring_length(ref.drawing.c1) == pytest.approx(-150.0 * q1)
        assert _spring_length(d.c_ue) - _spring_length(ref.drawing.c_ue) == pytest.approx(-1500.0 * q2)
        assert anim.time_text.get_text() == f"$t$ = {result.t[anim.indices[i]]:.3f} s"


def test_rope_loaded_extension_keeps_the_mechanism_off_the_girder(p):
    result = solve(p, "lifting", variant="rope-loaded", t_end=0.5)
    anim = S.ModelAnimation(result, scale=150.0, travel_scale=1.0)
    i = anim.n_frames // 2
    _, _, shift3, cross = anim.shifts(anim.indices[i])
    q1, q2, q3 = result.x[:3, anim.indices[i]]
    assert shift3 == pytest.approx(q3)
    anim.frame(i)
    ref = S.ModelAnimation(result, scale=150.0, travel_scale=1.0)
    ref.drawing.place(0.0, 0.0, 0.0)
    assert _spring_length(anim.drawing.c_ue) - _spring_length(ref.drawing.c_ue) == pytest.approx(-150.0 * q2)


def test_default_scales_and_frames(lifting):
    anim = S.ModelAnimation(lifting, t_max=0.5, frame_dt=0.01)
    assert anim.n_frames == 51
    assert anim.scale * np.max(np.abs(lifting.x[0, lifting.t <= 0.5])) == pytest.approx(0.45)
    assert anim.travel_scale * np.max(np.abs(lifting.x[2, lifting.t <= 0.5])) == pytest.approx(0.5)
    assert S.ModelAnimation(lifting).n_frames <= 241
    # the figure has room for the whole motion
    lo, hi = anim.ax.get_ylim()
    for i in range(anim.n_frames):
        anim.frame(i)
        assert anim.drawing.m2.bottom > lo and anim.drawing.m3.top < hi


def test_force_arrow_grows_with_the_drive_force(lifting, p):
    anim = S.ModelAnimation(lifting, frame_dt=0.01)

    def arrow_length():
        (_, y0), (_, y1) = anim.drawing.arrow_positions["F"]
        return y1 - y0

    anim.frame(0)                               # F_p = Q + F_din
    start = arrow_length()
    assert anim.drawing.arrow_labels["F"].get_text() == "$F_p$ = 3.45 kN"
    anim.frame(anim.n_frames - 1)               # t = 1 s: F_p = Q + F_din (1 − 1/T²)
    F_end = p.Q + p.F_din * (1 - 1 / p.T**2)
    assert arrow_length() == pytest.approx(start * F_end / (p.Q + p.F_din), rel=1e-6)


def test_bad_scales_are_refused(lifting):
    with pytest.raises(CraneInputError, match="scale"):
        S.ModelAnimation(lifting, scale=-1.0)
    with pytest.raises(CraneInputError, match="frame_dt"):
        S.ModelAnimation(lifting, frame_dt=0.0)


def test_funcanimation_and_player(lifting):
    from matplotlib.animation import FuncAnimation

    anim = S.ModelAnimation(lifting, frame_dt=0.02)
    movie = anim.animation(interval_ms=40)
    assert isinstance(movie, FuncAnimation)
    assert len(list(movie.new_frame_seq())) == anim.n_frames
    anim.fig.canvas.draw()                      # starts it (no "deleted without rendering" warning)
    widget = animation_player(anim)
    anim.slider.value = 7 * 0.02  # seconds
    assert anim.current == 7 and anim.play.value == 7
    assert anim.time_text.get_text() == f"$t$ = {lifting.t[anim.indices[7]]:.3f} s"
    assert anim.play.max == anim.n_frames - 1
    anim.play.value = 3             # Play moves the slider to its frame's time
    assert anim.slider.value == pytest.approx(lifting.t[anim.indices[3]]) and anim.current == 3
    assert widget.children
