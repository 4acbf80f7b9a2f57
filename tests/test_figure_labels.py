"""Every explorer's figure as it starts: no axis label or title runs into another panel's.

The figure is laid out once (:func:`crane.figures.plotting.freeze_layout`) and painted as it is,
live in the browser and as the static picture of the book, so a label that runs over another
panel's label, title or plot area is there on every page. Checked on the notebook page (the
lecture page raises every text to 10.5 pt, :func:`crane.figures.plotting.lecture_text`).
"""
import importlib
import itertools

import pytest


#: Every explorer of the workbook: (module of crane.notebook, class).
EXPLORERS = (("motion", "LiftingExplorer"), ("motion", "BrakingExplorer"), ("motion", "RK4Explorer"),
             ("beam", "BeamExplorer"), ("your_crane", "CraneExplorer"), ("factor", "SpeedExplorer"),
             ("factor", "MapExplorer"), ("forces", "DampingExplorer"), ("forces", "GirderIdentityExplorer"),
             ("forces", "ForcesExplorer"), ("structure", "MassReductionExplorer"),
             ("structure", "StiffnessExplorer"))


def label_collisions(fig):
    """Pairs (text, what it runs into) among the axis labels and titles of ``fig``'s panels: another
    panel's label or title, or another panel's plot area. A panel and its twin (same box) are one."""
    renderer = fig.canvas.get_renderer()
    fig.draw(renderer)
    texts = [(ax, t) for ax in fig.axes for t in (ax.xaxis.label, ax.yaxis.label, ax.title)
             if t.get_visible() and t.get_text()]
    same = lambda a, b: a is b or a.bbox.bounds == b.bbox.bounds  # noqa: E731 - a twinx shares the box
    found = []
    for (a1, t1), (a2, t2) in itertools.combinations(texts, 2):
        if not same(a1, a2) and t1.get_window_extent(renderer).overlaps(t2.get_window_extent(renderer)):
            found.append((t1.get_text(), t2.get_text()))
    for a1, t1 in texts:
        box = t1.get_window_extent(renderer)
        found += [(t1.get_text(), f"the plot area of {a2.get_title() or a2.get_ylabel()!r}")
                  for a2 in fig.axes if not same(a1, a2) and box.overlaps(a2.bbox)]
    return found


@pytest.mark.parametrize("module, name", EXPLORERS, ids=[n for _, n in EXPLORERS])
def test_no_label_runs_into_another_panel(module, name, monkeypatch):
    monkeypatch.setenv("CRANE_LECTURE", "0")
    explorer = getattr(importlib.import_module(f"crane.notebook.{module}"), name)()
    assert label_collisions(explorer.fig) == []


def test_a_collision_is_found():
    """The check sees a label that runs into its neighbour (a long y-label on a short panel)."""
    from crane.figures.plotting import live_figure

    fig, (top, bottom) = live_figure(2, 1, figsize=(4, 2.2))
    top.set_xlabel("Time $t$ [s]")
    bottom.set_ylabel("a y-label far longer than its short panel is high")
    fig.subplots_adjust(hspace=0.35)
    assert label_collisions(fig)
