"""A matplotlib figure as a scene the browser draws: paths, markers, text, in pixels.

A live figure stays one matplotlib figure: the explorers build and update it,
and the exports save it at print quality. On screen, drawing it with
matplotlib costs about 100 ms a change (text layout and rasterising, then a
PNG sent to the browser). :func:`figure_scene` instead walks the figure's
artists, in matplotlib's drawing order, and turns each into what a browser
canvas draws: paths and markers in pixel coordinates (matplotlib's own
transforms, so the same limits, ticks and tick labels as the export), text
with its anchor, alignment and rotation (mathtext as runs of :mod:`crane.figures.mathtext`),
legends as entries. No text is
measured and nothing is rasterised here; the browser measures and draws
(``crane/notebook/figure_view.js``), in a few milliseconds.

What the browser cannot see it cannot show: an artist of a kind this module
does not translate, or one whose translation needs a private name of Matplotlib
that a release has changed (:mod:`crane.figures.mpl_private`), is drawn by
Matplotlib alone into a transparent picture of the figure's size, cropped to
what it painted, and sent as an ``image`` item in its place in the drawing
order; the scene's ``"pictures"`` names it (the live view shows the names under
the figure). Only what cannot even be drawn so is listed in ``"skipped"``
(tested empty for every explorer), never dropped in silence.

Coordinates: pixels of the figure at its dpi, origin top left (canvas
convention; matplotlib's display coordinates have it bottom left). Sizes in
pixels too (points x dpi / 72). Arrays travel as little-endian float32 bytes.
"""
import functools

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import Collection, QuadMesh
from matplotlib.colors import to_rgba
from matplotlib.legend import Legend
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, Patch
from matplotlib.path import Path
from matplotlib.spines import Spine
from matplotlib.text import Annotation, Text

from crane.figures import mpl_private
from crane.figures.mathtext import text_runs
from crane.figures.mpl_private import Changed

# -- colours, dashes ----------------------------------------------------------------------------


def css(color, alpha=None):
    """A matplotlib colour as CSS ``rgba(...)``; None when it is invisible."""
    try:
        return _css(color, alpha)  # a figure has a few colours, asked for thousands of times
    except TypeError:  # an array: not hashable
        return _css.__wrapped__(tuple(np.ravel(color)), alpha)


@functools.lru_cache(maxsize=512)
def _css(color, alpha):
    if color is None or (isinstance(color, str) and color.lower() == "none"):
        return None
    r, g, b, a = to_rgba(color, alpha)
    if a <= 0:
        return None
    return f"rgba({round(255 * r)},{round(255 * g)},{round(255 * b)},{a:.3g})"


def _dashes(pattern, px_per_pt):
    """matplotlib's (offset, on-off sequence) [pt], already scaled by the line width, in px."""
    offset, seq = pattern
    if not seq:
        return None
    return [float(s) * px_per_pt for s in seq]


def _f32(xy):
    return np.ascontiguousarray(xy, dtype="<f4").tobytes()


# -- the walk -----------------------------------------------------------------------------------


def _axis_key(axis):
    """What an axis's part of the scene depends on: limits, place, ticks, label (a cache key)."""
    label, offset = axis.label, axis.offsetText
    return (tuple(axis.get_view_interval()), tuple(axis.axes.bbox.extents), axis.get_visible(),
            axis.get_scale(), id(axis.get_major_locator()), id(axis.get_major_formatter()),
            id(axis.get_minor_locator()), id(axis.get_minor_formatter()),
            *mpl_private.tick_keywords(axis),
            axis.get_label_position(), axis.get_ticks_position(), axis.labelpad, label.get_visible(),
            label.get_text(), str(label.get_color()), label.get_fontsize(), label.get_fontweight(),
            offset.get_visible(), offset.get_fontsize(), axis.axes.figure.dpi, axis.axes.figure.bbox.height)


