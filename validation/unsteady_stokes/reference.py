#!/usr/bin/python3
"""Velocity of a sphere at rest in quiescent fluid when a constant force F is switched on at t = 0:
the unsteady Stokes solution with added mass and the Basset history force (Basset 1888; e.g.
Kim & Karrila, Microhydrodynamics, 1991, ch. 6; Landau & Lifshitz, Fluid Mechanics, sec. 24).
In the Laplace domain the force balance

    m_p s v(s) = F/s - 6 pi mu R v(s) (1 + R sqrt(s/nu)) - (1/2) m_f s v(s)

gives, in units of U = F / (6 pi mu R) and T = R^2 / nu, with gamma = rho_p / rho_f,

    v(s) = 1 / (s (1 + sqrt(s) + (2/9)(gamma + 1/2) s)),

inverted here by the fixed Talbot method (Abate & Valko 2004) in double precision. Checked
against both asymptotes, which come from the formula alone: with c = (2/9)(gamma + 1/2),
v = t/c - t^(3/2) / (c^2 Gamma(5/2)) + O(t^2) at early times (the force over particle mass plus
added mass, then the Basset force) and v -> 1 - 1/sqrt(pi t) late; and the Talbot sums at 24
and 32 nodes agree to 1e-8.
Writes validation/reference/unsteady_stokes_step_force.csv.

    /usr/bin/python3 validation/unsteady_stokes/reference.py
"""
import math
import os

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "..", "reference", "unsteady_stokes_step_force.csv")


def talbot(F, t, M=32):
    r = 2 * M / (5 * t)
    theta = np.arange(1, M) * math.pi / M
    cot = 1 / np.tan(theta)
    s = r * theta * (cot + 1j)
    sigma = theta + (theta * cot - 1) * cot
    total = 0.5 * F(r + 0j).real * math.exp(r * t)
    total += np.sum((np.exp(t * s) * F(s) * (1 + 1j * sigma)).real)
    return r / M * total


def velocity(gamma, t):
    inertia = 2.0 / 9.0 * (gamma + 0.5)
    return talbot(lambda s: 1 / (s * (1 + np.sqrt(s) + inertia * s)), t)


times = np.concatenate([np.linspace(0.002, 0.02, 10), np.linspace(0.025, 0.5, 96), np.linspace(0.55, 5, 90)])
gammas = [1.0, 1.05]
for g in gammas:  # the asymptotes
    inertia = 2.0 / 9.0 * (g + 0.5)
    t0 = 1e-5
    early = velocity(g, t0) / (t0 / inertia - t0 ** 1.5 / (inertia ** 2 * math.gamma(2.5)))
    late = velocity(g, 1e4) / (1 - 1 / math.sqrt(math.pi * 1e4))
    assert abs(early - 1) < 1e-4 and abs(late - 1) < 1e-4, (g, early, late)
    # the Talbot sum converged: 24 and 32 nodes agree
    assert all(abs(talbot(lambda s: 1 / (s * (1 + np.sqrt(s) + inertia * s)), t, 24) - velocity(g, t)) < 1e-8
               for t in times)
with open(out, "w") as f:
    f.write("# Sphere under a constant force switched on at t = 0 in quiescent fluid (unsteady Stokes,\n")
    f.write("# added mass and Basset force). v in units of F/(6 pi mu R), t in units of R^2/nu,\n")
    f.write("# gamma = rho_p/rho_f. Written by validation/unsteady_stokes/reference.py.\n")
    f.write("gamma,t_nu_over_R2,v_over_stokes\n")
    for g in gammas:
        for t in times:
            f.write(f"{g},{t:.6g},{velocity(g, t):.8f}\n")
print("wrote", os.path.normpath(out))
