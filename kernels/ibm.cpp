#include "ibm.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "parallel.hpp"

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

constexpr int kMaxTaps = 9;  // the 4-point kernel at width 2

inline int wrap(int c, int n, bool periodic) {
  if (!periodic) return c;
  c %= n;
  return c < 0 ? c + n : c;
}

// Taps per axis of a kernel stretched to `width`: the cell centres within its support.
inline int taps(DeltaKernel k, double width) {
  return int(std::ceil(width * delta_support(k) - 1e-12));
}

// The 3-D stencil of one marker: padded cell indices and normalised weights, written to `cell`
// and `w` (room for taps^3); returns how many.
int stencil(const MarkerGrid& g, DeltaKernel k, double width, const double x[3],
            std::int64_t* cell_out, double* w_out, double* axis_out, std::uint8_t* crosses_x_face) {
  const int support = taps(k, width);
  int first[3];
  double w1[3][kMaxTaps];
  bool inside[3][kMaxTaps];
  int idx[3][kMaxTaps];
  for (int a = 0; a < 3; ++a) {
    // cell centres at c + 0.5; the first cell whose centre lies within the support
    first[a] = width == 1.0 ? stencil_first(k, x[a])
                            : int(std::ceil(x[a] - 0.5 - 0.5 * width * delta_support(k)));
    for (int t = 0; t < support; ++t) {
      const int c = first[a] + t;
      w1[a][t] = width == 1.0 ? delta_weight(k, c + 0.5 - x[a])
                              : delta_weight(k, (c + 0.5 - x[a]) / width) / width;
      const int local = g.periodic[a] ? wrap(c - g.origin[a], g.n[a], true) : c - g.origin[a];
      const int extent = g.extent[a] > 0 ? g.extent[a] : g.n[a];
      inside[a][t] = (g.periodic[a] || (c >= 0 && c < g.n[a])) && local >= 0 && local < extent;
      idx[a][t] = local + 1;
    }
  }
  if (crosses_x_face)
    *crosses_x_face = g.periodic[0] && (first[0] < 0 || first[0] + support > g.n[0]);
  if (axis_out)
    for (int a = 0; a < 3; ++a)
      for (int t = 0; t < support; ++t) axis_out[a * support + t] = w1[a][t];
  int count = 0;
  double total = 0, full = 0;
  for (int c = 0; c < support; ++c)
    for (int b = 0; b < support; ++b)
      for (int a = 0; a < support; ++a) {
        // the row-form kernels form this product in this order too (bit-identical weights)
        const double w = w1[0][a] * w1[1][b] * w1[2][c];
        full += w;
        if (w == 0.0 || !(inside[0][a] && inside[1][b] && inside[2][c])) continue;
        const std::int64_t cell = idx[0][a] + g.sx * idx[1][b] + g.sxy * idx[2][c];
        if (g.solid && g.solid[cell]) continue;
        cell_out[count] = cell;
        w_out[count++] = w;
        total += w;
      }
  if (total < 1e-12 * full) return 0;
  if (total != full)
    for (int t = 0; t < count; ++t) w_out[t] /= total;
  return count;
}

// A listed stencil's gather and scatter over a cell field whose component d of cell x is at
// d * component + x * stride: planar grid fields (component = ncell, stride = 1) or compact
// interleaved ones (component = 1, stride = 3).
inline void gather(int count, const std::int64_t* cell, const double* w, std::int64_t component,
                   std::int64_t stride, const double* field, double u[3]) {
  u[0] = u[1] = u[2] = 0;
  for (int t = 0; t < count; ++t)
    for (int d = 0; d < 3; ++d) u[d] += w[t] * field[d * component + stride * cell[t]];
}

inline void scatter(int count, const std::int64_t* cell, const double* w, std::int64_t component,
                    std::int64_t stride, const double f[3], double volume, double* field) {
  for (int t = 0; t < count; ++t) {
    const double wv = w[t] * volume;
    for (int d = 0; d < 3; ++d) field[d * component + stride * cell[t]] += wv * f[d];
  }
}

typedef double Vec4 __attribute__((vector_size(4 * sizeof(double))));

inline Vec4 load4(const double* p) {
  Vec4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The row form of the Roma kernel (3 taps) as a tensor product: each row's three cells (nine
// consecutive values) contracted with the x weights, the rows with the y weights, the planes with
// the z weights, on vectors holding a cell's three components (and one value not used: the next
// cell's, or the field's padding). 39 vector operations and 27 loads, where weighting each of
// the 27 cells takes 54 products, 81 scalar multiply-adds and chains of 27 additions.
inline void gather_rows3(const std::int32_t* row, const double* axis, const double* field,
                         double u[3]) {
  Vec4 plane_sum = {0, 0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    Vec4 row_sum = {0, 0, 0, 0};
    for (int b = 0; b < 3; ++b) {
      const double* f = field + 3 * std::int64_t(row[b + 3 * c]);
      const Vec4 x = axis[0] * load4(f) + axis[1] * load4(f + 3) + axis[2] * load4(f + 6);
      row_sum += axis[3 + b] * x;
    }
    plane_sum += axis[6 + c] * row_sum;
  }
  for (int d = 0; d < 3; ++d) u[d] = plane_sum[d];
}

}  // namespace

