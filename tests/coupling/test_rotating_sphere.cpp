// Torque on a sphere rotating in a periodic box (Stokes flow), resolved by the immersed boundary,
// against T = 8 pi mu a^3 Omega / (1 - phi): Kirchhoff's rotlet torque with the periodic-array
// correction. The 1/(1 - phi) follows from the rotlet lattice sum: the k != 0 modes of the images
// give the fluid at the sphere a counter-rotation -T/(6 mu V) (the mean vorticity of a periodic
// field is zero), so T = 8 pi mu a^3 (Omega + T/(6 mu V)); the next terms are O(phi^(10/3)).
// The target is 3% at 16 cells per diameter; tested at 16 (phi = 0.019 and 0.065) and, as a
// record of the trend, 8 cells per diameter (10%).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/immersed_spheres.hpp"
#include "lbm/fluid.hpp"

namespace cloglb {
namespace {

double torque_ratio(double a, int L) {
  lbm::FluidConfig cfg;
  cfg.cells = {L, L, L};
  cfg.collision.tau = 1.0;
  const double nu = 1.0 / 6.0, Omega = 1e-3;
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  coupling::ImmersedSpheres ibm(fluid, {});
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5 * L);
  ibm.add({centre, a, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, Omega)});
  double T = 0, previous = 0;
  for (int block = 0; block < 100; ++block) {
    for (int s = 0; s < 100; ++s) ibm.step(false);
    T = ibm.torque(0).z();
    if (block > 2 && std::abs(T / previous - 1) < 1e-6) break;
    previous = T;
  }
  const double phi = 4.0 / 3.0 * M_PI * a * a * a / (double(L) * L * L);
  // torque of the fluid on the sphere opposes the rotation
  return -T / (8 * M_PI * nu * a * a * a * Omega / (1 - phi));
}

TEST(RotatingSphere, TorqueMatchesRotletWithPeriodicCorrection) {
  struct Case {
    double a;
    int L;
    double tol;
  };
  for (const Case c : {Case{8, 48, 0.03}, Case{8, 32, 0.03}, Case{4, 24, 0.10}}) {
    const double r = torque_ratio(c.a, c.L);
    std::printf("a = %g cells, L = %d: T / T_ref = %.4f\n", c.a, c.L, r);
    EXPECT_NEAR(r, 1.0, c.tol) << "a " << c.a << " L " << c.L;
  }
}

}  // namespace
}  // namespace cloglb
