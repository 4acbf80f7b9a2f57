"""No text of a live figure covers another: every pair of drawn texts (tick labels, axis labels,
titles, legend entries, annotations, contour labels), measured by Matplotlib, at the explorer's
start and with each slider at either end of its range.

Measured in the kernel with Matplotlib's own text layout (the export is this figure); the browser
lays the same texts out with the same font (``crane/notebook/figure_view.js``). A pair overlaps
when the boxes share more than 1 px in both directions.
"""
import itertools

import ipywidgets as W
import pytest
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from crane.figures import mpl_private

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


def settings(explorer):
    """The start, then each slider at its minimum and at its maximum (one at a time)."""
    yield "start", None, None
    for name, slider in explorer.sliders.items():
        if isinstance(slider, (W.FloatSlider, W.IntSlider, W.FloatLogSlider)):
            yield f"{name}=min", slider, slider.min
            yield f"{name}=max", slider, slider.max


@pytest.mark.parametrize("lecture", [False, True], ids=["notebook", "lecture"])
@pytest.mark.parametrize("cls", explorer_classes(), ids=lambda c: c.__name__)
def test_no_text_covers_another(cls, lecture, monkeypatch, request):
    """In the notebook at the start and at every slider's ends; on the lecture page (text of at
    least 14 pt) at the start."""
    monkeypatch.setenv("CRANE_LECTURE", "1" if lecture else "0")
    if lecture and cls.__name__ in LECTURE_CRAMPED:
        request.applymarker(pytest.mark.xfail(strict=True, reason=LECTURE_CRAMPED[cls.__name__]))
    explorer = cls()
    explorer.widget
    found = {}
    for what, slider, value in settings(explorer) if not lecture else [("start", None, None)]:
        if slider is not None:
            start = slider.value
            slider.value = value
        problems = overlaps(explorer.fig)
        if problems:
            found[what] = problems
        if slider is not None:
            slider.value = start
    assert not found, f"{cls.__name__}: texts overlap: {found}"


#: Lecture-page figures whose texts still overlap at projector font sizes (14 pt in an 8.8 in
#: figure); strict: the test fails once they are fixed, so the entry must go then.
LECTURE_CRAMPED = {
    name: "at 14 pt the rows' labels do not fit an 8.8 x 4.2 in figure of five panels: the time label of the "
          "top row meets the rope panel's label; the lecture page's figures are to grow with the screen"
    for name in ("LiftingExplorer", "BrakingExplorer")
}
