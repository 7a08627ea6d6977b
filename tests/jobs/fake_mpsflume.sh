#!/bin/bash
# Stand-in for mpsflume with the restart interface, to test the job scripts without the
# solver: takes -output_dir, -restart FILE and -fake_steps N (or FAKE_STEPS); "runs" N steps of
# 0.05 s; on SIGUSR1 or SIGTERM writes <output_dir>/checkpoint_NNNNNN.h5 and exits 75; at the
# end writes summary.json with "status": "completed" and exits 0. FAKE_FAIL=CODE exits CODE at
# once. Rank 0 appends its arguments to <output_dir>/invocations.txt.
stop=0
trap 'stop=1' USR1 TERM
out=output; restart=""; steps="${FAKE_STEPS:-20}"
while [ $# -gt 0 ]; do
  case "$1" in
    -output_dir) out="$2"; shift ;;
    -restart) restart="$2"; shift ;;
    -fake_steps) steps="$2"; shift ;;
  esac
  shift
done
rank="${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}"
mkdir -p "$out"
args="$*"
[ "$rank" = 0 ] && echo "restart=${restart:-none}" >> "$out/invocations.txt"
[ -n "${FAKE_FAIL:-}" ] && exit "$FAKE_FAIL"
step=0
if [ -n "$restart" ]; then
  [ -f "$restart" ] || { echo "fake: no such checkpoint $restart" >&2; exit 2; }
  step=$(basename "$restart" .h5); step=$((10#${step#checkpoint_}))
fi
while [ "$step" -lt "$steps" ]; do
  if [ "$stop" = 1 ]; then
    [ "$rank" = 0 ] && printf 'fake checkpoint\n' > "$out/checkpoint_$(printf %06d "$step").h5"
    [ "$rank" = 0 ] && echo "signal at step $step" >> "$out/invocations.txt"
    exit 75
  fi
  sleep 0.05
  step=$((step + 1))
done
[ "$rank" = 0 ] && printf '{\n  "steps": %d,\n  "status": "completed"\n}\n' "$step" > "$out/summary.json"
exit 0
