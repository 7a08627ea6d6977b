"""Active absorption at the paddle: a solitary wave that comes back to an absorbing paddle
leaves the channel; at a rigid paddle it is reflected again.

input/paddle_absorption_solitary.yaml (h = 0.1 m, H = 0.03 m, channel L = 1.2 m, d0 = 1 cm)
on one rank, twice: -paddle_absorption none and linear. The paddle makes the wave (Goring's
stroke), the end wall reflects it, and it reaches the paddle again at t_back = t_inc - x/c +
2 L / c, t_inc being the time of the incident crest at the middle gauge x = 0.6 m. After
that, whatever moves in the channel is what the paddle sent back (plus the particle
surface's own jitter).

Measure: S = rms of eta over the three gauges (0.3, 0.6, 0.9 m) in the second after
t_back + 0.25 s (the crest's half-duration at 30 % of its height is about 0.15 s), divided by
the incident crest at x = 0.6 m of the same run. A fully reflected solitary wave of crest a
passing gauges spread over the window gives S of about 0.4 to 0.5; still water gives 0.

Criteria: the rigid paddle S > 0.3 (the window holds the re-reflected wave: without this
the test could pass on a window that misses it); the absorbing paddle S < 0.3 and
S(linear) / S(none) < 0.6. The runs in docs/validation.md ("Active absorption at the
paddle") gave S = 0.46 (none) and 0.18 (linear), ratio 0.40: the bounds leave a third of
those values for run-to-run spread, while a correction that is off or of the wrong sign
gives a ratio near or above 1.
"""
import math

import numpy as np

import run_case

args = run_case.parse_args(__doc__)
g, h, H, length, x_gauge = 9.81, 0.1, 0.03, 1.2, 0.6
c = math.sqrt(g * (h + H))
# The case file's 4 s end just after the window; t_inc, read from the highest gauge sample,
# moves by up to 0.1 s between runs that differ at round-off (an ensemble: 2.72 to 2.84 s for
# t_back), so the run goes on to 4.3 s to hold the whole window in every member.
T_END = 4.3


def read_gauges(path):
    with open(path) as fh:
        header = fh.readline().strip().split(",")
        rows = [list(map(float, line.split(","))) for line in fh if line.count(",") == len(header) - 1]
    d = np.array(rows)
    xs = [float(n[len("eta_x"):]) for n in header[1:]]
    return d[:, 0], xs, d[:, 1:]


crit = run_case.Criteria(args)
scores = {}
for mode in ("none", "linear"):
    out = run_case.run(args, "paddle_absorption_solitary.yaml",
                       ["-d0", args.d0 or 0.01, "-paddle_absorption", mode, "-output_overwrite",
                        "-end_time", T_END], "absorb_" + mode)
    t, xs, eta = read_gauges(out + "/gauges.csv")
    j = int(np.argmin(np.abs(np.array(xs) - x_gauge)))
    # The incident crest: the largest elevation before the wave can have come back from the
    # end wall ((2 L - x) / c, less the crest's start behind the paddle).
    first = int(np.nanargmax(np.where(t < (2 * length - x_gauge) / c, eta[:, j], -np.inf)))
    t_inc, a_inc = t[first], eta[first, j]
    t_back = t_inc - x_gauge / c + 2 * length / c
    win = (t >= t_back + 0.25) & (t <= t_back + 1.25)
    crit.require(win.sum() > 50 and t[-1] >= t_back + 1.25 - 0.02,
                 "%s: the run covers the second after the return (%.2f to %.2f s)" % (mode, t_back + 0.25, t_back + 1.25))
    rms = float(np.sqrt(np.nanmean(eta[win] ** 2)))
    scores[mode] = rms / a_inc
    print("%s: incident crest %.4f m at t = %.3f s; back at the paddle at %.2f s; rms eta after it %.4f m; S = %.3f"
          % (mode, a_inc, t_inc, t_back, rms, scores[mode]))

crit.bounded("rigid paddle: S", scores["none"], lo=0.3)
crit.bounded("absorbing paddle: S", scores["linear"], hi=0.3)
crit.bounded("absorbing / rigid paddle's S", scores["linear"] / scores["none"], hi=0.6)
crit.finish(scores)
