"""The private names of Matplotlib that the live scene reads, in one place.

:mod:`crane.figures.scene` translates a figure into what the browser draws. For a few things
Matplotlib has no public getter: the dash pattern already scaled by the line width, the ticks
an axis would draw now, an annotation's target in pixels, a fancy arrow's path in pixels, a
legend's location code and columns. Each is read here, and only here, by one function.

A release of Matplotlib may rename or change any of them. Then the function raises
:class:`Changed` (never AttributeError or a wrong value in silence), and the scene draws that
artist with Matplotlib itself, as a picture in its place, and names it under the figure (see
:func:`crane.figures.scene.figure_scene`): the student still sees the whole figure.
``tests/figures/test_mpl_private.py`` checks every function against a figure whose answer is known, so
a release that changes one fails the suite (``bash scripts/test.sh --latest`` runs it with the
newest Matplotlib the ranges allow) before it reaches a student.

Read with Matplotlib 3.10 and 3.11 (``constraints.txt``).
"""
import numpy as np

#: Every private name read here, as ``Class.attribute`` (the tests check each).
NAMES = (
    "Axis._major_tick_kw", "Axis._minor_tick_kw", "Axis._update_ticks",
    "Line2D._dash_pattern", "Patch._dash_pattern", "Text._multialignment",
    "Annotation._get_xy_transform", "Annotation._get_xy_display",
    "FancyArrowPatch._get_path_in_displaycoord", "Spine._adjust_location",
    "Legend._fontsize", "Legend._loc", "Legend._ncols", "Text._linespacing",
)


class Changed(Exception):
    """A private name of Matplotlib this module reads is gone or has changed its form."""


def _read(obj, name, check=None):
    try:
        value = getattr(obj, name)
    except AttributeError as exc:
        raise Changed(f"{type(obj).__name__}.{name} is gone") from exc
    if check is not None and not check(value):
        raise Changed(f"{type(obj).__name__}.{name} has changed its form: {value!r:.80}")
    return value


def _call(obj, name, *args):
    method = _read(obj, name, callable)
    try:
        return method(*args)
    except (TypeError, AttributeError) as exc:  # a changed signature or a missing attribute inside
        raise Changed(f"{type(obj).__name__}.{name}{args!r:.60} failed: {exc}") from exc


def tick_keywords(axis):
    """The keywords of an axis's major and minor ticks (``Axis._major_tick_kw``, ``_minor_tick_kw``)
    as a sorted, hashable text: part of the key under which the scene keeps an axis's ticks."""
    major = _read(axis, "_major_tick_kw", lambda v: isinstance(v, dict))
    minor = _read(axis, "_minor_tick_kw", lambda v: isinstance(v, dict))
    return repr(sorted(major.items())), repr(sorted(minor.items()))


def ticks_to_draw(axis):
    """The ticks the axis would draw now, located and labelled (``Axis._update_ticks``)."""
    ticks = _call(axis, "_update_ticks")
    if not isinstance(ticks, (list, tuple)):
        raise Changed(f"Axis._update_ticks returned {type(ticks).__name__}, not a list of ticks")
    return ticks


def dash_pattern(artist):
    """(offset, on-off sequence) [pt] of a line's or patch's dashes, scaled by its line width
    (``_dash_pattern``); the sequence is None for a solid line."""
    offset, seq = _read(artist, "_dash_pattern", lambda v: isinstance(v, tuple) and len(v) == 2)
    return offset, seq


def multialignment(text):
    """The alignment of a text's lines when set explicitly, else None (``Text._multialignment``:
    the public getter answers "left" also when nothing was set)."""
    return _read(text, "_multialignment", lambda v: v is None or isinstance(v, str))


def line_spacing(text):
    """A text's line spacing in font sizes: ``Text.get_linespacing()`` (public from Matplotlib
    3.11 on, where it may answer "normal": 1.2), before that ``Text._linespacing``."""
    getter = getattr(text, "get_linespacing", None)
    value = getter() if callable(getter) else _read(text, "_linespacing")
    if value == "normal":
        return 1.2
    if not isinstance(value, (int, float)) or not value > 0:
        raise Changed(f"a text's line spacing has changed its form: {value!r:.80}")
    return float(value)


def annotation_transform(annotation, renderer, coords):
    """The transform of an annotation's text coordinates ``coords`` (``Annotation._get_xy_transform``)."""
    return _call(annotation, "_get_xy_transform", renderer, coords)


def annotation_target(annotation):
    """Where the annotation's text is, in display pixels (``Annotation._get_xy_display``; the scene
    leaves out an annotation whose place is not finite)."""
    xy = np.asarray(_call(annotation, "_get_xy_display"), dtype=float)
    if xy.shape != (2,):
        raise Changed(f"Annotation._get_xy_display returned shape {xy.shape}, not (2,)")
    return xy


def arrow_display_paths(patch):
    """A fancy arrow's paths in display pixels and whether each is filled
    (``FancyArrowPatch._get_path_in_displaycoord``)."""
    path, fillable = _call(patch, "_get_path_in_displaycoord")
    paths = list(path) if isinstance(path, (list, tuple)) else [path]
    fills = list(fillable) if np.iterable(fillable) else [fillable] * len(paths)
    if len(fills) != len(paths):
        raise Changed("FancyArrowPatch._get_path_in_displaycoord: paths and fills differ in number")
    return paths, fills


def place_spine(spine):
    """Move a straight spine to where the axes' limits put it (``Spine._adjust_location``, which
    Matplotlib calls at a draw; the scene draws without one)."""
    _call(spine, "_adjust_location")


def legend_fontsize(legend):
    """The legend's font size [pt] (``Legend._fontsize``)."""
    return float(_read(legend, "_fontsize", lambda v: isinstance(v, (int, float))))


def legend_location(legend):
    """The legend's location: (code, None) for a code 0-10, (0, (x, y)) for a fixed place in
    axes fractions (``Legend._loc``)."""
    loc = _read(legend, "_loc")
    if isinstance(loc, tuple) and len(loc) == 2:
        return 0, (float(loc[0]), float(loc[1]))
    if isinstance(loc, (int, np.integer)) and 0 <= int(loc) <= 10:
        return int(loc), None
    raise Changed(f"Legend._loc has changed its form: {loc!r:.80}")


def legend_columns(legend):
    """The legend's number of columns (``Legend._ncols``)."""
    return int(_read(legend, "_ncols", lambda v: isinstance(v, (int, np.integer)) and v >= 1))
