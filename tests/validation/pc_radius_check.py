"""-ppe_pc_radius changes the preconditioner only: the solved pressure is the system's.

The dam break (input/dam_break.yaml, d0 = 2.5 mm) runs 20 steps twice on 2 ranks, once with
BoomerAMG built on the system matrix (re_laplacian = 4.1 d0) and once built on the 2.1 d0
Laplacian of the same particles. Both solve the same 4.1 d0 system to the same relative
true-residual tolerance; the test tightens it to 1e-12 so that the two solutions differ only
by what that tolerance lets through, about 1e-12 of the pressure scale times the system's
condition growth over 20 steps of motion: the bound 1e-6 of the largest pressure holds that
with room and fails at once if the preconditioner's matrix leaked into the system . Measured: 6.7e-13 between the two; the system
solved at re_laplacian = 2.1 d0 instead differs from the 4.1 d0 one by 12 % of the largest
pressure (1.7 % in L2), so a preconditioner matrix that leaked into the system fails by five
orders of magnitude (PC_RADIUS_CONTROL=1 in the environment adds that run and prints it).
The iteration counts are printed; they are not judged.
"""
import os

import numpy as np

import run_case
from mpsflume_read import read_snapshot, snapshot_files

args = run_case.parse_args(__doc__)
EXTRA = tuple((n, ["-re_laplacian", 2.1]) for n in ["re21"] if os.environ.get("PC_RADIUS_CONTROL"))
common = ["-end_time", 0.01, "-dt_max", 0.0005, "-courant", 0.2, "-output_interval", 0.01, "-ksp_rtol", 1e-12]
crit = run_case.Criteria(args)
fields = {}
# Both set explicitly: the built-in preset's own choice is 2.1 (docs/performance.md).
for name, extra in (("system", ["-ppe_pc_radius", 0]), ("short", ["-ppe_pc_radius", 2.1])) + EXTRA:
    out = run_case.run(args, "dam_break.yaml", common + extra, "pc_radius_" + name)
    last = read_snapshot(snapshot_files(out)[-1])
    order = np.argsort(last["id"])
    fields[name] = (last["pressure"][order], last["time"])
    log = np.genfromtxt(os.path.join(out, "step_log.csv"), delimiter=",", names=True)
    print("%s: %d steps, mean CG iterations %.1f" % (name, len(log), float(np.mean(log["ppe_iterations"]))))
(p_sys, t_sys), (p_short, t_short) = fields["system"], fields["short"]
crit.require(t_sys == t_short and p_sys.shape == p_short.shape, "both runs end at the same time with the same particles")
if p_sys.shape == p_short.shape:
    scale = float(np.max(np.abs(p_sys)))
    crit.bounded("largest pressure difference / largest pressure", float(np.max(np.abs(p_short - p_sys))) / scale,
                 None, 1e-6)
if "re21" in fields:
    p_re21 = fields["re21"][0]
    print("control: the 2.1 d0 system differs by %.3g of the largest pressure"
          % (float(np.max(np.abs(p_re21 - p_sys))) / float(np.max(np.abs(p_sys)))))
crit.finish()
