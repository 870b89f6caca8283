// A resolved 5 um polystyrene particle held in the PDMS floor's primary DLVO minimum (Table 1,
// 0.1 M, zeta -37 / -23 mV, lubrication on) in quiescent water stays at rest when the DEM step is
// at most 0.15 of the Rayleigh time: measured rms velocity 1e-10..3e-10 m/s for 10-14 sub-steps of
// the 0.347 us fluid step (0.148-0.106 of t_R = 0.235 us), against 0.8-1.1 mm/s for 7-9 sub-steps
// (0.21-0.165). This is what `cloglb check` warns about above 0.15 (app/particle_checks.cpp) and
// why the fouling cases take 30 ns. Bound: 1e-6 m/s, 0.1% of the flow speed a deposit meets.
#include <gtest/gtest.h>

#include <cmath>

#include "support/dem_scenes.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb {
namespace {

double rms_speed(int substeps) {
  const double dx = 0.8333e-6, nu = 1e-6, rho = 1000, r = 2.5e-6;
  const Units units = Units::from_tau(dx, nu, 2.0, rho);
  const int n = 24;
  lbm::FluidConfig cfg;
  cfg.cells = {n, n, n};
  cfg.collision.tau = 2.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  geometry::Geometry walls;
  walls.add(geometry::HalfSpace{{0, 0, 0}, {0, 0, 1}});
  dem::DemConfig dc = testing::study_dlvo_config(units.dt() / substeps);
  dc.resistance = coupling::pair_resistance(coupling::lubrication_params(true, rho * nu, dx, r));
  dc.box.hi = {n * dx, n * dx, n * dx};
  dc.box.periodic = {true, true, false};
  dem::DemSystem dem(dc, &walls);
  dem.particles().add({12 * dx, 12 * dx, r + 0.3e-9}, {0, 0, 0}, r, 1000);  // in the primary min
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  double sum = 0;
  int samples = 0;
  for (int t = 0; t < 2000; ++t) {
    coupled.step();
    if (t >= 1000) sum += dem.particles().v(0).squaredNorm(), ++samples;
  }
  return std::sqrt(sum / samples);
}

TEST(AdheredParticle, AtRestWithTheDemStepAtMostFifteenPercentOfTheRayleighTime) {
  const double quiet = rms_speed(12);  // 28.9 ns, 0.12 of the Rayleigh time (the demos' step)
  const double loud = rms_speed(7);    // 49.6 ns, 0.21
  std::printf("rms speed of the adhered particle: %.3g m/s at 12 sub-steps, %.3g m/s at 7\n", quiet,
              loud);
  EXPECT_LT(quiet, 1e-6);
  // the jitter above the threshold is what the check warns of; if it ever goes away, the warning
  // in app/particle_checks.cpp should go with it
  EXPECT_GT(loud, 1e-4);
}

}  // namespace
}  // namespace cloglb
