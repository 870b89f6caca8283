// Unit checks of the lattice and the collision operators: D3Q19 moment isotropy (Qian et al. 1992),
// orthogonality of the MRT basis (d'Humieres et al. 2002), equilibrium as a fixed point, exact
// momentum gain F per step with Guo forcing, and MRT reducing to TRT when their rates coincide.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/d3q19.hpp"
#include "lbm/collision.hpp"
#include "lbm/fluid.hpp"

namespace cloglb {
namespace {

using namespace d3q19;

TEST(D3Q19, MomentsAreIsotropicToFourthOrder) {
  const int* c[3] = {cx, cy, cz};
  double sum = 0;
  for (int q = 0; q < Q; ++q) sum += w[q];
  EXPECT_NEAR(sum, 1.0, 1e-15);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double m1 = 0, m2 = 0;
      for (int q = 0; q < Q; ++q) {
        m1 += w[q] * c[a][q];
        m2 += w[q] * c[a][q] * c[b][q];
      }
      EXPECT_NEAR(m1, 0.0, 1e-15);
      EXPECT_NEAR(m2, a == b ? cs2 : 0.0, 1e-15);
      for (int g = 0; g < 3; ++g)
        for (int d = 0; d < 3; ++d) {
          double m4 = 0;
          for (int q = 0; q < Q; ++q) m4 += w[q] * c[a][q] * c[b][q] * c[g][q] * c[d][q];
          const double iso =
              ((a == b) * (g == d) + (a == g) * (b == d) + (a == d) * (b == g)) / 9.0;
          EXPECT_NEAR(m4, iso, 1e-15);
        }
    }
  for (int q = 0; q < Q; ++q) {
    EXPECT_EQ(cx[opposite(q)], -cx[q]);
    EXPECT_EQ(cy[opposite(q)], -cy[q]);
    EXPECT_EQ(cz[opposite(q)], -cz[q]);
  }
}

TEST(Mrt, BasisRowsAreOrthogonal) {
  const auto& M = lbm::mrt_basis();
  for (int a = 0; a < 19; ++a)
    for (int b = 0; b < 19; ++b) {
      double dot = 0;
      for (int q = 0; q < 19; ++q) dot += M[a][q] * M[b][q];
      if (a != b)
        EXPECT_NEAR(dot, 0.0, 1e-12) << a << "," << b;
      else
        EXPECT_GT(dot, 0.0);
    }
}

lbm::Fluid random_box(lbm::CollisionParams col, lbm::Precision p = lbm::Precision::float64) {
  lbm::FluidConfig c;
  c.cells = {6, 5, 4};
  c.collision = col;
  c.precision = p;
  c.body_force = {1e-5, 2e-5, -1e-5};
  lbm::Fluid f(c);
  f.initialize([](int i, int j, int k, double& rho, double* u) {
    rho = 1.0 + 0.01 * std::sin(1.3 * i + 0.7 * j);
    u[0] = 0.02 * std::sin(0.9 * j + k);
    u[1] = -0.01 * std::cos(1.1 * i);
    u[2] = 0.015 * std::sin(0.5 * i * k + j);
  });
  return f;
}

TEST(Collision, EquilibriumIsAFixedPoint) {
  for (auto model :
       {lbm::CollisionModel::bgk, lbm::CollisionModel::trt, lbm::CollisionModel::mrt}) {
    lbm::FluidConfig c;
    c.cells = {4, 4, 4};
    c.collision.model = model;
    lbm::Fluid f(c);
    f.initialize([](int, int, int, double& rho, double* u) {
      rho = 1.02;
      u[0] = 0.05, u[1] = -0.03, u[2] = 0.01;
    });
    const double before = f.population(7, f.grid().interior(1, 2, 3));
    for (int s = 0; s < 10; ++s) f.step(true);
    EXPECT_NEAR(f.population(7, f.grid().interior(1, 2, 3)), before, 1e-15)
        << lbm::to_string(model);
    EXPECT_NEAR(f.velocity()[f.grid().interior(0, 0, 0)], 0.05, 1e-15);
  }
}

TEST(Collision, GuoForcingAddsExactlyFPerCellPerStep) {
  for (auto model : {lbm::CollisionModel::trt, lbm::CollisionModel::mrt}) {
    lbm::CollisionParams col;
    col.model = model;
    col.tau = 0.9;
    lbm::Fluid f = random_box(col);
    auto momentum = [&](int d) {
      double m = 0;
      const int* c = d == 0 ? cx : (d == 1 ? cy : cz);
      for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 5; ++j)
          for (int i = 0; i < 6; ++i)
            for (int q = 0; q < Q; ++q) m += c[q] * f.population(q, f.grid().interior(i, j, k));
      return m;
    };
    const double m0 = momentum(0), m1 = momentum(1);
    const double mass0 = f.total_mass();
    for (int s = 0; s < 20; ++s) f.step();
    const double cells = 6 * 5 * 4;
    EXPECT_NEAR(momentum(0) - m0, 20 * cells * 1e-5, 1e-13);
    EXPECT_NEAR(momentum(1) - m1, 20 * cells * 2e-5, 1e-13);
    EXPECT_NEAR(f.total_mass(), mass0, 1e-12);
  }
}

