// The forcing solve (kernels/marker_forcing.hpp) against its defining property: with the solved
// marker forces spread to the cells, the velocity the collision sees, u = (j + (F_body + F)/2)/rho,
// interpolated to every marker is the marker's target (no slip; tolerance 1e-9 of the unforced
// slip at a solve tolerance of 1e-12). Also: the cell force is the spread marker force (1e-12), the
// result does not depend on the starting guess (1e-8), and it is bitwise the same on 1 and 2
// threads (the dot products are summed in a fixed order). With a compliance c the marker velocity is
// the target less c f (1e-9 of the unforced slip), and the solve needs fewer iterations than
// without; with the markers' normals, less c (I - n n) f: the normal velocity is the target's
// (no penetration) and the tangential one slips (Navier slip).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "kernels/marker_forcing.hpp"
#include "kernels/parallel.hpp"

namespace cloglb::kernels {
namespace {

// A periodic box of n^3 cells (padded by one), markers on `spheres` random shells that may
// overlap, random density and momentum at the cells.
struct Scene {
  int n;
  std::int64_t sx, sxy, ncell;
  std::vector<double> x[3], volume, target[3], normal[3];
  std::vector<std::size_t> first;
  std::vector<int> count;
  std::vector<std::int64_t> cells, support;
  std::vector<double> weights, rho, j[3];
  double body[3] = {1e-6, -2e-6, 0.5e-6};
  double compliance = 0;
  bool tangential = false;  // the compliance on the tangential force only
  Stencils stencils;

  Scene(int n_, int spheres, int markers_per_sphere, unsigned seed)
      : n(n_), sx(n_ + 2), sxy((n_ + 2) * (n_ + 2)), ncell(std::int64_t(n_ + 2) * sxy) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    first.push_back(0);
    for (int s = 0; s < spheres; ++s) {
      const double c[3] = {n * u(rng), n * u(rng), n * u(rng)}, radius = 2 + 2 * u(rng);
      for (int m = 0; m < markers_per_sphere; ++m) {
        // even points on the shell (golden spiral)
        const double zz = 1 - 2 * (m + 0.5) / markers_per_sphere, rr = std::sqrt(1 - zz * zz);
        const double phi = m * 2.399963229728653;
        const double p[3] = {rr * std::cos(phi), rr * std::sin(phi), zz};
        for (int d = 0; d < 3; ++d) {
          double v = c[d] + radius * p[d];
          x[d].push_back(v - n * std::floor(v / n));
          target[d].push_back(0.01 * (u(rng) - 0.5));
          normal[d].push_back(p[d]);
        }
        volume.push_back(4 * M_PI * radius * radius / markers_per_sphere);
      }
      first.push_back(volume.size());
    }
    const std::int64_t M = std::int64_t(volume.size());
    const int size = stencil_size(DeltaKernel::roma3);
    count.resize(M);
    cells.resize(M * size);
    weights.resize(M * size);
    stencils = {size, count.data(), cells.data(), weights.data()};
    const MarkerGrid g{ncell, sx, sxy, {n, n, n}, {true, true, true}};
    const double* xp[3] = {x[0].data(), x[1].data(), x[2].data()};
    build_stencils(g, DeltaKernel::roma3, xp, M, stencils);
    for (std::int64_t m = 0; m < M; ++m)
      for (int t = 0; t < count[m]; ++t) support.push_back(cells[m * size + t]);
    std::sort(support.begin(), support.end());
    support.erase(std::unique(support.begin(), support.end()), support.end());
    for (std::size_t k = 0; k < support.size(); ++k) {
      rho.push_back(0.9 + 0.2 * u(rng));
      for (int d = 0; d < 3; ++d) j[d].push_back(0.01 * (u(rng) - 0.5));
    }
  }

  std::int64_t markers() const { return std::int64_t(volume.size()); }

