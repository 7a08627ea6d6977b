#!/usr/bin/env python3
"""Wave, runup and overtopping statistics of a run's output folder.

  python3 jobs/post/wave_stats.py output/irregular_channel --start 3
  python3 jobs/post/wave_stats.py output/slope_impermeable --no-plot

Per gauge (gauges.csv: time, then eta in m at each -gauge_x), after --start (s; skips the
paddle's ramp and the time the waves need to reach the gauge):
  zero-up-crossing waves: their number, H1/3 (mean of the highest third), Hmax, Hmean and
  Tm (the mean zero-crossing period), crossings found by linear interpolation between samples,
  heights as the largest minus the smallest sample between two up-crossings;
  spectral: Hm0 = 4 sqrt(m0) and Tp = 1 / fp from a Welch estimate (Hann window, half-overlapping
  segments of --segment s, default a quarter of the record, mean removed per segment), m0 the
  integral of the estimate, fp its largest bin refined by a parabola through it and its two
  neighbours.
With a target spectrum in summary.json (runs with -wave_type irregular), a PNG per gauge,
spectrum_gauge<N>.png, draws the estimate against it.

Runup (runup.csv: time, shoreline_x, shoreline_y, runup): the series after --start, its
individual maxima (the highest runup between two zero-down-crossings of runup minus its mean:
one per wave that reaches the slope), R2% (the level exceeded by 2 % of them, the 98th
percentile with linear interpolation) and Rmax. Overtopping (overtopping.csv: time,
volume_per_width, discharge; cumulative m^3/m and m^3/s/m): the mean discharge
q = (V(t_end) - V(start)) / (t_end - start).

Writes wave_stats.csv (one row per gauge) and runup_stats.csv (one row; when runup.csv or
overtopping.csv is there) into the output folder and prints a table.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

WAVE_FIELDS = ["gauge", "x", "start", "duration", "n_waves", "h_third", "h_max", "h_mean", "t_mean", "hm0", "tp",
               "target_hm0", "target_tp"]
RUNUP_FIELDS = ["start", "duration", "n_runup", "r2_percent", "r_max", "r_mean", "overtopping_q"]


def read_columns(path):
    """Header names and a float array (rows x columns); 'nan' cells become NaN."""
    with open(path) as f:
        rows = list(csv.reader(f))
    header = [h.strip() for h in rows[0]]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    return header, data.reshape(-1, len(header))


def zero_up_crossing(t, eta):
    """Zero-up-crossing waves of eta about its mean: (heights, periods) arrays."""
    e = eta - eta.mean()
    up = np.nonzero((e[:-1] < 0.0) & (e[1:] >= 0.0))[0]
    if len(up) < 2:
        return np.array([]), np.array([])
    tc = t[up] - e[up] * (t[up + 1] - t[up]) / (e[up + 1] - e[up])
    heights = np.array([e[a + 1:b + 1].max() - e[a + 1:b + 1].min() for a, b in zip(up[:-1], up[1:])])
    return heights, np.diff(tc)


def height_stats(heights, periods):
    n = len(heights)
    if n == 0:
        return {"n_waves": 0, "h_third": math.nan, "h_max": math.nan, "h_mean": math.nan, "t_mean": math.nan}
    top = np.sort(heights)[::-1][:max(1, n // 3)]
    return {"n_waves": n, "h_third": float(top.mean()), "h_max": float(heights.max()),
            "h_mean": float(heights.mean()), "t_mean": float(periods.mean())}


def welch(eta, dt, segment_samples):
    """One-sided Welch density (m^2/Hz) at frequencies k / (segment_samples dt), k >= 0."""
    n = min(len(eta), segment_samples)
    step = max(1, n // 2)
    window = np.hanning(n)
    norm = dt / (window ** 2).sum()
    acc = np.zeros(n // 2 + 1)
    count = 0
    for a in range(0, len(eta) - n + 1, step):
        seg = eta[a:a + n] - eta[a:a + n].mean()
        acc += np.abs(np.fft.rfft(seg * window)) ** 2
        count += 1
    psd = acc / count * norm
    psd[1:] *= 2.0  # one-sided: the negative frequencies' share ...
    if n % 2 == 0:
        psd[-1] /= 2.0  # ... except at Nyquist, which has no mirror
    return np.fft.rfftfreq(n, dt), psd


def spectral_stats(f, psd):
    df = f[1] - f[0]
    m0 = psd.sum() * df
    k = int(np.argmax(psd[1:])) + 1
    fp = f[k]
    if 1 <= k < len(psd) - 1:
        a, b, c = psd[k - 1], psd[k], psd[k + 1]
        denom = a - 2.0 * b + c
        if denom < 0.0:
            fp = f[k] + 0.5 * (a - c) / denom * df
    return {"hm0": 4.0 * math.sqrt(m0), "tp": 1.0 / fp if fp > 0 else math.nan}


def target_density(theory, f):
    """The run's target S(f) (m^2/Hz) from summary.json's wave theory (irregular_wave.hpp)."""
    fp = 1.0 / theory["tp"]
    x = np.maximum(np.asarray(f, dtype=float) / fp, 1e-6)
    sigma = np.where(x <= 1.0, 0.07, 0.09)
    shape = np.exp(-1.25 / x ** 4) / x ** 5 * theory["gamma"] ** np.exp(-(x - 1.0) ** 2 / (2.0 * sigma ** 2))
    return theory["density_scale"] * shape


def target_elevation(wave, x, t):
    """Linear target surface (m) at x from the paddle, from summary.json's component table
    (eta = sum a cos(omega t + phase - k x), irregular_wave.hpp); None without the table."""
    comp = wave.get("components") if wave else None
    if not comp:
        return None
    f, a, k, ph = (np.asarray(comp[n], dtype=float) for n in ("f", "amplitude", "k", "phase"))
    t = np.asarray(t, dtype=float)
    eta = np.zeros_like(t)
    for j in range(0, len(f), 200):  # blocks of components: bounded memory for long records
        arg = 2.0 * np.pi * f[j:j + 200, None] * t[None, :] + (ph[j:j + 200] - k[j:j + 200] * x)[:, None]
        eta += (a[j:j + 200, None] * np.cos(arg)).sum(axis=0)
    return eta


def runup_maxima(runup):
    """Highest runup between consecutive zero-down-crossings of runup minus its mean."""
    r = runup - runup.mean()
    down = np.nonzero((r[:-1] >= 0.0) & (r[1:] < 0.0))[0]
    return np.array([runup[a + 1:b + 1].max() for a, b in zip(down[:-1], down[1:])])


def runup_stats(t, runup):
    ok = np.isfinite(runup)
    maxima = runup_maxima(runup[ok]) if ok.sum() > 2 else np.array([])
    if len(maxima) == 0:
        return {"n_runup": 0, "r2_percent": math.nan, "r_max": math.nan, "r_mean": math.nan}
    return {"n_runup": len(maxima), "r2_percent": float(np.percentile(maxima, 98.0)), "r_max": float(maxima.max()),
            "r_mean": float(maxima.mean())}


def mean_discharge(t, volume, start):
    keep = t >= start
    if keep.sum() < 2:
        return math.nan
    tk, vk = t[keep], volume[keep]
    return float((vk[-1] - vk[0]) / (tk[-1] - tk[0]))


def wave_theory(run):
    path = os.path.join(run, "summary.json")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        wave = json.load(f).get("wave", {})
    theory = wave.get("theory", {})
    return theory if wave.get("type") == "irregular" and "density_scale" in theory else None


def gauge_stats(run, start=0.0, segment=None):
    """One dict per gauge, plus (f, psd) for the plots."""
    header, data = read_columns(os.path.join(run, "gauges.csv"))
    t_all = data[:, 0]
    keep = t_all >= start
    t = t_all[keep]
    if len(t) < 8:
        raise SystemExit("gauges.csv: fewer than 8 samples after --start %g s" % start)
    dt = float(np.median(np.diff(t)))
    seg = int(round((segment if segment else (t[-1] - t[0]) / 4.0) / dt))
    theory = wave_theory(run)
    rows, spectra = [], []
    for j, name in enumerate(header[1:], start=1):
        eta = data[keep, j]
        x = float(name[len("eta_x"):]) if name.startswith("eta_x") else math.nan
        row = {"gauge": j, "x": x, "start": float(t[0]), "duration": float(t[-1] - t[0])}
        row.update(height_stats(*zero_up_crossing(t, eta)))
        f, psd = welch(eta, dt, max(seg, 8))
        row.update(spectral_stats(f, psd))
        row["target_hm0"] = theory["hm0"] if theory else ""
        row["target_tp"] = theory["tp"] if theory else ""
        rows.append(row)
        spectra.append((f, psd))
    return rows, spectra, theory


def plot_spectrum(path, row, f, psd, theory):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    ax.plot(f, psd, "k-", lw=1.2, label="measured (Welch), Hm0 %.4f m, Tp %.3f s" % (row["hm0"], row["tp"]))
    if theory:
        ff = np.linspace(0.0, 1.2 * theory["f_max"], 600)
        ax.plot(ff, target_density(theory, ff), "r--", lw=1.2,
                label="target %s, Hm0 %.4f m, Tp %.3f s" % (theory["spectrum"], theory["hm0"], theory["tp"]))
        ax.axvspan(theory["f_min"], theory["f_max"], color="0.9", zorder=0, label="component band")
        ax.set_xlim(0.0, 1.2 * theory["f_max"])
    ax.set_xlabel("f (Hz)")
    ax.set_ylabel("S(f) (m$^2$/Hz)")
    ax.set_title("gauge %d at x = %g m, %d waves over %.0f s" % (row["gauge"], row["x"], row["n_waves"],
                                                                  row["duration"]), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_csv(path, fields, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})


def fmt(v, spec="%.4g"):
    return "-" if v == "" or v is None or (isinstance(v, float) and math.isnan(v)) else spec % v


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("output_dir", help="a run's output folder")
    ap.add_argument("--start", type=float, default=0.0, help="ignore samples before this time [s] (default 0)")
    ap.add_argument("--segment", type=float, default=None,
                    help="Welch segment length [s] (default: a quarter of the record after --start)")
    ap.add_argument("--no-plot", action="store_true", help="no spectrum PNGs")
    args = ap.parse_args(argv)
    run = os.path.abspath(args.output_dir)
    did = False
    if os.path.isfile(os.path.join(run, "gauges.csv")):
        rows, spectra, theory = gauge_stats(run, args.start, args.segment)
        write_csv(os.path.join(run, "wave_stats.csv"), WAVE_FIELDS, rows)
        print("%5s %8s %7s %9s %9s %9s %9s %8s %8s %10s %9s" % ("gauge", "x", "waves", "H1/3", "Hmax", "Hm0",
                                                               "target", "Tm", "Tp", "target Tp", "duration"))
        for r in rows:
            print("%5d %8s %7d %9s %9s %9s %9s %8s %8s %10s %9s" % (
                r["gauge"], fmt(r["x"]), r["n_waves"], fmt(r["h_third"]), fmt(r["h_max"]), fmt(r["hm0"]),
                fmt(r["target_hm0"]), fmt(r["t_mean"]), fmt(r["tp"]), fmt(r["target_tp"]), fmt(r["duration"])))
        if not args.no_plot:
            for r, (f, psd) in zip(rows, spectra):
                plot_spectrum(os.path.join(run, "spectrum_gauge%d.png" % r["gauge"]), r, f, psd, theory)
        print("wave_stats.csv: %s" % os.path.join(run, "wave_stats.csv"))
        did = True
    runup_path = os.path.join(run, "runup.csv")
    over_path = os.path.join(run, "overtopping.csv")
    # A flat channel writes runup.csv too, all NaN (no shoreline): nothing to report then.
    has_runup = os.path.isfile(runup_path) and np.isfinite(read_columns(runup_path)[1][:, -1]).any()
    if has_runup or os.path.isfile(over_path):
        row = {"start": args.start, "duration": "", "n_runup": 0, "r2_percent": math.nan, "r_max": math.nan,
               "r_mean": math.nan, "overtopping_q": ""}
        if has_runup:
            header, data = read_columns(runup_path)
            keep = data[:, 0] >= args.start
            t, r = data[keep, 0], data[keep, header.index("runup")]
            row.update(runup_stats(t, r))
            row["duration"] = float(t[-1] - t[0]) if len(t) > 1 else ""
        if os.path.isfile(over_path):
            header, data = read_columns(over_path)
            row["overtopping_q"] = mean_discharge(data[:, 0], data[:, header.index("volume_per_width")], args.start)
        write_csv(os.path.join(run, "runup_stats.csv"), RUNUP_FIELDS, [row])
        print("runup: %d maxima, R2%% %s m, Rmax %s m, mean %s m; mean overtopping q %s m^3/s/m" % (
            row["n_runup"], fmt(row["r2_percent"]), fmt(row["r_max"]), fmt(row["r_mean"]), fmt(row["overtopping_q"])))
        print("runup_stats.csv: %s" % os.path.join(run, "runup_stats.csv"))
        did = True
    if not did:
        raise SystemExit("no gauges.csv, runup.csv or overtopping.csv in %s" % run)
    return 0


if __name__ == "__main__":
    sys.exit(main())
