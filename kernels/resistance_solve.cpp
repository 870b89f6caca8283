#include "kernels/resistance_solve.hpp"

#include <algorithm>
#include <cmath>

namespace cloglb::kernels {

namespace {

constexpr int U = kBodyUnknowns;

inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// The part of x normal to n.
inline void tangential(const double* n, const double* x, double* out) {
  const double nx = n[0] * x[0] + n[1] * x[1] + n[2] * x[2];
  for (int c = 0; c < 3; ++c) out[c] = x[c] - nx * n[c];
}

double dot(const double* a, const double* b, std::size_t n) {
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}

// Adds h times one link's resistance (the matrix the header's forces are minus of) applied to the
// unknowns x into y.
void apply_link(const ResistanceSystem& s, std::size_t l, const double* x, double* y) {
  const double* n = s.normal + 3 * l;
  const double* c = s.coefficient + kLinkCoefficients * l;
  const double cn = c[0], ct = c[1], b1 = c[2], b2 = c[3], c11 = c[4], c12 = c[5], c22 = c[6];
  const std::size_t a = std::size_t(s.first[l]);
  const int b = s.second[l];
  const double zero[U] = {0, 0, 0, 0, 0, 0};
  const double* xa = x + U * a;
  const double* xb = b >= 0 ? x + U * std::size_t(b) : zero;
  double d[3], wa_t[3], wb_t[3], n_x_d[3], n_x_w[3], w[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = xa[k] - xb[k];
    w[k] = b1 * xa[3 + k] + b2 * xb[3 + k];
  }
  const double nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
  tangential(n, xa + 3, wa_t);
  tangential(n, xb + 3, wb_t);
  cross(n, d, n_x_d);
  cross(n, w, n_x_w);
  double force[3], torque_a[3], torque_b[3];  // of R x, minus the forces and torques
  for (int k = 0; k < 3; ++k) {
    force[k] = ct * d[k] + (cn - ct) * nd * n[k] - n_x_w[k];
    torque_a[k] = b1 * n_x_d[k] + c11 * wa_t[k] + c12 * wb_t[k];
    torque_b[k] = b2 * n_x_d[k] + c12 * wa_t[k] + c22 * wb_t[k];
  }
  double* ya = y + U * a;
  for (int k = 0; k < 3; ++k) {
    ya[k] += s.h * force[k];
    ya[3 + k] += s.h * torque_a[k];
  }
  if (b < 0) return;
  double* yb = y + U * std::size_t(b);
  for (int k = 0; k < 3; ++k) {
    yb[k] -= s.h * force[k];
    yb[3 + k] += s.h * torque_b[k];
  }
}

// The 6x6 diagonal blocks M + h sum R_kk, factorised (Cholesky, lower triangle row-major, 36 per
// body; the diagonal holds the reciprocals of L's, so that the preconditioner, applied every
// iteration, multiplies where the factorisation, once per solve, divides). A body's own block
// of a link, with n_s its normal pointing away from it and (b_s, c_s) its coefficients (b_1, c_11
// for a, b_2, c_22 for b): c_n n n + c_t (I - n n) for v-v, -b_s [n_s x] for v-w, b_s [n_s x]
// for w-v, c_s (I - n n) for w-w.
void block_jacobi(const ResistanceSystem& s, double* factor) {
  const std::size_t K = std::size_t(s.bodies);
  for (std::size_t k = 0; k < K; ++k) {
    double* D = factor + 36 * k;
    for (int e = 0; e < 36; ++e) D[e] = 0;
    for (int r = 0; r < 3; ++r) D[U * r + r] = s.mass[k], D[U * (r + 3) + r + 3] = s.moment[k];
  }
  for (std::size_t l = 0; l < s.links; ++l) {
    const double* n = s.normal + 3 * l;
    const double* c = s.coefficient + kLinkCoefficients * l;
    for (int side = 0; side < 2; ++side) {
      const int body = side == 0 ? s.first[l] : s.second[l];
      if (body < 0) continue;
      const double sign = side == 0 ? 1.0 : -1.0;  // n_s = sign n
      const double bs = side == 0 ? c[2] : c[3], cs = side == 0 ? c[4] : c[6];
      const double N[9] = {0, -sign * n[2], sign * n[1], sign * n[2], 0, -sign * n[0],
                           -sign * n[1], sign * n[0], 0};  // [n_s x]
      double* D = factor + 36 * std::size_t(body);
      for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 3; ++q) {
          const double nn = n[r] * n[q], id = r == q ? 1.0 : 0.0;
          D[U * r + q] += s.h * ((c[0] - c[1]) * nn + c[1] * id);
          D[U * r + q + 3] -= s.h * bs * N[3 * r + q];
          D[U * (r + 3) + q] += s.h * bs * N[3 * r + q];
          D[U * (r + 3) + q + 3] += s.h * cs * (id - nn);
        }
    }
  }
  for (std::size_t k = 0; k < K; ++k) {  // symmetric positive definite: Cholesky in place
    double* D = factor + 36 * k;
    for (int j = 0; j < U; ++j) {
      double djj = D[U * j + j];
      for (int q = 0; q < j; ++q) djj -= D[U * j + q] * D[U * j + q];
      // only the division below reads L's diagonal: its reciprocal is stored at once
      D[U * j + j] = 1.0 / std::sqrt(djj);
      for (int r = j + 1; r < U; ++r) {
        double v = D[U * r + j];
        for (int q = 0; q < j; ++q) v -= D[U * r + q] * D[U * j + q];
        D[U * r + j] = v * D[U * j + j];
      }
    }
  }
}

// z = D^-1 r per body, with the factors L L^T = D (L's diagonal inverted).
void precondition(const double* factor, const double* r, double* z, std::size_t K) {
  for (std::size_t k = 0; k < K; ++k) {
    const double* L = factor + 36 * k;
    const double* rk = r + U * k;
    double* zk = z + U * k;
    for (int i = 0; i < U; ++i) {  // L y = r
      double v = rk[i];
      for (int q = 0; q < i; ++q) v -= L[U * i + q] * zk[q];
      zk[i] = v * L[U * i + i];
    }
    for (int i = U - 1; i >= 0; --i) {  // L^T z = y
      double v = zk[i];
      for (int q = i + 1; q < U; ++q) v -= L[U * q + i] * zk[q];
      zk[i] = v * L[U * i + i];
    }
  }
}

}  // namespace

