#include "app/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/dem_run.hpp"
#include "app/progress.hpp"
#include "app/scene.hpp"
#include "core/error.hpp"
#include "geometry/voxelize.hpp"
#include "io/hdf5_output.hpp"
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

std::vector<Gate> find_gates(const lbm::Fluid& fluid, const geometry::Device& device, double dx) {
  std::vector<Gate> gates;
  const auto& g = fluid.grid();
  for (std::size_t r = 0; r < device.gate_y.size(); ++r) {
    const int y = int(std::floor(device.gate_y[r] / dx));
    int gap = 0;
    for (int i = 0; i < g.n[0];) {
      while (i < g.n[0] && fluid.cell_type(g.interior(i, y, 0)) != lbm::CellType::fluid) ++i;
      const int start = i;
      while (i < g.n[0] && fluid.cell_type(g.interior(i, y, 0)) == lbm::CellType::fluid) ++i;
      if (i > start)
        gates.push_back({"flux_row" + std::to_string(r) + "_gap" + std::to_string(gap), int(r),
                         gap++, y, start, i});
    }
  }
  return gates;
}

Simulation::Simulation(const io::Case& c, const Derived& d) : case_(c), derived_(d) {
  const Units& u = d.units;
  fluid_ = std::make_unique<lbm::Fluid>(fluid_config(c, u));
  if (c.device) {
    device_ = geometry::build_device(*c.device);
    const auto mask = geometry::voxelize(device_->solids, c.domain.cells, u.dx());
    const auto& n = c.domain.cells;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          if (mask[(std::size_t(k) * n[1] + j) * n[0] + i]) fluid_->set_solid(i, j, k);
    gates_ = find_gates(*fluid_, *device_, u.dx());
  }
  double u0[3];
  for (int i = 0; i < 3; ++i) u0[i] = u.velocity_to_lattice(c.initial.velocity[i]);
  fluid_->initialize([&](int, int, int, double&, double* v) {
    for (int i = 0; i < 3; ++i) v[i] = u0[i];
  });
  initial_mass_ = fluid_->total_mass();
  if (c.coupling) build_coupling();

  diagnostics_.columns = {"step",        "time_s",        "mean_ux_m_s", "mean_uy_m_s",
                          "mean_uz_m_s", "max_speed_m_s", "mass_change"};
  diagnostics_.units = {"1", "s", "m/s", "m/s", "m/s", "m/s", "1"};
  if (lbm::find_face(c.domain.faces, lbm::FaceKind::velocity_inlet) >= 0 &&
      lbm::find_face(c.domain.faces, lbm::FaceKind::pressure_outlet) >= 0) {
    diagnostics_.columns.insert(diagnostics_.columns.end(),
                                {"pressure_drop_Pa", "outlet_flux_m3_s"});
    diagnostics_.units.insert(diagnostics_.units.end(), {"Pa", "m^3/s"});
  }
  for (const Gate& gate : gates_) {
    diagnostics_.columns.push_back(gate.name + "_m3_s");
    diagnostics_.units.push_back("m^3/s");
  }
  if (dem_) {
    diagnostics_.columns.insert(diagnostics_.columns.end(), {"particles", "mean_particle_speed_m_s",
                                                             "max_particle_speed_m_s", "contacts"});
    diagnostics_.units.insert(diagnostics_.units.end(), {"1", "m/s", "m/s", "1"});
    diagnostics_.columns.insert(diagnostics_.columns.end(),
                                {"particles_inserted", "particles_removed"});
    diagnostics_.units.insert(diagnostics_.units.end(), {"1", "1"});
  }
  if (dem_ && c.analysis && c.analysis->enabled && c.particles->dlvo) {
    fouling_ = std::make_unique<FoulingDiagnostics>(c, dem_->config(), walls_, device_, gates_);
    fouling_->update(0.0, dem_->particles());
    fouling_->add_columns(diagnostics_);
  }
  auto steps_for = [&](double interval) {
    return interval > 0 ? std::max<std::int64_t>(1, std::llround(interval / u.dt())) : 0;
  };
  vtk_every_ = steps_for(c.output.vtk_interval);
  checkpoint_every_ = steps_for(c.output.checkpoint_interval);
  diagnostics_.add(diagnostics_row());
}

