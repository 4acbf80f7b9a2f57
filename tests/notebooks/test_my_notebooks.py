"""A course that survives ``git pull``: the student works on copies (scripts/my_notebooks.py).

The course is a git repository; a student clones it, runs the workbook's copy step, "runs and
saves" a notebook (its copy gets outputs), the course commits an update of that notebook and of
another one, the student pulls: the pull must succeed with a clean working tree, the saved copy
must be kept byte for byte, the never-saved copy updated, and the new version of the saved one
written beside it, once.
"""
import json
import os
from pathlib import Path
import shutil
import subprocess
import sys

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import my_notebooks  # noqa: E402

pytestmark = pytest.mark.skipif(shutil.which("git") is None, reason="needs git")


def git(cwd, *args):
    return subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=cwd,
                          check=True, capture_output=True, text=True).stdout


def notebook(text, outputs=()):
    return json.dumps({"cells": [{"cell_type": "code", "source": text, "metadata": {},
                                  "execution_count": None, "outputs": list(outputs)}],
                       "metadata": {}, "nbformat": 4, "nbformat_minor": 5}, indent=1)


def test_pull_after_run_and_save_never_conflicts(tmp_path):
    course = tmp_path / "course"
    (course / "notebooks").mkdir(parents=True)
    shutil.copy(ROOT / ".gitignore", course / ".gitignore")
    (course / "notebooks" / "06_a.ipynb").write_text(notebook("solve()"))
    (course / "notebooks" / "07_b.ipynb").write_text(notebook("brake()"))
    git(course, "init", "-q", "-b", "main")
    git(course, "add", ".")
    git(course, "commit", "-qm", "course")
    student = tmp_path / "student"
    git(tmp_path, "clone", "-q", str(course), str(student))

    said = []
    done = my_notebooks.sync(student / "notebooks", student / "my-notebooks", say=said.append)
    assert done == {"06_a.ipynb": "copied", "07_b.ipynb": "copied"}
    # run and save: outputs in the student's copy of 06; 07 never saved
    saved = notebook("solve()", [{"output_type": "stream", "name": "stdout", "text": "1.9 mm"}])
    (student / "my-notebooks" / "06_a.ipynb").write_text(saved)
    assert git(student, "status", "--porcelain") == "", "the copies must be untracked and ignored"

    (course / "notebooks" / "06_a.ipynb").write_text(notebook("solve(T=0.75)"))
    (course / "notebooks" / "07_b.ipynb").write_text(notebook("brake(t_k=1)"))
    git(course, "commit", "-qam", "update")
    git(student, "pull", "-q", "--no-rebase")  # raises on a conflict
    assert git(student, "status", "--porcelain") == ""
    assert "solve(T=0.75)" in (student / "notebooks" / "06_a.ipynb").read_text()

    done = my_notebooks.sync(student / "notebooks", student / "my-notebooks", say=said.append)
    work = student / "my-notebooks"
    assert done == {"06_a.ipynb": "update beside", "07_b.ipynb": "updated"}
    assert (work / "06_a.ipynb").read_text() == saved, "the student's saved work was overwritten"
    assert "solve(T=0.75)" in (work / "06_a.update.ipynb").read_text()
    assert "brake(t_k=1)" in (work / "07_b.ipynb").read_text()
    assert any("06_a.update.ipynb" in line for line in said)

    # the next start offers nothing twice and touches nothing
    before = {p.name: p.read_bytes() for p in work.iterdir()}
    done = my_notebooks.sync(student / "notebooks", work, say=said.append)
    assert set(done.values()) == {"kept"}
    assert {p.name: p.read_bytes() for p in work.iterdir()} == before

    # a copy the student deletes comes back fresh
    (work / "06_a.ipynb").unlink()
    assert my_notebooks.sync(student / "notebooks", work)["06_a.ipynb"] == "copied"
    assert "solve(T=0.75)" in (work / "06_a.ipynb").read_text()


@pytest.mark.skipif(not (ROOT / ".venv" / "crane-setup.stamp").exists(), reason="needs the set-up .venv")
def test_workbook_opens_the_copies(tmp_path):
    """bash scripts/workbook.sh NOTEBOOK copies the course, then opens the copy, not the course's file.

    Run on a copy of the repository's scripts and notebooks, with a venv whose ``jupyter`` only
    prints its arguments (its ``python`` is the set-up .venv's)."""
    repo = tmp_path / "repo"
    for name in ("scripts", "notebooks"):
        shutil.copytree(ROOT / name, repo / name)
    for path in [*ROOT.glob("requirements*.txt"), ROOT / "constraints.txt", ROOT / "pyproject.toml"]:
        shutil.copy(path, repo / path.name)  # every file the set-up's stamp is made of
    venv = tmp_path / "venv"
    (venv / "bin").mkdir(parents=True)
    shutil.copy(ROOT / ".venv" / "crane-setup.stamp", venv / "crane-setup.stamp")
    (venv / "bin" / "python").write_text(f'#!/bin/sh\nexec "{ROOT / ".venv" / "bin" / "python"}" "$@"\n')
    (venv / "bin" / "jupyter").write_text('#!/bin/sh\nprintf "%s\\n" "$@"\n')
    for exe in ("python", "jupyter"):
        (venv / "bin" / exe).chmod(0o755)
    run = subprocess.run(["bash", "scripts/workbook.sh", "notebooks/06_lifting_start.ipynb"],
                         cwd=repo, env={**os.environ, "CRANE_VENV": str(venv)},
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    args = run.stdout.splitlines()
    real = repo.resolve()
    assert str(real / "my-notebooks" / "06_lifting_start.ipynb") in args, run.stdout
    assert not any("/notebooks/" in a for a in args), run.stdout
    course = sorted(p.name for p in (repo / "notebooks").glob("*.ipynb"))
    assert sorted(p.name for p in (repo / "my-notebooks").glob("*.ipynb")) == course
    for name in course:
        assert (repo / "my-notebooks" / name).read_bytes() == (repo / "notebooks" / name).read_bytes()
    assert "my-notebooks/" in (ROOT / ".gitignore").read_text().split()
