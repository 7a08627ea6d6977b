#!/bin/bash
# A parameter campaign as a Slurm job array: one array task per sweep point written by
# jobs/campaigns/sweep.py (which can also submit it for you: sweep.py ... --submit slurm).
#
#   cd <repository root>
#   python3 jobs/campaigns/sweep.py input/slope_permeable.yaml --vary wave_height=0.08,0.10 \
#       --vary permeable_cd=1.0,1.53 --out output/campaigns/cd_height          # writes 4 case folders
#   sbatch --array=0-3 jobs/slurm/campaign.sbatch output/campaigns/cd_height
#   MPSFLUME_LOCAL=1 SLURM_ARRAY_TASK_ID=0 bash jobs/slurm/campaign.sbatch output/campaigns/cd_height   # one task here
#
# Task i runs line i+1 of <campaign>/cases.txt: the case folder, whose command.sh holds the
# exact mpsflume command (launcher from MPSFLUME_LAUNCH, default srun here). If the case's
# output folder holds a checkpoint, the task continues from the newest one (-restart FILE).
# --signal=B:USR1@120 and the forwarding work as in chain.sbatch; on exit 75 the task
# resubmits itself alone (sbatch --array=i); on 0 it stops; anything else fails.
#
# Knobs: the #SBATCH lines (per-task resources: every array task gets them), the campaign
# folder (first argument, or MPSFLUME_CAMPAIGN), MPSFLUME_LAUNCH, MPSFLUME_CHECKPOINT_WALL,
# MPSFLUME_SBATCH_ARGS (extra sbatch options for resubmissions). Limit concurrent tasks with
# --array=0-99%10.
#SBATCH --job-name=mpsflume-campaign
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=16
#SBATCH --time=02:00:00
#SBATCH --signal=B:USR1@120
#SBATCH --output=mpsflume-campaign-%A_%a.out

set -uo pipefail
# shellcheck source=../lib/mpsflume_job.sh
source "${MPSFLUME_ROOT:-${SLURM_SUBMIT_DIR:-$(dirname "$0")/../..}}/jobs/lib/mpsflume_job.sh" ||
  { echo "cannot find jobs/lib/mpsflume_job.sh: submit from the repository root or set MPSFLUME_ROOT" >&2; exit 1; }
campaign="${1:-${MPSFLUME_CAMPAIGN:-}}"
[ -n "$campaign" ] || { echo "usage: sbatch --array=0-N jobs/slurm/campaign.sbatch CAMPAIGN_DIR" >&2; exit 1; }
mpsflume_job_init
campaign="$(cd "$campaign" && pwd)" || mpsflume_die "campaign folder not found"
export MPSFLUME_LAUNCH
index="${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-N}"
case_dir="$(sed -n "$((index + 1))p" "$campaign/cases.txt")"
[ -n "$case_dir" ] || mpsflume_die "no line $((index + 1)) in $campaign/cases.txt"
case_dir="$campaign/$case_dir"
out="$case_dir/output"
MPSFLUME_RESTART_FROM="$(mpsflume_newest_checkpoint "$out")"
extra=()
[ "$MPSFLUME_CHECKPOINT_WALL" != 0 ] && extra+=(-checkpoint_wall_interval "$MPSFLUME_CHECKPOINT_WALL")
[ -n "$MPSFLUME_RESTART_FROM" ] && extra+=(-restart "$MPSFLUME_RESTART_FROM")
mpsflume_log "campaign task $index: $case_dir${MPSFLUME_RESTART_FROM:+ (restart from $MPSFLUME_RESTART_FROM)}"
mpsflume_stop_timer "${MPSFLUME_STOP_AFTER:-0}"
mpsflume_launch bash "$case_dir/command.sh" "${extra[@]}"
rc=$?
mpsflume_outcome "$rc" "$out"
case $? in
  0) exit 0 ;;
  75) ;;
  *) exit 1 ;;
esac
if [ "${MPSFLUME_LOCAL:-0}" = 1 ]; then exec bash "$0" "$campaign"; fi
script="${MPSFLUME_JOB_SCRIPT:-$(scontrol show job "${SLURM_JOB_ID:-0}" 2>/dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')}"
[ -f "$script" ] || script="$MPSFLUME_ROOT/jobs/slurm/campaign.sbatch"
# shellcheck disable=SC2086
jobid=$(sbatch --parsable --export=ALL --array="$index" ${MPSFLUME_SBATCH_ARGS:-} "$script" "$campaign") ||
  mpsflume_die "resubmission failed; continue by hand: sbatch --array=$index $script $campaign"
mpsflume_log "resubmitted task $index as Slurm job $jobid"
