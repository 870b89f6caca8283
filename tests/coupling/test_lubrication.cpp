// Lubrication correction (coupling/lubrication.hpp) against the asymptotic laws it is built from:
// - sphere-wall normal 6 pi mu a^2 / h and sphere-sphere (3/2) pi mu a^2 / h for equal spheres
//   (docs/formulas.md; Brenner 1961), in general 6 pi mu (a1 a2/(a1 + a2))^2 / h, checked at
//   a2/a1 = 1, 2, 5 against the direct evaluation of that expression (the test for the wrong
//   (a1 + a2)^2 denominator that docs/formulas.md warns of);
// - log coefficients of Jeffrey & Onishi (1984): 9/40 a (normal) and 1/6 a (tangential) for equal
//   spheres, 1/5 a and 8/15 a at a wall;
// - the rotational terms: at a wall Goldman, Cox & Brenner's (1967) logarithmic coefficients 2/15
//   (force from rotation, 6 pi mu a^2), 1/10 (torque from translation, 8 pi mu a^2), 2/5 (torque
//   from rotation, 8 pi mu a^3); for a pair the rigid rotation of the pair is free of force and
//   torque (the Y^B_12 and Y^C_12 terms follow from it) and every other motion dissipates, at
//   a2/a1 from 0.1 to 10;
// - the correction vanishes at the cutoff, is symmetric in the two radii and floors the gap; in a
//   DEM pair it is equal and opposite;
// - integrated implicitly, no cap: a sphere pushed onto a wall by a constant force approaches at
//   the quasi-static speed F / c(h) (the law) down to the floor, where c dt / m reaches 12 (an
//   explicit step would need a cap there and would move at F dt / m instead);
// - the linked clusters, solved in parallel, give the same bits on one thread and on two.
#include <gtest/gtest.h>

#include <omp.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>
#include <stdexcept>
#include <string>

#include "coupling/lubrication.hpp"
#include "support/dem_scenes.hpp"

