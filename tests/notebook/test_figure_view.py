"""The live figures' scene: what the browser draws is the matplotlib figure the export saves.

:func:`crane.figures.scene.figure_scene` turns a figure into pixels and text
for the browser (``crane/notebook/figure_view.js`` paints them). These tests
hold the scene against matplotlib itself, computed another way:

- every data line is there, at the pixels matplotlib's transforms give, and the
  simplified polyline keeps the extremes (the peak a student reads);
- the tick labels are the ones a real Agg draw makes, at the ticks' pixels;
- the cached scene equals a scene built from nothing;
- every explorer of notebooks 01-08 translates completely (nothing skipped);
- mathtext becomes runs (subscripts, Greek, accents).

The browser side is tested in ``tests/browser/test_browser_drag.py``.
"""
import numpy as np
import pytest

from crane.figures.mathtext import ACCENT, ITALIC, SUB, SUP, text_runs
from crane.figures.plotting import live_figure
from crane.figures.scene import figure_scene
from explorer_classes import explorers


def floats(item):
    return np.frombuffer(item["xy"], dtype="<f4").reshape(-1, 2)


@pytest.fixture(scope="module")
def lifting():
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()
    explorer.widget  # displayed: the figure is sent
    return explorer


@pytest.mark.parametrize("cls", explorers(), ids=lambda c: c.__name__)
def test_every_explorer_translates_completely(cls):
    """Nothing of any explorer's figure is left out of the scene, and each has what a figure needs."""
    explorer = cls()
    explorer.widget  # what a notebook displays: it sends the figure as built
    scene = explorer.view.scene
    assert scene["skipped"] == [], f"{cls.__name__}: not drawn in the browser: {scene['skipped']}"
    assert scene["pictures"] == [], f"{cls.__name__}: drawn as still pictures, not live: {scene['pictures']}"
    kinds = {item["k"] for item in scene["items"]}
    assert {"path", "text"} <= kinds or {"quads", "text"} <= kinds, kinds
    assert scene["width"] == explorer.fig.bbox.width and scene["height"] == explorer.fig.bbox.height
    for item in scene["items"]:
        if "xy" in item:
            xy = floats(item)
            finite = xy[np.isfinite(xy).all(axis=1)]
            # every drawn point lies near the figure (a line may leave its axes, not the page by far)
            assert finite.size == 0 or (np.abs(finite) < 1e5).all(), item["k"]


