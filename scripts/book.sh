#!/usr/bin/env bash
# Build the book: every notebook executed, as static HTML pages and one PDF.
#   bash scripts/book.sh     sets up .venv (with the book tools, the exact versions of constraints.txt),
#                            then writes build/book/html/index.html and build/book/crane-dynamics.pdf
# A second run with nothing changed is quick: the notebooks' outputs are cached (MyST-NB's
# jupyter-cache, emptied when the package or the lock changes), Sphinx rebuilds only changed pages
# and the PDF is printed again only when the pages changed. The PDF is printed by headless
# Chromium: $CRANE_CHROMIUM, /usr/bin/chromium or Playwright's own (scripts/setup.sh finds one).
set -euo pipefail
cd "$(dirname "$0")/.."
# small matrices: BLAS threads only contend for the two cores (expm 9x9: 0.02 ms vs 7 ms)
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
VENV=${CRANE_VENV:-.venv}
bash scripts/setup.sh book
CRANE_CHROMIUM=$(cat "$VENV/crane-chromium" 2>/dev/null || true)
export CRANE_CHROMIUM
exec "$VENV/bin/python" scripts/book.py "$@"
