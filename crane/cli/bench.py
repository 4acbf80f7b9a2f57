"""Benchmark: our solvers against what a user would write, sweeps, sliders, notebooks.

Run ``python -m crane.cli.bench`` (a table) or ``python -m crane.cli.bench --json``.
Timings are medians over repeated runs on this machine, one process, one core.
Nothing here is a test: the test suite checks correctness only.
"""
import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from crane.numerics import sweeps
from crane.numerics.exact import augmented
from crane.numerics.solvers import solve
from crane.params.parameters import CraneParameters
from crane.physics.model import CraneModel

T_END = 3.0   # s, lifting, Table 1
DT = 1e-3     # s, output every 1 ms


def median_time(fn, repeat, warmup=1):
    """Median wall time of ``fn()`` [s] over ``repeat`` runs after ``warmup``."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def reference_q1(params, t_end=T_END, dt=DT, digits=30):
    """q1 on the output grid at high precision (mpmath, ``digits`` significant).

    The same phases as the solvers, each propagated with exp(G dt) computed
    and applied in multiprecision arithmetic, so the reference is independent
    of double-precision round-off (and of scipy's expm).
    """
    import mpmath as mp

    mp.mp.dps = digits
    model = CraneModel(params, "lifting")
    start, steady = model.phases()
    n_start = int(round(params.T / dt))
    n_all = int(round(t_end / dt))
    if abs(n_start * dt - params.T) > 1e-12:
        raise ValueError("the reference needs T on the output grid")
    y = mp.matrix([*map(mp.mpf, model.initial_state()), 1, 0, 0])
    q1 = [y[0]]
    for phase, steps in ((start, min(n_start, n_all)), (steady, max(n_all - n_start, 0))):
        G = mp.matrix(augmented(phase.A, phase.forcing).tolist())   # forcing in the run's time t
        Phi = mp.expm(G * mp.mpf(dt))
        for _ in range(steps):
            y = Phi * y
            q1.append(y[0])
    return np.array([float(v) for v in q1])


def single_scenario(repeat=30):
    """Times [ms] and largest q1 errors (over the peak) of the four ways to solve."""
    p = CraneParameters.from_table1()
    ref = reference_q1(p)
    peak = ref.max()
    runs = {
        "exact": dict(method="exact"),
        "rk4": dict(method="rk4"),
        "rk45": dict(method="scipy", rtol=1e-8, atol=1e-12),
        "rk45_default": dict(method="scipy", rtol=1e-3, atol=1e-6),  # solve_ivp's defaults
    }
    out = {}
    for name, options in runs.items():
        n = repeat if name == "exact" else max(5, repeat // 6)
        t = median_time(lambda: solve(p, "lifting", t_end=T_END, dt=DT, **options), n)
        q1 = solve(p, "lifting", t_end=T_END, dt=DT, **options).x[0]
        out[f"single_{name}_ms"] = 1e3 * t
        out[f"error_{name}"] = float(np.abs(q1 - ref).max() / peak)
    out["speedup_vs_rk45"] = out["single_rk45_ms"] / out["single_exact_ms"]
    return out


def beam(repeat=5):
    """The girder as a beam (:mod:`crane.physics.beam`): exact lifting 0-3 s of Table 1's beam [ms].

    ``beam_N_1ms_ms``: at the 1 ms output step (the issue's measure; the step check refuses it
    for N >= 3, whose fastest modes 1 ms does not resolve, so it runs with ``allow_coarse``);
    ``beam_N_resolved_ms``: at the step that resolves the fastest mode (what ``solve(..., dt=None)``
    and ``--girder beam`` use), with its step and sample count; the summary (peaks on the exact
    solution) separately.
    """
    from crane.physics.beam import BeamGirder

    p = CraneParameters.from_table1()
    out = {}
    for N in (8, 16):
        g = BeamGirder.from_params(p, modes=N)
        out[f"beam_{N}_1ms_ms"] = 1e3 * median_time(
            lambda: solve(p, "lifting", girder=g, t_end=T_END, dt=DT, allow_coarse=True), repeat)
        r = solve(p, "lifting", girder=g, t_end=T_END, dt=None)
        out[f"beam_{N}_resolved_step_ms"] = 1e3 * float(r.t[1] - r.t[0])
        out[f"beam_{N}_resolved_ms"] = 1e3 * median_time(lambda: solve(p, "lifting", girder=g, t_end=T_END, dt=None),
                                                         max(2, repeat // 2))
        out[f"beam_{N}_resolved_summary_ms"] = 1e3 * median_time(
            lambda: solve(p, "lifting", girder=g, t_end=T_END, dt=None).summary, max(2, repeat // 2)) \
            - out[f"beam_{N}_resolved_ms"]
    from crane.numerics.sweep_beam import beam_sweep

    g8 = BeamGirder.from_params(p, modes=8)
    a, T = np.linspace(0.05, 0.5, 50), np.linspace(0.2, 5.0, 50)
    out["beam_sweep_50x50_s"] = median_time(lambda: beam_sweep(p, g8, a, T), 2)
    return out


def sweep(n=100, repeat=3):
    """Time [s] of an n × n sweep over T and load (lifting): ψ and peak deflection."""
    p = CraneParameters.from_table1()
    T = np.linspace(0.2, 3.0, n)
    load = np.linspace(50.0, 1000.0, n)
    return median_time(lambda: sweeps.sweep_T_load(p, T, load), repeat)


def slider(changes=50, seed=0):
    """Kernel-side slider change of the lifting explorer [ms]: median and 95th percentile.

    A student's drags: each change moves one of the lifting explorer's four
    sliders (T, rope length, load, speed, in turn) by 1 to 4 of its steps,
    up or down at random. The time runs from the value change through the
    re-solve and the artists' update to the scene sent to the browser
    (:mod:`crane.notebook.figure_view`); the browser's part is measured by
    :func:`browser`. Also returns the median of a full matplotlib draw of the
    figure (what an export or the old canvas cost per change).
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    from crane.notebook.motion import LiftingExplorer  # after the backend is chosen

    explorer = LiftingExplorer()
    explorer.widget  # shown: the first scene is sent
    rng = np.random.default_rng(seed)
    names = list(explorer.sliders)
    explorer.update_times_ms.clear()
    for k in range(changes):
        slider = explorer.sliders[names[k % len(names)]]
        step = rng.integers(1, 5) * rng.choice([-1, 1]) * slider.step
        value = slider.value + step
        if not slider.min <= value <= slider.max:
            value = slider.value - step
        slider.value = float(value)
    times = np.array(explorer.update_times_ms)
    full = []
    for _ in range(10):
        start = time.perf_counter()
        explorer.fig.canvas.draw()
        full.append(1e3 * (time.perf_counter() - start))
    return float(np.median(times)), float(np.percentile(times, 95)), float(np.median(full))


def explorer_sliders(changes=12, seed=0):
    """Kernel-side update [ms] of every slider of every explorer of notebooks 01-08: a dict
    "Explorer: slider label" -> (median, p95), over ``changes`` moves of 1 to 4 steps."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from crane.notebook.factor import MapExplorer, SpeedExplorer
    from crane.notebook.forces import DampingExplorer, ForcesExplorer, GirderIdentityExplorer
    from crane.notebook.motion import BrakingExplorer, LiftingExplorer, RK4Explorer
    from crane.notebook.structure import MassReductionExplorer, StiffnessExplorer

    rng = np.random.default_rng(seed)
    out = {}
    for cls in (MassReductionExplorer, StiffnessExplorer, DampingExplorer, GirderIdentityExplorer, ForcesExplorer,
                LiftingExplorer, RK4Explorer, BrakingExplorer, SpeedExplorer, MapExplorer):
        explorer = cls()
        explorer.widget
        for name, slider in explorer.sliders.items():
            if not hasattr(slider, "step") or not isinstance(slider.value, float):
                continue  # dropdowns and toggles
            explorer.update_times_ms.clear()
            for _ in range(changes):
                step = rng.integers(1, 5) * rng.choice([-1, 1]) * slider.step
                value = slider.value + step
                slider.value = float(value if slider.min <= value <= slider.max else slider.value - step)
            times = np.array(explorer.update_times_ms)
            out[f"{cls.__name__}: {slider.description}"] = (float(np.median(times)), float(np.percentile(times, 95)))
    return out


#: The in-browser benchmark of the repository (benchmarks/browser_latency.py); absent in an installed wheel.
BROWSER_BENCHMARK = Path(__file__).resolve().parents[2] / "benchmarks" / "browser_latency.py"


def browser(app="lab", notebooks=("01", "02", "03", "04", "05", "06", "07", "08"), drags=6):
    """In-browser latency of every slider (headless Chromium; see benchmarks/browser_latency.py):
    its result dict, or None without the repository's benchmark or a browser."""
    if not BROWSER_BENCHMARK.exists():
        return None
    import importlib.util

    spec = importlib.util.spec_from_file_location("browser_latency", BROWSER_BENCHMARK)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.run(app=app, notebooks=notebooks, drags=drags)


#: The repository's notebooks (crane/cli/bench.py -> the repository root); absent in an installed wheel.
NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def notebooks(folder=NOTEBOOKS):
    """Time [s] to execute every notebook from a fresh kernel, one after another.

    None where the folder holds no notebook (an installed package has none): a benchmark of
    nothing must not look fast.
    """
    import nbformat
    from nbclient import NotebookClient

    paths = sorted(Path(folder).glob("[0-9][0-9]_*.ipynb"))
    if not paths:
        return None
    os.environ.setdefault("CRANE_TESTING", "1")
    start = time.perf_counter()
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        NotebookClient(nb, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(folder)}}).execute()
    return time.perf_counter() - start


