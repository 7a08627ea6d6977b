"""Run a short dam break, then check with pvbatch that ParaView reads its particles.xmf.

The run: input/dam_break.yaml at d0 = 10 mm to t = 0.05 s with output every 0.01 s on --np
ranks (six snapshots of 632 particles). Then xdmf_reader_check.py runs under pvbatch (no
rendering, DISPLAY removed, --force-offscreen-rendering) and asserts one ParaView time step
per step_NNNNNN.h5 file and, at each, as many points as the file has particle rows.
Exits 77 (CTest SKIP_RETURN_CODE) when --pvbatch is empty: pvbatch was not found at
configure time.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SKIP = 77


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--exe", required=True)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--pvbatch", default="", help="pvbatch executable; empty: skip")
    args = ap.parse_args()
    if not args.pvbatch or args.pvbatch.endswith("NOTFOUND"):
        print("SKIP pvbatch was not found when the build was configured (install paraview python3-paraview)")
        return SKIP
    out = os.path.join(args.workdir, "paraview_dam_break")
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml", os.path.join(ROOT, "input", "dam_break.yaml"),
           "-d0", "0.01", "-end_time", "0.05", "-output_interval", "0.01", "-output_dir", out]
    print(" ".join(cmd), flush=True)
    if subprocess.run(cmd).returncode != 0:
        print("FAIL mpsflume run")
        return 1
    files = sorted(glob.glob(os.path.join(out, "step_*.h5")))
    counts = []
    for f in files:
        with h5py.File(f, "r") as h:
            counts.append(h["particles"]["position"].shape[0])
    print("snapshots: %d, particle rows: %s" % (len(files), counts), flush=True)
    if len(files) < 2:
        print("FAIL expected several snapshots")
        return 1
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    pv = [args.pvbatch, "--force-offscreen-rendering", os.path.join(HERE, "xdmf_reader_check.py"), out,
          ",".join(str(c) for c in counts)]
    print(" ".join(pv), flush=True)
    rc = subprocess.run(pv, env=env).returncode
    return 0 if rc == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
