#include "dem/dlvo.hpp"

#include <algorithm>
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

Interaction unswitched(double gap, double r1, double r2, const DlvoParams& p) {
  const double D = std::max(gap, p.cutoff_gap);
  const Interaction v = van_der_waals(D, r1, r2, p), e = double_layer(D, r1, r2, p);
  Interaction out{v.energy + e.energy, v.force + e.force};
  if (gap < p.cutoff_gap) out.energy += out.force * (p.cutoff_gap - gap);  // F = -dE/dD stays true
  return out;
}

Interaction dlvo(double gap, double r1, double r2, const DlvoParams& p) {
  if (p.switch_off > 0 && gap >= p.switch_off) return {0, 0};
  Interaction out = unswitched(gap, r1, r2, p);
  if (p.switch_off > 0 && gap > p.switch_on) {
    const double w = p.switch_off - p.switch_on, t = (gap - p.switch_on) / w;
    const double S = 1 - t * t * t * (10 - 15 * t + 6 * t * t);
    const double dS = -30 * t * t * (1 - t) * (1 - t) / w;
    out = {out.energy * S, out.force * S - out.energy * dS};
  }
  return out;
}

}  // namespace

double dlvo_force_reach(double force_floor, double r1, double r2, const DlvoParams& p) {
  const double r2_or_wall = r2 > 0 ? r2 : -1.0;
  auto above = [&](double D) {
    return std::abs(unswitched(D, r1, r2_or_wall, p).force) >= force_floor;
  };
  // the outermost of 100 gaps per decade out to 1 mm where the force reaches the floor, then
  // bisection between it and the next
  const double lo = p.cutoff_gap, ratio = std::pow(10.0, 0.01);
  double inside = 0;
  for (double D = lo; D < 1e-3; D *= ratio)
    if (above(D)) inside = D;
  if (inside == 0) return lo;
  double a = inside, b = inside * ratio;
  for (int k = 0; k < 60; ++k) {
    const double m = 0.5 * (a + b);
    (above(m) ? a : b) = m;
  }
  return b;
}

double dlvo_drag_floor(double mu, double radius, double speed) {
  return kDlvoDragShare * 6 * M_PI * mu * radius * speed;
}

void set_dlvo_switch(DlvoParams& p, double onset) {
  p.switch_on = onset;
  p.switch_off = 2 * onset;
}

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
