"""-escaped_particles remove: which particles go, and when, does not depend on the rank count,
and a restart after some went continues the record exactly.

A drop of radius 5 d0 (d0 = 2 cm) with no initial strain falls freely under gravity
(input/drop.yaml with -gravity 9.81, no walls): every particle keeps its pressure-free free
fall, so with the constant time step dt = dt_max = 1 ms (the Courant limit stays above it)
the symplectic Euler update puts lattice row y0 at y0 - g dt^2 n (n + 1) / 2 after step n.
It leaves the domain box (y >= -4 R) at the first step where that is below -4 R, and all of
its particles go in that step. The check:
- on 1, 2 and 3 ranks, the `escaped` column of step_log.csv is, step by step, exactly the
  analytic count (the rows of the circle that crossed), the total in summary.json is the
  drop's whole count, the first five removals (id, time) are the same on every rank count,
  and fluid count + removed == the drop's count at every step;
- a 2-rank run checkpointed after the first removals and restarted gives the same
  step_log.csv (without the wall-clock column), summary record and final particles as the
  uninterrupted run.
The drop's pressure stays at the Poisson solver's tolerance, far too small to move a row
across the box edge: the nearest row comes within 4e-4 m of it at its step, and the
positions agree with free fall to rounding, so exact counts are the right test.
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np

from mpi_check import ROOT, argument_parser  # noqa: E402  (puts jobs/post on the path)
from mpsflume_read import read_csv, read_snapshot, snapshot_files  # noqa: E402

ap = argument_parser(__doc__)
args = ap.parse_args()

D0, R, G, DT, T_END = 0.02, 0.1, 9.81, 1e-3, 0.30
COMMON = ["-options_file_yaml", os.path.join(ROOT, "input", "drop.yaml"), "-d0", str(D0), "-drop_radius", str(R),
          "-drop_strain_rate", "0", "-gravity", str(G), "-dt_max", str(DT), "-end_time", str(T_END),
          "-escaped_particles", "remove", "-output_interval", "0.08", "-log_interval", "1000"]

# The lattice of the drop (nodes (i d0, j d0) within R) and, per step, the rows that crossed.
m = int(round(R / D0))
rows = {j: sum(1 for i in range(-m, m + 1) if i * i + j * j <= m * m) for j in range(-m, m + 1)}
n_drop = sum(rows.values())
steps = int(round(T_END / DT))
expected = np.zeros(steps + 1, dtype=int)
for j, count in rows.items():
    for n in range(1, steps + 1):
        if j * D0 - G * DT * DT * n * (n + 1) / 2 < -4 * R:
            expected[n] += count
            break

failures = []


def check(ok, message):
    print(("PASS " if ok else "FAIL ") + message, flush=True)
    if not ok:
        failures.append(message)


def run(out, n, extra=()):
    if os.path.isdir(out) and "-restart" not in extra:
        shutil.rmtree(out)
    cmd = [args.mpiexec, "-n", str(n), args.exe] + COMMON + ["-output_dir", out] + list(extra)
    print(" ".join(cmd), flush=True)
    if subprocess.run(cmd).returncode != 0:
        sys.exit("run failed: " + " ".join(cmd))
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def log_rows(out):
    with open(os.path.join(out, "step_log.csv")) as f:
        return [",".join(line.rstrip("\n").split(",")[:6] + line.rstrip("\n").split(",")[7:]) for line in f]


firsts = {}
for n in (1, 2, 3):
    out = os.path.join(args.workdir, "escaped_np%d" % n)
    s = run(out, n)
    log = read_csv(os.path.join(out, "step_log.csv"))
    esc = np.asarray(log["escaped"], dtype=int)
    step = np.asarray(log["step"], dtype=int)
    got = np.zeros(steps + 1, dtype=int)
    got[step] = esc
    check(np.array_equal(got, expected), "%d rank(s): escaped per step equals the free fall's rows crossing "
          "(%d removals over steps %s)" % (n, expected.sum(), list(np.nonzero(expected)[0])))
    particles = np.asarray(log["particles"], dtype=int)
    check(np.array_equal(particles + np.cumsum(esc), np.full(len(esc), n_drop)),
          "%d rank(s): particles + removed so far == %d at every step" % (n, n_drop))
    e = s["escaped_particles"]
    check(e["removed"] == expected.sum() and e["policy"] == "remove", "%d rank(s): summary removed %d of %d (expected %d)"
          % (n, e["removed"], n_drop, expected.sum()))
    final = read_snapshot(snapshot_files(out)[-1])
    check(len(final["id"]) + e["removed"] == n_drop and len(np.unique(final["id"])) == len(final["id"]),
          "%d rank(s): final snapshot holds %d particles, each once" % (n, len(final["id"])))
    firsts[n] = [(f["id"], f["time"]) for f in e["first"]]
check(len(firsts[1]) == 5 and firsts[1] == firsts[2] == firsts[3],
      "the first five removals (id, time) agree on 1, 2 and 3 ranks: %s" % firsts[1])

# Restart after the first rows went (step 255 is the second removal step; 0.26 s is step 260).
ref = os.path.join(args.workdir, "escaped_np2")
out = os.path.join(args.workdir, "escaped_restart")
run(out, 2, ["-checkpoint_interval", "0.26"])
ckpt = sorted(f for f in os.listdir(out) if f.startswith("checkpoint_"))
check(len(ckpt) > 0, "checkpoints written: %s" % ckpt)
cont = os.path.join(args.workdir, "escaped_continued")
if os.path.isdir(cont):
    shutil.rmtree(cont)
shutil.copytree(out, cont)
for name in os.listdir(cont):
    if name.startswith("checkpoint_") and name != ckpt[0]:
        os.remove(os.path.join(cont, name))
s = run(cont, 2, ["-restart", os.path.join(cont, ckpt[0])])
with open(os.path.join(ref, "summary.json")) as f:
    s_ref = json.load(f)
check(s["escaped_particles"] == s_ref["escaped_particles"] and s["restarts"] == 1,
      "restarted run's escaped record equals the uninterrupted run's: %d removed" % s["escaped_particles"]["removed"])
check(log_rows(cont) == log_rows(ref), "restarted run's step_log.csv (without wall time) equals the uninterrupted run's")
a = read_snapshot(snapshot_files(ref)[-1])
b = read_snapshot(snapshot_files(cont)[-1])
same = np.array_equal(a["id"], b["id"]) and np.array_equal(a["position"], b["position"])
check(same and a["step"] == b["step"] and len(b["id"]) > 0, "final snapshot (step %d): the same %d particles, "
      "bitwise the same positions" % (b["step"], len(b["id"])))
sys.exit(1 if failures else 0)
