#!/usr/bin/env python3
"""Vorticity of the fluid particles of one snapshot, a map of it and the circulation near the bed.

  .venv/bin/python jobs/post/vorticity.py output/slope_impermeable --time 3.2 --xlim 1.8 3.0 --out vort.png
  .venv/bin/python jobs/post/vorticity.py output/dam_break --time 0.3 --json vort.json
  .venv/bin/python jobs/post/vorticity.py output/slope_impermeable --series 2.9 4.5 --xlim 2.2 3.2 --out circ.png

SNAPSHOT is a step_NNNNNN.h5 file or an output folder (--time / --step pick the snapshot,
default the last).

The velocity gradient of particle i is taken from its fluid neighbours j within
--re (in d0, default 4.1) with the MPS weight w = re/r - 1, corrected by the inverse of
the neighbourhood's moment matrix
M_i = sum_j w r_ij r_ij^T / |r_ij|^2:

    grad u_i = M_i^-1 sum_j w (u_j - u_i) r_ij / |r_ij|^2,   omega_i = dv/dx - du/dy.

Uncorrected, the MPS gradient (d/n0) sum_j ... is exact for a linear field only inside a
full neighbourhood; next to the free surface, where the breaker's vortices live, it
would understate the vorticity by the missing neighbours' share. With M_i^-1 a linear
velocity field gives its exact vorticity at every particle with neighbours in two
directions (tests/jobs/vorticity_check.py). Walls and dummies are left out of the sums:
the wall particles are at rest, and using them would add the bed's shear layer, which
the solver does not resolve as a boundary layer, to every near-bed circulation. A
particle whose neighbours lie on a line (a splash droplet, a jet tip) gets NaN.

Why 4.1 d0 (the Laplacian's radius) and not the gradient's 2.1 d0: the particles' jitter
alone gives an RMS vorticity of 11.5 1/s over 2.1 d0 (1 % of the particles above 33 1/s)
in the nearly calm water of the paper's impermeable slope at t = 0.8 s (d0 = 5 mm), and
6.7 1/s (20 1/s) over 4.1 d0, against the 30-50 1/s of the water under a breaking bore.

omega > 0 is anticlockwise (x to the right, y up): the roller of a wave that breaks
towards +x turns clockwise, omega < 0.

For a flume case (summary.json has "flume"), --near-bed H also sums omega d0^2 (each
particle's share of the area) over the fluid above the bed (or above the permeable
layer's surface) by less than H metres, separately for each sign, within --xlim: the
circulation of the near-bed flow, the measured form of the paper's "large horizontal
vortex near the bottom under the bore front". --series T0 T1 does that for every
snapshot of the output folder between T0 and T1 s instead of drawing one: a CSV (--csv)
of time, clockwise and anticlockwise circulation and particles in the band, and their
plot (--out).
"""
import json
import os
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsflume_read as mr  # noqa: E402


DEFAULT_RE = 4.1  # neighbour radius in d0; see the module's text


def particle_vorticity(pos, vel, re):
    """omega at each of the given particles, from the others within re (all of them fluid)."""
    n = len(pos)
    omega = np.full(n, np.nan)
    if n < 3:
        return omega
    pairs = cKDTree(pos).query_pairs(re, output_type="ndarray")
    if len(pairs) == 0:
        return omega
    i = np.concatenate([pairs[:, 0], pairs[:, 1]])
    j = np.concatenate([pairs[:, 1], pairs[:, 0]])
    r = pos[j] - pos[i]
    r2 = np.einsum("ij,ij->i", r, r)
    keep = r2 > 0.0
    i, j, r, r2 = i[keep], j[keep], r[keep], r2[keep]
    w = re / np.sqrt(r2) - 1.0
    f = w / r2
    mxx = np.bincount(i, f * r[:, 0] * r[:, 0], n)
    mxy = np.bincount(i, f * r[:, 0] * r[:, 1], n)
    myy = np.bincount(i, f * r[:, 1] * r[:, 1], n)
    du = vel[j] - vel[i]
    # Only dv/dx and du/dy enter the vorticity: b = sum f du r, grad = M^-1 b.
    bux = np.bincount(i, f * du[:, 0] * r[:, 0], n)
    buy = np.bincount(i, f * du[:, 0] * r[:, 1], n)
    bvx = np.bincount(i, f * du[:, 1] * r[:, 0], n)
    bvy = np.bincount(i, f * du[:, 1] * r[:, 1], n)
    det = mxx * myy - mxy * mxy
    # A neighbourhood on (nearly) one line has det ~ 0 against the square of its trace;
    # its gradient across the line is undetermined.
    ok = det > 1e-3 * (0.5 * (mxx + myy)) ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        dudy = (mxx * buy - mxy * bux) / det
        dvdx = (myy * bvx - mxy * bvy) / det
        omega[ok] = (dvdx - dudy)[ok]
    return omega


