// A sphere driven at constant speed towards a plane wall, and two equal spheres driven towards
// each other, in Stokes flow (Re = 0.02), resolved by the immersed boundary at 8 cells per
// diameter (the scene: validation/lubrication/sphere_approach.hpp), with and without the
// lubrication correction (dem/lubrication.hpp), against the exact series of Brenner (1961, Chem.
// Eng. Sci. 16:242): F = 6 pi mu a v lambda(h/a)
// (validation/reference/brenner_1961_sphere_wall.csv, a copy of the shared table; the two-sphere
// series is the same paper's free-surface case, equal by symmetry, and it tends to 1/(2 xi) +
// (9/40) 2 ln(1/xi) + 1.35, Jeffrey & Onishi 1984). Stokes flow is quasi-steady, so each gap is a
// steady state of a sphere held at that position with the approach velocity imposed on its surface.
// The sphere-wall box and its far wall add a nearly constant drag; it is measured at h = 4a and
// subtracted (printed). The two spheres' periodic box is corrected independently of the solver:
// the first reflection of the pair's images (validation/approach/pair_in_a_periodic_box.py, +7.3%
// at 4a, +1.4% at 0.5a, +0.06% at 0.01a in the test's 12 x 12 x 24 a box). The target is 10% from 2a down to 0.01a with the
// correction; without it the force saturates below about one cell (printed, and asserted to be
// under-resolved by more than a factor of 3 at 0.01a). The lubrication switch of each forcing
// (coupling/lubrication.hpp) was calibrated on the sphere-wall case (the default forcing, solved:
// validation/lubrication/calibrate_cutoff), so that case only checks consistency and stays out of
// ctest (DISABLED_; validation/lubrication/run.py runs it); the two spheres are the independent
// check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "support/reference_table.hpp"
#include "support/sphere_approach.hpp"

