"""Shared by strong.py and weak.py: run mpsflume, parse -log_view and step_log.csv, the STREAM
bandwidth ceiling, tables and plots."""
import csv
import json
import os
import re
import shlex
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))

# -log_view events of src/core/log_events.cpp, in step order; "Output" is excluded by running
# with particle output off.
EVENTS = ["Rebalance", "Migrate", "Ghosts", "NeighborSearch", "ExplicitStage", "NumberDensity", "PPEAssemble",
          "PPESetup", "PPESolve", "Correct"]


def add_common_args(ap):
    ap.add_argument("--ranks", default="1,2", help="comma-separated rank counts (default: %(default)s)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per rank count; the median is reported (default 3)")
    ap.add_argument("--steps", type=int, default=60, help="timed steps per run after the warm-up (default 60)")
    ap.add_argument("--warmup", type=int, default=10, help="warm-up steps discarded (default 10)")
    ap.add_argument("--case", default=os.path.join(REPO, "input", "dam_break.yaml"), help="case file")
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"))
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--mpiexec-args", default="", help="extra launcher options, e.g. '--bind-to core'")
    ap.add_argument("--extra", default="", help="extra mpsflume options for every run")
    ap.add_argument("--workdir", default=None, help="scratch folder (default: /tmp/mpsflume_<kind>)")
    ap.add_argument("--csv", default=None, help="table as CSV (default: <workdir>/<kind>.csv)")
    ap.add_argument("--plot", default=None, help="plot file (default: <workdir>/<kind>.png)")
    ap.add_argument("--stream", default="auto", choices=["auto", "off"],
                    help="measure the STREAM-triad ceiling at each rank count (default: auto)")
    ap.add_argument("--stream-n", type=int, default=1 << 24, help="STREAM array length (default 2^24)")
    ap.add_argument("--stream-seconds", type=float, default=2.0)
    ap.add_argument("--stream-samples", type=int, default=3,
                    help="STREAM measurements per process count, interleaved; the best is kept (default 3)")
    ap.add_argument("--timeout", type=float, default=1800)


def env_for_mpi():
    env = dict(os.environ)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    return env


def parse_log_view(path):
    """Event -> (max-over-ranks seconds summed over stages, count summed over stages)."""
    times = {}
    in_events = False
    line_re = re.compile(r"^(\S+)\s+(\d+)\s+([0-9.]+)\s+([0-9.eE+-]+)\s+([0-9.]+)\s")
    with open(path, errors="replace") as f:
        for line in f:
            if line.startswith("Event ") and "Count" in line:
                in_events = True
                continue
            if line.startswith("Object Type") or line.startswith("====="):
                in_events = False
                continue
            if in_events:
                m = line_re.match(line)
                if m:
                    t, c = times.get(m.group(1), (0.0, 0))
                    times[m.group(1)] = (t + float(m.group(4)), c + int(m.group(2)))
    return times


def read_step_log(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]


def run_once(args, np_, case_args, rundir, steps):
    """One run of `steps` steps; returns dict(events, step_log, summary)."""
    os.makedirs(rundir, exist_ok=True)
    out = os.path.join(rundir, "output")
    logview = os.path.join(rundir, "log_view.txt")
    if os.path.exists(logview):
        os.remove(logview)
    cmd = ([args.mpiexec, "-n", str(np_)] + shlex.split(args.mpiexec_args) +
           [args.exe, "-options_file_yaml", args.case] + case_args +
           ["-max_steps", str(steps), "-end_time", "1e6", "-output_interval", "0", "-output_dir", out,
            "-output_overwrite", "-log_interval", "1000000", "-log_view", ":" + logview] + shlex.split(args.extra))
    with open(os.path.join(rundir, "command.txt"), "w") as f:
        f.write(" ".join(shlex.quote(c) for c in cmd) + "\n")
    with open(os.path.join(rundir, "stdout.txt"), "w") as so:
        res = subprocess.run(cmd, stdout=so, stderr=subprocess.STDOUT, env=env_for_mpi(), timeout=args.timeout)
    if res.returncode != 0:
        sys.exit("run failed (exit %d): %s\nsee %s" % (res.returncode, " ".join(cmd), os.path.join(rundir, "stdout.txt")))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return {"events": parse_log_view(logview), "step_log": read_step_log(os.path.join(out, "step_log.csv")),
            "summary": summary}


