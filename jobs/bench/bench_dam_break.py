#!/usr/bin/env python3
"""Benchmark mpsflume on the dam break at several resolutions.

Runs input/dam_break.yaml (column 0.1 x 0.2 m in a 0.4 m tank) at each d0 for a fixed
number of steps with particle output off, on --np MPI ranks, and prints one table row
per resolution: particle counts, steps, wall time, cost per particle-step (all particles
and fluid particles only), mean PPE iterations and the split of the wall time over the
main phases (neighbour search, PPE assembly, AMG setup, PPE solve, rest).

The phase times come from each run's summary.json (PETSc event times, max over ranks);
they are cross-checked against the event lines of the -log_view file written by the same
run, and both values are printed only where they disagree by more than 10 %.

With --peer it also runs the peer-comparison case (Lobovsky-type dam break: column
0.6 m x 0.3 m in a 1.61 m tank, d0 = 5 mm, to t = 0.5 s, output off) and prints its wall
time next to published figures for SPHinXsys and PolyMPS.

Usage: python3 jobs/bench/bench_dam_break.py [--np N] [--steps N] [--d0 a,b,c]
                                            [--workdir DIR] [--csv FILE] [--peer]
"""
import argparse
import csv
import json
import math
import os
import shlex
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scaling"))
import scaling_common  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# summary.json phase key -> PETSc -log_view event name
PHASES = [
    ("migrate", "Migrate"),
    ("ghosts", "Ghosts"),
    ("neighbor_search", "NeighborSearch"),
    ("explicit", "ExplicitStage"),
    ("number_density", "NumberDensity"),
    ("assemble", "PPEAssemble"),
    ("ppe_setup", "PPESetup"),
    ("ppe_solve", "PPESolve"),
    ("correct", "Correct"),
    ("output", "Output"),
    ("rebalance", "Rebalance"),
]
EVENT_OF = dict(PHASES)
# Columns of the phase split; "rest" is the wall time not in these four.
SPLIT = [("neighbor_search", "NS%"), ("assemble", "Asm%"), ("ppe_setup", "AMG%"), ("ppe_solve", "Solve%")]

# Peer-comparison case and the published wall times it is compared with.
PEER_ARGS = ["-column_width", "0.6", "-column_height", "0.3", "-tank_width", "1.61", "-tank_height", "0.6",
             "-d0", "0.005", "-end_time", "0.5", "-max_steps", "-1"]
PEER_REFERENCE = [
    ("SPHinXsys, 1 core", 17.8),
    ("SPHinXsys, 2 cores", 9.2),
    ("PolyMPS", 153.9),
]

CROSSCHECK_REL = 0.10    # report a phase where summary.json and -log_view differ by more than this
CROSSCHECK_ABS = 1.0e-4  # ... and by more than this many seconds (below it is timer/rounding noise)


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--d0", default="0.005,0.0025,0.00125",
                    help="comma-separated particle spacings in m (default: %(default)s)")
    ap.add_argument("--steps", type=int, default=100, help="time steps per run (default: %(default)s)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (default: %(default)s)")
    ap.add_argument("--workdir", default="/tmp/mpsflume_bench",
                    help="scratch directory for run output and -log_view files (default: %(default)s)")
    ap.add_argument("--csv", default=None, help="also write the table as CSV to this file")
    ap.add_argument("--peer", action="store_true",
                    help="also run the peer-comparison case (Lobovsky-type dam break to t = 0.5 s)")
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"),
                    help="mpsflume executable (default: build/mpsflume of this repository)")
    ap.add_argument("--case", default=os.path.join(REPO, "input", "dam_break.yaml"),
                    help="case file (default: input/dam_break.yaml)")
    ap.add_argument("--mpiexec", default="mpiexec", help="MPI launcher (default: %(default)s)")
    ap.add_argument("--mpiexec-args", default="",
                    help="extra launcher arguments, e.g. '--oversubscribe' or '--bind-to core'")
    ap.add_argument("--extra", default="",
                    help="extra mpsflume options for every run, e.g. '-ksp_rtol 1e-8'")
    ap.add_argument("--wait", type=float, default=600.0,
                    help="seconds to wait for the executable if it is missing or being rebuilt "
                         "(default: %(default)s)")
    ap.add_argument("--timeout", type=float, default=3600.0,
                    help="seconds before one run is abandoned (default: %(default)s)")
    args = ap.parse_args()
    try:
        args.d0_list = [float(x) for x in args.d0.split(",") if x.strip()]
    except ValueError:
        ap.error("--d0 must be a comma-separated list of numbers, got %r" % args.d0)
    if not args.d0_list or any(not (d > 0 and math.isfinite(d)) for d in args.d0_list):
        ap.error("--d0 values must be positive")
    if args.steps < 1:
        ap.error("--steps must be >= 1")
    if args.np < 1:
        ap.error("--np must be >= 1")
    return args


