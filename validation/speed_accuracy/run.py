#!/usr/bin/python3
"""Speed against accuracy: the rungs of the fidelity ladder (docs/design.md section 8), each measured
for its error against the references and for its cost.

Rungs: unresolved (Koch-Hill); resolved at 4, 6, 8, 12, 16 cells per diameter; and, at the base
rung (6 cells per diameter: the demo's), without lubrication, with the DEM step at 5% and 30% of
the Rayleigh time (10% is the base), single-precision storage, 2 fixed multi-direct forcing
sweeps (the base: the forcing solved, the default). References (validation/speed_accuracy/rungs.cpp): simple cubic sphere arrays (Zick & Homsy
1982), the settling sphere (ten Cate et al. 2002, E2), the sphere-wall approach (Brenner 1961), a
head-on Hertz impact (the DEM step's own error). The fouling demo (cases/connected-demo.toml,
5 ms) runs on one thread at every rung it can reach here and gives the cost (core-seconds per
simulated ms per particle, peak memory), the deposits and the pressure drop, against the finest
rung run (8 cells per diameter). Costs of the rungs not run on the demo (12, 16) are the cost
model's estimates (fitted here on the measured rungs, the same model `cloglb check` prints),
and are marked as such.

    /usr/bin/python3 validation/speed_accuracy/run.py            # everything (about 2 h)
    /usr/bin/python3 validation/speed_accuracy/run.py --only refs|demo|report

Results accumulate in results.json beside this script; report.md and pareto.png are written from
it.
"""
import argparse
import csv
import datetime
import json
import os
import platform
import re
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
# CLOGLB_STUDY_BIN: a directory holding copies of `rungs` and `cloglb`, so that a rebuild during
# the (long) study does not change the programs half-way
bin_dir = os.environ.get("CLOGLB_STUDY_BIN")
rungs_bin = os.path.join(bin_dir, "rungs") if bin_dir else os.path.join(
    root, "build", "release", "validation", "speed_accuracy", "rungs")
cloglb = os.path.join(bin_dir, "cloglb") if bin_dir else os.path.join(root, "build", "release",
                                                                      "cloglb")
results_path = os.path.join(here, "results.json")
RAYLEIGH_DEMO = 2.346e-7  # s, Table 1 sphere of 5 um (cloglb check prints it)
BASE_CPD = 6

# name, label, options: coupling, cells per diameter, lubrication, DEM step / Rayleigh time,
# precision, forcing iterations
RUNGS = [
    ("unresolved", "unresolved (Koch-Hill)", dict(coupling="unresolved")),
    ("r4", "resolved 4 cells/D", dict(cpd=4)),
    ("r6", "resolved 6 cells/D (base)", dict(cpd=6)),
    ("r8", "resolved 8 cells/D", dict(cpd=8)),
    ("r12", "resolved 12 cells/D", dict(cpd=12)),
    ("r16", "resolved 16 cells/D", dict(cpd=16)),
    ("r6_nolub", "6 cells/D, no lubrication", dict(cpd=6, lubrication=False)),
    ("r6_dt5", "6 cells/D, DEM step 5% of Rayleigh", dict(cpd=6, dt=0.05)),
    ("r6_dt30", "6 cells/D, DEM step 30% of Rayleigh", dict(cpd=6, dt=0.30)),
    ("r6_single", "6 cells/D, single precision", dict(cpd=6, precision="single")),
    ("r6_mdf2", "6 cells/D, 2 forcing sweeps", dict(cpd=6, mdf=2)),
]
DEFAULTS = dict(coupling="resolved", cpd=BASE_CPD, lubrication=True, dt=0.10,
                precision="double", mdf=0)  # mdf 0: the forcing solved (the default)
# the reference problems each rung is measured on (all of them on every resolved rung; the
# approach at 16 cells per diameter is the longest, about 15 min on one core)
APPROACH_MAX_CPD = 16
# demo rungs (full 5 ms on one thread); "r6_seed" repeats the base with another feed seed, to
# show how far two runs differ by the feed's randomness alone
DEMO_RUNGS = ["unresolved", "r4", "r6", "r6_seed", "r8", "r6_nolub", "r6_dt5", "r6_dt30",
              "r6_single", "r6_mdf2", "r6_seed3", "r6_seed4"]


def feed_seed(name):
    """The feed seed of a repeat of the base rung ("r6_seed" is seed 2), else None."""
    if not name.startswith("r6_seed"):
        return None
    return int(name[len("r6_seed"):] or 2)


def options(name):
    if feed_seed(name):
        name = "r6"
    o = dict(DEFAULTS)
    o.update(next(r[2] for r in RUNGS if r[0] == name))
    return o


