"""Randomly mutated case files never crash or hang the executable.

Each run takes one of the dam_break, hydrostatic and slope_permeable case files at a coarse
spacing, flattens it to `key: value` lines, applies one to three mutations (a key dropped, a
value set to zero, a negative, NaN, an infinity, a huge or tiny number, a word, an empty
value or a list; an unknown key; a line of broken YAML) and runs it for -max_steps 3.

A run passes when it finishes (exit 0) or stops with a clear error: a positive exit status
other than 75 (reserved for "checkpointed on signal") and the handler's "mpsflume error:"
line on stderr. It fails on a signal (negative status, or 134/139 from a shell), on any
other output of failure, and on a hang: the per-run timeout is 60 s. A normal run takes
about 0.1 s of CPU; on two cores shared with niced-up background simulations its wall time
was seen up to 10 s, so only a run that does not end reaches 60 s.
-max_particles 10000 on the command line keeps a legal but large mutated geometry (d0 back
at its 0.005 m default, or divided by 10) an immediate error rather than a run of minutes;
it is five times the largest coarse base case (the slope: 2000 particles, whose bounding box
the estimate counts, about 5000 lattice nodes).

The seed is printed; rerun a failure with --seed S --count N (and --only K to rerun mutation
K alone). The default count, 200, run 4 at a time (each waits on MPI start-up more than it
computes), keeps the test near a minute on two cores.
"""
import argparse
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--exe", required=True)
ap.add_argument("--mpiexec", default="mpiexec")
ap.add_argument("--np", type=int, default=1, help="parallel runs (each on one rank)")
ap.add_argument("--workdir", required=True)
ap.add_argument("--seed", type=int, default=None)
ap.add_argument("--count", type=int, default=200)
ap.add_argument("--only", type=int, default=None)
ap.add_argument("--timeout", type=float, default=60.0)
args = ap.parse_args()

seed = args.seed if args.seed is not None else int(time.time()) % 1000000
print("fuzz seed %d, %d mutated case files (rerun: --seed %d --count %d)" % (seed, args.count, seed, args.count),
      flush=True)

# Coarse spacings: a few hundred to a few thousand particles, well under a second per run.
BASES = {"dam_break.yaml": "0.01", "hydrostatic.yaml": "0.02", "slope_permeable.yaml": "0.02"}


def flatten(path):
    """The case files' YAML subset (nested maps of scalars) as ordered (flat key, value) pairs."""
    out, stack = [], []
    for raw in open(path):
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        indent = len(line) - len(line.lstrip())
        key, _, value = line.strip().partition(":")
        while stack and stack[-1][0] >= indent:
            stack.pop()
        value = value.strip()
        if value == "":
            stack.append((indent, key))
        else:
            out.append(("_".join([k for _, k in stack] + [key]), value))
    return out


VALUES = ["0", "-1", "-0.5", "nan", "NaN", "inf", "-inf", "1e300", "-1e300", "1e-300", "1e-12", "abc", "''",
          "[1, 2]", "true", "99999999999", "1.5", "2", "0.5", "1e6", "-1e-9", "0x10", "1,2,3"]
WORDS = ["tank", "dam_break", "flume", "none", "cnoidal", "solitary", "min", "mixed", "yes", "no"]


def mutate(pairs, rng):
    pairs = list(pairs)
    notes = []
    for _ in range(rng.randint(1, 3)):
        r = rng.random()
        k = rng.randrange(len(pairs))
        key, value = pairs[k]
        if value is None:
            continue
        if r < 0.15:
            notes.append("drop %s" % key)
            del pairs[k]
        elif r < 0.2:
            notes.append("unknown key")
            pairs.append(("fuzz_unknown_%d" % rng.randrange(100), "1"))
        elif r < 0.23:
            notes.append("broken yaml")
            pairs.append(("broken: [1, 2", None))
        else:
            try:
                x = float(value.split(",")[0])
                # Half the changes scale a number within reach of its range, so that runs get
                # past the option checks into the set-up and the time loop.
                if rng.random() < 0.5:
                    choices = [repr(x * f) for f in (0.1, 0.3, 0.5, 0.9, 1.1, 2, 3, 10)]
                else:
                    choices = VALUES + [repr(x * f) for f in (100, 0.01, -1)] + WORDS
            except ValueError:
                choices = VALUES + WORDS
            new = rng.choice(choices)
            notes.append("%s: %s -> %s" % (key, value, new))
            pairs[k] = (key, new)
        if not pairs:
            pairs.append(("case", "tank"))
    return pairs, notes


def write_case(path, pairs):
    with open(path, "w") as f:
        for key, value in pairs:
            f.write(key + "\n" if value is None else "%s: %s\n" % (key, value))


rng = random.Random(seed)
jobs = []
bases = {name: flatten(os.path.join(ROOT, "input", name)) for name in BASES}
for name, d0 in BASES.items():
    bases[name] = [(k, d0 if k == "d0" else v) for k, v in bases[name]]
for n in range(args.count):
    name = rng.choice(sorted(BASES))
    pairs, notes = mutate(bases[name], rng)
    jobs.append((n, name, pairs, notes))

work = os.path.join(args.workdir, "fuzz")
if os.path.isdir(work):
    shutil.rmtree(work)
os.makedirs(work)


def run(job):
    n, name, pairs, notes = job
    case = os.path.join(work, "case_%03d.yaml" % n)
    write_case(case, pairs)
    out = os.path.join(work, "out_%03d" % n)
    cmd = [args.exe, "-options_file_yaml", case, "-output_dir", out, "-max_steps", "3", "-max_particles", "10000"]
    t0 = time.time()
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return n, name, notes, None, "timed out after %.0f s (a hang)" % args.timeout, time.time() - t0
    rc, err = res.returncode, res.stdout + res.stderr
    problem = None
    if rc < 0 or rc in (134, 136, 139):
        problem = "killed by a signal (exit %d)" % rc
    elif rc == 75:
        problem = "exit 75 is reserved for a checkpoint on a signal"
    elif rc > 0 and "mpsflume error:" not in err:
        problem = "exit %d without a clear error message" % rc
    elif rc == 0 and "Done:" not in err:
        problem = "exit 0 without finishing"
    if problem is None:
        shutil.rmtree(out, ignore_errors=True)
        os.remove(case)
    return n, name, notes, rc, problem, time.time() - t0, (err.strip().splitlines() or [""])[-1] if problem else ""


selected = [j for j in jobs if args.only is None or j[0] == args.only]
failures = 0
outcomes = {"completed": 0, "error": 0}
t_start = time.time()
with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.np)) as pool:
    for result in pool.map(run, selected):
        n, name, notes, rc, problem, wall = result[:6]
        if problem:
            failures += 1
            print("FAIL mutation %d (%s; %s): %s; case file kept: %s\n     %s"
                  % (n, name, ", ".join(notes), problem, os.path.join(work, "case_%03d.yaml" % n),
                     result[6] if len(result) > 6 else ""), flush=True)
        else:
            outcomes["completed" if rc == 0 else "error"] += 1
print("%d runs in %.1f s: %d completed, %d stopped with a clear error, %d failures (seed %d)"
      % (len(selected), time.time() - t_start, outcomes["completed"], outcomes["error"], failures, seed))
sys.exit(1 if failures else 0)
