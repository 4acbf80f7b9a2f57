#!/usr/bin/env bash
# Lecture mode: serve the dynamic-factor dashboard with Voila (no code, large fonts).
#   bash scripts/lecture.sh                 the dynamic factor (notebook 08)
#   LECTURE_NOTEBOOK=notebooks/06_lifting_start.ipynb bash scripts/lecture.sh
set -euo pipefail
cd "$(dirname "$0")/.."
# small matrices: BLAS threads only contend for the two cores (expm 9x9: 0.02 ms vs 7 ms)
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
bash scripts/setup.sh
NB=${LECTURE_NOTEBOOK:-notebooks/08_dynamic_factor.ipynb}
# the lecture template (large fonts) lives in share/jupyter/voila/templates/lecture
export JUPYTER_PATH="$PWD/share/jupyter${JUPYTER_PATH:+:$JUPYTER_PATH}"
exec "${CRANE_VENV:-.venv}/bin/voila" "$NB" --theme=light --template=lecture "$@"