TEST(Collision, MrtWithTrtRatesEqualsTrt) {
  lbm::CollisionParams trt;
  trt.tau = 0.75;
  lbm::CollisionParams mrt = trt;
  mrt.model = lbm::CollisionModel::mrt;
  mrt.mrt.bulk = mrt.mrt.even_ghost = 1.0 / trt.tau;  // odd ghosts default to the TRT odd rate
  lbm::Fluid a = random_box(trt), b = random_box(mrt);
  for (int s = 0; s < 50; ++s) {
    a.step();
    b.step();
  }
  double diff = 0;  // over the interior (a ghost's populations are a sweep's bookkeeping)
  for (int q = 0; q < Q; ++q)
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 6; ++i) {
          const std::int64_t x = a.grid().interior(i, j, k);
          diff = std::max(diff, std::abs(a.population(q, x) - b.population(q, x)));
        }
  EXPECT_LT(diff, 1e-13);
}

TEST(Collision, SinglePrecisionStorageTracksDouble) {
  lbm::CollisionParams col;
  lbm::Fluid a = random_box(col), b = random_box(col, lbm::Precision::float32);
  for (int s = 0; s < 100; ++s) {
    a.step(true);
    b.step(true);
  }
  double diff = 0;
  for (std::size_t i = 0; i < a.velocity().size(); ++i)
    diff = std::max(diff, std::abs(a.velocity()[i] - b.velocity()[i]));
  // deviations from w_q are O(1e-2) here, so float's 6e-8 relative precision gives ~1e-9 absolute
  EXPECT_LT(diff, 1e-7);
  EXPECT_GT(diff, 0.0);
}

TEST(Fluid, StreamedMomentsAreWhatTheSweepSees) {
  // the before-sweep hook's moments, shifted by F/2, are the velocity the collision uses
  lbm::CollisionParams col;
  lbm::Fluid f = random_box(col);
  f.step();
  std::vector<std::int64_t> cells;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i) cells.push_back(f.grid().interior(i, j, k));
  const std::size_t n = cells.size();
  std::vector<double> rho(n), jx(n), jy(n), jz(n);
  double* j[3] = {jx.data(), jy.data(), jz.data()};
  f.step(true, [&] { f.streamed_moments(cells.data(), std::int64_t(n), rho.data(), j); });
  const double F[3] = {1e-5, 2e-5, -1e-5};
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(rho[k], f.density()[cells[k]], 1e-15);
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR((j[d][k] + 0.5 * F[d]) / rho[k], f.velocity()[d * f.grid().ncell + cells[k]],
                  1e-15);
  }
}

TEST(Collision, TrtRatesFromMagicParameter) {
  lbm::CollisionParams p;
  p.tau = 0.8;
  p.magic = 3.0 / 16;
  const auto r = lbm::trt_rates(p);
  EXPECT_NEAR((1 / r.even - 0.5) * (1 / r.odd - 0.5), 3.0 / 16, 1e-15);
  p.model = lbm::CollisionModel::bgk;
  EXPECT_EQ(lbm::trt_rates(p).odd, lbm::trt_rates(p).even);
}

}  // namespace
}  // namespace cloglb
