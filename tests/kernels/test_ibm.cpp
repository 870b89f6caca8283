// Immersed-boundary kernels against their defining properties (Peskin 2002, Acta Numerica 11:479;
// Roma, Peskin & Berger 1999, J. Comput. Phys. 153:509): on the lattice the weights sum to 1, have
// zero first moment, and sum of squares 1/2 (3-point) or 3/8 (4-point) for every offset; hence
// linear fields interpolate exactly, spreading conserves the total force, and interpolation and
// spreading are adjoint. Tested through the API the immersed boundary uses: stencils built once
// (build_stencils), then interpolate and spread over them. Tolerance: round-off (1e-12).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "kernels/ibm.hpp"

namespace cloglb::kernels {
namespace {

TEST(DeltaKernels, DiscreteMomentConditions) {
  for (auto k : {DeltaKernel::roma3, DeltaKernel::peskin4}) {
    const double squares = k == DeltaKernel::roma3 ? 0.5 : 3.0 / 8.0;
    for (double x = 0; x < 1; x += 0.0137) {
      double m0 = 0, m1 = 0, m2 = 0;
      for (int i = -4; i <= 4; ++i) {
        const double r = i - x, w = delta_weight(k, r);
        m0 += w;
        m1 += r * w;
        m2 += w * w;
      }
      EXPECT_NEAR(m0, 1.0, 1e-12) << int(k) << "-point, x = " << x;
      EXPECT_NEAR(m1, 0.0, 1e-12);
      EXPECT_NEAR(m2, squares, 1e-12);
    }
    EXPECT_EQ(delta_weight(k, delta_support(k) / 2.0 + 1e-9), 0.0);
  }
}

struct Field {
  int n[3] = {12, 10, 9};
  std::int64_t sx = 14, sxy = 14 * 12, ncell = 14 * 12 * 11;
  std::vector<double> data = std::vector<double>(3 * 14 * 12 * 11, 0.0);
  MarkerGrid grid(bool periodic) const {
    return {ncell, sx, sxy, {n[0], n[1], n[2]}, {periodic, periodic, periodic}};
  }
  double& at(int d, int i, int j, int k) {
    return data[d * ncell + (i + 1) + sx * (j + 1) + sxy * (k + 1)];
  }
};

// The stencils of markers at x[3][m], held for the calls below.
struct MarkerStencils {
  std::vector<int> count;
  std::vector<std::int64_t> cells;
  std::vector<double> weights;
  Stencils view;
  MarkerStencils(const MarkerGrid& g, DeltaKernel k, const double* const x[3], std::int64_t m)
      : count(m), cells(m * stencil_size(k)), weights(m * stencil_size(k)) {
    view = {stencil_size(k), count.data(), cells.data(), weights.data()};
    build_stencils(g, k, x, m, view);
  }
};

void interpolate(const MarkerGrid& g, DeltaKernel k, const double* field, const double* const x[3],
                 std::int64_t m, double* const out[3]) {
  const MarkerStencils s(g, k, x, m);
  interpolate(s.view, g.ncell, field, m, out);
}

void spread(const MarkerGrid& g, DeltaKernel k, const double* const force[3], const double* volume,
            const double* const x[3], std::int64_t m, double* field) {
  const MarkerStencils s(g, k, x, m);
  spread(s.view, g.ncell, force, volume, m, field);
}

TEST(Ibm, InterpolatesLinearFieldsExactly) {
  Field f;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 12; ++i)
        for (int d = 0; d < 3; ++d)
          f.at(d, i, j, k) = 0.3 + 0.1 * d + 0.02 * (i + 0.5) - 0.05 * (j + 0.5) + 0.07 * (k + 0.5);
  std::vector<double> x = {4.3, 6.71, 5.5}, y = {3.2, 5.05, 4.9}, z = {4.4, 3.93, 4.5}, u(3), v(3),
                      w(3);
  const double* pos[3] = {x.data(), y.data(), z.data()};
  double* out[3] = {u.data(), v.data(), w.data()};
  for (auto k : {DeltaKernel::roma3, DeltaKernel::peskin4}) {
    interpolate(f.grid(false), k, f.data.data(), pos, 3, out);
    for (int m = 0; m < 3; ++m)
      EXPECT_NEAR(out[1][m], 0.4 + 0.02 * x[m] - 0.05 * y[m] + 0.07 * z[m], 1e-12);
  }
}

TEST(Ibm, SpreadingConservesForceAndIsAdjointToInterpolation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  for (bool periodic : {false, true}) {
    for (auto k : {DeltaKernel::roma3, DeltaKernel::peskin4}) {
      Field f, g;
      const int m = 40;
      std::vector<double> x(m), y(m), z(m), fx(m), fy(m), fz(m), vol(m), ux(m), uy(m), uz(m);
      for (int i = 0; i < m; ++i) {
        // periodic: anywhere, including across faces; walled: a support width inside
        const double margin = periodic ? 0.0 : 2.0;
        x[i] = margin + (12 - 2 * margin) * u01(rng);
        y[i] = margin + (10 - 2 * margin) * u01(rng);
        z[i] = margin + (9 - 2 * margin) * u01(rng);
        fx[i] = u01(rng) - 0.5, fy[i] = u01(rng), fz[i] = -u01(rng), vol[i] = 0.5 + u01(rng);
      }
      const double* pos[3] = {x.data(), y.data(), z.data()};
      const double* F[3] = {fx.data(), fy.data(), fz.data()};
      spread(f.grid(periodic), k, F, vol.data(), pos, m, f.data.data());
      double total = 0, expected = 0;
      for (int c = 0; c < 9 * 10 * 12; ++c) {
        const int i = c % 12, j = (c / 12) % 10, kk = c / 120;
        total += f.at(1, i, j, kk);
      }
      for (int i = 0; i < m; ++i) expected += fy[i] * vol[i];
      EXPECT_NEAR(total, expected, 1e-12 * m) << "periodic " << periodic;
      // adjoint: sum_m F_m . I[u](x_m) V_m == sum_cells u . S[F]
      for (auto& v : g.data) v = u01(rng);
      double* out[3] = {ux.data(), uy.data(), uz.data()};
      interpolate(g.grid(periodic), k, g.data.data(), pos, m, out);
      double lhs = 0, rhs = 0;
      for (int i = 0; i < m; ++i) lhs += (fx[i] * ux[i] + fy[i] * uy[i] + fz[i] * uz[i]) * vol[i];
      for (std::size_t c = 0; c < f.data.size(); ++c) rhs += f.data[c] * g.data[c];
      EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs));
    }
  }
}

