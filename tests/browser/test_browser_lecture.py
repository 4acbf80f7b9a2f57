"""The lecture page on a projector: notebooks 06, 07 and 08 served as ``scripts/lecture.sh`` serves
them (Voila, the ``lecture`` template), in Chromium at 1280 x 720 and at 1920 x 1080.

What it measures, on each page and screen:

- **the figures use the screen**: each live figure is as wide as its output area (at least
  ``FILL`` of it), or as tall as the screen leaves below the controls above it, and never wider
  than the output area (no figure cut at the right);
- **text inside figures at least the page's body text**: the smallest text of each live figure,
  in CSS pixels on screen (its size in the figure's scene times the view's scale), against the
  computed ``font-size`` of the page's body;
- **only what the audience needs**: no export bar or Export button is visible, no cell tagged
  ``lecture-hide`` (06's frame table with round-off, its summary in Python's field names), no
  Python field name or e-notation round-off in the page's text, no lecturer's sentence; the cells
  tagged ``lecture-note`` are hidden, the "Notes" button shows them and hides them again;
- **a page to move through**: PageDown (a presenter's clicker) and the buttons at the bottom
  right move to the next heading or explorer, at the top of the screen, or one screen on,
  whichever is nearer: no step moves more than a screen, every heading and explorer comes to the
  top; PageUp moves back. An explorer brought to the top and left alone for a moment has none
  of its figure or tools under those buttons (they fade away at rest). The steps and each
  section's height (heading to heading) against the screen go to ``lecture_sections_<nb>.txt``,
  reported, not asserted.

Screenshots (the first explorer in view) go to ``test-output/browser/lecture_<nb>_<screen>.png``.
"""
import re
import time

import pytest

import browser_support as B

pytestmark = pytest.mark.browser

LECTURE_TEMPLATE = B.ROOT / "share" / "jupyter" / "voila" / "templates" / "lecture"
NOTEBOOKS = ["06_lifting_start.ipynb", "07_braking_lowering.ipynb", "08_dynamic_factor.ipynb"]
SCREENS = {"1280x720": {"width": 1280, "height": 720}, "1920x1080": {"width": 1920, "height": 1080}}
#: How long the lecture page may take to show its first figure [s] (Voila runs the notebook first).
LOAD_WAIT_S = 900
#: A figure fills its output area's width when it takes at least this share of it [-].
FILL = 0.9
#: What the audience must not read: Python field names of a summary, round-off in e-notation
#: (``-7.133133e-17``; a readout's ``2.28e-06 mm`` is a value, not round-off).
CODE_TEXT = re.compile(r"\b(q1_static_m|holding_force_max_N|t_q1_max_s|psi_girder)\b|\d\.\d{4,}e[-+]\d\d")

MEASURE = r"""
() => {
  const visible = e => !!(e.offsetParent !== null && e.getClientRects().length);
  const body = parseFloat(getComputedStyle(document.body).fontSize);
  const figures = [...document.querySelectorAll('.crane-figure')].map(box => {
    const scene = box.__craneScene || {items: []};
    const scale = Number(box.dataset.scale || 1);
    const sizes = [];
    for (const item of scene.items) {
      if (item.k === 'text' && item.lines && item.lines.length) sizes.push(item.size);
      if (item.k === 'legend' && item.entries && item.entries.length) sizes.push(item.text_size || item.size);
    }
    const out = box.closest('.jp-OutputArea-output');
    const r = box.getBoundingClientRect();
    const host = box.parentElement;  // the view's element in the explorer's box
    let above = 0;
    for (let n = host && host.previousElementSibling; n; n = n.previousElementSibling) above += n.offsetHeight;
    return {scale, width: r.width, height: r.height, outWidth: out ? out.clientWidth : 0,
            above, minTextPx: sizes.length ? Math.min(...sizes) * scale : null};
  });
  const exports = [...document.querySelectorAll('.crane-export, button')]
    .filter(e => visible(e) && (e.classList.contains('crane-export') || /^\s*Export/.test(e.textContent)));
  const hidden = [...document.querySelectorAll('.celltag_lecture-hide')].filter(visible);
  const notes = [...document.querySelectorAll('.celltag_lecture-note')];
  return {body, figures, innerHeight: window.innerHeight, exportsShown: exports.length,
          hiddenShown: hidden.length, notes: notes.length, notesShown: notes.filter(visible).length,
          text: document.body.innerText};
}
"""


