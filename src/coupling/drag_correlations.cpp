#include "coupling/drag_correlations.hpp"

#include <cmath>

namespace cloglb::coupling {

double koch_hill_f0(double phi, bool integer_division) {
  const double eps = 1.0 - phi;
  if (phi >= 0.4) return 10.0 * phi / (eps * eps * eps);
  // phi ln(phi) -> 0 as phi -> 0: the dilute limit F0 = 1 (Stokes drag)
  const double phi_log_phi = phi > 0 ? phi * std::log(phi) : 0.0;
  const double log_coefficient = integer_division ? double(135 / 64) : 135.0 / 64.0;
  return (1.0 + 3.0 * std::sqrt(phi / 2.0) + log_coefficient * phi_log_phi + 16.14 * phi) /
         (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
}

double koch_hill_f3(double phi) {
  const double eps = 1.0 - phi;
  return 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
}

double koch_hill_factor(double phi, double reynolds, bool integer_division) {
  return koch_hill_f0(phi, integer_division) + 0.5 * koch_hill_f3(phi) * reynolds;
}

double hill_koch_ladd_factor(double phi, double reynolds) {
  const double eps = 1.0 - phi, re_a = 0.5 * reynolds;
  const double dense = 10.0 * phi / (eps * eps * eps);
  const double w = phi > 0 ? std::exp(-10.0 * (0.4 - phi) / phi) : 0.0;
  const double phi_log_phi = phi > 0 ? phi * std::log(phi) : 0.0;
  const double dilute = 1.0 + 3.0 * std::sqrt(phi / 2.0) + (135.0 / 64.0) * phi_log_phi;
  const double f2 = phi < 0.4
                        ? (1 - w) * (dilute + 17.89 * phi) /
                                  (1 + 0.681 * phi - 11.03 * phi * phi + 15.41 * phi * phi * phi) +
                              w * dense
                        : dense;
  const double f3 =
      phi < 0.0953 ? 0.9351 * phi + 0.03667 : 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
  if (phi <= 0.01) {
    const double oseen = 1.0 + 0.375 * re_a;
    return re_a <= (f2 - 1.0) / (0.375 - f3) ? oseen : f2 + f3 * re_a;
  }
  const double f0 = phi < 0.4
                        ? (1 - w) * (dilute + 17.14 * phi) /
                                  (1 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi) +
                              w * dense
                        : dense;
  const double f1 = phi <= 0.1 ? std::sqrt(2.0 / phi) / 40.0 : 0.11 + 5.1e-4 * std::exp(11.6 * phi);
  // the Re_a at which the quadratic low-Re branch meets the linear one (F2 >= F0)
  const double re_meet = (f3 + std::sqrt(f3 * f3 - 4.0 * f1 * (f0 - f2))) / (2.0 * f1);
  return re_a <= re_meet ? f0 + f1 * re_a * re_a : f2 + f3 * re_a;
}

double beetstra_factor(double phi, double reynolds) {
  const double eps = 1.0 - phi;
  const double stokes = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
  if (reynolds <= 0) return stokes;
  const double inertial =
      0.413 * reynolds / (24.0 * eps * eps) *
      (1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(reynolds, -0.343)) /
      (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(reynolds, -(1.0 + 4.0 * phi) / 2.0));
  return stokes + inertial;
}

}  // namespace cloglb::coupling
