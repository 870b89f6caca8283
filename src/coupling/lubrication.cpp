#include "coupling/lubrication.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cloglb::coupling {

LubricationParams lubrication_params(bool enabled, double dynamic_viscosity, double dx,
                                     double radius, LubricationSwitch at,
                                     double roughness_over_radius) {
  auto mode = [dx](const char* name, double cutoff_cells, double departure_cells) {
    if (!reference_gap_increases(cutoff_cells, departure_cells))
      throw std::invalid_argument(
          std::string("lubrication: the ") + name + " smooth switch's departure gap (" +
          std::to_string(departure_cells) + " cells) must be at least twice its cutoff (" +
          std::to_string(cutoff_cells) +
          " cells), or the reference gap would shrink as the gap grows; 0 selects the sharp switch");
    return ModeSwitch{cutoff_cells * dx, departure_cells * dx};
  };
  LubricationParams lub;
  lub.enabled = enabled;
  lub.viscosity = dynamic_viscosity;
  lub.normal = mode("normal", at.cutoff_cells, at.departure_cells);
  lub.tangential = mode("tangential", at.tangential_cutoff_cells, at.tangential_departure_cells);
  lub.min_gap = roughness_over_radius * radius;
  return lub;
}

double lubrication_floor(double a, bool dlvo, double dlvo_cutoff_gap) {
  return dlvo ? dlvo_cutoff_gap : kRoughnessOverRadius * a;
}

double ModeSwitch::reference_gap(double h) const {
  if (departure > 0) {
    if (h >= departure) return h;
    const double x = 1.0 - h / departure;
    return h + cutoff * x * x;
  }
  return h < cutoff ? cutoff : h;
}

dem::Resistance lubrication_resistance(double h, double a1, double a2, const LubricationParams& p) {
  dem::Resistance r;
  if (!p.enabled || h >= p.range()) return r;
  // normal: the 1/h and log terms at the normal switch's g; tangential modes: L at theirs
  const double hh = std::max(h, p.min_gap), hc = p.normal.reference_gap(hh);
  const double Ln = std::log(hc / hh), L = std::log(p.tangential.reference_gap(hh) / hh);
  const double pm = M_PI * p.viscosity;
  if (a2 <= 0) {  // plane wall: the limit a2 -> infinity, the wall at rest
    r.normal = 6.0 * pm * (a1 * a1 * (1.0 / hh - 1.0 / hc) + a1 / 5.0 * Ln);
    r.tangential = 6.0 * pm * 8.0 / 15.0 * a1 * L;
    r.coupling_1 = 0.8 * pm * a1 * a1 * L;
    r.rotation_11 = 3.2 * pm * a1 * a1 * a1 * L;
    return r;
  }
  const double s = a1 + a2, s2 = s * s, s3 = s2 * s, R = a1 * a2 / s;
  r.normal = 6.0 * pm *
             (R * R * (1.0 / hh - 1.0 / hc) +
              a1 * a2 * (a1 * a1 + 7.0 * a1 * a2 + a2 * a2) / (5.0 * s3) * Ln);
  r.tangential = 6.0 * pm * 4.0 * a1 * a2 * (2.0 * a1 * a1 + a1 * a2 + 2.0 * a2 * a2) / (15.0 * s3) * L;
  r.coupling_1 = 0.8 * pm * a1 * a1 * a2 * (4.0 * a1 + a2) / s2 * L;
  r.coupling_2 = 0.8 * pm * a2 * a2 * a1 * (4.0 * a2 + a1) / s2 * L;
  r.rotation_11 = 3.2 * pm * a1 * a1 * a1 * a2 / s * L;
  r.rotation_12 = 0.8 * pm * a1 * a1 * a2 * a2 / s * L;
  r.rotation_22 = 3.2 * pm * a2 * a2 * a2 * a1 / s * L;
  return r;
}

dem::PairResistance pair_resistance(const LubricationParams& p) {
  dem::PairResistance r;
  if (!p.enabled || !(p.range() > 0)) return r;
  r.range = p.range();
  r.coefficients = [p](double h, double a1, double a2) {
    return lubrication_resistance(h, a1, a2, p);
  };
  return r;
}

}  // namespace cloglb::coupling
