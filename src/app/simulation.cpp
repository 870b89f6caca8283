#include "app/simulation.hpp"

#include <cmath>
#include <iostream>

#include "app/progress.hpp"
#include "core/error.hpp"
#include "lbm/diagnostics.hpp"

namespace cloglb::app {

lbm::FluidConfig fluid_config(const io::Case& c, const Units& u) {
  lbm::FluidConfig f;
  f.cells = c.domain.cells;
  f.collision = c.lbm.collision;
  f.collision.tau = Units::tau_for(u.dx(), u.dt(), c.fluid.kinematic_viscosity);
  f.precision = c.lbm.precision;
  f.faces = c.domain.faces;
  for (int d = 0; d < 3; ++d)
    f.body_force[d] = u.force_density_to_lattice(c.fluid.body_force_density[d]);
  f.inlet_mean_velocity = u.velocity_to_lattice(c.inlet.mean_velocity);
  f.inlet_profile = c.inlet.profile;
  f.outlet_density = u.density_for_pressure(c.outlet.pressure);
  return f;
}

Simulation::Simulation(const io::Case& c, const Derived& d) : case_(c), derived_(d) {
  fluid_ = std::make_unique<lbm::Fluid>(fluid_config(c, d.units));
  double u0[3];
  for (int i = 0; i < 3; ++i) u0[i] = d.units.velocity_to_lattice(c.initial.velocity[i]);
  fluid_->initialize([&](int, int, int, double&, double* u) {
    for (int i = 0; i < 3; ++i) u[i] = u0[i];
  });
  initial_mass_ = fluid_->total_mass();
}

std::vector<double> Simulation::diagnostics_row() {
  const Units& u = derived_.units;
  const auto mean = lbm::mean_velocity(*fluid_);
  const auto health = lbm::check_health(*fluid_);
  std::vector<double> row = {double(fluid_->steps_done()),
                             fluid_->steps_done() * u.dt(),
                             u.velocity_to_si(mean[0]),
                             u.velocity_to_si(mean[1]),
                             u.velocity_to_si(mean[2]),
                             u.velocity_to_si(health.max_speed),
                             fluid_->total_mass() / initial_mass_ - 1.0};
  const int in = lbm::find_face(case_.domain.faces, lbm::FaceKind::velocity_inlet),
            out = lbm::find_face(case_.domain.faces, lbm::FaceKind::pressure_outlet);
  if (in >= 0 && out >= 0) {
    const int a_in = in / 2, a_out = out / 2;
    const int i_in = in % 2 ? case_.domain.cells[a_in] - 1 : 0;
    const int i_out = out % 2 ? case_.domain.cells[a_out] - 1 : 0;
    const double drho = lbm::plane_mean_density(*fluid_, a_in, i_in) -
                        lbm::plane_mean_density(*fluid_, a_out, i_out);
    const auto flux = lbm::plane_flux(*fluid_, a_out, i_out);
    row.push_back(u.pressure_to_si(drho / 3.0));
    row.push_back(std::abs(flux.mass) * u.dx() * u.dx() * u.dx() / u.dt());
  }
  return row;
}

void Simulation::check_health() const {
  const auto h = lbm::check_health(*fluid_);
  const std::string at = "cell (" + std::to_string(h.where[0]) + ", " + std::to_string(h.where[1]) +
                         ", " + std::to_string(h.where[2]) + ") at step " +
                         std::to_string(fluid_->steps_done());
  if (!h.finite)
    throw InstabilityError(
        "the run went unstable: non-finite " + h.field + " in " + at +
        ". Likely causes: tau too close to 0.5, Mach too high, or a force too strong; "
        "run `cloglb check` on the case");
  const double limit = case_.run.max_mach / std::sqrt(3.0);
  if (h.max_speed > limit)
    throw InstabilityError("the run went unstable: lattice speed " + std::to_string(h.max_speed) +
                           " (Mach " + std::to_string(h.max_speed * std::sqrt(3.0)) + ") in " + at +
                           " exceeds run.max_mach = " + std::to_string(case_.run.max_mach) +
                           ". Lower the velocity or dt, or refine dx");
}

RunSummary Simulation::run() {
  RunSummary s;
  s.diagnostics.columns = {"step",        "time_s",        "mean_ux_m_s", "mean_uy_m_s",
                           "mean_uz_m_s", "max_speed_m_s", "mass_change"};
  if (lbm::find_face(case_.domain.faces, lbm::FaceKind::velocity_inlet) >= 0 &&
      lbm::find_face(case_.domain.faces, lbm::FaceKind::pressure_outlet) >= 0) {
    s.diagnostics.columns.push_back("pressure_drop_Pa");
    s.diagnostics.columns.push_back("outlet_flux_m3_s");
  }
  s.diagnostics.add(diagnostics_row());
  const std::int64_t total = derived_.steps;
  const double cells = double(fluid_->fluid_cells());
  Progress progress(total, derived_.units.dt(), cells, case_.run.progress_every_s);
  for (std::int64_t n = 1; n <= total; ++n) {
    const bool sample = n % case_.run.diagnostics_every == 0 || n == total;
    fluid_->step(sample);
    if (sample) {
      check_health();
      s.diagnostics.add(diagnostics_row());
    }
    progress.update(n);
  }
  s.steps = total;
  s.wall_seconds = progress.wall_seconds();
  s.mlups = s.wall_seconds > 0 ? cells * double(total) / s.wall_seconds / 1e6 : 0;
  return s;
}

}  // namespace cloglb::app
