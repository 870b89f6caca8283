// DLVO against the check values of docs/formulas.md (Table 1: A = 1.4e-20 J, 0.1 M,
// psi_p = -37 mV, psi_w = -23 mV, 298.15 K, r = 2.5 um, Derjaguin vdW): Debye length, Z, barrier
// and secondary minimum within 1%; force = -dE/dD within 1e-6 relative for every variant.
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

}  // namespace
}  // namespace cloglb::dem
