#!/bin/bash
# A chained restart job: each job runs until shortly before its time limit, checkpoints, and
# submits the next job, until the case reaches its end time.
#
#   cd <repository root>
#   sbatch jobs/slurm/chain.sbatch
#   sbatch --export=ALL,MPSFLUME_CASE=input/slope_impermeable.yaml,MPSFLUME_OPTS="-d0 0.0025" jobs/slurm/chain.sbatch
#   MPSFLUME_LOCAL=1 MPSFLUME_NP=2 bash jobs/slurm/chain.sbatch   # dry run here: mpirun, no sbatch
#
# Each job:
#   1. looks for the newest <output_dir>/checkpoint_NNNNNN.h5 (6-digit step, so names sort by
#      step); if there is one it adds `-restart FILE` (no -output_overwrite needed), else it
#      starts the case afresh;
#   2. runs srun in the background and waits, so that the SIGUSR1 Slurm sends to this batch
#      shell (--signal=B:USR1@120: 120 s before the time limit; B: means "the batch shell
#      only") can be trapped and passed on to srun, which forwards it to every rank. Without B:
#      Slurm would signal the job steps' tasks directly and this shell would not know. The 120 s
#      must cover one time step plus writing a checkpoint: raise it for big cases;
#   3. acts on mpsflume's exit status: 0: the case is finished (summary.json "status":
#      "completed"), stop; 75: checkpointed, submit this script again (same MPSFLUME_* knobs,
#      plus MPSFLUME_SBATCH_ARGS); anything else: fail loudly and submit nothing. A job that
#      exits 75 without a newer checkpoint than it started from also fails (no progress).
#   Periodic checkpoints (-checkpoint_wall_interval, MPSFLUME_CHECKPOINT_WALL seconds, default
#   1800) limit what is lost when a node dies.
#
# Knobs: the #SBATCH lines; MPSFLUME_* variables (jobs/lib/mpsflume_job.sh), and here:
#   MPSFLUME_SBATCH_ARGS  extra sbatch options for the resubmissions (options given on the first
#                         sbatch command line are not repeated automatically: put them here or
#                         in the #SBATCH lines)
#   MPSFLUME_JOB_SCRIPT   the script to resubmit (default: this job's Command from scontrol,
#                         else jobs/slurm/chain.sbatch)
#   MPSFLUME_MAX_CHAIN    at most this many jobs in the chain (default 50)
#SBATCH --job-name=mpsflume-chain
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=32
#SBATCH --time=04:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --open-mode=append
#SBATCH --output=mpsflume-chain-%x.out

set -uo pipefail
# shellcheck source=../lib/mpsflume_job.sh
source "${MPSFLUME_ROOT:-${SLURM_SUBMIT_DIR:-$(dirname "$0")/../..}}/jobs/lib/mpsflume_job.sh" ||
  { echo "cannot find jobs/lib/mpsflume_job.sh: submit from the repository root or set MPSFLUME_ROOT" >&2; exit 1; }
mpsflume_job_init
mpsflume_log "chain job $MPSFLUME_CHAIN_INDEX (Slurm job ${SLURM_JOB_ID:-local}), case $MPSFLUME_CASE, output $MPSFLUME_OUTPUT_DIR"
mpsflume_case_args "$MPSFLUME_OUTPUT_DIR"
if [ -n "$MPSFLUME_RESTART_FROM" ]; then mpsflume_log "restarting from $MPSFLUME_RESTART_FROM"
else mpsflume_log "no checkpoint in $MPSFLUME_OUTPUT_DIR: fresh start"; fi
# Local mode has no scheduler to send the early signal: MPSFLUME_STOP_AFTER seconds does.
mpsflume_stop_timer "${MPSFLUME_STOP_AFTER:-0}"
# shellcheck disable=SC2086
mpsflume_launch $MPSFLUME_LAUNCH "$MPSFLUME_EXE" "${MPSFLUME_ARGS[@]}"
rc=$?
mpsflume_outcome "$rc" "$MPSFLUME_OUTPUT_DIR"
case $? in
  0) exit 0 ;;
  75) ;;
  *) exit 1 ;;
esac

next=$((MPSFLUME_CHAIN_INDEX + 1))
if [ "$next" -ge "$MPSFLUME_MAX_CHAIN" ]; then
  mpsflume_die "restart chain reached MPSFLUME_MAX_CHAIN=$MPSFLUME_MAX_CHAIN jobs; resubmit by hand to go on"
fi
export MPSFLUME_CHAIN_INDEX=$next
if [ "${MPSFLUME_LOCAL:-0}" = 1 ]; then
  mpsflume_log "local mode: running chain job $next here instead of sbatch"
  exec bash "$0"
fi
script="${MPSFLUME_JOB_SCRIPT:-$(scontrol show job "${SLURM_JOB_ID:-0}" 2>/dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')}"
[ -f "$script" ] || script="$MPSFLUME_ROOT/jobs/slurm/chain.sbatch"
export MPSFLUME_JOB_SCRIPT="$script"
# shellcheck disable=SC2086
jobid=$(sbatch --parsable --export=ALL ${MPSFLUME_SBATCH_ARGS:-} "$script") ||
  mpsflume_die "sbatch of the next chain job failed; continue by hand: sbatch $script"
mpsflume_log "submitted chain job $next as Slurm job $jobid"
exit 0
