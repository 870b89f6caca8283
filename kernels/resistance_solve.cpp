#include "kernels/resistance_solve.hpp"

#include <cmath>
#include <initializer_list>

namespace cloglb::kernels {

namespace {

// B d for one link: c_n (n.d) n + c_t (d - (n.d) n).
inline void link_block(const double* n, double cn, double ct, const double* d, double* out) {
  const double nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
  for (int c = 0; c < 3; ++c) out[c] = ct * d[c] + (cn - ct) * nd * n[c];
}

double dot(const double* a, const double* b, std::size_t n) {
  double s = 0;
  for (std::size_t k = 0; k < n; ++k) s += a[k] * b[k];
  return s;
}

// The 3x3 diagonal blocks m I + h sum B, inverted (row-major, 9 per body).
void block_jacobi(const ResistanceSystem& s, double* inverse) {
  const std::size_t K = std::size_t(s.bodies);
  for (std::size_t k = 0; k < K; ++k)
    for (int e = 0; e < 9; ++e) inverse[9 * k + e] = (e % 4 == 0) ? s.mass[k] : 0.0;
  for (std::size_t l = 0; l < s.links; ++l) {
    const double* n = s.normal + 3 * l;
    const double cn = s.c_normal[l], ct = s.c_tangent[l];
    for (int body : {s.first[l], s.second[l]}) {
      if (body < 0) continue;
      double* D = inverse + 9 * std::size_t(body);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          D[3 * r + c] += s.h * ((cn - ct) * n[r] * n[c] + (r == c ? ct : 0.0));
    }
  }
  for (std::size_t k = 0; k < K; ++k) {  // symmetric positive definite: invert by cofactors
    double* D = inverse + 9 * k;
    const double a = D[0], b = D[1], c = D[2], d = D[4], e = D[5], f = D[8];
    const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
    const double det = a * A + b * B + c * C;
    const double inv[9] = {A / det,
                           B / det,
                           C / det,
                           B / det,
                           (a * f - c * c) / det,
                           (b * c - a * e) / det,
                           C / det,
                           (b * c - a * e) / det,
                           (a * d - b * b) / det};
    for (int q = 0; q < 9; ++q) D[q] = inv[q];
  }
}

void precondition(const double* inverse, const double* r, double* z, std::size_t K) {
  for (std::size_t k = 0; k < K; ++k)
    for (int row = 0; row < 3; ++row)
      z[3 * k + row] = inverse[9 * k + 3 * row] * r[3 * k] +
                       inverse[9 * k + 3 * row + 1] * r[3 * k + 1] +
                       inverse[9 * k + 3 * row + 2] * r[3 * k + 2];
}

}  // namespace

void apply_resistance_system(const ResistanceSystem& s, const double* x, double* y) {
  const std::size_t K = std::size_t(s.bodies);
  for (std::size_t k = 0; k < K; ++k)
    for (int c = 0; c < 3; ++c) y[3 * k + c] = s.mass[k] * x[3 * k + c];
  for (std::size_t l = 0; l < s.links; ++l) {
    const std::size_t a = std::size_t(s.first[l]);
    const int b = s.second[l];
    double d[3], Bd[3];
    for (int c = 0; c < 3; ++c) d[c] = x[3 * a + c] - (b >= 0 ? x[3 * std::size_t(b) + c] : 0.0);
    link_block(s.normal + 3 * l, s.c_normal[l], s.c_tangent[l], d, Bd);
    for (int c = 0; c < 3; ++c) {
      y[3 * a + c] += s.h * Bd[c];
      if (b >= 0) y[3 * std::size_t(b) + c] -= s.h * Bd[c];
    }
  }
}

SolveResult solve_resistance(const ResistanceSystem& s, const double* b, double* v, double* work,
                             double tolerance, int max_iterations) {
  const std::size_t K = std::size_t(s.bodies), n = 3 * K;
  double *inverse = work, *r = work + 9 * K, *z = r + n, *p = z + n, *q = p + n;
  SolveResult out;
  const double b_norm = std::sqrt(dot(b, b, n));
  if (b_norm == 0) {
    for (std::size_t k = 0; k < n; ++k) v[k] = 0;
    out.converged = true;
    return out;
  }
  block_jacobi(s, inverse);
  apply_resistance_system(s, v, q);
  for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - q[k];
  out.residual = std::sqrt(dot(r, r, n)) / b_norm;
  if (out.residual <= tolerance) {
    out.converged = true;
    return out;
  }
  precondition(inverse, r, z, K);
  for (std::size_t k = 0; k < n; ++k) p[k] = z[k];
  double rz = dot(r, z, n);
  while (out.iterations < max_iterations) {
    ++out.iterations;
    apply_resistance_system(s, p, q);
    const double alpha = rz / dot(p, q, n);
    for (std::size_t k = 0; k < n; ++k) {
      v[k] += alpha * p[k];
      r[k] -= alpha * q[k];
    }
    out.residual = std::sqrt(dot(r, r, n)) / b_norm;
    if (out.residual <= tolerance) {
      out.converged = true;
      break;
    }
    precondition(inverse, r, z, K);
    const double rz_next = dot(r, z, n);
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  return out;
}

}  // namespace cloglb::kernels