def run(skip_notebooks=False):
    data = single_scenario()
    data["sweep_10k_s"] = sweep(100)
    data["sweep_50x50_s"] = sweep(50)
    data["slider_median_ms"], data["slider_p95_ms"], data["full_redraw_ms"] = slider()
    data["explorer_sliders_ms"] = explorer_sliders()
    data.update(beam())
    data["notebooks_s"] = None if skip_notebooks else notebooks()
    return data


TARGETS = [
    ("single_exact_ms", "one exact scenario [ms]", lambda d: d["single_exact_ms"] <= 2.0, "<= 2 ms"),
    ("speedup_vs_rk45", "exact vs RK45 rtol 1e-8 [x]", lambda d: d["speedup_vs_rk45"] >= 20, ">= 20"),
    ("error_exact", "exact error / peak [-]", lambda d: d["error_exact"] < 1e-9, "< 1e-9"),
    ("sweep_10k_s", "10,000-scenario sweep [s]", lambda d: d["sweep_10k_s"] < 1.0, "< 1 s"),
    ("slider_median_ms", "slider update median [ms]", lambda d: d["slider_median_ms"] < 20, "< 20 ms"),
    ("slider_p95_ms", "slider update 95th pct [ms]", lambda d: d["slider_p95_ms"] < 40, "< 40 ms"),
    ("notebooks_s", "all notebooks [s]", lambda d: d["notebooks_s"] is None or d["notebooks_s"] < 120, "< 120 s"),
    ("beam_16_1ms_ms", "beam N = 16, 1 ms [ms]", lambda d: d["beam_16_1ms_ms"] <= 5.0, "<= 5 ms"),
    ("beam_16_resolved_ms", "beam N = 16, resolved [ms]", lambda d: d["beam_16_resolved_ms"] <= 5.0, "<= 5 ms"),
    ("beam_sweep_50x50_s", "beam sweep 50 x 50, N = 8 [s]", lambda d: d["beam_sweep_50x50_s"] <= 2.0, "<= 2 s"),
]


