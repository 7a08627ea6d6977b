#!/usr/bin/env python3
"""Generate the key tables of docs/user-guide.md from `mpsflume -help`.

  .venv/bin/python jobs/post/keys_table.py                 # print the Markdown tables
  .venv/bin/python jobs/post/keys_table.py --update docs/user-guide.md   # replace them in the guide

Runs `mpsflume -help -options_file_yaml CASE` for every case file in input/ (some sections, the
flume's for instance, are read only for their case), keeps the mpsflume sections (from "Case:"
up to PETSc's own solver options), and writes one table per section: key, default (the code's
default, the value -help shows as "formerly" or after the colon, not the case file's), unit,
and the meaning with the allowed range, as the help text gives them. With --update the text
between the markers `<!-- keys:begin -->` and `<!-- keys:end -->` is replaced.
"""
import argparse
import glob
import os
import re
import subprocess
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
BEGIN, END = "<!-- keys:begin -->", "<!-- keys:end -->"
LINE = re.compile(r"^\s+-(?P<key>[A-Za-z0-9_]+)(?P<boolcolon>:)?\s+<(?P<val>[^>]*)>:?\s*(?P<text>.*?)\s*\(None\)\s*$")


def help_sections(exe, case):
    cmd = [exe, "-help"] + (["-options_file_yaml", case] if case else [])
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=120).stdout
    sections, current, active = [], None, False
    for line in out.splitlines():
        if re.match(r"^Case:\s*$", line):
            active = True
        if not active:
            continue
        if line.startswith("Preconditioner (PC) options") or line.startswith("Krylov Method"):
            break
        if line and not line.startswith(" ") and line.rstrip().endswith(":") and not line.startswith("---"):
            current = (line.rstrip()[:-1], [])
            sections.append(current)
            continue
        m = LINE.match(line)
        if m and current is not None:
            current[1].append(m)
    return sections


def default_of(m):
    val = m.group("val").strip()
    if " : " in val:
        left, right = val.split(" : ", 1)
        val = right.replace("formerly ", "").strip()
    val = val.replace("now ", "")
    if val in ("formerly", ""):  # a string option with no default
        val = "(none)"
    # PETSc shows an array's first value only; its help text ends with the whole default.
    whole = re.search(r"default ([0-9.,]+)\)?$", m.group("text"))
    if whole:
        val = whole.group(1)
    if re.fullmatch(r"[0-9.]+e-3\d\d", val) or re.search(r"default none\)?$", m.group("text")):
        val = "(none)"  # an array option with no default
    if m.group("key") == "output_dir":  # depends on the case file's name
        val = "output/<case name>"
    return val


def split_text(text):
    """(unit, meaning) from 'Meaning [unit], range' / choice lists."""
    text = text.replace(" (choose one of)", "; one of:")
    unit = ""
    m = re.search(r"\[([^\]]*)\]", text)
    if m:
        unit = m.group(1)
        text = (text[:m.start()].rstrip() + text[m.end():]).strip()
    text = re.sub(r"\s+,", ",", text)
    return unit, text


def tables(exe):
    cases = [None] + sorted(glob.glob(os.path.join(REPO, "input", "*.yaml")))
    order, seen = [], {}
    for case in cases:
        for title, lines in help_sections(exe, case):
            if title not in seen:
                seen[title] = {}
                order.append(title)
            for m in lines:
                seen[title].setdefault(m.group("key"), m)
    out = []
    for title in order:
        if not seen[title]:
            continue
        out.append("### %s\n" % title)
        out.append("| key | default | unit | meaning, allowed values |")
        out.append("| --- | --- | --- | --- |")
        for key, m in seen[title].items():
            unit, text = split_text(m.group("text"))
            out.append("| `-%s` | `%s` | %s | %s |" % (key, default_of(m), unit.replace("|", "\\|"), text.replace("|", "\\|")))
        out.append("")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--exe", default=os.path.join(REPO, "build", "mpsflume"))
    ap.add_argument("--update", default=None, metavar="FILE", help="replace the tables between the markers in FILE")
    ap.add_argument("--check", default=None, metavar="FILE",
                    help="exit 1 if the tables between the markers in FILE differ from what --update would write")
    args = ap.parse_args(argv)
    text = tables(args.exe)
    target = args.update or args.check
    if not target:
        print(text)
        return 0
    with open(target) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        sys.exit("%s has no %s ... %s markers" % (target, BEGIN, END))
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    note = ("\n<!-- Generated by jobs/post/keys_table.py from `build/mpsflume -help`; edit the help texts in src/, "
            "then rerun: .venv/bin/python jobs/post/keys_table.py --update docs/user-guide.md -->\n\n")
    new_doc = head + BEGIN + note + text + "\n" + END + tail
    if args.check:
        if new_doc == doc:
            print("PASS %s: the key tables are what `mpsflume -help` gives" % target)
            return 0
        import difflib
        diff = difflib.unified_diff(doc.splitlines(), new_doc.splitlines(), target, "generated", lineterm="", n=0)
        print("\n".join(list(diff)[:60]))
        print("FAIL %s: the key tables differ from `mpsflume -help`; run: .venv/bin/python jobs/post/keys_table.py "
              "--update %s" % (target, target))
        return 1
    with open(args.update, "w") as f:
        f.write(new_doc)
    print("updated %s" % args.update)
    return 0


if __name__ == "__main__":
    sys.exit(main())