def test_the_data_lines_are_where_matplotlib_puts_them(lifting):
    """q1(t) in the scene: its end points and its peak at matplotlib's pixels (to 0.01 px)."""
    line = lifting.drawing.q1_line
    fig = lifting.fig
    px = line.get_transform().transform(line.get_xydata())
    px[:, 1] = fig.bbox.height - px[:, 1]
    paths = [floats(i) for i in lifting.view.scene["items"] if i["k"] == "path"]
    match = [p for p in paths if len(p) > 10 and np.allclose(p[0], px[0], atol=0.01)
             and np.allclose(p[-1], px[-1], atol=0.01)]
    assert match, "q1(t) is not in the scene"
    shown = match[0]
    assert len(shown) < len(px)  # simplified: fewer points than the 3001 samples...
    # ...but the peak (the smallest canvas y) and the lowest point are kept (Matplotlib 3.11's path
    # simplification keeps them exactly, 3.10's within 0.02 px)
    assert shown[:, 1].min() == pytest.approx(px[:, 1].min(), abs=0.05)
    assert shown[:, 1].max() == pytest.approx(px[:, 1].max(), abs=0.05)
    # and every sample lies within half a pixel of the polyline drawn
    a, b = shown[:-1].astype(float), shown[1:].astype(float)
    ab = b - a
    u = np.clip(((px[:, None, :] - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    distance = np.linalg.norm(a + u[..., None] * ab - px[:, None, :], axis=-1).min(axis=1)
    assert distance.max() < 0.5


def test_the_peak_marker_shows_the_solved_peak(lifting):
    """The marker item sits at (t_peak, q1_max) of the result through the axes' transform."""
    s = lifting.result.summary
    ax = lifting.drawing.ax_q1
    x, y = ax.transData.transform((s.t_q1_max_s, s.q1_max_m * 1e3))
    markers = [floats(i)[0] for i in lifting.view.scene["items"] if i["k"] == "markers" and i["marker"] == "v"]
    assert any(np.allclose(m, (x, lifting.fig.bbox.height - y), atol=0.01) for m in markers)


def test_tick_labels_are_those_of_a_real_draw(lifting):
    """The scene's tick labels are the texts and places an Agg draw gives (another code path)."""
    fig = lifting.fig
    scene = figure_scene(fig)
    fig.canvas.draw()
    texts = [(i["lines"][0][0][0] if i["lines"][0] else "", i["x"], i["y"])
             for i in scene["items"] if i["k"] == "text" and i["lines"] and i["lines"][0]]
    for ax in (lifting.drawing.ax_q1, lifting.drawing.ax_S, lifting.drawing.ax_q3):
        for label in [*ax.get_xticklabels(), *ax.get_yticklabels()]:
            x, y = label.get_transform().transform(label.get_position())
            is_x = label in ax.get_xticklabels()
            loc = label.get_position()[0 if is_x else 1]
            lo, hi = sorted((ax.xaxis if is_x else ax.yaxis).get_view_interval())
            if not label.get_visible() or not label.get_text() or not lo - 1e-9 * (hi - lo) <= loc <= hi + 1e-9 * (hi - lo):
                continue  # a tick outside the view, not drawn
            key = (label.get_text(), x, fig.bbox.height - y)
            # the same text within half a pixel (positions round differently between releases)
            assert any(t == key[0] and abs(tx - key[1]) <= 0.5 and abs(ty - key[2]) <= 0.5 for t, tx, ty in texts), \
                f"tick label {key} of a draw is not in the scene"


def test_the_cache_changes_nothing(lifting):
    """A scene from the view's cache equals one built from nothing, after changes that keep and that
    move the axes; the cache is used (the same item objects) when the axes stay."""
    view = lifting.view
    for T in (0.5, 0.55, 2.0, 0.5):
        lifting.set(T=T)
        fresh = figure_scene(lifting.fig)
        assert view.scene["items"] == fresh["items"], f"T = {T}"
    first = view.show()
    second = view.show()
    shared = sum(a is b for a, b in zip(first["items"], second["items"]))
    assert shared > len(first["items"]) // 2  # the axes' ticks and labels came from the cache


def test_a_change_sends_a_new_scene(lifting):
    """Each slider change sends one scene, with the kernel's time of the change."""
    before = lifting.view.frame
    lifting.set(rope_length=1.2)
    lifting.set(rope_length=1.4)
    assert lifting.view.frame == before + 2
    assert 0 < lifting.view.kernel_ms < 5000


def applied(base_items, msg, buffers):
    """The scene a view makes of a patch, by the rule of ``figure_view.js`` (its ``onMessage``)."""
    assert len(base_items) == msg["base_n"]
    sent = [{k: (bytes(buffers[v["$buffer"]]) if isinstance(v, dict) and "$buffer" in v else v)
             for k, v in item.items()} for item in msg["items"]]
    it = iter(sent)
    return [base_items[k] if k >= 0 else next(it) for k in msg["src"]]


def test_a_patch_rebuilds_the_scene_also_when_its_item_count_changes(monkeypatch):
    """Each change after the first goes as a patch, also when the axes get a tick more or fewer (the
    count of items changes); the view's rule rebuilds the kernel's scene from it exactly, and the
    patch carries fewer bytes than the whole scene."""
    from crane.notebook.figure_view import FigureView, pack

    fig, ax = live_figure(1, 1, figsize=(5, 3))
    (line,) = ax.plot(np.linspace(0, 1, 400), np.linspace(0, 1, 400) ** 2)
    ax.set_title("q1(t)")
    view = FigureView(fig)
    messages = []
    monkeypatch.setattr(view, "send", lambda msg, buffers=None: messages.append((msg, buffers or [])))
    shown = [view.scene["items"]]
    counts = set()
    for top in (1.0, 1.3, 2.2, 5.0, 0.7, 1.0):  # the x axis gets other ticks: a count of items each
        line.set_data(np.linspace(0, top, 400), np.linspace(0, 1, 400) ** 3)
        ax.set_xlim(0, top)
        scene = view.show()
        msg, buffers = messages[-1]
        assert msg["kind"] == "patch" and msg["base"] == msg["frame"] - 1
        shown.append(applied(shown[-1], msg, buffers))
        assert shown[-1] == scene["items"], f"xlim up to {top}"
        assert sum(map(len, buffers)) < sum(map(len, pack(scene["items"])[1]))
        counts.add(len(scene["items"]))
    assert len(counts) > 1  # the item count did change


def test_a_changed_legend_and_a_new_title_reach_the_scene():
    """Text and legend entries are read from the figure at each scene, not kept from the first."""
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    (line,) = ax.plot([0, 1], [0, 1], label="first")
    ax.legend(loc="lower right")
    one = figure_scene(fig)
    line.set_label("second")
    ax.legend(loc="lower right")
    ax.set_title("ψ = 1.473")
    two = figure_scene(fig)
    legends = [[i for i in s["items"] if i["k"] == "legend"][0]["entries"][0]["lines"] for s in (one, two)]
    assert legends == [[[["first", 0]]], [[["second", 0]]]]
    assert any(i["k"] == "text" and i["lines"] == [[["ψ = 1.473", 0]]] for i in two["items"])


def test_a_best_legend_is_sent_where_matplotlib_puts_it_for_the_data_now():
    """loc="best" moves with the data: the scene sends the box Matplotlib's own search chose
    (upper left corner, no gap), and a new scene follows the data though the legend is unchanged."""
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    (line,) = ax.plot([0, 1], [1, 0], label="falling")
    ax.set(xlim=(0, 1), ylim=(0, 1))
    legend = ax.legend(loc="best")

    def sent():
        item = [i for i in figure_scene(fig, cache)["items"] if i["k"] == "legend"][0]
        box = legend.get_window_extent(fig.canvas.get_renderer())
        return item, box

    cache = {}
    for ys in ([1, 0], [0, 1]):  # falling: the upper right is free; rising: the upper left
        line.set_ydata(ys)
        item, box = sent()
        assert item["loc"] == 2 and item["borderaxespad"] == 0.0
        x, y, w, h = item["anchor"]
        assert (x, y) == pytest.approx((box.x0, fig.bbox.height - box.y1), abs=0.01)
        assert (box.x0 > fig.bbox.width / 2) == (ys == [1, 0])


def agg_pixels(fig):
    """The figure as Matplotlib's Agg draws it: (height, width, 4) uint8."""
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


def test_an_artist_it_cannot_translate_is_drawn_as_a_picture_and_named():
    """An image (no translation for its kind) is not dropped: it comes as Matplotlib's pixels, in
    its place, and is named once; the rest of the figure stays live."""
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    ax.imshow(np.eye(3), cmap="gray_r", interpolation="nearest")
    ax.plot([0, 2], [0, 2], color="red")
    whole = agg_pixels(fig)  # first, as a notebook shows it: the draw also sets imshow's equal aspect
    scene = figure_scene(fig)
    assert scene["skipped"] == [] and scene["pictures"] == ["AxesImage (no translation for its kind)"]
    (image,) = [i for i in scene["items"] if i["k"] == "image"]
    pixels = np.frombuffer(image["rgba"], dtype=np.uint8).reshape(image["h"], image["w"], 4)
    # where the axes are, as Agg draws the whole figure: the picture sits on the same pixels
    x0, y1 = ax.transData.transform((-0.5, -0.5))
    x1, y0 = ax.transData.transform((2.5, 2.5))
    height = fig.bbox.height
    assert image["x"] == pytest.approx(x0, abs=1.5) and image["y"] == pytest.approx(height - y1, abs=1.5)
    assert image["w"] == pytest.approx(x1 - x0, abs=2) and image["h"] == pytest.approx(y1 - y0, abs=2)
    x, y = int(image["x"]), int(image["y"])
    corner = whole[y + 2, x + 2, :3]  # the top-left cell: eye(3)[0, 0] = 1, black in gray_r
    assert np.all(pixels[2, 2, :3] == corner) and np.all(corner < 10)
    assert any(i["k"] == "path" and i.get("stroke", "").startswith("rgba(255,0,0") for i in scene["items"])
    order = [i["k"] for i in scene["items"]]
    assert order.index("image") < max(k for k, i in enumerate(scene["items"]) if i["k"] == "path")


def test_a_changed_private_name_turns_its_artist_into_a_picture(monkeypatch):
    """Should a Matplotlib release change what the legend's translation reads, the legend comes
    as a picture, named with the reason, and the curves stay live."""
    from crane.figures import mpl_private
    from crane.notebook.figure_view import scene_notice

    def changed(legend):
        raise mpl_private.Changed("Legend._ncols is gone")

    monkeypatch.setattr(mpl_private, "legend_columns", changed)
    fig, ax = live_figure(1, 1, figsize=(4, 3))
    ax.plot([0, 1], [0, 1], label="q1")
    ax.legend(loc="upper left")
    scene = figure_scene(fig)
    kinds = [i["k"] for i in scene["items"]]
    assert "legend" not in kinds and kinds.count("image") == 1 and "path" in kinds
    assert scene["pictures"] == ["Legend (Legend._ncols is gone)"]
    assert scene_notice(scene) == "Drawn by Matplotlib as a still picture, not live: Legend (Legend._ncols is gone)."
    (image,) = [i for i in scene["items"] if i["k"] == "image"]
    box = ax.get_legend().get_window_extent(fig.canvas.get_renderer())
    assert image["x"] == pytest.approx(box.x0, abs=2) and image["w"] == pytest.approx(box.width, abs=5)


@pytest.mark.parametrize("source, runs", [
    ("Girder deflection $q_1$ [mm]", [["Girder deflection ", 0], ["q", ITALIC], ["1", SUB], [" [mm]", 0]]),
    (r"Drum speed $\dot q_3$ [m/s]", [["Drum speed ", 0], ["q", ITALIC], ["\u02d9", ACCENT], ["3", SUB],
                                      [" [m/s]", 0]]),
    (r"$\mathdefault{10^{-2}}$", [["10", 0], ["\u22122", SUP]]),
    (r"$\psi$ [-]", [["\u03c8", ITALIC], [" [-]", 0]]),
    ("static $q_{1st}$", [["static ", 0], ["q", ITALIC], ["1", SUB], ["st", SUB | ITALIC]]),
    (r"price \$5", [["price $5", 0]]),
])
def test_mathtext_becomes_runs(source, runs):
    assert text_runs(source) == [runs]


def test_multiline_text_keeps_its_lines():
    assert text_runs("a\n$b$") == [[["a", 0]], [["b", ITALIC]]]


def test_values_from_a_drag_are_merged_never_queued(lifting):
    """In a kernel (a running event loop), values the browser sends while the figure is being updated
    are merged: three values in quick succession give one update, with the newest value."""
    import asyncio

    slider = lifting.sliders["T"]
    before = len(lifting.update_times_ms)

    async def drag():
        for value in (0.8, 0.9, 1.0):
            with slider._lock_property(value=value):  # as ipywidgets applies a value from the browser
                slider.value = value
        assert len(lifting.update_times_ms) == before  # nothing computed yet: the kernel answers first
        await asyncio.sleep(0.05)

    asyncio.run(drag())
    assert len(lifting.update_times_ms) == before + 1
    assert lifting.result.params.T == 1.0


def test_a_failed_update_is_shown_in_the_readout(lifting, monkeypatch):
    """In a kernel, an error of an update goes to the readout (one line), not to a traceback."""
    from crane.notebook import widgets

    monkeypatch.setattr(widgets, "_in_ipython", lambda: True)
    monkeypatch.setattr(lifting, "update", lambda: (_ for _ in ()).throw(ValueError("no such load")))
    lifting.set(load=300)
    assert "could not update the figure: ValueError: no such load" in lifting.readout.value


def test_slider_values_sent_by_the_view_drive_the_figure(lifting):
    """A value the view forwards while the hand moves is applied as ipywidgets applies one from the
    browser: the slider takes it, the figure follows; a value that is not a slider's is ignored."""
    import asyncio

    index = list(lifting.sliders).index("rope_length")
    before = lifting.view.frame

    async def drag():
        for value in (1.1, 1.2, 1.3):
            lifting.view._on_view_msg(lifting.view, {"kind": "input", "index": index, "value": value}, [])
        for junk in ({"kind": "input", "index": 99, "value": 1.0}, {"kind": "input", "index": index, "value": "x"},
                     {"kind": "input", "index": index, "value": float("nan")}, ["not", "a", "dict"]):
            lifting.view._on_view_msg(lifting.view, junk, [])
        await asyncio.sleep(0.05)

    asyncio.run(drag())
    assert lifting.sliders["rope_length"].value == 1.3
    assert lifting.result.params.l == pytest.approx(1.3)
    assert lifting.view.frame == before + 1  # three values, one update


@pytest.mark.parametrize("content, reason", [
    ({"kind": "input", "index": 0, "value": int("9" * 401)}, "bad value"),  # once an OverflowError
    ({"kind": "input", "index": 0, "value": float("inf")}, "bad value"),
    ({"kind": "input", "index": 0, "value": float("-inf")}, "bad value"),
    ({"kind": "input", "index": 0, "value": float("nan")}, "bad value"),
    ({"kind": "input", "index": 0, "value": True}, "bad value"),
    ({"kind": "input", "index": 0, "value": "1.2"}, "bad value"),
    ({"kind": "input", "index": 0, "value": None}, "bad value"),
    ({"kind": "input", "index": 0, "value": [1.2]}, "bad value"),
    ({"kind": "input", "index": 0}, "bad value"),
    ({"kind": "input", "index": -1, "value": 1.0}, "bad index"),   # once the last slider
    ({"kind": "input", "index": 99, "value": 1.0}, "bad index"),
    ({"kind": "input", "index": 0.0, "value": 1.0}, "bad index"),
    ({"kind": "input", "index": "0", "value": 1.0}, "bad index"),
    ({"kind": "input", "index": True, "value": 1.0}, "bad index"),
    ({"kind": "input", "index": int("9" * 401), "value": 1.0}, "bad index"),
    ({"kind": "drop tables"}, "unknown kind"),
    ({}, "unknown kind"),
    (["not", "a", "dict"], "not a dict"),
    (None, "not a dict"),
])
def test_a_browser_message_that_is_not_a_slider_value_is_ignored_and_counted(lifting, content, reason):
    before = {name: s.value for name, s in lifting.sliders.items()}
    frame, ignored = lifting.view.frame, lifting.view.ignored.copy()
    lifting.view._on_view_msg(lifting.view, content, [])  # never raises
    assert lifting.view.ignored - ignored == {reason: 1}
    assert {name: s.value for name, s in lifting.sliders.items()} == before and lifting.view.frame == frame


def test_a_browser_value_beyond_a_slider_is_clipped_to_its_range(lifting):
    ignored = lifting.view.ignored.copy()
    for name, value, expected in (("rope_length", 1e300, "max"), ("rope_length", -5.0, "min"),
                                  ("load", 10**30, "max"), ("T", 0, "min")):
        slider = lifting.sliders[name]
        index = list(lifting.sliders).index(name)
        lifting.view._on_view_msg(lifting.view, {"kind": "input", "index": index, "value": value}, [])
        assert slider.value == getattr(slider, expected), name
    assert lifting.view.ignored == ignored
    assert np.isfinite(lifting.result.summary.psi_girder)


def test_a_failing_handler_is_counted_not_raised(lifting, monkeypatch):
    monkeypatch.setattr(lifting.view, "on_input", lambda *_: 1 / 0)
    ignored = lifting.view.ignored.copy()
    lifting.view._on_view_msg(lifting.view, {"kind": "input", "index": 0, "value": 1.0}, [])
    assert lifting.view.ignored - ignored == {"handler failed": 1}


def zoom_box(ax, fig, x, y):
    """The pixel rectangle of the scene (origin top left) over data ranges x and y of ``ax``."""
    (a, b), (c, d) = ax.transData.transform([(x[0], y[0]), (x[1], y[1])])
    h = fig.bbox.height
    return [float(a), float(h - b), float(c), float(h - d)]


def test_zoom_is_kept_while_the_sliders_move_and_home_gives_the_explorers_view_back():
    """A rectangle over the first 50 ms of q1(t) zooms there; a slider moved keeps the zoom (the
    curve is the new one); the limits are the figure's own (what an export saves); home gives the
    explorer's limits back."""
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()
    explorer.widget
    view, ax, fig = explorer.view, explorer.drawing.ax_q1, explorer.fig
    k = fig.axes.index(ax)
    assert view.scene["axes"][k] is not None
    view._on_view_msg(view, {"kind": "zoom", "axes": k, "box": zoom_box(ax, fig, (0.0, 0.05), (1.3, 2.0))}, [])
    assert ax.get_xlim() == pytest.approx((0.0, 0.05), abs=1e-9) and ax.get_ylim() == pytest.approx((1.3, 2.0))
    frame = view.frame
    explorer.set(T=2.5)
    assert view.frame > frame and ax.get_xlim() == pytest.approx((0.0, 0.05), abs=1e-9)
    assert explorer.result.params.T == 2.5
    explorer.set(T=1.5)
    view._on_view_msg(view, {"kind": "home", "axes": k}, [])
    # the limits an explorer never zoomed has after the same moves (its y range only grows)
    twin = LiftingExplorer()
    twin.widget
    twin.set(T=2.5).set(T=1.5)
    assert (ax.get_xlim(), ax.get_ylim()) == (twin.drawing.ax_q1.get_xlim(), twin.drawing.ax_q1.get_ylim()) and view.zoomed == {}
    assert not view.ignored


def test_pan_moves_the_view_by_the_drag():
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()
    explorer.widget
    view, ax, fig = explorer.view, explorer.drawing.ax_q1, explorer.fig
    k = fig.axes.index(ax)
    x0, x1 = ax.get_xlim()
    per_px = (x1 - x0) / ax.bbox.width
    view._on_view_msg(view, {"kind": "pan", "axes": k, "by": [50.0, 0.0]}, [])  # dragged 50 px right
    assert ax.get_xlim() == pytest.approx((x0 - 50 * per_px, x1 - 50 * per_px))
    view._on_view_msg(view, {"kind": "home", "axes": -1}, [])
    assert ax.get_xlim() == pytest.approx((x0, x1))


def test_a_twin_axes_zooms_with_its_partner():
    """The drum panel's two y scales (speed and travel) share one place: a zoom sets both."""
    from crane.notebook.motion import LiftingExplorer

    explorer = LiftingExplorer()
    explorer.widget
    view, fig = explorer.view, explorer.fig
    drum, travel = explorer.drawing.ax_drum, explorer.drawing.ax_q3
    k = fig.axes.index(drum)
    view._on_view_msg(view, {"kind": "zoom", "axes": k, "box": zoom_box(drum, fig, (0.0, 1.0), (0.0, 0.1))}, [])
    assert drum.get_xlim() == pytest.approx((0.0, 1.0)) and travel.get_xlim() == pytest.approx((0.0, 1.0))
    assert set(view.zoomed) == {fig.axes.index(drum), fig.axes.index(travel)}


@pytest.mark.parametrize("content, reason", [
    ({"kind": "zoom", "axes": 99, "box": [0, 0, 10, 10]}, "bad axes"),
    ({"kind": "zoom", "axes": "0", "box": [0, 0, 10, 10]}, "bad axes"),
    ({"kind": "zoom", "axes": 0, "box": [0, 0, 10]}, "bad value"),
    ({"kind": "zoom", "axes": 0, "box": [0, 0, float("nan"), 10]}, "bad value"),
    ({"kind": "pan", "axes": 0, "by": ["1", 2]}, "bad value"),
    ({"kind": "home", "axes": True}, "bad axes"),
])
def test_a_bad_navigation_message_is_ignored_and_counted(lifting, content, reason):
    limits = [(a.get_xlim(), a.get_ylim()) for a in lifting.fig.axes]
    before = lifting.view.ignored[reason]
    lifting.view._on_view_msg(lifting.view, content, [])
    assert lifting.view.ignored[reason] == before + 1
    assert [(a.get_xlim(), a.get_ylim()) for a in lifting.fig.axes] == limits


@pytest.mark.parametrize("lecture", [False, True], ids=["notebook", "lecture"])
def test_the_lecture_page_gets_larger_figures_fitted_to_the_page(lecture, monkeypatch):
    """On the lecture page an explorer's figure is LECTURE_FIGURE_SCALE times larger and its view
    scales it to the page (``fit``); in a notebook it is shown at its own size, pixel for pixel."""
    from crane.figures.plotting import LECTURE_FIGURE_SCALE, LECTURE_MIN_TEXT_PT
    from crane.notebook.motion import LiftingExplorer

    monkeypatch.setenv("CRANE_LECTURE", "1" if lecture else "0")
    explorer = LiftingExplorer()
    width, height = explorer.fig.get_size_inches()
    scale = LECTURE_FIGURE_SCALE if lecture else (1.0, 1.0)
    assert (width, height) == pytest.approx((8.8 * scale[0], 4.2 * scale[1]))
    assert explorer.view.fit is lecture
    (legend,) = explorer.fig.legends  # the deflection panel's, in a row under the title
    assert (legend.texts[0].get_fontsize() >= LECTURE_MIN_TEXT_PT) is lecture
