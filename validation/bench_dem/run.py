#!/usr/bin/python3
"""DEM throughput: `cloglb bench dem` and the same scene in LIGGGHTS 3.8 (the reference study's DEM).

The scene: N = 10^3, 10^4, 10^5 spheres of 5 um (Table 1: E = 3.6e6 Pa, nu = 0.45, e = 0.95,
mu = mu_r = 0.5, 1000 kg/m^3) at solid fraction 0.3 in a periodic box, on a jittered lattice with
random velocities of up to 0.5 m/s per component, dt = 10 ns, Hertz + tangential history + CDT
rolling friction; 400 steps to start colliding, then 200 timed steps. LIGGGHTS has no DLVO, so
the ratio is taken without it. Prints Markdown tables (for validation/performance.md).

The ratio is taken at each code's best Verlet skin (neither is penalised for a setting the other
prefers): both run the same skins (--skins, in particle radii) in --rounds alternating rounds on
one core, and each code's best skin is the one with its highest median. The machine is shared and
noisy, so every round is printed and the ratio's range over the rounds stated with its median.

    /usr/bin/python3 validation/bench_dem/run.py [--cloglb build/release/cloglb] [--max N]
        [--rounds R] [--skins 0.1,0.2,0.3,0.5]
"""
import argparse
import math
import os
import re
import shutil
import subprocess

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
parser = argparse.ArgumentParser()
parser.add_argument("--cloglb", default=os.path.join(root, "build", "release", "cloglb"))
parser.add_argument("--max", type=int, default=100000)
parser.add_argument("--out", default=os.path.join(root, "out", "bench_dem"))
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--skins", default="0.1,0.2,0.3,0.5", help="Verlet skins in particle radii")
args = parser.parse_args()
skins = [float(x) for x in args.skins.split(",")]
os.makedirs(args.out, exist_ok=True)

bench = subprocess.run([args.cloglb, "bench", "dem", "--max", str(args.max)], check=True, capture_output=True,
                       text=True).stdout
print(bench)
ours = {}
for line in bench.splitlines():
    m = re.match(r"\s+(\d+)\s+(\S+)\s+(\d)\s+([0-9.e+]+)", line)
    if m:
        ours[(int(m[1]), m[2], int(m[3]))] = float(m[4])

r, phi = 2.5e-6, 0.3
pitch = (4 / 3 * math.pi * r ** 3 / phi) ** (1 / 3)