def fluid_vorticity(data, d0, re_over_d0=DEFAULT_RE):
    """omega of every particle of a snapshot (NaN for non-fluid and undetermined ones)."""
    fluid = data["kind"] == 0
    omega = np.full(len(fluid), np.nan)
    omega[fluid] = particle_vorticity(data["position"][fluid], data["velocity"][fluid], re_over_d0 * d0)
    return omega


def bed_height(flume, x):
    """The impermeable bed, or the permeable layer's surface where there is one (the slope)."""
    return np.where(x <= flume["x_toe"], 0.0, flume["slope"] * (x - flume["x_toe"]))


def near_bed_circulation(data, omega, d0, flume, xlim, height):
    """Circulation of each sign (m^2/s) of the fluid within `height` above the bed, x in xlim."""
    pos = data["position"]
    above = pos[:, 1] - bed_height(flume, pos[:, 0])
    m = ((data["kind"] == 0) & np.isfinite(omega) & (pos[:, 0] > xlim[0]) & (pos[:, 0] < xlim[1]) &
         (above > 0.0) & (above < height))
    if "permeable" in data:
        m &= data["permeable"] == 0
    area = d0 * d0
    o = omega[m]
    return {"clockwise": float(area * o[o < 0].sum()), "anticlockwise": float(area * o[o > 0].sum()),
            "particles": int(m.sum()), "xlim": list(map(float, xlim)), "height": float(height)}


def d0_from_options(path):
    """-d0 from the options text stored with the snapshot, the last one given (None if absent)."""
    import h5py
    with h5py.File(path, "r") as f:
        text = f.attrs.get("options", b"")
    words = (text.decode() if isinstance(text, bytes) else str(text)).split()
    found = [words[k + 1] for k in range(len(words) - 1) if words[k] == "-d0"]
    return float(found[-1]) if found else None