// A marker half a cell from a non-periodic face and next to a block of solid cells: the force it
// spreads stays whole (sum equals F V), none lands on solid cells or beyond the face, and
// interpolation remains the adjoint of spreading (no marker loss, no force into solids).
TEST(Ibm, MarkersNextToSolidsKeepTheirForceOutOfTheSolid) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0, 1);
  for (auto k : {DeltaKernel::roma3, DeltaKernel::peskin4}) {
    Field f, g;
    std::vector<std::uint8_t> solid(f.ncell, 0);
    auto padded = [&](int i, int j, int kk) { return (i + 1) + f.sx * (j + 1) + f.sxy * (kk + 1); };
    for (int kk = 0; kk < 9; ++kk)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 4; ++i) solid[padded(i, j, kk)] = 1;  // a solid slab x < 4
    MarkerGrid mg = f.grid(false);
    mg.solid = solid.data();
    const int m = 30;
    std::vector<double> x(m), y(m), z(m), fx(m), fy(m), fz(m), vol(m, 0.7), ux(m), uy(m), uz(m);
    for (int i = 0; i < m; ++i) {
      x[i] = 4.0 + 2.0 * u01(rng);  // from the slab's face into the fluid
      y[i] = 0.5 + 9.0 * u01(rng);  // up to half a cell from the faces y = 0 and 10
      z[i] = i % 2 ? 0.5 : 8.5;     // half a cell from the faces z = 0 and 9
      fx[i] = u01(rng) - 0.5, fy[i] = u01(rng), fz[i] = -u01(rng);
    }
    const double* pos[3] = {x.data(), y.data(), z.data()};
    const double* F[3] = {fx.data(), fy.data(), fz.data()};
    spread(mg, k, F, vol.data(), pos, m, f.data.data());
    double total[3] = {0, 0, 0}, expected[3] = {0, 0, 0}, in_solid = 0, outside = 0;
    for (int kk = -1; kk <= 9; ++kk)
      for (int j = -1; j <= 10; ++j)
        for (int i = -1; i <= 12; ++i) {
          const bool interior = i >= 0 && i < 12 && j >= 0 && j < 10 && kk >= 0 && kk < 9;
          for (int d = 0; d < 3; ++d) {
            const double v = f.data[d * f.ncell + padded(i, j, kk)];
            total[d] += v;
            if (!interior)
              outside += std::abs(v);
            else if (solid[padded(i, j, kk)])
              in_solid += std::abs(v);
          }
        }
    for (int i = 0; i < m; ++i) {
      expected[0] += fx[i] * vol[i], expected[1] += fy[i] * vol[i], expected[2] += fz[i] * vol[i];
    }
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(total[d], expected[d], 1e-12 * m);
    EXPECT_EQ(in_solid, 0.0);
    EXPECT_EQ(outside, 0.0);
    for (auto& v : g.data) v = u01(rng);
    double* out[3] = {ux.data(), uy.data(), uz.data()};
    interpolate(mg, k, g.data.data(), pos, m, out);
    double lhs = 0, rhs = 0;
    for (int i = 0; i < m; ++i) lhs += (fx[i] * ux[i] + fy[i] * uy[i] + fz[i] * uz[i]) * vol[i];
    for (std::size_t c = 0; c < f.data.size(); ++c) rhs += f.data[c] * g.data[c];
    EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs));
    // a uniform field interpolates exactly even where the stencil is cut
    for (auto& v : g.data) v = 0.25;
    interpolate(mg, k, g.data.data(), pos, m, out);
    for (int i = 0; i < m; ++i) EXPECT_NEAR(ux[i], 0.25, 1e-14);
  }
}

}  // namespace
}  // namespace cloglb::kernels

