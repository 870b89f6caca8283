#!/usr/bin/python3
"""cloglb's DEM against LIGGGHTS 3.8, the DEM engine inside the reference study's CFDEM.

Runs the scene of cases/dem-collisions.toml (four 5 um spheres in a walled 40 um box, Table 1
materials, Hertz + tangential history + CDT rolling friction; DLVO off, since LIGGGHTS has none)
in both codes, and a head-on pair at fine output for contact durations, then compares trajectories,
rebound velocities and contact durations. Writes report.md and trajectories.png beside itself.

    /usr/bin/python3 validation/liggghts/compare.py [--cloglb build/release/cloglb]
"""
import argparse
import csv
import datetime
import math
import os
import platform
import re
import subprocess
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
parser = argparse.ArgumentParser()
parser.add_argument("--cloglb", default=os.path.join(root, "build", "release", "cloglb"))
parser.add_argument("--out", default=os.path.join(root, "out", "liggghts"))
parser.add_argument("--check", type=float, default=None,
                    help="as a test: fail when a position differs by more than this fraction of a "
                         "radius; writes no report")
args = parser.parse_args()
os.makedirs(args.out, exist_ok=True)

UNITS = {"um": 1e-6, "m": 1.0, "m/s": 1.0, "ns": 1e-9, "us": 1e-6, "ms": 1e-3, "Pa": 1.0, "kg/m^3": 1.0}


def si(v):
    if isinstance(v, (int, float)):
        return float(v)
    number, unit = re.match(r"\s*([-+0-9.eE]+)\s*(.*)", v).groups()
    return float(number) * UNITS[unit.strip()]


case = tomllib.load(open(os.path.join(root, "cases", "dem-collisions.toml"), "rb"))
P = case["particles"]
radius, density = si(P["radius"]), si(P["density"])
box = [case["domain"]["cells"][a] * si(case["domain"]["dx"]) for a in range(3)]
dt = si(case["dem"]["dt"])
every = 200  # output interval in steps, both codes
TARGET = 1e-3  # agreement asked for: 0.1% of a radius on every trajectory


def liggghts_input(positions, velocities, steps, dump_every, name):
    walls = "\n".join(
        f"fix w{a}{s} all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 {ax}plane {pos}"
        for a, ax in enumerate("xyz") for s, pos in enumerate((0.0, box[a])))
    atoms = "\n".join(f"create_atoms 1 single {x[0]} {x[1]} {x[2]} units box" for x in positions)
    sets = "\n".join(f"set atom {i + 1} diameter {2 * radius} density {density} vx {v[0]} vy {v[1]} vz {v[2]}"
                     for i, v in enumerate(velocities))
    return f"""atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block 0 {box[0]} 0 {box[1]} 0 {box[2]} units box volume_limit 1e-20
create_box 1 reg
neighbor {0.1 * radius} bin
neigh_modify delay 0
soft_particles yes
fix m1 all property/global youngsModulus peratomtype {si(P['young_modulus'])}
fix m2 all property/global poissonsRatio peratomtype {P['poisson_ratio']}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {P['restitution']}
fix m4 all property/global coefficientFriction peratomtypepair 1 {P['friction']}
fix m5 all property/global coefficientRollingFriction peratomtypepair 1 {P['rolling_friction']}
pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *
timestep {dt}
{walls}
{atoms}
{sets}
fix integr all nve/sphere
dump d all custom {dump_every} {name}.dump id x y z vx vy vz omegax omegay omegaz
dump_modify d sort id
run {steps}
"""


def run_liggghts(positions, velocities, steps, dump_every, name):
    with open(os.path.join(args.out, name + ".in"), "w") as f:
        f.write(liggghts_input(positions, velocities, steps, dump_every, name))
    subprocess.run(["liggghts", "-in", name + ".in", "-log", name + ".log"], cwd=args.out, check=True,
                   stdout=subprocess.DEVNULL)
    frames, step, rows = {}, None, []
    lines = open(os.path.join(args.out, name + ".dump")).read().split("\n")
    for k, line in enumerate(lines):
        if line.startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        elif line and line[0].isdigit() and step is not None and len(line.split()) == 10:
            v = [float(s) for s in line.split()]
            frames.setdefault(step, {})[int(v[0]) - 1] = np.array(v[1:])
    return {s * dt: frames[s] for s in sorted(frames)}


