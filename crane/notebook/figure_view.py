"""A live figure on screen: the browser draws the matplotlib figure's scene.

:class:`FigureView` is an anywidget whose view (``figure_view.js``) paints
the scene of :func:`crane.figures.scene.figure_scene` on a canvas. A change
sends only the items that changed (a few kB: the curves simplified to what
the pixels show, the texts that moved) and the browser repaints in a few
milliseconds; matplotlib neither lays out text nor rasterises on a change.
The figure object stays the one the explorer builds, updates and exports, so
the export shows what is on screen. It works wherever ipywidgets do
(JupyterLab, Notebook 7, Voila), offline: the script travels with the
widget, nothing is fetched.

The messages, kernel to browser (custom widget messages; arrays as binary
buffers, an item's ``"xy"`` or ``"rgba"`` then holds ``{"$buffer": k}``):

- ``{"kind": "full", "frame", "width", "height", "items", "kernel_ms", "values", "axes"}``: the whole scene;
- ``{"kind": "patch", "frame", "base", "base_n", "src", "items", "kernel_ms", "values", "axes"}``:
  the scene of frame ``base`` (which has ``base_n`` items) becomes one of ``len(src)`` items:
  item ``j`` is the base's item ``src[j]`` when ``src[j] >= 0``, else the next one of ``items``.
  So a change of the items' count (a tick more on an axis that zoomed out) costs the items
  that changed, not the whole scene (:func:`patch_sources`).

``values`` are the values of the sliders of ``inputs`` the scene was computed for (the view
writes them into ``data-values``).

Browser to kernel: ``{"kind": "resend"}`` when a view starts or missed a frame;
``{"kind": "typed", "index", "value"}``: a number typed into a slider's box outside the slider's
range (which the browser clips to the range's end), so that the explorer can say so;
the kernel answers with a full scene. ``{"kind": "input", "index", "value"}``: a slider
of ``inputs`` moved (sent at once, as the hand moves it). Zoom and pan, as Matplotlib's
toolbar does them (the view's buttons, a rectangle dragged, a drag to pan, a double-click
for home): ``{"kind": "zoom", "axes", "box": [x0, y0, x1, y1]}`` (a rectangle in the scene's
pixels), ``{"kind": "pan", "axes", "by": [dx, dy]}`` (pixels), ``{"kind": "home", "axes"}``
(``axes``: an index into the figure's axes, or -1 for all of them with ``home``). Positions
are in the scene's pixels also when the view shows the figure scaled (``fit``).

A zoomed axes keeps its limits while the sliders move: the explorer's update sets the limits
it wants, and :meth:`FigureView.show` puts the zoomed ones back before the scene is made (and
keeps the explorer's, for home). The limits are the figure's own, so an export shows the zoom.

What comes from the browser is not trusted (a page's script, a stale view, a hand-made
message may send anything): a message is used only when it is one of these two, with an
``index`` that is an int naming a slider of ``inputs`` and a ``value`` that is a finite int
or float (not a bool, a string, a 401-digit integer, NaN); the owner clips the value to the
slider's range. Anything else is ignored and counted in :attr:`FigureView.ignored` by its
reason, never raised: a bad message cannot stop the figure or print a traceback.
"""
from collections import Counter
import math
from pathlib import Path
import time

import anywidget
import traitlets

from crane.figures.scene import figure_scene

#: Keys of a scene item that hold binary arrays.
BINARY_KEYS = ("xy", "rgba")


def pack(items):
    """Items for a message: their arrays moved into a list of buffers; returns (items, buffers)."""
    out, buffers = [], []
    for item in items:
        if any(key in item for key in BINARY_KEYS):
            packed = dict(item)
            for key in BINARY_KEYS:
                if key in item:
                    packed[key] = {"$buffer": len(buffers)}
                    buffers.append(item[key])
            item = packed
        out.append(item)
    return out, buffers


