"""Writes report.md and pareto.png of the speed/accuracy study from results.json (run.py).

Also fits the cost model that `cloglb check` prints (src/sim/cost_model.cpp) and writes its
constants to src/sim/cost_model_constants.hpp (tests/sim/check_cost_constants.py fails when the
compiled-in constants and this fit disagree): CPU seconds per
fluid step = a * cells + N * (b * markers * forcing iterations + c * DEM sub-steps) for the
resolved rungs and a * cells + N * (d * map entries + c * sub-steps) for the unresolved one,
N the mean number of particles: c from the DEM benchmark, a, b and d by least squares over the
measured demo runs in double precision.
"""
import datetime
import os
import re
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
FINEST_DEMO = "r8"
CLOGLB = os.path.join(root, "build", "release", "cloglb")  # the binary `check` runs


def dem_seconds_per_particle_step():
    """The DEM's cost per particle and step with all five pair terms, from the DEM benchmark's
    report (validation/bench_terms/report.md, its "all five" row, this build)."""
    text = open(os.path.join(root, "validation", "bench_terms", "report.md")).read()
    m = re.search(r"^\| all five \| [^|]+ \| ([0-9.]+) \|", text, re.M)
    return float(m.group(1)) * 1e-9


def base_particles(results):
    """The mean number of particles in the device over the base rung's demo run."""
    return float(results["r6"]["demo"]["mean_particles"])
ORDER = ["unresolved", "r4", "r6", "r6_seed", "r6_seed3", "r6_seed4", "r8", "r12", "r16",
         "r6_nolub", "r6_dt5", "r6_dt30", "r6_single", "r6_mdf2"]


def rows_of(entry, key, test):
    refs = entry.get("refs", {}).get(key)
    if not refs:
        return []
    return [r for r in refs["rows"] if r["test"] == test]


def errors(entry):
    """Signed errors: array (c = 0.125, 0.343), settle, approach worst, collision."""
    out = {}
    key = "closure" if "closure" in entry.get("refs", {}) else None
    arr = rows_of(entry, key or "array", "array")
    if arr:
        out["array"] = [float(r["error"]) for r in arr]
    st = rows_of(entry, key or "settle", "settle")
    if st:
        out["settle"] = float(st[0]["error"])
    ap = rows_of(entry, key or "approach", "approach_worst")
    if ap:
        out["approach"] = float(ap[0]["error"])
    co = rows_of(entry, "collision", "collision")
    if co:
        out["collision"] = (float(co[0]["duration_error"]), float(co[0]["restitution_error"]))
    return out


def check_numbers(sets, case="cases/connected-demo.toml"):
    """Cells, steps per ms, DEM sub-steps, markers per particle, the particles in the domain on
    average and the simulated time, from `cloglb check`."""
    cmd = [CLOGLB, "check", case]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=root).stdout
    cells = float(re.search(r"= ([0-9.e+]+) cells", out).group(1))
    dt = float(re.search(r"^\s+dt\s+([0-9.e+-]+) s", out, re.M).group(1))
    sub = re.search(r"DEM substeps\s+([0-9]+)", out)
    markers = re.search(r"([0-9]+) markers x", out)
    # the unresolved map's entries per particle: satellite-point weights (divided) or smoothing
    # cells, as `check` states them (older runs: "smoothing stencil of N cells")
    stencil = (re.search(r"([0-9]+) (?:satellite-point weights|smoothing cells) per particle", out)
               or re.search(r"smoothing stencil of ([0-9]+) cells", out))
    mean = re.search(r"in the domain ([0-9.e+]+) on average", out)
    simulated = re.search(r"^\s+steps\s+[0-9]+ \(([0-9.e+-]+) s simulated\)", out, re.M)
    return dict(cells=cells, steps_per_ms=1e-3 / dt, substeps=int(sub.group(1)) if sub else 1,
                markers=int(markers.group(1)) if markers else 0,
                stencil=int(stencil.group(1)) if stencil else 0,
                mean_particles=float(mean.group(1)) if mean else None,
                simulated_s=float(simulated.group(1)) if simulated else None)


# The retraction the runs before the solved forcing used (3 multi-direct sweeps): their marker
# counts, which the fit of their timings needs, follow from it.
LEGACY_RETRACTION = [(6, 0.536), (8, 0.479), (12, 0.435), (16, 0.405)]


