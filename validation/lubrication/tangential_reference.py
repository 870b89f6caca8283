#!/usr/bin/python3
"""Exact resistance of a sphere near a plane wall for motion parallel to it, by the bipolar-
coordinate series of O'Neill (1964, Mathematika 11:67, translation) and Dean & O'Neill (1963,
Mathematika 10:13, rotation about an axis parallel to the wall), in the form Goldman, Cox &
Brenner (1967, Chem. Eng. Sci. 22:637) give them: with cosh(alpha) = 1 + h/a, the coefficients
A_n solve a tridiagonal system; force and torque are sums over them. Writes
validation/reference/sphere_wall_tangential.csv, the reference of the tangential lubrication
switch's calibration (validation/lubrication/calibrate_tangential.cpp):

  f_tt  force on a sphere translating at U, not rotating:        F = 6 pi mu a U f_tt
  g_tt  torque on it:                                            T = 6 pi mu a^2 U g_tt
  f_rr  force on a sphere rotating at Omega, not translating:    F = 6 pi mu a^2 Omega f_rr
  g_rr  torque on it:                                            T = 6 pi mu a^3 Omega g_rr

all as magnitudes (the force opposes the translation, the torque the rotation; the force on the
rotating sphere points along Omega x n, n the wall normal into the fluid, the torque on the
translating sphere along n x U). Lorentz reciprocity makes g_tt = f_rr.

Checks printed by running it (no arguments):
  - the near-contact asymptotes of Goldman, Cox & Brenner (1967) with O'Neill & Stewartson's
    constants: f_tt = 8/15 ln(a/h) + 0.9588, g_rr = 4/3 (2/5 ln(a/h) + 0.3817),
    f_rr = 2/15 ln(a/h) - 0.2526 (GCB's torque normalised by 8 pi mu, here by 6 pi mu: x 4/3);
  - the far field, the method of reflections (Faxen; Happel & Brenner 1965):
    f_tt = 1 / (1 - 9/16 s + 1/8 s^3 - 45/256 s^4 - 1/16 s^5), s = a / (a + h);
  - the reciprocity g_tt = f_rr and convergence in the number of terms.
It also gives the glide speed of a free sphere in shear near contact (free_sphere_in_shear), the
reference of tests/coupling/test_glide_in_shear.cpp, beside Goldman, Cox & Brenner's limiting
form, which shares its leading term but differs in the next (8% at h/a = 1.4e-3).
"""
import csv
import math
import os
import sys

import numpy as np


def _terms(alpha):
    return max(200, int(60.0 / alpha))


def _solve(alpha, rhs_of_n, N):
    """A_1..A_N of the tridiagonal system shared by both motions (A_0 = A_{N+1} = 0)."""
    n = np.arange(1, N + 1, dtype=float)
    m = np.arange(0, N + 2, dtype=float)
    k = (m + 0.5) / np.tanh((m + 0.5) * alpha) - 1.0 / np.tanh(alpha)  # k_0 .. k_{N+1}
    km1, k0, kp1 = k[0:N], k[1:N + 1], k[2:N + 2]  # k_{n-1}, k_n, k_{n+1}
    ca = (2 * n - 1) * km1 - (2 * n - 3) * k0
    cb = (2 * n + 5) * k0 - (2 * n + 3) * kp1
    lower = ca * (n - 1) / (2 * n - 1)
    diag = -ca * n / (2 * n + 1) - cb * (n + 1) / (2 * n + 1)
    upper = cb * (n + 2) / (2 * n + 3)
    # banded solve (Thomas algorithm: the system is diagonally dominant)
    d = rhs_of_n(n)
    c = np.zeros(N)
    b = diag.copy()
    x = np.zeros(N)
    c[0] = upper[0] / b[0]
    d = d.copy()
    d[0] = d[0] / b[0]
    for i in range(1, N):
        den = b[i] - lower[i] * c[i - 1]
        c[i] = upper[i] / den if i < N - 1 else 0.0
        d[i] = (d[i] - lower[i] * d[i - 1]) / den
    x[N - 1] = d[N - 1]
    for i in range(N - 2, -1, -1):
        x[i] = d[i] - c[i] * x[i + 1]
    return x, k