def liggghts_rate(n, ranks, skin=0.1):
    side = math.ceil(n ** (1 / 3))
    rng = np.random.default_rng(1)
    idx = np.array([(i, j, k) for k in range(side) for j in range(side) for i in range(side)][:n], float)
    x = pitch * (idx + 0.5) + 0.9 * (0.5 * pitch - r) / math.sqrt(3) * rng.uniform(-1, 1, (n, 3))
    v = 0.5 * rng.uniform(-1, 1, (n, 3))
    L = side * pitch
    with open(os.path.join(args.out, f"gas{n}.data"), "w") as f:
        f.write(f"LIGGGHTS data\n\n{n} atoms\n1 atom types\n\n0 {L} xlo xhi\n0 {L} ylo yhi\n0 {L} zlo zhi\n\nAtoms\n\n")
        for i in range(n):
            f.write(f"{i + 1} 1 {2 * r} 1000 {x[i, 0]} {x[i, 1]} {x[i, 2]}\n")
        f.write("\nVelocities\n\n")
        for i in range(n):
            f.write(f"{i + 1} {v[i, 0]} {v[i, 1]} {v[i, 2]} 0 0 0\n")
    script = f"""atom_style granular
atom_modify map array
boundary p p p
newton off
communicate single vel yes
units si
read_data gas{n}.data
neighbor {skin * r} bin
neigh_modify delay 0
soft_particles yes
fix m1 all property/global youngsModulus peratomtype 3.6e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.95
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
fix m5 all property/global coefficientRollingFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *
timestep 1e-8
fix integr all nve/sphere
thermo 1000
run 400
run 200
"""
    with open(os.path.join(args.out, f"gas{n}-{skin:g}.in"), "w") as f:
        f.write(script)
    cmd = ["liggghts", "-in", f"gas{n}-{skin:g}.in", "-log", f"gas{n}-{ranks}.log"]
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    subprocess.run(cmd, cwd=args.out, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    loops = re.findall(r"Loop time of ([0-9.e+-]+) on (\d+) procs for (\d+) steps", open(
        os.path.join(args.out, f"gas{n}-{ranks}.log")).read())
    t, _, steps = loops[-1]
    return n * int(steps) / float(t)


def cloglb_rate(n, skin):
    out = subprocess.run([args.cloglb, "bench", "dem", "--max", str(n), "--terms", "hertz,tangential,rolling",
                          "--skin", f"{skin:g}", "--repeat", "1"], check=True, capture_output=True,
                         text=True, env={**os.environ, "OMP_NUM_THREADS": "1"}).stdout
    return float(re.search(r"particle-steps/s ([0-9.e+]+)", out)[1])


sizes = [n for n in (1000, 10000, 100000) if n <= args.max]
# rounds alternate the two codes; within a round every skin of each, so a slow spell of the shared
# machine hits both
sweep = {(code, n, s): [] for code in ("cloglb", "liggghts") for n in sizes for s in skins}
for rnd in range(args.rounds):
    for n in sizes:
        for s in skins:
            sweep[("cloglb", n, s)].append(cloglb_rate(n, s))
            sweep[("liggghts", n, s)].append(liggghts_rate(n, 1, s))
best = {(code, n): max(skins, key=lambda s: np.median(sweep[(code, n, s)]))
        for code in ("cloglb", "liggghts") for n in sizes}
# the standard table's LIGGGHTS columns at its best skin; cloglb's rows are at its default (0.1)
rows = ["| N | cloglb, Hertz+history+CDT (1 thread) | cloglb, + DLVO (1 thread) | cloglb, + DLVO (2 threads) | "
        "LIGGGHTS 1 rank | LIGGGHTS 2 ranks | cloglb / LIGGGHTS (1 core, no DLVO) |", "|---|---|---|---|---|---|---|"]
for n in sizes:
    l1 = float(np.median(sweep[("liggghts", n, best[("liggghts", n)])]))
    l2 = liggghts_rate(n, 2, best[("liggghts", n)]) if shutil.which("mpirun") else float("nan")
    c1 = float(np.median(sweep[("cloglb", n, best[("cloglb", n)])]))
    rows.append(f"| {n} | {ours[(n, 'Hertz+history+CDT', 1)]:.3e} | {ours[(n, 'Hertz+history+CDT+DLVO', 1)]:.3e} | "
                f"{ours[(n, 'Hertz+history+CDT+DLVO', 2)]:.3e} | {l1:.3e} | {l2:.3e} | {c1 / l1:.2f} |")
print("particle-steps per second\n")
print("\n".join(rows))
print(f"\nskin sweep: one core, Hertz+history+CDT, {args.rounds} alternating rounds, particle-steps per second\n")
print("| N | skin (radii) | cloglb median | cloglb rounds | LIGGGHTS median | LIGGGHTS rounds |")
print("|---|---|---|---|---|---|")
for n in sizes:
    for s in skins:
        c, l = sweep[("cloglb", n, s)], sweep[("liggghts", n, s)]
        print(f"| {n} | {s:g} | {np.median(c):.3e} | {' '.join(f'{x:.3e}' for x in c)} | "
              f"{np.median(l):.3e} | {' '.join(f'{x:.3e}' for x in l)} |")
print("\nat each code's best skin\n")
print("| N | cloglb skin | LIGGGHTS skin | ratio of medians | ratio by round (min-max) |")
print("|---|---|---|---|---|")
for n in sizes:
    c, l = sweep[("cloglb", n, best[("cloglb", n)])], sweep[("liggghts", n, best[("liggghts", n)])]
    per = [a / b for a, b in zip(c, l)]
    print(f"| {n} | {best[('cloglb', n)]:g} | {best[('liggghts', n)]:g} | {np.median(c) / np.median(l):.2f} | "
          f"{min(per):.2f}-{max(per):.2f} |")
