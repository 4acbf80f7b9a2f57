#!/usr/bin/env bash
# Set up (first time) and run the whole test suite: physics, notebooks, browser.
#   bash scripts/test.sh                    in .venv, with the exact versions of constraints.txt
#   bash scripts/test.sh -m "not browser"   extra arguments go to pytest
#   bash scripts/test.sh --latest [ARGS]    in .venv-latest, with the newest versions the ranges of
#                                           requirements*.txt allow (pip install --upgrade, every
#                                           time); prints them and their drift from constraints.txt
# The browser tests get the Chromium that scripts/setup.sh found as CRANE_CHROMIUM (empty when
# none: they skip then, or fail when CRANE_REQUIRE_BROWSER=1, as .ci/run sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
# small matrices: BLAS threads only contend for the two cores (expm 9x9: 0.02 ms vs 7 ms)
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
if [ "${1:-}" = --latest ]; then
  shift
  export CRANE_LATEST=1 CRANE_VENV=.venv-latest
fi
VENV=${CRANE_VENV:-.venv}
bash scripts/setup.sh test
CRANE_CHROMIUM=$(cat "$VENV/crane-chromium" 2>/dev/null || true)
export CRANE_CHROMIUM
# two workers (the machine has two cores): the browser tests in turn on one, the other files on
# both (tests/conftest.py groups them); `-n 0` after it runs everything in this one process
exec "$VENV/bin/python" -m pytest -n 2 --dist loadgroup "$@"
