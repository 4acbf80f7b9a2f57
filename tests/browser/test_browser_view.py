"""The live view's script (crane/notebook/figure_view.js) alone in Chromium, on a page with a
stand-in for the widget's model: what it does with what the kernel cannot translate.

- an artist the scene sends as Matplotlib's picture (``image`` item) is painted in its place,
  pixel for pixel, and the notice under the figure names it;
- an item of a kind this view does not know (a kernel newer than the page) is named under the
  figure, not lost in silence; the rest is painted;
- zoom, pan and home: the buttons choose the mode, a rectangle dragged with the mouse sends the
  zoom of the axes under it in the scene's pixels, a drag in pan mode the distance, a double-click
  home (the kernel's side: tests/notebook/test_figure_view.py).
"""
import base64
from contextlib import contextmanager
import functools
import http.server
import json
import shutil
import threading

import numpy as np
import pytest

import browser_support as B
from crane.figures.plotting import live_figure
from crane.figures.scene import figure_scene
from crane.notebook.figure_view import pack, scene_notice

pytestmark = pytest.mark.browser

PAGE = """<!doctype html><html><body><div id="el"></div><script type="module">
import view from './figure_view.js';
const data = await (await fetch('./scene.json')).json();
const buffers = data.buffers.map(b => Uint8Array.from(atob(b), c => c.charCodeAt(0)));
for (const item of data.scene.items) for (const key of ['xy', 'rgba'])
  if (item[key] && item[key].$buffer !== undefined) item[key] = buffers[item[key].$buffer];
const state = {first_scene: data.scene, notice: data.notice, inputs: []};
window.__sent = [];
const model = {get: k => state[k], on() {}, off() {}, send(m) { window.__sent.push(m); }};
view.render({model, el: document.getElementById('el')});
document.body.dataset.ready = '1';
</script></body></html>"""


@contextmanager
def served(folder):
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(folder))
    handler.log_message = lambda *a: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


def page_of(tmp_path, scene):
    items, buffers = pack(scene["items"])
    shutil.copy(B.ROOT / "crane" / "notebook" / "figure_view.js", tmp_path / "figure_view.js")
    (tmp_path / "index.html").write_text(PAGE)
    (tmp_path / "scene.json").write_text(json.dumps({
        "scene": {**{k: v for k, v in scene.items() if k != "items"}, "items": items, "frame": 1, "values": []},
        "buffers": [base64.b64encode(b).decode() for b in buffers], "notice": scene_notice(scene)}))


def painted(chromium, tmp_path):
    with served(tmp_path) as url, B.launch_browser(chromium) as browser:
        page = B.new_context(browser, {"width": 600, "height": 500}).new_page()
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(url + "/index.html")
        page.wait_for_selector("body[data-ready='1'] .crane-figure canvas", timeout=30_000)
        pixels = page.evaluate("""() => { const c = document.querySelector('.crane-figure canvas');
            return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data); }""")
        size = page.evaluate("() => { const c = document.querySelector('.crane-figure canvas'); return [c.height, c.width]; }")
        note = page.evaluate("() => document.querySelector('.crane-figure-note').textContent")
        page.screenshot(path=str(tmp_path / "page.png"))
        return np.array(pixels, dtype=np.uint8).reshape(*size, 4), note, errors


def test_a_picture_item_is_painted_in_place_and_named(chromium, tmp_path):
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    ax.imshow(np.eye(3), cmap="gray_r", interpolation="nearest")
    fig.canvas.draw()
    scene = figure_scene(fig)
    (image,) = [i for i in scene["items"] if i["k"] == "image"]
    page_of(tmp_path, scene)
    pixels, note, errors = painted(chromium, tmp_path)
    assert errors == []
    expected = np.frombuffer(image["rgba"], dtype=np.uint8).reshape(image["h"], image["w"], 4)
    x, y = int(image["x"]), int(image["y"])
    shown = pixels[y:y + image["h"], x:x + image["w"], :3].astype(int)
    # the same pixels where the picture is opaque, inside the spines the view draws over it
    inner, want = shown[3:-3, 3:-3], expected[3:-3, 3:-3]
    opaque = want[..., 3] == 255
    assert opaque.mean() > 0.9
    assert np.abs(inner[opaque] - want[..., :3][opaque]).max() <= 2
    assert note == "Drawn by Matplotlib as a still picture, not live: AxesImage (no translation for its kind)."


