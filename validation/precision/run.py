#!/usr/bin/python3
"""The test suite with single-precision populations as the default storage.

Builds nothing: expects the `single` preset built (`cmake --preset single && cmake --build --preset
single`), in which every fluid that names no precision stores its populations in single
(CLOGLB_DEFAULT_PRECISION=single). Runs its `validation` and `unit` ctest labels with JUnit output
and writes validation/precision/report.md: which tests pass, the fouling-relevant groups the
default may only change for (coupling, lubrication and drainage, DLVO rest, restart) named test by
test, and the verdict. No tolerance is changed for it: the tests are the double build's.

Usage: /usr/bin/python3 validation/precision/run.py [--build-dir build/single] [--reuse]
  --reuse: read the JUnit files of the last run instead of running ctest again.
"""
import argparse
import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "validation", "common"))
import machine  # noqa: E402

# The groups the issue names, by test-name pattern (regular expressions on "Suite.Test").
FOULING_GROUPS = [
    ("coupling", r"^(CouplingInvariance|MomentumConservation|SphereArrayDrag|RotatingSphere|"
                 r"ShearRotation|TenCate|StepForce|GalileanInvariance|SubstepConvergence|"
                 r"ParticleExtremes|CoupledExtremes|ResolvedCoupling|ImmersedSpheres|"
                 r"SweepKernels)\."),
    ("lubrication and drainage", r"^(Lubrication|LubricationApproach|DrivenApproach|WetCollision|"
                                 r"GlideInShear)\."),
    ("DLVO rest", r"^(AdheredParticle|PressedPair)\."),
    ("restart", r"^Restart\.|RestoresBitForBit|RestartsBitForBit"),
]


def commit():
    r = subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True,
                       text=True)
    return r.stdout.strip() or "unknown"


