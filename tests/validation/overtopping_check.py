"""Overtopping: a crest low enough to be overtopped (input/slope_overtopping.yaml made short and
coarse: d0 = 2 cm, a 3/10 slope from x = 0.6 m, crest one row (2 cm) above still water, to
t = 2.6 s, when the first wave has gone over) and the bookkeeping of the water that crossed it.

Conservation, exactly (particles are whole; each stands for d0^2 per metre width):
- overtopping volume in summary.json == d0^2 x (fluid particles at the start - at the end)
  == d0^2 x the removed total (> 0), and every logged removal lies at or past the crest's
  landward edge (the only way out of this case);
- the last row of overtopping.csv holds that volume, its volumes never decrease, and its
  discharge column integrated over its intervals gives it back (to rounding of the 9-digit
  columns: 1e-6 relative);
- mean_discharge == volume / (end - first overtopping), the window summary.json gives;
- the runup never exceeds the crest (runup.csv).
"""
import json
import os

import numpy as np

import run_case
from mpsflume_read import read_csv, read_snapshot, snapshot_files

args = run_case.parse_args(__doc__)
D0, T_END = 0.02, 2.6
out = run_case.run(args, "slope_overtopping.yaml",
                   ["-d0", D0, "-flume_crest_height", 0.02, "-flume_slope", 0.3, "-flume_flat_length", 0.6,
                    "-end_time", T_END, "-output_interval", 100, "-gauge_x", 0.25, "-log_interval", 1000],
                   "overtopping")
crit = run_case.Criteria(args)
with open(os.path.join(out, "summary.json")) as f:
    s = json.load(f)
o, e = s["overtopping"], s["escaped_particles"]
snaps = snapshot_files(out)
start, end = read_snapshot(snaps[0]), read_snapshot(snaps[-1])
lost = int((start["kind"] == 0).sum() - (end["kind"] == 0).sum())
crit.require(s["status"] == "completed", "the run completed to t = %.3f s" % s["simulated_time"])
crit.bounded("particles over the crest", o["particles"], 1, None)
crit.require(o["particles"] == e["removed"] == lost, "over the crest %d == removed %d == fluid lost %d"
             % (o["particles"], e["removed"], lost))
crit.require(o["volume_per_width"] == D0 * D0 * lost, "volume %.6g m^3/m == d0^2 x %d" % (o["volume_per_width"], lost))
crit.require(all(r["x"] >= o["crest_x_landward"] for r in e["first"]),
             "the first removals lie past the landward edge x = %.4f m" % o["crest_x_landward"])
series = read_csv(os.path.join(out, "overtopping.csv"))
t, v, q = series["time"], series["volume_per_width"], series["discharge"]
crit.require(abs(v[-1] - o["volume_per_width"]) <= 1e-9 * o["volume_per_width"] and np.all(np.diff(v) >= 0),
             "overtopping.csv ends at the summary's volume and never decreases")
integral = float(np.sum(q[1:] * np.diff(t)) + q[0] * t[0])
crit.require(abs(integral - v[-1]) <= 1e-6 * v[-1], "discharge integrated %.6g == volume %.6g" % (integral, v[-1]))
t0, t1 = o["window"]
crit.require(abs(o["mean_discharge"] - o["volume_per_width"] / (t1 - t0)) <= 1e-12 * o["mean_discharge"]
             and abs(t1 - T_END) < 1e-9, "mean discharge %.4g m^3/s/m over [%.3f, %.3f] s" % (o["mean_discharge"], t0, t1))
runup = read_csv(os.path.join(out, "runup.csv"))["runup"]
crit.require(np.nanmax(runup) <= o["crest_height"] + 1e-12, "runup at most the crest height (%.4g <= %.4g m)"
             % (np.nanmax(runup), o["crest_height"]))
crit.finish({"particles": o["particles"], "mean_discharge": o["mean_discharge"]})