def test_an_unknown_item_is_named_and_the_rest_painted(chromium, tmp_path):
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    ax.plot([0, 1], [0, 1], color="red", linewidth=4)
    scene = figure_scene(fig)
    scene["items"].append({"k": "hologram"})
    page_of(tmp_path, scene)
    pixels, note, errors = painted(chromium, tmp_path)
    assert errors == []
    red = (pixels[..., 0] > 200) & (pixels[..., 1] < 60) & (pixels[..., 2] < 60)
    assert red.sum() > 200  # the line is there
    assert note == "Not drawn by this view (reload the page): hologram."


def test_zoom_pan_and_home_send_what_the_hand_did(chromium, tmp_path):
    fig, axes = live_figure(1, 2, figsize=(6, 3))
    for ax in axes:
        ax.plot([0, 1], [0, 1])
    fig.canvas.draw()
    scene = figure_scene(fig)
    page_of(tmp_path, scene)
    right = scene["axes"][1]
    with served(tmp_path) as url, B.launch_browser(chromium) as browser:
        page = B.new_context(browser, {"width": 800, "height": 500}).new_page()
        page.goto(url + "/index.html")
        page.wait_for_selector("body[data-ready='1'] .crane-figure canvas", timeout=30_000)
        origin = page.evaluate("() => { const r = document.querySelector('.crane-figure canvas').getBoundingClientRect(); return [r.left, r.top]; }")
        at = lambda x, y: (origin[0] + x, origin[1] + y)  # noqa: E731 - scene pixels to the page's
        sent = lambda: page.evaluate("() => window.__sent.filter(m => m.kind !== 'resend')")  # noqa: E731
        # without a mode a drag does nothing (a student scrolling past is not zooming)
        x0, y0 = right[0] + 20, right[1] + 20
        page.mouse.move(*at(x0, y0)); page.mouse.down(); page.mouse.move(*at(x0 + 60, y0 + 40)); page.mouse.up()
        assert sent() == []
        page.click("button[data-tool=zoom]")
        assert page.evaluate("() => document.querySelector('.crane-figure').dataset.mode") == "zoom"
        page.mouse.move(*at(x0, y0)); page.mouse.down()
        page.mouse.move(*at(x0 + 30, y0 + 20), steps=3); page.mouse.move(*at(x0 + 60, y0 + 40), steps=3)
        shown = page.evaluate("() => [...document.querySelectorAll('.crane-figure div')].some(d => d.style.border.includes('dashed') && d.style.display === 'block')")
        page.mouse.up()
        (zoom,) = sent()
        assert shown, "no rectangle while dragging"
        assert zoom["kind"] == "zoom" and zoom["axes"] == 1
        assert zoom["box"] == pytest.approx([x0, y0, x0 + 60, y0 + 40], abs=1.0)
        page.click("button[data-tool=pan]")
        page.mouse.move(*at(x0, y0)); page.mouse.down(); page.mouse.move(*at(x0 + 25, y0 - 10), steps=4); page.mouse.up()
        pans = [m for m in sent() if m["kind"] == "pan"]
        assert pans and all(m["axes"] == 1 for m in pans)
        assert np.sum([m["by"] for m in pans], axis=0) == pytest.approx([25, -10], abs=1.0)
        page.mouse.dblclick(*at(x0, y0))
        assert sent()[-1] == {"kind": "home", "axes": 1}
        page.click("button[data-tool=home]")
        assert sent()[-1] == {"kind": "home", "axes": -1}
        page.screenshot(path=str(tmp_path / "tools.png"))