int row_taps(const Stencils& s) { return int(std::lround(std::cbrt(double(s.size)))); }

void find_rows(const Stencils& s, std::int64_t markers) {
  const int n = row_taps(s), rows = n * n;
#pragma omp parallel for schedule(static) if (markers > 256)
  for (std::int64_t m = 0; m < markers; ++m) {
    const std::int64_t* cell = s.cells + m * s.size;
    std::int32_t* row = s.rows + m * rows;
    // only the Roma kernel's 3 taps have the unrolled row kernels
    bool whole = n == 3 && s.count[m] == s.size && !(s.crosses_x_face && s.crosses_x_face[m]);
    for (int r = 0; whole && r < rows; ++r) {
      for (int a = 1; a < n; ++a) whole = whole && cell[r * n + a] == cell[r * n] + a;
      whole = whole && cell[r * n] <= INT32_MAX;
    }
    if (!whole) {
      row[0] = -1;
      continue;
    }
    for (int r = 0; r < rows; ++r) row[r] = std::int32_t(cell[r * n]);
  }
}

int stencil_size(DeltaKernel k, double width) {
  const int t = taps(k, width);
  return t * t * t;
}

void build_stencils(const MarkerGrid& g, DeltaKernel k, double width, const double* const x[3],
                    std::int64_t markers, const Stencils& out) {
#pragma omp parallel for schedule(static) if (markers > 256)
  for (std::int64_t m = 0; m < markers; ++m) {
    const double xm[3] = {x[0][m], x[1][m], x[2][m]};
    const int axis = 3 * taps(k, width);
    out.count[m] = stencil(g, k, width, xm, out.cells + m * out.size, out.weights + m * out.size,
                           out.axis ? out.axis + m * axis : nullptr,
                           out.crosses_x_face ? out.crosses_x_face + m : nullptr);
  }
}

void interpolate(const Stencils& s, std::int64_t ncell, const double* cell_field,
                 std::int64_t markers, double* const out[3]) {
#pragma omp parallel for schedule(static) if (markers > 256)
  for (std::int64_t m = 0; m < markers; ++m) {
    double u[3];
    gather(s.count[m], s.cells + m * s.size, s.weights + m * s.size, ncell, 1, cell_field, u);
    for (int d = 0; d < 3; ++d) out[d][m] = u[d];
  }
}

void spread(const Stencils& s, std::int64_t ncell, const double* const force[3],
            const double* volume, std::int64_t markers, double* cell_field) {
  // serial: markers of neighbouring spheres share cells
  for (std::int64_t m = 0; m < markers; ++m) {
    const double f[3] = {force[0][m], force[1][m], force[2][m]};
    scatter(s.count[m], s.cells + m * s.size, s.weights + m * s.size, ncell, 1, f, volume[m],
            cell_field);
  }
}

void interpolate_interleaved(const Stencils& s, const double* cell_field, std::int64_t markers,
                             double* const out[3]) {
  const int rows = s.rows ? row_taps(s) * row_taps(s) : 0, axis = s.rows ? 3 * row_taps(s) : 0;
#pragma omp parallel for schedule(static) if (markers > 256)
  for (std::int64_t m = 0; m < markers; ++m) {
    double u[3];
    if (s.rows && s.rows[m * rows] >= 0)
      gather_rows3(s.rows + m * rows, s.axis + m * axis, cell_field, u);
    else
      gather(s.count[m], s.cells + m * s.size, s.weights + m * s.size, 1, 3, cell_field, u);
    for (int d = 0; d < 3; ++d) out[d][m] = u[d];
  }
}

void mark_stencil_cells(const Stencils& s, std::int64_t markers, std::int32_t* mark) {
#pragma omp parallel for schedule(static) if (markers > 256)
  for (std::int64_t m = 0; m < markers; ++m)
    for (int e = 0; e < s.count[m]; ++e)
      __atomic_store_n(mark + s.cells[m * s.size + e], std::int32_t(0), __ATOMIC_RELAXED);
}

std::int64_t count_marked(const std::int32_t* mark, std::int64_t ncell,
                          std::int64_t* chunk_counts) {
  const std::int64_t chunks = support_chunks(ncell);
#pragma omp parallel for schedule(static) if (chunks > 4)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::int64_t end = std::min(ncell, (c + 1) * kSupportChunk);
    std::int64_t n = 0;
    for (std::int64_t k = c * kSupportChunk; k < end; ++k) n += mark[k] >= 0;
    chunk_counts[c] = n;
  }
  std::int64_t at = 0;
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::int64_t n = chunk_counts[c];
    chunk_counts[c] = at;
    at += n;
  }
  chunk_counts[chunks] = at;
  return at;
}

