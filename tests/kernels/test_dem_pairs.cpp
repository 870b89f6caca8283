// The DEM pair kernel over plain arrays: the buffer gets +F on i and -F on j with F the Hertz
// force of the overlap (Johnson, Contact Mechanics, eq. 4.22: F = 4/3 Y* sqrt(R*) delta^1.5, no
// damping at zero approach speed); a pair that separated contributes nothing and drops its
// history.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kernels/dem_pairs.hpp"

namespace cloglb {
namespace {

struct TwoSpheres {
  double x[3][2] = {{0.0, 1.9e-6}, {0, 0}, {0, 0}};  // radius 1 um: overlap 0.1 um
  double zero[3][2] = {};
  double radius[2] = {1e-6, 1e-6}, mass[2] = {4e-15, 4e-15};
  int type[2] = {0, 0};
  std::pair<int, int> ij[1] = {{0, 1}};
  char active[1] = {0};
  dem::ContactSprings springs[1];
  dem::ContactTable table;
  dem::Box box;

  TwoSpheres() {
    dem::ContactModel m;
    m.tangential = dem::TangentialModel::mindlin;
    m.rolling = dem::RollingModel::none;
    m.constants.Y = 1e6;
    m.constants.G = 4e5;
    m.constants.beta = -0.1;
    m.constants.friction = 0.5;
    table = dem::ContactTable(1, m, m);
    box.lo = {-1, -1, -1};
  }
  kernels::DemBodies bodies() const {
    return {{x[0], x[1], x[2]}, {zero[0], zero[1], zero[2]}, {zero[0], zero[1], zero[2]},
            radius, mass, type};
  }
  kernels::DemPairs pairs() { return {ij, 1, active, springs}; }
  kernels::DemPairLaws laws() const { return {&table, &box, nullptr, 0.0, 1e-9}; }
};

TEST(DemPairKernel, HertzForceIsEqualAndOppositeInTheBuffer) {
  TwoSpheres s;
  std::vector<double> buffer(6 * 2, 0.0);
  kernels::accumulate_dem_pair_forces(s.bodies(), s.pairs(), s.laws(), 2, buffer.data());
  const double R = 0.5e-6, delta = 0.1e-6;
  const double hertz = 4.0 / 3.0 * 1e6 * std::sqrt(R) * std::pow(delta, 1.5);
  EXPECT_NEAR(buffer[0 * 2 + 0], -hertz, 1e-12 * hertz);  // i pushed towards -x
  EXPECT_NEAR(buffer[0 * 2 + 1], hertz, 1e-12 * hertz);
  for (int row = 1; row < 6; ++row) {
    EXPECT_EQ(buffer[row * 2 + 0], 0.0);
    EXPECT_EQ(buffer[row * 2 + 1], 0.0);
  }
  EXPECT_EQ(s.active[0], 1);
}

TEST(DemPairKernel, SeparatedPairAddsNothingAndDropsItsHistory) {
  TwoSpheres s;
  s.x[0][1] = 2.5e-6;
  s.active[0] = 1;
  s.springs[0].shear = {1e-9, 2e-9, 0};
  std::vector<double> buffer(6 * 2, 0.0);
  kernels::accumulate_dem_pair_forces(s.bodies(), s.pairs(), s.laws(), 2, buffer.data());
  for (double b : buffer) EXPECT_EQ(b, 0.0);
  EXPECT_EQ(s.active[0], 0);
  EXPECT_EQ(s.springs[0].shear.norm(), 0.0);
}

}  // namespace
}  // namespace cloglb
