#!/usr/bin/python3
"""Koch-Hill drag against resolved forces: random arrays of fixed spheres, near a wall,
near a pillar corner. Writes report.md, drag.png and drag_reynolds.png beside this script.

Runs build/release/validation/koch_hill/random_arrays (or reads rows it wrote earlier, --csv),
and takes the correlations from build/release/validation/koch_hill/correlations (the C++
functions the simulator uses, not a copy). near_wall.md and corner.md are the tables printed by
the near_wall and corner programs.

    /usr/bin/python3 validation/koch_hill/run.py [--csv rows.csv ...] [--lattice-memory old.csv]
"""
import argparse
import csv
import datetime
import io
import math
import os
import platform
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
bin_dir = os.path.join(root, "build", "release", "validation", "koch_hill")
parser = argparse.ArgumentParser()
parser.add_argument("--csv", nargs="+", help="rows written earlier by random_arrays")
parser.add_argument("--lattice-memory", help="rows of the first generator (lattice memory)")
args = parser.parse_args()

start = time.time()
if args.csv:
    texts = [open(f).read() for f in args.csv]
    wall = None
else:
    run = lambda *a: subprocess.run([os.path.join(bin_dir, "random_arrays"), *a], check=True,
                                    capture_output=True, text=True).stdout
    texts = [run("3", "--D", "8", "--phi", "0.05,0.1,0.2,0.3,0.4", "--n-side", "4", "--gap", "0.25"),
             run("2", "--D", "12", "--phi", "0.2,0.3", "--n-side", "4", "--gap", "0.375"),
             run("2", "--D", "8", "--phi", "0.1,0.3", "--re", "1,10,20", "--n-side", "4", "--gap",
                 "0.25")]
    wall = time.time() - start
rows = [r for t in texts for r in csv.DictReader(io.StringIO(t))]


def correlations(pairs):
    """(koch_hill, hill_koch_ladd, beetstra_total) at each (phi, Re), from the C++ functions."""
    out = subprocess.run([os.path.join(bin_dir, "correlations"), "-"], check=True,
                         capture_output=True, text=True,
                         input="".join(f"{p} {r}\n" for p, r in pairs)).stdout
    return [tuple(float(x) for x in line.split(",")[2:]) for line in out.splitlines()[1:]]


stokes = [r for r in rows if float(r["reynolds"]) < 0.1]
finite = [r for r in rows if float(r["reynolds"]) >= 0.1]

groups = {}
for r in stokes:
    groups.setdefault((float(r["cells_per_diameter"]), float(r["phi_target"])), []).append(r)
summary = []
for (D, phi), rs in sorted(groups.items()):
    F = [float(r["F_mean"]) for r in rs]
    mean = sum(F) / len(F)
    spread = math.sqrt(sum((f - mean) ** 2 for f in F) / (len(F) - 1)) if len(F) > 1 else 0
    shift = min(float(r["rms_shift"]) for r in rs)
    summary.append([D, phi, mean, spread, len(F), shift, rs[0]["spheres"], rs[0]["min_gap"]])
refs = correlations([(s[1], 0) for s in summary])

fig, ax = plt.subplots(figsize=(6.5, 4.5))
grid = [0.01 * k for k in range(2, 46)]
curves = correlations([(p, 0) for p in grid])
ax.plot(grid, [c[1] for c in curves], "k-", label="Hill-Koch-Ladd, full fit")
ax.plot(grid, [c[0] for c in curves], "k:", label="Koch-Hill as the study uses it (16.14)")
ax.plot(grid, [c[2] for c in curves], "k--", label="Beetstra et al. / eps (total force)")
for D, marker in ((8.0, "o"), (12.0, "s")):
    pts = [s for s in summary if s[0] == D]
    ax.errorbar([s[1] for s in pts], [s[2] for s in pts], yerr=[s[3] for s in pts], fmt=marker,
                capsize=3, label=f"cloglb resolved, {D:g} cells/D")
ax.set_yscale("log")
ax.set_xlabel("solid fraction phi")
ax.set_ylabel("F / (3 pi mu d U_s), total force per sphere")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(here, "drag.png"), dpi=120)

rep = io.StringIO()
rep.write("# Koch-Hill drag against resolved forces\n\n")
cmd = "/usr/bin/python3 validation/koch_hill/run.py " + " ".join(sys.argv[1:])
rep.write(f"Command: `{cmd}` (release build, 2 OpenMP threads), {datetime.date.today()}, "
          f"{platform.node()} (this project's 2-core machine)"
          + (f", wall time {wall:.0f} s" if wall else "") + ". ")
