#!/usr/bin/python3
"""Strong scaling of distributed fluid runs on this machine, and a model that projects the study's
scene (fluid and resolved particles) onto cluster nodes. Writes validation/scaling/report.md and
scaling.png.

Measured here, each configuration in alternating rounds (median reported):
  ranks x threads = 1 x 1, 1 x 2, 2 x 1 on the fluid of the connected device
  (cases/connected-flow.toml) at two grids: its own (2 um cells) and the study's resolution
  (0.625 um, the grid of cases/connected.toml). Each run prints its MLUPS and, on several ranks,
  the halo exchange's seconds on the slowest rank and the bytes all ranks sent per step.

The model (all terms per fluid step, on P ranks of one core each):
  T(P) = (W_split / P)(1 + i) + W_dem + t_halo(P) + t_ibm(P),
  W_split = cells * a + particles * (c_p - c_dem),  W_dem = particles * c_dem,
  t_halo(P) = m(P) * L + s(P) / B + s(P) * k,
where a is fitted here (one core), c_p is cloglb check's calibrated cost per particle-step
(validation/speed_accuracy) and c_dem its DEM part (the sub-steps), which every rank runs whole
(the DEM is replicated), m and s are the messages and bytes the rank with the largest faces
sends per step (cloglb check --ranks), k is the packing cost per byte fitted here from the
measured halo time, i the 2-rank imbalance fitted here, and L, B are the network's latency and
bandwidth: stated assumptions with their sources, not measured (this machine has no network).
t_ibm(P) is the immersed boundary's own messages, counted from what the code sends (see
ibm_messages): the forcing solve's reductions, the spheres' sums added up on their owners, and
the ghost markers and moments that cross the cuts.

usage: validation/scaling/run.py [--rounds R] [--steps S] [--binary PATH]
"""
import argparse
import datetime
import math
import os
import re
import statistics
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "validation", "common"))
import machine  # noqa: E402

# The network a cluster run crosses: assumptions, not measurements (stated in the report).
LATENCY_S = 1.93e-6  # half-round-trip MPI latency, Open MPI over 40 Gb/s Ethernet (usNIC)
BANDWIDTH_B_S = 37.23e9 / 8  # the same NetPIPE run's bandwidth, 37.23 Gb/s
NETWORK_SOURCE = ("J. Squyres, 'MPI over 40Gb Ethernet', Cisco blog (2014): NetPIPE 3.7.1, Open MPI "
                  "1.8.1, half-round-trip latency 1.93 us, bandwidth 37.23 Gb/s; "
                  "http://blogs.cisco.com/performance/mpi-over-40gb-ethernet/ . An InfiniBand "
                  "fabric is faster on both: these are the conservative end")
CORES_PER_NODE = 32  # an assumed cluster node: one rank per core, as the model's P counts
EXACT_SUM_BYTES = 72 * 8 + 8  # an ExactSum in a reduction: its digits and its non-finite part
MARKER_BYTES = 3 * 8  # a ghost marker's value in one share
MOMENT_BYTES = 4 * 8 + 2 * 8  # a support cell's moments, and its index asked for and kept
SIMULATED_S = 0.9  # the study's run


def run(cmd, env):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr[-3000:]}")
    return p.stderr


def measure(binary, ranks, threads, sets, out):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = [binary, "run", os.path.join(ROOT, "cases", "connected-flow.toml"), *sets,
           "--set", "output.vtk_interval=0", "--set", "output.checkpoint_interval=0",
           "--set", "output.data_files=[]", "--out", out]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-x", "OMP_NUM_THREADS",
               "-np", str(ranks)] + cmd
    else:
        cmd += ["--threads", str(threads)]
    err = run(cmd, env)
    done = re.search(r"done: (\d+) steps in .*?, ([\d.]+) MLUPS", err)
    halo = re.search(r"halo exchange: ([\d.e+-]+) s of the run's ([\d.e+-]+) s on the slowest rank "
                     r"\(packing ([\d.e+-]+) s\), ([\d.e+-]+) MB sent per step", err)
    return {"steps": int(done.group(1)), "mlups": float(done.group(2)),
            "halo_s": float(halo.group(1)) if halo else 0.0,
            "wall_s": float(halo.group(2)) if halo else 0.0,
            "copy_s": float(halo.group(3)) if halo else 0.0,
            "halo_mb_per_step": float(halo.group(4)) if halo else 0.0}