def load():
    if os.path.exists(results_path):
        with open(results_path) as f:
            return json.load(f)
    return {}


def save(results):
    # merge what is on disk into the results in place (another run.py, --only refs or demo, may
    # have saved meanwhile): entries the caller still holds must stay the ones saved
    on_disk = load()
    for name, entry in on_disk.items():
        mine = results.setdefault(name, entry)
        if mine is entry or not isinstance(entry, dict) or not isinstance(mine, dict):
            continue
        for key, value in entry.items():
            if key == "refs" and isinstance(value, dict):
                refs = mine.setdefault("refs", {})
                for problem, result in value.items():
                    refs.setdefault(problem, result)
            else:
                mine.setdefault(key, value)
    tmp = results_path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)
    os.replace(tmp, results_path)


def run_child(cmd, env=None, allow_unstable=False):
    """Runs cmd, returns (stdout, user+system CPU seconds, peak RSS in MB, wall seconds); with
    allow_unstable, a run that stops as unstable (exit 6) returns too, its output ending in the
    diagnosis."""
    start = time.time()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         env=env, cwd=root)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0 and not (allow_unstable and p.returncode == 6):
        sys.exit("failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), out[-3000:]))
    return out, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0, time.time() - start


def parse_results(text):
    rows = []
    for line in text.splitlines():
        if line.startswith("result "):
            rows.append(dict(kv.split("=", 1) for kv in line.split()[1:]))
    return rows


def rung_args(o):
    args = []
    if o["precision"] == "single":
        args.append("--single")
    if o["mdf"] != 0:
        args += ["--mdf", str(o["mdf"])]
    if not o["lubrication"]:
        args.append("--no-lubrication")
    args += ["--dt-fraction", str(o["dt"])]
    return args


def refs(results, only=None):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    for name, label, _ in RUNGS:
        if only is not None and name not in only:
            continue
        o = options(name)
        entry = results.setdefault(name, {})
        entry["label"] = label
        if o["coupling"] == "unresolved":
            problems = [("closure", ["closure"])]
        else:
            cpd = str(o["cpd"])
            problems = [("array", ["array", cpd] + rung_args(o)),
                        ("settle", ["settle", cpd] + rung_args(o)),
                        ("collision", ["collision", str(o["dt"])])]
            if o["cpd"] <= APPROACH_MAX_CPD:
                problems.append(("approach", ["approach", cpd] + rung_args(o)))
        for key, args in problems:
            if key in entry.get("refs", {}):
                continue
            print("%-10s %-9s ..." % (name, key), flush=True)
            out, cpu, rss, wall = run_child([rungs_bin] + args, env)
            entry.setdefault("refs", {})[key] = dict(rows=parse_results(out), cpu_s=cpu,
                                                     rss_MB=rss, wall_s=wall,
                                                     command="rungs " + " ".join(args))
            save(results)


def demo_sets(name, o):
    sets = ["run.end_time=\"5 ms\"", "output.vtk_interval=\"0 s\"", "dem.dt=\"%.6g ns\"" % (
        o["dt"] * RAYLEIGH_DEMO * 1e9)]
    if o["coupling"] == "unresolved":
        # point particles want cells at least as large as a particle: 2.5 um (2 cells per
        # diameter, pores of 4 cells) and tau = 1, which keeps the weak-compressibility density
        # variation near 1%
        sets += ["coupling.method=\"unresolved\"", "domain.dx=\"2.5 um\"", "lbm.tau=1.0"]
    else:
        sets.append("domain.dx=\"%.16g um\"" % (5.0 / o["cpd"]))
        if o["precision"] == "single":
            sets.append("lbm.precision=\"single\"")
        if o["mdf"] != 0:
            sets.append("coupling.forcing_iterations=%d" % o["mdf"])
        if not o["lubrication"]:
            sets.append("coupling.lubrication=false")
    if feed_seed(name):
        sets.append("feed.seed=%d" % feed_seed(name))
    return sets


# the finest rungs on the demo over a short window only (a whole run would take 1 and 4 h here):
# their cost per step and memory, measured, against what the cost model says for that window
DEMO_SHORT = {"r12": "0.3 ms", "r16": "0.1 ms"}


def forcing_sweeps(out, o):
    """The forcing's cost in multi-direct sweeps (one interpolation and one spreading each): the
    fixed count, or for the solved forcing its set-up (two interpolations and a spreading) plus
    the mean iterations the run reports."""
    if o.get("mdf"):
        return o["mdf"]
    m = re.search(r"immersed-boundary forcing: ([0-9.]+) iterations per step", out)
    return 1.5 + float(m.group(1)) if m else None


def demo_short(results, only=None):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    for name, end in DEMO_SHORT.items():
        if only is not None and name not in only:
            continue
        entry = results.setdefault(name, {})
        if "demo_short" in entry:
            continue
        o = options(name)
        outdir = os.path.join(here, "out-" + name)
        sets = [s for s in demo_sets(name, o) if not s.startswith("run.end_time")]
        sets += ["run.end_time=\"%s\"" % end, "output.directory=\"%s\"" % outdir]
        cmd = [cloglb, "run", "cases/connected-demo.toml", "--threads", "1"]
        for s in sets:
            cmd += ["--set", s]
        print("demo %-10s (%s) ..." % (name, end), flush=True)
        out, cpu, rss, wall = run_child(cmd, env)
        with open(os.path.join(outdir, "diagnostics.csv")) as f:
            rows = list(csv.DictReader(f))
        particles = [float(r["particles"]) for r in rows]
        entry["demo_short"] = dict(cpu_s=cpu, rss_MB=rss, wall_s=wall, steps=int(rows[-1]["step"]),
                                   simulated_s=float(rows[-1]["time_s"]),
                                   mean_particles=sum(particles) / len(particles), sets=sets,
                                   forcing_sweeps=forcing_sweeps(out, o))
        save(results)


def demo(results, only=None):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    for name in DEMO_RUNGS:
        if only is not None and name not in only:
            continue
        entry = results.setdefault(name, {})
        if "demo" in entry:
            continue
        if feed_seed(name):
            entry["label"] = "6 cells/D, feed seed %d" % feed_seed(name)
        o = options(name)
        outdir = os.path.join(here, "out-" + name)
        sets = demo_sets(name, o) + ["output.directory=\"%s\"" % outdir]
        cmd = [cloglb, "run", "cases/connected-demo.toml", "--threads", "1"]
        for s in sets:
            cmd += ["--set", s]
        check = subprocess.run([cloglb, "check", "cases/connected-demo.toml"] +
                               sum([["--set", s] for s in sets], []),
                               capture_output=True, text=True, cwd=root).stdout
        print("demo %-10s ..." % name, flush=True)
        out, cpu, rss, wall = run_child(cmd, env, allow_unstable=True)
        if "the run went unstable" in out:
            # a rung that cannot run the demo: keep where and when, and go on
            message = out[out.index("the run went unstable"):].strip()
            step = re.search(r"at step ([0-9]+)", message)
            entry["demo"] = dict(unstable=message, cpu_s=cpu, rss_MB=rss, wall_s=wall,
                                 failed_step=int(step.group(1)) if step else None,
                                 check=check, sets=sets)
            save(results)
            continue
        with open(os.path.join(outdir, "diagnostics.csv")) as f:
            rows = list(csv.DictReader(f))
        last = rows[-1]
        deposits = sum(int(last[k]) for k in ("deposits_upstream", "deposits_inner",
                                               "deposits_downstream"))
        particles = [float(r["particles"]) for r in rows]
        mean_particles = sum(particles) / len(particles)
        entry["demo"] = dict(
            cpu_s=cpu, rss_MB=rss, wall_s=wall, steps=int(last["step"]),
            simulated_s=float(last["time_s"]), mean_particles=mean_particles,
            deposits=deposits, pressure_drop_Pa=float(last["pressure_drop_window_Pa"]),
            collision_assisted=int(last["events_collision_assisted"]),
            wall_primary=int(last["events_wall_primary"]),
            inserted=int(last["particles_inserted"]),
            core_s_per_ms_per_particle=cpu / (float(last["time_s"]) * 1e3) / mean_particles,
            check=check, sets=sets, forcing_sweeps=forcing_sweeps(out, o))
        save(results)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", choices=["refs", "demo", "report"])
    ap.add_argument("--rungs", help="comma-separated rungs to run (default: all)")
    ap.add_argument("--results", help="the results file (default: results.json beside this "
                    "script); parts run side by side on the cores each take their own")
    ap.add_argument("--merge", nargs="*", default=[],
                    help="results files whose entries are merged into the results first")
    a = ap.parse_args()
    if a.results:
        results_path = os.path.abspath(a.results)
    results = load()
    for other in a.merge:
        with open(other) as f:
            for name, entry in json.load(f).items():
                if isinstance(entry, dict):
                    results.setdefault(name, {}).update(entry)
    only = set(a.rungs.split(",")) if a.rungs else None
    results["_machine"] = "%s, %s, %d cores" % (platform.node(), platform.processor() or
                                                platform.machine(), os.cpu_count())
    if a.only in (None, "refs"):
        refs(results, only)
    if a.only in (None, "demo"):
        demo(results, only)
        demo_short(results, only)
    save(results)
    if a.only in (None, "report"):
        import report
        report.write(results, here)
