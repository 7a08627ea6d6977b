# Shared by the Slurm and PBS job scripts in jobs/slurm/ and jobs/pbs/ (sourced, not run).
#
# What it provides:
#   mpsflume_job_init           find the repository root, set defaults for the knobs below
#   mpsflume_newest_checkpoint  newest <output_dir>/checkpoint_NNNNNN.h5 (empty if none)
#   mpsflume_case_args          the mpsflume arguments for a fresh start or a restart
#   mpsflume_launch CMD...      run CMD in the background, forward USR1/TERM/INT to it as
#                               USR1, wait for it and return its exit status
#   mpsflume_stop_timer S       send this shell USR1 after S seconds (PBS, or any scheduler
#                               that does not signal early by itself)
#   mpsflume_outcome RC         0: finished, 75: checkpointed (resubmit), else: failed
#
# Knobs (environment variables; pass them with `sbatch --export=ALL,NAME=value` or
# `qsub -v NAME=value`, or edit the defaults in the job script):
#   MPSFLUME_ROOT        repository root (default: the submit directory, else the folder two
#                        levels above this file)
#   MPSFLUME_EXE         executable (default: $MPSFLUME_ROOT/build/mpsflume)
#   MPSFLUME_CASE        case file (default: input/slope_permeable.yaml)
#   MPSFLUME_OUTPUT_DIR  -output_dir (default: output/<case name>)
#   MPSFLUME_OPTS        extra mpsflume options, one string (e.g. "-d0 0.005 -end_time 6")
#   MPSFLUME_OVERWRITE   1: a fresh start may replace an earlier run's output (-output_overwrite)
#   MPSFLUME_CHECKPOINT_WALL  -checkpoint_wall_interval in wall seconds (default 1800; 0: off;
#                        set 0 for an executable built without the checkpoint keys, which
#                        would stop at the unknown key)
#   MPSFLUME_LAUNCH      launcher and its arguments (default: srun under Slurm, mpirun
#                        elsewhere; "mpirun -n $MPSFLUME_NP" in local mode)
#   MPSFLUME_LOCAL       1: run on this machine without a scheduler (dry run of the job
#                        logic; a resubmission becomes a rerun of the script here)
#   MPSFLUME_NP          ranks in local mode (default 2)
#   MPSFLUME_MAX_CHAIN   stop a restart chain after this many jobs (default 50)

mpsflume_log() { echo "[mpsflume-job $(date '+%F %T')] $*"; }
mpsflume_err() { echo "[mpsflume-job $(date '+%F %T')] ERROR: $*" >&2; }
mpsflume_die() { mpsflume_err "$*"; exit 1; }

mpsflume_job_init() {
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  if [ -z "${MPSFLUME_ROOT:-}" ]; then
    if [ "${MPSFLUME_LOCAL:-0}" != 1 ] && [ -n "${SLURM_SUBMIT_DIR:-}" ]; then MPSFLUME_ROOT="$SLURM_SUBMIT_DIR"
    elif [ "${MPSFLUME_LOCAL:-0}" != 1 ] && [ -n "${PBS_O_WORKDIR:-}" ]; then MPSFLUME_ROOT="$PBS_O_WORKDIR"
    else MPSFLUME_ROOT="$(cd "$here/../.." && pwd)"; fi
  fi
  cd "$MPSFLUME_ROOT" || mpsflume_die "cannot cd to MPSFLUME_ROOT=$MPSFLUME_ROOT"
  export MPSFLUME_ROOT
  MPSFLUME_EXE="${MPSFLUME_EXE:-$MPSFLUME_ROOT/build/mpsflume}"
  MPSFLUME_CASE="${MPSFLUME_CASE:-input/slope_permeable.yaml}"
  local case_name
  case_name="$(basename "$MPSFLUME_CASE")"; case_name="${case_name%.yaml}"; case_name="${case_name%.yml}"
  MPSFLUME_OUTPUT_DIR="${MPSFLUME_OUTPUT_DIR:-output/$case_name}"
  MPSFLUME_OPTS="${MPSFLUME_OPTS:-}"
  MPSFLUME_CHECKPOINT_WALL="${MPSFLUME_CHECKPOINT_WALL:-1800}"
  MPSFLUME_CHAIN_INDEX="${MPSFLUME_CHAIN_INDEX:-0}"
  MPSFLUME_MAX_CHAIN="${MPSFLUME_MAX_CHAIN:-50}"
  MPSFLUME_NP="${MPSFLUME_NP:-2}"
  if [ -z "${MPSFLUME_LAUNCH:-}" ]; then
    if [ "${MPSFLUME_LOCAL:-0}" = 1 ]; then MPSFLUME_LAUNCH="mpirun -n $MPSFLUME_NP"
    elif [ -n "${SLURM_JOB_ID:-}" ]; then MPSFLUME_LAUNCH="srun"
    else MPSFLUME_LAUNCH="mpirun"; fi
  fi
  if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
  [ -x "$MPSFLUME_EXE" ] || mpsflume_die "executable $MPSFLUME_EXE not found (build first, or set MPSFLUME_EXE)"
  [ -f "$MPSFLUME_CASE" ] || mpsflume_die "case file $MPSFLUME_CASE not found (set MPSFLUME_CASE)"
}

