#!/usr/bin/env python3
"""Parameter sweep: one case folder per point of a grid of mpsflume options.

  python3 jobs/campaigns/sweep.py input/slope_permeable.yaml \
      --vary wave_height=0.08,0.10 --vary permeable_thickness=0.03,0.05 --vary permeable_cd=1.0,1.53 \
      --set d0=0.01 --out output/campaigns/slope_layer                       # write 8 case folders
  python3 jobs/campaigns/sweep.py @jobs/campaigns/example_dam_break.args --run --np 2   # run them here
  python3 jobs/campaigns/sweep.py ... --submit slurm       # one Slurm array task per point
  python3 jobs/campaigns/collect.py output/campaigns/slope_layer  # one CSV row per point, and a plot

Keys are the options database names without the leading dash, as `mpsflume -help` lists them
(`wave_height`, `permeable_cd`, ...); they are checked against that list before anything is
written. --vary KEY=V1,V2,... makes one axis of the grid (the points are the Cartesian product;
--zip pairs the axes instead); --set KEY=VALUE fixes a value for every point. A value list that
itself holds commas (gauge_x) separates its values with ';' instead: --vary gauge_x='1,2;1,3'.

Each point gets a folder <out>/pNNN-key_value-.../ with
  overrides.yaml  the point's options (the --set and --vary values), read after the base case
                  file, so they win over it;
  point.json      the point's values, the base case and the exact command;
  command.sh      the exact command: ${MPSFLUME_LAUNCH:-<launcher>} EXE -options_file_yaml BASE
                  -options_file_yaml overrides.yaml -output_dir output "$@" (the job scripts append
                  -restart FILE / -checkpoint_wall_interval S; the run's output goes to output/).
and <out>/cases.txt lists the folders in order (array task i runs line i+1), <out>/campaign.json
the whole sweep. An argument file (@FILE: one argument or option per line, # comments) can hold a
sweep spec; see jobs/campaigns/example_*.args.
"""
import argparse
import itertools
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class ArgFileParser(argparse.ArgumentParser):
    def convert_arg_line_to_args(self, line):
        line = line.strip()
        if not line or line.startswith("#"):
            return []
        return shlex.split(line)


def parse_args(argv=None):
    ap = ArgFileParser(description=__doc__.split("\n\n")[0], fromfile_prefix_chars="@",
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("base", help="base case file (input/CASE.yaml)")
    ap.add_argument("--vary", action="append", default=[], metavar="KEY=V1,V2,...", help="one axis of the sweep")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="a value for every point")
    ap.add_argument("--zip", action="store_true", help="pair the --vary lists (equal lengths) instead of the product")
    ap.add_argument("--out", default=None, help="campaign folder (default: output/campaigns/<base name>_sweep)")
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"), help="mpsflume executable")
    ap.add_argument("--np", type=int, default=2, help="ranks per point for --run and for command.sh's default launcher")
    ap.add_argument("--mpiexec", default="mpirun", help="launcher for --run and command.sh's default (default: mpirun)")
    ap.add_argument("--no-check", action="store_true", help="do not check the keys against `mpsflume -help`")
    ap.add_argument("--force", action="store_true",
                    help="replace case folders that exist (their output included); rerun finished points")
    ap.add_argument("--run", action="store_true", help="run the points here, one after the other")
    ap.add_argument("--submit", choices=["slurm", "pbs"], help="submit a job array (jobs/slurm|pbs/campaign.*)")
    ap.add_argument("--scheduler-args", default="", help="extra sbatch/qsub options, one string")
    ap.add_argument("--dry-run", action="store_true", help="with --submit: print the submit command only")
    ap.add_argument("--timeout", type=float, default=None, help="--run: abandon a point after this many seconds")
    return ap.parse_args(argv)


def split_assignment(text, what):
    if "=" not in text:
        sys.exit("%s %r: expected KEY=VALUE" % (what, text))
    key, value = text.split("=", 1)
    key = key.strip().lstrip("-")
    if not re.fullmatch(r"[A-Za-z0-9_]+", key):
        sys.exit("%s %r: bad key %r" % (what, text, key))
    return key, value.strip()


