#!/usr/bin/env python3
"""Irregular waves in a flat channel: Hm0 and Tp two peak wavelengths from the paddle.

Runs input/irregular_channel.yaml (JONSWAP Hm0 = 0.03 m, Tp = 1.5 s, gamma = 3.3 in 0.25 m of
water, absorbing zone before the end wall) at one d0, then measures, at the gauge nearest two
peak wavelengths from the paddle, the spectral Hm0 and Tp and the zero-crossing statistics
(jobs/post/wave_stats.py) after --start, and compares them with the target. Issue 18 asks for
Hm0 and Tp within 5 % over at least 200 waves (end time ~300 s); a record that is shorter is
reported as such, with its number of waves. Draws the measured spectrum against the target.

  python3 jobs/bench/irregular_channel.py                          # d0 = 0.025 m, 300 s (hours on one core)
  python3 jobs/bench/irregular_channel.py --end-time 40 --np 2     # a short record
  python3 jobs/bench/irregular_channel.py --wall-limit 600         # what 10 minutes make
  python3 jobs/bench/irregular_channel.py --analyse-only --workdir /tmp/mpsflume_irregular

The default start of the analysis is the ramp plus twice the peak's group-velocity travel time
to the gauge: the slower short components (group velocity 0.4 m/s at 3 fp) arrive late, and
the first waves are the ramp's.
"""
import argparse
import json
import math
import os
import shlex
import signal
import subprocess
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "jobs", "post"))
import numpy as np  # noqa: E402
import wave_stats  # noqa: E402

TOLERANCE = 0.05  # issue 18: Hm0 and Tp within 5 % of the target
TARGET_WAVES = 200
STOPPED_ON_SIGNAL = 75  # kExitCheckpointedOnSignal (src/core/stop_signal.hpp)


def group_velocity(T, h, g=9.81):
    """Linear group velocity (m/s) at period T and depth h (Newton on omega^2 = g k tanh kh)."""
    omega = 2.0 * math.pi / T
    alpha = omega * omega * h / g
    y = alpha / math.sqrt(math.tanh(alpha))
    for _ in range(50):
        th = math.tanh(y)
        y -= (y * th - alpha) / (th + y * (1.0 - th * th))
    k = y / h
    n = 0.5 * (1.0 + 2.0 * y / math.sinh(2.0 * y))
    return n * omega / k