class _Scene:
    def __init__(self, fig, cache=None):
        self.cache = {} if cache is None else cache
        self.fig = fig
        self.fig_key = (tuple(fig.bbox.bounds), fig.dpi)
        self._axes_keys = {}
        self.h = fig.bbox.height
        self.px_per_pt = fig.dpi / 72.0
        self.items, self.skipped, self.pictures, self._renderer = [], [], [], None

    @property
    def renderer(self):
        if self._renderer is None:
            self._renderer = self.fig.canvas.get_renderer()
        return self._renderer

    def axes_key(self, ax, artist=None):
        """The limits and the place of ``ax`` (None for none): what moves its artists' pixels.

        Only the place for a spine on the axes' edge (its default position, no bounds): the
        limits do not move it, and a slider that changes them need not translate it again."""
        if ax is None:
            return None
        if isinstance(artist, Spine) and _on_edge(artist):
            return tuple(ax.bbox.bounds)
        key = self._axes_keys.get(id(ax))
        if key is None:
            key = self._axes_keys[id(ax)] = (tuple(ax.viewLim.bounds), tuple(ax.bbox.bounds))
        return key

    def flip(self, xy):
        xy = np.asarray(xy, dtype=float).reshape(-1, 2).copy()
        xy[:, 1] = self.h - xy[:, 1]
        return xy

    def clip(self, artist):
        if not artist.get_clip_on():
            return None
        box = artist.get_clip_box()
        if box is None:
            return None
        x0, y0, x1, y1 = box.extents
        return [float(x0), float(self.h - y1), float(x1 - x0), float(y1 - y0)]

    # -- artists --------------------------------------------------------------------------------
    def artist(self, a, group=None):
        """Add ``a``'s items, from the cache when neither it nor its axes changed since the last scene.

        matplotlib marks an artist stale whenever one of its properties is set
        (``set_data``, ``set_text``, a colour...); the scene marks it fresh once
        translated. What moves an artist without making it stale (its axes'
        limits or place, the figure's size) is in the cache key.
        """
        if isinstance(a, Axes):
            if a.get_visible():
                self.axes(a)
            return
        key = (a.get_visible(), self.fig_key, self.axes_key(a.axes, a))
        cached = self.cache.get(id(a))
        if isinstance(a, Legend) and mpl_private.legend_location(a)[0] == 0:
            cached = None  # 'best' moves with the data, which leaves the legend itself fresh
        if cached is not None and cached[0] == key and not a.stale:
            self.items.extend(cached[1])
            self.skipped.extend(cached[2])
            self.pictures.extend(cached[3])
            return
        first, skipped, pictures = len(self.items), len(self.skipped), len(self.pictures)
        if a.get_visible():
            try:
                self._artist(a, group)
            except Changed as exc:
                del self.items[first:]
                self.picture(a, str(exc))
        for item in self.items[first:]:
            _compact(item)
        self.cache[id(a)] = (key, self.items[first:], self.skipped[skipped:], self.pictures[pictures:])
        a.stale = False

    def _artist(self, a, group=None):
        if isinstance(a, Legend):
            self.legend(a)
        elif isinstance(a, Line2D):
            self.line(a)
        elif isinstance(a, Annotation):
            self.annotation(a)
        elif isinstance(a, Text):
            self.text(a, group=group)
        elif isinstance(a, Spine):
            self.spine(a)
        elif isinstance(a, FancyArrowPatch):
            self.arrow(a)
        elif isinstance(a, Patch):
            self.patch(a)
        elif isinstance(a, QuadMesh):
            self.quadmesh(a)
        elif isinstance(a, Collection):
            self.collection(a)
        else:
            self.picture(a, "no translation for its kind")

    def picture(self, a, why):
        """``a`` drawn by Matplotlib alone (Agg, transparent, the figure's size and dpi), cropped
        to the pixels it painted: an ``image`` item, and its name and ``why`` in ``pictures``."""
        from matplotlib.backends.backend_agg import RendererAgg  # only when a picture is needed

        name = type(a).__name__
        try:
            renderer = RendererAgg(int(round(self.fig.bbox.width)), int(round(self.fig.bbox.height)), self.fig.dpi)
            a.draw(renderer)
            rgba = np.asarray(renderer.buffer_rgba())
        except Exception as exc:  # noqa: BLE001 - what Matplotlib cannot draw alone is named, not raised
            self.skipped.append(f"{name} ({why}; cannot be drawn alone either: {type(exc).__name__})")
            return
        painted = rgba[..., 3] > 0
        rows, cols = np.flatnonzero(painted.any(axis=1)), np.flatnonzero(painted.any(axis=0))
        self.pictures.append(f"{name} ({why})")
        if not rows.size:
            return
        r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
        self.items.append({"k": "image", "x": float(c0), "y": float(r0), "w": int(c1 - c0), "h": int(r1 - r0),
                           "rgba": np.ascontiguousarray(rgba[r0:r1, c0:c1], dtype=np.uint8).tobytes()})

    def line(self, line):
        xy = line.get_xydata()
        if not len(xy):
            return
        trans = line.get_transform()
        pts = self.flip(trans.transform(np.asarray(xy, dtype=float)))
        alpha = line.get_alpha()
        stroke = css(line.get_color(), alpha) if line.get_linestyle() not in ("None", " ", "", "none") else None
        lw = line.get_linewidth() * self.px_per_pt
        clip = self.clip(line)
        if stroke and lw > 0 and len(pts) > 1:
            if line.get_drawstyle() not in (None, "default"):
                pts = _steps(pts, line.get_drawstyle())
            # four points a pixel column only for a solid, round-joined stroke: dashes would move
            # along the column's extra length, a miter join would spike at its turns
            columns = line.get_linestyle() == "-" and line.get_solid_joinstyle() == "round"
            path_pts = (_simplified(pts, columns) if line.get_marker() in (None, "None", "none", " ", "")
                        else pts)
            self.items.append({"k": "path", "xy": _f32(path_pts), "stroke": stroke, "lw": lw,
                               "dash": _dashes(mpl_private.dash_pattern(line), self.px_per_pt) if line.get_linestyle() != "-" else None,
                               "cap": line.get_solid_capstyle(), "join": line.get_solid_joinstyle(), "clip": clip})
        marker = line.get_marker()
        if marker not in (None, "None", "none", " ", ""):
            size = line.get_markersize() * self.px_per_pt
            self.items.append({"k": "markers", "xy": _f32(pts), "marker": str(marker), "size": size,
                               "fill": css(line.get_markerfacecolor(), alpha),
                               "stroke": css(line.get_markeredgecolor(), alpha),
                               "lw": line.get_markeredgewidth() * self.px_per_pt, "clip": clip})

    def text(self, t, group=None, xy=None):
        s = t.get_text()
        if not s or not s.strip():
            return
        if xy is None:
            xy = t.get_transform().transform(t.get_unitless_position())
        x, y = float(xy[0]), float(self.h - xy[1])
        if not (np.isfinite(x) and np.isfinite(y)):
            return
        item = {"k": "text", "x": x, "y": y, "lines": text_runs(s), "size": t.get_fontsize() * self.px_per_pt,
                "color": css(t.get_color(), t.get_alpha()), "weight": str(t.get_fontweight()),
                "style": t.get_fontstyle(), "ha": t.get_horizontalalignment(), "va": t.get_verticalalignment(),
                "rot": float(t.get_rotation()), "mode": t.get_rotation_mode() or "default",
                "ma": t.get_multialignment() if mpl_private.multialignment(t) else None,
                "spacing": mpl_private.line_spacing(t), "clip": self.clip(t) if t.get_clip_on() else None}
        if group is not None:
            item["group"] = group
        patch = t.get_bbox_patch()
        if patch is not None:
            style = patch.get_boxstyle()
            item["box"] = {"fill": css(patch.get_facecolor()), "stroke": css(patch.get_edgecolor()),
                           "lw": patch.get_linewidth() * self.px_per_pt,
                           "pad": float(getattr(style, "pad", 0.3)),
                           "round": type(style).__name__.lower().startswith("round")}
        self.items.append(item)

    def annotation(self, a):
        if a.arrow_patch is not None or a.anncoords not in ("data", "axes fraction", "figure fraction",
                                                            "offset points", "offset pixels"):
            a.update_positions(self.renderer)  # places the text and the arrow (measures one text)
        else:
            a.set_transform(mpl_private.annotation_transform(a, self.renderer, a.anncoords))
        xy_target = mpl_private.annotation_target(a)
        if not np.all(np.isfinite(xy_target)):
            return
        if a.arrow_patch is not None and a.arrow_patch.get_visible():
            self.arrow(a.arrow_patch)
        self.text(a)

    def arrow(self, p):
        paths, fills = mpl_private.arrow_display_paths(p)
        for path, fill in zip(paths, fills):
            self._path_item(path, None, css(p.get_facecolor()) if fill else None, css(p.get_edgecolor()),
                            p.get_linewidth(), p.get_linestyle(), mpl_private.dash_pattern(p), self.clip(p))

    def patch(self, p):
        self._path_item(p.get_path(), p.get_transform(), css(p.get_facecolor()) if p.get_fill() else None,
                        css(p.get_edgecolor()), p.get_linewidth(), p.get_linestyle(), mpl_private.dash_pattern(p),
                        self.clip(p), join=p.get_joinstyle())

    def background(self, p):
        first = len(self.items)
        self.patch(p)
        for item in self.items[first:]:
            _compact(item)

    def spine(self, s):
        if s.spine_type in ("left", "right", "top", "bottom"):
            mpl_private.place_spine(s)
        self.patch(s)

    def _path_item(self, path, trans, fill, stroke, lw_pt, ls, dash_pattern, clip, join="miter"):
        if trans is not None:
            path = trans.transform_path(path)
        polys = path.to_polygons(closed_only=False)
        if not polys:
            return
        lw = lw_pt * self.px_per_pt
        if not lw:
            stroke = None
        if fill is None and stroke is None:
            return
        starts, pts = [], []
        n = 0
        for poly in polys:
            starts.append(n)
            pts.append(self.flip(poly))
            n += len(poly)
        self.items.append({"k": "poly", "xy": _f32(np.concatenate(pts)), "starts": starts, "fill": fill,
                           "stroke": stroke, "lw": lw,
                           "dash": _dashes(dash_pattern, self.px_per_pt) if ls not in ("-", "solid") else None,
                           "join": join, "clip": clip})

    def collection(self, c):
        offsets = c.get_offsets()
        if len(c.get_transforms()) and len(offsets) and not (len(offsets) == 1 and not np.any(offsets)):
            self.picture(c, "no translation for a collection with offsets")
            return
        c.update_scalarmappable()
        trans = c.get_transform()
        faces, edges = c.get_facecolor(), c.get_edgecolor()
        widths, styles = c.get_linewidth(), c.get_linestyle()
        clip = self.clip(c)
        for i, path in enumerate(c.get_paths()):
            fill = css(faces[i % len(faces)]) if len(faces) else None
            stroke = css(edges[i % len(edges)]) if len(edges) else None
            lw = float(widths[i % len(widths)]) if len(widths) else 0.0
            offset, seq = styles[i % len(styles)] if len(styles) else (0, None)
            dash = (offset, seq)
            self._path_item(path, trans, fill, stroke, lw, "-" if not seq else "--", dash, clip)

    def quadmesh(self, q):
        q.update_scalarmappable()
        coords = q.get_coordinates()
        ny, nx = coords.shape[0] - 1, coords.shape[1] - 1
        pts = self.flip(q.get_transform().transform(coords.reshape(-1, 2)))
        colors = np.asarray(q.get_facecolor())
        if len(colors) != nx * ny:
            colors = np.broadcast_to(colors[:1], (nx * ny, 4))
        self.items.append({"k": "quads", "xy": _f32(pts), "nx": nx, "ny": ny,
                           "rgba": np.ascontiguousarray(np.round(colors * 255), dtype=np.uint8).tobytes(),
                           "clip": self.clip(q)})

    # -- containers -----------------------------------------------------------------------------
    def axes(self, ax):
        if ax.axison and ax.patch.get_visible():
            self.background(ax.patch)
        children = [a for a in ax.get_children() if a is not ax.patch]
        if not ax.axison:
            children = [a for a in children if not isinstance(a, Spine) and a not in (ax.xaxis, ax.yaxis)]
        order = sorted(enumerate(children), key=lambda ka: (ka[1].get_zorder(), ka[0]))
        for _, a in order:
            if a is ax.xaxis or a is ax.yaxis:
                if a.get_visible():
                    self.axis(a)
            else:
                self.artist(a)

    def axis(self, axis):
        try:
            key = _axis_key(axis)
        except Changed:
            key = object()  # equal to no other: the axis is translated anew each scene
        cached = self.cache.get(("axis", id(axis)))
        if cached is not None and cached[0] == key:
            self.items.extend(cached[1])  # the same limits, ticks and labels as the last scene
            self.pictures.extend(cached[2])
            return
        first, pictures = len(self.items), len(self.pictures)
        try:
            self._axis(axis)
        except Changed as exc:
            del self.items[first:]
            self.picture(axis, str(exc))
        for item in self.items[first:]:
            _compact(item)
        self.cache[("axis", id(axis))] = (key, self.items[first:], self.pictures[pictures:])

    def _axis(self, axis):
        ticks = mpl_private.ticks_to_draw(axis)
        group = f"axis{id(axis)}"
        # grid lines, then the tick marks of each side, then the labels: Matplotlib draws them
        # tick by tick, but the grid lies inside the axes and the labels outside
        for part in ("gridline", "tick1line", "tick2line"):
            self.tick_lines([getattr(tick, part) for tick in ticks])
        for tick in ticks:
            for label in (tick.label1, tick.label2):
                if label.get_visible():
                    self.text(label, group=group)
        self.axis_label(axis, group)
        offset = axis.offsetText
        if offset.get_visible() and offset.get_text():
            self.offset_text(axis, group)

    def tick_lines(self, lines):
        """One kind of an axis's tick lines (its grid lines, or its tick marks on one side) as few
        items: a run of lines that look alike is one path broken by NaN, or one markers item.

        An axis has a dozen ticks, each with three lines of two points at most; one item each
        made a third of a scene whose limits change (and as many items for the page to draw).
        """
        lines = [line for line in lines if line.get_visible()]
        i = 0
        while i < len(lines):
            first = len(self.items)
            self.line(lines[i])
            look = _look(lines[i])
            j = i + 1
            if len(self.items) - first == 1 and look is not None:
                while j < len(lines) and _same(_look(lines[j]), look):
                    j += 1
            if j > i + 1:
                item, run = self.items[first], lines[i:j]
                # the data as set (a tick's place, in floats), not recached line by line
                xy = [np.column_stack(np.broadcast_arrays(np.ravel(np.asarray(line.get_xdata(orig=True), dtype=float)),
                                                          np.ravel(np.asarray(line.get_ydata(orig=True), dtype=float))))
                      for line in run]
                trans = run[0].get_transform()
                if all(line.get_transform() is trans for line in run):  # the same for a side's ticks
                    sizes = np.cumsum([len(p) for p in xy])[:-1]
                    pts = np.split(self.flip(trans.transform(np.vstack(xy))), sizes)
                else:
                    pts = [self.flip(line.get_transform().transform(p)) for line, p in zip(run, xy)]
                if item["k"] == "path":
                    gap = np.full((1, 2), np.nan)
                    pts = [part for p in pts for part in (p, gap)][:-1]
                item["xy"] = _f32(np.vstack(pts))
            i = j

    def axis_label(self, axis, group):
        lab = axis.label
        if not lab.get_visible() or not lab.get_text():
            return
        bbox = axis.axes.bbox
        pad = axis.labelpad * self.px_per_pt
        side = axis.get_label_position()
        if axis.axis_name == "x":
            edge = bbox.y0 if side == "bottom" else bbox.y1
            x, y = lab.get_transform().transform(lab.get_position())[0], edge
        else:
            edge = bbox.x0 if side == "left" else bbox.x1
            x, y = edge, lab.get_transform().transform(lab.get_position())[1]
        self.text(lab, xy=(x, y))
        item = self.items[-1]
        # placed by the browser beyond the tick labels of the same axis, as matplotlib does at a draw
        item["beyond"] = {"group": group, "side": side, "pad": pad}
        item["va"], item["ha"] = {"bottom": ("top", "center"), "top": ("bottom", "center"),
                                  "left": ("bottom", "center"), "right": ("top", "center")}[side]
        item["mode"] = "anchor"

    def offset_text(self, axis, group):
        t = axis.offsetText
        bbox = axis.axes.bbox
        if axis.axis_name == "y":
            x = bbox.x0 if axis.get_ticks_position() != "right" else bbox.x1
            self.text(t, xy=(x, bbox.y1 + 2 * self.px_per_pt))
            self.items[-1].update(ha="left" if axis.get_ticks_position() != "right" else "right", va="bottom")
        else:
            self.text(t, xy=(bbox.x1, bbox.y0))
            self.items[-1].update(ha="right", va="top", beyond={"group": group, "side": "bottom", "pad": 0.0})

    def legend(self, leg):
        fs = mpl_private.legend_fontsize(leg) * self.px_per_pt
        code, _ = mpl_private.legend_location(leg)
        ncols = mpl_private.legend_columns(leg)
        entries = []
        for handle, text in zip(leg.legend_handles, leg.texts):
            if handle is None or not text.get_visible():
                continue
            entry = {"lines": text_runs(text.get_text()), "color": css(text.get_color())}
            if isinstance(handle, Line2D):
                ls = handle.get_linestyle()
                entry["line"] = {
                    "stroke": css(handle.get_color(), handle.get_alpha()) if ls not in ("None", " ", "", "none") else None,
                    "lw": handle.get_linewidth() * self.px_per_pt,
                    "dash": _dashes(mpl_private.dash_pattern(handle), self.px_per_pt) if ls != "-" else None,
                    "marker": str(handle.get_marker()) if handle.get_marker() not in (None, "None", "none", "", " ") else None,
                    "size": handle.get_markersize() * self.px_per_pt,
                    "fill": css(handle.get_markerfacecolor(), handle.get_alpha()),
                    "mstroke": css(handle.get_markeredgecolor(), handle.get_alpha()),
                    "mlw": handle.get_markeredgewidth() * self.px_per_pt}
            elif isinstance(handle, (Patch, Collection)):
                face = handle.get_facecolor()
                edge = handle.get_edgecolor()
                if isinstance(handle, Collection):
                    face = face[0] if len(face) else "none"
                    edge = edge[0] if len(edge) else "none"
                lw = handle.get_linewidth()
                lw = float(np.ravel(lw)[0]) if np.size(lw) else 0.0
                entry["patch"] = {"fill": css(face), "stroke": css(edge), "lw": lw * self.px_per_pt}
            else:
                raise Changed(f"no translation for a legend handle {type(handle).__name__}")
            entries.append(entry)
        box = leg.get_bbox_to_anchor()
        x0, y0, x1, y1 = box.extents
        gap = leg.borderaxespad
        if code == 0:
            # 'best' (or a fixed place): where Matplotlib puts it for the data now, sent as the
            # box the browser fills from its upper left corner (Legend.get_window_extent runs
            # Matplotlib's own search, _find_best_position, without drawing the figure)
            x0, y0, x1, y1 = leg.get_window_extent(self.renderer).extents
            code, gap = 2, 0.0
        frame = leg.legendPatch
        title = leg.get_title()
        self.items.append({
            "k": "legend", "entries": entries, "size": fs, "loc": code,
            # its texts' and title's own sizes: raised on the lecture page (lecture_text) while the
            # paddings, made when the legend was, stay in units of its font size (``size``)
            "text_size": max([t.get_fontsize() for t in leg.texts] or [fs / self.px_per_pt]) * self.px_per_pt,
            "title_size": title.get_fontsize() * self.px_per_pt,
            "anchor": [float(x0), float(self.h - y1), float(x1 - x0), float(y1 - y0)],
            "ncols": ncols, "borderpad": leg.borderpad, "labelspacing": leg.labelspacing,
            "handlelength": leg.handlelength, "handleheight": leg.handleheight,
            "handletextpad": leg.handletextpad, "columnspacing": leg.columnspacing,
            "borderaxespad": gap,
            "frame": {"fill": css(frame.get_facecolor()), "stroke": css(frame.get_edgecolor()),
                      "lw": frame.get_linewidth() * self.px_per_pt} if leg.get_frame_on() else None,
            "title": text_runs(title.get_text()) if title.get_visible() and title.get_text() else None,
        })

    def figure(self):
        fig = self.fig
        if fig.patch.get_visible():
            self.background(fig.patch)
        children = [a for a in fig.get_children() if a is not fig.patch]
        order = sorted(enumerate(children), key=lambda ka: (ka[1].get_zorder(), ka[0]))
        for _, a in order:
            self.artist(a)


