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
# The port: yours (--port=N), else the first free one from 8866 on; Voila is told not to move
# on from it (port_retries=0), so that the address printed here is the one it serves.
port="" port_next=0
for a in "$@"; do
  if [ "$port_next" = 1 ]; then port=$a; port_next=0; fi
  case $a in
    --port=* | --Voila.port=*) port=${a#*=} ;;
    --port | --Voila.port) port_next=1 ;;
  esac
done
extra=()
if [ -z "$port" ]; then
  port=$("${CRANE_VENV:-.venv}/bin/python" -c '
import socket
for port in range(8866, 8966):
    with socket.socket() as s:
        try:
            s.bind(("localhost", port))
        except OSError:
            continue
        print(port)
        break
')
  if [ -z "$port" ]; then
    echo "lecture: no free port between 8866 and 8965; give one with --port=N" >&2; exit 2
  fi
  extra+=(--port="$port")
fi
echo "lecture: serving $NB at http://localhost:$port/ (open this address in the browser)"
exec "${CRANE_VENV:-.venv}/bin/voila" "$NB" --theme=light --template=lecture \
  --Voila.port_retries=0 ${extra[@]+"${extra[@]}"} "$@"
