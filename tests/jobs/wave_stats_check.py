"""jobs/post/wave_stats.py on made-up run folders whose statistics are known by construction.

Gauge 1 is a regular sine of height H and period T (every zero-crossing wave is H, T; the
spectrum is one line: Hm0 = 4 sqrt(H^2 / 8), Tp = T). Gauge 2 is a train of single sine
periods of chosen heights H_i and periods T_i, each starting at zero going up, so its
zero-up-crossing waves are exactly those. The runup record is built the same way about a
mean level, with crests m + R_i, and NaN before the shoreline appears; the overtopping volume
grows at a known rate q plus a ripple that is zero at the ends. No solver run.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPT = os.path.join(ROOT, "jobs", "post", "wave_stats.py")
failures = []


def check(ok, what):
    print("%s: %s" % ("PASS" if ok else "FAIL", what), flush=True)
    if not ok:
        failures.append(what)


def near(value, ref, rel):
    return abs(value - ref) <= rel * abs(ref)


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def sine_train(t, heights, periods, level=0.0):
    """One full sine period per wave, each starting at `level` going up."""
    out = np.full_like(t, level)
    start = 0.0
    for H, T in zip(heights, periods):
        inside = (t >= start - 1e-9) & (t < start + T - 1e-9)
        out[inside] = level + 0.5 * H * np.sin(2.0 * np.pi * (t[inside] - start) / T)
        start += T
    return out


work = tempfile.mkdtemp(prefix="wave_stats_check_")
dt = 0.01
# Samples at (k + 1/2) dt: none falls on a crossing, the first is on the first wave's rise and
# the last on the last wave's final descent, so the crossings at 0 and 200 s are not seen.
t = (np.arange(20000) + 0.5) * dt
H, T = 0.1, 2.0
g1 = 0.5 * H * np.sin(2.0 * np.pi * t / T)
n2 = 100
periods = np.where(np.arange(n2) % 2 == 0, 1.5, 2.5)  # sums to 200 s
heights = 0.02 + 0.001 * ((7 * np.arange(n2)) % 50)
g2 = sine_train(t, heights, periods)
with open(os.path.join(work, "gauges.csv"), "w") as f:
    f.write("time,eta_x1,eta_x2.5\n")
    for row in zip(t, g1, g2):
        f.write("%.6f,%.9g,%.9g\n" % row)

# Runup: 51 waves of period 2 s about m; crests m + R_i with R_i = 1..50 mm after the first
# (whose crest precedes the first down-crossing and is not counted), in a shuffled order.
m = 0.004
order = np.random.default_rng(3).permutation(50)
crests = np.concatenate([[0.03], 0.001 * (order + 1)])
t_run = (np.arange(10400) + 0.5) * dt  # 2 s of NaN, then 51 waves to 104 s
r = np.full_like(t_run, np.nan)
wet = t_run >= 2.0 - 1e-9
r[wet] = sine_train(t_run[wet] - 2.0, 2.0 * crests, np.full(51, 2.0), level=m)
q = 2.5e-4
# A ripple of 1e-4 m^3/m, within 1e-6 of zero at the first and last samples and at 20 s:
# it moves q by < 2e-6 / 84 s, 1e-4 of q.
volume = q * t_run + 1e-4 * np.sin(2.0 * np.pi * t_run / 4.0)
with open(os.path.join(work, "runup.csv"), "w") as f:
    f.write("time,shoreline_x,shoreline_y,runup\n")
    for tt, rr in zip(t_run, r):
        f.write("%.6f,%s,%s,%s\n" % (tt, "nan" if np.isnan(rr) else "%.6g" % (5 + rr),
                                     "nan" if np.isnan(rr) else "%.9g" % (0.25 + rr),
                                     "nan" if np.isnan(rr) else "%.9g" % rr))
with open(os.path.join(work, "overtopping.csv"), "w") as f:
    f.write("time,volume_per_width,discharge\n")
    for tt, vv in zip(t_run, volume):
        f.write("%.6f,%.9g,%.9g\n" % (tt, vv, q))
# A target spectrum, as an irregular run writes it: the plots draw it.
with open(os.path.join(work, "summary.json"), "w") as f:
    json.dump({"wave": {"type": "irregular", "theory": {
        "spectrum": "jonswap", "hm0": 0.1414, "tp": 2.0, "gamma": 3.3, "f_min": 0.25, "f_max": 1.5,
        "density_scale": 1e-3, "ramp_periods": 1.0}}}, f)

res = subprocess.run([sys.executable, SCRIPT, work], capture_output=True, text=True)
print(res.stdout + res.stderr)
check(res.returncode == 0, "wave_stats.py exits 0")
rows = read_rows(os.path.join(work, "wave_stats.csv"))
check(len(rows) == 2 and float(rows[1]["x"]) == 2.5, "one row per gauge, x from the header")
a = {k: float(v) for k, v in rows[0].items() if v != ""}
# Sampling at T / 200 misses the crest and trough by (1 - cos(2 pi / 400)) H / 2, 1e-4 of H;
# the crossings are interpolated linearly on a sine, exact to ~1e-6 s.
check(a["n_waves"] == 98, "regular sine: 98 waves between the 99 up-crossings seen (got %g)" % a["n_waves"])
for key in ("h_third", "h_max", "h_mean"):
    check(near(a[key], H, 1e-3), "regular sine: %s = %.6f m, H = %g m" % (key, a[key], H))
check(near(a["t_mean"], T, 1e-5), "regular sine: Tm = %.6f s, T = %g s" % (a["t_mean"], T))
# The line lies on a Welch bin (segments of 50 s: bins every 0.02 Hz), so Tp is exact and the
# Hann-windowed power sums to the variance H^2 / 8 to the window's edge effects (< 0.5 %).
check(near(a["hm0"], 4.0 * math.sqrt(H * H / 8.0), 0.005), "regular sine: Hm0 = %.5f m, 4 sqrt(H^2/8) = %.5f m"
      % (a["hm0"], 4.0 * math.sqrt(H * H / 8.0)))
check(near(a["tp"], T, 1e-6), "regular sine: Tp = %.6f s, T = %g s" % (a["tp"], T))
check(a["target_hm0"] == 0.1414 and a["target_tp"] == 2.0, "target Hm0 and Tp from summary.json")
b = {k: float(v) for k, v in rows[1].items() if v != ""}
# Waves 1 .. 98 lie between the up-crossings seen (at the starts of waves 1 .. 99).
inner_h, inner_t = heights[1:99], periods[1:99]
h3 = np.sort(inner_h)[::-1][:len(inner_h) // 3].mean()
check(b["n_waves"] == 98, "wave train: 98 waves found (got %g)" % b["n_waves"])
check(near(b["h_third"], h3, 2e-3), "wave train: H1/3 = %.6f m, the highest third's mean %.6f m" % (b["h_third"], h3))
check(near(b["h_max"], inner_h.max(), 2e-3), "wave train: Hmax = %.6f m, %.6f m" % (b["h_max"], inner_h.max()))
check(near(b["t_mean"], inner_t.mean(), 1e-4), "wave train: Tm = %.6f s, %.6f s" % (b["t_mean"], inner_t.mean()))
var = np.sum(heights ** 2 / 8.0 * periods) / periods.sum()
# Welch's m0 is the variance up to the windows' edge effects on a non-stationary train: 3 %.
check(near(b["hm0"], 4.0 * math.sqrt(var), 0.03), "wave train: Hm0 = %.5f m, 4 sqrt(variance) = %.5f m"
      % (b["hm0"], 4.0 * math.sqrt(var)))
check(os.path.isfile(os.path.join(work, "spectrum_gauge1.png")) and
      os.path.isfile(os.path.join(work, "spectrum_gauge2.png")), "a spectrum PNG per gauge")

ru = {k: float(v) for k, v in read_rows(os.path.join(work, "runup_stats.csv"))[0].items() if v != ""}
# 50 counted maxima m + 1 .. 50 mm: the 98th percentile by linear interpolation lies at rank
# 0.98 * 49 = 48.02 (from 0), i.e. 49.02 mm; the first wave's 30 mm crest is not counted.
# Samples fall dt / 2 either side of each crest: 1 - cos(pi dt / T) = 1.2e-4 of its amplitude
# low, so 3e-4.
check(ru["n_runup"] == 50, "runup: 50 maxima between down-crossings (got %g)" % ru["n_runup"])
check(near(ru["r2_percent"], m + 0.04902, 3e-4), "runup: R2%% = %.6f m, m + 49.02 mm = %.6f m"
      % (ru["r2_percent"], m + 0.04902))
check(near(ru["r_max"], m + 0.050, 3e-4), "runup: Rmax = %.6f m, m + 50 mm" % ru["r_max"])
check(near(ru["r_mean"], m + 0.0255, 3e-4), "runup: mean maximum = %.6f m, m + 25.5 mm" % ru["r_mean"])
check(near(ru["overtopping_q"], q, 1e-4), "overtopping: mean q = %.6g m^3/s/m, %g" % (ru["overtopping_q"], q))
# After --start 20 s: the ripple is zero at 20 s too, so q is the same; the runup maxima are
# those of waves starting after 18 s of wet record.
res = subprocess.run([sys.executable, SCRIPT, work, "--start", "20", "--no-plot"], capture_output=True, text=True)
ru = {k: float(v) for k, v in read_rows(os.path.join(work, "runup_stats.csv"))[0].items() if v != ""}
check(res.returncode == 0 and near(ru["overtopping_q"], q, 1e-4) and ru["start"] == 20.0,
      "--start 20: q = %.6g m^3/s/m over [20, 104] s" % ru["overtopping_q"])

# The campaign collector: a point with these files gets their columns after its usual ones;
# a point without them leaves the cells empty.
camp = os.path.join(work, "campaign")
for name, stats in (("a", True), ("b", False)):
    os.makedirs(os.path.join(camp, name, "output"))
    with open(os.path.join(camp, name, "point.json"), "w") as f:
        json.dump({"vary": {"wave_hm0": 0.03 if stats else 0.04}, "set": {}}, f)
    with open(os.path.join(camp, name, "output", "summary.json"), "w") as f:
        json.dump({"steps": 10, "simulated_time": 1.0}, f)
    if stats:
        for fname in ("wave_stats.csv", "runup_stats.csv"):
            shutil.copy(os.path.join(work, fname), os.path.join(camp, name, "output", fname))
with open(os.path.join(camp, "campaign.json"), "w") as f:
    json.dump({"vary": {"wave_hm0": [0.03, 0.04]}, "set": {}}, f)
with open(os.path.join(camp, "cases.txt"), "w") as f:
    f.write("a\nb\n")
collect = os.path.join(ROOT, "jobs", "campaigns", "collect.py")
res = subprocess.run([sys.executable, collect, camp, "--metric", "steps"], capture_output=True, text=True)
sys.path.insert(0, os.path.dirname(collect))
import collect as collect_module  # noqa: E402
with open(os.path.join(camp, "results.csv")) as f:
    got = list(csv.DictReader(f))
header = list(got[0].keys()) if got else []
usual = ["case", "wave_hm0"] + collect_module.FIELDS
check(res.returncode == 0 and header[:len(usual)] == usual, "collect.py keeps its columns and their order")
check(header[len(usual):len(usual) + 2] == ["hm0_g1", "tp_g1"] and "hm0_g2" in header and "r2_percent" in header
      and "overtopping_q" in header, "collect.py adds the gauges' and runup columns after them")
last_waves = read_rows(os.path.join(work, "wave_stats.csv"))
check(got[0]["hm0_g1"] == last_waves[0]["hm0"] and got[0]["tp_g2"] == last_waves[1]["tp"] and got[1]["hm0_g1"] == ""
      and near(float(got[0]["r2_percent"]), ru["r2_percent"], 1e-12), "collect.py copies the values; empty without files")

if not failures:
    shutil.rmtree(work)
sys.exit(1 if failures else 0)
