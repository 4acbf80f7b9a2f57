#!/usr/bin/env bash
# The browser tests on a busy machine: two CPU-bound processes run beside them, N runs in a row.
#   bash scripts/busy-test.sh              5 runs of every browser test (pytest -m browser)
#   bash scripts/busy-test.sh 3 -k drag    3 runs; extra arguments go to pytest
# A student's laptop is busy, and so is a shared CI machine: the tests must wait on states
# (the figure shows the sliders' values, the readout the package's number), not on events that
# may come before the release, and keep their latency numbers as reports. Each run's result and
# time go to the terminal and to test-output/busy/summary.txt; the exit status is 0 only when
# every run passed. The two load processes (pure Python loops) are stopped at the end, by their
# process ids, however the script ends.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-5}
[ $# -gt 0 ] && shift
case $RUNS in ''|*[!0-9]*) echo "usage: bash scripts/busy-test.sh [RUNS] [pytest arguments]" >&2; exit 2 ;; esac
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
export CRANE_REQUIRE_BROWSER=${CRANE_REQUIRE_BROWSER:-1}
VENV=${CRANE_VENV:-.venv}
bash scripts/setup.sh test
CRANE_CHROMIUM=$(cat "$VENV/crane-chromium" 2>/dev/null || true)
export CRANE_CHROMIUM
OUT=test-output/busy
mkdir -p "$OUT"
SUMMARY=$OUT/summary.txt

loads=()
stop_loads() {
  for pid in "${loads[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${loads[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_loads EXIT
trap 'exit 130' INT TERM
for _ in 1 2; do
  "$VENV/bin/python" -c 'while True: pass' &
  loads+=($!)
done
echo "busy-test: $RUNS run(s) of the browser tests beside 2 CPU-bound processes (pids ${loads[*]}) on $(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc) cores" | tee "$SUMMARY"

passed=0
for run in $(seq 1 "$RUNS"); do
  t0=$SECONDS
  log=$OUT/run$run.log
  if "$VENV/bin/python" -m pytest -m browser -q -p no:cacheprovider "$@" >"$log" 2>&1; then
    result=passed
    passed=$((passed + 1))
  else
    result=FAILED
  fi
  line=$(grep -E '^(=+ )?[0-9]+ (passed|failed)|(passed|failed|error).* in [0-9.]+s' "$log" | tail -n 1 | sed 's/=//g; s/^ *//; s/ *$//')
  echo "busy-test: run $run/$RUNS $result in $((SECONDS - t0)) s: ${line:-see $log} (load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo ?))" | tee -a "$SUMMARY"
  if [ "$result" = FAILED ]; then
    grep -E '^(FAILED|ERROR) ' "$log" | sed 's/^/  /' | tee -a "$SUMMARY" || true
  fi
done
echo "busy-test: $passed of $RUNS runs passed (logs in $OUT/)" | tee -a "$SUMMARY"
[ "$passed" = "$RUNS" ]
