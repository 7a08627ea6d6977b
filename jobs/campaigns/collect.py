#!/usr/bin/env python3
"""Gather the summary.json of every point of a sweep into one CSV, and plot a result against
each swept parameter.

  python3 jobs/campaigns/collect.py output/campaigns/example_dam_break            # CSV + PNG in the campaign folder
  python3 jobs/campaigns/collect.py DIR --metric max_runup_elevation --out runup.png --csv runup.csv

One row per point (in cases.txt order): the point's name, its swept and fixed values, and from
its output/summary.json: status, steps, simulated_time, wall_time, ranks, particles_total,
particles_fluid, ppe_iterations_mean/max, max_runup_elevation/time/shoreline_x (flume cases),
and, from the last step_NNNNNN.h5 if there is one, front_x (the largest x of a fluid particle:
the dam-break surge front) and top_y (the highest fluid particle). A point without a
summary.json gets status "missing". Where jobs/post/wave_stats.py has been run on a point's
output, its results follow as extra columns, after all of the above: hm0_gN, tp_gN, h_third_gN,
h_max_gN, t_mean_gN for each gauge N of wave_stats.csv, and r2_percent, r_max, n_runup,
overtopping_q from runup_stats.csv (a campaign without these files gets none of them).

The plot has one panel per swept key: the metric (--metric; default max_runup_elevation where
the points have it, else front_x, else wall_time) against that key's values, one line per
combination of the other swept keys.
"""
import argparse
import csv
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FIELDS = ["status", "steps", "simulated_time", "wall_time", "ranks", "particles_total", "particles_fluid",
          "ppe_iterations_mean", "ppe_iterations_max", "max_runup_elevation", "max_runup_time",
          "max_runup_shoreline_x", "front_x", "top_y"]


WAVE_STAT_KEYS = ["hm0", "tp", "h_third", "h_max", "t_mean"]
RUNUP_STAT_KEYS = ["r2_percent", "r_max", "n_runup", "overtopping_q"]


def stats_row(case):
    """Columns from wave_stats.csv / runup_stats.csv of the point's output, in file order."""
    row = {}
    path = os.path.join(case, "output", "wave_stats.csv")
    if os.path.isfile(path):
        with open(path) as f:
            for g in csv.DictReader(f):
                row.update({"%s_g%s" % (k, g["gauge"]): g.get(k, "") for k in WAVE_STAT_KEYS})
    path = os.path.join(case, "output", "runup_stats.csv")
    if os.path.isfile(path):
        with open(path) as f:
            for r in csv.DictReader(f):
                row.update({k: r.get(k, "") for k in RUNUP_STAT_KEYS})
    return row


def summary_row(case):
    row = {k: "" for k in FIELDS}
    path = os.path.join(case, "output", "summary.json")
    if not os.path.isfile(path):
        row["status"] = "missing"
        return row
    with open(path) as f:
        s = json.load(f)
    row["status"] = s.get("status", "completed")
    for k in ("steps", "simulated_time", "wall_time", "ranks"):
        row[k] = s.get(k, "")
    row["particles_total"] = s.get("particles", {}).get("total", "")
    row["particles_fluid"] = s.get("particles", {}).get("fluid", "")
    row["ppe_iterations_mean"] = s.get("ppe_iterations", {}).get("mean", "")
    row["ppe_iterations_max"] = s.get("ppe_iterations", {}).get("max", "")
    runup = s.get("max_runup", {})
    row["max_runup_elevation"] = runup.get("elevation", "")
    row["max_runup_time"] = runup.get("time", "")
    row["max_runup_shoreline_x"] = runup.get("shoreline_x", "")
    steps = sorted(glob.glob(os.path.join(case, "output", "step_*.h5")))
    if steps:
        import h5py
        with h5py.File(steps[-1], "r") as h:
            kind = h["particles"]["kind"][()]
            pos = h["particles"]["position"][()]
        fluid = pos[kind == 0]
        if len(fluid):
            row["front_x"] = float(fluid[:, 0].max())
            row["top_y"] = float(fluid[:, 1].max())
    return row


def as_float(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return np.nan


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("campaign", help="campaign folder written by sweep.py")
    ap.add_argument("--csv", default=None, help="CSV file (default: <campaign>/results.csv)")
    ap.add_argument("--out", default=None, help="plot file (default: <campaign>/results.png)")
    ap.add_argument("--metric", default=None, help="column to plot (default: see above)")
    args = ap.parse_args(argv)
    camp = os.path.abspath(args.campaign)
    with open(os.path.join(camp, "campaign.json")) as f:
        meta = json.load(f)
    with open(os.path.join(camp, "cases.txt")) as f:
        names = [line.strip() for line in f if line.strip()]
    vary_keys = list(meta.get("vary", {}).keys())
    set_keys = list(meta.get("set", {}).keys())
    rows = []
    stat_columns = []
    for name in names:
        case = os.path.join(camp, name)
        with open(os.path.join(case, "point.json")) as f:
            point = json.load(f)
        row = {"case": name}
        row.update({k: point["vary"].get(k, "") for k in vary_keys})
        row.update({k: point["set"].get(k, "") for k in set_keys if k not in vary_keys})
        row.update(summary_row(case))
        extra = stats_row(case)
        row.update(extra)
        rows.append(row)
        stat_columns = stat_columns + [k for k in extra if k not in stat_columns]
    columns = ["case"] + vary_keys + [k for k in set_keys if k not in vary_keys] + FIELDS + stat_columns
    csv_path = args.csv or os.path.join(camp, "results.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        w.writerows(rows)
    metric = args.metric
    if metric is None:
        for m in ("max_runup_elevation", "front_x", "wall_time"):
            if any(np.isfinite(as_float(r[m])) for r in rows):
                metric = m
                break
        else:
            metric = "wall_time"
    if metric not in columns:
        sys.exit("--metric %s: not a column (%s)" % (metric, ", ".join(columns)))
    # Terminal table: case, swept values, status, metric.
    print("%-48s %-10s %s" % ("case", "status", metric))
    for r in rows:
        print("%-48s %-10s %s" % (r["case"], r["status"], r[metric]))
    print("CSV: %s" % csv_path)
    if not vary_keys:
        return 0
    fig, axes = plt.subplots(1, len(vary_keys), figsize=(4.2 * len(vary_keys), 3.4), squeeze=False)
    for ax, key in zip(axes[0], vary_keys):
        others = [k for k in vary_keys if k != key]
        groups = {}
        for r in rows:
            groups.setdefault(tuple(r[k] for k in others), []).append(r)
        for label, members in sorted(groups.items()):
            xs = np.array([as_float(m[key]) for m in members])
            ys = np.array([as_float(m[metric]) for m in members])
            order = np.argsort(xs)
            ax.plot(xs[order], ys[order], "o-", label=", ".join("%s=%s" % kv for kv in zip(others, label)) or None)
        ax.set_xlabel(key)
        ax.set_ylabel(metric)
        ax.grid(alpha=0.3)
        if others:
            ax.legend(fontsize=7)
    fig.suptitle(os.path.basename(camp), fontsize=9)
    fig.tight_layout()
    out = args.out or os.path.join(camp, "results.png")
    fig.savefig(out, dpi=110)
    print("plot: %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
