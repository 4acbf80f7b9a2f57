"""Print the book's one-page HTML (Sphinx ``singlehtml``) to a PDF with headless Chromium.

Why Chromium and not LaTeX: the browser the workbook's tests already drive prints
exactly the pages of the HTML build (the same outputs, the same MathJax), while a
LaTeX build needs a TeX distribution of about a gigabyte and renders the
notebooks' HTML tables and widgets' pictures differently.

The page is served from 127.0.0.1 (nothing else is requested: the requests are
recorded and any other host fails the print). Before printing: MathJax has
typeset every equation (SVG paths, vector in the PDF), every picture is loaded,
a title page and a contents page are made, each chapter starts on a new page.
A first print finds the page of each chapter (Chromium's PDF outline, read with
pypdf); the next prints those numbers into the contents, and the print is
repeated until the outline of the last print has the pages its contents give
(at most :data:`MAX_PRINTS`; Chromium can lay the same page out in two ways by
turns, print after print, so that the third print is the one that holds). Every
page but the title page has its number at the foot ("n / total", the title page
counted as page 1), from CSS page-margin boxes (``@page { @bottom-center }``,
Chromium 131 and later): Chromium's own footer template would number every page.
"""
from contextlib import contextmanager
import functools
import http.server
import io
import os
from pathlib import Path
import threading
from urllib.parse import urlparse

#: Where Chromium may go: the book's own server.
LOCAL_HOSTS = {"127.0.0.1", "localhost", "::1", "[::1]"}
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-dev-shm-usage"]
#: Prints at most, until the contents' page numbers are those of the print (two when the layout holds).
MAX_PRINTS = 5
#: A4; the margins and the page numbers are the print style's (:data:`STYLE`, ``@page``).
PDF_OPTIONS = dict(format="A4", print_background=True, display_header_footer=False, prefer_css_page_size=True)

#: Title page (the index's title and text), contents (its toctree, on a page of its own, a page
#: number for each entry), each chapter on a new page; returns the chapters' titles and anchors.
PREPARE = r"""
() => {
  const article = document.querySelector('article.bd-article') || document.body;
  const first = article.querySelector('section');
  if (first) first.classList.add('crane-title-page');
  // singlehtml puts each document of a toctree into the toctree's place, after a <span id="document-...">
  const anchors = [...article.querySelectorAll('.toctree-wrapper > span[id^="document-"]')];
  const nav = document.createElement('nav');
  nav.className = 'crane-contents';
  nav.innerHTML = '<h2>Contents</h2><ul></ul>';
  const list = nav.querySelector('ul');
  const chapters = [];
  for (const anchor of anchors) {
    const section = anchor.nextElementSibling;
    if (!section || section.tagName !== 'SECTION') continue;
    section.classList.add('crane-chapter');
    const heading = section.querySelector('h1, h2, h3');
    const title = heading.textContent.replace(/[#¶]\s*$/, '').trim();
    const li = document.createElement('li');
    li.innerHTML = `<a href="#${section.id}"></a><span class="crane-page" data-chapter="${chapters.length}"></span>`;
    li.querySelector('a').innerHTML = heading.innerHTML;
    li.querySelectorAll('.headerlink').forEach(e => e.remove());
    list.appendChild(li);
    chapters.push({id: section.id, title});
  }
  const wrapper = article.querySelector('.toctree-wrapper');
  (wrapper || article.lastElementChild).before(nav);
  return chapters;
}
"""

STYLE = r"""
@page {
  size: A4; margin: 16mm 15mm 18mm 15mm;
  @bottom-center { content: counter(page) " / " counter(pages); font-family: sans-serif; font-size: 9px;
                   color: #555; }
}
@page :first { @bottom-center { content: none; } }
.crane-title-page > h1 { display: block !important; font-size: 2.4em; margin-top: 35mm; }
.onlyprint { display: none !important; }
.crane-contents { break-before: page; }
.crane-contents ul { list-style: none; padding-left: 0; }
.crane-contents li { display: flex; gap: 0.5em; margin: 0.45em 0; }
.crane-contents li a { flex: 1; color: inherit; text-decoration: none; }
.crane-contents .crane-page { min-width: 3em; text-align: right; }
.crane-chapter { break-before: page; }
"""


def find_chromium():
    """``$CRANE_CHROMIUM``, Debian's /usr/bin/chromium, else None (Playwright's own Chromium)."""
    for candidate in (os.environ.get("CRANE_CHROMIUM"), "/usr/bin/chromium"):
        if candidate and Path(candidate).exists():
            return candidate
    return None


