#pragma once
// The fouling cases' fluid around one of the study's colloids, for coupled tests and diagnostics:
// water, R = 2.5 um at 6 cells per diameter, tau = 2 (fluid step 0.347 us), a cube of n cells at
// rest, with lattice walls on the z faces or periodic throughout.
#include "core/units.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::testing {

struct ColloidFluid {
  static constexpr double dx = 0.8333e-6, nu = 1e-6, rho = 1000, radius = 2.5e-6;
  Units units = Units::from_tau(dx, nu, 2.0, rho);
  lbm::FluidConfig config;
};

inline ColloidFluid colloid_fluid(int n, bool walls_in_z) {
  ColloidFluid f;
  f.config.cells = {n, n, n};
  f.config.collision.tau = 2.0;
  if (walls_in_z) f.config.faces[4] = f.config.faces[5] = lbm::FaceKind::wall;
  return f;
}

}  // namespace cloglb::testing