def legacy_sets(d):
    """Settings that reproduce the markers of a run made before the solved forcing (no
    forcing_sweeps recorded): 3 sweeps, unless the rung set them, and the old retraction."""
    if "forcing_sweeps" in d:
        return []
    dx = float(re.search(r'domain.dx="([0-9.e+-]+) um"',
                         " ".join(s for s in d["sets"] if s.startswith("domain.dx"))).group(1))
    cpd = 5.0 / dx
    x = [1 / D ** 2 for D, _ in LEGACY_RETRACTION]
    y = [r for _, r in LEGACY_RETRACTION]
    k = 0
    while k < 2 and 1 / cpd ** 2 < x[k + 1]:
        k += 1
    r = y[k] + (1 / cpd ** 2 - x[k]) / (x[k + 1] - x[k]) * (y[k + 1] - y[k])
    sets = ["coupling.retraction=%.6f" % r]
    if not any(s.startswith("coupling.forcing_iterations") for s in d["sets"]):
        sets.append("coupling.forcing_iterations=3")
    return sets


def before_and_now(results, outdir):
    """The demo rungs against the same rungs run with 3 fixed forcing sweeps as the default
    (results_sweeps.json, the results before the solved forcing became the default)."""
    path = os.path.join(outdir, "results_sweeps.json")
    if not os.path.exists(path):
        return []
    import json
    before = json.load(open(path))
    md = ["\n## Against the former default forcing (3 sweeps)\n",
          "The same demo rungs when the default forcing was 3 fixed multi-direct sweeps with the "
          "sharp lubrication switch (`results_sweeps.json`, from the same script) and now, with "
          "the forcing solved and its switches per mode: deposits, collision-assisted "
          "transitions, sphere-wall primary transitions, pressure drop (mean of the last ms), "
          "cost. Rungs whose settings did not change (the unresolved one, 2 sweeps) are not "
          "repeated.\n",
          "| rung | deposits | collision-assisted | wall primary | pressure drop (Pa) | cost "
          "(core-s per ms per particle) | forcing iterations per step |",
          "|---|---|---|---|---|---|---|"]
    for name in ORDER:
        b = before.get(name, {}).get("demo")
        d = results.get(name, {}).get("demo")
        if not b or not d or name in ("unresolved", "r6_mdf2"):
            continue
        if "unstable" in b or "unstable" in d:
            md.append("| %s | %s | | | | | |" % (
                results[name].get("label", name),
                "unstable before" if "unstable" in b else "unstable now"))
            continue
        md.append("| %s | %d -> %d | %d -> %d | %d -> %d | %.0f -> %.0f (%+.0f%%) | %.3g -> %.3g "
                  "(x%.2f) | 3 -> %s |" % (
                      results[name].get("label", name), b["deposits"], d["deposits"],
                      b["collision_assisted"], d["collision_assisted"], b["wall_primary"],
                      d["wall_primary"], b["pressure_drop_Pa"], d["pressure_drop_Pa"],
                      100 * (d["pressure_drop_Pa"] / b["pressure_drop_Pa"] - 1),
                      b["core_s_per_ms_per_particle"], d["core_s_per_ms_per_particle"],
                      d["core_s_per_ms_per_particle"] / b["core_s_per_ms_per_particle"],
                      "%.1f" % (d["forcing_sweeps"] - 1.5) if d.get("forcing_sweeps") else "?"))
    return md


