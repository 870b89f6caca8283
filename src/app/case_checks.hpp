#pragma once
// Derived lattice numbers of a case and their safety judgement (`cloglb check`, and the gate in
// front of `cloglb run`). DESIGN.md section 1 lists what a check prints.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "io/case.hpp"

namespace cloglb::app {

enum class Severity { info, warning, error };

struct Finding {
  Severity severity;
  std::string message;
};

struct Derived {
  Units units;
  double tau;
  double nu_lattice;
  double char_length_m;  // smallest wall-to-wall width, else smallest box side
  double char_velocity_m_s;
  std::string velocity_source;  // where the characteristic velocity came from
  double u_lattice;
  double mach;
  double reynolds;
  double density_variation;  // estimated relative density change along an inlet-outlet flow
  std::int64_t steps;
  double memory_bytes;
};

// DEM time scales (formulas.md): Rayleigh dt_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) and
// Hertz dt_H = 2.87 (m*^2 / (R* Y*^2 v_max))^0.2.
struct DemDerived {
  double rayleigh_time = 0, hertz_time = 0, impact_speed = 0;
  double dt_over_rayleigh = 0, dt_over_hertz = 0;
  double substeps = 0;  // DEM sub-steps per fluid step, when a fluid runs
  double dt = 0;        // the DEM step used: dem.dt, or the fluid step over the sub-steps
  double cells_per_diameter = 0, stokes_settling = 0;  // coupled cases (m/s)
  std::size_t particles = 0;
  double expected_particles = 0;  // the initial ones plus what the feed brings over the run
};

struct CaseReport {
  std::optional<Derived> derived;  // absent when the time step cannot be formed (tau <= 1/2)
  std::optional<DemDerived> dem;
  double tau = 0;
  std::vector<Finding> findings;
  bool has_error() const;
  std::string first_error() const;
};

// Sub-steps of a fluid step dt_f for a DEM step of at most dt_dem: ceil(dt_f / dt_dem).
std::int64_t dem_substeps(double dt_fluid, double dt_dem);

CaseReport assess(const io::Case& c);
// The particle part of assess(): time-step limits, overlaps, particles in or through walls.
void assess_particles(const io::Case& c, CaseReport& r);
void print_report(std::ostream& os, const io::Case& c, const CaseReport& r);

}  // namespace cloglb::app
