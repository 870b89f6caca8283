#include "coupling/lubrication.hpp"

#include <algorithm>
#include <cmath>

namespace cloglb::coupling {

LubricationParams lubrication_params(bool enabled, double dynamic_viscosity, double dx,
                                     double radius, double cutoff_cells,
                                     double roughness_over_radius) {
  LubricationParams lub;
  lub.enabled = enabled;
  lub.viscosity = dynamic_viscosity;
  lub.cutoff = cutoff_cells * dx;
  lub.min_gap = roughness_over_radius * radius;
  return lub;
}

dem::Resistance lubrication_resistance(double h, double a1, double a2, const LubricationParams& p) {
  dem::Resistance r;
  if (!p.enabled || h >= p.cutoff) return r;
  const double hc = p.cutoff, hh = std::max(h, p.min_gap);
  double R2, An, At;
  if (a2 <= 0) {  // plane wall
    R2 = a1 * a1, An = a1 / 5.0, At = 8.0 * a1 / 15.0;
  } else {
    const double s = a1 + a2, s3 = s * s * s, R = a1 * a2 / s;
    R2 = R * R;
    An = a1 * a2 * (a1 * a1 + 7.0 * a1 * a2 + a2 * a2) / (5.0 * s3);
    At = 4.0 * a1 * a2 * (2.0 * a1 * a1 + a1 * a2 + 2.0 * a2 * a2) / (15.0 * s3);
  }
  const double log_term = std::log(hc / hh), k = 6.0 * M_PI * p.viscosity;
  r.normal = k * (R2 * (1.0 / hh - 1.0 / hc) + An * log_term);
  r.tangential = k * At * log_term;
  return r;
}

dem::PairResistance pair_resistance(const LubricationParams& p) {
  dem::PairResistance r;
  if (!p.enabled || !(p.cutoff > 0)) return r;
  r.range = p.cutoff;
  r.coefficients = [p](double h, double a1, double a2) {
    return lubrication_resistance(h, a1, a2, p);
  };
  return r;
}

}  // namespace cloglb::coupling
