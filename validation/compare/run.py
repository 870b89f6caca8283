#!/usr/bin/python3
"""Resolved against the study's own method, side by side: runs each device of cases/compare/
(validation/compare/make_cases.py) resolved and unresolved over an ensemble of feed seeds, and
writes beside this script
  pressure.png   the pressure drop against time, ensemble mean and its standard error per method,
  events.png     event counts, deposits by region and by what holds them, mean +- standard error,
  report.md      the numbers, each change with its standard error, the smallest difference the
                 ensemble can detect, the cost of each method, and a reading of the study's
                 findings - all written by this script, with the command and the machine.

    /usr/bin/python3 validation/compare/run.py [--seeds 4] [--end-time "3 ms"] [--reuse]
    /usr/bin/python3 validation/compare/run.py --scale full --ranks 64 [--mpiexec mpirun] ...

--reuse reads the runs already in validation/compare/out/ without running them again. --scale full
takes the study-scale pairs of cases/compare/full/ (the study's pores, 5% feed and 100 ms; a
cluster's ensemble: the demo report states their cost) and writes report-full.md, pressure-full.png
and events-full.png from runs in out-full/; --ranks runs each case on that many MPI ranks (any
rank count gives the one-rank run's bits). The last
particle snapshot of each run is read with ParaView's pvpython (validation/fouling/extract.py).

Statistics: a quantity's ensemble mean m over n seeds has the standard error s / sqrt(n); a change
between the methods is reported as resolved when it exceeds twice its standard error
sqrt(se_r^2 + se_u^2), which is also the smallest change this ensemble can detect.
"""
import argparse
import csv
import datetime
import math
import os
import re
import subprocess
import sys
import time

import h5py
import matplotlib

matplotlib.use("Agg")
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "common"))
import machine  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from ensemble import CLOGLB as cloglb, HERE as here, ROOT as root, fmt, stats, threads_of  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--seeds", type=int, default=4)
parser.add_argument("--end-time", default="3 ms")
parser.add_argument("--devices", default="straight,connected,staggered")
parser.add_argument("--reuse", action="store_true")
parser.add_argument("--resume", action="store_true",
                    help="run only the runs that have no output yet (an interrupted ensemble)")
parser.add_argument("--scale", choices=["demo", "full"], default="demo")
parser.add_argument("--ranks", type=int, default=1)
parser.add_argument("--mpiexec", default="mpirun")
args = parser.parse_args()
full = args.scale == "full"
suffix = "-full" if full else ""
cases_dir = os.path.join(root, "cases", "compare", *(["full"] if full else []))
outputs = os.path.join(here, "out" + suffix)

devices = args.devices.split(",")
methods = ["resolved", "unresolved"]
seeds = list(range(1, args.seeds + 1))
EVENTS = ["wall_primary", "collision_assisted", "edge_adsorption", "glide", "glide_deposit",
          "reentrainment", "reattachment"]


def out_dir(device, method, seed):
    return os.path.join(outputs, f"{device}-{method}-seed{seed}")


def marked_cost(case):
    """cloglb check's estimate for a case (its marked rung): core-s per simulated ms, and the
    simulated ms the case runs."""
    text = subprocess.run([cloglb, "check", case], check=True, capture_output=True,
                          text=True).stdout
    row = next(line for line in text.splitlines() if line.lstrip().startswith(">"))
    steps = re.search(r"steps +\d+ \(([0-9.e+-]+) s simulated\)", text)
    return float(row.split()[-2]), 1e3 * float(steps.group(1))


