"""What a student sees: every figure of every notebook, in JupyterLab and on the lecture page.

Each notebook is opened in JupyterLab on a laptop screen (1366 x 768, the file
browser open) and run with Run → Run All Cells; notebooks 06 and 08 are also
served on the lecture page (Voila with the ``lecture`` template, 1280 x 720),
as ``scripts/lecture.sh`` serves them. For each page the test asserts that

- the page shows as many figures as the notebook's own cells display, counted
  from a run of the same notebook in a fresh kernel (``notebook_figures``), not
  from a hand-kept number;
- each figure is larger than a thumbnail and not blank (its pixels vary);
- no figure is cut off at the right, each slider and the figure it drives fit
  on the screen together, no label is cut short, and the figure toolbar covers
  no part of the figure;
- on the lecture page the smallest text inside a figure is at least 18 px on
  screen (the page's body text);
- the browser console shows no error, and the page asks nothing from outside
  localhost (every request is recorded).

Screenshots of each page and figure go to ``test-output/browser/``; with
``CRANE_UPDATE_SCREENSHOTS=1`` the page screenshots are copied to
``docs/screenshots/`` for the README.
"""
import json
import time
from urllib.parse import urlparse

import pytest

import browser_support as B

pytestmark = pytest.mark.browser

NOTEBOOKS = sorted(p.name for p in (B.ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
LECTURE_NOTEBOOKS = ["06_lifting_start.ipynb", "08_dynamic_factor.ipynb", "09_is_three_masses_enough.ipynb"]
LECTURE_TEMPLATE = B.ROOT / "share" / "jupyter" / "voila" / "templates" / "lecture"
LOCAL_HOSTS = {"127.0.0.1", "localhost", "::1", "[::1]"}
SEEN = B.OUT / "figures_seen.json"


def _record(app, name, count):
    """Keep how many figures each app showed per notebook (for the closing note and the README)."""
    seen = json.loads(SEEN.read_text()) if SEEN.exists() else {}
    seen.setdefault(app, {})[name] = count
    SEEN.write_text(json.dumps(seen, indent=2, sort_keys=True))


def _screenshot(page, shot):
    """The page with its first explorer (or first figure) in view, saved to ``shot``."""
    page.evaluate("() => { const s = document.querySelector('.jp-OutputArea-output .widget-slider, .widget-slider')"
                  " || document.querySelector('[data-crane-fig]'); if (s) s.scrollIntoView({block: 'start'}); }")
    time.sleep(0.5)
    page.screenshot(path=shot)
    B.update_docs_screenshot(shot, shot.name)


@pytest.fixture(scope="module")
def expected(workbook):
    """Per notebook and mode, what a fresh kernel displays (computed once, on demand)."""
    cache = {}

    def get(name, lecture=False):
        key = (name, lecture)
        if key not in cache:
            cache[key] = B.notebook_figures(workbook / name, env={"CRANE_LECTURE": "1"} if lecture else None)
        return cache[key]
    return get


@pytest.fixture(scope="module")
def browser(chromium):
    with B.launch_browser(chromium) as browser:
        yield browser


@pytest.fixture(scope="module")
def lab_browser(browser):
    """A laptop screen."""
    context = B.new_context(browser, B.LAB_SCREEN)
    yield context
    context.close()


@pytest.fixture(scope="module")
def lecture_browser(browser):
    """A projector."""
    context = B.new_context(browser, B.LECTURE_SCREEN)
    yield context
    context.close()


@pytest.fixture(scope="module")
def jupyterlab(workbook, tmp_path_factory, out_dir):
    home = tmp_path_factory.mktemp("lab-home")
    # render every cell, not only those near the viewport (notebook windowing)
    tracker = home / "lab-settings" / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings"
    tracker.parent.mkdir(parents=True, exist_ok=True)
    tracker.write_text(json.dumps({"windowingMode": "none"}))
    with B.jupyterlab(workbook, home, out_dir / "lab_figures.log") as server:
        yield server


def _watch(page):
    """Record console errors, page errors and every request of the page."""
    page.crane_console, page.crane_requests = [], []
    page.on("console", lambda m: page.crane_console.append(f"{m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: page.crane_console.append(f"pageerror: {e}"))
    page.on("request", lambda r: page.crane_requests.append(r.url))


def _outside(requests):
    hosts = [(url, urlparse(url).hostname) for url in requests if urlparse(url).scheme in ("http", "https", "ws", "wss")]
    return sorted({url for url, host in hosts if host not in LOCAL_HOSTS})


def _check_page(page, want, out_dir, prefix, lecture):
    B.wait_figures_quiet(page, quiet_s=1.0, timeout_s=60)
    found = B.inspect_figures(page, out_dir, prefix)
    figures = found["figures"]
    problems = []
    if len(figures) != want["count"]:
        problems.append(f"{len(figures)} figures on the page, the notebook displays {want['count']}")
    for info, png in zip(figures, found["screenshots"]):
        problems += [f"figure {info['index']}: {p}" for p in
                     B.figure_problems(info, png, found["visibleHeight"], lecture=lecture)]
    for k, probe in enumerate(want["figures"]):
        problems += [f"a text runs over the edge of figure {k} ({probe['width_px']} x {probe['height_px']} px): "
                     f"{text!r}" for text in probe["texts_cut"]]
    truncated = page.evaluate(B.TRUNCATED_SCRIPT)
    problems += [f"label cut short: {text!r}" for text in truncated]
    if lecture:
        scale = min([f["cssScale"] for f in figures] or [1.0])
        smallest = min((f["min_text_px"] for f in want["figures"] if f["min_text_px"]), default=None)
        if smallest is not None and smallest * scale < B.LECTURE_TEXT_PX:
            problems.append(f"smallest text in a figure is {smallest * scale:.1f} px on screen "
                            f"(< {B.LECTURE_TEXT_PX} px)")
    problems += [f"console: {line}" for line in page.crane_console]
    problems += [f"request outside localhost: {url}" for url in _outside(page.crane_requests)]
    return figures, problems


@pytest.mark.parametrize("name", NOTEBOOKS, ids=[n[:2] for n in NOTEBOOKS])
def test_jupyterlab_shows_every_figure(name, jupyterlab, lab_browser, expected, out_dir):
    want = expected(name)
    page = lab_browser.new_page()
    _watch(page)
    try:
        workspace = f"crane-{name[:2]}"  # a fresh workspace: only this notebook open, the file browser shown
        B.goto(page, f"{jupyterlab.base}/lab/workspaces/{workspace}/tree/{name}?reset&token={jupyterlab.token}")
        page.locator(".jp-NotebookPanel:visible").first.wait_for(timeout=240_000)
        assert page.locator(".jp-FileBrowser:visible").count(), "the file browser is not open"
        B.run_all_cells(page)
        B.wait_kernel_idle(page, timeout_s=180)
        figures, problems = _check_page(page, want, out_dir, f"lab_{name[:2]}", lecture=False)
        _record("jupyterlab", name, len(figures))
        _screenshot(page, out_dir / f"jupyterlab_{name[:2]}.png")
        assert not problems, f"{name} in JupyterLab:\n  " + "\n  ".join(problems)
    finally:
        page.close()


@pytest.mark.parametrize("name", LECTURE_NOTEBOOKS, ids=[n[:2] for n in LECTURE_NOTEBOOKS])
def test_lecture_page_shows_every_figure(name, workbook, lecture_browser, expected, tmp_path, out_dir):
    want = expected(name, lecture=True)
    env = {"JUPYTER_PATH": str(LECTURE_TEMPLATE.parents[2])}
    with B.voila(workbook / name, tmp_path / "home", out_dir / f"lecture_{name[:2]}.log",
                 extra=["--theme=light", "--template=lecture"], env=env) as server:
        page = lecture_browser.new_page()
        _watch(page)
        try:
            B.goto(page, f"{server.base}/")  # not the load event: the page loads once the notebook ran
            B.poll(lambda: page.evaluate("() => !!document.querySelector('.jupyter-matplotlib-canvas-div, .crane-figure')"),
                   300, "the first figure on the lecture page", 0.3)
            B.poll(lambda: page.locator(".jupyter-matplotlib-canvas-div, .crane-figure").count() >= want["count"], 120,
                   f"{want['count']} figures on the lecture page", 0.5)
            figures, problems = _check_page(page, want, out_dir, f"lecture_{name[:2]}", lecture=True)
            _record("lecture", name, len(figures))
            _screenshot(page, out_dir / f"lecture_{name[:2]}.png")
            assert not problems, f"{name} on the lecture page:\n  " + "\n  ".join(problems)
        finally:
            page.close()


# -- the checker itself fails on what it must catch ------------------------------------------
def _png(pixels):
    import io

    buf = io.BytesIO()
    pixels.save(buf, format="PNG")
    return buf.getvalue()


def _info(**changes):
    info = {"index": 0, "kind": "canvas", "rect": {"left": 10, "right": 810, "top": 100, "bottom": 500,
                                                      "width": 800, "height": 400},
            "canvasPx": [800, 400], "cssScale": 1.0, "outputRight": 900, "outputOverflow": 0,
            "sliders": [{"label": "T", "span": 500}], "toolbarOverlapPx": 0}
    info.update(changes)
    return info


def test_the_checker_fails_on_a_blank_figure():
    from PIL import Image, ImageDraw

    blank = _png(Image.new("RGB", (800, 400), "white"))
    drawn = Image.new("RGB", (800, 400), "white")
    ImageDraw.Draw(drawn).line([(0, 399), (799, 0)], fill="black", width=3)
    ImageDraw.Draw(drawn).text((20, 20), "q1 [mm]", fill="black")
    assert any("blank" in p for p in B.figure_problems(_info(), blank, 700))
    assert B.figure_problems(_info(), _png(drawn), 700) == []


def test_the_checker_fails_on_a_cut_thumbnail_or_covered_figure():
    assert any("thumbnail" in p for p in B.figure_problems(_info(canvasPx=[0, 0], rect={
        "left": 0, "right": 0, "top": 0, "bottom": 0, "width": 0, "height": 0}), None, 700))
    png = _png(__import__("PIL.Image", fromlist=["Image"]).effect_noise((800, 400), 60))
    assert any("cut off" in p for p in B.figure_problems(_info(outputRight=700), png, 700))
    assert any("span" in p for p in B.figure_problems(_info(sliders=[{"label": "T", "span": 900}]), png, 700))
    assert any("toolbar" in p for p in B.figure_problems(_info(toolbarOverlapPx=120), png, 700))


def test_the_checker_sees_a_blank_canvas_in_a_real_page(lab_browser, tmp_path):
    """A page with one blank and one drawn canvas: the checker tells them apart."""
    html = tmp_path / "page.html"
    html.write_text("""<html><body><div class="jp-OutputArea-output">
      <div class="jupyter-matplotlib"><div class="jupyter-matplotlib-canvas-div"><canvas width=600 height=300></canvas></div></div>
      <div class="jupyter-matplotlib"><div class="jupyter-matplotlib-canvas-div"><canvas id=c width=600 height=300></canvas></div></div>
      </div><script>const g = document.getElementById('c').getContext('2d');
      g.fillStyle = '#fff'; g.fillRect(0, 0, 600, 300); g.strokeStyle = '#000'; g.lineWidth = 3;
      g.beginPath(); g.moveTo(0, 300); g.lineTo(600, 0); g.stroke(); g.font = '20px sans-serif';
      g.fillStyle = '#000'; g.fillText('Girder deflection q1 [mm]', 20, 40);</script></body></html>""")
    page = lab_browser.new_page()
    try:
        page.goto(html.as_uri())
        found = B.inspect_figures(page, tmp_path, "checker")
        verdicts = [B.figure_problems(i, png, found["visibleHeight"]) for i, png in
                    zip(found["figures"], found["screenshots"])]
        assert len(verdicts) == 2
        assert any("blank" in p for p in verdicts[0]), verdicts[0]
        assert verdicts[1] == [], verdicts[1]
    finally:
        page.close()
