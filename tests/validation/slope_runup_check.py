"""The paper's 1/10 slope, impermeable and permeable, through breaking and the first runup.

Both cases (input/slope_impermeable.yaml and input/slope_permeable.yaml: the same cnoidal
wave, H = 11.8 cm at the 0.20 m deep wavemaker, T = 1.5 s) run side by side, one rank each,
at d0 = 1 cm (twice the paper's spacing, so that the pair fits in CI) to t = 4.0 s: the
first full wave reaches the slope's still-water shoreline at about 3.2 s and its runup
peaks before 4 s (measured in the runs of docs/validation.md).

Criteria (each measured so that runs differing at round-off level agree: the ensemble of
docs/validation.md, "Ensembles", gives their spread):
- both runs complete (no particle lost through the bed, no blow-up: the run itself stops
  with an error on either);
- where and when the first wave breaks on the impermeable slope: the break point, where the
  crest of the first full wave stands highest over the slope (the envelope of the water
  column's top above still water, snapshots every 0.02 s; function break_point), between
  x = 1.3 m and 2.4 m (still water 12 cm to 1 cm deep: inside the surf zone, not at the
  search window's edges), at 2.3-3.3 s, the crest there 0.5 to 1.2 H0 above still water.
  The breaker detector's first overhang is printed but not asserted: at this spacing the
  crest is two or three particles thick, and whether it folds over enough cells changes
  with the solve's round-off (with input/solver/l1_smoother.yaml the detector saw none,
  docs/performance.md); the overhang and touchdown are shown at the paper's spacing;
- the maximum runup over the run on the permeable slope is smaller than on the impermeable
  slope (the paper's main observation): their ratio below 1;
- the impermeable maximum runup against Hunt's formula R = xi0 H0 (xi0 = 0.55 here,
  R = 6.4 cm): Hunt's formula is a fit to regular waves in equilibrium with scatter of tens
  of percent, and the first wave of a train running up a dry slope resolved by one 1 cm row
  of particles is not that: the check is 0.4 < R / R_Hunt < 1.6, which a wrong bed, a wrong
  wave or a leaking slope fails by far.
"""
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

import run_case
from mpsflume_read import read_snapshot, snapshot_times

args = run_case.parse_args(__doc__)
d0, t_end = (args.d0 or 0.01), 4.0
cases = {"impermeable": "slope_impermeable.yaml", "permeable": "slope_permeable.yaml"}
procs, outs = {}, {}
for name, case in cases.items():
    out = os.path.join(args.workdir, "slope_" + name)
    outs[name] = out
    if args.analyse_only:
        if not os.path.exists(os.path.join(out, "summary.json")):
            sys.exit("--analyse-only: no finished run to analyse in %s" % out)
        continue
    if os.path.isdir(out):
        shutil.rmtree(out)
    # --np is the ranks of each run; the two run side by side.
    cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml", os.path.join(run_case.ROOT, "input", case),
           "-d0", str(d0), "-end_time", str(t_end), "-output_interval", "0.02", "-output_dir", out,
           "-log_interval", "500"] + args.opts.split()
    print(" ".join(cmd), flush=True)
    procs[name] = subprocess.Popen(cmd)
crit = run_case.Criteria(args)
for name, proc in procs.items():
    rc = proc.wait()
    crit.require(rc == 0, "%s slope: run to t = %g s exits with status %d (0)" % (name, t_end, rc))
if crit.failures:
    crit.finish()

summary = {name: json.load(open(os.path.join(out, "summary.json"))) for name, out in outs.items()}
imp, perm = summary["impermeable"], summary["permeable"]
x_toe, slope, depth = imp["flume"]["x_toe"], imp["flume"]["slope"], imp["flume"]["still_water_depth"]
x_shore = x_toe + depth / slope
for name, s in summary.items():
    print("%s: breaker record %s; wall reflections %d" % (name, json.dumps(s["breaker"]), s["wall_reflections"]))

# The first overhang of the first breaking wave: the first probe after the ramp-up ripples
# (t > 2 s) with covered air under the body on the slope (toe to 0.5 m past the still-water
# shoreline).
def first_overhang(out, min_cells):
    """(time, tip x) of the first probe with at least min_cells covered-air cells on the slope."""
    b = np.genfromtxt(os.path.join(out, "breaker.csv"), delimiter=",", names=True)
    sel = (b["time"] > 2.0) & (b["covered_air_cells"] >= min_cells) & (b["jet_tip_x"] > x_toe) \
        & (b["jet_tip_x"] < x_shore + 0.5)
    if not np.any(sel):
        return float("nan"), float("nan")
    k = int(np.argmax(sel))
    return float(b["time"][k]), float(b["jet_tip_x"][k])