@contextmanager
def serving(folder):
    """An HTTP server of ``folder`` on 127.0.0.1 (a free port); yields its base URL."""
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(folder)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


def wait_ready(page, timeout_ms=120_000):
    """Until MathJax has typeset the page and every picture is loaded."""
    page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                           timeout=timeout_ms)
    page.evaluate("() => MathJax.startup.promise.then(() => MathJax.typesetPromise ? MathJax.typesetPromise() : null)")
    page.wait_for_function("() => [...document.images].every(i => i.complete && i.naturalWidth > 0)",
                           timeout=timeout_ms)


def chapter_pages(pdf_bytes, chapters):
    """Page number (1-based) of each chapter, from the PDF's outline: the chapters in order, each the
    first heading after the one before with its title (or, where MathJax's symbols make the
    outline's text differ, the start of its title)."""
    from pypdf import PdfReader

    reader = PdfReader(io.BytesIO(pdf_bytes))
    entries = []

    def walk(items):
        for item in items:
            if isinstance(item, list):
                walk(item)
            else:
                entries.append((" ".join(str(item.title).split()), reader.get_destination_page_number(item) + 1))

    walk(reader.outline)
    pages, k = [], 0
    for ch in chapters:
        title = " ".join(ch["title"].split())
        found = next((j for j in range(k, len(entries)) if entries[j][0] == title), None)
        if found is None:
            found = next((j for j in range(k, len(entries)) if entries[j][0][:20] == title[:20]), None)
        pages.append(None if found is None else entries[found][1])
        k = k if found is None else found + 1
    return pages


def print_book(index_html, pdf_path, executable=None):
    """Print ``index_html`` (a singlehtml build) to ``pdf_path``; returns {pages, images, prints, chapters,
    requests}."""
    from playwright.sync_api import sync_playwright
    from pypdf import PdfReader

    index_html = Path(index_html)
    requests = []
    with serving(index_html.parent) as base, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=executable or find_chromium(), headless=True,
                                     args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1000, "height": 1400})
            page.on("request", lambda r: requests.append(r.url))
            page.route(lambda url: (urlparse(url).hostname or "") not in LOCAL_HOSTS
                       and urlparse(url).scheme in ("http", "https", "ws", "wss"),
                       lambda route: route.abort())
            page.goto(f"{base}/{index_html.name}", wait_until="load", timeout=120_000)
            page.emulate_media(media="print")
            page.add_style_tag(content=STYLE)
            wait_ready(page)
            chapters = page.evaluate(PREPARE)
            page.evaluate("() => document.fonts.ready.then(() => null)")
            pdf = page.pdf(**PDF_OPTIONS, outline=True, tagged=True)
            numbers, shown, seen = chapter_pages(pdf, chapters), None, []
            # print again until the contents give the pages of the print they are in. Chromium lays a
            # page out in one of two ways by turns, print after print, with nothing changed (a heading
            # kept with what follows it goes to the next page, or not; seen in chapter 01): the next
            # print is laid out as the one before the last, so the contents show that one's pages
            for _ in range(MAX_PRINTS - 1):
                seen.append(numbers)
                if numbers == shown:
                    break
                shown = seen[-2] if len(seen) >= 2 else numbers
                page.evaluate("""(numbers) => document.querySelectorAll('.crane-contents .crane-page')
                                   .forEach((el, i) => { el.textContent = numbers[i] == null ? '' : String(numbers[i]); })""",
                              shown)
                pdf = page.pdf(**PDF_OPTIONS, outline=True, tagged=True)
                numbers = chapter_pages(pdf, chapters)
            prints = len(seen) + (numbers != shown)
            if numbers != shown:
                raise RuntimeError(f"the chapters' pages did not settle in {MAX_PRINTS} prints: the contents give "
                                   f"{shown}, the print has {numbers}")
        finally:
            browser.close()
    outside = [u for u in requests if urlparse(u).scheme in ("http", "https", "ws", "wss")
               and (urlparse(u).hostname or "") not in LOCAL_HOSTS]
    if outside:
        raise RuntimeError(f"the book asked for {len(outside)} address(es) outside localhost: {outside[:5]}")
    Path(pdf_path).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(str(pdf_path) + ".part")
    tmp.write_bytes(pdf)
    tmp.replace(pdf_path)
    reader = PdfReader(io.BytesIO(pdf))
    return {"pages": len(reader.pages), "images": sum(len(p.images) for p in reader.pages), "prints": prints,
            "chapters": [{**c, "page": n} for c, n in zip(chapters, numbers)], "requests": requests}
