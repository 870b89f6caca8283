// Diagnostic, not a test (built on request: cmake --build --preset release --target
// held_force_work): how much the resolved coupling's held fluid force damps an imposed
// oscillation. A 5 um sphere (6 cells per diameter, tau = 2, water) next to a lattice wall (gap
// 0.03 dx) is moved normal to it as z = A sin(omega t), A = 0.02 dx, for 30 periods; the force F_c
// of each fluid step is held over the following step, as the DEM sub-steps use it, and its work
// per cycle is written as a damping coefficient c = -W / int v^2 dt over 6 pi mu R, beside the
// oscillatory Stokes value 1 + R/delta (Stokes 1851, unbounded fluid). Negative: the held force
// pumps that motion. docs/coupling-notes.md quotes its output.
//     build/release/tests/diagnostics/held_force_work [periods in fluid steps ...]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "coupling/resolved_coupling.hpp"
#include "support/colloid_fluid.hpp"

using namespace cloglb;

static double damping(double period_steps) {
  const int n = 32;
  const testing::ColloidFluid cf = testing::colloid_fluid(n, true);
  const double dx = cf.dx, nu = cf.nu, rho = cf.rho, r = cf.radius;
  const Units units = cf.units;
  lbm::Fluid fluid(cf.config);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  dc.dt = units.dt();
  dc.box.hi = {n * dx, n * dx, n * dx};
  dc.box.periodic = {true, true, false};
  dem::DemSystem dem(dc, nullptr);
  const double x0 = 16 * dx, z0 = r + 0.03 * dx;
  dem.particles().add({x0, x0, z0}, {0, 0, 0}, r, rho);
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = 1;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  const double dt = units.dt(), w = 2 * M_PI / (period_steps * dt), A = 0.02 * dx;
  const int steps = int(period_steps * 30);
  double work = 0, v2 = 0;
  for (int t = 0; t < steps; ++t) {
    const double tt = t * dt;
    auto& p = dem.particles();  // the motion is imposed: whatever the sub-steps did is undone
    p.set_v(0, {0, 0, A * w * std::cos(w * tt)});
    p.set_w(0, {0, 0, 0});
    p.position[0][0] = p.position[1][0] = x0;
    p.position[2][0] = z0 + A * std::sin(w * tt);
    coupled.step();
    if (t > steps / 3) {  // past the start-up; the force acts over [t, t + dt]
      work += coupled.hydrodynamic_force(0)[2] * A * (std::sin(w * (tt + dt)) - std::sin(w * tt));
      v2 += std::pow(A * w * std::cos(w * tt), 2) * dt;
    }
  }
  return -work / v2 / (6 * M_PI * rho * nu * r);
}

int main(int argc, char** argv) {
  std::vector<double> periods;
  for (int k = 1; k < argc; ++k) periods.push_back(std::atof(argv[k]));
  if (periods.empty()) periods = {3, 4, 6, 8, 11, 22};
  const testing::ColloidFluid cf;
  const double nu = cf.nu, r = cf.radius, dt = cf.units.dt();
  std::printf("period (fluid steps) | damping of the held force / 6 pi mu R | Stokes 1851\n");
  for (double P : periods) {
    const double delta = std::sqrt(2 * nu / (2 * M_PI / (P * dt)));
    std::printf("%6.1f | %+.3f | %+.3f\n", P, damping(P), 1 + r / delta);
  }
}
