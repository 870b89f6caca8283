// The gliding scene of the fouling monitor's tests with the fluid instead of a load: a resolved 5
// um polystyrene particle (8 cells per diameter) held in the secondary DLVO minimum of the PDMS
// floor (Table 1: 0.1 M, zeta -37 / -23 mV, A = 1.4e-20 J, lubrication on) in a simple shear flow
// (the lid moves at 10 cm/s over 15 um, shear rate 6,667 1/s). The fluid's drag carries it along
// the floor without pulling it out of the well: the FoulingMonitor sees it held in the secondary
// minimum at every update, logs one glide after one radius of travel, and no transition to the
// primary minimum. Reference for the speed: a free sphere almost touching a wall in shear
// translates at U / (gamma a) = 0.7431 / (0.6376 - 0.200 ln(h/a)) (Goldman, Cox & Brenner 1967, the
// near-contact asymptote), 0.381 at the secondary minimum's h/a = 1.4e-3; within 5%. The
// lubrication correction's rotational terms carry the sphere's rotation into its translation
// (without them: -5.5% in this box). The box is periodic across 8 x 6 diameters with the
// lid at 3 diameters; measured ratios to the reference in other boxes (cells x, y, z): 32 16 24:
// 0.888, 48 32 24: 0.981, 64 48 24 (this one): 0.995, 96 64 24: 1.005, 128 96 24: 1.007,
// 96 64 40: 0.975 - a few percent of box effect either way, inside the tolerance.
#include <gtest/gtest.h>

#include "support/dem_scenes.hpp"
#include "analysis/fouling_monitor.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb {
namespace {

TEST(GlideInShear, SecondaryMinimumParticleGlidesAlongTheFloor) {
  const double dx = 0.625e-6, nu = 1e-6, rho = 1000, r = 2.5e-6, T = 298.15;
  const Units units = Units::from_tau(dx, nu, 1.0, rho);
  const int nx = 64, ny = 48, nz = 24;
  const double H = nz * dx, lid = 0.1;  // m/s
  lbm::FluidConfig cfg;
  cfg.cells = {nx, ny, nz};
  cfg.collision.tau = 1.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  cfg.wall_velocity[5] = {units.velocity_to_lattice(lid), 0, 0};
  lbm::Fluid fluid(cfg);
  const double gamma = lid / H;
  fluid.initialize([&](int, int, int k, double&, double u[3]) {
    u[0] = units.velocity_to_lattice(gamma * (k + 0.5) * dx);
  });
  geometry::Geometry walls;
  walls.add(geometry::HalfSpace{{0, 0, 0}, {0, 0, 1}});
  walls.add(geometry::HalfSpace{{0, 0, H}, {0, 0, -1}});
  dem::DemConfig dc = testing::study_dlvo_config(1e-9);
  dc.resistance = coupling::pair_resistance(coupling::lubrication_params(true, rho * nu, dx, r));
  const int substeps = 2;
  dc.dt = units.dt() / substeps;
  dc.box.hi = {nx * dx, ny * dx, H};
  dc.box.periodic = {true, true, false};
  dem::DemSystem dem(dc, &walls);
  const double z0 = r + 3.515e-9;  // in the floor's secondary minimum
  dem.particles().add({8 * dx, 8 * dx, z0}, {0.5 * gamma * z0, 0, 0}, r, 1000);
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  analysis::MonitorConfig mc;
  mc.pillar_top_y = 1;  // no pillars: everything is "inner"
  mc.pillar_bottom_y = -1;
  analysis::FoulingMonitor monitor(mc, analysis::pair_wells(dc, r, T), &walls, dc.box);
  const auto& p = dem.particles();
  int held = 0, updates = 0;
  double travelled = 0;
  const double x_start = p.x(0).x();
  const int steps = 6600;  // one radius of travel and a little more
  for (int step = 1; step <= steps; ++step) {
    coupled.step();
    if (step % 10 == 0) {
      monitor.update(step * units.dt(), p);
      ++updates;
      held += monitor.held_by()[0] == analysis::HeldBy::wall_secondary;
    }
    travelled = p.x(0).x() - x_start;
    if (travelled < 0) travelled += nx * dx;  // periodic in x
  }
  const double speed = p.v(0).x(), fluid_at_centre = gamma * z0;
  const double gcb = 0.7431 / (0.6376 - 0.200 * std::log(3.515e-9 / r));
  std::printf(
      "travelled %.3g m (%.2f radii) in %.3g s, speed %.3g m/s = %.2f of the fluid at the "
      "centre; held in the secondary minimum at %d of %d updates\n",
      travelled, travelled / r, steps * units.dt(), speed, speed / fluid_at_centre, held, updates);
  EXPECT_EQ(held, updates);
  EXPECT_EQ(monitor.counts()[int(analysis::EventType::glide)], 1);
  EXPECT_EQ(monitor.counts()[int(analysis::EventType::wall_primary)], 0);
  std::printf("U / (gamma a) = %.4f, Goldman, Cox & Brenner %.4f: ratio %.4f\n",
              speed / (gamma * r), gcb, speed / (gamma * r) / gcb);
  EXPECT_NEAR(speed / (gamma * r) / gcb, 1.0, 0.05);
}

}  // namespace
}  // namespace cloglb
