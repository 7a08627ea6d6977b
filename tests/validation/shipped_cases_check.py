"""Every case file in input/ runs, in a shortened form, to the end of that form.

The full runs of every case file to their own end times are jobs/bench/run_all_cases.py's
(docs/validation.md, "Every case file to its end"): hours for the 30 s and 300 s wave
cases, outside this suite's budget. Here each file runs as shipped but for:
- d0 twice the file's (a quarter of the particles), except for the drop (its own run, to
  3.6 ms, takes seconds) and the standing wave (its gauges are placed for its own d0);
- end_time the first 0.2 s of simulated time, or its own where shorter;
- particle output off.
The step cap at twice d0 is the file's dt_max (the spacing's cap lies above it there), so
each runs with its own step rule. A case passes when the run exits 0, summary.json says
"completed" at the shortened end time, and the step log's speeds are finite. What this
catches: a key the executable no longer knows, a geometry or wavemaker that no longer
builds, a step rule that blows the start of a case up.
"""
import glob
import json
import math
import os
import re
import subprocess
import sys

import run_case

args = run_case.parse_args(__doc__)
# The drop's own run is seconds long; the standing wave's gauges sit 2 d0 inside its walls
# at its own d0 and are refused (closer than the gauge window) at twice it.
RUN_AT_OWN_D0 = {"drop.yaml", "standing_wave.yaml"}
T_SHORT = 0.2  # s: past the start-up transient and the wavemaker ramp's first strokes; the suite's budget (15 min on 2 cores) allows no more
failures = []




for case in sorted(glob.glob(os.path.join(run_case.ROOT, "input", "*.yaml"))):
    name = os.path.basename(case)
    d0, end = run_case.yaml_value(case, "d0"), run_case.yaml_value(case, "end_time")
    d0_run = d0 if name in RUN_AT_OWN_D0 else 2 * d0
    t_run = min(end, T_SHORT)
    out = os.path.join(args.workdir, "shipped_" + os.path.splitext(name)[0])
    cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml", case, "-d0", "%.17g" % d0_run,
           "-end_time", "%.17g" % t_run, "-output_interval", "0", "-log_interval", "100000", "-output_dir", out,
           "-output_overwrite"]
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    problems = []
    if res.returncode != 0:
        problems.append("exit status %d: %s" % (res.returncode, " | ".join(
            l for l in res.stdout.splitlines() if "error" in l.lower())[:400]))
    summary = os.path.join(out, "summary.json")
    steps = 0
    if os.path.exists(summary):
        s = json.load(open(summary))
        steps = s.get("steps", 0)
        if s.get("status") != "completed":
            problems.append("status %s" % s.get("status"))
        if abs(s.get("simulated_time", -1) - t_run) > 1e-9:
            problems.append("stopped at t = %s s, not %g s" % (s.get("simulated_time"), t_run))
    elif res.returncode == 0:
        problems.append("no summary.json")
    log = os.path.join(out, "step_log.csv")
    if os.path.exists(log):
        with open(log) as f:
            head = f.readline().strip().split(",")
            k = head.index("max_velocity")
            speeds = [float(l.split(",")[k]) for l in f if l.strip()]
        if not all(math.isfinite(v) for v in speeds):
            problems.append("a speed in step_log.csv is not finite")
    print("%s %-32s d0 %g m to t = %g s: %d steps%s" % ("FAIL" if problems else "PASS", name, d0_run, t_run, steps,
                                                       (": " + "; ".join(problems)) if problems else ""), flush=True)
    if problems:
        failures.append(name)
if failures:
    sys.exit("case files that did not run their shortened form: %s" % ", ".join(failures))
print("PASS every case file in input/ ran its shortened form to its end")
