"""Notebooks 06-09 on a chosen crane: ``CRANE`` in their first cell and the one call that runs them.

:func:`crane.notebook.chosen_crane.run_notebooks` executes copies with ``CRANE`` set, into a
folder of their own, each whole or not at all, never over a file; the course's notebooks stay as
they are; each copy names its crane on top and in its first output.
"""
import hashlib
import json
from pathlib import Path
import shutil
import subprocess
import sys

import nbformat
import pytest

from crane.notebook.chosen_crane import CRANE_LINE, CRANE_NOTEBOOKS, SOURCE, crane_line, run_notebooks, use_crane
from crane.params.crane_file import preset_path
from crane.params.errors import CraneInputError

ROOT = Path(__file__).resolve().parents[2]


def _digest(folder):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(Path(folder).glob("*.ipynb"))}


def _outputs(nb):
    text = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                text.append(f"ERROR {out['ename']}: {out['evalue']}")
            elif out.get("output_type") == "stream":
                text.append(out["text"])
    return "\n".join(text)


@pytest.mark.parametrize("stem", CRANE_NOTEBOOKS)
def test_the_course_runs_on_table1_by_default(stem):
    nb = json.loads((SOURCE / f"{stem}.ipynb").read_text(encoding="utf-8"))
    first = next("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    assert CRANE_LINE.search(first) and 'CRANE = "table1"' in first and "use_crane(CRANE)" in first


def test_the_crane_line_says_whose_numbers(capsys):
    table1 = use_crane("table1")
    assert "the crane of the text" in capsys.readouterr().out
    heavy = use_crane("heavy-20t")
    line = capsys.readouterr().out
    assert heavy.name in line and "Table 1's" in line and line.count("\n") == 1
    assert crane_line(table1) != crane_line(heavy)


def test_an_unknown_crane_is_refused_in_one_line(tmp_path):
    with pytest.raises(CraneInputError, match="neither a preset"):
        run_notebooks("no-such-crane", tmp_path / "out")
    with pytest.raises(CraneInputError, match="does not take CRANE"):
        run_notebooks("heavy-20t", tmp_path / "out", notebooks=["05_drive_and_brake_forces"])
    assert not (tmp_path / "out").exists()
    run = subprocess.run([sys.executable, "-m", "crane", "notebooks", "no-such-crane"], capture_output=True,
                         text=True, cwd=tmp_path)
    assert run.returncode == 2 and run.stderr.count("\n") == 1 and "no-such-crane" in run.stderr


@pytest.mark.notebooks
def test_one_call_runs_06_to_09_on_a_preset(tmp_path):
    """heavy-20t: every notebook executes, names the crane, and its explorers start at the crane's values."""
    before = _digest(SOURCE)
    out = tmp_path / "runs"
    out.mkdir()
    mine = out / "06_lifting_start.ipynb"
    mine.write_text("a file of the user's", encoding="utf-8")
    paths = run_notebooks("heavy-20t", out)
    assert [p.name for p in paths] == ["06_lifting_start-2.ipynb", *[f"{s}.ipynb" for s in CRANE_NOTEBOOKS[1:]]]
    assert mine.read_text(encoding="utf-8") == "a file of the user's"   # nothing a user made is overwritten
    assert _digest(SOURCE) == before                                     # the course's notebooks only read
    assert not list(out.glob(".*.part"))
    for path in paths:
        nb = nbformat.read(str(path), as_version=4)
        assert "heavy crane 20 t x 22 m" in nb.cells[0].source and "Table 1's" in nb.cells[0].source
        code = next(c for c in nb.cells if c.cell_type == "code")
        assert "CRANE = 'heavy-20t'" in code.source
        text = _outputs(nb)
        assert "ERROR" not in text, text
        assert "Crane: heavy crane 20 t x 22 m (heavy-20t;" in text
    nb06 = nbformat.read(str(paths[0]), as_version=4)
    # the summary of the first cell is the crane's lifting run: its static deflection m2 g/c1
    first = next(c for c in nb06.cells if c.cell_type == "code")
    summary = next(o for o in first.outputs if o.get("output_type") == "execute_result")
    assert "23.5889 mm" in summary["data"]["text/plain"]   # 20 000 kg * 9.81 m/s^2 / 8.317e6 N/m


@pytest.mark.notebooks
def test_a_failing_notebook_writes_nothing(tmp_path):
    source = tmp_path / "course"
    source.mkdir()
    nb = nbformat.read(str(SOURCE / "06_lifting_start.ipynb"), as_version=4)
    nb.cells = [c for c in nb.cells if c.cell_type == "markdown"][:1] + [
        nbformat.v4.new_code_cell('CRANE = "table1"\nraise ValueError("a broken cell")')]
    nbformat.write(nb, str(source / "06_lifting_start.ipynb"))
    shutil.copy(SOURCE / "07_braking_lowering.ipynb", source)
    toml = tmp_path / "my crane.toml"
    toml.write_text(preset_path("light-2t").read_text(encoding="utf-8").replace(
        'name = "light crane', 'name = "my own crane'), encoding="utf-8")
    with pytest.raises(CraneInputError, match="06_lifting_start on .*my crane.toml: a cell failed: .*a broken cell"):
        run_notebooks(toml, tmp_path / "out", notebooks=CRANE_NOTEBOOKS[:2], source=source)
    assert not (tmp_path / "out").exists()


def test_notebook_10s_button_answers_a_failure_in_its_status_line(tmp_path):
    from types import SimpleNamespace

    from crane.notebook.chosen_crane import RunOnCrane

    button = RunOnCrane(SimpleNamespace(preset=SimpleNamespace(value="no-such-crane")), tmp_path / "out")
    button._on_click(None)
    assert "failed" in button.status.value and "neither a preset" in button.status.value
    assert button.written == [] and not (tmp_path / "out").exists()
