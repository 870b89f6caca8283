#!/usr/bin/python3
"""Where the resolved coupling's time goes: samples `cloglb bench coupling` with perf and writes
validation/performance/coupling_profile.md, a table of the functions that take the time, each
with its share of the samples and the part of the coupling it belongs to.

    /usr/bin/python3 validation/performance/profile_coupling.py [--cloglb PATH] [--steps S]
        [--threads T] [--out FILE]

perf samples the CPU clock (`-e cpu-clock`, a software event: this virtual machine exposes no
hardware counters), at 2 kHz, with call graphs. The benchmark's setup (building the grids,
placing the spheres) is part of the samples; the table names it where it shows, and the shares
of the coupling's own parts are given over the samples of the timed steps' functions.
"""
import argparse
import collections
import datetime
import os
import re
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "common"))
import machine  # noqa: E402

# The part of the coupling each function belongs to, matched on its demangled name in this order
# (the first pattern that matches wins).
PARTS = [
    ("fluid sweep", r"stream_collide|VectorTrt|for_all_segments|collide<|apply_bounce|"
                    r"wrap_periodic"),
    ("interpolation (fluid to markers)", r"interpolat"),
    ("spreading (markers to fluid)", r"spread"),
    ("marker forcing solve", r"marker_forcing|solve_forcing|forcing"),
    ("support (the stencils' cells, listed)", r"mark_stencil_cells|count_marked|list_marked|"
                                               r"collect_support"),
    ("kernel stencils", r"stencil|roma|kernel_weight"),
    ("internal fluid / control volume", r"internal_fluid|control|InternalFluid"),
    ("moments", r"moments|pull_moments"),
    ("DEM", r"dem::|DemSystem|dem_pair|NeighbourList|mindlin|contact_force|rolling|dlvo"),
    ("lubrication", r"lubrication|resistance"),
    ("memory (zeroing, copies)", r"memset|memcpy|memmove|clear_page|assign"),
    ("kernel (page faults, scheduler)", r"^\[k\]"),
]


def part_of(symbol, kernel_space):
    if kernel_space:
        return "kernel (page faults, scheduler)"
    for name, pattern in PARTS[:-1]:
        if re.search(pattern, symbol, re.I):
            return name
    return "other"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--cloglb", default=os.path.join(root, "build", "release", "cloglb"))
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--out", default=os.path.join(here, "coupling_profile.md"))
    a = p.parse_args()
    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "perf.data")
        bench = [a.cloglb, "bench", "coupling", "--steps", str(a.steps)]
        rec = subprocess.run(["perf", "record", "-e", "cpu-clock", "-F", "2000", "-g", "-o", data]
                             + bench, env=env, capture_output=True, text=True)
        if rec.returncode != 0:
            sys.exit(f"perf record failed (exit {rec.returncode}):\n{rec.stderr[-2000:]}")
        rep = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol",
                              "--stdio", "-g", "none", "--percent-limit", "0.3"],
                             capture_output=True, text=True)
        if rep.returncode != 0:
            sys.exit(f"perf report failed:\n{rep.stderr[-2000:]}")
    wall = time.monotonic() - t0
    rows = []
    for line in rep.stdout.splitlines():
        m = re.match(r"^\s+([0-9.]+)%\s+\[(.)\]\s+(.*?)\s*$", line)
        if m:
            # perf pads the name and appends its unused columns ("-  -")
            rows.append((float(m[1]), m[2] == "k", re.sub(r"(\s+-)+\s*$", "", m[3]).strip()))
    if not rows:
        sys.exit("perf report listed no symbols")
    by_part = collections.defaultdict(float)
    for share, kernel, sym in rows:
        by_part[part_of(sym, kernel)] += share
    listed = sum(r[0] for r in rows)
    out = ["# Where the resolved coupling's time goes", ""]
    command = " ".join(["/usr/bin/python3 validation/performance/profile_coupling.py"]
                       + sys.argv[1:])
    shown_bench = " ".join(os.path.relpath(x, root) if x.startswith(root) else x for x in bench)
    out.append(f"Written by `{command}`, run {started.strftime('%Y-%m-%d %H:%M UTC')} on "
               f"{machine.describe()}, {wall:.0f} s. It samples `{shown_bench}` on {a.threads} "
               f"thread{'s' if a.threads > 1 else ''} with `perf record -e cpu-clock -F 2000 -g` "
               "(a software clock: this machine exposes no hardware counters) and reads `perf "
               "report --no-children --sort symbol`: each function's own samples, not its "
               "callees'. Functions below 0.3% of the samples are left out "
               f"({100 - listed:.1f}% together).")
    out += ["", "## By part of the coupling", "", "| part | share of the samples |", "|---|---|"]
    for name, share in sorted(by_part.items(), key=lambda kv: -kv[1]):
        out.append(f"| {name} | {share:.1f}% |")
    out += ["", "## By function", "", "| share | part | function |", "|---|---|---|"]
    for share, kernel, sym in rows:
        shown = sym if len(sym) < 110 else sym[:107] + "..."
        out.append(f"| {share:.2f}% | {part_of(sym, kernel)} | `{shown}` |")
    out += ["", "The setup (grids, spheres, first touch of the arrays) is inside these samples: "
            "the 'memory' and 'kernel' rows are mostly it. The benchmark's own output:", "",
            "```", rec.stdout.strip(), "```", ""]
    with open(a.out + ".tmp", "w") as f:
        f.write("\n".join(out))
    os.replace(a.out + ".tmp", a.out)
    print("\n".join(out))
    print(f"wrote {os.path.relpath(a.out, root)}", file=sys.stderr)


if __name__ == "__main__":
    main()
