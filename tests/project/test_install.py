"""The package installs anywhere: a wheel built from the repository, installed into a fresh
venv, works from a folder that knows nothing of the repository.

1. The wheel builds (``pip wheel``, build isolation on, setuptools pinned by constraints.txt)
   without a setuptools warning.
2. The wheel holds every subpackage of ``crane`` and the data tables, and its METADATA
   requires exactly what requirements.txt lists, with the same bounds.
3. A fresh venv (``python -m venv``) takes the wheel with its dependencies pinned by
   ``-c constraints.txt``, plus nbclient to run a notebook.
4. From a temporary folder, with the repository on neither sys.path nor PYTHONPATH:
   ``python -m crane simulate lifting --json`` gives Table 1's girder factor,
   ``python -m crane params`` runs, and solving imports neither matplotlib nor ipywidgets.
5. One notebook of notebooks/ runs in that venv's kernel as tests/notebooks/test_notebooks.py runs
   them (CRANE_TESTING=1, the ipympl backend, its notebook check appended, no error and
   nothing on stderr).

Slow (a venv with JupyterLab: about a minute with a warm pip cache); marked ``install``:
``pytest -m install tests/project/test_install.py``, or ``-m "not install"`` to leave it out.
"""
import email.parser
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

try:
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name
except ImportError:  # pip's own copy
    from pip._vendor.packaging.requirements import Requirement
    from pip._vendor.packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[2]
CONSTRAINTS = ROOT / "constraints.txt"
REQUIREMENTS = ROOT / "requirements.txt"
CHECKS = Path(__file__).resolve().parents[1] / "notebook_checks"

SUBPACKAGES = ("params", "physics", "numerics", "analysis", "figures", "notebook", "cli")
DATA_FILES = ("crane/data/table1.csv", "crane/data/standards.csv")
NOTEBOOK = "02_stiffness.ipynb"  # one of the quickest, and it has a notebook check

BUILD_TIMEOUT_S = 600
INSTALL_TIMEOUT_S = 1800   # a cold pip cache downloads JupyterLab and its tree
RUN_TIMEOUT_S = 300
CELL_TIMEOUT_S = 120       # as tests/notebooks/test_notebooks.py

#: What a clone does not have: left out of the copy the wheel is built from.
NOT_IN_A_CLONE = shutil.ignore_patterns(
    ".git", ".venv", ".venv-*", "build", "dist", "*.egg-info", "__pycache__", ".pytest_cache",
    ".ipynb_checkpoints", "test-output", "exports")

#: Lines of the build's output that are a setuptools (or distutils) warning.
WARNING_PATTERNS = (
    re.compile(r"\w*Warning\b"),                        # SetuptoolsDeprecationWarning, UserWarning, ...
    re.compile(r"(?i)\bwarn(ing)?\b"),                  # "warning: no files found matching ..."
    re.compile(r"is absent from the `packages` configuration"),
    re.compile(r"(?i)licen[cs]e.*(deprecat|classifier)|(deprecat|classifier).*licen[cs]e"),
    re.compile(r"^\s*!!\s*$"),                          # setuptools' warning banner
)
#: Warnings that come from this machine, not from the project's configuration.
HARMLESS = (
    re.compile(r"byte-compiling is disabled"),          # PYTHONDONTWRITEBYTECODE in the environment
    re.compile(r"WARNING: Location '.*' is ignored"),   # pip: an index folder without the package
)

pytestmark = pytest.mark.install


# -- helpers ---------------------------------------------------------------------------------
def _tail(text, lines=40):
    return "\n".join((text or "").splitlines()[-lines:])


def _run(cmd, *, cwd, env, timeout=RUN_TIMEOUT_S, what=None):
    """Run ``cmd``; on a non-zero exit fail with the end of its output."""
    try:
        proc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f"{what or cmd} did not finish in {timeout} s; output so far:\n"
                    f"{_tail(exc.stdout if isinstance(exc.stdout, str) else '')}\n"
                    f"{_tail(exc.stderr if isinstance(exc.stderr, str) else '')}")
    assert proc.returncode == 0, (
        f"{what or ' '.join(map(str, cmd))} exited with {proc.returncode} (cwd {cwd})\n"
        f"--- stderr (end) ---\n{_tail(proc.stderr)}\n--- stdout (end) ---\n{_tail(proc.stdout, 15)}")
    return proc


