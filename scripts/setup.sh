#!/usr/bin/env bash
# Create the venv (once) and install the workbook into it, with the exact versions of the lock.
#   bash scripts/setup.sh          runtime only (the notebooks)
#   bash scripts/setup.sh book     runtime + the book tools (scripts/book.sh), and a Chromium for the PDF
#   bash scripts/setup.sh test     runtime + book tools + test tools, and a Chromium for the browser tests
#
# The ranges live in requirements.txt, requirements-book.txt, requirements-test.txt and pyproject.toml; the versions
# actually installed are the exact ones of constraints.txt (pip install ... -c constraints.txt),
# the set with which the test suite passed, so that a course cannot break between two installs.
# scripts/lock.sh refreshes constraints.txt.
#
# Nothing is run when the venv is already in sync: the stamp $VENV/crane-setup.stamp holds a hash
# of requirements*.txt, constraints.txt, pyproject.toml and this script, and the mode; pip runs
# only when it differs (a "test" venv also serves "book" and the runtime, a "book" venv the runtime), or when scripts/check_env.py finds
# the venv broken (a package missing, at another version than the lock's, or not importable):
# then the broken packages are reinstalled, or the one command that rebuilds the venv is printed. pip's output goes to
# $VENV/crane-setup.log; the terminal gets a few lines.
#
# Environment:
#   PYTHON=python3.12  the interpreter for a new venv (default python3; Python >= 3.10)
#   CRANE_VENV=DIR     the venv's folder (default .venv)
#   CRANE_LATEST=1     no lock: pip install --upgrade to the newest versions the ranges allow, every
#                      time, and print what was resolved and how it differs from constraints.txt
#                      (scripts/test.sh --latest, in .venv-latest)
#   CRANE_CHROMIUM     a Chromium (or Chrome) for the browser tests, see below
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
VENV=${CRANE_VENV:-.venv}
MODE=${1:-runtime}
case $MODE in
  runtime) REQ=requirements.txt ;;
  book) REQ=requirements-book.txt ;;
  test) REQ=requirements-test.txt ;;
  *) echo "usage: bash scripts/setup.sh [book | test]" >&2; exit 2 ;;
esac
LATEST=${CRANE_LATEST:-0}
STAMP=$VENV/crane-setup.stamp
LOG=$VENV/crane-setup.log
t0=$SECONDS

if [ ! -x "$VENV/bin/python" ]; then
  if ! "$PY" -c 'import sys; sys.exit(sys.version_info < (3, 10))' 2>/dev/null; then
    echo "setup: $PY is not a Python >= 3.10; set PYTHON, e.g. PYTHON=python3.11 bash scripts/setup.sh" >&2
    exit 1
  fi
  echo "setup: creating $VENV with $PY ($("$PY" -c 'import platform; print("Python", platform.python_version())'))"
  "$PY" -m venv "$VENV"
fi

inputs_hash() {
  "$VENV/bin/python" - requirements.txt requirements-book.txt requirements-test.txt constraints.txt pyproject.toml scripts/setup.sh <<'EOF'
import hashlib, sys
h = hashlib.sha256()
for name in sys.argv[1:]:
    h.update(name.encode() + b"\0")
    with open(name, "rb") as f:
        h.update(f.read() + b"\0")
print(h.hexdigest())
EOF
}

# pip, its output to the log; on failure the end of the log and exit
pip_logged() {
  if ! "$VENV/bin/python" -m pip "$@" >>"$LOG" 2>&1; then
    echo "setup: pip $* failed; the end of $LOG:" >&2
    tail -n 30 "$LOG" >&2
    exit 1
  fi
}

# The versions installed (pip freeze) and those that differ from the lock: the drift after a
# CRANE_LATEST=1 install.
print_versions() {
  echo "setup: versions resolved in $VENV (pip freeze --all --exclude-editable):"
  "$VENV/bin/python" -m pip freeze --all --exclude-editable 2>/dev/null | sed 's/^/  /'
  "$VENV/bin/python" - constraints.txt <<'EOF'
import sys
from importlib import metadata
try:
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name
except ImportError:  # pip's own copy
    from pip._vendor.packaging.requirements import Requirement
    from pip._vendor.packaging.utils import canonicalize_name
installed = {canonicalize_name(d.metadata["Name"]): d.version for d in metadata.distributions()}
drift = []
for line in open(sys.argv[1]):
    line = line.split(" #")[0].strip()
    if not line or line.startswith("#"):
        continue
    req = Requirement(line)
    name = canonicalize_name(req.name)
    if name == "setuptools" or (req.marker and not req.marker.evaluate()):
        continue  # setuptools is pinned for the build only
    locked = next(iter(req.specifier)).version
    have = installed.get(name)
    if have is not None and have != locked:
        drift.append(f"  {req.name} {locked} -> {have}")
if drift:
    print(f"setup: drift from constraints.txt: {len(drift)} package(s) newer or older than the lock:")
    print("\n".join(drift))
else:
    print("setup: no drift: every package here has the version of constraints.txt")
EOF
}

