"""No text of a live figure covers another or runs over the figure's edge, and no legend covers
data: every pair of drawn texts (tick labels, axis labels, titles, legend entries, annotations,
contour labels), and every legend against the curves, markers and bars of the axes it lies on,
measured by Matplotlib, at the explorer's start and with each slider at either end of its range, in
a notebook and on the lecture page (its larger figures and text, ``crane.figures.plotting.lecture_mode``).

Measured in the kernel with Matplotlib's own text layout (the export is this figure); the browser
lays the same texts out with the same font (``crane/notebook/figure_view.js``). A pair overlaps
when the boxes share more than 1 px in both directions.
"""
import itertools

import ipywidgets as W
import numpy as np
import pytest
from matplotlib.collections import PathCollection
from matplotlib.legend import Legend
from matplotlib.lines import Line2D
from matplotlib.path import Path
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from crane.figures import mpl_private
from crane.notebook.widgets import slider_range

TOLERANCE_PX = 1.0


def explorer_classes():
    from crane.notebook.beam import BeamExplorer
    from crane.notebook.factor import FactorBars, MapExplorer, SpeedExplorer
    from crane.notebook.forces import DampingExplorer, ForcesExplorer, GirderIdentityExplorer
    from crane.notebook.motion import BrakingExplorer, LiftingExplorer, RK4Explorer
    from crane.notebook.structure import MassReductionExplorer, StiffnessExplorer
    from crane.notebook.your_crane import CraneExplorer

    return [MassReductionExplorer, StiffnessExplorer, DampingExplorer, GirderIdentityExplorer, ForcesExplorer,
            LiftingExplorer, RK4Explorer, BrakingExplorer, FactorBars, SpeedExplorer, MapExplorer,
            BeamExplorer, CraneExplorer]


def drawn_texts(fig):
    """(text, window extent) of every text the figure draws now: of the tick labels only those of
    the ticks the axis draws, of the rest those visible with their axes and with text."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    tick_labels, drawn = set(), []
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                tick_labels.update((id(tick.label1), id(tick.label2)))
            if not (ax.get_visible() and ax.axison and axis.get_visible()):
                continue
            for tick in mpl_private.ticks_to_draw(axis):
                drawn += [t for t in (tick.label1, tick.label2) if t.get_visible() and t.get_text().strip()]
    hidden_axes = {id(ax) for ax in fig.axes if not ax.get_visible()}
    for text in fig.findobj(Text):
        if id(text) in tick_labels or not text.get_visible() or not text.get_text().strip():
            continue
        if text.axes is not None and id(text.axes) in hidden_axes:
            continue
        drawn.append(text)
    return [(t, t.get_window_extent(renderer)) for t in drawn]


def overlaps(fig):
    out = []
    for (a, box_a), (b, box_b) in itertools.combinations(drawn_texts(fig), 2):
        common = Bbox.intersection(box_a, box_b)
        if common is not None and common.width > TOLERANCE_PX and common.height > TOLERANCE_PX:
            out.append(f"{a.get_text()!r:.40} x {b.get_text()!r:.40} ({common.width:.0f} x {common.height:.0f} px)")
    return out


def over_the_edge(fig):
    """The drawn texts that run over the figure's edge by more than the tolerance (cut on screen)."""
    width, height = fig.bbox.width, fig.bbox.height
    out = []
    for text, box in drawn_texts(fig):
        if (box.x0 < -TOLERANCE_PX or box.y0 < -TOLERANCE_PX or box.x1 > width + TOLERANCE_PX
                or box.y1 > height + TOLERANCE_PX):
            out.append(f"{text.get_text()!r:.40} at x {box.x0:.0f}..{box.x1:.0f}, y {box.y0:.0f}..{box.y1:.0f} "
                       f"in {width:.0f} x {height:.0f} px")
    return out


def _runs(points):
    """The finite runs of a polyline (NaN breaks a line, as Matplotlib draws it)."""
    finite = np.all(np.isfinite(points), axis=1)
    edges = np.flatnonzero(np.diff(np.r_[0, finite.astype(int), 0]))
    return [points[a:b] for a, b in zip(edges[::2], edges[1::2])]


