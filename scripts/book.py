"""Build the book: the notebooks executed, as static HTML pages and one PDF (``bash scripts/book.sh``).

1. Stage the sources in ``build/book/src``: ``book/index.md``, every
   ``notebooks/[0-9][0-9]_*.ipynb`` (a "Run it" note with a link to the notebook
   added under its title), the notes of ``docs/`` the notebooks link to, and the
   clean notebooks to download. A file is rewritten only when its content
   changed, so Sphinx rebuilds only what changed.
2. Sphinx with MyST-NB (configuration ``book/conf.py``) writes
   ``build/book/html``; the notebooks run once and their outputs stay in
   MyST-NB's cache (jupyter-cache), which is emptied when the package, the data
   or the lock changed (``build/book/inputs.sha256``): jupyter-cache sees only
   the code cells.
3. The same sources with Sphinx's ``singlehtml`` builder (the executed outputs
   come from the same cache) are printed by headless Chromium (Playwright's
   ``page.pdf``) into ``build/book/crane-dynamics.pdf``: a title page, the
   contents with page numbers (a first print finds them, the next prints
   them, until they hold), a page number on every page but the title page, the equations as MathJax's vector
   paths, the figures as the pictures of the outputs (200 dpi), and the PDF's
   outline (bookmarks). It is printed again only when the pages changed.

Prints the time of each step. Exit status 1 with the builder's message when a
step fails (a notebook that raises fails the build).
"""
import hashlib
import json
import os
from pathlib import Path
import shutil
import subprocess
import sys
import time

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
OUT = ROOT / "build" / "book"
SRC = OUT / "src"
HTML = OUT / "html"
SINGLE = OUT / "singlehtml"
PDF = OUT / "crane-dynamics.pdf"
CACHE = OUT / "jupyter_cache"
#: docs/ notes in the book beside the ones the notebooks link to (``../docs/NAME.md``)
NOTES = ("model-notes.md", "beam.md")


def notes():
    """The docs/ notes in the book: :data:`NOTES` and every one a notebook links to."""
    import re

    linked = {m for path in notebooks() for m in re.findall(r"\.\./docs/([\w.-]+\.md)", path.read_text(encoding="utf-8"))}
    return sorted(n for n in set(NOTES) | linked if (ROOT / "docs" / n).exists())
#: What the executed outputs depend on beside the code cells: the package, its data, the lock.
INPUT_GLOBS = ("crane/**/*.py", "crane/**/*.js", "crane/data/*", "constraints.txt", "requirements*.txt")


def notebooks():
    """Every numbered notebook of the workbook, in order."""
    return sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def write_if_changed(path, data):
    """Write bytes to ``path`` unless it already holds them; returns True when written."""
    path = Path(path)
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    return True


def run_note(name):
    """The markdown cell added under a notebook's title: where to run it."""
    return (f"```{{admonition}} Run it\n:class: tip crane-run\n"
            f"This page is the notebook `{name}`, run when the book was built; its live figures are shown "
            f"as they start. To move the sliders, run it in the workbook: "
            f"`bash scripts/workbook.sh notebooks/{name}` in the repository, or download "
            f"{{download}}`{name} <../_notebooks/{name}>` and open it in JupyterLab with the `crane` "
            f"package installed.\n```")


def stage():
    """The sources in build/book/src; returns the names of the files that changed."""
    changed = []
    wanted = set()

    def put(rel, data):
        wanted.add(rel)
        if write_if_changed(SRC / rel, data):
            changed.append(rel)

    put("index.md", (BOOK / "index.md").read_bytes())
    for path in notebooks():
        raw = path.read_bytes()
        put(f"_notebooks/{path.name}", raw)
        nb = json.loads(raw)
        cell = {"cell_type": "markdown", "id": "crane-run-it", "metadata": {}, "source": run_note(path.name)}
        nb["cells"].insert(1, cell)
        put(f"notebooks/{path.name}", (json.dumps(nb, indent=1, ensure_ascii=False) + "\n").encode())
    for name in notes():
        put(f"docs/{name}", (ROOT / "docs" / name).read_bytes())
    for old in [p for p in SRC.rglob("*") if p.is_file()]:
        rel = old.relative_to(SRC).as_posix()
        if rel not in wanted:
            old.unlink()
            changed.append(rel)
    return changed


