// Unresolved (point-particle) coupling (coupling/unresolved_coupling.hpp):
// - momentum: particles launched through resting fluid in a periodic box give all their momentum
//   to it, and fluid + particle momentum (less the drag the fluid has still to receive,
//   pending_reaction) stays constant to round-off: 1e-9 of the initial
//   particle momentum, which is 3e-4 in lattice units against a fluid momentum summed from
//   78,000 populations of order 0.05 that each carry a round-off of 1e-17 per step (a missing
//   factor or sign would show as a drift of order 1);
// - a single sphere (d = 0.1 dx) settling in a large periodic box (the fluid carries the
//   opposite mean body force, as a hydrostatic pressure gradient would) reaches the Stokes
//   velocity (rho_p - rho_f) g d^2 / (18 mu) within 5%. The method's known finite-size errors:
//   the sphere sees its own smoothed force (it falls faster) and its own solid fraction (Koch-Hill
//   F0 grows as sqrt(phi)), both about 1-2% here;
// - stability at the stiff end: a channel 8 cells wide filled with a neutrally buoyant
//   suspension (phi 0.3, 8 spheres per cell), whose drag holds each sphere to its fluid 80 times
//   faster than the step (K dt / m = 80), driven by a body force: it flows, with every velocity
//   finite and below the fastest that model A allows a suspension moving with its fluid,
//   U_clear / eps (its viscous term is div(eps tau)), after 1000 steps (2.6 viscous times,
//   w^2 / nu). Solving fluid and particles in turn instead went non-finite here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "coupling/unresolved_coupling.hpp"
#include "kernels/d3q19.hpp"

namespace cloglb {
namespace {

using Eigen::Vector3d;

double fluid_momentum_x(const lbm::Fluid& f, int d) {
  const auto& g = f.grid();
  double m = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const auto x = g.interior(i, j, k);
        for (int q = 0; q < 19; ++q) {
          const int c[3] = {d3q19::cx[q], d3q19::cy[q], d3q19::cz[q]};
          m += f.population(q, x) * c[d];
        }
      }
  return m;
}

TEST(UnresolvedCoupling, MomentumIsConservedToRoundOff) {
  const double dx = 10e-6, nu = 1e-6, rho = 1000;
  const Units units = Units::from_tau(dx, nu, 1.0, rho);
  lbm::FluidConfig fc;
  fc.cells = {16, 16, 16};
  fc.collision.tau = 1.0;
  lbm::Fluid fluid(fc);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  dc.dt = units.dt() / 20;
  dc.box.hi = Vector3d::Constant(16 * dx);
  dc.box.periodic = {true, true, true};
  dem::DemSystem dem(dc);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 20; ++i)
    dem.particles().add(16 * dx * Vector3d(u(rng), u(rng), u(rng)),
                        1e-3 * Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), 1e-6, 2500);
  coupling::UnresolvedCouplingConfig cc;
  cc.dem_substeps = 20;
  coupling::UnresolvedCoupling coupled(fluid, dem, units, cc, rho * nu);
  auto total = [&](int d) {
    // fluid momentum in lattice units -> SI (mass rho dx^3, velocity dx/dt)
    double m = fluid_momentum_x(fluid, d) * rho * dx * dx * dx * dx / units.dt();
    const auto& p = dem.particles();
    for (std::size_t i = 0; i < p.size(); ++i) m += p.mass[i] * p.velocity[d][i];
    // the particles' own-velocity drag of the last step, which the fluid receives in the next
    return m - coupled.pending_reaction()[d] * units.dt();
  };
  double scale = 0, before[3];
  for (int d = 0; d < 3; ++d) {
    before[d] = total(d);
    for (std::size_t i = 0; i < dem.particles().size(); ++i)
      scale += dem.particles().mass[i] * std::abs(dem.particles().velocity[d][i]);
  }
  for (int s = 0; s < 200; ++s) coupled.step();
  double particle_momentum = 0;
  for (std::size_t i = 0; i < dem.particles().size(); ++i)
    particle_momentum += dem.particles().mass[i] * dem.particles().v(i).norm();
  std::printf("particle momentum left %.3e of %.3e; drift", particle_momentum, scale);
  for (int d = 0; d < 3; ++d) {
    const double drift = (total(d) - before[d]) / scale;
    std::printf(" %.2e", drift);
    EXPECT_LT(std::abs(drift), 1e-9) << "axis " << d;
  }
  std::printf("\n");
  EXPECT_LT(particle_momentum, 0.5 * scale) << "the drag must have acted";
}

