#!/usr/bin/python3
"""Two equal spheres in a periodic box: the box correction of their approach resistance, at
creeping flow, independent of the solver.

The driven approach onto a held sphere (tests/coupling/test_driven_approach.cpp, a periodic
cube of 8 a) and the two-sphere static approach (tests/coupling/test_lubrication_approach.cpp,
a periodic box of 12 x 12 x 24 a) put a pair with equal and opposite forces F, -F into a periodic
box. The pair's images are force dipoles; at the pair they make a straining flow that pushes the
spheres apart. To the first reflection:
  1. dm: the difference of the images' velocities at the two centres along the line, per unit
     force, times 6 pi mu a, from the periodic Stokeslet of Hasimoto (1959) summed by Ewald's
     splitting (the k = 0 mode excluded: a force-free box), each image pair as two point forces at
     the centres;
  2. D: the pair's actual force dipole (the deviatoric first moment of its tractions, by the
     boundary integrals of validation/approach/two_walls.py) over the point forces' F d: near
     contact the force passes through the gap and the pair's far field fades, D ~ h;
  3. 1 - A: the close pair's response to the images' strain E across it, a free pair separating
     at (1 - A) E d (Batchelor & Green 1972), from the force on the pair held in the flow against
     its approach resistance B. By reciprocity D = 1 - A (the table shows it to four digits);
  4. the pushed sphere's lambda = F / (6 pi mu a v), v the relative speed, in the box:
     1 / lambda_box = 1 / lambda + 2 (1 - A) D dm, lambda = B / 2 = (X11A - X12A) / 2 (the pair's
     symmetric approach, Brenner's two-sphere series halved).
Checks (main): the periodic sum's self term against Hasimoto's -2.8373 a / L, independent of the
splitting width; B against Brenner's two-sphere series; 1 - A against its far field (Batchelor &
Green: A = 5/r^3 - 8/r^5 + 25/r^6 - ...). Against the resolved pair (IBM alone, 8 cells per
diameter): in the 12 x 12 x 24 a box at 4 a the resolved excess is 7.6% (the two-sphere test's box
correction), here 7.3%; in the 8 a cube at 0.5 a the resolved pair resists 9-10% more than the
unbounded one at 8 and 12 cells per diameter (validation/approach/box_effect.md), here 7.4%, with
the resolved pair's own error at 0.5 a about +1% (the two-sphere test with this correction). Used
by validation/approach/reference.py for the held-sphere test's reference.

Run: /usr/bin/python3 validation/approach/pair_in_a_periodic_box.py
"""
import os
import sys

import numpy as np
from scipy import integrate, special

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import two_walls as bim  # noqa: E402


# --- 1. the periodic Stokeslet (mu = 1) -------------------------------------------------------

def _phi(k, sigma):
    """The long-range share of the Stokeslet in Fourier space; (1 + x) exp(-x) has no k^2 term,
    so the short-range rest decays faster than any power in real space."""
    x = 0.5 * (k * sigma) ** 2
    return (1 + x) * np.exp(-x)


def _long_range_free(r_vec, sigma):
    """Inverse transform of (I - k k / k^2) phi(k) / k^2 at r: a I + b2 r r / r^2 + b1 / r (I - r r /
    r^2) with radial integrals of spherical Bessel functions."""
    kmax = 12 / sigma
    r = np.linalg.norm(r_vec)
    c = 1 / (2 * np.pi ** 2)
    if r < 1e-12:
        return c * 2 / 3 * integrate.quad(lambda k: _phi(k, sigma), 0, kmax)[0] * np.eye(3)
    j = special.spherical_jn
    a = c * integrate.quad(lambda k: _phi(k, sigma) * j(0, k * r), 0, kmax, limit=400)[0]
    b1 = -c * integrate.quad(lambda k: _phi(k, sigma) * j(1, k * r) / k, 0, kmax, limit=400)[0]
    b2 = -c * integrate.quad(lambda k: _phi(k, sigma) * j(1, k * r, derivative=True), 0, kmax,
                             limit=400)[0]
    e = r_vec / r
    P = np.outer(e, e)
    return a * np.eye(3) + b2 * P + b1 / r * (np.eye(3) - P)


