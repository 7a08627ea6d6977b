"""Check the Slurm and PBS job scripts in local mode (MPSFLUME_LOCAL=1) with a stand-in
executable (fake_mpsflume.sh) that has mpsflume's restart interface.

- every script in jobs/slurm, jobs/pbs and jobs/lib parses (bash -n);
- (the early-stop timer is 2 s: long enough for mpirun to start the stand-in on a busy machine;
  a signal before any step would rightly end the chain as "no progress")
- chain.sbatch and chain.pbs: the early stop signal reaches every rank through mpirun, the
  run checkpoints and exits 75, the script "resubmits" (reruns) itself with -restart and the
  newest checkpoint, and the chain stops when the run exits 0 with status "completed";
- a run that fails (exit 3) or exits 75 without writing a checkpoint stops the chain with a
  non-zero status and no rerun;
- run.sbatch / run.pbs pass the exit status on;
- campaign.sbatch / campaign.pbs run one point of a sweep written by sweep.py, restart it
  from its checkpoint after exit 75, and finish it.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FAKE = os.path.join(HERE, "fake_mpsflume.sh")
failures = []


def check(ok, message):
    print(("PASS " if ok else "FAIL ") + message, flush=True)
    if not ok:
        failures.append(message)


def run_script(script, env_extra, args=(), timeout=120):
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "PBS_", "MPSFLUME_"))}
    env.update({"MPSFLUME_LOCAL": "1", "MPSFLUME_EXE": FAKE, "MPSFLUME_CHECKPOINT_WALL": "0"})
    env.update(env_extra)
    res = subprocess.run(["bash", os.path.join(ROOT, script)] + list(args), env=env, cwd=ROOT, timeout=timeout,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log = res.stdout
    print("---- %s (exit %d)\n%s" % (script, res.returncode, "\n".join(
        line for line in log.splitlines() if line.startswith("[mpsflume-job"))), flush=True)
    return res.returncode, log


def invocations(out):
    path = os.path.join(out, "invocations.txt")
    return open(path).read().split("\n") if os.path.isfile(path) else []


def check_chain(script, work, np_):
    out = os.path.join(work, os.path.basename(script).replace(".", "_"))
    shutil.rmtree(out, ignore_errors=True)
    rc, log = run_script(script, {"MPSFLUME_OUTPUT_DIR": out, "MPSFLUME_STOP_AFTER": "2", "MPSFLUME_NP": str(np_),
                                  "FAKE_STEPS": "50", "MPSFLUME_CASE": "input/dam_break.yaml"})
    lines = [l for l in invocations(out) if l]
    starts = [l for l in lines if l.startswith("restart=")]
    signals = [l for l in lines if l.startswith("signal at step")]
    ckpts = sorted(glob.glob(os.path.join(out, "checkpoint_*.h5")))
    check(rc == 0, "%s: chain ends with exit 0" % script)
    check(len(starts) >= 2 and starts[0] == "restart=none", "%s: first job starts afresh, %d job(s) in all" % (script, len(starts)))
    check(len(signals) == len(starts) - 1, "%s: every job but the last was stopped by the early signal" % script)
    expected = ["restart=%s" % c for c in ckpts]
    check(starts[1:] == expected, "%s: each later job restarts from the newest checkpoint (%s)" % (
        script, ", ".join(os.path.basename(c) for c in ckpts)))
    check('"status": "completed"' in open(os.path.join(out, "summary.json")).read() if os.path.isfile(
        os.path.join(out, "summary.json")) else False, "%s: the case completed" % script)
    check(log.count("launch: mpirun -n %d " % np_) == len(starts), "%s: each job launched with mpirun -n %d" % (script, np_))


def check_failures(script, work):
    for fail, what in (("3", "a failing run (exit 3)"), ("75", "exit 75 without a checkpoint")):
        out = os.path.join(work, "fail_%s_%s" % (fail, os.path.basename(script).replace(".", "_")))
        shutil.rmtree(out, ignore_errors=True)
        rc, log = run_script(script, {"MPSFLUME_OUTPUT_DIR": out, "FAKE_FAIL": fail, "MPSFLUME_NP": "1",
                                      "MPSFLUME_CASE": "input/dam_break.yaml"})
        starts = [l for l in invocations(out) if l.startswith("restart=")]
        check(rc != 0 and len(starts) == 1 and "ERROR" in log,
              "%s: %s stops with exit %d after %d job(s) and an error line" % (script, what, rc, len(starts)))


def check_single(script, work):
    out = os.path.join(work, os.path.basename(script).replace(".", "_"))
    shutil.rmtree(out, ignore_errors=True)
    rc, _ = run_script(script, {"MPSFLUME_OUTPUT_DIR": out, "MPSFLUME_NP": "2", "FAKE_STEPS": "4",
                                "MPSFLUME_CASE": "input/dam_break.yaml"})
    check(rc == 0 and os.path.isfile(os.path.join(out, "summary.json")), "%s: a run that completes exits 0" % script)
    # A stop left by an earlier run of this check would be resumed, and finish early.
    shutil.rmtree(out + "_stop", ignore_errors=True)
    rc, _ = run_script(script, {"MPSFLUME_OUTPUT_DIR": out + "_stop", "MPSFLUME_NP": "2", "FAKE_STEPS": "200",
                                "MPSFLUME_STOP_AFTER": "1", "MPSFLUME_CASE": "input/dam_break.yaml"})
    check(rc == 75 and glob.glob(os.path.join(out + "_stop", "checkpoint_*.h5")),
          "%s: stopped early, it checkpoints and passes exit 75 on (got %d)" % (script, rc))


def check_sigterm(script, work):
    """PBS (and Slurm at the limit) send SIGTERM to the batch shell: it must become a checkpoint."""
    import time
    out = os.path.join(work, "sigterm_" + os.path.basename(script).replace(".", "_"))
    shutil.rmtree(out, ignore_errors=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "PBS_", "MPSFLUME_"))}
    env.update({"MPSFLUME_LOCAL": "1", "MPSFLUME_EXE": FAKE, "MPSFLUME_CHECKPOINT_WALL": "0", "MPSFLUME_NP": "2",
                "MPSFLUME_OUTPUT_DIR": out, "FAKE_STEPS": "200", "MPSFLUME_CASE": "input/dam_break.yaml"})
    proc = subprocess.Popen(["bash", os.path.join(ROOT, script)], env=env, cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(2.0)
    proc.terminate()
    log, _ = proc.communicate(timeout=60)
    check(proc.returncode == 75 and "received SIGTERM" in log and glob.glob(os.path.join(out, "checkpoint_*.h5")),
          "%s: SIGTERM to the batch shell becomes SIGUSR1 to the run, a checkpoint and exit 75 (got %d)" % (
              script, proc.returncode))


def check_campaign(work):
    camp = os.path.join(work, "campaign")
    shutil.rmtree(camp, ignore_errors=True)
    res = subprocess.run([sys.executable, os.path.join(ROOT, "jobs", "campaigns", "sweep.py"),
                          os.path.join(ROOT, "input", "dam_break.yaml"), "--vary", "d0=0.01,0.02", "--set",
                          "end_time=0.1", "--out", camp, "--exe", FAKE, "--no-check", "--np", "1"],
                         capture_output=True, text=True)
    check(res.returncode == 0 and len(open(os.path.join(camp, "cases.txt")).read().split()) == 2,
          "sweep.py writes 2 points")
    for script, index_var, args in (("jobs/slurm/campaign.sbatch", "SLURM_ARRAY_TASK_ID", [camp]),
                                    ("jobs/pbs/campaign.pbs", "PBS_ARRAY_INDEX", [])):
        index = "1" if "slurm" in script else "0"
        name = open(os.path.join(camp, "cases.txt")).read().split()[int(index)]
        out = os.path.join(camp, name, "output")
        shutil.rmtree(out, ignore_errors=True)
        rc, log = run_script(script, {index_var: index, "MPSFLUME_CAMPAIGN": camp, "MPSFLUME_NP": "2",
                                      "MPSFLUME_STOP_AFTER": "2", "FAKE_STEPS": "45"}, args)
        starts = [l for l in invocations(out) if l.startswith("restart=")]
        check(rc == 0 and len(starts) >= 2 and starts[0] == "restart=none" and starts[1].startswith("restart=" + out),
              "%s: point %s (%s) checkpointed, restarted from its checkpoint and completed (%d jobs)" % (
                  script, index, name, len(starts)))
        check(os.path.isfile(os.path.join(out, "summary.json")), "%s: point %s wrote its summary" % (script, index))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--workdir", required=True)
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    scripts = sorted(glob.glob(os.path.join(ROOT, "jobs", d, "*")) for d in ("slurm", "pbs", "lib"))
    scripts = [s for group in scripts for s in group if s.endswith((".sbatch", ".pbs", ".sh"))]
    for s in scripts:
        res = subprocess.run(["bash", "-n", s], capture_output=True, text=True)
        check(res.returncode == 0, "bash -n %s %s" % (os.path.relpath(s, ROOT), res.stderr.strip()))
    check_chain("jobs/slurm/chain.sbatch", args.workdir, 2)
    check_chain("jobs/pbs/chain.pbs", args.workdir, 2)
    check_failures("jobs/slurm/chain.sbatch", args.workdir)
    check_failures("jobs/pbs/chain.pbs", args.workdir)
    check_single("jobs/slurm/run.sbatch", args.workdir)
    check_single("jobs/pbs/run.pbs", args.workdir)
    check_sigterm("jobs/pbs/run.pbs", args.workdir)
    check_campaign(args.workdir)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all job-script checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
