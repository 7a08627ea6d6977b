"""Dam break: surge-front position against Martin & Moyce (1952), after a fitted gate delay.

The column is L = 0.1 m wide and 2L high (their n^2 = 2) at d0 = L/40 (--d0 halves it for
the resolution member of the ensemble). The front is the largest x of the fluid plus half a
particle (the particle's extent), measured from the back wall, as Z = x/L against
T = t sqrt(2 g / L).

The experiment's column was released by a gate that took time to clear it, which the
simulation's instantaneous release does not have: the measured front lags the simulated one
by a near-constant delay once the surge runs (docs/validation.md, "Dam break"). The
criteria, as decided for this test:
- one start delay dT is fitted (least squares of Z over the data points in 0.8 <= T <= 3,
  searched over -0.5 to 1, wider than the allowed band on both sides so that either bound
  can fail):
  0 <= dT <= 0.35;
- with the simulation delayed by dT, every data point in 0.8 <= T <= 3 is within 0.10 in Z
  (twice the data's reading uncertainty of 0.05);
- the front speed dZ/dT over the data's 1.5 <= T <= 2.8 (simulation delayed by dT) within 15 %
  of the measured 1.27.
The unshifted lead of the simulated front is printed too.
"""
import math
import os

import numpy as np

import run_case
from mpsflume_read import read_csv, read_snapshot, snapshot_files


def front_series(out, d0, L):
    times, fronts = [], []
    for path in snapshot_files(out):
        s = read_snapshot(path, sort_by_id=False)
        fluid = s["kind"] == 0
        times.append(s["time"])
        fronts.append((s["position"][fluid, 0].max() + 0.5 * d0) / L)
    return np.array(times), np.array(fronts)


def fit_delay(T_sim, Z_sim, T_ref, Z_ref, band=(-0.5, 1.0), step=0.001):
    """The delay dT minimising the squared misfit of Z_sim(T - dT) against the data."""
    best = None
    for dT in np.arange(band[0], band[1] + 0.5 * step, step):
        r = np.interp(T_ref - dT, T_sim, Z_sim) - Z_ref
        cost = float(np.sum(r * r))
        if best is None or cost < best[1]:
            best = (float(dT), cost)
    return best[0]


def main():
    ap_args = run_case.parse_args(__doc__)
    L, g = 0.1, 9.81
    d0 = ap_args.d0 if ap_args.d0 else 0.0025
    T_max = 3.0
    t_end = 1.05 * T_max / math.sqrt(2 * g / L)
    # Snapshots every 0.02 in T (0.001 s): the front moves 0.03 in Z between them.
    out = run_case.run(ap_args, "dam_break.yaml", ["-d0", d0, "-end_time", t_end, "-output_interval", 0.001],
                       "dam_break")
    crit = run_case.Criteria(ap_args)
    times, Z_sim = front_series(out, d0, L)
    T_sim = times * math.sqrt(2 * g / L)
    crit.require(T_sim[-1] >= T_max, "run reaches T = %.2f" % T_sim[-1])

    ref = read_csv(os.path.join(run_case.HERE, "martin_moyce_1952_front.csv"))
    T_ref, Z_ref = np.asarray(ref["T"]), np.asarray(ref["Z"])
    sel = (T_ref >= 0.8) & (T_ref <= T_max)
    dT = fit_delay(T_sim, Z_sim, T_ref[sel], Z_ref[sel])
    for T, Z in zip(T_ref[sel], Z_ref[sel]):
        print("  T = %.2f: Z measured %.2f, simulated %.2f, simulated delayed by dT %.2f"
              % (T, Z, np.interp(T, T_sim, Z_sim), np.interp(T - dT, T_sim, Z_sim)))
    lead = np.interp(T_ref[sel], T_sim, Z_sim) - Z_ref[sel]
    print("unshifted lead of the simulated front over 0.8 <= T <= 3: %.3f to %.3f in Z" % (lead.min(), lead.max()))
    crit.bounded("fitted gate delay dT", dT, 0.0, 0.35, "in T")
    miss = float(np.max(np.abs(np.interp(T_ref[sel] - dT, T_sim, Z_sim) - Z_ref[sel])))
    crit.bounded("largest |Z_sim(T - dT) - Z_measured| over 0.8 <= T <= 3", miss, None, 0.10, "in Z")
    speed_ref = (np.interp(2.8, T_ref, Z_ref) - np.interp(1.5, T_ref, Z_ref)) / 1.3
    speed_sim = (np.interp(2.8 - dT, T_sim, Z_sim) - np.interp(1.5 - dT, T_sim, Z_sim)) / 1.3
    crit.bounded("front speed dZ/dT over 1.5 <= T <= 2.8 / measured %.3f" % speed_ref, speed_sim / speed_ref,
                 0.85, 1.15)
    crit.finish({"d0": d0, "dT": dT, "lead_min": float(lead.min()), "lead_max": float(lead.max()),
                 "speed": float(speed_sim)})


if __name__ == "__main__":
    main()
