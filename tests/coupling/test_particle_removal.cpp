// Removing resolved particles (ResolvedCoupling::remove_particles, particles leaving through an
// outlet): three free spheres (the middle one larger) carried by channel flow; removing the middle
// one renumbers the others, whose hydrodynamic forces go on without a jump. A mismatched
// control-volume momentum (the "before" integral of another sphere) would change the force by the
// whole momentum of a sphere's fluid per step, orders of magnitude more than the 2% allowed here
// (the change over one step of the slowly accelerating spheres is below 0.5%, and the removed
// sphere's wake adds a little).
#include <gtest/gtest.h>

#include "support/coupled_scene.hpp"

namespace cloglb {
namespace {

TEST(ParticleRemoval, OthersContinueWithoutAJump) {
  lbm::FluidConfig cfg;
  cfg.cells = {72, 16, 20};
  cfg.collision.tau = 1.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  cfg.body_force = {2e-6, 0, 0};
  dem::DemConfig dc;
  dc.rolling = dem::RollingModel::none;
  auto s = testing::coupled_scene(cfg, dc);
  s.fluid->initialize([](int, int, int, double&, double*) {});
  const double a = 3.0;
  auto& p = s.dem->particles();
  // the middle one larger, so that its fluid momentum differs from its neighbours'
  for (double x : {12.0, 36.0, 60.0})
    p.add(Eigen::Vector3d(x, 8, 10) * s.dx(), Eigen::Vector3d::Zero(),
          (x == 36.0 ? 4.0 : a) * s.dx(), testing::kRhoFluid);
  testing::couple(s);
  for (int t = 0; t < 200; ++t) s.coupling->step();
  const Eigen::Vector3d f0 = s.coupling->hydrodynamic_force(0),
                        f2 = s.coupling->hydrodynamic_force(2);
  const auto map = s.coupling->remove_particles({0, 1, 0});
  EXPECT_EQ(map, (std::vector<int>{0, -1, 1}));
  ASSERT_EQ(p.size(), 2u);
  ASSERT_EQ(s.coupling->spheres().size(), 2u);
  EXPECT_EQ(p.id[1], 2);
  s.coupling->step();
  EXPECT_NEAR((s.coupling->hydrodynamic_force(0) - f0).norm() / f0.norm(), 0.0, 0.02);
  EXPECT_NEAR((s.coupling->hydrodynamic_force(1) - f2).norm() / f2.norm(), 0.0, 0.02);
  // and a particle added afterwards becomes a sphere at the next step
  p.add(Eigen::Vector3d(24, 8, 10) * s.dx(), Eigen::Vector3d::Zero(), a * s.dx(),
        testing::kRhoFluid);
  s.coupling->step();
  EXPECT_EQ(s.coupling->spheres().size(), 3u);
  EXPECT_TRUE(s.coupling->hydrodynamic_force(2).allFinite());
}

}  // namespace
}  // namespace cloglb
