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
- where and when the first wave breaks on the impermeable slope: the first probe after the
  ramp-up ripples (t > 2 s) at which the breaker detector sees an overhang of the body (at
  least -breaker_min_cells cells of covered air, docs/validation.md) between the toe and
  0.5 m beyond the still-water shoreline. Its time within 2.8-3.4 s and the jet tip within
  x = 2.0-2.6 m, where the still water is 5 cm to -1 cm deep: the paper-spacing run
  overhangs at 2.95 s, x = 2.125 m, and a plunger on this slope breaks where the depth is
  about its height. At this spacing the jet is two or three particles thick: only the
  overhang is asserted; the touchdown is shown at the paper's spacing. The permeable
  slope's breaker at 1 cm is too thin for the detector and is not asserted;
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

args = run_case.parse_args(__doc__)
d0, t_end = (args.d0 or 0.01), 4.0
cases = {"impermeable": "slope_impermeable.yaml", "permeable": "slope_permeable.yaml"}
procs, outs = {}, {}
for name, case in cases.items():
    out = os.path.join(args.workdir, "slope_" + name)
    outs[name] = out
    if args.analyse_only and os.path.exists(os.path.join(out, "summary.json")):
        continue
    if os.path.isdir(out):
        shutil.rmtree(out)
    # --np is the ranks of each run; the two run side by side.
    cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml", os.path.join(run_case.ROOT, "input", case),
           "-d0", str(d0), "-end_time", str(t_end), "-output_interval", "0.5", "-output_dir", out,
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


extra = {}
for name, out in outs.items():
    for cells in (1, 3):
        t_ov, x_ov = first_overhang(out, cells)
        extra["%s_first_overhang_%dcells" % (name, cells)] = [t_ov, x_ov]
        print("%s: first overhang of >= %d covered-air cells after 2 s on the slope: t = %.3f s, x = %.3f m"
              % (name, cells, t_ov, x_ov))
    extra[name + "_breaker"] = summary[name]["breaker"]
min_cells = imp["breaker"]["min_cells"]
t_ov, x_ov = first_overhang(outs["impermeable"], min_cells)
crit.require(np.isfinite(t_ov), "impermeable slope: the breaker detector sees the first wave overhang on the slope "
             "(toe %.2f m, shoreline %.2f m)" % (x_toe, x_shore))
crit.bounded("impermeable slope: time of the first overhang", t_ov, 2.8, 3.4, "s")
crit.bounded("impermeable slope: jet tip x at the first overhang", x_ov, 2.0, 2.6, "m")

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
