#include "sim/simulation.hpp"

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "coupling/resolved_coupling.hpp"
#include "coupling/unresolved_coupling.hpp"
#include "io/hdf5_output.hpp"
#include "lbm/block_state.hpp"
#include "lbm/diagnostics.hpp"
#include "sim/fouling_diagnostics.hpp"
#include "sim/outputs.hpp"
#include "sim/particle_flow.hpp"

namespace cloglb::sim {

Simulation::Simulation(const io::Case& c, const Setup& s, parallel::Comm comm)
    : case_(c), setup_(s), comm_(comm) {
  if (c.fluid_enabled) build_fluid();
  if (c.particles) build_particles();
  auto diagnostics = std::make_unique<Diagnostics>(c.run.diagnostics_every);
  diagnostics_ = diagnostics.get();
  if (fluid_) add_fluid_columns();
  if (fluid_ && dem_) add_particle_columns();
  if (!fluid_) add_dem_columns();
  if (dem_ && fluid_ && c.analysis && c.analysis->enabled && c.particles->dlvo) {
    auto fouling = std::make_unique<FoulingDiagnostics>(c, *dem_, walls_, device_, gates_,
                                                        [this] { return time(); });
    fouling_ = fouling.get();
    fouling_->observe(0);
    fouling_->add_columns(*diagnostics_, sample_.time, sample_.pressure_drop, sample_.gate_flux);
    observers_.push_back(std::move(fouling));
  }
  observers_.push_back(std::move(diagnostics));
  add_observers();
  if (!fluid_) health_->observe(0);  // a pure-DEM run starts from a finite state
  diagnostics_->sample();
}

Simulation::~Simulation() = default;

void Simulation::build_fluid() {
  const Units& u = setup_.units;
  lbm::FluidConfig config = fluid_config(case_, setup_);
  std::array<int, 3> blocks = case_.domain.blocks;
  if (blocks[0] > 0) {
    try {
      parallel::check_blocks(blocks, comm_.size(), config.cells);
    } catch (const std::invalid_argument& e) {
      throw CaseError(io::origin(case_, "domain.blocks") + ": domain.blocks: " + e.what() +
                      " (without domain.blocks they are chosen for the rank count)");
    }
  } else {
    blocks = parallel::choose_blocks(comm_.size(), config.cells);
  }
  if (comm_.size() > 1) {
    config.block = parallel::Decomposition{config.cells, blocks, lbm::periodic_axes(config.faces)}
                       .block(comm_.rank());
  }
  fluid_ = std::make_unique<lbm::Fluid>(config, comm_);
  if (case_.device) {
    device_ = geometry::build_device(*case_.device);
    add_device_solids(*fluid_, *device_, u.dx());
    gates_ = find_gates(case_.domain.cells, *device_, u.dx());
  }
  double u0[3];
  for (int i = 0; i < 3; ++i) u0[i] = u.velocity_to_lattice(case_.initial.velocity[i]);
  fluid_->initialize([&](int, int, int, double&, double* v) {
    for (int i = 0; i < 3; ++i) v[i] = u0[i];
  });
  initial_mass_ = fluid_->total_mass();
}

// The case's particles, moved by the DEM alone, or by a coupling to the fluid: immersed-boundary
// spheres (resolved) or points with a drag correlation (unresolved).
void Simulation::build_particles() {
  walls_ = case_walls(case_);
  dem_ = build_dem(case_, setup_, &walls_);
  if (!case_.coupling) {
    dem_->compute_forces();
    return;
  }
  const Units& u = setup_.units;
  const io::CouplingSpec& cs = *case_.coupling;
  const int substeps = int(setup_.particles->substeps);
  flow_ = std::make_unique<ParticleFlow>(case_, setup_);
  if (!cs.resolved) {
    coupling::UnresolvedCouplingConfig uc;
    uc.drag = cs.drag;
    uc.map = cs.map;
    uc.smoothing_cells = cs.smoothing_cells;
    uc.points_per_diameter = cs.points_per_diameter;
    uc.void_fraction_min = cs.void_fraction_min;
    uc.particle_diameter = 2.0 * case_.particles->radius;
    uc.dem_substeps = substeps;
    coupling_ = std::make_unique<coupling::UnresolvedCoupling>(
        *fluid_, *dem_, u, uc, case_.fluid.density * case_.fluid.kinematic_viscosity);
    // the fluid now carries eps rho where the particles are
    initial_mass_ = fluid_->total_mass();
  } else {
    coupling::ResolvedCouplingConfig cc;
    cc.ibm.kernel = cs.kernel;
    cc.ibm.iterations = cs.forcing_iterations;
    cc.ibm.slip_tolerance = cs.forcing_tolerance;
    cc.ibm.retraction = cs.retraction_cells;
    cc.dem_substeps = substeps;
    coupling_ = std::make_unique<coupling::ResolvedCoupling>(*fluid_, *dem_, u, cc);
  }
  dem_->compute_forces();
}

void Simulation::add_fluid_columns() {
  const Units u = setup_.units;
  Diagnostics& d = *diagnostics_;
  d.add_column("step", "1", [this] { return double(fluid_->steps_done()); });
  d.add_preparation([this] { sample_.time = time(); });
  d.add_column("time_s", "s", [this] { return sample_.time; });
  // the mean velocity's components share one sweep over the fluid
  auto mean = std::make_shared<std::array<double, 3>>();
  d.add_preparation([this, mean] { *mean = lbm::mean_velocity(*fluid_); });
  for (int a = 0; a < 3; ++a)
    d.add_column(std::string("mean_u") + "xyz"[a] + "_m_s", "m/s",
                 [u, mean, a] { return u.velocity_to_si((*mean)[a]); });
  d.add_column("max_speed_m_s", "m/s",
               [this, u] { return u.velocity_to_si(lbm::check_health(*fluid_).max_speed); });
  d.add_column("mass_change", "1", [this] { return fluid_->total_mass() / initial_mass_ - 1.0; });
  const double flux_si = u.dx() * u.dx() * u.dx() / u.dt();  // lattice volume flux -> m^3/s
  const int in = lbm::find_face(case_.domain.faces, lbm::FaceKind::velocity_inlet);
  const int out = lbm::find_face(case_.domain.faces, lbm::FaceKind::pressure_outlet);
  if (in >= 0 && out >= 0) {
    d.add_preparation([this, u, in, out] {
      const double drho = face_density(in) - face_density(out);
      sample_.pressure_drop = u.pressure_to_si(drho / 3.0);
    });
    d.add_column("pressure_drop_Pa", "Pa", [this] { return sample_.pressure_drop; });
    const int i_out = out % 2 ? case_.domain.cells[out / 2] - 1 : 0;
    d.add_column("outlet_flux_m3_s", "m^3/s", [this, out, i_out, flux_si] {
      return std::abs(lbm::plane_flux(*fluid_, out / 2, i_out).mass) * flux_si;
    });
  }
  d.add_preparation([this, flux_si] {
    sample_.gate_flux.clear();
    for (const Gate& g : gates_) {
      // flow runs along -y: report the downstream flux as positive
      const auto f =
          lbm::window_flux(*fluid_, 1, {g.x0, g.y, 0}, {g.x1, g.y + 1, case_.domain.cells[2]});
      sample_.gate_flux.push_back(-f.mass * flux_si);
    }
  });
  for (std::size_t k = 0; k < gates_.size(); ++k)
    d.add_column(gates_[k].name + "_m3_s", "m^3/s", [this, k] { return sample_.gate_flux[k]; });
}

void Simulation::add_particle_columns() {
  Diagnostics& d = *diagnostics_;
  const auto& p = dem_->particles();
  d.add_column("particles", "1", [&p] { return double(p.size()); });
  d.add_column("mean_particle_speed_m_s", "m/s", [&p] {
    double mean = 0;
    for (std::size_t i = 0; i < p.size(); ++i) mean += p.v(i).norm() / double(p.size());
    return mean;
  });
  d.add_column("max_particle_speed_m_s", "m/s", [&p] {
    double max = 0;
    for (std::size_t i = 0; i < p.size(); ++i) max = std::max(max, p.v(i).norm());
    return max;
  });
  d.add_column("contacts", "1", [this] { return double(dem_->contacts()); });
  d.add_column("particles_inserted", "1", [this] {
    const dem::Inserter* in = flow_ ? flow_->inserter() : nullptr;
    return in ? double(in->inserted()) : 0.0;
  });
  d.add_column("particles_removed", "1", [this] { return flow_ ? double(flow_->removed()) : 0.0; });
  if (unresolved())
    // the share of the particles' volume the void fraction's floor left out of the fluid
    // (coupling.void_fraction_min): how far the method runs outside its range
    d.add_column("void_fraction_floor_dropped", "1", [this] {
      const auto* u = unresolved();
      return u->particle_volume() > 0 ? u->dropped_volume() / u->particle_volume() : 0.0;
    });
}

void Simulation::add_dem_columns() {
  Diagnostics& d = *diagnostics_;
  const auto& p = dem_->particles();
  d.add_column("step", "1", [this] { return double(dem_->steps_done()); });
  d.add_column("time_s", "s", [this] { return dem_->steps_done() * case_.particles->dt; });
  d.add_column("kinetic_energy_J", "J", [this] { return dem_->kinetic_energy(); });
  d.add_column("max_speed_m_s", "m/s", [&p] {
    double vmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) vmax = std::max(vmax, p.v(i).norm());
    return vmax;
  });
  d.add_column("contacts", "1", [this] { return double(dem_->contacts()); });
}

