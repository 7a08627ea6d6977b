# Sourced by the PBS job scripts: start the early-stop timer (see run.pbs for why).
#   MPSFLUME_WALLTIME     the job's walltime (HH:MM:SS or seconds; default: from qstat -f)
#   MPSFLUME_STOP_MARGIN  seconds before the walltime to ask for a checkpoint (default 300)
#   MPSFLUME_STOP_AFTER   or give the delay directly (seconds after the job starts)
mpsflume_pbs_timer() {
  local wall="${MPSFLUME_WALLTIME:-}" margin="${MPSFLUME_STOP_MARGIN:-300}" after="${MPSFLUME_STOP_AFTER:-}"
  if [ -z "$after" ]; then
    if [ -z "$wall" ] && [ -n "${PBS_JOBID:-}" ] && command -v qstat >/dev/null 2>&1; then
      wall="$(qstat -f "$PBS_JOBID" 2>/dev/null | sed -n 's/^ *Resource_List.walltime = *\([0-9:]*\).*/\1/p' | head -n 1)"
    fi
    if [ -z "$wall" ]; then
      [ "${MPSFLUME_LOCAL:-0}" = 1 ] || mpsflume_log "walltime unknown (set MPSFLUME_WALLTIME): no early-stop timer"
      return 0
    fi
    after=$(( $(mpsflume_seconds "$wall") - margin ))
    [ "$after" -gt 0 ] || { mpsflume_log "walltime $wall shorter than the margin ${margin} s: no timer"; return 0; }
  fi
  mpsflume_stop_timer "$after"
}
