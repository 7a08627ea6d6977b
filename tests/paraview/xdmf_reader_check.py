"""Run by pvbatch: open particles.xmf with ParaView's XDMF reader and check it against the run.

Usage: pvbatch xdmf_reader_check.py OUTPUT_DIR

Checks that ParaView (paraview.simple, no rendering) reads the time series: one time step per
step_NNNNNN.h5 file with the times of their `time` attributes, and at every time step as many
points as the snapshot has particles, with the point arrays of the output contract. Exit 0 when
all checks pass, 1 otherwise.
"""
import glob
import os
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, XDMFReader  # noqa: F401  (XDMFReader: the Xdmf2 reader)

ARRAYS = ("velocity", "pressure", "number_density", "kind", "free_surface", "permeable", "id", "owner_rank")


def main():
    out = sys.argv[1]
    xmf = os.path.join(out, "particles.xmf")
    snapshots = sorted(glob.glob(os.path.join(out, "step_*.h5")))
    failures = []

    def check(ok, message):
        print(("PASS " if ok else "FAIL ") + message, flush=True)
        if not ok:
            failures.append(message)

    # Particle counts and times from the HDF5 files themselves, read through ParaView's own
    # Python (h5py may not be importable in pvbatch's interpreter), so from the XDMF text:
    # each <Grid> names its file and its NumberOfElements.
    import re
    text = open(xmf).read()
    grids = re.findall(r'<Time Value="([^"]+)"/>\s*<Topology[^>]*NumberOfElements="(\d+)"', text)
    files = re.findall(r'>(step_\d+\.h5):/particles/position<', text)
    check(len(grids) == len(snapshots) and [os.path.basename(s) for s in snapshots] == files,
          "particles.xmf indexes the %d step_*.h5 files in order (found %d grids)" % (len(snapshots), len(grids)))
    expected_counts = [int(n) for _, n in grids]
    expected_times = [float(t) for t, _ in grids]
    if len(sys.argv) > 2:
        # The test passes the counts it read with h5py: the XDMF must agree with the data.
        h5_counts = [int(v) for v in sys.argv[2].split(",")]
        check(h5_counts == expected_counts, "XDMF NumberOfElements equal the HDF5 row counts %s" % h5_counts)

    reader = XDMFReader(FileNames=[xmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    check(len(times) == len(snapshots), "ParaView sees %d time steps, one per output (%d)" % (len(times), len(snapshots)))
    check(all(abs(a - b) <= 1e-9 * max(1.0, abs(b)) for a, b in zip(times, expected_times)),
          "time step values equal the outputs' times")
    for k, t in enumerate(times):
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        # The Xdmf2 reader gives a multiblock for a temporal collection on some builds.
        if data.IsA("vtkMultiBlockDataSet"):
            data = data.GetBlock(0)
        n = data.GetNumberOfPoints()
        names = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
        ok = k < len(expected_counts) and n == expected_counts[k]
        check(ok, "t = %g: %d points, particle count %s" % (t, n, expected_counts[k] if k < len(expected_counts) else "?"))
        missing = [a for a in ARRAYS if a not in names]
        check(not missing, "t = %g: point arrays present (missing: %s)" % (t, ", ".join(missing) or "none"))
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all ParaView checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
