#!/usr/bin/env python3
"""Report the breaker of one or more flume runs and draw each run's wave where it breaks.

  .venv/bin/python jobs/post/breaker_report.py output/slope_permeable output/slope_impermeable
  .venv/bin/python jobs/post/breaker_report.py output/slope_permeable output/slope_impermeable --out breaker.png

For every RUN (an output folder of a flume case) it prints the breaker detector's record
from summary.json (first overhang, jet emission, jet touchdown, plunging) and the maximum
runup. With --out it draws one panel per run: fluid particles, and the bed and walls in
grey, in a window around the breaker (--before / --after m either side of it), at the
snapshot nearest the run's breaker time.

The breaker time is the first overhang's time where the detector counted one. Where it did
not (an overhang smaller than its min_cells, e.g. the permeable slope at d0 = 1 cm), it is
the time with the most covered-air cells in breaker.csv after t = 2 s with the jet tip
between the slope's toe and 0.5 m past the still-water shoreline (the earliest such row on
a tie); the ramp-up's small waves and the paddle's splash make covered air elsewhere. Where
there is none at all, the panel shows the time of the maximum runup.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsflume_read as mr  # noqa: E402

# Before this the wavemaker's ramp-up waves and the paddle's splash, not the breaker, make
# the covered air the detector sees.
SEARCH_AFTER = 2.0
# The breaker and its swash lie on the slope; the search stops this far past the shoreline.
PAST_SHORELINE = 0.5
# A jet lives about 0.1 s from overhang to touchdown; a snapshot further off misses it.
FAR_SNAPSHOT = 0.03
FLUID_COLOR, LAYER_COLOR, SOLID_COLOR = "#1f77b4", "#2ca02c", "#999999"


def run_label(summary, run_dir):
    case = summary.get("case") or os.path.basename(os.path.normpath(run_dir))
    return case[len("slope_"):] if case.startswith("slope_") else case


def breaker_time(run_dir, summary=None):
    """The time, place and source of a run's breaker, as a dict: time, x, y, source
    ('first_overhang', 'covered_air' or 'max_runup'), cells (covered-air cells, covered_air only)."""
    summary = summary or mr.read_summary(run_dir)
    br = summary.get("breaker")
    if br is None or "flume" not in summary:
        raise SystemExit("%s: summary.json has no breaker record (not a flume case?)" % run_dir)
    fo = br.get("first_overhang")
    if fo:
        return {"time": fo["time"], "x": fo["x"], "y": fo["y"], "source": "first_overhang"}
    fl = summary["flume"]
    x_toe = fl["x_toe"]
    x_shore = x_toe + fl["still_water_depth"] / fl["slope"]
    csv = os.path.join(run_dir, "breaker.csv")
    if os.path.isfile(csv):
        b = mr.read_csv(csv)
        tip = b["jet_tip_x"]
        # NaN tips (no covered air) compare False and drop out here.
        on_slope = (b["time"] > SEARCH_AFTER) & (tip >= x_toe) & (tip <= x_shore + PAST_SHORELINE)
        cells = np.where(on_slope, b["covered_air_cells"], 0)
        if cells.max() > 0:
            k = int(np.argmax(cells))
            return {"time": float(b["time"][k]), "x": float(tip[k]), "y": float(b["jet_tip_y"][k]),
                    "source": "covered_air", "cells": int(cells[k])}
    ru = summary.get("max_runup")
    if ru is None:
        raise SystemExit("%s: no overhang, no covered air on the slope and no runup record" % run_dir)
    return {"time": ru["time"], "x": ru["shoreline_x"], "y": ru["elevation"] + fl["still_water_depth"],
            "source": "max_runup"}


def panel_title(label, bt):
    if bt["source"] == "first_overhang":
        return "%s: first overhang t = %.2f s" % (label, bt["time"])
    if bt["source"] == "covered_air":
        return "%s: no counted overhang; largest covered air at t = %.2f s" % (label, bt["time"])
    return "%s: no covered air on the slope; maximum runup at t = %.2f s" % (label, bt["time"])


def event_line(name, ev):
    if not ev:
        return "  %-15s none" % (name + ":")
    return "  %-15s t = %.3f s, x = %.3f m, y = %.3f m" % (name + ":", ev["time"], ev["x"], ev["y"])


def report(run_dir, summary, bt, snap_path, snap_time):
    br = summary["breaker"]
    lines = ["%s (%s, d0 = %g m, to t = %.2f s, %s)" % (run_dir, summary.get("case", "?"), summary.get("d0", float("nan")),
                                                      summary.get("simulated_time", float("nan")),
                                                      summary.get("status", "?"))]
    lines.append(event_line("first overhang", br.get("first_overhang")))
    if not br.get("first_overhang"):
        lines[-1] += " counted (the detector needs %d covered-air cells of %g m)" % (br.get("min_cells", 0),
                                                                                   br.get("cell", 0.0))
    lines.append(event_line("jet emission", br.get("jet_emission")))
    lines.append(event_line("jet touchdown", br.get("jet_touchdown")))
    lines.append("  %-15s %s" % ("plunging:", "yes" if br.get("plunging") else "no"))
    ru = summary.get("max_runup")
    if ru:
        lines.append("  %-15s %.1f cm at t = %.3f s (shoreline x = %.3f m)" % ("max runup:", 100 * ru["elevation"],
                                                                             ru["time"], ru["shoreline_x"]))
    else:
        lines.append("  %-15s none recorded" % "max runup:")
    why = {"first_overhang": "first overhang",
           "covered_air": "most covered air on the slope after t = %g s: %d cell%s at x = %.3f m" % (
               SEARCH_AFTER, bt.get("cells", 0), "" if bt.get("cells") == 1 else "s", bt["x"]),
           "max_runup": "no covered air on the slope after t = %g s; time of the maximum runup" % SEARCH_AFTER}
    lines.append("  %-15s t = %.3f s (%s)" % ("breaker time:", bt["time"], why[bt["source"]]))
    if snap_path:
        lines.append("  %-15s %s, t = %.3f s" % ("snapshot:", os.path.basename(snap_path), snap_time))
        if abs(snap_time - bt["time"]) > FAR_SNAPSHOT:
            lines[-1] += " (%.2f s off: -output_interval 0.02 gives a closer one)" % abs(snap_time - bt["time"])
    return "\n".join(lines)


def nearest_snapshot(run_dir, t):
    times = mr.snapshot_times(run_dir)
    if not times:
        return None, None
    return min(times, key=lambda tp: abs(tp[0] - t))[::-1]


def window(data, bt, d0, before, after):
    """x and y limits around the breaker point: the fluid there, with the bed under it."""
    pos, kind = data["position"], data["kind"]
    x0, x1 = bt["x"] - before, bt["x"] + after
    inside = (pos[:, 0] >= x0) & (pos[:, 0] <= x1)
    ref = pos[inside & (kind == 0)] if (inside & (kind == 0)).any() else pos[inside]
    if len(ref) == 0:
        ref = pos
    return x0, x1, ref[:, 1].min() - 3 * d0, ref[:, 1].max() + 3 * d0


def draw(ax, data, bt, title, d0, lims, legend):
    pos, kind = data["position"], data["kind"]
    x0, x1, y0, y1 = lims
    inside = (pos[:, 0] >= x0 - d0) & (pos[:, 0] <= x1 + d0) & (pos[:, 1] >= y0 - d0) & (pos[:, 1] <= y1 + d0)
    fluid = inside & (kind == 0)
    solid = inside & (kind >= 1) & (kind <= 4)
    layer = fluid & (data["permeable"] == 1) if "permeable" in data else np.zeros(len(kind), bool)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    fig = ax.figure
    fig.canvas.draw()
    # Markers about one particle spacing across at the axes' scale, as snapshot.py draws them.
    width_pt = ax.get_window_extent().width * 72.0 / fig.dpi
    s = max(0.3, (d0 / (x1 - x0) * width_pt) ** 2)
    ax.scatter(pos[solid, 0], pos[solid, 1], s=s, c=SOLID_COLOR, linewidths=0, label="bed and walls")
    ax.scatter(pos[fluid & ~layer, 0], pos[fluid & ~layer, 1], s=s, c=FLUID_COLOR, linewidths=0, label="fluid")
    if layer.any():
        ax.scatter(pos[layer, 0], pos[layer, 1], s=s, c=LAYER_COLOR, linewidths=0, label="fluid in layer")
    ax.plot([bt["x"]], [bt["y"]], marker="x", color="#d62728", ms=8, mew=1.5, ls="none", label="breaker point")
    ax.set_title("%s   (snapshot t = %.3f s)" % (title, data["time"]), fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if legend:
        # Lower right lies over the bed, away from the crest the panel is about.
        ax.legend(loc="lower right", fontsize=7, markerscale=max(1.0, 4.0 / np.sqrt(s)), framealpha=0.9)


def main(argv=None):
    ap = mr.script_parser(__doc__)
    ap.add_argument("runs", nargs="+", metavar="RUN", help="output folder of a flume run")
    ap.add_argument("--out", default=None, help="image file with one panel per run (default: no figure)")
    ap.add_argument("--before", type=float, default=0.5, help="window seaward of the breaker point [m] (%(default)s)")
    ap.add_argument("--after", type=float, default=0.35, help="window shoreward of the breaker point [m] (%(default)s)")
    ap.add_argument("--width", type=float, default=9.0, help="figure width in inches")
    ap.add_argument("--dpi", type=int, default=110)
    args = ap.parse_args(argv)

    runs = []
    for run_dir in args.runs:
        if not os.path.isfile(os.path.join(run_dir, "summary.json")):
            raise SystemExit("%s: no summary.json (has the run finished?)" % run_dir)
        summary = mr.read_summary(run_dir)
        bt = breaker_time(run_dir, summary)
        snap_path, snap_time = nearest_snapshot(run_dir, bt["time"])
        print(report(run_dir, summary, bt, snap_path, snap_time))
        runs.append((run_dir, summary, bt, snap_path))
    if not args.out:
        return 0
    missing = [r for r, _, _, p in runs if p is None]
    if missing:
        raise SystemExit("no step_*.h5 in %s: nothing to draw" % ", ".join(missing))
    panels = []
    for run_dir, summary, bt, snap_path in runs:
        data = mr.read_snapshot(snap_path)
        d0 = float(summary.get("d0") or 0.01)
        panels.append((data, bt, panel_title(run_label(summary, run_dir), bt), d0,
                       window(data, bt, d0, args.before, args.after)))
    heights = [args.width * 0.85 * (l[3] - l[2]) / (l[1] - l[0]) + 0.9 for *_, l in panels]
    fig, axes = plt.subplots(len(panels), 1, figsize=(args.width, sum(heights)), squeeze=False,
                             gridspec_kw={"height_ratios": heights})
    for k, (ax, panel) in enumerate(zip(axes[:, 0], panels)):
        draw(ax, *panel, legend=k == 0)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print("wrote %s" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
