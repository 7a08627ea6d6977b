"""Hydrostatic tank: after settling, pressure is rho g (h - y) and the water stays at rest.

Run coarse (d0 = 1 cm, h = 0.3 m) so the check fits in CI; the criteria are those of the
issue: time-averaged bottom pressure within 5% of rho g h, L2 pressure error against
rho g (h - y) below 10%, no particle leaves the tank, and the speed stays small.

The pressure of the paper's scheme swings from step to step about the hydrostatic value, by
up to rho g h in a step, irregularly. An average over snapshots a few steps apart samples
those swings and its result moves by several percent with round-off (snapshots every 5
steps gave +1.9 % and +4.6 % with two builds of the same scheme). So the average is over
every step of the window: a snapshot at every step (dt = dt_max = 2 ms throughout, the
Courant limit being 5 ms at the jitter's speeds), 250 steps.

A pressure probe at mid-depth in the middle of the tank, (0.15, 0.15) m, sampled every step
(pressure_probes.csv), must read rho g (h - y) = 1471.5 Pa on time average over the same
window. The energies in step_log.csv: the start's potential energy against its exact lattice
sum, and no energy gained at rest beyond the scheme's measured jitter (bounds below). The point is a corner of four lattice cells, a centre of symmetry of the particles
around it, where the probe's Shepard average of a linear field is exact (unit test
PressureProbes.shepard_average_of_linear_field_is_exact_at_a_lattice_node), so its bias is
the scheme's, not the probe's. The bound, 10 %, is the L2 bound of the particles' own
time-averaged pressure: the probe averages a dozen of them.
"""
import math
import os

import numpy as np

import run_case
from mpsflume_read import read_snapshot, snapshot_files

args = run_case.parse_args(__doc__)
rho, g, h, width, d0 = 1000.0, 9.81, 0.3, 0.3, 0.01
t_settle = 10.0 * math.sqrt(h / g)  # the settling time, 1.75 s here
t_end = t_settle + 0.5              # average over the last 0.5 s (about 3 sqrt(h/g))
out = run_case.run(args, "hydrostatic.yaml",
                   ["-d0", d0, "-tank_width", width, "-tank_height", 0.4, "-water_depth", h,
                    "-end_time", t_end, "-output_interval", 0.002, "-dt_max", 0.002,
                    # its own tank and step: the case file's spacing cap (set for 0.5 m of water at
                    # 5 mm) would lower the 2 ms this check was validated with
                    "-dt_max_courant", 1.0,
                    "-pressure_probe", "%g,%g" % (width / 2, h / 2), "-probe_interval", 0.001], "hydrostatic")

crit = run_case.Criteria(args)
bottom, u99_late, rms_late, escaped = [], 0.0, 0.0, 0
p_sum, n_samples, y_ref = None, 0, None
for path in snapshot_files(out):
    s = read_snapshot(path)
    x, y = s["position"][:, 0], s["position"][:, 1]
    fluid = s["kind"] == 0
    escaped += int(np.sum(fluid & ((x < 0) | (x > width) | (y < 0) | (y > 0.4))))
    if s["time"] < t_settle - 1e-9:
        continue
    speed = np.hypot(s["velocity"][:, 0], s["velocity"][:, 1])
    u99_late = max(u99_late, float(np.percentile(speed[fluid], 99)))
    rms_late = max(rms_late, float(np.sqrt(np.mean(speed[fluid] ** 2))))
    # The bottom wall row (y = -d0/2) away from the corners, whose pressure is rho g h.
    wall = (s["kind"] == 1) & (y < 0) & (x > 3 * d0) & (x < width - 3 * d0)
    bottom.append(float(np.mean(s["pressure"][wall])))
    # MPS pressure oscillates from step to step about the hydrostatic value; the check
    # is on the time average, per particle (rows are sorted by id, particles barely move).
    p_sum = s["pressure"][fluid] if p_sum is None else p_sum + s["pressure"][fluid]
    y_ref = y[fluid]
    n_samples += 1

