#pragma once
// Time scales that bound the DEM step (docs/formulas.md; LIGGGHTS's and the reference study's
// conventions). Pure functions: check, the tests and the studies all take them from here.
#include <cmath>

#include "dem/material.hpp"

namespace cloglb::dem {

// Rayleigh time of a sphere of radius r (m): the time a Rayleigh surface wave takes to cross it,
//   dt_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766),   G = E / (2 (1 + nu)).
inline double rayleigh_time(double radius, const Material& m) {
  const double G = m.young / (2 * (1 + m.poisson));
  return M_PI * radius * std::sqrt(m.density / G) / (0.1631 * m.poisson + 0.8766);
}

// Duration of a Hertz impact at speed v (m/s) of two bodies with reduced mass m* (kg), reduced
// radius R* (m) and effective modulus Y* (Pa):  dt_H = 2.87 (m*^2 / (R* Y*^2 v))^(1/5).
inline double hertz_time(double reduced_mass, double reduced_radius, double young_star,
                         double speed) {
  return 2.87 *
         std::pow(reduced_mass * reduced_mass / (reduced_radius * young_star * young_star * speed),
                  0.2);
}

}  // namespace cloglb::dem