def known_keys(exe, base):
    """Option names (without '-') that `mpsflume -help` prints for this case."""
    if not os.access(exe, os.X_OK):
        sys.exit("executable %s not found: build first, or pass --exe (or --no-check)" % exe)
    res = subprocess.run([exe, "-help", "-options_file_yaml", base], capture_output=True, text=True, timeout=120)
    if res.returncode != 0:
        sys.exit("%s -help failed:\n%s" % (exe, res.stdout + res.stderr))
    return set(re.findall(r"^\s+-([A-Za-z0-9_]+)[\s:<]", res.stdout, flags=re.M))


def format_value(v):
    return re.sub(r"[^A-Za-z0-9.+-]", "_", v)


def yaml_scalar(v):
    # Quote what YAML would otherwise turn into something else (lists, maps, comments).
    return v if re.fullmatch(r"[A-Za-z0-9_.+-]+", v) else json.dumps(v)


def build_points(args):
    axes = []
    for spec in args.vary:
        key, values = split_assignment(spec, "--vary")
        sep = ";" if ";" in values else ","
        vals = [v.strip() for v in values.split(sep) if v.strip()]
        if not vals:
            sys.exit("--vary %s: no values" % spec)
        axes.append((key, vals))
    fixed = [split_assignment(s, "--set") for s in args.set]
    keys = [k for k, _ in axes]
    if len(set(keys)) != len(keys):
        sys.exit("a key is given to --vary twice")
    if args.zip:
        lengths = {len(v) for _, v in axes}
        if len(lengths) > 1:
            sys.exit("--zip needs --vary lists of equal length")
        combos = list(zip(*[v for _, v in axes])) if axes else [()]
    else:
        combos = list(itertools.product(*[v for _, v in axes])) if axes else [()]
    points = []
    for i, combo in enumerate(combos):
        varied = dict(zip(keys, combo))
        name = "p%03d" % i + "".join("-%s_%s" % (k, format_value(v)) for k, v in varied.items())
        points.append({"index": i, "name": name, "vary": varied, "set": dict(fixed)})
    return axes, fixed, points


def write_case(out, point, base, args):
    case = os.path.join(out, point["name"])
    if os.path.isdir(case):
        if not args.force:
            return case, False
        shutil.rmtree(case)
    os.makedirs(case)
    with open(os.path.join(case, "overrides.yaml"), "w") as f:
        f.write("# Sweep point %s: options read after %s (so they win over it).\n" % (point["name"], base))
        for k, v in list(point["set"].items()) + list(point["vary"].items()):
            f.write("%s: %s\n" % (k, yaml_scalar(v)))
    launcher = "%s -n %d" % (args.mpiexec, args.np)
    mps = [args.exe, "-options_file_yaml", base, "-options_file_yaml", "overrides.yaml", "-output_dir", "output"]
    command = " ".join(shlex.quote(c) for c in mps)
    with open(os.path.join(case, "command.sh"), "w") as f:
        f.write("#!/bin/bash\n")
        f.write("# Sweep point %s: %s\n" % (point["name"], " ".join("%s=%s" % kv for kv in point["vary"].items())))
        f.write("# Launcher from MPSFLUME_LAUNCH (the job scripts set it), else %s. Extra arguments are\n" % launcher)
        f.write("# appended (the job scripts add -restart FILE and -checkpoint_wall_interval S).\n")
        f.write('cd "$(dirname "$0")" || exit 1\n')
        f.write('exec ${MPSFLUME_LAUNCH:-%s} %s "$@"\n' % (launcher, command))
    os.chmod(os.path.join(case, "command.sh"), 0o755)
    record = dict(point, base=base, exe=args.exe, command="cd %s && %s %s" % (case, launcher, command))
    with open(os.path.join(case, "point.json"), "w") as f:
        json.dump(record, f, indent=2)
        f.write("\n")
    return case, True


