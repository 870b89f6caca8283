#include "dem/dlvo.hpp"

#include <cmath>

namespace cloglb::dem {

namespace {

// van der Waals between two spheres (r2 > 0) or a sphere and a plane (r2 < 0) at gap D > 0.
Interaction van_der_waals(double D, double r1, double r2, const DlvoParams& p) {
  const double A = p.hamaker;
  const bool wall = r2 < 0;
  const double Reff = wall ? r1 : r1 * r2 / (r1 + r2);
  switch (p.vdw) {
    case VanDerWaals::derjaguin:
      return {-A * Reff / (6 * D), -A * Reff / (6 * D * D)};
    case VanDerWaals::retarded: {
      // E = -A R / (6 D (1 + b D)), b = 14 / lambda
      const double b = 14.0 / p.retardation_length, g = 1 + b * D;
      return {-A * Reff / (6 * D * g), -A * Reff * (1 + 2 * b * D) / (6 * D * D * g * g)};
    }
    case VanDerWaals::hamaker:
      break;
  }
  if (wall) {  // eq 8: E = -A/6 [r/D + r/(D+2r) + ln(D/(D+2r))]
    const double s = D + 2 * r1;
    const double E = -A / 6 * (r1 / D + r1 / s + std::log(D / s));
    const double dE = -A / 6 * (-r1 / (D * D) - r1 / (s * s) + 1 / D - 1 / s);
    return {E, -dE};
  }
  // eq 7 generalised to unequal radii (Hamaker 1937): centre distance d = D + r1 + r2
  const double d = D + r1 + r2;
  const double a = d * d - (r1 + r2) * (r1 + r2), b = d * d - (r1 - r2) * (r1 - r2);
  const double q = 2 * r1 * r2;
  const double E = -A / 6 * (q / a + q / b + std::log(a / b));
  const double dE = -A / 6 * (-q * 2 * d / (a * a) - q * 2 * d / (b * b) + 2 * d / a - 2 * d / b);
  return {E, -dE};
}

Interaction double_layer(double D, double r1, double r2, const DlvoParams& p) {
  const double Reff = r2 < 0 ? r1 : r1 * r2 / (r1 + r2);
  const double k = p.kappa, x = std::exp(-k * D);
  if (p.edl == DoubleLayer::linear_superposition) return {Reff * p.Z * x, k * Reff * p.Z * x};
  // HHF: E = pi eps0 eps_r R* [2 psi1 psi2 ln((1+x)/(1-x)) + (psi1^2 + psi2^2) ln(1 - x^2)]
  const double c = M_PI * kVacuumPermittivity * p.eps_r * Reff;
  const double pp = 2 * p.psi1 * p.psi2, ss = p.psi1 * p.psi1 + p.psi2 * p.psi2;
  const double E = c * (pp * std::log((1 + x) / (1 - x)) + ss * std::log(1 - x * x));
  // dx/dD = -k x
  const double dE = c * (pp * (1 / (1 + x) + 1 / (1 - x)) + ss * (-2 * x / (1 - x * x))) * (-k * x);
  return {E, -dE};
}

Interaction dlvo(double gap, double r1, double r2, const DlvoParams& p) {
  const double D = std::max(gap, p.cutoff_gap);
  const Interaction v = van_der_waals(D, r1, r2, p), e = double_layer(D, r1, r2, p);
  Interaction out{v.energy + e.energy, v.force + e.force};
  if (gap < p.cutoff_gap) out.energy += out.force * (p.cutoff_gap - gap);  // F = -dE/dD stays true
  return out;
}

}  // namespace

double inverse_debye_length(double c, double T, double eps_r) {
  return std::sqrt(2 * kAvogadro * kElementaryCharge * kElementaryCharge * c /
                   (kVacuumPermittivity * eps_r * kBoltzmann * T));
}

double interaction_constant(double psi1, double psi2, double T, double eps_r) {
  const double kT = kBoltzmann * T, thermal = kT / kElementaryCharge;
  return 64 * M_PI * kVacuumPermittivity * eps_r * thermal * thermal *
         std::tanh(psi1 / (4 * thermal)) * std::tanh(psi2 / (4 * thermal));
}

Interaction dlvo_sphere_sphere(double gap, double r1, double r2, const DlvoParams& p) {
  return dlvo(gap, r1, r2, p);
}
Interaction dlvo_sphere_wall(double gap, double r, const DlvoParams& p) {
  return dlvo(gap, r, -1.0, p);
}

}  // namespace cloglb::dem