p_bottom = float(np.mean(bottom))
crit.require(len(bottom) >= 200, "a snapshot at every step after settling (%d, at least 200)" % len(bottom))
if not n_samples:
    crit.finish()
crit.bounded("time-averaged bottom pressure / rho g h = %.1f Pa" % (rho * g * h), p_bottom / (rho * g * h), 0.95, 1.05)
p_mean = p_sum / n_samples
p_ref = rho * g * (h - y_ref)
l2 = float(np.sqrt(np.sum((p_mean - p_ref) ** 2) / np.sum(p_ref ** 2)))
crit.bounded("L2 error of the time-averaged fluid pressure against rho g (h - y)", l2, None, 0.10)
crit.require(escaped == 0, "no fluid particle leaves the tank (%d outside)" % escaped)
# Water at rest: the standard MPS pressure (local-minimum gradient) keeps the particles
# jittering, the RMS speed at about 5% of the velocity scale sqrt(g h) = 1.7 m/s. A wrong
# pressure (sign, scale or a missing wall) drops the column in free fall or makes it slosh at
# order sqrt(g h), so the bounds are 25% of sqrt(g h) for the fast particles and 10% for the
# RMS speed. The fast particles are the 99th percentile of each snapshot's speeds (the 9
# fastest of 900 left out), largest over the window: the single fastest particle of 250
# snapshots is a surface particle's rare kick, 0.20 to 0.30 sqrt(g h) between runs that differ
# at round-off level, and measured noise, not the pressure.
crit.bounded("99th percentile of the fluid speed after settling (largest over the window) / sqrt(g h)",
             u99_late / math.sqrt(g * h), None, 0.25)
crit.bounded("largest RMS fluid speed after settling / sqrt(g h)", rms_late / math.sqrt(g * h), None, 0.10)
probe = np.genfromtxt(os.path.join(out, "pressure_probes.csv"), delimiter=",", names=True)
late = probe["time"] >= t_settle - 1e-9
p_probe = probe[probe.dtype.names[1]][late]
crit.require(len(p_probe) >= 200 and np.all(np.isfinite(p_probe)),
             "the mid-depth probe sampled every step after settling, always in water (%d samples)" % len(p_probe))
p_probe_mean = float(np.mean(p_probe)) if len(p_probe) else float("nan")
crit.bounded("time-averaged mid-depth probe pressure / rho g (h - y) = %.1f Pa" % (rho * g * h / 2),
             p_probe_mean / (rho * g * h / 2), 0.90, 1.10)
# Energies per metre width from step_log.csv. The start lattice holds rows at (j + 1/2) d0, so
# its potential energy sums exactly to rho g W h^2 / 2; after the first step the particles have
# moved by at most g dt^2 (4e-5 m), 1e-4 of h, so the first row is held to 0.1 %: a wrong
# mass per particle (d0 instead of d0^2), a missing row or the energy of the wall rows fails.
# Water at rest cannot gain energy. The paper's scheme's jitter lifts the column (its mean
# level rises by about a millimetre: potential energy +1.7 % at 2.25 s here) and keeps it
# moving (kinetic 0.3 % of the potential); the bound, 5 %, is over twice that and fails a
# column that falls or swells by a few percent of its depth.
log = np.genfromtxt(os.path.join(out, "step_log.csv"), delimiter=",", names=True)
pe_exact = rho * g * width * h * h / 2
crit.bounded("potential energy after the first step / rho g W h^2 / 2 = %.2f J/m" % pe_exact,
             float(log["potential_energy"][0]) / pe_exact, 0.999, 1.001)
late_log = log["time"] >= t_settle - 1e-9
e_late = float(np.max(log["kinetic_energy"][late_log] + log["potential_energy"][late_log]))
crit.bounded("largest gain of total fluid energy after settling / the start's potential energy",
             e_late / pe_exact - 1.0, None, 0.05)
crit.finish({"bottom_pressure": p_bottom, "l2": l2, "u99": u99_late, "rms": rms_late, "probe_mid_depth": p_probe_mean})
