// Short version of validation/koch_hill/ (8 cells per diameter, Stokes flow):
// - the ordered (simple cubic) array at phi = 0.125 against Zick & Homsy (1982), K = 4.292, within
//   3%: the calibration of the method;
// - a random array of 64 spheres at phi = 0.2 (hard-sphere Monte Carlo, melted from the lattice,
//   least gap 0.25 cells; one realisation, the study's first) against the full Hill-Koch-Ladd fit
//   (total force per sphere, 5.448) within 10%: the study finds the three realisations at -4.5% to
//   +5.8% (validation/koch_hill/report.md), so 10% bounds a realisation, not the mean.
#include <gtest/gtest.h>

#include <cstdio>

#include "coupling/drag_correlations.hpp"
#include "support/random_array.hpp"

namespace cloglb {
namespace {

TEST(KochHillArrays, OrderedAgainstZickHomsyRandomAgainstHillKochLadd) {
  const double phi = 0.125, D = 8;
  // one sphere in a periodic cube is the simple cubic array
  const auto ordered = validation::random_array_drag(phi, D, 1, 1);
  std::printf("ordered: phi %.4f, K = %.4f (Zick & Homsy 4.292, %+.2f%%)\n", ordered.phi,
              ordered.F_mean, 100 * (ordered.F_mean / 4.292 - 1));
  EXPECT_NEAR(ordered.F_mean / 4.292, 1.0, 0.03);
  const auto random = validation::random_array_drag(0.2, D, 4, 8020, 0.0, 0.25);
  const double hkl = coupling::hill_koch_ladd_factor(random.phi, 0.0);
  std::printf(
      "random (64 spheres): phi %.4f, F = %.4f, Hill-Koch-Ladd %.4f (%+.1f%%), Re %.1e, "
      "shift from the lattice %.1f spacings\n",
      random.phi, random.F_mean, hkl, 100 * (random.F_mean / hkl - 1), random.reynolds,
      random.rms_shift);
  EXPECT_GT(random.rms_shift, 1.0) << "the array must have forgotten its lattice";
  EXPECT_NEAR(random.F_mean / hkl, 1.0, 0.10);
  EXPECT_NEAR(random.balance, 1.0, 1e-3) << "steady state: the spheres hold the body force";
}

}  // namespace
}  // namespace cloglb
