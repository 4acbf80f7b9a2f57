"""The book: every notebook executed into static HTML pages and one PDF (``scripts/book.py``).

The test builds the book as ``bash scripts/book.sh`` does (into ``build/book``, ignored by
git; a build with nothing changed is quick) and checks what a reader without a kernel gets:

- every notebook ``notebooks/[0-9][0-9]_*.ipynb`` has its page, linked from the contents and
  to the pages before and after it, with a link to the notebook to run it;
- on each page, as many pictures in the outputs as the notebook displays figures (counted
  from its executed run: the canvases and live figures in its widget state, and its images),
  none blank, none missing, every equation typeset by MathJax without an error;
- the pages ask nothing from outside localhost (every request of Chromium is recorded), and
  no link or resource of a page is broken;
- the PDF has a title page, the contents with each notebook's page, every notebook, and at
  least as many embedded pictures as the notebooks display figures, at print resolution.
"""
import io
import json
import os
from pathlib import Path
import re
import subprocess
import sys
import time
from urllib.parse import unquote, urlparse

import pytest

import browser_support as bs

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
OUT = ROOT / "build" / "book"
HTML = OUT / "html"
PDF = OUT / "crane-dynamics.pdf"
LOCAL_HOSTS = {"127.0.0.1", "localhost", "::1", "[::1]"}
#: A figure's picture: at least this many pixels wide (a figure 8.8 in wide at 200 dpi has 1760)
MIN_PICTURE_PX = 1000

pytestmark = [pytest.mark.book, pytest.mark.browser]