def reading_numbers(results, table, fit):
    """The numbers reading.md quotes, from the results (so a rerun rewrites them)."""
    err = {name: e for name, _, e, _, _, _ in table}
    demo = {name: d for name, _, _, d, _, _ in table}
    cost = {name: c for name, _, _, _, c, _ in table}

    def pct(x):
        return "-" if x is None else "%+.1f%%" % (100 * x)

    def arrays(name):
        a = err.get(name, {}).get("array")
        return "%s / %s" % (pct(a[0]), pct(a[1])) if a else "-"

    def demo_line(name):
        d = demo.get(name) or {}
        if "unstable" in d:
            return "went unstable (%s)" % d["unstable"].splitlines()[0].split(". ")[0]
        if "deposits" not in d:
            return "not run"
        return "%d deposits, %.0f Pa, %.3g core-s per ms per particle" % (
            d["deposits"], d["pressure_drop_Pa"], d["core_s_per_ms_per_particle"])

    up = [max(abs(x) for x in err[n]["array"]) for n in ("r8", "r12", "r16")
          if "array" in err.get(n, {})]
    seeds = [demo[n] for n in ("r6", "r6_seed", "r6_seed3", "r6_seed4")
             if demo.get(n) and "deposits" in demo[n]]
    col = [max(abs(x) for x in err[n]["collision"]) for n in ("r6", "r6_dt5", "r6_dt30")
           if "collision" in err.get(n, {})]
    r6a, r6s = err.get("r6", {}), err.get("r6_single", {})
    diffs = [abs(x - y) for k in ("array",) if k in r6a and k in r6s for x, y in zip(r6a[k], r6s[k])]
    diffs += [abs(r6a[k] - r6s[k]) for k in ("settle", "approach") if k in r6a and k in r6s]
    d6, ds = demo.get("r6") or {}, demo.get("r6_single") or {}
    dm = demo.get("r6_mdf2") or {}
    un = demo.get("unresolved") or {}
    r8 = demo.get("r8") or {}
    model = [p / y - 1 for _, y, p in fit["runs"]]
    out = dict(
        arr4=arrays("r4"), arr6=arrays("r6"),
        arr8up="%.2f%%" % (100 * max(up)) if up else "-",
        settle_by_rung=", ".join(pct(err.get(n, {}).get("settle")) for n in
                                 ("r4", "r6", "r8", "r12", "r16")),
        cost_by_rung=", ".join("%.3g" % cost[n] if cost.get(n) else "-" for n in ("r4", "r6", "r8")),
        cost_model_12_16=", ".join("%.3g" % cost[n] if cost.get(n) else "-" for n in ("r12", "r16")),
        approach_by_rung=", ".join(pct(err.get(n, {}).get("approach")) for n in
                                   ("r4", "r6", "r8", "r12", "r16")),
        nolub_approach=pct(err.get("r6_nolub", {}).get("approach")),
        nolub_demo=demo_line("r6_nolub"),
        collision_worst="%.2f%%" % (100 * max(col)) if col else "-",
        dt_demo="5%%: %s; 10%% (the base): %s; 30%%: %s" % (
            demo_line("r6_dt5"), demo_line("r6"), demo_line("r6_dt30")),
        single_refs="%.1e" % max(diffs) if diffs else "-",
        single_memory="%.0f -> %.0f" % (d6.get("rss_MB", 0), ds.get("rss_MB", 0)) if ds else "-",
        single_cost=pct(ds["core_s_per_ms_per_particle"] / d6["core_s_per_ms_per_particle"] - 1)
        if ds.get("core_s_per_ms_per_particle") and d6.get("core_s_per_ms_per_particle") else "-",
        mdf2=("cost %s of the base rung's on the demo; arrays %s against %s, approach %s against %s"
              % (pct(dm["core_s_per_ms_per_particle"] / d6["core_s_per_ms_per_particle"] - 1),
                 arrays("r6_mdf2"), arrays("r6"), pct(err.get("r6_mdf2", {}).get("approach")),
                 pct(err.get("r6", {}).get("approach"))))
        if dm.get("core_s_per_ms_per_particle") and d6.get("core_s_per_ms_per_particle") else "-",
        seed_deposits=", ".join("%d" % d["deposits"] for d in seeds) if seeds else "-",
        seed_pressure="%.0f-%.0f" % (min(d["pressure_drop_Pa"] for d in seeds),
                                     max(d["pressure_drop_Pa"] for d in seeds)) if seeds else "-",
        r8_demo=demo_line("r8"),
        unresolved_ratio="%.0fx" % (cost["r6"] / cost["unresolved"])
        if cost.get("r6") and cost.get("unresolved") else "-",
        unresolved_arrays=arrays("unresolved"),
        unresolved_settle=pct(err.get("unresolved", {}).get("settle")),
        unresolved_approach=pct(err.get("unresolved", {}).get("approach")),
        unresolved_pressure="%.0f Pa against %.0f Pa at 8 cells per diameter" % (
            un["pressure_drop_Pa"], r8["pressure_drop_Pa"])
        if "pressure_drop_Pa" in un and "pressure_drop_Pa" in r8 else "-",
        model_spread="%+.0f%% to %+.0f%%" % (100 * min(model), 100 * max(model)) if model else "-")
    return out


