"""Sphinx configuration of the book: the notebooks executed, as HTML pages and one PDF.

Built by ``bash scripts/book.sh`` (``scripts/book.py``), which stages the sources
(``book/index.md``, every ``notebooks/[0-9][0-9]_*.ipynb``, the notes of ``docs/``
they link to) in ``build/book/src`` and runs Sphinx with this folder as its
configuration folder. MyST-NB executes the notebooks once and keeps the outputs in
its cache (jupyter-cache); a kernel of the build loads ``crane.notebook.static``,
so that every figure, live or not, is in the outputs as an ``image/png``.

Offline: MathJax 3 (SVG output, its fonts inside the script) is copied from the
installed ``sphinx-mathjax-offline`` package, the theme's fonts and icons come with
the theme, and no widget script is loaded from a CDN (the pages show the pictures).
"""
import os
from pathlib import Path

import crane

project = "crane-dynamics"
author = "the crane-dynamics workbook"
copyright = "the crane-dynamics workbook, MIT licence"
version = release = getattr(crane, "__version__", "")
html_title = "Bridge crane dynamics: the hoist starts and stops"

extensions = ["myst_nb"]
root_doc = "index"
exclude_patterns = ["_build", "_notebooks", "**.ipynb_checkpoints", "notebooks/exports"]
language = "en"

# -- MyST ------------------------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "html_image"]
myst_heading_anchors = 3
suppress_warnings = ["mystnb.unknown_mime_type"]

# -- execution: once, cached; a changed notebook runs again (scripts/book.py clears the cache
# when the package or the lock changes, which jupyter-cache does not see) --------------------
nb_execution_mode = "cache"
nb_execution_cache_path = os.environ.get("CRANE_BOOK_CACHE", str(Path(__file__).parent / "_cache"))
nb_execution_timeout = 900
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_merge_streams = True
nb_output_stderr = "remove-warn"
# the pictures, not the widgets: a static page has no kernel. image/png before text/html, so that
# an ipympl canvas shows its print-resolution picture, not its screen-resolution <img>
nb_mime_priority_overrides = [
    *[(b, "application/vnd.jupyter.widget-view+json", None) for b in ("html", "singlehtml")],
    *[(b, "image/png", 25) for b in ("html", "singlehtml")],
]
nb_ipywidgets_js = {}  # no widget manager from a CDN

# -- MathJax, offline ------------------------------------------------------------------------
import importlib.util  # noqa: E402

_mathjax = Path(importlib.util.find_spec("sphinx-mathjax-offline").origin).parent / "static"
mathjax_path = "mathjax/tex-svg.js"
mathjax3_config = {"svg": {"fontCache": "global"}, "options": {"enableMenu": False}}

# -- HTML ------------------------------------------------------------------------------------
html_theme = "sphinx_book_theme"
html_static_path = ["_static", str(_mathjax)]
html_css_files = ["book.css"]
html_last_updated_fmt = None
html_context = {"default_mode": "light"}
html_copy_source = False
html_show_sourcelink = False
html_theme_options = {
    "show_toc_level": 2,
    "use_download_button": False,
    "use_fullscreen_button": False,
    "use_source_button": False,
    "home_page_in_toc": False,  # the sidebar's title leads to the contents
    "show_navbar_depth": 1,
    "navigation_with_keys": True,
}
html_sidebars = {"**": ["navbar-logo.html", "sbt-sidebar-nav.html"]}


def _tagged_math_unwrapped(app, doctree):
    """A display equation with several lines and a ``\\tag`` (``$$\\begin{aligned} ... \\end{aligned}
    \\tag{23}$$``) as JupyterLab shows it: Sphinx would wrap its lines in ``split``, where MathJax
    refuses a tag."""
    from docutils import nodes

    for node in doctree.findall(nodes.math_block):
        latex = node.astext()
        if "\\tag" in latex and "\\\\" in latex and not node.get("nowrap"):
            node["nowrap"] = True
            node.children = [nodes.Text("\\[" + latex + "\\]")]


def setup(app):
    app.add_css_file("print.css", media="print")
    app.connect("doctree-read", _tagged_math_unwrapped)
