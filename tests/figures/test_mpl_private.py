"""Each private name of Matplotlib the live scene reads (crane/figures/mpl_private.py), checked
against a figure whose answer is known: a release that renames or changes one fails here, by
name, before a student meets a figure drawn as a still picture."""
import numpy as np
import pytest
from matplotlib.patches import FancyArrowPatch

from crane.figures import mpl_private
from crane.figures.plotting import live_figure


@pytest.fixture
def figure():
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    (line,) = ax.plot([0, 1], [0, 2], linestyle="--", linewidth=2.0, label="q1")
    ax.plot([0, 1], [2, 0], label="q2")
    text = ax.text(0.5, 1.0, "two\nlines", multialignment="center")
    plain = ax.text(0.2, 0.2, "one")
    ann = ax.annotate("peak", xy=(1.0, 2.0), xytext=(0.2, 1.5), arrowprops={"arrowstyle": "->"})
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 2)
    legend = ax.legend(loc="lower right", ncols=2, fontsize=9)
    fig.canvas.draw()
    return fig, ax, line, text, plain, ann, legend


def test_the_list_of_names_is_what_the_module_reads():
    import inspect
    import re

    source = inspect.getsource(mpl_private)
    read = set(re.findall(r'_(?:read|call)\(\w+, "(_\w+)"', source))
    assert read == {name.split(".")[1] for name in mpl_private.NAMES}


def test_ticks_and_their_keywords(figure):
    fig, ax, *_ = figure
    ax.tick_params(axis="x", labelsize=7)
    major, minor = mpl_private.tick_keywords(ax.xaxis)
    assert "labelsize" in major and isinstance(minor, str)
    ticks = mpl_private.ticks_to_draw(ax.xaxis)
    locs = [tick.get_loc() for tick in ticks]
    assert locs == pytest.approx(list(ax.get_xticks()[(ax.get_xticks() >= 0) & (ax.get_xticks() <= 1)]))
    assert ticks[0].label1.get_text() == "0.0"


def test_dashes_are_scaled_by_the_line_width(figure):
    _, _, line, *_ = figure
    offset, seq = mpl_private.dash_pattern(line)
    # rcParams' dashed pattern 3.7, 1.6 [pt] at scale 2 (lines.scale_dashes)
    assert offset == 0 and list(seq) == pytest.approx([7.4, 3.2])
    line.set_linestyle("-")
    assert mpl_private.dash_pattern(line)[1] is None


def test_multialignment_only_when_set(figure):
    _, _, _, text, plain, _, _ = figure
    assert mpl_private.multialignment(text) == "center"
    assert mpl_private.multialignment(plain) is None


def test_annotation_target_and_transform(figure):
    fig, ax, *_, ann, _ = figure
    target = mpl_private.annotation_target(ann)
    assert target == pytest.approx(ax.transData.transform((0.2, 1.5)))  # the text's place, xytext
    trans = mpl_private.annotation_transform(ann, fig.canvas.get_renderer(), "axes fraction")
    assert trans.transform((0.0, 0.0)) == pytest.approx(ax.transAxes.transform((0.0, 0.0)))


def test_arrow_paths_in_pixels(figure):
    fig, ax, *_, ann, _ = figure
    paths, fills = mpl_private.arrow_display_paths(ann.arrow_patch)
    assert len(paths) == len(fills) >= 1
    tip = ax.transData.transform((1.0, 2.0))
    ends = np.concatenate([p.vertices for p in paths])
    assert np.min(np.hypot(*(ends - tip).T)) < 10.0  # the arrow reaches near its target (shrinkB)


def test_a_spine_follows_the_limits(figure):
    fig, ax, *_ = figure
    spine = ax.spines["left"]
    ax.set_xlim(-1, 1)
    mpl_private.place_spine(spine)
    xy = spine.get_transform().transform(spine.get_path().vertices)
    assert xy[:, 0] == pytest.approx(ax.transAxes.transform((0.0, 0.0))[0])


def test_legend_size_place_and_columns(figure):
    *_, legend = figure
    assert mpl_private.legend_fontsize(legend) == 9.0
    assert mpl_private.legend_location(legend) == (4, None)  # "lower right"
    assert mpl_private.legend_columns(legend) == 2
    fig, ax = live_figure(1, 1)
    ax.plot([0, 1], label="a")
    assert mpl_private.legend_location(ax.legend(loc=(0.25, 0.5))) == (0, (0.25, 0.5))


def test_a_missing_name_is_a_changed_error_not_an_attribute_error():
    class Bare:
        pass

    with pytest.raises(mpl_private.Changed, match="Bare._ncols is gone"):
        mpl_private.legend_columns(Bare())
    with pytest.raises(mpl_private.Changed):
        mpl_private.ticks_to_draw(Bare())


def test_line_spacing(figure):
    _, _, _, text, plain, _, _ = figure
    text.set_linespacing(1.5)
    assert mpl_private.line_spacing(text) == 1.5
    assert mpl_private.line_spacing(plain) == 1.2  # Matplotlib's default
