"""One snapshot of the tank at rest against the hydrostatic pressure rho g (h - y).

Shared by tests/validation/quiet_pressure_check.py and jobs/bench/pressure_noise.py, which
judge and report the pressure step by step.
"""
import numpy as np

RHO, G = 1000.0, 9.81


def step_metrics(s, d0, h, width):
    """Measures of one snapshot (read_snapshot's dict) of a tank of this width and depth.

    bottom: the mean pressure of the bottom wall row (y < 0) away from the corners (3 d0),
    over rho g h; neg_all / neg_interior: the share of fluid particles, of interior fluid
    particles (not flagged free surface), at p <= 0; l2_interior: the RMS error of the
    interior fluid's pressure against rho g (h - y), over rho g h; umax: the fastest fluid
    particle's speed (m/s).
    """
    x, y = s["position"][:, 0], s["position"][:, 1]
    p = s["pressure"]
    rgh = RHO * G * h
    fluid = s["kind"] == 0
    interior = fluid & (s["free_surface"] == 0)
    wall = (s["kind"] == 1) & (y < 0) & (x > 3 * d0) & (x < width - 3 * d0)
    exact = RHO * G * (h - y[interior])
    return {
        "bottom": float(np.mean(p[wall])) / rgh,
        "neg_all": float(np.mean(p[fluid] <= 0.0)),
        "neg_interior": float(np.mean(p[interior] <= 0.0)),
        "l2_interior": float(np.sqrt(np.mean((p[interior] - exact) ** 2))) / rgh,
        "umax": float(np.max(np.hypot(s["velocity"][fluid, 0], s["velocity"][fluid, 1]))),
    }
