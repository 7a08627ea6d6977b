"""Output cost: bytes and seconds per particle file against the cost of a time step.

Runs the dam break (input/dam_break.yaml) at a given d0 for a few steps with one snapshot
per step, on each rank count given, and prints from summary.json and the files: particles,
bytes per particle in a snapshot, seconds per output (the Output event, max over ranks),
seconds per step without output, and their ratio.

  .venv/bin/python jobs/bench/bench_output.py --d0 0.00014 --np 1 2 --steps 3

d0 = 0.00014 m gives about 10^6 particles; a few steps suffice.
"""
import argparse
import glob
import json
import os
import shutil
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpsflume"))
ap.add_argument("--mpiexec", default="mpiexec")
ap.add_argument("--d0", type=float, default=0.00014)
ap.add_argument("--np", type=int, nargs="+", default=[1, 2])
ap.add_argument("--steps", type=int, default=3)
ap.add_argument("--workdir", default=os.path.join(ROOT, "output", "bench_output"))
args = ap.parse_args()

env = dict(os.environ)
env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
print("%6s %10s %12s %12s %12s %8s" % ("ranks", "particles", "bytes/part", "s/output", "s/step", "ratio"))
for n in args.np:
    out = os.path.join(args.workdir, "np%d" % n)
    shutil.rmtree(out, ignore_errors=True)
    # dt_max is fixed so every output interval is exactly one step.
    cmd = [args.mpiexec, "-n", str(n), args.exe, "-options_file_yaml", os.path.join(ROOT, "input", "dam_break.yaml"),
           "-d0", str(args.d0), "-max_steps", str(args.steps), "-dt_max", "1e-5", "-courant", "1",
           "-output_interval", "1e-5", "-output_dir", out]
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    files = sorted(glob.glob(os.path.join(out, "step_*.h5")))
    total = s["particles"]["total"]
    size = sum(os.path.getsize(f) for f in files) / len(files)
    t_out = s["phase_seconds"]["output"] / max(1, s["outputs"])
    # The step's phases (set-up and output excluded).
    step_phases = [v for k, v in s["phase_seconds"].items() if k not in ("output", "rebalance")]
    t_step = sum(step_phases) / max(1, s["steps"])
    print("%6d %10d %12.1f %12.3f %12.3f %8.2f" % (n, total, size / total, t_out, t_step, t_out / t_step))