# Checkpoints are <output_dir>/checkpoint_NNNNNN.h5 with a 6-digit step: names sort by step.
mpsflume_newest_checkpoint() {
  local dir="$1" f newest=""
  for f in "$dir"/checkpoint_[0-9][0-9][0-9][0-9][0-9][0-9]*.h5; do
    [ -f "$f" ] && newest="$f"
  done
  printf '%s' "$newest"
}

# Sets the array MPSFLUME_ARGS: the case, extra options, output directory, checkpointing, and
# -restart FILE when the output directory holds a checkpoint. MPSFLUME_RESTART_FROM is that
# file (empty for a fresh start).
mpsflume_case_args() {
  local out="$1"; shift
  MPSFLUME_RESTART_FROM="$(mpsflume_newest_checkpoint "$out")"
  # shellcheck disable=SC2206  # MPSFLUME_OPTS is a space-separated option list on purpose
  MPSFLUME_ARGS=(-options_file_yaml "$MPSFLUME_CASE" "$@" $MPSFLUME_OPTS -output_dir "$out")
  if [ "$MPSFLUME_CHECKPOINT_WALL" != 0 ]; then
    MPSFLUME_ARGS+=(-checkpoint_wall_interval "$MPSFLUME_CHECKPOINT_WALL")
  fi
  if [ -n "$MPSFLUME_RESTART_FROM" ]; then
    MPSFLUME_ARGS+=(-restart "$MPSFLUME_RESTART_FROM")
  elif [ "${MPSFLUME_OVERWRITE:-0}" = 1 ]; then
    MPSFLUME_ARGS+=(-output_overwrite)
  fi
}

# Bash runs a trap only between foreground commands, so the launcher runs in the background
# and the shell waits for it; a signal to this shell (Slurm's --signal=B:USR1@T, PBS's SIGTERM
# or our own timer) is passed on as USR1, which both srun and Open MPI's mpirun forward to
# every rank (a SIGTERM to mpirun would make it kill the ranks a few seconds later instead).
mpsflume_launch() {
  MPSFLUME_CHILD=""
  MPSFLUME_FORWARDED=0
  trap '_mpsflume_forward USR1' USR1
  trap '_mpsflume_forward TERM' TERM
  trap '_mpsflume_forward INT' INT
  mpsflume_log "launch: $*"
  "$@" &
  MPSFLUME_CHILD=$!
  local rc
  while :; do
    wait "$MPSFLUME_CHILD"; rc=$?
    # wait returns 128+signal when a trapped signal interrupts it: the child is still running
    # (or its status is still to be collected), so wait again.
    if [ "$rc" -gt 128 ] && [ "$MPSFLUME_FORWARDED" = 1 ]; then MPSFLUME_FORWARDED=2; continue; fi
    break
  done
  # Stop our timer before giving up the traps, and keep a harmless USR1 trap: an early-stop
  # signal that comes after the run ended (the scheduler's, or the timer's in flight) must not
  # kill this shell before it has acted on the exit status. (A trap, unlike an ignored signal,
  # is reset by exec, so a rerun of the script in local mode can trap USR1 again.)
  if [ -n "${MPSFLUME_TIMER:-}" ]; then
    kill "$MPSFLUME_TIMER" 2>/dev/null
    wait "$MPSFLUME_TIMER" 2>/dev/null
    MPSFLUME_TIMER=""
  fi
  trap 'mpsflume_log "SIGUSR1 after the run ended: nothing to do"' USR1
  trap - TERM INT
  MPSFLUME_CHILD=""
  return "$rc"
}