def fit_cost(results):
    """Least squares of the per-step CPU time over the measured demo runs."""
    rows, rhs, names = [], [], []
    for name in ORDER:
        # the whole runs, and the finest rungs' short windows (almost no particles yet: they
        # pin the per-cell cost at the fine grids, where longer runs of fluid cells between the
        # pillars make a cell cheaper than at 4-8 cells per diameter)
        for key in ("demo", "demo_short"):
            d = results.get(name, {}).get(key)
            if not d or "unstable" in d or "single" in name or name == "unresolved":
                continue
            n = check_numbers(d["sets"] + legacy_sets(d))
            mdf = d.get("forcing_sweeps") or (2 if "mdf2" in name else 3)
            N = d["mean_particles"]
            rows.append([n["cells"], N * n["markers"] * mdf, N * n["substeps"]])
            rhs.append(d["cpu_s"] / d["steps"])
            names.append(name if key == "demo" else "%s, first %.2g ms (%.1f particles, %.0f MB)" % (
                name, d["simulated_s"] * 1e3, N, d["rss_MB"]))
    A, y = np.array(rows), np.array(rhs)
    # c, the DEM's cost per particle and sub-step, from the DEM benchmark (validation/
    # bench_terms: all five pair terms, one thread), not fitted: the sub-steps are a small share
    # of these runs and the timing spread would leave c undetermined (a fit made it negative)
    c = dem_seconds_per_particle_step()
    ab, *_ = np.linalg.lstsq(A[:, :2], y - c * A[:, 2], rcond=None)
    coef = np.array([ab[0], ab[1], c])
    pred = A @ coef
    fit = dict(a=coef[0], b=coef[1], c=coef[2], runs=list(zip(names, y, pred)),
               particles=base_particles(results))
    if solved_iterations(results) is not None:
        fit["solved_iterations"] = solved_iterations(results)
        fit["base_sweeps"] = 1.5 + fit["solved_iterations"]
    d = results.get("unresolved", {}).get("demo")
    if d:
        n = check_numbers(d["sets"])
        N = d["mean_particles"]
        per_step = d["cpu_s"] / d["steps"]
        fit["d"] = max(0.0, (per_step - coef[0] * n["cells"] - coef[2] * N * n["substeps"]) /
                       (N * n["stencil"]))
        fit["unresolved"] = (per_step, n)
    return fit


def solved_iterations(results):
    """The solved forcing's mean iterations per step on the base rung's demo (the default forcing),
    or None when the base rung ran with fixed sweeps."""
    d = results.get("r6", {}).get("demo", {})
    sweeps = d.get("forcing_sweeps")
    fixed = any(s.startswith("coupling.forcing_iterations") for s in d.get("sets", []))
    return None if sweeps is None or fixed else sweeps - 1.5


def estimated_demo_cost(fit, cpd):
    """Core-seconds per simulated ms per particle at cpd cells/D, for the base rung's mean number of
    particles, with the default forcing (its sweeps from the base rung's demo)."""
    n = check_numbers(["domain.dx=\"%.16g um\"" % (5.0 / cpd), "dem.dt=\"23.46 ns\""])
    N = fit["particles"]
    sweeps = fit.get("base_sweeps", 3)
    per_step = fit["a"] * n["cells"] + N * (fit["b"] * n["markers"] * sweeps + fit["c"] * n["substeps"])
    return per_step * n["steps_per_ms"] / N, n


FULL_CASE = "cases/connected.toml"


def full_case_estimate(fit):
    """The study's full case at its own resolution by this fit: core-seconds per simulated ms for
    the grid, per particle, and in all for the particles `check` counts in the device on average
    (each fed particle about one transit), with the default forcing's sweeps of the base rung."""
    n = check_numbers([], FULL_CASE)
    N = n["mean_particles"] or 0.0
    sweeps = fit.get("base_sweeps", 3)
    fluid = fit["a"] * n["cells"] * n["steps_per_ms"]
    particle = (fit["b"] * n["markers"] * sweeps + fit["c"] * n["substeps"]) * n["steps_per_ms"]
    return dict(n=n, particles=N, sweeps=sweeps, fluid=fluid, particle=particle,
                total=fluid + N * particle)


RUNGS = [(4, "r4"), (6, "r6"), (8, "r8"), (12, "r12"), (16, "r16")]


def drag_errors(results):
    """The resolved drag's errors on the simple cubic arrays (c = 0.125, 0.343), by rung."""
    out = []
    for cpd, name in RUNGS:
        arr = errors(results.get(name, {})).get("array")
        if arr:
            out.append((cpd, arr[0], arr[1]))
    return out


