#pragma once
// The one converter between SI and lattice units (docs/style.md rule 7).
//
// Lattice units take dx, dt and the fluid density as 1. A quantity with SI dimension
// m^a kg^b s^c becomes q_lattice = q_SI * dx^-a * rho^-b * dt^-c (mass scale rho dx^3).
#include <string>

namespace cloglb {

class Units {
 public:
  Units(double dx_m, double dt_s, double density_kg_m3);

  // dt from the relaxation time and the kinematic viscosity: nu_lattice = (tau - 1/2) / 3.
  static Units from_tau(double dx_m, double kinematic_viscosity_m2_s, double tau,
                        double density_kg_m3);
  // tau that a given time step implies for a viscosity.
  static double tau_for(double dx_m, double dt_s, double kinematic_viscosity_m2_s);

  double dx() const { return dx_m_; }
  double dt() const { return dt_s_; }
  double density() const { return rho_; }

  double length_to_lattice(double m) const { return m / dx_m_; }
  double time_to_lattice(double s) const { return s / dt_s_; }
  double velocity_to_lattice(double m_s) const { return m_s * dt_s_ / dx_m_; }
  double velocity_to_si(double v) const { return v * dx_m_ / dt_s_; }
  double viscosity_to_lattice(double m2_s) const { return m2_s * dt_s_ / (dx_m_ * dx_m_); }
  double pressure_to_lattice(double pa) const {
    return pa * dt_s_ * dt_s_ / (rho_ * dx_m_ * dx_m_);
  }
  double pressure_to_si(double p) const { return p * rho_ * dx_m_ * dx_m_ / (dt_s_ * dt_s_); }
  // Force per volume (N/m^3), as the fluid's body force or the IBM force density.
  double force_density_to_lattice(double n_m3) const {
    return n_m3 * dt_s_ * dt_s_ / (rho_ * dx_m_);
  }
  double force_to_lattice(double n) const {
    return n * dt_s_ * dt_s_ / (rho_ * dx_m_ * dx_m_ * dx_m_ * dx_m_);
  }
  double force_to_si(double f) const {
    return f * rho_ * dx_m_ * dx_m_ * dx_m_ * dx_m_ / (dt_s_ * dt_s_);
  }

  // Lattice density deviation for a pressure deviation: p = c_s^2 (rho - rho_0).
  double density_for_pressure(double pa) const { return 1.0 + 3.0 * pressure_to_lattice(pa); }

 private:
  double dx_m_, dt_s_, rho_;
};

}  // namespace cloglb
