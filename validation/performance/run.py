#!/usr/bin/python3
"""Speed of the fluid sweep, the DEM and the resolved coupling: runs the three benchmarks and
writes the first three sections of validation/performance.md, from "# Performance of the fluid
sweep" up to the `terms` section (which validation/bench_terms/run.py writes). Every number in
them is parsed from the benchmarks' output, computed from it, or read from a named source file.

1. `build/release/cloglb bench lbm`: MLUPS of the D3Q19 sweep (128^3 cells, periodic cube and
   channel, double and single storage, 1, 2 and all threads) against the roofline of the
   STREAM-like triad measured in the same run.
2. `/usr/bin/python3 validation/bench_dem/run.py`: `cloglb bench dem` (10^3, 10^4, 10^5
   particles) and the same gas in LIGGGHTS.
3. `build/release/cloglb bench coupling --steps 10`: the resolved coupling's cost per particle
   per fluid step at the 100 and 1,000 spheres the benchmark fixes.

    /usr/bin/python3 validation/performance/run.py [--cloglb PATH] [--coupling-steps S]
        [--lbm-size N] [--lbm-steps S] [--dem-max N] [--only lbm,dem,coupling] [--out FILE]
    /usr/bin/python3 validation/performance/run.py --from-outputs DIR [--out FILE]

A run saves each benchmark's raw output beside this script (bench-lbm.txt, bench-dem.txt,
bench-coupling.txt), headed by `# key: value` lines: the command, its start, the machine
(validation/common/machine.py), the build and the wall time. `--from-outputs DIR` parses those
files from DIR instead of running; a raw output without that header is read too, and its machine
and date are then reported as not recorded. `--out` is the page whose three sections are
replaced (default validation/performance.md); the rest of the page is kept as it is. `--only`
runs the named benchmarks and reads the others' raw outputs saved beside this script.
"""
import argparse
import datetime
import glob
import math
import os
import re
import subprocess
import sys
import textwrap
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "common"))
import machine  # noqa: E402

# the three devices' fluid-only cases, at the study's resolution (8 cells per particle diameter,
# as cases/connected.toml), timed by bench lbm beside the cube
DEVICE_CASES = ["cases/straight-flow.toml", "cases/connected-flow.toml",
                "cases/staggered-flow.toml"]
STUDY_DX = "0.625 um"
TARGET_DEVICE = 0.85  # a device's fluid MLUPS over the periodic cube's, same threads
RAW = {"lbm": "bench-lbm.txt", "dem": "bench-dem.txt", "coupling": "bench-coupling.txt"}
FIRST_HEADING = "# Performance of the fluid sweep"
# the section after ours: bench_terms/run.py's markers, else its heading
NEXT_SECTION = ("<!-- terms:begin -->", "# Cost of each physics term")
AGAINST_MARKER = "<!-- coupling-against:begin -->"  # coupling_against.py's table
NOT_RECORDED = "not recorded in the raw output"
default_cloglb = os.path.join(root, "build", "release", "cloglb")


# ---------------------------------------------------------------- small helpers

def rel(path):
    p = os.path.abspath(path)
    return os.path.relpath(p, root) if p.startswith(root + os.sep) else p


def source_number(path, pattern):
    """A constant of the code, read from the source so that the text follows it (None if the
    pattern is no longer there)."""
    try:
        m = re.search(pattern, open(os.path.join(root, path)).read())
    except OSError:
        return None
    return m.group(1) if m else None


def n_text(n):
    k = round(math.log10(n)) if n > 0 else 0
    return f"10^{k}" if 10 ** k == n else f"{n:,}"


def span(values, fmt):
    lo, hi = fmt(min(values)), fmt(max(values))
    return lo if lo == hi else f"{lo}–{hi}"


def pct(x):
    return f"{100 * x:.0f}%"


def signed_pct(x):
    return f"{100 * x:+.0f}%"


def times(x):
    return f"{x:.2f}x"


def show(domain, size=None):
    """'channel (4 walls)' -> 'channel, 4 walls' (or 'channel 128^3, 4 walls'): no parentheses
    inside the reading's own."""
    m = re.match(r"^(.*) \((.*)\)$", domain)
    base, rest = (m.group(1), ", " + m.group(2)) if m else (domain, "")
    return base + (f" {size}^3" if size else "") + rest


def plural(n, word):
    return f"{n} {word}" + ("" if n == 1 else "s")


# a wrapped line must not start with what Markdown reads as a list item, quote or heading
MARKDOWN_START = re.compile(r"^([-+*=>#]|\d+[.)])(\s|$)")


def wrap(lines, width=100):
    """Paragraphs, bullets and the quote wrapped as the hand-written page was; tables, headings
    and blank lines as they are."""
    out = []
    for line in lines:
        if not line or line.startswith(("|", "#", "<!--")):
            out.append(line)
            continue
        lead = "> " if line.startswith("> ") else ""
        indent = "> " if lead else "  " if line.startswith("- ") else ""
        parts = textwrap.wrap(line[len(lead):], width - len(lead), break_on_hyphens=False,
                              break_long_words=False)
        for i in range(1, len(parts)):
            while MARKDOWN_START.match(parts[i]) and " " in parts[i - 1]:
                head, word = parts[i - 1].rsplit(" ", 1)
                parts[i - 1], parts[i] = head, word + " " + parts[i]
        out += [lead + parts[0]] + [indent + p for p in parts[1:]]
    return out


def listing(items):
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


# ---------------------------------------------------------------- running

def build_of(cloglb):
    """Compiler and flags of the build the binary sits in (its CMake cache)."""
    d = os.path.dirname(os.path.abspath(cloglb))
    try:
        cache = open(os.path.join(d, "CMakeCache.txt")).read()
    except OSError:
        return "no CMakeCache.txt beside the binary"

    def var(name):
        m = re.search(r"^%s:\w+=(.*)$" % re.escape(name), cache, re.M)
        return m.group(1).strip() if m else ""

    kind = var("CMAKE_BUILD_TYPE") or "no build type"
    flags = var("CMAKE_CXX_FLAGS_" + kind.upper()) if kind != "no build type" else ""
    compiler = "unknown compiler"
    for f in glob.glob(os.path.join(d, "CMakeFiles", "*", "CMakeCXXCompiler.cmake")):
        text = open(f).read()
        cid = re.search(r'CMAKE_CXX_COMPILER_ID "([^"]*)"', text)
        ver = re.search(r'CMAKE_CXX_COMPILER_VERSION "([^"]*)"', text)
        if cid and ver:
            compiler = f"{cid.group(1)} {ver.group(1)}"
    native = var("CLOGLB_NATIVE")
    arch = "-march=native" if native.upper() in ("ON", "TRUE", "1") else "no -march=native"
    return f"{compiler}, {kind} ({flags}), {arch} (CLOGLB_NATIVE={native or 'unset'})"


def l3_size():
    for d in glob.glob("/sys/devices/system/cpu/cpu0/cache/index*"):
        try:
            if open(os.path.join(d, "level")).read().strip() == "3":
                return open(os.path.join(d, "size")).read().strip()
        except OSError:
            pass
    return "not reported"


