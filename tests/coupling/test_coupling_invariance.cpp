// a free, neutrally buoyant sphere carried by Stokes flow in a straight channel
// (walls in z, periodic in x and y, driven by a body force). Its hydrodynamic force after 400
// fluid steps is the same
// - for 1, 10 and 50 DEM sub-steps per fluid step (the force is held over a fluid step, velocity
//   Verlet integrates a constant force exactly, and the sub-step drag's velocity exactly
//   (dem::DemSystem::set_relative_drag); Verlet's drift follows that drag's exponential to second
//   order in c dt / m, 3.5e-9 of the force at one sub-step: relative difference below 1e-8), and
// - for 1 and 2 OpenMP threads (every reduction has a fixed order: below 1e-13).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "support/coupled_scene.hpp"

namespace cloglb {
namespace {

Eigen::Vector3d channel_force(int substeps, int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  lbm::FluidConfig cfg;
  cfg.cells = {32, 16, 24};
  cfg.collision.tau = 1.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  cfg.body_force = {2e-6, 0, 0};
  dem::DemConfig dc;
  dc.rolling = dem::RollingModel::none;
  auto s = testing::coupled_scene(cfg, dc, substeps);
  s.fluid->initialize([](int, int, int, double&, double*) {});
  const double a = 4.0;
  s.dem->particles().add(Eigen::Vector3d(10, 8, a + 4.0) * s.dx(), Eigen::Vector3d::Zero(),
                         a * s.dx(), testing::kRhoFluid);
  testing::couple(s, substeps);
  for (int t = 0; t < 400; ++t) s.coupling->step();
  omp_set_num_threads(saved);
  return s.coupling->hydrodynamic_force(0);
}

TEST(CouplingInvariance, ForceIndependentOfSubStepsAndThreads) {
  const Eigen::Vector3d f1 = channel_force(1, 2);
  for (int n : {10, 50}) {
    const Eigen::Vector3d fn = channel_force(n, 2);
    std::printf("sub-steps %d: |dF|/|F| = %.2e\n", n, (fn - f1).norm() / f1.norm());
    EXPECT_LT((fn - f1).norm(), 1e-8 * f1.norm()) << n << " sub-steps";
  }
  const Eigen::Vector3d serial = channel_force(10, 1), parallel = channel_force(10, 2);
  std::printf("threads 1 vs 2: |dF|/|F| = %.2e\n", (serial - parallel).norm() / serial.norm());
  EXPECT_LT((serial - parallel).norm(), 1e-13 * serial.norm());
}

}  // namespace
}  // namespace cloglb