TEST(UnresolvedCoupling, SingleSphereReachesStokesVelocity) {
  const double dx = 20e-6, nu = 1e-6, rho = 1000, rho_p = 2000, d = 0.1 * dx, g = 9.81;
  const Units units = Units::from_tau(dx, nu, 1.0, rho);
  const int L = 32;
  const double mu = rho * nu, v_stokes = (rho_p - rho) * g * d * d / (18 * mu);
  const double weight = (rho_p - rho) * M_PI / 6 * d * d * d * g;
  lbm::FluidConfig fc;
  fc.cells = {L, L, L};
  fc.collision.tau = 1.0;
  // the mean pressure gradient that carries the particle's weight in a periodic box
  fc.body_force = {0, 0, units.force_density_to_lattice(-weight / std::pow(L * dx, 3))};
  lbm::Fluid fluid(fc);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  dc.gravity = {0, 0, g};    // along +z: the particle falls up, away from nothing in particular
  const int substeps = 100;  // the response time rho_p d^2 / (18 mu) is 1/20 of the fluid step
  dc.dt = units.dt() / substeps;
  dc.box.hi = Vector3d::Constant(L * dx);
  dc.box.periodic = {true, true, true};
  dem::DemSystem dem(dc);
  dem.particles().add(Vector3d(0.5, 0.5, 0.3) * L * dx, Vector3d::Zero(), 0.5 * d, rho_p);
  coupling::UnresolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  cc.map =
      coupling::VoidFractionMap::smoothed;  // the divided map: tests/coupling/test_volume_averaged
  cc.smoothing_cells = 2.0;
  coupling::UnresolvedCoupling coupled(fluid, dem, units, cc, mu);
  for (int s = 0; s < 1500; ++s) coupled.step();
  // the particle's speed relative to the mean fluid velocity (the box's fluid drifts slowly)
  const double v = dem.particles().velocity[2][0];
  std::printf("settling velocity %.4e m/s, Stokes %.4e m/s (%+.2f%%), eps at the particle %.8f\n",
              v, v_stokes, 100 * (v / v_stokes - 1), coupled.void_fraction(0));
  EXPECT_NEAR(v / v_stokes, 1.0, 0.05);
}

TEST(UnresolvedCoupling, DenseSuspensionHeldByItsDragFlowsStablyThroughAChannel) {
  const double dx = 10e-6, nu = 1e-6, rho = 1000, mu = rho * nu;
  const Units units = Units::from_tau(dx, nu, 1.0, rho);
  const int W = 8;
  lbm::FluidConfig fc;
  fc.cells = {W, 4, 4};
  fc.collision.tau = 1.0;
  fc.faces[0] = fc.faces[1] = lbm::FaceKind::wall;
  const double w = W * dx, U = 1e-5, G = 8 * mu * U / (w * w);  // U: the clear channel's peak
  fc.body_force[1] = units.force_density_to_lattice(-G);
  lbm::Fluid fluid(fc);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  const int substeps = 20;
  dc.dt = units.dt() / substeps;
  dc.box.hi = Vector3d(W * dx, 4 * dx, 4 * dx);
  dc.box.periodic = {false, true, true};
  dem::DemSystem dem(dc);
  const double phi = 0.3, d = dx * std::cbrt(phi / (8 * M_PI / 6));
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 2 * W; ++i)
        dem.particles().add(0.5 * dx * Vector3d(i + 0.5, j + 0.5, k + 0.5), Vector3d::Zero(),
                            0.5 * d, rho);
  coupling::UnresolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  coupling::UnresolvedCoupling coupled(fluid, dem, units, cc, mu);
  const double m = dem.particles().mass[0];
  const double K = coupling::drag_coefficient(coupling::DragLaw::koch_hill, d, 1 - phi, mu, rho, 0);
  for (int step = 0; step < 1000; ++step) coupled.step();
  double fastest = 0, slowest = 1e9;
  bool finite = true;
  for (std::size_t i = 0; i < dem.particles().size(); ++i) {
    const double v = dem.particles().v(i).norm();
    finite = finite && std::isfinite(v);
    fastest = std::max(fastest, v);
    slowest = std::min(slowest, v);
  }
  double fluid_fastest = 0;
  for (double u : fluid.velocity()) {
    finite = finite && std::isfinite(u);
    fluid_fastest = std::max(fluid_fastest, std::abs(units.velocity_to_si(u)));
  }
  std::printf("K dt / m %.0f: particles %.3f-%.3f U, fluid up to %.3f U (bound 1/eps = %.3f)\n",
              K * units.dt() / m, slowest / U, fastest / U, fluid_fastest / U, 1 / (1 - phi));
  ASSERT_TRUE(finite);
  EXPECT_GT(K * units.dt() / m, 50);
  EXPECT_LT(fastest, U / (1 - phi));
  EXPECT_LT(fluid_fastest, U / (1 - phi));
  EXPECT_GT(slowest, 0.05 * U);  // it flows
}

}  // namespace
}  // namespace cloglb
