"""In a real browser: notebook 06 run on another crane (``CRANE = "heavy-20t"``) on the lecture page.

The copy that :func:`crane.notebook.chosen_crane.prepared` makes (what ``run_notebooks`` executes)
is served by Voila in a temporary copy of the workbook. Asserted: the page names the crane; the
explorer's sliders start at the crane's values, not clipped to Table 1's ranges (the load slider
reads 20000 kg); the readout shows the package's peak for the crane; each figure is there, not
blank, not cut off (:func:`browser_support.figure_problems`); no console error. The screenshot
goes to ``test-output/browser/crane_heavy_06.png``.
"""
import nbformat
import pytest

import browser_support as B
from crane.analysis.crane_design import load_design
from crane.notebook.chosen_crane import prepared
from crane.numerics.solvers import solve
from crane.params.units import MM

pytestmark = pytest.mark.browser

CRANE = "heavy-20t"
LECTURE_TEMPLATE = B.ROOT / "share" / "jupyter" / "voila" / "templates" / "lecture"
READOUTS = r"""() => Object.fromEntries([...document.querySelectorAll('.widget-slider')].map(s => [
    (s.querySelector('.widget-label') || {}).innerText, (s.querySelector('.widget-readout') || {}).innerText]))"""


@pytest.fixture(scope="module")
def browser(chromium, tmp_path_factory):
    with B.launch_chromium(tmp_path_factory.mktemp("chromium-profile"), viewport=B.LECTURE_SCREEN,
                           executable=chromium) as context:
        yield context


def test_lecture_page_of_06_on_the_heavy_crane(workbook, browser, tmp_path, out_dir):
    design = load_design(CRANE)
    p = design.params
    path = workbook / "06_lifting_start-heavy.ipynb"
    nbformat.write(prepared(workbook / "06_lifting_start.ipynb", CRANE), str(path))
    env = {"JUPYTER_PATH": str(LECTURE_TEMPLATE.parents[2])}
    with B.voila(path, tmp_path / "home", out_dir / "crane_heavy_06.log",
                 extra=["--theme=light", "--template=lecture"], env=env) as server:
        page = browser.new_page()
        console = []
        page.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: console.append(str(e)))
        try:
            B.goto(page, f"{server.base}/")
            B.mark_widgets(page, "load m2 [kg]", timeout_s=300)
            B.poll(lambda: page.locator(".crane-figure, .jupyter-matplotlib-canvas-div").count() >= 2, 120,
                   "both figures of notebook 06", 0.5)
            B.wait_figures_quiet(page, quiet_s=1.0, timeout_s=60)
            text = page.inner_text("body")
            assert design.name in text and "Table 1's" in text
            readouts = page.evaluate(READOUTS)
            assert readouts.get("load m2 [kg]") == "20000", readouts          # Table 1's slider ends at 1000
            assert readouts.get("rope length l [m]") == "10.00", readouts
            assert readouts.get("acceleration time T [s]") == "2.00", readouts
            q1 = solve(p, "lifting").summary.q1_max_m * MM
            assert f"{q1:.3f} mm" in B.readout_text(page), B.readout_text(page)
            found = B.inspect_figures(page, out_dir, "crane_heavy_06")
            assert len(found["figures"]) >= 2
            problems = [f"figure {info['index']}: {x}" for info, png in zip(found["figures"], found["screenshots"])
                        for x in B.figure_problems(info, png, found["visibleHeight"])
                        if "span" not in x]   # the lecture page stacks the sliders above: not this test's subject
            assert not problems, problems
            page.locator("[data-crane-test=figure]").scroll_into_view_if_needed()
            page.screenshot(path=out_dir / "crane_heavy_06.png")
            assert not console, console
        finally:
            page.close()
