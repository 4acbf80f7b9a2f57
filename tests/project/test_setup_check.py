"""scripts/check_env.py, the check scripts/setup.sh runs on every start: it notices a broken venv
(a package deleted, not installed, at another version than the lock's), not only changed
requirement files."""
import importlib.util
from pathlib import Path
import subprocess
import sys

import pytest

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("check_env", ROOT / "scripts" / "check_env.py")
check_env = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check_env)


def test_this_venv_is_whole():
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "check_env.py"), str(ROOT / "requirements-test.txt"),
                          "--lock", str(ROOT / "constraints.txt"), "--project", "crane-dynamics"],
                         capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0 and run.stdout == "", run.stdout


def test_requirements_follow_r_lines():
    names = check_env.requirements(ROOT / "requirements-test.txt")
    assert "numpy" in names and "hypothesis" in names and "pytest" in names


def fake_distribution(site, name, module=None, version="1.0"):
    info = site / f"{name}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    (info / "top_level.txt").write_text(f"{name}\n")
    if module:
        (site / f"{name}.py").write_text(module)


def test_a_deleted_or_broken_package_is_found(tmp_path, monkeypatch):
    """A distribution whose files were deleted (its metadata left, as after `rm -rf .../numpy`),
    one that is not installed, one at another version than the lock's."""
    fake_distribution(tmp_path, "cranegone")                      # metadata without its module
    fake_distribution(tmp_path, "cranefine", module="X = 1\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    found = dict(check_env.problems(["cranegone", "cranefine", "crane-not-installed-anywhere", "numpy"],
                                    pins={"numpy": "0.0.1"}))
    assert found["cranegone"] == "module cranegone cannot be found (its files are missing)"
    assert found["crane-not-installed-anywhere"] == "not installed"
    assert found["numpy"].endswith("the lock says 0.0.1")
    assert "cranefine" not in found


def test_a_package_that_fails_to_import_is_found(tmp_path, monkeypatch):
    fake_distribution(tmp_path, "numpy_like", module="raise ImportError('libopenblas.so: cannot open')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(check_env, "IMPORT", ("numpy_like",))
    importlib.invalidate_caches()
    ((name, why),) = check_env.problems(["numpy_like"])
    assert name == "numpy_like" and why.startswith("import numpy_like fails: ImportError: libopenblas.so")


@pytest.mark.skipif(sys.platform == "win32", reason="bash")
def test_setup_runs_the_check_even_when_the_stamp_is_current():
    text = (ROOT / "scripts" / "setup.sh").read_text()
    check = text.index("if ! problems=$(env_problems); then")
    assert text.index('if [ "$synced" = 0 ]; then') < check < text.index('echo "setup: $VENV is up to date')
    assert "rm -rf $VENV && bash scripts/setup.sh" in text
