"""jobs/post/vorticity.py against velocity fields whose vorticity is known.

1. Linear fields (solid rotation plus a shear plus a uniform stream) on a jittered lattice
   with a free edge and a few isolated particles: the corrected gradient is exact for any
   linear field wherever the neighbours span two directions, so omega must match to
   round-off (1e-9 of the field's vorticity: the sums are over about 12 neighbours of
   products of O(1) terms, far from that bound unless the correction is wrong; the
   uncorrected MPS gradient, (d/n0) sum_j, gives 2.6-4.1 instead of 6 for a solid
   rotation along a free edge of a square lattice). Isolated particles
   and a row of particles on one line must come out NaN, not a number.
2. A Lamb-Oseen vortex, omega = G / (pi rc^2) exp(-r^2 / rc^2), on a lattice: the error
   of a first-order-consistent gradient is second order in the spacing, so halving d0
   must cut the largest error by at least 3x (4x in theory; 3x leaves room for the
   lattice's own pattern of errors), and at d0 = rc / 8 it must be within 5 % of the peak
   vorticity (measured 1.1 %). The total circulation, sum omega d0^2, must be within 1 %
   of the analytic integral over the same square (an integral of a smooth field on a
   lattice by the midpoint rule, itself second order).
3. near_bed_circulation: on a uniform shear layer u = gamma (y - bed) over a sloping
   bed, the clockwise circulation within H of the bed is -gamma times the layer's area
   (particle count x d0^2), with no anticlockwise part.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "jobs", "post"))
import vorticity as vt  # noqa: E402

failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAIL", what))
    if not ok:
        failures.append(what)


rng = np.random.default_rng(7)
d0, re = 0.01, 2.1 * 0.01

# 1. Linear field on a jittered block with a free edge.
ix, iy = np.meshgrid(np.arange(40), np.arange(20))
pos = np.stack([ix.ravel() * d0, iy.ravel() * d0], axis=1) + rng.uniform(-0.2, 0.2, (800, 2)) * d0
lone = np.array([[2.0, 2.0], [3.0, 3.0]])       # no neighbours
row = np.array([[5.0 + k * d0, 5.0] for k in range(4)])  # neighbours on one line
pos = np.concatenate([pos, lone, row])
Omega, gamma = 3.0, 1.7
vel = np.stack([0.4 - Omega * pos[:, 1] + gamma * pos[:, 1], -0.2 + Omega * pos[:, 0]], axis=1)
omega_exact = 2.0 * Omega - gamma
om = vt.particle_vorticity(pos, vel, re)
block = om[:800]
check(np.all(np.isfinite(block)), "every particle of the block has a vorticity")
err = np.nanmax(np.abs(block - omega_exact)) / abs(omega_exact)
check(err < 1e-9, "linear field: largest relative error %.2e (< 1e-9), free edge included" % err)
check(np.all(np.isnan(om[800:])), "isolated particles and a one-line row give NaN: %s" % om[800:])

# 2. Lamb-Oseen vortex on lattices of rc/8 and rc/16.
G, rc, half = 0.05, 0.04, 0.16


def lamb_oseen(h):
    n = int(round(2 * half / h))
    c = (np.arange(n) + 0.5) * h - half
    X, Y = np.meshgrid(c, c)
    p = np.stack([X.ravel(), Y.ravel()], axis=1)
    r2 = np.einsum("ij,ij->i", p, p)
    ut = G / (2 * math.pi) * (1 - np.exp(-r2 / rc ** 2)) / np.maximum(r2, 1e-300)
    v = np.stack([-ut * p[:, 1], ut * p[:, 0]], axis=1)
    exact = G / (math.pi * rc ** 2) * np.exp(-r2 / rc ** 2)
    o = vt.particle_vorticity(p, v, 2.1 * h)
    inner = np.max(np.abs(p), axis=1) < half - 3 * h  # away from the block's edge
    return np.max(np.abs(o - exact)[inner]) / exact.max(), h * h * np.nansum(o)


e1, circ1 = lamb_oseen(rc / 8)
e2, circ2 = lamb_oseen(rc / 16)
check(e1 < 0.05, "Lamb-Oseen, d0 = rc/8: largest error %.2f %% of the peak (< 5 %%)" % (100 * e1))
check(e1 / e2 > 3.0, "Lamb-Oseen: halving d0 cuts the error %.2fx (> 3x: second order)" % (e1 / e2))
# Analytic circulation inside the square [-half, half]^2: integrate omega on a fine grid.
fine = np.linspace(-half, half, 4001)
FX, FY = np.meshgrid(fine, fine)
wf = G / (math.pi * rc ** 2) * np.exp(-(FX ** 2 + FY ** 2) / rc ** 2)
circ_exact = np.trapz(np.trapz(wf, fine, axis=1), fine)
for h, c in ((rc / 8, circ1), (rc / 16, circ2)):
    check(abs(c - circ_exact) / circ_exact < 0.01, "Lamb-Oseen, d0 = rc/%d: circulation %.5f vs %.5f m^2/s (within 1 %%)"
          % (round(rc / h), c, circ_exact))

# 3. Near-bed circulation over a sloping bed.
flume = {"x_toe": 0.5, "slope": 0.1}
xs = np.arange(0.0, 1.5, d0) + 0.5 * d0
pts = []
for x in xs:
    bed = float(vt.bed_height(flume, np.array([x]))[0])
    for k in range(8):
        pts.append((x, bed + (k + 0.5) * d0))
pts = np.array(pts)
above = pts[:, 1] - vt.bed_height(flume, pts[:, 0])
vel = np.stack([gamma * above, np.zeros(len(pts))], axis=1)
data = {"position": pts, "velocity": vel, "kind": np.zeros(len(pts), dtype=np.int32),
        "permeable": np.zeros(len(pts), dtype=np.uint8)}
om = vt.fluid_vorticity(data, d0)
H = 0.04
nb = vt.near_bed_circulation(data, om, d0, flume, (0.2, 1.3), H)
# u = gamma (y - bed(x)) has du/dy = gamma and dv/dx = 0, so omega = -gamma everywhere;
# only near the toe, where bed(x) has a kink, is the field not linear over a
# neighbourhood, which the 2 % allows for.
expect = -gamma * nb["particles"] * d0 * d0
check(nb["particles"] > 0 and abs(nb["clockwise"] - expect) / abs(expect) < 0.02,
      "near-bed circulation: %.5f vs -gamma x area %.5f m^2/s (within 2 %%: the toe's kink), %d particles"
      % (nb["clockwise"], expect, nb["particles"]))
check(nb["anticlockwise"] < 0.02 * abs(expect), "no anticlockwise part: %.2e" % nb["anticlockwise"])

sys.exit(1 if failures else 0)
