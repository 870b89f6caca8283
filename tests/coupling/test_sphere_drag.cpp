// Stokes drag on a fixed sphere in a periodic simple cubic array, resolved by the immersed
// boundary: K = F / (6 pi mu a U), U the superficial velocity, against Zick & Homsy (1982),
// J. Fluid Mech. 115:13, Table 2 (validation/reference/zick_homsy_1982_simple_cubic.csv).
// The target is 3% at 16 cells per diameter. The default marker retraction was calibrated on
// c = 0.064 and 0.216 (coupling/immersed_spheres.hpp); c = 0.027, 0.125, 0.343 and 0.45 are
// independent.
// At 8 cells per diameter (the coarse rung the coupled validations use) the fractions up to 0.343
// are held to 3% as well (at 0.45 the gap between neighbours is below half a cell).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "support/random_array.hpp"

namespace cloglb {
namespace {

struct Ref {
  double c, K;
};

// Every fraction within 3% of Zick & Homsy, and the drag balancing the body force (1%).
void check_against_zick_homsy(double radius_cells, std::initializer_list<Ref> refs) {
  for (const Ref r : refs) {
    // one sphere per periodic cube is the simple cubic array
    const auto d = validation::random_array_drag(r.c, 2 * radius_cells, 1, 1);
    std::printf(
        "c = %.3f, L = %d: K = %.4f (Zick & Homsy %.3f, %+.2f%%), drag / body force = %.5f\n", r.c,
        d.L, d.F_mean, r.K, 100 * (d.F_mean / r.K - 1), d.balance);
    EXPECT_NEAR(d.F_mean / r.K, 1.0, 0.03) << "c = " << r.c;
    EXPECT_NEAR(d.balance, 1.0, 0.01) << "steady state: the sphere holds the whole body force";
  }
}

TEST(SphereArrayDrag, ZickHomsyAtSixteenCellsPerDiameter) {
  check_against_zick_homsy(8, {{0.027, 2.008}, {0.125, 4.292}, {0.343, 15.4}, {0.45, 28.1}});
}

TEST(SphereArrayDrag, ZickHomsyAtEightCellsPerDiameter) {
  check_against_zick_homsy(4, {{0.027, 2.008}, {0.125, 4.292}, {0.343, 15.4}});
}

}  // namespace
}  // namespace cloglb