def _clean_env(tmp):
    """The environment of the subprocesses: nothing that could reach the repository.

    No PYTHONPATH or active venv, no user site-packages, and Jupyter's and IPython's user
    folders in ``tmp`` (so that no user-level kernelspec can replace the venv's ``python3``).
    """
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP", "VIRTUAL_ENV", "JUPYTER_PATH",
                        "CONDA_PREFIX", "__PYVENV_LAUNCHER__")}
    env["PYTHONNOUSERSITE"] = "1"
    for name, sub in (("JUPYTER_DATA_DIR", "jupyter-data"), ("JUPYTER_CONFIG_DIR", "jupyter-config"),
                      ("JUPYTER_RUNTIME_DIR", "jupyter-runtime"), ("IPYTHONDIR", "ipython"),
                      ("MPLCONFIGDIR", "matplotlib")):
        (tmp / sub).mkdir(exist_ok=True)
        env[name] = str(tmp / sub)
    return env


def _strict_json(text):
    """json.loads that refuses NaN and ±Infinity."""
    def refuse(constant):
        raise ValueError(f"non-finite number {constant} in the JSON output")
    return json.loads(text, parse_constant=refuse)


def _requirements(lines):
    """{canonical name: Requirement} of requirement lines (comments and blanks skipped)."""
    out = {}
    for line in lines:
        line = line.split(" #")[0].strip()
        if line and not line.startswith(("#", "-")):
            req = Requirement(line)
            out[canonicalize_name(req.name)] = req
    return out


def _pinned(name):
    """The version constraints.txt pins for ``name`` (a line without a marker), or None."""
    for req in _requirements(CONSTRAINTS.read_text(encoding="utf-8").splitlines()).values():
        if canonicalize_name(req.name) == name and req.marker is None:
            return next(iter(req.specifier)).version
    return None


def _outside_repo(path):
    path = Path(path).resolve()
    return path != ROOT and ROOT not in path.parents


