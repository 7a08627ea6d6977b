#!/usr/bin/env python3
"""Strong scaling: one case at a fixed size on 1, 2, ... ranks.

  python3 jobs/scaling/strong.py                                   # dam break, d0 = 2.5 mm, 1 and 2 ranks
  python3 jobs/scaling/strong.py --ranks 1,2,4,8,16 --d0 0.00125 --steps 200 --repeat 5
  python3 jobs/scaling/strong.py --case input/slope_permeable.yaml --d0 0.005 --ranks 1,4,16

For every rank count the case runs --repeat times (the median is reported) for --warmup +
--steps steps with particle output off (-output_interval 0, so no I/O is timed). The warm-up
steps are discarded: the time per step comes from step_log.csv's cumulative wall time over the
timed steps, and each -log_view phase (NeighborSearch, Ghosts, Migrate, PPEAssemble, PPESetup,
PPESolve, ...) from the difference between that run and a --warmup-step run. Printed and
written as CSV (--csv): ranks, particles, particles per rank, ms per step (median, min, max),
ms per step of each phase, mean Poisson iterations, speedup t1/tN, efficiency speedup/N and,
with the STREAM-triad ceiling (N concurrent copies of stream_triad.c, built with cc -O3),
the bandwidth ratio BW(N)/BW(1) and the speedup as a fraction of it: a memory-bound code cannot
scale past the bandwidth its ranks share. A plot (--plot) shows speedup against ranks with the
ideal line and the bandwidth ceiling, and the phase split.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scaling_common as sc  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    sc.add_common_args(ap)
    ap.add_argument("--d0", type=float, default=0.0025, help="particle spacing [m] (default: %(default)s)")
    args = ap.parse_args(argv)
    args.workdir = os.path.abspath(args.workdir or "/tmp/mpsflume_strong")
    os.makedirs(args.workdir, exist_ok=True)
    ranks = [int(r) for r in args.ranks.split(",")]
    print("strong scaling: %s, d0 = %g m, ranks %s, %d+%d steps, median of %d; %s" % (
        os.path.basename(args.case), args.d0, ranks, args.warmup, args.steps, args.repeat, sc.machine_note()), flush=True)
    ceiling = sc.stream_ceiling(args, ranks) if args.stream != "off" else {}
    rows = []
    for n in ranks:
        rows.append(sc.timing_row(sc.measure(args, n, ["-d0", repr(args.d0)], "strong"), n))
    t1 = next((r["step_ms"] for r in rows if r["ranks"] == 1), None)
    base_n = rows[0]["ranks"]
    for r in rows:
        ref = t1 if t1 is not None else rows[0]["step_ms"] * base_n
        r["speedup"] = ref / r["step_ms"]
        r["efficiency"] = r["speedup"] / r["ranks"]
        if r["ranks"] in ceiling:
            r["bw_ratio"] = ceiling[r["ranks"]][1]
            r["of_bw_ceiling"] = r["speedup"] / r["bw_ratio"]
        else:
            r["bw_ratio"] = r["of_bw_ceiling"] = float("nan")
    columns = (["ranks", "particles", "particles_per_rank", "step_ms", "step_min_ms", "step_max_ms", "ppe_its"] +
               [ev + "_ms" for ev in sc.EVENTS] + ["speedup", "efficiency", "bw_ratio", "of_bw_ceiling"])
    csv_path = args.csv or os.path.join(args.workdir, "strong.csv")
    sc.write_table(rows, columns, csv_path)
    short = ["ranks", "particles", "particles_per_rank", "step_ms", "NeighborSearch_ms", "Ghosts_ms", "Migrate_ms",
             "PPEAssemble_ms", "PPESetup_ms", "PPESolve_ms", "ppe_its", "speedup", "efficiency", "bw_ratio",
             "of_bw_ceiling"]
    print()
    sc.print_table(rows, short, sc.fmt_value)
    print("\nCSV (all phases): %s" % csv_path)
    plot(rows, args.plot or os.path.join(args.workdir, "strong.png"), "strong scaling: %s, d0 = %g m" % (
        os.path.basename(args.case), args.d0), strong=True)
    return 0


def plot(rows, path, title, strong):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    ranks = np.array([r["ranks"] for r in rows])
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.6))
    if strong:
        a1.plot(ranks, [r["speedup"] for r in rows], "o-", label="speedup")
        a1.plot(ranks, ranks / ranks[0] * rows[0]["speedup"], "k:", label="ideal")
        a1.set_ylabel("speedup t1 / tN")
    else:
        a1.plot(ranks, [r["efficiency"] for r in rows], "o-", label="weak efficiency t1 / tN")
        a1.axhline(1.0, color="k", ls=":", label="ideal")
        a1.set_ylabel("efficiency")
    bw = [r["bw_ratio"] if strong else r["bw_per_rank"] for r in rows]
    if any(np.isfinite(bw)):
        a1.plot(ranks, bw, "s--", color="tab:red",
                label="STREAM ceiling BW(N)/BW(1)" if strong else "STREAM BW(N)/(N BW(1))")
    a1.set_xlabel("ranks")
    a1.legend(fontsize=7)
    a1.grid(alpha=0.3)
    bottom = np.zeros(len(rows))
    for ev in sc.EVENTS:
        vals = np.array([r[ev + "_ms"] for r in rows])
        if vals.max() <= 0:
            continue
        a2.bar([str(n) for n in ranks], vals, bottom=bottom, label=ev)
        bottom += vals
    rest = np.array([r["step_ms"] for r in rows]) - bottom
    a2.bar([str(n) for n in ranks], np.maximum(rest, 0), bottom=bottom, color="#cccccc", label="rest")
    a2.set_xlabel("ranks")
    a2.set_ylabel("ms per step")
    a2.legend(fontsize=6, ncol=2)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("plot: %s" % path)


if __name__ == "__main__":
    sys.exit(main())