@pytest.fixture(scope="module")
def book(chromium):
    """Build the book; returns the build's time [s] and output."""
    env = {**os.environ, "CRANE_CHROMIUM": str(chromium), "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "book.py")], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=1800)
    seconds = time.perf_counter() - start
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    print(f"\nbook built in {seconds:.0f} s:\n{proc.stdout}")
    return {"seconds": seconds, "stdout": proc.stdout}


@pytest.fixture(scope="module")
def expected(book):
    """Figures each notebook displays, from its executed run in the book's cache."""
    import nbformat
    from jupyter_cache import get_cache

    cache = get_cache(OUT / "jupyter_cache")
    counts = {}
    for path in NOTEBOOKS:
        staged = nbformat.read(OUT / "src" / "notebooks" / path.name, as_version=4)
        record = cache.match_cache_notebook(staged)
        nb = cache.get_cache_bundle(record.pk).nb
        counts[path.stem] = bs.count_figures(nb)
    return counts


PAGE_SCRIPT = r"""
() => {
  const imgs = [...document.querySelectorAll('article .cell_output img')];
  imgs.forEach((el, i) => el.setAttribute('data-book-fig', String(i)));
  return {
    pictures: imgs.map(el => ({w: el.naturalWidth, h: el.naturalHeight, complete: el.complete,
                               shown: el.getBoundingClientRect().width})),
    links: [...document.querySelectorAll('a[href]')].map(a => a.getAttribute('href')),
    resources: [...document.querySelectorAll('img[src], script[src], link[href]')].map(
        e => e.getAttribute('src') || e.getAttribute('href')),
    next: (document.querySelector('a.right-next') || {}).getAttribute?.('href') || null,
    prev: (document.querySelector('a.left-prev') || {}).getAttribute?.('href') || null,
    math: document.querySelectorAll('mjx-container').length,
    mathErrors: document.querySelectorAll('mjx-merror, [data-mjx-error]').length,
    downloads: [...document.querySelectorAll('a.download, a[download]')].map(a => a.getAttribute('href')),
    title: (document.querySelector('article h1') || {}).textContent || '',
  };
}
"""


def _broken(page_file, hrefs):
    """Local links and resources of a page that lead nowhere (a missing file or anchor)."""
    broken = []
    for href in hrefs:
        url = urlparse(href)
        if url.scheme or href.startswith("//") or href.startswith("mailto:"):
            continue  # checked by the request log, not a file
        target = page_file if not url.path else (page_file.parent / unquote(url.path)).resolve()
        if target.is_dir():
            target = target / "index.html"
        if not target.exists():
            broken.append(href)
        elif url.fragment and target.suffix == ".html":
            html = target.read_text(encoding="utf-8")
            if not re.search(r'id="%s"' % re.escape(unquote(url.fragment)), html):
                broken.append(href)
    return broken


def test_book_pages(book, expected, chromium, out_dir):
    """Each notebook's page: its figures as pictures, none blank; offline; no broken link."""
    from playwright.sync_api import sync_playwright

    sys.path.insert(0, str(ROOT / "book"))
    from print import serving

    requests, problems, report = [], [], {}
    with serving(HTML) as base, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(chromium), headless=True, args=bs.CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.on("request", lambda r: requests.append(r.url))
            failed = []
            page.on("requestfailed", lambda r: failed.append(r.url))
            page.on("response", lambda r: failed.append(f"{r.status} {r.url}") if r.status >= 400 else None)
            page.goto(f"{base}/index.html", wait_until="load")
            index = page.evaluate(PAGE_SCRIPT)
            problems += [f"index: broken link {h}" for h in _broken(HTML / "index.html", index["links"] + index["resources"])]
            for k, path in enumerate(NOTEBOOKS):
                name = f"notebooks/{path.stem}.html"
                if not any(h.split("#")[0] == name for h in index["links"]):
                    problems.append(f"index: no link to {name}")
                page.goto(f"{base}/{name}", wait_until="load")
                page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
                page.evaluate("() => MathJax.startup.promise")
                info = page.evaluate(PAGE_SCRIPT)
                pics = info["pictures"]
                report[path.stem] = {"figures": expected[path.stem], "pictures": len(pics), "equations": info["math"]}
                if len(pics) != expected[path.stem]:
                    problems.append(f"{path.stem}: {len(pics)} pictures on the page, the notebook displays "
                                    f"{expected[path.stem]} figures")
                for i, pic in enumerate(pics):
                    if not pic["complete"] or pic["w"] < MIN_PICTURE_PX:
                        problems.append(f"{path.stem}: picture {i} missing or small: {pic}")
                        continue
                    shot = page.locator(f"[data-book-fig='{i}']").screenshot(animations="disabled")
                    (out_dir / f"book_{path.stem}_fig{i}.png").write_bytes(shot)
                    spread = bs.grey_spread(shot)
                    if spread < bs.BLANK_STD:
                        problems.append(f"{path.stem}: picture {i} is blank (grey levels vary by {spread:.1f})")
                if info["mathErrors"]:
                    problems.append(f"{path.stem}: {info['mathErrors']} equations MathJax could not typeset")
                if not info["math"]:
                    problems.append(f"{path.stem}: no equation typeset")
                problems += [f"{path.stem}: broken link {h}" for h in
                             _broken(HTML / name, info["links"] + info["resources"])]
                want_next = f"{NOTEBOOKS[k + 1].stem}.html" if k + 1 < len(NOTEBOOKS) else None
                if want_next and info["next"] != want_next:
                    problems.append(f"{path.stem}: the next page is {info['next']}, not {want_next}")
                if k and info["prev"] != f"{NOTEBOOKS[k - 1].stem}.html":
                    problems.append(f"{path.stem}: the page before is {info['prev']}")
                if not any(d.endswith(path.name) for d in info["downloads"]):
                    problems.append(f"{path.stem}: no link to the notebook to run it ({info['downloads']})")
            page.screenshot(path=str(out_dir / "book_last_page.png"))
        finally:
            browser.close()
    outside = [u for u in requests if urlparse(u).scheme in ("http", "https", "ws", "wss")
               and urlparse(u).hostname not in LOCAL_HOSTS]
    log = {"requests": requests, "outside": outside, "failed": failed, "pages": report}
    (out_dir / "book_requests.json").write_text(json.dumps(log, indent=1))
    print("\npictures per page:", json.dumps(report))
    print(f"requests: {len(requests)}, outside localhost: {outside}, failed: {failed}")
    problems += [f"request outside localhost: {u}" for u in outside]
    problems += [f"failed request: {u}" for u in failed]
    assert not problems, "\n".join(problems)


def _plain(text):
    """Text with ligatures as letters (the PDF's "ﬀ"), typographic quotes as typed ones (MyST turns
    ' into ’) and single spaces."""
    import unicodedata

    text = unicodedata.normalize("NFKC", text)
    return " ".join(text.replace("\u2019", "'").replace("\u2018", "'").split())


def test_book_pdf(book, expected):
    """The PDF: title page, contents with page numbers, every notebook, every figure at print resolution."""
    from pypdf import PdfReader

    reader = PdfReader(io.BytesIO(PDF.read_bytes()))
    texts = {}

    def text(i):  # the text of page i (0-based), read when needed (pypdf takes a while a page)
        if i not in texts:
            texts[i] = " ".join((reader.pages[i].extract_text() or "").split())
        return texts[i]

    assert "Bridge crane dynamics" in text(0), text(0)[:200]
    total = len(reader.pages)
    # the title page unnumbered, every other page "n / total" at its foot (the title page is page 1)
    assert not re.search(r"\b1 / %d\b" % total, text(0)), text(0)[-200:]
    for i in (1, 2, total // 2, total - 1):
        assert re.search(r"\b%d / %d\b" % (i + 1, total), text(i)), f"page {i + 1}: {text(i)[:200]}"
    contents = next((i for i in range(4) if "Contents" in text(i)), None)
    assert contents is not None, "no contents page"
    outline = {}

    def walk(items):
        for item in items:
            if isinstance(item, list):
                walk(item)
            else:
                outline.setdefault(" ".join(str(item.title).split()), reader.get_destination_page_number(item) + 1)

    walk(reader.outline)
    pictures, problems = [], []
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text(encoding="utf-8"))
        title = " ".join("".join(nb["cells"][0]["source"]).splitlines()[0].lstrip("# ").split())
        number = title.split(" · ")[0]  # "02": each chapter's heading starts with its number
        # MathJax's SVG carries no text: compare the title's words before any $...$
        words = _plain(title.split("$")[0])[:28].strip()
        start = next((n for t, n in outline.items() if _plain(t).startswith(f"{number} · ")), None)
        if start is None:
            problems.append(f"{path.stem}: not in the PDF's outline ({number} · ...)")
            continue
        if words not in _plain(text(start - 1)):
            problems.append(f"{path.stem}: its title ({words!r}) is not on page {start}")
        if not re.search(re.escape(words) + r".*?\b%d\b" % start, _plain(text(contents))):
            problems.append(f"{path.stem}: the contents do not give page {start}")
    seen = set()
    for page in reader.pages:  # the image objects of each page, not decoded: their size in pixels
        xobjects = (page.get("/Resources") or {}).get("/XObject") or {}
        for name in xobjects:
            ref = xobjects.raw_get(name)
            obj = xobjects[name].get_object()
            key = getattr(ref, "idnum", id(obj))
            if obj.get("/Subtype") == "/Image" and key not in seen:
                seen.add(key)
                pictures.append((int(obj["/Width"]), int(obj["/Height"])))
    figures = [s for s in pictures if s[0] >= MIN_PICTURE_PX]
    print(f"\nPDF: {len(reader.pages)} pages, {len(pictures)} images, {len(figures)} of them "
          f">= {MIN_PICTURE_PX} px wide; figures in the notebooks: {sum(expected.values())}")
    if len(figures) < sum(expected.values()):
        problems.append(f"{len(figures)} figures at print resolution in the PDF, the notebooks display "
                        f"{sum(expected.values())}")
    assert not problems, "\n".join(problems)
