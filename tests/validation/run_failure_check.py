"""A run that goes wrong stops clearly, in the step it happens, and keeps what it wrote.

Cases, each on the dam break at d0 = 0.01 m (632 particles), with a snapshot every step and a
checkpoint every 2 steps so that earlier files exist when the failure comes:

- runtime failures (a table): the Poisson solve hitting -ksp_max_it 1 under an unreachable
  -ksp_rtol (step 1, also on 2 ranks: all ranks must leave together); the time step falling
  below a -dt_min set just under dt_max with a tiny -courant (step 6: dt = courant d0 / umax
  drops below 0.0005 s once umax passes 0.02 m/s); a particle leaving the domain after one
  0.05 s step from rest (it falls 12 mm, past the wall and dummy rows);
  a NaN entering the Poisson system from a -viscosity of 1e308 (step 2). Each must exit with
  a positive status other than 75, name the cause, the step, the rank and a particle, write
  diagnostic_final.h5 at the failing step, and leave every earlier snapshot and checkpoint
  complete (no .tmp left) and readable with the full particle count.
- a failed write: a full file system (a 400 kB tmpfs, when this machine lets us mount one)
  and, everywhere, a checkpoint's temporary name taken by a directory. The run must end with
  a clear error and the previous checkpoint must stay intact.
- a write that fails on one rank only (MPSFLUME_FAIL_WRITE, the I/O module's test hook: rank 1
  of 3 fails inside a snapshot, rank 2 inside a checkpoint, between two collective HDF5 calls).
  Without the ranks agreeing on the status of every dataset the others wait for it inside MPI-IO
  for ever; the run must instead end on all ranks within the timeout, name the failing rank,
  leave no file under the final name and every earlier file intact.
- summary.json that cannot be written at the end (2 ranks: all must stop with the error).
- an existing -output_dir that cannot be written (a read-only tmpfs, where mounts work).
- a damaged checkpoint (a NaN velocity, a particle moved out of the domain, edited in with
  h5py): the restart is refused before any step, naming the checkpoint and the particle, and
  the checkpoint file is left byte for byte as it was. And a restart in place whose step_log.csv
  was cut short since the checkpoint: rank 0 finds it, and all ranks must stop (2 ranks; this
  hung the others before rank 0's own work was agreed on).
- legal but senseless cases: no water (refused before any work, naming the key) and fewer
  fluid particles than ranks (2 fluid particles on 4 ranks: must run to the end).
"""
import glob
import hashlib
import os
import shutil
import subprocess
import sys

import h5py
import numpy

import run_case

args = run_case.parse_args(__doc__)
case = os.path.join(run_case.ROOT, "input", "dam_break.yaml")
base = ["-d0", "0.01", "-output_interval", "0.0005", "-checkpoint_interval", "0.001"]
failures = []
N = 632


def run(name, opts, np=1, timeout=300, env=None):
    out = os.path.join(args.workdir, "failure_" + name)
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = ([args.mpiexec, "-n", str(np)] if np > 1 else []) + [args.exe, "-options_file_yaml", case,
                                                               "-output_dir", out] + opts
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                             env=dict(os.environ, **env) if env else None)
    except subprocess.TimeoutExpired:
        return out, None, "timed out (a hang)"
    return out, res.returncode, res.stdout + res.stderr


def readable(path, n=N):
    try:
        with h5py.File(path, "r") as f:
            return f["particles/position"].shape == (n, 2) and f["particles/id"][:].size == n
    except (OSError, KeyError):
        return False


def earlier_files_intact(out, before_step, failed_write=None):
    """Every snapshot and checkpoint of a step before the failure reads back whole. A failed
    write may leave its own temporary file (the next write to that name truncates it), no other."""
    files = sorted(glob.glob(os.path.join(out, "step_*.h5")) + glob.glob(os.path.join(out, "checkpoint_*.h5")))
    files = [f for f in files if int(os.path.basename(f).split("_")[1].split(".")[0]) < before_step]
    tmp = [t for t in glob.glob(os.path.join(out, "*.tmp")) if os.path.basename(t) != "%s.h5.tmp" % failed_write]
    return files, all(readable(f) for f in files) and not tmp and os.path.exists(os.path.join(out, "step_000000.h5"))


def clear_exit(rc):
    # Positive, and never 75 (reserved for "checkpointed on signal"); 134/139 are signals via a shell.
    return rc is not None and rc > 0 and rc != 75 and rc not in (134, 139)


