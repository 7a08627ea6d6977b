#!/usr/bin/env python3
"""Pressure on the downstream wall of the dam break, step by step, for each scheme.

The dam break of input/dam_break.yaml (column 0.1 m x 0.2 m, tank 0.4 m, d0 = 2.5 mm, raised
to --tank-height so that the run-up along the wall stays inside) runs to --end with pressure
probes sampled at every step (`-probe_interval` below any dt) at three heights on the
downstream wall: x = W - d0 (one spacing in front of the wall's face, so that the probe's
re_density disc holds the fluid next to the wall), y = 7.5, 15 and 30 mm. Each scheme of
--schemes (`-mps_scheme` presets) gets its own run.

Printed per scheme and probe: the first time the probe reads a pressure (the surge's
arrival), the impact peak (largest pressure), the plateau (the mean over --plateau, the
time after the impact when the water stands against the wall) and the step-to-step swing
over the same window: the RMS of the differences between successive samples, and that over
the plateau. A figure (--png) shows the three probes of each scheme against time.

  python3 jobs/bench/dam_break_wall_pressure.py                          # paper and enhanced
  python3 jobs/bench/dam_break_wall_pressure.py --analyse-only           # re-read the runs
  python3 jobs/bench/dam_break_wall_pressure.py --np 2 -- -ppe_preset petsc

Arguments after `--` go to mpsflume (every run).
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))

WIDTH = 0.4  # the tank of input/dam_break.yaml (m)
HEIGHTS = (0.0075, 0.015, 0.03)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--workdir", default="/tmp/mpsflume_wall_pressure")
    ap.add_argument("--schemes", default="paper,enhanced")
    ap.add_argument("--d0", type=float, default=0.0025)
    ap.add_argument("--end", type=float, default=0.6, help="end time [s]")
    ap.add_argument("--tank-height", type=float, default=0.6, help="[m]")
    ap.add_argument("--plateau", default="0.30,0.45", help="window t0,t1 of the plateau [s]")
    ap.add_argument("--png", default="", help="figure (default: WORKDIR/wall_pressure.png)")
    ap.add_argument("--analyse-only", action="store_true")
    ap.add_argument("extra", nargs="*", help="mpsflume options (after --)")
    args = ap.parse_args()
    t0, t1 = (float(v) for v in args.plateau.split(","))
    x = WIDTH - args.d0
    probes = ",".join("%g,%g" % (x, y) for y in HEIGHTS)
    series = {}
    for scheme in [s for s in args.schemes.split(",") if s]:
        out = os.path.join(args.workdir, scheme)
        if not args.analyse_only:
            os.makedirs(args.workdir, exist_ok=True)
            cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml",
                   os.path.join(REPO, "input", "dam_break.yaml"), "-mps_scheme", scheme, "-d0", str(args.d0),
                   "-tank_height", str(args.tank_height), "-end_time", str(args.end), "-output_interval", "0",
                   "-pressure_probe", probes, "-probe_interval", "1e-6", "-output_dir", out,
                   "-output_overwrite"] + args.extra
            print(" ".join(cmd), flush=True)
            with open(os.path.join(args.workdir, scheme + ".log"), "w") as f:
                if subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT) != 0:
                    sys.exit("mpsflume failed for %s (log %s.log)" % (scheme, os.path.join(args.workdir, scheme)))
        d = np.genfromtxt(os.path.join(out, "pressure_probes.csv"), delimiter=",", names=True)
        series[scheme] = d
    print("\n| scheme | probe y (mm) | arrival (s) | peak (Pa) | plateau %.2f-%.2f s (Pa) | step-to-step swing RMS (Pa) "
          "| swing / plateau |" % (t0, t1))
    print("|---|---|---|---|---|---|---|")
    for scheme, d in series.items():
        t = d["time"]
        for k, y in enumerate(HEIGHTS):
            p = d[d.dtype.names[1 + k]]
            wet = np.isfinite(p) & (p > 0)
            arrival = float(t[wet][0]) if wet.any() else float("nan")
            win = (t >= t0) & (t <= t1) & np.isfinite(p)
            plateau = float(np.mean(p[win])) if win.any() else float("nan")
            swing = float(np.sqrt(np.mean(np.diff(p[win]) ** 2))) if win.sum() > 2 else float("nan")
            peak = float(np.nanmax(p)) if np.isfinite(p).any() else float("nan")
            print("| %s | %.1f | %.4f | %.0f | %.0f | %.0f | %.2f |" % (scheme, 1e3 * y, arrival, peak, plateau, swing,
                                                                    swing / plateau if plateau else math.nan))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(HEIGHTS), 1, figsize=(8, 2.6 * len(HEIGHTS)), sharex=True)
    for k, y in enumerate(HEIGHTS):
        for scheme, d in series.items():
            axes[k].plot(d["time"], d[d.dtype.names[1 + k]] / 1e3, lw=0.6, label=scheme)
        axes[k].axvspan(t0, t1, color="0.9", zorder=0)
        axes[k].set_ylabel("p at y = %.1f mm (kPa)" % (1e3 * y))
        axes[k].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title("Dam break, downstream wall, every step (d0 = %g m)" % args.d0)
    fig.tight_layout()
    png = args.png or os.path.join(args.workdir, "wall_pressure.png")
    fig.savefig(png, dpi=120)
    print("figure:", png)


if __name__ == "__main__":
    main()