namespace cloglb::kernels {
namespace {

// The row form's interpolation and the transposed stencils' spreading over a compact interleaved
// field against the listed form over the grid's planar field, for markers anywhere in a periodic
// box (rows that wrap stay listed), next to a solid slab and beside a non-periodic face (cut
// stencils stay listed), and most of them in row form. Both sum in another order (the row form
// axis by axis, the spreading per cell), so they agree to round-off: within 1e-14 of the largest
// value, against O(1) data. The spreading gives the same bits on 1, 2 and 3 threads.
TEST(Ibm, CompactFormsAgreeWithTheListedFormToRoundOff) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0, 1);
  for (bool periodic : {true, false}) {
    Field grid;
    std::vector<std::uint8_t> solid(grid.ncell, 0);
    for (int k = 0; k < 9; ++k)
      for (int j = 0; j < 10; ++j)
        for (int i = 0; i < 3; ++i) solid[(i + 1) + grid.sx * (j + 1) + grid.sxy * (k + 1)] = 1;
    MarkerGrid mg = grid.grid(periodic);
    mg.solid = solid.data();
    // more markers than the parallel spreading's threshold (256)
    const int m = 300, size = stencil_size(DeltaKernel::roma3);
    std::vector<double> x(m), y(m), z(m), fx(m), fy(m), fz(m), vol(m);
    for (int i = 0; i < m; ++i) {
      x[i] = 3.0 + 9.0 * u01(rng), y[i] = 10 * u01(rng), z[i] = 9 * u01(rng);
      fx[i] = u01(rng) - 0.5, fy[i] = u01(rng), fz[i] = -u01(rng), vol[i] = 0.5 + u01(rng);
    }
    const double* pos[3] = {x.data(), y.data(), z.data()};
    const double* F[3] = {fx.data(), fy.data(), fz.data()};
    MarkerStencils listed(mg, DeltaKernel::roma3, pos, m);
    // the same stencils, with their 1-D weights, over the sorted union of their cells
    std::vector<int> count(m);
    std::vector<std::int64_t> cells(m * size);
    std::vector<double> weights(m * size), axis(m * 9);
    std::vector<std::int32_t> rows(m * 9);
    Stencils compact{size, count.data(), cells.data(), weights.data(), axis.data(), rows.data()};
    build_stencils(mg, DeltaKernel::roma3, pos, m, compact);
    std::vector<std::int64_t> support;
    for (int i = 0; i < m; ++i)
      for (int t = 0; t < count[i]; ++t) support.push_back(cells[i * size + t]);
    std::sort(support.begin(), support.end());
    support.erase(std::unique(support.begin(), support.end()), support.end());
    for (int i = 0; i < m; ++i)
      for (int t = 0; t < count[i]; ++t)
        cells[i * size + t] =
            std::lower_bound(support.begin(), support.end(), cells[i * size + t]) -
            support.begin();
    find_rows(compact, m);
    int in_rows = 0;
    for (int i = 0; i < m; ++i) in_rows += rows[i * 9] >= 0;
    EXPECT_GT(in_rows, m / 4);
    EXPECT_LT(in_rows, m);  // some stay listed: cut by the slab or a face, or wrapped
    // interpolation of a random field
    for (auto& v : grid.data) v = u01(rng) - 0.5;
    const std::int64_t n = std::int64_t(support.size());
    std::vector<double> field(3 * n + 1, 0.0);  // + 1: the row form's padding
    for (std::int64_t k = 0; k < n; ++k)
      for (int d = 0; d < 3; ++d) field[3 * k + d] = grid.data[d * grid.ncell + support[k]];
    std::vector<double> a[3], b[3];
    for (int d = 0; d < 3; ++d) a[d].assign(m, 0.0), b[d].assign(m, 0.0);
    double* pa[3] = {a[0].data(), a[1].data(), a[2].data()};
    double* pb[3] = {b[0].data(), b[1].data(), b[2].data()};
    interpolate(listed.view, grid.ncell, grid.data.data(), m, pa);
    interpolate_interleaved(compact, field.data(), m, pb);
    double worst = 0;
    for (int d = 0; d < 3; ++d)
      for (int i = 0; i < m; ++i) worst = std::max(worst, std::abs(a[d][i] - b[d][i]));
    EXPECT_LT(worst, 1e-14) << "interpolation";
    // spreading, serial over the grid against the transposed one on 1, 2 and 3 threads (each
    // thread its range of cells)
    std::vector<double> spread_grid(3 * grid.ncell, 0.0);
    spread(listed.view, grid.ncell, F, vol.data(), m, spread_grid.data());
    std::vector<std::int64_t> first(n + 1);
    const std::int64_t entries = stencil_entries(compact, m);
    std::vector<std::int32_t> marker(entries);
    std::vector<double> weight(entries);
    const CellStencils transposed{first.data(), marker.data(), weight.data()};
    std::vector<std::int64_t> counts(3 * n);
    transpose_stencils(compact, m, vol.data(), n, 3, counts.data(), transposed);
    std::vector<double> packed(4 * m);
    pack_markers(F, m, packed.data());
    const int threads = omp_get_max_threads();
    std::vector<double> one_thread;
    for (int t : {1, 2, 3}) {
      omp_set_num_threads(t);
      std::vector<double> spread_compact(3 * n, -1.0);  // every cell is written
      spread_gathered(transposed, n, packed.data(), nullptr, spread_compact.data());
      double largest = 0, off = 0;
      for (std::int64_t k = 0; k < n; ++k)
        for (int d = 0; d < 3; ++d) {
          const double g = spread_grid[d * grid.ncell + support[k]];
          largest = std::max(largest, std::abs(g));
          off = std::max(off, std::abs(spread_compact[3 * k + d] - g));
        }
      EXPECT_LT(off, 1e-14 * largest) << t << " threads";
      if (t == 1)
        one_thread = spread_compact;
      else
        EXPECT_TRUE(spread_compact == one_thread) << t << " threads";
    }
    omp_set_num_threads(threads);
    // with a scale per cell: the same sums, scaled
    std::vector<double> scale(n), scaled(3 * n), plain(3 * n);
    for (auto& c : scale) c = 0.5 + u01(rng);
    spread_gathered(transposed, n, packed.data(), nullptr, plain.data());
    spread_gathered(transposed, n, packed.data(), scale.data(), scaled.data());
    for (std::int64_t k = 0; k < n; ++k)
      for (int d = 0; d < 3; ++d) EXPECT_EQ(scaled[3 * k + d], scale[k] * plain[3 * k + d]);
  }
}