def wait_for_executable(exe, timeout):
    """Block until exe exists, is executable and has not been modified for a few seconds
    (so a run does not start against a binary the linker is still writing)."""
    deadline = time.time() + timeout
    announced = False
    while True:
        try:
            st = os.stat(exe)
            if st.st_size > 0 and os.access(exe, os.X_OK) and time.time() - st.st_mtime >= 3.0:
                return
        except FileNotFoundError:
            pass
        if time.time() > deadline:
            sys.exit("error: %s is missing or still changing after %.0f s" % (exe, timeout))
        if not announced:
            print("waiting for %s (missing or being rebuilt) ..." % exe, flush=True)
            announced = True
        time.sleep(2.0)


def parse_log_view(path):
    """Event name -> max-over-ranks seconds summed over all stages, from a -log_view file."""
    return {name: seconds for name, (seconds, _count) in scaling_common.parse_log_view(path).items()}


def run_case(args, name, case_args):
    """Run one case in its own directory under --workdir; return a result dict."""
    rundir = os.path.join(args.workdir, name)
    outdir = os.path.join(rundir, "output")
    logview = os.path.join(rundir, "log_view.txt")
    os.makedirs(rundir, exist_ok=True)
    for stale in (logview, os.path.join(outdir, "summary.json")):
        if os.path.exists(stale):
            os.remove(stale)
    cmd = ([args.mpiexec, "-n", str(args.np)] + shlex.split(args.mpiexec_args) +
           [args.exe, "-options_file_yaml", args.case] + case_args +
           ["-output_interval", "0", "-output_dir", outdir, "-output_overwrite", "-log_view", ":" + logview] +
           shlex.split(args.extra))
    env = dict(os.environ)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    wait_for_executable(args.exe, args.wait)
    print("running %s: %s" % (name, " ".join(shlex.quote(c) for c in cmd)), flush=True)
    t0 = time.time()
    with open(os.path.join(rundir, "stdout.txt"), "w") as out, open(os.path.join(rundir, "stderr.txt"), "w") as err:
        try:
            rc = subprocess.run(cmd, cwd=REPO, env=env, stdout=out, stderr=err, timeout=args.timeout).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    elapsed = time.time() - t0
    res = {"name": name, "rundir": rundir, "elapsed": elapsed, "ok": False}
    summary_path = os.path.join(outdir, "summary.json")
    if rc != 0 or not os.path.exists(summary_path):
        lines = []
        for stream in ("stderr.txt", "stdout.txt"):
            with open(os.path.join(rundir, stream), errors="replace") as f:
                # Skip PETSc's very long configure/library lines; keep the error messages.
                lines += [ln if len(ln) <= 200 else ln[:200] + " ...\n" for ln in f
                          if "Configure options" not in ln and ln.strip()]
        errors = [ln for ln in lines if "ERROR" in ln or "rror:" in ln]
        tail = "".join(errors[:10] if errors else lines[-12:])
        print("  FAILED (exit %s) after %.1f s; see %s\n%s" % (rc, elapsed, rundir, tail), file=sys.stderr, flush=True)
        res["error"] = "exit %s" % rc
        return res
    with open(summary_path) as f:
        s = json.load(f)
    res.update(ok=True, summary=s)
    res["logview"] = parse_log_view(logview) if os.path.exists(logview) else None
    return res