namespace cloglb {
namespace {

constexpr double mu = 1e-3, a = 2.5e-6;

coupling::LubricationParams params(double cutoff, double min_gap = 0) {
  coupling::LubricationParams p;
  p.enabled = true;
  p.viscosity = mu;
  p.normal.cutoff = p.tangential.cutoff = cutoff;
  p.min_gap = min_gap;
  return p;
}

TEST(Lubrication, LeadingNormalTermsMatchTheLaws) {
  // far below the cutoff the 1/h term dominates: compare the coefficient of 1/h via two gaps
  const auto p = params(1.0);  // 1 m cutoff: 1/h_c and the log difference at two gaps known
  auto leading = [&](double a1, double a2) {
    const double h1 = 1e-12, h2 = 2e-12;
    const auto r1 = coupling::lubrication_resistance(h1, a1, a2, p),
               r2 = coupling::lubrication_resistance(h2, a1, a2, p);
    // r = k R*^2 (1/h - 1/hc) + k A ln(hc/h): r1 - r2 = k R*^2 (1/h1 - 1/h2) + k A ln 2
    const auto r4 = coupling::lubrication_resistance(4e-12, a1, a2, p);
    // eliminate A with a third gap: (r1 - r2) - (r2 - r4) = k R*^2 (1/h1 - 2/h2 + 1/h4)
    return ((r1.normal - r2.normal) - (r2.normal - r4.normal)) /
           (1.0 / h1 - 2.0 / h2 + 1.0 / 4e-12) / (6 * M_PI * mu);
  };
  EXPECT_NEAR(leading(a, 0) / (a * a), 1.0, 1e-9);  // wall: 6 pi mu a^2 / h
  EXPECT_NEAR(leading(a, a) * 6 * M_PI * mu / (1.5 * M_PI * mu * a * a), 1.0, 1e-9);
  for (double ratio : {2.0, 5.0}) {
    const double a2 = ratio * a, R = a * a2 / (a + a2);
    EXPECT_NEAR(leading(a, a2) / (R * R), 1.0, 1e-9) << "a2/a1 = " << ratio;
  }
}

TEST(Lubrication, LogCoefficientsOfJeffreyAndOnishi) {
  const double hc = 1e-7, h = 1e-9;
  const auto p = params(hc);
  const double k = 6 * M_PI * mu, L = std::log(hc / h);
  const auto eq = coupling::lubrication_resistance(h, a, a, p);
  const double R = a / 2;
  EXPECT_NEAR(eq.normal, k * (R * R * (1 / h - 1 / hc) + 9.0 / 40.0 * a * L), 1e-12 * eq.normal);
  EXPECT_NEAR(eq.tangential, k * a / 6.0 * L, 1e-12 * eq.tangential);
  const auto wall = coupling::lubrication_resistance(h, a, 0, p);
  EXPECT_NEAR(wall.normal, k * (a * a * (1 / h - 1 / hc) + a / 5.0 * L), 1e-12 * wall.normal);
  EXPECT_NEAR(wall.tangential, k * 8.0 / 15.0 * a * L, 1e-12 * wall.tangential);
  // a very large partner tends to the wall
  const auto big = coupling::lubrication_resistance(h, a, 1e6 * a, p);
  EXPECT_NEAR(big.normal / wall.normal, 1.0, 1e-5);
  EXPECT_NEAR(big.tangential / wall.tangential, 1.0, 1e-5);
}

TEST(Lubrication, RotationalTermsOfGoldmanCoxBrennerAtAWall) {
  const double hc = 1e-7, h = 1e-9, L = std::log(hc / h);
  const auto w = coupling::lubrication_resistance(h, a, 0, params(hc));
  EXPECT_NEAR(w.coupling_1 / (6 * M_PI * mu * a * a * L), 2.0 / 15.0, 1e-12);
  EXPECT_NEAR(w.coupling_1 / (8 * M_PI * mu * a * a * L), 1.0 / 10.0, 1e-12);
  EXPECT_NEAR(w.rotation_11 / (8 * M_PI * mu * a * a * a * L), 2.0 / 5.0, 1e-12);
  const auto big = coupling::lubrication_resistance(h, a, 1e6 * a, params(hc));
  EXPECT_NEAR(big.coupling_1 / w.coupling_1, 1.0, 1e-5);
  EXPECT_NEAR(big.rotation_11 / w.rotation_11, 1.0, 1e-5);
}

// The tangential dissipation of a pair in one direction e (f = n x e): with d_e the relative
// velocity and w1, w2 the angular velocities about f it is the quadratic form of
// [[R_t, B_1, B_2], [B_1, C_11, C_12], [B_2, C_12, C_22]] (signs of dem/pair_resistance.hpp), in
// velocity units d_e, a1 w1, a2 w2 for the eigenvalues.
TEST(Lubrication, PairRotationIsFreeAndEveryOtherMotionDissipates) {
  const auto p = params(1e-7);
  for (double ratio : {0.1, 0.5, 1.0, 2.0, 10.0}) {
    const double a2 = ratio * a, s = a + a2;
    const auto r = coupling::lubrication_resistance(1e-9, a, a2, p);
    const Eigen::Matrix3d Q{{r.tangential, r.coupling_1, r.coupling_2},
                            {r.coupling_1, r.rotation_11, r.rotation_12},
                            {r.coupling_2, r.rotation_12, r.rotation_22}};
    // rigid rotation at rate W about f: d_e = -s W, w1 = w2 = W
    const Eigen::Vector3d rigid(-s, 1, 1);
    const Eigen::Vector3d scale(r.tangential * s, r.rotation_11, r.rotation_22);
    EXPECT_NEAR((Q * rigid).cwiseQuotient(scale).norm(), 0.0, 1e-12) << "a2/a1 = " << ratio;
    // in velocities: d_e, a1 w1, a2 w2
    const Eigen::Matrix3d D = Eigen::Vector3d(1, 1 / a, 1 / a2).asDiagonal();
    const auto eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(D * Q * D).eigenvalues();
    EXPECT_GT(eig[1], 1e-4 * eig[2]) << "a2/a1 = " << ratio;  // the other two modes dissipate
    // exchanging the spheres exchanges the roles
    const auto x = coupling::lubrication_resistance(1e-9, a2, a, p);
    EXPECT_NEAR(x.coupling_1 / r.coupling_2, 1.0, 1e-14);
    EXPECT_NEAR(x.rotation_22 / r.rotation_11, 1.0, 1e-14);
    EXPECT_NEAR(x.rotation_12 / r.rotation_12, 1.0, 1e-14);
  }
}

TEST(Lubrication, SymmetricZeroAtCutoffAndFloored) {
  const double hc = 5e-7;
  const auto p = params(hc, 1e-9);
  const auto r12 = coupling::lubrication_resistance(3e-8, a, 3 * a, p),
             r21 = coupling::lubrication_resistance(3e-8, 3 * a, a, p);
  EXPECT_NEAR(r12.normal, r21.normal, 1e-14 * r12.normal);
  EXPECT_NEAR(r12.tangential, r21.tangential, 1e-14 * r12.tangential);
  EXPECT_EQ(coupling::lubrication_resistance(hc, a, a, p).normal, 0.0);
  EXPECT_NEAR(coupling::lubrication_resistance(hc * (1 - 1e-9), a, a, p).normal, 0.0, 1e-15);
  // below the floor (and in contact) the gap is the floor
  EXPECT_EQ(coupling::lubrication_resistance(1e-10, a, a, p).normal,
            coupling::lubrication_resistance(1e-9, a, a, p).normal);
  EXPECT_EQ(coupling::lubrication_resistance(-1e-8, a, a, p).normal,
            coupling::lubrication_resistance(1e-9, a, a, p).normal);
  auto off = p;
  off.enabled = false;
  EXPECT_EQ(coupling::lubrication_resistance(1e-9, a, a, off).normal, 0.0);
}

// The smooth switch: the reference gap g(h) = h + h_c (1 - h/h_d)^2 is h_c at contact, h itself
// from h_d on with a continuous slope there (1e-6 relative over 1e-6 h_d), and increases with h;
// the correction vanishes at h_d, is positive below, and tends to the sharp switch's at contact.
TEST(Lubrication, SmoothSwitchIsContinuousMonotoneAndSharpAtContact) {
  const double hc = 2e-7, hd = 6e-7;
  auto smooth = params(hc, 1e-9);
  smooth.normal.departure = smooth.tangential.departure = hd;
  const coupling::ModeSwitch& sw = smooth.normal;
  EXPECT_DOUBLE_EQ(sw.reference_gap(0.0), hc);
  EXPECT_DOUBLE_EQ(sw.reference_gap(hd), hd);
  const double e = 1e-6 * hd;
  const double below = sw.reference_gap(hd - e);
  EXPECT_NEAR((hd - below) / e, 1.0, 1e-6);  // slope 1 on both sides
  double previous = 0;
  for (double h = 0; h < 1.2 * hd; h += 0.01 * hd) {
    const double g = sw.reference_gap(h);
    EXPECT_GE(g, h);
    EXPECT_GT(g, previous);
    previous = g;
  }
  EXPECT_EQ(coupling::lubrication_resistance(hd, a, a, smooth).normal, 0.0);
  EXPECT_EQ(smooth.range(), hd);
  EXPECT_GT(coupling::lubrication_resistance(0.9 * hd, a, a, smooth).normal, 0.0);
  EXPECT_GT(coupling::lubrication_resistance(0.9 * hd, a, a, smooth).tangential, 0.0);
  // near the floor the two switches differ by the law's change between h_c and g(floor)
  const auto sharp = params(hc, 1e-9);
  EXPECT_NEAR(coupling::lubrication_resistance(1e-9, a, 0.0, smooth).normal /
                  coupling::lubrication_resistance(1e-9, a, 0.0, sharp).normal,
              1.0, 0.02);
}

// The normal mode and the tangential modes switch on at their own gaps: between the two ranges
// only the wider mode is corrected, and the range is the wider one.
TEST(Lubrication, NormalAndTangentialModesSwitchOnAtTheirOwnGaps) {
  auto p = params(2e-7, 1e-9);
  p.tangential.cutoff = 5e-7;
  EXPECT_EQ(p.range(), 5e-7);
  const auto between = coupling::lubrication_resistance(3e-7, a, 0.0, p);
  EXPECT_EQ(between.normal, 0.0);
  EXPECT_GT(between.tangential, 0.0);
  EXPECT_GT(between.rotation_11, 0.0);
  // below both: each mode is its own law's difference, the tangential one at its own cutoff
  const auto both = coupling::lubrication_resistance(1e-8, a, 0.0, p);
  EXPECT_NEAR(both.tangential / (6 * M_PI * mu * 8.0 / 15.0 * a * std::log(5e-7 / 1e-8)), 1.0,
              1e-12);
  EXPECT_NEAR(both.normal, coupling::lubrication_resistance(1e-8, a, 0.0, params(2e-7, 1e-9)).normal,
              1e-12 * both.normal);
  coupling::LubricationSwitch at;
  at.tangential_cutoff_cells = 0.4;
  at.tangential_departure_cells = 0.6;
  try {
    coupling::lubrication_params(true, mu, 1e-6, 2.5e-6, at);
    FAIL() << "accepted a tangential h_d < 2 h_c";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tangential"), std::string::npos) << e.what();
  }
}

TEST(Lubrication, SmoothSwitchBelowTwiceTheCutoffIsRefused) {
  coupling::LubricationSwitch at{0.5, 0.8};
  try {
    coupling::lubrication_params(true, mu, 1e-6, 2.5e-6, at);
    FAIL() << "accepted h_d < 2 h_c";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least twice"), std::string::npos) << e.what();
  }
  at.departure_cells = 1.0;
  EXPECT_NO_THROW(coupling::lubrication_params(true, mu, 1e-6, 2.5e-6, at));
}

// Two unequal spheres approaching in the DEM: the pair forces are equal and opposite and equal
// the law at their gap.
TEST(Lubrication, DemPairForceIsTheLawAndEqualAndOpposite) {
  auto c = testing::table1_config(1e-9);
  const auto lub = params(1e-6, 1e-9);
  c.resistance = coupling::pair_resistance(lub);
  dem::DemSystem s(c);
  const double a2 = 2 * a;
  s.particles().add({0, 0, 0}, {0, 0, 1e-3}, a, 1000);
  s.particles().add({0, 0, a + a2 + 2e-7}, {2e-4, 0, -1e-3}, a2, 1000);
  s.step();
  const auto& p = s.particles();
  const Eigen::Vector3d F0 = s.resistance_force(0), F1 = s.resistance_force(1);
  EXPECT_NEAR((F0 + F1).norm(), 0.0, 1e-12 * F0.norm());
  // the law at the new gap and the velocities the implicit kick gave
  const double gap = p.position[2][1] - p.position[2][0] - a - a2;
  const auto r = coupling::lubrication_resistance(gap, a, a2, lub);
  const Eigen::Vector3d v12 = p.v(0) - p.v(1);
  // to the solve's precision: its residual (1e-12 of m v) over the half step
  const double precision = 1e-9 * p.mass[0] * p.v(0).norm() / (0.5 * c.dt);
  EXPECT_NEAR(F0.z(), -r.normal * v12.z(), precision);
  const Eigen::Vector3d n(0, 0, 1);
  const Eigen::Vector3d F_law =
      -r.tangential * Eigen::Vector3d(v12.x(), v12.y(), 0) +
      n.cross(r.coupling_1 * p.w(0) + r.coupling_2 * p.w(1));
  EXPECT_NEAR(F0.x(), F_law.x(), precision);
  // the torques: the translation-rotation terms of the law (the spheres do not spin yet: the
  // implicit kick's own rotation is the small rest, to the solve's precision)
  const double t_precision = precision * a2;
  const Eigen::Vector3d T0 = s.resistance_torque(0), T1 = s.resistance_torque(1);
  auto t = [&](const Eigen::Vector3d& w) { return Eigen::Vector3d(w.x(), w.y(), 0); };
  const Eigen::Vector3d T0_law =
      -r.coupling_1 * n.cross(v12) - r.rotation_11 * t(p.w(0)) - r.rotation_12 * t(p.w(1));
  const Eigen::Vector3d T1_law =
      -r.coupling_2 * n.cross(v12) - r.rotation_12 * t(p.w(0)) - r.rotation_22 * t(p.w(1));
  EXPECT_NEAR((T0 - T0_law).norm(), 0.0, t_precision);
  EXPECT_NEAR((T1 - T1_law).norm(), 0.0, t_precision);
  EXPECT_GT(T0.norm(), 1e3 * t_precision);  // a torque there is
  EXPECT_GT(s.last_solve_iterations(), 0);
}

// Six chains of eight spheres, 0.2 um apart (within the cutoff), far from each other: 48 linked
// bodies in six clusters, which the implicit kick solves in parallel. Every cluster is its own
// serial solve, so the state after 30 steps must be the same bits on 1 and 2 threads.
std::vector<double> chains_after_steps(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto c = testing::table1_config(1e-9);
  c.resistance = coupling::pair_resistance(params(1e-6, 1e-9));
  dem::DemSystem s(c);
  for (int chain = 0; chain < 6; ++chain)
    for (int k = 0; k < 8; ++k) {
      const double x = -90e-6 + 35e-6 * chain, z = k * (2 * a + 2e-7);
      const double u = 1e-4 * std::sin(1.0 + 7 * chain + 3 * k);
      s.particles().add({x, 0, z}, {u, -0.5 * u, (k % 2 ? 1 : -1) * 2e-4}, a, 1000);
    }
  int iterations = 0;
  for (int t = 0; t < 30; ++t) {
    s.step();
    iterations = std::max(iterations, s.last_solve_iterations());
  }
  omp_set_num_threads(saved);
  EXPECT_GT(iterations, 0);
  std::vector<double> state;
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d)
      state.insert(state.end(), {p.position[d][i], p.velocity[d][i], p.omega[d][i]});
  return state;
}

TEST(Lubrication, LinkedClustersGiveTheSameBitsOnAnyThreadCount) {
  const std::vector<double> one = chains_after_steps(1), two = chains_after_steps(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << "value " << k;
}

TEST(Lubrication, ImplicitDrainageIsQuasiStaticDownToTheFloor) {
  auto c = testing::table1_config(1e-8);
  c.tangential = false;
  c.rolling = dem::RollingModel::none;
  const auto lub = params(1e-6, 1e-9);
  c.resistance = coupling::pair_resistance(lub);
  auto floor = testing::floor_wall();
  dem::DemSystem s(c, floor.get());
  s.particles().add({0, a + 0.5e-6, 0}, Eigen::Vector3d::Zero(), a, 1000);
  const double F = 1e-9, m = s.particles().mass[0];
  s.set_external_force(0, {0, -F, 0});
  std::vector<double> targets = {100e-9, 30e-9, 10e-9, 3e-9, 1.5e-9};
  std::size_t next = 0;
  for (int step = 0; step < 2000000 && next < targets.size(); ++step) {
    s.step();
    const double gap = s.particles().position[1][0] - a;
    if (gap < targets[next]) {
      const double cn = coupling::lubrication_resistance(gap, a, 0.0, lub).normal;
      const double v = -s.particles().velocity[1][0];
      EXPECT_NEAR(v / (F / cn), 1.0, 0.01) << "at " << gap * 1e9 << " nm, c dt/m = "
                                           << cn * c.dt / m;
      ++next;
    }
  }
  EXPECT_EQ(next, targets.size()) << "the floor was not reached";
  EXPECT_GT(coupling::lubrication_resistance(1.5e-9, a, 0.0, lub).normal * c.dt / m, 10.0);
}

}  // namespace
}  // namespace cloglb
