"""Escaped water: a dam break in a tank too low to hold the run-up (input/dam_break_low_tank.yaml:
column 0.2 m x 0.4 m, tank 0.8 m x 0.5 m, to t = 0.6 s) at d0 = 1 cm.

- With -escaped_particles remove (the case file's) it runs to its end, removes some water
  (> 0 particles: the run-up on the far wall rises past the domain's top), and every particle
  that did not leave is still there: the final snapshot's fluid ids are distinct, all among
  the start's, their count plus the removed total is the column's 20 x 40 = 800 lattice
  nodes, the `escaped` column of step_log.csv sums to the total, and the first removals
  logged in summary.json lie outside the domain box (x outside -5 d0 .. 0.8 m + 5 d0, or
  y at or above 0.75 m: 3 dummy rows + 1 behind each wall, 0.25 m above the walls' top) and
  are not in the final snapshot. Exact counts: particles are whole.
- With -escaped_particles stop the same case stops with the clear error (non-zero exit,
  "A particle left the domain").
"""
import json
import os
import subprocess

import numpy as np

import run_case
from mpsflume_read import read_csv, read_snapshot, snapshot_files

args = run_case.parse_args(__doc__)
D0 = 0.01
opts = ["-d0", D0, "-output_interval", 0.6]
out = run_case.run(args, "dam_break_low_tank.yaml", opts + ["-escaped_particles", "remove"], "escaped_remove")
crit = run_case.Criteria(args)
with open(os.path.join(out, "summary.json")) as f:
    s = json.load(f)
e = s["escaped_particles"]
n_column = int(round(0.2 / D0)) * int(round(0.4 / D0))
crit.require(s["status"] == "completed" and abs(s["simulated_time"] - 0.6) < 1e-9, "the run reaches t = 0.6 s")
crit.bounded("fluid particles removed", e["removed"], 1, None)
snaps = snapshot_files(out)
start, end = read_snapshot(snaps[0]), read_snapshot(snaps[-1])
ids0 = start["id"][start["kind"] == 0]
ids1 = end["id"][end["kind"] == 0]
crit.require(len(ids0) == n_column, "the column holds %d fluid particles at the start (%d expected)" % (len(ids0), n_column))
crit.require(len(ids1) + e["removed"] == n_column and len(np.unique(ids1)) == len(ids1) and np.isin(ids1, ids0).all(),
             "fluid at the end %d + removed %d == %d at the start, each id once and from the start"
             % (len(ids1), e["removed"], n_column))
log = read_csv(os.path.join(out, "step_log.csv"))
crit.require(int(log["escaped"].sum()) == e["removed"], "step_log.csv's escaped column sums to the total")
pad = 4 * D0
outside = all(not (-pad - D0 <= r["x"] < 0.8 + pad + D0 and r["y"] < 0.75) for r in e["first"])
crit.require(len(e["first"]) == min(5, e["removed"]) and outside and not np.isin([r["id"] for r in e["first"]], ids1).any(),
             "the first %d removals lie outside the domain and are gone: %s"
             % (len(e["first"]), [(r["id"], round(r["x"], 3), round(r["y"], 3)) for r in e["first"]]))

# The same case with stop: the existing clear error.
stop_dir = os.path.join(args.workdir, "escaped_stop")
cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml",
       os.path.join(run_case.ROOT, "input", "dam_break_low_tank.yaml"), "-output_dir", stop_dir, "-output_overwrite",
       "-d0", str(D0), "-output_interval", "0", "-escaped_particles", "stop"]
print(" ".join(cmd), flush=True)
res = subprocess.run(cmd, capture_output=True, text=True)
text = res.stdout + res.stderr
crit.require(res.returncode != 0 and "A particle left the domain" in text,
             "with stop: exit %d, says 'A particle left the domain'" % res.returncode)
crit.finish({"removed": e["removed"]})
