"""In the browser: every slider of every explorer, dragged with the mouse, moves its figure.

Each notebook 01-08 runs in JupyterLab (Run All Cells) in headless Chromium.
Every slider that drives a live figure is dragged once quickly (six mouse
moves, then the release) and once slowly (50 moves over one second). After
each drag the test asserts what a student sees:

- the figure shows a new picture, and the last one it shows is the one of the
  slider's final value (nothing stale arrives after it, nothing is missing);
- during the slow drag the figure moves along (at least 3 new pictures; the
  target of 10 a second is measured by ``benchmarks/browser_latency.py``);
- for the lifting and braking explorers (06, 07), the peak marker sits where
  the package puts the peak for the slider values reached: its pixels, read
  back through the tick labels the page painted, give the package's q1,max and
  its time to within a pixel;
- no error reaches the browser's console.

After each drag the test waits for a state, not an event: the figure shows the picture computed
for the sliders' values as the page reads them (the view writes each scene's values into
``data-values``), so a busy machine makes it slower, never wrong.
The latency of each drag (last input to the final picture) is written to
``test-output/browser/drag_<notebook>.json``, not asserted (a loaded CI
machine must not fail the test). Run with ``pytest -m browser``.
"""
import json
import re
import statistics

import numpy as np
import pytest

import browser_support as B
from crane.numerics.solvers import solve
from crane.params.parameters import CraneParameters
from crane.params.units import MM

pytestmark = pytest.mark.browser

NOTEBOOKS = sorted(p.name for p in (B.ROOT / "notebooks").glob("0[1-9]_*.ipynb"))
QUICK = (0.75,)
#: The explorers whose peak marker is checked: notebook -> (case, slider label -> varied() name).
PEAK_SLIDERS = {
    "06": ("lifting", {"acceleration time T": "T", "rope length l": "rope_length", "load m2": "load",
                       "hoisting speed v": "speed"}),
    "07": ("braking", {"braking time t_k": "t_k", "rope length l": "rope_length", "load m2": "load",
                       "hoisting speed v": "speed"}),
}


@pytest.fixture(scope="module")
def browser(chromium, tmp_path_factory):
    with B.launch_chromium(tmp_path_factory.mktemp("chromium-profile"), viewport=B.LAB_SCREEN,
                           executable=chromium) as context:
        B.record_frames(context)
        yield context


@pytest.fixture(scope="module")
def jupyterlab(workbook, tmp_path_factory, out_dir):
    with B.jupyterlab(workbook, tmp_path_factory.mktemp("jupyterlab-home"), out_dir / "drag_jupyterlab.log") as server:
        yield server


def number(text):
    return float(text.replace("\u2212", "-"))


def axis_reading(texts, at, along):
    """Read a value off the painted tick labels: the axis whose labels line up beside ``at``.

    ``along`` "y": the y tick labels (right-aligned, one x) just left of ``at``
    whose span (and a tick spacing beyond) covers it; "x": the x tick labels (one y) just below it. Returns
    (value at ``at``, units per pixel).
    """
    groups = {}
    for t in texts:
        if t["group"] and re.fullmatch(r"[\u2212\-]?\d+(\.\d+)?", t["text"].strip()):
            groups.setdefault(t["group"], []).append(t)
    best = None
    for labels in groups.values():
        xs, ys = np.array([t["x"] for t in labels]), np.array([t["y"] for t in labels])
        values = np.array([number(t["text"]) for t in labels])
        if len(labels) < 2:
            continue
        # the labels' span, widened by a tick spacing each side: a peak may lie above the last tick label
        gap_x, gap_y = np.ptp(xs) / (len(labels) - 1), np.ptp(ys) / (len(labels) - 1)
        if along == "y" and np.ptp(xs) < 1 and xs[0] < at[0] and ys.min() - gap_y <= at[1] <= ys.max() + gap_y:
            score = at[0] - xs[0]
            pos, target = ys, at[1]
        elif (along == "x" and np.ptp(ys) < 1 and ys[0] > at[1]
              and xs.min() - gap_x <= at[0] <= xs.max() + gap_x):
            score = ys[0] - at[1]
            pos, target = xs, at[0]
        else:
            continue
        if best is None or score < best[0]:
            slope, offset = np.polyfit(pos, values, 1)
            best = (score, slope * target + offset, abs(1.0 / slope))
    assert best is not None, f"no {along} axis beside {at}"
    return best[1], best[2]


