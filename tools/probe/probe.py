#!/usr/bin/python3
"""Hostile but realistic inputs and faults, tried as a user would, against a built cloglb.

usage: tools/probe/probe.py [--cloglb build/release/cloglb] [--report tools/probe/report.md]

Two parts, both written to the report:
1. The listed items (probe_items.py): each input or fault with the outcome it must get (an exit
   code and a message); any other outcome fails.
2. The sweep: every numeric key of three cases (a coupled fouling demo, a DEM scene, a channel)
   set to 0, -1, 1e-300, 1e300 and nan through `cloglb check --set`. A crash (a signal, exit 1,
   "internal error"), a timeout or more than 1 GB of memory fails; a refusal (exit 3 or 4 with a
   message) passes; an acceptance (exit 0) passes only if ACCEPTED in probe_items.py gives its
   reason, so that no acceptance goes unreviewed.
Exit status 1 when anything fails.
"""
import argparse
import datetime
import os
import resource
import subprocess
import sys
import time
import tomllib

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(root, "validation", "common"))
import machine  # noqa: E402
import probe_items  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--cloglb", default=os.path.join(root, "build", "release", "cloglb"))
parser.add_argument("--report", default=os.path.join(here, "report.md"))
parser.add_argument("--work", default=os.path.join(root, "build", "probe"))
args = parser.parse_args()
os.makedirs(args.work, exist_ok=True)
DOCUMENTED = {0, 2, 3, 4, 5, 6, 7}


def run(argv, timeout=60, limit_bytes=None, env=None):
    """(exit code, output, seconds, peak memory MB); exit code None on a timeout."""
    def limits():
        if limit_bytes:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    start = time.time()
    try:
        p = subprocess.run([args.cloglb, *argv], capture_output=True, text=True, errors="replace",
                           timeout=timeout, preexec_fn=limits, cwd=args.work, env=env)
        code, out = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        code, out = None, "(timed out)"
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return code, out, time.time() - start, max(peak, before) / 1024


def crashed(code, out):
    return code is None or code < 0 or code not in DOCUMENTED or "internal error" in out


# 1. the listed items
items = probe_items.items(root, args.work, run, args.cloglb)
rows, failures = [], 0
for item in items:
    ok, got = item()
    failures += not ok
    rows.append((item.__doc__.strip(), "pass" if ok else "FAIL", got))

# 2. the sweep of numeric keys
cases = ["cases/connected-demo.toml", "cases/dem-collisions.toml", "cases/channel-demo.toml"]
values = ["0", "-1", "1e-300", "1e300", "nan"]


def numeric_keys(table, prefix=""):
    for k, v in table.items():
        path = f"{prefix}{k}"
        if isinstance(v, dict):
            yield from numeric_keys(v, path + ".")
        elif isinstance(v, bool):
            continue
        elif isinstance(v, (int, float)) or (isinstance(v, str) and v[:1].isdigit()):
            yield path


sweep = {"refused": 0, "accepted": 0, "crash": 0, "unreviewed": 0}
sweep_rows, tried = [], 0
for case in cases:
    with open(os.path.join(root, case), "rb") as f:
        keys = list(numeric_keys(tomllib.load(f)))
    for key in keys:
        for value in values:
            tried += 1
            code, out, seconds, mb = run(["check", os.path.join(root, case), "--set",
                                          f"{key}={value}"], timeout=30)
            if crashed(code, out) or mb > 1024:
                sweep["crash"] += 1
                last = out.strip().splitlines()[-1] if out.strip() else ""
                sweep_rows.append((case, key, value, f"CRASH exit {code}, {mb:.0f} MB: {last}"))
            elif code == 0:
                reason = probe_items.ACCEPTED.get((key, value)) or probe_items.ACCEPTED.get(key)
                if reason:
                    sweep["accepted"] += 1
                    sweep_rows.append((case, key, value, "accepted: " + reason))
                else:
                    sweep["unreviewed"] += 1
                    sweep_rows.append((case, key, value, "ACCEPTED WITHOUT A REASON"))
            else:
                sweep["refused"] += 1
failures += sweep["crash"] + sweep["unreviewed"]

rep = [f"# Probe of hostile inputs and faults\n",
       f"Command: `/usr/bin/python3 tools/probe/probe.py` against `{os.path.relpath(args.cloglb, root)}`, "
       f"{datetime.date.today()}, {machine.describe()}. Written by the script; rerun it to "
       f"reproduce.\n",
       f"\n## 1. The listed inputs and faults\n\n{sum(r[1] == 'pass' for r in rows)} of "
       f"{len(rows)} items get the outcome they must.\n\n| item | result | outcome |\n|---|---|---|"]
for what, result, got in rows:
    rep.append(f"| {what} | {result} | {got.replace('|', '/')[:300]} |")
rep.append(f"\n## 2. Every numeric key at 0, -1, 1e-300, 1e300 and nan\n\n{tried} "
           f"`cloglb check --set key=value` runs over {len(cases)} cases: {sweep['refused']} "
           f"refused with a message, {sweep['accepted']} accepted with a stated reason, "
           f"{sweep['unreviewed']} accepted without one, {sweep['crash']} crashes, timeouts or "
           f"runs above 1 GB.\n")
if sweep_rows:
    rep.append("| case | key | value | outcome |\n|---|---|---|---|")
    for case, key, value, what in sweep_rows:
        rep.append(f"| {case} | {key} | {value} | {what.replace('|', '/')[:300]} |")
rep.append(f"\n**{failures} failures.**\n")
with open(args.report, "w") as f:
    f.write("\n".join(rep))
print("\n".join(rep[-3:]))
sys.exit(1 if failures else 0)