def _sums(alpha, A, k, extra_E, extra_C):
    """E_n, C_n, B_n, D_n for n = 0 .. N-1 and the force and torque sums."""
    N = len(A)
    Ap = np.concatenate(([0.0], A, [0.0]))  # Ap[n] = A_n, n = 0..N+1
    n = np.arange(0, N, dtype=float)
    An, Anm1, Anp1 = Ap[0:N], np.concatenate(([0.0], Ap[0:N - 1])), Ap[1:N + 1]
    Anm1 = np.where(n >= 2, Anm1, 0.0)
    kn = k[0:N]
    E = extra_E(n) + kn * (n - 1) * n / (2 * n - 1) * Anm1 - kn * (n + 1) * (n + 2) / (2 * n + 3) * Anp1
    C = np.where(n >= 1, -2 * kn * ((n - 1) / (2 * n - 1) * Anm1 - An + (n + 2) / (2 * n + 3) * Anp1), 0.0)
    C = C + np.where(n >= 1, extra_C(n), 0.0)
    B = np.where(n >= 1, (n - 1) * Anm1 - (2 * n + 1) * An + (n + 2) * Anp1, 0.0)
    D = -0.5 * (n - 1) * n * Anm1 + 0.5 * (n + 1) * (n + 2) * Anp1
    cth = 1.0 / np.tanh(alpha)
    force_sum = np.sum(E + n * (n + 1) * C)
    ea = np.exp(-(2 * n + 1) * alpha)
    torque_sum = np.sum((2 + ea) * (n * (n + 1) * (2 * An + C * cth) - (2 * n + 1 - cth) * E) +
                        (2 - ea) * (n * (n + 1) * B * cth - (2 * n + 1 - cth) * D))
    return force_sum, torque_sum


def translation(h_over_a, N=None):
    """(f_tt, g_tt) of a sphere translating parallel to the wall (O'Neill 1964)."""
    alpha = math.acosh(1.0 + h_over_a)
    N = N or _terms(alpha)
    r2 = math.sqrt(2.0)
    A, k = _solve(alpha, lambda n: r2 * (2 / np.tanh((n + 0.5) * alpha) - 1 / np.tanh((n - 0.5) * alpha)
                                         - 1 / np.tanh((n + 1.5) * alpha)), N)
    fs, ts = _sums(alpha, A, k,
                   lambda n: 2 * r2 * np.exp(-(n + 0.5) * alpha) / np.sinh((n + 0.5) * alpha),
                   lambda n: 0.0 * n)
    sh = math.sinh(alpha)
    f = r2 / 6.0 * sh * fs
    g = ts * sh * sh / (12 * r2) * 4.0 / 3.0
    return abs(f), abs(g)


def rotation(h_over_a, N=None):
    """(f_rr, g_rr) of a sphere rotating about an axis parallel to the wall (Dean & O'Neill 1963)."""
    alpha = math.acosh(1.0 + h_over_a)
    N = N or _terms(alpha)
    r2 = math.sqrt(2.0)
    sh = math.sinh(alpha)

    def L(n):
        return -1 / r2 * (np.exp(-(n - 0.5) * alpha) / (2 * n - 1) - np.exp(-(n + 1.5) * alpha) / (2 * n + 3))

    def rhs(n):
        inner = ((2 * n + 1) ** 2 * (math.exp(alpha) / (2 * n - 1) + math.exp(-alpha) / (2 * n + 3))
                 / np.sinh((n + 0.5) * alpha) - (2 * n - 1) / np.sinh((n - 0.5) * alpha)
                 - (2 * n + 3) / np.sinh((n + 1.5) * alpha))
        return -r2 * np.exp(-(n + 0.5) * alpha) / ((2 * n + 1) * sh) * inner

    A, k = _solve(alpha, rhs, N)
    fs, ts = _sums(alpha, A, k,
                   lambda n: (r2 * (2 * n + 1) * np.exp(-(n + 0.5) * alpha) - L(n) / sh)
                   / np.sinh((n + 0.5) * alpha),
                   lambda n: 4 * L(n) / sh / np.sinh((n + 0.5) * alpha))
    f = -r2 / 6.0 * sh * sh * fs
    g = (1 - ts * sh ** 3 / (4 * r2)) / 3.0 * 4.0 / 3.0
    return abs(f), abs(g)


GAPS = [1e-3, 1.406e-3, 2e-3, 5e-3, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.375, 0.5,
        0.625, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0]


def table():
    rows = []
    for h in GAPS:
        ftt, gtt = translation(h)
        frr, grr = rotation(h)
        rows.append((h, ftt, gtt, frr, grr))
    return rows


