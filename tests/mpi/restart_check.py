"""A run continued from a checkpoint gives the same result as one that was not stopped.

Modes (each a CTest of its own):
  same    checkpoint and restart on --np ranks: the final snapshot must equal the
          uninterrupted run's bit for bit (every field, rows matched by id), and so must
          step_log.csv (except the wall-clock column), particles.xmf and the Poisson
          iteration counts and rebalancing history of summary.json. The restart goes into
          the checkpointing run's own directory after that run went on to the end, so it
          also checks that the abandoned continuation's rows and files are cut off.
          -balance_threshold 1.01 makes the decomposition repartition after the checkpoint,
          so the restored block-to-rank map is exercised.
  ranks   checkpoint on --np ranks, restart on --np-restart: the same tolerance as
          rank_independence_check.py (positions 1e-6 d0, pressures 1e-6 rho g H, with
          -ksp_rtol 1e-12), because only the summation order inside the Poisson solve
          depends on the rank count.
  signal  SIGUSR1 to mpirun (which forwards it to every rank): exit status 75, a readable
          checkpoint named in summary.json with "status": "checkpointed_on_signal", and the
          run restarted from it equals the uninterrupted run bit for bit.
  wall    -checkpoint_wall_interval of a quarter of the uninterrupted run's wall time (so that
          the run sees several, however fast the machine): checkpoints appear (at steps that
          depend on the machine's speed, so the last one is whichever) and a restart from
          the older of the two kept equals the uninterrupted run bit for bit.
  reuse   as `same`, with the preconditioner reused (-ppe_pc_reuse_steps 4) and rebuilt
          early when the iterations grow (-ppe_pc_rebuild_growth 1.05): checkpoints wait
          for a step after which the next one rebuilds, and the growth rule, re-measured
          after the restart's first (fresh) set-up, makes the same choices as in the
          uninterrupted run, so the result is bitwise the same.
  flume   as `same`, on the permeable-slope case (cnoidal piston, layer drag, gauges,
          runup, breaker detection, wall reflection), coarse: its probe series
          (gauges.csv, runup.csv, breaker.csv) and the breaker record and wall-reflection
          count in summary.json must also equal the uninterrupted run's.
  irregular  as `flume`, with the piston driven by an irregular sea (-wave_type irregular).
  absorb  as `flume`, on the absorbing paddle's solitary case (-paddle_absorption linear):
          paddle.csv too must equal the uninterrupted run's, which holds only if the
          absorber's filter state and correction displacement come back from the checkpoint.
  probes  as `same`, with pressure probes (-pressure_probe) in the water column, on the
          floor ahead of the column (dry until the surge arrives, NaN until then) and in
          the air above the tank (NaN throughout), sampled every step: pressure_probes.csv of
          the restarted run must equal the uninterrupted run's byte for byte.
  sigterm SIGTERM straight to the ranks (as Slurm's srun does): mpirun exits 75, and the
          run restarted from its checkpoint equals the uninterrupted run bit for bit. SIGTERM to
          mpirun: Open MPI forwards it to the ranks but then kills them after
          odls_base_sigkill_timeout and exits 1 itself, a race the ranks may lose, so only a
          non-zero exit and whole leftovers (a readable checkpoint, a summary that says it
          stopped on the signal, where they exist) are checked (job scripts signal mpirun with
          SIGUSR1).
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

from mpi_check import ROOT, argument_parser  # noqa: E402  (puts jobs/post on the path)
from mpsflume_read import FIELDS, read_snapshot, snapshot_files  # noqa: E402

ap = argument_parser(__doc__)
ap.add_argument("--mode", required=True, choices=["same", "ranks", "signal", "wall", "sigterm", "flume", "absorb", "reuse",
                                                    "probes", "irregular"])
ap.add_argument("--np", type=int, default=2)
ap.add_argument("--np-restart", type=int, default=3)
args = ap.parse_args()

D0 = 0.01
PRESSURE_SCALE = 1000 * 9.81 * 0.2  # rho g H of the 0.2 m dam-break column
STEPS = 120
# dt is dt_max = 5e-4 s over the first steps, so checkpoints fall on steps 24, 48, ...; the
# restart from step 24 then goes through the repartition that moves particles at step 30.
CHECKPOINT_INTERVAL = 0.012
COMMON = ["-options_file_yaml", os.path.join(ROOT, "input", "dam_break.yaml"), "-d0", str(D0), "-end_time", "100",
          "-output_interval", "0.01", "-balance_interval", "5", "-balance_threshold", "1.01", "-ksp_rtol", "1e-12",
          "-log_interval", "10"]
if args.mode == "reuse":
    # 1.05: in this short, gentle run the iterations stay at 7-9, and at 1.05 the rule
    # fires (9 of the 39 set-ups of the uninterrupted run); at 1.2 it never would.
    COMMON += ["-ppe_pc_reuse_steps", "4", "-ppe_pc_rebuild_growth", "1.05"]
if args.mode == "probes":
    COMMON += ["-pressure_probe", "0.05,0.05,0.15,0.01,0.2,0.35", "-probe_interval", "1e-5"]
if args.mode in ("flume", "irregular"):
    D0 = 0.02
    PRESSURE_SCALE = 1000 * 9.81 * 0.2
    COMMON = ["-options_file_yaml", os.path.join(ROOT, "input", "slope_permeable.yaml"), "-d0", str(D0),
              "-end_time", "100", "-output_interval", "0.02", "-probe_interval", "0.005", "-balance_interval", "5",
              "-balance_threshold", "1.01", "-log_interval", "20", "-wave_ramp_periods", "0.1"]
    if args.mode == "irregular":
        COMMON += ["-wave_type", "irregular", "-wave_hm0", "0.04", "-wave_tp", "1.2", "-wave_seed", "5"]
if args.mode == "absorb":
    # 5 particles over the depth: coarse, but the wave is being made and its measured
    # elevation already differs from the target, so the absorber's state is exercised.
    D0 = 0.02
    COMMON = ["-options_file_yaml", os.path.join(ROOT, "input", "paddle_absorption_solitary.yaml"), "-d0", str(D0),
              "-end_time", "100", "-output_interval", "0.05", "-probe_interval", "0.005", "-balance_interval", "5",
              "-balance_threshold", "1.01", "-log_interval", "20"]
failures = []


def check(ok, message):
    print(("PASS " if ok else "FAIL ") + message, flush=True)
    if not ok:
        failures.append(message)


def out_dir(name):
    d = os.path.join(args.workdir, "restart_%s_%s" % (args.mode, name))
    return d


def fresh(name):
    d = out_dir(name)
    if os.path.isdir(d):
        shutil.rmtree(d)
    return d


def command(np_, out, extra):
    return [args.mpiexec, "-n", str(np_), args.exe] + COMMON + ["-output_dir", out] + [str(e) for e in extra]


def run(np_, out, extra, expect=0):
    cmd = command(np_, out, extra)
    print(" ".join(cmd), flush=True)
    rc = subprocess.run(cmd).returncode
    if rc != expect:
        sys.exit("exit status %d, expected %d: %s" % (rc, expect, " ".join(cmd)))


def final(out):
    return read_snapshot(snapshot_files(out)[-1])


def checkpoints(out):
    return sorted(f for f in os.listdir(out) if f.startswith("checkpoint_") and f.endswith(".h5"))


def compare_exact(a, b, what):
    same = all(np.array_equal(a[k], b[k], equal_nan=(a[k].dtype.kind == "f")) for k in FIELDS)
    same = same and a["step"] == b["step"] and a["time"] == b["time"]
    worst = max(float(np.abs(a[k].astype(float) - b[k].astype(float)).max()) for k in FIELDS) if \
        all(a[k].shape == b[k].shape for k in FIELDS) else float("inf")
    check(same, "%s: step %d, every field bitwise equal by id (largest difference %.3e)" % (what, b["step"], worst))


def series_without_wall(out):
    with open(os.path.join(out, "step_log.csv")) as f:
        # Column 6 is the cumulative wall time; the energies after it must match too.
        return [",".join(c for k, c in enumerate(line.rstrip("\n").split(",")) if k != 6) for line in f]


def compare_records(ref, out):
    check(series_without_wall(ref) == series_without_wall(out), "step_log.csv equal to the uninterrupted run's "
          "(except wall time), abandoned rows cut off")
    with open(os.path.join(ref, "particles.xmf")) as f, open(os.path.join(out, "particles.xmf")) as g:
        check(f.read() == g.read(), "particles.xmf equal to the uninterrupted run's")
    check(snapshot_files(ref) == [s.replace(out, ref) for s in snapshot_files(out)], "same snapshot files")
    with open(os.path.join(ref, "summary.json")) as f, open(os.path.join(out, "summary.json")) as g:
        a, b = json.load(f), json.load(g)
    same = all(a[k] == b[k] for k in ("steps", "simulated_time", "ppe_iterations", "outputs", "particles"))
    same = same and a["decomposition"]["rebalances"] == b["decomposition"]["rebalances"]
    check(same and b["status"] == "completed" and b["restarts"] >= 1,
          "summary.json: steps, time, Poisson iterations, outputs and rebalances as uninterrupted; status %s, restarts %d"
          % (b["status"], b["restarts"]))


def valid_checkpoint(path):
    with h5py.File(path, "r") as f:
        n = f["particles/id"].shape[0]
        return n > 0 and int(f.attrs["step"]) == int(f["state"].attrs["step"]) and "options" in f.attrs


def rank_pids(mpirun_pid):
    """The mpsflume processes mpirun started (its direct children)."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
        except OSError:
            continue
        name = stat[stat.index("(") + 1:stat.rindex(")")]
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        if ppid == mpirun_pid and name.startswith("mpsflume"):
            pids.append(int(entry))
    return pids