def measure_checkpoint(binary, ranks, sets, out):
    """One checkpoint of the study grid on `ranks` ranks: its seconds and the gathering's."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = [binary, "run", os.path.join(ROOT, "cases", "connected-flow.toml"), *sets,
           "--set", "output.vtk_interval=0", "--set", "output.data_files=[]", "--out", out]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "-x", "OMP_NUM_THREADS",
               "-np", str(ranks)] + cmd
    err = run(cmd, env)
    m = re.search(r"checkpoints: \d+ written in ([\d.e+-]+) s \(gathering the populations ([\d.e+-]+) s\)",
                  err)
    count = int(re.search(r"checkpoints: (\d+) written", err).group(1))
    return float(m.group(1)) / count, float(m.group(2)) / count


def check_numbers(binary, case):
    out = subprocess.run([binary, "check", os.path.join(ROOT, "cases", case)], capture_output=True,
                         text=True).stdout
    cells = [int(x) for x in re.search(r"grid\s+(\d+) x (\d+) x (\d+)", out).groups()]
    dt = float(re.search(r"\bdt\s+([\d.e+-]+) s", out).group(1))
    out_numbers = {"cells": cells, "dt": dt}
    row = re.search(r">\s+resolved, 8 cells/D\s+\S+\s+\S+\s+(\d+)\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)", out)
    if row:  # a case with particles: its cost row and the particles it charges
        ibm = re.search(r"(\d+) markers x \d+ B, (\d+) support cells", out)
        out_numbers.update({"substeps": int(row.group(1)), "markers": int(row.group(2)),
                            "fluid_core_s_per_ms": float(row.group(3)),
                            "particle_core_s_per_ms": float(row.group(4)),
                            "particles": int(re.search(r"for (\d+) particles", out).group(1)),
                            "total_core_s_per_ms": float(row.group(5)),
                            "support_cells": int(ibm.group(2)),
                            "radius_cells": float(re.search(r"radius ([\d.e+-]+) m", out).group(1))
                            / float(re.search(r"\bdx\s+([\d.e+-]+) m", out).group(1))})
    return out_numbers


def calibrated_constants():
    """The speed/accuracy study's per-operation costs, from the header it writes."""
    text = open(os.path.join(ROOT, "src", "sim", "cost_model_constants.hpp")).read()
    value = lambda name: float(re.search(name + r"\s*=\s*([\d.e+-]+)", text).group(1))
    return {"per_cell": value("kPerCell"), "per_marker_iteration": value("kPerMarkerIteration"),
            "per_substep": value("kPerSubstep"),
            "solved_iterations": value("kSolvedForcingIterations")}


