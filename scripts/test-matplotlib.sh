#!/usr/bin/env bash
# The figures' tests with another Matplotlib than the lock's, e.g. the lowest the range allows:
#   bash scripts/test-matplotlib.sh 3.10.9                 the figures' tests (below)
#   bash scripts/test-matplotlib.sh 3.10.9 tests/cli/test_cli.py   other pytest arguments instead
# A venv .venv-matplotlib-VERSION with the lock's versions (constraints.txt) except Matplotlib,
# made once. The live figures read private names of Matplotlib (crane/figures/mpl_private.py)
# and lay text out with its metrics: the range in requirements.txt is the one these tests passed
# with, at its lowest (this script) and its newest (bash scripts/test.sh --latest).
set -euo pipefail
cd "$(dirname "$0")/.."
VERSION=${1:?usage: bash scripts/test-matplotlib.sh VERSION [pytest arguments]}
shift
case $VERSION in ''|*[!0-9.]*) echo "test-matplotlib: a version such as 3.10.9, not '$VERSION'" >&2; exit 2 ;; esac
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
VENV=.venv-matplotlib-$VERSION
LOCK=$VENV/constraints.txt
# "ready" is written last: a set-up cut short (a kill, a full disk) is made again, never trusted
if [ ! -f "$VENV/ready" ] || ! "$VENV/bin/python" -c "import matplotlib, sys; sys.exit(matplotlib.__version__ != '$VERSION')" 2>/dev/null; then
  rm -rf "$VENV"
  "${PYTHON:-python3}" -m venv "$VENV"
  # the lock with Matplotlib's line replaced: every other package as the suite passed with it
  grep -v '^matplotlib==' constraints.txt >"$LOCK"
  echo "matplotlib==$VERSION" >>"$LOCK"
  echo "test-matplotlib: installing the lock with matplotlib==$VERSION into $VENV ..."
  "$VENV/bin/python" -m pip install -q -r requirements-test.txt -c "$LOCK" >"$VENV/setup.log" 2>&1 \
    || { echo "test-matplotlib: pip failed (log: $VENV/setup.log)" >&2; exit 1; }
  "$VENV/bin/python" -m pip install -q --no-deps -e . >>"$VENV/setup.log" 2>&1
  : >"$VENV/ready"
fi
echo "test-matplotlib: $("$VENV/bin/python" -c 'import matplotlib; print("matplotlib", matplotlib.__version__)')"
if [ $# = 0 ]; then
  set -- tests/figures/test_mpl_private.py tests/notebook/test_figure_view.py tests/figures/test_text_overlap.py tests/figures/test_figures.py
fi
exec "$VENV/bin/python" -m pytest -p no:cacheprovider "$@"