def derive(res):
    """Table quantities from one run's summary.json (and the -log_view cross-check)."""
    s = res["summary"]
    steps = int(s["steps"])
    wall = float(s["wall_time"])
    total = int(s["particles"]["total"])
    fluid = int(s["particles"]["fluid"])
    ph = {k: float(s["phase_seconds"].get(k, 0.0)) for k, _ in PHASES}
    row = {
        "d0": float(s.get("d0", float("nan"))),
        "ranks": int(s.get("ranks", 0)),
        "particles_total": total,
        "particles_fluid": fluid,
        "steps": steps,
        "wall_s": wall,
        "elapsed_s": res["elapsed"],
        "us_per_particle_step": 1e6 * wall / (steps * total) if steps and total else float("nan"),
        "us_per_fluid_particle_step": 1e6 * wall / (steps * fluid) if steps and fluid else float("nan"),
        "ppe_iterations_mean": float(s["ppe_iterations"]["mean"]),
        "ppe_iterations_max": int(s["ppe_iterations"]["max"]),
    }
    accounted = 0.0
    for key, _ in SPLIT:
        row["pct_" + key] = 100.0 * ph[key] / wall if wall > 0 else float("nan")
        accounted += ph[key]
    row["pct_rest"] = 100.0 * (wall - accounted) / wall if wall > 0 else float("nan")
    for key, _ in PHASES:
        row["s_" + key] = ph[key]
    # Cross-check against -log_view.
    mismatches = []
    lv = res.get("logview")
    if lv is None:
        mismatches.append(("(no -log_view file)", float("nan"), float("nan")))
    else:
        for key, event in PHASES:
            a = ph[key]
            b = lv.get(event, 0.0)
            diff = abs(a - b)
            if diff > CROSSCHECK_ABS and diff > CROSSCHECK_REL * max(abs(a), abs(b)):
                mismatches.append((key, a, b))
            row["logview_s_" + key] = b
    row["logview_agrees"] = not mismatches
    return row, mismatches


def fmt_table(rows):
    headers = ["d0 [m]", "particles", "fluid", "steps", "wall [s]", "us/p-step", "us/fluid-p-step", "PPE its"] + \
              [label for _, label in SPLIT] + ["Rest%"]
    lines = []
    body = []
    for r in rows:
        body.append(["%g" % r["d0"], "%d" % r["particles_total"], "%d" % r["particles_fluid"], "%d" % r["steps"],
                     "%.3f" % r["wall_s"], "%.3f" % r["us_per_particle_step"], "%.3f" % r["us_per_fluid_particle_step"],
                     "%.1f" % r["ppe_iterations_mean"]] +
                    ["%.1f" % r["pct_" + k] for k, _ in SPLIT] + ["%.1f" % r["pct_rest"]])
    widths = [max(len(h), *(len(b[i]) for b in body)) if body else len(h) for i, h in enumerate(headers)]
    lines.append("  ".join(h.rjust(w) for h, w in zip(headers, widths)))
    lines.append("  ".join("-" * w for w in widths))
    for b in body:
        lines.append("  ".join(c.rjust(w) for c, w in zip(b, widths)))
    return "\n".join(lines)


