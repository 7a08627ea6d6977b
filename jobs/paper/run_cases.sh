#!/usr/bin/env bash
# The paper's cases at its resolution (d0 = 0.5 cm), then its figures:
#   jobs/paper/run_cases.sh [RUNS_DIR] [NP] [EXTRA_NP ...]
# RUNS_DIR (default output/paper) receives slope_impermeable/, slope_permeable/ and
# cnoidal_uniform/; the figures and numbers.json go to RUNS_DIR/figures. Each slope run
# holds about 20 000 particles for 5 s of simulated time: of the order of an hour per case
# on one core of a laptop-class machine; NP ranks per case (default 1) divide that.
# Each EXTRA_NP runs both slopes again on that many ranks into RUNS_DIR/npN/ (the breaker
# must not depend on the rank count: docs/validation.md), after the first set; the breaker
# records and runups of every slope run are printed at the end (jobs/post/breaker_report.py).
# Outputs every 0.02 s so the figures can pick times 0.15 ... 1.5 s after the jet.
set -euo pipefail
cd "$(dirname "$0")/../.."
RUNS=${1:-output/paper}
NP=${2:-1}
EXTRA_NP=("${@:3}")
EXE=${MPSFLUME_EXE:-build/mpsflume}
PY=${MPSFLUME_PYTHON:-.venv/bin/python}
[ -x "$PY" ] || PY=python3
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
mkdir -p "$RUNS"
# The three runs go side by side; each mpirun would bind its ranks to cores counted from
# core 0, all three on the same cores.
export OMPI_MCA_hwloc_base_binding_policy=none
# Waits for the runs started in the background and names every one that failed, with its log.
declare -A PIDS
wait_runs() {
  local failed=0 dir
  for dir in "${!PIDS[@]}"; do
    if ! wait "${PIDS[$dir]}"; then
      echo "run_cases.sh: the run into $dir failed; the end of $dir.log:" >&2
      tail -n 20 "$dir.log" >&2
      failed=1
    fi
  done
  PIDS=()
  return $failed
}
for c in slope_impermeable slope_permeable; do
  mpirun -n "$NP" "$EXE" -options_file_yaml "input/$c.yaml" -end_time 5.0 -output_interval 0.02 \
    -output_dir "$RUNS/$c" -output_overwrite > "$RUNS/$c.log" 2>&1 &
  PIDS["$RUNS/$c"]=$!
done
mpirun -n "$NP" "$EXE" -options_file_yaml input/cnoidal_uniform.yaml -output_interval 0.05 \
  -output_dir "$RUNS/cnoidal_uniform" -output_overwrite > "$RUNS/cnoidal_uniform.log" 2>&1 &
PIDS["$RUNS/cnoidal_uniform"]=$!
wait_runs
SLOPE_RUNS=("$RUNS/slope_impermeable" "$RUNS/slope_permeable")
for n in "${EXTRA_NP[@]}"; do
  mkdir -p "$RUNS/np$n"
  for c in slope_impermeable slope_permeable; do
    mpirun -n "$n" "$EXE" -options_file_yaml "input/$c.yaml" -end_time 5.0 -output_interval 0.02 \
      -output_dir "$RUNS/np$n/$c" -output_overwrite > "$RUNS/np$n/$c.log" 2>&1 &
    PIDS["$RUNS/np$n/$c"]=$!
    SLOPE_RUNS+=("$RUNS/np$n/$c")
  done
  wait_runs
done
"$PY" jobs/paper/figures.py "$RUNS" "$RUNS/figures"
"$PY" jobs/post/breaker_report.py "${SLOPE_RUNS[@]}"
