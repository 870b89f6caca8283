#!/usr/bin/python3
"""The connected fouling demo end to end, this build against a reference build: wall time on the
same threads and the same physics over an ensemble of feed seeds. Writes
validation/performance/end_to_end.md.

    /usr/bin/python3 validation/performance/end_to_end.py --reference PATH
        [--reference-label TEXT] [--cloglb PATH] [--seeds N] [--end-time 5ms] [--threads 2]
        [--out FILE]

Each seed runs `cloglb run cases/connected-demo.toml --set feed.seed=S --set run.end_time=T` with
both binaries, one after the other and alternating which goes first, so that the shared machine's
slow spells fall on both. The physics compared, per run, from its diagnostics.csv (last row) and
events.csv: the deposits (all regions), the secondary-to-primary transitions (events of type 0
from state 1 to 2), all state transitions, the clusters of two or more and the pressure drop over
the device. The two ensembles' means differ by chance alone within about two standard errors of
the difference (sqrt(se_a^2 + se_b^2)); the report states for each quantity whether they do, and
the smallest difference this ensemble could detect (twice that standard error).
"""
import argparse
import csv
import datetime
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "common"))
import machine  # noqa: E402

CASE = "cases/connected-demo.toml"
QUANTITIES = [  # (key, label, format)
    ("deposits", "deposits", "{:.2f}"),
    ("to_primary", "secondary-to-primary transitions", "{:.2f}"),
    ("transitions", "state transitions (all)", "{:.1f}"),
    ("clusters", "clusters of two or more", "{:.2f}"),
    ("pressure_drop", "pressure drop (Pa)", "{:.2f}"),
]


def physics_of(out_dir):
    with open(os.path.join(out_dir, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))
    last = rows[-1]
    deposits = sum(float(last[k]) for k in
                   ("deposits_upstream", "deposits_inner", "deposits_downstream"))
    to_primary = transitions = 0
    with open(os.path.join(out_dir, "events.csv")) as f:
        for e in csv.DictReader(f):
            if e["type"] == "0":
                transitions += 1
                to_primary += e["from"] == "1" and e["to"] == "2"
    return {"deposits": deposits, "to_primary": float(to_primary),
            "transitions": float(transitions),
            "clusters": float(last["clusters_of_two_or_more"]),
            "pressure_drop": float(last["pressure_drop_window_Pa"])}


def run_once(binary, seed, a, scratch):
    out = os.path.join(scratch, f"{os.path.basename(binary)}-{seed}-{time.monotonic_ns()}")
    cmd = [binary, "run", CASE, "--threads", str(a.threads), "--set", f"feed.seed={seed}",
           "--set", f"run.end_time={a.end_time}", "--out", out]
    t = time.monotonic()
    p = subprocess.run(cmd, cwd=root, capture_output=True, text=True)
    wall = time.monotonic() - t
    if p.returncode != 0:
        sys.exit(f"failed (exit {p.returncode}): {' '.join(cmd)}\n{p.stderr[-2000:]}")
    r = physics_of(out)
    r["wall_s"] = wall
    shutil.rmtree(out, ignore_errors=True)
    return r


def commit_of_checkout():
    p = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=root,
                       capture_output=True, text=True)
    return p.stdout.strip() or "unknown"


def mean_se(values):
    m = statistics.fmean(values)
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else float("nan")
    return m, se