def finished(case):
    path = os.path.join(case, "output", "summary.json")
    if not os.path.isfile(path):
        return False
    try:
        with open(path) as f:
            status = json.load(f).get("status", "completed")
    except (OSError, ValueError):
        return False
    return status == "completed"


def run_local(out, points, args):
    env = dict(os.environ)
    env["MPSFLUME_LAUNCH"] = "%s -n %d" % (args.mpiexec, args.np)
    if os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    failed = 0
    for p in points:
        case = os.path.join(out, p["name"])
        if finished(case) and not args.force:
            print("%-50s already finished, skipped" % p["name"], flush=True)
            continue
        t0 = time.time()
        with open(os.path.join(case, "log.txt"), "w") as log:
            try:
                rc = subprocess.run(["bash", os.path.join(case, "command.sh")], stdout=log, stderr=subprocess.STDOUT,
                                    env=env, timeout=args.timeout).returncode
            except subprocess.TimeoutExpired:
                rc = "timeout"
        wall = time.time() - t0
        with open(os.path.join(case, "run_status.txt"), "w") as f:
            f.write("exit %s after %.1f s\n" % (rc, wall))
        print("%-50s exit %s  %.1f s%s" % (p["name"], rc, wall, "" if rc == 0 else "  (see %s/log.txt)" % case),
              flush=True)
        failed += rc != 0
    return failed


def submit(out, n, args):
    if args.submit == "slurm":
        cmd = ["sbatch", "--array=0-%d" % (n - 1)] + shlex.split(args.scheduler_args) + [
            os.path.join(REPO, "jobs", "slurm", "campaign.sbatch"), out]
    else:
        cmd = ["qsub", "-J", "0-%d" % (n - 1), "-v", "MPSFLUME_CAMPAIGN=%s" % out] + shlex.split(args.scheduler_args) + [
            os.path.join(REPO, "jobs", "pbs", "campaign.pbs")]
    print("submit: (cd %s && %s)" % (REPO, " ".join(shlex.quote(c) for c in cmd)), flush=True)
    if args.dry_run:
        return 0
    return subprocess.run(cmd, cwd=REPO).returncode


def main(argv=None):
    args = parse_args(argv)
    base = os.path.abspath(args.base)
    if not os.path.isfile(base):
        sys.exit("base case %s not found" % args.base)
    args.exe = os.path.abspath(args.exe)
    axes, fixed, points = build_points(args)
    if not args.no_check:
        keys = known_keys(args.exe, base)
        unknown = sorted(({k for k, _ in axes} | {k for k, _ in fixed}) - keys)
        if unknown:
            sys.exit("unknown key(s) %s: not in `%s -help` (see docs/user-guide.md)" % (", ".join(unknown), args.exe))
    name = os.path.splitext(os.path.basename(base))[0]
    out = os.path.abspath(args.out or os.path.join(REPO, "output", "campaigns", name + "_sweep"))
    os.makedirs(out, exist_ok=True)
    kept = 0
    for p in points:
        _, new = write_case(out, p, base, args)
        kept += not new
    with open(os.path.join(out, "cases.txt"), "w") as f:
        f.write("".join(p["name"] + "\n" for p in points))
    with open(os.path.join(out, "campaign.json"), "w") as f:
        json.dump({"base": base, "exe": args.exe, "vary": dict(axes), "set": dict(fixed), "zip": args.zip,
                   "points": [p["name"] for p in points]}, f, indent=2)
        f.write("\n")
    print("%d point(s) in %s%s" % (len(points), out,
                                     " (%d existing folder(s) kept; --force replaces them)" % kept if kept else ""))
    for p in points:
        print("  %s" % p["name"])
    rc = 0
    if args.run:
        rc = 1 if run_local(out, points, args) else 0
    if args.submit:
        rc = rc or submit(out, len(points), args)
    return rc


if __name__ == "__main__":
    sys.exit(main())