_mpsflume_forward() {
  mpsflume_log "received SIG$1: asking the run to checkpoint and stop (SIGUSR1 to pid ${MPSFLUME_CHILD:-none})"
  [ "$MPSFLUME_FORWARDED" = 0 ] && MPSFLUME_FORWARDED=1
  [ -n "$MPSFLUME_CHILD" ] && kill -USR1 "$MPSFLUME_CHILD" 2>/dev/null
  return 0
}

# Our own early warning: USR1 to this shell after $1 seconds (0 or empty: none).
mpsflume_stop_timer() {
  local after="${1:-0}" shell_pid=$$
  MPSFLUME_TIMER=""
  [ "$after" -gt 0 ] 2>/dev/null || return 0
  mpsflume_log "will ask the run to checkpoint after ${after} s of wall time"
  # The sleep runs in the background of the timer shell so that killing the timer ends it too.
  ( trap 'kill "$sp" 2>/dev/null; exit 0' TERM; sleep "$after" & sp=$!; wait "$sp" && kill -USR1 "$shell_pid" ) >/dev/null 2>&1 &
  MPSFLUME_TIMER=$!
}

# "HH:MM:SS", "MM:SS" or seconds -> seconds.
mpsflume_seconds() {
  local t="$1" s=0 part
  IFS=: read -r -a parts <<<"$t"
  for part in "${parts[@]}"; do s=$((s * 60 + 10#$part)); done
  echo "$s"
}

# The "status" of summary.json ("completed" when the case ran to its end); empty if absent.
mpsflume_summary_status() {
  local f="$1/summary.json"
  [ -f "$f" ] || return 0
  sed -n 's/.*"status"[[:space:]]*:[[:space:]]*"\([^"]*\)".*/\1/p' "$f" | head -n 1
}

# Prints what the exit status means and returns 0 (done), 75 (resubmit) or 1 (failed).
mpsflume_outcome() {
  local rc="$1" out="$2" status
  case "$rc" in
    0)
      status="$(mpsflume_summary_status "$out")"
      if [ -n "$status" ] && [ "$status" != completed ]; then
        mpsflume_log "exit 0 but summary.json status is '$status' (not 'completed'): not resubmitting"
      else
        mpsflume_log "case finished (exit 0${status:+, status $status}); output in $out"
      fi
      return 0 ;;
    75)
      local newest
      newest="$(mpsflume_newest_checkpoint "$out")"
      [ -n "$newest" ] || { mpsflume_err "exit 75 but no checkpoint in $out; not resubmitting"; return 1; }
      if [ -n "${MPSFLUME_RESTART_FROM:-}" ] && [ "$newest" = "$MPSFLUME_RESTART_FROM" ]; then
        mpsflume_err "exit 75 but no newer checkpoint than $newest: the run made no progress; not resubmitting"; return 1
      fi
      mpsflume_log "checkpointed to $newest (exit 75): resubmit"
      return 75 ;;
    *)
      mpsflume_err "mpsflume failed with exit status $rc; not resubmitting"
      return 1 ;;
  esac
}
