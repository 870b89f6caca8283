#!/usr/bin/python3
"""Quasi-static references for the driven approach tests (tests/coupling/test_driven_approach.cpp),
computed from the published formulas alone, independently of the solver:

1. driven_approach_quasistatic.csv - a sphere pushed by a constant force F at vanishing Stokes and
   Reynolds numbers moves at v = F / (6 pi mu a lambda(h)), so the time from gap h1 to h2 is
   t = (6 pi mu a^2 / F) * integral of lambda over h/a. Tabulated: that integral per interval.
   - sphere-wall: Brenner's (1961) exact series for the approach to a plane, plus the excess of the
     test's second wall (height H = 6 a) over one wall, by the boundary-integral method of
     validation/approach/two_walls.py (+1.5% at 0.5 a, +0.02 in lambda near contact). Left out: the
     sideways periodic images of the test's 8 a x 8 a box, screened exponentially by the two walls
     (doubling the box's width moves the resolved lambda at 0.5 a by -0.45%,
     validation/approach/box_effect.md). The superposition of both walls' series used before
     over-counts the far wall five-fold at 0.5 a: the near wall screens the sphere's far field;
   - sphere onto an equal sphere held by its inertia (10^6 times heavier) in the test's periodic
     cube: no external force holds the fluid, so in the periodic steady state (reached within a
     few percent of the run) the two spheres' hydrodynamic forces cancel, F2 = -F. With the
     resistances R11 = R22 and R12 = R21 of the pair in a uniform stream U, F1 + F2 = 0 gives
     U = v1 / 2: relative to the fluid the spheres approach each other symmetrically at +-v1/2,
     and F = 6 pi mu a (X11A - X12A) v1 / 2. So lambda = (X11A - X12A) / 2, Brenner's (1961)
     two-sphere series halved; with the periodic images of the pair's force dipole to the first
     reflection (validation/approach/pair_in_a_periodic_box.py: Hasimoto's periodic Stokeslet by
     Ewald sums, the pair's dipole and its response to the images' strain, 1 - A, by boundary
     integrals): +7.3% at 0.5 a, +3.8% at 0.2 a, +0.3% at 0.01 a in the 8 a cube. It reproduces
     the resolved pair's box effect in the two-sphere test's 12 x 12 x 24 a box at 4 a within
     0.3% (7.3% against 7.6%); in the cube at 0.5 a the resolved pair resists 9-10% more than
     the unbounded one (validation/approach/box_effect.md), the 1% of its own error at that gap
     included. (Held
     by an external force in an unbounded fluid it would be X11A; near contact the two agree, at
     0.5 a X11A is 1.24 times larger.) X11A = the mean of Brenner's two-sphere approach and
     Stimson & Jeffery's (1926) two spheres moving together (exact series in bispherical
     coordinates), checked here against Jeffrey & Onishi's near-contact form
     1/(4 xi) + (9/40) ln(1/xi) + 0.9954 and Stimson & Jeffery's 0.645 at contact.
2. dlvo_crossing.csv - the same push with DLVO on (the study's Table 1: A = 1.4e-20 J, 0.1 M,
   zeta -37 mV particle, -23 mV wall and other particle, 298.15 K, eps_r 78.5, Hamaker eqs 7-8 and
   the linear-superposition double layer eq 9 with the force held constant below D_int = 0.4 nm):
   the secondary minimum and the barrier, the largest repulsion between them, the push (2.5 times
   it) and the time from the secondary minimum to the barrier,
   t = integral over h from barrier to minimum of c(h) / (F - F_DLVO(h)),
   c(h) = 6 pi mu a lambda(max(h, floor)), the floor being the solver's least lubrication gap
   (the DLVO contact gap, 0.4 nm).

Run: /usr/bin/python3 validation/approach/reference.py   (writes into validation/reference/)
"""
import csv
import os
import sys

import mpmath as mp
import numpy as np

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
OUT = os.path.join(HERE, "..", "reference")

