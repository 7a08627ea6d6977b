"""Every shipped case file's step cap follows its spacing.

A case file's `dt_max` is chosen at its own d0; at half of it the same absolute cap was what
blew refined runs up (the 1/10 slope at 2.5 mm under 1 ms, docs/theory.md, "Time step"). The
spacing's cap, -dt_max_courant d0 / U, must therefore take over at a finer d0. For each
input/*.yaml this starts the case (-max_steps 0: set-up only) at its own d0 and at half of it
and reads the cap from the start-up log ("step cap X s (...)"):
- at its own d0 the cap is the file's dt_max (the case keeps the step it was validated with);
- at half its d0 the cap is at most 0.55 of that. The case files set -dt_max_courant just
  above their dt_max (within 10 %), so halving d0 gives 0.50-0.55 of the cap; a file whose
  dt_max still decides at half its d0 gives 1.0 and fails.
"""
import glob
import os
import re
import subprocess
import sys

import run_case

args = run_case.parse_args(__doc__)
failures = []


def cap(case, extra):
    cmd = [args.mpiexec, "-n", "1", args.exe, "-options_file_yaml", case, "-max_steps", "0", "-output_interval", "0",
           "-output_dir", os.path.join(args.workdir, "step_cap"), "-output_overwrite"] + extra
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    m = re.search(r"step cap ([0-9.eE+-]+) s \((-dt_max\w*);", res.stdout)
    if res.returncode != 0 or not m:
        failures.append("%s %s: no step cap in the start-up log (exit %d)\n%s" % (case, extra, res.returncode,
                                                                              res.stdout[-1500:]))
        return None, None
    return float(m.group(1)), m.group(2)




for case in sorted(glob.glob(os.path.join(run_case.ROOT, "input", "*.yaml"))):
    name = os.path.basename(case)
    d0 = run_case.yaml_value(case, "d0")
    dt_max = run_case.yaml_value(case, "dt_max", 1.0e-3)  # the built-in -dt_max
    own, own_from = cap(case, [])
    half, half_from = cap(case, ["-d0", "%.17g" % (d0 / 2)])
    if own is None or half is None:
        continue
    ratio = half / own
    ok = abs(own - dt_max) <= 1e-12 * dt_max and ratio <= 0.55
    print("%s %-32s d0 %g m: cap %.4g s (%s); at d0/2 %.4g s (%s), ratio %.3f" %
          ("PASS" if ok else "FAIL", name, d0, own, own_from, half, half_from, ratio), flush=True)
    if not ok:
        failures.append("%s: cap %g s at its d0 (dt_max %g s), %g s at half (ratio %.3f, at most 0.55)" %
                        (name, own, dt_max, half, ratio))
if failures:
    print("\n".join(failures))
    sys.exit("%d case file(s) whose step cap does not follow the spacing" % len(failures))
print("PASS every case file's step cap halves with its spacing")
