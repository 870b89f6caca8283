#include "sim/outputs.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "io/hdf5_output.hpp"
#include "lbm/diagnostics.hpp"
#include "sim/fouling_diagnostics.hpp"
#include "sim/simulation.hpp"

namespace cloglb::sim {

bool HealthCheck::due(std::int64_t n, bool last) const {
  for (const Observer* o : guarded_)
    if (o->due(n, last)) return true;
  return false;
}

void HealthCheck::observe(std::int64_t) {
  if (sim_.has_fluid()) {
    check_fluid();
    return;
  }
  const dem::DemSystem& dem = *sim_.dem();
  if (!std::isfinite(dem.kinetic_energy()))
    throw InstabilityError("the DEM run went unstable at step " + std::to_string(dem.steps_done()) +
                           ": non-finite particle velocities; lower dem.dt (cloglb check shows it "
                           "against the Rayleigh time)");
}

void HealthCheck::check_fluid() const {
  const lbm::Fluid& fluid = sim_.fluid();
  const io::Case& c = sim_.case_config();
  const auto h = lbm::check_health(fluid);
  const std::string at = "cell (" + std::to_string(h.where[0]) + ", " + std::to_string(h.where[1]) +
                         ", " + std::to_string(h.where[2]) + ") at step " +
                         std::to_string(fluid.steps_done());
  const std::int64_t kept = sim_.last_checkpoint_step();
  const std::string keep =
      kept >= 0 ? " The last good checkpoint is " + sim_.output_path("checkpoint.h5") + " (step " +
                      std::to_string(kept) + ")."
                : " No checkpoint was written (set output.checkpoint_interval to keep one).";
  if (!h.finite)
    throw InstabilityError(
        "the run went unstable: non-finite " + h.field + " in " + at +
        ". Likely causes: tau too close to 0.5, Mach too high, or a force too strong; "
        "run `cloglb check` on the case." +
        keep);
  const double limit = c.run.max_mach / std::sqrt(3.0);
  if (const dem::DemSystem* dem = sim_.dem()) {
    const auto& p = dem->particles();
    const Units& u = sim_.setup().units;
    // the message is composed only for the particle that fails
    auto unstable = [&](std::size_t i, const std::string& what) {
      return InstabilityError(
          "the run went unstable: particle " + std::to_string(p.id[i]) + what + " at step " +
          std::to_string(fluid.steps_done()) +
          ". Likely causes: a DEM step too close to the Rayleigh time, a particle density ratio "
          "below 0.5, or a load (gravity, a feed velocity) that drives particles faster than the "
          "lattice resolves; run `cloglb check`." +
          keep);
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.v(i).allFinite() || !p.x(i).allFinite())
        throw unstable(i, " has a non-finite position or velocity");
      // a particle faster than the fluid may move is a runaway of the coupling or the contacts
      const double lattice_speed = u.velocity_to_lattice(p.v(i).norm());
      if (lattice_speed > limit) {
        char where[160];
        std::snprintf(where, sizeof where, " at (%.4g, %.4g, %.4g) m moves at %.4g m/s (Mach %.3g)",
                      p.x(i).x(), p.x(i).y(), p.x(i).z(), p.v(i).norm(),
                      lattice_speed * std::sqrt(3.0));
        throw unstable(
            i, std::string(where) + ", above run.max_mach = " + std::to_string(c.run.max_mach));
      }
    }
  }
  if (h.max_speed > limit)
    throw InstabilityError("the run went unstable: lattice speed " + std::to_string(h.max_speed) +
                           " (Mach " + std::to_string(h.max_speed * std::sqrt(3.0)) + ") in " + at +
                           " exceeds run.max_mach = " + std::to_string(c.run.max_mach) +
                           ". Lower the velocity or dt, or refine dx." + keep);
}

void VtkWriter::start(std::int64_t first) {
  if (every_ > 0 && first == 0) observe(0);  // the initial state (moments from initialize())
}

