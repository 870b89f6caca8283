// Poiseuille flow in a square duct against the series solution (White, Viscous Fluid Flow, 3rd ed.,
// eq. 3-48), walls by halfway bounce-back. Halfway bounce-back with TRT is second-order accurate
// away from the exact planar case; the test asserts an observed order >= 1.8 over 8, 16, 32 cells.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/fluid.hpp"
#include "support/steady_state.hpp"

namespace cloglb {
namespace {

// u(y, z) for -a <= y, z <= a, with G the driving force density and mu the dynamic viscosity.
double duct_series(double y, double z, double a, double G, double mu) {
  double sum = 0;
  for (int i = 1; i < 400; i += 2) {
    const double k = i * M_PI / (2 * a);
    const double ratio = std::exp(k * (std::abs(z) - a)) * (1 + std::exp(-2 * k * std::abs(z))) /
                         (1 + std::exp(-2 * k * a));  // cosh(kz)/cosh(ka) without overflow
    sum += ((i - 1) / 2 % 2 ? -1.0 : 1.0) * (1 - ratio) * std::cos(k * y) / (i * i * i);
  }
  return 16 * a * a * G / (mu * M_PI * M_PI * M_PI) * sum;
}

// Relative L2 error of the steady duct flow at n x n cells.
double duct_error(int n) {
  lbm::FluidConfig c;
  c.cells = {1, n, n};
  c.collision.tau = 0.8;
  c.faces[2] = c.faces[3] = c.faces[4] = c.faces[5] = lbm::FaceKind::wall;
  const double nu = (c.collision.tau - 0.5) / 3.0;
  const double G = 8.0 * nu * 0.01 / (n * n);
  c.body_force = {G, 0, 0};
  lbm::Fluid fluid(c);
  fluid.initialize([](int, int, int, double&, double*) {});
  testing::run_to_steady(fluid, 1e-12, 500);
  double num = 0, den = 0;
  const double a = n / 2.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      const double exact = duct_series(j + 0.5 - a, k + 0.5 - a, a, G, nu);
      const double u = fluid.velocity()[fluid.grid().interior(0, j, k)];
      num += (u - exact) * (u - exact);
      den += exact * exact;
    }
  return std::sqrt(num / den);
}

TEST(SquareDuct, SeriesSolutionReference) {
  // centreline velocity of a square duct: 0.2947 G a^2 / mu (White, Table 3-2)
  EXPECT_NEAR(duct_series(0, 0, 1, 1, 1), 0.2947, 2e-4);
}

TEST(SquareDuct, SecondOrderConvergence) {
  const int n[3] = {8, 16, 32};
  double e[3];
  for (int i = 0; i < 3; ++i) e[i] = duct_error(n[i]);
  const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
  const double fit = std::log2(e[0] / e[2]) / 2.0;
  std::printf("duct L2 errors: n=8 %.3e  n=16 %.3e  n=32 %.3e; orders %.3f %.3f, fit %.3f\n", e[0],
              e[1], e[2], p1, p2, fit);
  EXPECT_LT(e[0], 0.05);
  EXPECT_GE(fit, 1.8);
  EXPECT_GE(p2, 1.8);
}

}  // namespace
}  // namespace cloglb
