"""Static pictures of the figures, for a viewer without a kernel.

A live figure (:class:`crane.notebook.figure_view.FigureView`) or an ipympl
canvas is a widget: without a kernel and a widget manager (the repository's
web page, nbviewer, the static book of ``scripts/book.sh``) it shows nothing.
Each displayed explorer is a :class:`FigureBox`. When the static pictures are
on (:func:`enabled`), its display bundle carries, beside the widget view, an
``image/png`` of its matplotlib figure as it is when displayed (its initial
state), rendered at :data:`STATIC_DPI`; a viewer without widgets shows the
picture, JupyterLab and Voila show the live widget and ignore it.

The picture costs a render at print resolution (0.75 s for notebook 06's
explorer on an idle core, ``benchmarks/static_figures.py``), which a live view does not
need, so it is made only where a kernel's outputs are kept for a viewer without
one: in a kernel that loaded the IPython extension of this module
(``%load_ext crane.notebook.static``, or the kernel option
``InteractiveShellApp.extensions``, as the book build ``scripts/book.py`` sets
it), or with ``CRANE_STATIC_FIGURES=1`` in the kernel's environment (to save a
notebook's outputs for nbviewer or the repository's web page). JupyterLab,
Voila and Run All pay nothing otherwise: the bundle is a VBox's.

The notebooks' own ``plt`` figures are ipympl canvases, which carry a picture
of their own (an ``<img>`` at screen resolution in ``text/html``); the extension
also adds the same ``image/png`` at :data:`STATIC_DPI` to theirs.
"""
import base64
import io
import os

import ipywidgets as W

#: Resolution of the static pictures [dots per inch]: a figure 8.8 in wide printed 6.5 in wide on
#: A4 gets 270 dpi. ``$CRANE_STATIC_DPI`` overrides it (50-600).
STATIC_DPI = 200

_enabled = False


def enabled():
    """True when displays carry static pictures: after :func:`enable` (the IPython extension calls
    it) or with ``$CRANE_STATIC_FIGURES`` set to anything but empty or ``0``."""
    return _enabled or os.environ.get("CRANE_STATIC_FIGURES", "").strip() not in ("", "0")


def enable():
    """Static pictures on, in this process (the book build's kernels, via the extension)."""
    global _enabled
    _enabled = True


def disable():
    """Static pictures off again in this process (``$CRANE_STATIC_FIGURES`` still turns them on)."""
    global _enabled
    _enabled = False


def static_dpi():
    """:data:`STATIC_DPI`, or ``$CRANE_STATIC_DPI`` when it is a number from 50 to 600."""
    try:
        dpi = float(os.environ.get("CRANE_STATIC_DPI", ""))
    except ValueError:
        return STATIC_DPI
    return dpi if 50 <= dpi <= 600 else STATIC_DPI


def figure_png(fig, dpi=None):
    """PNG bytes of a matplotlib figure as it is now, at ``dpi`` (default :func:`static_dpi`)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi or static_dpi(), facecolor=fig.get_facecolor())
    return buf.getvalue()


def _figure_of(widget):
    """The matplotlib figure a widget shows (a FigureView or an ipympl canvas), else None."""
    fig = getattr(widget, "fig", None) if type(widget).__name__ == "FigureView" else None
    if fig is None and type(widget).__name__ == "Canvas" and type(widget).__module__.startswith("ipympl"):
        fig = getattr(widget, "figure", None)
    return fig


def figures_in(widget):
    """The matplotlib figures shown by ``widget`` and the widgets inside it, in page order."""
    found, stack = [], [widget]
    while stack:
        w = stack.pop(0)
        fig = _figure_of(w)
        if fig is not None and all(fig is not f for f in found):
            found.append(fig)
        children = getattr(w, "children", ()) if isinstance(w, W.Box) else ()
        stack[:0] = list(children)  # depth first, in order
    return found


def add_static_image(bundle, figs):
    """``(data, metadata)`` of a display bundle with the picture of ``figs`` added.

    One figure: ``image/png`` with its width on screen [px] in the metadata. Several: the first one
    (one bundle holds one picture of a kind); explorers show one figure each.
    """
    data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
    data, metadata = dict(data or {}), dict(metadata or {})
    if figs:
        fig = figs[0]
        data["image/png"] = base64.b64encode(figure_png(fig)).decode("ascii")
        metadata["image/png"] = {"width": round(fig.get_figwidth() * fig.dpi)}
    return data, metadata


class FigureBox(W.VBox):
    """A VBox whose display bundle carries a static picture of the figure inside it.

    The same widget as a VBox in the browser (same model and view); only what
    the kernel sends with its display differs (:func:`add_static_image`), and only
    when the static pictures are on (:func:`enabled`): a live view renders nothing more.
    """

    def _repr_mimebundle_(self, **kwargs):
        bundle = super()._repr_mimebundle_(**kwargs)
        return add_static_image(bundle, figures_in(self)) if enabled() else bundle


def _canvas_bundle(canvas):
    """ipympl's own bundle of a canvas, with the ``image/png`` of its figure."""
    return add_static_image(canvas._repr_mimebundle_(), [canvas.figure])


def load_ipython_extension(ip):
    """``%load_ext crane.notebook.static``: static pictures on (:func:`enable`); ipympl canvases
    carry an ``image/png`` too."""
    enable()
    ip.display_formatter.mimebundle_formatter.for_type_by_name(
        "ipympl.backend_nbagg", "Canvas", _canvas_bundle)