def _oseen(r_vec):
    r = np.linalg.norm(r_vec)
    e = r_vec / r
    return (np.eye(3) + np.outer(e, e)) / (8 * np.pi * r)


def images(r_vec, box, sigma=None, n_k=6, n_real=2):
    """The periodic Stokeslet at r less the free one (the images' velocity per unit force at r
    from a force at 0), box = (Lx, Ly, Lz); at r = 0 the self term."""
    box = np.asarray(box, float)
    sigma = sigma or box.min() / 5
    out = np.zeros((3, 3))
    V = box.prod()
    # modes out to the same |k| in every direction
    nx, ny, nz = (int(np.ceil(n_k * L / box.min())) for L in box)
    for i in range(-nx, nx + 1):
        for j in range(-ny, ny + 1):
            for l in range(-nz, nz + 1):
                if i == j == l == 0:
                    continue
                k = 2 * np.pi * np.array([i, j, l]) / box
                kk = k @ k
                out += (np.eye(3) - np.outer(k, k) / kk) * _phi(np.sqrt(kk), sigma) / kk * np.cos(
                    k @ r_vec)
    out /= V
    at_origin = np.linalg.norm(r_vec) < 1e-12
    for i in range(-n_real, n_real + 1):
        for j in range(-n_real, n_real + 1):
            for l in range(-n_real, n_real + 1):
                if i == j == l == 0:
                    out -= _long_range_free(r_vec, sigma)  # the free Stokeslet itself left out
                    continue
                x = r_vec + np.array([i, j, l]) * box
                out += _oseen(x) - _long_range_free(x, sigma)
    return out


def image_push(h, box, a=1.0):
    """dm: the images' velocity difference between the centres along the line (z), per unit
    force on sphere 1 (and its opposite on sphere 2), times 6 pi mu a."""
    d = np.array([0.0, 0.0, 2 * a + h])
    return 6 * np.pi * a * (images(np.zeros(3), box)[2, 2] - images(d, box)[2, 2])


# --- 2. the close pair in a straining flow (axisymmetric boundary integrals) ----------------

def _pair_mesh(h, a, n):
    zc = a + h / 2
    th = bim._graded(np.sqrt(a * h) / a, np.pi, n)
    upper = lambda t: (zc - a * np.cos(t), a * np.sin(t), np.full_like(t, a))
    lower = lambda t: (-zc + a * np.cos(t), a * np.sin(t), np.full_like(t, a))
    els = [bim._Element(upper, th[i], th[i + 1], True) for i in range(n)]
    els += [bim._Element(lower, th[i], th[i + 1], False) for i in range(n)]
    return els


def pair(h, a=1.0, n=120):
    """(B, 1 - A, dipole) at gap h: B = F / (6 pi mu a U) of each sphere approaching the other at
    U; the free pair's separation speed in the straining flow u = E (-s/2, z) over E d; and the
    approaching pair's force dipole (its deviatoric part, D_zz - D_ss of the first moment of the
    tractions about the midpoint) over the point forces' F d: the images see the pair through it."""
    els = _pair_mesh(h, a, n)
    M, (cz, cs), nodes = bim.system(els)
    upper = np.array([e.on_sphere for e in els])
    rhs = np.zeros(2 * len(els))
    rhs[0::2] = np.where(upper, -1.0, 1.0)  # approaching: the upper sphere moves down
    q = np.linalg.solve(M, rhs)
    F = bim.axial_force(q, nodes, np.nonzero(upper)[0])
    B = F / (6 * np.pi * a)
    qz, qs, qw = nodes
    d_zz = 2 * np.pi * sum(q[2 * j] * (qw[j] * qs[j] * qz[j]).sum() for j in range(len(els)))
    d_ss = np.pi * sum(q[2 * j + 1] * (qw[j] * qs[j] ** 2).sum() for j in range(len(els)))
    dipole = (d_zz - d_ss) / (F * (2 * a + h))
    rhs = np.zeros(2 * len(els))
    rhs[0::2] = -cz          # held in the flow: the disturbance cancels it on both surfaces
    rhs[1::2] = 0.5 * cs
    F_E = bim.axial_force(np.linalg.solve(M, rhs), nodes, np.nonzero(upper)[0])
    return abs(B), 2 * F_E / (6 * np.pi * a * B * (2 * a + h)), dipole


