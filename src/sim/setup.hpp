#pragma once
// Everything a case implies, derived once (docs/design.md section 1): the unit converter, tau and
// the step count, the DEM step and its sub-steps, the lubrication parameters, the drain margin and
// the numbers `check` judges. The time loop, `check`, the cost model and the tests all take them
// from a Setup, so that no derived number has a second home.
#include <cstdint>
#include <optional>
#include <string>

#include "core/units.hpp"
#include "coupling/lubrication.hpp"
#include "io/case.hpp"

namespace cloglb::sim {

// The fluid's characteristic numbers (cases with a [fluid]).
struct FlowNumbers {
  double nu_lattice = 0;
  double char_length_m = 0;  // smallest wall-to-wall width, else smallest box side
  double char_velocity_m_s = 0;
  std::string velocity_source;  // where the characteristic velocity came from
  double u_lattice = 0, mach = 0, reynolds = 0;
  bool unbounded_body_force = false;  // a body force with no walls: its speed is unknown
  // Weak compressibility along an inlet-outlet channel: the plane-Poiseuille pressure drop
  // 12 mu U L / H^2 and the relative lattice density variation 3 dp it makes (0 without one).
  double estimated_pressure_drop_Pa = 0, density_variation = 0;
};

// The particles' time scales and resolution (cases with [particles]).
struct ParticleNumbers {
  double rayleigh_time = 0, hertz_time = 0, impact_speed = 0;  // dem/time_scales.hpp
  double dt = 0;              // the DEM step used: dem.dt, or the fluid step over the sub-steps
  std::int64_t substeps = 0;  // DEM sub-steps per fluid step (0 without a fluid)
  double dt_over_rayleigh = 0, dt_over_hertz = 0;
  double cells_per_diameter = 0;  // coupled cases
  double stokes_settling = 0;     // m/s, Stokes' law (coupled cases; an upper estimate)
  std::size_t particles = 0;      // placed at the start
  double feed_rate = 0;           // particles per second the [feed] brings
  // At most the initial ones plus all that the feed brings over the run (what memory must hold),
  // and on average over the run those in the domain (what each step costs): a fed particle
  // stays about one transit, the domain's length along the inlet's normal over the inlet's mean
  // velocity, and leaves through the outlet (deposits, which stay, are not known in advance: a
  // clogging run holds more)
  double most_particles = 0;
  double mean_particles = 0;
  double transit_time = 0;  // s; 0 without a feed
  // DLVO's switch-off onsets D_on (switched to zero at 2 D_on), particle-particle and -wall: given
  // as dem.dlvo.range / 2, or where the force falls below dlvo_force_floor (N), the drag share of
  // dem/dlvo.hpp at the deposit speed; 0 without DLVO
  double dlvo_onset_pp = 0, dlvo_onset_pw = 0, dlvo_force_floor = 0;
};

struct Setup {
  Units units{1, 1, 1};
  double tau = 0;          // the lattice's relaxation time (0 without a fluid)
  std::int64_t steps = 0;  // time steps of the run: fluid steps, or DEM steps without a fluid
  std::optional<FlowNumbers> flow;
  std::optional<ParticleNumbers> particles;
  coupling::LubricationParams lubrication;  // resolved coupling (disabled otherwise)
  double drain_margin_m = 0;                // a centre closer than this to the outlet leaves
  double memory_bytes = 0;                  // estimated for the expected particles (with a fluid)
};

// Derives the case's Setup. Throws UnsafeError when no time step can be formed (tau <= 1/2) and
// CaseError when run.end_time gives a step count below one or beyond io::Case::Run::kMaxSteps;
// every other judgement is left to `check` (sim/checks.hpp).
Setup make_setup(const io::Case& c);

// Sub-steps of a fluid step dt_f for a DEM step of at most dt_dem: ceil(dt_f / dt_dem), held
// below 2^40 (a NaN ratio gives 1; check_case refuses more than 10^6).
std::int64_t dem_substeps(double dt_fluid, double dt_dem);

}  // namespace cloglb::sim
