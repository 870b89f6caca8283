#pragma once
// Lubrication correction for resolved particles (Ladd & Verberg 2001; Nguyen & Ladd 2002): the
// resolved fluid carries the hydrodynamic interaction down to gaps of about a cell; below a
// cutoff h_c the asymptotic lubrication forces supply what the grid misses, as the difference
// between the law at the gap h and at h_c. Coefficients for unequal spheres a1, a2 from Jeffrey &
// Onishi (1984, J. Fluid Mech. 139:261) and Jeffrey (1982), in forms symmetric in a1 and a2; a
// wall is the limit a2 -> infinity (Brenner 1961; Goldman, Cox & Brenner 1967):
//   normal:     F = -6 pi mu [ R*^2 (1/h - 1/h_c) + A_n ln(h_c/h) ] v_n,   R* = a1 a2/(a1 + a2)
//               A_n = a1 a2 (a1^2 + 7 a1 a2 + a2^2) / (5 (a1 + a2)^3)     (wall: a1/5)
//   tangential: F = -6 pi mu A_t ln(h_c/h) v_t,
//               A_t = 4 a1 a2 (2 a1^2 + a1 a2 + 2 a2^2) / (15 (a1 + a2)^3)  (wall: 8 a1/15)
// The gap is floored at a minimum (surface roughness), so contact does not make it singular; the
// DEM integrates the resistance implicitly (kernels/resistance_solve.hpp), so it needs no cap.
// The rotational (torque) lubrication terms are not included. The DEM applies the correction as
// a pair resistance (dem/pair_resistance.hpp).
#include <Eigen/Core>

#include "dem/pair_resistance.hpp"

namespace cloglb::coupling {

// The cutoff h_c in cells, with Roma's kernel and the calibrated retraction (below about one cell
// the resolved gap flow stops growing as 1/h). Calibrated on the sphere-wall approach at 8 cells
// per diameter (tests/coupling/test_lubrication_approach.cpp: values from 0.448 to 0.47 keep
// 2a..0.01a within 10% of Brenner); the two-sphere approach is the independent check.
constexpr double kLubricationCutoffCells = 0.46;
// The roughness floor of the gap as a fraction of the particle radius.
constexpr double kRoughnessOverRadius = 1e-3;

struct LubricationParams {
  bool enabled = false;
  double viscosity = 1e-3;  // dynamic viscosity mu (Pa s)
  double cutoff = 0;        // h_c (m): no correction at larger gaps
  double min_gap = 0;       // h is floored here (m)
};

// The one constructor of a resolved run's parameters: the cutoff in cells of dx (m), the floor a
// fraction of the radius (m).
LubricationParams lubrication_params(bool enabled, double dynamic_viscosity, double dx,
                                     double radius, double cutoff_cells = kLubricationCutoffCells,
                                     double roughness_over_radius = kRoughnessOverRadius);

// Resistance coefficients at gap h (m) of the correction, F = -c_n v_n n - c_t v_t (kg/s).
// a2 <= 0 means a plane wall. Zero for h >= h_c.
dem::Resistance lubrication_resistance(double h, double a1, double a2, const LubricationParams& p);

// The correction as the DEM's pair resistance (inactive when disabled).
dem::PairResistance pair_resistance(const LubricationParams& p);


}  // namespace cloglb::coupling