@pytest.fixture(scope="module")
def browser(chromium):
    with B.launch_browser(chromium) as browser:
        yield browser


def _problems(found, screen):
    problems = []
    if not found["figures"]:
        problems.append("no live figure on the page")
    for k, f in enumerate(found["figures"]):
        tall = f["height"] >= 0.85 * (found["innerHeight"] - f["above"] - 50)
        if f["width"] < FILL * f["outWidth"] and not tall:
            problems.append(f"figure {k} is {f['width']:.0f} px wide in an output of {f['outWidth']} px "
                            f"and {f['height']:.0f} px tall on a {screen} screen: it does not use the screen")
        if f["width"] > f["outWidth"] + 1:
            problems.append(f"figure {k} is {f['width']:.0f} px wide, wider than its output ({f['outWidth']} px)")
        if f["minTextPx"] is not None and f["minTextPx"] < found["body"] - 0.01:
            problems.append(f"figure {k}: smallest text {f['minTextPx']:.1f} px on screen, below the page's "
                            f"body text {found['body']:.1f} px")
    if found["exportsShown"]:
        problems.append(f"{found['exportsShown']} export bars or Export buttons shown")
    if found["hiddenShown"]:
        problems.append(f"{found['hiddenShown']} cells tagged lecture-hide shown")
    if found["notesShown"]:
        problems.append(f"{found['notesShown']} lecturer's notes shown before the Notes button was pressed")
    code = sorted(set(m.group(0) for m in CODE_TEXT.finditer(found["text"])))
    if code:
        problems.append(f"code names or round-off on the page: {code}")
    if "lecturer's notebook" in found["text"]:
        problems.append("the lecturer's sentence is on the page")
    return problems


@pytest.mark.parametrize("name", NOTEBOOKS, ids=[n[:2] for n in NOTEBOOKS])
def test_lecture_page_on_a_projector(name, workbook, browser, tmp_path, out_dir):
    env = {"JUPYTER_PATH": str(LECTURE_TEMPLATE.parents[2])}
    problems = []
    with B.voila(workbook / name, tmp_path / "home", out_dir / f"lecture_projector_{name[:2]}.log",
                 extra=["--theme=light", "--template=lecture"], env=env) as server:
        for screen, size in SCREENS.items():
            context = B.new_context(browser, size)
            page = context.new_page()
            try:
                B.goto(page, f"{server.base}/")
                # Voila shows the page once the whole notebook ran: 08 (sweeps, maps) took over 300 s
                # beside two CPU-bound processes; a wait on the state, so no slower when idle
                B.poll(lambda: page.evaluate("() => !!document.querySelector('.crane-figure')"), LOAD_WAIT_S,
                       "the first figure on the lecture page", 0.3)
                B.wait_figures_quiet(page, quiet_s=1.0, timeout_s=60)
                time.sleep(0.5)  # the views' last fit after the page's layout settled
                found = page.evaluate(MEASURE)
                problems += [f"{screen}: {p}" for p in _problems(found, screen)]
                if found["notes"]:
                    toggle = page.locator(".crane-notes-toggle")
                    toggle.click()
                    shown = page.evaluate(MEASURE)["notesShown"]
                    toggle.click()
                    again = page.evaluate(MEASURE)["notesShown"]
                    if shown != found["notes"] or again:
                        problems.append(f"{screen}: the Notes button showed {shown} of {found['notes']} notes, "
                                        f"then left {again} shown")
                else:
                    problems.append(f"{screen}: no cell tagged lecture-note on the page")
                problems += [f"{screen}: {p}" for p in _sections(page, out_dir / f"lecture_sections_{name[:2]}.txt",
                                                                 screen)]
                problems += [f"{screen}: {p}" for p in _under_bar(page.evaluate(UNDER_BAR, REST_MS), screen)]
                page.evaluate("() => { const s = document.querySelector('.widget-slider, .crane-figure');"
                              " if (s) s.scrollIntoView({block: 'start'}); }")
                time.sleep(0.5)
                shot = out_dir / f"lecture_{name[:2]}_{screen}.png"
                page.screenshot(path=shot)
            finally:
                page.close()
                context.close()
    assert not problems, f"{name} on the lecture page:\n  " + "\n  ".join(problems)