BOX_HEIGHT_OVER_A = 6  # the sphere-wall box of the tests
INTERVALS = [0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.0028, 0.0014]  # gap / a


def series(alpha, term):
    s = mp.mpf(0)
    for n in range(1, 100000):
        k = 2 * n + 1
        t = mp.mpf(n * (n + 1)) / ((2 * n - 1) * (2 * n + 3)) * term(n, k, alpha)
        s += t
        if n > 5 and abs(t) < mp.mpf("1e-22") * abs(s):
            break
    return mp.mpf(4) / 3 * mp.sinh(alpha) * s


def brenner_wall(delta):
    """Sphere approaching a plane wall, gap delta a."""
    al = mp.acosh(1 + delta)
    half = mp.mpf(1) / 2
    return series(al, lambda n, k, a: (2 * mp.sinh(k * a) + k * mp.sinh(2 * a)) /
                  (4 * mp.sinh((n + half) * a) ** 2 - (k * mp.sinh(a)) ** 2) - 1)


def brenner_pair(gap):
    """Two equal spheres approaching each other, gap (full) gap a: X11A - X12A."""
    al = mp.acosh(1 + gap / 2)
    half = mp.mpf(1) / 2
    return series(al, lambda n, k, a: (4 * mp.cosh((n + half) * a) ** 2 + (k * mp.sinh(a)) ** 2) /
                  (2 * mp.sinh(k * a) - k * mp.sinh(2 * a)) - 1)


def stimson_jeffery(gap):
    """Two equal spheres moving together along their line of centres: X11A + X12A."""
    al = mp.acosh(1 + gap / 2)
    half = mp.mpf(1) / 2
    return series(al, lambda n, k, a: 1 - (4 * mp.sinh((n + half) * a) ** 2 - (k * mp.sinh(a)) ** 2) /
                  (2 * mp.sinh(k * a) + k * mp.sinh(2 * a)))


def x11a(gap):
    return (brenner_pair(gap) + stimson_jeffery(gap)) / 2


CUBE_OVER_A = 8  # the held-sphere test's periodic cube


def _pair_images():
    """The change of 1 / lambda by the pair's periodic images in the test's cube, 2 (1 - A) D dm
    (validation/approach/pair_in_a_periodic_box.py), interpolated in ln(h) from boundary-integral
    and Ewald solutions; below the table it falls as h^2 (1 - A and the dipole D both go as h)."""
    from scipy.interpolate import CubicSpline
    import pair_in_a_periodic_box as pp
    gaps = np.geomspace(1e-3, 0.6, 13)
    table = []
    for g in gaps:
        _, one_minus_A, dipole = pp.pair(g)
        table.append(2 * one_minus_A * dipole * pp.image_push(g, (CUBE_OVER_A,) * 3))
    spline = CubicSpline(np.log(gaps), table)

    def change(delta):
        delta = float(delta)
        if delta < gaps[0]:
            return table[0] * (delta / gaps[0]) ** 2
        return float(spline(np.log(delta)))
    return gaps, table, change


IMAGE_GAPS, IMAGE_TABLE, pair_images = _pair_images()


def held_in_periodic_box(gap):
    """The pushed sphere onto the inertia-held one in the test's periodic cube:
    (X11A - X12A) / 2 with the first reflection of the pair's periodic images."""
    return 1 / (1 / (brenner_pair(gap) / 2) + pair_images(gap))


def _second_wall_excess():
    """The excess interpolated in ln(h) from a table of boundary-integral solutions."""
    from scipy.interpolate import CubicSpline
    import two_walls
    gaps = np.geomspace(1e-4, 0.6, 17)
    excess = [two_walls.excess_of_second_wall(g, BOX_HEIGHT_OVER_A) for g in gaps]
    spline = CubicSpline(np.log(gaps), excess)
    return gaps, excess, lambda delta: float(spline(np.log(float(delta))))


