// The gliding scene of the fouling monitor's tests with the fluid instead of a load: a resolved 5
// um polystyrene particle (8 cells per diameter) held in the secondary DLVO minimum of the PDMS
// floor (Table 1: 0.1 M, zeta -37 / -23 mV, A = 1.4e-20 J, lubrication on) in a simple shear flow
// (shear rate 6,667 1/s). The fluid's drag carries it along the floor without pulling it out of
// the well: the FoulingMonitor sees it held in the secondary minimum at every update, logs one
// glide after one radius of travel, and no transition to the primary minimum.
// Reference for the speed, within 5%: the free sphere's force and torque balance at the secondary
// minimum's h/a = 1.406e-3 with the exact resistances of a sphere translating and rotating near a
// wall (O'Neill 1964; Dean & O'Neill 1963) and the shear's force and torque on a sphere at the
// wall (O'Neill 1968): U / (gamma a) = 0.4127 (validation/lubrication/tangential_reference.py,
// which reads the table validation/reference/sphere_wall_tangential.csv it writes). Goldman, Cox &
// Brenner's limiting form 0.7431 / (0.6376 - 0.200 ln(h/a)) shares its leading term in
// 1/ln(a/h) but not the next: it is 8% lower here and 3.5% lower even at h/a = 1e-8, so it is not
// the reference at a finite gap. The lubrication correction's tangential terms (their switch
// calibrated on held spheres translating and rotating, validation/lubrication/tangential.md)
// supply the gap's resistance; its rotational terms carry the sphere's rotation into its
// translation. The box is periodic across 8 x 6 diameters with the lid 5 diameters above the
// floor, far enough that a lid at 3 diameters' confinement of the shear flow does not enter.
#include <gtest/gtest.h>

#include "support/dem_scenes.hpp"
#include "analysis/fouling_monitor.hpp"
#include "coupling/resolved_coupling.hpp"
#include "support/reference_table.hpp"

namespace cloglb {
namespace {

// U / (gamma a) of a free sphere gliding in shear at gap h/a near contact: the force and torque
// balance -f_tt U + f_rr a Omega + (1 + h/a) a gamma F_S = 0, f_rr U - g_rr a Omega + 2/3 a gamma
// T_S = 0 with the exact resistances at h/a (the reference table's row) and O'Neill's (1968)
// shear force and torque at contact, F_S = 1.7005, T_S = 0.9440.
double free_sphere_in_shear(double h_over_a) {
  for (const auto& row : testing::reference_rows("sphere_wall_tangential.csv")) {
    if (std::abs(std::stod(row[0]) / h_over_a - 1) > 1e-3) continue;
    const double f_tt = std::stod(row[1]), f_rr = std::stod(row[3]), g_rr = std::stod(row[4]);
    const double F_S = 1.7005, T_S = 0.9440;
    return ((1 + h_over_a) * F_S + 2.0 / 3.0 * f_rr * T_S / g_rr) / (f_tt - f_rr * f_rr / g_rr);
  }
  ADD_FAILURE() << "no row at h/a = " << h_over_a << " in sphere_wall_tangential.csv";
  return 0;
}

TEST(GlideInShear, SecondaryMinimumParticleGlidesAlongTheFloor) {
  const double dx = 0.625e-6, nu = 1e-6, rho = 1000, r = 2.5e-6, T = 298.15;
  const Units units = Units::from_tau(dx, nu, 1.0, rho);
  const int nx = 64, ny = 48, nz = 40;
  const double H = nz * dx, gamma = 0.1 / 15e-6, lid = gamma * H;  // shear rate 1/s, lid m/s
  lbm::FluidConfig cfg;
  cfg.cells = {nx, ny, nz};
  cfg.collision.tau = 1.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  cfg.wall_velocity[5] = {units.velocity_to_lattice(lid), 0, 0};
  lbm::Fluid fluid(cfg);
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
  const double reference = free_sphere_in_shear(3.515e-9 / r);
  std::printf(
      "travelled %.3g m (%.2f radii) in %.3g s, speed %.3g m/s = %.2f of the fluid at the "
      "centre; held in the secondary minimum at %d of %d updates\n",
      travelled, travelled / r, steps * units.dt(), speed, speed / fluid_at_centre, held, updates);
  EXPECT_EQ(held, updates);
  EXPECT_EQ(monitor.counts()[int(analysis::EventType::glide)], 1);
  EXPECT_EQ(monitor.counts()[int(analysis::EventType::wall_primary)], 0);
  std::printf("U / (gamma a) = %.4f, the resistances' balance %.4f: ratio %.4f\n",
              speed / (gamma * r), reference, speed / (gamma * r) / reference);
  EXPECT_NEAR(speed / (gamma * r) / reference, 1.0, 0.05);
}

}  // namespace
}  // namespace cloglb