def run_until_signal(out, how, steps):
    """Start a long run, signal it once it is past step 20; return (exit status, output text)."""
    cmd = command(args.np, out, ["-max_steps", steps])
    print(" ".join(cmd), flush=True)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    text = []
    sent = False
    for line in proc.stdout:
        text.append(line)
        print(line, end="", flush=True)
        progress = re.match(r"\s*step\s+(\d+)\s+t =", line)
        if not sent and progress and int(progress.group(1)) >= 20:
            if how == "usr1_mpirun":
                proc.send_signal(signal.SIGUSR1)
            elif how == "term_mpirun":
                proc.send_signal(signal.SIGTERM)
            else:
                for pid in rank_pids(proc.pid):
                    os.kill(pid, signal.SIGTERM)
            sent = True
    rc = proc.wait(timeout=120)
    check(sent, "signal %s sent while the run was going" % how)
    return rc, "".join(text)


if args.mode in ("same", "reuse", "probes"):
    ref = fresh("uninterrupted")
    run(args.np, ref, ["-max_steps", STEPS])
    out = fresh("checkpointed")
    run(args.np, out, ["-max_steps", STEPS // 2, "-checkpoint_interval", CHECKPOINT_INTERVAL])
    names = checkpoints(out)
    check(names == ["checkpoint_000024.h5", "checkpoint_000048.h5"], "only the last two checkpoints kept: %s" % names)
    compare_exact(read_snapshot(os.path.join(ref, "step_000060.h5")), final(out),
                  "checkpoints written along the way change nothing")
    first = os.path.join(out, names[0])
    # Restarted in place, without -output_overwrite, after the run went on past the checkpoint.
    run(args.np, out, ["-max_steps", STEPS, "-checkpoint_interval", CHECKPOINT_INTERVAL, "-restart", first])
    compare_exact(final(ref), final(out), "restart from %s on %d rank(s)" % (names[0], args.np))
    compare_records(ref, out)
    if args.mode == "probes":
        with open(os.path.join(ref, "pressure_probes.csv")) as f, open(os.path.join(out, "pressure_probes.csv")) as g:
            a, b = f.read(), g.read()
        rows = a.splitlines()
        wet = [sum(1 for r in rows[1:] if r.split(",")[k] != "nan") for k in (1, 2, 3)]
        check(a == b and len(rows) == STEPS + 1, "pressure_probes.csv equal to the uninterrupted run's (%d rows, abandoned "
              "rows cut off; samples with fluid near each probe: %s)" % (len(rows) - 1, wet))
        check(wet[0] == STEPS and 0 < wet[1] < STEPS and wet[2] == 0,
              "the column probe always wet, the floor probe wet once the surge arrives, the air probe never")
elif args.mode == "ranks":
    ref = fresh("uninterrupted")
    run(args.np, ref, ["-max_steps", STEPS])
    out = fresh("checkpointed")
    run(args.np, out, ["-max_steps", STEPS // 2, "-checkpoint_interval", CHECKPOINT_INTERVAL])
    names = checkpoints(out)
    run(args.np_restart, out, ["-max_steps", STEPS, "-restart", os.path.join(out, names[-1])])
    a, b = final(ref), final(out)
    same_ids = np.array_equal(a["id"], b["id"]) and len(np.unique(b["id"])) == len(b["id"])
    dx = np.abs(a["position"] - b["position"]).max() / D0 if same_ids else float("inf")
    dp = np.abs(a["pressure"] - b["pressure"]).max() / PRESSURE_SCALE if same_ids else float("inf")
    check(same_ids and b["step"] == STEPS, "restart on %d ranks from %s written on %d: same ids, step %d"
          % (args.np_restart, names[-1], args.np, b["step"]))
    check(dx < 1e-6 and dp < 1e-6, "max position difference %.3e d0 (< 1e-6), pressure %.3e rho g H (< 1e-6)" % (dx, dp))
elif args.mode == "signal":
    steps = 100000  # the signal ends the run long before
    out = fresh("signalled")
    rc, text = run_until_signal(out, "usr1_mpirun", steps)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    names = checkpoints(out)
    check(rc == 75, "SIGUSR1 to mpirun: exit status %d (75)" % rc)
    check(summary["status"] == "checkpointed_on_signal" and len(names) == 1 and
          os.path.basename(summary["checkpoint"]) == names[0] and valid_checkpoint(os.path.join(out, names[0])),
          "summary.json status %s, checkpoint %s valid" % (summary["status"], names))
    stop_step = summary["steps"]
    target = stop_step + 30
    run(args.np, out, ["-max_steps", target, "-restart", os.path.join(out, names[0])])
    ref = fresh("uninterrupted")
    run(args.np, ref, ["-max_steps", target])
    compare_exact(final(ref), final(out), "continued after the signal at step %d" % stop_step)
    compare_records(ref, out)
elif args.mode == "wall":
    ref = fresh("uninterrupted")
    run(args.np, ref, ["-max_steps", 2 * STEPS])
    with open(os.path.join(ref, "summary.json")) as f:
        interval = max(0.01, json.load(f)["wall_time"] / 4.0)
    out = fresh("checkpointed")
    run(args.np, out, ["-max_steps", 2 * STEPS, "-checkpoint_wall_interval", "%.3f" % interval])
    names = checkpoints(out)
    check(1 <= len(names) <= 2, "wall-clock checkpoints written, at most two kept: %s" % names)
    run(args.np, out, ["-max_steps", 2 * STEPS, "-restart", os.path.join(out, names[0])])
    compare_exact(final(ref), final(out), "restart from %s" % names[0])
    compare_records(ref, out)
elif args.mode in ("flume", "irregular", "absorb"):
    ref = fresh("uninterrupted")
    run(args.np, ref, ["-max_steps", 2 * STEPS])
    out = fresh("checkpointed")
    run(args.np, out, ["-max_steps", STEPS, "-checkpoint_interval", 0.05])
    names = checkpoints(out)
    check(len(names) >= 1, "checkpoints written: %s" % names)
    run(args.np, out, ["-max_steps", 2 * STEPS, "-restart", os.path.join(out, names[0])])
    compare_exact(final(ref), final(out), "flume restart from %s on %d rank(s)" % (names[0], args.np))
    compare_records(ref, out)
    for name in ("gauges.csv", "runup.csv", "breaker.csv") + (("paddle.csv",) if args.mode == "absorb" else ()):
        with open(os.path.join(ref, name)) as f, open(os.path.join(out, name)) as g:
            check(f.read() == g.read(), "%s equal to the uninterrupted run's" % name)
    with open(os.path.join(ref, "summary.json")) as f, open(os.path.join(out, "summary.json")) as g:
        a, b = json.load(f), json.load(g)
    check(a["breaker"] == b["breaker"] and a["wall_reflections"] == b["wall_reflections"],
          "breaker record and wall reflections (%d) as uninterrupted" % b["wall_reflections"])
    if args.mode == "irregular":
        check(a["wave"] == b["wave"] and len(b["wave"]["components"]["phase"]) == 1000,
              "the irregular sea's component table as uninterrupted")
else:
    out = fresh("ranks_signalled")
    rc, _ = run_until_signal(out, "term_ranks", 100000)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    names = checkpoints(out)
    check(rc == 75 and summary["status"] == "checkpointed_on_signal" and len(names) == 1 and
          valid_checkpoint(os.path.join(out, names[0])),
          "SIGTERM to the ranks: exit status %d (75), status %s, checkpoint %s" % (rc, summary["status"], names))
    # The run continued from that checkpoint ends where an uninterrupted one does.
    target = summary["steps"] + 30
    run(args.np, out, ["-max_steps", target, "-restart", os.path.join(out, names[0])])
    ref = fresh("sigterm_uninterrupted")
    run(args.np, ref, ["-max_steps", target])
    compare_exact(final(ref), final(out), "continued after SIGTERM at step %d" % summary["steps"])
    # SIGTERM to mpirun races Open MPI's own kill of the ranks odls_base_sigkill_timeout (1 s)
    # later: on a loaded machine the ranks may be killed before they write (a clean-clone
    # suite run saw it). What must hold either way: the run does not report success, and
    # whatever it left under a final name is whole (a checkpoint readable, a summary saying
    # it stopped on the signal). Job scripts signal mpirun with SIGUSR1 (mode usr1).
    out = fresh("mpirun_signalled")
    rc, _ = run_until_signal(out, "term_mpirun", 100000)
    summary_path = os.path.join(out, "summary.json")
    status = None
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            status = json.load(f)["status"]
    names = checkpoints(out)
    check(rc != 0 and status in (None, "checkpointed_on_signal") and len(names) <= 1 and
          all(valid_checkpoint(os.path.join(out, n)) for n in names),
          "SIGTERM to mpirun: exit status %d (Open MPI's own, not 0), status %s, checkpoints %s (each whole)"
          % (rc, status, names))
sys.exit(1 if failures else 0)
