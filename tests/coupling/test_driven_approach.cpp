// A neutrally buoyant 5 um colloid in water driven by a constant force onto a plane wall and onto
// an equal sphere held in place, in the resolved coupling (DEM sub-steps of at most 30 ns as in the
// fouling cases, the lubrication correction of the forcing scheme with the least gap at the DLVO
// contact gap, 0.4 nm), at 8, 12 and 16 cells per diameter. Started at rest at a gap of one radius, timed
// from 0.5 a down to the secondary-minimum gap 1.4e-3 a. The push gives a particle Reynolds number
// F / (6 pi rho nu^2) = 0.01 and a Stokes number of 0.002, so the motion is quasi-static and the
// time per interval is the integral of 6 pi mu a lambda(h) / F. Reference
// (validation/reference/driven_approach_quasistatic.csv, written by
// validation/approach/reference.py from the published series): Brenner (1961) at the wall plus
// the excess of the test's second wall, 6a above the first, computed by boundary integrals
// (validation/approach/two_walls.py: +1.5% at 0.5 a, +0.02 in lambda near contact); the sideways
// periodic images, 8a apart, are screened exponentially by the two walls and left out
// (validation/approach/box_effect.md: doubling the box's width moves lambda at 0.5 a by -0.45%). The held
// sphere is 1e6 times heavier and held by its inertia alone, in a periodic cube of 8 a: nothing
// holds the fluid, so in the periodic steady state the two hydrodynamic forces cancel and,
// relative to the fluid, the spheres approach each other symmetrically at half the pushed one's
// speed: lambda = (X11A - X12A) / 2, Brenner's (1961) two-sphere series halved (reference.py
// derives it), with the periodic images of the pair's force dipole to the first reflection
// (validation/approach/pair_in_a_periodic_box.py: +7.3% at 0.5 a, +3.8% at 0.2 a, +0.3% at
// 0.01 a in this cube). The held sphere moves less than 1e-4 of the gap over the run.
// Tolerance 10% per interval, asserted at 12 cells per diameter in ctest (the solved forcing at
// the fouling cases' tau = 2) and at 16 by validation/approach/run.py, reported at 8 (the
// lubrication switch's calibration resolution) by the same script: the DISABLED_ cases, kept out
// of ctest's time budget, 3 sweeps (the former default) at tau = 1 and 2 among them.
//
// With DLVO on (Table 1 at 0.1 M), at tau = 2 and 8, 12, 16 cells per diameter: started at rest in
// the secondary minimum and pushed with 2.5 times the largest repulsion between it and the
// barrier, the time to the barrier against the quasi-static integral of c(h) / (F - F_DLVO(h))
// (validation/reference/dlvo_crossing.csv, from the same script), within 5%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/dem_scenes.hpp"
#include "support/reference_table.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb {
namespace {

constexpr double kRadius = 2.5e-6, kNu = 1e-6, kRho = 1000;
constexpr double kMaxDemStep = 30e-9;  // the fouling cases' dem.dt

// A sphere (particle 0) pushed by F along -z onto the floor or onto a held sphere (particle 1).
struct Scene {
  int cells_per_diameter;
  bool wall;
  bool dlvo;
  double tau;
  int forcing_iterations = coupling::IbmParams{}.iterations;  // 0: solved (the default); n: sweeps
  bool solved() const { return forcing_iterations == 0; }
  double dx() const { return 2 * kRadius / cells_per_diameter; }
};

struct Run {
  std::vector<double> gap_times;  // when the gap first fell to each target (s), interpolated
  double dem_dt, mass_star;
};

Run drive(const Scene& sc, double force, double start_gap, const std::vector<double>& targets) {
  const int n = sc.cells_per_diameter;
  const double dx = sc.dx(), a = kRadius;
  const Units units = Units::from_tau(dx, kNu, sc.tau, kRho);
  const int substeps = int(std::ceil(units.dt() / kMaxDemStep - 1e-9));
  lbm::FluidConfig cfg;
  cfg.collision.tau = sc.tau;
  geometry::Geometry walls;
  double lx, lz;
  if (sc.wall) {  // 8a x 8a x 6a, lattice walls on the z faces
    cfg.cells = {4 * n, 4 * n, 3 * n};
    cfg.faces[4] = cfg.faces[5] = lbm::FaceKind::wall;
    lx = 4 * n * dx, lz = 3 * n * dx;
    walls.add(geometry::HalfSpace{{0, 0, 0}, {0, 0, 1}});
    walls.add(geometry::HalfSpace{{0, 0, lz}, {0, 0, -1}});
  } else {  // periodic cube of 8 a
    cfg.cells = {4 * n, 4 * n, 4 * n};
    lx = lz = 4 * n * dx;
  }
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  // Table 1's PDMS and polystyrene (no contact here), with or without its DLVO
  dem::DemConfig dc = testing::study_dlvo_config(units.dt() / substeps);
  dc.dlvo = sc.dlvo;
  const double floor = coupling::lubrication_floor(a, true, 0.4e-9);
  dc.resistance = coupling::pair_resistance(coupling::lubrication_params(
      true, kRho * kNu, dx, a, coupling::lubrication_switch(sc.solved()), floor / a));
  dc.box.hi = {lx, lx, lz};
  dc.box.periodic = {true, true, !sc.wall};
  dem::DemSystem dem(dc, sc.wall ? &walls : nullptr);
  const double x0 = 0.5 * lx + 0.3 * dx, y0 = 0.5 * lx + 0.2 * dx;  // off the grid's symmetry
  if (sc.wall) {
    dem.particles().add({x0, y0, a + start_gap}, {0, 0, 0}, a, kRho);
  } else {
    const double z1 = 0.5 * lz - a;
    dem.particles().add({x0, y0, z1 + 2 * a + start_gap}, {0, 0, 0}, a, kRho);
    dem.particles().add({x0, y0, z1}, {0, 0, 0}, a, 1e6 * kRho);
  }
  dem.set_applied_force(0, {0, 0, -force});
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = substeps;
  cc.ibm.iterations = sc.forcing_iterations;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  const auto& p = dem.particles();
  auto gap = [&] {
    return sc.wall ? p.x(0).z() - a : (p.x(0) - p.x(1)).norm() - 2 * a;
  };
  Run run;
  run.dem_dt = dc.dt;
  run.mass_star = 1.5 * p.mass[0];  // particle plus the added mass of a sphere, m_f / 2
  double previous = gap();
  const double t_max = 1.0;  // s: far beyond any approach here
  for (int step = 1; run.gap_times.size() < targets.size(); ++step) {
    coupled.step();
    const double g = gap();
    while (run.gap_times.size() < targets.size() && g <= targets[run.gap_times.size()]) {
      const double target = targets[run.gap_times.size()];
      const double frac = (previous - target) / (previous - g);
      run.gap_times.push_back((step - 1 + frac) * units.dt());
    }
    previous = g;
    if (step * units.dt() > t_max || !std::isfinite(g)) {
      ADD_FAILURE() << "the gap did not reach " << targets[run.gap_times.size()] << " m";
      break;
    }
  }
  return run;
}

void approach(const Scene& sc, bool assert_within_tolerance) {
  const auto rows = testing::reference_rows("driven_approach_quasistatic.csv");
  std::vector<double> targets;
  std::vector<double> reference, lambda_end;
  for (const auto& r : rows) {
    if (r[0] != (sc.wall ? "wall" : "sphere")) continue;
    if (targets.empty()) targets.push_back(std::stod(r[1]) * kRadius);
    targets.push_back(std::stod(r[2]) * kRadius);
    reference.push_back(std::stod(r[3]));
    lambda_end.push_back(std::stod(r[4]));
  }
  ASSERT_EQ(targets.size(), 9u);
  const double F = 0.01 * 6 * M_PI * kRho * kNu * kNu;  // F / (6 pi rho nu^2) = 0.01
  const Run run = drive(sc, F, kRadius, targets);
  ASSERT_EQ(run.gap_times.size(), targets.size());
  const double a = kRadius, mu = kRho * kNu, unit = 6 * M_PI * mu * a * a / F;
  const double v_stokes = F / (6 * M_PI * mu * a);
  const double stokes = run.mass_star / 1.5 * v_stokes / (6 * M_PI * mu * a * a);
  const double c_end = 6 * M_PI * mu * a * lambda_end.back();
  std::printf(
      "%s, %d cells/D, tau %.2g%s: Re = %.3g, St = %.3g, DEM dt %.3g ns, c dt / m* = %.3g at the end gap "
      "(m* = 1.5 m)\n  interval (h/a)      reference   resolved   error\n",
      sc.wall ? "sphere-wall" : "sphere onto a held sphere", sc.cells_per_diameter, sc.tau,
      sc.solved() ? ", solved forcing" : "",
      F / (6 * M_PI * kRho * kNu * kNu), stokes, run.dem_dt * 1e9,
      c_end * run.dem_dt / run.mass_star);
  for (std::size_t i = 0; i + 1 < targets.size(); ++i) {
    const double measured = (run.gap_times[i + 1] - run.gap_times[i]) / unit;
    const double error = measured / reference[i] - 1;
    std::printf("  %.4f -> %.4f   %9.4f  %9.4f  %+6.1f%%\n", targets[i] / a, targets[i + 1] / a,
                reference[i], measured, 100 * error);
    if (assert_within_tolerance) {
      EXPECT_NEAR(error, 0.0, 0.10) << "interval " << targets[i] / a << " -> "
                                    << targets[i + 1] / a;
    }
  }
}

void dlvo_crossing(const Scene& sc) {
  const auto rows = testing::reference_rows("dlvo_crossing.csv");
  for (const auto& r : rows) {
    if (r[0] != (sc.wall ? "wall" : "sphere")) continue;
    const double barrier = std::stod(r[1]), secondary = std::stod(r[2]), push = std::stod(r[4]);
    const double reference = std::stod(r[5]);
    const Run run = drive(sc, push, secondary, {secondary * (1 - 1e-9), barrier});
    ASSERT_EQ(run.gap_times.size(), 2u);
    const double t = run.gap_times[1];
    std::printf(
        "%s, %d cells/D, DLVO: from the secondary minimum (%.3f nm) to the barrier (%.3f nm) "
        "under %.3g nN: %.4g us, quasi-static %.4g us (%+.1f%%)\n",
        sc.wall ? "sphere-wall" : "sphere-sphere", sc.cells_per_diameter, secondary * 1e9,
        barrier * 1e9, push * 1e9, t * 1e6, reference * 1e6, 100 * (t / reference - 1));
    EXPECT_NEAR(t / reference, 1.0, 0.05);
    return;
  }
  ADD_FAILURE() << "no reference row";
}

// The solved forcing (with its slip and smooth lubrication switch) at the fouling cases' tau = 2:
// its steady state does not depend on tau. In ctest at 12 cells per diameter.
TEST(DrivenApproach, DISABLED_SolvedForcingOntoAWallAt8CellsPerDiameterReported) {
  approach({8, true, false, 2, 0}, false);
}
TEST(DrivenApproach, SolvedForcingOntoAWallAt12CellsPerDiameter) {
  approach({12, true, false, 2, 0}, true);
}
TEST(DrivenApproach, DISABLED_SolvedForcingOntoAWallAt16CellsPerDiameter) {
  approach({16, true, false, 2, 0}, true);
}
TEST(DrivenApproach, DISABLED_SolvedForcingOntoAHeldSphereAt8CellsPerDiameterReported) {
  approach({8, false, false, 2, 0}, false);
}
TEST(DrivenApproach, SolvedForcingOntoAHeldSphereAt12CellsPerDiameter) {
  approach({12, false, false, 2, 0}, true);
}
TEST(DrivenApproach, DISABLED_SolvedForcingOntoAHeldSphereAt16CellsPerDiameter) {
  approach({16, false, false, 2, 0}, true);
}
// 3 multi-direct sweeps (the former default), at tau = 1 (where their retraction and cutoff were
// calibrated) and at the fouling cases' tau = 2, where they fall short at gaps of one to two
// cells (the 3 iterations leave a slip there that grows with tau; 10 iterations remove it, and
// then the calibrated cutoff double-counts). Run by validation/approach/run.py (the wall case at
// 12 cells per diameter, 810 s, left ctest's budget for the solved forcing's two cases).
TEST(DrivenApproach, DISABLED_OntoAWallAt8CellsPerDiameterReported) {
  approach({8, true, false, 1, 3}, false);
}
TEST(DrivenApproach, DISABLED_OntoAWallAt12CellsPerDiameter) {
  approach({12, true, false, 1, 3}, true);
}
TEST(DrivenApproach, DISABLED_OntoAWallAt16CellsPerDiameter) {
  approach({16, true, false, 1, 3}, true);
}
TEST(DrivenApproach, DISABLED_OntoAHeldSphereAt12CellsPerDiameter) {
  approach({12, false, false, 1, 3}, true);
}
TEST(DrivenApproach, DISABLED_OntoAWallAt12CellsPerDiameterTau2) {
  approach({12, true, false, 2, 3}, true);
}
TEST(DrivenApproach, DISABLED_OntoAHeldSphereAt12CellsPerDiameterTau2) {
  approach({12, false, false, 2, 3}, true);
}
TEST(DrivenApproach, DlvoCrossingOntoAWall) {
  for (int n : {8, 12, 16}) dlvo_crossing({n, true, true, 2});
}
TEST(DrivenApproach, DlvoCrossingOntoAHeldSphere) {
  for (int n : {8, 12, 16}) dlvo_crossing({n, false, true, 2});
}

}  // namespace
}  // namespace cloglb
