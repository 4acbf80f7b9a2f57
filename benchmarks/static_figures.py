"""Time what the static pictures of the figures cost (crane.notebook.static), not a test.

Run ``python benchmarks/static_figures.py`` (``--no-notebook`` for the explorer alone). Prints

- one explorer (notebook 06's :class:`~crane.notebook.motion.LiftingExplorer`): the median
  wall-clock time of its construction and of its display bundle (what IPython asks for when a cell
  displays it), live (as in JupyterLab and Voila) and with the static pictures on (as the book's
  kernels have them, :func:`crane.notebook.static.enable`);
- Run All of notebook 06 in a fresh kernel (nbclient, as JupyterLab's Run All runs each cell),
  live and with ``CRANE_STATIC_FIGURES=1``.

One process, numpy's own threads limited to one before numpy is imported.
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
from pathlib import Path  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "notebooks" / "06_lifting_start.ipynb"


def explorer_times(runs=3):
    """Median [s] of LiftingExplorer() and of its display bundle."""
    import matplotlib

    matplotlib.use("Agg")
    from crane.notebook.motion import LiftingExplorer

    build, show = [], []
    LiftingExplorer()  # imports and first solves out of the timing
    for _ in range(runs):
        t = time.perf_counter()
        explorer = LiftingExplorer()
        build.append(time.perf_counter() - t)
        t = time.perf_counter()
        explorer.widget._repr_mimebundle_()
        show.append(time.perf_counter() - t)
    return statistics.median(build), statistics.median(show)


def run_all(static):
    """Wall-clock time [s] of executing every cell of notebook 06 in a fresh kernel."""
    import nbformat
    from nbclient import NotebookClient

    env = {k: v for k, v in os.environ.items() if k != "CRANE_STATIC_FIGURES"}
    if static:
        env["CRANE_STATIC_FIGURES"] = "1"
    saved = dict(os.environ)
    os.environ.clear()
    os.environ.update(env)  # the kernel inherits this process's environment
    try:
        nb = nbformat.read(NOTEBOOK, as_version=4)
        client = NotebookClient(nb, timeout=900, kernel_name="python3",
                                resources={"metadata": {"path": str(NOTEBOOK.parent)}})
        t = time.perf_counter()
        client.execute()
        return time.perf_counter() - t
    finally:
        os.environ.clear()
        os.environ.update(saved)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-notebook", action="store_true", help="time the explorer only")
    args = parser.parse_args()
    from crane.notebook import static

    static.disable()
    build, show = explorer_times()
    print(f"LiftingExplorer, live:          construction {build:.2f} s, display bundle {show:.3f} s")
    static.enable()
    build, show = explorer_times()
    static.disable()
    print(f"LiftingExplorer, static on:     construction {build:.2f} s, display bundle {show:.3f} s")
    if not args.no_notebook:
        print(f"Run All of {NOTEBOOK.name}, live:        {run_all(False):.1f} s")
        print(f"Run All of {NOTEBOOK.name}, static on:   {run_all(True):.1f} s")


if __name__ == "__main__":
    main()
