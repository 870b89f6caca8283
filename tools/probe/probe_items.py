"""The probe's listed inputs and faults (each with the outcome it must get), and the reviewed
acceptances of the key sweep. Used by probe.py."""
import os
import re
import signal
import subprocess
import time

# Values the sweep may see accepted, with the reason that is not silent nonsense. A key alone
# stands for every swept value of it.
ACCEPTED = {
    ("run.progress_every", "1e300"): "the progress line only: it then never repeats",
    ("run.progress_every", "1e-300"): "the progress line is printed at most once per step",
    "run.diagnostics_every": "a count of steps: 0 or a huge number means no rows between start "
                             "and end, both of which are always recorded",
    ("output.vtk_interval", "0"): "documented: 0 = no VTK",
    ("output.vtk_interval", "1e300"): "frames at the start and the end only",
    ("output.vtk_interval", "1e-300"): "a frame every step (the user asked for it; check prints "
                                       "the frame count)",
    ("output.checkpoint_interval", "0"): "documented: 0 = none",
    ("output.checkpoint_interval", "1e300"): "one checkpoint at the end",
    ("output.checkpoint_interval", "1e-300"): "a checkpoint every step, as asked",
    ("output.flush_every", "1e300"): "the data files are still written at checkpoints and the end",
    ("output.flush_every", "1e-300"): "the data files at every step, as asked",
    ("initial.velocity", "0"): "fluid at rest",
    ("inlet.mean_velocity", "0"): "a closed inlet: the fluid at rest there (a wall that is a face "
                                  "of the inlet kind), a valid scene such as settling in a device",
    ("inlet.mean_velocity", "1e-300"): "a closed inlet to double precision",
    ("feed.volume_fraction", "1e-300"): "a feed that brings no particle: check prints its rate "
                                        "(about 0 over the run)",
    ("particles.poisson_ratio", "0"): "a valid material (cork-like); Hertz and Mindlin hold at 0",
    ("particles.poisson_ratio", "1e-300"): "0 to double precision",
    ("walls.poisson_ratio", "0"): "a valid material; Hertz and Mindlin hold at 0",
    ("walls.poisson_ratio", "1e-300"): "0 to double precision",
    ("particles.restitution", "1e-300"): "perfectly inelastic to double precision: the damping "
                                         "ratio tends to its finite critical value",
    ("walls.restitution", "1e-300"): "perfectly inelastic to double precision",
    ("fluid.reference_velocity", "0"): "the Mach check then uses the estimates alone",
    ("fluid.reference_velocity", "1e-300"): "the larger of it and the estimates is judged",
    ("outlet.pressure", "0"): "the reference pressure",
    ("outlet.pressure", "-1"): "-1 Pa relative: a lattice density deviation far inside the "
                               "bound that check enforces",
    ("outlet.pressure", "1e-300"): "zero to double precision",
    ("dem.gravity", "0"): "no gravity",
    ("particles.zeta_potential", "0"): "uncharged particles: no double-layer repulsion",
    ("particles.zeta_potential", "1e-300"): "uncharged to double precision",
    ("walls.zeta_potential", "0"): "uncharged walls",
    ("walls.zeta_potential", "1e-300"): "uncharged to double precision",
    ("particles.rolling_friction", "0"): "no rolling resistance (a documented choice)",
    ("particles.rolling_friction", "1e-300"): "no rolling resistance to double precision",
    ("walls.rolling_friction", "0"): "no rolling resistance",
    ("walls.rolling_friction", "1e-300"): "no rolling resistance to double precision",
    ("particles.friction", "0"): "frictionless contacts",
    ("particles.friction", "1e-300"): "frictionless to double precision",
    ("walls.friction", "0"): "frictionless walls",
    ("walls.friction", "1e-300"): "frictionless to double precision",
    ("dem.dlvo.hamaker", "0"): "no van der Waals attraction (double layer alone)",
    ("dem.dlvo.hamaker", "1e-300"): "no attraction to double precision",
    ("feed.seed", "0"): "any seed is valid",
    ("feed.seed", "-1"): "any seed is valid (taken as its 64-bit pattern)",
    ("analysis.speed_window", "0"): "documented: 0 = instantaneous speed",
    ("analysis.speed_window", "1e-300"): "the instantaneous speed",
    ("analysis.collision_window", "0"): "no transition counts as collision-assisted",
    ("analysis.collision_window", "1e-300"): "none counts as collision-assisted",
}