def run_label(build_dir, label, junit):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    start = time.time()
    subprocess.run(["ctest", "--test-dir", build_dir, "-L", label, "-j2", "--output-junit", junit],
                   env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return time.time() - start


def read_junit(path):
    """[(name, status, seconds, message)] with status passed, failed, disabled or skipped."""
    out = []
    for case in ET.parse(path).getroot().iter("testcase"):
        name = case.get("name")
        status = case.get("status", "run")
        message = ""
        if case.find("failure") is not None or status == "fail":
            status = "failed"
            text = case.findtext("system-out") or ""
            lines = [l for l in text.splitlines() if "Failure" in l or "Expected" in l
                     or "Which is" in l or "actual" in l.lower() or "exceeds" in l]
            message = " ".join(l.strip() for l in lines[:4])[:300]
        elif status in ("disabled", "notrun") or case.find("skipped") is not None:
            status = "disabled" if status == "disabled" else "skipped"
        else:
            status = "passed"
        out.append((name, status, float(case.get("time", "0")), message))
    return out


MEMORY_TESTS = re.compile(r"^(Memory\.|Switches\.|app\.check_prints_memory)")
BOUND = re.compile(r"(?:[(<]|exceeds)\s*([0-9.]+)e-(\d+)")


def kind_of(name, message):
    """Why a test fails in single: it counts double storage's bytes, it bounds an error at
    double's round-off (a literal tolerance of 1e-8 or tighter in the failed assertion), it
    crashed, or otherwise (a physics result)."""
    if MEMORY_TESTS.search(name):
        return "counts the bytes of double storage"
    if not message:
        return "no assertion message: crashed or aborted (see the ctest log)"
    exponents = [int(m.group(2)) for m in BOUND.finditer(message)]
    if exponents and max(exponents) >= 8:
        return f"a bound at double's round-off (1e-{max(exponents)} or tighter)"
    return "physics"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build", "single"))
    ap.add_argument("--reuse", action="store_true")
    a = ap.parse_args()
    cache = open(os.path.join(a.build_dir, "CMakeCache.txt")).read()
    m = re.search(r"^CLOGLB_DEFAULT_PRECISION:STRING=(\w+)", cache, re.M)
    if not m or m.group(1) != "single":
        sys.exit(f"{a.build_dir} is not a single-precision build (CLOGLB_DEFAULT_PRECISION)")
    junit = {label: os.path.join(HERE, f"junit_{label}.xml") for label in ("validation", "unit")}
    walls = {}
    if not a.reuse:
        for label, path in junit.items():
            walls[label] = run_label(a.build_dir, label, path)
    results = {label: read_junit(path) for label, path in junit.items()}
    for label, path in junit.items():
        walls.setdefault(label, float(ET.parse(path).getroot().get("time", "0")))

    lines = ["# The test suite in single precision", ""]
    lines.append(
        "Written by `/usr/bin/python3 validation/precision/run.py`"
        + (" (`--reuse`: from the JUnit files of the run started "
           + ET.parse(junit["validation"]).getroot().get("timestamp", "?") + " UTC)"
           if a.reuse else "")
        + f", written {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} on "
        + machine.describe("1") + ", code at commit " + commit()
        + ". Build: the `single` preset (`cmake --preset single && "
        "cmake --build --preset single`), where a fluid that names no precision stores its "
        "populations in single (CLOGLB_DEFAULT_PRECISION=single); moments, forces, particles and "
        "every sum stay double. The tests and their tolerances are the double build's, unchanged; "
        "tests that set a precision themselves keep it (the kernel bit-identity tests run both).")
    lines.append("")
    for label in ("validation", "unit"):
        r = results[label]
        count = {s: sum(1 for x in r if x[1] == s) for s in ("passed", "failed", "disabled",
                                                             "skipped")}
        wall = f", {walls[label]:.0f} s on 2 jobs" if label in walls else ""
        lines.append(f"- `{label}` label: {count['passed']} passed, {count['failed']} failed, "
                     f"{count['disabled']} disabled (as in the double build){wall}.")
    lines.append("")
    lines.append("## Failures")
    lines.append("")
    failed = [(label, x) for label in ("validation", "unit") for x in results[label]
              if x[1] == "failed"]
    if not failed:
        lines.append("None.")
    else:
        lines.append("Kinds: a test that counts the bytes of double storage; a bound at double's "
                     "round-off, which single storage (relative round-off 6e-8 per population) "
                     "cannot meet by construction; a crash; or physics.")
        lines.append("")
        lines.append("| label | test | kind | what it reported |")
        lines.append("|---|---|---|---|")
        for label, (name, _, _, msg) in failed:
            lines.append(f"| {label} | `{name}` | {kind_of(name, msg)} | "
                         f"{msg.replace('|', '/') or '(see ctest log)'} |")
    lines.append("")
    lines.append("## The fouling-relevant tests")
    lines.append("")
    lines.append("| group | test | label | result |")
    lines.append("|---|---|---|---|")
    every_pass = True
    failing_relevant = []
    for group, pattern in FOULING_GROUPS:
        rx = re.compile(pattern)
        for label in ("validation", "unit"):
            for name, status, _, _ in results[label]:
                if rx.search(name) and status != "disabled":
                    lines.append(f"| {group} | `{name}` | {label} | {status} |")
                    every_pass = every_pass and status == "passed"
                    if status != "passed":
                        failing_relevant.append(f"`{name}`")
    lines.append("")
    lines.append("## Verdict")
    lines.append("")
    kinds = [kind_of(name, msg) for _, (name, _, _, msg) in failed]
    physics = sum(1 for k in kinds if k in ("physics",) or k.startswith("no assertion"))
    lines.append(f"Of the {len(failed)} failures, {sum(1 for k in kinds if k.startswith('a bound'))} "
                 f"bound an error at double's round-off, "
                 f"{sum(1 for k in kinds if k.startswith('counts'))} count double storage's bytes, "
                 f"and {physics} are physics results or crashes.")
    lines.append("")
    if every_pass and not failed:
        lines.append("Every test passes in single precision, the fouling-relevant ones included.")
    elif every_pass:
        lines.append("Every fouling-relevant test passes in single precision; the failures above are "
                     "elsewhere.")
    else:
        lines.append("Not every fouling-relevant test passes in single precision ("
                     + ", ".join(failing_relevant) + "), so the default storage stays double "
                     "(CLOGLB_DEFAULT_PRECISION=double); single remains the case option "
                     "`lbm.precision = \"single\"`.")
    with open(os.path.join(HERE, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