table = [
    ("ppe", ["-ksp_max_it", "1", "-ksp_rtol", "1e-14"], 1, 1, "The pressure Poisson solve failed: DIVERGED_ITS"),
    ("ppe_2ranks", ["-ksp_max_it", "1", "-ksp_rtol", "1e-14"], 2, 1, "The pressure Poisson solve failed: DIVERGED_ITS"),
    ("dt_min", ["-courant", "0.001", "-dt_min", "0.0005"], 1, 6, "The time step collapsed"),
    # A 50 ms first step, past the spacing's cap as well, throws the column out at once.
    # (-escaped_particles stop: the case file takes escaped water out of the run instead.)
    ("left_domain", ["-dt_max", "0.05", "-dt_max_courant", "100", "-dt_min", "1e-9", "-escaped_particles", "stop"], 1, 1,
     "A particle left the domain"),
    ("nan", ["-viscosity", "1e308"], 1, 2, "DIVERGED_NANORINF"),
]
for name, opts, np, step, cause in table:
    out, rc, text = run(name, base + opts + ["-max_steps", "20"], np)
    diag = os.path.join(out, "diagnostic_final.h5")
    diag_ok = False
    if readable(diag):
        with h5py.File(diag, "r") as f:
            # The diagnostic holds the state the failing step left: that step, or the one before
            # it where the failure is found inside the step (solve, time step).
            diag_ok = int(f.attrs["step"]) in (step, step - 1)
    files, intact = earlier_files_intact(out, step)
    named = cause in text and ("at step %d " % step) in text and "particle id" in text and "rank" in text
    run_case.check(clear_exit(rc) and named and diag_ok and intact and not os.path.exists(os.path.join(out, "summary.json")),
                   "%s on %d rank(s): exit %s, names cause/step/rank/particle: %s, diagnostic at step %d: %s, "
                   "%d earlier files intact: %s" % (name, np, rc, named, step, diag_ok, len(files), intact), failures)
    if not named:
        print(text[-3000:])

# A failed checkpoint write: its temporary name is taken by a non-empty directory.
out = os.path.join(args.workdir, "failure_write_blocked")
if os.path.isdir(out):
    shutil.rmtree(out)
os.makedirs(os.path.join(out, "checkpoint_000004.h5.tmp", "blocker"))
_, rc, text = run("write_blocked_unused", base + ["-max_steps", "10", "-output_dir", out, "-output_overwrite"])
ckpt = os.path.join(out, "checkpoint_000002.h5")
run_case.check(clear_exit(rc) and "H5Fcreate" in text and readable(ckpt)
               and not os.path.exists(os.path.join(out, "checkpoint_000004.h5")),
               "checkpoint write into a blocked name: exit %s, clear error: %s, previous checkpoint intact: %s"
               % (rc, "H5Fcreate" in text, readable(ckpt)), failures)

# A write that fails on one rank only. 60 s is some 50 times what the whole run takes: a timeout
# here is the hang this case exists to catch.
for rank, target, step in [(1, "step_000004", 4), (2, "checkpoint_000004", 4)]:
    out, rc, text = run("one_rank_" + target, base + ["-max_steps", "10"], np=3, timeout=60,
                        env={"MPSFLUME_FAIL_WRITE": "%d:%s" % (rank, target)})
    files, intact = earlier_files_intact(out, step, target)
    named = ("failed on rank %d" % rank) in text and "injected" in text
    run_case.check(clear_exit(rc) and named and intact and not os.path.exists(os.path.join(out, target + ".h5")),
                   "%s failing on rank %d of 3: exit %s (no hang), names the rank: %s, %d earlier files intact: %s"
                   % (target, rank, rc, named, len(files), intact), failures)
    if rc is None or not named:
        print(text[-3000:])

# A damaged checkpoint: its state is checked before anything bins or partitions the particles.
source = os.path.join(args.workdir, "failure_one_rank_step_000004", "checkpoint_000002.h5")
for damage, field, value, said in [("nan", "velocity", float("nan"), "non-finite"),
                                   ("outside", "position", 100.0, "outside the domain")]:
    out = os.path.join(args.workdir, "failure_damaged_checkpoint_" + damage)
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    ckpt = os.path.join(out, "checkpoint_000002.h5")
    shutil.copy(source, ckpt)
    with h5py.File(ckpt, "r+") as f:
        data = f["particles/" + field][:]
        fluid = int(numpy.flatnonzero(f["particles/kind"][:] == 0)[7])
        data[fluid, 0] = value
        f["particles/" + field][:] = data
        bad_id = int(f["particles/id"][fluid])
    with open(ckpt, "rb") as f:
        before = hashlib.sha256(f.read()).hexdigest()
    _, rc, text = run("damaged_unused", base + ["-max_steps", "10", "-output_dir", out, "-restart", ckpt], np=2)
    with open(ckpt, "rb") as f:
        unchanged = hashlib.sha256(f.read()).hexdigest() == before
    named = "cannot be continued" in text and said in text and ("particle id %d " % bad_id) in text
    run_case.check(clear_exit(rc) and named and unchanged and not glob.glob(os.path.join(out, "step_*.h5")),
                   "checkpoint with a particle %s: exit %s, names checkpoint, cause and particle %d: %s, "
                   "checkpoint unchanged: %s" % (said, rc, bad_id, named, unchanged), failures)
    if not named:
        print(text[-3000:])

