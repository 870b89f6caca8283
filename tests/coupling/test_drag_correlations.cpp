// Drag correlations (coupling/drag_correlations.hpp) against the values of docs/formulas.md:
// Koch-Hill F0 = 2.823, 5.216, 9.437, 18.52 at phi = 0.1, 0.2, 0.3, 0.4 (tolerance 5e-4 relative,
// the table's rounding), the dilute limit F0 -> 1, and the 135/64 that a widely used
// implementation writes as the integer 2 (docs/formulas.md: about 1% high below phi = 0.4).
// Beetstra et al.: the Stokes limit 1 at phi -> 0, and growth with Re. Hill-Koch-Ladd: below.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/drag_correlations.hpp"

namespace cloglb {
namespace {

TEST(KochHill, F0MatchesTheEvaluatedValues) {
  const double phi[] = {0.1, 0.2, 0.3, 0.4}, f0[] = {2.823, 5.216, 9.437, 18.52};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(coupling::koch_hill_f0(phi[i]) / f0[i], 1.0, 5e-4) << "phi " << phi[i];
  EXPECT_NEAR(coupling::koch_hill_f0(1e-12), 1.0, 1e-5);
}

TEST(KochHill, RealDivisionNotIntegerTwo) {
  // with 2 in place of 135/64 the (negative) phi ln(phi) term shrinks and F0 rises
  for (double phi : {0.1, 0.2, 0.3}) {
    const double wrong = (1 + 3 * std::sqrt(phi / 2) + 2 * phi * std::log(phi) + 16.14 * phi) /
                         (1 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
    const double right = coupling::koch_hill_f0(phi);
    EXPECT_GT(wrong / right - 1, 0.003) << "phi " << phi;
    EXPECT_LT(wrong / right - 1, 0.02) << "phi " << phi;
  }
}

TEST(KochHill, InertialTermAndBranches) {
  const double phi = 0.2;
  EXPECT_NEAR(coupling::koch_hill_factor(phi, 10.0),
              coupling::koch_hill_f0(phi) + 5.0 * coupling::koch_hill_f3(phi), 1e-14);
  EXPECT_NEAR(coupling::koch_hill_f3(0.0), 0.0673 + 0.0232, 1e-15);
  EXPECT_NEAR(coupling::koch_hill_f0(0.5), 10 * 0.5 / 0.125, 1e-12);
}

TEST(Beetstra, StokesLimitAndReynoldsGrowth) {
  EXPECT_NEAR(coupling::beetstra_factor(1e-10, 0.0), 1.0, 1e-4);
  double previous = coupling::beetstra_factor(0.3, 0.0);
  for (double re : {0.1, 1.0, 10.0, 100.0}) {
    const double f = coupling::beetstra_factor(0.3, re);
    EXPECT_GT(f, previous) << "Re " << re;
    previous = f;
  }
  // at Re -> 0 it tends to its Stokes part continuously
  EXPECT_NEAR(coupling::beetstra_factor(0.3, 1e-8) / coupling::beetstra_factor(0.3, 0.0), 1.0,
              1e-6);
}

// The full Hill-Koch-Ladd fit (drag_correlations.hpp). References: the dense limit 10 phi/eps^3
// (18.52 at phi = 0.4, docs/formulas.md), Oseen's 1 + (3/16) Re in the dilute limit, the published
// continuity of its pieces (F1 at phi = 0.1, F3 at phi = 0.0953, the two Re ranges where they
// meet: tolerance 1e-3, the coefficients' four digits), and the Koch-Hill F3 slope above Re ~ 10.
TEST(HillKochLadd, DenseLimitAndStokesValue) {
  EXPECT_NEAR(coupling::hill_koch_ladd_factor(0.4, 0.0) / 18.52, 1.0, 5e-4);
  EXPECT_NEAR(coupling::hill_koch_ladd_factor(0.5, 0.0), 10 * 0.5 / 0.125, 1e-12);
  // below the blending, F0 differs from the study's form by the 17.14 in place of 16.14 only
  for (double phi : {0.05, 0.1}) {
    const double den = 1 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi;
    EXPECT_NEAR(coupling::hill_koch_ladd_factor(phi, 0.0) - coupling::koch_hill_f0(phi), phi / den,
                1e-6)
        << "phi " << phi;
  }
}

TEST(HillKochLadd, OseenInTheDiluteLimit) {
  // Oseen (1910): F = 1 + (3/16) Re with the diameter-based Re, below phi = 0.01 and up to the
  // Re where it meets F2 + F3 Re/2 (about Re = 1 at phi = 0.005, a fraction of it as phi -> 0)
  EXPECT_NEAR(coupling::hill_koch_ladd_factor(1e-4, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(coupling::hill_koch_ladd_factor(0.005, 0.5), 1.0 + 3.0 / 16.0 * 0.5, 1e-12);
  EXPECT_LT(coupling::hill_koch_ladd_factor(0.005, 4.0), 1.0 + 3.0 / 16.0 * 4.0);
}

TEST(HillKochLadd, PiecesMeetContinuously) {
  auto F = coupling::hill_koch_ladd_factor;
  // in Re: scan finely; no jump larger than the local slope allows
  for (double phi : {0.005, 0.05, 0.1, 0.2, 0.3, 0.39}) {
    double previous = F(phi, 0.0);
    for (double re = 0.01; re < 200; re += 0.01) {
      const double f = F(phi, re);
      ASSERT_GE(f, previous - 1e-12) << "phi " << phi << " Re " << re;
      ASSERT_LT(f - previous, 2e-3 * f) << "phi " << phi << " Re " << re;
      previous = f;
    }
  }
  // in phi, at finite Re, across the F1 (0.1) and F3 (0.0953) switches and the dense limit (0.4)
  for (double re : {2.0, 20.0, 100.0})
    for (double at : {0.0953, 0.1, 0.4})
      EXPECT_NEAR(F(at - 1e-9, re) / F(at + 1e-9, re), 1.0, 1e-3) << "phi " << at << " Re " << re;
}

TEST(HillKochLadd, InertialSlopeIsKochHillF3) {
  // at large Re both forms grow as F3 Re/2 with the same F3 (phi >= 0.0953)
  for (double phi : {0.1, 0.2, 0.3}) {
    const double slope = (coupling::hill_koch_ladd_factor(phi, 400.0) -
                          coupling::hill_koch_ladd_factor(phi, 200.0)) /
                         200.0;
    EXPECT_NEAR(slope, 0.5 * coupling::koch_hill_f3(phi), 1e-12) << "phi " << phi;
  }
}

// The integer-division variant against the formula written out with the coefficient 2 instead
// of 135/64 (reference: docs/formulas.md's F0; tolerance: round-off), and its size: F0 higher by
// (135/64 - 2) |phi ln phi| / denominator, about 1% at phi = 0.05-0.35; the dense branch and F3
// are the same.
TEST(KochHill, IntegerDivisionVariantWritesTwoForTheLogCoefficient) {
  for (double phi : {0.05, 0.1, 0.2, 0.35}) {
    const double den = 1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi;
    const double by_hand =
        (1.0 + 3.0 * std::sqrt(phi / 2.0) + 2.0 * phi * std::log(phi) + 16.14 * phi) / den;
    EXPECT_NEAR(coupling::koch_hill_f0(phi, true), by_hand, 1e-14 * by_hand) << "phi " << phi;
    const double excess = coupling::koch_hill_f0(phi, true) / coupling::koch_hill_f0(phi) - 1.0;
    EXPECT_GT(excess, 0.004) << "phi " << phi;
    EXPECT_LT(excess, 0.015) << "phi " << phi;
    EXPECT_NEAR(coupling::koch_hill_factor(phi, 10.0, true) - coupling::koch_hill_f0(phi, true),
                5.0 * coupling::koch_hill_f3(phi), 1e-12);
  }
  EXPECT_EQ(coupling::koch_hill_f0(0.5, true), coupling::koch_hill_f0(0.5));
}

}  // namespace
}  // namespace cloglb
