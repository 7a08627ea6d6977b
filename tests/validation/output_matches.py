"""Run a command; pass when it exits with status 0, its output matches --pass and (if given)
nothing in it matches --fail.

CTest's PASS_REGULAR_EXPRESSION ignores the exit status: a run that printed the expected line
and then crashed would pass. This wrapper judges both.

  output_matches.py --pass=REGEX [--fail=REGEX] -- COMMAND ARGS...   (= keeps a REGEX that starts with - a value)
"""
import argparse
import re
import subprocess
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--pass", dest="pass_", required=True)
ap.add_argument("--fail", default="")
ap.add_argument("command", nargs=argparse.REMAINDER)
args = ap.parse_args()
cmd = args.command[1:] if args.command[:1] == ["--"] else args.command
res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
sys.stdout.write(res.stdout)
problems = []
if res.returncode != 0:
    problems.append("exit status %d" % res.returncode)
if not re.search(args.pass_, res.stdout):
    problems.append("no line matches %r" % args.pass_)
if args.fail:
    m = re.search(args.fail, res.stdout)
    if m:
        problems.append("the output matches %r: %r" % (args.fail, m.group(0)))
if problems:
    sys.exit("FAIL: " + "; ".join(problems))
print("PASS: exit status 0 and the output matches %r" % args.pass_)