def _on_edge(spine):
    """A straight spine at its axes' edge: the default position, whatever the limits."""
    try:
        return (spine.spine_type in ("left", "right", "top", "bottom") and spine.get_bounds() is None
                and tuple(spine.get_position()) == ("outward", 0.0))
    except Exception:  # noqa: BLE001 - a spine that cannot say so is keyed on the limits too
        return False


def _look(line):
    """What a line looks like on the page, apart from where it is (None: it cannot be said)."""
    try:
        return (line.get_color(), line.get_alpha(), line.get_linewidth(), line.get_linestyle(),
                line.get_drawstyle(), line.get_marker(), line.get_markersize(), line.get_markeredgewidth(),
                line.get_markeredgecolor(), line.get_markerfacecolor(), line.get_solid_capstyle(),
                line.get_solid_joinstyle(), line.get_clip_on(), line.get_clip_box())
    except Exception:  # noqa: BLE001 - a line that cannot say how it looks is drawn alone
        return None


def _same(a, b):
    """``a == b`` for two :func:`_look` tuples; False where a colour is an array (ambiguous)."""
    if a is None or b is None or len(a) != len(b):
        return False
    try:
        return all(x is y or bool(x == y) for x, y in zip(a, b))
    except (TypeError, ValueError):
        return False


