"""jobs/post/breaker_report.py on two made-up flume runs (no solver run).

1. A run whose detector counted an overhang (summary.json "first_overhang" at t = 3.10 s):
   its breaker time must be that time, even though its breaker.csv holds more covered air
   at another time; the snapshot drawn must be the nearest one (t = 3.09 s of 3.00, 3.09,
   3.13 s), and the report must print the touchdown, "plunging: yes" and the runup.
2. A run without one: its breaker time must be the breaker.csv row with the most covered
   air after t = 2 s with the jet tip between the toe and 0.5 m past the still-water
   shoreline, taken from this run's own "flume" record (toe 0.6 m, slope 0.08: shoreline
   3.1 m), so larger counts before 2 s, seaward of the toe (x = 0.55 m, which a toe of
   0.5 m would admit) and past 3.6 m must be passed over, and the answer at x = 3.35 m
   (past 3.0 m, where the usual flume's limit would drop it) must be found; of two rows
   with the same count, the earlier.
3. --out writes a PNG with one panel per run, titled with the source of the breaker time
   and the snapshot's time, windowed around the breaker point; a folder without
   summary.json is refused with a message.
"""
import contextlib
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "jobs", "post", "breaker_report.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

import breaker_report as brp  # noqa: E402

failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def write_snapshot(run, t, flume, d0=0.01):
    """A sloping bed (wall row and a dummy row under it) with water to y = 0.2 m over it, the
    layout src/io/hdf5_particles.cpp writes."""
    xs = np.arange(0.0, 4.0, d0)
    bed = np.where(xs < flume["x_toe"], 0.0, (xs - flume["x_toe"]) * flume["slope"])
    pos, kind = [], []
    for x, b in zip(xs, bed):
        pos += [(x, b - d0), (x, b - 2 * d0)]
        kind += [1, 2]
        for y in np.arange(b, flume["still_water_depth"], d0):
            pos.append((x, y))
            kind.append(0)
    pos = np.array(pos, float)
    kind = np.array(kind, np.int32)
    n = len(pos)
    step = int(round(t * 1000))
    with h5py.File(os.path.join(run, "step_%06d.h5" % step), "w") as f:
        f.attrs["time"] = t
        f.attrs["step"] = step
        f.attrs["dt"] = 0.001
        f.attrs["options"] = "-case flume -d0 %g" % d0
        g = f.create_group("particles")
        order = np.random.default_rng(step).permutation(n)  # file order is rank order, not id order
        g["position"] = pos[order]
        g["velocity"] = np.zeros((n, 2))[order]
        g["pressure"] = np.zeros(n)
        g["number_density"] = np.full(n, 6.5)
        g["kind"] = kind[order]
        g["free_surface"] = np.zeros(n, np.uint8)
        g["permeable"] = np.zeros(n, np.uint8)
        g["id"] = np.arange(n, dtype=np.int64)[order]
        g["owner_rank"] = np.zeros(n, np.int32)


def make_run(run, case, flume, breaker, runup, rows, times):
    os.makedirs(run)
    summary = {"case": case, "case_type": "flume", "d0": 0.01, "simulated_time": 3.6, "status": "completed",
               "flume": flume, "breaker": breaker, "max_runup": runup}
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(run, "breaker.csv"), "w") as f:
        f.write("time,covered_air_cells,jet_tip_x,jet_tip_y,pocket_cells,pocket_front_x,pocket_y,"
                "splash_particles,body_cells\n")
        for t, cells, x in rows:
            tip = ("%g,%g" % (x, 0.25)) if cells else "nan,nan"
            f.write("%.6f,%d,%s,0,nan,nan,0,3000\n" % (t, cells, tip))
    for t in times:
        write_snapshot(run, t, flume)


def quiet_rows(t0, t1):
    return [(t, 0, 0.0) for t in np.arange(t0, t1, 0.1)]


tmp = tempfile.mkdtemp(prefix="breaker_report_")
imp, perm = os.path.join(tmp, "slope_impermeable"), os.path.join(tmp, "slope_permeable")
flume_imp = {"x_toe": 0.5, "slope": 0.1, "still_water_depth": 0.2, "permeable_thickness": 0.0}
ev = lambda t, x, y: {"time": t, "x": x, "y": y}  # noqa: E731
make_run(imp, "slope_impermeable", flume_imp,
         {"cell": 0.02, "min_cells": 3, "window": 1.0, "jet": True, "touchdown": True, "plunging": True,
          "first_overhang": ev(3.1004, 2.35, 0.25), "jet_emission": ev(3.1004, 2.35, 0.25),
          "jet_touchdown": ev(3.1808, 2.48, 0.2167), "overhangs": [ev(3.1004, 2.35, 0.25)]},
         {"elevation": 0.0488, "time": 3.66, "shoreline_x": 2.80},
         quiet_rows(0.0, 3.0) + [(3.1004, 3, 2.35), (3.30, 9, 2.60)], [0.0, 3.0, 3.09, 3.13])
flume_perm = {"x_toe": 0.6, "slope": 0.08, "still_water_depth": 0.2, "permeable_thickness": 0.05}
make_run(perm, "slope_permeable", flume_perm,
         {"cell": 0.02, "min_cells": 3, "window": 1.0, "jet": False, "touchdown": False, "plunging": False,
          "overhangs": []},
         {"elevation": 0.0381, "time": 3.47, "shoreline_x": 3.40},
         quiet_rows(0.0, 1.5) + [(1.5, 9, 2.30),        # before 2 s
                                 (2.5, 7, 0.55),        # seaward of the toe
                                 (3.2, 6, 3.70),        # more than 0.5 m past the shoreline
                                 (3.33, 2, 3.35),       # the answer
                                 (3.40, 1, 3.40),
                                 (3.45, 2, 2.90)],      # as many cells, later
         [0.0, 3.30, 3.34, 3.40])