hash=$(inputs_hash)
synced=0 stamp_hash="" stamp_mode=""
if [ "$LATEST" != 1 ] && [ -f "$STAMP" ]; then
  read -r stamp_hash stamp_mode <"$STAMP" || true
  # each mode holds the one before: runtime < book < test
  rank() { case $1 in runtime) echo 0 ;; book) echo 1 ;; test) echo 2 ;; *) echo -1 ;; esac; }
  if [ "$stamp_hash" = "$hash" ] && [ "$(rank "$stamp_mode")" -ge "$(rank "$MODE")" ]; then
    synced=1
  fi
fi

if [ "$synced" = 0 ]; then
  rm -f "$STAMP"
  : >"$LOG"
  if [ "$LATEST" = 1 ]; then
    echo "setup: installing the newest versions the ranges allow into $VENV ($MODE; constraints.txt not used) ..."
    pip_logged install --upgrade pip
    pip_logged install --upgrade --upgrade-strategy eager -r "$REQ"
    pip_logged install --no-deps -e .
  else
    echo "setup: installing into $VENV ($MODE, the exact versions of constraints.txt; log in $LOG) ..."
    pip_logged install --upgrade pip -c constraints.txt
    pip_logged install -r "$REQ" -c constraints.txt
    # the build backend (setuptools) comes from the lock too
    pip_logged install --no-deps --build-constraint constraints.txt -e .
  fi
fi

# --- is the venv whole? ---------------------------------------------------------------------
# The stamp says the requirement files have not changed; it cannot say the packages are still
# there (a deleted folder, a pip run cut short, a package upgraded by hand). scripts/check_env.py
# checks, every run: each requirement and the project installed, at the lock's version (not with
# CRANE_LATEST=1), its modules found, numpy, scipy, pandas and matplotlib importable. A broken
# venv is repaired (the broken packages reinstalled from the lock); if that fails, the one
# command that does it from scratch is printed.
env_problems() {
  local lock=()
  [ "$LATEST" != 1 ] && lock=(--lock constraints.txt)
  "$VENV/bin/python" scripts/check_env.py "$REQ" "${lock[@]}" --project crane-dynamics 2>&1
}
if ! problems=$(env_problems); then
  echo "setup: $VENV is broken, repairing it:" >&2
  printf '%s\n' "$problems" | sed 's/\t/: /; s/^/  /' >&2
  names=$(printf '%s\n' "$problems" | cut -f1 | grep -v '^crane-dynamics$' | grep -E '^[A-Za-z0-9._-]+$' || true)
  [ "$synced" = 1 ] && : >"$LOG"
  rm -f "$STAMP"
  repaired=1
  if [ -n "$names" ]; then
    if [ "$LATEST" = 1 ]; then
      # shellcheck disable=SC2086
      "$VENV/bin/python" -m pip install --force-reinstall --no-deps $names >>"$LOG" 2>&1 || repaired=0
    else
      # shellcheck disable=SC2086
      "$VENV/bin/python" -m pip install --force-reinstall --no-deps -c constraints.txt $names >>"$LOG" 2>&1 || repaired=0
    fi
  fi
  if [ "$repaired" = 1 ]; then
    if [ "$LATEST" = 1 ]; then
      "$VENV/bin/python" -m pip install -r "$REQ" >>"$LOG" 2>&1 || repaired=0
    else
      "$VENV/bin/python" -m pip install -r "$REQ" -c constraints.txt >>"$LOG" 2>&1 || repaired=0
    fi
    "$VENV/bin/python" -m pip install --no-deps --build-constraint constraints.txt -e . >>"$LOG" 2>&1 || repaired=0
  fi
  if [ "$repaired" = 1 ] && problems=$(env_problems); then
    echo "setup: $VENV repaired"
    synced=0  # write the stamp again below
  else
    echo "setup: could not repair $VENV (log: $LOG):" >&2
    printf '%s\n' "$problems" | sed 's/\t/: /; s/^/  /' >&2
    echo "setup: set it up from scratch with: rm -rf $VENV && bash scripts/setup.sh $([ "$MODE" != runtime ] && echo "$MODE")" >&2
    exit 1
  fi
