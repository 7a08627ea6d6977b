#!/usr/bin/env python3
"""Incident and reflected waves from two surface gauges (Goda & Suzuki 1976).

  /usr/bin/python3 jobs/post/reflection.py output/run --gauges 0.6,0.9 --depth 0.2 --period 1.6 \
      --start 16 --end 32

Two gauges a distance dx apart on a flat bed see, at each frequency f, the sum of a wave
travelling in +x (incident, from the paddle) and one travelling in -x (reflected). With
eta_j(t) = Re[Z_j exp(-i w t)] the complex amplitude at gauge j (x_j),
    Z_j = A_I exp(i k x_j) + A_R exp(-i k x_j),
and k from linear dispersion w^2 = g k tanh(k h), the 2x2 system gives A_I and A_R; its
determinant is -2i sin(k dx), so a frequency is used only where 0.1 pi <= k dx <= 0.9 pi
(Goda & Suzuki's band). The reflection coefficient is K_r = sqrt(E_R / E_I), E the sums of
|A|^2 over the used frequencies within --band of the wave frequency 1/period (the whole used
band when no period is given). Records are cut to a whole number of periods, so a regular
wave falls on one FFT bin. Bound harmonics of a nonlinear wave do not travel at the free
wave's speed, which is why the default band keeps the first harmonic only.

Writes nothing unless --csv is given; prints a_I, a_R (amplitudes, m) and K_r.
"""
import argparse
import csv
import math
import sys

import numpy as np

G = 9.81


def wavenumber(omega, h, g=G):
    """Linear dispersion w^2 = g k tanh(k h), by Newton from the shallow-water guess."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    k = np.where(omega > 0, omega / np.sqrt(g * h), 0.0)
    for _ in range(60):
        f = g * k * np.tanh(k * h) - omega ** 2
        th = np.tanh(k * h)
        df = g * th + g * k * h * (1.0 - th ** 2)
        step = np.where(df > 0, f / np.where(df > 0, df, 1.0), 0.0)
        k = k - step
    return k


def separate(t, eta1, eta2, x1, x2, h, period=None, band=0.5, g=G):
    """Incident and reflected amplitudes (m) and K_r from two gauge records on one time base.

    Returns dict(a_incident, a_reflected, kr, frequencies used). `band`: the fraction of the
    wave frequency on either side of it that counts (0.5: from f/2 to 3f/2)."""
    t = np.asarray(t, dtype=float)
    eta1 = np.asarray(eta1, dtype=float)
    eta2 = np.asarray(eta2, dtype=float)
    dt = float(np.median(np.diff(t)))
    n = len(t)
    if period:
        n_per = int(math.floor((t[-1] - t[0] + dt) / period))
        if n_per < 1:
            raise ValueError("the record is shorter than one period")
        n = int(round(n_per * period / dt))
        n = min(n, len(t))
    e1 = eta1[:n] - np.mean(eta1[:n])
    e2 = eta2[:n] - np.mean(eta2[:n])
    # numpy's forward FFT uses exp(-i w t) with w > 0 at positive bins; Z = 2 X / n is the
    # complex amplitude of Re[Z exp(+i w t)], so its conjugate is ours.
    z1 = np.conj(2.0 * np.fft.rfft(e1) / n)
    z2 = np.conj(2.0 * np.fft.rfft(e2) / n)
    f = np.fft.rfftfreq(n, dt)
    k = wavenumber(2 * math.pi * f, h, g)
    dx = abs(x2 - x1)
    kd = k * dx
    use = (kd >= 0.1 * math.pi) & (kd <= 0.9 * math.pi) & (f > 0)
    if period:
        f0 = 1.0 / period
        kd0 = float(wavenumber(2 * math.pi * f0, h, g)[0]) * dx
        if not 0.1 * math.pi <= kd0 <= 0.9 * math.pi:
            raise ValueError("k dx = %.3f at the wave frequency is outside 0.1 pi to 0.9 pi: move the gauges" % kd0)
        use &= np.abs(f - f0) <= band * f0
    if not np.any(use):
        raise ValueError("no frequency with 0.1 pi <= k dx <= 0.9 pi in the band: move the gauges")
    det = np.exp(1j * k * (x1 - x2)) - np.exp(-1j * k * (x1 - x2))
    with np.errstate(divide="ignore", invalid="ignore"):
        a_i = (z1 * np.exp(-1j * k * x2) - z2 * np.exp(-1j * k * x1)) / det
        a_r = (z2 * np.exp(1j * k * x1) - z1 * np.exp(1j * k * x2)) / det
    e_i = float(np.sum(np.abs(a_i[use]) ** 2))
    e_r = float(np.sum(np.abs(a_r[use]) ** 2))
    return {"a_incident": math.sqrt(e_i), "a_reflected": math.sqrt(e_r),
            "kr": math.sqrt(e_r / e_i) if e_i > 0 else float("nan"), "frequencies": f[use]}


def read_gauges(path):
    with open(path) as fh:
        rows = list(csv.reader(fh))
    header = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    xs = [float(h[len("eta_x"):]) for h in header[1:]]
    return data[:, 0], xs, data[:, 1:]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("output_dir")
    ap.add_argument("--gauges", required=True, help="x1,x2 of two -gauge_x columns of gauges.csv (m)")
    ap.add_argument("--depth", type=float, required=True, help="still-water depth (m)")
    ap.add_argument("--period", type=float, help="wave period (s)")
    ap.add_argument("--band", type=float, default=0.5)
    ap.add_argument("--start", type=float, default=0.0, help="first time used (s)")
    ap.add_argument("--end", type=float, default=float("inf"), help="last time used (s)")
    args = ap.parse_args(argv)
    t, xs, eta = read_gauges(args.output_dir.rstrip("/") + "/gauges.csv")
    x1, x2 = (float(v) for v in args.gauges.split(","))
    j1 = int(np.argmin(np.abs(np.array(xs) - x1)))
    j2 = int(np.argmin(np.abs(np.array(xs) - x2)))
    sel = (t >= args.start) & (t <= args.end) & np.isfinite(eta[:, j1]) & np.isfinite(eta[:, j2])
    r = separate(t[sel], eta[sel, j1], eta[sel, j2], xs[j1], xs[j2], args.depth, args.period, args.band)
    print("a_incident %.5f m  a_reflected %.5f m  K_r %.3f" % (r["a_incident"], r["a_reflected"], r["kr"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
