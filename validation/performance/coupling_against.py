#!/usr/bin/python3
"""The resolved coupling's cost per particle-step, this build against a reference build, in one
run: `cloglb bench coupling` with each binary in turn, alternating which goes first, and the
medians over the rounds (the shared machine's slow spells fall on both). Writes
validation/performance/coupling_against.md, with the raw outputs in
validation/performance/coupling_against.txt, and the same table into validation/performance.md
(between its coupling-against markers).

    /usr/bin/python3 validation/performance/coupling_against.py --reference PATH
        [--reference-label TEXT] [--cloglb PATH] [--rounds 5] [--steps 10]

The benchmark's cost per particle-step is (coupled - fluid-only step time) / N: the forcing
solve, the moments written each step, the control-volume integrals and the DEM step. Its
forcing solve stops at the same slip tolerance in both builds, so the ratio compares the same
work; the iterations column shows it. Both time the steps after the benchmark's one warm-up step
(the reference build's benchmark has no --warmup).
"""
import argparse
import datetime
import os
import re
import statistics
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "common"))
import machine  # noqa: E402

ROW = re.compile(r"^\s+(\d+)\s+(\d+\^3)\s+(\d+)\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)\s+(\d+)%"
                 r"(?:\s+([0-9.]+))?\s*$", re.M)


def parse(out, where):
    rows = {}
    for m in ROW.finditer(out):
        rows[int(m.group(1))] = {"grid": m.group(2), "markers": int(m.group(3)),
                                 "fluid": float(m.group(4)), "coupled": float(m.group(5)),
                                 "us": float(m.group(6)), "share": int(m.group(7)),
                                 "iterations": float(m.group(8)) if m.group(8) else None}
    if not rows:
        sys.exit(f"no benchmark rows in {where}:\n{out}")
    return rows


def bench(binary, a):
    cmd = [binary, "bench", "coupling", "--steps", str(a.steps)]
    out = subprocess.run(cmd, cwd=root, capture_output=True, text=True, check=True).stdout
    return parse(out, "the output of " + " ".join(cmd)), out


def commit_of_checkout():
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root,
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--reference", required=True, help="the reference build's cloglb")
    p.add_argument("--reference-label", default=None, help="how the report names it")
    p.add_argument("--cloglb", default=os.path.join(root, "build", "release", "cloglb"))
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--out", default=os.path.join(here, "coupling_against.md"))
    p.add_argument("--from-raw", action="store_true",
                   help="rewrite the reports from coupling_against.txt; run nothing")
    a = p.parse_args()
    label = a.reference_label or a.reference
    raw_path = os.path.join(here, "coupling_against.txt")
    runs = {"this": [], "reference": []}
    if a.from_raw:
        with open(raw_path) as f:
            text = f.read()
        head = dict(re.findall(r"^# (\w+): (.*)$", text, re.M))
        started, wall, machine_text, commit = (head["started"], float(head["wall_s"]),
                                               head["machine"], head["commit"])
        for who, out in re.findall(r"^## round \d+, (this|reference) \(.*?\)\n(.*?)(?=^## |\Z)",
                                   text, re.M | re.S):
            runs[who].append(parse(out, raw_path))
    else:
        started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        machine_text, commit = machine.describe(), commit_of_checkout()
        t0 = time.time()
        raw = []
        for r in range(a.rounds):
            order = ["this", "reference"] if r % 2 == 0 else ["reference", "this"]
            for who in order:
                binary = a.cloglb if who == "this" else a.reference
                rows, out = bench(binary, a)
                runs[who].append(rows)
                raw.append(f"## round {r + 1}, {who} ({binary})\n{out}")
                print(f"round {r + 1} {who}: " +
                      ", ".join(f"N={n} {v['us']:.1f} us" for n, v in sorted(rows.items())),
                      flush=True)
        wall = time.time() - t0
        with open(raw_path, "w") as f:
            f.write(f"# started: {started}\n# wall_s: {wall:.1f}\n# machine: {machine_text}\n"
                    f"# commit: {commit}\n" + "\n".join(raw))
    ns = sorted(runs["this"][0])
    rel_script = os.path.relpath(os.path.abspath(__file__), root)
    cmd = (f"/usr/bin/python3 {rel_script} --reference {a.reference} --reference-label "
           f"'{label}' --rounds {a.rounds} --steps {a.steps}")
    lines = ["# The resolved coupling against a reference build", "",
             f"Written by `{cmd}`, run {started} on {machine_text}, {wall:.0f} s; this "
             f"build: `{os.path.relpath(a.cloglb, root)}` at commit {commit}; "
             f"reference: {label} (`{a.reference}`). Each round runs `cloglb bench coupling "
             f"--steps {a.steps}` with both binaries, alternating which goes "
             "first; the table gives the medians over the rounds and each round's value. Raw "
             "outputs: `validation/performance/coupling_against.txt`.", "",
             "| N | markers | iterations per step | reference us per particle-step | this build "
             "| reference / this build | rounds: reference | rounds: this build |",
             "|---|---|---|---|---|---|---|---|"]
    summary = []
    for n in ns:
        ref = [r[n]["us"] for r in runs["reference"]]
        new = [r[n]["us"] for r in runs["this"]]
        ratio = statistics.median(ref) / statistics.median(new)
        its = runs["this"][0][n]["iterations"]
        summary.append((n, ratio, min(x / y for x, y in zip(ref, new)),
                        max(x / y for x, y in zip(ref, new))))
        lines.append(f"| {n} | {runs['this'][0][n]['markers']:,} | "
                     f"{its if its is not None else '-'} | {statistics.median(ref):.1f} | "
                     f"{statistics.median(new):.1f} | {ratio:.2f}x | "
                     f"{' '.join(f'{x:.0f}' for x in ref)} | {' '.join(f'{x:.0f}' for x in new)} |")
    met = all(r >= 6 for _, r, _, _ in summary)
    lines += ["", "Reading: this build's coupling costs " + ", ".join(
        f"1/{r:.2f} of the reference's per particle-step at N = {n} (round by round "
        f"1/{lo:.2f} to 1/{hi:.2f})" for n, r, lo, hi in summary) +
        ("; the single-node speed target of 1/6: met." if met
         else "; the single-node speed target asks for 1/6 (not met)."), ""]
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {os.path.relpath(a.out, root)}")
    page = os.path.join(root, "validation", "performance.md")
    with open(page) as f:
        text = f.read()
    body = "\n".join(lines[2:]).replace("# The resolved coupling against a reference build", "")
    section = ("<!-- coupling-against:begin -->\n### The coupling against a reference build (written "
               f"by `{rel_script}`)\n\n" + body + "\n<!-- coupling-against:end -->")
    begin, end = "<!-- coupling-against:begin -->", "<!-- coupling-against:end -->"
    if begin in text:
        text = text[:text.index(begin)] + section + text[text.index(end) + len(end):]
    else:
        text = text.replace("<!-- terms:begin -->", section + "\n\n<!-- terms:begin -->")
    tmp = page + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, page)
    print(f"wrote its table into {os.path.relpath(page, root)}")


if __name__ == "__main__":
    main()
