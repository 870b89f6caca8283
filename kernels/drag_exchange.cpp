#include "drag_exchange.hpp"

#include <cmath>

namespace cloglb::kernels {

void gather_to_particles(const DragExchangeMap& map, const double* const u[3], double* const U[3]) {
  for (std::int64_t p = 0; p < map.particles; ++p) {
    double s[3] = {0, 0, 0};
    for (std::int64_t e = map.start[p]; e < map.start[p + 1]; ++e)
      for (int d = 0; d < 3; ++d) s[d] += map.weight[e] * u[d][map.slot[e]];
    for (int d = 0; d < 3; ++d) U[d][p] = s[d];
  }
}

void scatter_to_cells(const DragExchangeMap& map, const double* a, const double* const X[3],
                      double* const y[3]) {
  for (int d = 0; d < 3; ++d)
    for (std::int64_t c = 0; c < map.cells; ++c) y[d][c] = 0.0;
  for (std::int64_t p = 0; p < map.particles; ++p) {
    const double k = a ? a[p] : 1.0;
    for (std::int64_t e = map.start[p]; e < map.start[p + 1]; ++e)
      for (int d = 0; d < 3; ++d) y[d][map.slot[e]] += map.weight[e] * k * X[d][p];
  }
}

void exchange_loss(const DragExchangeMap& map, const double* k, const double* const u[3],
                   const double* const U[3], const double* const I[3], double* const loss[3]) {
  scatter_to_cells(map, nullptr, I, loss);
  for (std::int64_t p = 0; p < map.particles; ++p)
    for (std::int64_t e = map.start[p]; e < map.start[p + 1]; ++e)
      for (int d = 0; d < 3; ++d)
        loss[d][map.slot[e]] += map.weight[e] * k[p] * (u[d][map.slot[e]] - U[d][p]);
}

void lump_masses(const DragExchangeMap& map, const double* m, const double* a, double* lump,
                 double* inertia) {
  for (std::int64_t c = 0; c < map.cells; ++c) inertia[c] = m[c];
  for (std::int64_t p = 0; p < map.particles; ++p)
    for (std::int64_t e = map.start[p]; e < map.start[p + 1]; ++e)
      inertia[map.slot[e]] += map.weight[e] * a[p];
  for (std::int64_t p = 0; p < map.particles; ++p) {
    double mobility = 0;
    for (std::int64_t e = map.start[p]; e < map.start[p + 1]; ++e) {
      const double w = map.weight[e];
      mobility += w * w / (inertia[map.slot[e]] - w * a[p]);
    }
    lump[p] = mobility > 0 ? 1.0 / mobility : 0.0;
  }
}

namespace {

// y = (diag(m + W^T k) + W^T diag(a - k) W) x, with U (3 particles) as scratch and the diagonal
// m + W^T k in `diagonal`
void apply(const DragExchangeMap& map, const double* diagonal, const double* a_less_k,
           const double* const x[3], double* const U[3], double* const y[3]) {
  gather_to_particles(map, x, U);
  scatter_to_cells(map, a_less_k, U, y);
  for (int d = 0; d < 3; ++d)
    for (std::int64_t c = 0; c < map.cells; ++c) y[d][c] += diagonal[c] * x[d][c];
}

double dot(const double* x, const double* y, std::int64_t n) {
  double s = 0;
  for (std::int64_t i = 0; i < n; ++i) s += x[i] * y[i];
  return s;
}

}  // namespace

int solve_drag_exchange(const DragExchangeMap& map, const double* m, const double* a,
                        const double* k, const double* const rhs[3], double* const u[3],
                        double tolerance, int max_iterations, double* work) {
  const std::int64_t n = map.cells, np = map.particles;
  double *diag = work, *own = work + n, *a_less_k = work + 14 * n + 3 * np;
  double *r[3], *z[3], *p[3], *q[3], *U[3];
  for (int d = 0; d < 3; ++d) {
    r[d] = work + (2 + d) * n;
    z[d] = work + (5 + d) * n;
    p[d] = work + (8 + d) * n;
    q[d] = work + (11 + d) * n;
    U[d] = work + 14 * n + d * np;
  }
  // the operator's own diagonal m + W^T k, and the preconditioner's, which adds W^T (a - k) W's
  for (std::int64_t c = 0; c < n; ++c) own[c] = m[c];
  for (std::int64_t i = 0; i < np; ++i) {
    a_less_k[i] = a[i] - k[i];
    for (std::int64_t e = map.start[i]; e < map.start[i + 1]; ++e)
      own[map.slot[e]] += map.weight[e] * k[i];
  }
  for (std::int64_t c = 0; c < n; ++c) diag[c] = own[c];
  for (std::int64_t i = 0; i < np; ++i)
    for (std::int64_t e = map.start[i]; e < map.start[i + 1]; ++e)
      diag[map.slot[e]] += a_less_k[i] * map.weight[e] * map.weight[e];
  apply(map, own, a_less_k, u, U, q);
  double rz[3], limit[3];
  bool done[3];
  for (int d = 0; d < 3; ++d) {
    for (std::int64_t c = 0; c < n; ++c) {
      r[d][c] = rhs[d][c] - q[d][c];
      z[d][c] = r[d][c] / diag[c];
      p[d][c] = z[d][c];
    }
    rz[d] = dot(r[d], z[d], n);
    limit[d] = tolerance * std::sqrt(dot(rhs[d], rhs[d], n));
    done[d] = std::sqrt(dot(r[d], r[d], n)) <= limit[d];
  }
  int it = 0;
  for (; it < max_iterations && !(done[0] && done[1] && done[2]); ++it) {
    apply(map, own, a_less_k, p, U, q);
    for (int d = 0; d < 3; ++d) {
      if (done[d]) continue;
      const double alpha = rz[d] / dot(p[d], q[d], n);
      for (std::int64_t c = 0; c < n; ++c) {
        u[d][c] += alpha * p[d][c];
        r[d][c] -= alpha * q[d][c];
        z[d][c] = r[d][c] / diag[c];
      }
      if (std::sqrt(dot(r[d], r[d], n)) <= limit[d]) {
        done[d] = true;
        continue;
      }
      const double rz_new = dot(r[d], z[d], n), beta = rz_new / rz[d];
      rz[d] = rz_new;
      for (std::int64_t c = 0; c < n; ++c) p[d][c] = z[d][c] + beta * p[d][c];
    }
  }
  return it;
}

}  // namespace cloglb::kernels
