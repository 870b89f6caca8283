// Two neutrally buoyant 5 um polystyrene spheres pressed together by their primary DLVO minimum
// (Table 1, 0.1 M, zeta -37 mV: 8.8 nN of attraction at the 0.4 nm cutoff, a Hertz overlap of
// 19 nm at balance) in quiescent water, without lubrication, resolved at 6 cells per diameter
// with 7 DEM sub-steps. Started at that balance, on a line of centres tilted against the grid and
// with tangential pushes of -+1e-4 m/s (no net momentum), the pair is stable for 1e5 fluid steps (35 ms): at rest
// (rms speed <= 1e-6 m/s over the second half, 0.1% of the flow speed a deposit meets) and still
// in contact. (Released from a 0.3 nm gap instead, the first rebound carries it over the 2 nN
// barrier just outside, into the secondary minimum at 4.4 nm: Hertz damping at e = 0.95 and the
// fluid cannot stop it within the one cycle the shallow primary well allows.) Without the drag of
// the motion the fluid step has not seen (coupling/substep_drag.hpp) the held fluid force pumps
// a pair's ringing on its contact.
#include <gtest/gtest.h>

#include <cmath>

#include "support/colloid_fluid.hpp"
#include "support/dem_scenes.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb {
namespace {

TEST(PressedPair, StableAndAtRestForTenToTheFiveFluidStepsWithoutLubrication) {
  const int substeps = 7, steps = 100000;
  const int n = 24;
  const testing::ColloidFluid cf = testing::colloid_fluid(n, false);
  const double dx = cf.dx, nu = cf.nu, rho = cf.rho, r = cf.radius;
  const Units units = cf.units;
  lbm::Fluid fluid(cf.config);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc = testing::study_dlvo_config(units.dt() / substeps);
  dc.resistance = coupling::pair_resistance(coupling::lubrication_params(false, rho * nu, dx, r));
  dc.box.hi = {n * dx, n * dx, n * dx};
  dc.box.periodic = {true, true, true};
  dem::DemSystem dem(dc, nullptr);
  // the overlap at which Hertz balances the DLVO force, constant below the cutoff gap
  const double attraction = -dem::dlvo_sphere_sphere(0.4e-9, r, r, dc.dlvo_pp).force;
  const double Y = dem::pair_constants(dc.particle, dc.particle).Y;
  const double overlap = std::pow(attraction / (4.0 / 3.0 * Y * std::sqrt(r / 2)), 2.0 / 3.0);
  std::printf("attraction %.3g N, overlap at balance %.3g nm\n", attraction, overlap * 1e9);
  const Eigen::Vector3d centre(12 * dx, 12 * dx, 12 * dx), line = Eigen::Vector3d(1, 0.3, 0.1).normalized();
  dem.particles().add(centre - (r - overlap / 2) * line, {0, -1e-4, 0}, r, 1000);
  dem.particles().add(centre + (r - overlap / 2) * line, {0, 1e-4, 0}, r, 1000);
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  double sum = 0, largest_gap = -1;
  int samples = 0;
  for (int t = 0; t < steps; ++t) {
    coupled.step();
    if (t >= steps / 2) {
      sum += dem.particles().v(0).squaredNorm() + dem.particles().v(1).squaredNorm();
      samples += 2;
      const double gap = (dem.particles().x(1) - dem.particles().x(0)).norm() - 2 * r;
      largest_gap = std::max(largest_gap, gap);
    }
  }
  const double rms = std::sqrt(sum / samples);
  std::printf("pressed pair over fluid steps %d-%d: rms speed %.3g m/s, largest gap %.3g nm\n",
              steps / 2, steps, rms, largest_gap * 1e9);
  EXPECT_LT(rms, 1e-6);
  EXPECT_LT(largest_gap, 0.0);  // still overlapping: in contact
}

}  // namespace
}  // namespace cloglb
