"""In-browser latency of the live figures: from the hand to the pixels, per slider (not a test).

Opens notebooks in JupyterLab (Run All Cells) or on the lecture page (Voila,
the ``lecture`` template) in headless Chromium, 1366 x 768, and drags every
slider of every explorer with the mouse:

- ``--drags`` quick drags (six mouse moves, then the release; each move is a round trip to
  Chromium, so the six take 300-400 ms on the 2-core machine; ``--hand``: one move per display
  frame over 0.25 s, dispatched in the page, as a hand drags);
  per drag, ``final_ms`` is the time from the last input (move or release) to
  the repaint that first shows the final picture, ``first_ms`` the time from
  the release to the first repaint after it (the measure of issue 12);
- one slow drag over one second (50 moves); ``repaints`` counts the
  repaints during it that showed a new picture, ``settle_ms`` is the time
  from the release to the final picture (no backlog: under 100 ms).

Every repaint of the figure canvas is recorded in the page with a checksum of
its pixels (``tests/browser_support.py``, ``FRAMES_SCRIPT``), so a repaint that
repeats the last picture is counted apart (``identical_after``).

``--floor 0 10 20 40`` measures the way itself instead of the workbook's explorers: a notebook
of probe explorers (one slider, a figure of one curve), each of whose updates keeps the kernel
busy for the given time [ms] and then moves the curve. Its medians are what an explorer whose
update takes that long can reach on this machine and in this app, whatever it computes.

Run::

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/browser_latency.py --notebooks 06 07
    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/browser_latency.py --app voila --notebooks 06
    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/browser_latency.py --hand --floor 0 10 20 40

The servers run on a copy of notebooks/ and data/ in a temporary folder. The
numbers depend on the machine's load: run nothing else meanwhile. Writes
``test-output/browser/drag_latency_<app>.json`` and prints a Markdown table.
"""
import argparse
import json
from pathlib import Path
import statistics
import sys
import tempfile

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

import browser_support as B  # noqa: E402
from crane.params.files import write_new  # noqa: E402

FRACTIONS = (0.62, 0.30, 0.85, 0.15, 0.50, 0.72, 0.40, 0.93, 0.22, 0.58)
LECTURE_TEMPLATE = ROOT / "share" / "jupyter" / "voila" / "templates" / "lecture"


#: The probe explorer of ``--floor``: a LiveFigure like the workbook's (the same view, messages
#: and merging of values), whose update is a busy wait of ``ms`` and a curve moved.
FLOOR_SETUP = """\
import time

import ipywidgets as W
import numpy as np
from IPython.display import display
from matplotlib.figure import Figure

from crane.notebook.widgets import LiveFigure


class Probe(LiveFigure):
    def __init__(self, ms):
        self.ms = ms
        shift = W.FloatSlider(min=0, max=1, step=0.001, value=0.5, description=f"probe, update {ms} ms",
                              continuous_update=True, style={"description_width": "14em"},
                              layout=W.Layout(width="32em"))
        fig = Figure(figsize=(6, 3))
        ax = fig.subplots()
        self.x = np.linspace(0, 1, 200)
        self.line, = ax.plot(self.x, np.sin(2 * np.pi * self.x))
        ax.set_ylim(-1.1, 1.1)
        super().__init__({"shift": shift}, fig)

    def update(self):
        end = time.perf_counter() + self.ms / 1e3
        while time.perf_counter() < end:  # the kernel busy, as with a solve
            pass
        shift = self.sliders["shift"].value
        self.line.set_ydata(np.sin(2 * np.pi * (self.x + shift)))
        self.show_readout([("shift", f"{shift:.3f}")])
"""
FLOOR_NOTEBOOK = "99_floor_probe.ipynb"