EXCESS_GAPS, EXCESS_TABLE, second_wall_excess = _second_wall_excess()


def wall_in_box(delta):
    return brenner_wall(delta) + second_wall_excess(delta)


def integral(f, lo, hi):
    # the integrands grow like 1/delta: integrate in ln(delta)
    return mp.quad(lambda s: f(mp.e ** s) * mp.e ** s, [mp.log(lo), mp.log(hi)])


# --- DLVO (independent of src/dem/dlvo.cpp) ---
E_CHARGE, K_B, EPS0, N_A = 1.602176634e-19, 1.380649e-23, 8.8541878128e-12, 6.02214076e23
HAMAKER, IONIC, T, EPS_R = 1.4e-20, 100.0, 298.15, 78.5
ZETA_P, ZETA_W, D_INT = -37e-3, -23e-3, 0.4e-9
MU, RADIUS, PUSH_FACTOR, FLOOR = 1e-3, 2.5e-6, 2.5, 0.4e-9
KAPPA = mp.sqrt(2 * N_A * E_CHARGE ** 2 * IONIC / (EPS0 * EPS_R * K_B * T))


def z_constant(psi1, psi2):
    th = K_B * T / E_CHARGE
    return 64 * mp.pi * EPS0 * EPS_R * th ** 2 * mp.tanh(psi1 / (4 * th)) * mp.tanh(psi2 / (4 * th))


def energy(D, wall):
    a = mp.mpf(RADIUS)
    if wall:
        vdw = -HAMAKER / 6 * (a / D + a / (D + 2 * a) + mp.log(D / (D + 2 * a)))
        return vdw + a * z_constant(ZETA_P, ZETA_W) * mp.exp(-KAPPA * D)
    d = D + 2 * a
    vdw = -HAMAKER / 6 * (2 * a * a / (d * d - 4 * a * a) + 2 * a * a / (d * d) +
                          mp.log((d * d - 4 * a * a) / (d * d)))
    return vdw + a / 2 * z_constant(ZETA_P, ZETA_P) * mp.exp(-KAPPA * D)


def force(D, wall):
    """Repulsive > 0, held constant below D_int."""
    return -mp.diff(lambda x: energy(x, wall), max(D, mp.mpf(D_INT)))


def wells(wall):
    grid = [mp.mpf(10) ** (-9.6 + 0.01 * k) for k in range(200)]  # 0.25 nm .. 25 nm
    E = [energy(D, wall) for D in grid]
    ib = max(range(len(grid)), key=lambda k: E[k])
    isec = min(range(ib, len(grid)), key=lambda k: E[k])
    def root(f, k):  # bracketed by the grid's neighbours of the extremum
        return mp.findroot(f, (grid[k - 1], grid[k + 1]), solver="anderson")

    return root(lambda x: force(x, wall), ib), root(lambda x: force(x, wall), isec)


def crossing(wall):
    barrier, secondary = wells(wall)
    grid = [barrier + (secondary - barrier) * k / 400 for k in range(401)]
    k_max = max(range(len(grid)), key=lambda k: force(grid[k], wall))
    f_max = mp.findroot(lambda x: mp.diff(lambda y: force(y, wall), x),
                        (grid[k_max - 1], grid[k_max + 1]), solver="anderson")
    max_rep = force(f_max, wall)
    push = PUSH_FACTOR * max_rep

    def c(h):
        g = max(h, mp.mpf(FLOOR)) / RADIUS
        lam = wall_in_box(g) if wall else held_in_periodic_box(g)
        return 6 * mp.pi * MU * RADIUS * lam

    t = mp.quad(lambda h: c(h) / (push - force(h, wall)), [barrier, f_max, secondary])
    return barrier, secondary, max_rep, push, t


