#include "core/units.hpp"

#include <cmath>
#include <stdexcept>

namespace cloglb {

Units::Units(double dx_m, double dt_s, double density_kg_m3)
    : dx_m_(dx_m), dt_s_(dt_s), rho_(density_kg_m3) {
  if (!(dx_m > 0) || !(dt_s > 0) || !(density_kg_m3 > 0) || !std::isfinite(dx_m) ||
      !std::isfinite(dt_s) || !std::isfinite(density_kg_m3))
    throw std::invalid_argument("Units: dx, dt and density must be finite and positive");
}

Units Units::from_tau(double dx_m, double nu_m2_s, double tau, double density_kg_m3) {
  if (!(tau > 0.5)) throw std::invalid_argument("Units: tau must exceed 1/2");
  if (!(nu_m2_s > 0)) throw std::invalid_argument("Units: viscosity must be positive");
  const double nu_lattice = (tau - 0.5) / 3.0;
  return Units(dx_m, nu_lattice * dx_m * dx_m / nu_m2_s, density_kg_m3);
}

double Units::tau_for(double dx_m, double dt_s, double nu_m2_s) {
  return 0.5 + 3.0 * nu_m2_s * dt_s / (dx_m * dx_m);
}

}  // namespace cloglb
