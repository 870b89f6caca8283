// Mass in a closed box with halfway bounce-back walls: bounce-back and the collision conserve mass
// exactly, so over 10,000 steps the total may change by round-off only (tolerance 1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/fluid.hpp"

namespace cloglb {
namespace {

double relative_mass_drift(lbm::CollisionModel model) {
  lbm::FluidConfig c;
  c.cells = {16, 16, 16};
  c.collision.model = model;
  c.collision.tau = 0.7;
  for (auto& f : c.faces) f = lbm::FaceKind::wall;
  c.body_force = {1e-5, -2e-5, 0.5e-5};  // drives a circulation against the walls
  lbm::Fluid fluid(c);
  fluid.initialize([](int i, int j, int k, double&, double* u) {
    u[0] = 0.02 * std::sin(0.4 * j) * std::sin(0.3 * k);
    u[1] = 0.02 * std::cos(0.5 * i);
    u[2] = -0.01 * std::sin(0.2 * i * j);
  });
  const double m0 = fluid.total_mass();
  for (int s = 0; s < 10000; ++s) fluid.step();
  return std::abs(fluid.total_mass() / m0 - 1.0);
}

TEST(MassConservation, ClosedBoxTrt) {
  EXPECT_LT(relative_mass_drift(lbm::CollisionModel::trt), 1e-12);
}
TEST(MassConservation, ClosedBoxMrt) {
  EXPECT_LT(relative_mass_drift(lbm::CollisionModel::mrt), 1e-12);
}

}  // namespace
}  // namespace cloglb
