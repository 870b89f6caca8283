// The sub-step drag (coupling/substep_drag.hpp):
// - its coefficients against the formulas they come from: at a Stokes layer much thicker than
//   the sphere (dt -> infinity) the steady Stokes drag 6 pi mu R and torque 8 pi mu R^3; at the
//   colloid case's step (R = 2.5 um, nu = 1e-6 m^2/s, dt = 0.347 us) the oscillatory values
//   6 pi mu R (1 + R/delta), 8 pi mu R^3 (1 + R/(3 delta)), delta = sqrt(2 nu dt / pi),
//   evaluated by hand: R/delta = 5.32 (to 1e-3);
// - in the DEM (DemSystem::set_relative_drag): a free particle's velocity and spin relax towards
//   the reference as exp(-c t / m) and exp(-c_r t / I), integrated exactly (to 1e-12 at
//   c dt / m = 0.02, and without overshoot at c dt / m = 50); the same after one step of dt as
//   after ten of dt / 10 (to 1e-12);
// - with a lump (DemSystem::set_drag_lump): the particle and its lump of mass M, with forces F
//   and L, move as the exact pair: their centre of mass at (m v + M V + (F + L) t) / (m + M), their
//   relative velocity relaxing to (F M - L m) / (c (m + M)) as exp(-c (1/m + 1/M) t) (to 1e-12 at
//   c dt / m = 0.02 and 50), and the drag impulse the DEM reports is the lump's loss, L t - M dV.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/substep_drag.hpp"
#include "dem/dem_system.hpp"

namespace cloglb {
namespace {

TEST(SubstepDrag, SteadyStokesLimitAndOscillatoryValue) {
  const double mu = 1e-3, nu = 1e-6, R = 2.5e-6;
  const coupling::SubstepDrag slow = coupling::substep_drag(mu, nu, R, 1e6);
  EXPECT_NEAR(slow.translational / (6 * M_PI * mu * R), 1.0, 1e-5);
  EXPECT_NEAR(slow.rotational / (8 * M_PI * mu * R * R * R), 1.0, 1e-5);
  const coupling::SubstepDrag colloid = coupling::substep_drag(mu, nu, R, 0.347e-6);
  EXPECT_NEAR(colloid.translational / (6 * M_PI * mu * R), 1 + 5.32, 6e-3);
  EXPECT_NEAR(colloid.rotational / (8 * M_PI * mu * R * R * R), 1 + 5.32 / 3, 2e-3);
}

double relaxed(double c_dt_over_m, int steps, bool spin, double dt = 1e-6) {
  const double m = 1e-12;
  dem::DemConfig cfg;
  cfg.dt = dt;
  cfg.box.hi = {1, 1, 1};
  dem::DemSystem dem(cfg, nullptr);
  dem.particles().add({0.5, 0.5, 0.5}, {0, 0, 0}, 1e-5, m / (4.0 / 3.0 * M_PI * 1e-15));
  const double I = dem.particles().inertia[0];
  const double c = c_dt_over_m * m / 1e-6, c_r = c_dt_over_m * I / 1e-6;
  // reference (1, 0, 0) m/s and (0, 0, 2) 1/s; the particle starts at rest
  dem.set_relative_drag(0, spin ? 0 : c, spin ? c_r : 0, {1, 0, 0}, {0, 0, 2});
  for (int s = 0; s < steps; ++s) dem.step();
  return spin ? 1 - dem.particles().w(0)[2] / 2 : 1 - dem.particles().v(0)[0];
}

TEST(SubstepDrag, DemRelaxesTowardsTheReferenceExactly) {
  for (bool spin : {false, true}) {
    EXPECT_NEAR(relaxed(0.02, 50, spin), std::exp(-1.0), 1e-12) << spin;
    const double stiff = relaxed(50, 3, spin);
    EXPECT_NEAR(stiff, std::exp(-150.0), 1e-12) << spin;  // no overshoot past the reference
    EXPECT_NEAR(relaxed(2, 1, spin), relaxed(2, 10, spin, 1e-7), 1e-12) << spin;
  }
}

TEST(SubstepDrag, DemMovesAParticleAndItsLumpAsAnExactPair) {
  for (double c_dt_over_m : {0.02, 50.0}) {
    const double m = 1e-12, M = 2.5e-12, dt = 1e-6, F = 3e-7, L = -1e-7;
    const int steps = 40;
    dem::DemConfig cfg;
    cfg.dt = dt;
    cfg.box.hi = {1, 1, 1};
    dem::DemSystem dem(cfg, nullptr);
    dem.particles().add({0.5, 0.5, 0.5}, {0, 0, 0}, 1e-5, m / (4.0 / 3.0 * M_PI * 1e-15));
    const double c = c_dt_over_m * m / dt;
    dem.set_external_force(0, {F, 0, 0});
    dem.set_relative_drag(0, c, 0, {1, 0, 0}, {0, 0, 0});
    dem.set_drag_lump(0, M, {L, 0, 0});
    dem.reset_drag_impulse();
    for (int s = 0; s < steps; ++s) dem.step();
    const double t = steps * dt, v = dem.particles().v(0)[0], V = dem.drag_reference(0)[0];
    const double centre = (M * 1.0 + (F + L) * t) / (m + M);
    const double target = (F * M - L * m) / (c * (m + M));
    const double relative = target + (0.0 - 1.0 - target) * std::exp(-c * (1 / m + 1 / M) * t);
    std::printf("c dt/m %g: v %.12f V %.12f, pair %.12f %.12f\n", c_dt_over_m, v, V,
                centre + M / (m + M) * relative, centre - m / (m + M) * relative);
    EXPECT_NEAR((m * v + M * V) / (m + M), centre, 1e-12);
    EXPECT_NEAR(v - V, relative, 1e-12);
    EXPECT_NEAR(dem.drag_impulse(0)[0], L * t - M * (V - 1.0), 1e-12 * M);
  }
}

}  // namespace
}  // namespace cloglb