def liggghts_version():
    p = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "liggghts"], capture_output=True,
                       text=True)
    return "LIGGGHTS, Debian package liggghts " + p.stdout.strip() if p.returncode == 0 and \
        p.stdout.strip() else "LIGGGHTS (no Debian package liggghts found)"


def run_bench(cmd, raw_path, extra):
    shown = " ".join(rel(c) if os.path.isabs(c) and c != sys.executable else c for c in cmd)
    print(f"running {shown}", file=sys.stderr, flush=True)
    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=root, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit(f"failed (exit {p.returncode}): {shown}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
    meta = {"command": shown, "started": started.strftime("%Y-%m-%d %H:%M UTC"),
            "machine": machine.describe(), "wall_s": f"{wall:.0f}", **extra}
    with open(raw_path + ".tmp", "w") as f:
        f.write("".join(f"# {k}: {v}\n" for k, v in meta.items()) + p.stdout)
    os.replace(raw_path + ".tmp", raw_path)
    print(f"  {wall:.0f} s, raw output in {rel(raw_path)}", file=sys.stderr, flush=True)


def run_all(a):
    build = build_of(a.cloglb)
    wanted = a.only.split(",") if a.only else list(RAW)
    lbm = [a.cloglb, "bench", "lbm"]
    for case in DEVICE_CASES:
        lbm += ["--device", case]
    lbm += ["--device-set", f"domain.dx={STUDY_DX}"]
    if a.lbm_size:
        lbm += ["--size", str(a.lbm_size)]
    if a.lbm_steps:
        lbm += ["--steps", str(a.lbm_steps)]
    if "lbm" in wanted:
        run_bench(lbm, os.path.join(here, RAW["lbm"]), {"build": build, "l3": l3_size()})
    dem = [sys.executable, os.path.join(root, "validation", "bench_dem", "run.py")]
    if os.path.abspath(a.cloglb) != os.path.abspath(default_cloglb):
        dem += ["--cloglb", a.cloglb]
    if a.dem_max:
        dem += ["--max", str(a.dem_max)]
    if "dem" in wanted:
        run_bench(dem, os.path.join(here, RAW["dem"]),
                  {"build": build, "liggghts": liggghts_version()})
    if "coupling" in wanted:
        run_bench([a.cloglb, "bench", "coupling", "--steps", str(a.coupling_steps)],
                  os.path.join(here, RAW["coupling"]), {"build": build})


# ---------------------------------------------------------------- parsing

def read_raw(path):
    """(metadata, body): the `# key: value` lines a run put first, and the benchmark's output."""
    meta, body = {}, []
    for line in open(path).read().splitlines():
        m = re.match(r"^# (\w+): (.*)$", line)
        if m and not body:
            meta[m.group(1)] = m.group(2)
        else:
            body.append(line)
    return meta, "\n".join(body)


def need(m, what, path):
    if not m:
        sys.exit(f"{path}: no {what} found; is this the output of the benchmark it is named for?")
    return m


def parse_lbm(text, path):
    before, _, after = text.partition("machine after the sweeps")
    need(after, "machine references after the sweeps", path)
    h = need(re.search(r"arrays of (\d+) doubles, best of (\d+)", text), "machine header", path)

    def rates(part):
        return {int(m[0]): {"triad": float(m[1]), "triad_wa": float(m[2]), "copy": float(m[3]),
                            "plain_copy": bool(m[4]), "vector_ops": float(m[5]),
                            "vector_adds": float(m[6]) if m[6] else None}
                for m in re.findall(
                    r"^\s+threads\s+(\d+): triad ([0-9.]+) GB/s as STREAM.*?, ([0-9.]+) GB/s with "
                    r"its write-allocate.*?; non-temporal copy ([0-9.]+) GB/s \(16 B/element"
                    r"(, plain stores[^)]*)?\); vector arithmetic ([0-9.e+]+) ops/s"
                    r"(?: \(\d+ doubles each\), additions alone ([0-9.e+]+) ops/s)?", part, re.M)}
    s = need(re.search(r"^(D3Q\d+) (.*?), (\d+)\^3 cells, best of (\d+) x (\d+) steps", text,
                       re.M), "sweep header", path)
    rows = [{"domain": m[0], "storage": m[1], "threads": int(m[2]), "kernel": m[3],
             "mlups": float(m[4]), "min_bytes": float(m[5]), "real_bytes": float(m[6]),
             "of_min": float(m[7]) / 100, "of_real": float(m[8]) / 100}
            for m in re.findall(r"^  (\S.*?)\s+(double|single)\s+(\d+)\s+(\S+)\s+([0-9.]+)\s+"
                                r"([0-9.]+)\s+([0-9.]+)\s+(\d+)%\s+(\d+)%\s*$", text, re.M)]
    need(rows, "sweep rows", path)
    # older outputs count per 8 cells (their vectors had 8 doubles), newer per vector
    ops = re.search(r"^arithmetic: (\d+) vector operations per (?:8 cells|vector of (\d+) cells"
                    r"(?: in double, (\d+) of them additions)?)", text, re.M)
    in_cache_line = re.search(r"^in cache: .*? over (\d+)\^3 cells .*$", text, re.M)
    in_cache = ({int(t): float(v) for v, t in
                 re.findall(r"([0-9.]+) MLUPS \((\d+) threads?\)", in_cache_line.group(0))}
                if in_cache_line else {})
    in_cache_side = int(in_cache_line.group(1)) if in_cache_line else None
    dev_head = re.search(r"^device fluids \((.*)\), best of", text, re.M)
    # the AA sweep's two columns are printed since it runs the devices; older outputs lack them
    devices = [{"case": m[0], "threads": int(m[1]), "cells": int(m[2]), "fluid": int(m[3]),
                "runs": int(m[4]), "mean_run": float(m[5]), "mlups": float(m[6]),
                "of_cube": float(m[7]) / 100,
                "aa_mlups": float(m[8]) if m[8] else None,
                "aa_of_cube": float(m[9]) / 100 if m[9] else None}
               for m in re.findall(r"^  (\S+\.toml)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+"
                                   r"([0-9.]+)\s+([0-9.]+)\s+(\d+)%(?:\s+([0-9.]+)\s+(\d+)%)?\s*$",
                                   text, re.M)]
    return {"elements": int(h.group(1)), "repeats_bw": int(h.group(2)),
            "before": rates(before), "after": rates(after),
            "lattice": s.group(1), "scheme": s.group(2), "size": int(s.group(3)),
            "repeats": int(s.group(4)), "steps": int(s.group(5)), "rows": rows,
            "ops_per_vector": int(ops.group(1)) if ops else None,
            "lanes": int(ops.group(2) or 8) if ops else None,
            "adds_per_vector": int(ops.group(3)) if ops and ops.group(3) else None,
            "in_cache": in_cache, "in_cache_side": in_cache_side,
            "devices": devices, "device_setup": dev_head.group(1) if dev_head else None}


def parse_dem(text, path):
    h = need(re.search(r"^DEM gas, (.*), (\d+) steps(?:, Verlet skin ([0-9.]+) radii)?$", text,
                       re.M), "cloglb bench dem header", path)
    ours = {(int(n), model, int(t)): {"rate": float(r), "ns": float(ns), "contacts": float(c)}
            for n, model, t, r, ns, c in re.findall(
                r"^\s+(\d+)\s+(\S+)\s+(\d+)\s+([0-9.e+-]+)\s+([0-9.]+)\s+([0-9.]+)\s*$", text,
                re.M)}
    need(ours, "cloglb rows", path)
    # the Markdown tables of bench_dem/run.py, told apart by their widths: the main table (7
    # columns), the skin sweep (6; absent from older outputs) and each code's best skin (5)
    liggghts, sweep, best = {}, [], {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if not (line.startswith("|") and cells[0].isdigit()):
            continue
        if len(cells) == 7:
            liggghts[int(cells[0])] = (float(cells[4]), float(cells[5]))
        elif len(cells) == 6:
            sweep.append({"n": int(cells[0]), "skin": float(cells[1]), "ours": float(cells[2]),
                          "ours_rounds": [float(x) for x in cells[3].split()],
                          "liggghts": float(cells[4]),
                          "liggghts_rounds": [float(x) for x in cells[5].split()]})
        elif len(cells) == 5:
            lo, hi = cells[4].split("-")
            best[int(cells[0])] = {"ours_skin": float(cells[1]), "liggghts_skin": float(cells[2]),
                                   "ratio": float(cells[3]), "low": float(lo), "high": float(hi)}
    need(liggghts, "LIGGGHTS table (the Markdown table of bench_dem/run.py)", path)
    note = re.search(r"^bench dem: (.*)$", text, re.M)
    rounds = re.search(r"^skin sweep: .*?, (\d+) alternating rounds", text, re.M)
    return {"scene": h.group(1), "steps": int(h.group(2)),
            "skin": float(h.group(3)) if h.group(3) else None, "ours": ours, "liggghts": liggghts,
            "sweep": sweep, "best": best, "rounds": int(rounds.group(1)) if rounds else None,
            "note": note.group(1) if note else None}


def parse_coupling(text, path):
    # the warm-up and the iterations column are printed since the benchmark has them; older raw
    # outputs (one warm-up step, no column) still parse
    h = need(re.search(r"^Resolved coupling: (.*); (\d+) steps(?: after (\d+) warm-up steps?)?, "
                       r"(\d+) threads, best of (\d+) blocks", text, re.M), "coupling header", path)
    rows = [{"n": int(m[0]), "side": int(m[1]), "markers": int(m[2]), "fluid_s": float(m[3]),
             "coupled_s": float(m[4]), "us": float(m[5]), "share": float(m[6]) / 100,
             "iterations": float(m[7]) if m[7] else None}
            for m in re.findall(r"^\s+(\d+)\s+(\d+)\^3\s+(\d+)\s+([0-9.]+)\s+([0-9.]+)\s+"
                                r"([0-9.]+)\s+(\d+)%(?:\s+([0-9.]+))?\s*$", text, re.M)]
    need(rows, "coupling rows", path)
    foot = re.search(r"^us/particle-step: (.*)$", text, re.M)
    return {"scene": h.group(1), "steps": int(h.group(2)),
            "warmup": int(h.group(3)) if h.group(3) else 1, "threads": int(h.group(4)),
            "blocks": int(h.group(5)), "rows": rows, "definition": foot.group(1) if foot else None}


# ---------------------------------------------------------------- writing

def header(meta, detail, raw_rel, writer):
    source = f"Raw output: `{raw_rel}`; this section is written from it by `{writer}`."
    if "command" not in meta:
        return (f"Command, date, machine and build {NOT_RECORDED} ({detail}). " + source)
    started = meta.get("started", f"date {NOT_RECORDED}")
    where = meta.get("machine", f"machine {NOT_RECORDED}")
    build = meta.get("build", f"build {NOT_RECORDED}")
    wall = f", {meta['wall_s']} s wall time" if "wall_s" in meta else ""
    return (f"Command: `{meta['command']}` ({detail}); run {started} on {where}{wall}. Build: "
            f"{build}. " + source)


STATUS = [
    '> **Status of this page.** The sections "Performance of the fluid sweep", "Performance of '
    'the DEM engine" and "Cost of the resolved coupling" are written by '
    '`validation/performance/run.py` from the raw benchmark outputs it saves in '
    '`validation/performance/`; a rerun rewrites their tables and their reading together. The '
    'fluid roofline counts the traffic two ways: the {bytes} B per double-precision update that '
    'the populations need (the scheme\'s minimum) and the {real} B that the two-array sweep '
    'really moves (plus the write-allocate of every destination line). "Cost of each physics '
    'term" is written by `validation/bench_terms/run.py`.']

TARGET_SPEEDUP = 1.6      # the fluid target: MLUPS of the new kernel over today's, same run
TARGET_OF_MIN = 0.85      # ... and the share of the roofline at the scheme's minimum traffic


def fluid_section(d, meta, raw_rel, writer):
    rows = d["rows"]
    by = {(r["domain"], r["storage"], r["threads"], r["kernel"]): r for r in rows}
    domains = list(dict.fromkeys(r["domain"] for r in rows))
    threads = sorted({r["threads"] for r in rows})
    storages = list(dict.fromkeys(r["storage"] for r in rows))
    mem = {t: max(max(d[w][t]["triad_wa"], d[w][t]["copy"]) for w in ("before", "after")
                  if t in d[w]) for t in threads}
    ops = {t: max(d[w][t]["vector_ops"] for w in ("before", "after") if t in d[w])
           for t in threads}
    adds = {t: max((d[w][t]["vector_adds"] or 0) for w in ("before", "after") if t in d[w])
            for t in threads}
    dbl = next(r for r in rows if r["storage"] == "double")
    out = [FIRST_HEADING, ""]
    out += [l.format(bytes=f"{dbl['min_bytes']:.0f}", real=f"{dbl['real_bytes']:.0f}")
            for l in STATUS] + [""]
    out.append(header(meta, f"{d['size']}^3 cells, best of {d['repeats']} x {d['steps']} steps per "
                      "row", raw_rel, writer))
    lanes = source_number("kernels/stream_collide_trt.cpp", r"constexpr int kLanes = (\d+);")
    ahead = source_number("kernels/stream_collide_trt.cpp",
                          r"constexpr int kPrefetchBytes = (\d+);")
    plain = any(v["plain_copy"] for w in ("before", "after") for v in d[w].values())
    out += ["", "## Method", ""]
    out.append(f"- **Memory references**, measured before and after the sweeps over arrays of "
               f"{d['elements']:,} doubles (256 MiB each), best of {d['repeats_bw']}: the "
               "STREAM triad `a = b + s c`, counted as STREAM does (24 B per element) and with "
               "the write-allocate of its destination (32 B per element: the line of `a` is "
               "read before it is written), and a copy with non-temporal stores (16 B per "
               "element, no write-allocate" + ("; on this machine it fell back to plain stores" if
                                               plain else "") +
               "). The roofline's memory rate is the better of the triad with its write-allocate "
               "and the copy, each the higher of its two runs, so noise lowers a fraction rather "
               "than inflating it.")
    out.append(f"- **Bytes per cell update**: {dbl['min_bytes']:.0f} B in double precision (19 "
               "populations read, 19 written; single precision half) is the minimum of any "
               "two-array or in-place scheme. The sweep's stores are ordinary, so each "
               "destination line is also read first: "
               f"{dbl['real_bytes']:.0f} B really move. Flags are not read: boundary conditions "
               "are writes into ghost slots before the sweep, and fluid cells are visited as "
               "precomputed runs along x. \"of min\" and \"of real\" are the traffic at that "
               "count over the memory rate.")
    out.append("- **Arithmetic reference**: independent multiply-add and addition chains, as many "
               "as the registers hold, on the sweep's vectors (`kernels::vector_arithmetic`"
               + (f", {d['lanes']} doubles per vector here" if d["lanes"] else "")
               + "), vector operations per second per run." + (
                   f" The collision needs {d['ops_per_vector']} vector operations per vector of "
                   f"{d['lanes']} cells (counted in src/app/bench.cpp from the kernel)."
                   if d["ops_per_vector"] else ""))
    out.append(f"- **Kernels**: `reference` is the lane-by-lane TRT of kernels/stream_collide.cpp "
               "(the code before this kernel; built, like the new one, without floating-point "
               "contraction, so that the two agree bit for bit, which "
               "tests/coupling/test_sweep_kernels.cpp checks after 1000 steps for every boundary "
               f"kind); `vector` is kernels/stream_collide_trt.cpp, {lanes} cells per explicit "
               f"SIMD vector, every block prefetching its 38 streams {ahead} B ahead; "
               "`stream-only` moves the populations along the pull pattern with the same "
               "prefetch and no arithmetic; `collide-only` does all the arithmetic with each "
               "cell reading its own populations (kernels/sweep_probes.hpp). The probes run in "
               "the periodic cube." + (
                   f" **In cache**: the AA kernel alone (no boundaries) on {d['in_cache_side']}^3 "
                   "cells whose populations fit in half the last-level cache (its size from "
                   "/sys/devices/system/cpu), best of 9: the collision's rate with no memory "
                   "traffic to wait for." if d.get("in_cache_side") else ""))
    out += ["", f"## Results ({meta.get('started', 'date ' + NOT_RECORDED)})", "",
            "| domain | storage | threads | reference MLUPS | vector MLUPS | speed-up | "
            "stream-only | collide-only | vector: of real | vector: of min |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for dm in domains:
        for st in storages:
            for t in threads:
                ref, vec = by.get((dm, st, t, "reference")), by.get((dm, st, t, "vector"))
                if not ref or not vec:
                    continue
                probes = [by.get((dm, st, t, k)) for k in ("stream-only", "collide-only")]
                probe_text = " | ".join(f"{p['mlups']:.1f}" if p else "-" for p in probes)
                out.append(f"| {show(dm, d['size'])} | {st} | {t} | {ref['mlups']:.1f} | "
                           f"{vec['mlups']:.1f} | {times(vec['mlups'] / ref['mlups'])} | "
                           f"{probe_text} | ")
                out[-1] += f"{pct(vec['of_real'])} | {pct(vec['of_min'])} |"

    inplace = [(st, t) for st in storages for t in threads
               if any((dm, st, t, "aa") in by for dm in domains)]
    if inplace:
        cube = next(dm for dm in domains if (dm, inplace[0][0], inplace[0][1], "aa") in by)
        out += ["", f"### Traffic without the write-allocate ({show(cube, d['size'])})", "",
                "`aa` is the in-place AA-pattern sweep (kernels/stream_collide_trt.cpp, "
                "`stream_collide_trt_aa`: the vector kernel's collision with per-pattern load and "
                "store offsets, even and odd steps alternating); "
                "`stream-NT` is streaming alone with non-temporal stores wherever a block is one "
                "whole aligned line, `in-place` each cell's populations swapped with their "
                "opposites in place (kernels/sweep_probes.hpp). Their stores read no line, so "
                "their real traffic is the minimum.", "",
                "| storage | threads | vector MLUPS | aa MLUPS | aa / vector | aa: of min | "
                "stream-only | stream-NT | in-place | in-place: of min |",
                "|---|---|---|---|---|---|---|---|---|---|"]
        for st, t in inplace:
            v, a = by.get((cube, st, t, "vector")), by.get((cube, st, t, "aa"))
            so, nt, ip = (by.get((cube, st, t, k)) for k in ("stream-only", "stream-NT",
                                                              "in-place"))
            cell = lambda r: f"{r['mlups']:.1f}" if r else "-"  # noqa: E731
            out.append(f"| {st} | {t} | {cell(v)} | {cell(a)} | "
                       f"{times(a['mlups'] / v['mlups']) if a and v else '-'} | "
                       f"{pct(a['of_min']) if a else '-'} | {cell(so)} | {cell(nt)} | {cell(ip)} | "
                       f"{pct(ip['of_min']) if ip else '-'} |")

    def refs(part):
        return "; ".join(
            f"{t} thread{'s' if t > 1 else ''}: triad {v['triad']:.1f} GB/s (STREAM count), "
            f"{v['triad_wa']:.1f} with its write-allocate, non-temporal copy {v['copy']:.1f} GB/s, "
            f"{v['vector_ops']:.3g} vector ops/s" for t, v in sorted(part.items()))

    out += ["", f"Machine references in this run, before the sweeps: {refs(d['before'])}. After "
            f"them: {refs(d['after'])}."]
    if d["devices"]:
        out += ["", f"### The three devices, fluid only ({d['device_setup']})", "",
                "| case | threads | cells | fluid cells | runs along x | mean run | MLUPS | of the "
                "cube | aa MLUPS | aa: of the aa cube |", "|---|---|---|---|---|---|---|---|---|---|"]
        for v in d["devices"]:
            aa_cells = (f"{v['aa_mlups']:.1f} | {pct(v['aa_of_cube'])}" if v["aa_mlups"] else
                        "- | -")
            out.append(f"| {v['case']} | {v['threads']} | {v['cells']:,} | {v['fluid']:,} | "
                       f"{v['runs']:,} | {v['mean_run']:.1f} | {v['mlups']:.1f} | "
                       f"{pct(v['of_cube'])} | {aa_cells} |")
    out += ["", "## Reading the numbers", ""]
    out += fluid_reading(d, by, domains, threads, mem, ops, adds)
    return out


def speed_up_bullet(by, domains, threads, kernel, title):
    """A bullet of the kernel's MLUPS over the reference's, row by row, against the target."""
    speed = {(dm, t): by[(dm, "double", t, kernel)]["mlups"] /
             by[(dm, "double", t, "reference")]["mlups"]
             for dm in domains for t in threads
             if (dm, "double", t, kernel) in by and (dm, "double", t, "reference") in by}
    if not speed:
        return []
    g = list(speed.values())
    met = "met" if min(g) >= TARGET_SPEEDUP else (
        "not met" if max(g) < TARGET_SPEEDUP else "met by some rows")
    return [f"- **{title}: {span(g, times)}** the reference's MLUPS in the same run (" + listing(
        f"{times(x)} in the {show(dm)} on {t} thread{'s' if t > 1 else ''}"
        for (dm, t), x in speed.items()) + f"; target {times(TARGET_SPEEDUP)}: {met})."]


def fluid_reading(d, by, domains, threads, mem, ops, adds):
    out = speed_up_bullet(by, domains, threads, "vector", "Speed-up in double precision")
    # the AA sweep is what cases run by default: its speed-up is the one the target asks about
    out += speed_up_bullet(by, domains, threads, "aa", "The AA sweep (the default) in double")
    vec = [by[(dm, "double", t, "vector")] for dm in domains for t in threads
           if (dm, "double", t, "vector") in by]
    if vec:
        fr = [r["of_min"] for r in vec]
        real = [r["of_real"] for r in vec]
        met = "met" if min(fr) >= TARGET_OF_MIN else "not met"
        out.append(f"- **Roofline, double**: the vector sweep moves {span(real, pct)} of the "
                   f"memory rate at the traffic it really causes ({vec[0]['real_bytes']:.0f} B), "
                   f"{span(fr, pct)} at the scheme's minimum ({vec[0]['min_bytes']:.0f} B; target "
                   f"{pct(TARGET_OF_MIN)}: {met}). The gap between the two is the write-allocate: "
                   "only a scheme whose stores do not read their lines first (non-temporal "
                   "stores, or in-place AA/esoteric streaming, where each store hits a line the "
                   "sweep has just read) can close it.")
    cube = next((dm for dm in domains if "periodic" in dm), None)
    t1 = threads[0]
    so, co = by.get((cube, "double", t1, "stream-only")), by.get((cube, "double", t1,
                                                                  "collide-only"))
    ref, vc = by.get((cube, "double", t1, "reference")), by.get((cube, "double", t1, "vector"))
    if so and co and ref and vc:
        cap = (ops[t1] / d["ops_per_vector"] * d["lanes"] / 1e6 if d["ops_per_vector"]
               else None)
        cap_text = (f"; the arithmetic alone would allow {cap:.0f} MLUPS at the measured vector "
                    f"rate ({d['ops_per_vector']} operations per {d['lanes']} cells), so the "
                    f"collision uses {pct(co['mlups'] / cap)} of it" if cap else "")
        add_cap = (adds[t1] / d["adds_per_vector"] * d["lanes"] / 1e6
                   if d.get("adds_per_vector") and adds.get(t1) else None)
        if add_cap:
            cap_text += (f"; its {d['adds_per_vector']} additions alone, at the measured rate of "
                         f"additions, would allow {add_cap:.0f} MLUPS")
        verdict = ("memory-bound: the arithmetic costs little on top of the data movement"
                   if vc["mlups"] >= 0.8 * so["mlups"] else
                   "still limited by more than memory: the full sweep runs well below streaming "
                   "alone")
        out.append(f"- **Memory or compute, one thread** ({show(cube)}, double): streaming alone "
                   f"runs at {so['mlups']:.1f} MLUPS ({pct(so['of_real'])} of the memory rate at "
                   f"its real traffic), the collision alone at {co['mlups']:.1f}, the full vector "
                   f"sweep at {vc['mlups']:.1f} and the reference at {ref['mlups']:.1f}"
                   f"{cap_text}. The vector sweep is {verdict}. The reference was neither: its "
                   "38 streams outran the hardware prefetchers (what the software prefetch fixes) "
                   "and the compiler turned part of its lane loops into scalar code (what the "
                   "explicit vectors fix). The collision-only probe reads and writes the same "
                   "offsets in the two arrays, which can alias in the caches' address bits: it "
                   "bounds the arithmetic's cost from above.")
    if len(threads) > 1:
        t2 = threads[1]
        pairs = [(dm, by[(dm, "double", t2, "vector")]["mlups"] /
                  by[(dm, "double", t1, "vector")]["mlups"]) for dm in domains
                 if (dm, "double", t1, "vector") in by and (dm, "double", t2, "vector") in by]
        if pairs and mem.get(t1):
            out.append(f"- **{t2} threads** give the vector sweep " + listing(
                f"{times(g)} ({show(dm)})" for dm, g in pairs) +
                f" its one-thread MLUPS, against {times(mem[t2] / mem[t1])} for the memory rate.")
    sg = [(dm, t, by[(dm, "single", t, "vector")], by[(dm, "double", t, "vector")])
          for dm in domains for t in threads
          if (dm, "single", t, "vector") in by and (dm, "double", t, "vector") in by]
    if sg:
        out.append("- **Single precision** (float storage of the deviations f - w, double "
                   "arithmetic, the same vector kernel): " + listing(
                       f"{times(s['mlups'] / dd['mlups'])} the double MLUPS, {pct(s['of_real'])} "
                       f"of the memory rate at its real traffic ({show(dm)}, {t} "
                       f"thread{'s' if t > 1 else ''})" for dm, t, s, dd in sg) +
                   ". Halving the bytes does not halve the time: the double arithmetic and the "
                   "conversions now weigh as much as the traffic.")
    if d["devices"]:
        fr = [v["of_cube"] for v in d["devices"]]
        met = "met" if min(fr) >= TARGET_DEVICE else (
            "not met" if max(fr) < TARGET_DEVICE else "met by some rows")
        worst = min(d["devices"], key=lambda v: v["of_cube"])
        out.append(f"- **Devices**: their fluid runs at {span(fr, pct)} of the periodic cube's "
                   f"MLUPS (target {pct(TARGET_DEVICE)}: {met}); the lowest is {worst['case']} "
                   f"on {worst['threads']} thread{'s' if worst['threads'] > 1 else ''}, whose "
                   f"rows break into runs of {worst['mean_run']:.0f} fluid cells on average. A "
                   "device pays for its bounce-back links (a gather and a scatter per wall link, "
                   "before the sweep) and for every run's start, where the 38 streams begin "
                   "again.")
        aa_dev = [v for v in d["devices"] if v["aa_mlups"]]
        if aa_dev:
            gain = [v["aa_mlups"] / v["mlups"] for v in aa_dev]
            fa = [v["aa_of_cube"] for v in aa_dev]
            out.append(f"- **Devices with the AA sweep**: {span(gain, times)} the vector sweep's "
                       f"MLUPS, {span(fa, pct)} of the AA sweep's own cube (its links are the "
                       "pull's, applied around the odd step; its rows' tails run as partial "
                       "blocks, since in place no cell may be computed twice).")
    drift = [abs(d["before"][t]["triad"] - d["after"][t]["triad"]) /
             max(d["before"][t]["triad"], d["after"][t]["triad"])
             for t in threads if t in d["before"] and t in d["after"]]
    out.append("- **Noise**: " + (f"the triad changed by up to {pct(max(drift))} between its runs "
                                  "before and after the sweeps. " if drift else "") +
               "The machine is shared; compare rows within one run only.")
    aa = [(t, by[(dm, "double", t, "aa")], by.get((dm, "double", t, "vector")),
           by.get((dm, "double", t, "in-place")), by.get((dm, "double", t, "stream-NT")),
           by.get((dm, "double", t, "stream-only")))
          for dm in domains for t in threads if dm == cube and (dm, "double", t, "aa") in by]
    if aa and d.get("in_cache") and aa[0][0] in d["in_cache"]:
        # one thread: over memory, and the same kernel with no memory traffic to wait for
        t, r = aa[0][0], aa[0][1]
        memory = mem[t] * 1e3 / r["min_bytes"]  # GB/s over bytes per update: MLUPS
        alone = d["in_cache"][t]
        goal = TARGET_OF_MIN * memory
        out.append(f"- **The AA sweep against its bounds** ({show(cube)}, double, {t} thread): "
                   f"over memory it runs at {r['mlups']:.1f} MLUPS; its kernel alone, on "
                   f"{d['in_cache_side']}^3 cells whose populations stay in the cache, at "
                   f"{alone:.1f}: the core's own rate for this collision, with no memory traffic "
                   f"to wait for. The memory rate allows {memory:.0f} MLUPS at "
                   f"{r['min_bytes']:.0f} B, and the target's {pct(TARGET_OF_MIN)} of it is "
                   f"{goal:.0f}. " + (
                       f"The collision alone reaches {pct(alone / goal)} of that, so on this "
                       "machine the arithmetic, whose every operation the bit-identity with the "
                       "reference fixes, keeps the sweep below the target whatever the memory "
                       "does; " + (
                           f"over memory it runs as fast as in the cache ({pct(r['mlups'] / alone)}"
                           " of that rate; the machine's noise is larger than the difference): "
                           "memory is not what holds it back."
                           if r["mlups"] >= 0.9 * alone else
                           f"over memory it runs at {pct(r['mlups'] / alone)} of that rate.")
                       if alone < goal else
                       f"The collision alone runs at {times(alone / goal)} that: the arithmetic "
                       "leaves room, and the gap is in how the memory traffic overlaps it."))
    if aa:
        parts = [f"{r['mlups']:.1f} MLUPS on {t} thread{'s' if t > 1 else ''} "
                 f"({times(r['mlups'] / v['mlups'])} the vector sweep, {pct(r['of_min'])} of the "
                 "memory rate at its 304 B)".replace("304", f"{r['min_bytes']:.0f}")
                 for t, r, v, _, _, _ in aa if v]
        probes = [f"on {t} thread{'s' if t > 1 else ''} the in-place swap moves the same bytes at "
                  f"{pct(ip['of_min'])} of the memory rate, streaming with non-temporal stores at "
                  f"{pct(nt['of_min'])} ({times(nt['mlups'] / so['mlups'])} streaming with "
                  "ordinary stores)" for t, _, _, ip, nt, so in aa if ip and nt and so]
        fr = [r["of_min"] for _, r, _, _, _, _ in aa]
        out.append("- **In place, double (periodic cube)**: the AA sweep runs at " + listing(parts)
                   + "; " + listing(probes) + ". At best, stores into lines just read came to "
                   f"{pct(max(ip['of_min'] for *_, ip, _, _ in aa if ip))} of the memory rate "
                   "and non-temporal stores to "
                   f"{pct(max(nt['of_min'] for *_, nt, _ in aa if nt))} (a cell's 19 "
                   "destination streams are more than the write-combining buffers hold), which "
                   "settles the scheme: in place. "
                   "The AA sweep is bit for bit the vector sweep "
                   "(tests/coupling/test_sweep_kernels.cpp, after 1000 steps), but its collision "
                   "still keeps it from the swap's rate: " + span(fr, pct) + " of the roofline at "
                   f"the minimum traffic against the target {pct(TARGET_OF_MIN)} ("
                   + ("met" if min(fr) >= TARGET_OF_MIN else "not met") + ").")
    default = source_number("src/io/case.cpp",
                            r"\? lbm::SweepKernel::vector\s*:\s*lbm::SweepKernel::(\w+)\}")
    out.append("- **Why the AA pattern" + (" is the default" if default == "aa" else "") +
               "**: it needs one array (half the populations' memory) and moves the minimum "
               "traffic, while non-temporal stores, which would keep the two-array layout, gain "
               "little here (above). Its price is parity: the boundary links are the pull's "
               "re-addressed for each parity and applied around the odd step, the immersed "
               "boundary reads the streamed populations where the parity puts them, checkpoints "
               "hold the pull's layout (either sweep restarts from either's), and a halo exchange "
               "will send the ghost slots after the odd step. " + (
                   "Cases stream in place unless they set lbm.streaming = \"two_arrays\" (MRT "
                   "always has two arrays)." if default == "aa" else
                   "The two-array sweep is still the default."))
    return out


def dem_section(d, meta, raw_rel, writer):
    ours, lig = d["ours"], d["liggghts"]
    sweep, best = d["sweep"], d["best"]
    base, dlvo = "Hertz+history+CDT", "Hertz+history+CDT+DLVO"
    sizes = sorted(n for n in lig if (n, base, 1) in ours)
    version = meta.get("liggghts", f"LIGGGHTS (version {NOT_RECORDED})")
    out = ["# Performance of the DEM engine", ""]
    out.append(header(meta, f"runs `cloglb bench dem` and the same scene in {version}, 1 rank "
                      "and `mpirun -np 2`", raw_rel, writer))
    warm = source_number("src/app/bench.cpp", r"for \(int k = 0; k < (\d+); \+\+k\) s\.step\(\);")
    warm_l = source_number("validation/bench_dem/run.py", r"\nrun (\d+)\nrun \d+\n")
    if warm and warm == warm_l:
        warm_text = (f"{warm} steps to start colliding (in both codes: src/app/bench.cpp and the "
                     "LIGGGHTS input of validation/bench_dem/run.py), then")
    else:
        warm_text = "a warm-up that starts the collisions, then"
    c_base = [ours[(n, base, 1)]["contacts"] for n in sizes]
    c_dlvo = [ours[(n, dlvo, 1)]["contacts"] for n in sizes if (n, dlvo, 1) in ours]
    fmt3 = lambda x: f"{x:.3f}"  # noqa: E731
    out += ["", f"Scene, as the benchmark states it: {d['scene']}; Hertz + tangential history + "
            f"CDT rolling friction, optionally DLVO; {warm_text} {d['steps']} timed steps "
            f"({span(c_base, fmt3)} contacts per particle in the timed steps"
            + (f", {span(c_dlvo, fmt3)} with DLVO" if c_dlvo else "") + "). LIGGGHTS has no "
            "DLVO, so the ratio is taken without it. LIGGGHTS's particles are placed by the same "
            "rule with another random stream." + (
                f" cloglb's rows of this table run at its default Verlet skin ({d['skin']:g} "
                "radii); the LIGGGHTS 1-rank column and the ratio are the medians at each code's "
                "best skin from the sweep below, the 2-rank column one run at LIGGGHTS's best "
                "skin." if best else ""), "",
            f"Particle-steps per second ({meta.get('started', 'date ' + NOT_RECORDED)}):", "",
            "| N | cloglb, Hertz+history+CDT (1 thread) | cloglb, + DLVO (1 thread) | cloglb, + "
            "DLVO (2 threads) | LIGGGHTS 1 rank | LIGGGHTS 2 ranks | cloglb / LIGGGHTS (1 core, "
            "no DLVO) |", "|---|---|---|---|---|---|---|"]
    rate = lambda key: f"{ours[key]['rate']:.3e}" if key in ours else "–"  # noqa: E731
    ratio = {n: best[n]["ratio"] if n in best else ours[(n, base, 1)]["rate"] / lig[n][0]
             for n in sizes}
    for n in sizes:
        out.append(f"| {n} | {rate((n, base, 1))} | {rate((n, dlvo, 1))} | {rate((n, dlvo, 2))} | "
                   f"{lig[n][0]:.3e} | {lig[n][1]:.3e} | {ratio[n]:.2f} |")
    if sweep:
        out += ["", f"Verlet skin sweep, one core, Hertz + history + CDT, {d['rounds']} rounds "
                "alternating the two codes (particle-steps per second; median, then each round):",
                "", "| N | skin (radii) | cloglb median | cloglb rounds | LIGGGHTS median | "
                "LIGGGHTS rounds |", "|---|---|---|---|---|---|"]
        for r in sweep:
            out.append(f"| {r['n']} | {r['skin']:g} | {r['ours']:.3e} | "
                       + " ".join(f"{x:.3e}" for x in r["ours_rounds"]) + f" | "
                       f"{r['liggghts']:.3e} | " + " ".join(f"{x:.3e}" for x in r["liggghts_rounds"])
                       + " |")
    out += ["", "Reading the numbers:"]
    where = " at each code's best skin (medians)" if best else ""
    line = (f"- On one core{where} cloglb's DEM runs at " + listing(
        f"{ratio[n]:.2f} of LIGGGHTS's speed at {n_text(n)}" if i == 0 else
        f"{ratio[n]:.2f} at {n_text(n)}" for i, n in enumerate(sizes)) + " particles")
    if best:
        line += (" (" + listing(f"{best[n]['low']:.2f}–{best[n]['high']:.2f} over the rounds at "
                                f"{n_text(n)}" for n in sizes if n in best) + "; best skins: "
                 + listing(f"cloglb {best[n]['ours_skin']:g}, LIGGGHTS "
                           f"{best[n]['liggghts_skin']:g} radii at {n_text(n)}"
                           for n in sizes if n in best) + ")")
    line += "."
    big_sizes = [n for n in sizes if n >= 10000 and n in best]
    if big_sizes:
        every = all(best[n]["low"] >= 1.0 for n in big_sizes)
        line += (" Target (at least 1.0 at " + listing(n_text(n) for n in big_sizes) + "): "
                 + ("met in every round" if every else "not met in every round")
                 + "; the aim of 2.0: " + ("reached." if all(ratio[n] >= 2.0 for n in big_sizes)
                                          else "not reached.")
                 )
    if len(sizes) > 1 and ratio[sizes[0]] < min(ratio[n] for n in sizes[1:]):
        line += (f" It is lowest at {n_text(sizes[0])}, where its per-step fixed costs are "
                 "shared by the fewest particles.")
    out.append(line)
    at_best = {(r["n"], r["skin"]): r for r in sweep}
    if best:
        ns_ours = {n: 1e9 / at_best[(n, best[n]["ours_skin"])]["ours"] for n in sizes}
        ns_lig = {n: 1e9 / at_best[(n, best[n]["liggghts_skin"])]["liggghts"] for n in sizes}
    else:
        ns_ours = {n: ours[(n, base, 1)]["ns"] for n in sizes}
        ns_lig = {n: 1e9 / lig[n][0] for n in sizes}
    line = ("- Cost per particle-step on one thread: " + listing(
        f"{ns_ours[n]:.0f} ns at {n_text(n)}" for n in sizes) + " (LIGGGHTS: " + listing(
        f"{ns_lig[n]:.0f}" for n in sizes) + " ns).")
    if len(sizes) > 1:
        a, b = sizes[-2], sizes[-1]
        g_o, g_l = ns_ours[b] / ns_ours[a], ns_lig[b] / ns_lig[a]
        line += (f" From {n_text(a)} to {n_text(b)} cloglb's grows by {times(g_o)}, LIGGGHTS's "
                 f"by {times(g_l)}.")
    line += (" The particles are not sorted by cell in memory (the neighbour search walks them in "
             "cell order, over a sorted copy of their positions).")
    out.append(line)
    threshold = source_number("src/dem/dem_system.cpp",
                              r"parallel for schedule\(static\) if \(n > (\d+)\)")
    speed = {(n, m): ours[(n, m, 2)]["rate"] / ours[(n, m, 1)]["rate"] for n in sizes
             for m in (base, dlvo) if (n, m, 1) in ours and (n, m, 2) in ours}
    big = [n for n in sizes if threshold is None or n > int(threshold)]
    small = [n for n in sizes if threshold is not None and n <= int(threshold)]
    def gains(ns):
        parts = []
        for m, name in ((dlvo, "with DLVO"), (base, "without")):
            got = [n for n in ns if (n, m) in speed]
            if got:
                parts.append(listing(f"{times(speed[(n, m)])} ({n_text(n)})" for n in got) +
                             " " + name)
        return "; ".join(parts)

    sentences = [f"Two threads: {gains(big)}."] if gains(big) else []
    if small and gains(small):
        sentences.append(
            f"At {listing(n_text(n) for n in small)}, at or below the {int(threshold):,} "
            f"particles above which the particle loops run in parallel (`if (n > {threshold})` "
            "in src/dem/dem_system.cpp: a parallel region costs more than a smaller system "
            f"gains), two threads give {gains(small)}.")
    line = "- " + (" ".join(sentences) or "No two-thread rows.")
    line += (" How it is done: per-pair contact histories kept beside the Verlet-list pairs "
             "(carried over at rebuilds), per-particle wall histories, per-thread force buffers "
             "summed in thread order; the neighbour search visits five ranges of adjacent cells "
             "per particle (its own row and four rows of three cells) and sorts the pairs by "
             "counting; the per-particle passes (list check, drift, force sums) are vectorised "
             "over the columns.")
    if d["note"]:
        line += f" The benchmark notes: \"{d['note']}\""
    out.append(line)
    cost = [(n, ours[(n, base, 1)]["rate"] / ours[(n, dlvo, 1)]["rate"] - 1) for n in sizes
            if (n, dlvo, 1) in ours]
    if cost:
        line = ("- DLVO costs " + listing(f"{signed_pct(c)} at {n_text(n)}" for n, c in cost) +
                " on top of Hertz + history + CDT on one thread")
        line += (" (a negative cost: faster with it on, which is the machine's noise)."
                 if min(c for _, c in cost) < 0 else ".")
        out.append(line)
    out.append("- The machine is shared and noisy: compare rows within one run.")
    return out


def coupling_section(d, meta, raw_rel, writer):
    rows = d["rows"]
    out = ["# Cost of the resolved coupling", ""]
    out.append(header(meta, f"{plural(d['threads'], 'thread')}, best of {d['blocks']} blocks "
                      f"of {plural(d['steps'], 'step')}", raw_rel, writer))
    tau = source_number("src/app/bench_coupling.cpp", r"fc\.collision\.tau = ([0-9.]+);")
    tau_text = f" (tau = {float(tau):g}, src/app/bench_coupling.cpp)" if tau else ""
    definition = (f" The coupling cost per particle-step is, as the benchmark defines it: "
                  f"{d['definition']}" if d["definition"] else "")
    out += ["", f"Scene, as the benchmark states it: {d['scene']}{tau_text}. \"fluid\" is the "
            "plain fluid step of the same grid; \"coupled\" is ResolvedCoupling::step." +
            definition, "",
            "| N | grid | markers | fluid s/step | coupled s/step | coupling us per particle "
            "per step | coupling share of a step | forcing iterations per step |",
            "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        its = f"{r['iterations']:.1f}" if r["iterations"] is not None else "not printed"
        out.append(f"| {r['n']} | {r['side']}^3 | {r['markers']:,} | {r['fluid_s']:.4f} | "
                   f"{r['coupled_s']:.4f} | {r['us']:.0f} | {pct(r['share'])} | {its} |")
    out += ["", f"Timed after {plural(d['warmup'], 'warm-up step')}: spheres set moving in a fluid "
            "at rest, a start-up transient in which the forcing solve needs more iterations than "
            "in a run's steady flow (`bench coupling --warmup W` times later steps)."]
    diameter = re.search(r"(\d+) cells per diameter", d["scene"])
    fraction = re.search(r"solid fraction ([0-9.]+)", d["scene"])
    per_cell = {r["n"]: r["fluid_s"] / r["side"] ** 3 for r in rows}
    cells = {r["n"]: r["us"] * 1e-6 / per_cell[r["n"]] for r in rows}
    what = f"of {diameter.group(1)} cells per diameter " if diameter else ""
    out.append("")
    line = (f"Reading: a resolved particle {what}costs as much as " + listing(
        f"{cells[r['n']]:,.0f} fluid cells (N = {r['n']})" for r in rows) +
        " (its coupling cost per step over the plain step's time per cell: " + listing(
        f"{per_cell[r['n']]:.2e} s (N = {r['n']})" for r in rows) + f" per cell update on "
        f"{d['threads']} thread{'s' if d['threads'] > 1 else ''} here)")
    at = f"at the solid fraction {fraction.group(1)} of this benchmark " if fraction else ""
    line += (f"; {at}the coupling is " + listing(f"{pct(r['share'])} (N = {r['n']})"
                                                   for r in rows) + " of a coupled step.")
    line += (" Per marker, the whole coupling costs " + listing(
        f"{r['us'] * r['n'] / r['markers']:.2f} us (N = {r['n']}, {r['markers'] / r['n']:.0f} "
        "markers per sphere)" for r in rows) + " per step.")
    out.append(line)
    out += ["", "What was done (docs/design.md, section 5): the stencils are built once per "
            "step and reused by the forcing's iterations; the support is one compact, sorted array "
            "with interleaved components, and whole stencils are stored in row form (nine row "
            "starts and nine 1-D weights per marker); interpolation runs in parallel by markers, "
            "contracting each stencil axis by axis on vectors of a cell's three components, and "
            "spreading in parallel by cells, gathering through the stencils transposed once per "
            "step (each cell's markers in marker order: the same bits on any thread count), both "
            "equal to the listed form to round-off; the control volumes' "
            "integrals and the drag reactions' shells run per particle in parallel along each "
            "row's chord. What may remain: fewer iterations where the tolerance allows it (a "
            "preconditioner changes the forces within the tolerance, not to round-off), stencils "
            "rebuilt only when a sphere has moved (an option: it changes the weights), and the "
            "serial DEM sub-steps with their lubrication solve."]
    profile = os.path.join(here, "coupling_profile.md")
    if os.path.exists(profile):
        parts = re.findall(r"^\| ([a-z][^|]*?) \| ([0-9.]+)% \|$", open(profile).read(), re.M)
        if parts:
            out += ["", "Where the time goes, sampled by perf on one thread (" + listing(
                f"{name} {share}%" for name, share in parts[:3]) + " of the samples): "
                "validation/performance/coupling_profile.md, written by "
                "validation/performance/profile_coupling.py."]
    return out


def replace_sections(path, body):
    """Replaces the page from FIRST_HEADING up to the next section (the markers of
    coupling_against.py or bench_terms, or the latter's heading; the end of the page if none
    follows), or puts the sections first if the heading is not there."""
    text = open(path).read() if os.path.exists(path) else ""
    m = re.search(r"^" + re.escape(FIRST_HEADING) + r"[ \t]*$", text, re.M)
    if m:
        start = m.start()
        ends = [len(text)]
        for tag in (NEXT_SECTION[0], AGAINST_MARKER):
            marker = text.find(tag, start)
            if marker >= 0:
                ends.append(marker)
        heading = re.search(r"^" + re.escape(NEXT_SECTION[1]), text[start:], re.M)
        if heading:
            ends.append(start + heading.start())
        end = min(ends)
    else:
        start = end = 0
    rest = text[end:]
    new = text[:start] + body.rstrip() + "\n" + ("\n" + rest if rest else "")
    with open(path + ".tmp", "w") as f:
        f.write(new)
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cloglb", default=default_cloglb, help="the binary to measure")
    p.add_argument("--coupling-steps", type=int, default=10, help="bench coupling --steps")
    p.add_argument("--lbm-size", type=int, help="bench lbm --size (its default: 128)")
    p.add_argument("--lbm-steps", type=int, help="bench lbm --steps (its default: 10)")
    p.add_argument("--dem-max", type=int, help="bench_dem/run.py --max (its default: 100000)")
    p.add_argument("--only", help="comma-separated: run only these of lbm, dem, coupling")
    p.add_argument("--from-outputs", metavar="DIR",
                   help="parse DIR/bench-lbm.txt, bench-dem.txt, bench-coupling.txt; run nothing")
    p.add_argument("--out", default=os.path.join(root, "validation", "performance.md"),
                   help="the page to rewrite (default validation/performance.md)")
    a = p.parse_args()
    if a.only and not set(a.only.split(",")) <= set(RAW):
        p.error(f"--only {a.only}: valid names are {', '.join(RAW)}")
    a.cloglb = os.path.abspath(a.cloglb)
    raw_dir = a.from_outputs or here
    if a.from_outputs:
        missing = [n for n in RAW.values() if not os.path.exists(os.path.join(raw_dir, n))]
        if missing:
            sys.exit(f"--from-outputs {raw_dir}: missing {', '.join(missing)}")
    else:
        run_all(a)
    writer = " ".join(["/usr/bin/python3 validation/performance/run.py"] + sys.argv[1:])
    sections = []
    for name, parse, write in (("lbm", parse_lbm, fluid_section), ("dem", parse_dem, dem_section),
                               ("coupling", parse_coupling, coupling_section)):
        path = os.path.join(raw_dir, RAW[name])
        meta, text = read_raw(path)
        sections.append("\n".join(wrap(write(parse(text, path), meta, rel(path), writer))))
    body = "\n\n".join(sections) + "\n"
    replace_sections(a.out, body)
    print(body)
    print(f"wrote {rel(a.out)}", file=sys.stderr)


if __name__ == "__main__":
    main()