def run(device, method, seed):
    out = out_dir(device, method, seed)
    log = out + ".log"
    cmd = [cloglb, "run", os.path.join(cases_dir, f"{device}-{method}.toml"),
           "--set", f"feed.seed={seed}", "--set", f'run.end_time="{args.end_time}"',
           "--set", 'output.vtk_interval="1 ms"', "--out", out]
    if args.ranks > 1:
        cmd = [args.mpiexec, "-np", str(args.ranks)] + cmd
    # the same sampling in simulated time: the demo resolved case's 200 steps of 0.347 us are 67
    # of the unresolved case's 1.04 us steps; the study-scale case's 2000 of 39.1 ns are 625 of
    # 0.125 us
    every = {"resolved": 2000, "unresolved": 625} if full else {"unresolved": 67}
    if method in every:
        cmd += ["--set", f"run.diagnostics_every={every[method]}"]
    start = time.time()
    with open(log, "w") as f:
        subprocess.run(cmd, check=True, stdout=f, stderr=subprocess.STDOUT)
    with open(os.path.join(out, "wall_s.txt"), "w") as f:
        f.write(f"{time.time() - start:.2f}\n")
    subprocess.run(["pvpython", "--force-offscreen-rendering",
                    os.path.join(root, "validation", "fouling", "extract.py"), out],
                   check=True, capture_output=True)


os.makedirs(outputs, exist_ok=True)
if not args.reuse:
    for device in devices:
        for method in methods:
            for seed in seeds:
                done = os.path.join(out_dir(device, method, seed), "particles_last.csv")
                if not (args.resume and os.path.exists(done)):
                    run(device, method, seed)


def measure(device, method, seed):
    """The run's numbers: the diagnostics' last values, the deposits by what holds them, cost."""
    out = out_dir(device, method, seed)
    with h5py.File(os.path.join(out, "run.h5")) as f:
        d = {k: f["diagnostics"][k][()] for k in f["diagnostics"]}
    last = {k: float(v[-1]) for k, v in d.items()}
    m = {"series_t": d["time_s"], "series_dp": d["pressure_drop_Pa"]}
    m["pressure drop, last 1 ms (Pa)"] = last["pressure_drop_window_Pa"]
    # the rise over the clean device's (the first 1 ms, before deposits): each method's grid has
    # its own clean pressure drop, the unresolved one's cells being 3 times coarser
    first = next(i for i, t in enumerate(d["time_s"]) if t >= 1e-3 or i == len(d["time_s"]) - 1)
    m["pressure drop rise, last / first 1 ms"] = (last["pressure_drop_window_Pa"] /
                                                   float(d["pressure_drop_window_Pa"][first]))
    for region in ("upstream", "inner", "downstream"):
        m[f"deposits {region}"] = last[f"deposits_{region}"]
    m["clusters of two or more"] = last["clusters_of_two_or_more"]
    m["clogged gaps"] = last["clogged_gaps"]
    for e in EVENTS:
        m[f"events: {e}"] = last[f"events_{e}"]
    transitions = last["events_collision_assisted"] + last["events_wall_primary"]
    m["transitions on walls"] = transitions
    m["collision-assisted share"] = (last["events_collision_assisted"] / transitions
                                     if transitions > 0 else float("nan"))
    t = last["secondary_time_s"]
    m["chance share"] = last["secondary_time_near_s"] / t if t > 0 else float("nan")
    held_by_wall = held_by_particle = 0
    for p in csv.DictReader(open(os.path.join(out, "particles_last.csv"))):
        if float(p["deposited"]) > 0:
            if int(float(p["state"])) in (1, 2):
                held_by_wall += 1
            elif int(float(p["state"])) in (3, 4):
                held_by_particle += 1
    m["deposits on a wall (monolayer)"] = held_by_wall
    m["deposits on a particle (dendrites)"] = held_by_particle
    wall_s = float(open(os.path.join(out, "wall_s.txt")).read())
    sim_ms = 1e3 * last["time_s"]
    m["cost (core-s per simulated ms)"] = wall_s * threads_of(out + ".log") / sim_ms
    m["particles inserted"] = last["particles_inserted"]
    return m


data = {(dv, me): [measure(dv, me, s) for s in seeds] for dv in devices for me in methods}


