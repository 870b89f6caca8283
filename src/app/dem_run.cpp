#include "app/dem_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/progress.hpp"
#include "app/scene.hpp"
#include "core/error.hpp"
#include "io/hdf5_output.hpp"

namespace cloglb::app {

std::unique_ptr<dem::DemSystem> build_dem(const io::Case& c, const geometry::Geometry* walls,
                                          double dt, const dem::LubricationParams& lubrication) {
  dem::DemConfig cfg = io::dem_config(*c.particles);
  cfg.box = case_box(c);
  if (dt > 0) cfg.dt = dt;
  cfg.lubrication = lubrication;
  auto system = std::make_unique<dem::DemSystem>(cfg, walls);
  const auto& p = *c.particles;
  for (std::size_t i = 0; i < p.positions.size(); ++i)
    system->particles().add(p.positions[i], p.velocities[i], p.radius, p.material.density);
  return system;
}

DemRun::DemRun(const io::Case& c, const Derived& d) : case_(c), derived_(d), walls_(case_walls(c)) {
  system_ = build_dem(c, &walls_);
  diagnostics_.columns = {"step", "time_s", "kinetic_energy_J", "max_speed_m_s", "contacts"};
  diagnostics_.units = {"1", "s", "J", "m/s", "1"};
  output_every_ =
      c.output.vtk_interval > 0
          ? std::max<std::int64_t>(1, std::llround(c.output.vtk_interval / c.particles->dt))
          : 0;
  trajectories_ = "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
  system_->compute_forces();
  sample();
  if (output_every_ > 0) write_particles();
}

void DemRun::sample() {
  const auto& p = system_->particles();
  double vmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) vmax = std::max(vmax, p.v(i).norm());
  if (!std::isfinite(system_->kinetic_energy()))
    throw InstabilityError("the DEM run went unstable at step " +
                           std::to_string(system_->steps_done()) +
                           ": non-finite particle velocities; lower dem.dt (cloglb check shows it "
                           "against the Rayleigh time)");
  diagnostics_.add({double(system_->steps_done()), system_->steps_done() * case_.particles->dt,
                    system_->kinetic_energy(), vmax, double(system_->contacts())});
}

void DemRun::write_particles() {
  const double t = system_->steps_done() * case_.particles->dt;
  if (!series_) series_ = std::make_unique<io::PvdSeries>(case_.output.directory, "particles");
  char name[64];
  std::snprintf(name, sizeof name, "particles_%010lld.vtp", (long long)system_->steps_done());
  io::write_particles_vtp((std::filesystem::path(case_.output.directory) / name).string(), t,
                          &system_->particles());
  series_->add(t, name);
  const auto& p = system_->particles();
  std::ostringstream row;
  row.precision(12);
  for (std::size_t i = 0; i < p.size(); ++i) {
    row << t << ',' << p.id[i];
    for (const auto* a : {&p.position, &p.velocity, &p.omega})
      for (int d = 0; d < 3; ++d) row << ',' << (*a)[d][i];
    row << '\n';
  }
  trajectories_ += row.str();
}

RunSummary DemRun::run() {
  const std::int64_t total = derived_.steps;
  Progress progress(total, case_.particles->dt, double(system_->particles().size()),
                    case_.run.progress_every_s, "M particle-steps/s");
  for (std::int64_t n = 1; n <= total; ++n) {
    system_->step();
    if (n % case_.run.diagnostics_every == 0 || n == total) sample();
    if (output_every_ > 0 && (n % output_every_ == 0 || n == total)) write_particles();
    progress.update(n);
  }
  const auto out = [&](const char* f) {
    return (std::filesystem::path(case_.output.directory) / f).string();
  };
  if (case_.output.hdf5)
    io::write_run_data(out("run.h5"), diagnostics_,
                       {case_.name, case_.domain.dx, case_.particles->dt});
  if (case_.output.csv) io::write_csv(out("diagnostics.csv"), diagnostics_);
  if (output_every_ > 0 && case_.output.csv)
    io::write_atomically(out("trajectories.csv"), [&](std::ostream& os) { os << trajectories_; });
  RunSummary s;
  s.steps = total;
  s.wall_seconds = progress.wall_seconds();
  return s;
}

}  // namespace cloglb::app
