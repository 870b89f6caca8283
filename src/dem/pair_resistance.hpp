#pragma once
// A resistance between near surfaces: on body 1,
//   F = -R_n (v12 . n) n - R_t (v12 - (v12 . n) n),
// with v12 the velocity of body 1 relative to body 2 and n the unit normal from 1 towards 2. The
// DEM integrates it implicitly, over all linked bodies at once (kernels/resistance_solve.hpp), so
// no coefficient needs a cap however large it grows near contact. The DEM knows no fluid: the
// coefficients come from whoever owns the physics (the lubrication correction of the resolved
// coupling, coupling/lubrication.hpp).
#include <Eigen/Core>
#include <functional>

namespace cloglb::dem {

// Resistance coefficients (kg/s) of one pair at one gap.
struct Resistance {
  double normal = 0, tangential = 0;
};

struct PairResistance {
  double range = 0;  // m: acts at gaps below this
  // coefficients at gap h (m) of spheres of radii a1, a2 (a2 <= 0: a plane wall)
  std::function<Resistance(double h, double a1, double a2)> coefficients;
  bool active() const { return range > 0 && bool(coefficients); }
};

}  // namespace cloglb::dem
