// The momentum the resolved coupling conserves (coupling/resolved_coupling.hpp, step 4):
//   P = sum over the lattice of the post-collision fluid momentum
//       - sum_i (the fluid momentum in particle i's control sphere, as the coupling integrates it)
//       + sum_i (m_p + m_s) u_i        (particle with the shell of fluid it carries)
//       - sum_i J_i                    (the drag's reaction in transit: the fluid takes it in
//                                       the next step)
// in a closed periodic box (no walls, no gravity, no body force) with four of the study's
// colloids (Table 1 DLVO, Hertz contact with friction, the lubrication correction in all modes,
// the sub-step drag): two pressed together head-on and two obliquely (sheared by a fifth of the
// load across their line of centres) by equal and opposite loads of 10 nN, so that they drain their films, cross the DLVO barrier and touch, and one of each
// pair of another radius (2.0 um against 2.5 um). Reference: exact conservation. Tolerance:
// round-off, 1e-9 of the momentum the loads alone would give a particle over the run (the pair
// resistance is solved to a relative residual of 1e-12); measured beside it, the momentum the
// drag's reaction hands to the fluid (what was lost before it did).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/colloid_fluid.hpp"
#include "support/dem_scenes.hpp"
#include "coupling/internal_fluid.hpp"
#include "coupling/resolved_coupling.hpp"
#include "kernels/d3q19.hpp"

namespace cloglb {
namespace {

using Vec3 = Eigen::Vector3d;

// Post-collision lattice momentum of all fluid cells (the populations in the pull's layout,
// whichever sweep runs; deviations from the weights, whose first moment is the same), in the
// storage's precision.
template <class Real>
Vec3 fluid_momentum(const lbm::Fluid& fluid, const std::vector<Real>& f) {
  const auto& g = fluid.grid();
  Vec3 m = Vec3::Zero();
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::int64_t c = g.interior(i, j, k);
        for (int q = 0; q < d3q19::Q; ++q) {
          const double fq = f[q * g.ncell + c];
          m += fq * Vec3(d3q19::cx[q], d3q19::cy[q], d3q19::cz[q]);
        }
      }
  return m;
}

Vec3 fluid_momentum(const lbm::Fluid& fluid) {
  return fluid.config().precision == lbm::Precision::float64
             ? fluid_momentum(fluid, fluid.post_collision_state64())
             : fluid_momentum(fluid, fluid.post_collision_state32());
}

TEST(MomentumConservation, ClosedPeriodicBoxWithCollidingLubricatedDlvoParticles) {
  const int n = 32;
  const testing::ColloidFluid cf = testing::colloid_fluid(n, false);
  const double dx = cf.dx, r = cf.radius, r_small = 2.0e-6;
  const Units units = cf.units;
  lbm::Fluid fluid(cf.config);
  fluid.initialize([](int, int, int, double&, double*) {});
  dem::DemConfig dc = testing::study_dlvo_config(units.dt() / 12);
  dc.resistance =
      coupling::pair_resistance(coupling::lubrication_params(true, cf.rho * cf.nu, dx, r));
  dc.box.hi = {n * dx, n * dx, n * dx};
  dc.box.periodic = {true, true, true};
  dem::DemSystem dem(dc, nullptr);
  auto& p = dem.particles();
  const double c = 0.5 * n * dx, gap = 20e-9;
  // head-on along x, at y = z = c / 2
  p.add({c - r - 0.5 * gap - 3 * dx, 0.5 * c, 0.5 * c}, Vec3::Zero(), r, 1050);
  p.add({c + r_small + 0.5 * gap - 3 * dx, 0.5 * c, 0.5 * c}, Vec3::Zero(), r_small, 1050);
  // obliquely, at z = 3c/2: pressed along their line of centres and sheared across it
  const Vec3 line(std::cos(M_PI / 6), std::sin(M_PI / 6), 0), across(-line.y(), line.x(), 0);
  const Vec3 mid(c, 1.2 * c, 1.5 * c);
  p.add(mid - (r + 0.5 * gap) * line, Vec3::Zero(), r, 1050);
  p.add(mid + (r_small + 0.5 * gap) * line, Vec3::Zero(), r_small, 1050);
  const double load = 10e-9;
  dem.set_applied_force(0, {load, 0, 0});
  dem.set_applied_force(1, {-load, 0, 0});
  dem.set_applied_force(2, load * (line + 0.2 * across));
  dem.set_applied_force(3, -load * (line + 0.2 * across));
  coupling::ResolvedCouplingConfig cc;
  cc.dem_substeps = 12;
  coupling::ResolvedCoupling coupled(fluid, dem, units, cc);
  auto& ibm = coupled.spheres();
  // lattice momentum -> SI
  const double to_si = units.force_to_si(1.0) * units.dt();
  auto total = [&] {
    Vec3 P = fluid_momentum(fluid) * to_si;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double Rc = ibm.forcing_radius(int(i));
      P -= coupling::internal_fluid(fluid, ibm.sphere(int(i)).centre, Rc).momentum * to_si;
      const double Rs = Rc * dx, R = p.radius[i];
      const double shell = cf.rho * 4.0 / 3.0 * M_PI * (std::pow(Rs, 3) - std::pow(R, 3));
      P += (p.mass[i] + shell) * p.v(i);
    }
    return P;
  };
  const int steps = 300;
  double drift = 0, handed = 0;
  Vec3 P0 = Vec3::Zero();
  for (int t = 0; t < steps; ++t) {
    coupled.step();
    for (std::size_t i = 0; i < p.size(); ++i) handed += dem.drag_impulse(i).norm();
    // the drag's reaction of this step is in transit: the fluid takes it in the next
    Vec3 P = total();
    for (std::size_t i = 0; i < p.size(); ++i) P -= dem.drag_impulse(i);
    if (t == 0) P0 = P;  // the first step has no control-volume history to telescope
    drift = std::max(drift, (P - P0).norm());
  }
  const double scale = load * steps * units.dt();
  auto gap_of = [&](int i, int j) { return (p.x(i) - p.x(j)).norm() - p.radius[i] - p.radius[j]; };
  std::printf("gaps after %d fluid steps: head-on %.2f nm, oblique %.2f nm\n", steps,
              1e9 * gap_of(0, 1), 1e9 * gap_of(2, 3));
  std::printf("largest change of the total momentum %.3e N s = %.2e of the loads' impulse "
              "%.3e N s on one particle; the drag's reactions handed over %.3e N s in all\n",
              drift, drift / scale, scale, handed);
  EXPECT_LT(gap_of(0, 1), 0.0) << "the head-on pair touches";
  EXPECT_LT(gap_of(2, 3), 0.0) << "the oblique pair touches";
  EXPECT_GT(handed, 1e-6 * scale) << "the drag acted";
  EXPECT_LT(drift, 1e-9 * scale);
}

}  // namespace
}  // namespace cloglb
