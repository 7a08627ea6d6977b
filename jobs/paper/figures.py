"""The paper's figures from the runs of jobs/paper/run_cases.sh.

  fig2_snapshots.png    particles of both slopes at t_jet + 0.15 ... 1.5 s (Fig. 2), with
                        t_jet the jet emission the breaker detector reported (summary.json)
  fig3_vectors_impermeable.png, fig4_vectors_permeable.png
                        velocity vectors at the same times (Figs. 3 and 4)
  fig5_cnoidal.png      uniform-depth cnoidal wave: gauges against first-order theory (Fig. 5)
  runup.png             shoreline elevation of both slopes on one plot
  splash.png            splash particles (outside the water body) after the jet
  fig_vorticity.png     vorticity of both slopes at the times of Fig. 2 (jobs/post/vorticity.py),
                        with the near-bed circulation under the bore in numbers.json
  circulation.png       that circulation in every snapshot from the jet to 1.6 s after it
  numbers.json          the measured quantities quoted in docs/validation.md, with the
                        water under and ahead of the jet 0.15 s after it (crest_front) and
                        the exchange of water with the permeable layer (layer_exchange)

Usage: figures.py RUNS_DIR OUT_DIR  (RUNS_DIR holds slope_impermeable/, slope_permeable/
and cnoidal_uniform/ as written by run_cases.sh; a missing one is skipped).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.special import ellipj, ellipk  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "post"))
from mpsflume_read import read_csv, read_snapshot, read_summary, snapshot_times  # noqa: E402
import vorticity as vt  # noqa: E402

TIMES = [0.15, 0.25, 0.35, 0.55, 0.7, 1.1, 1.3, 1.5]  # after jet emission, as in the paper


def jet_time(summary):
    """The jet emission of the first plunging breaker, else the first overhang on the slope."""
    b = summary["breaker"]
    if b.get("plunging"):
        return b["jet_emission"]["time"], "jet emission"
    f = summary["flume"]
    x_toe = f["x_toe"]
    for o in b.get("overhangs", []):
        if o["x"] > x_toe and o["time"] > 1.0:
            return o["time"], "first overhang on the slope (no touchdown seen)"
    return None, "no breaker detected"


def nearest(times, t):
    return min(times, key=lambda tp: abs(tp[0] - t))


def window(summary, t0):
    f = summary["flume"]
    x_shore = f["x_toe"] + f["still_water_depth"] / f["slope"]
    return x_shore - 0.8, x_shore + 0.7, f


def draw_bed(ax, f, x0, x1, layer):
    x = np.linspace(x0, x1, 200)
    bed = vt.bed_height(f, x)
    ax.fill_between(x, bed - 0.2, bed, color="0.75", lw=0)
    if layer > 0:
        drop = layer * math.sqrt(1 + f["slope"] ** 2)
        top = np.where(x >= f["x_toe"], bed, np.nan)
        ax.fill_between(x, top - drop, top, color="tan", alpha=0.6, lw=0)


def snapshots(runs, out, numbers):
    fig, axes = plt.subplots(len(TIMES), 2, figsize=(12, 1.05 * len(TIMES)), sharex="col", sharey=True)
    for col, name in enumerate(["impermeable", "permeable"]):
        d = os.path.join(runs, "slope_" + name)
        if not os.path.isdir(d):
            continue
        s = read_summary(d)
        t0, how = jet_time(s)
        numbers[name]["time_origin"] = {"time": t0, "from": how}
        if t0 is None:
            continue
        times = snapshot_times(d)
        x0, x1, f = window(s, t0)
        layer = f.get("permeable_thickness", 0.0)
        for row, tau in enumerate(TIMES):
            ax = axes[row, col]
            t, path = nearest(times, t0 + tau)
            data = read_snapshot(path)
            pos, vel, kind = data["position"], data["velocity"], data["kind"]
            m = (kind == 0) & (pos[:, 0] > x0) & (pos[:, 0] < x1)
            draw_bed(ax, f, x0, x1, layer)
            sp = np.hypot(vel[m, 0], vel[m, 1])
            ax.scatter(pos[m, 0], pos[m, 1], s=0.8, c=sp, cmap="viridis", vmin=0, vmax=2.0, lw=0)
            ax.set_xlim(x0, x1)
            ax.set_ylim(0.10, 0.32)
            ax.set_aspect("equal")
            ax.text(0.01, 0.85, "t = %.2f s (%.2f s after the jet)" % (t, t - t0), transform=ax.transAxes, fontsize=7)
        axes[0, col].set_title("%s slope (t_jet = %.3f s: %s)" % (name, t0, how), fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig2_snapshots.png"), dpi=80)
    plt.close(fig)


def vectors(runs, out, numbers):
    for name, fig_name in (("impermeable", "fig3_vectors_impermeable.png"), ("permeable", "fig4_vectors_permeable.png")):
        d = os.path.join(runs, "slope_" + name)
        if not os.path.isdir(d):
            continue
        s = read_summary(d)
        t0 = numbers[name].get("time_origin", {}).get("time")
        if t0 is None:
            continue
        times = snapshot_times(d)
        x0, x1, f = window(s, t0)
        layer = f.get("permeable_thickness", 0.0)
        fig, axes = plt.subplots(len(TIMES), 1, figsize=(9, 1.3 * len(TIMES)), sharex=True)
        for ax, tau in zip(axes, TIMES):
            t, path = nearest(times, t0 + tau)
            data = read_snapshot(path)
            pos, vel, kind = data["position"], data["velocity"], data["kind"]
            m = (kind == 0) & (pos[:, 0] > x0) & (pos[:, 0] < x1)
            idx = np.nonzero(m)[0][::2]  # every other particle keeps the arrows legible
            draw_bed(ax, f, x0, x1, layer)
            ax.quiver(pos[idx, 0], pos[idx, 1], vel[idx, 0], vel[idx, 1], angles="xy", scale_units="xy", scale=12,
                      width=0.0012)
            ax.set_xlim(x0, x1)
            ax.set_ylim(0.10, 0.32)
            ax.set_aspect("equal")
            ax.text(0.01, 0.85, "t = %.2f s (%.2f s after the jet); arrow of 1 m/s = %.3f m" % (t, t - t0, 1 / 12),
                    transform=ax.transAxes, fontsize=7)
        axes[0].set_title("velocity vectors, %s slope" % name, fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(out, fig_name), dpi=80)
        plt.close(fig)


def runup(runs, out, numbers):
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for name in ("impermeable", "permeable"):
        d = os.path.join(runs, "slope_" + name)
        if not os.path.isdir(d):
            continue
        r = read_csv(os.path.join(d, "runup.csv"))
        ax.plot(r["time"], r["runup"], label=name)
        s = read_summary(d)
        numbers[name]["max_runup"] = s.get("max_runup")
        numbers[name]["breaker"] = s.get("breaker")
        numbers[name]["wall_reflections"] = s.get("wall_reflections")
        numbers[name]["wall_time"] = s.get("wall_time")
        numbers[name]["particles"] = s.get("particles")
        numbers[name]["steps"] = s.get("steps")
    H0, T, g, slope = 0.118, 1.5, 9.81, 0.1
    xi0 = slope / math.sqrt(H0 / (g * T * T / (2 * math.pi)))
    numbers["hunt_runup"] = xi0 * H0
    numbers["iribarren"] = xi0
    ax.axhline(xi0 * H0, color="k", ls="--", lw=0.8, label="Hunt: R = xi0 H0 = %.3f m" % (xi0 * H0))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("shoreline above still water (m)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "runup.png"), dpi=110)
    plt.close(fig)


def observations(runs, out, numbers):
    """Measured forms of the paper's observations: splash after the touchdown, the water
    that has entered the initially dry part of the permeable layer, and the first jet's
    emission and touchdown relative to each other."""
    fig, ax = plt.subplots(figsize=(8, 3.2))
    for name in ("impermeable", "permeable"):
        d = os.path.join(runs, "slope_" + name)
        t0 = numbers[name].get("time_origin", {}).get("time")
        if not os.path.isdir(d) or t0 is None:
            continue
        b = read_csv(os.path.join(d, "breaker.csv"))
        tau = b["time"] - t0
        ax.plot(tau, b["splash_particles"], label=name)
        sel = (tau >= 0.25) & (tau <= 0.5)
        s = read_summary(d)
        br = s["breaker"]
        obs = {"splash_max_0.25_to_0.5_s": float(b["splash_particles"][sel].max()) if sel.any() else None}
        if br.get("plunging"):
            obs["touchdown_after_emission_s"] = br["jet_touchdown"]["time"] - br["jet_emission"]["time"]
            obs["touchdown_x"] = br["jet_touchdown"]["x"]
            obs["emission_x"] = br["jet_emission"]["x"]
            f = s["flume"]
            obs["depth_at_emission"] = f["still_water_depth"] - f["slope"] * (br["jet_emission"]["x"] - f["x_toe"])
        f = s["flume"]
        thickness = f.get("permeable_thickness", 0.0)
        if thickness > 0:
            x_shore = f["x_toe"] + f["still_water_depth"] / f["slope"]
            drop = thickness * math.sqrt(1 + f["slope"] ** 2)
            series = []
            for t, path in snapshot_times(d):
                if t < t0 - 0.2 or t > t0 + 1.6:
                    continue
                data = read_snapshot(path)
                x, y = data["position"][:, 0], data["position"][:, 1]
                top = f["slope"] * (x - f["x_toe"])
                # Pores above the still-water level started dry.
                inside = (data["kind"] == 0) & (x > x_shore) & (y < top) & (y >= top - drop) & \
                    (y > f["still_water_depth"])
                series.append((t - t0, int(inside.sum())))
            obs["particles_in_the_initially_dry_layer"] = series[::10]
        numbers[name]["observations"] = obs
    ax.set_xlabel("time after jet emission (s)")
    ax.set_ylabel("splash particles")
    ax.set_xlim(-0.2, 1.6)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "splash.png"), dpi=110)
    plt.close(fig)


# vorticity.py's radius, 4.1 d0 (2 cm at the paper's spacing), still resolves a vortex in
# the 3-5 cm deep water under the bore.
VORTICITY_RE = vt.DEFAULT_RE
NEAR_BED = 0.02  # m: the lower part of the 3-5 cm deep water where the jet touches down


def vorticity(runs, out, numbers):
    """The paper's "large horizontal vortex near the bottom under the bore front" (0.35 and
    0.55 s after the jet on the impermeable slope; unclear on the permeable one): maps of
    the vorticity, and the circulation of each sign within NEAR_BED of the bed (above the
    layer's surface on the permeable slope) from the jet's touchdown point shoreward."""
    fig, axes = plt.subplots(len(TIMES), 2, figsize=(12, 1.05 * len(TIMES)), sharex="col", sharey=True)
    circ_fig, circ_ax = plt.subplots(figsize=(8, 3.2))
    for col, name in enumerate(["impermeable", "permeable"]):
        d = os.path.join(runs, "slope_" + name)
        t0 = numbers[name].get("time_origin", {}).get("time")
        if not os.path.isdir(d) or t0 is None:
            continue
        s = read_summary(d)
        x0, x1, f = window(s, t0)
        br = s["breaker"]
        x_from = br["jet_touchdown"]["x"] if br.get("touchdown") else (br.get("jet_emission") or {}).get("x", x0)
        layer = f.get("permeable_thickness", 0.0)
        times = snapshot_times(d)
        cache = {}

        def snapshot_and_vorticity(path):
            # The panels' snapshots are also in the circulation series below: read each once.
            if path not in cache:
                data = read_snapshot(path)
                cache[path] = (data, vt.fluid_vorticity(data, s["d0"], VORTICITY_RE))
            return cache[path]

        series = []
        for row, tau in enumerate(TIMES):
            ax = axes[row, col]
            t, path = nearest(times, t0 + tau)
            data, om = snapshot_and_vorticity(path)
            pos = data["position"]
            m = np.isfinite(om) & (pos[:, 0] > x0) & (pos[:, 0] < x1)
            draw_bed(ax, f, x0, x1, layer)
            ax.scatter(pos[m, 0], pos[m, 1], s=0.8, c=om[m], cmap="RdBu_r", vmin=-30, vmax=30, lw=0)
            c = vt.near_bed_circulation(data, om, s["d0"], f, (x_from, x1), NEAR_BED)
            # Per particle too: the band holds much less water on the permeable slope.
            mean_cw = c["clockwise"] / (c["particles"] * s["d0"] ** 2) if c["particles"] else None
            series.append({"after_jet_s": round(t - t0, 3), "clockwise_m2_s": c["clockwise"],
                           "anticlockwise_m2_s": c["anticlockwise"], "particles": c["particles"],
                           "clockwise_per_area_1_s": mean_cw})
            ax.set_xlim(x0, x1)
            ax.set_ylim(0.10, 0.32)
            ax.set_aspect("equal")
            ax.text(0.01, 0.85, "%.2f s after the jet; near-bed circulation %.4f / +%.4f m^2/s"
                    % (t - t0, c["clockwise"], c["anticlockwise"]), transform=ax.transAxes, fontsize=6)
        axes[0, col].set_title("vorticity (1/s, red anticlockwise, -30 to 30), %s slope" % name, fontsize=8)
        numbers[name]["near_bed_circulation"] = {"x_from": x_from, "x_to": x1, "height": NEAR_BED,
                                                 "re_over_d0": VORTICITY_RE, "series": series}
        # The same band in every snapshot from just before the jet to 1.6 s after it.
        full = []
        for t, path in times:
            if t0 - 0.1 <= t <= t0 + 1.6:
                data, om = snapshot_and_vorticity(path)
                c = vt.near_bed_circulation(data, om, s["d0"], f, (x_from, x1), NEAR_BED)
                full.append((t - t0, c["clockwise"], c["anticlockwise"]))
        if full:
            tau_s, cw, acw = (np.array(v) for v in zip(*full))
            circ_ax.plot(tau_s, cw, color="C%d" % col, label="%s, clockwise" % name)
            circ_ax.plot(tau_s, acw, color="C%d" % col, ls="--", label="%s, anticlockwise" % name)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_vorticity.png"), dpi=80)
    plt.close(fig)
    circ_ax.axhline(0.0, color="k", lw=0.5)
    circ_ax.set_xlabel("time after jet emission (s)")
    circ_ax.set_ylabel("near-bed circulation (m^2/s)")
    circ_ax.set_title("fluid within %.0f cm of the bed, from the touchdown point shoreward" % (100 * NEAR_BED), fontsize=9)
    circ_ax.legend(fontsize=7)
    circ_ax.grid(alpha=0.3)
    circ_fig.tight_layout()
    circ_fig.savefig(os.path.join(out, "circulation.png"), dpi=110)
    plt.close(circ_fig)


def column_depth(data, f, x_lo, x_hi, d0):
    """Mean depth of the water that is contiguous with the bed (the layer's surface on the
    permeable slope) in 1 cm columns of [x_lo, x_hi]: a column's water ends at the first
    vertical gap of more than 2 d0, so an overhanging jet above air does not count."""
    pos = data["position"]
    fluid = data["kind"] == 0
    depths = []
    for xa in np.arange(x_lo, x_hi, 0.01):
        m = fluid & (pos[:, 0] >= xa) & (pos[:, 0] < xa + 0.01)
        bed = float(vt.bed_height(f, np.array([xa + 0.005]))[0])
        y = np.sort(pos[m, 1][pos[m, 1] > bed - d0])
        if len(y) == 0 or y[0] > bed + 2 * d0:
            depths.append(0.0)
            continue
        gaps = np.nonzero(np.diff(y) > 2 * d0)[0]
        top = y[gaps[0]] if len(gaps) else y[-1]
        depths.append(top - bed)
    return float(np.mean(depths)) if depths else float("nan")


def crest_front(runs, numbers, tau=0.15, reach=0.10):
    """The paper's permeable-slope observation at 0.15 s after the jet: upwelling under
    the front of the crest and a deeper water column in front of it. Measured at tau after
    the jet on both slopes, about the jet tip of breaker.csv: the mean vertical velocity of
    the fluid below the jet within `reach` behind the tip, and the depth of the water
    contiguous with the bed within `reach` ahead of it (with the still-water depth there)."""
    for name in ("impermeable", "permeable"):
        d = os.path.join(runs, "slope_" + name)
        t0 = numbers[name].get("time_origin", {}).get("time")
        if not os.path.isdir(d) or t0 is None:
            continue
        s = read_summary(d)
        f, d0 = s["flume"], s["d0"]
        b = read_csv(os.path.join(d, "breaker.csv"))
        # The tip at tau, or the last one seen in the 0.1 s before it: once the jet has
        # touched down it covers no air, and breaker.csv has no tip.
        seen = np.nonzero(np.isfinite(b["jet_tip_x"]) & (b["time"] <= t0 + tau + 1e-9) &
                          (b["time"] >= t0 + tau - 0.1))[0]
        if len(seen) == 0:
            numbers[name]["crest_front"] = {"after_jet_s": tau, "jet_tip": None}
            continue
        k = int(seen[-1])
        tip_x, tip_y = float(b["jet_tip_x"][k]), float(b["jet_tip_y"][k])
        t, path = nearest(snapshot_times(d), t0 + tau)
        data = read_snapshot(path)
        pos, vel = data["position"], data["velocity"]
        below = ((data["kind"] == 0) & (pos[:, 0] > tip_x - reach) & (pos[:, 0] < tip_x) &
                 (pos[:, 1] < tip_y - 2 * d0) & (pos[:, 1] > vt.bed_height(f, pos[:, 0])))
        still = f["still_water_depth"] - f["slope"] * (tip_x + 0.5 * reach - f["x_toe"])
        numbers[name]["crest_front"] = {
            "after_jet_s": round(t - t0, 3), "jet_tip": [tip_x, tip_y], "jet_tip_after_jet_s": round(b["time"][k] - t0, 3),
            "reach_m": reach,
            "mean_v_under_crest_front_m_s": float(vel[below, 1].mean()) if below.any() else None,
            "particles_under_crest_front": int(below.sum()),
            "water_depth_ahead_m": column_depth(data, f, tip_x, tip_x + reach, d0),
            "still_water_depth_ahead_m": max(0.0, still)}


def layer_exchange(runs, numbers):
    """Water in the permeable layer: the fluid particles flagged `permeable`, times d0^2
    (each particle's share of the area: m^2 per metre of flume width), every 0.1 s from
    0.3 s before the jet, and the net inflow rate over each 0.1 s. Only the net is
    meaningful: particles at the layer's surface cross it back and forth between
    snapshots, and counting those crossings gives gross flows 100 times the net."""
    d = os.path.join(runs, "slope_permeable")
    t0 = numbers["permeable"].get("time_origin", {}).get("time")
    if not os.path.isdir(d) or t0 is None:
        return
    d0 = read_summary(d)["d0"]
    samples = []
    for t, path in snapshot_times(d):
        if t0 - 0.3 - 1e-6 <= t <= t0 + 1.6 and (not samples or t - samples[-1][0] >= 0.1 - 1e-6):
            data = read_snapshot(path)
            samples.append((t, float(((data["permeable"] != 0) & (data["kind"] == 0)).sum() * d0 * d0)))
    series = [{"after_jet_s": round(t - t0, 3), "in_layer_m2": a,
               "net_inflow_m2_s": (a - samples[k - 1][1]) / (t - samples[k - 1][0]) if k else None}
              for k, (t, a) in enumerate(samples)]
    numbers["permeable"]["layer_exchange"] = series


def cnoidal_eta(th, H, T, x, t):
    """First-order cnoidal elevation (GUIDE section 7) from the summary's theory numbers."""
    m = th["m"]
    K = ellipk(m)
    L = th["wavelength"]
    cn = ellipj(2 * K * (x / L - t / T), m)[1]
    return th["trough_elevation"] + H * cn ** 2


def cnoidal(runs, out, numbers):
    d = os.path.join(runs, "cnoidal_uniform")
    if not os.path.isfile(os.path.join(d, "summary.json")):
        print("figures.py: no finished run in %s; the cnoidal figure is skipped" % d)
        return
    s = read_summary(d)
    th, H, T = s["wave"]["theory"], s["wave"]["height_local"], s["wave"]["period"]
    g = read_csv(os.path.join(d, "gauges.csv"))
    names = [k for k in g if k != "time"]
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.2 * len(names)), sharex=True)
    axes = np.atleast_1d(axes)
    t = g["time"]
    res = {}
    for ax, name in zip(axes, names):
        x = float(name.replace("eta_x", ""))
        ax.plot(t, g[name], label="mpsflume")
        # Theory in phase with the run: its crest passes x at the time of the measured crest
        # in the last full period, so the shapes are compared, not the start-up delay.
        sel = t > t[-1] - T
        tc = t[sel][np.nanargmax(g[name][sel])]
        phase = tc - x / th["celerity"]
        tt = np.linspace(max(x / th["celerity"] + T, t[0]), t[-1], 800)
        ax.plot(tt, cnoidal_eta(th, H, T, x, tt - phase), "--", label="first-order cnoidal theory")
        ax.set_ylabel("eta at x = %.2f m" % x)
        ax.grid(alpha=0.3)
        e = g[name][sel]
        res[name] = {"height": float(np.nanmax(e) - np.nanmin(e)), "crest": float(np.nanmax(e))}
    axes[0].legend(fontsize=8)
    axes[0].set_title("uniform depth h = %.2f m, H = %.4f m, T = %.1f s, L = %.3f m" % (th["depth"], H, T, th["wavelength"]))
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_cnoidal.png"), dpi=110)
    plt.close(fig)
    numbers["cnoidal"] = {"theory": th, "height_local": H, "last_period": res}


def main():
    runs, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    numbers = {"impermeable": {}, "permeable": {}}
    snapshots(runs, out, numbers)
    vectors(runs, out, numbers)
    runup(runs, out, numbers)
    observations(runs, out, numbers)
    vorticity(runs, out, numbers)
    crest_front(runs, numbers)
    layer_exchange(runs, numbers)
    cnoidal(runs, out, numbers)
    with open(os.path.join(out, "numbers.json"), "w") as f:
        json.dump(numbers, f, indent=2)
    print(json.dumps(numbers, indent=2)[:4000])


if __name__ == "__main__":
    main()