def report(a, runs, started, wall):
    names = ("this", "reference")
    t_this = [r["wall_s"] for r in runs["this"]]
    t_ref = [r["wall_s"] for r in runs["reference"]]
    ratios = [b / t for t, b in zip(t_this, t_ref)]
    cmd = " ".join(["/usr/bin/python3", "validation/performance/end_to_end.py"] + sys.argv[1:])
    out = ["# The fouling demo end to end: this build against the reference build", "",
           f"Written by `{cmd}`, run {started} on {machine.describe(a.threads)}, "
           f"{wall / 60:.0f} min. Case `{CASE}` to {a.end_time} on {a.threads} threads, "
           f"{a.seeds} feed seeds (`feed.seed` = 1 .. {a.seeds}), each with both binaries in "
           "alternating order.", "",
           f"- this build: `{os.path.relpath(a.cloglb, root)}` (checkout {commit_of_checkout()})",
           f"- reference build: `{a.reference}`" +
           (f" ({a.reference_label})" if a.reference_label else ""), "",
           "## Wall time", "",
           "| seed | this (s) | reference (s) | reference / this |", "|---|---|---|---|"]
    for s, (t, b, q) in enumerate(zip(t_this, t_ref, ratios), start=1):
        out.append(f"| {s} | {t:.1f} | {b:.1f} | {q:.2f} |")
    out += ["", f"Speed-up (reference / this): median {statistics.median(ratios):.2f}, "
            f"range {min(ratios):.2f}-{max(ratios):.2f}; total wall {sum(t_this):.0f} s against "
            f"{sum(t_ref):.0f} s ({sum(t_ref) / sum(t_this):.2f}x).", "",
            "## Physics", "",
            "Means over the seeds with their standard errors; 'within 2 SE' compares the "
            "difference of the means with twice its standard error, sqrt(se_this^2 + se_ref^2), "
            "which is also the smallest difference this ensemble resolves.", "",
            "| quantity | this | reference | difference | 2 SE of the difference | within 2 SE |",
            "|---|---|---|---|---|---|"]
    verdicts = []
    for key, label, fmt in QUANTITIES:
        m = {n: mean_se([r[key] for r in runs[n]]) for n in names}
        diff = m["this"][0] - m["reference"][0]
        two_se = 2 * math.hypot(m["this"][1], m["reference"][1])
        ok = abs(diff) <= two_se if two_se == two_se else None
        verdicts.append(ok)
        cell = lambda v: f"{fmt.format(v[0])} +- {fmt.format(v[1])}"  # noqa: E731
        out.append(f"| {label} | {cell(m['this'])} | {cell(m['reference'])} | "
                   f"{fmt.format(diff)} | {fmt.format(two_se)} | "
                   f"{'yes' if ok else ('no' if ok is not None else '-')} |")
    out += ["", "Per run:", "", "| seed | build | " +
            " | ".join(label for _, label, _ in QUANTITIES) + " |",
            "|---|---|" + "---|" * len(QUANTITIES)]
    for s in range(a.seeds):
        for n in names:
            r = runs[n][s]
            out.append(f"| {s + 1} | {n} | " +
                       " | ".join(fmt.format(r[k]) for k, _, fmt in QUANTITIES) + " |")
    same = all(v for v in verdicts if v is not None)
    out += ["", "## Reading", "",
            f"- Speed-up on {a.threads} threads: {sum(t_ref) / sum(t_this):.2f}x over the whole "
            "ensemble.",
            f"- Physics: {'every' if same else 'not every'} quantity's means agree within two "
            "standard errors of their difference" +
            ("." if same else " (see the table)."), ""]
    return "\n".join(out)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--cloglb", default=os.path.join(root, "build", "release", "cloglb"))
    p.add_argument("--reference", required=True, help="the reference build's cloglb")
    p.add_argument("--reference-label", help="what the reference build is, e.g. its commit")
    p.add_argument("--seeds", type=int, default=8)
    p.add_argument("--end-time", default="5ms")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--out", default=os.path.join(here, "end_to_end.md"))
    a = p.parse_args()
    if a.seeds < 2:
        p.error("--seeds: at least 2 (the standard errors need two runs)")
    for b in (a.cloglb, a.reference):
        if not os.access(b, os.X_OK):
            p.error(f"not an executable: {b}")
    started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    t0 = time.monotonic()
    runs = {"this": [], "reference": []}
    scratch = tempfile.mkdtemp(prefix="cloglb-end-to-end-")
    try:
        for seed in range(1, a.seeds + 1):
            order = [("this", a.cloglb), ("reference", a.reference)]
            if seed % 2 == 0:
                order.reverse()
            for name, binary in order:
                r = run_once(binary, seed, a, scratch)
                runs[name].append(r)
                print(f"seed {seed} {name}: {r['wall_s']:.1f} s, deposits {r['deposits']:.0f}",
                      file=sys.stderr, flush=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    text = report(a, runs, started, time.monotonic() - t0)
    with open(a.out + ".tmp", "w") as f:
        f.write(text)
    os.replace(a.out + ".tmp", a.out)
    print(f"wrote {os.path.relpath(a.out, root)}", file=sys.stderr)


if __name__ == "__main__":
    main()