  MarkerForcingProblem problem() const {
    MarkerForcingProblem p;
    p.stencils = stencils;
    p.ncell = ncell;
    p.markers = markers();
    p.volume = volume.data();
    for (int d = 0; d < 3; ++d) p.target[d] = target[d].data(), p.j[d] = j[d].data();
    p.support_cells = std::int64_t(support.size());
    p.support = support.data();
    p.rho = rho.data();
    p.body_force = body;
    p.compliance = compliance;
    if (tangential)
      for (int d = 0; d < 3; ++d) p.normal[d] = normal[d].data();
    return p;
  }
};

struct Solution {
  std::vector<double> f[3], cell_force;
  MarkerForcingResult result;
};

Solution solve(const Scene& s, double tolerance, const std::vector<double>* guess = nullptr) {
  const std::int64_t M = s.markers();
  Solution out;
  std::vector<double> r[3], dir[3], img[3], scratch(3 * s.ncell, 0.0);
  out.cell_force.assign(3 * s.ncell, 0.0);
  MarkerForcingWork w;
  for (int d = 0; d < 3; ++d) {
    out.f[d].assign(M, 0.0);
    if (guess)
      for (std::int64_t m = 0; m < M; ++m) out.f[d][m] = (*guess)[3 * m + d];
    r[d].assign(M, 0.0), dir[d].assign(M, 0.0), img[d].assign(M, 0.0);
    w.force[d] = out.f[d].data(), w.residual[d] = r[d].data();
    w.direction[d] = dir[d].data(), w.image[d] = img[d].data();
  }
  w.cell_force = out.cell_force.data();
  w.cell_scratch = scratch.data();
  std::vector<double> factor(s.ncell);  // room for any support
  w.cell_factor = factor.data();
  out.result = solve_marker_forcing(s.problem(), w, tolerance, 1000);
  return out;
}

// The velocity the collision sees with the solved force, interpolated to the markers, less the
// target plus the Navier slip c f: zero when the solve is exact.
double worst_slip_error(const Scene& s, const Solution& sol) {
  std::vector<double> u(3 * s.ncell, 0.0);
  for (std::size_t k = 0; k < s.support.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const std::int64_t x = d * s.ncell + s.support[k];
      u[x] = (s.j[d][k] + 0.5 * (s.body[d] + sol.cell_force[x])) / s.rho[k];
    }
  std::vector<double> um[3];
  for (auto& v : um) v.assign(s.markers(), 0.0);
  double* up[3] = {um[0].data(), um[1].data(), um[2].data()};
  interpolate(s.stencils, s.ncell, u.data(), s.markers(), up);
  double worst = 0;
  for (std::int64_t m = 0; m < s.markers(); ++m) {
    double fn = 0;
    if (s.tangential)
      for (int d = 0; d < 3; ++d) fn += s.normal[d][m] * sol.f[d][m];
    for (int d = 0; d < 3; ++d) {
      const double slipping_force = sol.f[d][m] - fn * (s.tangential ? s.normal[d][m] : 0.0);
      worst = std::max(worst, std::abs(um[d][m] - s.target[d][m] + s.compliance * slipping_force));
    }
  }
  return worst;
}

TEST(MarkerForcing, SolvedForcesLeaveNoSlipAtTheMarkers) {
  const Scene s(16, 3, 60, 7);  // three shells in a 16^3 box: their stencils overlap
  const Solution sol = solve(s, 1e-12);
  ASSERT_TRUE(sol.result.converged);
  EXPECT_GT(sol.result.unforced_slip, 0.0);
  EXPECT_LT(sol.result.iterations, 3 * s.markers());
  EXPECT_LT(worst_slip_error(s, sol), 1e-9 * 0.01);
  // the cell force is the spread marker force
  std::vector<double> spread_force(3 * s.ncell, 0.0);
  const double* fp[3] = {sol.f[0].data(), sol.f[1].data(), sol.f[2].data()};
  spread(s.stencils, s.ncell, fp, s.volume.data(), s.markers(), spread_force.data());
  for (std::int64_t c : s.support)
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(sol.cell_force[d * s.ncell + c], spread_force[d * s.ncell + c], 1e-12);
}

TEST(MarkerForcing, ComplianceGivesNavierSlipAndBetterConditioning) {
  Scene s(16, 3, 60, 7);
  const Solution stiff = solve(s, 1e-10);
  s.compliance = 0.12;  // the default slip length of 0.02 cells at tau = 1
  const Solution slipping = solve(s, 1e-10);
  ASSERT_TRUE(stiff.result.converged && slipping.result.converged);
  EXPECT_LT(worst_slip_error(s, slipping), 1e-9 * 0.01);
  EXPECT_LT(slipping.result.iterations, stiff.result.iterations);
}

TEST(MarkerForcing, TangentialComplianceSlipsWithoutPenetration) {
  Scene s(16, 3, 60, 7);
  s.compliance = 0.12;
  s.tangential = true;
  const Solution sol = solve(s, 1e-10);
  ASSERT_TRUE(sol.result.converged);
  EXPECT_LT(worst_slip_error(s, sol), 1e-9 * 0.01);
  // the tangential force is not zero, so the test above did test a slip
  double tangential = 0;
  for (std::int64_t m = 0; m < s.markers(); ++m) {
    double fn = 0;
    for (int d = 0; d < 3; ++d) fn += s.normal[d][m] * sol.f[d][m];
    for (int d = 0; d < 3; ++d) tangential = std::max(tangential, std::abs(sol.f[d][m] - fn * s.normal[d][m]));
  }
  EXPECT_GT(s.compliance * tangential, 1e-3 * sol.result.unforced_slip);
}

TEST(MarkerForcing, ResultDoesNotDependOnTheStartingGuess) {
  const Scene s(16, 2, 50, 11);
  const Solution cold = solve(s, 1e-12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<double> guess(3 * s.markers());
  for (double& g : guess) g = u(rng);
  const Solution warm = solve(s, 1e-12, &guess);
  ASSERT_TRUE(cold.result.converged && warm.result.converged);
  for (std::int64_t m = 0; m < s.markers(); ++m)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(cold.f[d][m], warm.f[d][m], 1e-8);
  // the previous step's answer as the guess: nothing left to do
  std::vector<double> exact(3 * s.markers());
  for (std::int64_t m = 0; m < s.markers(); ++m)
    for (int d = 0; d < 3; ++d) exact[3 * m + d] = cold.f[d][m];
  EXPECT_EQ(solve(s, 1e-6, &exact).result.iterations, 0);
}

// The immersed boundary's layout: the cell fields compact over the support with interleaved
// components, the stencils in row form where they have it and transposed for spreading. The same
// solve as over the grid's planar fields, to round-off: the two sum in different orders, and the
// conjugate gradients carry the differences through their iterations, so the bound is 1e-13 of
// the largest force (the solve itself stops at a relative slip of 1e-8).
TEST(MarkerForcing, CompactInterleavedFieldsSolveLikeTheGridsFieldsToRoundOff) {
  Scene s(16, 3, 60, 7);
  s.compliance = 0.12;
  s.tangential = true;
  const Solution grid = solve(s, 1e-8);
  // the stencils again, with their 1-D weights, indexing the support
  const std::int64_t M = s.markers();
  const int size = s.stencils.size;
  std::vector<int> count(M);
  std::vector<std::int64_t> cells(M * size), ids(s.support.size());
  std::vector<double> weights(M * size), axis(M * 9);
  std::vector<std::int32_t> rows(M * 9);
  const Stencils compact{size, count.data(), cells.data(), weights.data(), axis.data(),
                         rows.data()};
  const MarkerGrid g{s.ncell, s.sx, s.sxy, {s.n, s.n, s.n}, {true, true, true}};
  const double* xp[3] = {s.x[0].data(), s.x[1].data(), s.x[2].data()};
  build_stencils(g, DeltaKernel::roma3, xp, M, compact);
  for (std::int64_t m = 0; m < M; ++m)
    for (int t = 0; t < count[m]; ++t)
      cells[m * size + t] =
          std::lower_bound(s.support.begin(), s.support.end(), cells[m * size + t]) -
          s.support.begin();
  find_rows(compact, M);
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = std::int64_t(k);
  MarkerForcingProblem p = s.problem();
  p.stencils = compact;
  p.ncell = std::int64_t(ids.size());
  p.support = ids.data();
  p.interleaved = true;
  const std::int64_t n = std::int64_t(ids.size());
  std::vector<std::int64_t> first(n + 1);
  std::vector<std::int32_t> marker(stencil_entries(compact, M));
  std::vector<double> weight(marker.size());
  p.transposed = CellStencils{first.data(), marker.data(), weight.data()};
  std::vector<std::int64_t> counts(2 * n);
  transpose_stencils(compact, M, s.volume.data(), n, 2, counts.data(), p.transposed);
  std::vector<double> f[3], r[3], dir[3], img[3];
  std::vector<double> cell_force(3 * ids.size(), 0.0), scratch(3 * ids.size() + 1, 0.0);
  std::vector<double> packed(4 * M);
  MarkerForcingWork w;
  for (int d = 0; d < 3; ++d) {
    f[d].assign(M, 0.0), r[d].assign(M, 0.0), dir[d].assign(M, 0.0), img[d].assign(M, 0.0);
    w.force[d] = f[d].data(), w.residual[d] = r[d].data();
    w.direction[d] = dir[d].data(), w.image[d] = img[d].data();
  }
  w.cell_force = cell_force.data();
  w.cell_scratch = scratch.data();
  w.packed = packed.data();
  std::vector<double> factor(ids.size());
  w.cell_factor = factor.data();
  const MarkerForcingResult result = solve_marker_forcing(p, w, 1e-8, 1000);
  EXPECT_EQ(result.iterations, grid.result.iterations);
  double largest = 0, off = 0;
  for (int d = 0; d < 3; ++d)
    for (std::int64_t m = 0; m < M; ++m) {
      largest = std::max(largest, std::abs(grid.f[d][m]));
      off = std::max(off, std::abs(f[d][m] - grid.f[d][m]));
    }
  EXPECT_LT(off, 1e-13 * largest) << "marker forces";
  double largest_cell = 0, off_cell = 0;
  for (std::size_t k = 0; k < ids.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const double g = grid.cell_force[d * s.ncell + s.support[k]];
      largest_cell = std::max(largest_cell, std::abs(g));
      off_cell = std::max(off_cell, std::abs(cell_force[3 * k + d] - g));
    }
  EXPECT_LT(off_cell, 1e-13 * largest_cell) << "cell forces";
  std::printf("compact against grid fields: marker forces %.2e, cell forces %.2e of the "
              "largest\n",
              off / largest, off_cell / largest_cell);
  int in_rows = 0;
  for (std::int64_t m = 0; m < M; ++m) in_rows += rows[m * 9] >= 0;
  EXPECT_GT(in_rows, M / 2);
}

TEST(MarkerForcing, BitwiseTheSameOnOneAndTwoThreads) {
  // enough markers for the parallel loops to run in parallel
  const Scene s(40, 30, 200, 5);
  ASSERT_GT(s.markers(), kParallelMinimum);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Solution one = solve(s, 1e-6);
  omp_set_num_threads(2);
  const Solution two = solve(s, 1e-6);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.result.iterations, two.result.iterations);
  for (int d = 0; d < 3; ++d) EXPECT_TRUE(one.f[d] == two.f[d]);
}

}  // namespace
}  // namespace cloglb::kernels
