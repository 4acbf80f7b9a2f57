#!/usr/bin/env bash
# Rebuild constraints.txt, the lock of exact versions, from fresh venvs of the ranges.
#   bash scripts/lock.sh                 for each Python of LOCK_PYTHONS: a fresh venv .venv-lock/X.Y
#                                        with the newest versions requirements-test.txt allows
#                                        (scripts/test.sh --latest), the whole test suite in it;
#                                        then constraints.txt from their pip freeze
#   bash scripts/lock.sh --no-tests      the same without the suite (a lock to try, not to commit)
#   bash scripts/lock.sh --venvs .venv DIR...
#                                        no install: constraints.txt from the pip freeze of venvs
#                                        in which the suite has passed
# LOCK_PYTHONS (default "python3.10 python3"): one interpreter for each Python whose pins may differ;
# Python 3.10 gets its own pins (numpy, scipy, pandas, ipython ... have left it), every Python
# after the newest one locked takes that one's pins (environment markers in constraints.txt).
# Afterwards: git diff constraints.txt; bash scripts/test.sh (re-syncs .venv to the new lock); commit.
set -euo pipefail
cd "$(dirname "$0")/.."
tests=1 venvs=()
case ${1:-} in
  --no-tests) tests=0 ;;
  --venvs) shift; venvs=("$@"); [ ${#venvs[@]} -gt 0 ] || { echo "lock: --venvs needs venv folders" >&2; exit 2; } ;;
  "") ;;
  *) echo "usage: bash scripts/lock.sh [--no-tests | --venvs VENV...]" >&2; exit 2 ;;
esac

if [ ${#venvs[@]} = 0 ]; then
  for py in ${LOCK_PYTHONS:-python3.10 python3}; do
    ver=$("$py" -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null) \
      || { echo "lock: $py does not run; set LOCK_PYTHONS to interpreters that do" >&2; exit 1; }
    venv=.venv-lock/$ver
    case " ${venvs[*]-} " in *" $venv "*) continue ;; esac  # the same Python twice
    echo "lock: Python $ver ($py) in a fresh $venv"
    rm -rf "$venv"
    if [ "$tests" = 1 ]; then
      PYTHON=$py CRANE_VENV=$venv CRANE_LATEST=1 bash scripts/setup.sh test
      CRANE_CHROMIUM=$(cat "$venv/crane-chromium") OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 \
        "$venv/bin/python" -m pytest -q -p no:cacheprovider
    else
      PYTHON=$py CRANE_VENV=$venv CRANE_LATEST=1 bash scripts/setup.sh test >/dev/null
    fi
    venvs+=("$venv")
  done
fi

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
i=0
for v in "${venvs[@]}"; do
  [ -x "$v/bin/python" ] || { echo "lock: $v is not a venv" >&2; exit 1; }
  mkdir "$tmp/$i"
  "$v/bin/python" -c 'import sys; print("%d.%d" % sys.version_info[:2])' >"$tmp/$i/python"
  "$v/bin/python" -m pip freeze --all --exclude-editable 2>/dev/null >"$tmp/$i/freeze"
  echo "$v" >"$tmp/$i/venv"
  i=$((i + 1))
done

LOCK_TESTED=$tests "${venvs[0]}/bin/python" - "$tmp"/* <<'EOF'
"""Merge the venvs' pip freeze into constraints.txt, with markers where the Pythons differ."""
import datetime, glob, os, re, sys

def canon(name):
    return re.sub(r"[-_.]+", "-", name).lower()

def vkey(v):
    return tuple(int(x) for x in v.split("."))

locks = {}  # python version -> {canonical name: (name, version)}
setuptools = set()  # the build backend that built each venv's editable install (its WHEEL file)
for info in sys.argv[1:]:
    py = open(os.path.join(info, "python")).read().strip()
    venv = open(os.path.join(info, "venv")).read().strip()
    pins = {}
    for line in open(os.path.join(info, "freeze")):
        m = re.match(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==(\S+)\s*$", line)
        if not m:
            continue  # an editable or direct reference: not lockable
        if canon(m[1]) in ("setuptools", "wheel", "crane-dynamics"):
            continue  # the venv's own leftovers; setuptools is pinned for the build below
        pins[canon(m[1])] = (m[1], m[2])
    locks[py] = pins
    for wheel in glob.glob(os.path.join(venv, "lib", "python*", "site-packages", "crane_dynamics-*.dist-info", "WHEEL")):
        m = re.search(r"^Generator: setuptools \((\S+)\)", open(wheel).read(), re.M)
        if m:
            setuptools.add(m[1])
pys = sorted(locks, key=vkey)

def marker(first, last):
    """Pythons pys[first..last]; below the first locked one goes with it, above the last likewise."""
    parts = []
    if first > 0:
        parts.append(f'python_version >= "{pys[first]}"')
    if last < len(pys) - 1:
        parts.append(f'python_version < "{pys[last + 1]}"')
    return " and ".join(parts)

lines = []
for name in sorted({n for pins in locks.values() for n in pins}):
    values = [locks[py].get(name) for py in pys]
    i = 0
    while i < len(pys):  # runs of consecutive Pythons with the same pin
        j = i
        while j + 1 < len(pys) and values[j + 1] == values[i]:
            j += 1
        if values[i] is not None:
            m = marker(i, j)
            pin = "%s==%s" % values[i]
            lines.append(f"{pin} ; {m}" if m else pin)
        i = j + 1
if setuptools:
    lines.append("setuptools==%s  # the build backend of the editable install "
                 "(pip --build-constraint); not installed in the venv" % max(setuptools, key=vkey))

header = f"""\
# constraints.txt: the lock. The exact versions that scripts/setup.sh installs (pip install -r
# requirements*.txt -c constraints.txt): runtime, test tools, pip itself, and setuptools for
# building the editable install. The ranges stay in requirements*.txt and pyproject.toml; these
# are the versions with which the whole test suite passed, so a course cannot break between two
# installs.
# Made by scripts/lock.sh on {datetime.date.today().isoformat()} from `pip freeze --all --exclude-editable` (less
# setuptools and wheel, the venvs' own) of venvs of Python {", ".join(pys)}
# {"in which the suite passed" if os.environ.get("LOCK_TESTED") == "1" else "in which the suite was NOT run (lock.sh --no-tests: not a lock to commit)"}. Lines with a marker hold for some Pythons only; a Python newer than
# {pys[-1]} takes the pins of {pys[-1]}.
# Refresh: bash scripts/lock.sh (fresh venvs of the ranges, the suite in each, this file rewritten).
# The newest versions the ranges allow, beside this lock: bash scripts/test.sh --latest.
"""
# whole or not at all (as crane.params.files writes): a lock cut short would be installed as it is
import tempfile
fd, tmp = tempfile.mkstemp(dir=".", prefix=".constraints.txt.", suffix=".part")
try:
    with os.fdopen(fd, "w") as f:
        f.write(header + "\n".join(lines) + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.chmod(tmp, 0o644)
    os.replace(tmp, "constraints.txt")
except BaseException:
    os.unlink(tmp)
    raise
print(f"lock: constraints.txt written, {len(lines)} pins for Python {', '.join(pys)}")
EOF