def _columns(pts):
    """A long curve whose x never decreases as four points per pixel column: the first, the
    lowest, the highest and the last (what a 1-px column shows of it); None when it is not such a
    curve or has no more than four points a column.

    The lowest and highest are joined in that order whatever the curve's order within the column:
    the stroke covers the same pixels. A tenth of the time of Matplotlib's simplification on a
    curve of 35,000 points.
    """
    x = pts[:, 0]
    if not np.isfinite(pts).all() or np.any(np.diff(x) < 0):
        return None
    col = np.floor(x)
    starts = np.flatnonzero(np.r_[True, col[1:] != col[:-1]])
    if 4 * len(starts) >= len(pts):
        return None
    last = np.r_[starts[1:], len(pts)] - 1
    out = np.empty((len(starts), 4, 2))
    out[:, 0], out[:, 3] = pts[starts], pts[last]
    out[:, 1, 0] = out[:, 2, 0] = 0.5 * (pts[starts, 0] + pts[last, 0])
    out[:, 1, 1] = np.minimum.reduceat(pts[:, 1], starts)
    out[:, 2, 1] = np.maximum.reduceat(pts[:, 1], starts)
    return out.reshape(-1, 2)


def _simplified(pts, columns=False):
    """A long polyline with the points dropped that no pixel would show: with ``columns``, four
    a pixel column for a curve over x (:func:`_columns`), else matplotlib's own path
    simplification, as Agg applies it (``path.simplify_threshold``); NaN gaps are kept."""
    if len(pts) < 256:
        return pts
    columns = _columns(pts) if columns and len(pts) >= 2048 else None
    if columns is not None:
        return columns
    if not np.all(np.isfinite(pts)):
        return pts
    cleaned = Path(pts).cleaned(simplify=True)
    keep = cleaned.codes != Path.STOP
    return cleaned.vertices[keep]