# -- fixtures: one wheel and one venv for the session ------------------------------------------
@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """(wheel path, the build's output): ``pip wheel`` of a copy of the working tree.

    The copy leaves out what a clone does not have (.venv, build/, *.egg-info, ...), so a
    stale build/lib cannot slip files into the wheel and nothing is written into the
    repository while others work in it.
    """
    tmp = tmp_path_factory.mktemp("wheel")
    src, out = tmp / "src", tmp / "dist"
    shutil.copytree(ROOT, src, symlinks=True, ignore=NOT_IN_A_CLONE)
    env = _clean_env(tmp)
    cmd = [sys.executable, "-m", "pip", "wheel", "-v", "--no-deps", "-w", out]
    pip_help = subprocess.run([sys.executable, "-m", "pip", "wheel", "--help"], capture_output=True,
                              text=True, env=env).stdout
    if "--build-constraint" in pip_help:
        cmd += ["--build-constraint", CONSTRAINTS]
    else:  # older pip: the constraints reach the isolated build environment this way
        env["PIP_CONSTRAINT"] = str(CONSTRAINTS)
    proc = subprocess.run([str(c) for c in cmd + [src]], cwd=tmp, env=env, text=True, timeout=BUILD_TIMEOUT_S,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert proc.returncode == 0, f"pip wheel failed ({proc.returncode}):\n{_tail(proc.stdout)}"
    wheels = sorted(out.glob("crane_dynamics-*.whl"))
    assert len(wheels) == 1, f"expected one crane_dynamics wheel in {out}, got {wheels}"
    return wheels[0], proc.stdout


@pytest.fixture(scope="session")
def venv(built, tmp_path_factory):
    """(python of a fresh venv with the wheel and nbclient installed, environment, a work folder)."""
    wheel, _ = built
    tmp = tmp_path_factory.mktemp("venv")
    env = _clean_env(tmp)
    root = tmp / "venv"
    _run([sys.executable, "-m", "venv", root], cwd=tmp, env=env, timeout=RUN_TIMEOUT_S, what="python -m venv")
    python = root / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    _run([python, "-m", "pip", "install", "--disable-pip-version-check", "--no-compile", wheel, "nbclient",
          "-c", CONSTRAINTS], cwd=tmp, env=env, timeout=INSTALL_TIMEOUT_S,
         what="pip install <wheel> nbclient -c constraints.txt")
    work = tmp / "work"
    work.mkdir()
    assert _outside_repo(work), f"the work folder {work} is inside the repository {ROOT}"
    return python, env, work


# -- the wheel ---------------------------------------------------------------------------------
def test_wheel_builds_without_setuptools_warnings(built):
    _, log = built
    warnings = [line for line in log.splitlines()
                if any(p.search(line) for p in WARNING_PATTERNS) and not any(h.search(line) for h in HARMLESS)]
    assert warnings == [], "the wheel's build warned:\n" + "\n".join(warnings)
    pin = _pinned("setuptools")
    if pin is not None:  # the build backend is the one of the lock
        assert f"Successfully installed setuptools-{pin}" in log, (
            f"the isolated build did not install setuptools {pin} of constraints.txt:\n{_tail(log, 60)}")


def test_wheel_ships_subpackages_and_data(built):
    wheel, _ = built
    names = set(zipfile.ZipFile(wheel).namelist())
    missing = [f for f in DATA_FILES if f not in names]
    missing += [f"crane/{sub}/__init__.py" for sub in SUBPACKAGES if f"crane/{sub}/__init__.py" not in names]
    # and any package the source has (a new subpackage must ship too)
    for init in sorted((ROOT / "crane").rglob("__init__.py")):
        rel = init.relative_to(ROOT).as_posix()
        if "__pycache__" not in rel and rel not in names:
            missing.append(rel)
    for csv in sorted((ROOT / "crane" / "data").glob("*.csv")):
        rel = csv.relative_to(ROOT).as_posix()
        if rel not in names and rel not in missing:
            missing.append(rel)
    assert missing == [], f"{wheel.name} lacks {missing}"
    stray = sorted(n for n in names if not n.startswith(("crane/", "crane_dynamics-")))
    assert stray == [], f"{wheel.name} ships files outside the package: {stray}"


def test_wheel_requires_what_requirements_txt_lists(built):
    wheel, _ = built
    with zipfile.ZipFile(wheel) as z:
        meta_name = next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))
        meta = email.parser.Parser().parsestr(z.read(meta_name).decode("utf-8"))
    required = _requirements(meta.get_all("Requires-Dist") or [])
    listed = _requirements(REQUIREMENTS.read_text(encoding="utf-8").splitlines())
    assert sorted(required) == sorted(listed), (
        f"METADATA Requires-Dist {sorted(required)} != requirements.txt {sorted(listed)}")
    differ = [f"{name}: METADATA {required[name]} vs requirements.txt {listed[name]}" for name in listed
              if required[name].specifier != listed[name].specifier or required[name].marker != listed[name].marker]
    assert differ == [], "bounds differ:\n" + "\n".join(differ)


# -- the installed package, away from the repository -------------------------------------------
def test_crane_comes_from_the_venv(venv):
    python, env, work = venv
    probe = ("import json, sys, crane; print(json.dumps({'file': crane.__file__, 'path': sys.path, "
             "'prefix': sys.prefix}))")
    data = _strict_json(_run([python, "-c", probe], cwd=work, env=env).stdout)
    assert _outside_repo(data["file"]), f"crane imported from the repository: {data['file']}"
    assert Path(data["file"]).resolve().is_relative_to(Path(data["prefix"]).resolve()), data
    on_path = [p for p in data["path"] if p and not _outside_repo(p)]
    assert on_path == [], f"the repository is on sys.path: {on_path}"


def test_simulate_lifting_json(venv):
    python, env, work = venv
    proc = _run([python, "-m", "crane", "simulate", "lifting", "--json"], cwd=work, env=env)
    data = _strict_json(proc.stdout)
    p = data["parameters"]
    assert (p["m2"], p["c1"], p["g"]) == (250.0, 1.89e6, 9.81), p   # Table 1 read from the wheel, in SI
    assert data["q1_static_m"] == pytest.approx(250.0 * 9.81 / 1.89e6, rel=1e-12)
    assert data["psi_girder"] == pytest.approx(1.473, abs=5e-4), data
    assert data["psi_rope"] > 1.0 and data["drum_stop_s"] is None, data