def main():
    assert abs(stimson_jeffery(mp.mpf("1e-6")) - 0.645) < 1e-3
    xi = mp.mpf("1e-3")
    asym = 1 / (4 * xi) + mp.mpf(9) / 40 * mp.log(1 / xi) + mp.mpf("0.9954")
    assert abs(x11a(xi) / asym - 1) < 1e-4, (x11a(xi), asym)
    rows = []
    for geometry, lam in (("wall", wall_in_box), ("sphere", held_in_periodic_box)):
        for hi, lo in zip(INTERVALS, INTERVALS[1:]):
            rows.append([geometry, hi, lo, mp.nstr(integral(lam, lo, hi), 12),
                         mp.nstr(lam(mp.mpf(lo)), 12)])
    with open(os.path.join(OUT, "driven_approach_quasistatic.csv"), "w", newline="") as f:
        f.write("# Quasi-static time per interval of a sphere pushed by a constant force F, in units "
                "of 6 pi mu a^2 / F:\n# the integral of lambda(h/a) d(h/a) from gap_to to gap_from;"
                " lambda_to = lambda at gap_to.\n# wall: Brenner (1961) plus the second wall's "
                "excess at height 6a (boundary integrals, validation/approach/two_walls.py); sphere onto the "
                "inertia-held sphere in the periodic cube of 8a: (X11A - X12A) / 2, Brenner's (1961) "
                "two-sphere series halved, with the first reflection of the pair's periodic images "
                "(validation/approach/pair_in_a_periodic_box.py).\n# Written by validation/approach/reference.py.\n")
        w = csv.writer(f)
        w.writerow(["geometry", "gap_from_over_a", "gap_to_over_a", "time_integral", "lambda_to"])
        w.writerows(rows)
    import two_walls
    with open(os.path.join(OUT, "sphere_between_two_walls.csv"), "w", newline="") as f:
        f.write("# A sphere moving along the normal of two no-slip walls a height H apart, at gap h "
                "from one of them: lambda = Brenner (1961) + the second wall's excess\n# (boundary "
                "integrals, validation/approach/two_walls.py): the spline table of the driven "
                "approach's box (H = 6a) and the gaps of validation/approach/box_effect.\n"
                "# Written by validation/approach/reference.py.\n")
        w = csv.writer(f)
        w.writerow(["height_over_a", "gap_over_a", "lambda_one_wall", "excess_of_second_wall",
                    "lambda_two_walls"])
        table = [(BOX_HEIGHT_OVER_A, g, e) for g, e in zip(EXCESS_GAPS, EXCESS_TABLE)]
        table += [(H, g, two_walls.excess_of_second_wall(g, H)) for H in (6, 12) for g in (0.5, 0.2)]
        for H, g, e in table:
            one = brenner_wall(mp.mpf(g))
            w.writerow([H, f"{g:.6g}", mp.nstr(one, 10), f"{e:.6f}", mp.nstr(one + e, 10)])
    with open(os.path.join(OUT, "dlvo_crossing.csv"), "w", newline="") as f:
        f.write("# Time from the DLVO secondary minimum to the barrier under a constant push of "
                f"{PUSH_FACTOR} times the largest repulsion between them, a = {RADIUS} m, mu = {MU} "
                "Pa s, Table 1 at 0.1 M,\n# least lubrication gap 0.4 nm, force constant below "
                "0.4 nm. Written by validation/approach/reference.py.\n")
        w = csv.writer(f)
        w.writerow(["geometry", "barrier_gap_m", "secondary_gap_m", "max_repulsion_N", "push_N",
                    "crossing_time_s"])
        for geometry in ("wall", "sphere"):
            b, s, m, p, t = crossing(geometry == "wall")
            w.writerow([geometry] + [mp.nstr(x, 10) for x in (b, s, m, p, t)])
            print(geometry, "barrier", mp.nstr(b, 4), "secondary", mp.nstr(s, 4), "max repulsion",
                  mp.nstr(m, 4), "push", mp.nstr(p, 4), "time", mp.nstr(t, 6))
    for r in rows:
        print(*r)


if __name__ == "__main__":
    main()
