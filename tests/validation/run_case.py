"""Shared by the validation checks: run mpsflume on a case and locate its output."""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "jobs", "post"))


def parse_args(description, extra=None):
    """The common options; `extra(ap)` adds a check's own."""
    ap = argparse.ArgumentParser(description=description)
    if extra:
        extra(ap)
    ap.add_argument("--exe", required=True, help="path of the mpsflume executable")
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--workdir", required=True, help="scratch directory for the run's output")
    ap.add_argument("--opts", default="", help="extra mpsflume options, space separated (for studies)")
    ap.add_argument("--d0", type=float, default=0.0, help="particle spacing (m); 0: the check's own (resolution studies)")
    ap.add_argument("--analyse-only", action="store_true",
                    help="reuse the output already in --workdir (no run): re-evaluate changed criteria")
    ap.add_argument("--results", default="", help="write every criterion (value, bounds, margin) to this JSON file "
                    "(tests/validation/ensemble.py reads it)")
    return ap.parse_args()


def run(args, case_file, options, name):
    """Run a case with extra options; return its output directory. Fails on non-zero exit."""
    out = os.path.join(args.workdir, name)
    if args.analyse_only:
        if not os.path.exists(os.path.join(out, "summary.json")):
            sys.exit("--analyse-only: no finished run to analyse in %s" % out)
        return out
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [args.mpiexec, "-n", str(args.np), args.exe, "-options_file_yaml", os.path.join(ROOT, "input", case_file),
           "-output_dir", out] + [str(o) for o in options] + args.opts.split()
    print(" ".join(cmd), flush=True)
    res = subprocess.run(cmd)
    if res.returncode != 0:
        sys.exit("mpsflume exited with status %d" % res.returncode)
    return out


class Criteria:
    """The measured criteria of one check: printed as they are met, kept for --results.

    The margin of a criterion is its distance to the nearer bound, in the criterion's unit and as
    a fraction of the allowed band's half-width (of the bound's size where the band is one-sided):
    an ensemble reads how far every member stays inside.
    """

    def __init__(self, args):
        self.args = args
        self.items = []
        self.failures = []

    def bounded(self, name, value, lo=None, hi=None, unit="", note=""):
        value = float(value)
        margins = []
        if lo is not None:
            margins.append(value - lo)
        if hi is not None:
            margins.append(hi - value)
        margin = min(margins) if margins and math.isfinite(value) else float("-inf")
        if lo is not None and hi is not None:
            scale = 0.5 * (hi - lo)
        else:
            scale = abs(lo if lo is not None else hi) or 1.0
        ok = math.isfinite(value) and margin >= 0
        band = "%s to %s" % ("-inf" if lo is None else "%.4g" % lo, "inf" if hi is None else "%.4g" % hi)
        text = "%s: %.4g %s (allowed %s; margin %.3g, %.0f%% of the band)%s" % (
            name, value, unit, band, margin, 100 * margin / scale if math.isfinite(margin) else -100,
            " " + note if note else "")
        check(ok, text, self.failures)
        self.items.append({"name": name, "value": value, "lo": lo, "hi": hi, "unit": unit, "margin": margin,
                           "relative_margin": margin / scale if math.isfinite(margin) else None, "pass": ok})
        return ok

    def require(self, ok, message):
        """A precondition (the run finished, the window holds a wave): no margin to speak of."""
        check(ok, message, self.failures)
        self.items.append({"name": message, "value": None, "pass": bool(ok)})
        return ok

    def finish(self, extra=None):
        if self.args.results:
            with open(self.args.results, "w") as f:
                json.dump({"criteria": self.items, "extra": extra or {}, "pass": not self.failures}, f, indent=1)
        sys.exit(1 if self.failures else 0)


def check(ok, message, failures):
    print(("PASS " if ok else "FAIL ") + message, flush=True)
    if not ok:
        failures.append(message)


def yaml_value(path, key, fallback=None):
    """A top-level number of a case file (`key: value`), or fallback where the file has none."""
    with open(path) as f:
        for line in f:
            m = re.match(r"^%s:\s*([^\s#]+)" % re.escape(key), line)
            if m:
                return float(m.group(1))
    return fallback