#: Values the browser takes when a key is missing (figure_view.js): not sent.
_DEFAULTS = {"clip": None, "dash": None, "ma": None, "style": "normal", "weight": "normal", "mode": "default",
             "rot": 0.0, "spacing": 1.2, "fill": None, "stroke": None, "box": None}


def _compact(item):
    """Leave out what the browser assumes anyway and round pixel positions to 0.01 px (a smaller
    message; done in place, so a cached item is compacted once)."""
    for key in [k for k, v in item.items() if k in _DEFAULTS and v == _DEFAULTS[k]]:
        del item[key]
    for key in ("x", "y", "size", "lw"):
        if key in item:
            item[key] = round(item[key], 2)
    if "clip" in item:
        item["clip"] = [round(v, 2) for v in item["clip"]]


def _steps(pts, style):
    """The corners of a step line (``drawstyle='steps-*'``) in pixels."""
    x, y = pts[:, 0], pts[:, 1]
    n = len(x)
    out = np.empty((2 * n - 1, 2))
    if style in ("steps", "steps-pre"):
        out[0::2] = pts
        out[1::2, 0], out[1::2, 1] = x[:-1], y[1:]
    elif style == "steps-post":
        out[0::2] = pts
        out[1::2, 0], out[1::2, 1] = x[1:], y[:-1]
    else:  # steps-mid
        return pts
    return out


