// `cloglb bench coupling`: the cost of the resolved coupling (immersed boundary, internal-fluid
// integrals, DEM step) per particle per fluid step, and its share of a coupled step, for 100 and
// 1,000 free spheres of 8 cells per diameter at a solid fraction of 0.1 in a periodic box
// ("Cost"). The fluid-only step of the same grid is timed alongside.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "app/bench.hpp"
#include "core/error.hpp"
#include "coupling/resolved_coupling.hpp"

namespace cloglb::app {

namespace {

using Clock = std::chrono::steady_clock;

// Seconds per call, the best of three blocks of `steps` calls (the machine is shared and noisy).
template <class F>
double best_of_three(int steps, F&& step) {
  double best = 1e300;
  for (int block = 0; block < 3; ++block) {
    const auto t = Clock::now();
    for (int s = 0; s < steps; ++s) step();
    best = std::min(best, seconds_since(t) / steps);
  }
  return best;
}

struct CouplingCost {
  int cells_per_side;
  double fluid_s, coupled_s;  // seconds per fluid step
  std::size_t markers;
  double iterations;  // mean forcing-solve iterations per step over the timed steps
};

CouplingCost coupling_cost(int n, int steps, int warmup) {
  const double a = 4.0, fraction = 0.1;  // radius in cells
  const int L = int(std::ceil(std::cbrt(n * 4.0 / 3.0 * M_PI * a * a * a / fraction)));
  lbm::FluidConfig fc;
  fc.cells = {L, L, L};
  fc.collision.tau = 1.0;
  const double dx = 1e-6, nu = 1e-6, rho = 1000;
  const Units units = Units::from_tau(dx, nu, 1.0, rho);
  CouplingCost cost{L, 0, 0, 0, 0};
  {
    lbm::Fluid fluid(fc);
    fluid.initialize([](int, int, int, double&, double*) {});
    fluid.step(true);
    cost.fluid_s = best_of_three(steps, [&] { fluid.step(false); });
  }
  lbm::Fluid fluid(fc);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc;
  dc.dt = units.dt();
  dc.box.hi = Eigen::Vector3d::Constant(L * dx);
  dc.box.periodic = {true, true, true};
  dc.resistance =
      coupling::pair_resistance(coupling::lubrication_params(true, nu * rho, dx, a * dx));
  dem::DemSystem dem(dc);
  // spheres on a jittered lattice, moving slowly
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const int per_side = int(std::ceil(std::cbrt(double(n))));
  const double pitch = double(L) / per_side;
  for (int k = 0, added = 0; k < per_side && added < n; ++k)
    for (int j = 0; j < per_side && added < n; ++j)
      for (int i = 0; i < per_side && added < n; ++i, ++added) {
        const Eigen::Vector3d x = pitch * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5) +
                                  0.3 * (0.5 * pitch - a) * Eigen::Vector3d(u(rng), u(rng), u(rng));
        dem.particles().add(x * dx, 1e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng)), a * dx, rho);
      }
  coupling::ResolvedCouplingConfig cc;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  for (int s = 0; s < warmup; ++s) coupled.step();
  const auto before = coupled.spheres().forcing_statistics();
  cost.coupled_s = best_of_three(steps, [&] { coupled.step(); });
  const auto after = coupled.spheres().forcing_statistics();
  cost.markers = coupled.spheres().markers();
  const std::int64_t solves = std::max<std::int64_t>(1, after.solves - before.solves);
  cost.iterations = double(after.iterations - before.iterations) / double(solves);
  return cost;
}

}  // namespace

int coupling_bench(int steps, int warmup) {
  std::printf(
      "Resolved coupling: free spheres, 8 cells per diameter, solid fraction 0.1, periodic box, "
      "Roma kernel, the forcing solved (warm-started), lubrication on, 1 DEM step per fluid step; "
      "%d steps after %d warm-up step%s, %d threads, best of 3 blocks\n",
      steps, warmup, warmup == 1 ? "" : "s", omp_get_max_threads());
  std::printf("  %-6s %-7s %-9s %14s %14s %16s %12s %11s\n", "N", "cells", "markers",
              "fluid s/step", "coupled s/step", "us/particle-step", "IBM share", "iterations");
  for (int n : {100, 1000}) {
    const CouplingCost c = coupling_cost(n, steps, warmup);
    const double extra = c.coupled_s - c.fluid_s;
    std::printf("  %-6d %-7s %-9zu %14.4f %14.4f %16.1f %11.0f%% %11.1f\n", n,
                (std::to_string(c.cells_per_side) + "^3").c_str(), c.markers, c.fluid_s,
                c.coupled_s, 1e6 * extra / n, 100 * extra / c.coupled_s, c.iterations);
  }
  std::printf(
      "\nus/particle-step: (coupled - fluid-only step time) / N, which includes writing the "
      "moments each step, the forcing, the internal-fluid integrals and the DEM step. "
      "iterations: the forcing solve's mean per step over the timed steps.\n");
  return 0;
}

}  // namespace cloglb::app
