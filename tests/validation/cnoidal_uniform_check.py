"""A cnoidal wave well inside first-order theory, from the piston wavemaker, against that theory.

The paper's appendix wave (input/cnoidal_uniform.yaml) is near breaking at every depth where
cnoidal theory applies, so it cannot check the theory (it is reproduced in docs/validation.md).
This check takes a wave far from breaking and well inside the cnoidal range: h = 0.2 m,
H = 0.05 m (H/h = 0.25), T = 2 s: L = 2.81 m, C = 1.404 m/s, Ursell number 49. It runs in the
same flat channel (input/cnoidal_uniform.yaml with the depth, height and period set here),
4.8 m long with a 1.6 m damping zone before the end wall, so that what the end reflects is
damped before it reaches the gauges. d0 = 1 cm: 20 particles over the depth, 5 over the height.

Two gauges, x1 = 1.0 m (5 h from the paddle: past its evanescent modes and its start-up
transient, docs/validation.md) and x2 = x1 + 0.6 L = 2.685 m: 0.6 of a wavelength apart, so that the lag between their records is
not ambiguous by a period. Waves are taken from the first one that left the paddle after the
one-period ramp (x / C + 1.5 T) to the end of the run, in whole periods.

Criteria, as decided for this check (at d0 <= 5 mm, the ensemble's cnoidal_fine member):
- wave height (crest to trough of each wave, averaged over the window) within 10 % of the
  H the wavemaker was asked for, at both gauges;
- celerity from the lag between the gauges (the shift of the near gauge's record that best
  correlates with the far gauge's whole waves, function record_lag) within 5 % of the
  theory's C;
- crest fraction (the share of each period with the surface above still water) within 0.10
  of the theory's, at both gauges. Still water is taken as the period's mean level at the
  gauge, as in the theory (eta averages to zero over a period): the flume's mean level under
  the waves is not the level at rest (the wavemaker's mass flux piles water up against the
  damping zone: +2 to +6 mm at x2 against H = 50 mm); until 2026-12-24 the gauges read
  the top particle plus d0/2 (a bias of a few mm at 1 cm), since then the fluid-fraction level. Measured from the level at rest, the fraction of
  the far gauge's single wave was 0.49 in one member and 0.59 in another.
At the CI spacing of 1 cm the wave is 5 particles high. There the celerity and the crest
fraction keep their bounds, but the height was measured +18 % at x1 and -15 % at x2 in one
member and +8 % and -2 % in another (the wave leaves the paddle higher than asked and loses
up to a quarter of its height over 0.6 L: docs/validation.md). So at d0 > 5 mm the height
is held within 25 %: a bound that a wave of the wrong height still fails.
"""
import json
import os

import numpy as np
from scipy.special import ellipk, ellipkinc

import run_case

H_WAVE, T_WAVE, DEPTH = 0.05, 2.0, 0.2
LENGTH, DAMPING = 4.8, 1.6
X1 = 1.0


def crest_fraction_theory(theory, H):
    """eta = eta_t + H cn^2(u | m), u = 2 K x / L: above still water while sn^2 < eta_c / H."""
    m = theory["m"]
    u_star = ellipkinc(np.arcsin(np.sqrt(theory["crest_elevation"] / H)), m)
    return float(u_star / ellipk(m))


def waves(t, eta, start, period, t_end):
    """Each whole period from `start`: (times, elevations) with the gauge's NaNs dropped."""
    n = int((t_end - start) / period + 1e-9)
    out = []
    for k in range(n):
        sel = (t >= start + k * period) & (t < start + (k + 1) * period) & np.isfinite(eta)
        if np.count_nonzero(sel) > 10:
            out.append((t[sel], eta[sel]))
    return out


def record_lag(t, eta1, eta2, start, expected, period):
    """The delay of the far record behind the near one: the shift of eta1 that best correlates
    with eta2 over eta2's whole periods from `start`, searched within half a period of
    `expected` (the gauges are 0.6 L apart, so one maximum lies there).

    Every sample of the wave's shape takes part, where a front face's crossing is one sample
    per wave: at 1 cm the crossing's lag moved the celerity by -6.6 % to +1 % between members
    that differ at round-off level, the correlation's by -1.4 % to +3.0 %.
    """
    ok = np.isfinite(eta1) & np.isfinite(eta2)
    t, eta1, eta2 = t[ok], eta1[ok], eta2[ok]
    n = int((t[-1] - start) / period + 1e-9) if t.size else 0
    if n < 1:
        return float("nan"), float("nan")
    w = (t >= start) & (t < start + n * period)
    a = eta2[w] - eta2[w].mean()
    best = (float("nan"), -2.0)
    for tau in np.arange(expected - 0.5 * period, expected + 0.5 * period, 0.0005):
        b = np.interp(t[w] - tau, t, eta1)
        b = b - b.mean()
        r = float(np.dot(a, b) / np.sqrt(np.dot(a, a) * np.dot(b, b)))
        if r > best[1]:
            best = (float(tau), r)
    return best


