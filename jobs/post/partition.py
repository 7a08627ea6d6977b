#!/usr/bin/env python3
"""Plot the domain decomposition: particles coloured by the rank that owned them.

  .venv/bin/python jobs/post/partition.py output/slope_impermeable --time 0 3.0 --out partition.png
  .venv/bin/python jobs/post/partition.py output/dam_break/step_000000.h5 output/dam_break/checkpoint_000400.h5

Each SNAPSHOT is a step_NNNNNN.h5 or checkpoint_NNNNNN.h5 file (one panel) or an output
folder (one panel per --time: the snapshot nearest that simulated time, default the last
one); panels are stacked. Colours come from the `owner_rank` dataset (files written before it existed cannot be
drawn). Fluid is drawn in the rank's colour, walls and dummies in a lighter shade of it.
The legend gives each rank's particle count; where the run's summary.json lies beside the file, the title notes how
many repartitions (summary.json beside the file) happened up to the snapshot's step.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import to_rgb  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsflume_read as mr  # noqa: E402

PALETTE = plt.get_cmap("tab10").colors + plt.get_cmap("Dark2").colors


def lighter(color, amount=0.55):
    r, g, b = to_rgb(color)
    return (r + (1 - r) * amount, g + (1 - g) * amount, b + (1 - b) * amount)


def repartitions_up_to(folder, step):
    path = os.path.join(folder, "summary.json")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        history = json.load(f).get("decomposition", {}).get("rebalances", [])
    return sum(1 for r in history if r["step"] <= step)


def marker_size(fig, ax, d0):
    fig.canvas.draw()
    width_pt = ax.get_window_extent().width * 72.0 / fig.dpi
    return max(0.3, (d0 / (ax.get_xlim()[1] - ax.get_xlim()[0]) * width_pt) ** 2)


def draw(fig, ax, data, folder, xlim, ylim, d0):
    pos, kind = data["position"], data["kind"]
    if "owner_rank" not in data:
        raise SystemExit("this file has no /particles/owner_rank (written before it was added)")
    owner = data["owner_rank"]
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    s = marker_size(fig, ax, d0)
    fluid = kind == 0
    for r in range(int(owner.max()) + 1):
        color = PALETTE[r % len(PALETTE)]
        mine = owner == r
        ax.scatter(pos[mine & ~fluid, 0], pos[mine & ~fluid, 1], s=s, color=lighter(color), linewidths=0)
        ax.scatter(pos[mine & fluid, 0], pos[mine & fluid, 1], s=s, color=color, linewidths=0,
                   label="rank %d: %d (%d fluid)" % (r, mine.sum(), (mine & fluid).sum()))
    ax.legend(loc="upper right", fontsize=7, markerscale=max(1.0, 4.0 / np.sqrt(s)), framealpha=0.85, ncol=2)
    n_rep = repartitions_up_to(folder, data["step"]) if folder else None
    counts = np.bincount(owner)
    title = "t = %.2f s (step %d): %d ranks, max/mean owned %.3f" % (
        data["time"], data["step"], len(counts), counts.max() / counts.mean())
    if n_rep is not None:
        title += ", %d repartition(s) so far" % n_rep
    ax.set_title(title, fontsize=9)
    ax.set_ylabel("y [m]")


def main(argv=None):
    ap = mr.script_parser(__doc__)
    ap.add_argument("snapshot", nargs="+", help="step_NNNNNN.h5, checkpoint_NNNNNN.h5 or an output folder")
    ap.add_argument("--time", type=float, nargs="+", default=[None], help="simulated time(s) [s] (output folder only)")
    ap.add_argument("--xlim", type=float, nargs=2, default=None, metavar=("X0", "X1"))
    ap.add_argument("--ylim", type=float, nargs=2, default=None, metavar=("Y0", "Y1"))
    ap.add_argument("--width", type=float, default=9.0, help="figure width in inches")
    ap.add_argument("--dpi", type=int, default=100)
    ap.add_argument("--title", default=None, help="figure title")
    ap.add_argument("--out", default="partition.png", help="image file (default: %(default)s)")
    args = ap.parse_args(argv)

    paths = []
    for item in args.snapshot:
        paths += [mr.pick_snapshot(item, t, None) for t in args.time] if os.path.isdir(item) else [item]
    snaps = [mr.read_snapshot(path) for path in paths]
    pos = np.concatenate([d["position"] for d in snaps])
    first = snaps[0]["position"]
    sample = first[:: max(1, len(first) // 200)]
    dist = np.sqrt(((sample[:, None, :] - first[None, :, :]) ** 2).sum(-1))
    dist[dist == 0] = np.inf
    d0 = float(np.median(dist.min(axis=1)))
    xlim = args.xlim or (pos[:, 0].min() - d0, pos[:, 0].max() + d0)
    ylim = args.ylim or (pos[:, 1].min() - d0, pos[:, 1].max() + d0)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
    panel_h = max(1.6, args.width * aspect + 0.7)
    fig, axes = plt.subplots(len(snaps), 1, figsize=(args.width, panel_h * len(snaps) + 0.4), squeeze=False)
    for ax, data, path in zip(axes[:, 0], snaps, paths):
        draw(fig, ax, data, os.path.dirname(os.path.abspath(path)), xlim, ylim, d0)
    axes[-1, 0].set_xlabel("x [m]")
    if args.title:
        fig.suptitle(args.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("wrote %s" % args.out)


if __name__ == "__main__":
    main()
