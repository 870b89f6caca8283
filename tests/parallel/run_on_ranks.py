#!/usr/bin/python3
"""`cloglb run` on several ranks against the same run on one rank.

Reference: the one-rank run of the same case; tolerance: none. Every dataset of run.h5 (the
diagnostics' time series and the fouling events) and of checkpoint.h5 (the populations, gathered
to one grid, and the particles' and the coupling's state) must be bit-identical, so must the
particle files (the last .vtp frame, events.csv, trajectories.csv) byte for byte, and the last
VTK frame read through ParaView's own reader (the parallel .pvti index and its pieces) must equal
the one-rank .vti array for array. --require COLUMN makes sure the scene does what the test is
for: the column of the one-rank run's diagnostics must become nonzero (contacts, for a
collision). --threads T runs both with T OpenMP threads per rank (hybrid; passive waiting,
so that the oversubscribed cores of a small machine are not spent spinning). With --restart-on, the run
stops half-way on the first rank count and continues from its checkpoint on the second, and the
result must still be the one-rank run's to the bit.

usage: run_on_ranks.py CLOGLB MPIEXEC "FLAGS" WORKDIR NP CASE [--restart-on M] [--set k=v ...]
                       [--require COLUMN] [--threads T]
"""
import argparse
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np


def run(cmd, env=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"FAILED ({p.returncode}): {' '.join(cmd)}\n{p.stdout}\n{p.stderr}")
    return p


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
    return out