void VtkWriter::observe(std::int64_t) {
  const io::Case& c = sim_.case_config();
  const double t = sim_.time();
  if (!particle_series_) {
    if (sim_.has_fluid())
      fluid_series_ = std::make_unique<io::PvdSeries>(c.output.directory, "fluid");
    particle_series_ = std::make_unique<io::PvdSeries>(c.output.directory, "particles");
    if (sim_.device())
      io::write_boxes_vtp(sim_.output_path("geometry.vtp"), sim_.device()->pillars);
  }
  const long long n = (long long)sim_.steps_done();
  char name[64];
  if (fluid_series_) {
    std::snprintf(name, sizeof name, "fluid_%010lld.vti", n);
    io::write_fluid_vti(sim_.output_path(name), sim_.fluid(), sim_.setup().units,
                        {c.output.vtk_velocity, c.output.vtk_pressure, c.output.vtk_flags}, t);
    fluid_series_->add(t, name);
  }
  std::snprintf(name, sizeof name, "particles_%010lld.vtp", n);
  io::ParticleNotes notes;
  std::vector<int> state;
  if (fouling_) {
    const auto& m = fouling_->monitor();
    for (auto h : m.held_by()) state.push_back(int(h));
    notes = {&state, &m.cluster(), &m.deposited(), &m.mean_speed()};
  }
  io::write_particles_vtp(sim_.output_path(name), t,
                          sim_.dem() ? &sim_.dem()->particles() : nullptr, notes);
  particle_series_->add(t, name);
}

void TrajectoryRecorder::start(std::int64_t first) {
  text_ = "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
  if (every_ > 0 && first == 0) observe(0);
}

void TrajectoryRecorder::observe(std::int64_t) {
  const auto& p = sim_.dem()->particles();
  const double t = sim_.time();
  std::ostringstream row;
  row.precision(12);
  for (std::size_t i = 0; i < p.size(); ++i) {
    row << t << ',' << p.id[i];
    for (const auto* a : {&p.position, &p.velocity, &p.omega})
      for (int d = 0; d < 3; ++d) row << ',' << (*a)[d][i];
    row << '\n';
  }
  text_ += row.str();
}

void TrajectoryRecorder::finish() {
  if (every_ > 0 && sim_.case_config().output.csv)
    io::write_atomically(sim_.output_path("trajectories.csv"),
                         [&](std::ostream& os) { os << text_; });
}

void CheckpointWriter::observe(std::int64_t) {
  const io::Case& c = sim_.case_config();
  const Units& u = sim_.setup().units;
  io::CheckpointData cp;
  cp.attrs = {c.name, u.dx(), u.dt()};
  cp.step = sim_.steps_done();
  cp.cells = c.domain.cells;
  cp.single_precision = c.lbm.precision == lbm::Precision::float32;
  if (cp.single_precision)
    cp.populations32 = sim_.fluid().state32();
  else
    cp.populations64 = sim_.fluid().state64();
  cp.diagnostics = sim_.diagnostics();
  sim_.save_state(cp.state);
  io::write_checkpoint(sim_.output_path("checkpoint.h5"), cp);
  sim_.set_last_checkpoint_step(cp.step);
}

void DataFiles::write() const {
  const io::Case& c = sim_.case_config();
  const Units& u = sim_.setup().units;
  io::TimeSeries events;
  std::vector<io::NamedTable> tables;
  if (fouling_) {
    events = fouling_->event_table();
    tables.push_back({"events", &events, fouling_->summary()});
    if (c.output.csv) io::write_csv(sim_.output_path("events.csv"), events);
  }
  if (c.output.hdf5)
    io::write_run_data(sim_.output_path("run.h5"), sim_.diagnostics(), {c.name, u.dx(), u.dt()},
                       tables);
  if (c.output.csv) io::write_csv(sim_.output_path("diagnostics.csv"), sim_.diagnostics());
}

void ProgressLine::start(std::int64_t first) {
  first_ = first;
  progress_ = std::make_unique<Progress>(sim_.setup().steps - first, sim_.setup().units.dt(), work_,
                                         sim_.case_config().run.progress_every_s, unit_);
}

}  // namespace cloglb::sim