def plot_series(path, t, measured, target, x):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9.0, 3.0))
    ax.plot(t, measured, "k-", lw=0.7, label="measured")
    ax.plot(t, target, "r-", lw=0.9, label="linear target")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("eta (m)")
    ax.set_title("surface at x = %g m" % x, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--d0", type=float, default=0.025, help="particle spacing [m] (default %(default)s: coarse)")
    ap.add_argument("--end-time", type=float, default=300.0, help="simulated time [s] (default %(default)s)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks (default %(default)s)")
    ap.add_argument("--start", type=float, default=None, help="analysis start [s] (default: see below)")
    ap.add_argument("--workdir", default="/tmp/mpsflume_irregular", help="run folder (default %(default)s)")
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"))
    ap.add_argument("--case", default=os.path.join(REPO, "input", "irregular_channel.yaml"))
    ap.add_argument("--extra", default="", help="more mpsflume options, e.g. '-dt_max 0.004'")
    ap.add_argument("--nice", type=int, default=10, help="run the solver under nice -n N (default %(default)s)")
    ap.add_argument("--wall-limit", type=float, default=None,
                    help="stop the run after this many wall-clock seconds and analyse what it made")
    ap.add_argument("--analyse-only", action="store_true", help="only analyse an earlier run in --workdir")
    args = ap.parse_args(argv)
    out = os.path.join(args.workdir, "output")
    if not args.analyse_only:
        os.makedirs(args.workdir, exist_ok=True)
        env = dict(os.environ)
        for k in ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "OMPI_MCA_rmaps_base_oversubscribe"):
            env.setdefault(k, "1")
        env.setdefault("OMPI_MCA_hwloc_base_binding_policy", "none")
        # One rank runs without mpiexec, so that the stop signal reaches the solver itself;
        # mpiexec passes SIGUSR1 on to its ranks.
        launcher = [] if args.np == 1 else ["mpiexec", "-n", str(args.np)]
        cmd = ["nice", "-n", str(args.nice)] + launcher + [args.exe, "-options_file_yaml", args.case,
               "-d0", repr(args.d0), "-end_time", repr(args.end_time), "-output_dir", out, "-output_interval", "0",
               "-output_overwrite"] + shlex.split(args.extra)
        print(" ".join(shlex.quote(c) for c in cmd), flush=True)
        with open(os.path.join(args.workdir, "stdout.txt"), "w") as log:
            proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
            try:
                rc = proc.wait(timeout=args.wall_limit)
            except subprocess.TimeoutExpired:
                # The solver checkpoints, writes summary.json and stops at the end of the step.
                proc.send_signal(signal.SIGUSR1)
                rc = proc.wait()
                print("stopped at the wall limit of %g s (exit %d)" % (args.wall_limit, rc))
        if rc not in (0, STOPPED_ON_SIGNAL):
            print(open(os.path.join(args.workdir, "stdout.txt")).read()[-3000:])
            return rc
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    theory = summary["wave"]["theory"]
    h, tp = theory["depth"], theory["tp"]
    lp = 2.0 * math.pi * h / theory["kp_h"]
    ramp = theory.get("ramp_periods", 2.0) * tp
    _, data = wave_stats.read_columns(os.path.join(out, "gauges.csv"))
    rows_all, _, _ = wave_stats.gauge_stats(out, 0.0)
    gauge = min(rows_all, key=lambda r: abs(r["x"] - 2.0 * lp))
    start = args.start if args.start is not None else ramp + 2.0 * gauge["x"] / group_velocity(tp, h)
    rows, spectra, _ = wave_stats.gauge_stats(out, start)
    row = next(r for r in rows if r["gauge"] == gauge["gauge"])
    f, psd = spectra[rows.index(row)]
    png = os.path.join(args.workdir, "irregular_channel_spectrum.png")
    wave_stats.plot_spectrum(png, row, f, psd, theory)
    # The linear target at the gauge over the same window: a short record's own Hm0 and Tp
    # differ from the spectrum's, and the time series shows what the gauge misses.
    t_all = data[:, 0]
    keep = t_all >= start
    eta_target = wave_stats.target_elevation(summary["wave"], row["x"], t_all[keep])
    target_row = None
    if eta_target is not None:
        eta_meas = data[keep, row["gauge"]]
        dt = float(np.median(np.diff(t_all)))
        f_t, psd_t = wave_stats.welch(eta_target, dt, max(8, int(round(row["duration"] / 4.0 / dt))))
        target_row = wave_stats.spectral_stats(f_t, psd_t)
        target_row.update(wave_stats.height_stats(*wave_stats.zero_up_crossing(t_all[keep], eta_target)))
        target_row["corr"] = float(np.corrcoef(eta_meas, eta_target)[0, 1])
        plot_series(os.path.join(args.workdir, "irregular_channel_series.png"), t_all[keep], eta_meas, eta_target,
                    row["x"])
    e_h = row["hm0"] / theory["hm0"] - 1.0
    e_t = row["tp"] / tp - 1.0
    print("d0 %g m (depth %.4f m), simulated %.1f s, wall %.0f s, %d particles on %d rank(s)" % (
        args.d0, h, summary.get("simulated_time", math.nan), summary.get("wall_time", math.nan),
        summary.get("particles", {}).get("total", 0), summary.get("ranks", args.np)))
    print("gauge %d at x = %.3f m (%.2f Lp, Lp = %.3f m), analysed from %.1f s: %.1f s, %d zero-up-crossing waves%s" % (
        row["gauge"], row["x"], row["x"] / lp, lp, start, row["duration"], row["n_waves"],
        "" if row["n_waves"] >= TARGET_WAVES else " (fewer than the %d the issue asks)" % TARGET_WAVES))
    print("  Hm0 %.4f m against %.4f m: %+.1f %%   %s" % (row["hm0"], theory["hm0"], 100 * e_h,
                                                        "within 5 %" if abs(e_h) <= TOLERANCE else "OUTSIDE 5 %"))
    print("  Tp  %.3f s against %.3f s: %+.1f %%   %s" % (row["tp"], tp, 100 * e_t,
                                                       "within 5 %" if abs(e_t) <= TOLERANCE else "OUTSIDE 5 %"))
    print("  H1/3 %.4f m, Hmax %.4f m, Tm %.3f s" % (row["h_third"], row["h_max"], row["t_mean"]))
    if target_row:
        print("linear target at the gauge over the same window: Hm0 %.4f m, Tp %.3f s, H1/3 %.4f m, %d waves, "
              "Tm %.3f s;" % (target_row["hm0"], target_row["tp"], target_row["h_third"], target_row["n_waves"],
                              target_row["t_mean"]))
        print("  measured / target Hm0 %.3f; correlation of the two series %.3f" % (
            row["hm0"] / target_row["hm0"], target_row["corr"]))
        print("series plot: %s" % os.path.join(args.workdir, "irregular_channel_series.png"))
    print("spectrum plot: %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
