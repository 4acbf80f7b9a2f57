"""In a real browser: JupyterLab and Voila in headless Chromium, a slider moved with the mouse.

Notebook 06 (acceleration while lifting) runs in JupyterLab (Run → Run All
Cells) and in Voila (the lecture page). The acceleration-time slider
"acceleration time T [s]" is dragged with the mouse ten times; after each
release the test asserts that

- the peak-deflection readout shows, to its printed precision, the value the
  package computes for the slider's new value,
  ``solve(CraneParameters.from_table1().varied(T=T), "lifting").summary.q1_max_m``;
- the figure's pixels changed (element screenshots before and after).

The test waits on states, not on events: after each release, until the figure shows the
picture for the slider's value as the page reads it (the view writes the values of each scene
into ``data-values``) and the readout shows the package's number; on a busy machine that only
takes longer. It also measures, in the page, the time from the mouse release to the final
readout and to the figure's last redraw; the medians go to
``test-output/browser/latency_<app>.json`` and are printed: a report, never asserted (a
busy machine is slow, not wrong).

The servers run on a copy of ``notebooks/`` and ``data/`` in a temporary
folder (no user file is modified or left with outputs) and are always
stopped. Screenshots go to ``test-output/browser/``; one of each app is copied
to ``docs/screenshots/``. Needs Debian's Chromium at /usr/bin/chromium
(``CRANE_CHROMIUM`` overrides the path, else Playwright's own browser; without
any the tests skip, unless ``CRANE_REQUIRE_BROWSER=1``); run with ``pytest -m browser``.
"""
import json
import statistics
import time

import pytest

import browser_support as B
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import solve
from crane.params.units import MM

pytestmark = pytest.mark.browser

NOTEBOOK = "06_lifting_start.ipynb"
SLIDER = "acceleration time T [s]"
#: Where the handle is dragged to, as fractions of the track: every move
#: changes T by at least 8 % of its range (0.1 s to 5 s).
FRACTIONS = (0.62, 0.30, 0.85, 0.15, 0.50, 0.72, 0.40, 0.93, 0.22, 0.58)
#: A Voila template with lecture-hall fonts, if the project has one (used like scripts/lecture.sh).
LECTURE_TEMPLATE = B.ROOT / "share" / "jupyter" / "voila" / "templates" / "lecture"
FONT_SIZES = """() => Object.fromEntries([['page', 'body'], ['markdown', '.jp-RenderedMarkdown p'],
    ['slider_label', '[data-crane-test=slider] .widget-label'], ['readout', '[data-crane-test=readout] td']]
    .map(([k, sel]) => { const e = document.querySelector(sel);
                         return [k, e ? parseFloat(getComputedStyle(e).fontSize) : null]; }))"""


def expected_q1_mm(T):
    """Peak girder deflection [mm] the package computes for acceleration time T [s]."""
    return solve(CraneParameters.from_table1().varied(T=T), "lifting").summary.q1_max_m * MM


# -- fixtures -------------------------------------------------------------------
@pytest.fixture(scope="module")
def browser(chromium, tmp_path_factory):
    """A laptop screen (1366 x 768), the size a student has."""
    with B.launch_chromium(tmp_path_factory.mktemp("chromium-profile"), viewport=B.LAB_SCREEN,
                           executable=chromium) as context:
        yield context


@pytest.fixture
def page(browser, out_dir, request):
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.errors = errors
    try:
        yield page
    finally:
        try:  # the last state, for a failed run
            page.screenshot(path=out_dir / f"{request.node.name}_last.png", timeout=5000)
        except Exception:
            pass
        page.close()


@pytest.fixture(scope="module")
def jupyterlab(workbook, tmp_path_factory, out_dir):
    home = tmp_path_factory.mktemp("jupyterlab-home")
    with B.jupyterlab(workbook, home, out_dir / "jupyterlab.log") as server:
        yield server


@pytest.fixture(scope="module")
def voila(workbook, tmp_path_factory, out_dir):
    """Voila as scripts/lecture.sh starts it (``--theme=light``; with the
    project's ``lecture`` template if there is one) on notebook 06."""
    home = tmp_path_factory.mktemp("voila-home")
    extra = ["--theme=light"]
    env = {}
    if LECTURE_TEMPLATE.exists():
        extra.append("--template=lecture")
        env["JUPYTER_PATH"] = str(LECTURE_TEMPLATE.parents[2])
    with B.voila(workbook / NOTEBOOK, home, out_dir / "voila.log", extra=extra, env=env) as server:
        server.lecture_template = LECTURE_TEMPLATE.exists()
        yield server