def measure(args, np_, case_args, tag):
    """Median over --repeat of per-step times with the warm-up discarded.

    Total time per step: from step_log.csv's cumulative wall_time, (wall[W+N] - wall[W]) / N.
    Per-phase time per step: -log_view event times of a (W+N)-step run minus those of a W-step
    run of the same case and rank count, over N: the warm-up steps (first neighbour lists, first
    AMG set-ups, page faults) cancel. Poisson iterations: mean over the timed steps.
    """
    w, n = args.warmup, args.steps
    reps = []
    for r in range(args.repeat):
        base = os.path.join(args.workdir, "%s_np%d_r%d" % (tag, np_, r))
        full = run_once(args, np_, case_args, base + "_full", w + n)
        warm = run_once(args, np_, case_args, base + "_warm", w) if w > 0 else None
        log = full["step_log"]
        if len(log) < w + n:
            sys.exit("%s: only %d steps were run (case ended?); lower --steps" % (tag, len(log)))
        wall_w = log[w - 1]["wall_time"] if w > 0 else 0.0
        per_step = (log[w + n - 1]["wall_time"] - wall_w) / n
        phases = {}
        for ev in EVENTS:
            t_full = full["events"].get(ev, (0.0, 0))[0]
            t_warm = warm["events"].get(ev, (0.0, 0))[0] if warm else 0.0
            phases[ev] = max(0.0, t_full - t_warm) / n
        its = statistics.mean(row["ppe_iterations"] for row in log[w:w + n])
        reps.append({"per_step": per_step, "phases": phases, "its": its})
        print("  %-8s np %2d run %d: %.4f s/step, PPE its %.1f" % (tag, np_, r + 1, per_step, its), flush=True)
    s = full["summary"]
    med = {"per_step": statistics.median(x["per_step"] for x in reps),
           "per_step_min": min(x["per_step"] for x in reps), "per_step_max": max(x["per_step"] for x in reps),
           "its": statistics.median(x["its"] for x in reps),
           "phases": {ev: statistics.median(x["phases"][ev] for x in reps) for ev in EVENTS},
           "particles": s["particles"]["total"], "fluid": s["particles"]["fluid"], "ranks": s["ranks"]}
    return med


def timing_row(m, ranks):
    """A table row of one rank count from measure()'s result: sizes, ms per step and per phase."""
    row = {"ranks": ranks, "particles": m["particles"], "particles_per_rank": m["particles"] // ranks,
           "fluid_per_rank": m["fluid"] // ranks, "step_ms": 1e3 * m["per_step"],
           "step_min_ms": 1e3 * m["per_step_min"], "step_max_ms": 1e3 * m["per_step_max"], "ppe_its": m["its"]}
    for ev in EVENTS:
        row[ev + "_ms"] = 1e3 * m["phases"][ev]
    return row


def build_stream(workdir):
    exe = os.path.join(workdir, "stream_triad")
    src = os.path.join(HERE, "stream_triad.c")
    if not os.path.isfile(exe) or os.path.getmtime(exe) < os.path.getmtime(src):
        cc = os.environ.get("CC", "cc")
        cmd = [cc, "-O3", "-march=native", "-o", exe, src]
        if subprocess.run(cmd).returncode != 0:
            cmd = [cc, "-O3", "-o", exe, src]  # compilers without -march=native
            subprocess.run(cmd, check=True)
    return exe


def stream_bandwidth(exe, nproc, n, seconds):
    """Aggregate triad bandwidth [GB/s] of nproc concurrent copies (sum of their medians)."""
    procs = [subprocess.Popen([exe, str(n), str(seconds)], stdout=subprocess.PIPE, text=True) for _ in range(nproc)]
    rates = []
    for p in procs:
        out, _ = p.communicate()
        m = re.search(r"triad_GBps ([0-9.]+) ([0-9.]+)", out)
        if p.returncode != 0 or not m:
            sys.exit("stream_triad failed: %s" % out)
        rates.append(float(m.group(1)))
    return sum(rates), rates


def stream_ceiling(args, ranks):
    """{nproc: (aggregate GB/s, ratio to 1 process)} for every rank count (and 1).

    Each count is measured --stream-samples times, the counts interleaved, and the best
    sample kept: on a virtual machine a copy is at times slowed to half its speed for
    seconds (seen on the 2-core VM: one copy alone at 6.6 GB/s, then 12.3 GB/s beside a
    second copy), and interference only ever lowers a bandwidth, so the best sample is the
    hardware's, and one slow sample of the single copy no longer inflates the ratio."""
    exe = build_stream(args.workdir)
    counts = sorted(set([1] + ranks))
    best = {n: 0.0 for n in counts}
    for k in range(max(1, args.stream_samples)):
        for n in counts:
            total, each = stream_bandwidth(exe, n, args.stream_n, args.stream_seconds)
            best[n] = max(best[n], total)
            print("  STREAM triad, %2d concurrent process(es), sample %d: %.2f GB/s in all (%s)" % (
                n, k + 1, total, ", ".join("%.2f" % e for e in each)), flush=True)
    for n in counts:
        print("  STREAM triad, %2d concurrent process(es): best %.2f GB/s" % (n, best[n]), flush=True)
    return {n: (bw, bw / best[1]) for n, bw in best.items()}


def write_table(rows, columns, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


def print_table(rows, columns, fmt):
    widths = {c: max(len(c), max(len(fmt(c, r[c])) for r in rows)) for c in columns}
    print("  ".join(c.rjust(widths[c]) for c in columns))
    for r in rows:
        print("  ".join(fmt(c, r[c]).rjust(widths[c]) for c in columns))


def fmt_value(c, v):
    if isinstance(v, float):
        if c.endswith("_ms"):
            return "%.2f" % v
        return "%.3g" % v if abs(v) < 1000 else "%.0f" % v
    return str(v)


def machine_note():
    try:
        model = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        model = "unknown CPU"
    return "%s, %d logical CPUs visible (os.cpu_count), %s" % (model, os.cpu_count() or 0, time.strftime("%Y-%m-%d"))
