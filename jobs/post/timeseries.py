#!/usr/bin/env python3
"""Time series of a run: surface gauges, runup, and the step log.

  .venv/bin/python jobs/post/timeseries.py output/slope_permeable --out series.png
  .venv/bin/python jobs/post/timeseries.py output/slope_permeable --what gauges --gauges 0.25,1.0 --out eta.png
  .venv/bin/python jobs/post/timeseries.py output/dam_break --what steps --out steps.png

--what picks the panels (comma-separated): gauges (gauges.csv: surface elevation eta above
still water at each -gauge_x), runup (runup.csv: runup above still water and the shoreline x),
steps (step_log.csv: dt, Poisson iterations, maximum speed). The default is every panel whose
file exists. Several output folders can be given to compare runs (one line style per run).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsflume_read as mr  # noqa: E402

STYLES = ["-", "--", ":", "-."]


def main(argv=None):
    ap = mr.script_parser(__doc__)
    ap.add_argument("output_dir", nargs="+", help="output folder(s) of runs")
    ap.add_argument("--what", default=None, help="panels: gauges,runup,steps (default: what exists)")
    ap.add_argument("--gauges", default=None, help="comma-separated gauge x positions to show (default: all)")
    ap.add_argument("--tmin", type=float, default=None)
    ap.add_argument("--tmax", type=float, default=None)
    ap.add_argument("--width", type=float, default=8.0)
    ap.add_argument("--dpi", type=int, default=110)
    ap.add_argument("--out", default="timeseries.png")
    args = ap.parse_args(argv)
    runs = [os.path.abspath(d) for d in args.output_dir]
    files = {"gauges": "gauges.csv", "runup": "runup.csv", "steps": "step_log.csv"}
    if args.what:
        panels = [w.strip() for w in args.what.split(",") if w.strip()]
        bad = [w for w in panels if w not in files]
        if bad:
            raise SystemExit("--what: unknown panel(s) %s" % ", ".join(bad))
    else:
        panels = [w for w in ("gauges", "runup", "steps") if any(os.path.isfile(os.path.join(r, files[w])) for r in runs)]
    if not panels:
        raise SystemExit("no gauges.csv, runup.csv or step_log.csv in %s" % ", ".join(runs))
    rows = {"gauges": 1, "runup": 2, "steps": 3}
    n = sum(rows[p] for p in panels)
    fig, axes = plt.subplots(n, 1, figsize=(args.width, 1.9 * n + 0.6), sharex=True, squeeze=False)
    axes = list(axes[:, 0])
    wanted = None if args.gauges is None else [float(x) for x in args.gauges.split(",")]
    for k, run in enumerate(runs):
        style = STYLES[k % len(STYLES)]
        tag = os.path.basename(run.rstrip("/")) if len(runs) > 1 else ""
        i = 0
        for panel in panels:
            path = os.path.join(run, files[panel])
            if not os.path.isfile(path):
                i += rows[panel]
                continue
            d = mr.read_csv(path)
            t = d["time"]
            if panel == "gauges":
                ax = axes[i]
                for name in [c for c in d if c.startswith("eta_x")]:
                    x = float(name[len("eta_x"):])
                    if wanted is not None and not any(abs(x - w) < 1e-9 + 1e-6 * abs(w) for w in wanted):
                        continue
                    ax.plot(t, d[name], style, lw=1, label="x = %g m %s" % (x, tag))
                ax.set_ylabel("eta [m]")
                ax.legend(fontsize=7, ncol=3)
            elif panel == "runup":
                axes[i].plot(t, d["runup"], style, lw=1, label=tag or None)
                axes[i].set_ylabel("runup [m]")
                axes[i + 1].plot(t, d["shoreline_x"], style, lw=1)
                axes[i + 1].set_ylabel("shoreline x [m]")
            else:
                axes[i].plot(t, d["dt"], style, lw=1, label=tag or None)
                axes[i].set_ylabel("dt [s]")
                axes[i + 1].plot(t, d["ppe_iterations"], style, lw=1)
                axes[i + 1].set_ylabel("PPE its")
                axes[i + 2].plot(t, d["max_velocity"], style, lw=1)
                axes[i + 2].set_ylabel("max |u| [m/s]")
            i += rows[panel]
    for ax in axes:
        ax.grid(alpha=0.3)
        if args.tmin is not None or args.tmax is not None:
            ax.set_xlim(args.tmin, args.tmax)
    if len(runs) > 1:
        for ax in axes:
            if ax.get_legend() is None and any(not l.get_label().startswith("_") for l in ax.get_lines()):
                ax.legend(fontsize=7)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("wrote %s (%s)" % (args.out, ", ".join(panels)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
