// Planar Poiseuille flow between halfway bounce-back walls, driven by a body force.
// Reference: u(z) = G / (2 mu) z (H - z), walls at the half-way positions (z = 0, H).
// TRT with Lambda = 3/16 makes this solution exact on the lattice (Ginzburg & d'Humieres 2003;
// Ginzburg 2008); BGK is exact only at tau = 1/2 + sqrt(3/16) = 0.933 (its Lambda = (tau-1/2)^2).
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/fluid.hpp"
#include "support/steady_state.hpp"

namespace cloglb {
namespace {

using lbm::CollisionModel;
using lbm::FaceKind;

constexpr int kHeight = 8;
constexpr double kPeakVelocity = 0.01;

// Maximum deviation from the parabola, relative to the peak velocity.
double poiseuille_error(CollisionModel model, double tau, double mrt_bulk_rate = -1,
                        bool force_field = false) {
  lbm::FluidConfig c;
  c.cells = {1, 1, kHeight};
  c.collision.model = model;
  c.collision.tau = tau;
  if (mrt_bulk_rate > 0) c.collision.mrt.bulk = mrt_bulk_rate;
  c.faces[4] = c.faces[5] = FaceKind::wall;
  const double nu = (tau - 0.5) / 3.0;
  const double G = 8.0 * nu * kPeakVelocity / (kHeight * kHeight);
  c.body_force = {force_field ? 0.0 : G, 0, 0};
  lbm::Fluid fluid(c);
  if (force_field) {  // the same drive through the force-density field the IBM coupling fills
    double* F = fluid.force_density();
    for (int k = 0; k < kHeight; ++k) F[fluid.grid().interior(0, 0, k)] = G;
  }
  fluid.initialize([](int, int, int, double&, double*) {});
  testing::run_to_steady(fluid, 1e-13, 200);
  const auto& u = fluid.velocity();
  double err = 0;
  for (int k = 0; k < kHeight; ++k) {
    const double z = k + 0.5;
    const double exact = G / (2.0 * nu) * z * (kHeight - z);
    err = std::max(err, std::abs(u[fluid.grid().interior(0, 0, k)] - exact));
  }
  return err / kPeakVelocity;
}

class TrtPoiseuille : public ::testing::TestWithParam<double> {};

TEST_P(TrtPoiseuille, MatchesParabolaToRoundoff) {
  const double err = poiseuille_error(CollisionModel::trt, GetParam());
  RecordProperty("relative_error", std::to_string(err));
  EXPECT_LT(err, 1e-9) << "tau = " << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Tau, TrtPoiseuille, ::testing::Values(0.6, 1.0, 3.0));

TEST(ForceField, DrivesLikeTheBodyForce) {
  for (auto model : {CollisionModel::trt, CollisionModel::mrt})
    EXPECT_LT(poiseuille_error(model, 0.8, 1.0 / 0.8, true), 1e-9) << lbm::to_string(model);
}

TEST(BgkPoiseuille, ErrorGrowsAwayFromTheExactTau) {
  const double exact_tau = 0.5 + std::sqrt(3.0 / 16.0);
  const double err_exact = poiseuille_error(CollisionModel::bgk, exact_tau);
  const double err_high = poiseuille_error(CollisionModel::bgk, 3.0);
  EXPECT_LT(err_exact, 1e-9);
  EXPECT_GT(err_high, 1e-3) << "BGK's viscosity-dependent wall slip should show at tau = 3";
  EXPECT_GT(err_high, 1e3 * err_exact);
}

// MRT with odd ghost rates from the magic parameter and the bulk rate equal to the shear rate
// keeps TRT's exactness; d'Humieres' bulk rate s_e = 1.19 couples the energy moment to the shear
// and leaves a small slip (measured 1.5e-6 .. 1.3e-5 of the peak for tau = 0.6 .. 3).
TEST(MrtPoiseuille, ExactWhenBulkRateEqualsShearRate) {
  for (double tau : {0.6, 1.0, 3.0}) {
    EXPECT_LT(poiseuille_error(CollisionModel::mrt, tau, 1.0 / tau), 1e-9) << "tau = " << tau;
  }
}

TEST(MrtPoiseuille, DefaultRatesAreSecondOrderClose) {
  for (double tau : {0.6, 1.0, 3.0}) {
    const double err = poiseuille_error(CollisionModel::mrt, tau);
    EXPECT_LT(err, 1e-4) << "tau = " << tau;
    EXPECT_GT(err, 1e-9) << "tau = " << tau << ": the bulk rate 1.19 should leave a visible slip";
  }
}

// Couette flow between a resting wall (z = 0) and a wall moving at U (z = H): u = U z / H is
// exact for halfway bounce-back with the moving-wall term (Ladd 1994) at any tau, and the
// wall-normal velocity stays zero. Tolerance 1e-10 of U (round-off and the steady-state stop).
TEST(MovingWall, CouetteProfileIsLinearAndExact) {
  for (double tau : {0.6, 1.0, 2.0}) {
    lbm::FluidConfig c;
    c.cells = {1, 1, kHeight};
    c.collision.tau = tau;
    c.faces[4] = c.faces[5] = FaceKind::wall;
    const double U = 0.02;
    c.wall_velocity[5] = {U, 0, 0};
    lbm::Fluid fluid(c);
    fluid.initialize([](int, int, int, double&, double*) {});
    testing::run_to_steady(fluid, 1e-14, 200);
    for (int k = 0; k < kHeight; ++k) {
      const auto at = fluid.grid().interior(0, 0, k);
      EXPECT_NEAR(fluid.velocity()[at], U * (k + 0.5) / kHeight, 1e-10 * U) << "tau " << tau;
      EXPECT_NEAR(fluid.velocity()[2 * fluid.grid().ncell + at], 0.0, 1e-12);
    }
  }
}

TEST(MovingWall, RefusesNormalOrNonWallVelocities) {
  lbm::FluidConfig c;
  c.faces[4] = c.faces[5] = FaceKind::wall;
  c.wall_velocity[5] = {0, 0, 0.01};
  EXPECT_THROW(lbm::validate(c), std::invalid_argument);
  c.wall_velocity[5] = {0, 0, 0};
  c.wall_velocity[0] = {0, 0.01, 0};  // x_min is periodic
  EXPECT_THROW(lbm::validate(c), std::invalid_argument);
}

}  // namespace
}  // namespace cloglb
