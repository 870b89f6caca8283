// Stability at the extremes (particle part): two resolved spheres (8 cells per diameter,
// neutrally buoyant, Table 1 contact) half a cell apart, moving towards each other at 1% of the
// lattice speed of sound, with the lubrication correction (10 DEM sub-steps per fluid step): no
// NaN, no speed above the initial one at any step, no overlap beyond what a Hertz contact allows
// (1% of the radius), and they end at rest relative to each other. Measured: the lubrication
// stops them at a gap of 0.107 radii (0.43 cells) before they touch; relative speed 2e-8 of the
// approach after 3,000 steps. The same sphere half a cell from a plane wall (halfway bounce-back
// for the fluid, the same plane for the DEM), moving towards it at 1% of the speed of sound: the
// same bounds, but for a speed 7e-4 above the initial one in the first steps (measured; 1%
// allowed); it stops at 0.117 radii. The density ratios 1, 0.5 and 10 in shear are in
// tests/coupling/test_shear_rotation (10^5 steps).
#include <gtest/gtest.h>

#include <cmath>

#include "support/coupled_scene.hpp"

namespace cloglb {
namespace {

TEST(ParticleExtremes, TwoSpheresHalfACellApartCollideStably) {
  lbm::FluidConfig cfg;
  cfg.cells = {40, 24, 24};
  cfg.collision.tau = 1.0;
  dem::DemConfig dc;
  dc.particle.young = dc.wall.young = 3.6e6;
  dc.particle.poisson = dc.wall.poisson = 0.45;
  const double a = 4.0;  // cells
  dc.resistance = testing::scene_lubrication(a * testing::kDx);
  auto s = testing::coupled_scene(cfg, dc, 10);
  s.fluid->initialize([](int, int, int, double&, double*) {});
  const double v0 = s.units.velocity_to_si(0.01 / std::sqrt(3.0));
  auto& p = s.dem->particles();
  const double dx = s.dx(), gap = 0.5 * dx;
  p.add(Eigen::Vector3d(20 - a - 0.5 * gap / dx, 12, 12) * dx, {v0, 0, 0}, a * dx,
        testing::kRhoFluid);
  p.add(Eigen::Vector3d(20 + a + 0.5 * gap / dx, 12, 12) * dx, {-v0, 0, 0}, a * dx,
        testing::kRhoFluid);
  testing::couple(s, 10);
  double min_gap = gap, max_speed = 0;
  for (int t = 0; t < 3000; ++t) {
    s.coupling->step();
    ASSERT_TRUE(p.x(0).allFinite() && p.x(1).allFinite() && p.v(0).allFinite()) << "step " << t;
    min_gap = std::min(min_gap, (p.x(1) - p.x(0)).norm() - 2 * a * dx);
    max_speed = std::max({max_speed, p.v(0).norm(), p.v(1).norm()});
  }
  const double relative = (p.v(1) - p.v(0)).norm();
  std::printf(
      "closest gap %.3g radii, largest speed %.3g of the approach, final relative speed "
      "%.3g of it\n",
      min_gap / (a * dx), max_speed / v0, relative / (2 * v0));
  EXPECT_LE(max_speed, v0 * (1 + 1e-9));
  EXPECT_GT(min_gap, -0.01 * a * dx);
  EXPECT_LT(relative, 0.05 * 2 * v0);
}

TEST(ParticleExtremes, SphereHalfACellFromAWallApproachesStably) {
  lbm::FluidConfig cfg;
  cfg.cells = {24, 24, 40};
  cfg.collision.tau = 1.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  dem::DemConfig dc;
  dc.particle.young = dc.wall.young = 3.6e6;
  dc.particle.poisson = dc.wall.poisson = 0.45;
  const double a = 4.0;  // cells
  dc.resistance = testing::scene_lubrication(a * testing::kDx);
  auto floor = std::make_unique<geometry::Geometry>();
  floor->add(geometry::HalfSpace{{0, 0, 0}, {0, 0, 1}});
  auto s = testing::coupled_scene(cfg, dc, 10, std::move(floor));
  s.fluid->initialize([](int, int, int, double&, double*) {});
  const double v0 = s.units.velocity_to_si(0.01 / std::sqrt(3.0));
  const double dx = s.dx(), gap = 0.5 * dx;
  auto& p = s.dem->particles();
  p.add(Eigen::Vector3d(12 * dx, 12 * dx, a * dx + gap), {0, 0, -v0}, a * dx, testing::kRhoFluid);
  testing::couple(s, 10);
  double min_gap = gap, max_speed = 0;
  for (int t = 0; t < 3000; ++t) {
    s.coupling->step();
    ASSERT_TRUE(p.x(0).allFinite() && p.v(0).allFinite()) << "step " << t;
    min_gap = std::min(min_gap, p.x(0).z() - a * dx);
    max_speed = std::max(max_speed, p.v(0).norm());
  }
  std::printf(
      "closest gap %.3g radii, largest speed %.5g of the approach, final speed %.3g of it\n",
      min_gap / (a * dx), max_speed / v0, p.v(0).norm() / v0);
  // the first steps, while the fluid inside the sphere takes up its motion, raise the speed by
  // 7e-4 (measured); a runaway would grow without bound
  EXPECT_LE(max_speed, v0 * 1.01);
  EXPECT_GT(min_gap, -0.01 * a * dx);
  EXPECT_LT(p.v(0).norm(), 0.05 * v0);
}

}  // namespace
}  // namespace cloglb
