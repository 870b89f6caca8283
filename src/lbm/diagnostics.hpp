#pragma once
// Reductions over the fluid fields (lattice units). They read the moments of the last step that
// asked for them (Fluid::step(true)). Coordinates are global interior cells; on a distributed grid
// every rank calls each of them (they reduce over the fluid's ranks) and gets the same result,
// to the last bit on any rank count: the sums are exact until their final rounding (ExactSum).
#include <array>
#include <cstdint>
#include <string>

#include "lbm/fluid.hpp"

namespace cloglb::lbm {

struct PlaneFlux {
  double mass;    // sum of rho u_n over the plane's fluid cells (rho_0 = 1: a volume flux)
  double volume;  // sum of u_n
  std::int64_t cells;
};

// Flux through the interior plane `index` (0-based) normal to `axis`.
PlaneFlux plane_flux(const Fluid& fluid, int axis, int index);
// Flux along `axis` through the cells lo <= (i, j, k) < hi (interior coordinates), e.g. one gap
// between two pillars in a plane.
PlaneFlux window_flux(const Fluid& fluid, int axis, std::array<int, 3> lo, std::array<int, 3> hi);

// Mean density over the fluid cells of an interior plane (pressure = (rho - 1) / 3).
double plane_mean_density(const Fluid& fluid, int axis, int index);
// Mean density over the fluid cells lo <= (i, j, k) < hi.
double window_mean_density(const Fluid& fluid, std::array<int, 3> lo, std::array<int, 3> hi);

struct FieldHealth {
  bool finite = true;
  double max_speed = 0;
  std::array<int, 3> where{};  // interior coordinates of the first non-finite or fastest cell
  std::string field;           // "density" or "velocity" when not finite
};

// Scans the moments for NaN/Inf and the fastest cell.
FieldHealth check_health(const Fluid& fluid);

// Mean velocity over the fluid cells.
std::array<double, 3> mean_velocity(const Fluid& fluid);

}  // namespace cloglb::lbm