void Simulation::add_observers() {
  const io::Case::Output& o = case_.output;
  auto steps_for = [&](double interval) {
    return interval > 0 ? std::max<std::int64_t>(1, std::llround(interval / setup_.units.dt())) : 0;
  };
  // the health check comes right after the monitor (which reads only positions and speeds) and
  // before every observer that reads the fluid
  const std::size_t health_slot = fouling_ ? 1 : 0;
  const std::int64_t vtk_every = steps_for(o.vtk_interval);
  auto vtk = std::make_unique<VtkWriter>(*this, vtk_every, fouling_);
  std::vector<const Observer*> guarded = {diagnostics_, vtk.get()};
  std::unique_ptr<CheckpointWriter> checkpoints;
  if (fluid_) {
    checkpoints = std::make_unique<CheckpointWriter>(*this, steps_for(o.checkpoint_interval));
    checkpoints_ = checkpoints.get();
    guarded.push_back(checkpoints.get());
  }
  std::unique_ptr<TrajectoryRecorder> trajectories;
  if (!fluid_) {
    trajectories = std::make_unique<TrajectoryRecorder>(*this, vtk_every, o.flush_every_s);
    guarded.push_back(trajectories.get());
  }
  const Observer* checkpoint_view = checkpoints.get();
  auto health = std::make_unique<HealthCheck>(*this, guarded);
  health_ = health.get();
  observers_.insert(observers_.begin() + std::ptrdiff_t(health_slot), std::move(health));
  observers_.push_back(std::move(vtk));
  if (trajectories) observers_.push_back(std::move(trajectories));
  if (checkpoints) observers_.push_back(std::move(checkpoints));
  observers_.push_back(
      std::make_unique<DataFiles>(*this, checkpoint_view, fouling_, o.flush_every_s));
  auto progress = fluid_ ? std::make_unique<ProgressLine>(
                               *this, double(comm_.sum(fluid_->fluid_cells())), "MLUPS")
                         : std::make_unique<ProgressLine>(*this, double(dem_->particles().size()),
                                                          "M particle-steps/s");
  progress_ = progress.get();
  observers_.push_back(std::move(progress));
}

