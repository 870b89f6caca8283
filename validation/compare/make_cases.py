#!/usr/bin/env python3
"""Writes cases/compare/: each device's demo case twice, resolved and unresolved, at identical
conditions (device, flow, materials, DLVO, feed, run length): the pair differs only in the
coupling, the cell size (with tau, for the same lattice Mach number) and the names; and
cases/compare/full/: the same pairs of the study-scale cases (cases/{device}.toml: the study's
pores, feed and 100 ms), for distributed runs (validation/compare/run.py --scale full).

The unresolved case takes the study's cell size. The study gives neither its device's size nor
its cell size, only 50,000-100,000 mesh elements; over the default connected device's bounding
volume (140 x 260 x 20 um, cases/connected.toml) that count means cells of
(7.28e5 um^3 / 1e5)^(1/3) = 1.9 um to (7.28e5 / 5e4)^(1/3) = 2.4 um, below the 5 um diameter.
The study-scale devices' lengths are multiples of 2 um, which is their unresolved cell (91,000
cells); the demo devices' are multiples of 2.5 um, theirs (2 cells per diameter). `cloglb check`
prints the same derivation for any case. tau keeps the resolved twin's lattice Mach number:
dt / dx = (tau - 1/2) dx / (3 nu) equal, so tau_u = 1/2 + (tau_r - 1/2) dx_r / dx_u.

  make_cases.py           write the twelve cases
  make_cases.py --check   exit 1 if a written case differs from what this script writes
"""
import pathlib
import re
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEVICES = ["straight", "connected", "staggered"]
# per scale: the source case, the unresolved cell and tau (1/2 + 1.5 x (5/6) / 2.5 = 1 and
# 1/2 + 0.3 x 0.625 / 2 = 0.59375), the folder
SCALES = {
    "demo": {"source": "{device}-demo.toml", "dx": "2.5 um", "tau": "1.0", "folder": "compare"},
    "full": {"source": "{device}.toml", "dx": "2 um", "tau": "0.59375", "folder": "compare/full"},
}
HEADER = {
    "resolved": "# {device} device, resolved: cases/{source} as it is (written by\n"
                "# validation/compare/make_cases.py; its unresolved twin is {device}-unresolved.toml).\n",
    "unresolved": "# {device} device, unresolved: cases/{source} with the study's CFD-DEM (volume-averaged\n"
                  "# fluid, Koch-Hill drag, divided volume fraction) in cells of {dx}, the size the study's\n"
                  "# 50,000-100,000 elements imply, at tau = {tau} (the resolved twin's lattice Mach number)\n"
                  "# (validation/compare/make_cases.py, which writes this file; its resolved twin is\n"
                  "# {device}-resolved.toml).\n",
}


def variant(device, method, scale):
    sc = SCALES[scale]
    source = sc["source"].format(device=device)
    text = (ROOT / "cases" / source).read_text()
    name = f"compare-{device}-{method}" + ("" if scale == "demo" else f"-{scale}")
    tau_r = tomllib.loads(text)["lbm"]["tau"]
    text = re.sub(r'^name = ".*"$', f'name = "{name}"', text, count=1, flags=re.M)
    text = re.sub(r'^directory = ".*"$', f'directory = "out/{name}"', text, count=1, flags=re.M)
    if method == "unresolved":
        text = re.sub(r'^dx = "[^"]*"(\s*#.*)?$', f'dx = "{sc["dx"]}"', text, count=1, flags=re.M)
        # the resolved case's lattice Mach number (dt/dx equal), so that weak compressibility
        # (the density varies with the pressure drop in lattice units, dt^2/dx^2) is the same in
        # both; at tau = 2 the coarse demo lattice's density varies 9 times more and its clean
        # pressure drop takes milliseconds to build up
        text = re.sub(r'^tau = [0-9.]+(\s*#.*)?$', f'tau = {sc["tau"]}', text, count=1, flags=re.M)
        text = re.sub(r'^method = "resolved"$', 'method = "unresolved"', text, count=1, flags=re.M)
        text = text.replace("resolved colloids", "unresolved colloids", 1)
    return HEADER[method].format(device=device, source=source, dx=sc["dx"], tau=sc["tau"]) + text, tau_r


def um(value):
    number, unit = value.split()
    assert unit == "um", value
    return float(number)


def differences(a, b, path=""):
    """Keys whose values differ between two parsed cases."""
    out = []
    for key in sorted(set(a) | set(b)):
        here = f"{path}.{key}" if path else key
        if isinstance(a.get(key), dict) and isinstance(b.get(key), dict):
            out += differences(a[key], b[key], here)
        elif a.get(key) != b.get(key):
            out.append(here)
    return out


def main():
    check = "--check" in sys.argv
    stale = []
    for scale, sc in SCALES.items():
        folder = ROOT / "cases" / sc["folder"]
        folder.mkdir(exist_ok=True)
        for device in DEVICES:
            parsed = {}
            for method in ("resolved", "unresolved"):
                text, tau_r = variant(device, method, scale)
                path = folder / f"{device}-{method}.toml"
                parsed[method] = tomllib.loads(text)
                if check:
                    if not path.exists() or path.read_text() != text:
                        stale.append(str(path.relative_to(ROOT)))
                else:
                    path.write_text(text)
            allowed = {"case.name", "case.description", "output.directory", "domain.dx",
                       "coupling.method", "lbm.tau"}
            extra = set(differences(parsed["resolved"], parsed["unresolved"])) - allowed
            if extra:
                print(f"{scale} {device}: the pair differs in {sorted(extra)}", file=sys.stderr)
                return 1
            # the same lattice Mach number: (tau - 1/2) dx equal
            r, u = parsed["resolved"], parsed["unresolved"]
            mach_r = (r["lbm"]["tau"] - 0.5) * um(r["domain"]["dx"])
            mach_u = (u["lbm"]["tau"] - 0.5) * um(u["domain"]["dx"])
            if abs(mach_u / mach_r - 1) > 1e-3:
                print(f"{scale} {device}: tau does not keep the lattice Mach number "
                      f"({mach_u:.4g} against {mach_r:.4g})", file=sys.stderr)
                return 1
    if stale:
        print("stale (run validation/compare/make_cases.py): " + ", ".join(stale), file=sys.stderr)
        return 1
    print("cases/compare: %d pairs at %d scales, identical but for coupling, cell size, tau and names"
          % (len(DEVICES), len(SCALES)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
