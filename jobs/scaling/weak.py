#!/usr/bin/env python3
"""Weak scaling: the same number of particles per rank on 1, 2, ... ranks.

  python3 jobs/scaling/weak.py                                  # dam break, d0 = 5 mm on 1 rank, 1 and 2 ranks
  python3 jobs/scaling/weak.py --ranks 1,4,16,64 --d0 0.0025 --steps 200 --repeat 5

The 2D case keeps its geometry and refines the spacing with the rank count, d0(N) = d0 /
sqrt(N), so the fluid particles (about area / d0^2) per rank stay nearly constant (wall and
dummy particles grow only as 1 / d0, so the total per rank falls a little: it is printed).
The time step falls with d0 (dt <= courant d0 / |u|), which does not matter here: the cost is
per step. Timing as in strong.py (median of --repeat, warm-up discarded, output off, phases
from -log_view); the weak efficiency is t(1) / t(N) per step, and with the STREAM ceiling the
column `bw_per_rank` gives BW(N) / (N BW(1)): the share of a lone rank's bandwidth that each of
N ranks gets, which bounds the weak efficiency of a memory-bound code.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scaling_common as sc  # noqa: E402
import strong  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    sc.add_common_args(ap)
    ap.add_argument("--d0", type=float, default=0.005, help="particle spacing on 1 rank [m] (default: %(default)s)")
    args = ap.parse_args(argv)
    args.workdir = os.path.abspath(args.workdir or "/tmp/mpsflume_weak")
    os.makedirs(args.workdir, exist_ok=True)
    ranks = [int(r) for r in args.ranks.split(",")]
    print("weak scaling: %s, d0 = %g m / sqrt(N), ranks %s, %d+%d steps, median of %d; %s" % (
        os.path.basename(args.case), args.d0, ranks, args.warmup, args.steps, args.repeat, sc.machine_note()), flush=True)
    ceiling = sc.stream_ceiling(args, ranks) if args.stream != "off" else {}
    rows = []
    for n in ranks:
        d0 = args.d0 / math.sqrt(n)
        row = sc.timing_row(sc.measure(args, n, ["-d0", "%.6g" % d0], "weak"), n)
        row["d0"] = d0
        rows.append(row)
    t1 = rows[0]["step_ms"]
    for r in rows:
        r["efficiency"] = t1 / r["step_ms"]
        r["speedup"] = r["efficiency"] * r["ranks"] / rows[0]["ranks"]
        if r["ranks"] in ceiling:
            r["bw_ratio"] = ceiling[r["ranks"]][1]
            r["bw_per_rank"] = r["bw_ratio"] / r["ranks"]
        else:
            r["bw_ratio"] = r["bw_per_rank"] = float("nan")
    columns = (["ranks", "d0", "particles", "particles_per_rank", "fluid_per_rank", "step_ms", "step_min_ms",
                "step_max_ms", "ppe_its"] + [ev + "_ms" for ev in sc.EVENTS] +
               ["efficiency", "bw_ratio", "bw_per_rank"])
    csv_path = args.csv or os.path.join(args.workdir, "weak.csv")
    sc.write_table(rows, columns, csv_path)
    short = ["ranks", "d0", "particles_per_rank", "step_ms", "NeighborSearch_ms", "Ghosts_ms", "Migrate_ms",
             "PPEAssemble_ms", "PPESetup_ms", "PPESolve_ms", "ppe_its", "efficiency", "bw_per_rank"]
    print()
    sc.print_table(rows, short, sc.fmt_value)
    print("\nCSV (all phases): %s" % csv_path)
    strong.plot(rows, args.plot or os.path.join(args.workdir, "weak.png"), "weak scaling: %s, d0 = %g m / sqrt(N)" % (
        os.path.basename(args.case), args.d0), strong=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