#: Each explorer brought to the top of the screen and left there for a moment: whether its figure
#: or the figure's tools are under the section buttons fixed at the bottom of the screen, while
#: these are visible (they fade away at rest; CSS pixels, the window's).
UNDER_BAR = r"""
async (restMs) => {
  const bar = document.querySelector('.crane-sections');
  if (!bar) return {error: 'no section buttons'};
  const out = [];
  for (const f of document.querySelectorAll('.crane-figure')) {
    const area = f.closest('.jp-OutputArea-output') || f;
    area.scrollIntoView({block: 'start'});
    await new Promise(r => setTimeout(r, restMs));
    // the tools' buttons, not their row: it spans the width, the buttons sit at its left
    const buttons = [...f.parentElement.querySelectorAll('.crane-figure-tools button')].map(e => e.getBoundingClientRect());
    const c = f.querySelector('canvas').getBoundingClientRect();
    const b = bar.getBoundingClientRect(), top = area.getBoundingClientRect().top;
    const hit = r => r.bottom > b.top && r.top < b.bottom && r.right > b.left && r.left < b.right;
    const opacity = Number(getComputedStyle(bar).opacity);
    out.push({top, barTop: b.top, opacity, covered: opacity > 0.05 && (hit(c) || buttons.some(hit))});
  }
  return {explorers: out};
}
"""
#: How long the page is left alone before :data:`UNDER_BAR` looks [ms]: the buttons' rest (2 s)
#: and their fading (0.4 s), with a margin.
REST_MS = 2800


def _under_bar(found, screen):
    """Problems of :data:`UNDER_BAR`'s measurement: a figure or its tools under the visible section
    buttons, with the explorer at the top of the screen and the page at rest."""
    if "error" in found:
        return [found["error"]]
    return [f"explorer {k} at the top of a {screen} screen, at rest: its figure or tools run under the "
            f"section buttons (from {e['barTop']:.0f} px; opacity {e['opacity']:.2f})"
            for k, e in enumerate(found["explorers"]) if e["covered"] and abs(e["top"]) <= 30]


STOPS = r"""
() => {
  const shown = e => e.offsetParent !== null;
  const heads = [...document.querySelectorAll('.jp-RenderedMarkdown h1, .jp-RenderedMarkdown h2, .jp-RenderedMarkdown h3')]
    .filter(shown);
  let box = heads.length ? heads[0].parentElement : document.body;
  for (; box && box !== document.body; box = box.parentElement) {
    const y = getComputedStyle(box).overflowY;
    if ((y === 'auto' || y === 'scroll') && box.scrollHeight > box.clientHeight + 1) break;
  }
  const scroller = box && box !== document.body ? box : document.scrollingElement;
  const base = scroller === document.scrollingElement ? 0 : scroller.getBoundingClientRect().top;
  const explorers = [...document.querySelectorAll('.crane-figure')].map(f => f.closest('.jp-OutputArea-output') || f)
    .filter(shown);
  const stop = (e, kind) => ({kind, text: kind === 'heading' ? e.textContent.replace(/\u00b6/g, '').trim() : 'explorer',
                              top: e.getBoundingClientRect().top - base});
  return {scroll: scroller.scrollTop, height: Math.min(scroller.clientHeight, window.innerHeight),
          end: scroller.scrollHeight, stops: [...heads.map(h => stop(h, 'heading')),
                                             ...explorers.map(e => stop(e, 'explorer'))]};
}
"""