out = os.path.join(args.workdir, "failure_series_cut")
if os.path.isdir(out):
    shutil.rmtree(out)
shutil.copytree(os.path.join(args.workdir, "failure_one_rank_step_000004"), out)
with open(os.path.join(out, "step_log.csv"), "r+") as f:
    f.truncate(10)
_, rc, text = run("series_cut_unused", base + ["-max_steps", "10", "-output_dir", out, "-restart",
                                               os.path.join(out, "checkpoint_000002.h5")], np=2, timeout=60)
run_case.check(clear_exit(rc) and "is shorter than" in text and "no step was run" in text,
               "restart in place with step_log.csv cut short, 2 ranks: exit %s (no hang), says so: %s"
               % (rc, "is shorter than" in text), failures)

# summary.json, written by rank 0 at the very end, cannot be written (its temporary name is a
# directory): every rank must stop with the error, and the snapshots stay whole.
out = os.path.join(args.workdir, "failure_summary_blocked")
if os.path.isdir(out):
    shutil.rmtree(out)
os.makedirs(os.path.join(out, "summary.json.tmp", "blocker"))
_, rc, text = run("summary_blocked_unused", base + ["-max_steps", "4", "-output_dir", out, "-output_overwrite"],
                  np=2, timeout=60)
run_case.check(clear_exit(rc) and "Writing summary.json" in text and readable(os.path.join(out, "step_000004.h5")),
               "summary.json not writable, 2 ranks: exit %s (no hang), says so: %s, last snapshot whole"
               % (rc, "Writing summary.json" in text), failures)

# A full file system: a tiny tmpfs where this machine allows a mount (root outside an
# unprivileged container); otherwise this case is skipped and says so.
mnt = os.path.join(args.workdir, "failure_tmpfs")
os.makedirs(mnt, exist_ok=True)
subprocess.run(["umount", mnt], capture_output=True)
mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=400k", "tmpfs", mnt], capture_output=True).returncode == 0
if mounted:
    try:
        out = os.path.join(mnt, "run")
        _, rc, text = run("tmpfs_unused", base + ["-max_steps", "100", "-output_dir", out])
        ckpts = sorted(glob.glob(os.path.join(out, "checkpoint_*.h5")))
        ok = clear_exit(rc) and "Not enough space" in text and ckpts and all(readable(c) for c in ckpts)
        run_case.check(ok, "full file system: exit %s, 'Not enough space' named: %s, %d checkpoint(s) intact"
                       % (rc, "Not enough space" in text, len(ckpts)), failures)
    finally:
        subprocess.run(["umount", mnt], capture_output=True)
    # An existing but unwritable -output_dir (root writes anywhere else): a read-only mount.
    subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", mnt], capture_output=True, check=True)
    try:
        _, rc, text = run("readonly_unused", ["-d0", "0.01", "-max_steps", "1", "-output_dir", mnt])
        run_case.check(clear_exit(rc) and "is not writable" in text,
                       "read-only -output_dir: exit %s, says it is not writable" % rc, failures)
    finally:
        subprocess.run(["umount", mnt], capture_output=True)
else:
    print("SKIP full and read-only file systems: cannot mount a tmpfs here (not root, or an unprivileged container)")

# Legal but senseless: no water at all is refused, naming the key.
_, rc, text = run("no_water", ["-d0", "0.01", "-case", "tank", "-water_depth", "0", "-max_steps", "3"])
run_case.check(clear_exit(rc) and "-water_depth = 0. is out of range" in text,
               "no water: exit %s, names -water_depth" % rc, failures)
_, rc, text = run("no_fluid_row", ["-d0", "0.01", "-case", "tank", "-water_depth", "0.001", "-max_steps", "3"])
run_case.check(clear_exit(rc) and "holds no particle" in text,
               "water shallower than half a spacing: exit %s, says the water holds no particle" % rc, failures)
# Fewer fluid particles than ranks: a 2 x 1 water body (d0 = 0.1 m) on 4 ranks runs to the end.
out, rc, text = run("tiny_4ranks", ["-d0", "0.1", "-case", "tank", "-tank_width", "0.2", "-tank_height", "0.2",
                                    "-water_depth", "0.1", "-max_steps", "5", "-output_interval", "0"], np=4)
run_case.check(rc == 0 and os.path.exists(os.path.join(out, "summary.json")),
               "2 fluid particles on 4 ranks: exit %s, completed" % rc, failures)
sys.exit(1 if failures else 0)
