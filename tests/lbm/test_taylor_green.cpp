// Decay of the 2-D Taylor-Green vortex on a 64 x 64 x 1 periodic grid.
// Reference: u = U exp(-nu (kx^2 + ky^2) t) (Taylor & Green 1937); kinetic energy decays at twice
// that rate. Tolerance: 1% on the decay rate, for each collision model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/fluid.hpp"

namespace cloglb {
namespace {

double kinetic_energy(const lbm::Fluid& f) {
  const auto& g = f.grid();
  double e = 0;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const auto x = g.interior(i, j, 0);
      const double ux = f.velocity()[x], uy = f.velocity()[g.ncell + x];
      e += ux * ux + uy * uy;
    }
  return e;
}

double decay_rate_error(lbm::CollisionModel model) {
  constexpr int n = 64;
  constexpr double U = 0.01;
  lbm::FluidConfig c;
  c.cells = {n, n, 1};
  c.collision.model = model;
  c.collision.tau = 0.8;
  const double nu = (c.collision.tau - 0.5) / 3.0, k = 2 * M_PI / n;
  lbm::Fluid fluid(c);
  fluid.initialize([&](int i, int j, int, double& rho, double* u) {
    u[0] = -U * std::cos(k * i) * std::sin(k * j);
    u[1] = U * std::sin(k * i) * std::cos(k * j);
    rho = 1.0 -
          3.0 * U * U / 4.0 * (std::cos(2 * k * i) + std::cos(2 * k * j));  // p = c_s^2 (rho - 1)
  });
  const int t1 = 200, t2 = 1200;
  for (int s = 1; s <= t2; ++s) {
    fluid.step(s == t1 || s == t2);
    if (s == t1) {
      const double e1 = kinetic_energy(fluid);
      for (int r = t1 + 1; r < t2; ++r) fluid.step(false);
      fluid.step(true);
      const double e2 = kinetic_energy(fluid);
      const double rate = -std::log(e2 / e1) / (2.0 * (t2 - t1));
      const double expected = nu * 2 * k * k;
      std::printf("%s: decay rate %.6e, expected %.6e, error %.3e\n", lbm::to_string(model).c_str(),
                  rate, expected, rate / expected - 1);
      return rate / expected - 1;
    }
  }
  return 1.0;
}

TEST(TaylorGreen, DecayRateTrt) {
  EXPECT_LT(std::abs(decay_rate_error(lbm::CollisionModel::trt)), 0.01);
}
TEST(TaylorGreen, DecayRateBgk) {
  EXPECT_LT(std::abs(decay_rate_error(lbm::CollisionModel::bgk)), 0.01);
}
TEST(TaylorGreen, DecayRateMrt) {
  EXPECT_LT(std::abs(decay_rate_error(lbm::CollisionModel::mrt)), 0.01);
}

}  // namespace
}  // namespace cloglb
