// The effective inertia of a resolved particle under a force applied in the DEM (as contact, DLVO
// and lubrication forces are): a sphere at rest in quiescent water, rho_p / rho_f = 1.05, under a
// force switched on at t = 0 (Re = 5e-4), against the unsteady Stokes solution with added mass and
// Basset force (validation/reference/unsteady_stokes_step_force.csv, written by
// validation/unsteady_stokes/reference.py). Measured: the velocity at t nu / R^2 = 0.1, 0.2 and
// 0.5, as F t / v, the inertia the particle showed, over the exact solution's (at t -> 0 the
// exact one is m_p + m_f / 2, at these times the Basset force doubles it). The colloid case's
// tau = 2 and resolutions of 6, 8, 12 and 16 cells per diameter: within 5% at 16 cells per
// diameter from t nu / R^2 = 0.2 on, with less than half the error at 8 there (convergence);
// t nu / R^2 = 0.1 and the other resolutions are reported (at 0.1 the Stokes layer,
// sqrt(nu t) = 0.32 R, is 2.6 cells thick at 16 cells per diameter, about the forcing kernel's
// reach). A periodic box of 6 diameters with a
// body force on the fluid that takes back the applied force keeps the net momentum zero; the
// sphere keeps the share of that force its volume holds (F (1 - V_p / L^3)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "support/reference_table.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb {
namespace {

// v / (F / 6 pi mu R) at t nu / R^2 for gamma = 1.05, linearly interpolated.
double reference(double t) {
  static std::map<double, double> table = [] {
    std::map<double, double> m;  // columns gamma, t, v
    for (const auto& r : testing::reference_rows("unsteady_stokes_step_force.csv"))
      if (std::abs(std::stod(r.at(0)) - 1.05) < 1e-9) m[std::stod(r.at(1))] = std::stod(r.at(2));
    return m;
  }();
  EXPECT_FALSE(table.empty()) << "reference table missing";
  auto hi = table.lower_bound(t);
  if (hi == table.begin()) return hi->second;
  auto lo = std::prev(hi);
  return lo->second + (hi->second - lo->second) * (t - lo->first) / (hi->first - lo->first);
}

struct Inertia {
  double at[3];  // (F t / v) / (F t / v_exact) at the three times
};

Inertia measure(int cells_per_diameter) {
  const double gamma = 1.05, rho = 1000, nu = 1e-6, R = 2.5e-6, U = 1e-4;  // U = F / (6 pi mu R)
  const double dx = 2 * R / cells_per_diameter;
  const Units units = Units::from_tau(dx, nu, 2.0, rho);
  const int L = 6 * cells_per_diameter;
  const double Vp = 4.0 / 3.0 * M_PI * R * R * R, F = 6 * M_PI * rho * nu * R * U;
  const double g = F / ((gamma - 1) * rho * Vp);
  lbm::FluidConfig cfg;
  cfg.cells = {L, L, L};
  cfg.collision.tau = 2.0;
  // the fluid takes back the applied force: no net momentum enters the periodic box
  cfg.body_force = {0, 0, units.force_to_lattice(F) / (double(L) * L * L)};
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  dc.dt = units.dt();
  dc.gravity = {0, 0, -g};
  dc.box.hi = {L * dx, L * dx, L * dx};
  dc.box.periodic = {true, true, true};
  dem::DemSystem dem(dc, nullptr);
  dem.particles().add({L * dx / 2, L * dx / 2, L * dx / 2}, {0, 0, 0}, R, gamma * rho);
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = 1;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  const double T = R * R / nu, F_sphere = F * (1 - Vp / std::pow(L * dx, 3));
  const double times[3] = {0.1, 0.2, 0.5};
  Inertia r{};
  int next = 0;
  for (int step = 1; next < 3; ++step) {
    coupled.step();
    const double t = step * units.dt() / T;
    if (t + 1e-12 < times[next]) continue;
    const double v = -dem.particles().v(0)[2] / (F_sphere / F * U);
    r.at[next] = reference(t) / v;
    std::printf("%2d cells/D: t nu/R^2 = %.3f (%d steps): v / U = %.4f, exact %.4f, inertia ratio %.3f\n",
                cells_per_diameter, t, step, v, reference(t), r.at[next]);
    ++next;
  }
  return r;
}

TEST(StepForce, InertiaConvergesToParticlePlusAddedMass) {
  Inertia by[4];
  const int resolutions[4] = {6, 8, 12, 16};
  for (int k = 0; k < 4; ++k) by[k] = measure(resolutions[k]);
  for (int i = 1; i < 3; ++i) EXPECT_NEAR(by[3].at[i], 1.0, 0.05) << "16 cells/D, time " << i;
  EXPECT_LT(std::abs(by[3].at[1] - 1), 0.5 * std::abs(by[1].at[1] - 1)) << "converges";
}

}  // namespace
}  // namespace cloglb
