// A walled channel with a velocity inlet (halfway bounce-back with the wall-velocity term, Ladd
// 1994) and a pressure outlet (anti-bounce-back, Ginzburg 2008) must carry the prescribed flux:
// reference U_mean * A, tolerance 0.5%, through planes along the whole channel at steady state.
// The flux is the mass flux divided by the reference density (the incompressible volume flux of
// the weakly compressible scheme).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/diagnostics.hpp"
#include "lbm/fluid.hpp"
#include "support/steady_state.hpp"

namespace cloglb {
namespace {

void check_channel(lbm::InletProfile profile) {
  lbm::FluidConfig c;
  c.cells = {12, 48, 8};
  c.collision.tau = 0.8;
  c.faces = {lbm::FaceKind::wall,           lbm::FaceKind::wall, lbm::FaceKind::pressure_outlet,
             lbm::FaceKind::velocity_inlet, lbm::FaceKind::wall, lbm::FaceKind::wall};
  const double U = 0.005;
  c.inlet_mean_velocity = U;
  c.inlet_profile = profile;
  c.outlet_density = 1.0;
  lbm::Fluid fluid(c);
  fluid.initialize([](int, int, int, double&, double*) {});
  testing::run_to_steady(fluid, 1e-10, 500);
  const double area = 12.0 * 8.0;
  for (int plane : {1, 12, 24, 36, 46}) {
    const auto flux = lbm::plane_flux(fluid, 1, plane);
    const double rel = -flux.mass / (U * area) - 1.0;  // flow along -y
    std::printf("plane y=%2d: flux / prescribed - 1 = %+.2e\n", plane, rel);
    EXPECT_LT(std::abs(rel), 0.005) << "plane " << plane;
  }
  // the outlet imposes its density at the face (extrapolated from the last two planes) to within
  // half a cell of the pressure gradient (anti-bounce-back is located at the half-way face)
  const double rho_out = lbm::plane_mean_density(fluid, 1, 0),
               rho_next = lbm::plane_mean_density(fluid, 1, 1);
  const double gradient = std::abs(rho_next - rho_out);
  EXPECT_GT(gradient, 1e-5);
  EXPECT_NEAR(rho_out - 0.5 * (rho_next - rho_out), 1.0, 0.5 * gradient);
}

TEST(InletOutlet, ParabolicProfileDeliversFlux) { check_channel(lbm::InletProfile::parabolic); }
TEST(InletOutlet, PlugProfileDeliversFlux) { check_channel(lbm::InletProfile::plug); }

}  // namespace
}  // namespace cloglb
