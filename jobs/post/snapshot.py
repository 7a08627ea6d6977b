#!/usr/bin/env python3
"""Plot one particle snapshot, coloured by kind, speed, pressure or another field.

  .venv/bin/python jobs/post/snapshot.py output/dam_break --color speed --out dam_break.png
  .venv/bin/python jobs/post/snapshot.py output/slope_permeable --time 2.5 --color pressure --out p.png
  .venv/bin/python jobs/post/snapshot.py output/dam_break/step_000400.h5 --color kind --fluid-only

SNAPSHOT is a step_NNNNNN.h5 file or an output folder (then --time picks the snapshot nearest
that simulated time, --step a given step, default the last one). Colours: kind (fluid, wall,
dummy, wavemaker; permeable-layer fluid in its own colour), speed (|u|, m/s), pressure (Pa),
number_density, free_surface, or ux / uy. By default wall and dummy particles are drawn in grey
under a field colouring; --fluid-only leaves them out.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsflume_read as mr  # noqa: E402

KIND_COLORS = {0: "#1f77b4", 1: "#444444", 2: "#aaaaaa", 3: "#d62728", 4: "#ff9896", 5: "#2ca02c"}
KIND_LABELS = {0: "fluid", 1: "wall", 2: "dummy", 3: "wavemaker wall", 4: "wavemaker dummy", 5: "fluid in layer"}


def marker_size(fig, ax, pos, d0):
    """Scatter size (points^2) so a marker is about d0 across at the axes' scale."""
    fig.canvas.draw()
    bbox = ax.get_window_extent()
    xr = ax.get_xlim()[1] - ax.get_xlim()[0]
    width_pt = bbox.width * 72.0 / fig.dpi
    return max(0.3, (d0 / xr * width_pt) ** 2)


def field_values(data, name):
    if name == "speed":
        return np.hypot(data["velocity"][:, 0], data["velocity"][:, 1]), "speed |u| [m/s]"
    if name == "ux":
        return data["velocity"][:, 0], "u_x [m/s]"
    if name == "uy":
        return data["velocity"][:, 1], "u_y [m/s]"
    if name == "pressure":
        return data["pressure"], "pressure [Pa]"
    if name in data:
        return data[name].astype(float), name
    raise SystemExit("unknown --color %s" % name)


def spacing(data):
    """d0 from the run's options attribute if present, else from the nearest wall spacing."""
    pos = data["position"]
    sample = pos[:: max(1, len(pos) // 200)]
    d = np.sqrt(((sample[:, None, :] - pos[None, :, :]) ** 2).sum(-1))
    d[d == 0] = np.inf
    return float(np.median(d.min(axis=1)))


def main(argv=None):
    ap = mr.script_parser(__doc__)
    mr.add_snapshot_args(ap)
    ap.add_argument("--color", default="kind", help="kind, speed, pressure, ux, uy, number_density, free_surface")
    ap.add_argument("--fluid-only", action="store_true", help="draw fluid particles only")
    ap.add_argument("--vmin", type=float, default=None)
    ap.add_argument("--vmax", type=float, default=None)
    ap.add_argument("--cmap", default=None, help="matplotlib colour map (default: viridis, coolwarm for pressure)")
    ap.add_argument("--xlim", type=float, nargs=2, default=None, metavar=("X0", "X1"))
    ap.add_argument("--ylim", type=float, nargs=2, default=None, metavar=("Y0", "Y1"))
    ap.add_argument("--width", type=float, default=8.0, help="figure width in inches")
    ap.add_argument("--dpi", type=int, default=110)
    ap.add_argument("--title", default=None)
    ap.add_argument("--out", default="snapshot.png", help="image file (default: %(default)s)")
    args = ap.parse_args(argv)

    path = mr.pick_snapshot(args.snapshot, args.time, args.step)
    data = mr.read_snapshot(path)
    pos, kind = data["position"], data["kind"]
    fluid = kind == 0
    d0 = spacing(data)
    xlim = args.xlim or (pos[:, 0].min() - d0, pos[:, 0].max() + d0)
    ylim = args.ylim or (pos[:, 1].min() - d0, pos[:, 1].max() + d0)
    aspect = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
    fig, ax = plt.subplots(figsize=(args.width, max(2.0, args.width * aspect * 0.9 + 0.8)))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    s = marker_size(fig, ax, pos, d0)
    if args.color == "kind":
        k = kind.copy()
        if "permeable" in data:
            k[(kind == 0) & (data["permeable"] == 1)] = 5
        show = fluid if args.fluid_only else np.ones(len(k), bool)
        for value in sorted(set(k[show].tolist())):
            sel = show & (k == value)
            ax.scatter(pos[sel, 0], pos[sel, 1], s=s, c=KIND_COLORS.get(value, "k"), marker="o", linewidths=0,
                       label="%s (%d)" % (KIND_LABELS.get(value, value), sel.sum()))
        ax.legend(loc="upper right", fontsize=7, markerscale=max(1.0, 4.0 / np.sqrt(s)), framealpha=0.8)
    else:
        values, label = field_values(data, args.color)
        if not args.fluid_only:
            ax.scatter(pos[~fluid, 0], pos[~fluid, 1], s=s, c="#bbbbbb", linewidths=0)
        cmap = args.cmap or ("coolwarm" if args.color == "pressure" else "viridis")
        if args.color == "free_surface":
            cmap = ListedColormap(["#9ecae1", "#de2d26"])
        sc = ax.scatter(pos[fluid, 0], pos[fluid, 1], s=s, c=values[fluid], cmap=cmap, vmin=args.vmin, vmax=args.vmax,
                        linewidths=0)
        fig.colorbar(sc, ax=ax, label=label, shrink=0.8, pad=0.02)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(args.title or "%s  t = %.3f s  (step %d)" % (os.path.basename(path), data["time"], data["step"]),
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("wrote %s (%s, t = %.4f s, %d particles)" % (args.out, path, data["time"], len(pos)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
