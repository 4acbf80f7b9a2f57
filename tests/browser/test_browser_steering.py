"""Explorers a student can steer, in JupyterLab in headless Chromium (1366 x 768).

- 03: the damping explorer starts at Table 1 as the page shows it (ζ 0.504, b1 = 12.00 kN s/m,
  δ = 3.666, the cell's value), also after the page drew the slider on its step grid; a drag
  moves it, Reset brings it back;
- 06: 10 typed into the T box (range 0.1-5 s) is answered beside the sliders; the RK4 step
  slider is logarithmic (its middle is √(0.1·20) ms, not 10 ms);
- 00: the animation's slider is the time in seconds.
Screenshots in test-output/browser/steering_*.png.
"""
import re
import time

import pytest

import browser_support as B

pytestmark = pytest.mark.browser

#: The explorer (its outermost widget box holding a live figure) of the slider labelled ``label``;
#: marks the slider (data-crane-test=slider) and the explorer (data-crane-test=explorer).
MARK = r"""
(label) => {
  const slider = [...document.querySelectorAll('.widget-slider')].find(
      s => ((s.querySelector('.widget-label') || {}).textContent || '').trim().startsWith(label));
  if (!slider) return null;
  let box = slider.parentElement, explorer = null;
  while (box && !explorer) {
    if (box.classList.contains('widget-vbox') && box.querySelector('.crane-figure, .jupyter-matplotlib-canvas-div')) explorer = box;
    box = box.parentElement;
  }
  document.querySelectorAll('[data-crane-test]').forEach(e => e.removeAttribute('data-crane-test'));
  slider.setAttribute('data-crane-test', 'slider');
  if (explorer) explorer.setAttribute('data-crane-test', 'explorer');
  slider.scrollIntoView({block: 'start'});
  return {explorer: !!explorer, readout: (slider.querySelector('.widget-readout') || {}).textContent};
}
"""


@pytest.fixture(scope="module")
def lab(workbook, tmp_path_factory, out_dir, chromium):
    with B.jupyterlab(workbook, tmp_path_factory.mktemp("jupyterlab-home"), out_dir / "steering_jupyterlab.log") as server:
        with B.launch_chromium(tmp_path_factory.mktemp("chromium-profile"), viewport=B.LAB_SCREEN,
                               executable=chromium) as context:
            yield server, context


def opened(lab, notebook):
    server, context = lab
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    B.open_in_lab(page, server, notebook)
    B.wait_figures_drawn(page)
    return page, errors


def mark(page, label):
    return B.poll(lambda: page.evaluate(MARK, label), 60, f"the slider {label!r}")


def explorer_text(page):
    return page.locator("[data-crane-test=explorer]").first.inner_text()


def shoot(page, out_dir, name):
    time.sleep(0.5)
    page.locator("[data-crane-test=explorer]").first.screenshot(path=str(out_dir / f"steering_{name}.png"))


def test_damping_explorer_starts_at_table1_and_resets(lab, out_dir):
    page, errors = opened(lab, "03_damping.ipynb")
    try:
        info = mark(page, "girder damping ratio")
        assert info["explorer"] and info["readout"].strip() == "0.504"
        B.poll(lambda: "12.00 kN s/m" in explorer_text(page), 30, "b1 = 12.00 kN s/m")
        text = explorer_text(page)
        assert "3.666" in text and "12.02" not in text and "3.676" not in text, text
        shoot(page, out_dir, "03_start")
        B.drag_slider_to(page, 0.2)
        B.poll(lambda: "12.00 kN s/m" not in explorer_text(page), 30, "the drag to change b1")
        page.locator("[data-crane-test=explorer] button", has_text="Reset").first.click()
        B.poll(lambda: "12.00 kN s/m" in explorer_text(page)
               and page.locator("[data-crane-test=slider] .widget-readout").first.inner_text().strip() == "0.504",
               30, "Reset to bring ζ back to 0.504 and b1 to 12.00 kN s/m")
        assert "3.666" in explorer_text(page)
        shoot(page, out_dir, "03_reset")
        assert not errors, errors
    finally:
        page.close()


def test_typed_value_out_of_range_and_log_step_slider(lab, out_dir):
    page, errors = opened(lab, "06_lifting_start.ipynb")
    try:
        mark(page, "acceleration time T")
        box = page.locator("[data-crane-test=slider] .widget-readout").first
        box.click()
        page.keyboard.press("Control+A")
        page.keyboard.type("10")
        page.keyboard.press("Enter")
        B.poll(lambda: "outside this slider's range" in explorer_text(page), 30, "the answer to T = 10 s")
        text = explorer_text(page)
        assert re.search(r"10 s is outside this slider's range \d\.\d\d to 5\.00 s; it is set to 5\.00 s", text), text
        assert box.inner_text().strip() == "5.00"
        shoot(page, out_dir, "06_typed")

        mark(page, "RK4 step h")
        B.drag_slider_to(page, 0.5)
        B.poll(lambda: 0.5 < float(page.locator("[data-crane-test=slider] .widget-readout").first.inner_text()) < 4,
               30, "the RK4 slider's middle to be near √(0.1·20) = 1.4 ms (a linear one: 10 ms)")
        shoot(page, out_dir, "06_rk4_log")
        assert not errors, errors
    finally:
        page.close()


def test_animation_slider_in_seconds(lab, out_dir):
    page, errors = opened(lab, "00_overview.ipynb")
    try:
        info = mark(page, "time t [s]")
        assert info["readout"].strip() == "0.000"
        B.drag_slider_to(page, 0.05)
        value = B.poll(lambda: float(page.locator("[data-crane-test=slider] .widget-readout").first.inner_text()) or None,
                       30, "the time slider to move")
        assert 0.0 < value <= 0.2  # seconds of a 1 s animation, not a frame number
        B.wait_kernel_idle(page)
        B.wait_figures_quiet(page, quiet_s=1.5, timeout_s=60)
        shoot(page, out_dir, "00_time")
        assert not errors, errors
    finally:
        page.close()
