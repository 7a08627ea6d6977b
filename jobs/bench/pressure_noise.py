#!/usr/bin/env python3
"""Step-to-step pressure noise of the tank at rest, for the scheme options given.

The tank at rest (input/hydrostatic.yaml with -d0 0.01 -water_depth 0.3
-tank_width 0.3, 1 rank) runs to --settle (1.68 s, about 10 sqrt(h/g)) without output and
writes a checkpoint there; a restart from it writes a snapshot at every step for --window
seconds more (0.02 s: 20 steps of 1 ms). From each snapshot it prints the bottom-wall
pressure over rho g h (the mean over the bottom wall row away from the corners, as
tests/validation/hydrostatic_check.py reads it), the share of fluid particles with
p <= 0 (all of them, the free-surface row at p = 0 included, and the interior ones: fluid
not flagged free surface), the L2 error of the interior fluid's pressure against
rho g (h - y) over rho g h, and the fastest fluid particle over sqrt(g h); then their mean,
standard deviation, range, and Markdown table rows. --np runs both runs on that many ranks.

Every argument this script does not know is passed to mpsflume (both runs), so

  python3 jobs/bench/pressure_noise.py                              # the defaults
  python3 jobs/bench/pressure_noise.py -ppe_source hs_ecs -laplacian hl
  python3 jobs/bench/pressure_noise.py --window 0.1 -ppe_source hs   # 100 steps

compare schemes on the same tank. The exit status is non-zero if a run fails.
"""
import argparse
import glob
import math
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "jobs", "post"))
from mpsflume_read import read_snapshot, snapshot_files  # noqa: E402
from tank_at_rest import G, step_metrics  # noqa: E402


def run(cmd, log):
    with open(log, "w") as f:
        done = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        with open(log) as f:
            sys.stderr.write(f.read()[-3000:])
        sys.exit("mpsflume failed (%d): %s" % (done.returncode, " ".join(cmd)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"))
    ap.add_argument("--workdir", default="/tmp/mpsflume_pressure_noise")
    ap.add_argument("--d0", type=float, default=0.01, help="particle spacing [m]")
    ap.add_argument("--depth", type=float, default=0.3, help="water depth h [m]")
    ap.add_argument("--width", type=float, default=0.3, help="tank width [m]")
    ap.add_argument("--settle", type=float, default=1.68, help="time of the checkpoint the window starts from [s]")
    ap.add_argument("--window", type=float, default=0.02, help="time with a snapshot at every step [s]")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of both runs")
    ap.add_argument("--mpiexec", default="mpiexec")
    args, extra = ap.parse_known_args()
    case = ["-options_file_yaml", os.path.join(REPO, "input", "hydrostatic.yaml"), "-d0", str(args.d0),
            "-water_depth", str(args.depth), "-tank_width", str(args.width)] + extra
    settle_dir = os.path.join(args.workdir, "settle")
    window_dir = os.path.join(args.workdir, "window")
    for d in (settle_dir, window_dir):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(args.workdir, exist_ok=True)
    launch = [args.mpiexec, "-n", str(args.np), args.exe] if args.np > 1 else [args.exe]
    run(launch + case + ["-output_dir", settle_dir, "-end_time", str(args.settle), "-output_interval", "0",
                             "-checkpoint_interval", str(args.settle)], os.path.join(args.workdir, "settle.log"))
    checkpoints = sorted(glob.glob(os.path.join(settle_dir, "checkpoint_*.h5")))
    if not checkpoints:
        sys.exit("no checkpoint in %s" % settle_dir)
    # An interval far below the time step writes every step.
    run(launch + case + ["-output_dir", window_dir, "-restart", checkpoints[-1],
                             "-end_time", str(args.settle + args.window), "-output_interval", "1e-6"],
        os.path.join(args.workdir, "window.log"))

    h, d0, w = args.depth, args.d0, args.width
    rows = []
    for path in snapshot_files(window_dir):
        s = read_snapshot(path)
        if s["time"] <= args.settle + 1e-9:
            continue
        m = step_metrics(s, d0, h, w)
        rows.append((s["step"], s["time"], m["bottom"], m["neg_all"], m["neg_interior"], m["l2_interior"],
                     m["umax"] / math.sqrt(G * h)))
    if not rows:
        sys.exit("no snapshot in the window")
    options = " ".join(extra) if extra else "(defaults)"
    print("tank at rest, d0 = %g m, h = %g m, width %g m, %d rank(s); options: %s" % (d0, h, w, args.np, options))
    print("%6s %9s %14s %12s %15s %10s %12s" % ("step", "t [s]", "p_bottom/rgh", "share p<=0", "interior p<=0",
                                              "L2/rgh", "umax/sqrtgh"))
    for r in rows:
        print("%6d %9.4f %14.3f %12.3f %15.4f %10.4f %12.4f" % r)
    a = np.array([r[2:] for r in rows])
    pb, neg, ineg, l2, um = a.T
    print("%d steps: bottom pressure / rho g h mean %.3f, std %.3f, min %.3f, max %.3f; "
          "share of fluid with p <= 0 mean %.3f, min %.3f, max %.3f"
          % (len(rows), pb.mean(), pb.std(), pb.min(), pb.max(), neg.mean(), neg.min(), neg.max()))
    print("interior fluid at p <= 0: mean %.4f, max %.4f; interior L2 error / rho g h: mean %.4f, max %.4f; "
          "fastest fluid particle / sqrt(g h): max %.4f; snapshots with the bottom pressure within 3 %%: %d of %d"
          % (ineg.mean(), ineg.max(), l2.mean(), l2.max(), um.max(), int(np.sum(np.abs(pb - 1) <= 0.03)), len(pb)))
    print("| `%s` | %.3f | %.3f | %.2f to %.2f | %.3f | %.2f to %.2f |"
          % (options, pb.mean(), pb.std(), pb.min(), pb.max(), neg.mean(), neg.min(), neg.max()))
    print("| `%s` | %d rank(s) | %.3f | %.3f | %.2f to %.2f | %d of %d | %.4f | %.4f | %.3f |"
          % (options, args.np, pb.mean(), pb.std(), pb.min(), pb.max(), int(np.sum(np.abs(pb - 1) <= 0.03)),
             len(pb), l2.max(), ineg.max(), um.max()))

if __name__ == "__main__":
    main()
