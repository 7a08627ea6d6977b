"""Elliptical drop (Monaghan): semi-axes and centre pressure against the exact solution.

A circle of radius R = 1 m (d0 = R/40, 5025 particles, input/drop.yaml) starts in the flow
u = -A0 x, v = A0 y with A0 = 100 1/s, no walls, no gravity, and runs to t = 3.6 ms, where
the exact b/a is 2.0. The exact (incompressible, inviscid) solution keeps it an ellipse:
  dA/dt = A^2 (a^2 - b^2) / (a^2 + b^2),  da/dt = -A a,  b = R^2 / a,
  centre pressure p_c = rho (A^2 - dA/dt) a^2 / 2  (5 MPa at the start),
integrated here by RK4 (4000 steps to 3.6 ms; halving the step changes nothing at 1e-9).

Measured:
- semi-axes from the particle extent of each snapshot: a = (x_max - x_min) / 2 and
  b = (y_max - y_min) / 2 over the fluid particle centres. At t = 0 nodes lie on the circle,
  so the extent is R exactly; the true surface lies between the outermost centre and about
  half a spacing beyond it, so the resolution of this measure is d0/2 (1.25 % of R).
- centre pressure from the pressure probe at the centre (pressure_probes.csv, every step):
  the Shepard average of the particles within re_density = 2.1 d0. The paper's scheme's
  pressure swings from step to step (docs/validation.md), so it is averaged over windows of
  10 steps (0.4 ms, a fifth of the run); the first 1.8 ms are a start-up transient (the
  pressure starts at 0 while the exact one is 5 MPa, and overshoots up to 3 times in the
  first millisecond) and are not judged.

Bounds: what the paper's scheme (the default) does at this spacing. Measured, the largest
errors over the snapshots are +1.2 % for b, +5.2 % for a and +6.5 % for a b (all at the
end, growing steadily: the extent of the narrowing axis runs ahead of the exact one, and the
extent's area a b grows, as its surface particles spread out along the stretching rim);
the same to 1e-3 on 2 ranks and with start positions nudged by 1e-9 m. b is held within 3 %
(twice the resolution and a margin), a within 9 %, a b within 10 % of R^2. The centre
pressure of the density-invariance source reads about half the exact one once started (0.50
to 0.55 in every window, the same at -ppe_relaxation 0.25, so not the relaxation factor);
it is held between 0.35 and 0.75 of the exact value in every window: a pressure of the
wrong scale (zero, a missing factor of rho or 2 the other way) or a drop whose interior
is taken for free surface (p = 0) fails. The enhanced schemes are to bring this
to 10 %.
"""
import glob
import os

import numpy as np

import run_case
from mpsflume_read import read_snapshot, snapshot_files

args = run_case.parse_args(__doc__)
rho, R, A0 = 1000.0, 1.0, 100.0
d0 = args.d0 or R / 40
t_end = 0.0036  # the case file's end_time: the check runs the case to its own end
T_START = 0.0018
WINDOW = 10
out = run_case.run(args, "drop.yaml", ["-d0", d0, "-drop_radius", R, "-drop_strain_rate", A0,
                                        "-output_interval", 0.0003], "drop")


def exact(t_max, n=4000):
    """(t, A, a) of the exact solution on n + 1 equal steps by RK4."""
    def f(s):
        A, a = s
        b = R * R / a
        return np.array([A * A * (a * a - b * b) / (a * a + b * b), -A * a])
    h = t_max / n
    s = np.array([A0, R])
    rows = [(0.0, A0, R)]
    for k in range(n):
        k1 = f(s)
        k2 = f(s + 0.5 * h * k1)
        k3 = f(s + 0.5 * h * k2)
        k4 = f(s + h * k3)
        s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        rows.append(((k + 1) * h, s[0], s[1]))
    return np.array(rows)


ex = exact(t_end)
t_ex, A_ex, a_ex = ex[:, 0], ex[:, 1], ex[:, 2]
b_ex = R * R / a_ex
dA_ex = A_ex ** 2 * (a_ex ** 2 - b_ex ** 2) / (a_ex ** 2 + b_ex ** 2)
pc_ex = rho * (A_ex ** 2 - dA_ex) * a_ex ** 2 / 2

crit = run_case.Criteria(args)
worst = {"a": 0.0, "b": 0.0, "ab": 0.0}
n_snap = 0
for path in snapshot_files(out):
    s = read_snapshot(path)
    if s["time"] <= 0:
        continue
    fluid = s["kind"] == 0
    x, y = s["position"][fluid, 0], s["position"][fluid, 1]
    a = 0.5 * (x.max() - x.min())
    b = 0.5 * (y.max() - y.min())
    ae, be = np.interp(s["time"], t_ex, a_ex), np.interp(s["time"], t_ex, b_ex)
    print("t = %.5f s: a %.4f m (exact %.4f), b %.4f m (exact %.4f), a b / R^2 %.4f" % (s["time"], a, ae, b, be, a * b / R ** 2))
    for key, value in (("a", a / ae - 1), ("b", b / be - 1), ("ab", a * b / R ** 2 - 1)):
        if abs(value) > abs(worst[key]):
            worst[key] = value
    n_snap += 1
crit.require(n_snap >= 10, "snapshots to judge the shape: %d (at least 10)" % n_snap)
crit.bounded("largest relative error of the semi-major axis b", worst["b"], -0.03, 0.03)
crit.bounded("largest relative error of the semi-minor axis a", worst["a"], -0.09, 0.09)
crit.bounded("largest relative error of a b against R^2", worst["ab"], -0.10, 0.10)

probe = np.genfromtxt(os.path.join(out, "pressure_probes.csv"), delimiter=",", names=True)
t, p = probe["time"], probe[probe.dtype.names[1]]
later = t >= T_START
t, p = t[later], p[later]
ratios = []
for k in range(0, len(t) - WINDOW + 1, WINDOW):
    mean, exact_mean = np.mean(p[k:k + WINDOW]), np.mean(np.interp(t[k:k + WINDOW], t_ex, pc_ex))
    ratios.append(mean / exact_mean)
    print("t = %.5f to %.5f s: centre pressure %.4g Pa, exact %.4g Pa, ratio %.3f" %
          (t[k], t[k + WINDOW - 1], mean, exact_mean, mean / exact_mean))
crit.require(len(ratios) >= 3, "10-step windows of the centre pressure after %.4f s: %d (at least 3)" % (T_START, len(ratios)))
if ratios:
    crit.bounded("lowest 10-step mean centre pressure / exact", min(ratios), 0.35, 0.75)
    crit.bounded("highest 10-step mean centre pressure / exact", max(ratios), 0.35, 0.75)
crit.finish({"a_error": worst["a"], "b_error": worst["b"], "ab_error": worst["ab"],
             "pressure_ratios": ratios})
