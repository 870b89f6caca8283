#!/usr/bin/python3
"""A sphere moving along the normal of two parallel plane walls, at creeping flow: its resistance
lambda = F / (6 pi mu a U) by an axisymmetric boundary-integral method, independent of the solver.

Why: the driven approach onto a wall runs in a box between two walls (height H), and no published
formula covers that geometry at every gap. Superposing each wall's Brenner (1961) series counts the
far wall as if it saw the sphere alone, but the near wall screens the sphere's far field, so the
superposition over-counts the far wall five-fold at 0.5 a in a 6 a box.

Method (Pozrikidis 1992, "Boundary integral and singularity methods for linearized viscous flow",
ch. 2 and 6): the flow is the single-layer potential u(x) = 1/(8 pi mu) int S(x - y) q(y) dS(y)
of the free-space Stokeslet S_ij = delta_ij / r + r_i r_j / r^3 over the sphere and over both
walls, each wall a no-slip disk of radius R in unbounded fluid (a single layer on a thin plate
carries the jump of traction across it). Between two walls the disturbance of a normal motion
decays exponentially with the distance along the walls, so a disk of R = 30 a is the infinite
wall to within the table's digits (checked below by doubling R). Axisymmetry reduces S to ring
kernels: the azimuthal integrals cos^n(phi) / r^m in closed form with complete elliptic integrals
(direct Gauss quadrature where the ring is far from the axis relative to its distance).
Piecewise-constant densities on meridian elements graded towards the gap on the scale
sqrt(2 a h); collocation at element midpoints; the self and near elements integrated with a
u^2 substitution towards the nearest point, which removes the logarithmic singularity.

Checks (main): one wall against Brenner's exact series (1e-5 at 0.1 a, 2e-3 at 0.01 a); the
excess of two walls over one (the quantity used) against a finer mesh and a larger disk.

Run: /usr/bin/python3 validation/approach/two_walls.py
"""
import numpy as np
import scipy.special as sp

_GAUSS = {n: np.polynomial.legendre.leggauss(n) for n in (6, 32, 48)}
_x48, _w48 = _GAUSS[48]
_PHI = 0.5 * np.pi * (_x48 + 1)   # [0, pi]; the integrands are even in phi
_WPHI = np.pi * _w48              # doubled weights: the integral over [0, 2 pi]


def _ring_integrals(dz, s, s0):
    """int_0^{2 pi} cos^n(phi) / r^m dphi for (m, n) = (1,0), (3,0), (1,1), (3,1), (3,2), with
    r^2 = A - B cos(phi), A = dz^2 + s^2 + s0^2, B = 2 s s0."""
    A = dz**2 + s**2 + s0**2
    B = 2 * s * s0
    D = dz**2 + (s - s0)**2            # A - B without cancellation (the singular direction)
    m = np.where(A + B > 0, 2 * B / np.where(A + B > 0, A + B, 1), 0.0)
    A, B, D, m = np.broadcast_arrays(A, B, D, m)
    out = [np.empty(A.shape) for _ in range(5)]
    close = m >= 0.3
    if close.any():
        a, b, d, mm = A[close], B[close], D[close], m[close]
        sq = np.sqrt(a + b)
        K = sp.ellipkm1(d / (a + b))   # K(m) from 1 - m, exact near the singular point
        E = sp.ellipe(mm)
        i10 = 4 * K / sq
        i30 = 4 * E / (d * sq)
        i11 = (a * i10 - 4 * sq * E) / b   # cos = (A - r^2) / B
        i31 = (a * i30 - i10) / b
        i32 = (a * i31 - i11) / b
        for o, v in zip(out, (i10, i30, i11, i31, i32)):
            o[close] = v
    far = ~close
    if far.any():   # smooth in phi: Gauss quadrature, no division by a small B
        a, b = A[far][:, None], B[far][:, None]
        c = np.cos(_PHI)[None, :]
        inv = 1 / np.sqrt(a - b * c)
        w = _WPHI[None, :]
        inv3 = inv**3
        for o, v in zip(out, ((w * inv).sum(1), (w * inv3).sum(1), (w * c * inv).sum(1),
                              (w * c * inv3).sum(1), (w * c * c * inv3).sum(1))):
            o[far] = v
    return out


def _ring_kernel(z, s, z0, s0):
    """Velocity (axial, radial) at (z, s) per unit density (axial, radial) on the ring (z0, s0),
    per unit meridian length, times 8 pi mu."""
    dz = z - z0
    i10, i30, i11, i31, i32 = _ring_integrals(dz, s, s0)
    kzz = s0 * (i10 + dz**2 * i30)
    kzs = s0 * dz * (s * i31 - s0 * i30)
    ksz = s0 * dz * (s * i30 - s0 * i31)
    kss = s0 * (i11 + (s**2 + s0**2) * i31 - s * s0 * (i30 + i32))
    return kzz, kzs, ksz, kss


class _Element:
    def __init__(self, curve, t0, t1, on_sphere):
        self.curve, self.t0, self.t1, self.on_sphere = curve, t0, t1, on_sphere

    def points(self, n, towards=None):
        """Quadrature nodes (z, s) and weights (meridian length); with `towards`, split there and
        cluster the nodes on it as t = towards + L u^2."""
        x, w = _GAUSS[n]
        if towards is None:
            t = self.t0 + (self.t1 - self.t0) * (x + 1) / 2
            wt = w * (self.t1 - self.t0) / 2
        else:
            u, wu = (x + 1) / 2, w / 2
            ts, ws = [], []
            for length in (self.t1 - towards, self.t0 - towards):
                if length != 0:
                    ts.append(towards + length * u**2)
                    ws.append(abs(length) * 2 * u * wu)
            t, wt = np.concatenate(ts), np.concatenate(ws)
        z, s, jac = self.curve(t)
        return z, s, wt * jac


