#!/usr/bin/env python3
"""Run every shipped case file and print, per case, rank count and spacing, whether it ran to
its end, its steps and wall time.

Each case in input/*.yaml (or those named with --cases) runs as shipped to its own end_time,
on each rank count of --np (default 1,2), one run at a time. With --half, each case also runs
at half its d0 to --half-until seconds of simulated time (default 1 s, or its whole run where
shorter): the check that a refined case does not blow up, since the step cap follows d0
(docs/theory.md, "Time step"). Particle output is off (-output_interval 0) and the terminal
log is sparse; everything else is the case file's. A run already finished in --workdir is not
run again unless --rerun, so an interrupted sweep resumes.

  .venv/bin/python jobs/bench/run_all_cases.py --workdir /tmp/allcases
  .venv/bin/python jobs/bench/run_all_cases.py --workdir /tmp/allcases --np 2 --half --cases drop,dam_break
  .venv/bin/python jobs/bench/run_all_cases.py --workdir /tmp/allcases --report-only --markdown

The status column reads summary.json: "completed" (to its end time), or the first error line
of the run's log. The exit status is non-zero if any run did not complete.

Cost on the 2-core machine (2026-12-24, 2 ranks): the drop seconds, the dam breaks and tanks
minutes, the slopes about 10 minutes each, paddle_absorption.yaml (30 s of waves) about half
an hour and irregular_channel.yaml (300 s of a JONSWAP sea) several hours.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))


def case_value(path, key):
    with open(path) as f:
        for line in f:
            m = re.match(r"^%s:\s*([^\s#]+)" % re.escape(key), line)
            if m:
                return float(m.group(1))
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", default="1,2", help="rank counts, comma separated")
    ap.add_argument("--cases", default="", help="case names (file stems), comma separated; default all of input/")
    ap.add_argument("--skip", default="", help="case names to leave out")
    ap.add_argument("--half", action="store_true", help="also run each case at half its d0")
    ap.add_argument("--half-only", action="store_true", help="only the half-d0 runs")
    ap.add_argument("--half-until", type=float, default=1.0, help="simulated seconds of the half-d0 runs")
    ap.add_argument("--half-np", type=int, default=2, help="ranks of the half-d0 runs")
    ap.add_argument("--timeout", type=float, default=6 * 3600)
    ap.add_argument("--rerun", action="store_true")
    ap.add_argument("--report-only", action="store_true")
    ap.add_argument("--markdown", action="store_true", help="print the table as markdown")
    args = ap.parse_args()
    env = dict(os.environ)
    if os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    cases = sorted(os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(REPO, "input", "*.yaml")))
    if args.cases:
        want = args.cases.split(",")
        unknown = [c for c in want if c not in cases]
        if unknown:
            sys.exit("run_all_cases.py: no input/%s.yaml" % ", ".join(unknown))
        cases = want
    cases = [c for c in cases if c not in args.skip.split(",")]
    plan = []
    for c in cases:
        path = os.path.join(REPO, "input", c + ".yaml")
        d0, end = case_value(path, "d0"), case_value(path, "end_time")
        if not args.half_only:
            for n in [int(v) for v in args.np.split(",")]:
                plan.append((c, n, d0, end, [], "np%d" % n))
        if args.half or args.half_only:
            until = min(end, args.half_until) if end else args.half_until
            plan.append((c, args.half_np, d0 / 2, until, ["-d0", "%g" % (d0 / 2), "-end_time", "%g" % until],
                         "half_np%d" % args.half_np))
    os.makedirs(args.workdir, exist_ok=True)
    rows, bad = [], 0
    for c, n, d0, end, extra, tag in plan:
        out = os.path.join(args.workdir, "%s_%s" % (c, tag))
        summary = os.path.join(out, "summary.json")
        log = out + ".log"
        if not args.report_only and (args.rerun or not os.path.exists(summary) or
                                     json.load(open(summary)).get("status") != "completed"):
            cmd = [args.mpiexec, "-n", str(n), args.exe, "-options_file_yaml", os.path.join(REPO, "input", c + ".yaml"),
                   "-output_dir", out, "-output_overwrite", "-output_interval", "0", "-log_interval", "5000"] + extra
            print(" ".join(cmd), flush=True)
            t0 = time.time()
            try:
                with open(log, "w") as f:
                    subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, env=env, timeout=args.timeout)
            except subprocess.TimeoutExpired:
                with open(log, "a") as f:
                    f.write("run_all_cases.py: abandoned after %g s\n" % args.timeout)
            print("  %.0f s" % (time.time() - t0), flush=True)
        status, steps, t_sim, wall = "not run", "", "", ""
        if os.path.exists(summary):
            s = json.load(open(summary))
            status = s.get("status", "?")
            steps, t_sim, wall = s.get("steps", ""), s.get("simulated_time", ""), s.get("wall_time", "")
        if status != "completed" and os.path.exists(log):
            errs = [l.strip() for l in open(log) if "error" in l.lower() or "abandoned" in l]
            if errs:
                status = errs[0][:140]
        if status != "completed":
            bad += 1
        rows.append((c, n, d0, end, status, steps, t_sim, wall))
    head = ("case", "ranks", "d0 (m)", "to t (s)", "status", "steps", "simulated (s)", "wall (s)")
    fmt = (lambda r: "| " + " | ".join(str(v) for v in r) + " |") if args.markdown else \
          (lambda r: "%-28s %5s %8s %8s  %-12s %8s %12s %9s" % tuple(str(v) for v in r))
    print(fmt(head))
    if args.markdown:
        print("|" + " --- |" * len(head))
    for c, n, d0, end, status, steps, t_sim, wall in rows:
        print(fmt((c, n, "%g" % d0, "%g" % end, status, steps,
                   ("%.4g" % t_sim) if t_sim != "" else "", ("%.0f" % wall) if wall != "" else "")))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