QUANTITIES = (["pressure drop, last 1 ms (Pa)", "pressure drop rise, last / first 1 ms",
               "deposits upstream", "deposits inner",
               "deposits downstream", "deposits on a wall (monolayer)",
               "deposits on a particle (dendrites)", "clusters of two or more", "clogged gaps",
               "transitions on walls", "collision-assisted share", "chance share"]
              + [f"events: {e}" for e in EVENTS]
              + ["particles inserted", "cost (core-s per simulated ms)"])

summary = {}
for dv in devices:
    for q in QUANTITIES:
        r = stats([m[q] for m in data[(dv, "resolved")]])
        u = stats([m[q] for m in data[(dv, "unresolved")]])
        se_d = math.sqrt(r[1] ** 2 + u[1] ** 2)
        summary[(dv, q)] = (r, u, u[0] - r[0], se_d)


def verdict(dv, q):
    r, u, d, se = summary[(dv, q)]
    if math.isnan(se) or se == 0:
        return "equal" if d == 0 else "no spread to judge"
    return "changed" if abs(d) > 2 * se else "not resolved"


# pressure drop over time
fig, axes = plt.subplots(1, len(devices), figsize=(4 * len(devices), 3.6), sharey=True)
axes = np.atleast_1d(axes)
for ax, dv in zip(axes, devices):
    for me, colour in zip(methods, ("tab:blue", "tab:red")):
        runs = data[(dv, me)]
        n = min(len(m["series_t"]) for m in runs)
        t = 1e3 * runs[0]["series_t"][:n]
        dp = np.array([m["series_dp"][:n] for m in runs])
        mean = dp.mean(axis=0)
        se = dp.std(axis=0, ddof=1) / math.sqrt(len(runs)) if len(runs) > 1 else 0 * mean
        ax.plot(t, mean, color=colour, lw=1.2, label=me)
        ax.fill_between(t, mean - se, mean + se, color=colour, alpha=0.25)
    ax.set_title(dv, fontsize=10)
    ax.set_xlabel("t (ms)")
axes[0].set_ylabel("pressure drop (Pa)")
axes[0].legend(fontsize=8)
fig.suptitle(f"mean over {len(seeds)} feed seeds, band: one standard error", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(here, f"pressure{suffix}.png"), dpi=120)

# counts side by side
shown = ["deposits upstream", "deposits inner", "deposits downstream",
         "deposits on a wall (monolayer)", "deposits on a particle (dendrites)",
         "clusters of two or more"] + [f"events: {e}" for e in EVENTS]
fig, axes = plt.subplots(len(devices), 1, figsize=(11, 3.2 * len(devices)), sharex=True)
axes = np.atleast_1d(axes)
x = np.arange(len(shown))
for ax, dv in zip(axes, devices):
    for k, (me, colour) in enumerate(zip(methods, ("tab:blue", "tab:red"))):
        means = [summary[(dv, q)][k][0] for q in shown]
        errs = [0 if math.isnan(summary[(dv, q)][k][1]) else summary[(dv, q)][k][1] for q in shown]
        ax.bar(x + (k - 0.5) * 0.38, means, 0.38, yerr=errs, color=colour, label=me, capsize=2)
    ax.set_title(dv, fontsize=10)
    ax.set_ylabel("count (mean)")
axes[0].legend(fontsize=8)
axes[-1].set_xticks(x)
axes[-1].set_xticklabels([q.replace("events: ", "") for q in shown], rotation=40, ha="right",
                         fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(here, f"events{suffix}.png"), dpi=110)


def binomial_excess(dv, me):
    """Collision-assisted transitions pooled over the seeds against the chance share: standard
    deviations above chance (normal approximation of the binomial)."""
    k = n = expected = var = 0.0
    for m in data[(dv, me)]:
        t, p = m["transitions on walls"], m["chance share"]
        if t > 0 and not math.isnan(p):
            k += m["events: collision_assisted"]
            n += t
            expected += p * t
            var += p * (1 - p) * t
    return (k, n, expected, (k - expected) / math.sqrt(var) if var > 0 else float("nan"))