def items(root, work, run, cloglb):
    good = os.path.join(root, "tests", "app", "good.toml")
    dem = os.path.join(root, "cases", "dem-collisions.toml")
    flow = os.path.join(root, "cases", "connected-flow.toml")
    demo = os.path.join(root, "cases", "connected-demo.toml")
    bad_inlet = os.path.join(root, "tests", "app", "bad_cases", "mach_too_high.toml")

    def expect(argv, code, pattern, **kw):
        got, out, seconds, mb = run(argv, **kw)
        line = " ".join(out.strip().splitlines()[-2:])[-240:]
        ok = got == code and re.search(pattern, out, re.S) is not None
        return ok, f"exit {got}: {line}"

    def case_check(text, code, pattern):
        path = os.path.join(work, "probe_case.toml")
        with open(path, "w") as f:
            f.write(text)
        return expect(["check", path], code, pattern)

    def positions(content, code, pattern):
        csv = os.path.join(work, "positions.csv")
        if os.path.isdir(csv):
            os.rmdir(csv)
        elif os.path.exists(csv):
            os.remove(csv)
        if content is None:
            os.makedirs(csv, exist_ok=True)
        else:
            with open(csv, "wb") as f:
                f.write(content)
        # the DEM scene with its particles read from the file
        with open(dem) as f:
            text = re.sub(r"(positions|velocities) = \[.*?\]\]\n", "", f.read(), flags=re.S)
        case = os.path.join(work, "positions_case.toml")
        with open(case, "w") as f:
            f.write(text.replace("[particles]\n", f'[particles]\nfile = "{csv}"\n'))
        return expect(["check", case], code, pattern)

    def i01():
        """two runs given the same --out: the second stops (exit 5) naming the first's process"""
        out = os.path.join(work, "same-out")
        first = subprocess.Popen([cloglb, "run", good, "--out", out, "--set", "run.steps=2000000"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        lock = os.path.join(out, ".cloglb.lock")
        for _ in range(400):
            if os.path.exists(lock) and f"process {first.pid} " in open(lock).read():
                break
            time.sleep(0.05)
        result = expect(["run", dem, "--out", out], 5,
                        rf"in use by another cloglb run \(process {first.pid} on")
        first.send_signal(signal.SIGTERM)
        first.wait(timeout=60)
        return result

    def i02():
        """SIGTERM: the run finishes its step, writes its data files and exits 7"""
        out = os.path.join(work, "sigterm")
        p = subprocess.Popen([cloglb, "run", good, "--out", out, "--set", "run.steps=2000000"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        time.sleep(2.0)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        ok = p.returncode == 7 and "stopped by SIGTERM" in err and os.path.exists(
            os.path.join(out, "diagnostics.csv"))
        return ok, f"exit {p.returncode}: {err.strip().splitlines()[-1][-200:]}"

    def i03():
        """a full disk (RLIMIT_FSIZE) during VTK output: exit 5 naming the frame, no temporaries"""
        out = os.path.join(work, "full")
        ok, got = expect(["run", good, "--out", out, "--set", "domain.cells=[30,60,20]", "--set",
                          "run.steps=20", "--set", 'output.vtk_interval="1 us"'], 5,
                         r"cannot write '\S+\.vti': File too large", limit_bytes=60000)
        left = [f for f in os.listdir(out) if ".tmp" in f]
        return ok and not left, got + (f"; left: {left}" if left else "")

    def i04():
        """a checkpoint with one flipped bit: exit 5, corrupt checkpoint"""
        out = os.path.join(work, "flip")
        run(["run", good, "--out", out, "--set", "run.steps=20", "--set",
             "output.checkpoint_interval=1"])
        data = bytearray(open(os.path.join(out, "checkpoint.h5"), "rb").read())
        data[len(data) // 2] ^= 4
        damaged = os.path.join(out, "damaged.h5")
        open(damaged, "wb").write(bytes(data))
        return expect(["run", good, "--out", os.path.join(work, "flip2"), "--restart", damaged],
                      5, "corrupt checkpoint")

    def box(size, span):
        def item():
            code, out, seconds, mb = run(["check", dem, "--set", f'domain.dx="{size}"'])
            ok = code == 0 and "check: ok" in out and mb < 200
            return ok, f"exit {code}, {mb:.0f} MB peak, {seconds:.1f} s"
        item.__doc__ = (f"a DEM-only case with 4 particles in a {span} box: checked in bounded "
                        "memory, no crash")
        return item

    def i05():
        """run.end_time = 1e300 s: exit 3 naming the key, no overflowed step count"""
        return expect(["check", flow, "--set", 'run.end_time="1e300 s"'], 3, "run.end_time")

    def i06():
        """dem.dt = 1e-300 s in a DEM case: exit 3, the step count bounded"""
        return expect(["check", dem, "--set", 'dem.dt="1e-300 s"'], 3, "DEM steps of dem.dt")

    def i07():
        """run.end_time = 1e-30 s: exit 3 (below one step), not a run of zero steps"""
        return expect(["check", flow, "--set", 'run.end_time="1e-30 s"'], 3, "from one step")

    def i08():
        """resolved particles at 2 cells per diameter: exit 4, too coarse"""
        return expect(["check", demo, "--set", 'domain.dx="2.5 um"'], 4, "too coarse to resolve")

    def i09():
        """--threads 100000: exit 2 with the valid range"""
        return expect(["run", good, "--threads", "100000"], 2, "--threads")

    def i10():
        """bench dem --steps abc: exit 2"""
        return expect(["bench", "dem", "--steps", "abc"], 2, "--steps")

    def i11():
        """bench lbm --size 100000: exit 2"""
        return expect(["bench", "lbm", "--size", "100000"], 2, "--size")

    def i12():
        """check /dev/zero: exit 3 after a bounded read"""
        return expect(["check", "/dev/zero"], 3, "larger than 16 MiB")

    def i13():
        """positions CSV with a NaN row: exit 3 naming line and column"""
        return positions(b"x,y,z\n1e-5,1e-5,1e-5\nnan,2e-5,2e-5\n", 3, r"line 3 column 1")

    def i14():
        """positions CSV without a header: exit 3, the header missing (no particle dropped)"""
        return positions(b"1e-5,1e-5,1e-5\n2e-5,2e-5,2e-5\n", 3, "header line is missing")

    def i15():
        """positions CSV cell 1e-5abc: exit 3"""
        return positions(b"x,y,z\n1e-5abc,1e-5,1e-5\n", 3, r"line 2 column 1")

    def i16():
        """positions CSV cell '10 um' (units in a CSV of metres): exit 3"""
        return positions(b"x,y,z\n10 um,1e-5,1e-5\n", 3, r"line 2 column 1")

    def i17():
        """positions CSV empty, header-only, a folder: errors, never 0 particles and ok"""
        results = [positions(b"", 3, "."), positions(b"x,y,z\n", 3, "no particles"),
                   positions(None, 3, "is a folder")]
        return all(r[0] for r in results), "; ".join(r[1] for r in results)

    def i18():
        """positions CSV with a NUL byte: the message is not cut at the NUL"""
        return positions(b"x,y,z\n1e-5,\x001e-5,1e-5\n", 3, r"line 2 column 2.*\S")

    def i19():
        """fluid.reference_velocity below the inlet's speed: the larger is judged (exit 4)"""
        return expect(["check", bad_inlet, "--set", 'fluid.reference_velocity="1 mm/s"'], 4,
                      "Mach")

    def i20():
        """a pure-DEM particle at 50 m/s: check judges v dt against the radius (exit 4)"""
        return expect(["check", dem, "--set", 'particles.velocities[0]=["50 m/s",0,0]'], 4,
                      "per DEM step")

    def i21():
        """output.data_files = [] without VTK: the closing line says no files were written"""
        return expect(["run", good, "--out", os.path.join(work, "nofiles"), "--set",
                       "output.data_files=[]"], 0, "no files written")

    def i22():
        """--set particles.positions[0]=...: applied (the moved particle is judged)"""
        return expect(["check", dem, "--set", "particles.positions[0]=[1,1,1]"], 4,
                      r"particle 0 at \(1, 1, 1\) m is outside")

    def i23():
        """a quoted top-level key "lbm.magic" = 5 in a case file: refused, not ignored"""
        with open(good) as f:
            text = '"lbm.magic" = 5\n' + f.read()
        return case_check(text, 3, "a quoted key")

    def i24():
        """lbm.magic = 1e300: refused (the odd rate vanishes), valid (0, 1]"""
        return expect(["check", good, "--set", "lbm.magic=1e300"], 3, r"lbm.magic")

    def i25():
        """a restart keeps the earlier VTK frames in fluid.pvd"""
        out = os.path.join(work, "frames")
        # a first run of 20 steps with a checkpoint, continued to 40 in the same folder
        run(["run", good, "--out", out, "--set", "run.steps=20", "--set",
             'output.vtk_interval="1 us"', "--set", 'output.checkpoint_interval="2 us"'])
        run(["run", good, "--out", out, "--set", "run.steps=40", "--set",
             'output.vtk_interval="1 us"', "--set", 'output.checkpoint_interval="2 us"',
             "--restart", os.path.join(out, "checkpoint.h5")])
        frames = re.findall(r'file="fluid_(\d+)', open(os.path.join(out, "fluid.pvd")).read())
        ok = [int(f) for f in frames] == list(range(0, 41, 10))
        return ok, f"frames at steps {', '.join(frames)}"

    found = [v for k, v in sorted(locals().items()) if re.fullmatch(r"i\d\d", k)]
    return found[:4] + [box("1 cm", "0.2 m"), box("500 um", "1 cm"), box("200 um", "4 mm")] + found[4:]
