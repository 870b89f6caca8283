// Stability at the extremes (fluid part): each runs within a stated tolerance.
// - tau = 0.501, 0.51 and 5: planar Poiseuille flow between halfway bounce-back walls (TRT with
//   Lambda = 3/16 makes the parabola exact on the lattice at any tau: Ginzburg & d'Humieres 2003),
//   started from the exact profile (equilibrium populations, so the stress is missing at first and
//   relaxes with the viscous time H^2 / (pi^2 nu), 19,000 steps at tau = 0.501), run for 30 of
//   those times: it ends on the parabola to 1e-9 of the peak, i.e. stable and exact;
// - lattice Mach 0.05, 0.15, 0.3: the Taylor-Green vortex's decay rate (Taylor & Green 1937)
//   within 0.03%, 0.2% and 0.6% (measured -0.0096%, -0.067%, -0.26%: the error grows as Ma^2, the
//   lattice's compressibility), and its total mass to round-off;
// - a closed box (walls, body force, a start with a stirred flow) for 10^6 steps (TRT): relative
//   mass drift below 1e-9; bounce-back and the collision conserve mass exactly, so what drifts is
//   round-off, at most about one ulp (1.1e-16) per step: 1.1e-10 over 10^6 steps (measured
//   8.2e-11, printed).
// Refusals (tau <= 0.5, Mach above run.max_mach) are tested in tests/app (tau_half, mach_too_high).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/fluid.hpp"

namespace cloglb {
namespace {

double poiseuille_drift(double tau) {
  const int H = 8;
  const double peak = 0.01, nu = (tau - 0.5) / 3.0, G = 8.0 * nu * peak / (H * H);
  lbm::FluidConfig c;
  c.cells = {1, 1, H};
  c.collision.tau = tau;
  c.faces[4] = c.faces[5] = lbm::FaceKind::wall;
  c.body_force = {G, 0, 0};
  lbm::Fluid fluid(c);
  auto exact = [&](int k) { return G / (2 * nu) * (k + 0.5) * (H - k - 0.5); };
  fluid.initialize([&](int, int, int k, double&, double* u) { u[0] = exact(k); });
  const int steps = std::max(20000, int(30 * H * H / (M_PI * M_PI * nu)));
  for (int s = 0; s < steps; ++s) fluid.step(s == steps - 1);
  double err = 0;
  for (int k = 0; k < H; ++k)
    err = std::max(err, std::abs(fluid.velocity()[fluid.grid().interior(0, 0, k)] - exact(k)));
  return err / peak;
}

class TauExtremes : public ::testing::TestWithParam<double> {};

TEST_P(TauExtremes, PoiseuilleStaysExact) {
  const double err = poiseuille_drift(GetParam());
  std::printf("tau %.3f: max deviation from the parabola %.2e of the peak\n", GetParam(), err);
  EXPECT_LT(err, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Tau, TauExtremes, ::testing::Values(0.501, 0.51, 5.0));

struct Decay {
  double rate_error, mass_drift;
};

Decay taylor_green(double mach) {
  const int n = 64;
  const double U = mach / std::sqrt(3.0), tau = 0.8, nu = (tau - 0.5) / 3.0, k = 2 * M_PI / n;
  lbm::FluidConfig c;
  c.cells = {n, n, 1};
  c.collision.tau = tau;
  lbm::Fluid fluid(c);
  fluid.initialize([&](int i, int j, int, double& rho, double* u) {
    u[0] = -U * std::cos(k * i) * std::sin(k * j);
    u[1] = U * std::sin(k * i) * std::cos(k * j);
    rho = 1.0 - 3.0 * U * U / 4.0 * (std::cos(2 * k * i) + std::cos(2 * k * j));
  });
  const double m0 = fluid.total_mass();
  auto energy = [&] {
    double e = 0;
    const auto& g = fluid.grid();
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto x = g.interior(i, j, 0);
        e += std::pow(fluid.velocity()[x], 2) + std::pow(fluid.velocity()[g.ncell + x], 2);
      }
    return e;
  };
  const int t1 = 200, t2 = 1200;
  for (int s = 1; s <= t1; ++s) fluid.step(s == t1);
  const double e1 = energy();
  for (int s = t1 + 1; s <= t2; ++s) fluid.step(s == t2);
  const double e2 = energy();
  const double rate = -std::log(e2 / e1) / (2.0 * (t2 - t1));
  return {rate / (2 * nu * k * k) - 1, std::abs(fluid.total_mass() / m0 - 1)};
}

TEST(MachExtremes, TaylorGreenDecayRate) {
  const double mach[] = {0.05, 0.15, 0.3}, tolerance[] = {3e-4, 2e-3, 6e-3};
  for (int m = 0; m < 3; ++m) {
    const Decay d = taylor_green(mach[m]);
    std::printf("Mach %.2f: decay rate error %+.3e, mass drift %.1e\n", mach[m], d.rate_error,
                d.mass_drift);
    EXPECT_LT(std::abs(d.rate_error), tolerance[m]) << "Mach " << mach[m];
    EXPECT_LT(d.mass_drift, 1e-12) << "Mach " << mach[m];
  }
}

TEST(LongRun, ClosedBoxMassDriftOverAMillionSteps) {
  lbm::FluidConfig c;
  c.cells = {8, 8, 8};
  c.collision.tau = 0.7;
  for (auto& f : c.faces) f = lbm::FaceKind::wall;
  c.body_force = {1e-5, -2e-5, 0.5e-5};
  lbm::Fluid fluid(c);
  fluid.initialize([](int i, int j, int k, double&, double* u) {
    u[0] = 0.02 * std::sin(0.8 * j) * std::sin(0.6 * k);
    u[1] = 0.02 * std::cos(i);
  });
  const double m0 = fluid.total_mass();
  for (int s = 0; s < 1000000; ++s) fluid.step(s == 999999);
  const double drift = std::abs(fluid.total_mass() / m0 - 1);
  double vmax = 0;
  for (double v : fluid.velocity()) vmax = std::max(vmax, std::abs(v));
  std::printf("10^6 steps: relative mass drift %.2e, largest velocity %.3e\n", drift, vmax);
  EXPECT_LT(drift, 1e-9);
  EXPECT_TRUE(std::isfinite(vmax));
  EXPECT_LT(vmax, 0.1);
}

}  // namespace
}  // namespace cloglb