def surface_top(x, y, edges, gap):
    """Top of the water column in each x bin: the highest particle joined to the lowest one with
    no vertical gap over `gap` (droplets and the jet's spray above a gap do not count)."""
    top = np.full(len(edges) - 1, np.nan)
    k = np.digitize(x, edges) - 1
    for b in range(len(edges) - 1):
        ys = np.sort(y[k == b])
        if ys.size == 0:
            continue
        gaps = np.nonzero(np.diff(ys) > gap)[0]
        top[b] = ys[gaps[0]] if gaps.size else ys[-1]
    return top


def break_point(out, x0, t0=2.0, t1=3.6):
    """Where and when the first wave's crest is highest over the slope, x0 to the shoreline.

    The crest elevation of each 2 d0 column is the highest top of its water column above still
    water over the snapshots in [t0, t1], smoothed over three columns; the break point is where
    that envelope peaks, its time the snapshot in which it does. x0 is where the still water is
    13 cm deep (x = 1.2 m): shoreward of it only the first full wave passes in [t0, t1] (the
    next crest reaches it after 3.7 s). Unlike the detector's call, which needs a crest several particles thick to
    fold over enough cells, this envelope is a maximum of a continuous field: it moves little
    when the flow changes in its last digits.
    """
    edges = np.arange(x0, x_shore + 1e-9, 2 * d0)
    best = (-np.inf, np.nan, np.nan)
    env = np.full(len(edges) - 1, -np.inf)
    when = np.full(len(edges) - 1, np.nan)
    for t, path in snapshot_times(out):
        if t < t0 or t > t1:
            continue
        s = read_snapshot(path, sort_by_id=False)
        fl = s["kind"] == 0
        top = surface_top(s["position"][fl, 0], s["position"][fl, 1], edges, 2 * d0) + 0.5 * d0 - depth
        better = np.nan_to_num(top, nan=-np.inf) > env
        env[better], when[better] = top[better], t
    smooth = np.convolve(env, np.ones(3) / 3, mode="same")
    smooth[0] = smooth[-1] = -np.inf
    b = int(np.argmax(smooth))
    best = (float(smooth[b]), 0.5 * (edges[b] + edges[b + 1]), float(when[b]))
    return best


extra = {}
for name, out in outs.items():
    for cells in (1, 3):
        t_ov, x_ov = first_overhang(out, cells)
        extra["%s_first_overhang_%dcells" % (name, cells)] = [t_ov, x_ov]
        print("%s: first overhang of >= %d covered-air cells after 2 s on the slope: t = %.3f s, x = %.3f m"
              % (name, cells, t_ov, x_ov))
    extra[name + "_breaker"] = summary[name]["breaker"]
for name, out in outs.items():
    eta_b, x_b, t_b = break_point(out, x_toe + (depth - 0.13) / slope)
    extra[name + "_break_point"] = [eta_b, x_b, t_b]
    print("%s: break point (highest crest over the slope) x = %.3f m (still water %.3f m deep) at t = %.3f s, "
          "crest %.4f m above still water" % (name, x_b, depth - slope * (x_b - x_toe), t_b, eta_b))
eta_b, x_b, t_b = extra["impermeable_break_point"]
crit.bounded("impermeable slope: break point x", x_b, 1.3, 2.4, "m")
crit.bounded("impermeable slope: time at the break point", t_b, 2.3, 3.3, "s")
crit.bounded("impermeable slope: crest at the break point / H0", eta_b / 0.118, 0.5, 1.2)

r_imp = imp.get("max_runup", {}).get("elevation", float("nan"))
r_perm = perm.get("max_runup", {}).get("elevation", float("nan"))
print("maximum runup over the run: impermeable %.4f m at %.3f s, permeable %.4f m at %.3f s"
      % (r_imp, imp.get("max_runup", {}).get("time", float("nan")), r_perm,
         perm.get("max_runup", {}).get("time", float("nan"))))
crit.bounded("maximum runup, permeable / impermeable", r_perm / r_imp, None, 1.0)
H0, T, g = 0.118, 1.5, 9.81
xi0 = slope / math.sqrt(H0 / (g * T * T / (2 * math.pi)))
r_hunt = xi0 * H0
crit.bounded("impermeable maximum runup / Hunt's xi0 H0 = %.4f m" % r_hunt, r_imp / r_hunt, 0.4, 1.6)
crit.finish(extra)
