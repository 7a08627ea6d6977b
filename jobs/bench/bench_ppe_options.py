#!/usr/bin/env python3
"""Poisson-solver option sets compared on a real case: time per step, CG iterations,
AMG set-up and solve seconds per step.

Each option set is run on one case at one spacing with particle output off, --warmup +
--steps steps, and again for --warmup steps alone: the per-step figures are the
difference over --steps (jobs/scaling/scaling_common.py, `measure`), so the first
neighbour lists and the first AMG set-up on a fresh matrix cancel. Sets run one after the
other, so the machine should be otherwise idle; --repeat > 1 interleaves the sets (set 1,
set 2, ..., set 1, set 2, ...) and reports medians, so slow drift of a shared machine hits
all sets alike.

The built-in sets (--sets picks some, by name; --set NAME='options' adds one):
  petsc      PETSc's BoomerAMG settings (the mpsflume default), its symmetric smoother named
  fwd_bwd    forward hybrid Gauss-Seidel going down, backward going up (one sweep each,
             the V-cycle stays symmetric), instead of a symmetric sweep each way
  fast       HMIS coarsening, ext+i interpolation, P_max 4, one level of aggressive
             coarsening, strong threshold 0.5; CG stopping on the true residual
  fast_fb    fast with fwd_bwd's smoother (the preset input/solver/fast.yaml)
  fb_l1      as fwd_bwd with hypre's l1 Gauss-Seidel (the l1 row norm of the couplings to
             other ranks added to the diagonal: convergent on any number of ranks; the
             preset input/solver/l1_smoother.yaml)
  fb_thr05   fwd_bwd with strong threshold 0.5
  fb_l1_true fb_l1 with CG stopping on the true residual

Examples (from the repository root, after cmake --build build):
  python3 jobs/bench/bench_ppe_options.py --d0 0.0005 --steps 5 --warmup 2
  python3 jobs/bench/bench_ppe_options.py --case input/slope_permeable.yaml --d0 0.0022 --sets petsc,fwd_bwd
  python3 jobs/bench/bench_ppe_options.py --set 'thr05=-pc_hypre_boomeramg_strong_threshold 0.5'
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "jobs", "scaling"))
import scaling_common as sc  # noqa: E402

FAST = ("-pc_hypre_boomeramg_coarsen_type HMIS -pc_hypre_boomeramg_interp_type ext+i -pc_hypre_boomeramg_P_max 4 "
        "-pc_hypre_boomeramg_agg_nl 1 -pc_hypre_boomeramg_strong_threshold 0.5 -ksp_norm_type unpreconditioned")
FWD_BWD = "-pc_hypre_boomeramg_relax_type_down SOR/Jacobi -pc_hypre_boomeramg_relax_type_up backward-SOR/Jacobi"


def preset(name):
    """The options of a solver preset, input/solver/NAME.yaml (flat `key: value` lines), as a command line."""
    opts = []
    with open(os.path.join(REPO, "input", "solver", name + ".yaml")) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                key, value = (part.strip() for part in line.split(":", 1))
                opts += ["-" + key, value]
    return " ".join(opts)


FB_L1 = preset("l1_smoother")
SETS = {
    "petsc": "-pc_hypre_boomeramg_relax_type_all symmetric-SOR/Jacobi",
    "fwd_bwd": FWD_BWD,
    "fast": FAST,
    "fast_fb": preset("fast"),
    "fb_l1": FB_L1,
    "fb_thr05": FWD_BWD + " -pc_hypre_boomeramg_strong_threshold 0.5",
    "fb_l1_true": FB_L1 + " -ksp_norm_type unpreconditioned",
}
COLUMNS = ["set", "particles", "ms_per_step", "us_per_particle_step", "its", "setup_ms", "solve_ms",
           "solve_us_per_particle_it", "assemble_ms", "rel_to_first"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    sc.add_common_args(ap)
    ap.set_defaults(ranks="1", repeat=1, steps=5, warmup=2)
    ap.add_argument("--d0", type=float, default=0.0005, help="particle spacing [m] (default %(default)s)")
    ap.add_argument("--sets", default="petsc,fwd_bwd,fast,fast_fb", help="built-in sets to run, comma-separated")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=OPTIONS", help="add a set (repeatable)")
    args = ap.parse_args(argv)
    args.workdir = args.workdir or "/tmp/mpsflume_ppe_options"
    os.makedirs(args.workdir, exist_ok=True)

    chosen = []
    for name in filter(None, args.sets.split(",")):
        if name not in SETS:
            sys.exit("--sets: unknown set '%s' (known: %s)" % (name, ", ".join(SETS)))
        chosen.append((name, SETS[name]))
    for s in args.set:
        if "=" not in s:
            sys.exit("--set: expected NAME=OPTIONS, got '%s'" % s)
        name, opts = s.split("=", 1)
        chosen.append((name, opts))
    ranks = [int(r) for r in args.ranks.split(",")]
    if len(ranks) != 1:
        sys.exit("--ranks: one rank count per invocation")
    np_ = ranks[0]

    print(sc.machine_note(), flush=True)
    base_extra = args.extra
    repeat, args.repeat = args.repeat, 1
    results = {name: [] for name, _ in chosen}
    for r in range(repeat):
        for name, opts in chosen:
            args.extra = (base_extra + " " + opts).strip()
            res = sc.measure(args, np_, ["-d0", repr(args.d0)], "%s_r%d" % (name, r))
            results[name].append(res)

    rows = []
    for name, _ in chosen:
        reps = sorted(results[name], key=lambda x: x["per_step"])
        med = reps[len(reps) // 2]
        n = med["particles"]
        setup, solve = med["phases"]["PPESetup"], med["phases"]["PPESolve"]
        rows.append({"set": name, "particles": n, "ms_per_step": 1e3 * med["per_step"],
                     "us_per_particle_step": 1e6 * med["per_step"] * np_ / n, "its": med["its"],
                     "setup_ms": 1e3 * setup, "solve_ms": 1e3 * solve,
                     "solve_us_per_particle_it": 1e6 * solve * np_ / (n * med["its"]) if med["its"] else 0.0,
                     "assemble_ms": 1e3 * med["phases"]["PPEAssemble"]})
    for row in rows:
        row["rel_to_first"] = row["ms_per_step"] / rows[0]["ms_per_step"]
    print()
    print("case %s, d0 %g, %d rank(s), %d timed steps after %d, median of %d" % (
        os.path.relpath(args.case, REPO), args.d0, np_, args.steps, args.warmup, repeat))
    sc.print_table(rows, COLUMNS, sc.fmt_value)
    csv_path = args.csv or os.path.join(args.workdir, "ppe_options.csv")
    sc.write_table(rows, COLUMNS, csv_path)
    print("table: %s" % csv_path)
    for name, opts in chosen:
        print("  %-8s %s" % (name, (base_extra + " " + opts).strip() or "(defaults)"))


if __name__ == "__main__":
    main()
