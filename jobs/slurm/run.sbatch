#!/bin/bash
# One mpsflume run as one Slurm job.
#
#   cd <repository root>              # jobs find the code from the submit directory
#   sbatch jobs/slurm/run.sbatch
#   sbatch --export=ALL,MPSFLUME_CASE=input/dam_break.yaml,MPSFLUME_OPTS="-d0 0.00125" jobs/slurm/run.sbatch
#   MPSFLUME_LOCAL=1 MPSFLUME_NP=2 bash jobs/slurm/run.sbatch    # same logic here, with mpirun
#
# Knobs: the #SBATCH lines (nodes, tasks, time, partition/account as your site needs) and the
# MPSFLUME_* environment variables documented in jobs/lib/mpsflume_job.sh (MPSFLUME_CASE,
# MPSFLUME_OPTS, MPSFLUME_OUTPUT_DIR, MPSFLUME_OVERWRITE, MPSFLUME_CHECKPOINT_WALL,
# MPSFLUME_LAUNCH, MPSFLUME_EXE).
#
# --signal=B:USR1@120: Slurm sends SIGUSR1 to this batch shell (B:) 120 s before the time
# limit; the script passes it on to srun, which forwards it to every rank; mpsflume finishes
# the step, writes <output_dir>/checkpoint_NNNNNN.h5 and exits with 75. This script does not
# resubmit (see chain.sbatch for that): exit 75 is reported and passed on, so the job shows as
# failed and the checkpoint can be continued by hand with `-restart FILE` or chain.sbatch.
#SBATCH --job-name=mpsflume
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=32
#SBATCH --time=01:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --output=mpsflume-%j.out

set -uo pipefail
# shellcheck source=../lib/mpsflume_job.sh
source "${MPSFLUME_ROOT:-${SLURM_SUBMIT_DIR:-$(dirname "$0")/../..}}/jobs/lib/mpsflume_job.sh" ||
  { echo "cannot find jobs/lib/mpsflume_job.sh: submit from the repository root or set MPSFLUME_ROOT" >&2; exit 1; }
mpsflume_job_init
mpsflume_case_args "$MPSFLUME_OUTPUT_DIR"
mpsflume_stop_timer "${MPSFLUME_STOP_AFTER:-0}"   # optional own timer (local mode, or no --signal)
# shellcheck disable=SC2086  # MPSFLUME_LAUNCH is a command with arguments
mpsflume_launch $MPSFLUME_LAUNCH "$MPSFLUME_EXE" "${MPSFLUME_ARGS[@]}"
rc=$?
mpsflume_outcome "$rc" "$MPSFLUME_OUTPUT_DIR"
exit "$rc"