if args.csv:
    rep.write("The rows were written by `build/release/validation/koch_hill/random_arrays 3 --D 8 "
              "--phi 0.1,0.2,0.3,0.4 --n-side 4 --gap 0.25` (phi = 0.05: two realisations of "
              "`random_arrays 3 --D 8 --phi 0.05 --n-side 4 --gap 0.25`, stopped after the second "
              "for time: one takes about 7 minutes), `random_arrays 2 --D 12 "
              "--phi 0.2,0.3 --n-side 4 --gap 0.375` and `random_arrays 2 --D 8 --phi 0.1,0.3 "
              "--re 1,10,20 --n-side 4 --gap 0.25`; the last table's rows by the first generator "
              "(27 spheres, gap one cell, 300 sweeps: `lattice_memory.csv`).")
rep.write("\n\n## 1. Random arrays, Stokes flow\n\n"
          "64 fixed spheres per periodic box. Centres: hard-sphere Monte Carlo from a simple "
          "cubic lattice, the exclusion diameter grown to d + gap (gap 0.25 cells at 8 cells per "
          "diameter, 0.375 at 12: 3% of d at both, the least gap the immersed boundary meets), "
          "step size adapted to 40% acceptance, then 2,000 sweeps; `shift` is the root-mean-square "
          "displacement from the lattice sites over the lattice spacing (the smallest of the "
          "realisations; above 1 the lattice is forgotten). Flow driven by a body force on the "
          "whole box, Re = d U_s / nu ~ 1e-4..1e-3, immersed boundary with the calibrated "
          "retraction. F = (force per sphere) / (3 pi mu d U_s), U_s the superficial velocity: "
          "the force balances the driving of the whole box, so it is the total force on a sphere "
          "(drag plus the pressure gradient on its volume), which is what Hill, Koch & Ladd's "
          "F (and Zick & Homsy's K) measure. Beetstra et al.'s F is the drag alone, eps times the "
          "total (van der Hoef et al. 2005), so it is compared as F_BVK / eps. The spread is the "
          "standard deviation over realisations. phi = 0.5 could not be packed with the 3% gap: "
          "the growing exclusion stalls below it within 200,000 sweeps (a generator that starts "
          "from random positions and compresses would be needed).\n\n"
          "| cells/D | phi | F (cloglb) | spread | realisations | shift | Hill-Koch-Ladd | error "
          "| Koch-Hill (study) | error | Beetstra / eps | error |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
for s, (kh, hkl, bvk) in zip(summary, refs):
    D, phi, mean, spread, n, shift = s[:6]
    rep.write(f"| {D:g} | {phi:.2f} | {mean:.3f} | {spread:.3f} | {n} | {shift:.1f} | {hkl:.3f} | "
              f"{100 * (mean / hkl - 1):+.1f}% | {kh:.3f} | {100 * (mean / kh - 1):+.1f}% | "
              f"{bvk:.3f} | {100 * (mean / bvk - 1):+.1f}% |\n")
rep.write("\n![drag](drag.png)\n")

if args.lattice_memory:
    old = list(csv.DictReader(open(args.lattice_memory)))
    sc = correlations([(0.216, 0), (0.343, 0)])
    rep.write("\n### The generator matters\n\nThe first generator (27 spheres, surfaces kept one "
              "cell apart, half a cell at phi = 0.4, 300 sweeps of fixed-size moves) left the "
              "arrays close to their starting lattice at phi >= 0.2, and simple cubic arrays "
              "have a higher drag than random ones (Zick & Homsy: K = 7.44 at c = 0.216, 15.4 at "
              f"0.343, against Hill-Koch-Ladd's random {sc[0][1]:.2f} and {sc[1][1]:.2f}). Same "
              "box size per sphere, same resolution (8 cells/D):\n\n"
              "| phi | first generator | melted arrays (above) | change |\n|---|---|---|---|\n")
    for s in summary:
        if s[0] != 8.0:
            continue
        F = [float(r["F_mean"]) for r in old if float(r["cells_per_diameter"]) == 8.0
             and abs(float(r["phi_target"]) - s[1]) < 1e-9]
        if F:
            m = sum(F) / len(F)
            rep.write(f"| {s[1]:.2f} | {m:.3f} | {s[2]:.3f} | {100 * (s[2] / m - 1):+.1f}% |\n")

if finite:
    rep.write("\n## 2. Finite Reynolds number (8 cells per diameter)\n\nThe same arrays driven "
              "harder, Re = d U_s / nu up to ~20 (tau chosen so that U_s <= 0.04 in lattice "
              "units). All references as total force per sphere.\n\n"
              "| phi | Re | tau | F (cloglb) | Hill-Koch-Ladd | error | Koch-Hill (study) | error "
              "| Beetstra / eps | error |\n|---|---|---|---|---|---|---|---|---|---|\n")
    ref_f = correlations([(float(r["phi"]), float(r["reynolds"])) for r in finite])
    fig2, ax2 = plt.subplots(figsize=(6.5, 4.5))
    by_phi = {}
    for r, c in zip(finite, ref_f):
        by_phi.setdefault(float(r["phi_target"]), []).append((r, c))
        kh, hkl, bvk = c
        F, re = float(r["F_mean"]), float(r["reynolds"])
        rep.write(f"| {float(r['phi']):.2f} | {re:.2f} | {float(r['tau']):.3f} | {F:.3f} | "
                  f"{hkl:.3f} | {100 * (F / hkl - 1):+.1f}% | {kh:.3f} | {100 * (F / kh - 1):+.1f}% "
                  f"| {bvk:.3f} | {100 * (F / bvk - 1):+.1f}% |\n")
    for phi, items in sorted(by_phi.items()):
        line = ax2.plot([float(r["reynolds"]) for r, _ in items], [float(r["F_mean"]) for r, _ in items],
                        "o", label=f"cloglb, phi = {phi:.2f}")[0]
        axis = [0.5 * 1.2 ** k for k in range(0, 22)]
        cs = correlations([(phi, x) for x in axis])
        ax2.plot(axis, [c[1] for c in cs], "-", color=line.get_color())
        ax2.plot(axis, [c[0] for c in cs], ":", color=line.get_color())
        ax2.plot(axis, [c[2] for c in cs], "--", color=line.get_color())
    ax2.set_xscale("log")
    ax2.set_xlabel("Re = d U_s / nu")
    ax2.set_ylabel("F / (3 pi mu d U_s)")
    ax2.set_title("solid: Hill-Koch-Ladd, dotted: Koch-Hill (study), dashed: Beetstra / eps",
                  fontsize=9)
    ax2.legend(fontsize=8)
    fig2.tight_layout()
    fig2.savefig(os.path.join(here, "drag_reynolds.png"), dpi=120)
    rep.write("\n![drag against Re](drag_reynolds.png)\n")

rep.write("\n## 3. Ordered arrays (the calibration)\n\nSimple cubic arrays against Zick & Homsy "
          "(validation/ibm_drag/report.md, ctest `test_sphere_drag` and `test_koch_hill_arrays`): "
          "within 0.8% at 12 and 16 cells per diameter for c = 0.027-0.45 and within 0.3% at 8 "
          "up to c = 0.343 (-1.7% at 0.45). The resolved forces above carry that accuracy.\n")
for name, title, text in (
        ("near_wall.md", "4. Near a wall",
         "Command: `build/release/validation/koch_hill/near_wall > validation/koch_hill/"
         "near_wall.md`. A fixed sphere of 8 cells per diameter at a gap h from one wall of a "
         "plane channel (48 cells high, periodic cell of 6 x 4 diameters) in Poiseuille flow, "
         "Stokes regime; the resolved drag (the force minus the driving body force on the "
         "displaced fluid, which an unresolved model adds as the pressure-gradient force) over "
         "the Koch-Hill drag at phi -> 0, 3 pi mu d u_f, with u_f the undisturbed velocity at "
         "the centre or averaged over a fluid cell of side 2d or 3d (clipped by the wall)."),
        ("corner.md", "5. Near a pillar corner",
         "Command: `build/release/validation/koch_hill/corner > validation/koch_hill/corner.md` "
         "(4.5 minutes). A periodic unit of an aligned pillar array at the devices' proportions "
         "(pillar side = pore = depth = 4 d, between a floor and a lid), Stokes flow along +y; a "
         "fixed sphere (8 cells per diameter) at mid-depth on the bisector of a pillar's upstream "
         "corner, its surface at h from the corner edge. Predictions from the same cell without "
         "the sphere: 3 pi mu d u_f with u_f at the centre or averaged over the fluid of a cube "
         "of side 2d or 3d; and the study's form 3 pi mu d eps^2 F0(phi) u_f with phi the "
         "particle's share of that cube (the divided-volume-fraction method). The angle is "
         "between the resolved drag and the point velocity.")):
    path = os.path.join(here, name)
    if os.path.exists(path):
        rep.write(f"\n## {title}\n\n{text}\n\n" + open(path).read())
conclusions = os.path.join(here, "conclusions.md")
if os.path.exists(conclusions):
    rep.write("\n" + open(conclusions).read())
open(os.path.join(here, "report.md"), "w").write(rep.getvalue())
print(rep.getvalue())
