#include "ibm.hpp"

#include <cmath>

namespace cloglb::kernels {

double delta_weight(DeltaKernel k, double r) {
  const double a = std::fabs(r);
  if (k == DeltaKernel::roma3) {
    if (a <= 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
    if (a <= 1.5) return (5.0 - 3.0 * a - std::sqrt(1.0 - 3.0 * (1.0 - a) * (1.0 - a))) / 6.0;
    return 0.0;
  }
  if (a <= 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
  if (a <= 2.0) return (5.0 - 2.0 * a - std::sqrt(-7.0 + 12.0 * a - 4.0 * a * a)) / 8.0;
  return 0.0;
}

namespace {

// The stencil of one marker along one axis: first interior cell index and weights. Cells outside
// a non-periodic domain get no weight (a marker near a wall must not spread into the ghost layer;
// the coupling keeps markers at least a support width inside, and this keeps it safe regardless).
struct Stencil {
  int first;
  int count;
  double w[4];
};

Stencil stencil(DeltaKernel k, double x, int n, bool periodic) {
  Stencil s;
  const int support = delta_support(k);
  // cell centres at c + 0.5; the first cell whose centre lies within the support
  s.first = int(std::ceil(x - 0.5 - 0.5 * support));
  s.count = support;
  for (int t = 0; t < support; ++t) {
    int c = s.first + t;
    double w = delta_weight(k, c + 0.5 - x);
    if (!periodic && (c < 0 || c >= n)) w = 0.0;
    s.w[t] = w;
  }
  return s;
}

inline int wrap(int c, int n, bool periodic) {
  if (!periodic) return c;
  c %= n;
  return c < 0 ? c + n : c;
}

}  // namespace

void interpolate(const MarkerGrid& g, DeltaKernel k, const double* cell_field,
                 const double* const x[3], std::int64_t markers, double* const out[3]) {
#pragma omp parallel for schedule(static) if (markers > 256)
  for (std::int64_t m = 0; m < markers; ++m) {
    const Stencil s[3] = {stencil(k, x[0][m], g.n[0], g.periodic[0]),
                          stencil(k, x[1][m], g.n[1], g.periodic[1]),
                          stencil(k, x[2][m], g.n[2], g.periodic[2])};
    double u[3] = {0, 0, 0};
    for (int c = 0; c < s[2].count; ++c)
      for (int b = 0; b < s[1].count; ++b)
        for (int a = 0; a < s[0].count; ++a) {
          const double w = s[0].w[a] * s[1].w[b] * s[2].w[c];
          if (w == 0.0) continue;
          const std::int64_t idx = (wrap(s[0].first + a, g.n[0], g.periodic[0]) + 1) +
                                   g.sx * (wrap(s[1].first + b, g.n[1], g.periodic[1]) + 1) +
                                   g.sxy * (wrap(s[2].first + c, g.n[2], g.periodic[2]) + 1);
          for (int d = 0; d < 3; ++d) u[d] += w * cell_field[d * g.ncell + idx];
        }
    for (int d = 0; d < 3; ++d) out[d][m] = u[d];
  }
}

void spread(const MarkerGrid& g, DeltaKernel k, const double* const force[3], const double* volume,
            const double* const x[3], std::int64_t markers, double* cell_field) {
  // serial: markers of neighbouring spheres share cells; the coupling parallelises over spheres
  for (std::int64_t m = 0; m < markers; ++m) {
    const Stencil s[3] = {stencil(k, x[0][m], g.n[0], g.periodic[0]),
                          stencil(k, x[1][m], g.n[1], g.periodic[1]),
                          stencil(k, x[2][m], g.n[2], g.periodic[2])};
    for (int c = 0; c < s[2].count; ++c)
      for (int b = 0; b < s[1].count; ++b)
        for (int a = 0; a < s[0].count; ++a) {
          const double w = s[0].w[a] * s[1].w[b] * s[2].w[c] * volume[m];
          if (w == 0.0) continue;
          const std::int64_t idx = (wrap(s[0].first + a, g.n[0], g.periodic[0]) + 1) +
                                   g.sx * (wrap(s[1].first + b, g.n[1], g.periodic[1]) + 1) +
                                   g.sxy * (wrap(s[2].first + c, g.n[2], g.periodic[2]) + 1);
          for (int d = 0; d < 3; ++d) cell_field[d * g.ncell + idx] += w * force[d][m];
        }
  }
}

}  // namespace cloglb::kernels