def interpolate(h_over_a, column):
    """A column (1: f_tt, 2: g_tt, 3: f_rr, 4: g_rr) at any gap, computed directly."""
    t = translation(h_over_a)
    r = rotation(h_over_a)
    return (None, t[0], t[1], r[0], r[1])[column]


# The force and torque on a sphere held in contact with a wall in a linear shear flow of rate
# gamma (O'Neill 1968, Chem. Eng. Sci. 23:1293): F = 6 pi mu a (a + h) gamma F_S,
# T = 4 pi mu a^3 gamma T_S, taken at contact for the small gaps where they are used.
F_S, T_S = 1.7005, 0.9440


def free_sphere_in_shear(h_over_a):
    """U / (gamma a) of a force- and torque-free sphere at gap h in shear along a wall, from the
    balance of the resistances above with the shear's force and torque:
      -f_tt U + f_rr a Omega + (1 + h/a) a gamma F_S = 0,
       f_rr U - g_rr a Omega + 2/3 a gamma T_S = 0."""
    f_tt, g_tt = translation(h_over_a)
    f_rr, g_rr = rotation(h_over_a)
    return ((1 + h_over_a) * F_S + 2 / 3 * g_tt * T_S / g_rr) / (f_tt - f_rr * g_tt / g_rr)


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "reference",
                       "sphere_wall_tangential.csv")
    rows = table()
    with open(out, "w", newline="") as f:
        f.write("# Sphere near a plane wall, motion parallel to it: O'Neill (1964) translation,\n"
                "# Dean & O'Neill (1963) rotation, series as in Goldman, Cox & Brenner (1967).\n"
                "# Written by validation/lubrication/tangential_reference.py; do not edit.\n"
                "# F = 6 pi mu a U f_tt, T = 6 pi mu a^2 U g_tt (translating at U);\n"
                "# F = 6 pi mu a^2 Omega f_rr, T = 6 pi mu a^3 Omega g_rr (rotating at Omega).\n")
        w = csv.writer(f)
        w.writerow(["h_over_a", "f_tt", "g_tt", "f_rr", "g_rr"])
        for r in rows:
            w.writerow([f"{r[0]:.6g}"] + [f"{x:.8f}" for x in r[1:]])
    print(f"wrote {os.path.relpath(out)}")
    print("h/a      f_tt     asym/exact  faxen/exact  g_rr    asym/exact  f_rr   asym/exact  g_tt/f_rr-1")
    for h, ftt, gtt, frr, grr in rows:
        la = math.log(1 / h)
        a_ftt = 8 / 15 * la + 0.9588
        a_grr = 4 / 3 * (0.4 * la + 0.3817)
        a_frr = 2 / 15 * la - 0.2526
        s = 1 / (1 + h)
        fax = 1 / (1 - 9 / 16 * s + s ** 3 / 8 - 45 / 256 * s ** 4 - s ** 5 / 16)
        print(f"{h:<8.4g} {ftt:8.5f} {a_ftt / ftt:8.4f} {fax / ftt:11.4f} {grr:9.5f} {a_grr / grr:8.4f}"
              f" {frr:8.5f} {a_frr / frr:8.4f} {gtt / frr - 1:12.2e}")
    print("free sphere in shear near contact, U / (gamma a): from the resistances above and O'Neill's "
          "shear force and torque, against Goldman, Cox & Brenner's limiting form "
          "0.7431 / (0.6376 - 0.200 ln(h/a)) (its leading term in 1/ln(a/h) is the same, 3.7155 / ln(a/h))")
    for h in (1e-8, 1e-5, 1e-3, 1.406e-3, 1e-2):
        u = free_sphere_in_shear(h)
        g = 0.7431 / (0.6376 - 0.2 * math.log(h))
        print(f"  h/a = {h:<9.4g} {u:.4f}  limiting form {g:.4f}  ratio {u / g:.4f}")
    for h in (1e-3, 0.1, 1.0):
        n = _terms(math.acosh(1 + h))
        print(f"convergence at h/a = {h}: f_tt {translation(h, 2 * n)[0] / translation(h)[0] - 1:.1e}, "
              f"g_rr {rotation(h, 2 * n)[1] / rotation(h)[1] - 1:.1e}")


if __name__ == "__main__":
    sys.exit(main())