def main():
    args = parse_args()
    args.exe = os.path.abspath(args.exe)
    args.case = os.path.abspath(args.case)
    if not os.path.exists(args.case):
        sys.exit("error: case file %s not found" % args.case)
    os.makedirs(args.workdir, exist_ok=True)

    rows, checks, failed = [], [], []
    for d0 in args.d0_list:
        name = "dam_break_d0_%g_np%d" % (d0, args.np)
        res = run_case(args, name, ["-d0", repr(d0), "-max_steps", str(args.steps)])
        if not res["ok"]:
            failed.append((name, res.get("error")))
            continue
        row, mism = derive(res)
        row["case"] = "dam_break"
        rows.append(row)
        checks.append((row, mism))
        if row["steps"] < args.steps:
            print("  note: %s stopped after %d of %d steps (end_time reached)" % (name, row["steps"], args.steps),
                  flush=True)

    peer = None
    if args.peer:
        name = "peer_lobovsky_np%d" % args.np
        res = run_case(args, name, PEER_ARGS)
        if res["ok"]:
            peer, mism = derive(res)
            peer["case"] = "peer_lobovsky"
            peer["simulated_time"] = float(res["summary"].get("simulated_time", float("nan")))
            checks.append((peer, mism))
        else:
            failed.append((name, res.get("error")))

    print()
    print("mpsflume dam break, %d rank(s), %d steps per run, particle output off (%s)" %
          (args.np, args.steps, os.path.relpath(args.case, REPO) if args.case.startswith(REPO) else args.case))
    print("wall = time loop from summary.json; phase % of wall; us/p-step over all particles "
          "(fluid + wall + dummy), us/fluid-p-step over fluid particles only")
    if rows:
        print(fmt_table(rows))
    else:
        print("(no successful runs)")

    print()
    bad = [(r, m) for r, m in checks if m]
    if checks and not bad:
        print("cross-check: summary.json and -log_view event times agree within %d %% for every phase of every run"
              % round(100 * CROSSCHECK_REL))
    for r, m in bad:
        label = "d0 = %g" % r["d0"] if r["case"] == "dam_break" else "peer case"
        print("cross-check %s: summary.json and -log_view disagree by > %d %%:" % (label, round(100 * CROSSCHECK_REL)))
        for key, a, b in m:
            print("    %-16s summary.json %.4e s   -log_view %s %.4e s" % (key, a, EVENT_OF.get(key, ""), b))

    if peer is not None:
        print()
        print("Peer comparison: Lobovsky-type dam break, column 0.6 x 0.3 m, tank 1.61 m, d0 = 5 mm, t = 0.5 s, "
              "output off")
        print("  mpsflume, %d rank(s): %.1f s wall (time loop; %.1f s with start-up), %d particles (%d fluid), "
              "%d steps, %.1f PPE its/step, %.3f us/p-step" %
              (peer["ranks"], peer["wall_s"], peer["elapsed_s"], peer["particles_total"], peer["particles_fluid"],
               peer["steps"], peer["ppe_iterations_mean"], peer["us_per_particle_step"]))
        if abs(peer["simulated_time"] - 0.5) > 1e-6:
            print("  note: the run stopped at t = %.4f s, not 0.5 s" % peer["simulated_time"])
        for label, ref in PEER_REFERENCE:
            print("  %-20s %7.1f s   (mpsflume / reference = %.2f)" % (label, ref, peer["wall_s"] / ref))

    if args.csv:
        all_rows = rows + ([peer] if peer is not None else [])
        keys = ["case", "d0", "ranks", "particles_total", "particles_fluid", "steps", "wall_s", "elapsed_s",
                "us_per_particle_step", "us_per_fluid_particle_step", "ppe_iterations_mean", "ppe_iterations_max"] + \
               ["pct_" + k for k, _ in SPLIT] + ["pct_rest"] + ["s_" + k for k, _ in PHASES] + \
               ["logview_s_" + k for k, _ in PHASES] + ["logview_agrees"]
        os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
            w.writeheader()
            for r in all_rows:
                w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
        print("\nCSV written to %s" % args.csv)

    print("\nrun directories (summary.json, log_view.txt, stdout/stderr) under %s" % args.workdir)
    if failed:
        print("FAILED: " + ", ".join("%s (%s)" % f for f in failed), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