// The case's particles, moved by the DEM: immersed-boundary spheres (resolved) or points with a
// drag correlation (unresolved).
void Simulation::build_coupling() {
  const Units& u = derived_.units;
  const io::CouplingSpec& cs = *case_.coupling;
  const io::ParticleSpec& ps = *case_.particles;
  walls_ = case_walls(case_);
  const std::int64_t substeps = dem_substeps(u.dt(), ps.dt);
  dem::LubricationParams lub;
  lub.enabled = cs.lubrication;
  lub.viscosity = case_.fluid.density * case_.fluid.kinematic_viscosity;
  lub.cutoff = cs.lubrication_cutoff_cells * u.dx();
  lub.min_gap = cs.roughness_over_radius * ps.radius;
  dem_ = build_dem(case_, &walls_, u.dt() / double(substeps), lub);
  flow_ = std::make_unique<ParticleFlow>(case_, u);
  if (!cs.resolved) {
    coupling::UnresolvedCouplingConfig uc;
    uc.drag = cs.drag == "beetstra"         ? coupling::DragLaw::beetstra
              : cs.drag == "hill_koch_ladd" ? coupling::DragLaw::hill_koch_ladd
                                            : coupling::DragLaw::koch_hill;
    uc.smoothing_cells = cs.smoothing_cells;
    uc.dem_substeps = int(substeps);
    unresolved_ =
        std::make_unique<coupling::UnresolvedCoupling>(*fluid_, *dem_, u, uc, lub.viscosity);
    dem_->compute_forces();
    return;
  }
  coupling::ResolvedCouplingConfig cc;
  cc.ibm.kernel = cs.kernel;
  cc.ibm.iterations = cs.forcing_iterations;
  cc.ibm.retraction = cs.retraction_cells;
  cc.dem_substeps = int(substeps);
  coupling_ = std::make_unique<coupling::ResolvedCoupling>(*fluid_, *dem_, u, cc);
  dem_->compute_forces();
}

void Simulation::step(bool want_moments) {
  // the fluid's moments are computed in every coupled step
  if (coupling_)
    coupling_->step();
  else if (unresolved_)
    unresolved_->step();
  else
    fluid_->step(want_moments);
  if (flow_) flow_->apply(*dem_, coupling_.get(), *fluid_, walls_);
  if (fouling_)
    fouling_->update(double(fluid_->steps_done()) * derived_.units.dt(), dem_->particles());
}

std::string Simulation::output_path(const std::string& name) const {
  return (std::filesystem::path(case_.output.directory) / name).string();
}

void Simulation::restore(const std::string& path) {
  const io::CheckpointData cp = io::read_checkpoint(path);
  const Units& u = derived_.units;
  auto mismatch = [&](const std::string& what) {
    throw CaseError("--restart " + path + ": the checkpoint does not belong to this case: " + what);
  };
  if (cp.cells != case_.domain.cells) mismatch("its grid differs");
  if (std::abs(cp.attrs.dx_m / u.dx() - 1) > 1e-12) mismatch("its dx differs");
  if (std::abs(cp.attrs.dt_s / u.dt() - 1) > 1e-12) mismatch("its dt differs");
  if (cp.single_precision != (case_.lbm.precision == lbm::Precision::float32))
    mismatch("its precision differs");
  if (cp.diagnostics.columns != diagnostics_.columns) mismatch("its diagnostics columns differ");
  if (cp.step > derived_.steps)
    mismatch("it is at step " + std::to_string(cp.step) + ", past the end of the run");
  if (cp.single_precision)
    fluid_->restore(cp.populations32, cp.step);
  else
    fluid_->restore(cp.populations64, cp.step);
  diagnostics_ = cp.diagnostics;
  if (dem_ && cp.state.real.empty()) mismatch("it has no particle state (a fluid-only run's)");
  if (!dem_ && !cp.state.real.empty()) mismatch("it holds particles, this case has none");
  try {
    if (dem_) dem_->restore_state(cp.state);
    if (coupling_) coupling_->restore_state(cp.state);
    if (flow_) flow_->restore_state(cp.state);
    if (fouling_) fouling_->restore_state(cp.state, diagnostics_);
  } catch (const std::exception& e) {
    mismatch(e.what());
  }
  last_checkpoint_step_ = cp.step;
}

