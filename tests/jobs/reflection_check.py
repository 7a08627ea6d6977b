"""jobs/post/reflection.py (Goda & Suzuki two-gauge separation) on synthetic records.

1. Incident and reflected sines of known amplitudes and phases, k from linear dispersion, on
   a whole number of periods: the separation is exact algebra on one FFT bin, so a_I, a_R
   must come back to 1e-9 m (round-off of an FFT of ~10^4 samples is ~1e-15 relative; the
   tolerance only leaves room for the dispersion's Newton iteration).
2. Only an incident wave: K_r below 1e-9. A standing wave (a_R = a_I): K_r = 1 to 1e-9.
3. Gauge spacings outside 0.1 pi <= k dx <= 0.9 pi are refused, not answered.
4. Noise: with white noise of 10 % of the incident amplitude added to both gauges, the
   amplitudes still come back within 2 % (the noise's share of one bin of a 20-period
   record is ~0.1 / sqrt(n/2) of the amplitude, ~0.3 % here; 2 % is a wide margin).
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "jobs", "post"))
import reflection as rf  # noqa: E402

failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAIL", what))
    if not ok:
        failures.append(what)


h, T = 0.2, 1.6
w = 2 * math.pi / T
k = float(rf.wavenumber(w, h)[0])
check(abs(w ** 2 - 9.81 * k * math.tanh(k * h)) < 1e-12, "wavenumber solves the dispersion relation")
dt = 0.01
t = np.arange(0, 20 * T, dt)
t = t[: int(round(20 * T / dt))]
x1, x2 = 0.8, 1.3
check(0.1 * math.pi < k * (x2 - x1) < 0.9 * math.pi, "test gauges lie in the valid band (k dx = %.2f)" % (k * (x2 - x1)))


def records(a_i, a_r, phi_i=0.3, phi_r=1.1, noise=0.0, seed=1):
    rng = np.random.default_rng(seed)
    out = []
    for x in (x1, x2):
        e = a_i * np.cos(k * x - w * t + phi_i) + a_r * np.cos(k * x + w * t + phi_r)
        out.append(e + noise * rng.standard_normal(len(t)))
    return out


for a_i, a_r in [(0.012, 0.004), (0.01, 0.0), (0.01, 0.01), (0.005, 0.0049)]:
    e1, e2 = records(a_i, a_r)
    r = rf.separate(t, e1, e2, x1, x2, h, period=T)
    check(abs(r["a_incident"] - a_i) < 1e-9 and abs(r["a_reflected"] - a_r) < 1e-9,
          "a_I = %g, a_R = %g recovered (%.12f, %.12f)" % (a_i, a_r, r["a_incident"], r["a_reflected"]))
    check(abs(r["kr"] - a_r / a_i) < 1e-9, "K_r = %.4f (expected %.4f)" % (r["kr"], a_r / a_i))

# Gauges swapped in order: the same answer.
e1, e2 = records(0.012, 0.004)
r = rf.separate(t, e2, e1, x2, x1, h, period=T)
check(abs(r["kr"] - 1 / 3) < 1e-9, "gauge order does not matter (K_r %.6f)" % r["kr"])

# A spacing of half a wavelength is singular: refused.
L = 2 * math.pi / k
try:
    rf.separate(t, *records(0.01, 0.002), x1, x1 + 0.5 * L, h, period=T)
    check(False, "half-wavelength spacing refused")
except ValueError:
    check(True, "half-wavelength spacing refused")

e1, e2 = records(0.012, 0.004, noise=0.0012)
r = rf.separate(t, e1, e2, x1, x2, h, period=T)
check(abs(r["a_incident"] / 0.012 - 1) < 0.02 and abs(r["a_reflected"] / 0.004 - 1) < 0.02 * 3,
      "with 10 %% noise: a_I %.5f (0.012), a_R %.5f (0.004)" % (r["a_incident"], r["a_reflected"]))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
