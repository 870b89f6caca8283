#pragma once
// A resistance between near surfaces, with d = v1 - v2 the velocity of body 1 relative to body 2,
// n the unit normal from 1 towards 2 and subscript t the part normal to n:
//   F1 = -F2 = -R_n (d.n) n - R_t d_t + n x (B_1 w1 + B_2 w2)
//   T1 = -B_1 n x d - C_11 w1_t - C_12 w2_t
//   T2 = -B_2 n x d - C_12 w1_t - C_22 w2_t
// the near-contact form of a pair's resistance matrix (Jeffrey & Onishi 1984: the X^A, Y^A, Y^B
// and Y^C functions; the torque about n is not singular and is left out). A wall is body 2 at
// rest. The DEM integrates it implicitly, over all linked bodies at once
// (kernels/resistance_solve.hpp), so no coefficient needs a cap however large it grows near
// contact. The DEM knows no fluid: the coefficients come from whoever owns the physics (the
// lubrication correction of the resolved coupling, coupling/lubrication.hpp).
#include <Eigen/Core>
#include <functional>

namespace cloglb::dem {

// Resistance coefficients of one pair at one gap (kg/s, kg m/s, kg m^2/s).
struct Resistance {
  double normal = 0, tangential = 0;      // R_n, R_t
  double coupling_1 = 0, coupling_2 = 0;  // B_1, B_2: translation-rotation
  double rotation_11 = 0, rotation_12 = 0, rotation_22 = 0;  // C
};

struct PairResistance {
  double range = 0;  // m: acts at gaps below this
  // coefficients at gap h (m) of spheres of radii a1, a2 (a2 <= 0: a plane wall)
  std::function<Resistance(double h, double a1, double a2)> coefficients;
  bool active() const { return range > 0 && bool(coefficients); }
};

}  // namespace cloglb::dem