def figure_scene(fig, cache=None):
    """The scene of ``fig`` for the browser (a dict with bytes arrays; see the module docstring).

    Returns ``{"width", "height", "items", "axes", "pictures", "skipped"}`` (``axes``: see
    :func:`axes_boxes`). Each item's ``"k"``:
    ``path`` (a polyline, NaN breaks it), ``poly`` (subpaths from ``starts``,
    filled and/or stroked), ``markers``, ``quads`` (a quadrilateral mesh with
    one colour a cell), ``text`` (lines of runs; ``beyond`` places an axis
    label past its tick labels), ``legend`` (entries laid out in the
    browser at matplotlib's location code and paddings, in font sizes) and
    ``image`` (an artist drawn by Matplotlib: ``w`` x ``h`` RGBA pixels at
    ``x``, ``y``; named with the reason in ``"pictures"``).

    ``cache`` (a dict kept between calls for the same figure) keeps each
    axis's ticks and labels while its limits and looks stay: a slider change
    that keeps an axis then costs nothing for it.
    """
    scene = _Scene(fig, cache)
    scene.figure()
    return {"width": float(fig.bbox.width), "height": float(fig.bbox.height), "items": scene.items,
            "axes": axes_boxes(fig), "pictures": sorted(set(scene.pictures)), "skipped": sorted(set(scene.skipped))}


def axes_boxes(fig):
    """[x, y, width, height] in the scene's pixels of each of ``fig.axes`` a student may zoom and
    pan (visible, navigable, not a colour bar), else None: where the view takes zoom and pan."""
    height = fig.bbox.height
    boxes = []
    for ax in fig.axes:
        if ax.get_visible() and ax.get_navigate() and ax.get_label() != "<colorbar>":
            x0, y0, x1, y1 = ax.bbox.extents
            boxes.append([round(float(x0), 2), round(float(height - y1), 2), round(float(x1 - x0), 2),
                          round(float(y1 - y0), 2)])
        else:
            boxes.append(None)
    return boxes