class FigureView(anywidget.AnyWidget):
    """The view of one matplotlib figure; :meth:`show` sends what changed since the last call.

    Attributes
    ----------
    fig : matplotlib Figure
    scene : dict
        The last scene sent (:func:`crane.figures.scene.figure_scene`).
    frame : int
        How many scenes were sent (the browser writes the one it shows into ``data-frame``).
    kernel_ms : float
        Kernel-side time of the last change [ms]: the explorer's update and
        this scene (the browser writes it into ``data-kernel-ms``).
    patched : int
        Of the items in the last message, how many were sent (all of them in a full scene).
    ignored : collections.Counter
        Messages from the browser that were ignored, by reason (``"not a dict"``,
        ``"unknown kind"``, ``"bad index"``, ``"bad value"``, ``"handler failed"``).
    """

    _esm = Path(__file__).with_name("figure_view.js")
    _css = ".crane-figure { line-height: 0; margin: 2px 0; } .crane-figure canvas { display: block; }"
    #: The figure as first sent, so that a view shows it at once (and a saved widget state holds it).
    first_scene = traitlets.Dict().tag(sync=True)
    #: Model ids of the sliders that drive the figure: the view sends their values as they move
    #: (``{"kind": "input", "index", "value"}``), without waiting for ipywidgets' one message in flight.
    inputs = traitlets.List(traitlets.Unicode()).tag(sync=True)
    #: One line under the figure naming what the browser shows as Matplotlib's picture instead
    #: of drawing it live (the scene's ``pictures``), or cannot show (``skipped``); empty when none.
    notice = traitlets.Unicode("").tag(sync=True)
    #: True on the lecture page: the view scales the figure to the width of its output area (up
    #: or down), keeping its aspect, and no taller than what the screen leaves below the
    #: controls above it (never below its own size for the height: its text would shrink below
    #: the page's). Else the figure is shown at its own size, pixel for pixel.
    fit = traitlets.Bool(False).tag(sync=True)

    def __init__(self, fig, send=True, **kwargs):
        super().__init__(**kwargs)
        self.fig = fig
        self.zoomed = {}  # axes index -> (xlim, ylim) the student chose
        self._home = {}   # axes index -> (xlim, ylim) the explorer set last
        self.scene, self.frame, self.kernel_ms, self.patched = None, 0, 0.0, 0
        self.values = []  # the inputs' values of the last scene sent
        self.on_input = None  # called with (index, value) of a slider value the view sent, both checked
        self.on_typed = None  # called with (index, value) of a value typed into a slider's box outside its range
        self.ignored = Counter()
        self._cache = {}  # the artists' and axes' parts of the last scene (figure_scene)
        self.on_msg(self._on_view_msg)
        if send:  # else the owner sends the figure once it has drawn on it
            self.show()

    def show(self, since=None, values=None):
        """Send the figure as it is now (what changed, or all of it); returns the scene.

        ``since``: the ``time.perf_counter()`` at which the change began, for ``kernel_ms``.
        ``values``: the values of the sliders of ``inputs`` the figure was computed for; the
        browser writes them into the figure's ``data-values``, so that a page (a test) can wait
        until the figure shows the sliders as they read, a state, not an event.
        """
        start = time.perf_counter() if since is None else since
        self._apply_zoom()
        old, scene = self.scene, figure_scene(self.fig, self._cache)
        self.scene, self.kernel_ms = scene, 1e3 * (time.perf_counter() - start)
        notice = scene_notice(scene)
        if notice != self.notice:
            self.notice = notice
        self.values = [float(v) for v in values] if values is not None else []
        self.frame += 1
        if not self.first_scene:  # the first one goes as the widget's state
            self.patched = len(scene["items"])
            self.first_scene = {**scene, "frame": self.frame, "kernel_ms": self.kernel_ms, "values": self.values}
        elif old is None or (old["width"], old["height"]) != (scene["width"], scene["height"]):
            self._send_full()
        else:
            src = patch_sources(old["items"], scene["items"])
            items, buffers = pack([item for item, k in zip(scene["items"], src) if k < 0])
            self.patched = len(items)
            self.send({"kind": "patch", "frame": self.frame, "base": self.frame - 1, "base_n": len(old["items"]),
                       "src": src, "items": items, "kernel_ms": self.kernel_ms, "values": self.values,
                       "axes": scene["axes"]}, buffers)
        return scene

    def _send_full(self):
        items, buffers = pack(self.scene["items"])
        self.patched = len(items)
        self.send({"kind": "full", "frame": self.frame, "width": self.scene["width"],
                   "height": self.scene["height"], "items": items, "kernel_ms": self.kernel_ms,
                   "values": self.values, "axes": self.scene["axes"]}, buffers)

    def _on_view_msg(self, _widget, content, _buffers):
        """A message from the browser: used when it is well formed, else ignored and counted."""
        try:
            reason = self._handle(content)
        except Exception:  # noqa: BLE001 - nothing the browser sends may raise out of here
            reason = "handler failed"
        if reason:
            self.ignored[reason] += 1

    def _handle(self, content):
        """Do what the message asks; returns why it was ignored, or None."""
        if not isinstance(content, dict):
            return "not a dict"
        kind = content.get("kind")
        if kind == "resend":
            if self.scene is not None:
                self._send_full()
            return None
        if kind in ("zoom", "pan", "home"):
            return self._navigate(kind, content)
        if kind not in ("input", "typed"):
            return "unknown kind"
        index, value = content.get("index"), content.get("value")
        if type(index) is not int or not 0 <= index < len(self.inputs):
            return "bad index"
        value = finite_number(value)
        if value is None:
            return "bad value"
        handler = self.on_input if kind == "input" else self.on_typed
        if handler is not None:
            handler(index, value)
        return None


    # -- zoom and pan ---------------------------------------------------------------------------
    def own_limits(self):
        """Give the zoomed axes the explorer's own limits again, before its update: an update that
        reads the limits (a y range that only grows) then reads its own, not the zoom; the next
        :meth:`show` puts the zoom back."""
        for k in self.zoomed:
            if k in self._home:
                xlim, ylim = self._home[k]
                self.fig.axes[k].set_xlim(xlim)
                self.fig.axes[k].set_ylim(ylim)

    def _apply_zoom(self):
        """Put the student's limits back on the zoomed axes, keeping the explorer's for home."""
        for k, (xlim, ylim) in self.zoomed.items():
            ax = self.fig.axes[k]
            own = (tuple(ax.get_xlim()), tuple(ax.get_ylim()))
            if own != (xlim, ylim):
                self._home[k] = own
            ax.set_xlim(xlim)
            ax.set_ylim(ylim)

    def _twins(self, k):
        """The axes sharing the place of axes ``k`` (a twinx's two y scales): zoomed together."""
        box = self.fig.axes[k].get_position().bounds
        return [j for j, ax in enumerate(self.fig.axes) if ax.get_position().bounds == box
                and ax.get_navigate() and ax.get_label() != "<colorbar>"]

    def _navigate(self, kind, content):
        """Zoom, pan or home from the view; returns why the message was ignored, or None."""
        k = content.get("axes")
        n = len(self.fig.axes)
        if type(k) is not int or not (0 <= k < n or (kind == "home" and k == -1)):
            return "bad axes"
        if kind == "home":
            for j in (list(self.zoomed) if k == -1 else self._twins(k)):
                self.zoomed.pop(j, None)
                xlim, ylim = self._home.pop(j, (None, None))
                if xlim is not None:
                    self.fig.axes[j].set_xlim(xlim)
                    self.fig.axes[j].set_ylim(ylim)
            self.show(values=self.values)
            return None
        if self.scene is None or self.scene["axes"][k] is None:
            return "bad axes"
        key, size = ("box", 4) if kind == "zoom" else ("by", 2)
        raw = content.get(key)
        numbers = [finite_number(v) for v in raw] if isinstance(raw, list) and len(raw) == size else None
        if numbers is None or None in numbers:
            return "bad value"
        height = self.fig.bbox.height
        for j in self._twins(k):
            ax = self.fig.axes[j]
            to_data = ax.transData.inverted()
            if kind == "zoom":
                x0, y0, x1, y1 = numbers
                if abs(x1 - x0) < 3 or abs(y1 - y0) < 3:  # a click, not a rectangle
                    return None
                (a, b), (c, d) = to_data.transform([(x0, height - y0), (x1, height - y1)])
                xlim, ylim = _ordered(ax.get_xlim(), a, c), _ordered(ax.get_ylim(), b, d)
            else:
                dx, dy = numbers
                x0, y0, x1, y1 = ax.bbox.extents
                (a, b), (c, d) = to_data.transform([(x0 - dx, y0 + dy), (x1 - dx, y1 + dy)])
                xlim, ylim = _ordered(ax.get_xlim(), a, c), _ordered(ax.get_ylim(), b, d)
            if not all(math.isfinite(v) for v in (*xlim, *ylim)) or xlim[0] == xlim[1] or ylim[0] == ylim[1]:
                return "bad value"
            if j not in self.zoomed:
                self._home[j] = (tuple(ax.get_xlim()), tuple(ax.get_ylim()))
            self.zoomed[j] = (xlim, ylim)
        self.show(values=self.values)
        return None