def finding(name, quantity, devs=None):
    parts = []
    for dv in devs or devices:
        r, u, d, se = summary[(dv, quantity)]
        seen_r = "seen" if r[0] > 0 else "not seen"
        seen_u = "seen" if u[0] > 0 else "not seen"
        change = verdict(dv, quantity)
        if change == "changed":
            what = f"changed by {fmt(d)} +- {fmt(se, 2)} (unresolved - resolved)"
        elif change == "not resolved":
            what = f"no change resolved (smallest detectable {fmt(2 * se, 2)})"
        else:
            what = change
        parts.append(f"{dv}: resolved {fmt(r[0])} +- {fmt(r[1], 2)} ({seen_r}), unresolved "
                     f"{fmt(u[0])} +- {fmt(u[1], 2)} ({seen_u}); {what}")
    return f"- **{name}** ({quantity}): " + "; ".join(parts) + "."


lines = []
lines.append("# Resolved against the study's CFD-DEM on the same scenes")
lines.append("")
lines.append("Written by `validation/compare/run.py`; every number below comes from its runs.")
lines.append("")
scale_args = f" --scale full --ranks {args.ranks}" if full else ""
lines.append(f"- command: `/usr/bin/python3 validation/compare/run.py{scale_args} --seeds {args.seeds} "
             f"--end-time \"{args.end_time}\"{' --devices ' + args.devices if args.devices != 'straight,connected,staggered' else ''}`")
lines.append(f"- machine: {machine.describe()}")
lines.append(f"- date: {datetime.date.today().isoformat()}")
if full:
    lines.append(f"- cases: cases/compare/full/<device>-resolved.toml (immersed-boundary spheres at 8 "
                 f"cells per diameter, lubrication) and <device>-unresolved.toml (volume-averaged "
                 f"fluid, Koch-Hill drag, divided volume fraction, cells of 2 um: 2.5 per "
                 f"diameter), identical otherwise (the study-scale devices: pores and pillars of "
                 f"20 um, the study's 5% feed), on {args.ranks} ranks, run to {args.end_time} "
                 f"with feed seeds {seeds[0]}..{seeds[-1]}.")
else:
    lines.append(f"- cases: cases/compare/<device>-resolved.toml (immersed-boundary spheres at 6 cells "
                 f"per diameter, lubrication) and <device>-unresolved.toml (volume-averaged fluid, "
                 f"Koch-Hill drag, divided volume fraction, cells of 2.5 um: 2 per diameter), "
                 f"identical otherwise (the demo devices: pores and pillars of 10 um, 40% feed), "
                 f"run to {args.end_time} with feed seeds {seeds[0]}..{seeds[-1]}.")
lines.append("- statistics: ensemble mean +- standard error over the seeds; a change is "
             "*changed* when it exceeds twice its standard error, else *not resolved*, with "
             "the smallest change this ensemble detects (twice the standard error).")
lines.append("")
lines.append(f"![pressure drop](pressure{suffix}.png)")
lines.append("")
lines.append(f"![counts](events{suffix}.png)")
lines.append("")
for dv in devices:
    lines.append(f"## {dv}")
    lines.append("")
    lines.append("| quantity | resolved | unresolved | change | verdict |")
    lines.append("|---|---|---|---|---|")
    for q in QUANTITIES:
        r, u, d, se = summary[(dv, q)]
        lines.append(f"| {q} | {fmt(r[0])} +- {fmt(r[1], 2)} | {fmt(u[0])} +- {fmt(u[1], 2)} | "
                     f"{fmt(d)} +- {fmt(se, 2)} | {verdict(dv, q)} |")
    lines.append("")
lines.append("## Cost")
lines.append("")
for dv in devices:
    r, u, _, _ = summary[(dv, "cost (core-s per simulated ms)")]
    lines.append(f"- {dv}: resolved {fmt(r[0])} core-s per simulated ms, unresolved {fmt(u[0])} "
                 f"({fmt(r[0] / u[0] if u[0] else float('nan'))} times cheaper).")