def floor_notebook(compute_ms):
    """The ``--floor`` notebook (nbformat 4 as a dict): one probe explorer per update time [ms]."""
    cells = [FLOOR_SETUP] + [f"display(Probe({int(ms)}).widget)" for ms in compute_ms]
    return {"cells": [{"cell_type": "code", "execution_count": None, "id": f"probe-{k}", "metadata": {},
                       "outputs": [], "source": source} for k, source in enumerate(cells)],
            "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"}},
            "nbformat": 4, "nbformat_minor": 5}


def percentile(values, q):
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    k = (len(values) - 1) * q / 100
    lo, hi = int(k), min(int(k) + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (k - lo)


open_lab = B.open_in_lab
wait_canvases = B.wait_figures_drawn


def measure_slider(page, index, drags, slow=True, hand=False):
    info = page.evaluate(B.MARK_INDEX_SCRIPT, index)
    if not info.get("figure"):
        return None
    B.scroll_to_slider(page)
    quick = []
    for k in range(drags):
        before = B.current_frame_hash(page)
        B.arm_frames(page)
        fraction = FRACTIONS[(k + index) % len(FRACTIONS)]
        moves = B.hand_drag_to(page, fraction)["moves"] if hand else 6
        if not hand:
            B.drag_slider_to(page, fraction)
        quick.append({**B.frame_stats(B.frames_quiet(page), before), "moves": moves})
    out = {"label": info["label"], "quick": quick,
           "median_ms": statistics.median(q["final_ms"] for q in quick),
           "p95_ms": percentile([q["final_ms"] for q in quick], 95),
           "first_median_ms": percentile([q["first_ms"] for q in quick], 50),
           "first_max_ms": max((q["first_ms"] for q in quick if q["first_ms"] is not None), default=None),
           "identical_after": sum(q["identical_after"] for q in quick),
           "moves_median": statistics.median(q["moves"] for q in quick)}
    kernel = [k for q in quick for k in q["kernel_ms"]]
    paint = [k for q in quick for k in q.get("paint_ms", [])]
    if slow:
        before = B.current_frame_hash(page)
        B.arm_frames(page)
        last = FRACTIONS[(drags - 1 + index) % len(FRACTIONS)] if drags else 0.5
        B.slow_drag_to(page, 0.1 if last > 0.5 else 0.9)  # across most of the track
        s = B.frame_stats(B.frames_quiet(page), before)
        out.update(slow_repaints=s["repaints"], slow_settle_ms=s["final_ms"], slow_drag_ms=s["drag_ms"])
        kernel += s["kernel_ms"]
        paint += s.get("paint_ms", [])
    out["kernel_median_ms"] = statistics.median(kernel) if kernel else None
    out["kernel_p95_ms"] = percentile(kernel, 95)
    out["paint_median_ms"] = statistics.median(paint) if paint else None
    for key in ("to_message_ms", "message_to_picture_ms"):
        values = [q[key] for q in quick if q.get(key) is not None]
        out[key.replace("_ms", "_median_ms")] = statistics.median(values) if values else None
    return out


def run_page(page, drags, only=None, hand=False):
    labels = page.evaluate(B.SLIDER_LABELS_SCRIPT)
    rows = []
    for index, label in enumerate(labels):
        if only and not any(label.startswith(o) for o in only):
            continue
        row = measure_slider(page, index, drags, hand=hand)
        if row:
            rows.append(row)
            print(f"  {row['label']:<40} median {row['median_ms']:7.1f} ms  p95 {row['p95_ms']:7.1f} ms  "
                  f"first {row['first_median_ms'] or 0:6.1f} ms  repaints/1 s {row.get('slow_repaints')}  "
                  f"settle {row.get('slow_settle_ms', 0):6.1f} ms  kernel {row['kernel_median_ms'] or 0:5.1f} ms  "
                  f"paint {row['paint_median_ms'] or 0:5.1f} ms  input->message {row['to_message_median_ms'] or 0:5.1f} ms  "
                  f"message->picture {row['message_to_picture_median_ms'] or 0:5.1f} ms",
                  flush=True)
    return rows


def table(results):
    lines = ["| notebook | slider | median [ms] | p95 [ms] | repaints in a 1 s drag | settle after it [ms] "
             "| kernel-side update, median / p95 [ms] | page's paint, median [ms] "
             "| last input to the message, median [ms] | message to the picture, median [ms] |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    fmt = lambda v: "–" if v is None else f"{v:.0f}"  # noqa: E731
    for nb, rows in results.items():
        for r in rows:
            lines.append(f"| {nb[:2]} | {r['label']} | {r['median_ms']:.0f} | {r['p95_ms']:.0f} | "
                         f"{r.get('slow_repaints', '')} | {fmt(r.get('slow_settle_ms'))} | "
                         f"{fmt(r.get('kernel_median_ms'))} / {fmt(r.get('kernel_p95_ms'))} | "
                         f"{fmt(r.get('paint_median_ms'))} | {fmt(r.get('to_message_median_ms'))} | "
                         f"{fmt(r.get('message_to_picture_median_ms'))} |")
    return "\n".join(lines)


def run(app="lab", notebooks=("06", "07"), drags=6, only=None, out=ROOT / "test-output" / "browser", hand=False,
        floor=None):
    """Drag every slider of the notebooks ``notebooks`` (number prefixes) in ``app``, or of the
    probe explorers of ``floor`` (their update times [ms]) instead; returns
    ``{"app", "results": {notebook: [row, ...]}, "table"}`` and writes ``drag_latency_<app>.json``
    (``floor_latency_<app>.json`` for the probes)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = [p.name for p in sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")) if p.name[:2] in notebooks]
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        workbook = B.copy_workbook(tmp / "wb")
        if floor:
            (workbook / FLOOR_NOTEBOOK).write_text(json.dumps(floor_notebook(floor), indent=1))
            names = [FLOOR_NOTEBOOK]
        with B.launch_chromium(tmp / "profile", viewport=B.LAB_SCREEN) as context:
            B.record_frames(context)
            if app == "lab":
                with B.jupyterlab(workbook, tmp / "home", out / "bench_jupyterlab.log") as server:
                    for name in names:
                        print(name, flush=True)
                        page = context.new_page()
                        open_lab(page, server, name)
                        wait_canvases(page)
                        results[name] = run_page(page, drags, only, hand)
                        page.close()
            else:
                for name in names:
                    print(name, flush=True)
                    env = {"JUPYTER_PATH": str(LECTURE_TEMPLATE.parents[2])}
                    with B.voila(workbook / name, tmp / f"home-{name}", out / "bench_voila.log",
                                 extra=["--theme=light", "--template=lecture"], env=env) as server:
                        page = context.new_page()
                        page.goto(f"{server.base}/")
                        wait_canvases(page, timeout_s=180)
                        results[name] = run_page(page, drags, only, hand)
                        page.close()
    text = json.dumps(results, indent=2)
    write_new(out / f"{'floor' if floor else 'drag'}_latency_{app}.json", lambda handle: handle.write(text), overwrite=True)  # whole or not at all
    return {"app": app, "results": results, "table": table(results)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--app", choices=("lab", "voila"), default="lab")
    parser.add_argument("--notebooks", nargs="*", default=["06", "07"], help="number prefixes, e.g. 06 07")
    parser.add_argument("--drags", type=int, default=6)
    parser.add_argument("--only", nargs="*", help="slider label prefixes")
    parser.add_argument("--out", default=str(ROOT / "test-output" / "browser"))
    parser.add_argument("--hand", action="store_true",
                        help="quick drags as a hand makes them: one move per display frame over 0.25 s")
    parser.add_argument("--floor", nargs="*", type=int, metavar="MS",
                        help="drag probe explorers whose update takes MS ms each, instead of the notebooks")
    args = parser.parse_args(argv)
    print(run(args.app, args.notebooks, args.drags, args.only, args.out, args.hand, args.floor)["table"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