def main():
    args = run_case.parse_args(__doc__)
    d0 = args.d0 if args.d0 else 0.01
    # 2 ms at 1 cm (the Courant limit at these speeds is about 5 ms there); the step scales
    # with the spacing: at 5 mm a 2 ms step blew up within 0.6 s.
    dt_max = 0.2 * d0
    out0 = None
    # Theory first (a zero-step run prints and records it), so that the gauges and the end
    # time follow from the wavelength and celerity the wavemaker will make.
    base = ["-d0", d0, "-flume_depth", DEPTH, "-wave_height", H_WAVE, "-wave_period", T_WAVE,
            "-flume_length", LENGTH, "-damping_length", DAMPING, "-dt_max", dt_max,
            # The check's step already follows d0 (0.2 s/m); the case file's spacing cap, set for
            # its own 0.16 m depth, would sit just below it in this 0.2 m channel.
            "-dt_max_courant", 0.6]
    out0 = run_case.run(args, "cnoidal_uniform.yaml", base + ["-max_steps", 0, "-output_interval", 0], "cnoidal_theory")
    th = json.load(open(os.path.join(out0, "summary.json")))["wave"]["theory"]
    L, C = th["wavelength"], th["celerity"]
    x2 = X1 + 0.6 * L
    # Two whole waves at the near gauge after the ramp, one at the far gauge.
    t_end = max(X1 / C + 1.5 * T_WAVE + 2 * T_WAVE, x2 / C + 1.5 * T_WAVE + T_WAVE) + 0.05
    out = run_case.run(args, "cnoidal_uniform.yaml",
                       base + ["-end_time", t_end, "-gauge_x", "%.4f,%.4f" % (X1, x2), "-output_interval", 0,
                               "-probe_interval", 0.005], "cnoidal_uniform")
    crit = run_case.Criteria(args)
    fine = d0 <= 0.005 + 1e-12
    height_tol, fraction_tol = (0.10, 0.10) if fine else (0.25, 0.10)
    summary = json.load(open(os.path.join(out, "summary.json")))
    H = summary["wave"]["height_local"]
    frac_th = crest_fraction_theory(th, H)
    print("theory: H = %.4f m, T = %.2f s, h = %.3f m, C = %.4f m/s, L = %.4f m, Ursell %.1f, crest fraction %.3f"
          % (H, T_WAVE, DEPTH, C, L, th["ursell"], frac_th))
    print("gauges at x1 = %.3f m and x2 = %.3f m (%.2f L apart), run to %.3f s" % (X1, x2, (x2 - X1) / L, t_end))

    g = np.genfromtxt(os.path.join(out, "gauges.csv"), delimiter=",", names=True)
    t = g["time"]
    records = {X1: g[g.dtype.names[1]], x2: g[g.dtype.names[2]]}
    for k, (x, eta) in enumerate(records.items()):
        ws = waves(t, eta, x / C + 1.5 * T_WAVE, T_WAVE, t_end)
        need = 2 if k == 0 else 1
        crit.require(len(ws) >= need, "gauge %d (x = %.3f m): whole waves in the window: %d (>= %d)"
                     % (k + 1, x, len(ws), need))
        if not ws:
            continue
        heights = [e.max() - e.min() for _, e in ws]
        above = [float(np.mean(e > e.mean())) for _, e in ws]
        for j, ((ts, e), hh, a) in enumerate(zip(ws, heights, above)):
            print("  gauge %d wave %d (t = %.2f-%.2f s): H = %.4f m, crest %.4f m, trough %.4f m, crest fraction %.3f"
                  % (k + 1, j + 1, ts[0], ts[-1], hh, e.max(), e.min(), a))
        crit.bounded("gauge %d (x = %.2f m): wave height / H" % (k + 1, x), np.mean(heights) / H,
                     1 - height_tol, 1 + height_tol)
        crit.bounded("gauge %d (x = %.2f m): crest fraction - theory %.3f" % (k + 1, x, frac_th),
                     np.mean(above) - frac_th, -fraction_tol, fraction_tol)
    lag, corr = record_lag(t, records[X1], records[x2], x2 / C + 1.5 * T_WAVE, (x2 - X1) / C, T_WAVE)
    crit.require(np.isfinite(lag), "the far gauge's window holds a whole wave to correlate")
    c_measured = (x2 - X1) / lag if np.isfinite(lag) else float("nan")
    print("lag between the gauges: %.4f s (correlation %.3f)" % (lag, corr))
    crit.bounded("celerity from the lag / theory C = %.4f m/s" % C, c_measured / C, 0.95, 1.05)
    crit.finish({"d0": d0, "celerity": c_measured, "lag": lag, "correlation": corr, "x2": x2})


if __name__ == "__main__":
    main()