def ibm_messages(ranks, blocks, cells, particles, radius_cells, markers, support, iterations):
    """Seconds per fluid step of the immersed boundary's messages on the rank with the largest
    block, from what the code sends (coupling/marker_ranks, parallel::Comm::sum_by_owner):
    - the solve: 3 + 2 n_it reductions over all ranks of one or two exact sums each
      (recursive doubling: log2 P rounds of a latency and the bytes);
    - the loads (6 sums a sphere) and control volumes (8) added up on the spheres' owners: per
      call one all-to-all of the counts (one int to every rank: log2 P rounds, P ints), the
      compact partial sums point to point (about 8 words a sum, from each block a sphere
      touches), and an all-gather of the owners' values (7 and 9 doubles a sphere: log2 P rounds);
    - across each cut face, for the spheres whose kernel support reaches it (centre within
      R + 5 cells, the ghost region's reach), half their markers as ghosts in n_it + 2 shares,
      and half their support cells' moments once a step."""
    if ranks == 1:
        return 0.0, 0.0
    hops = math.ceil(math.log2(ranks))
    t_solve = (3 + 2 * iterations) * hops * (LATENCY_S + 2 * EXACT_SUM_BYTES / BANDWIDTH_B_S)
    side = [cells[a] / blocks[a] for a in range(3)]
    touched = 1.0  # blocks a sphere's sums come from
    for a in range(3):
        if blocks[a] > 1:
            touched *= 1 + min(1.0, 2 * (radius_cells + 5) / side[a])
    partial_bytes = particles / ranks * touched * (6 + 8) * 8 * 8
    gather_bytes = particles * (7 + 9) * 8
    neighbours_touched = touched - 1  # the blocks besides the owner's that send it parts
    t_owner = (2 * (2 * hops + neighbours_touched) * LATENCY_S +
               (2 * ranks * 4 + partial_bytes + gather_bytes) / BANDWIDTH_B_S)
    crossing = 0.0
    for a in range(3):
        if blocks[a] > 1:
            crossing += 2 * min(1.0, (radius_cells + 5) / side[a])  # both faces of the block
    spheres = particles / ranks * crossing
    neighbour_bytes = spheres * (0.5 * markers * MARKER_BYTES * (iterations + 2) +
                                 0.5 * support * MOMENT_BYTES)
    faces = 2 * sum(1 for b in blocks if b > 1)
    t_neighbours = faces * (iterations + 3) * LATENCY_S + neighbour_bytes / BANDWIDTH_B_S
    return t_solve + t_owner + t_neighbours, neighbour_bytes


