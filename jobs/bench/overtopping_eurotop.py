#!/usr/bin/env python3
"""Overtopping of the paper's impermeable 1/10 slope (input/slope_overtopping.yaml) against the
EurOtop (2018) mean-value formula for smooth slopes, at two crest heights (benchmark, not CI).

  /usr/bin/python3 jobs/bench/overtopping_eurotop.py --exe build/mpsflume --workdir /tmp/ot
      [--d0 0.01] [--rc 0.03,0.05] [--np 1] [--end-time 6] [--analyse-only]

Each crest height is one run (nice -n 10); q is summary.json's mean_discharge (volume over the
crest's landward edge divided by the time from the first overtopping to the end). The formula,
with every gamma 1 (smooth, impermeable, normal incidence):
  q / sqrt(g Hm0^3) = 0.023 / sqrt(tan a) * xi * exp(-(2.7 Rc / (xi Hm0))^1.3),
  at most 0.09 exp(-(1.5 Rc / Hm0)^1.3),
  xi = tan a / sqrt(Hm0 / L), L = g T^2 / (2 pi).
EurOtop is for irregular waves; these are regular cnoidal waves: H (the local height at the
wavemaker depth that summary.json gives) stands for Hm0 and T for T_{m-1,0}.
"""
import argparse
import json
import math
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
G = 9.81


def eurotop_q(H, T, Rc, tan_a):
    L = G * T * T / (2 * math.pi)
    xi = tan_a / math.sqrt(H / L)
    q_breaking = 0.023 / math.sqrt(tan_a) * xi * math.exp(-(2.7 * Rc / (xi * H)) ** 1.3)
    q_max = 0.09 * math.exp(-(1.5 * Rc / H) ** 1.3)
    return math.sqrt(G * H ** 3) * min(q_breaking, q_max), xi


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpsflume"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--d0", type=float, default=0.01)
    ap.add_argument("--rc", default="0.03,0.05", help="crest heights above still water (m)")
    ap.add_argument("--end-time", type=float, default=6.0)
    ap.add_argument("--analyse-only", action="store_true")
    args = ap.parse_args()
    rows = []
    for rc in [float(v) for v in args.rc.split(",")]:
        out = os.path.join(args.workdir, "rc_%g" % rc)
        if not args.analyse_only:
            cmd = ["nice", "-n", "10", args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml",
                   os.path.join(ROOT, "input", "slope_overtopping.yaml"), "-d0", str(args.d0), "-flume_crest_height",
                   str(rc), "-end_time", str(args.end_time), "-output_interval", "0", "-output_dir", out,
                   "-output_overwrite", "-log_interval", "1000"]
            print(" ".join(cmd), flush=True)
            if subprocess.run(cmd).returncode != 0:
                sys.exit("run failed: Rc = %g m" % rc)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        o = s["overtopping"]
        H, T, tan_a = s["wave"]["height_local"], s["wave"]["period"], s["flume"]["slope"]
        q_formula, xi = eurotop_q(H, T, o["crest_height"], tan_a)
        rows.append((o["crest_height"], o["mean_discharge"], q_formula, xi, o["window"], o["volume_per_width"]))
    print("Rc (m) | q simulated (m^3/s/m) | q EurOtop (m^3/s/m) | ratio | xi | window (s) | volume (m^3/m)")
    for rc, q, qf, xi, window, v in rows:
        print("%.3f | %.4g | %.4g | %.2f | %.2f | %s | %.4g" % (rc, q, qf, q / qf if qf > 0 else float("nan"), xi,
                                                                 window, v))


if __name__ == "__main__":
    main()
