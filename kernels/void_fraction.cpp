#include "void_fraction.hpp"

#include <cmath>

#include "d3q19.hpp"

namespace cloglb::kernels {

int satellite_points(int k, double* out) {
  int count = 0;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (int c = 0; c < k; ++c) {
        const double p[3] = {(a + 0.5) / k - 0.5, (b + 0.5) / k - 0.5, (c + 0.5) / k - 0.5};
        if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] >= 0.25) continue;
        if (out)
          for (int i = 0; i < 3; ++i) out[3 * count + i] = p[i];
        ++count;
      }
  return count;
}

namespace {

// Interior coordinate c along an axis of n cells, wrapped if periodic; -1 beyond a closed face.
inline int inside(int c, int n, bool periodic) {
  if (periodic) {
    c %= n;
    return c < 0 ? c + n : c;
  }
  return c >= 0 && c < n ? c : -1;
}

inline std::int64_t padded(const MarkerGrid& g, const int c[3]) {
  return (c[0] + 1) + g.sx * (c[1] + 1) + g.sxy * (c[2] + 1);
}

// The padded indices of padded cell x's neighbours along c_q, q = 1..18, into y[q] (y[0] = x),
// across periodic faces; -1 beyond a closed face. The cell's coordinates are found once (three
// integer divisions), and a cell a cell away from every face takes the strides alone: found per
// link, the divisions cost as much as the gradient's arithmetic.
inline void neighbours(const MarkerGrid& g, std::int64_t x, std::int64_t y[d3q19::Q]) {
  using namespace d3q19;
  const int c[3] = {int(x % g.sx) - 1, int((x / g.sx) % (g.n[1] + 2)) - 1, int(x / g.sxy) - 1};
  const std::int64_t stride[3] = {1, g.sx, g.sxy};
  bool away = true;
  for (int a = 0; a < 3; ++a) away = away && c[a] >= 1 && c[a] <= g.n[a] - 2;
  y[0] = x;
  if (away) {
    for (int q = 1; q < Q; ++q) y[q] = x + cx[q] + cy[q] * g.sx + cz[q] * g.sxy;
    return;
  }
  // per axis the padded offset of the coordinate one below, at and one above (-1: beyond)
  std::int64_t offset[3][3];
  for (int a = 0; a < 3; ++a)
    for (int e = -1; e <= 1; ++e) {
      const int t = inside(c[a] + e, g.n[a], g.periodic[a]);
      offset[a][e + 1] = t < 0 ? -1 : (t + 1) * stride[a];
    }
  for (int q = 1; q < Q; ++q) {
    const std::int64_t ox = offset[0][cx[q] + 1], oy = offset[1][cy[q] + 1],
                       oz = offset[2][cz[q] + 1];
    y[q] = ox < 0 || oy < 0 || oz < 0 ? -1 : ox + oy + oz;
  }
}

}  // namespace

void divided_stencils(const MarkerGrid& g, const double* offsets, int points,
                      const double* const x[3], const double* d, std::int64_t particles,
                      const Stencils& out) {
  for (std::int64_t p = 0; p < particles; ++p) {
    std::int64_t* cells = out.cells + p * out.size;
    double* weights = out.weights + p * out.size;
    int kept = 0;
    double sum = 0;
    for (int s = 0; s < points; ++s) {
      // the point's cloud-in-cell weights on the 8 cell centres around it
      int base[3];
      double t[3];
      for (int a = 0; a < 3; ++a) {
        const double y = x[a][p] + d[p] * offsets[3 * s + a] - 0.5;
        base[a] = int(std::floor(y));
        t[a] = y - base[a];
      }
      for (int corner = 0; corner < 8; ++corner) {
        int c[3];
        double w = 1.0;
        bool ok = true;
        for (int a = 0; a < 3 && ok; ++a) {
          const int up = (corner >> a) & 1;
          w *= up ? t[a] : 1.0 - t[a];
          c[a] = inside(base[a] + up, g.n[a], g.periodic[a]);
          ok = c[a] >= 0;
        }
        if (!ok || w == 0.0) continue;
        const std::int64_t cell = padded(g, c);
        if (g.solid && g.solid[cell] != 0) continue;
        cells[kept] = cell;
        weights[kept++] = w;
        sum += w;
      }
    }
    out.count[p] = kept;
    for (int s = 0; s < kept; ++s) weights[s] /= sum;
  }
}

void lattice_gradient(const MarkerGrid& g, const double* value, const double* divisor,
                      const std::int64_t* cells, std::int64_t n, double* const grad[3]) {
  using namespace d3q19;
  std::int64_t around[Q];
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t x = cells[i];
    const double own = divisor ? value[x] / divisor[x] : value[x];
    double s[3] = {0, 0, 0};
    neighbours(g, x, around);
    for (int q = 1; q < Q; ++q) {
      const std::int64_t y = around[q];
      double v = own;
      if (y >= 0 && (!g.solid || g.solid[y] == 0)) v = divisor ? value[y] / divisor[y] : value[y];
      const int e[3] = {cx[q], cy[q], cz[q]};
      for (int a = 0; a < 3; ++a) s[a] += w[q] * e[a] * v;
    }
    for (int a = 0; a < 3; ++a) grad[a][i] = s[a] / cs2;
  }
}

std::int64_t list_with_neighbours(const MarkerGrid& g, const std::int64_t* cells, std::int64_t n,
                                  std::int32_t* slot, std::int64_t* list) {
  using namespace d3q19;
  std::int64_t listed = 0;
  for (std::int64_t i = 0; i < n; ++i)
    if (slot[cells[i]] == 0) {
      list[listed++] = cells[i];
      slot[cells[i]] = std::int32_t(listed);
    }
  const std::int64_t own = listed;
  std::int64_t around[Q];
  for (std::int64_t i = 0; i < own; ++i) {
    neighbours(g, list[i], around);
    for (int q = 1; q < Q; ++q) {
      const std::int64_t y = around[q];
      if (y < 0 || (g.solid && g.solid[y] != 0) || slot[y] != 0) continue;
      list[listed++] = y;
      slot[y] = std::int32_t(listed);
    }
  }
  return listed;
}

}  // namespace cloglb::kernels
