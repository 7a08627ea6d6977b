"""Read mpsflume output: particle snapshots (HDF5), the XDMF index, CSV time series.

Rows of a snapshot come in rank order; `read_snapshot(..., sort_by_id=True)` sorts them
by the stable particle id so snapshots of different runs can be compared row by row.
"""
import argparse
import glob
import json
import os

import h5py
import numpy as np

KIND_NAMES = {0: "fluid", 1: "wall", 2: "dummy", 3: "wavemaker wall", 4: "wavemaker dummy"}
# owner_rank (the writing rank) is absent from files written before it was added.
FIELDS = ("position", "velocity", "pressure", "number_density", "kind", "free_surface", "permeable", "id",
          "owner_rank")


def snapshot_files(output_dir):
    """Snapshot files of a run in time order (their names sort by step)."""
    return sorted(glob.glob(os.path.join(output_dir, "step_*.h5")))


def read_snapshot(path, sort_by_id=True):
    """Return a dict of numpy arrays (the /particles datasets) plus time, step, dt."""
    with h5py.File(path, "r") as f:
        data = {name: f["particles"][name][()] for name in FIELDS if name in f["particles"]}
        data["time"] = float(f.attrs["time"])
        data["step"] = int(f.attrs["step"])
        data["dt"] = float(f.attrs["dt"])
    if sort_by_id:
        order = np.argsort(data["id"], kind="stable")
        for name in FIELDS:
            if name in data:
                data[name] = data[name][order]
    return data


def snapshot_times(output_dir):
    """(time, path) of every snapshot of a run, in time order (reads only the attributes)."""
    out = []
    for path in snapshot_files(output_dir):
        with h5py.File(path, "r") as f:
            out.append((float(f.attrs["time"]), path))
    return out


def pick_snapshot(path_or_dir, time=None, step=None):
    """A snapshot file: PATH itself if it is a file; else, in the output folder PATH, the one of
    step STEP, the one nearest simulated time TIME, or the last one."""
    if os.path.isfile(path_or_dir):
        return path_or_dir
    if step is not None:
        path = os.path.join(path_or_dir, "step_%06d.h5" % step)
        if not os.path.isfile(path):
            raise FileNotFoundError(path)
        return path
    files = snapshot_files(path_or_dir)
    if not files:
        raise FileNotFoundError("no step_*.h5 in %s" % path_or_dir)
    if time is None:
        return files[-1]
    times = snapshot_times(path_or_dir)
    return min(times, key=lambda tp: abs(tp[0] - time))[1]


def read_summary(output_dir):
    with open(os.path.join(output_dir, "summary.json")) as f:
        return json.load(f)


def read_csv(path):
    """A CSV with a header row as a dict of float arrays."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    header = lines[0].strip().split(",")
    rows = np.array([[float(v) for v in line.strip().split(",")] for line in lines[1:] if line.strip()])
    rows = rows.reshape(-1, len(header))
    return {name: rows[:, k] for k, name in enumerate(header)}


def read_step_log(output_dir):
    """step_log.csv: step, time, dt, ppe_iterations, max_velocity, particles, wall_time, kinetic_energy, potential_energy."""
    return read_csv(os.path.join(output_dir, "step_log.csv"))


def script_parser(doc):
    """The argument parser of a jobs/ script: its docstring's first paragraph as the
    description, the rest (usage examples, definitions) after the options."""
    return argparse.ArgumentParser(description=doc.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                   epilog=doc.split("\n\n", 1)[1])


def add_snapshot_args(ap):
    """SNAPSHOT (a file or an output folder) and --time / --step, as pick_snapshot takes them."""
    ap.add_argument("snapshot", help="step_NNNNNN.h5 or an output folder")
    ap.add_argument("--time", type=float, default=None, help="simulated time [s] (output folder only)")
    ap.add_argument("--step", type=int, default=None, help="step number (output folder only)")
