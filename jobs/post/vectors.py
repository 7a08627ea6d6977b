#!/usr/bin/env python3
"""Velocity vectors of the fluid particles of one snapshot (quiver plot, coloured by speed).

  .venv/bin/python jobs/post/vectors.py output/dam_break --time 0.3 --out vectors.png
  .venv/bin/python jobs/post/vectors.py output/slope_permeable --every 2 --xlim 1.5 3.5 --out swash.png

SNAPSHOT is a step_NNNNNN.h5 file or an output folder (--time / --step pick the snapshot,
default the last). --every N draws every N-th fluid particle (in id order, so the same particles
in every frame); --grid H averages the velocity on square cells H metres wide instead. Wall
and dummy particles are drawn in grey.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsflume_read as mr  # noqa: E402


def main(argv=None):
    ap = mr.script_parser(__doc__)
    mr.add_snapshot_args(ap)
    ap.add_argument("--every", type=int, default=1, help="draw every N-th fluid particle")
    ap.add_argument("--grid", type=float, default=None, help="average on cells this wide [m] instead")
    ap.add_argument("--scale", type=float, default=None, help="quiver scale (m/s per axis width; default: auto)")
    ap.add_argument("--xlim", type=float, nargs=2, default=None)
    ap.add_argument("--ylim", type=float, nargs=2, default=None)
    ap.add_argument("--width", type=float, default=8.0)
    ap.add_argument("--dpi", type=int, default=110)
    ap.add_argument("--out", default="vectors.png")
    args = ap.parse_args(argv)

    path = mr.pick_snapshot(args.snapshot, args.time, args.step)
    data = mr.read_snapshot(path)
    pos, vel, kind = data["position"], data["velocity"], data["kind"]
    fluid = kind == 0
    p, v = pos[fluid], vel[fluid]
    if args.grid:
        ij = np.floor(p / args.grid).astype(np.int64)
        keys, inv = np.unique(ij, axis=0, return_inverse=True)
        inv = inv.ravel()
        count = np.bincount(inv)
        p = (keys + 0.5) * args.grid
        v = np.stack([np.bincount(inv, v[:, 0]) / count, np.bincount(inv, v[:, 1]) / count], axis=1)
    elif args.every > 1:
        p, v = p[:: args.every], v[:: args.every]
    speed = np.hypot(v[:, 0], v[:, 1])
    xlim = args.xlim or (pos[:, 0].min(), pos[:, 0].max())
    ylim = args.ylim or (pos[:, 1].min(), pos[:, 1].max())
    aspect = (ylim[1] - ylim[0]) / max(1e-12, xlim[1] - xlim[0])
    fig, ax = plt.subplots(figsize=(args.width, max(2.0, args.width * aspect * 0.9 + 0.8)))
    ax.scatter(pos[~fluid, 0], pos[~fluid, 1], s=1.0, c="#bbbbbb", linewidths=0)
    q = ax.quiver(p[:, 0], p[:, 1], v[:, 0], v[:, 1], speed, cmap="viridis", scale=args.scale, width=0.0025)
    fig.colorbar(q, ax=ax, label="speed |u| [m/s]", shrink=0.8, pad=0.02)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("%s  t = %.3f s  max |u| = %.3f m/s" % (os.path.basename(path), data["time"],
                                                         speed.max() if len(speed) else 0.0), fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("wrote %s (%s, t = %.4f s, %d vectors)" % (args.out, path, data["time"], len(p)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
