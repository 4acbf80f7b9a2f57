"""Is this environment whole? Used by scripts/setup.sh on every run, also when its stamp says
"up to date": a stamp only says the requirement files have not changed, not that the packages
are still there (a deleted folder, a half-finished pip, an upgrade by hand).

    python scripts/check_env.py REQUIREMENTS [--lock constraints.txt] [--project NAME]

For every requirement of REQUIREMENTS (following ``-r`` lines) and the project itself: the
distribution is installed, has the version of the lock (with ``--lock``), each of its top-level
modules can be found, and the core ones import. Prints one line per broken distribution,
``NAME<TAB>what is wrong``, and exits 1 if there is any; exits 0 and prints nothing when all is
well. Standard library only (it must run in a broken venv); packaging from pip's own copy.
"""
import importlib
import importlib.util
from importlib import metadata
from pathlib import Path
import sys

try:
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name
except ImportError:  # pip's own copy, in any venv
    from pip._vendor.packaging.requirements import Requirement
    from pip._vendor.packaging.utils import canonicalize_name

#: Modules imported for real (the rest are only found): the ones a deleted or half-written
#: folder breaks first, and quick to import.
IMPORT = ("numpy", "scipy", "pandas", "matplotlib")


def requirements(path, seen=None):
    """The requirement names of a requirements file, following ``-r`` lines."""
    seen = set() if seen is None else seen
    path = Path(path)
    if path.resolve() in seen:
        return []
    seen.add(path.resolve())
    names = []
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.split(" #")[0].strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith(("-r ", "--requirement ")):
            names += requirements(path.parent / line.split(None, 1)[1], seen)
            continue
        if line.startswith("-"):
            continue
        req = Requirement(line)
        if req.marker is None or req.marker.evaluate():
            names.append(req.name)
    return names


def locked(path):
    """{canonical name: version} of a constraints file of ``name==version`` lines."""
    pins = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        line = line.split(" #")[0].strip()
        if not line or line.startswith("#"):
            continue
        req = Requirement(line)
        specs = list(req.specifier)
        if len(specs) == 1 and specs[0].operator == "==":
            pins[canonicalize_name(req.name)] = specs[0].version
    return pins


def top_level(dist, name):
    """The importable top-level modules of a distribution."""
    text = dist.read_text("top_level.txt")
    if text:
        # a name may hold a hyphen (sphinx-mathjax-offline): importlib finds it as it is
        mods = [m.strip() for m in text.split() if m.strip().replace("-", "_").isidentifier() and not m.startswith("_")]
        if mods:
            return mods
    files = dist.files or []
    mods = sorted({f.parts[0].removesuffix(".py") for f in files
                   if f.parts and not f.parts[0].endswith((".dist-info", ".egg-info", ".data", ".pth"))
                   and not f.parts[0].startswith(("_", ".")) and f.parts[0] not in ("..", "bin")
                   and (len(f.parts) > 1 or f.parts[0].endswith(".py"))})
    mods = [m for m in mods if m.isidentifier()]  # not numpy.libs (a folder of shared libraries)
    return mods or [name.replace("-", "_").lower()]


def problems(names, pins=None):
    """[(name, what is wrong)] for the distributions ``names``."""
    found = []
    for name in names:
        try:
            dist = metadata.distribution(name)
        except metadata.PackageNotFoundError:
            found.append((name, "not installed"))
            continue
        want = (pins or {}).get(canonicalize_name(name))
        if want is not None and dist.version != want:
            found.append((name, f"version {dist.version}, the lock says {want}"))
            continue
        for module in top_level(dist, name):
            try:
                spec = importlib.util.find_spec(module)
            except (ImportError, ValueError) as exc:
                spec, why = None, str(exc)
            else:
                why = "its files are missing"
            if spec is None:
                found.append((name, f"module {module} cannot be found ({why})"))
                break
            if module in IMPORT:
                try:
                    importlib.import_module(module)
                except Exception as exc:  # noqa: BLE001 - any failure to import is the finding
                    found.append((name, f"import {module} fails: {type(exc).__name__}: {str(exc)[:120]}"))
                    break
    return found


def main(argv):
    args = list(argv)
    lock = project = None
    if "--lock" in args:
        i = args.index("--lock")
        lock = args[i + 1]
        del args[i:i + 2]
    if "--project" in args:
        i = args.index("--project")
        project = args[i + 1]
        del args[i:i + 2]
    names = [n for path in args for n in requirements(path)] + ([project] if project else [])
    found = problems(dict.fromkeys(names), locked(lock) if lock else None)
    for name, why in found:
        print(f"{name}\t{why}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
