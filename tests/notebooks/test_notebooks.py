"""Every notebook executes from a fresh kernel, without error or warning, in time.

After a notebook has run, the checks in ``tests/notebook_checks/<name>.py``
(if present) run in the same kernel: they set slider values as a student
would and assert on the plotted data and the readouts. Then no code cell
above a "Try this" question may have printed its answer (``tests/try_this.py``).
"""
import json
import os
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

import try_this

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
CHECKS = Path(__file__).resolve().parents[1] / "notebook_checks"
TIME_BOUND_S = 120  # per notebook, on the 2-core CI machine

pytestmark = pytest.mark.notebooks


def test_there_are_notebooks():
    assert NOTEBOOKS, "no notebooks found in notebooks/"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_stored_clean_with_python3_kernel(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    assert "widgets" not in nb["metadata"], "saved widget state"
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            assert cell.get("outputs") == [] and cell.get("execution_count") is None, "stored with outputs"


def _warnings_in(nb):
    found = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream" and out.get("name") == "stderr":
                found.append(out.get("text", ""))
    return found


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(path, tmp_path, monkeypatch):
    monkeypatch.setenv("CRANE_TESTING", "1")
    monkeypatch.setenv("CRANE_EXPORT_DIR", str(tmp_path / "exports"))
    monkeypatch.setenv("MPLBACKEND", "module://ipympl.backend_nbagg")
    nb = nbformat.read(path, as_version=4)
    check = CHECKS / f"{path.stem}.py"
    if check.exists():
        nb.cells.append(nbformat.v4.new_code_cell(check.read_text(encoding="utf-8")))
    # Python's default filters show every warning but third-party deprecations;
    # any that reaches stderr fails the test
    client = NotebookClient(nb, timeout=TIME_BOUND_S, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    assert _warnings_in(nb) == []
    # no answer of a "Try this" question printed by a code cell above it (tests/try_this.py)
    shown = try_this.visible_in_outputs(path.name[:2], nb.cells)
    assert not shown, f"answers printed above their questions (question: values): {shown}"