// Mean density on a boundary face, extrapolated linearly from the two planes next to it: the face
// stays put when dx changes, the first cell centre (dx/2 inside) does not.
double Simulation::face_density(int face) const {
  const int axis = face / 2, n = case_.domain.cells[axis];
  const int first = face % 2 ? n - 1 : 0, second = face % 2 ? n - 2 : 1;
  const double r0 = lbm::plane_mean_density(*fluid_, axis, first);
  if (n < 2) return r0;
  return r0 + 0.5 * (r0 - lbm::plane_mean_density(*fluid_, axis, second));
}

std::vector<double> Simulation::diagnostics_row() {
  const Units& u = derived_.units;
  const auto mean = lbm::mean_velocity(*fluid_);
  const auto health = lbm::check_health(*fluid_);
  const double t = double(fluid_->steps_done()) * u.dt();
  std::vector<double> row = {double(fluid_->steps_done()),
                             t,
                             u.velocity_to_si(mean[0]),
                             u.velocity_to_si(mean[1]),
                             u.velocity_to_si(mean[2]),
                             u.velocity_to_si(health.max_speed),
                             fluid_->total_mass() / initial_mass_ - 1.0};
  const double flux_si = u.dx() * u.dx() * u.dx() / u.dt();  // lattice volume flux -> m^3/s
  const int in = lbm::find_face(case_.domain.faces, lbm::FaceKind::velocity_inlet);
  const int out = lbm::find_face(case_.domain.faces, lbm::FaceKind::pressure_outlet);
  double pressure_drop = 0;
  std::vector<double> gate_flux;
  if (in >= 0 && out >= 0) {
    const double drho = face_density(in) - face_density(out);
    pressure_drop = u.pressure_to_si(drho / 3.0);
    row.push_back(pressure_drop);
    const int i_out = out % 2 ? case_.domain.cells[out / 2] - 1 : 0;
    row.push_back(std::abs(lbm::plane_flux(*fluid_, out / 2, i_out).mass) * flux_si);
  }
  for (const Gate& g : gates_) {
    // flow runs along -y: report the downstream flux as positive
    const auto f =
        lbm::window_flux(*fluid_, 1, {g.x0, g.y, 0}, {g.x1, g.y + 1, case_.domain.cells[2]});
    row.push_back(-f.mass * flux_si);
    gate_flux.push_back(-f.mass * flux_si);
  }
  if (dem_) {
    const auto& p = dem_->particles();
    double mean = 0, max = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double v = p.v(i).norm();
      mean += v / double(p.size());
      max = std::max(max, v);
    }
    row.insert(row.end(), {double(p.size()), mean, max, double(dem_->contacts())});
    const dem::Inserter* in = flow_ ? flow_->inserter() : nullptr;
    row.insert(row.end(),
               {in ? double(in->inserted()) : 0.0, flow_ ? double(flow_->removed()) : 0.0});
  }
  if (fouling_) fouling_->append(row, t, pressure_drop, gate_flux);
  return row;
}

void Simulation::check_health() const {
  const auto h = lbm::check_health(*fluid_);
  const std::string at = "cell (" + std::to_string(h.where[0]) + ", " + std::to_string(h.where[1]) +
                         ", " + std::to_string(h.where[2]) + ") at step " +
                         std::to_string(fluid_->steps_done());
  const std::string keep =
      last_checkpoint_step_ >= 0
          ? " The last good checkpoint is " + output_path("checkpoint.h5") + " (step " +
                std::to_string(last_checkpoint_step_) + ")."
          : " No checkpoint was written (set output.checkpoint_interval to keep one).";
  if (!h.finite)
    throw InstabilityError(
        "the run went unstable: non-finite " + h.field + " in " + at +
        ". Likely causes: tau too close to 0.5, Mach too high, or a force too strong; "
        "run `cloglb check` on the case." +
        keep);
  const double limit = case_.run.max_mach / std::sqrt(3.0);
  if (dem_) {
    const auto& p = dem_->particles();
    const Units& u = derived_.units;
    // the message is composed only for the particle that fails
    auto unstable = [&](std::size_t i, const std::string& what) {
      return InstabilityError(
          "the run went unstable: particle " + std::to_string(p.id[i]) + what + " at step " +
          std::to_string(fluid_->steps_done()) +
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
            i, std::string(where) + ", above run.max_mach = " + std::to_string(case_.run.max_mach));
      }
    }
  }
  if (h.max_speed > limit)
    throw InstabilityError("the run went unstable: lattice speed " + std::to_string(h.max_speed) +
                           " (Mach " + std::to_string(h.max_speed * std::sqrt(3.0)) + ") in " + at +
                           " exceeds run.max_mach = " + std::to_string(case_.run.max_mach) +
                           ". Lower the velocity or dt, or refine dx." + keep);
}