// Spreading through the transposed stencils against the listed scatter, on a support big enough
// for the parallel loops (more markers and cells than kParallelMinimum): cells that many markers
// reach (more than a hundred entries), cells that none reaches (written as zero), and thread
// counts that split the entries unevenly; the transposition itself the same on 1, 2 and 3 threads.
// Reference: the listed scatter, summed in marker order; to round-off (1e-14 of the largest
// value, with O(1) data), and the same bits on 1, 2 and 3 threads.
TEST(Ibm, TransposedSpreadingMatchesTheListedScatterOnAnyThreadCount) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  // cells and markers both above the parallel loops' minimum
  const std::int64_t n = 8000, m = 5000, unreached = 50;
  const int size = stencil_size(DeltaKernel::roma3);
  std::vector<int> count(m);
  std::vector<std::int64_t> cells(m * size);
  std::vector<double> weights(m * size), vol(m), fx(m), fy(m), fz(m);
  for (std::int64_t i = 0; i < m; ++i) {
    count[i] = 1 + int(rng() % size);
    for (int t = 0; t < count[i]; ++t) {
      // every tenth marker reaches the crowded cell 17; the last `unreached` cells get nothing
      cells[i * size + t] = t == 0 && i % 10 == 0 ? 17 : std::int64_t(rng() % (n - unreached));
      weights[i * size + t] = u01(rng);
    }
    vol[i] = 0.5 + u01(rng);
    fx[i] = u01(rng) - 0.5, fy[i] = u01(rng), fz[i] = -u01(rng);
  }
  const Stencils st{size, count.data(), cells.data(), weights.data()};
  std::vector<double> reference(3 * n, 0.0);
  const double* F[3] = {fx.data(), fy.data(), fz.data()};
  for (std::int64_t i = 0; i < m; ++i)
    for (int t = 0; t < count[i]; ++t)
      for (int d = 0; d < 3; ++d)
        reference[3 * cells[i * size + t] + d] += weights[i * size + t] * vol[i] * F[d][i];
  const std::int64_t entries = stencil_entries(st, m);
  std::vector<std::int64_t> first(n + 1);
  std::vector<std::int32_t> marker(entries);
  std::vector<double> weight(entries);
  const CellStencils transposed{first.data(), marker.data(), weight.data()};
  // on 1, 2 and 3 threads: the same lists
  std::vector<std::int64_t> counts(3 * n);
  transpose_stencils(st, m, vol.data(), n, 1, counts.data(), transposed);
  for (int threads : {2, 3}) {
    std::vector<std::int64_t> first_again(n + 1);
    std::vector<std::int32_t> marker_again(entries);
    std::vector<double> weight_again(entries);
    transpose_stencils(st, m, vol.data(), n, threads, counts.data(),
                       {first_again.data(), marker_again.data(), weight_again.data()});
    EXPECT_TRUE(first_again == first && marker_again == marker && weight_again == weight)
        << threads << " threads";
  }
  EXPECT_GT(first[18] - first[17], 100);
  std::vector<double> packed(4 * m);
  pack_markers(F, m, packed.data());
  double largest = 0;
  for (double v : reference) largest = std::max(largest, std::abs(v));
  const int threads = omp_get_max_threads();
  std::vector<double> one_thread;
  for (int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    std::vector<double> field(3 * n, -1.0);
    spread_gathered(transposed, n, packed.data(), nullptr, field.data());
    double off = 0;
    for (std::int64_t k = 0; k < 3 * n; ++k) off = std::max(off, std::abs(field[k] - reference[k]));
    EXPECT_LT(off, 1e-14 * largest) << t << " threads";
    for (std::int64_t k = n - unreached; k < n; ++k)
      for (int d = 0; d < 3; ++d) EXPECT_EQ(field[3 * k + d], 0.0) << "cell " << k;
    if (t == 1)
      one_thread = field;
    else
      EXPECT_TRUE(field == one_thread) << t << " threads";
  }
  omp_set_num_threads(threads);
}