def slider_values(page):
    """Label -> value of every slider on the page (the first of each label), from its readout."""
    return page.evaluate("""() => Object.fromEntries([...document.querySelectorAll('.widget-slider')].reverse().map(s =>
        [(s.querySelector('.widget-label') || {}).textContent.trim(), parseFloat(s.querySelector('.widget-readout').textContent)]))""")


def check_peak(page, notebook):
    """The painted peak marker is at the package's (t_peak, q1_max) for the sliders' values."""
    case, names = PEAK_SLIDERS[notebook]
    values = slider_values(page)
    varied = {name: next(v for k, v in values.items() if k.startswith(label)) for label, name in names.items()}
    p = CraneParameters.from_table1().varied(**varied)
    if case == "braking":
        p = p.with_values(H=next(v for k, v in values.items() if k.startswith("lifting height H")))
    s = solve(p, case).summary
    painted = page.evaluate(B.PAINTED_SCRIPT)
    peak = next(m["xy"][:2] for m in painted["markers"] if m["marker"] == "v")
    q1, mm_per_px = axis_reading(painted["texts"], peak, "y")
    t, s_per_px = axis_reading(painted["texts"], peak, "x")
    assert abs(q1 - s.q1_max_m * MM) <= mm_per_px, (varied, q1, s.q1_max_m * MM)
    assert abs(t - s.t_q1_max_s) <= s_per_px, (varied, t, s.t_q1_max_s)
    return {"q1_painted_mm": q1, "q1_package_mm": s.q1_max_m * MM, "t_painted_s": t, "t_package_s": s.t_q1_max_s}


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda n: n[:2])
def test_every_slider_moves_its_figure(jupyterlab, browser, notebook, out_dir):
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    report = []
    try:
        B.open_in_lab(page, jupyterlab, notebook)
        B.wait_figures_drawn(page)
        labels = page.evaluate(B.SLIDER_LABELS_SCRIPT)
        for index, label in enumerate(labels):
            info = page.evaluate(B.MARK_INDEX_SCRIPT, index)
            live = page.evaluate("() => !!document.querySelector('[data-crane-test=figure].crane-figure')")
            if not info.get("figure") or not live:
                continue
            B.scroll_to_slider(page)
            row = {"slider": label, "quick_ms": []}
            for fraction in QUICK:
                before = B.current_frame_hash(page)
                value_before = B.slider_value(page)[0]
                B.arm_frames(page)
                B.drag_slider_to(page, fraction)
                B.wait_figure_settled(page)  # a state: the figure shows the sliders as they read
                stats = B.frame_stats(B.frames_quiet(page), before)
                if B.slider_value(page)[0] != value_before:
                    assert stats["final_hash"] != before, f"{label}: dragged, but the figure did not change"
                row["quick_ms"].append(stats["final_ms"])
            B.arm_frames(page)
            B.slow_drag_to(page, 0.1 if fraction > 0.5 else 0.9)
            B.wait_figure_settled(page)
            slow = B.frame_stats(B.frames_quiet(page), None)
            assert slow["repaints"] >= 3, f"{label}: {slow['repaints']} new pictures during a 1 s drag"
            row.update(slow_repaints=slow["repaints"], settle_ms=slow["final_ms"])
            if notebook[:2] in PEAK_SLIDERS and any(label.startswith(k) for k in PEAK_SLIDERS[notebook[:2]][1]):
                row["peak"] = check_peak(page, notebook[:2])
            report.append(row)
        assert report, f"{notebook}: no live figure with a slider found"
        assert not errors, f"{notebook}: errors in the browser's console: {errors[:5]}"
    finally:
        page.screenshot(path=out_dir / f"drag_{notebook[:2]}_last.png")
        (out_dir / f"drag_{notebook[:2]}.json").write_text(json.dumps(report, indent=2))
        page.close()
    quick = [ms for r in report for ms in r["quick_ms"]]
    print(f"\n{notebook}: {len(report)} sliders; last input to final picture, median "
          f"{statistics.median(quick):.0f} ms, max {max(quick):.0f} ms; repaints in a 1 s drag "
          f"{min(r['slow_repaints'] for r in report)}-{max(r['slow_repaints'] for r in report)}")
