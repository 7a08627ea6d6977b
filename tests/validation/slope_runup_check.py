"""The paper's 1/10 slope, impermeable and permeable, through breaking and the first runup.

Both cases (input/slope_impermeable.yaml and input/slope_permeable.yaml: the same cnoidal
wave, H = 11.8 cm at the 0.20 m deep wavemaker, T = 1.5 s) run side by side, one rank each,
at d0 = 1 cm (twice the paper's spacing, so that the pair fits in CI) to t = 4.0 s: the
first full wave reaches the slope's still-water shoreline at about 3.2 s and its runup
peaks before 4 s (measured in the runs of docs/validation.md).

Criteria:
- both runs complete (no particle lost through the bed, no blow-up: the run itself stops
  with an error on either);
- the first wave breaks on the slope: the breaker detector reports an overhang of the
  body (covered air, docs/validation.md) between the toe and 0.5 m beyond the still-water
  shoreline, after the wave has travelled there (t > 2 s). At this spacing the jet is two
  or three particles thick, so only the overhang is required here; the touchdown (the
  enclosed air pocket) needs the paper's spacing and is shown there;
- the maximum runup on the permeable slope is smaller than on the impermeable slope (the
  paper's main observation);
- the impermeable runup against Hunt's formula R = xi0 H0 (xi0 = 0.55 here, R = 6.5 cm):
  Hunt's formula is a fit to regular waves in equilibrium with scatter of tens of percent,
  and the first wave of a train running up a dry slope resolved by one 1 cm row of
  particles is not that: the check is 0.4 < R / R_Hunt < 1.6, which a wrong bed, a wrong
  wave or a leaking slope fails by far.
"""
import json
import math
import os
import shutil
import subprocess
import sys

import run_case

args = run_case.parse_args(__doc__)
d0, t_end = 0.01, 4.0
cases = {"impermeable": "slope_impermeable.yaml", "permeable": "slope_permeable.yaml"}
procs, outs = {}, {}
for name, case in cases.items():
    out = os.path.join(args.workdir, "slope_" + name)
    if os.path.isdir(out):
        shutil.rmtree(out)
    outs[name] = out
    cmd = [args.mpiexec, "-n", "1", args.exe, "-options_file_yaml", os.path.join(run_case.ROOT, "input", case),
           "-d0", str(d0), "-end_time", str(t_end), "-output_interval", "0.5", "-output_dir", out,
           "-log_interval", "500"] + args.opts.split()
    print(" ".join(cmd), flush=True)
    procs[name] = subprocess.Popen(cmd)
failures = []
for name, proc in procs.items():
    rc = proc.wait()
    run_case.check(rc == 0, "%s slope: run to t = %g s exits with status %d (0)" % (name, t_end, rc), failures)
if failures:
    sys.exit(1)

summary = {name: json.load(open(os.path.join(out, "summary.json"))) for name, out in outs.items()}
imp, perm = summary["impermeable"], summary["permeable"]
x_toe, slope, depth = imp["flume"]["x_toe"], imp["flume"]["slope"], imp["flume"]["still_water_depth"]
x_shore = x_toe + depth / slope

# Overhangs before the first full wave arrives (ramp-up ripples, t < 2 s) do not count.
ovs = [o for o in imp["breaker"]["overhangs"] if o["time"] > 2.0 and x_toe < o["x"] < x_shore + 0.5]
run_case.check(len(ovs) > 0, "impermeable slope: the breaker detector sees the wave overhang on the slope "
               "(toe %.2f m, shoreline %.2f m): %s" % (x_toe, x_shore,
               ", ".join("t = %.3f s at x = %.3f m" % (o["time"], o["x"]) for o in ovs[:3]) or "none"), failures)
for name, s in summary.items():
    b = s["breaker"]
    print("%s: breaker record %s; wall reflections %d" % (name, json.dumps(b), s["wall_reflections"]))

r_imp = imp.get("max_runup", {}).get("elevation", float("nan"))
r_perm = perm.get("max_runup", {}).get("elevation", float("nan"))
run_case.check(r_perm < r_imp, "maximum runup: permeable %.4f m < impermeable %.4f m" % (r_perm, r_imp), failures)
H0, T, g = 0.118, 1.5, 9.81
xi0 = slope / math.sqrt(H0 / (g * T * T / (2 * math.pi)))
r_hunt = xi0 * H0
run_case.check(0.4 < r_imp / r_hunt < 1.6, "impermeable runup / Hunt's xi0 H0 = %.4f / %.4f = %.2f (0.4 to 1.6)"
               % (r_imp, r_hunt, r_imp / r_hunt), failures)
sys.exit(1 if failures else 0)