def main(argv=None):
    ap = mr.script_parser(__doc__)
    mr.add_snapshot_args(ap)
    ap.add_argument("--d0", type=float, default=None, help="particle spacing, m (default: the run's summary.json)")
    ap.add_argument("--re", type=float, default=DEFAULT_RE, help="neighbour radius in d0 (default: %(default)s)")
    ap.add_argument("--xlim", type=float, nargs=2, default=None)
    ap.add_argument("--ylim", type=float, nargs=2, default=None)
    ap.add_argument("--vmax", type=float, default=40.0, help="colour scale limit, 1/s (default: %(default)s)")
    ap.add_argument("--near-bed", type=float, default=0.02, help="near-bed layer for the circulation, m (flume cases)")
    ap.add_argument("--width", type=float, default=8.0)
    ap.add_argument("--dpi", type=int, default=110)
    ap.add_argument("--out", default="vorticity.png")
    ap.add_argument("--json", default=None, help="also write the figures printed to this file")
    ap.add_argument("--series", type=float, nargs=2, default=None, metavar=("T0", "T1"),
                    help="near-bed circulation of every snapshot from T0 to T1 s (an output folder of a flume case)")
    ap.add_argument("--csv", default="vorticity_series.csv", help="the --series table (default: %(default)s)")
    args = ap.parse_args(argv)
    if args.series:
        return series(ap, args)

    path = mr.pick_snapshot(args.snapshot, args.time, args.step)
    folder = os.path.dirname(os.path.abspath(path))
    summary = mr.read_summary(folder) if os.path.exists(os.path.join(folder, "summary.json")) else {}
    data = mr.read_snapshot(path)
    d0 = args.d0 or summary.get("d0") or d0_from_options(path)
    if not d0:
        ap.error("no d0: give --d0 (the run has no summary.json yet, and the snapshot's options name none)")
    omega = fluid_vorticity(data, d0, args.re)
    pos = data["position"]
    xlim = args.xlim or (float(pos[:, 0].min()), float(pos[:, 0].max()))
    ylim = args.ylim or (float(pos[:, 1].min()), float(pos[:, 1].max()))
    fin = np.isfinite(omega)
    result = {"snapshot": path, "time": float(data["time"]), "d0": d0, "re_over_d0": args.re,
              "fluid": int((data["kind"] == 0).sum()), "undetermined": int(((data["kind"] == 0) & ~fin).sum()),
              "omega_min": float(np.nanmin(omega)), "omega_max": float(np.nanmax(omega))}
    if "flume" in summary:
        result["near_bed_circulation"] = near_bed_circulation(data, omega, d0, summary["flume"], xlim, args.near_bed)
    print(json.dumps(result, indent=1))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    aspect = (ylim[1] - ylim[0]) / max(1e-12, xlim[1] - xlim[0])
    fig, ax = plt.subplots(figsize=(args.width, max(2.0, args.width * aspect * 0.9 + 0.8)))
    solid = data["kind"] != 0
    ax.scatter(pos[solid, 0], pos[solid, 1], s=1, c="0.6", lw=0)
    sc = ax.scatter(pos[fin, 0], pos[fin, 1], s=2, c=omega[fin], cmap="RdBu_r", vmin=-args.vmax, vmax=args.vmax, lw=0)
    ax.scatter(pos[(data["kind"] == 0) & ~fin, 0], pos[(data["kind"] == 0) & ~fin, 1], s=2, c="k", lw=0)
    fig.colorbar(sc, ax=ax, label="vorticity (1/s), > 0 anticlockwise")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_title("t = %.3f s" % result["time"], fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("plot: %s" % args.out)
    return 0


def series(ap, args):
    folder = args.snapshot
    if not os.path.isfile(os.path.join(folder, "summary.json")):
        ap.error("--series needs the output folder of a finished flume run (with summary.json): %s" % folder)
    summary = mr.read_summary(folder)
    if "flume" not in summary:
        ap.error("--series: %s is not a flume case (no bed to measure from)" % folder)
    d0 = args.d0 or summary["d0"]
    xlim = args.xlim or (summary["flume"]["x_toe"], float("inf"))
    rows = []
    for t, path in mr.snapshot_times(folder):
        if args.series[0] - 1e-9 <= t <= args.series[1] + 1e-9:
            data = mr.read_snapshot(path)
            c = near_bed_circulation(data, fluid_vorticity(data, d0, args.re), d0, summary["flume"], xlim, args.near_bed)
            rows.append((t, c["clockwise"], c["anticlockwise"], c["particles"]))
    if not rows:
        ap.error("--series: no snapshot between %g and %g s in %s" % (args.series[0], args.series[1], folder))
    with open(args.csv, "w") as f:
        f.write("time,clockwise_m2_s,anticlockwise_m2_s,particles\n")
        for r in rows:
            f.write("%.6f,%.6g,%.6g,%d\n" % r)
    print("%d snapshots, near-bed band %g m, x from %g to %g m: %s" % (len(rows), args.near_bed, xlim[0], xlim[1], args.csv))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = np.array([r[0] for r in rows])
    fig, ax = plt.subplots(figsize=(args.width, 3.2))
    ax.plot(t, [r[1] for r in rows], label="clockwise")
    ax.plot(t, [r[2] for r in rows], label="anticlockwise")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("near-bed circulation (m^2/s)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("plot: %s" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