def data_under(box, ax, renderer):
    """What of ``ax``'s data the box ``box`` (display pixels) covers: lines (their drawn segments,
    also labelled axhline/axvline), markers and bars, only where the axes show them (clipped to
    its area)."""
    area = Bbox.intersection(box, ax.bbox)
    if area is None or area.width <= TOLERANCE_PX or area.height <= TOLERANCE_PX:
        return []
    inner = Bbox.from_extents(area.x0 + TOLERANCE_PX, area.y0 + TOLERANCE_PX,
                              area.x1 - TOLERANCE_PX, area.y1 - TOLERANCE_PX)
    def inside(points):
        x, y = points[:, 0], points[:, 1]
        return bool(np.any((x > inner.x0) & (x < inner.x1) & (y > inner.y0) & (y < inner.y1)))

    drawn_line = lambda line: line.get_linestyle() not in ("None", "none", "", " ")
    has_marker = lambda line: line.get_marker() not in ("None", "none", "", " ", None)
    def guide(line):
        """An unlabelled horizontal or vertical guide (axvline at t = T, a zero line): not data."""
        xy = np.asarray(line.get_xydata(), float)
        return (line.get_label() or "_").startswith("_") and len(xy) == 2 and (
            xy[0, 0] == xy[1, 0] or xy[0, 1] == xy[1, 1])

    found = []
    for line in ax.get_lines():
        if not line.get_visible() or guide(line):
            continue
        points = line.get_transform().transform(np.asarray(line.get_xydata(), float))
        if any((drawn_line(line) and len(run) > 1 and Path(run).intersects_bbox(inner, filled=False))
               or (has_marker(line) and inside(run)) for run in _runs(points)):
            found.append(f"line {line.get_label()!r:.30}")
    for bars in ax.containers:  # bars, not shaded spans (axvspan is a Rectangle too)
        for patch in getattr(bars, "patches", []):
            if patch.get_visible() and patch.get_height() != 0:
                if Bbox.intersection(patch.get_window_extent(renderer), inner) is not None:
                    found.append(f"bar {bars.get_label()!r:.30}")
    for coll in ax.collections:
        if isinstance(coll, PathCollection) and coll.get_visible() and len(coll.get_offsets()):
            offsets = coll.get_offset_transform().transform(np.asarray(coll.get_offsets(), float))
            if inside(offsets[np.all(np.isfinite(offsets), axis=1)]):
                found.append(f"markers {coll.get_label()!r:.30}")
    return found


def legends_on_data(fig):
    """Every legend that covers a curve, marker or bar of an axes it lies on."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    out = []
    for legend in fig.findobj(Legend):
        if not legend.get_visible():
            continue
        box = legend.get_window_extent(renderer)
        for ax in fig.axes:
            if ax.get_visible():
                out += [f"legend {[t.get_text() for t in legend.texts][:2]!r:.50} covers {what}"
                        for what in data_under(box, ax, renderer)]
    return out


def settings(explorer):
    """The start, then each slider at its minimum and at its maximum (one at a time), then every
    slider at its minimum at once and every slider at its maximum at once (a heavy girder mass
    together with a heavy girder column, a long span with a heavy load and a long T)."""
    yield "start", None, None
    ranges = {}
    for name, slider in explorer.sliders.items():
        if isinstance(slider, (W.FloatSlider, W.IntSlider, W.FloatLogSlider)):
            low, high = ranges[name] = slider_range(slider)  # a FloatLogSlider's min and max are exponents
            yield f"{name}=min", [slider], [low]
            yield f"{name}=max", [slider], [high]
    if len(ranges) > 1:
        sliders = [explorer.sliders[name] for name in ranges]
        yield "all=min", sliders, [low for low, _ in ranges.values()]
        yield "all=max", sliders, [high for _, high in ranges.values()]


@pytest.mark.parametrize("lecture", [False, True], ids=["notebook", "lecture"])
@pytest.mark.parametrize("cls", explorer_classes(), ids=lambda c: c.__name__)
def test_no_text_covers_another(cls, lecture, monkeypatch, request):
    """At the start and at every slider's ends, in the notebook and on the lecture page (text of
    at least ``LECTURE_MIN_TEXT_PT`` in figures ``LECTURE_FIGURE_SCALE`` times larger)."""
    monkeypatch.setenv("CRANE_LECTURE", "1" if lecture else "0")
    known = STILL_CUT.get((cls.__name__, "lecture" if lecture else "notebook"))
    if known:
        request.applymarker(pytest.mark.xfail(strict=True, reason=known))
    explorer = cls()
    explorer.widget
    found = {}
    for what, sliders, values in settings(explorer):
        starts = [slider.value for slider in sliders or []]
        for slider, value in zip(sliders or [], values or []):
            slider.value = value
        problems = overlaps(explorer.fig) + over_the_edge(explorer.fig) + legends_on_data(explorer.fig)
        if problems:
            found[what] = problems
        for slider, start in reversed(list(zip(sliders or [], starts))):
            slider.value = start
    assert not found, f"{cls.__name__}: texts overlap: {found}"


#: Figures whose texts still run over the edge or meet at some slider ends; strict: the test fails
#: once they are fixed, so the entry must go then.
STILL_CUT = {}
