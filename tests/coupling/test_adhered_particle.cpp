// A resolved 5 um polystyrene particle held in the PDMS floor's primary DLVO minimum (Table 1,
// 0.1 M, zeta -37 / -23 mV) in quiescent water stays at rest (rms speed <= 1e-6 m/s, 0.1% of the
// flow speed a deposit meets) at DEM steps up to 0.3 of the Rayleigh time t_R = 0.235 us (5, 7
// and 12 sub-steps of the 0.347 us fluid step: 0.295, 0.21 and 0.12 t_R), with lubrication on
// and off. With the contact, DLVO and lubrication forces fed back through the fluid shell one
// fluid step late, it jittered at 0.8-1.1 mm/s above 0.15 t_R; without lubrication, where nothing
// else damps its ringing on the Hertz/DLVO contact (period about six fluid steps), the held fluid
// force pumped it to 0.04 m/s rms at every step. The sub-steps now carry the drag of the motion
// the fluid step has not seen (coupling/substep_drag.hpp), and the CDT rolling torque no longer
// chatters about rest (dem/rolling_friction.hpp), which that drag turned into a steady roll.
#include <gtest/gtest.h>

#include <cmath>

#include "support/colloid_fluid.hpp"
#include "support/dem_scenes.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb {
namespace {

double rms_speed(int substeps, bool lubrication) {
  const int n = 24;
  const testing::ColloidFluid cf = testing::colloid_fluid(n, true);
  const double dx = cf.dx, nu = cf.nu, rho = cf.rho, r = cf.radius;
  const Units units = cf.units;
  lbm::Fluid fluid(cf.config);
  fluid.initialize([](int, int, int, double&, double*) {});
  geometry::Geometry walls;
  walls.add(geometry::HalfSpace{{0, 0, 0}, {0, 0, 1}});
  dem::DemConfig dc = testing::study_dlvo_config(units.dt() / substeps);
  dc.resistance =
      coupling::pair_resistance(coupling::lubrication_params(lubrication, rho * nu, dx, r));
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

TEST(AdheredParticle, AtRestAtDemStepsUpToThreeTenthsOfTheRayleighTime) {
  for (bool lubrication : {true, false})
    for (int substeps : {12, 7, 5}) {
      const double rms = rms_speed(substeps, lubrication);
      std::printf("rms speed of the adhered particle, %d sub-steps, lubrication %s: %.3g m/s\n",
                  substeps, lubrication ? "on" : "off", rms);
      EXPECT_LT(rms, 1e-6) << substeps << " sub-steps, lubrication " << lubrication;
    }
}

}  // namespace
}  // namespace cloglb