def halo_per_step(binary, ranks):
    """The blocks cloglb chooses for the study grid on `ranks` ranks, and the messages and bytes
    its largest block sends per fluid step, as `cloglb check --ranks` reports them (one exchange
    per step on average, 5 populations per padded face cell to each neighbour across a cut)."""
    out = subprocess.run([binary, "check", os.path.join(ROOT, "cases", "connected-flow.toml"),
                          "--set", "domain.dx=0.625um", "--ranks", str(ranks)],
                         capture_output=True, text=True).stdout
    blocks = tuple(int(x) for x in re.search(r"blocks\s+(\d+) x (\d+) x (\d+)", out).groups())
    nbytes = float(re.search(r"halo per step\s+([\d.e+-]+) MB", out).group(1)) * 1e6
    return blocks, 2 * sum(1 for b in blocks if b > 1), nbytes


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=200, help="fluid steps per run at the study grid")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "release", "cloglb"))
    a = ap.parse_args()
    started = time.time()
    study = check_numbers(a.binary, "connected.toml")
    flow = check_numbers(a.binary, "connected-flow.toml")
    grids = {
        "device grid, 2 um cells": {"sets": ["--set", f"run.end_time={10 * a.steps * flow['dt']}s"],
                                    "cells": flow["cells"]},
        "study grid, 0.625 um cells": {
            "sets": ["--set", "domain.dx=0.625um", "--set", f"run.end_time={a.steps * study['dt']}s"],
            "cells": study["cells"]},
    }
    configs = [(1, 1), (1, 2), (2, 1)]
    results = {g: {c: [] for c in configs} for g in grids}
    out = os.path.join("/tmp", f"cloglb-scaling-{os.getpid()}")
    for r in range(a.rounds):
        for g, spec in grids.items():
            for c in (configs if r % 2 == 0 else configs[::-1]):
                results[g][c].append(measure(a.binary, c[0], c[1], spec["sets"], out))
    # one checkpoint of the study grid (two steps, then the checkpoint), on 1 and 2 ranks; the
    # step time on 2 ranks and the study case's checkpoint interval in steps put it in proportion
    checkpoint_steps = 1e-3 / study["dt"]  # cases/connected.toml: output.checkpoint_interval 1 ms
    two_steps = ["--set", "domain.dx=0.625um", "--set", f"run.end_time={2 * study['dt']}s",
                 "--set", f"output.checkpoint_interval={2 * study['dt']}s"]
    checkpoint = {r: [measure_checkpoint(a.binary, r, two_steps, out) for _ in range(a.rounds)]
                  for r in (1, 2)}
    checkpoint = {r: (statistics.median(x[0] for x in v), statistics.median(x[1] for x in v))
                  for r, v in checkpoint.items()}
    med = {g: {c: {k: statistics.median(x[k] for x in runs) for k in runs[0]}
               for c, runs in rs.items()} for g, rs in results.items()}

    # fits: a (s per cell update, one core) from the study grid on 1 x 1; the packing cost per
    # byte k from the 2-rank packing and unpacking time per byte sent
    g_study = "study grid, 0.625 um cells"
    step_2rank = study["cells"][0] * study["cells"][1] * study["cells"][2] / (
        med[g_study][(2, 1)]["mlups"] * 1e6)
    cells_study = study["cells"][0] * study["cells"][1] * study["cells"][2]
    a_fit = 1.0 / (med[g_study][(1, 1)]["mlups"] * 1e6)
    halo_fits = {}
    for g, spec in grids.items():
        m2 = med[g][(2, 1)]
        steps = m2["steps"]
        bytes_rank = m2["halo_mb_per_step"] * 1e6 / 2
        halo_fits[g] = (m2["copy_s"] / steps) / bytes_rank if bytes_rank > 0 else 0.0
    k_fit = halo_fits[g_study]
    # the 2-rank wait beyond packing (the messages through shared memory take a few percent of it
    # at these sizes) is the blocks' imbalance, charged to the compute as a fraction of it
    m2 = med[g_study][(2, 1)]
    imbalance = (m2["halo_s"] - m2["copy_s"]) / (m2["wall_s"] - m2["halo_s"])

    # the study's scene: core-seconds per fluid step with the fluid from the fit and the
    # particles from check's calibrated model
    steps_per_ms = 1e-3 / study["dt"]
    constants = calibrated_constants()
    w_fluid = cells_study * a_fit
    # the particles' calibrated costs are the speed/accuracy study's machine's: scaled to this one
    # by the ratio of the fluid's cost per cell update here to its calibrated one
    machine_ratio = a_fit / constants["per_cell"]
    w_particles = study["particle_core_s_per_ms"] * study["particles"] / steps_per_ms * machine_ratio
    w_dem = study["particles"] * study["substeps"] * constants["per_substep"] * machine_ratio
    w_step = w_fluid + w_particles
    steps_total = SIMULATED_S / study["dt"]
    iterations = 1.5 + constants["solved_iterations"]  # the solve's set-up and its iterations
    projection = []
    for nodes in (1, 2, 4, 8, 16, 32, 64, 128):
        p = nodes * CORES_PER_NODE
        blocks, messages, nbytes = halo_per_step(a.binary, p)
        t_comp = (w_step - w_dem) / p * (1 + imbalance) + w_dem
        t_halo = messages * LATENCY_S + nbytes / BANDWIDTH_B_S + nbytes * k_fit
        t_ibm, ibm_bytes = ibm_messages(p, blocks, study["cells"], study["particles"],
                                        study["radius_cells"], study["markers"],
                                        study["support_cells"], constants["solved_iterations"])
        t = t_comp + t_halo + t_ibm
        projection.append({"nodes": nodes, "ranks": p, "blocks": blocks, "messages": messages,
                           "bytes": nbytes, "t_comp": t_comp, "t_halo": t_halo, "t_ibm": t_ibm,
                           "ibm_bytes": ibm_bytes, "t": t,
                           "efficiency": w_step / p / t, "wall_h": t * steps_total / 3600,
                           "core_h": t * steps_total * p / 3600})

    # plot
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for g in grids:
        base = med[g][(1, 1)]["mlups"]
        ax[0].bar([f"{g.split(',')[0]}\n{c[0]}x{c[1]}" for c in configs],
                  [med[g][c]["mlups"] / base for c in configs], alpha=0.7, label=g)
    ax[0].axhline(2, color="grey", ls=":")
    ax[0].set_ylabel("speed-up over 1 rank x 1 thread")
    ax[0].set_title("measured here (ranks x threads)")
    ax[0].tick_params(axis="x", labelsize=7)
    ax[0].legend(fontsize=7)
    ax[1].loglog([x["nodes"] for x in projection], [x["wall_h"] for x in projection], "o-",
                 label="wall time")
    ax[1].loglog([x["nodes"] for x in projection],
                 [projection[0]["wall_h"] / x["nodes"] for x in projection], ":", label="ideal")
    ax[1].set_xlabel(f"nodes ({CORES_PER_NODE} cores each)")
    ax[1].set_ylabel(f"hours for {SIMULATED_S} s simulated")
    ax[1].set_title("projected: the study's scene")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "scaling.png"), dpi=120)

    # report
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = ["# Distributed runs: strong scaling here, and the study's scene on a cluster", "",
             f"Written by `/usr/bin/python3 validation/scaling/run.py --rounds {a.rounds} --steps "
             f"{a.steps}`, run {when} on {machine.describe('1 or 2 (per row)')}, "
             f"{(time.time() - started) / 60:.0f} min. Binary: `{os.path.relpath(a.binary, ROOT)}`.",
             "", "## Measured on this machine", "",
             "The fluid of the connected device (`cases/connected-flow.toml`: inlet, outlet, walls,"
             " pillars), medians of "
             f"{a.rounds} rounds alternating the configurations. The grid splits as cloglb "
             "chooses (one block per rank); the halo seconds are the slowest rank's.", "",
             "| grid | cells | ranks x threads | MLUPS | speed-up | halo s per step | of which packing "
             "| halo share | MB sent per step |", "|---|---|---|---|---|---|---|---|---|"]
    for g, spec in grids.items():
        n = spec["cells"]
        base = med[g][(1, 1)]["mlups"]
        for c in configs:
            m = med[g][c]
            share = m["halo_s"] / m["wall_s"] if m["wall_s"] > 0 else 0
            per_step = m["halo_s"] / m["steps"] if m["steps"] else 0
            copy = m["copy_s"] / m["steps"] if m["steps"] else 0
            lines.append(f"| {g} | {n[0]} x {n[1]} x {n[2]} | {c[0]} x {c[1]} | {m['mlups']:.1f} | "
                         f"{m['mlups'] / base:.2f} | {per_step:.2e} | {copy:.2e} | {100 * share:.1f}% | "
                         f"{m['halo_mb_per_step']:.3f} |")
    lines += ["", "Raw rounds (MLUPS):", ""]
    for g in grids:
        for c in configs:
            lines.append(f"- {g}, {c[0]} x {c[1]}: " +
                         " ".join(f"{x['mlups']:.1f}" for x in results[g][c]))
    g_dev = "device grid, 2 um cells"
    lines += ["", "Reading:",
              f"- Two ranks against two threads on the study grid: "
              f"{med[g_study][(2, 1)]['mlups'] / med[g_study][(1, 2)]['mlups']:.2f}x; on the device "
              f"grid {med[g_dev][(2, 1)]['mlups'] / med[g_dev][(1, 2)]['mlups']:.2f}x. Both use the "
              "same two cores; the ranks pay the halo, the threads their shared memory bandwidth.",
              f"- The halo's share of a 2-rank step: "
              f"{100 * med[g_study][(2, 1)]['halo_s'] / med[g_study][(2, 1)]['wall_s']:.1f}% on the study grid "
              f"({study['cells'][0]} x {study['cells'][1]} x {study['cells'][2]} cells), "
              f"{100 * med[g_dev][(2, 1)]['halo_s'] / med[g_dev][(2, 1)]['wall_s']:.1f}% on the device grid, "
              "whose blocks have more face per cell. The exchange before the AA sweep's odd step "
              "runs while the cells that read no ghost are swept (the inner cells, in chunks that "
              "let MPI move the messages on); the one after it does not overlap yet. Beyond "
              "the packing, the halo time is the messages through shared memory and the wait for "
              "the neighbour's sweep to finish (the two blocks' imbalance and this machine's noise).",
              "", "A checkpoint of the study grid (rank 0 gathers the blocks' populations into one grid "
              "and writes it; medians of the rounds):", "",
              "| ranks | checkpoint s | of which gathering |", "|---|---|---|"] + [
              f"| {r} | {checkpoint[r][0]:.3g} | {checkpoint[r][1]:.3g} |" for r in (1, 2)] + [
              "", f"- Gathering is {100 * checkpoint[2][1] / checkpoint[2][0]:.0f}% of a 2-rank "
              f"checkpoint of {cells_study * 19 * 8 / 1e6:.0f} MB of populations (on one rank it only "
              "copies the state and clears the solid cells' slots). At the 2-rank rate measured above "
              f"one checkpoint costs {checkpoint[2][0] / step_2rank:.0f} fluid steps; "
              f"`cases/connected.toml` writes one every {checkpoint_steps:.0f} steps, so checkpoints "
              f"take {100 * checkpoint[2][0] / step_2rank / checkpoint_steps:.2f}% of its run. Cheap "
              "enough at this size; what gathering costs is rank 0's memory (the whole grid once more), "
              "which collective parallel HDF5 would spare when a case outgrows one node.",
              "", "## The model", "",
              "Per fluid step on P ranks of one core: T(P) = (W / P)(1 + i) + m(P) L + s(P) (1 / B + k), "
              "with i the ranks' imbalance; the efficiency is (W / P) / T(P).",
              "", "| term | value | from |", "|---|---|---|",
              f"| a, core-seconds per cell update | {a_fit:.3e} | fitted here: 1 x 1 on the study grid |",
              f"| k, seconds per halo byte (packing and unpacking) | {k_fit:.3e} | fitted here: the "
              "2-rank packing and unpacking time per byte sent on the study grid |",
              f"| k on the device grid, for comparison | {halo_fits[g_dev]:.3e} | the same fit there |",
              f"| particle work, core-seconds per particle-step | "
              f"{w_particles / study['particles']:.3e} | `cloglb check cases/connected.toml`'s "
              f"calibrated cost ({study['particle_core_s_per_ms'] / steps_per_ms:.3e}, "
              "validation/speed_accuracy), for its mean "
              f"{study['particles']} particles in the device, times {machine_ratio:.3f}: a here over "
              f"the study's calibrated cost per cell update ({constants['per_cell']:.3e} s), as its "
              "machine differs from this one (assumed: the particles' work scales like the fluid's) |",
              f"| DEM part of it (every rank runs it whole) | {w_dem / study['particles']:.3e} "
              f"| {study['substeps']} sub-steps per fluid step x {constants['per_substep']:.3e} s "
              "(kPerSubstep, the same study), times the same ratio |",
              f"| L, network latency | {LATENCY_S * 1e6:.2f} us | assumed: {NETWORK_SOURCE} |",
              f"| B, network bandwidth | {BANDWIDTH_B_S / 1e9:.2f} GB/s | assumed: the same source |",
              f"| imbalance, fraction of the compute spent waiting | {imbalance:.3f} | fitted here: the "
              "2-rank halo time beyond packing over the rest of the step, on the study grid (kept "
              "the same at every rank count) |",
              f"| cores per node | {CORES_PER_NODE} | assumed; one rank per core |", "",
              "m(P) and s(P) are the messages and bytes of the rank with the largest block, as "
              "`cloglb check cases/connected-flow.toml --set domain.dx=0.625um --ranks P` reports "
              "them for the study grid: on average one exchange per step (the AA sweep exchanges "
              "before and after each odd step), 5 populations of 8 bytes per padded face cell, to "
              "both neighbours of each cut axis.",
              "", "t_ibm(P), the immersed boundary's messages, is counted from what the code sends "
              "(`ibm_messages` in this script): the forcing solve's "
              f"{3 + 2 * constants['solved_iterations']:.1f} reductions per step of one or two exact "
              f"sums ({EXACT_SUM_BYTES} bytes each, recursive doubling: log2 P rounds), the spheres' "
              "load and control-volume sums added up on their owners (per call an all-to-all of one "
              "count per rank, compact partial sums point to point from each block a sphere touches, "
              "an all-gather of 16 doubles a sphere), and "
              "across each cut face, for the spheres whose support reaches it (centre within R + 5 "
              f"cells), half of their {study['markers']} markers as ghosts in "
              f"{constants['solved_iterations'] + 2:.1f} shares and half of their "
              f"{study['support_cells']} support cells' moments. The halves and the reach are "
              "estimates of the geometry, not measured.", "",
              f"## The study's scene on a cluster ({SIMULATED_S} s simulated)", "",
              f"`cases/connected.toml`: {study['cells'][0]} x {study['cells'][1]} x {study['cells'][2]} "
              f"= {cells_study:.3g} cells, dt = {study['dt']:.4g} s, so {steps_total:.3g} fluid steps. "
              f"W = {w_step:.3f} core-seconds per step ({w_fluid:.3f} fluid, {w_particles:.3f} particles, "
              f"of which {w_dem:.2e} the DEM that every rank runs).",
              "", "| nodes | ranks | blocks | compute s/step | halo s/step | immersed boundary's "
              "messages s/step | efficiency | wall time | core-hours |",
              "|---|---|---|---|---|---|---|---|---|"]
    for x in projection:
        b = x["blocks"]
        lines.append(f"| {x['nodes']} | {x['ranks']} | {b[0]} x {b[1]} x {b[2]} | {x['t_comp']:.2e} | "
                     f"{x['t_halo']:.2e} | {x['t_ibm']:.2e} | {100 * x['efficiency']:.0f}% | "
                     f"{x['wall_h']:.3g} h | {x['core_h']:.3g} |")
    best = max((x for x in projection if x["efficiency"] >= 0.7), key=lambda x: x["nodes"],
               default=projection[0])
    lines += ["", "Reading:",
              f"- The scene costs {projection[0]['core_h']:.3g} core-hours on one node; the halo, the "
              "imbalance, the immersed boundary's messages and the replicated DEM keep "
              f"the efficiency at or above 70% up to {best['nodes']} nodes "
              f"({best['ranks']} ranks, blocks of about "
              f"{cells_study / best['ranks']:.0f} cells, an edge of "
              f"{(cells_study / best['ranks']) ** (1 / 3) / 8:.1f} particle diameters at 8 cells "
              f"each), where {SIMULATED_S} s take {best['wall_h']:.3g} h.",
              f"- The immersed boundary's messages outgrow the fluid's halo from "
              f"{next((x['nodes'] for x in projection if x['t_ibm'] > x['t_halo']), projection[-1]['nodes'])} "
              "node(s) on: they are mostly latency, the forcing solve's "
              f"{3 + 2 * constants['solved_iterations']:.1f} reductions over all ranks per step (its "
              "conjugate gradients' dot products) and the owner sums' collectives. A solve per group "
              "of spheres whose supports touch (independent systems) would need messages between "
              "neighbours only; the model says that is the next limit to lift.",
              f"- The replicated DEM costs {w_dem:.2e} s per step on every rank, "
              f"{100 * w_dem / w_step:.3f}% of one core's step: it alone would cap the speed-up "
              f"at {w_step / w_dem:.0f} ranks, so it is not what limits the projection.",
              "- What the model leaves out: an imbalance of the particles (they gather where the "
              "fouling happens, so some blocks force more markers than others); the immersed "
              "boundary's per-rank set-up (sorting every sphere's markers into owned and ghost, "
              "which every rank does for the spheres near its box); an imbalance that grows with "
              "the rank count (equal blocks around unequal "
              "pillars: the model keeps the 2-rank one); the node's memory bandwidth is taken as P times one core's, which a node's "
              "shared memory bandwidth does not give (the 1 x 2 row above shows what two threads "
              "get here). It charges the whole halo, although half of the exchanges overlap with the "
              "sweep: on a network that moves the messages during the sweep, the halo costs less.",
              "", "![scaling](scaling.png)", ""]
    with open(os.path.join(HERE, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