def patch_sources(old, new):
    """Where each of the ``new`` items can come from in the ``old`` scene: its index there, or -1
    for an item to send.

    An item is taken from the old scene when it is the same object (an artist or axis the scene
    took from its cache) or an equal item at the same place, counted from the start or from the
    end (the items after a tick more or less keep their place from the end).

    Examples
    --------
    >>> a, b, c = {"k": "a"}, {"k": "b"}, {"k": "c"}
    >>> patch_sources([a, b], [a, {"k": "b"}])   # the same object, an equal item
    [0, 1]
    >>> patch_sources([a, b, c], [a, {"k": "tick"}, b, {"k": "c"}])   # one more in the middle
    [0, -1, 1, 2]
    >>> patch_sources([a, b, c], [{"k": "x"}, c])
    [-1, 2]
    """
    where = {id(item): k for k, item in enumerate(old)}
    shift = len(old) - len(new)
    src = []
    for j, item in enumerate(new):
        k = where.get(id(item))
        if k is None and j < len(old) and old[j] == item:
            k = j
        elif k is None and 0 <= j + shift < len(old) and old[j + shift] == item:
            k = j + shift
        src.append(-1 if k is None else k)
    return src


def _ordered(current, a, b):
    """(a, b) in the direction of the axis's ``current`` limits (an inverted axis stays inverted)."""
    low, high = sorted((float(a), float(b)))
    return (low, high) if current[0] <= current[1] else (high, low)


def scene_notice(scene):
    """The line that names a scene's pictures and what it left out, or "" when it has neither.

    Examples
    --------
    >>> scene_notice({"pictures": ["Legend (Legend._ncols is gone)"], "skipped": []})
    'Drawn by Matplotlib as a still picture, not live: Legend (Legend._ncols is gone).'
    >>> scene_notice({"pictures": [], "skipped": []})
    ''
    """
    parts = []
    if scene.get("pictures"):
        parts.append("Drawn by Matplotlib as a still picture, not live: " + "; ".join(scene["pictures"]) + ".")
    if scene.get("skipped"):
        parts.append("Not shown here (see the exported figure): " + "; ".join(scene["skipped"]) + ".")
    return " ".join(parts)


def finite_number(value):
    """``float(value)`` for a finite int or float (JSON's numbers), else None: a bool, a string,
    an int too large for a float, NaN and ±inf are not slider values.

    Examples
    --------
    >>> finite_number(1.5), finite_number(2), finite_number(True), finite_number("1"), finite_number(10**400)
    (1.5, 2.0, None, None, None)
    """
    if type(value) not in (int, float):
        return None
    try:
        number = float(value)
    except OverflowError:
        return None
    return number if math.isfinite(number) else None
