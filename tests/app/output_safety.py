#!/usr/bin/python3
"""Nothing lost, nothing mixed, end to end: real cloglb processes, real signals, a real file-size
limit (RLIMIT_FSIZE needs no privilege, so CI can run it).

usage: output_safety.py CLOGLB CASE_DIR WORK_DIR TEST
  TEST: lock_and_sigterm | sigint_pure_dem | disk_full | corrupt_checkpoint | restart_message |
        sigkill_keeps_flushed
Each prints what it checked and exits 1 on the first failure.
"""
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time

cloglb, case_dir, work, test = sys.argv[1:5]
good = os.path.join(case_dir, "tests/app/good.toml")
dem = os.path.join(case_dir, "cases/dem-collisions.toml")


def fail(message):
    print("FAILED:", message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok:", message)


def folder(name):
    path = os.path.join(work, name)
    shutil.rmtree(path, ignore_errors=True)
    return path


def run(*args, limit=None):
    def set_limit():
        if limit:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    p = subprocess.run([cloglb, *args], capture_output=True, text=True, preexec_fn=set_limit)
    print(f"$ cloglb {' '.join(args)}\n-> exit {p.returncode}\n{p.stderr[-1500:]}")
    return p


def start(*args):
    return subprocess.Popen([cloglb, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def wait_for_lock(out, pid, timeout=60):
    """Until the run's lock file names its process (the run is past its setup)."""
    lock = os.path.join(out, ".cloglb.lock")
    end = time.time() + timeout
    while time.time() < end:
        if os.path.exists(lock) and f"process {pid} " in open(lock).read():
            time.sleep(0.5)  # into the time loop
            return
        time.sleep(0.05)
    fail(f"the run never took its lock {lock}")


def leftovers(out):
    return [f for f in os.listdir(out) if f.endswith(".tmp")]


def rows(csv):
    with open(csv) as f:
        return [line.split(",") for line in f.read().splitlines()[1:]]


def pvd_entries(path):
    return re.findall(r'file="([^"]+)"', open(path).read())


def lock_and_sigterm():
    out = folder("out-lock")
    # long enough to be stopped: 2e6 steps of the small channel, frames every 1000
    first = start("run", good, "--out", out, "--set", "run.steps=2000000",
                  "--set", 'output.vtk_interval="0.1 ms"',
                  "--set", 'output.checkpoint_interval="10 s"')
    wait_for_lock(out, first.pid)
    second = run("run", good, "--out", out, "--set", "run.steps=10")
    check(second.returncode == 5, "a second run on the same folder stops with exit 5")
    check(f"in use by another cloglb run (process {first.pid} on " in second.stderr,
          "... naming the process that holds the folder")
    time.sleep(1.0)
    first.send_signal(signal.SIGTERM)
    _, err = first.communicate(timeout=60)
    print(err[-1500:])
    check(first.returncode == 7, f"SIGTERM stops the run with exit 7 (got {first.returncode})")
    m = re.search(r"stopped by SIGTERM at step (\d+) of 2000000; continue with --restart (\S+)",
                  err)
    check(m is not None, "... saying where it stopped and how to continue")
    step, checkpoint = int(m.group(1)), m.group(2)
    check(os.path.exists(checkpoint), "... with a checkpoint at that step")
    d = rows(os.path.join(out, "diagnostics.csv"))
    check(len(d) >= 2 and int(float(d[-1][0])) == step,
          f"diagnostics.csv ends at the stopped step ({d[-1][0]})")
    check(os.path.exists(os.path.join(out, "run.h5")), "run.h5 is written")
    check(not leftovers(out), "no temporaries are left")
    frames_before = pvd_entries(os.path.join(out, "fluid.pvd"))
    check(len(frames_before) >= 2, f"fluid.pvd holds {len(frames_before)} frames")
    # continue in the same folder to 1000 steps past the stop: the series keeps its frames
    resumed = run("run", good, "--out", out, "--set", f"run.steps={step + 1000}",
                  "--set", 'output.vtk_interval="0.1 ms"',
                  "--set", 'output.checkpoint_interval="10 s"', "--restart", checkpoint)
    check(resumed.returncode == 0, "the stopped run continues from its checkpoint")
    frames_after = pvd_entries(os.path.join(out, "fluid.pvd"))
    check(frames_after[:len(frames_before)] == frames_before,
          f"the restarted series keeps every earlier frame ({len(frames_before)} of "
          f"{len(frames_after)})")
    check(len(frames_after) > len(frames_before), "... and adds its own")
    check(all(os.path.exists(os.path.join(out, f)) for f in frames_after),
          "every frame the series names exists")


def sigint_pure_dem():
    out = folder("out-sigint")
    p = start("run", dem, "--out", out, "--set", 'run.end_time="1 s"',
              "--set", 'output.vtk_interval="1 us"')
    wait_for_lock(out, p.pid)
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    print(err[-1500:])
    check(p.returncode == 7, f"SIGINT stops a pure-DEM run with exit 7 (got {p.returncode})")
    check("stopped by SIGINT" in err and "pure-DEM runs have no checkpoints yet" in err,
          "... saying so")
    t = rows(os.path.join(out, "trajectories.csv"))
    check(len(t) >= 8, f"trajectories.csv holds the {len(t)} rows recorded")
    check(len(rows(os.path.join(out, "diagnostics.csv"))) >= 2, "diagnostics.csv is written")
    check(not leftovers(out), "no temporaries are left")


def disk_full():
    out = folder("out-full")
    os.makedirs(out)
    p = run("run", good, "--out", out, "--set", "domain.cells=[30,60,20]",
            "--set", "run.steps=20", "--set", 'output.vtk_interval="1 us"', limit=60000)
    check(p.returncode == 5, f"a full disk stops the run with exit 5 (got {p.returncode})")
    check(re.search(r"cannot write '\S+/fluid_\d+\.vti': File too large", p.stderr) is not None,
          "... naming the frame that failed and the system's reason")
    check(not leftovers(out), "no temporaries are left")
    names = [f for f in os.listdir(out) if f.startswith("fluid_")]
    check(all(os.path.getsize(os.path.join(out, f)) > 0 for f in names),
          f"no truncated frame under a final name ({len(names)} frames complete)")
    check("The data files hold the run up to the last good step" in p.stderr
          and os.path.exists(os.path.join(out, "diagnostics.csv")),
          "the time series so far is written")


def checkpoint_of_20_steps(name):
    """Runs the small channel for 20 steps into a fresh folder; its checkpoint's path."""
    out = folder(name)
    p = run("run", good, "--out", out, "--set", "run.steps=20",
            "--set", "output.checkpoint_interval=1")
    check(p.returncode == 0, "a run writes its checkpoint")
    return os.path.join(out, "checkpoint.h5")


def corrupt_checkpoint():
    path = checkpoint_of_20_steps("out-corrupt")
    out = os.path.dirname(path)
    data = bytearray(open(path, "rb").read())
    data[len(data) // 2] ^= 0x10  # inside the populations
    damaged = os.path.join(out, "damaged.h5")
    open(damaged, "wb").write(bytes(data))
    r = run("run", good, "--out", folder("out-corrupt-restart"), "--restart", damaged)
    check(r.returncode == 5 and "corrupt checkpoint" in r.stderr,
          "a flipped bit is refused: exit 5, corrupt checkpoint")


def restart_message():
    checkpoint = checkpoint_of_20_steps("out-first")
    other = folder("out-second")
    r = run("run", good, "--out", other, "--restart", checkpoint, "--set", "run.max_mach=0.0001")
    check(r.returncode == 6, "the continued run goes unstable")
    check(f"The last good checkpoint is {checkpoint} (step 20)" in r.stderr,
          "... and names the checkpoint it continued from, which exists")
    check(not os.path.exists(os.path.join(other, "checkpoint.h5")),
          "(there is none in its own folder)")


def sigkill_keeps_flushed():
    out = folder("out-kill")
    p = start("run", good, "--out", out, "--set", "run.steps=2000000",
              "--set", 'output.flush_every="0.2 s"', "--set", "run.diagnostics_every=100")
    wait_for_lock(out, p.pid)
    time.sleep(2.0)
    p.kill()  # no handler runs: only what was flushed survives
    p.communicate(timeout=60)
    d = rows(os.path.join(out, "diagnostics.csv"))
    check(len(d) >= 3, f"a killed run keeps the {len(d)} diagnostics rows flushed before the kill")
    check(os.path.exists(os.path.join(out, "run.h5")), "... and run.h5")


{"sigkill_keeps_flushed": sigkill_keeps_flushed, "lock_and_sigterm": lock_and_sigterm, "sigint_pure_dem": sigint_pure_dem,
 "disk_full": disk_full, "corrupt_checkpoint": corrupt_checkpoint,
 "restart_message": restart_message}[test]()
print("all passed")