def lambda_in_box(h, box, a=1.0):
    """(lambda, lambda_box, 1 - A, dm, dipole) of the pushed sphere at gap h in the periodic box:
    lambda = F / (6 pi mu a v) with v the relative speed, so the images change 1 / lambda by
    twice the velocity difference they make at each sphere per unit force."""
    B, one_minus_A, dipole = pair(h, a)
    lam = B / 2
    dm = image_push(h, box, a)
    return lam, 1 / (1 / lam + 2 * one_minus_A * dipole * dm), one_minus_A, dm, dipole


# the static two-sphere test's box and gaps (tests/coupling/test_lubrication_approach.cpp)
STATIC_TEST_BOX = (12, 12, 24)
STATIC_TEST_GAPS = (4.0, 2.0, 1.0, 0.5, 0.25, 0.1, 0.05, 0.02, 0.01)


def write_table():
    """validation/reference/pair_in_a_periodic_box.csv: the static two-sphere test's reference in
    its box, B_box = 1 / (1 / B + (1 - A) D dm) (B normalised by each sphere's speed)."""
    import csv
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "reference",
                       "pair_in_a_periodic_box.csv")
    with open(out, "w", newline="") as f:
        f.write("# Two equal spheres approaching each other at +-U in a periodic box: B = F / (6 pi "
                "mu a U), unbounded (Brenner 1961, here by boundary integrals) and in the box with\n"
                "# the first reflection of the pair's periodic images. Written by "
                "validation/approach/pair_in_a_periodic_box.py.\n")
        w = csv.writer(f)
        w.writerow(["box_x_over_a", "box_y_over_a", "box_z_over_a", "gap_over_a", "B",
                    "one_minus_A", "dipole_over_F_d", "image_push", "B_in_box"])
        for h in STATIC_TEST_GAPS:
            B, oma, dip = pair(h)
            dm = image_push(h, STATIC_TEST_BOX)
            w.writerow(list(STATIC_TEST_BOX) + [h] + ["%.8f" % x for x in (
                B, oma, dip, dm, 1 / (1 / B + oma * dip * dm))])
    print("wrote", os.path.relpath(out))


def main():
    from reference import brenner_pair
    write_table()
    print("Hasimoto's self term -2.8373 a / L, here (L = 8 a):",
          ", ".join(f"{6 * np.pi * images(np.zeros(3), (8, 8, 8), sigma=s)[0, 0]:.6f}"
                    for s in (8 / 6, 8 / 4)), f"(reference {-2.8373 / 8:.6f})")
    print("| h/a | B (here) | Brenner two spheres | 1 - A | far field 1 - A | dipole / F d |"
          " dm, cube 8 a | lambda_box / lambda, cube 8 a | box 12 x 12 x 24 a |")
    print("|---|---|---|---|---|---|---|---|---|")
    for h in (4.0, 2.0, 1.0, 0.5, 0.2, 0.1, 0.01, 0.0014):
        r = 2 + h
        far = 1 - (5 / r ** 3 - 8 / r ** 5 + 25 / r ** 6)
        lam, lb, oma, dm, dip = lambda_in_box(h, (8, 8, 8))
        _, lb2, _, _, _ = lambda_in_box(h, (12, 12, 24))
        print(f"| {h} | {2 * lam:.5f} | {float(brenner_pair(h)):.5f} | {oma:.4f} | {far:.4f} | "
              f"{dip:.4f} | {dm:+.4f} | {lb / lam:.4f} | {lb2 / lam:.4f} |")


if __name__ == "__main__":
    main()