def table(data):
    rows = ["| measure | value | target | met |", "| --- | --- | --- | --- |"]
    for name, (label) in (
        ("single_exact_ms", "lifting 0-3 s, exact [ms]"),
        ("single_rk4_ms", "lifting 0-3 s, RK4 h = 1 ms [ms]"),
        ("single_rk45_ms", "lifting 0-3 s, solve_ivp RK45 rtol 1e-8 [ms]"),
        ("single_rk45_default_ms", "lifting 0-3 s, solve_ivp defaults [ms]"),
        ("error_exact", "largest q1 error / peak, exact"),
        ("error_rk4", "largest q1 error / peak, RK4"),
        ("error_rk45", "largest q1 error / peak, RK45 rtol 1e-8"),
        ("error_rk45_default", "largest q1 error / peak, RK45 defaults"),
        ("speedup_vs_rk45", "RK45 time / exact time"),
        ("sweep_50x50_s", "50 x 50 sweep [s]"),
        ("sweep_10k_s", "100 x 100 sweep [s]"),
        ("slider_median_ms", "slider change in the kernel (solve, artists, scene), median [ms]"),
        ("slider_p95_ms", "slider change in the kernel, 95th percentile [ms]"),
        ("full_redraw_ms", "full matplotlib draw of the six-panel figure (an export) [ms]"),
        ("notebooks_s", "all notebooks [s]"),
        ("beam_8_1ms_ms", "beam, 8 modes, lifting 0-3 s at 1 ms (allow_coarse) [ms]"),
        ("beam_8_resolved_step_ms", "beam, 8 modes: step that resolves the fastest mode [ms]"),
        ("beam_8_resolved_ms", "beam, 8 modes, lifting 0-3 s at that step [ms]"),
        ("beam_8_resolved_summary_ms", "beam, 8 modes: its summary (exact peaks) [ms]"),
        ("beam_16_1ms_ms", "beam, 16 modes, lifting 0-3 s at 1 ms (allow_coarse) [ms]"),
        ("beam_16_resolved_step_ms", "beam, 16 modes: step that resolves the fastest mode [ms]"),
        ("beam_16_resolved_ms", "beam, 16 modes, lifting 0-3 s at that step [ms]"),
        ("beam_16_resolved_summary_ms", "beam, 16 modes: its summary (exact peaks) [ms]"),
        ("beam_sweep_50x50_s", "beam, 8 modes: 50 x 50 sweep over a/L and T [s]"),
    ):
        value = data.get(name)
        target = next(((t[3], t[2](data)) for t in TARGETS if t[0] == name), ("", None))
        text = "skipped" if value is None else (f"{value:.3g}" if abs(value) < 1e-2 or abs(value) >= 1e4 else f"{value:.3f}")
        met = "" if target[1] is None else ("yes" if target[1] else "**missed**")
        rows.append(f"| {label} | {text} | {target[0]} | {met} |")
    sliders = data.get("explorer_sliders_ms")
    if sliders:
        rows += ["", "| explorer: slider | kernel-side update, median / p95 [ms] |", "| --- | --- |"]
        rows += [f"| {name} | {m:.1f} / {p:.1f} |" for name, (m, p) in sliders.items()]
    live = data.get("browser")
    if live:
        rows += ["", f"In the browser ({live['app']}), from the hand to the pixels; target: median <= 50 ms, "
                 "p95 <= 100 ms, >= 10 repaints in a 1 s drag:", "", live["table"]]
    return "\n".join(rows)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m crane.cli.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--skip-notebooks", action="store_true", help="do not execute the notebooks")
    parser.add_argument("--browser", choices=("lab", "voila"),
                        help="also drag every slider in headless Chromium, in JupyterLab or on the lecture page "
                             "(a clone of the repository with its browser tests set up; takes minutes)")
    args = parser.parse_args(argv)
    data = run(skip_notebooks=args.skip_notebooks)
    if args.browser:
        data["browser"] = browser(app=args.browser)
    print(json.dumps(data, indent=2) if args.json else table(data))
    return 0


if __name__ == "__main__":
    sys.exit(main())