# -- the exercise both apps share ------------------------------------------------------
def check_readout(text, T):
    """The readout's peak deflection equals the package's value for T to its printed precision."""
    shown, decimals = B.parse_mm(text)
    expected = expected_q1_mm(T)
    assert abs(shown - expected) <= 0.5 * 10.0**-decimals + 1e-9, (
        f"T = {T} s: readout shows {shown} mm, the package computes {expected:.6f} mm\n{text}")
    return shown, expected


def readout_is_right(text, T):
    """Whether the readout shows the package's peak deflection for T (to its printed precision)."""
    try:
        shown, decimals = B.parse_mm(text)
    except (AssertionError, ValueError, TypeError):
        return False
    return abs(shown - expected_q1_mm(T)) <= 0.5 * 10.0**-decimals + 1e-9


def move_slider_ten_times(page, app, out_dir):
    """Drag the slider to each of FRACTIONS; assert readout and figure; return the measurements."""
    B.scroll_to_slider(page)
    B.wait_figures_quiet(page)
    T0, _, _ = B.slider_value(page)
    check_readout(B.readout_text(page), T0)  # the readout is right before any move
    figure = "[data-crane-test=figure]"
    before = B.element_png(page, figure)
    (out_dir / f"{app}_figure_before.png").write_bytes(before)
    moves, previous_T = [], T0
    for k, fraction in enumerate(FRACTIONS):
        B.arm(page)
        B.drag_slider_to(page, fraction)
        B.wait_figure_settled(page)  # a state: the figure shows the slider's value as it reads now
        T, shown_T, aria_T = B.slider_value(page)
        assert T != previous_T, f"move {k}: the drag to {fraction:.0%} of the track did not change T"
        m = B.wait_measurement(page, lambda text: readout_is_right(text, T))
        assert abs(aria_T - T) <= 0.05 + 1e-9, f"slider readout {shown_T!r} but aria-valuenow {aria_T}"
        shown, expected = check_readout(m["final_text"], T)
        after = B.element_png(page, figure)
        changed = B.changed_pixels(before, after)
        assert changed > 50, f"move {k} (T {previous_T} -> {T} s): the figure did not change ({changed} px)"
        moves.append({"T_s": T, "q1_max_shown_mm": shown, "q1_max_package_mm": expected,
                      "readout_ms": round(m["readout_ms"], 1), "figure_ms": round(m["figure_ms"], 1),
                      "changed_px": changed})
        before, previous_T = after, T
    (out_dir / f"{app}_figure_after.png").write_bytes(before)
    return moves


def report(app, moves, out_dir, **extra):
    done = [max(m["readout_ms"], m["figure_ms"]) for m in moves]
    summary = {
        "app": app, "moves": len(moves),
        "median_release_to_readout_ms": round(statistics.median(m["readout_ms"] for m in moves), 1),
        "median_release_to_figure_ms": round(statistics.median(m["figure_ms"] for m in moves), 1),
        "median_release_to_both_ms": round(statistics.median(done), 1),
        "max_release_to_both_ms": round(max(done), 1),
        "target_ms": 250, **extra, "per_move": moves,
    }
    (out_dir / f"latency_{app}.json").write_text(json.dumps(summary, indent=2))
    print(f"\n{app}: release -> readout and figure, median {summary['median_release_to_both_ms']} ms "
          f"(readout {summary['median_release_to_readout_ms']} ms, figure "
          f"{summary['median_release_to_figure_ms']} ms, max {summary['max_release_to_both_ms']} ms) "
          f"over {len(moves)} moves; {out_dir / f'latency_{app}.json'} (a report, not asserted)")
    return summary


# -- tests -----------------------------------------------------------------------
def test_jupyterlab_slider_drag_updates_readout_and_figure(jupyterlab, page, out_dir):
    t0 = time.monotonic()
    B.goto(page, f"{jupyterlab.base}/lab/tree/{NOTEBOOK}?token={jupyterlab.token}")
    page.locator(".jp-NotebookPanel").first.wait_for(timeout=240_000)
    B.run_all_cells(page)
    B.mark_widgets(page, SLIDER)
    B.wait_kernel_idle(page)
    ready_s = time.monotonic() - t0
    moves = move_slider_ten_times(page, "jupyterlab", out_dir)
    page.evaluate("() => { const s = document.querySelector('[data-crane-test=slider]');"
                  " (s.closest('.jp-Cell') || s).scrollIntoView({block: 'start'}); }")
    time.sleep(0.5)
    shot = out_dir / "jupyterlab_06.png"
    page.screenshot(path=shot)
    B.update_docs_screenshot(shot, "jupyterlab_06.png")
    report("jupyterlab", moves, out_dir, open_and_run_all_s=round(ready_s, 1),
           dialogs_accepted=page.crane_dialogs)
    assert not page.errors, page.errors