def test_params(venv):
    python, env, work = venv
    text = _run([python, "-m", "crane", "params"], cwd=work, env=env).stdout
    assert "Table 1 in SI" in text, text
    data = _strict_json(_run([python, "-m", "crane", "params", "--json"], cwd=work, env=env).stdout)
    assert data["derived"]["Q"] == pytest.approx(2452.5), data["derived"]   # Q = m2 g, not the printed 2.5 kN


def test_solving_imports_neither_matplotlib_nor_ipywidgets(venv):
    python, env, work = venv
    code = ("import crane, sys; crane.solve(crane.CraneParameters.from_table1()); "
            "print('matplotlib' in sys.modules, 'ipywidgets' in sys.modules)")
    out = _run([python, "-c", code], cwd=work, env=env).stdout.split()
    assert out == ["False", "False"], f"imported (matplotlib, ipywidgets): {out}"


#: Runs in the venv: executes a notebook as tests/notebooks/test_notebooks.py does and prints a JSON report.
NOTEBOOK_DRIVER = r'''
import json, re, sys
from pathlib import Path
import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

path, check, timeout = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
nb = nbformat.read(path, as_version=4)
if check:
    nb.cells.append(nbformat.v4.new_code_cell(Path(check).read_text(encoding="utf-8")))
nb.cells.append(nbformat.v4.new_code_cell(
    "import json as _json, sys as _sys, crane as _crane\n"
    "print('KERNEL ' + _json.dumps({'executable': _sys.executable, 'prefix': _sys.prefix, "
    "'crane': _crane.__file__, 'path': _sys.path}))"))
client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                        resources={"metadata": {"path": str(path.parent)}})
report = {"error": None, "errors": [], "stderr": [], "kernel": None}
try:
    client.execute()
except CellExecutionError as exc:
    report["error"] = re.sub(r"\x1b\[[0-9;]*m", "", str(exc))[-3000:]   # without the colours
for cell in nb.cells:
    for out in cell.get("outputs", []):
        if out.get("output_type") == "error":
            report["errors"].append(re.sub(r"\x1b\[[0-9;]*m", "", f"{out.get('ename')}: {out.get('evalue')}"))
        elif out.get("output_type") == "stream" and out.get("name") == "stderr":
            report["stderr"].append(out.get("text", ""))
        elif out.get("output_type") == "stream" and out.get("text", "").startswith("KERNEL "):
            report["kernel"] = json.loads(out["text"][len("KERNEL "):])
print(json.dumps(report))
'''


def test_a_notebook_runs_in_the_venv(venv):
    python, env, work = venv
    folder = work / "notebooks"
    folder.mkdir(exist_ok=True)
    notebook = folder / NOTEBOOK
    shutil.copy(ROOT / "notebooks" / NOTEBOOK, notebook)
    check = CHECKS / f"{notebook.stem}.py"
    driver = work / "run_notebook.py"
    driver.write_text(NOTEBOOK_DRIVER, encoding="utf-8")
    env = {**env, "CRANE_TESTING": "1", "CRANE_EXPORT_DIR": str(work / "exports"),
           "MPLBACKEND": "module://ipympl.backend_nbagg"}
    proc = _run([python, driver, notebook, check if check.exists() else "", CELL_TIMEOUT_S],
                cwd=work, env=env, timeout=RUN_TIMEOUT_S + 20 * CELL_TIMEOUT_S, what=f"running {NOTEBOOK}")
    report = _strict_json(proc.stdout.strip().splitlines()[-1])
    assert report["error"] is None and report["errors"] == [], (
        f"{NOTEBOOK} failed in the venv:\n{report['error'] or report['errors']}")
    assert report["stderr"] == [], f"{NOTEBOOK} wrote to stderr:\n" + "".join(report["stderr"])
    kernel = report["kernel"]
    venv_root = python.parent.parent.resolve()
    assert Path(kernel["prefix"]).resolve() == venv_root, f"the kernel is not the venv's python: {kernel}"
    assert Path(kernel["crane"]).resolve().is_relative_to(venv_root), f"crane not from the venv: {kernel}"
    assert [p for p in kernel["path"] if p and not _outside_repo(p)] == [], f"repository on the kernel's sys.path: {kernel['path']}"
