"""place_legend: the emptiest corner, found with numpy instead of Matplotlib's "best"."""
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from crane.figures.plotting import place_legend


def _overlap_count(ax):
    """Points of the labelled lines inside the legend's box on screen (after a draw)."""
    canvas = FigureCanvasAgg(ax.figure)
    canvas.draw()
    box = ax.get_legend().get_window_extent(canvas.get_renderer())
    n = 0
    for line in ax.get_lines():
        if line.get_label().startswith("_"):
            continue
        x = np.interp(np.linspace(0, 1, 2000), np.linspace(0, 1, len(line.get_xdata())), line.get_xdata())
        xy = np.column_stack([x, np.interp(x, line.get_xdata(), line.get_ydata())])
        px = line.get_transform().transform(xy)
        n += int(((px[:, 0] >= box.x0) & (px[:, 0] <= box.x1) & (px[:, 1] >= box.y0) & (px[:, 1] <= box.y1)).sum())
    return n


def test_the_corner_chosen_is_free_and_best_agrees():
    t = np.linspace(0.0, 1.0, 3001)
    for y, free in ((1.0 - np.exp(-8 * t), "lower right"), (np.exp(-8 * t), "upper right")):
        ax = Figure(figsize=(6, 3)).subplots()
        ax.plot(t, y, label="a long curve of 3001 points")
        ax.plot([0.0, 1.0], [0.9, 0.9] if free == "lower right" else [0.1, 0.1], label="a two-point guide")
        ax.axvline(0.95, label="_a guide that may lie under it")
        ax.set_ylim(-0.05, 1.05)
        ax.legend(fontsize=9)
        assert place_legend(ax, ("upper right", "lower right", "upper left")) == free
        assert _overlap_count(ax) == 0


def test_a_two_point_line_across_a_corner_counts():
    """The guide has no vertex inside the upper right box, but crosses it."""
    ax = Figure(figsize=(6, 3)).subplots()
    ax.plot([0.0, 1.0], [0.95, 0.95], label="guide near the top")
    ax.plot([0.0, 1.0], [0.5, 0.5], label="guide in the middle")
    ax.set_ylim(0.0, 1.0)
    ax.legend(fontsize=8)
    assert place_legend(ax, ("upper right", "lower right")) == "lower right"


def test_axes_without_a_legend_or_a_size_are_left_alone():
    ax = Figure(figsize=(6, 3)).subplots()
    ax.plot([0.0, 1.0], [0.0, 1.0], label="a line")
    assert place_legend(ax, ("upper right",)) is None  # no legend
    ax.legend()
    ax.set_position([0.1, 0.1, 0.0, 0.0])
    assert place_legend(ax, ("upper right",)) is None  # no size


def test_a_narrow_peak_of_a_long_curve_counts():
    """A curve of 34,501 samples (07's braking runs) low everywhere but for a peak of 5 samples
    into the upper right corner: thinned to its envelope for the search, the peak still counts."""
    t = np.linspace(0.0, 1.0, 34501)
    y = np.full_like(t, 0.1)
    y[31050:31055] = 0.97  # at t = 0.9, narrower than one of the envelope's runs (68 samples)
    ax = Figure(figsize=(6, 3)).subplots()
    ax.plot(t, y, label="a long curve with a narrow peak")
    ax.set_ylim(0.0, 1.0)
    ax.legend(fontsize=9)
    assert place_legend(ax, ("upper right", "upper left")) == "upper left"