fi

# --- the browser for the browser tests and the book's PDF (test and book modes) -------------
# The rule, the same here and in the tests (tests/browser_support.py), first found wins:
#   1. $CRANE_CHROMIUM, when set and not empty;
#   2. /usr/bin/chromium (Debian's chromium package);
#   3. Playwright's own Chromium (executable_path=None in the tests; `python -m playwright
#      install chromium` puts it in ~/.cache/ms-playwright on Linux, ~/Library/Caches/ms-playwright
#      on macOS).
# When none is there, setup tries to install one, in this order:
#   apt-get install chromium   (as root where apt-get exists: containers, CI),
#   python -m playwright install chromium   (a download: a student's Mac, a Linux user without root;
#                                            Linux may also need `playwright install-deps`, as root).
# The path found goes to $VENV/crane-chromium, which scripts/test.sh exports as CRANE_CHROMIUM; it
# is empty when none was found: the browser tests then skip, or fail when CRANE_REQUIRE_BROWSER=1
# (.ci/run sets it, so CI keeps requiring them). An install that failed is not tried again until
# the inputs of the stamp change (or remove $VENV/crane-chromium-tried).
browser=""
if [ "$MODE" = test ] || [ "$MODE" = book ]; then
  TRIED=$VENV/crane-chromium-tried
  playwright_chromium() {  # the executable of Playwright's own Chromium, when installed
    local p
    p=$("$VENV/bin/python" -c 'from playwright.sync_api import sync_playwright
with sync_playwright() as pw: print(pw.chromium.executable_path)' 2>/dev/null) || return 1
    [ -n "$p" ] && [ -x "$p" ] && echo "$p"
  }
  if [ -n "${CRANE_CHROMIUM:-}" ]; then
    if [ -x "$CRANE_CHROMIUM" ]; then browser=$CRANE_CHROMIUM
    else echo "setup: CRANE_CHROMIUM=$CRANE_CHROMIUM is not an executable; looking for another Chromium" >&2
    fi
  fi
  if [ -z "$browser" ] && [ -x /usr/bin/chromium ]; then browser=/usr/bin/chromium; fi
  if [ -z "$browser" ] && [ -s "$VENV/crane-chromium" ]; then  # found by an earlier run
    p=$(cat "$VENV/crane-chromium"); [ -x "$p" ] && browser=$p
  fi
  if [ -z "$browser" ]; then browser=$(playwright_chromium) || browser=""; fi
  if [ -z "$browser" ] && [ "$(cat "$TRIED" 2>/dev/null)" != "$hash" ]; then
    echo "setup: no Chromium for the browser tests; installing one ..."
    if command -v apt-get >/dev/null && [ "$(id -u)" = 0 ]; then
      { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; } >>"$LOG" 2>&1 || true
      [ -x /usr/bin/chromium ] && browser=/usr/bin/chromium
    fi
    if [ -z "$browser" ]; then
      "$VENV/bin/python" -m playwright install chromium >>"$LOG" 2>&1 || true
      browser=$(playwright_chromium) || browser=""
    fi
    if [ -z "$browser" ]; then
      echo "$hash" >"$TRIED"
      echo "setup: could not install a Chromium (apt-get as root, then playwright install chromium; log: $LOG)" >&2
    fi
  fi
  echo "$browser" >"$VENV/crane-chromium"
fi

if [ "$MODE" = test ]; then
  if [ -n "$browser" ]; then what="test; Chromium: $browser"
  elif [ "${CRANE_REQUIRE_BROWSER:-}" = 1 ]; then what="test; Chromium: none, the browser tests will fail (CRANE_REQUIRE_BROWSER=1)"
  else what="test; Chromium: none, the browser tests will skip"
  fi
elif [ "$MODE" = book ]; then
  what="book; Chromium for the PDF: ${browser:-none}"
else
  what=runtime
fi
if [ "$synced" = 1 ]; then
  echo "setup: $VENV is up to date ($what)"
else
  [ "$LATEST" = 1 ] && print_versions
  [ "$LATEST" != 1 ] && echo "$hash $MODE" >"$STAMP"
  echo "setup: $VENV ready in $((SECONDS - t0)) s ($what)"
fi