void list_marked(std::int32_t* mark, std::int64_t ncell, const std::int64_t* chunk_counts,
                 std::int64_t* support) {
  const std::int64_t chunks = support_chunks(ncell);
#pragma omp parallel for schedule(static) if (chunks > 4)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::int64_t end = std::min(ncell, (c + 1) * kSupportChunk);
    std::int64_t at = chunk_counts[c];
    for (std::int64_t k = c * kSupportChunk; k < end; ++k)
      if (mark[k] >= 0) {
        support[at] = k;
        mark[k] = std::int32_t(at++);
      }
  }
}

std::int64_t stencil_entries(const Stencils& s, std::int64_t markers) {
  std::int64_t n = 0;
  for (std::int64_t m = 0; m < markers; ++m) n += s.count[m];
  return n;
}

void transpose_stencils(const Stencils& s, std::int64_t markers, const double* volume,
                        std::int64_t cells, int threads, std::int64_t* counts,
                        const CellStencils& out) {
  // each thread's share of the entries, for the parallel prefix sum
  constexpr int kMaxTeam = 1024;
  std::int64_t team_total[kMaxTeam];
#pragma omp parallel num_threads(std::min(threads, kMaxTeam)) if (markers > 256)
  {
    const std::int64_t T = omp_get_num_threads(), t = omp_get_thread_num();
    const std::int64_t lo = markers * t / T, hi = markers * (t + 1) / T;
    std::int64_t* mine = counts + t * cells;
    for (std::int64_t k = 0; k < cells; ++k) mine[k] = 0;
    for (std::int64_t m = lo; m < hi; ++m)
      for (int e = 0; e < s.count[m]; ++e) ++mine[s.cells[m * s.size + e]];
#pragma omp barrier
    // cell k's entries start at first[k]; thread u's part of them after those of the threads
    // before it, whose markers come first: each count becomes its thread's cursor. The prefix
    // sum runs over the cells split among the threads, each range offset by the totals before it.
    const std::int64_t c0 = cells * t / T, c1 = cells * (t + 1) / T;
    std::int64_t total = 0;
    for (std::int64_t k = c0; k < c1; ++k)
      for (std::int64_t u = 0; u < T; ++u) total += counts[u * cells + k];
    team_total[t] = total;
#pragma omp barrier
    std::int64_t at = 0;
    for (std::int64_t u = 0; u < t; ++u) at += team_total[u];
    for (std::int64_t k = c0; k < c1; ++k) {
      out.first[k] = at;
      for (std::int64_t u = 0; u < T; ++u) {
        const std::int64_t n = counts[u * cells + k];
        counts[u * cells + k] = at;
        at += n;
      }
    }
    if (t + 1 == T) out.first[cells] = at;
#pragma omp barrier
    for (std::int64_t m = lo; m < hi; ++m)
      for (int e = 0; e < s.count[m]; ++e) {
        const std::int64_t at = mine[s.cells[m * s.size + e]]++;
        out.marker[at] = std::int32_t(m);
        out.weight[at] = s.weights[m * s.size + e] * volume[m];
      }
  }
}

void pack_markers(const double* const force[3], std::int64_t markers, double* packed) {
#pragma omp parallel for schedule(static) if (markers > kParallelMinimum)
  for (std::int64_t m = 0; m < markers; ++m) pack_marker(force, m, packed);
}

void spread_gathered(const CellStencils& t, std::int64_t cells, const double* packed,
                     const double* scale, double* field) {
#pragma omp parallel if (cells > kParallelMinimum)
  {
    const std::int64_t threads = omp_get_num_threads(), thread = omp_get_thread_num();
    const std::int64_t entries = t.first[cells];
    auto cell_from = [&](std::int64_t th) {
      return std::int64_t(std::lower_bound(t.first, t.first + cells, entries * th / threads) -
                          t.first);
    };
    // (the first and last thread take the ends, so that cells without entries are written too)
    const std::int64_t lo = thread == 0 ? 0 : cell_from(thread);
    const std::int64_t hi = thread + 1 == threads ? cells : cell_from(thread + 1);
    for (std::int64_t k = lo; k < hi; ++k) {
      Vec4 even = {0, 0, 0, 0}, odd = {0, 0, 0, 0};
      std::int64_t e = t.first[k];
      const std::int64_t end = t.first[k + 1];
      for (; e + 1 < end; e += 2) {
        even += t.weight[e] * load4(packed + 4 * std::int64_t(t.marker[e]));
        odd += t.weight[e + 1] * load4(packed + 4 * std::int64_t(t.marker[e + 1]));
      }
      if (e < end) even += t.weight[e] * load4(packed + 4 * std::int64_t(t.marker[e]));
      const Vec4 sum = (scale ? scale[k] : 1.0) * (even + odd);
      for (int d = 0; d < 3; ++d) field[3 * k + d] = sum[d];
    }
  }
}

}  // namespace cloglb::kernels