def constants_header(fit, drags):
    """The C++ header with the cost model's constants, as cloglb compiles them in."""
    lines = [
        "#pragma once",
        "// Written by validation/speed_accuracy/report.py from results.json: do not edit by hand",
        "// (tests/sim/check_cost_constants.py recomputes them and fails when they disagree).",
        "// CPU seconds on one core of the project's 2-core machine: per cell update, per marker and",
        "// forcing iteration (a proxy for all the per-particle work of a resolved step), per particle",
        "// and DEM sub-step (the DEM benchmark), per particle and entry of its unresolved map.",
        "namespace cloglb::sim {",
        "",
        "constexpr double kPerCell = %.3e, kPerMarkerIteration = %.3e," % (fit["a"], fit["b"]),
        "                 kPerSubstep = %.3e, kPerMapEntry = %.3e;" % (fit["c"], fit.get("d", 0.0)),
        "",
        "// The solved forcing's mean conjugate-gradient iterations per fluid step on the base rung's",
        "// demo (6 cells per diameter, 5 ms); its set-up costs another 1.5 sweeps.",
        "constexpr double kSolvedForcingIterations = %.2f;" % fit.get("solved_iterations", 4.7),
        "",
        "// The resolved drag's error on simple cubic arrays against Zick & Homsy (1982) at c = 0.125",
        "// and 0.343, measured by the same study (rungs.cpp array), by cells per diameter.",
        "struct DragError {",
        "  double cells_per_diameter, dilute, dense;",
        "};",
        "constexpr DragError kDragErrors[] = {",
    ]
    lines += ["    {%g, %.4f, %.4f}," % d for d in drags]
    lines += ["};", "", "}  // namespace cloglb::sim", ""]
    return "\n".join(lines)


def pareto(points):
    """Indices of the points no other point beats in both cost and error."""
    keep = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e and (c2, e2) != (c, e)) for c2, e2 in points):
            keep.append(i)
    return sorted(keep, key=lambda i: points[i][0])