def _sphere(zc, a):
    return lambda t: (zc - a * np.cos(t), a * np.sin(t), np.full_like(t, a))


def _wall(zw):
    return lambda t: (np.full_like(t, zw), t, np.ones_like(t))


def _graded(scale, end, n):
    """n intervals from 0 to end, of size ~scale near 0, growing geometrically beyond it."""
    t = scale * np.sinh(np.linspace(0, np.arcsinh(end / scale), n + 1))
    t[-1] = end
    return t


def _mesh(h, height, a, disk_radius, n_sphere, n_wall, n_top):
    zc = a + h
    gap_scale = np.sqrt(2 * a * h)   # the lubrication film's radial extent
    th = _graded(gap_scale / a, np.pi, n_sphere)
    els = [_Element(_sphere(zc, a), th[i], th[i + 1], True) for i in range(n_sphere)]
    rr = _graded(gap_scale, disk_radius, n_wall)
    els += [_Element(_wall(0.0), rr[i], rr[i + 1], False) for i in range(n_wall)]
    if height is not None:
        rr = _graded(max(height - zc - a, 0.1 * a), disk_radius, n_top)
        els += [_Element(_wall(height), rr[i], rr[i + 1], False) for i in range(n_top)]
    return els


def system(els):
    """The collocation matrix of the single layer over the elements (velocity (axial, radial) at
    each element's midpoint per unit density (axial, radial) on each element, mu = 1) and the
    quadrature nodes (z, s, weights) of every element, for the force sums."""
    n = len(els)
    mid = np.array([(e.t0 + e.t1) / 2 for e in els])
    cz, cs = np.empty(n), np.empty(n)
    for i, e in enumerate(els):
        z, s, _ = e.curve(mid[i:i + 1])
        cz[i], cs[i] = z[0], s[0]
    nodes = [e.points(6) for e in els]
    qz, qs, qw = (np.stack([p[k] for p in nodes]) for k in range(3))
    blocks = _ring_kernel(cz[:, None, None], cs[:, None, None], qz[None], qs[None])
    M = np.zeros((2 * n, 2 * n))
    for (r, c), k in zip(((0, 0), (0, 1), (1, 0), (1, 1)), blocks):
        M[r::2, c::2] = (k * qw[None]).sum(2)
    length = qw.sum(1)
    centre_z, centre_s = qz.mean(1), qs.mean(1)
    for i in range(n):   # self and near elements: integrate towards the nearest point
        near = np.nonzero(np.hypot(centre_z - cz[i], centre_s - cs[i]) < 3 * length)[0]
        for j in near:
            e = els[j]
            if j == i:
                towards = mid[i]
            else:
                t = np.linspace(e.t0, e.t1, 201)
                z, s, _ = e.curve(t)
                towards = t[np.argmin(np.hypot(z - cz[i], s - cs[i]))]
            z, s, w = e.points(32, towards)
            for (r, c), k in zip(((0, 0), (0, 1), (1, 0), (1, 1)), _ring_kernel(cz[i], cs[i], z, s)):
                M[2 * i + r, 2 * j + c] = (k * w).sum()
    M /= 8 * np.pi   # mu = 1
    return M, (cz, cs), (qz, qs, qw)


def axial_force(q, nodes, elements):
    """The axial force of the density q on the elements listed (mu = 1)."""
    qz, qs, qw = nodes
    return 2 * np.pi * sum(q[2 * j] * (qw[j] * qs[j]).sum() for j in elements)


def resistance(h, height=None, a=1.0, disk_radius=30.0, n_sphere=120, n_wall=120, n_top=60):
    """lambda of a sphere of radius a at gap h above the wall z = 0 moving along the normal, with
    a second wall at z = height (None: one wall). Lengths in any unit, the same for all."""
    els = _mesh(h, height, a, disk_radius, n_sphere, n_wall, n_top)
    M, _, nodes = system(els)
    on_sphere = np.array([e.on_sphere for e in els])
    rhs = np.zeros(2 * len(els))
    rhs[0::2][on_sphere] = 1.0   # U = 1 along the axis on the sphere, rest on the walls
    q = np.linalg.solve(M, rhs)
    return axial_force(q, nodes, np.nonzero(on_sphere)[0]) / (6 * np.pi * a)


def excess_of_second_wall(h, height, a=1.0, **mesh):
    """lambda(two walls) - lambda(one wall) from the same mesh, so most of the discretisation
    error cancels; add it to Brenner's exact one-wall series."""
    return resistance(h, height, a, **mesh) - resistance(h, None, a, **mesh)


def main():
    import os
    import sys
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from reference import brenner_wall
    print("| h/a | Brenner | one wall here | rel. error | two walls H = 6 a: excess | finer mesh | R = 60 a |")
    print("|---|---|---|---|---|---|---|")
    for h in (0.5, 0.1, 0.01, 0.001):
        lb = float(brenner_wall(h))
        one = resistance(h)
        ex = excess_of_second_wall(h, 6.0)
        fine = excess_of_second_wall(h, 6.0, n_sphere=200, n_wall=200, n_top=100)
        wide = excess_of_second_wall(h, 6.0, disk_radius=60.0)
        print(f"| {h} | {lb:.6f} | {one:.6f} | {one / lb - 1:+.1e} | {ex:.6f} | {fine:.6f} | {wide:.6f} |")


if __name__ == "__main__":
    main()