void Simulation::write_vtk() {
  const double t = double(fluid_->steps_done()) * derived_.units.dt();
  if (!fluid_series_) {
    fluid_series_ = std::make_unique<io::PvdSeries>(case_.output.directory, "fluid");
    particle_series_ = std::make_unique<io::PvdSeries>(case_.output.directory, "particles");
    if (device_) io::write_boxes_vtp(output_path("geometry.vtp"), device_->pillars);
  }
  char name[64];
  std::snprintf(name, sizeof name, "fluid_%08lld.vti", (long long)fluid_->steps_done());
  io::write_fluid_vti(
      output_path(name), *fluid_, derived_.units,
      {case_.output.vtk_velocity, case_.output.vtk_pressure, case_.output.vtk_flags}, t);
  fluid_series_->add(t, name);
  std::snprintf(name, sizeof name, "particles_%08lld.vtp", (long long)fluid_->steps_done());
  io::ParticleNotes notes;
  std::vector<int> state;
  if (fouling_) {
    const auto& m = fouling_->monitor();
    for (auto h : m.held_by()) state.push_back(int(h));
    notes = {&state, &m.cluster(), &m.deposited(), &m.mean_speed()};
  }
  io::write_particles_vtp(output_path(name), t, dem_ ? &dem_->particles() : nullptr, notes);
  particle_series_->add(t, name);
}

void Simulation::write_data_files() {
  io::TimeSeries events;
  std::vector<io::NamedTable> tables;
  if (fouling_) {
    events = fouling_->event_table();
    tables.push_back({"events", &events, fouling_->summary()});
    if (case_.output.csv) io::write_csv(output_path("events.csv"), events);
  }
  if (case_.output.hdf5)
    io::write_run_data(output_path("run.h5"), diagnostics_,
                       {case_.name, derived_.units.dx(), derived_.units.dt()}, tables);
  if (case_.output.csv) io::write_csv(output_path("diagnostics.csv"), diagnostics_);
}

void Simulation::write_checkpoint() {
  io::CheckpointData cp;
  cp.attrs = {case_.name, derived_.units.dx(), derived_.units.dt()};
  cp.step = fluid_->steps_done();
  cp.cells = case_.domain.cells;
  cp.single_precision = case_.lbm.precision == lbm::Precision::float32;
  if (cp.single_precision)
    cp.populations32 = fluid_->state32();
  else
    cp.populations64 = fluid_->state64();
  cp.diagnostics = diagnostics_;
  if (dem_) dem_->save_state(cp.state);
  if (coupling_) coupling_->save_state(cp.state);
  if (flow_) flow_->save_state(cp.state);
  if (fouling_) fouling_->save_state(cp.state);
  io::write_checkpoint(output_path("checkpoint.h5"), cp);
  last_checkpoint_step_ = cp.step;
}

RunSummary Simulation::run() {
  const std::int64_t total = derived_.steps, first = fluid_->steps_done();
  const double cells = double(fluid_->fluid_cells());
  auto due = [](std::int64_t n, std::int64_t every) { return every > 0 && n % every == 0; };
  if (vtk_every_ > 0 && first == 0) write_vtk();  // the initial state (moments from initialize())
  Progress progress(total - first, derived_.units.dt(), cells, case_.run.progress_every_s);
  for (std::int64_t n = first + 1; n <= total; ++n) {
    const bool last = n == total;
    const bool diag = due(n, case_.run.diagnostics_every) || last;
    const bool vtk = due(n, vtk_every_) || (last && vtk_every_ > 0);
    const bool checkpoint = due(n, checkpoint_every_) || (last && checkpoint_every_ > 0);
    step(diag || vtk || checkpoint);
    if (diag || vtk || checkpoint) check_health();
    if (diag) diagnostics_.add(diagnostics_row());
    if (vtk) write_vtk();
    if (checkpoint) {
      write_checkpoint();
      write_data_files();
    }
    progress.update(n - first);
  }
  write_data_files();
  RunSummary s;
  s.steps = total - first;
  s.wall_seconds = progress.wall_seconds();
  s.mlups = s.wall_seconds > 0 ? cells * double(s.steps) / s.wall_seconds / 1e6 : 0;
  if (fouling_) s.fouling_summary = fouling_->summary();
  return s;
}

}  // namespace cloglb::app
