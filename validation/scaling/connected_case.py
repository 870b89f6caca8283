#!/usr/bin/python3
"""The study's full scene on MPI ranks: cases/connected.toml (the connected device at 8 cells per
particle diameter, its 5% feed of resolved 5 um spheres) for a stretch of simulated time on
several ranks of this machine, opened in ParaView from its parallel files, and its measured cost
per simulated millisecond beside the model's. Writes validation/scaling/connected_case.md and
connected_case.png.

The model's cost is the one-core cost of this stretch divided by the ranks: the fluid's from a
one-rank run of the same case measured here first (100 steps, before the feed's first particle
arrives: the cost per cell update, validation/scaling/run.py's a), the particles' from cloglb
check's calibrated cost per particle (validation/speed_accuracy) for the particles the run held.
What the model leaves out (halo, imbalance, the immersed boundary's messages) is named in the
reading, with the halo's measured share.

usage: validation/scaling/connected_case.py [--ranks P] [--end T] [--binary PATH]
"""
import argparse
import datetime
import os
import re
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "validation", "common"))
import machine  # noqa: E402


def number(pattern, text, group=1):
    m = re.search(pattern, text)
    if not m:
        sys.exit(f"not found in cloglb's output: {pattern}\n{text[-3000:]}")
    return float(m.group(group))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--end", default="0.2ms", help="simulated time")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "release", "cloglb"))
    a = ap.parse_args()
    case = os.path.join(ROOT, "cases", "connected.toml")
    out = os.path.join("/tmp", f"cloglb-connected-{os.getpid()}")
    value = re.match(r"([\d.e+-]+)\s*(\S*)$", a.end)
    half = f"{0.5 * float(value.group(1))}{value.group(2)}"
    sets = ["--set", f"run.end_time={a.end}", "--set", f"output.vtk_interval={half}",
            "--set", f"output.checkpoint_interval={a.end}"]
    check = subprocess.run([a.binary, "check", case, *sets], capture_output=True, text=True).stdout
    row = re.search(r">\s+resolved, 8 cells/D\s+\S+\s+(\S+)\s+\d+\s+\d+\s+(\S+)\s+(\S+)\s+(\S+)",
                    check)
    if not row:
        sys.exit("cloglb check printed no cost row:\n" + check)
    fluid_s_per_ms, particle_s_per_ms = float(row.group(2)), float(row.group(3))
    charged = int(number(r"for (\d+) particles", check))
    dt = number(r"\bdt\s+([\d.e+-]+) s", check)

    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_btl_vader_single_copy_mechanism="none")
    # one core's cost per cell update on this grid, from 100 steps on one rank
    reference_started = time.time()
    reference = subprocess.run(
        [a.binary, "run", case, "--threads", "1", "--set", f"run.end_time={100 * dt}s",
         "--set", "output.vtk_interval=0", "--set", "output.checkpoint_interval=0",
         "--set", "output.data_files=[]", "--out", out + "-reference"],
        capture_output=True, text=True, env=env)
    if reference.returncode != 0:
        sys.exit(f"the one-rank reference failed:\n{reference.stderr[-3000:]}")
    reference_seconds = time.time() - reference_started
    one_core_mlups = number(r"done: \d+ steps in .*?, ([\d.]+) MLUPS", reference.stderr)

    cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-x", "OMP_NUM_THREADS",
           "-np", str(a.ranks), a.binary, "run", case, *sets, "--out", out]
    started = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.time() - started + reference_seconds
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr[-3000:]}")
    err = p.stderr + p.stdout
    steps = int(number(r"done: (\d+) steps", err))
    mlups = number(r"done: \d+ steps in .*?, ([\d.]+) MLUPS", err)
    halo_s = number(r"halo exchange: ([\d.e+-]+) s of the run's", err)
    run_s = number(r"halo exchange: [\d.e+-]+ s of the run's ([\d.e+-]+) s", err)
    iterations = number(r"immersed-boundary forcing: ([\d.]+) iterations per step", err)
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        particles = f["diagnostics/particles"][()]
        inserted = f["diagnostics/particles_inserted"][()]
    simulated_ms = steps * dt * 1e3

    # the model: check's one-core cost for the particles this stretch held on average, split
    # over the ranks
    mean_particles = float(np.mean(particles))
    # MLUPS count the fluid cells: the run's own figure gives how many there are
    fluid_cells = mlups * 1e6 * run_s / steps
    fluid_here_s_per_ms = fluid_cells / (one_core_mlups * 1e6) / (dt * 1e3)
    model_one_core = fluid_here_s_per_ms + particle_s_per_ms * mean_particles
    model = model_one_core / a.ranks
    measured = run_s / simulated_ms

    png = os.path.join(HERE, "connected_case.png")
    render = ["xvfb-run", "-a", "pvbatch", os.path.join(ROOT, "validation", "render",
                                                       "render_velocity.py"), out, png]
    r = subprocess.run(render, capture_output=True, text=True)
    if r.returncode != 0 or not os.path.exists(png):
        sys.exit(f"rendering failed: {' '.join(render)}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    pieces = sorted(f for f in os.listdir(out) if f.endswith(".pvti"))

    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [
        "# The study's scene on MPI ranks: cases/connected.toml", "",
        f"Written by `/usr/bin/python3 validation/scaling/connected_case.py --ranks {a.ranks} --end "
        f"{a.end}`, run {when} on {machine.describe('1')} per rank, {wall / 60:.1f} min. The run: "
        f"`{' '.join(['mpirun', '-np', str(a.ranks), '-x', 'OMP_NUM_THREADS=1', 'cloglb', 'run', 'cases/connected.toml', *sets])}`.",
        "", "## Measured", "",
        "| quantity | value |", "|---|---|",
        f"| ranks x threads | {a.ranks} x 1 |",
        f"| fluid steps | {steps} ({simulated_ms:.3f} ms simulated, dt = {dt:.4g} s) |",
        f"| particles fed in | {int(inserted[-1])}; in the device at the end {int(particles[-1])}, "
        f"{mean_particles:.1f} on average over the diagnostics rows |",
        f"| MLUPS (all ranks) | {mlups:.1f} |",
        f"| forcing iterations per step | {iterations:.2f} |",
        f"| run seconds (cloglb's own clock, set-up excluded) | {run_s:.1f} |",
        f"| of which the fluid's halo exchange (slowest rank) | {halo_s:.2f} s "
        f"({100 * halo_s / run_s:.1f}%) |",
        f"| measured cost | {measured:.0f} s per simulated ms on {a.ranks} ranks, "
        f"{measured * a.ranks:.0f} core-seconds per ms |",
        f"| one core, 100 steps of the same case | {one_core_mlups:.1f} MLUPS |",
        f"| model's cost | {model:.0f} s per simulated ms on {a.ranks} ranks "
        f"(one core's {model_one_core:.0f} core-seconds per ms: the fluid {fluid_here_s_per_ms:.0f} "
        f"measured here (check's calibrated {fluid_s_per_ms:.0f}, from the speed/accuracy study's "
        f"machine), particles {particle_s_per_ms:.3g} each for {mean_particles:.1f} particles) |",
        f"| measured over model | {measured / model:.2f} |",
        "", "Reading:",
        f"- The run is the one-rank run to the bit by construction (tests/parallel: the fouling "
        "demo, the settling sphere and collisions across block edges on 1-4 ranks, and restarts on "
        "another rank count, compare every dataset); this case is too large to run twice here.",
        f"- Measured over model, {measured / model:.2f}: the model leaves out the halo "
        f"({100 * halo_s / run_s:.1f}% of this run), the two blocks' imbalance (equal blocks around "
        "unequal pillars), the immersed boundary's exchanges (the moments of the cells beyond each "
        "block and the ghost markers' directions in every forcing iteration), the sums reduced "
        "over the ranks or on the spheres' owners, and the DEM and fouling monitor that every rank "
        "runs whole. "
        f"check charged {charged} particles for its own estimate of this stretch; the model above "
        "takes the mean the run held instead.",
        f"- Opened in ParaView from its parallel files: `fluid.pvd` lists {len(pieces)} `.pvti` "
        f"frames, each joining the {a.ranks} ranks' `.vti` pieces; the particles' `.vtp` frames "
        "are written whole by rank 0. The picture (pvbatch, `validation/render/render_velocity.py`) "
        "is the velocity magnitude on the mid-depth plane of the last frame, the pillars and the "
        "particles:", "",
        "![connected case](connected_case.png)", ""]
    with open(os.path.join(HERE, "connected_case.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
