"""What the scene leaves out to be quick shows the same pixels (crane.figures.scene).

- a long curve as four points a pixel column keeps each column's first, lowest, highest and last
  point, so every sample lies within the column's stroke;
- an axis's tick marks and grid lines, one item a side, sit where Matplotlib puts each one;
- limits kept while a slider moves (:func:`crane.figures.plotting.keep_ylim`) hold the wanted range.
"""
import numpy as np
import pytest

from crane.figures.plotting import keep_ylim, live_figure
from crane.figures.scene import _columns, _simplified, figure_scene


def floats(item):
    return np.frombuffer(item["xy"], dtype="<f4").reshape(-1, 2)


def test_a_long_curve_keeps_every_columns_extremes_and_ends():
    """35,001 samples of a decaying oscillation over 600 px: four points a column, and in each
    column the samples' lowest and highest y and its first and last sample, exactly."""
    x = np.linspace(10.0, 610.0, 35001)
    y = 200 + 150 * np.exp(-(x - 10) / 200) * np.sin(x / 3.0)
    pts = np.column_stack([x, y])
    out = _columns(pts)
    assert out is not None and len(out) <= 4 * 601
    cols = np.floor(x)
    shown = out.reshape(-1, 4, 2)
    assert len(shown) == len(np.unique(cols))
    for k, c in enumerate(np.unique(cols)[::37]):  # every 37th column
        mine = pts[cols == c]
        part = shown[np.flatnonzero(np.unique(cols) == c)[0]]
        assert part[0].tolist() == mine[0].tolist() and part[3].tolist() == mine[-1].tolist()
        assert part[1, 1] == mine[:, 1].min() and part[2, 1] == mine[:, 1].max()
    assert np.array_equal(out[0], pts[0]) and np.array_equal(out[-1], pts[-1])
    assert out[:, 1].min() == y.min() and out[:, 1].max() == y.max()


def test_a_curve_that_turns_back_or_has_gaps_is_not_thinned_by_columns():
    x = np.linspace(0.0, 100.0, 5000)
    back = np.column_stack([np.r_[x, x[::-1]], np.r_[x, x]])  # x turns back: not a curve over x
    assert _columns(back) is None
    gap = np.column_stack([x, np.where(x > 50, np.nan, x)])
    assert _columns(gap) is None
    few = np.column_stack([np.linspace(0, 5000, 5000), np.zeros(5000)])  # one point a pixel or less
    assert _columns(few) is None
    # a dashed line is left to Matplotlib's simplification, which keeps the NaN gap
    assert np.isnan(_simplified(gap, columns=True)).any()


def test_tick_marks_and_grid_lines_sit_where_matplotlib_puts_each():
    """One markers item a side of an axis, one grid path broken by NaN, at the pixels of every
    tick's own lines."""
    fig, ax = live_figure(1, 1, figsize=(6, 4))
    ax.plot([0, 7], [0, 3])
    ax.grid(True)
    ax.set_xlim(0, 7)
    scene = figure_scene(fig)
    h = fig.bbox.height
    ticks = [t for t in ax.xaxis.get_major_ticks() if 0 <= t.get_loc() <= 7]
    want_marks = np.array([[x, h - y] for t in ticks for x, y in t.tick1line.get_transform().transform(
        t.tick1line.get_xydata())])
    want_grid = [np.column_stack([px[:, 0], h - px[:, 1]]) for t in ticks
                 for px in [t.gridline.get_transform().transform(t.gridline.get_xydata())]]
    marks = [floats(i) for i in scene["items"] if i["k"] == "markers" and len(floats(i)) == len(ticks)
             and np.allclose(floats(i), want_marks, atol=0.01)]
    assert marks, "the x axis's tick marks are not one item at Matplotlib's pixels"
    grid = [floats(i) for i in scene["items"] if i["k"] == "path" and len(floats(i)) == 3 * len(ticks) - 1]
    joined = np.vstack([part for g in want_grid for part in (g, [[np.nan, np.nan]])][:-1])
    assert any(np.allclose(g, joined, atol=0.01, equal_nan=True) for g in grid), "the grid is not one path"


def test_kept_limits_hold_the_wanted_range_and_grow_ahead():
    fig, ax = live_figure(1, 1)
    keep_ylim(ax, 0.0, 10.0)
    assert ax.get_ylim() == (0.0, 10.0)  # the first time: exactly the wanted range
    keep_ylim(ax, 0.0, 9.0)
    assert ax.get_ylim() == (0.0, 10.0)  # inside and filling 90 %: kept
    keep_ylim(ax, 0.0, 11.0)
    assert ax.get_ylim() == pytest.approx((0.0, 11.0 + 0.25 * 11.0))  # grows, with room ahead
    keep_ylim(ax, 0.0, 5.0)
    assert ax.get_ylim() == (0.0, 5.0)  # fills less than 80 %: the wanted range again
    for lo, hi in [(-1.0, 4.0), (0.5, 7.0), (-3.0, 2.0)]:
        keep_ylim(ax, lo, hi)
        now = ax.get_ylim()
        assert now[0] <= lo and hi <= now[1]  # the wanted range is always in view