namespace cloglb {
namespace {

using validation::brenner;
using validation::steady_normal_force;
constexpr double kA = 4.0, kTau = validation::kApproachTau, kSpeed = validation::kApproachSpeed;

// The two spheres' reference in the test's box at gap h/a: Brenner's series with the first
// reflection of the pair's periodic images (validation/reference/pair_in_a_periodic_box.csv).
double pair_in_box(double h) {
  for (const auto& row : testing::reference_rows("pair_in_a_periodic_box.csv"))
    if (std::abs(std::stod(row[3]) / h - 1) < 1e-9) return std::stod(row[8]);
  ADD_FAILURE() << "no row at h/a = " << h << " in pair_in_a_periodic_box.csv";
  return 1;
}

void check(bool wall, const validation::Numerics& numerics = {}) {
  const std::vector<double> gaps = {4, 2, 1, 0.5, 0.25, 0.1, 0.05, 0.02, 0.01};
  const auto at = coupling::lubrication_switch(numerics.forcing_iterations == 0);
  const auto r = validation::approach(wall, gaps, kA, at, numerics);
  // the wall (the switch's calibration case): the box's drag measured at h = 4a and subtracted;
  // the two spheres: the images' correction computed independently of the solver
  const double offset = wall ? r[0].lambda_ibm - r[0].reference : 0.0;
  auto reference = [&](std::size_t i) { return wall ? r[i].reference : pair_in_box(gaps[i]); };
  if (wall)
    std::printf("sphere-wall, reference in the box: Brenner + %.4f (the box, measured at h = 4a)\n",
                offset);
  else
    std::printf("sphere-sphere, reference in the box: Brenner with the first reflection of the "
                "periodic images (at 4a: %.4f, measured %.4f)\n",
                pair_in_box(gaps[0]), r[0].lambda_ibm);
  std::printf("  h/a      Brenner   IBM only   error    with lubrication  error\n");
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double ref = reference(i);
    const double bare = (r[i].lambda_ibm - offset) / ref - 1;
    const double corrected = (r[i].lambda_corrected - offset) / ref - 1;
    std::printf("  %-7.3f  %8.3f  %8.3f  %+7.1f%%  %8.3f          %+7.1f%%\n", r[i].gap_over_a, ref,
                r[i].lambda_ibm - offset, 100 * bare, r[i].lambda_corrected - offset,
                100 * corrected);
    EXPECT_NEAR(corrected, 0.0, 0.10) << "h/a " << r[i].gap_over_a;
  }
  // without the correction the closest gap is badly under-resolved
  EXPECT_LT((r.back().lambda_ibm - offset) / reference(r.size() - 1), 1.0 / 3.0);
}

TEST(LubricationApproach, DISABLED_SphereWallWithinTenPercentOfBrenner) { check(true); }
TEST(LubricationApproach, TwoEqualSpheresWithinTenPercentOfBrenner) { check(false); }

// The same with 3 fixed multi-direct sweeps (the former default: sharp switch at 0.46 cells,
// calibrated on the sphere-wall case at tau = 1). Kept out of ctest's time budget.
validation::Numerics sweeps() {
  validation::Numerics n;
  n.forcing_iterations = 3;
  return n;
}
TEST(LubricationApproach, DISABLED_SweepsSphereWall) { check(true, sweeps()); }
TEST(LubricationApproach, DISABLED_SweepsTwoEqualSpheres) { check(false, sweeps()); }

// Two unequal spheres (a2 = 2 a1, a1 = 4 cells), sphere 1 driven at v towards the resting sphere
// 2: the increase of the force from h_ref = a1/4 (one cell, resolved) to h, against the increase
// of the lubrication law of Jeffrey & Onishi (1984) for unequal spheres,
//   dF = 6 pi mu [R*^2 (1/h - 1/h_ref) + A_n ln(h_ref/h)] v,  R* = a1 a2 / (a1 + a2),
// in which the O(1) resistance terms and the box correction cancel. A solver that put (a1 + a2)^2
// into R* (docs/formulas.md's warning) would be off by a factor 2.25 at a2 = 2 a1. Tolerance 10% in
// the lubrication range h <= a1/20; at h = a1/10 (printed, not asserted) the increment is small
// and the asymptotic law's neglected O(xi ln xi) terms are of the size of the tolerance.
TEST(LubricationApproach, UnequalSpheresFollowTheLaw) {
  const double a1 = kA, a2 = 2 * kA, nu = (kTau - 0.5) / 3.0;
  lbm::FluidConfig cfg;
  const int L = 48, H = 96;
  cfg.cells = {L, L, H};
  cfg.collision.tau = kTau;
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  coupling::ImmersedSpheres ibm(fluid, {});
  const Eigen::Vector3d v(0, 0, -kSpeed), z2(0.5 * L, 0.5 * L, 0.5 * H - a2);
  auto centre1 = [&](double h) { return Eigen::Vector3d(z2 + Eigen::Vector3d(0, 0, a2 + a1 + h)); };
  const std::vector<double> gaps = {0.25, 0.1, 0.05, 0.02, 0.01};  // in units of a1
  ibm.add({centre1(gaps[0] * a1), a1, v});
  ibm.add({z2, a2});
  const auto lub = coupling::lubrication_params(true, nu, 1.0, a1);  // lattice units: dx = 1
  double F_ref = 0;
  std::printf(
      "unequal spheres a2 = 2 a1: force increase from h = a1/4\n  h/a1    law      IBM+lub  "
      "error\n");
  for (double g : gaps) {
    const double h = g * a1;
    ibm.set_motion(0, centre1(h), v, Eigen::Vector3d::Zero());
    double F = steady_normal_force(ibm);
    F += coupling::lubrication_resistance(h, a1, a2, lub).normal * kSpeed;
    if (g == gaps[0]) {
      F_ref = F;
      continue;
    }
    const double R = a1 * a2 / (a1 + a2);
    const double An = a1 * a2 * (a1 * a1 + 7 * a1 * a2 + a2 * a2) / (5 * std::pow(a1 + a2, 3));
    const double href = gaps[0] * a1;
    const double law =
        6 * M_PI * nu * (R * R * (1 / h - 1 / href) + An * std::log(href / h)) * kSpeed;
    std::printf("  %-6.3f  %8.4f  %8.4f  %+6.1f%%\n", g, law, F - F_ref,
                100 * ((F - F_ref) / law - 1));
    if (g <= 0.05) {
      EXPECT_NEAR((F - F_ref) / law, 1.0, 0.10) << "h/a1 " << g;
    }
  }
}

}  // namespace
}  // namespace cloglb