# 1 and 2: the breaker times, straight from the function.
bt = brp.breaker_time(imp)
check(bt["source"] == "first_overhang" and abs(bt["time"] - 3.1004) < 1e-9 and bt["x"] == 2.35,
      "impermeable: breaker time from first_overhang (%s, t = %.4f s, x = %.2f m)" % (bt["source"], bt["time"], bt["x"]))
bt = brp.breaker_time(perm)
check(bt["source"] == "covered_air" and abs(bt["time"] - 3.33) < 1e-9 and abs(bt["x"] - 3.35) < 1e-9
      and bt["cells"] == 2,
      "permeable: breaker time from breaker.csv on the slope after 2 s (%s, t = %.4f s, x = %.2f m, %s cells)"
      % (bt["source"], bt["time"], bt["x"], bt.get("cells")))

# The printed report and the figure, in this process so the figure can be inspected.
png = os.path.join(tmp, "breaker.png")
buf = io.StringIO()
with contextlib.redirect_stdout(buf):
    rc = brp.main([imp, perm, "--out", png])
out = buf.getvalue()
print(out)
check(rc == 0, "main returns 0")
blocks = out.split(perm + " (")
check(len(blocks) == 2 and blocks[0].startswith(imp + " ("), "one report per run, in the order given")
a, b = blocks[0], blocks[-1]
check("breaker time:   t = 3.100 s (first overhang)" in a, "impermeable: prints the first-overhang breaker time")
check("snapshot:       step_003090.h5, t = 3.090 s" in a, "impermeable: nearest snapshot t = 3.09 s")
check("jet touchdown:  t = 3.181 s, x = 2.480 m" in a and "plunging:       yes" in a,
      "impermeable: prints the touchdown and plunging: yes")
check("max runup:      4.9 cm at t = 3.660 s (shoreline x = 2.800 m)" in a, "impermeable: prints the runup")
check("first overhang: none counted" in b and "plunging:       no" in b, "permeable: no overhang, plunging: no")
check("breaker time:   t = 3.330 s (most covered air on the slope after t = 2 s: 2 cells at x = 3.350 m)" in b,
      "permeable: prints the breaker.csv breaker time")
check("snapshot:       step_003340.h5, t = 3.340 s" in b, "permeable: nearest snapshot t = 3.34 s")
check("max runup:      3.8 cm at t = 3.470 s (shoreline x = 3.400 m)" in b, "permeable: prints the runup")

# 3: the figure.
fig = plt.gcf()
titles = [ax.get_title() for ax in fig.axes]
check(len(fig.axes) == 2, "two panels (%d)" % len(fig.axes))
check(len(titles) == 2 and titles[0].startswith("impermeable: first overhang t = 3.10 s")
      and "snapshot t = 3.090 s" in titles[0], "impermeable panel title: %r" % (titles[:1],))
check(len(titles) == 2 and titles[1].startswith("permeable: no counted overhang; largest covered air at t = 3.33 s")
      and "snapshot t = 3.340 s" in titles[1], "permeable panel title: %r" % (titles[1:],))
if len(fig.axes) == 2:
    for ax, x in zip(fig.axes, (2.35, 3.35)):
        x0, x1 = ax.get_xlim()
        pts = np.concatenate([c.get_offsets() for c in ax.collections])
        check(x0 < x < x1 and x1 - x0 < 1.0 and len(pts) > 100 and pts[:, 0].min() >= x0 - 0.011
              and pts[:, 0].max() <= x1 + 0.011,
              "panel window %.2f-%.2f m around x = %.2f m, %d particles drawn, all near it" % (x0, x1, x, len(pts)))
plt.close("all")
with open(png, "rb") as f:
    magic = f.read(8)
check(magic == b"\x89PNG\r\n\x1a\n", "%s is a PNG" % png)
img = mpimg.imread(png)
# Blue fluid markers: a blank or fluid-less figure would have none.
blue = (img[..., 2] > 0.5) & (img[..., 0] < 0.3)
check(img.shape[0] > 300 and img.shape[1] > 600 and blue.sum() > 1000,
      "PNG %dx%d with %d fluid-coloured pixels" % (img.shape[1], img.shape[0], blue.sum()))

# The script on its own, as setup.sh runs it; and a folder that is not a finished run.
proc = subprocess.run([sys.executable, SCRIPT, perm, imp], capture_output=True, text=True)
check(proc.returncode == 0 and proc.stdout.index(perm) < proc.stdout.index(imp) and "wrote" not in proc.stdout,
      "command line without --out: rc %d, reports in the order given, no figure" % proc.returncode)
empty = os.path.join(tmp, "empty")
os.makedirs(empty)
proc = subprocess.run([sys.executable, SCRIPT, empty], capture_output=True, text=True)
check(proc.returncode != 0 and "no summary.json" in proc.stderr,
      "a folder without summary.json: rc %d, %r" % (proc.returncode, proc.stderr.strip()))

if failures:
    print("%d check(s) failed (files in %s)" % (len(failures), tmp))
    sys.exit(1)
shutil.rmtree(tmp)
print("all checks passed")
