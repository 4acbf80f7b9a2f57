"""The package's structure: layers in the folder tree, imports only downward, no loops.

Layers, from the bottom: params (parameters, units, errors, the data tables) → physics (the model's
equations and closed forms) → numerics (solvers, results, sweeps) → analysis (frequencies, stress,
standards, the notebooks' computations) → figures (matplotlib) → notebook (ipywidgets) → cli. A
module imports only from its own layer or below. The imports are read from the source (ast), so an
import inside a function counts like one at the top: none may go up, and none may close a loop.
"""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "crane"
LAYERS = ("params", "physics", "numerics", "analysis", "figures", "notebook", "cli")
#: Third-party modules each layer may use (matplotlib only from figures up, ipywidgets from notebook up).
ALLOWED_EXTERNAL = {
    "matplotlib": "figures", "ipywidgets": "notebook", "IPython": "notebook", "ipympl": "notebook",
    "anywidget": "notebook", "traitlets": "notebook",
}


def module_name(path):
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path):
    """(imported module, line) for every import in the file, functions included."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}:{node.lineno}: relative import; write it absolute"
            found.append((node.module, node.lineno))
            # `from crane.layer import module` imports that module
            found += [(f"{node.module}.{alias.name}", node.lineno) for alias in node.names
                      if (PACKAGE.parent / f"{node.module}.{alias.name}".replace(".", "/")).with_suffix(".py").exists()]
    return found


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def layer_of(name):
    """Index of the layer of a crane module; the package's face (crane, crane.__main__) is on top."""
    parts = name.split(".")
    if len(parts) < 2 or parts[1] not in LAYERS:
        return len(LAYERS)
    return LAYERS.index(parts[1])


def crane_graph():
    graph = {}
    for name, path in MODULES.items():
        graph[name] = {(target, line) for target, line in imports_of(path)
                       if target in MODULES and target != name}
    return graph


def test_every_module_lives_in_a_layer():
    stray = [name for name in MODULES if layer_of(name) == len(LAYERS)
             and name not in ("crane", "crane.__main__")]
    assert not stray, f"modules outside the layer folders {LAYERS}: {stray}"


def test_imports_go_only_downward():
    upward = [f"{MODULES[name].relative_to(PACKAGE.parent)}:{line} imports {target} "
              f"({LAYERS[layer_of(name)]} -> {LAYERS[layer_of(target)]})"
              for name, targets in crane_graph().items() if layer_of(name) < len(LAYERS)
              for target, line in sorted(targets) if layer_of(target) > layer_of(name)]
    assert not upward, "imports that go up a layer:\n" + "\n".join(upward)


def test_third_party_ui_libraries_only_in_their_layers():
    wrong = []
    for name, path in MODULES.items():
        for target, line in imports_of(path):
            top = target.split(".")[0]
            if top in ALLOWED_EXTERNAL and layer_of(name) < LAYERS.index(ALLOWED_EXTERNAL[top]):
                wrong.append(f"{path.relative_to(PACKAGE.parent)}:{line} imports {target}")
    assert not wrong, "\n".join(wrong)


def test_no_crane_import_hides_in_a_function():
    """Below the command line every crane import stands at the top of its module, where a loop
    would show; the command line may defer a layer it needs for one command only."""
    hidden = []
    for name, path in MODULES.items():
        if name.startswith("crane.cli"):
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for inner in ast.walk(node):
                    if isinstance(inner, ast.ImportFrom) and (inner.module or "").startswith("crane"):
                        hidden.append(f"{path.relative_to(PACKAGE.parent)}:{inner.lineno} {inner.module}")
                    elif isinstance(inner, ast.Import) and any(a.name.startswith("crane") for a in inner.names):
                        hidden.append(f"{path.relative_to(PACKAGE.parent)}:{inner.lineno}")
    assert not hidden, "crane imports inside functions:\n" + "\n".join(hidden)


def test_no_import_loop():
    graph = {name: {t for t, _ in targets} for name, targets in crane_graph().items()}
    # the package's face imports its layers; a layer never imports the face
    assert not [n for n, t in graph.items() if "crane" in t], "a module imports the package face `crane`"
    state, loops = {}, []

    def visit(node, stack):
        state[node] = "open"
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                loops.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    assert not loops, "import loops:\n" + "\n".join(" -> ".join(loop) for loop in loops)


@pytest.mark.parametrize("code", [
    "import crane",
    "import crane; crane.solve(crane.CraneParameters.from_table1(), 'braking')",
    "from crane.numerics.sweeps import sweep; from crane.params.parameters import CraneParameters;"
    " sweep(CraneParameters.from_table1(), T=[1.0, 1.5], load=[250.0])",
])
def test_the_model_imports_no_plotting_or_widgets(code):
    probe = (f"{code}\nimport sys\n"
             "print(sorted(m for m in ('matplotlib', 'ipywidgets', 'IPython', 'ipympl') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


def test_the_checker_sees_an_upward_import(tmp_path, monkeypatch):
    """The layer test can fail: a physics module that imports a widget module is caught."""
    bad = tmp_path / "crane" / "physics"
    bad.mkdir(parents=True)
    (bad / "bad.py").write_text("def f():\n    from crane.notebook.widgets import LiveFigure\n")
    found = imports_of(bad / "bad.py")
    assert ("crane.notebook.widgets", 2) in found
    assert layer_of("crane.physics.bad") < layer_of("crane.notebook.widgets")
