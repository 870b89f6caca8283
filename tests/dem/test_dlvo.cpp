// DLVO against the check values of docs/formulas.md (Table 1: A = 1.4e-20 J, 0.1 M,
// psi_p = -37 mV, psi_w = -23 mV, 298.15 K, r = 2.5 um, Derjaguin vdW): Debye length, Z, barrier
// and secondary minimum within 1%; force = -dE/dD within 1e-6 relative for every variant. The
// switch-off: the reach against the Derjaguin far field F = A R* / (6 D^2) (Israelachvili ch. 13)
// within 5%, the wells untouched (< 0.5%: exactly), -dE/dD kept in the switch, nothing jumping.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/dlvo.hpp"

namespace cloglb::dem {
namespace {

constexpr double T = 298.15, eps_r = 78.5, r = 2.5e-6, nm = 1e-9;
const double kT = kBoltzmann * T;

DlvoParams table1(double psi1, double psi2, VanDerWaals vdw = VanDerWaals::derjaguin) {
  DlvoParams p;
  p.kappa = inverse_debye_length(100.0, T, eps_r);
  p.Z = interaction_constant(psi1, psi2, T, eps_r);
  p.psi1 = psi1;
  p.psi2 = psi2;
  p.vdw = vdw;
  return p;
}

struct Extrema {
  double barrier, barrier_gap, minimum, minimum_gap;
};

template <class EnergyFn>
Extrema extrema(EnergyFn energy) {
  Extrema e{-1e300, 0, 1e300, 0};
  for (double D = 0.45 * nm; D < 12 * nm; D += 1e-4 * nm) {
    const double E = energy(D);
    if (D < 2.5 * nm && E > e.barrier) e.barrier = E, e.barrier_gap = D;
    if (D > 1.5 * nm && E < e.minimum) e.minimum = E, e.minimum_gap = D;
  }
  return e;
}

TEST(Dlvo, DebyeLengthAndInteractionConstants) {
  EXPECT_NEAR(1.0 / inverse_debye_length(100.0, T, eps_r) / nm, 0.962, 0.01 * 0.962);
  EXPECT_NEAR(interaction_constant(-37e-3, -37e-3, T, eps_r), 1.100e-11, 0.01 * 1.100e-11);
  EXPECT_NEAR(interaction_constant(-37e-3, -23e-3, T, eps_r), 7.01e-12, 0.01 * 7.01e-12);
}

TEST(Dlvo, ParticleWallProfileMatchesCheckValues) {
  const DlvoParams p = table1(-37e-3, -23e-3);
  const Extrema e = extrema([&](double D) { return dlvo_sphere_wall(D, r, p).energy; });
  EXPECT_NEAR(e.barrier / kT, 96, 0.96);
  EXPECT_NEAR(e.barrier_gap / nm, 0.91, 0.0091);
  EXPECT_NEAR(e.minimum / kT, -293, 2.93);
  EXPECT_NEAR(e.minimum_gap / nm, 3.5, 0.035);
}

TEST(Dlvo, ParticleParticleProfileMatchesCheckValues) {
  const DlvoParams p = table1(-37e-3, -37e-3);
  const Extrema e = extrema([&](double D) { return dlvo_sphere_sphere(D, r, r, p).energy; });
  EXPECT_NEAR(e.barrier / kT, 610, 6.1);
  EXPECT_NEAR(e.barrier_gap / nm, 0.63, 0.0063);
  EXPECT_NEAR(e.minimum / kT, -127, 1.27);
  EXPECT_NEAR(e.minimum_gap / nm, 4.4, 0.044);
}

TEST(Dlvo, HamakerFormsDifferByAFewPercent) {
  // docs/formulas.md: "The Hamaker forms above change these by a few per cent."
  const DlvoParams d = table1(-37e-3, -23e-3), h = table1(-37e-3, -23e-3, VanDerWaals::hamaker);
  const Extrema ed = extrema([&](double D) { return dlvo_sphere_wall(D, r, d).energy; });
  const Extrema eh = extrema([&](double D) { return dlvo_sphere_wall(D, r, h).energy; });
  EXPECT_NEAR(eh.barrier / ed.barrier, 1.0, 0.06);
  EXPECT_NEAR(eh.minimum / ed.minimum, 1.0, 0.06);
  EXPECT_NE(eh.barrier, ed.barrier);
  // unequal radii: the Hamaker sphere-sphere form tends to the sphere-wall one as r2 -> infinity
  const double D = 2 * nm;
  EXPECT_NEAR(dlvo_sphere_sphere(D, r, 1e3 * r, h).energy / dlvo_sphere_wall(D, r, h).energy, 1.0,
              2e-3);
}

TEST(Dlvo, ForceIsMinusEnergyDerivativeForEveryVariant) {
  for (auto vdw : {VanDerWaals::hamaker, VanDerWaals::derjaguin, VanDerWaals::retarded})
    for (auto edl : {DoubleLayer::linear_superposition, DoubleLayer::constant_potential}) {
      DlvoParams p = table1(-37e-3, -23e-3, vdw);
      p.edl = edl;
      for (double D : {0.2 * nm, 0.6 * nm, 0.95 * nm, 2 * nm, 3.5 * nm, 8 * nm, 40 * nm}) {
        for (int wall = 0; wall < 2; ++wall) {
          auto E = [&](double g) {
            return wall ? dlvo_sphere_wall(g, r, p).energy
                        : dlvo_sphere_sphere(g, r, 0.6 * r, p).energy;
          };
          const double F =
              wall ? dlvo_sphere_wall(D, r, p).force : dlvo_sphere_sphere(D, r, 0.6 * r, p).force;
          // five-point central difference: truncation error O(h^4)
          const double h = 1e-3 * D;
          const double numeric =
              -(-E(D + 2 * h) + 8 * E(D + h) - 8 * E(D - h) + E(D - 2 * h)) / (12 * h);
          EXPECT_NEAR(F, numeric, 1e-6 * std::abs(F)) << "D = " << D / nm << " nm, wall " << wall;
        }
      }
    }
}

TEST(Dlvo, ForceIsConstantBelowTheCutoff) {
  const DlvoParams p = table1(-37e-3, -23e-3);
  const double F0 = dlvo_sphere_wall(p.cutoff_gap, r, p).force;
  EXPECT_EQ(dlvo_sphere_wall(0.1 * nm, r, p).force, F0);
  EXPECT_EQ(dlvo_sphere_wall(-1 * nm, r, p).force,
            F0);  // overlapping: Hertz takes over, DLVO stays finite
  EXPECT_TRUE(std::isfinite(dlvo_sphere_wall(0.0, r, p).energy));
}

// The study's particles in water at the deposit speed (800 um/s): the floor is 3.77e-13 N.
TEST(DlvoSwitch, ReachIsWhereTheFarFieldFallsBelowTheDragShare) {
  const double floor = dlvo_drag_floor(1e-3, r, 800e-6);
  EXPECT_NEAR(floor, 0.01 * 6 * M_PI * 1e-3 * r * 800e-6, 1e-25);
  for (bool wall : {true, false}) {
    const DlvoParams p = table1(-37e-3, wall ? -23e-3 : -37e-3, VanDerWaals::hamaker);
    const double R = wall ? r : r / 2;
    const double derjaguin = std::sqrt(p.hamaker * R / (6 * floor));  // 124 nm wall, 88 nm pair
    const double reach = dlvo_force_reach(floor, r, wall ? 0.0 : r, p);
    EXPECT_NEAR(reach / derjaguin, 1.0, 0.05) << (wall ? "wall" : "pair");
  }
}

TEST(DlvoSwitch, WellsAreUntouchedAndForceStaysTheEnergyDerivative) {
  for (bool wall : {true, false}) {
    const DlvoParams raw = table1(-37e-3, wall ? -23e-3 : -37e-3, VanDerWaals::hamaker);
    DlvoParams p = raw;
    set_dlvo_switch(p, 120 * nm);
    auto at = [&](double D, const DlvoParams& q) {
      return wall ? dlvo_sphere_wall(D, r, q) : dlvo_sphere_sphere(D, r, r, q);
    };
    const Extrema a = extrema([&](double D) { return at(D, raw).energy; });
    const Extrema b = extrema([&](double D) { return at(D, p).energy; });
    EXPECT_LT(std::abs(b.barrier / a.barrier - 1), 0.005);
    EXPECT_LT(std::abs(b.minimum / a.minimum - 1), 0.005);
    EXPECT_EQ(b.barrier_gap, a.barrier_gap);
    EXPECT_EQ(b.minimum_gap, a.minimum_gap);
    double largest = 0;
    for (double D = 120 * nm; D < 240 * nm; D += 1 * nm) {
      const double h = 1e-4 * nm;
      const double dE = (at(D + h, p).energy - at(D - h, p).energy) / (2 * h);
      largest = std::max(largest, std::abs(at(D, p).force));
      EXPECT_NEAR(at(D, p).force, -dE, 1e-5 * std::abs(at(D, raw).force) + 1e-20)
          << (wall ? "wall" : "pair") << " at " << D / nm << " nm";
    }
    // continuous at both ends: no jump at the onset, zero at the end
    EXPECT_NEAR(at(120 * nm + 1e-3 * nm, p).force, at(120 * nm, raw).force,
                1e-4 * std::abs(at(120 * nm, raw).force));
    EXPECT_LT(std::abs(at(240 * nm - 1e-3 * nm, p).force), 1e-6 * largest);
    EXPECT_EQ(at(240 * nm, p).force, 0.0);
    EXPECT_EQ(at(240 * nm, p).energy, 0.0);
  }
}

}  // namespace
}  // namespace cloglb::dem