lines.append("")
lines.append("## Reading: the study's findings with resolution")
lines.append("")
for dv in devices:
    r, u, d, se = summary[(dv, "particles inserted")]
    if verdict(dv, "particles inserted") == "changed":
        lines.append(f"- **Conditions, {dv}**: both cases ask for the same feed, but the "
                     f"unresolved run delivered {fmt(u[0])} particles against {fmt(r[0])} "
                     f"({fmt(u[0] / r[0] if r[0] else float('nan'))} of them): its feed region "
                     f"found no room more often. Counts below are not normalised by it.")
lines.append("")
lines.append("Each line states the ensemble means, whether each method shows the event at all, "
             "and whether the change between them is resolved by this ensemble.")
lines.append("")
for dv in devices:
    parts = []
    for me in methods:
        k, n, expected, z = binomial_excess(dv, me)
        parts.append(f"{me}: {k:.0f} of {n:.0f} transitions collision-assisted against "
                     f"{expected:.1f} by chance ({fmt(z, 2)} standard deviations)")
    lines.append(f"- **Collision-assisted transitions, {dv}**: " + "; ".join(parts) + ".")
lines.append(finding("Edge adsorption", "events: edge_adsorption"))
lines.append(finding("Gliding", "events: glide"))
lines.append(finding("Cluster re-entrainment", "events: reentrainment"))
lines.append(finding("Re-attachment", "events: reattachment"))
lines.append(finding("Blockage of inner channels", "deposits inner"))
lines.append(finding("Clogged gaps", "clogged gaps"))
lines.append(finding("Straight device, monolayer", "deposits on a wall (monolayer)",
                     [d for d in devices if d == "straight"] or devices[:1]))
lines.append(finding("Straight device, dendrites", "deposits on a particle (dendrites)",
                     [d for d in devices if d == "straight"] or devices[:1]))
lines.append(finding("Pressure drop", "pressure drop, last 1 ms (Pa)"))
lines.append(finding("Pressure drop's rise over the clean device",
                     "pressure drop rise, last / first 1 ms"))
lines.append("")
lines.append("The unresolved method's sensitivity to its cell size, on the study's full connected "
             "device at cells of 2.5, 5 and 10 um (two diameters, where a point-particle closure "
             "is meant to hold), is in [sensitivity.md](sensitivity.md) "
             "(`validation/compare/sensitivity.py`).")
lines.append("")
if full:
    lines.append(f"Scope: the study-scale devices over the first {args.end_time} of the study's "
                 f"fouling at its 5% feed.")
else:
    # the study-scale ensemble's cost, from cloglb check's model (validation/speed_accuracy)
    budget = {}
    for me in methods:
        total = 0.0
        for dv in devices:
            per_ms, length_ms = marked_cost(os.path.join(root, "cases", "compare", "full",
                                                         f"{dv}-{me}.toml"))
            total += per_ms * length_ms * args.seeds / 3600.0
        budget[me] = total
    lines.append(f"Scope: the demo devices and the first milliseconds of the study's fouling, at its "
                 f"40% feed. The study-scale pairs are cases/compare/full/ (`run.py --scale full "
                 f"--ranks N`; both methods run on ranks with the one-rank run's bits): their "
                 f"ensemble of {args.seeds} seeds over the study's 100 ms costs about "
                 f"{fmt(budget['resolved'])} core-hours resolved and {fmt(budget['unresolved'])} "
                 f"unresolved by `cloglb check`'s cost model, a cluster's allocation rather than this "
                 f"machine's. Events are those the fouling monitor detects "
                 f"(analysis/fouling_monitor.hpp); the chance share is the share of the time wall "
                 f"particles spent in the secondary minimum with a neighbour near anyway.")
open(os.path.join(here, f"report{suffix}.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