void apply_resistance_system(const ResistanceSystem& s, const double* x, double* y) {
  const std::size_t K = std::size_t(s.bodies);
  for (std::size_t k = 0; k < K; ++k)
    for (int c = 0; c < 3; ++c) {
      y[U * k + c] = s.mass[k] * x[U * k + c];
      y[U * k + 3 + c] = s.moment[k] * x[U * k + 3 + c];
    }
  for (std::size_t l = 0; l < s.links; ++l) apply_link(s, l, x, y);
}

SolveResult solve_resistance(const ResistanceSystem& s, const double* b, double* u, double* work,
                             double tolerance, int max_iterations) {
  const std::size_t K = std::size_t(s.bodies), n = U * K;
  double *factor = work, *r = work + 36 * K, *z = r + n, *p = z + n, *q = p + n;
  SolveResult out;
  block_jacobi(s, factor);
  precondition(factor, b, z, K);
  const double b_norm = std::sqrt(dot(b, z, n));
  if (b_norm == 0) {
    for (std::size_t k = 0; k < n; ++k) u[k] = 0;
    out.converged = true;
    return out;
  }
  apply_resistance_system(s, u, q);
  for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - q[k];
  precondition(factor, r, z, K);
  double rz = dot(r, z, n);
  out.residual = std::sqrt(std::max(rz, 0.0)) / b_norm;
  if (out.residual <= tolerance) {
    out.converged = true;
    return out;
  }
  for (std::size_t k = 0; k < n; ++k) p[k] = z[k];
  while (out.iterations < max_iterations) {
    ++out.iterations;
    apply_resistance_system(s, p, q);
    const double alpha = rz / dot(p, q, n);
    for (std::size_t k = 0; k < n; ++k) {
      u[k] += alpha * p[k];
      r[k] -= alpha * q[k];
    }
    precondition(factor, r, z, K);
    const double rz_next = dot(r, z, n);
    out.residual = std::sqrt(std::max(rz_next, 0.0)) / b_norm;
    if (out.residual <= tolerance) {
      out.converged = true;
      break;
    }
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  return out;
}

}  // namespace cloglb::kernels
