"""Time the sweeps of crane.numerics.sweeps: 50 × 50 and 100 × 100 grids (not a test).

Run ``python benchmarks/sweep_timing.py`` (add ``--quick`` for the lifting
T × load grid alone). Prints the median wall-clock time of a few runs and the
process (CPU) time of one run, one process, one core: numpy's own threads are
limited to one before numpy is imported.
"""
import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from crane.params.parameters import CraneParameters  # noqa: E402
from crane.numerics.sweeps import sweep  # noqa: E402

#: Grids over the workbook's slider ranges (crane.notebook.widgets.SLIDERS).
GRIDS = {
    "lifting, T x load, paper (closed form)":
        ("lifting", dict(), lambda n: dict(T=np.linspace(0.2, 3.0, n), load=np.linspace(50.0, 1000.0, n))),
    "lifting, T x load, rope-loaded":
        ("lifting", dict(variant="rope-loaded"),
         lambda n: dict(T=np.linspace(0.2, 3.0, n), load=np.linspace(50.0, 1000.0, n))),
    "braking, t_k x speed, paper (closed form)":
        ("braking", dict(), lambda n: dict(t_k=np.linspace(0.2, 5.0, n), speed=np.linspace(0.02, 0.5, n))),
    "braking, t_k x speed, rope-loaded":
        ("braking", dict(variant="rope-loaded"),
         lambda n: dict(t_k=np.linspace(0.2, 5.0, n), speed=np.linspace(0.02, 0.5, n))),
    "lifting, speed x rope length, paper (closed form)":
        ("lifting", dict(), lambda n: dict(speed=np.linspace(0.02, 0.3, n), rope_length=np.linspace(0.25, 2.0, n))),
    "lifting, speed x rope length, rope-loaded":
        ("lifting", dict(variant="rope-loaded"),
         lambda n: dict(speed=np.linspace(0.02, 0.3, n), rope_length=np.linspace(0.25, 2.0, n))),
    "liftoff (speed drive), speed x rope length":
        ("liftoff", dict(drive="speed"),
         lambda n: dict(speed=np.linspace(0.02, 0.3, n), rope_length=np.linspace(0.25, 2.0, n))),
    "liftoff (force drive), speed x rope length":
        ("liftoff", dict(drive="force"),
         lambda n: dict(speed=np.linspace(0.02, 0.3, n), rope_length=np.linspace(0.25, 2.0, n))),
}


def timing(fn, repeat):
    """(median wall time, CPU time of one run) [s] after one warm-up run."""
    fn()
    walls = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        walls.append(time.perf_counter() - start)
    cpu = time.process_time()
    fn()
    return statistics.median(walls), time.process_time() - cpu


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per grid (median)")
    parser.add_argument("--quick", action="store_true", help="only the lifting T x load grid")
    args = parser.parse_args(argv)
    p = CraneParameters.from_table1()
    names = list(GRIDS)[:1] if args.quick else list(GRIDS)
    print(f"{'grid':<52} {'n x n':>8} {'wall [s]':>9} {'cpu [s]':>8}")
    for name in names:
        case, options, axes = GRIDS[name]
        for n in (50, 100):
            wall, cpu = timing(lambda: sweep(p, case, **options, **axes(n)), args.repeat)
            print(f"{name:<52} {f'{n}x{n}':>8} {wall:9.3f} {cpu:8.3f}", flush=True)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"load average (1 min) {load:.2f} on {os.cpu_count()} cores; "
          "times rise with it when the machine is shared")


if __name__ == "__main__":
    main()