def test_voila_slider_drag_updates_readout_and_figure(voila, page, out_dir):
    t0 = time.monotonic()
    B.goto(page, f"{voila.base}/")
    B.mark_widgets(page, SLIDER, timeout_s=240)
    ready_s = time.monotonic() - t0
    code = ".jp-CodeCell .jp-InputArea, .jp-InputArea-editor, .cm-editor, .CodeMirror"
    assert page.locator(code).count() == 0, "the Voila page shows code"
    moves = move_slider_ten_times(page, "voila", out_dir)
    fonts_px = page.evaluate(FONT_SIZES)
    B.scroll_to_slider(page, heading=True)  # the section heading, sliders, readout and figure
    time.sleep(0.5)
    shot = out_dir / "voila_lecture.png"
    page.screenshot(path=shot)
    B.update_docs_screenshot(shot, "voila_lecture.png")
    report("voila", moves, out_dir, page_ready_s=round(ready_s, 1), font_px=fonts_px,
           lecture_template=voila.lecture_template)
    if voila.lecture_template:
        assert fonts_px["slider_label"] >= 16 and fonts_px["markdown"] >= 16, f"lecture fonts too small: {fonts_px}"
    assert not page.errors, page.errors


# -- lecture mode on the dynamic-factor notebook ----------------------------------------
LECTURE_NOTEBOOK = "08_dynamic_factor.ipynb"
SPEED_SLIDER = "hoisting speed v [m/s]"
#: Marks the speed slider and the readout beside it (the HTML that starts "v = ... m/s").
MARK_SPEED = r"""
(label) => {
  const slider = [...document.querySelectorAll('.widget-slider')].find(
      s => { const l = s.querySelector('.widget-label'); return l && l.textContent.trim().startsWith(label); });
  if (!slider) return false;
  let box = slider.parentElement, readout = null;
  while (box && !readout) {
    readout = [...box.querySelectorAll('.widget-html')].find(e => /v = [\d.]+ m\/s/.test(e.textContent)) || null;
    box = box.parentElement;
  }
  if (!readout) return false;
  slider.setAttribute('data-crane-test', 'slider');
  readout.setAttribute('data-crane-test', 'readout');
  return true;
}
"""


@pytest.fixture(scope="module")
def lecture(workbook, tmp_path_factory, out_dir):
    """Voila on notebook 08 exactly as scripts/lecture.sh serves it (lecture template)."""
    home = tmp_path_factory.mktemp("lecture-home")
    env = {"JUPYTER_PATH": str(LECTURE_TEMPLATE.parents[2])}
    with B.voila(workbook / LECTURE_NOTEBOOK, home, out_dir / "lecture.log",
                 extra=["--theme=light", "--template=lecture"], env=env) as server:
        yield server


def test_lecture_page_speed_slider_shows_the_codes_factors(lecture, page, out_dir):
    from crane.analysis.standards import fem1001_psi

    page.set_viewport_size(B.LECTURE_SCREEN)  # a projector
    B.goto(page, f"{lecture.base}/")
    B.poll(lambda: page.evaluate(MARK_SPEED, SPEED_SLIDER), 240, "the speed slider and its readout", 0.3)
    code = ".jp-CodeCell .jp-InputArea, .jp-InputArea-editor, .cm-editor, .CodeMirror"
    assert page.locator(code).count() == 0, "the lecture page shows code"
    fonts_px = page.evaluate(FONT_SIZES)
    assert fonts_px["markdown"] >= 16 and fonts_px["slider_label"] >= 16, f"lecture fonts too small: {fonts_px}"
    for fraction in (0.3, 0.6):
        B.drag_slider_to(page, fraction)
        v, _, _ = B.slider_value(page)
        B.poll(lambda: f"v = {v:.2f} m/s" in B.readout_text(page), 30, f"the readout for v = {v}", 0.1)
        text = B.readout_text(page)
        # the FEM 1.001 bridge-crane factor at the new speed, as the package computes it
        assert f"{float(fem1001_psi(v)):.3f}" in text, (v, text)
    page.screenshot(path=out_dir / "lecture_08.png")
    assert not page.errors, page.errors