def inputs_hash():
    """sha256 over the package, its data and the lock (what the outputs depend on)."""
    h = hashlib.sha256()
    files = sorted({p for pattern in INPUT_GLOBS for p in ROOT.glob(pattern) if p.is_file()
                    and "__pycache__" not in p.parts})
    for p in files:
        h.update(p.relative_to(ROOT).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def kernel_profile():
    """An IPython folder for the build's kernels: they load crane.notebook.static (pictures of the
    ipympl canvases too)."""
    ipython = OUT / "ipython"
    write_if_changed(ipython / "profile_default" / "ipython_kernel_config.py",
                     b'c.InteractiveShellApp.extensions = ["crane.notebook.static"]\n')
    return ipython


def sphinx(builder, outdir):
    """Run sphinx-build; exit with its output on failure."""
    env = {**os.environ, "CRANE_BOOK_CACHE": str(CACHE), "IPYTHONDIR": str(kernel_profile()),
           "CRANE_EXPORT_DIR": str(OUT / "exports"), "PYDEVD_DISABLE_FILE_VALIDATION": "1"}
    env.pop("CRANE_TESTING", None)
    cmd = [str(Path(sys.executable).parent / "sphinx-build"), "-b", builder, "-c", str(BOOK),
           "-d", str(OUT / "doctrees" / builder), "-q", "-W", "--keep-going", "-j", "1",
           str(SRC), str(outdir)]
    proc = subprocess.run(cmd, env=env, cwd=ROOT, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-8000:] + proc.stderr[-8000:])
        sys.exit(f"book: sphinx-build -b {builder} failed")
    if proc.stderr.strip():
        sys.stderr.write(proc.stderr)


def tree_hash(folder):
    """sha256 of the files of a folder (names and contents)."""
    h = hashlib.sha256()
    for p in sorted(q for q in Path(folder).rglob("*") if q.is_file()):
        h.update(p.relative_to(folder).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def main():
    t0 = time.perf_counter()
    OUT.mkdir(parents=True, exist_ok=True)
    stamp = OUT / "inputs.sha256"
    digest = inputs_hash()
    if not stamp.exists() or stamp.read_text().strip() != digest:
        # the package or the lock changed: every notebook runs again
        for folder in (CACHE, OUT / "doctrees"):
            shutil.rmtree(folder, ignore_errors=True)
    config_stamp = OUT / "config.sha256"
    config = inputs_hash_of(*sorted(p for p in BOOK.rglob("*") if p.is_file() and "__pycache__" not in p.parts))
    if not config_stamp.exists() or config_stamp.read_text().strip() != config:
        # the book's configuration changed (Sphinx sees its values, not its code): every page is read again
        shutil.rmtree(OUT / "doctrees", ignore_errors=True)
    changed = stage()
    print(f"book: {len(notebooks())} notebooks staged ({len(changed)} files changed)", flush=True)
    built_stamp = OUT / "built.sha256"
    built = inputs_hash_of(Path(__file__)) + tree_hash(SRC) + config + digest
    if (built_stamp.exists() and built_stamp.read_text().strip() == built and (HTML / "index.html").exists()
            and PDF.exists()):
        print(f"book: up to date in {time.perf_counter() - t0:.1f} s (sources, package, lock and configuration "
              f"as built): {HTML / 'index.html'}, {PDF}")
        return
    built_stamp.unlink(missing_ok=True)
    t = time.perf_counter()
    sphinx("html", HTML)
    stamp.write_text(digest + "\n")
    config_stamp.write_text(config + "\n")
    print(f"book: HTML in {time.perf_counter() - t:.0f} s: {HTML / 'index.html'}", flush=True)
    t = time.perf_counter()
    sphinx("singlehtml", SINGLE)
    print(f"book: one page for print in {time.perf_counter() - t:.0f} s", flush=True)
    t = time.perf_counter()
    pdf_stamp = OUT / "pdf.sha256"
    pages = tree_hash(SINGLE) + inputs_hash_of(Path(__file__), BOOK / "print.py")
    if PDF.exists() and pdf_stamp.exists() and pdf_stamp.read_text().strip() == pages:
        print(f"book: PDF up to date: {PDF}")
    else:
        sys.path.insert(0, str(BOOK))
        from print import print_book  # book/print.py

        info = print_book(SINGLE / "index.html", PDF)
        pdf_stamp.write_text(pages + "\n")
        print(f"book: PDF in {time.perf_counter() - t:.0f} s: {PDF} ({info['pages']} pages, "
              f"{info['images']} images, {info['prints']} prints)")
    built_stamp.write_text(built + "\n")
    print(f"book: done in {time.perf_counter() - t0:.0f} s")


def inputs_hash_of(*paths):
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).read_bytes())
    return h.hexdigest()


if __name__ == "__main__":
    main()