// The support found by marking and scanning against the sorted, deduplicated list of every
// stencil cell (std::sort and std::unique), on a grid of several scan chunks with stencils
// crowding some cells and never reaching others; the index it leaves in the marks, and the same
// result on 1, 2 and 3 threads. Exact: integers.
TEST(Ibm, SupportListsTheStencilCellsSortedOnAnyThreadCount) {
  std::mt19937 rng(9);
  const std::int64_t ncell = 5 * kSupportChunk + 123, m = 3000;
  const int size = 27;
  std::vector<int> count(m);
  std::vector<std::int64_t> cells(m * size);
  std::vector<double> weights(m * size, 1.0);
  for (std::int64_t i = 0; i < m; ++i) {
    count[i] = 1 + int(rng() % size);
    // the second chunk is never reached; every seventh marker touches cell 0 and the last cell
    for (int t = 0; t < count[i]; ++t) {
      std::int64_t c = std::int64_t(rng() % (ncell - kSupportChunk));
      if (c >= kSupportChunk) c += kSupportChunk;
      cells[i * size + t] = i % 7 == 0 && t == 0 ? 0 : i % 7 == 0 && t == 1 ? ncell - 1 : c;
    }
  }
  const Stencils st{size, count.data(), cells.data(), weights.data()};
  std::vector<std::int64_t> expected;
  for (std::int64_t i = 0; i < m; ++i)
    for (int t = 0; t < count[i]; ++t) expected.push_back(cells[i * size + t]);
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  const int threads = omp_get_max_threads();
  for (int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    std::vector<std::int32_t> mark(ncell, -1);
    std::vector<std::int64_t> chunk_counts(support_chunks(ncell) + 1);
    mark_stencil_cells(st, m, mark.data());
    const std::int64_t n = count_marked(mark.data(), ncell, chunk_counts.data());
    ASSERT_EQ(n, std::int64_t(expected.size())) << t << " threads";
    std::vector<std::int64_t> support(n);
    list_marked(mark.data(), ncell, chunk_counts.data(), support.data());
    EXPECT_TRUE(support == expected) << t << " threads";
    std::int64_t wrong = 0;
    for (std::int64_t k = 0; k < n; ++k) wrong += mark[support[k]] != k;
    EXPECT_EQ(wrong, 0) << t << " threads";
    EXPECT_EQ(std::count(mark.begin(), mark.end(), -1), ncell - n) << t << " threads";
  }
  omp_set_num_threads(threads);
  EXPECT_EQ(expected.front(), 0);
  EXPECT_EQ(expected.back(), ncell - 1);
}

}  // namespace
}  // namespace cloglb::kernels
