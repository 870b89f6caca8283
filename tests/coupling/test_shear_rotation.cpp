// A free, neutrally buoyant sphere (rho_p / rho_f = 1, the reference study's case) in simple
// shear between two moving walls, coupled through ResolvedCoupling (IBM forces with the inertia of
// the internal fluid taken from the grid, Kempe & Froehlich 2012):
// - it rotates at Omega = gamma_dot / 2 (Stokes limit, Re_p = gamma_dot a^2 / nu = 0.04; Jeffery
//   1922 for a sphere), within 2% (the target), at 12 cells per diameter;
// - at density ratios 1.0, 0.5 and 10 it stays stable for 10^5 fluid steps (coarse, 6
// cells per
//   diameter): no NaN, it stays on the centre plane (wall-normal drift < 0.25 cell, 4% of D, over
//   50 strain units: the Fibonacci markers are not mirror-symmetric; along the
//   flow and the vorticity axis it is neutral and may wander slowly), its speed stays below 5% of
//   the wall speed, and it rotates at gamma_dot / 2 within 5%.
#include <gtest/gtest.h>

#include <cmath>

#include "support/coupled_scene.hpp"

namespace cloglb {
namespace {

struct ShearResult {
  double omega_ratio, drift_cells, max_speed_ratio;
  bool finite;
};

ShearResult shear_run(int nx, int ny, int nz, double a_cells, double density_ratio, long steps,
                      double wall_speed) {
  lbm::FluidConfig cfg;
  cfg.cells = {nx, ny, nz};
  cfg.collision.tau = 1.0;
  cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
  cfg.wall_velocity[4] = {-wall_speed, 0, 0};
  cfg.wall_velocity[5] = {wall_speed, 0, 0};
  dem::DemConfig dc;
  dc.rolling = dem::RollingModel::none;
  auto s = testing::coupled_scene(cfg, dc);
  const double gamma = 2 * wall_speed / nz;  // lattice
  s.fluid->initialize(
      [&](int, int, int k, double&, double u[3]) { u[0] = -wall_speed + gamma * (k + 0.5); });
  const Eigen::Vector3d centre = 0.5 * Eigen::Vector3d(nx, ny, nz) * s.dx();
  s.dem->particles().add(centre, Eigen::Vector3d::Zero(), a_cells * s.dx(),
                         density_ratio * testing::kRhoFluid);
  testing::couple(s);
  ShearResult r{0, 0, 0, true};
  const long average_from = steps - steps / 5;
  double omega_sum = 0, max_speed = 0;
  long samples = 0;
  const auto& p = s.dem->particles();
  for (long t = 0; t < steps; ++t) {
    s.coupling->step();
    const double w = p.omega[1][0] * s.units.dt();
    const double v = p.v(0).norm() * s.units.dt() / s.dx();
    if (!std::isfinite(w) || !std::isfinite(v)) {
      r.finite = false;
      return r;
    }
    max_speed = std::max(max_speed, v);
    if (t >= average_from) {
      omega_sum += w;
      ++samples;
    }
  }
  r.omega_ratio = omega_sum / samples / (0.5 * gamma);
  r.drift_cells = std::abs(p.x(0).z() - centre.z()) / s.dx();
  r.max_speed_ratio = max_speed / wall_speed;
  return r;
}

TEST(ShearRotation, NeutrallyBuoyantSphereRotatesAtHalfTheShearRate) {
  const ShearResult r = shear_run(40, 32, 40, 6.0, 1.0, 3000, 0.004);
  std::printf("12 cells/D: Omega / (gamma/2) = %.4f, drift %.2e cells\n", r.omega_ratio,
              r.drift_cells);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.omega_ratio, 1.0, 0.02);
  EXPECT_LT(r.drift_cells, 0.05);
}

TEST(ShearRotation, FreeSphereStableForTenToTheFiveSteps) {
  for (double ratio : {1.0, 0.5, 10.0}) {
    const ShearResult r = shear_run(16, 16, 16, 3.0, ratio, 100000, 0.004);
    std::printf(
        "rho_p/rho_f = %.1f: Omega / (gamma/2) = %.4f, z drift %.2e cells, max speed %.2e U\n",
        ratio, r.omega_ratio, r.drift_cells, r.max_speed_ratio);
    ASSERT_TRUE(r.finite) << "density ratio " << ratio;
    EXPECT_NEAR(r.omega_ratio, 1.0, 0.05) << "density ratio " << ratio;
    EXPECT_LT(r.drift_cells, 0.25) << "density ratio " << ratio;
    EXPECT_LT(r.max_speed_ratio, 0.05) << "density ratio " << ratio;
  }
}

}  // namespace
}  // namespace cloglb