def write(results, outdir):
    fit = fit_cost(results)
    header = os.path.join(root, "src", "sim", "cost_model_constants.hpp")
    with open(header + ".tmp", "w") as f:
        f.write(constants_header(fit, drag_errors(results)))
    os.replace(header + ".tmp", header)
    finest = results.get(FINEST_DEMO, {}).get("demo")
    table = []
    for name in ORDER:
        e = results.get(name)
        if not e:
            continue
        err = errors(e)
        d = e.get("demo")
        cost, est = None, False
        if d and "unstable" in d:
            pass
        elif d:
            cost = d["core_s_per_ms_per_particle"]
        elif name in ("r12", "r16"):
            cost, _ = estimated_demo_cost(fit, int(name[1:]))
            est = True
            short = e.get("demo_short")
            if short:  # its memory is measured, over the short window
                d = dict(rss_MB=short["rss_MB"], short=True)
        table.append((name, e.get("label", name), err, d, cost, est))

    md = ["# Speed against accuracy: the fidelity ladder, measured\n"]
    md.append("Command: `/usr/bin/python3 validation/speed_accuracy/run.py` (release build; every "
              "program on one thread; CPU time of each process from `wait4`; or its parts on the "
              "two cores side by side, `--only refs --results R` and `--only demo --rungs ...`, "
              "then `--only report --merge R`), on %s; report "
              "written %s UTC. Results: `results.json` beside this file.\n" % (
                  results.get("_machine", "?"),
                  datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")))
    # the full demo's length at the finest rungs by the cost model, and the windows they ran
    def demo_core_hours(cpd):
        per_ms_per_particle, _ = estimated_demo_cost(fit, cpd)
        return per_ms_per_particle * fit["particles"] * 5 / 3600
    demo_hours = " and ".join(f"{demo_core_hours(c):.1f}" for c in (12, 16))
    short_windows = " and ".join(
        f"{1e3 * results[r]['demo_short']['simulated_s']:.2g}" for r in ("r12", "r16"))
    md.append(f"""The rungs (docs/design.md section 8): unresolved point particles with the study's Koch-Hill drag;
resolved by the immersed boundary at 4, 6, 8, 12, 16 cells per diameter; and, at the base rung
of 6 cells per diameter (the demo's), one change at a time: no lubrication correction, the DEM
step at 5% and 30% of the Rayleigh time (10% is the base), single-precision storage of the
populations, 2 fixed multi-direct-forcing sweeps (the base: the forcing solved, the default; the
runs record its mean iterations per step).

References (validation/speed_accuracy/rungs.cpp): **array** - simple cubic arrays at c = 0.125
and 0.343 against Zick & Homsy (1982, Table 2; `validation/reference/`); **settle** - the peak
settling velocity of ten Cate et al.'s (2002) case E2, Re 4.1; **approach** - a sphere moving
towards a wall against Brenner's (1961) series at h/a = 1, 0.5, 0.1, 0.05, 0.01 (the worst of
the five, with the box correction of the ctest); **collision** - a head-on Hertz impact (duration
against Hertz theory, restitution against 0.95), the DEM step's own error. The unresolved rung's
numbers are what its closure gives: Koch-Hill's F(c) for the arrays, the terminal velocity that
F(0, Re) balances with the weight (a point particle in unbounded fluid), and F = 1 at every gap
(it has no wall or lubrication term).

Cost: the fouling demo (cases/connected-demo.toml, 5 ms, the feed at 40%) run at the rung on one
thread: CPU seconds per simulated millisecond per particle (the mean number of particles in the
device over the run), and the peak resident memory. The deposits and the pressure drop (mean of
the last ms) at the end are compared with the finest rung run on the demo, 8 cells per diameter;
`r6_seed`, `r6_seed3`, `r6_seed4` repeat the base rung with feed seeds 2-4 and show how much runs
differ by the feed's randomness alone. The demo at 12 and 16 cells per diameter (about {demo_hours} h here by the cost model) ran only
over its first {short_windows} ms: their memory is measured there, their cost per ms per particle is
the cost model's (marked *est.*, for the {fit['particles']:.0f} particles of the base rung's runs), which those two
windows enter (below); their reference errors are measured.
""")
    md.append("| rung | array c=0.125 | array c=0.343 | settle E2 | approach (worst) | "
              "collision duration / restitution | cost (core-s per ms per particle) | "
              "peak memory (MB) | deposits | pressure drop (Pa) |\n"
              "|---|---|---|---|---|---|---|---|---|---|")

    def pct(x):
        return "%+.2f%%" % (100 * x) if x is not None else "-"

    for name, label, err, d, cost, est in table:
        arr = err.get("array", [None, None])
        col = err.get("collision")
        dep = dp = mem = "-"
        if d and "unstable" in d:
            dt = 1e-3 / check_numbers(d["sets"])["steps_per_ms"]
            dep = "unstable at %.2f ms" % (d["failed_step"] * dt * 1e3)
        elif d and d.get("short"):
            mem = "%.0f" % d["rss_MB"]
        elif d:
            mem = "%.0f" % d["rss_MB"]
            if finest and name != FINEST_DEMO:
                dep = "%d (%+d)" % (d["deposits"], d["deposits"] - finest["deposits"])
                dp = "%.0f (%+.0f%%)" % (d["pressure_drop_Pa"], 100 * (
                    d["pressure_drop_Pa"] / finest["pressure_drop_Pa"] - 1))
            else:
                dep, dp = "%d" % d["deposits"], "%.0f" % d["pressure_drop_Pa"]
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            label, pct(arr[0]), pct(arr[1]), pct(err.get("settle")), pct(err.get("approach")),
            "%s / %s" % (pct(col[0]), pct(col[1])) if col else "-",
            ("%.3g" % cost + (" *est.*" if est else "")) if cost else "-", mem, dep, dp))

    md.extend(before_and_now(results, outdir))

    # cost model
    md.append("\n## Cost model (what `cloglb check` prints)\n")
    md.append("CPU seconds per fluid step = a cells + N (b markers x iterations + c sub-steps): "
              "c from the DEM benchmark (validation/bench_terms, all five pair terms), a and b by "
              "least squares over the measured demo runs in double precision and the finest "
              "rungs' short windows:\n")
    md.append("- a = %.3e s per cell update (%.1f MLUPS on one core, the whole coupled step "
              "per cell)\n- b = %.3e s per marker and forcing iteration\n- c = %.3e s per "
              "particle and DEM sub-step (the DEM benchmark)" % (fit["a"], 1e-6 / fit["a"], fit["b"], fit["c"]))
    if "d" in fit:
        md.append("- d = %.3e s per particle and entry of its map (unresolved, from its one "
                  "run)" % fit["d"])
    md.append("\n| run | measured s per step | model | error |\n|---|---|---|---|")
    for name, y, p in fit["runs"]:
        md.append("| %s | %.4g | %.4g | %+.1f%% |" % (name, y, p, 100 * (p / y - 1)))
    full = full_case_estimate(fit)
    fn = full["n"]
    md.append("\nThe study's full case, `%s`, by this fit (its grid, steps and markers as `cloglb "
              "check` counts them: %.3g cells, %.3g fluid steps per simulated ms, %d DEM sub-steps, "
              "%d markers per particle, %.3g forcing sweeps per step as on the base rung): the grid "
              "%.4g core-seconds per simulated ms, each particle %.4g, and with the %.0f particles "
              "in the device on average over its run (each fed particle about one transit) %.4g "
              "core-seconds per simulated ms%s. `cloglb check %s` prints the same model with the "
              "constants above compiled in." % (
                  FULL_CASE, fn["cells"], fn["steps_per_ms"], fn["substeps"], fn["markers"],
                  full["sweeps"], full["fluid"], full["particle"], full["particles"],
                  full["total"],
                  (", %.3g core-hours for its %.3g s" % (full["total"] * fn["simulated_s"] * 1e3
                                                         / 3600, fn["simulated_s"])
                   if fn["simulated_s"] else ""), FULL_CASE))


    # plot
    panels = [("array drag (mean |error| of c = 0.125, 0.343)",
               lambda e: np.mean(np.abs(e["array"])) if "array" in e else None),
              ("settling sphere E2 (|error|)",
               lambda e: abs(e["settle"]) if "settle" in e else None),
              ("sphere-wall approach (worst |error|)",
               lambda e: abs(e["approach"]) if "approach" in e else None)]
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.6))
    for ax, (title, f) in zip(axes, panels):
        pts, labels, ests = [], [], []
        for name, label, err, d, cost, est in table:
            v = f(err)
            if v is None or cost is None or name.startswith("r6_seed"):
                continue
            pts.append((cost, max(v, 1e-5)))
            labels.append(name)
            ests.append(est)
        for (c, e), lab, est in zip(pts, labels, ests):
            ax.plot(c, e, "o", mfc="none" if est else "C0", mec="C0")
            ax.annotate(lab, (c, e), fontsize=7, xytext=(3, 3), textcoords="offset points")
        front = pareto(pts)
        ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "r-", lw=1,
                label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("core-s per simulated ms per particle (demo)")
        ax.set_ylabel("relative error")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7)
    ax = axes[3]
    if finest:
        pts, labels = [], []
        for name, label, err, d, cost, est in table:
            if d and "unstable" not in d and not d.get("short") and name != FINEST_DEMO:
                dev = abs(d["pressure_drop_Pa"] / finest["pressure_drop_Pa"] - 1)
                pts.append((cost, max(dev, 1e-3)))
                labels.append(name)
        for (c, e), lab in zip(pts, labels):
            ax.plot(c, e, "s", color="C1")
            ax.annotate(lab, (c, e), fontsize=7, xytext=(3, 3), textcoords="offset points")
        front = pareto(pts)
        ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "r-", lw=1,
                label="Pareto front")
        # what another feed seed alone changes: the base rung's runs against each other
        seeds = [results[k]["demo"]["pressure_drop_Pa"] for k in ORDER
                 if k.startswith("r6_seed") or k == "r6"
                 if "demo" in results.get(k, {}) and "pressure_drop_Pa" in results[k]["demo"]]
        if len(seeds) > 1:
            spread = (max(seeds) - min(seeds)) / finest["pressure_drop_Pa"]
            ax.axhline(spread, color="k", ls="--", lw=0.8,
                       label="spread of the base rung over feed seeds")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("core-s per simulated ms per particle (demo)")
        ax.set_ylabel("|pressure drop / finest - 1| at 5 ms")
        ax.set_title("fouling demo against 8 cells/D", fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "pareto.png"), dpi=110)
    md.append("\n![cost against error, Pareto fronts](pareto.png)\n")
    md.append("Hollow points: costs estimated by the model (the demo was not run at that rung).\n")
    reading = os.path.join(outdir, "reading.md")
    if os.path.exists(reading):
        md.append(open(reading).read().format(**reading_numbers(results, table, fit)))
    tmp = os.path.join(outdir, "report.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(md) + "\n")
    os.replace(tmp, os.path.join(outdir, "report.md"))
    print("\n".join(md))
    return fit