def run_cloglb(positions, velocities, steps, dump_every, name, rolling="cdt_liggghts"):
    out = os.path.join(args.out, name + "-cloglb-" + rolling)
    fmt = lambda vs: "[" + ",".join("[" + ",".join(repr(float(c)) for c in v) + "]" for v in vs) + "]"
    cmd = [args.cloglb, "run", os.path.join(root, "cases", "dem-collisions.toml"), "--out", out,
           "--set", "dem.dlvo.enabled=false", "--set", f"run.end_time={steps * dt!r}",
           "--set", f"output.vtk_interval={dump_every * dt}", "--set", f"particles.positions={fmt(positions)}",
           "--set", f"particles.velocities={fmt(velocities)}", "--set", f"dem.rolling={rolling}"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    frames = {}
    for row in csv.DictReader(open(os.path.join(out, "trajectories.csv"))):
        t = round(float(row["time_s"]) / dt) * dt
        frames.setdefault(t, {})[int(row["id"])] = np.array([float(row[k]) for k in (
            "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s", "wy_rad_s", "wz_rad_s")])
    return frames


# --- scene A: the case's four spheres, 0.4 ms ------------------------------------------------
positions = [[si(c) for c in x] for x in P["positions"]]
velocities = [[si(c) for c in v] for v in P["velocities"]]
steps = int(round(si(case["run"]["end_time"]) / dt))
lig = run_liggghts(positions, velocities, steps, every, "scene")
clo = run_cloglb(positions, velocities, steps, every, "scene")
# cloglb's default CDT is bounded so that it never reverses a contact's rotation within a step
clo_bounded = run_cloglb(positions, velocities, steps, every, "scene", rolling="cdt")
times = sorted(set(lig) & set(clo))
n = len(positions)
v0 = max(np.linalg.norm(v) for v in velocities)
dx = np.array([[np.linalg.norm(clo[t][i][:3] - lig[t][i][:3]) for i in range(n)] for t in times])
dv = np.array([[np.linalg.norm(clo[t][i][3:6] - lig[t][i][3:6]) for i in range(n)] for t in times])
dx_bounded = np.array([[np.linalg.norm(clo_bounded[t][i][:3] - lig[t][i][:3]) for i in range(n)]
                       for t in times])
speed_changes = []  # rebounds: frames where a particle's velocity changed by more than 10% of v0
for i in range(n):
    for a, b in zip(times, times[1:]):
        if np.linalg.norm(lig[b][i][3:6] - lig[a][i][3:6]) > 0.1 * v0:
            speed_changes.append((i, b, np.linalg.norm(lig[b][i][3:6]), np.linalg.norm(clo[b][i][3:6])))

# --- scene B: a head-on pair, output every step: contact duration and rebound ----------------
pair_pos = [[10e-6, 20e-6, 20e-6], [16e-6, 20e-6, 20e-6]]
pair_vel = [[0.05, 0, 0], [-0.05, 0, 0]]
pair_steps = 3000
ligB = run_liggghts(pair_pos, pair_vel, pair_steps, 1, "pair")
cloB = run_cloglb(pair_pos, pair_vel, pair_steps, 1, "pair")


def contact(frames):
    ts = sorted(frames)
    touching = [t for t in ts if np.linalg.norm(frames[t][1][:3] - frames[t][0][:3]) < 2 * radius]
    rebound = frames[ts[-1]][1][3] - frames[ts[-1]][0][3]
    return len(touching) * dt, abs(rebound / 0.1)


tl, el = contact(ligB)
tc, ec = contact(cloB)

# --- report ----------------------------------------------------------------------------------
fig, ax = plt.subplots(1, 3, figsize=(12, 3.8))
for i in range(n):
    for a, label in enumerate("xyz"):
        ax[a].plot([1e3 * t for t in times], [1e6 * lig[t][i][a] for t in times], "-", color=f"C{i}", lw=2, alpha=0.4)
        ax[a].plot([1e3 * t for t in times], [1e6 * clo[t][i][a] for t in times], "--", color=f"C{i}", lw=1)
        ax[a].set_xlabel("t (ms)")
        ax[a].set_ylabel(f"{label} (um)")
ax[0].plot([], [], "k-", lw=2, alpha=0.4, label="LIGGGHTS 3.8")
ax[0].plot([], [], "k--", lw=1, label="cloglb")
ax[0].legend()
fig.suptitle("dem-collisions: four spheres, Table 1, Hertz + history + CDT (solid: LIGGGHTS, dashed: cloglb)")
fig.tight_layout()
fig.savefig(os.path.join(args.out if args.check is not None else here, "trajectories.png"), dpi=110)

version = open(os.path.join(args.out, "scene.log")).readline().strip()
lines = [
    "# cloglb DEM against LIGGGHTS",
    "",
    f"Command: `/usr/bin/python3 validation/liggghts/compare.py`, run on {datetime.date.today().isoformat()} on "
    f"{platform.node()} ({os.cpu_count()} cores). LIGGGHTS: `{version}` (Debian package `liggghts`).",
    "",
    "Both codes run the same scene with the same model: Hertz normal contact with damping from e = 0.95,",
    "tangential spring with history and Coulomb friction mu = 0.5, CDT rolling friction mu_r = 0.5,",
    "E = 3.6e6 Pa, nu = 0.45, 5 um spheres of 1000 kg/m^3, dt = 10 ns, planar walls. DLVO is off (LIGGGHTS has none).",
    "",
    f"## Scene A: `cases/dem-collisions.toml`, {n} spheres, {steps} steps ({steps * dt * 1e3:.2f} ms), compared every {every} steps",
    "",
    "| particle | max position difference (um) | max position difference / radius | max velocity difference / v0 |",
    "|---|---|---|---|",
]
for i in range(n):
    lines.append(f"| {i} | {1e6 * dx[:, i].max():.4f} | {dx[:, i].max() / radius:.2e} | {dv[:, i].max() / v0:.2e} |")
lines += ["", "Velocity changes of more than 10% of v0 between two outputs (collisions), speed after it:", "",
          "| particle | time (ms) | LIGGGHTS speed (m/s) | cloglb speed (m/s) | difference |", "|---|---|---|---|---|"]
for i, t, sl, sc in speed_changes:
    lines.append(f"| {i} | {1e3 * t:.3f} | {sl:.6f} | {sc:.6f} | {100 * (sc / sl - 1):+.3f}% |")
lines += ["", "## Scene B: head-on pair at 0.1 m/s relative speed, output every step", "",
          "| quantity | LIGGGHTS | cloglb | difference |", "|---|---|---|---|",
          f"| contact duration (s) | {tl:.4e} | {tc:.4e} | {100 * (tc / tl - 1):+.2f}% |",
          f"| restitution (rebound / impact speed) | {el:.5f} | {ec:.5f} | {100 * (ec / el - 1):+.3f}% |",
          "", f"Reading: head-on impacts (normal contact only) agree to {abs(100 * (tc / tl - 1)):.2f}% in contact duration",
          f"and {abs(100 * (ec / el - 1)):.3f}% in restitution. Over the {steps * dt * 1e3:.2f} ms of scene A, with oblique wall impacts where",
          f"the tangential history and the rolling torque act, the largest position difference is {dx.max() / radius:.1e} of a radius",
          f"(target: {TARGET:.0e}) and the largest velocity difference {dv.max() / v0:.1e} of v0; rebound speeds differ by at most",
          f"{max([abs(100 * (sc / sl - 1)) for _, _, sl, sc in speed_changes] or [0]):.3f}%. cloglb follows LIGGGHTS's conventions (tangential_model_history: history added, then",
          "projected onto the contact plane; Coulomb's limit on the spring alone, mu |F_n|, no damping while sliding;",
          "rolling_model_cdt: the torque along the whole relative rotation, its normal part removed; lever arms r - delta/2).",
          "These rows use `dem.rolling = \"cdt_liggghts\"`, CDT taken explicitly as LIGGGHTS takes it. cloglb's default `cdt`",
          "bounds the torque by what stops the relative rotation within a step, so that a contact at rest does not chatter;",
          f"with it the largest position difference in scene A is {dx_bounded.max() / radius:.1e} of a radius: the bound acts where",
          "the relative rotation of a contact stops or reverses within a step, where the explicit form overshoots.",
          "", "![trajectories](trajectories.png)", ""]
worst = dx.max() / radius
if args.check is not None:
    print(f"largest position difference {worst:.2e} of a radius (limit {args.check:.0e})")
    raise SystemExit(0 if worst <= args.check else 1)
open(os.path.join(here, "report.md"), "w").write("\n".join(lines))
print("\n".join(lines))