def _sections(page, report, screen):
    """From the top, PageDown to the end: no step moves more than a screen, and every heading and
    every explorer comes to the top of the screen at some step (or is on the last screen); PageUp
    moves back. The steps and the sections' heights go to ``report``."""
    problems = []
    page.evaluate("() => { document.activeElement && document.activeElement.blur(); }")
    first = page.evaluate(STOPS)
    page.evaluate("() => { for (const e of [document.scrollingElement, ...document.querySelectorAll('*')])"
                  " if (e.scrollTop) e.scrollTop = 0; }")
    first = page.evaluate(STOPS)
    at_top, views, last = set(), [], first
    for _ in range(120):
        page.keyboard.press("PageDown")
        time.sleep(0.15)
        now = page.evaluate(STOPS)
        step = now["scroll"] - last["scroll"]
        if step <= 0.5:
            break
        views.append(now["scroll"])
        if step > now["height"] + 1:
            problems.append(f"PageDown moved {step:.0f} px, more than the screen's {now['height']} px")
        at_top |= {k for k, s in enumerate(now["stops"]) if abs(s["top"]) <= 30}
        last = now
    final = last
    missed = [s["text"] for k, s in enumerate(final["stops"])
              if k not in at_top and not (0 <= s["top"] < final["height"]) and s["top"] > 30]
    if not views:
        problems.append("PageDown did not move the page")
    if missed:
        problems.append(f"PageDown passed these without bringing them to the top: {missed[:4]}")
    page.keyboard.press("PageUp")
    time.sleep(0.15)
    if page.evaluate(STOPS)["scroll"] >= final["scroll"]:
        problems.append("PageUp did not move the page back")
    heads = sorted((s for s in first["stops"] if s["kind"] == "heading"), key=lambda s: s["top"])
    tops = [s["top"] for s in heads] + [first["end"]]
    with open(report, "a", encoding="utf-8") as out:
        out.write(f"{screen}: {len(views)} PageDown steps from the top to the end\n")
        for h, a, b in zip(heads, tops, tops[1:]):
            out.write(f"{screen}  {b - a:6.0f} px {'fits' if b - a <= first['height'] else 'taller than the screen':>24}"
                      f"  {h['text']}\n")
    return problems


def test_the_check_of_the_section_buttons_fails_on_a_figure_under_them():
    at_top = {"top": 0.0, "barTop": 687.0, "opacity": 0.85, "covered": True}
    assert "run under the section buttons" in " ".join(_under_bar({"explorers": [at_top]}, "1280x720"))
    faded = {**at_top, "opacity": 0.0, "covered": False}
    elsewhere = {**at_top, "top": 400.0}  # not at the top: the student scrolled on
    assert _under_bar({"explorers": [faded, elsewhere]}, "1280x720") == []


def test_the_projector_checks_fail_on_what_they_must_catch():
    """A small figure with small text, an export bar, a hidden cell and code names shown: each found."""
    found = {"body": 18.0, "innerHeight": 720, "exportsShown": 1, "hiddenShown": 1, "notes": 1, "notesShown": 1,
             "text": "q1_static_m -7.133133e-17 It is the lecturer's notebook",
             "figures": [{"scale": 1.0, "width": 880, "height": 420, "outWidth": 1200, "above": 100,
                          "minTextPx": 14.6}]}
    problems = " ".join(_problems(found, "1280x720"))
    for what in ("does not use the screen", "below the page's body text", "export bars", "lecture-hide",
                 "before the Notes button", "q1_static_m", "e-17", "lecturer's sentence"):
        assert what in problems, what
    good = {**found, "exportsShown": 0, "hiddenShown": 0, "notesShown": 0, "text": "peak 1.911 mm",
            "figures": [{"scale": 1.0, "width": 1188, "height": 483, "outWidth": 1200, "above": 100,
                         "minTextPx": 18.75}]}
    assert _problems(good, "1280x720") == []