coupling::ResolvedCoupling* Simulation::resolved() {
  return dynamic_cast<coupling::ResolvedCoupling*>(coupling_.get());
}

coupling::UnresolvedCoupling* Simulation::unresolved() {
  return dynamic_cast<coupling::UnresolvedCoupling*>(coupling_.get());
}

std::int64_t Simulation::steps_done() const {
  return fluid_ ? fluid_->steps_done() : dem_->steps_done();
}

void Simulation::step(bool want_moments) {
  if (coupling_)
    coupling_->step();  // the fluid's moments are computed in every coupled step
  else if (fluid_)
    fluid_->step(want_moments);
  else
    dem_->step();
  if (flow_) flow_->apply(*coupling_, *dem_, *fluid_, walls_);
}

std::string Simulation::output_path(const std::string& name) const {
  return (std::filesystem::path(case_.output.directory) / name).string();
}

void Simulation::save_state(StateMap& s) const {
  if (dem_) dem_->save_state(s);
  if (coupling_) coupling_->save_state(s);
  if (flow_) flow_->save_state(s);
  for (const auto& o : observers_) o->save_state(s);
}

void Simulation::restore(const std::string& path) {
  if (!fluid_) throw UsageError("--restart: pure-DEM runs have no checkpoints yet");
  const io::CheckpointData cp = io::read_checkpoint(path);
  const Units& u = setup_.units;
  auto mismatch = [&](const std::string& what) {
    throw CaseError("--restart " + path + ": the checkpoint does not belong to this case: " + what);
  };
  if (cp.cells != case_.domain.cells) mismatch("its grid differs");
  if (std::abs(cp.attrs.dx_m / u.dx() - 1) > 1e-12) mismatch("its dx differs");
  if (std::abs(cp.attrs.dt_s / u.dt() - 1) > 1e-12) mismatch("its dt differs");
  if (cp.single_precision != (case_.lbm.precision == lbm::Precision::float32))
    mismatch("its precision differs");
  if (cp.diagnostics.columns != diagnostics().columns) mismatch("its diagnostics columns differ");
  if (cp.step > setup_.steps)
    mismatch("it is at step " + std::to_string(cp.step) + ", past the end of the run");
  if (cp.single_precision)
    fluid_->restore(lbm::block_part(*fluid_, cp.populations32), cp.step);
  else
    fluid_->restore(lbm::block_part(*fluid_, cp.populations64), cp.step);
  diagnostics_->replace_rows(cp.diagnostics);
  if (dem_ && cp.state.real.empty()) mismatch("it has no particle state (a fluid-only run's)");
  if (!dem_ && !cp.state.real.empty()) mismatch("it holds particles, this case has none");
  try {
    if (dem_) dem_->restore_state(cp.state);
    if (coupling_) coupling_->restore_state(cp.state);
    if (flow_) flow_->restore_state(cp.state);
    for (const auto& o : observers_) o->restore_state(cp.state);
  } catch (const std::exception& e) {
    mismatch(e.what());
  }
  set_last_checkpoint(cp.step, path);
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

namespace {
// The same kind of error with a note added (the exit code stays the error's).
[[noreturn]] void rethrow_with(const Error& e, const std::string& note) {
  const std::string m = std::string(e.what()) + note;
  if (dynamic_cast<const InstabilityError*>(&e)) throw InstabilityError(m);
  if (dynamic_cast<const IoError*>(&e)) throw IoError(m);
  throw Error(e.code(), m);
}
}  // namespace

RunSummary Simulation::run(const std::function<int()>& stop_signal) {
  const std::int64_t total = setup_.steps, first = steps_done();
  std::vector<Observer*> due;
  int signal = 0;
  if (fluid_) {
    halo_seconds_at_start_ = fluid_->halo().seconds();
    halo_copy_seconds_at_start_ = fluid_->halo().copy_seconds();
    halo_bytes_at_start_ = fluid_->halo().bytes_sent();
  }
  try {
    for (const auto& o : observers_) o->start(first);
    for (std::int64_t n = first + 1; n <= total; ++n) {
      if (stop_signal && signal == 0) signal = stop_signal();
      const bool last = n == total || signal != 0;
      due.clear();
      bool moments = false;
      for (const auto& o : observers_)
        if (o->due(n, last)) {
          due.push_back(o.get());
          moments = moments || o->reads_moments();
        }
      step(moments);
      for (Observer* o : due) o->observe(n);
      if (last) break;
    }
  } catch (const Error& e) {
    // keep the time series up to the last good step; a second failure is only reported
    std::string note;
    for (const auto& o : observers_) try {
        o->abandon();
      } catch (const Error& again) {
        note = std::string(" Writing the data files failed as well: ") + again.what();
      }
    if (note.empty()) note = " The data files hold the run up to the last good step.";
    rethrow_with(e, note);
  }
  for (const auto& o : observers_) o->finish();
  RunSummary s;
  s.steps = steps_done() - first;
  s.stop_signal = signal;
  s.wall_seconds = progress_->wall_seconds();
  if (fluid_)
    s.mlups = s.wall_seconds > 0 ? double(comm_.sum(fluid_->fluid_cells())) * double(s.steps) /
                                       s.wall_seconds / 1e6
                                 : 0;
  if (fluid_ && comm_.size() > 1) {
    s.halo_seconds = comm_.max(fluid_->halo().seconds() - halo_seconds_at_start_);
    s.halo_copy_seconds = comm_.max(fluid_->halo().copy_seconds() - halo_copy_seconds_at_start_);
    const std::int64_t sent = comm_.sum(fluid_->halo().bytes_sent() - halo_bytes_at_start_);
    s.halo_bytes_per_step = s.steps > 0 ? double(sent) / double(s.steps) : 0.0;
  }
  if (checkpoints_) {
    s.checkpoints = checkpoints_->written();
    s.checkpoint_seconds = checkpoints_->seconds();
    s.checkpoint_gather_seconds = checkpoints_->gather_seconds();
  }
  if (fouling_) s.fouling_summary = fouling_->summary();
  if (coupling_) s.coupling_summary = coupling_->summary();
  for (const auto& o : observers_) o->add_files_written(s.files);
  return s;
}

}  // namespace cloglb::sim
