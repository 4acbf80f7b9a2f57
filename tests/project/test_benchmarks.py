"""The in-browser benchmark's probe explorers (``--floor``) are what they claim to be.

The probes stand for "an explorer whose update keeps the kernel busy for ``ms``": their notebook
must be a valid notebook, each update must take at least its time and move the curve, and the
figure must go to the page by the workbook's own view.
"""
import importlib.util
from pathlib import Path

import nbformat
import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def load_benchmark():
    spec = importlib.util.spec_from_file_location("browser_latency", ROOT / "benchmarks" / "browser_latency.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_floor_notebook_is_valid_and_has_one_probe_per_update_time():
    bench = load_benchmark()
    nb = nbformat.from_dict(bench.floor_notebook([0, 10, 40]))
    nbformat.validate(nb)
    assert [c.source for c in nb.cells[1:]] == [f"display(Probe({ms}).widget)" for ms in (0, 10, 40)]


def test_a_probe_update_takes_its_time_and_moves_the_curve():
    bench = load_benchmark()
    names = {}
    exec(compile(bench.FLOOR_SETUP, "floor_setup", "exec"), names)  # noqa: S102 - the benchmark's own cell
    probe = names["Probe"](15)
    before = probe.line.get_ydata().copy()
    probe.set(shift=0.25)  # a slider change in the kernel: an update, then the scene
    assert probe.update_times_ms[-1] >= 15.0
    after = probe.line.get_ydata()
    assert not np.allclose(before, after)
    assert np.allclose(after, np.sin(2 * np.pi * (probe.x + 0.25)))
    assert probe.view.scene is not None and probe.view.scene["items"]