def same_bits(a, b):
    if isinstance(a, np.ndarray) and isinstance(b, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
    return a == b


def compare_h5(one, many, name, failures):
    a, b = datasets(one), datasets(many)
    if set(a) != set(b):
        failures.append(f"{name}: datasets differ: {sorted(set(a) ^ set(b))}")
    for key in sorted(set(a) & set(b)):
        if not same_bits(a[key], b[key]):
            failures.append(f"{name}: dataset {key} differs")
    return len(a)


VTK_CHECK = r"""
import sys
import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile
from vtk.util.numpy_support import vtk_to_numpy
# ParaView picks its reader by the extension: the image (.vti), the parallel image (.pvti)
one = servermanager.Fetch(OpenDataFile(sys.argv[1]))
many = servermanager.Fetch(OpenDataFile(sys.argv[2]))
assert many.GetClassName() == "vtkImageData", many.GetClassName()
assert one.GetExtent() == many.GetExtent(), (one.GetExtent(), many.GetExtent())
names = [one.GetCellData().GetArrayName(i) for i in range(one.GetCellData().GetNumberOfArrays())]
for n in names:
    a = vtk_to_numpy(one.GetCellData().GetArray(n))
    b = vtk_to_numpy(many.GetCellData().GetArray(n))
    assert a.shape == b.shape and a.tobytes() == b.tobytes(), n
print("vtk equal:", ", ".join(names), "over", one.GetNumberOfCells(), "cells")
"""


def compare_particle_files(one_dir, many_dir, failures):
    frames = sorted(f for f in os.listdir(one_dir) if f.startswith("particles_") and f.endswith(".vtp"))
    names = frames[-1:] + [f for f in ("events.csv", "trajectories.csv")
                           if os.path.exists(os.path.join(one_dir, f))]
    for name in names:
        other = os.path.join(many_dir, name)
        if not os.path.exists(other):
            failures.append(f"{name} was not written")
            continue
        with open(os.path.join(one_dir, name), "rb") as a, open(other, "rb") as b:
            if a.read() != b.read():
                failures.append(f"{name} differs")
    return names


def compare_vtk(one_dir, many_dir, failures):
    pvpython = shutil.which("pvpython")
    if not pvpython:
        print("pvpython not found: the VTK comparison is skipped")
        return
    frames = sorted(f for f in os.listdir(many_dir) if f.endswith(".pvti"))
    if not frames and not any(f.endswith(".vti") for f in os.listdir(one_dir)):
        return  # no fluid
    if not frames:
        failures.append("no .pvti frame was written")
        return
    last = frames[-1]
    script = os.path.join(many_dir, "vtk_check.py")
    with open(script, "w") as f:
        f.write(VTK_CHECK)
    p = subprocess.run([pvpython, "--force-offscreen-rendering", script,
                        os.path.join(one_dir, last.replace(".pvti", ".vti")),
                        os.path.join(many_dir, last)], capture_output=True, text=True)
    if p.returncode != 0:
        failures.append(f"ParaView reads the pieces differently: {p.stdout}{p.stderr}")
    else:
        print(p.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cloglb")
    ap.add_argument("mpiexec")
    ap.add_argument("flags")
    ap.add_argument("workdir")
    ap.add_argument("np", type=int)
    ap.add_argument("case")
    ap.add_argument("--restart-on", type=int, default=0)
    ap.add_argument("--half", default="")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--ranks-set", action="append", default=[],
                    help="a --set for the runs on several ranks only (domain.blocks)")
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per rank")
    ap.add_argument("--require", default="",
                    help="a diagnostics column that must become nonzero in the one-rank run")
    a = ap.parse_args()
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
    if a.threads > 1:
        env["OMP_WAIT_POLICY"] = "PASSIVE"
    sets = [x for s in a.set for x in ("--set", s)]
    ranks_sets = sets + [x for s in a.ranks_set for x in ("--set", s)]
    if os.path.exists(a.workdir):
        shutil.rmtree(a.workdir)
    one, many = os.path.join(a.workdir, "one"), os.path.join(a.workdir, "many")
    mpi = [a.mpiexec] + a.flags.split() + ["-x", "OMP_NUM_THREADS"]
    if a.threads > 1:
        mpi += ["-x", "OMP_WAIT_POLICY"]
    run([a.cloglb, "run", a.case, *sets, "--threads", str(a.threads), "--out", one], env)
    if a.require:
        column = datasets(os.path.join(one, "run.h5"))["diagnostics/" + a.require]
        if not np.any(column != 0):
            sys.exit(f"FAILED: the one-rank run's {a.require} stays zero: the scene misses its point")
    if a.restart_on:
        # to half-way on NP ranks, then on the other count from its checkpoint
        first = os.path.join(a.workdir, "first")
        run(mpi + ["-np", str(a.np), a.cloglb, "run", a.case, *ranks_sets,
                   "--set", f"run.end_time={a.half}", "--out", first], env)
        run(mpi + ["-np", str(a.restart_on), a.cloglb, "run", a.case, *sets, "--out", many,
                   "--restart", os.path.join(first, "checkpoint.h5")], env)
        what = f"{a.np} ranks to {a.half}, then {a.restart_on} ranks from its checkpoint"
    else:
        run(mpi + ["-np", str(a.np), a.cloglb, "run", a.case, *ranks_sets, "--out", many], env)
        what = f"{a.np} ranks" + (f" x {a.threads} threads" if a.threads > 1 else "")
    failures = []
    n = compare_h5(os.path.join(one, "run.h5"), os.path.join(many, "run.h5"), "run.h5", failures)
    m = 0
    if os.path.exists(os.path.join(one, "checkpoint.h5")):
        m = compare_h5(os.path.join(one, "checkpoint.h5"), os.path.join(many, "checkpoint.h5"),
                       "checkpoint.h5", failures)
    files = compare_particle_files(one, many, failures)
    if a.np > 1 or a.restart_on > 1:
        compare_vtk(one, many, failures)
    if failures:
        sys.exit("FAILED: " + what + " against one rank:\n  " + "\n  ".join(failures))
    print(f"{what}: {n} datasets of run.h5, {m} of checkpoint.h5 and {', '.join(files) or 'no particle files'} "
          "bit-identical to one rank")
    print("all passed")


if __name__ == "__main__":
    main()
